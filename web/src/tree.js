// The contour tree, simplified by persistence so it stays readable: nodes at the height of their
// value, leaves spread in depth-first order from the Outside root; the arcs crossing the analysed
// isovalue drawn orange and the arc of the chosen (largest) contour red.
import { el, fmt, svg, ticks } from './data.js';

const W = 640, H = 430, LEFT = 64, RIGHT = 16, TOP = 14, BOTTOM = 18;

function layout(tree) {
  const n = tree.nodes.length;
  const adj = Array.from({ length: n }, () => []);
  tree.arcs.forEach((a, i) => {
    adj[a.upper].push([a.lower, i]);
    adj[a.lower].push([a.upper, i]);
  });
  let root = tree.nodes.findIndex((v) => v.kind === 'outside');
  if (root < 0) root = n - 1;
  // Subtree leaf counts (iterative post-order), then leaf order with the heavier subtrees first.
  const parent = new Int32Array(n).fill(-1);
  const order = [];
  const seen = new Uint8Array(n);
  const stack = [root];
  seen[root] = 1;
  while (stack.length) {
    const v = stack.pop();
    order.push(v);
    for (const [w] of adj[v]) if (!seen[w]) (seen[w] = 1), (parent[w] = v), stack.push(w);
  }
  const leaves = new Float64Array(n);
  for (let i = order.length - 1; i >= 0; --i) {
    const v = order[i];
    if (leaves[v] === 0) leaves[v] = 1;
    if (parent[v] >= 0) leaves[parent[v]] += leaves[v];
  }
  const x = new Float64Array(n);
  let next = 0;
  const place = (v) => {
    const kids = adj[v].map(([w]) => w).filter((w) => w !== parent[v]);
    kids.sort((a, b) => leaves[b] - leaves[a] || tree.nodes[b].value - tree.nodes[a].value);
    if (!kids.length) return (x[v] = next++);
    const xs = [];
    for (const w of kids) xs.push(place(w));
    return (x[v] = (Math.min(...xs) + Math.max(...xs)) / 2);
  };
  // Depth of a contour tree after simplification is small; recursion is fine, but guard anyway.
  if (n > 20000) throw new Error('contour tree too large to draw');
  place(root);
  return { x, slots: Math.max(1, next), root };
}

