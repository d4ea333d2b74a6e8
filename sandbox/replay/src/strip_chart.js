// The strip chart under the 3-D view: task errors (log scale) above, the
// alphas that change below, phases shaded and named, state changes as dashed
// lines, the current time as a cursor; a click or drag seeks.
import { alphaPanel, errorPanel } from './chart_series.js';

const kMargin = { left: 58, right: 12, top: 32, bottom: 18, gap: 22 };

export class StripChart {
  constructor(canvas, legend, log, marks, onSeek) {
    this.canvas = canvas;
    this.log = log;
    this.marks = marks;
    this.panels = [
      { title: 'task error |e| (log)', log: true, ...errorPanel(log) },
      { title: 'alpha (those that change)', log: false, ...alphaPanel(log) },
    ].filter((p) => p.series.length > 0);
    this.background = document.createElement('canvas');
    this.index = 0;
    fillLegend(legend, this.panels);
    const seek = (e) => onSeek(this.timeAtX(e.offsetX * this.scale));
    canvas.addEventListener('pointerdown', (e) => {
      canvas.setPointerCapture(e.pointerId);
      seek(e);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (e.buttons & 1) seek(e);
    });
    new ResizeObserver(() => this.redraw()).observe(canvas);
  }

  get t0() {
    return this.log.startTime;
  }

  get t1() {
    return Math.max(this.log.endTime, this.t0 + 1e-6);
  }

  xAt(t) {
    const w = this.background.width - (kMargin.left + kMargin.right) * this.scale;
    return kMargin.left * this.scale + ((t - this.t0) / (this.t1 - this.t0)) * w;
  }

  timeAtX(x) {
    const w = this.background.width - (kMargin.left + kMargin.right) * this.scale;
    return this.t0 + ((x - kMargin.left * this.scale) / w) * (this.t1 - this.t0);
  }

  /** Panel p's vertical extent [top, bottom] in canvas pixels. */
  panelBox(p) {
    const s = this.scale;
    const inner = this.background.height - (kMargin.top + kMargin.bottom + kMargin.gap * (this.panels.length - 1)) * s;
    const weights = this.panels.map((panel) => (panel.log ? 0.6 : 0.4));
    const total = weights.reduce((a, b) => a + b, 0);
    const heights = weights.map((w) => (w / total) * inner);
    let top = kMargin.top * s;
    for (let k = 0; k < p; ++k) top += heights[k] + kMargin.gap * s;
    return [top, top + heights[p]];
  }

  redraw() {
    this.scale = window.devicePixelRatio || 1;
    this.background.width = this.canvas.width = Math.max(1, Math.round(this.canvas.clientWidth * this.scale));
    this.background.height = this.canvas.height = Math.max(1, Math.round(this.canvas.clientHeight * this.scale));
    const g = this.background.getContext('2d');
    g.clearRect(0, 0, this.background.width, this.background.height);
    this.panels.forEach((panel, p) => drawPanel(g, this, panel, this.panelBox(p)));
    drawMarks(g, this);
    this.setCursor(this.index);
  }

  setCursor(index) {
    this.index = index;
    if (!this.scale) return;
    const g = this.canvas.getContext('2d');
    g.clearRect(0, 0, this.canvas.width, this.canvas.height);
    g.drawImage(this.background, 0, 0);
    const x = this.xAt(this.log.time[index]);
    g.strokeStyle = '#111';
    g.lineWidth = 1.5 * this.scale;
    g.beginPath();
    g.moveTo(x, 0);
    g.lineTo(x, this.canvas.height);
    g.stroke();
  }
}

function fillLegend(legend, panels) {
  legend.textContent = '';
  for (const panel of panels)
    for (const s of panel.series) {
      const item = document.createElement('span');
      item.className = 'legend-item';
      item.innerHTML = `<i style="background:${s.colour}"></i>`;
      item.append(document.createTextNode(s.label));
      legend.append(item);
    }
}

function yOf(panel, [top, bottom], v) {
  const [lo, hi] = panel.range;
  const u = panel.log ? (Math.log10(Math.max(v, 10 ** lo)) - lo) / (hi - lo) : (v - lo) / (hi - lo);
  return bottom - Math.min(Math.max(u, 0), 1) * (bottom - top);
}

function drawAxes(g, chart, panel, box) {
  const s = chart.scale;
  const [top, bottom] = box;
  g.strokeStyle = '#bbb';
  g.fillStyle = '#444';
  g.lineWidth = s;
  g.font = `${11 * s}px sans-serif`;
  g.strokeRect(chart.xAt(chart.t0), top, chart.xAt(chart.t1) - chart.xAt(chart.t0), bottom - top);
  g.fillText(panel.title, kMargin.left * s + 4 * s, top - 5 * s);
  const [lo, hi] = panel.range;
  const ticks = panel.log ? Array.from({ length: hi - lo + 1 }, (_, k) => 10 ** (lo + k)) : [0, 0.5, 1];
  const step = Math.ceil(ticks.length / 5);
  ticks.forEach((v, k) => {
    if (k % step) return;
    const y = yOf(panel, box, v);
    g.fillText(panel.log ? `1e${Math.round(Math.log10(v))}` : String(v), 6 * s, y + 4 * s);
  });
}

function drawPanel(g, chart, panel, box) {
  drawAxes(g, chart, panel, box);
  const time = chart.log.time;
  g.lineWidth = 1.4 * chart.scale;
  for (const s of panel.series) {
    g.strokeStyle = s.colour;
    g.beginPath();
    let pen = false;
    for (let i = 0; i < time.length; ++i) {
      const v = s.values[i];
      if (!Number.isFinite(v)) {
        pen = false;
        continue;
      }
      const x = chart.xAt(time[i]);
      const y = yOf(panel, box, v);
      if (pen) g.lineTo(x, y);
      else g.moveTo(x, y);
      pen = true;
    }
    g.stroke();
  }
}

function drawMarks(g, chart) {
  const s = chart.scale;
  const h = chart.background.height;
  g.font = `${10 * s}px sans-serif`;
  chart.marks.phases.forEach((p, k) => {
    const x0 = chart.xAt(p.start);
    const x1 = chart.xAt(p.end);
    g.fillStyle = k % 2 ? 'rgba(90,120,160,0.10)' : 'rgba(90,120,160,0.03)';
    g.fillRect(x0, 0, x1 - x0, h);
    g.fillStyle = '#345';
    g.fillText(p.name, x0 + 3 * s, 10 * s);
  });
  g.setLineDash([4 * s, 3 * s]);
  g.strokeStyle = '#a05a00';
  g.fillStyle = '#a05a00';
  for (const c of chart.marks.states) {
    const x = chart.xAt(c.time);
    g.beginPath();
    g.moveTo(x, kMargin.top * s);
    g.lineTo(x, h - kMargin.bottom * s);
    g.stroke();
    g.save();
    g.translate(x + 3 * s, h - 4 * s);
    g.fillText(c.name, 0, 0);
    g.restore();
  }
  g.setLineDash([]);
}
