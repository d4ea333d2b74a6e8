// Contact forces as arrows: per scene object, the slots of
// contact_<object>_<k>_{fx,fy,fz,px,py,pz} (the force on each touching robot
// link, at the mean of its contact points). One length scale for the run:
// the largest force is kMaxLength long.
import * as THREE from 'three';

const kMaxLength = 0.45; // m
const kColours = [0x2c7be5, 0xe5532c, 0x2cb56b, 0x9b4de5];

function slotColumns(object, k) {
  return ['fx', 'fy', 'fz', 'px', 'py', 'pz'].map((c) => `contact_${object}_${k}_${c}`);
}

/** Arrows inside a foot or a hand stay visible: drawn after the scene, without depth test. */
function drawOnTop(arrow) {
  arrow.traverse((o) => {
    if (!o.material) return;
    o.material.depthTest = false;
    o.renderOrder = 10;
  });
}

export class ContactArrows {
  constructor(scene, log) {
    this.log = log;
    this.root = new THREE.Group();
    this.root.name = 'contact_forces';
    this.slots = [];
    const contacts = scene.contacts || { objects: [], slots: 0 };
    contacts.objects.forEach((object, o) => {
      for (let k = 0; k < contacts.slots; ++k) {
        const columns = slotColumns(object, k);
        if (!columns.every((c) => log.has(c))) continue;
        const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, kColours[o % kColours.length]);
        arrow.name = `contact:${object}:${k}`;
        drawOnTop(arrow);
        this.root.add(arrow);
        this.slots.push({ columns, arrow });
      }
    });
    this.newtonsPerMetre = this.largestForce() / kMaxLength;
  }

  largestForce() {
    let largest = 1e-9;
    for (const { columns } of this.slots)
      for (let i = 0; i < this.log.rows; ++i) {
        const f = Math.hypot(...columns.slice(0, 3).map((c) => this.log.value(c, i)));
        if (Number.isFinite(f)) largest = Math.max(largest, f);
      }
    return largest;
  }

  show(index) {
    for (const { columns, arrow } of this.slots) {
      const [fx, fy, fz, px, py, pz] = columns.map((c) => this.log.value(c, index));
      const force = new THREE.Vector3(fx, fy, fz);
      const length = force.length() / this.newtonsPerMetre;
      arrow.visible = Number.isFinite(length) && length > 1e-3;
      if (!arrow.visible) continue;
      arrow.position.set(px, py, pz);
      arrow.setDirection(force.normalize());
      arrow.setLength(length, Math.min(0.05, 0.3 * length), Math.min(0.025, 0.15 * length));
    }
  }

  visibleCount() {
    return this.slots.filter((s) => s.arrow.visible).length;
  }
}
