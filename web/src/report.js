// isocurate interactive report: the page script. Everything it shows comes from the JSON block
// the C++ writer embeds (schema "isocurate-report"); nothing is fetched.
import { el, fmt, readReportData, rgbCss } from './data.js';
import { spectrumSection } from './spectrum.js';
import { treeSection } from './tree.js';
import { Viewer } from './viewer.js';

const COLUMNS = [
  ['volume', 'volume Å³'],
  ['wall_area', 'wall Å²'],
  ['mouth_area', 'mouth Å²'],
  ['opening_radius', 'opening r Å'],
  ['bottleneck_radius', 'bottleneck r Å'],
  ['inscribed_radius', 'inscribed r Å'],
  ['depth', 'depth Å'],
  ['length', 'length Å'],
  ['importance', 'importance'],
];

function wallCss(colors, type) {
  return rgbCss(type === 'tunnel' ? colors.tunnel_wall : type === 'pocket' ? colors.pocket_wall : colors.void_wall);
}

function summary(data) {
  const fr = data.features;
  const s = fr.surface;
  const significant = fr.features.filter((f) => !f.noise).length;
  const byType = (t) => fr.features.filter((f) => !f.noise && f.type === t).length;
  const ck = fr.topology_check;
  return el(
    'div',
    { class: 'summary', id: 'summary' },
    el('div', { text: `isovalue ${fmt(fr.isovalue, 6)} (${data.parameters.isovalue_source || ''})` }),
    el('div', {
      text: `surface Σ_P: ${s.components} component(s), genus ${s.genus}, area ${fmt(s.area, 5)} Å², volume ${fmt(s.volume, 5)} Å³, ` +
        `${s.triangles} triangles${s.closed_manifold ? ', closed 2-manifold' : ', NOT a closed 2-manifold'}`,
    }),
    el('div', {
      text: `${fr.features.length} features, ${significant} significant (${byType('tunnel')} tunnels, ${byType('pocket')} pockets, ` +
        `${byType('void')} voids), ${fr.features.length - significant} noise; ranked by ${fr.importance}`,
    }),
    el('div', {
      class: ck.ok ? '' : 'warn',
      text: `topology check: genus ${ck.genus} = tunnels ${ck.tunnel_term} + chamber-less ${ck.chamberless} + leftover ${ck.leftover}; ` +
        `voids ${ck.void_features}, enclosed cavities ${ck.enclosed_cavities} (${ck.significant_cavities} significant)${ck.ok ? '' : ' — MISMATCH'}`,
    }),
    data.features.sampling.ok ? null : el('div', { class: 'warn', text: `sampling: ${data.features.sampling.failure}` }),
  );
}

function detailsOf(data, k) {
  const f = data.features.features[k];
  const rows = [
    ['type', f.type],
    ['status', f.noise ? 'noise (would be filled by curation)' : 'significant'],
    ['mouths', f.mouths.length],
    ...COLUMNS.filter(([key]) => key !== 'bottleneck_radius' || f.type === 'tunnel').map(([key, label]) => [label, fmt(f[key], 4)]),
    ['centroid Å', f.centroid.map((c) => fmt(c, 4)).join(', ')],
    ['axis', f.axis.map((c) => fmt(c, 3)).join(', ')],
    ['maxima / saddles', `${f.maxima} / ${f.saddles}`],
    ['region cells', f.cells],
    ['wall triangles', `${f.wall_triangles} in ${f.wall_components} piece(s)${f.bridging ? ' (bridging: curation leaves it)' : ''}`],
  ];
  if (f.vdw_bottleneck_radius !== undefined) rows.push(['vdW bottleneck r Å (HOLE-style)', fmt(f.vdw_bottleneck_radius, 4)]);
  const table = el('table', { class: 'kv' });
  for (const [k2, v] of rows) table.append(el('tr', {}, el('th', { text: k2 }), el('td', { text: String(v) })));
  const box = el('div', {}, el('h3', { text: `Feature ${f.id}: ${f.type}` }), table);
  if (f.mouths.length) {
    const mt = el('table', { class: 'mouths' });
    mt.append(el('tr', {}, ...['mouth', 'area Å²', 'opening r Å', 'saddles', 'centroid Å'].map((t) => el('th', { text: t }))));
    f.mouths.forEach((m, i) =>
      mt.append(el('tr', {}, ...[i + 1, fmt(m.area, 4), fmt(m.opening_radius, 4), m.saddles, m.centroid.map((c) => fmt(c, 4)).join(', ')].map((t) => el('td', { text: String(t) })))),
    );
    box.append(mt);
  }
  if (f.lining && f.lining.residues.length) {
    const res = f.lining.residues.map((r) => `${r.name}${r.chain}${r.number}`);
    box.append(el('p', { class: 'lining', text: `lining residues (${res.length}): ${res.join(' ')}` }));
  }
  return box;
}

