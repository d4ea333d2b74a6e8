// What the time axis marks: the phases of the run (scene.json's phases, one
// per hierarchy event) and the state machine's state changes (the events
// "state 'NAME'" of events.csv).

export function phaseBands(scene) {
  return (scene.phases || []).map((p) => ({ name: p.name, hierarchy: p.hierarchy, start: p.t_start, end: p.t_end }));
}

export function stateChanges(events) {
  const changes = [];
  for (const e of events) {
    const match = /^state '(.*)'/.exec(e.text);
    if (match) changes.push({ time: e.time, name: match[1] });
  }
  return changes;
}

/** The entry of a time-sorted list in force at t (null before the first). */
export function inForceAt(list, t, timeOf) {
  let current = null;
  for (const entry of list) if (timeOf(entry) <= t + 1e-9) current = entry;
  return current;
}
