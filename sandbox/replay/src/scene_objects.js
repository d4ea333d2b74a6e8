// The scene of scene.json: planes (a horizontal one is the floor, drawn as a
// grid; others, like K1's obstacle plane, as a translucent square), boxes, and
// spring tables whose top follows its table_height_<object> column.
import * as THREE from 'three';
import { applyPose, primitiveMesh } from './shapes.js';

const boxMaterial = new THREE.MeshPhongMaterial({ color: 0x9c7b5b });
const tableMaterial = new THREE.MeshPhongMaterial({ color: 0xb08d57 });
const postMaterial = new THREE.MeshPhongMaterial({ color: 0x777777 });

function grid() {
  const lines = new THREE.GridHelper(4, 40, 0x8899aa, 0xc5ced8);
  lines.rotateX(Math.PI / 2);
  return lines;
}

function floor(spec) {
  const group = new THREE.Group();
  group.add(grid());
  const ground = new THREE.Mesh(
    new THREE.PlaneGeometry(4, 4),
    new THREE.MeshPhongMaterial({ color: 0xe8ecf0, transparent: true, opacity: 0.6, depthWrite: false }),
  );
  ground.position.z = -0.0005;
  group.add(ground);
  group.position.z = spec.offset * Math.sign(spec.normal[2]);
  return group;
}

function wall(spec, centre) {
  const normal = new THREE.Vector3(...spec.normal).normalize();
  const c = new THREE.Vector3(...centre);
  const onPlane = c.addScaledVector(normal, spec.offset - normal.dot(c));
  const material = new THREE.MeshPhongMaterial({
    color: 0xd65f5f, transparent: true, opacity: spec.collision ? 0.35 : 0.22, side: THREE.DoubleSide, depthWrite: false,
  });
  const square = new THREE.Mesh(new THREE.PlaneGeometry(1.2, 1.2), material);
  square.add(new THREE.LineSegments(new THREE.EdgesGeometry(square.geometry), new THREE.LineBasicMaterial({ color: 0xb03a3a })));
  square.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), normal);
  square.position.copy(onPlane);
  return square;
}

function springTable(spec) {
  const group = new THREE.Group();
  group.position.set(...spec.base);
  const top = new THREE.Mesh(new THREE.BoxGeometry(...spec.top_size), tableMaterial);
  top.name = 'top';
  group.add(top);
  const post = new THREE.Mesh(new THREE.CylinderGeometry(0.015, 0.015, 1, 12).rotateX(Math.PI / 2), postMaterial);
  post.name = 'post';
  group.add(post);
  return group;
}

function placeTableTop(group, spec, height) {
  const h = Number.isFinite(height) ? height : spec.initial_height;
  group.getObjectByName('top').position.set(0, 0, h);
  const post = group.getObjectByName('post');
  const length = Math.max(h - spec.top_size[2] / 2, 1e-3);
  post.scale.set(1, 1, length);
  post.position.set(0, 0, length / 2);
}

export class SceneObjects {
  /** centre: where a wall's square is centred (projected on its plane). */
  constructor(scene, log, centre) {
    this.log = log;
    this.root = new THREE.Group();
    this.root.name = 'scene';
    this.objects = [];
    for (const spec of scene.scene || []) {
      const object = this.build(spec, centre);
      object.name = `scene:${spec.name}`;
      this.root.add(object);
      this.objects.push({ spec, object });
    }
    const hasFloor = this.objects.some(({ spec }) => spec.type === 'plane' && Math.abs(spec.normal[2]) > 0.999);
    if (!hasFloor) this.root.add(Object.assign(grid(), { name: 'reference_grid' })); // z = 0, not a scene object
  }

  build(spec, centre) {
    if (spec.type === 'plane') return Math.abs(spec.normal[2]) > 0.999 ? floor(spec) : wall(spec, centre);
    if (spec.type === 'box') return primitiveMesh({ type: 'box', size: spec.size, pose: spec.pose }, boxMaterial);
    if (spec.type === 'spring_table') return springTable(spec);
    const unknown = new THREE.Group();
    applyPose(unknown, spec.pose);
    return unknown;
  }

  show(index) {
    for (const { spec, object } of this.objects)
      if (spec.type === 'spring_table') placeTableTop(object, spec, this.log.value(spec.height_column, index));
  }

  names() {
    return this.objects.map((o) => o.spec.name);
  }

  /** World position [x, y, z] of an object's origin (a table: its top's centre). */
  worldPosition(name) {
    const entry = this.objects.find((o) => o.spec.name === name);
    if (!entry) return null;
    const target = entry.spec.type === 'spring_table' ? entry.object.getObjectByName('top') : entry.object;
    target.updateWorldMatrix(true, false);
    const p = new THREE.Vector3().setFromMatrixPosition(target.matrixWorld);
    return [p.x, p.y, p.z];
  }
}
