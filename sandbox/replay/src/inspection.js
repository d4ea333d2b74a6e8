// window.hierarchReplay: a small read-only view of the page for tests and
// for the console — the robot's links, the scene objects, the current time
// and row, world positions, the contact arrows shown, the script errors.

export function installInspection(target, parts) {
  const { robot, scene, contacts, tasks, controls, errors } = parts;
  const api = {
    ready: true,
    scenario: parts.scenario,
    linkNames: () => robot.linkNames(),
    shapedLinks: () => [...robot.geometry.shaped],
    missingMeshes: () => [...robot.missingMeshes],
    sceneObjectNames: () => scene.names(),
    sceneObjectWorldPosition: (name) => scene.worldPosition(name),
    linkWorldPosition: (name) => robot.linkWorldPosition(name),
    time: () => controls.time,
    index: () => controls.index,
    rows: () => controls.log.rows,
    visibleContactArrows: () => contacts.visibleCount(),
    trackedTasks: () => tasks.tasks.map((t) => t.task.name),
    errors: () => [...errors.messages],
  };
  Object.defineProperty(target, 'hierarchReplay', { value: Object.freeze(api), writable: false, configurable: false });
}
