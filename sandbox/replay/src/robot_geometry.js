// What the page draws of each robot link: its URDF visuals when they have a
// shape three.js could build (primitives; meshes cannot be loaded from a page
// opened offline), else its collision primitives, plus the scenario's
// `robot_colliders:`; links left without any shape get a small sphere and a
// segment to their parent, so that a mesh-only robot (iCub) still shows its
// kinematic tree (leaf frames such as skin taxels are not drawn).
import * as THREE from 'three';
import { primitiveMesh } from './shapes.js';

const colliderMaterial = new THREE.MeshPhongMaterial({ color: 0x8fa3b8, transparent: true, opacity: 0.85 });
const addedColliderMaterial = new THREE.MeshPhongMaterial({ color: 0xd9a441, transparent: true, opacity: 0.9 });
const skeletonMaterial = new THREE.MeshPhongMaterial({ color: 0x5f6b7a });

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

/** Whether a link has a joint below it (it is no leaf frame such as a skin taxel or a sensor frame). */
function hasChildJoint(link) {
  return link.children.some((c) => c.isURDFJoint);
}

/** A rod from the parent link's origin to the joint's origin (in the parent link). */
function rod(to) {
  const length = to.length();
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(0.007, 0.007, length, 8), skeletonMaterial);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), to.clone().normalize());
  mesh.position.copy(to).multiplyScalar(0.5);
  return mesh;
}

/** The kinematic tree of the bare links: a ball at each moving one, rods to their parents. */
function addSkeleton(robot, bareLinks) {
  for (const name of bareLinks) {
    const link = robot.links[name];
    const joint = link.parent;
    const moving = !joint || !joint.isURDFJoint || joint.jointType !== 'fixed';
    if (moving) {
      const ball = new THREE.Mesh(new THREE.SphereGeometry(0.013, 12, 8), skeletonMaterial);
      ball.name = `skeleton:${name}`;
      link.add(ball);
    }
    if (!joint || !joint.isURDFJoint || !joint.parent || joint.position.length() < 1e-4) continue;
    if (hasChildJoint(link) || moving) joint.parent.add(rod(joint.position)); // leaf frames (taxels, sensors): none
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
