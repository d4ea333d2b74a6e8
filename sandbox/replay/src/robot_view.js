// The robot of the run: parsed from the URDF text in scene.json
// (urdf-loader), dressed (robot_geometry.js), posed at a log row from its q
// columns (the floating base's [x y z qx qy qz qw], then one column per joint).
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { dressRobot } from './robot_geometry.js';

function parseUrdf(text, missingMeshes) {
  const loader = new URDFLoader();
  loader.parseVisual = true;
  loader.parseCollision = true;
  loader.packages = (pkg) => `package://${pkg}`;
  // A page opened from file:// cannot fetch mesh files: record them, draw primitives instead.
  loader.loadMeshCb = (path, manager, material, done) => {
    missingMeshes.add(path);
    done(null);
  };
  return loader.parse(text);
}

export class RobotView {
  constructor(scene, log) {
    const description = scene.robot;
    if (!description.urdf) throw new Error(`scene.json has no URDF text (${description.urdf_path} could not be read)`);
    this.log = log;
    this.missingMeshes = new Set();
    this.robot = parseUrdf(description.urdf, this.missingMeshes);
    this.geometry = dressRobot(this.robot, scene.robot_colliders);
    this.baseColumns = description.base_columns || [];
    this.joints = (description.joints || []).filter((j) => this.robot.joints[j.name] && log.has(j.column));
    // The log is the truth: Bullet has no joint limits in the sandbox, so a joint may pass its URDF limit.
    for (const joint of Object.values(this.robot.joints)) joint.ignoreLimits = true;
    this.root = new THREE.Group();
    this.root.name = 'robot';
    this.root.add(this.robot);
  }

  show(index) {
    const q = (column) => this.log.value(column, index);
    if (this.baseColumns.length === 7) {
      const [x, y, z, qx, qy, qz, qw] = this.baseColumns.map(q);
      this.robot.position.set(x, y, z);
      this.robot.quaternion.set(qx, qy, qz, qw).normalize();
    }
    for (const j of this.joints) {
      const value = q(j.column);
      if (Number.isFinite(value)) this.robot.setJointValue(j.name, value);
    }
    this.robot.updateMatrixWorld(true);
  }

  linkNames() {
    return Object.keys(this.robot.links);
  }

  /** World position [x, y, z] of a link's frame, null for an unknown link. */
  linkWorldPosition(name) {
    const link = this.robot.links[name];
    if (!link) return null;
    link.updateWorldMatrix(true, false);
    const p = new THREE.Vector3().setFromMatrixPosition(link.matrixWorld);
    return [p.x, p.y, p.z];
  }
}