function featureTable(data, onSelect, onToggle) {
  const fr = data.features;
  const head = el('tr', {}, el('th', { text: 'show' }), el('th', { text: 'id' }), el('th', { text: 'type' }), el('th', { text: 'status' }),
    el('th', { text: 'mouths' }), ...COLUMNS.map(([, label]) => el('th', { text: label })));
  const body = el('tbody');
  fr.features.forEach((f, k) => {
    const box = el('input', { type: 'checkbox', class: 'toggle', 'data-feature-id': f.id, 'aria-label': `show feature ${f.id}` });
    box.checked = !f.noise;
    box.addEventListener('click', (e) => e.stopPropagation());
    box.addEventListener('change', () => onToggle(k, box.checked));
    const swatch = el('span', { class: 'swatch' });
    swatch.style.background = wallCss(data.colors, f.type);
    const tr = el('tr', { class: 'feature-row ' + (f.noise ? 'noise' : 'significant'), 'data-feature-id': f.id, 'data-index': k },
      el('td', {}, box), el('td', { text: String(f.id) }), el('td', {}, swatch, f.type),
      el('td', { class: 'status', text: f.noise ? 'noise' : 'significant' }), el('td', { text: String(f.mouths.length) }),
      ...COLUMNS.map(([key]) => el('td', { class: 'num', text: key === 'bottleneck_radius' && f.type !== 'tunnel' ? '–' : fmt(f[key], 4) })));
    tr.addEventListener('click', () => onSelect(k, true));
    body.append(tr);
  });
  const table = el('table', { id: 'feature-table' }, el('thead', {}, head), body);
  const cl = fr.chamberless_tunnels.length
    ? el('p', { class: 'note', text: `chamber-less tunnels (no region of their own): ${fr.chamberless_tunnels.map((c) => `bottleneck ${fmt(c.bottleneck_radius, 3)} Å`).join('; ')}` })
    : null;
  return el('section', { id: 'features' }, el('h2', { text: 'Features (ranked)' }),
    el('p', { class: 'note', text: 'Click a row (or the feature in the view) for its attributes; the box toggles its colors and mouths in the view. Noise features are what curation fills.' }),
    el('div', { class: 'table-wrap' }, table), cl);
}

function flatten(obj, prefix, out) {
  for (const [k, v] of Object.entries(obj)) {
    const key = prefix ? `${prefix}.${k}` : k;
    if (v && typeof v === 'object' && !Array.isArray(v)) flatten(v, key, out);
    else out.push([key, Array.isArray(v) ? v.join(', ') : v === null ? '–' : String(v)]);
  }
  return out;
}

function parametersSection(data) {
  const table = el('table', { class: 'kv', id: 'parameters' });
  for (const [k, v] of flatten(data.parameters, '', [])) table.append(el('tr', {}, el('th', { text: k }), el('td', { text: v })));
  const fr = data.features;
  const cp = fr.critical_points;
  const sm = fr.sampling;
  const facts = el('table', { class: 'kv' });
  for (const [k, v] of [
    ['samples', `${sm.samples} (${sm.isosurface_vertices} isosurface vertices, ${sm.inserted_points} inserted in ${sm.rounds} rounds)`],
    ['regularized', sm.regularized ? `yes (${sm.regularized})` : 'no'],
    ['maxima of h_P', `${cp.maxima.interior} interior, ${cp.maxima.exterior} exterior`],
    ['index-2 saddles', `${cp.index2_saddles.interior} interior, ${cp.index2_saddles.exterior} exterior, ${cp.index2_saddles.straddling} straddling`],
    ['display mesh', `${data.mesh.vertices} vertices, ${data.mesh.triangles} triangles, ${data.mesh.mouth_triangles} mouth triangles`],
  ])
    facts.append(el('tr', {}, el('th', { text: k }), el('td', { text: v })));
  return el('section', { id: 'run' }, el('h2', { text: 'Run' }), el('div', { class: 'two' }, table, facts));
}

