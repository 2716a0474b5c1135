// Browser test of `isocurate report` (issue 6): generates the report of the bundled 1GRM model and
// of synthetic shapes, opens each in headless Chromium (Debian's /usr/bin/chromium) through
// playwright-core, and checks what a person would: the page loads offline with no console errors,
// the 3D canvas shows a picture, toggling a feature changes it (and toggling back restores it),
// the table has one row per feature of `isocurate features --json` on the same input, the
// spectrum marks the analysed isovalue where its axis puts it, the contour tree highlights an arc
// crossing it, and clicking a table row or the feature in the view shows its attributes.
//
// Usage: node report_browser_test.mjs   with ISOCURATE_BINARY, ISOCURATE_SAMPLE_DIR,
// ISOCURATE_NODE_MODULES (playwright-core, pngjs), ISOCURATE_WORK_DIR (scratch) in the environment.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const env = (k) => {
  const v = process.env[k];
  if (!v) throw new Error(`${k} is not set`);
  return v;
};
const binary = env('ISOCURATE_BINARY');
const samples = env('ISOCURATE_SAMPLE_DIR');
const modules = env('ISOCURATE_NODE_MODULES');
const work = env('ISOCURATE_WORK_DIR');
const chromiumPath = process.env.ISOCURATE_CHROMIUM || '/usr/bin/chromium';
const require = createRequire(path.join(modules, 'noop.js'));
const { chromium } = require('playwright-core');
const { PNG } = require('pngjs');

let passed = 0, failed = 0;
function check(cond, what) {
  if (cond) {
    passed++;
    console.log(`  ok    ${what}`);
  } else {
    failed++;
    console.log(`  FAIL  ${what}`);
  }
}

function run(args) {
  return execFileSync(binary, args, { encoding: 'utf8', maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'pipe'] });
}

