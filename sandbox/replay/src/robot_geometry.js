// What the page draws of each robot link: its URDF visuals when they have a
// shape three.js could build (primitives; meshes cannot be loaded from a page
// opened offline), else its collision primitives, plus the scenario's
// `robot_colliders:`; links left without any shape get a small sphere and a
// segment to their parent, so that a mesh-only robot (iCub) still shows its
// kinematic tree.
import * as THREE from 'three';
import { primitiveMesh } from './shapes.js';

const colliderMaterial = new THREE.MeshPhongMaterial({ color: 0x8fa3b8, transparent: true, opacity: 0.85 });
const addedColliderMaterial = new THREE.MeshPhongMaterial({ color: 0xd9a441, transparent: true, opacity: 0.9 });
const skeletonMaterial = new THREE.MeshPhongMaterial({ color: 0x5f6b7a });
const skeletonLineMaterial = new THREE.LineBasicMaterial({ color: 0x3b4450 });

function hasShape(group) {
  let found = false;
  group.traverse((o) => {
    if (o.isMesh) found = true;
  });
  return found;
}

function ownGeometry(link, kind) {
  return link.children.filter((c) => c[kind]);
}

/** Shows a link's visuals, or else its colliders; returns whether it shows a shape. */
function chooseUrdfGeometry(link) {
  const visuals = ownGeometry(link, 'isURDFVisual');
  const colliders = ownGeometry(link, 'isURDFCollider');
  const visualShape = visuals.some(hasShape);
  for (const c of colliders) {
    c.visible = !visualShape;
    c.traverse((o) => {
      if (o.isMesh) o.material = colliderMaterial;
    });
  }
  return visualShape || colliders.some(hasShape);
}

function addRobotColliders(robot, colliders) {
  const dressed = new Set();
  colliders.forEach((spec, k) => {
    const link = robot.links[spec.frame];
    if (!link) return;
    const mesh = primitiveMesh(spec, addedColliderMaterial);
    mesh.name = `robot_collider:${spec.frame}:${k}`;
    link.add(mesh);
    dressed.add(spec.frame);
  });
  return dressed;
}

function addSkeleton(robot, bareLinks) {
  for (const name of bareLinks) {
    const link = robot.links[name];
    const ball = new THREE.Mesh(new THREE.SphereGeometry(0.012, 12, 8), skeletonMaterial);
    ball.name = `skeleton:${name}`;
    link.add(ball);
    const joint = link.parent;
    if (!joint || !joint.isURDFJoint || !joint.parent) continue;
    const from = new THREE.Vector3(0, 0, 0);
    const segment = new THREE.BufferGeometry().setFromPoints([from, joint.position.clone()]);
    joint.parent.add(new THREE.Line(segment, skeletonLineMaterial));
  }
}

/** Dresses the parsed URDF robot; returns {shaped, bare} link name lists. */
export function dressRobot(robot, robotColliders) {
  const withColliders = addRobotColliders(robot, robotColliders || []);
  const shaped = [];
  const bare = [];
  for (const [name, link] of Object.entries(robot.links)) {
    if (chooseUrdfGeometry(link) || withColliders.has(name)) shaped.push(name);
    else bare.push(name);
  }
  addSkeleton(robot, bare);
  return { shaped, bare };
}