function legend(colors) {
  const item = (c, t) => {
    const s = el('span', { class: 'swatch' });
    s.style.background = rgbCss(c);
    return el('span', { class: 'legend-item' }, s, t);
  };
  return el('div', { class: 'legend' }, item(colors.tunnel_wall, 'tunnel wall'), item(colors.tunnel_mouth, 'tunnel mouth'),
    item(colors.pocket_wall, 'pocket wall'), item(colors.pocket_mouth, 'pocket mouth'), item(colors.void_wall, 'void wall'),
    item(colors.rest, 'rest of the surface'));
}

function main() {
  const t0 = performance.now();
  const data = readReportData(document);
  const app = document.getElementById('app');
  const details = el('div', { id: 'details', class: 'details' }, el('p', { class: 'note', text: 'Click a feature in the view or in the table.' }));
  const viewBox = el('div', { class: 'viewer', id: 'viewer' });
  const toolbar = el('div', { class: 'toolbar' });
  app.append(
    el('header', {}, el('h1', { text: data.title }), summary(data)),
    el('div', { class: 'top' }, el('div', { class: 'view-col' }, viewBox, toolbar, legend(data.colors)), el('aside', {}, el('h2', { text: 'Selected' }), details)),
  );

  let viewer = null;
  const rows = () => [...document.querySelectorAll('#feature-table tr.feature-row')];
  const select = (k, fromTable) => {
    for (const r of rows()) r.classList.toggle('selected', Number(r.dataset.index) === k);
    details.replaceChildren();
    if (k >= 0) {
      details.dataset.featureId = String(data.features.features[k].id);
      details.append(detailsOf(data, k));
      const focus = el('button', { type: 'button', id: 'focus', text: 'Look at it' });
      focus.addEventListener('click', () => viewer && viewer.focus(k));
      details.append(focus);
      if (!fromTable) {
        const row = rows().find((r) => Number(r.dataset.index) === k);
        if (row) row.scrollIntoView({ block: 'nearest' });
      }
    } else {
      delete details.dataset.featureId;
      details.append(el('p', { class: 'note', text: k === -1 ? 'The rest of the surface (no feature).' : 'Nothing there.' }));
    }
    if (viewer) viewer.select(k);
  };
  const toggle = (k, on) => viewer && viewer.setEnabled(k, on);

  app.append(featureTable(data, select, toggle), spectrumSection(data.spectrum), treeSection(data.contour_tree), parametersSection(data));
  app.append(el('footer', { text: `isocurate ${data.version_string || ''} — report schema ${data.schema} v${data.version}` }));

  try {
    viewer = new Viewer(viewBox, data, (k) => select(k, false));
  } catch (e) {
    viewBox.append(el('p', { class: 'warn', text: `The 3D view needs WebGL: ${e.message}` }));
    throw e;
  }
  const reset = el('button', { type: 'button', id: 'reset-view', text: 'Reset view' });
  reset.addEventListener('click', () => viewer.resetView());
  const mouths = el('input', { type: 'checkbox', id: 'show-mouths' });
  mouths.checked = true;
  mouths.addEventListener('change', () => viewer.setShowMouths(mouths.checked));
  const opacity = el('input', { type: 'range', id: 'opacity', min: '0.1', max: '1', step: '0.05', value: '1' });
  opacity.addEventListener('input', () => viewer.setOpacity(Number(opacity.value)));
  toolbar.append(reset, el('label', {}, mouths, ' mouths'), el('label', {}, ' surface opacity ', opacity),
    el('span', { class: 'note', text: ' drag to rotate, wheel to zoom, right-drag to pan' }));

  window.isocurateReport = { viewer, data, loadMs: performance.now() - t0 };
  document.body.dataset.ready = '1';
}

main();
