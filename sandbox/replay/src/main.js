// The replay page's entry: reads the embedded run, builds the 3-D view (robot,
// scene, contact arrows, task markers), the strip chart and the controls, and
// keeps them on one log row.
import * as THREE from 'three';
import { ContactArrows } from './contact_arrows.js';
import { installInspection } from './inspection.js';
import { PlaybackControls } from './playback_controls.js';
import { readReplayData } from './replay_data.js';
import { RobotView } from './robot_view.js';
import { phaseBands, stateChanges } from './run_marks.js';
import { describeInstant } from './run_status.js';
import { SceneObjects } from './scene_objects.js';
import { ScriptErrors } from './script_errors.js';
import { StripChart } from './strip_chart.js';
import { TaskMarkers } from './task_markers.js';
import { Viewer } from './viewer.js';

const byId = (id) => document.getElementById(id);

function buildView(data) {
  const viewer = new Viewer(byId('view'));
  const robot = new RobotView(data.scene, data.log);
  robot.show(0);
  const robotBox = new THREE.Box3().setFromObject(robot.root);
  const centre = robotBox.getCenter(new THREE.Vector3());
  const scene = new SceneObjects(data.scene, data.log, [centre.x, centre.y, centre.z]);
  const contacts = new ContactArrows(data.scene, data.log);
  const tasks = new TaskMarkers(data.scene, data.log);
  for (const part of [scene, robot, contacts, tasks]) viewer.add(part.root);
  viewer.frame(robotBox);
  return { viewer, robot, scene, contacts, tasks };
}

function describeRun(scene) {
  document.title = `${scene.scenario} (${scene.solver}) — Hierarch replay`;
  byId('title').textContent = `${scene.scenario}`;
  byId('subtitle').textContent = `solver ${scene.solver}, ${scene.sim_time} s simulated, robot ${scene.robot.urdf_path}`;
}

function start(errors) {
  const data = readReplayData(byId('hierarch-replay-data'));
  describeRun(data.scene);
  const view = buildView(data);
  const marks = { phases: phaseBands(data.scene), states: stateChanges(data.events) };
  let chart = null;
  const show = (index) => {
    for (const part of [view.robot, view.scene, view.contacts, view.tasks]) part.show(index);
    view.viewer.render();
    if (chart) chart.setCursor(index);
    byId('instant').textContent = describeInstant(marks, data.log.time[index]);
  };
  const elements = { slider: byId('slider'), play: byId('play'), speed: byId('speed'), time: byId('time') };
  const controls = new PlaybackControls(elements, data.log, show);
  chart = new StripChart(byId('chart'), byId('legend'), data.log, marks, (t) => controls.seekTime(t));
  controls.seekIndex(0);
  installInspection(window, { ...view, controls, errors, scenario: data.scene.scenario });
}

const errors = new ScriptErrors(byId('errors'));
try {
  start(errors);
} catch (e) {
  errors.report(e && e.message ? e.message : String(e));
  throw e;
}
