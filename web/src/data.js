// Reading the report's embedded data: the JSON block written by the C++ writer
// (src/output/html_report.cpp, schema "isocurate-report") and its base64 typed arrays.

export function readReportData(doc) {
  const node = doc.getElementById('isocurate-data');
  if (!node) throw new Error('isocurate report: no embedded data block');
  const data = JSON.parse(node.textContent);
  if (data.schema !== 'isocurate-report') throw new Error('isocurate report: unknown data schema ' + data.schema);
  return data;
}

function bytes(b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out;
}

// Little-endian arrays, as the writer stores them.
export function float32(b64) {
  const b = bytes(b64);
  return new Float32Array(b.buffer, 0, b.length / 4);
}
export function uint32(b64) {
  const b = bytes(b64);
  return new Uint32Array(b.buffer, 0, b.length / 4);
}
export function int32(b64) {
  const b = bytes(b64);
  return new Int32Array(b.buffer, 0, b.length / 4);
}

export function rgbCss(c) {
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
}

// Number formatting shared by the table, the panels and the plots.
export function fmt(x, digits = 3) {
  if (x === null || x === undefined) return '–';
  if (typeof x !== 'number') return String(x);
  if (!Number.isFinite(x)) return String(x);
  if (Number.isInteger(x)) return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a >= 1e6 || a < 1e-3)) return x.toExponential(digits - 1);
  return x.toPrecision(digits + (a >= 100 ? Math.floor(Math.log10(a)) - 1 : 0));
}

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) if (c !== null && c !== undefined) e.append(c);
  return e;
}

const SVG = 'http://www.w3.org/2000/svg';
export function svg(tag, attrs = {}) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}

// "Nice" axis ticks over [lo, hi].
export function ticks(lo, hi, count = 5) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) || 10 * mag;
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return out;
}
