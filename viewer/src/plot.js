// The plot panel: the chosen columns of the series over time, one strip per
// column (each with its own y axis, labelled with its name and unit) above a
// shared time axis, and a vertical cursor at the player's time.

const COLOURS = ['#1f6fd1', '#d1451f', '#2a9d4b', '#8a3fc4', '#c48a12'];
const FONT = '12px system-ui, sans-serif';
const MARGIN = { left: 64, right: 16, top: 8, bottom: 30 };
const STRIP_GAP = 14; // between strips, so that their tick labels stay apart

/// A short decimal for an axis tick or the cursor's value.
function formatNumber(v) {
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e5 || a < 1e-3)) return v.toExponential(2);
  return Number(v.toPrecision(4)).toString();
}

/// About \p count round tick values covering [lo, hi].
function ticks(lo, hi, count) {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const raw = span / count;
  const magnitude = 10 ** Math.floor(Math.log10(raw));
  const step =
    [1, 2, 5, 10].map((m) => m * magnitude).find((s) => s >= raw) ?? raw;
  const result = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
    result.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return result;
}

/// [lo, hi] of the finite values, widened a little (and made non-empty).
function range(values) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) {
    if (!Number.isFinite(v)) continue;
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  if (lo > hi) return [-1, 1];
  if (lo === hi) return [lo - 1, hi + 1];
  const pad = (hi - lo) * 0.05;
  return [lo - pad, hi + pad];
}

/// The value of \p values at time \p t, linear between records (times are
/// sorted: a binary search for the first at or after t).
function valueAt(times, values, t) {
  if (times.length === 0) return NaN;
  let lo = 0;
  let hi = times.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (times[mid] < t) lo = mid + 1;
    else hi = mid;
  }
  if (lo === times.length) return values[lo - 1];
  if (lo === 0) return values[0];
  const f = (t - times[lo - 1]) / (times[lo] - times[lo - 1] || 1);
  return values[lo - 1] + f * (values[lo] - values[lo - 1]);
}

export function columnLabel(column) {
  return column.unit ? `${column.name} [${column.unit}]` : column.name;
}

export class Plot {
  /// \p series is data.js's readSeries() result; \p chosen the names of the
  /// columns shown at first.
  constructor(canvas, series, chosen) {
    this.canvas = canvas;
    this.series = series;
    this.chosen = new Set(chosen);
    this.time = 0;
    // The curves are drawn once per size or choice into this canvas; a
    // frame only copies it and draws the cursor.
    this.curves = document.createElement('canvas');
    new ResizeObserver(() => this.redraw()).observe(canvas);
  }

  setChosen(name, shown) {
    if (shown) this.chosen.add(name);
    else this.chosen.delete(name);
    this.redraw();
  }

  setTime(t) {
    this.time = t;
    this.draw();
  }

  /// The chosen columns, in the series' order.
  shownColumns() {
    return this.series.columns.filter((c) => this.chosen.has(c.name));
  }

  timeRange() {
    const { times } = this.series;
    const first = times.length ? times[0] : 0;
    const last = times.length ? times[times.length - 1] : 1;
    return last > first ? [first, last] : [first, first + 1];
  }

  /// The x pixel of time \p t.
  xOf(t) {
    const [t0, t1] = this.timeRange();
    const width = this.width - MARGIN.left - MARGIN.right;
    return MARGIN.left + ((t - t0) / (t1 - t0)) * width;
  }

  strips() {
    const shown = this.shownColumns();
    const height =
      (this.height - MARGIN.top - MARGIN.bottom -
        STRIP_GAP * (shown.length - 1)) /
      shown.length;
    return shown.map((column, i) => ({
      column,
      colour: COLOURS[this.series.columns.indexOf(column) % COLOURS.length],
      top: MARGIN.top + i * (height + STRIP_GAP),
      height,
      range: range(column.values),
    }));
  }

