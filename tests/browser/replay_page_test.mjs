// Browser test of the replay page (docs/replay.md): runs a scenario, opens its
// replay.html from file:// in headless Chromium (playwright-core from the
// build tree's npm packages) and checks that
//   - every URDF link of scene.json is a link of the page's robot, and the
//     robot has drawn shapes;
//   - every scene object of scene.json is in the page's scene;
//   - moving the slider moves the tracked link, to where Bullet had it (the
//     page's forward kinematics against the log's pos_<task>_* columns);
//   - playing advances the time;
//   - contact arrows are shown when the log has contacts;
//   - no script error, no console error, no request that leaves the file.
// Exit code 0 pass, 1 fail, 77 skipped (no Chromium, no npm packages, a build
// without the replay page, or the file of --requires absent).
// usage: node replay_page_test.mjs --hierarch BIN --scenario YAML --duration S --task TASK --out DIR
//        --modules NODE_MODULES [--screenshot PNG] [--requires FILE] [--chromium PATH]
import { spawnSync } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const kSkip = 77;

function parseArgs(argv) {
  const args = {};
  for (let i = 0; i < argv.length; i += 2) args[argv[i].replace(/^--/, '')] = argv[i + 1];
  for (const key of ['hierarch', 'scenario', 'duration', 'out', 'modules', 'task'])
    if (!args[key]) throw new Error(`missing --${key}`);
  args.chromium = args.chromium || '/usr/bin/chromium';
  return args;
}

function skip(why) {
  console.log(`SKIPPED: ${why}`);
  process.exit(kSkip);
}

const failures = [];
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
}

function runScenario(args) {
  const started = Date.now();
  const run = spawnSync(args.hierarch, ['sandbox', 'run', args.scenario, '--duration', args.duration, '--out', args.out, '--no-plots'], { encoding: 'utf8' });
  if (run.status !== 0) throw new Error(`hierarch sandbox run exited ${run.status}:\n${run.stdout}\n${run.stderr}`);
  const page = join(args.out, 'replay.html');
  if (!existsSync(page)) skip(`no replay.html was written (${run.stderr.trim()})`);
  console.log(`run: ${((Date.now() - started) / 1000).toFixed(1)} s wall; page ${(statSync(page).size / 1e6).toFixed(2)} MB`);
  return page;
}

function urdfLinkNames(urdf) {
  return [...urdf.matchAll(/<link\s+name\s*=\s*"([^"]+)"/g)].map((m) => m[1]);
}