export function treeSection(tree, onArc) {
  const { x, slots } = layout(tree);
  const lo = tree.min - 0.04 * (tree.max - tree.min || 1);
  const hi = tree.max;
  const pw = W - LEFT - RIGHT, ph = H - TOP - BOTTOM;
  const xs = (i) => LEFT + ((i + 0.5) / slots) * pw;
  const ys = (v) => TOP + ((hi - Math.max(v, lo)) / (hi - lo || 1)) * ph;

  const s = svg('svg', {
    id: 'contour-tree',
    viewBox: `0 0 ${W} ${H}`,
    'data-y-min': lo,
    'data-y-max': hi,
    role: 'img',
    'aria-label': 'contour tree, simplified by persistence',
  });
  for (const t of ticks(tree.min, tree.max, 6)) {
    s.append(svg('line', { x1: LEFT, x2: LEFT + pw, y1: ys(t), y2: ys(t), class: 'grid' }));
    const lab = svg('text', { x: LEFT - 6, y: ys(t) + 4, class: 'tick', 'text-anchor': 'end' });
    lab.textContent = fmt(t, 3);
    s.append(lab);
  }
  const axisName = svg('text', { x: 12, y: TOP + ph / 2, class: 'quantity', transform: `rotate(-90 12 ${TOP + ph / 2})`, 'text-anchor': 'middle' });
  axisName.textContent = 'value';
  s.append(axisName);
  const iy = ys(tree.isovalue);
  s.append(svg('line', { x1: LEFT, x2: LEFT + pw, y1: iy, y2: iy, class: 'iso-line', 'data-iso': tree.isovalue }));
  const isoLab = svg('text', { x: LEFT + pw - 2, y: iy - 4, class: 'tick iso-label', 'text-anchor': 'end' });
  isoLab.textContent = `isovalue ${fmt(tree.isovalue, 4)}`;
  s.append(isoLab);

  const caption = el('div', { class: 'tree-caption', id: 'tree-caption' });
  const describe = (a, i) => {
    const u = tree.nodes[a.upper], l = tree.nodes[a.lower];
    caption.textContent =
      `arc ${i}: ${u.kind} at ${fmt(u.value, 5)} → ${l.kind} at ${fmt(l.value, 5)}; ${a.chain} original arc(s), ` +
      `sweeps ${fmt(a.swept_volume, 4)} Å³, genus ${a.genus_min === a.genus_max ? a.genus_min : a.genus_min + '–' + a.genus_max}` +
      (a.crossing ? `; crosses the isovalue (original arc ${a.crossing_arc})` : '') +
      (a.chosen ? ' — the chosen component' : '');
  };
  const arcs = svg('g', { class: 'arcs' });
  tree.arcs.forEach((a, i) => {
    const cls = 'arc' + (a.crossing ? ' crossing' : '') + (a.chosen ? ' chosen' : '');
    const line = svg('line', {
      x1: xs(x[a.upper]), y1: ys(tree.nodes[a.upper].value), x2: xs(x[a.lower]), y2: ys(tree.nodes[a.lower].value),
      class: cls, 'data-arc': i,
    });
    const hit = svg('line', {
      x1: line.getAttribute('x1'), y1: line.getAttribute('y1'), x2: line.getAttribute('x2'), y2: line.getAttribute('y2'),
      class: 'arc-hit', 'data-arc': i,
    });
    const title = svg('title');
    title.textContent = `arc ${i}`;
    hit.append(title);
    hit.addEventListener('click', () => {
      describe(a, i);
      onArc && onArc(a, i);
    });
    arcs.append(line);
    arcs.append(hit);
  });
  // The highlighted arcs on top.
  for (const l of [...arcs.querySelectorAll('line.crossing')]) arcs.append(l);
  for (const l of [...arcs.querySelectorAll('line.chosen')]) arcs.append(l);
  s.append(arcs);
  const nodes = svg('g', { class: 'nodes' });
  tree.nodes.forEach((v, i) => {
    const c = svg(v.kind === 'outside' ? 'rect' : 'circle', { class: `node ${v.kind}`, 'data-node': i });
    const cx = xs(x[i]), cy = ys(v.value);
    if (v.kind === 'outside') {
      c.setAttribute('x', cx - 4), c.setAttribute('y', cy - 4), c.setAttribute('width', 8), c.setAttribute('height', 8);
    } else {
      c.setAttribute('cx', cx), c.setAttribute('cy', cy), c.setAttribute('r', v.kind === 'genus' ? 2 : 2.8);
    }
    const title = svg('title');
    title.textContent = `${v.kind} at ${fmt(v.value, 5)} (${v.position.map((p) => fmt(p, 4)).join(', ')} Å)`;
    c.append(title);
    nodes.append(c);
  });
  s.append(nodes);

  const chosen = tree.arcs.findIndex((a) => a.chosen);
  if (chosen >= 0) describe(tree.arcs[chosen], chosen);
  else caption.textContent = 'No arc of the simplified tree carries the chosen component.';
  const crossing = tree.arcs.filter((a) => a.crossing).length;
  const note = el('p', {
    class: 'note',
    text:
      `${tree.arcs.length} arcs of ${tree.original_arcs} after pruning ${tree.pruned_branches} branches of persistence below ` +
      `${fmt(tree.min_persistence, 4)}${tree.min_persistence_auto ? ' (chosen so the tree stays readable)' : ''}. ` +
      `${crossing} arc(s) cross the analysed isovalue (orange); the largest contour's arc is red. Click an arc for its attributes.`,
  });
  return el('section', { id: 'tree' }, el('h2', { text: 'Contour tree' }), s, caption, note);
}
