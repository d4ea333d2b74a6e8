// The line above the chart: the phase (its hierarchy) and the state in force
// at the current time.
import { inForceAt } from './run_marks.js';

export function describeInstant(marks, t) {
  const phase = inForceAt(marks.phases, t, (p) => p.start);
  const state = inForceAt(marks.states, t, (s) => s.time);
  const parts = [];
  if (phase) parts.push(`phase ${phase.name}: ${phase.hierarchy}`);
  if (state) parts.push(`state ${state.name}`);
  return parts.join('   ·   ');
}
