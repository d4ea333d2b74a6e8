// Task targets and end-effector paths: per tracked Cartesian task, the path
// of its frame over the whole run (pos_<task>_{x,y,z}), the part already
// travelled drawn stronger, a dot at the frame now, and its target now
// (target_<task>_{x,y,z}, hidden while the task is out of the hierarchy).
import * as THREE from 'three';

export const taskColours = [0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x17becf, 0x8c564b, 0xe377c2];

function positions(log, prefix) {
  const axes = ['x', 'y', 'z'].map((a) => log.series(`${prefix}_${a}`));
  const out = new Float32Array(3 * log.rows);
  for (let i = 0; i < log.rows; ++i) for (let a = 0; a < 3; ++a) out[3 * i + a] = axes[a][i];
  return out;
}

function pathLine(points, colour, opacity) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
  return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity }));
}

function targetMarker(colour) {
  const marker = new THREE.Mesh(
    new THREE.OctahedronGeometry(0.025),
    new THREE.MeshBasicMaterial({ color: colour, wireframe: true }),
  );
  marker.add(new THREE.Mesh(new THREE.SphereGeometry(0.006, 8, 6), new THREE.MeshBasicMaterial({ color: colour })));
  return marker;
}

export class TaskMarkers {
  constructor(scene, log) {
    this.log = log;
    this.root = new THREE.Group();
    this.root.name = 'tasks';
    this.tasks = (scene.tasks || []).filter((t) => log.has(`pos_${t.name}_x`)).map((t, k) => this.build(t, k));
  }

  build(task, k) {
    const colour = taskColours[k % taskColours.length];
    const group = new THREE.Group();
    group.name = `task:${task.name}`;
    const points = positions(this.log, `pos_${task.name}`);
    group.add(pathLine(points, colour, 0.25));
    const travelled = pathLine(points, colour, 0.9);
    group.add(travelled);
    const dot = new THREE.Mesh(new THREE.SphereGeometry(0.01, 10, 8), new THREE.MeshBasicMaterial({ color: colour }));
    group.add(dot);
    let target = null;
    if (task.has_target && this.log.has(`target_${task.name}_x`)) {
      target = targetMarker(colour);
      target.name = `target:${task.name}`;
      group.add(target);
    }
    this.root.add(group);
    return { task, colour, travelled, dot, target };
  }

  show(index) {
    for (const t of this.tasks) {
      t.travelled.geometry.setDrawRange(0, index + 1);
      const at = (prefix) => ['x', 'y', 'z'].map((a) => this.log.value(`${prefix}_${t.task.name}_${a}`, index));
      const p = at('pos');
      t.dot.visible = p.every(Number.isFinite);
      if (t.dot.visible) t.dot.position.set(...p);
      if (!t.target) continue;
      const goal = at('target');
      t.target.visible = goal.every(Number.isFinite);
      if (t.target.visible) t.target.position.set(...goal);
    }
  }
}