  redraw() {
    const ratio = window.devicePixelRatio || 1;
    this.width = this.canvas.clientWidth;
    this.height = this.canvas.clientHeight;
    for (const c of [this.canvas, this.curves]) {
      c.width = Math.max(1, Math.round(this.width * ratio));
      c.height = Math.max(1, Math.round(this.height * ratio));
    }
    const g = this.curves.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, this.width, this.height);
    g.font = FONT;
    const strips = this.strips();
    if (strips.length === 0) {
      g.fillStyle = '#6b7280';
      g.fillText('Choose a column to plot.', MARGIN.left, MARGIN.top + 16);
    }
    for (const strip of strips) this.drawStrip(g, strip);
    if (strips.length > 0) this.drawTimeAxis(g);
    this.draw();
  }

  drawStrip(g, { column, colour, top, height, range: [lo, hi] }) {
    const yOf = (v) => top + height - ((v - lo) / (hi - lo)) * height;
    const right = this.width - MARGIN.right;
    g.strokeStyle = '#c9ced8';
    g.lineWidth = 1;
    g.strokeRect(MARGIN.left, top, right - MARGIN.left, height);

    // The y axis: ticks, and the column's name and unit along it.
    g.fillStyle = '#4b5363';
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const v of ticks(lo, hi, Math.max(2, Math.floor(height / 30)))) {
      const y = yOf(v);
      g.fillText(formatNumber(v), MARGIN.left - 6, y);
      g.beginPath();
      g.moveTo(MARGIN.left - 3, y);
      g.lineTo(MARGIN.left, y);
      g.stroke();
    }
    g.save();
    g.translate(12, top + height / 2);
    g.rotate(-Math.PI / 2);
    g.textAlign = 'center';
    g.fillStyle = colour;
    g.fillText(columnLabel(column), 0, 0);
    g.restore();

    // The curve, broken where a value is not finite.
    const { times } = this.series;
    g.save();
    g.beginPath();
    g.rect(MARGIN.left, top, right - MARGIN.left, height);
    g.clip();
    g.strokeStyle = colour;
    g.lineWidth = 1.5;
    g.beginPath();
    let drawing = false;
    for (let i = 0; i < times.length; ++i) {
      const v = column.values[i];
      if (!Number.isFinite(v)) {
        drawing = false;
        continue;
      }
      const x = this.xOf(times[i]);
      if (drawing) g.lineTo(x, yOf(v));
      else g.moveTo(x, yOf(v));
      drawing = true;
    }
    g.stroke();
    g.restore();
  }

  drawTimeAxis(g) {
    const bottom = this.height - MARGIN.bottom;
    const [t0, t1] = this.timeRange();
    g.fillStyle = '#4b5363';
    g.strokeStyle = '#c9ced8';
    g.textAlign = 'center';
    g.textBaseline = 'top';
    const width = this.width - MARGIN.left - MARGIN.right;
    for (const t of ticks(t0, t1, Math.max(2, Math.floor(width / 80)))) {
      const x = this.xOf(t);
      g.fillText(formatNumber(t), x, bottom + 4);
      g.beginPath();
      g.moveTo(x, bottom);
      g.lineTo(x, bottom + 3);
      g.stroke();
    }
    g.textAlign = 'right';
    g.fillText('t [s]', this.width - MARGIN.right, bottom + 16);
  }

  /// The curves, then the cursor at the current time with each shown
  /// column's value there.
  draw() {
    if (!this.width) return;
    const g = this.canvas.getContext('2d');
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.drawImage(this.curves, 0, 0);
    const ratio = window.devicePixelRatio || 1;
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    const strips = this.strips();
    if (strips.length === 0) return;
    const x = this.xOf(this.time);
    g.strokeStyle = '#111827';
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(x, MARGIN.top);
    g.lineTo(x, this.height - MARGIN.bottom);
    g.stroke();
    g.font = FONT;
    g.textBaseline = 'top';
    const leftOfCursor = x > this.width / 2;
    g.textAlign = leftOfCursor ? 'right' : 'left';
    for (const { column, colour, top } of strips) {
      const v = valueAt(this.series.times, column.values, this.time);
      g.fillStyle = colour;
      g.fillText(
        `${column.name} = ${formatNumber(v)}`,
        x + (leftOfCursor ? -4 : 4),
        top + 4,
      );
    }
  }
}