async function openPage(chromium, args, url) {
  const browser = await chromium.launch({
    executablePath: args.chromium,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'], // Playwright gives it a fresh profile directory
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console error: ${m.text()}`);
  });
  page.on('request', (r) => {
    if (!/^(file|data|blob):/.test(r.url())) problems.push(`request outside the file: ${r.url()}`);
  });
  await page.goto(url);
  await page.waitForFunction(() => window.hierarchReplay && window.hierarchReplay.ready, null, { timeout: 20000 });
  return { browser, page, problems };
}

async function checkSlider(page, args) {
  const frame = await page.evaluate((task) => {
    const data = JSON.parse(document.getElementById('hierarch-replay-data').textContent);
    return data.scene.tasks.find((t) => t.name === task).frame;
  }, args.task);
  const before = await page.evaluate((f) => window.hierarchReplay.linkWorldPosition(f), frame);
  const last = await page.evaluate(() => window.hierarchReplay.rows() - 1);
  await page.locator('#slider').fill(String(last));
  const after = await page.evaluate((f) => window.hierarchReplay.linkWorldPosition(f), frame);
  const time = await page.evaluate(() => window.hierarchReplay.time());
  const moved = Math.hypot(...after.map((x, i) => x - before[i]));
  check(time > 0.9 * Number(args.duration), `the slider at its end shows t = ${time.toFixed(3)} s`);
  check(moved > 0.005, `moving the slider moved link ${frame} by ${(moved * 1000).toFixed(1)} mm`);
  const logged = await page.evaluate(([task, row]) => {
    const columns = JSON.parse(document.getElementById('hierarch-replay-data').textContent).log.columns;
    return ['x', 'y', 'z'].map((a) => columns[`pos_${task}_${a}`][row]);
  }, [args.task, last]);
  const gap = Math.hypot(...after.map((x, i) => x - logged[i]));
  check(gap < 1e-3, `link ${frame} in the page is where Bullet had it (pos_${args.task}_*): ${(gap * 1000).toFixed(4)} mm apart`);
}

async function checkScene(page) {
  const expected = await page.evaluate(() => {
    const data = JSON.parse(document.getElementById('hierarch-replay-data').textContent);
    return { urdf: data.scene.robot.urdf, objects: data.scene.scene.map((o) => o.name) };
  });
  const replay = await page.evaluate(() => ({
    links: window.hierarchReplay.linkNames(),
    shaped: window.hierarchReplay.shapedLinks(),
    objects: window.hierarchReplay.sceneObjectNames(),
  }));
  const urdfLinks = urdfLinkNames(expected.urdf);
  const missing = urdfLinks.filter((l) => !replay.links.includes(l));
  check(urdfLinks.length > 0 && missing.length === 0, `the page's robot has the ${urdfLinks.length} URDF links (missing: ${missing.join(', ') || 'none'})`);
  check(replay.shaped.length > 0, `${replay.shaped.length} links are drawn with shapes`);
  const absent = expected.objects.filter((o) => !replay.objects.includes(o));
  check(expected.objects.length > 0 && absent.length === 0, `the scene objects ${expected.objects.join(', ')} are in the page`);
}

/** Plays at 0.5x for about 0.8 s of wall time (clicks inside the page, timed by it): the time advances half as fast. */
async function checkPlayback(page) {
  await page.locator('#slider').fill('0');
  await page.locator('#speed').selectOption('0.5');
  const started = await page.evaluate(() => {
    document.getElementById('play').click();
    return performance.now();
  });
  await page.waitForTimeout(800);
  const { time, wall } = await page.evaluate((t0) => {
    document.getElementById('play').click();
    return { time: window.hierarchReplay.time(), wall: (performance.now() - t0) / 1000 };
  }, started);
  await page.locator('#speed').selectOption('1');
  check(time > 0.5 * 0.5 * wall && time <= 0.5 * wall + 0.01,
    `play at 0.5x for ${wall.toFixed(3)} s wall, then pause: t = ${time.toFixed(3)} s`);
}

async function checkContactArrows(page) {
  const hasContacts = await page.evaluate(() => {
    const columns = JSON.parse(document.getElementById('hierarch-replay-data').textContent).log.columns;
    return Object.keys(columns).some((c) => /^contact_.*_0_fz$/.test(c) && Array.isArray(columns[c]));
  });
  if (!hasContacts) return;
  const arrows = await page.evaluate(() => window.hierarchReplay.visibleContactArrows());
  check(arrows >= 1, `${arrows} contact arrows shown at the end`);
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  if (args.requires && !existsSync(args.requires)) skip(`${args.requires} is absent`);
  if (!existsSync(args.chromium)) skip(`no Chromium at ${args.chromium} (Debian package chromium)`);
  if (!existsSync(join(args.modules, 'playwright-core'))) skip(`no playwright-core in ${args.modules} (a build without npm)`);
  const { chromium } = createRequire(join(resolve(args.modules), 'noop.js'))('playwright-core');
  const pagePath = runScenario(args);
  const started = Date.now();
  const { browser, page, problems } = await openPage(chromium, args, pathToFileURL(pagePath).href);
  try {
    await checkScene(page);
    await checkSlider(page, args);
    await checkPlayback(page);
    await checkContactArrows(page);
    if (args.screenshot) {
      await page.locator('#slider').fill(String(Math.round((await page.evaluate(() => window.hierarchReplay.rows())) * 0.62)));
      await page.screenshot({ path: args.screenshot });
      console.log(`screenshot ${args.screenshot}`);
    }
    const pageErrors = await page.evaluate(() => window.hierarchReplay.errors());
    check(problems.length === 0 && pageErrors.length === 0, `no script error (${[...problems, ...pageErrors].join(' | ') || 'none'})`);
  } finally {
    await browser.close();
  }
  console.log(`browser: ${((Date.now() - started) / 1000).toFixed(1)} s`);
  if (failures.length) {
    console.log(`${failures.length} checks failed`);
    process.exit(1);
  }
}

main().catch((e) => {
  console.error(e.stack || String(e));
  process.exit(1);
});