function decode(buf) {
  return PNG.sync.read(buf);
}
// Pixels whose RGB differ by more than `tol` in any channel.
function diffCount(a, b, tol = 8) {
  if (a.width !== b.width || a.height !== b.height) return a.width * a.height;
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4)
    if (Math.abs(a.data[i] - b.data[i]) > tol || Math.abs(a.data[i + 1] - b.data[i + 1]) > tol || Math.abs(a.data[i + 2] - b.data[i + 2]) > tol) n++;
  return n;
}
// Coverage, luminance spread and shading of a picture on the white background: `shades` is the
// luminance range between the 10th and 90th percentiles of the covered pixels (a lit, shaded
// surface spans many levels; a flat or blank fill, antialiased edges aside, spans none).
function imageStats(img) {
  let sum = 0, sum2 = 0;
  const covered = [];
  const n = img.width * img.height;
  for (let i = 0; i < img.data.length; i += 4) {
    const [r, g, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
    const y = 0.299 * r + 0.587 * g + 0.114 * b;
    if (r < 245 || g < 245 || b < 245) covered.push(y);
    sum += y, sum2 += y * y;
  }
  const mean = sum / n;
  covered.sort((a, b) => a - b);
  const q = (f) => (covered.length ? covered[Math.floor(f * (covered.length - 1))] : 0);
  return { nonWhite: covered.length / n, std: Math.sqrt(Math.max(0, sum2 / n - mean * mean)), shades: q(0.9) - q(0.1) };
}
// The center of the largest run of pixels matching `pred` that is surrounded by matching pixels.
function findPixel(img, pred) {
  const at = (x, y) => {
    const i = 4 * (y * img.width + x);
    return pred(img.data[i], img.data[i + 1], img.data[i + 2]);
  };
  const hits = [];
  for (let y = 3; y < img.height - 3; y += 2)
    for (let x = 3; x < img.width - 3; x += 2) {
      let all = true;
      for (let dy = -3; dy <= 3 && all; dy += 3) for (let dx = -3; dx <= 3 && all; dx += 3) all = at(x + dx, y + dy);
      if (all) hits.push([x, y]);
    }
  if (!hits.length) return null;
  const cx = hits.reduce((s, h) => s + h[0], 0) / hits.length, cy = hits.reduce((s, h) => s + h[1], 0) / hits.length;
  hits.sort((a, b) => Math.hypot(a[0] - cx, a[1] - cy) - Math.hypot(b[0] - cx, b[1] - cy));
  return hits[0];
}

const cases = [];
fs.mkdirSync(work, { recursive: true });
{
  const hole = path.join(work, 'through-hole.mrc');
  run(['synth', 'through-hole-block', '-o', hole, '--quiet']);
  cases.push({ name: 'synth through-hole-block', input: hole, args: ['--iso', '0'], clickColor: 'mouth', deterministic: true });
  const ball = path.join(work, 'blind-holes.mrc');
  run(['synth', 'ball-with-blind-holes', '-o', ball, '--quiet']);
  cases.push({ name: 'synth ball-with-blind-holes', input: ball, args: ['--iso', '0'] });
  cases.push({ name: 'model 1GRM', input: path.join(samples, '1GRM.pdb'), args: [] });
}

// Headless, no GPU, no network chatter. WebGL runs on SwiftShader (ANGLE's software Vulkan),
// asked for explicitly: Chromium is retiring its automatic software fallback. Playwright starts
// Chromium with a fresh temporary --user-data-dir of its own (it refuses one in `args`).
const browser = await chromium.launch({
  executablePath: chromiumPath,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});

for (const c of cases) {
  console.log(`\n${c.name}`);
  const out = path.join(work, c.name.replace(/\W+/g, '_') + '.html');
  const t0 = Date.now();
  run(['report', c.input, '-o', out, '--quiet', ...c.args]);
  const tReport = (Date.now() - t0) / 1000;
  const features = JSON.parse(run(['features', c.input, '--json', '--quiet', ...c.args]));
  const size = fs.statSync(out).size;
  console.log(`  report ${(size / 1024).toFixed(0)} KiB, written in ${tReport.toFixed(1)} s; ${features.features.length} features`);
  if (c.deterministic) {
    const again = out.replace(/\.html$/, '.again.html');
    run(['report', c.input, '-o', again, '--quiet', ...c.args]);
    check(fs.readFileSync(out).equals(fs.readFileSync(again)), 'the same run writes the same bytes');
  }

  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, offline: true });
  const page = await context.newPage();
  const errors = [], requests = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  const url = pathToFileURL(out).href;
  page.on('request', (r) => {
    if (r.url() !== url) requests.push(r.url());
  });
  const tLoad = Date.now();
  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 30000 });
  const loadS = (Date.now() - tLoad) / 1000;
  const scriptMs = await page.evaluate(() => window.isocurateReport.loadMs);
  console.log(`  page ready in ${loadS.toFixed(2)} s (script ${scriptMs.toFixed(0)} ms)`);
  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.slice(0, 3).join(' | ') : ''}`);
  check(requests.length === 0, `nothing fetched at view time${requests.length ? ': ' + requests.slice(0, 3).join(' ') : ''}`);

  // The table: one row per feature of the JSON report, in rank order, noise marked.
  const rows = await page.$$eval('#feature-table tr.feature-row', (trs) =>
    trs.map((tr) => ({ id: Number(tr.dataset.featureId), noise: tr.classList.contains('noise'), status: tr.querySelector('td.status').textContent, text: tr.textContent })));
  check(rows.length === features.features.length, `table has ${rows.length} rows for ${features.features.length} features`);
  check(rows.every((r, k) => features.features[k] && r.id === features.features[k].id), 'rows carry the report ids in rank order');
  check(rows.every((r, k) => features.features[k] && r.noise === features.features[k].noise && r.status === (r.noise ? 'noise' : 'significant')),
    'significant and noise rows marked as in the report');
  check(rows.every((r, k) => features.features[k] && r.text.includes(features.features[k].type)), 'rows show the feature types');

  // The 3D view shows a picture.
  const canvas = page.locator('#viewer-canvas');
  const shot = async () => decode(await canvas.screenshot());
  const firstPng = await canvas.screenshot({ path: out.replace(/\.html$/, '.canvas.png') });
  const first = decode(firstPng);
  const st = imageStats(first);
  check(st.nonWhite > 0.05 && st.std > 10 && st.shades > 15,
    `canvas not blank (${(100 * st.nonWhite).toFixed(1)}% covered, luminance sd ${st.std.toFixed(1)}, shaded over ${st.shades.toFixed(0)} levels)`);

  // Spectrum: the analysed isovalue is marked where each panel's axis puts it.
  const iso = features.isovalue;
  const panels = await page.$$eval('svg.spectrum-panel', (ss) =>
    ss.map((s) => {
      const line = s.querySelector('line.chosen-iso');
      return {
        q: s.dataset.quantity, x0: Number(s.dataset.xMin), x1: Number(s.dataset.xMax), left: Number(s.dataset.plotLeft),
        width: Number(s.dataset.plotWidth), lineX: line ? Number(line.getAttribute('x1')) : NaN, lineIso: line ? Number(line.dataset.iso) : NaN,
        series: s.querySelector('path.series').getAttribute('d').split(/[MLHV]/).length,
      };
    }));
  check(panels.length === 5 && panels.every((p) => p.series > 10), `5 spectrum panels with their curves (${panels.map((p) => p.q).join(', ')})`);
  check(panels.every((p) => Math.abs(p.lineIso - iso) <= 1e-9 * Math.max(1, Math.abs(iso)) && p.x0 <= iso && iso <= p.x1 &&
    Math.abs(p.lineX - (p.left + ((iso - p.x0) / (p.x1 - p.x0)) * p.width)) < 0.5), `each panel marks isovalue ${iso} on its axis`);
  const mark = await page.$eval('#spectrum-chosen', (e) => ({ ...e.dataset }));
  check(Number(mark.components) === features.surface.components && Number(mark.genus) === features.surface.genus,
    `spectrum at the isovalue (${mark.components} components, genus ${mark.genus}) = the analysed surface (${features.surface.components}, genus ${features.surface.genus})`);

  // Contour tree: the chosen arc crosses the isovalue line; the tree is readable.
  const tree = await page.$eval('#contour-tree', (s) => {
    const iso = s.querySelector('line.iso-line');
    const ch = [...s.querySelectorAll('line.arc.chosen')].map((l) => [Number(l.getAttribute('y1')), Number(l.getAttribute('y2'))]);
    return { arcs: s.querySelectorAll('line.arc').length, crossing: s.querySelectorAll('line.arc.crossing').length, isoY: Number(iso.getAttribute('y1')), chosen: ch };
  });
  check(tree.arcs >= 1 && tree.arcs <= 160, `contour tree drawn with ${tree.arcs} arcs (at most 160)`);
  check(tree.chosen.length === 1 && tree.chosen[0][0] <= tree.isoY && tree.isoY <= tree.chosen[0][1],
    'the chosen component\'s arc is highlighted and spans the isovalue line');
  check(tree.crossing >= 1 && tree.crossing <= features.surface.components, `${tree.crossing} drawn arc(s) cross the isovalue`);

  // Parameters.
  const params = await page.$eval('#parameters', (t) => t.textContent);
  check(params.includes('isovalue') && params.includes(path.basename(c.input)), 'the run\'s parameters are shown');

  // Clicking a table row shows its attributes; "Look at it" turns the view to it.
  const sigIndex = features.features.findIndex((f) => !f.noise && f.mouths.length > 0);
  const target = sigIndex >= 0 ? sigIndex : features.features.findIndex((f) => !f.noise);
  if (target >= 0) {
    const f = features.features[target];
    await page.click(`#feature-table tr.feature-row[data-feature-id="${f.id}"] td:nth-child(2)`);
    const det = await page.$eval('#details', (d) => ({ id: d.dataset.featureId, text: d.textContent,
      volume: [...d.querySelectorAll('tr')].find((tr) => tr.firstChild.textContent === 'volume Å³')?.lastChild.textContent }));
    check(Number(det.id) === f.id && det.text.includes(`Feature ${f.id}`), `clicking row ${f.id} shows feature ${det.id}'s attributes`);
    check(Math.abs(Number(det.volume) - f.volume) <= 1e-3 * Math.max(1, f.volume), `its volume ${det.volume} = report's ${f.volume.toFixed(2)}`);
    await page.click('#focus');
    const before = await shot();
    const box = page.locator(`input.toggle[data-feature-id="${f.id}"]`);
    await box.click();
    const off = await shot();
    const changed = diffCount(before, off);
    check(changed > 0.002 * before.width * before.height, `toggling feature ${f.id} changes ${changed} pixels`);
    await box.click();
    const on = await shot();
    check(diffCount(before, on, 2) === 0, 'toggling it back restores the picture');

    if (c.clickColor === 'mouth') {
      // Look at the tunnel, click the background (nothing selected), then click its red mouth in
      // the picture: the picked feature's attributes appear.
      const tunnel = features.features.find((g) => g.type === 'tunnel' && !g.noise);
      check(tunnel !== undefined, 'the shape has a significant tunnel');
      if (tunnel) {
        await page.click(`#feature-table tr.feature-row[data-feature-id="${tunnel.id}"] td:nth-child(2)`);
        await page.click('#focus');
        const bb = await canvas.boundingBox();
        await page.mouse.click(bb.x + 3, bb.y + 3);
        const cleared = await page.$eval('#details', (d) => d.dataset.featureId);
        check(cleared === undefined, 'clicking the background clears the selection');
        const img = await shot();
        const red = findPixel(img, (r, g, b) => r > 140 && g < 90 && b < 90);
        check(red !== null, 'the tunnel mouth is visible (red) in the view');
        if (red) {
          const scale = bb.width / img.width;
          await page.mouse.click(bb.x + red[0] * scale, bb.y + red[1] * scale);
          const picked = await page.$eval('#details', (d) => d.dataset.featureId);
          check(Number(picked) === tunnel.id, `clicking the red mouth selects tunnel ${tunnel.id} (got ${picked})`);
        }
      }
    }
  } else {
    check(false, 'the input has a significant feature to click');
  }
  await page.screenshot({ path: out.replace(/\.html$/, '.png'), fullPage: false });
  check(errors.length === 0, `still no console errors after interaction${errors.length ? ': ' + errors.slice(0, 3).join(' | ') : ''}`);
  await context.close();
}
await browser.close();
console.log(`\n${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
