// The run's data embedded in the page (replay_page.cpp): scene.json, the
// events and the decimated log, with lookups by column and by time.

/** The decimated log: one time array and named columns (arrays, or one value for a constant column). */
export class ReplayLog {
  constructor(log) {
    this.time = Float64Array.from(log.time);
    this.rows = this.time.length;
    this.columns = log.columns;
  }

  has(name) {
    return Object.prototype.hasOwnProperty.call(this.columns, name);
  }

  /** The value of a column at a row; NaN for null or an absent column. */
  value(name, index) {
    const column = this.columns[name];
    const v = Array.isArray(column) ? column[index] : column;
    return v === null || v === undefined ? NaN : v;
  }

  /** A column over every row (NaN for null). */
  series(name) {
    const out = new Float64Array(this.rows);
    for (let i = 0; i < this.rows; ++i) out[i] = this.value(name, i);
    return out;
  }

  /** Whether the column takes more than one value. */
  varies(name) {
    return Array.isArray(this.columns[name]);
  }

  names(prefix) {
    return Object.keys(this.columns).filter((n) => n.startsWith(prefix));
  }

  /** The last row at or before t (the first row before the start). */
  indexAt(t) {
    let lo = 0;
    let hi = this.rows - 1;
    if (hi < 0 || t <= this.time[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.time[mid] <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  get startTime() {
    return this.rows ? this.time[0] : 0;
  }

  get endTime() {
    return this.rows ? this.time[this.rows - 1] : 0;
  }
}

/** Reads the page's <script type="application/json"> element. */
export function readReplayData(element) {
  if (!element) throw new Error('the page has no #hierarch-replay-data element');
  const raw = JSON.parse(element.textContent);
  if (!raw.log || !raw.log.time || raw.log.time.length === 0) throw new Error('the embedded log has no rows');
  return { scene: raw.scene, events: raw.events || [], log: new ReplayLog(raw.log) };
}
