// The topology spectrum against the isovalue (one small plot per quantity, sharing the x axis),
// with the analysed isovalue marked. Rows come from the topology stage's topologySpectrum.
import { el, fmt, svg, ticks } from './data.js';

const QUANTITIES = [
  { key: 'components', label: 'components', unit: '' },
  { key: 'genus', label: 'genus', unit: '' },
  { key: 'voids', label: 'voids (cavities)', unit: '' },
  { key: 'area', label: 'area', unit: 'Å²' },
  { key: 'volume', label: 'volume', unit: 'Å³' },
];

const W = 640, H = 112, LEFT = 64, RIGHT = 14, TOP = 10, BOTTOM = 22;

export function spectrumSection(spectrum) {
  const rows = [...spectrum.rows].sort((a, b) => a.isovalue - b.isovalue);
  const chosen = spectrum.chosen;
  const xMin = Math.min(rows[0].isovalue, chosen.isovalue);
  const xMax = Math.max(rows[rows.length - 1].isovalue, chosen.isovalue);
  const pw = W - LEFT - RIGHT, ph = H - TOP - BOTTOM;
  const xs = (v) => LEFT + ((v - xMin) / (xMax - xMin || 1)) * pw;

  const readout = el('div', { class: 'spectrum-readout', id: 'spectrum-readout' });
  const showRow = (r, what) => {
    readout.textContent =
      `${what} isovalue ${fmt(r.isovalue, 5)}: ${r.components} components, ${r.solids} solids, genus ${r.genus}, ` +
      `${r.voids} voids, area ${fmt(r.area, 4)} Å², volume ${fmt(r.volume, 4)} Å³`;
  };
  const chosenText = el('div', { class: 'spectrum-chosen', id: 'spectrum-chosen' });
  chosenText.textContent =
    `analysed isovalue ${fmt(chosen.isovalue, 6)}: ${chosen.components} components, genus ${chosen.genus}, ` +
    `${chosen.voids} voids, area ${fmt(chosen.area, 5)} Å², volume ${fmt(chosen.volume, 5)} Å³` +
    (chosen.largest ? `; largest contour: arc ${chosen.largest.arc}, genus ${chosen.largest.genus}` : '');
  chosenText.dataset.iso = String(chosen.isovalue);
  chosenText.dataset.components = String(chosen.components);
  chosenText.dataset.genus = String(chosen.genus);
  chosenText.dataset.voids = String(chosen.voids);

  const box = el('div', { class: 'spectrum-plots' });
  for (const q of QUANTITIES) {
    const values = rows.map((r) => r[q.key]);
    const yMin = Math.min(0, ...values, chosen[q.key]);
    const yMax = Math.max(...values, chosen[q.key], yMin + 1);
    const ys = (v) => TOP + ph - ((v - yMin) / (yMax - yMin)) * ph;
    const s = svg('svg', {
      class: 'spectrum-panel',
      viewBox: `0 0 ${W} ${H}`,
      'data-quantity': q.key,
      'data-x-min': xMin,
      'data-x-max': xMax,
      'data-plot-left': LEFT,
      'data-plot-width': pw,
      role: 'img',
      'aria-label': `${q.label} against the isovalue`,
    });
    s.append(svg('rect', { x: LEFT, y: TOP, width: pw, height: ph, class: 'plot-bg' }));
    for (const t of ticks(yMin, yMax, 3)) {
      s.append(svg('line', { x1: LEFT, x2: LEFT + pw, y1: ys(t), y2: ys(t), class: 'grid' }));
      const lab = svg('text', { x: LEFT - 6, y: ys(t) + 4, class: 'tick', 'text-anchor': 'end' });
      lab.textContent = fmt(t, 3);
      s.append(lab);
    }
    for (const t of ticks(xMin, xMax, 8)) {
      s.append(svg('line', { x1: xs(t), x2: xs(t), y1: TOP + ph, y2: TOP + ph + 4, class: 'axis' }));
      const lab = svg('text', { x: xs(t), y: H - 6, class: 'tick', 'text-anchor': 'middle' });
      lab.textContent = fmt(t, 3);
      s.append(lab);
    }
    const name = svg('text', { x: LEFT + 6, y: TOP + 13, class: 'quantity' });
    name.textContent = q.label + (q.unit ? ` (${q.unit})` : '');
    s.append(name);
    // Counts change at critical values: draw them as steps between samples; area and volume as lines.
    const integer = q.unit === '';
    let d = '';
    rows.forEach((r, i) => {
      const x = xs(r.isovalue), y = ys(r[q.key]);
      if (i === 0) d += `M${x.toFixed(2)},${y.toFixed(2)}`;
      else if (integer) d += `H${x.toFixed(2)}V${y.toFixed(2)}`;
      else d += `L${x.toFixed(2)},${y.toFixed(2)}`;
    });
    s.append(svg('path', { d, class: 'series' }));
    const cx = xs(chosen.isovalue);
    s.append(svg('line', { x1: cx, x2: cx, y1: TOP, y2: TOP + ph, class: 'chosen-iso', 'data-iso': chosen.isovalue }));
    s.append(svg('circle', { cx, cy: ys(chosen[q.key]), r: 3.5, class: 'chosen-dot' }));
    const guide = svg('line', { x1: 0, x2: 0, y1: TOP, y2: TOP + ph, class: 'guide', visibility: 'hidden' });
    s.append(guide);
    s.addEventListener('mousemove', (e) => {
      const m = s.getScreenCTM();
      if (!m) return;
      const x = (e.clientX - m.e) / m.a;
      const v = xMin + ((x - LEFT) / pw) * (xMax - xMin);
      let best = rows[0];
      for (const r of rows) if (Math.abs(r.isovalue - v) < Math.abs(best.isovalue - v)) best = r;
      guide.setAttribute('x1', xs(best.isovalue));
      guide.setAttribute('x2', xs(best.isovalue));
      guide.setAttribute('visibility', 'visible');
      showRow(best, 'at');
    });
    s.addEventListener('mouseleave', () => guide.setAttribute('visibility', 'hidden'));
    box.append(s);
  }
  showRow(chosen, 'analysed');
  const note = el('p', {
    class: 'note',
    text:
      `${rows.length} isovalues evenly spaced over the data range [${fmt(spectrum.min, 4)}, ${fmt(spectrum.max, 4)}] ` +
      `and the analysed one (red line); level sets are {f ≥ isovalue}. Counts from the contour tree, area and volume ` +
      `from one sweep over the tetrahedra (no surface extraction).`,
  });
  return el('section', { id: 'spectrum' }, el('h2', { text: 'Topology spectrum' }), chosenText, box, readout, note);
}
