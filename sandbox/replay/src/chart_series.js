// The strip chart's curves: the task errors |e| (err_<task>, log scale) and
// the alphas that change during the run (alpha_<ti>_<tj>, 0..1).

const kPalette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22'];

function curves(log, prefix, label, paletteOffset) {
  return log
    .names(prefix)
    .filter((name) => log.varies(name) || Number.isFinite(log.value(name, 0)))
    .map((name, k) => ({ name, label: label(name.slice(prefix.length)), colour: kPalette[(k + paletteOffset) % kPalette.length], values: log.series(name) }));
}

/** "α(ti, tj)" for alpha_<ti>_<tj>, the task names read off the err_ columns (names may hold '_'). */
function alphaLabel(log) {
  const tasks = log.names('err_').map((n) => n.slice(4));
  return (pair) => {
    for (const ti of tasks)
      if (pair.startsWith(`${ti}_`) && tasks.includes(pair.slice(ti.length + 1))) return `α(${ti}, ${pair.slice(ti.length + 1)})`;
    return `α ${pair}`;
  };
}

/** The error curves and their log10 range [lo, hi]. */
export function errorPanel(log) {
  const series = curves(log, 'err_', (task) => `|e| ${task}`, 0);
  let lo = Infinity;
  let hi = -Infinity;
  for (const s of series)
    for (const v of s.values)
      if (v > 0 && Number.isFinite(v)) {
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
  if (!(hi > 0)) return { series, range: [-6, 0] };
  const top = Math.ceil(Math.log10(hi));
  const bottom = Math.max(Math.floor(Math.log10(lo)), top - 8);
  return { series, range: [bottom, top === bottom ? top + 1 : top] };
}

/** The alpha curves that change (an alpha constant over the run is not drawn). */
export function alphaPanel(log) {
  const series = curves(log, 'alpha_', alphaLabel(log), 5).filter((s) => log.varies(s.name));
  return { series, range: [0, 1] };
}
