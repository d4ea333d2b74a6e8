// Primitive shapes in the robotics conventions of scene.json: boxes by full
// extents, spheres by radius, cylinders along their z axis, poses
// [x y z] or [x y z qx qy qz qw].
import * as THREE from 'three';

/** Sets an object's position and orientation from a pose array. */
export function applyPose(object, pose) {
  if (!pose) return;
  object.position.set(pose[0], pose[1], pose[2]);
  if (pose.length === 7) object.quaternion.set(pose[3], pose[4], pose[5], pose[6]);
}

function primitiveGeometry(spec) {
  switch (spec.type) {
    case 'box':
      return new THREE.BoxGeometry(spec.size[0], spec.size[1], spec.size[2]);
    case 'sphere':
      return new THREE.SphereGeometry(spec.radius, 24, 16);
    case 'cylinder':
      return new THREE.CylinderGeometry(spec.radius, spec.radius, spec.length, 24).rotateX(Math.PI / 2);
    default:
      throw new Error(`unknown primitive type '${spec.type}'`);
  }
}

/** A mesh of a primitive {type, size | radius [, length], pose}. */
export function primitiveMesh(spec, material) {
  const mesh = new THREE.Mesh(primitiveGeometry(spec), material);
  applyPose(mesh, spec.pose);
  return mesh;
}
