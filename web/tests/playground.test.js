// SPDX-License-Identifier: MIT
// Browser tests of the playground (docs/playground.md): Debian's chromium driven headless by
// playwright-core, the page served on 127.0.0.1 by python3 -m http.server. Curves are read
// back from the page as numbers (window.playground) and compared with the CLI's `eval` of the
// document the page exports. Run by scripts/test-web.sh.
'use strict';

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const { spawn, execFileSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const net = require('node:net');
const { chromium } = require('playwright-core');

const root = path.resolve(__dirname, '..', '..');
const site = process.env.PLAYGROUND_DIR || path.join(root, 'build', 'web');
const cli = process.env.SPLINEKIT_CLI || path.join(root, 'build', 'release', 'bin', 'splinekit');
const out = path.join(__dirname, '..', 'test-output');
fs.mkdirSync(out, { recursive: true });

let server, context, page, base;
const consoleErrors = [];

function freePort() {
  return new Promise((resolve) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); });
  });
}

async function waitForServer(url) {
  for (let i = 0; i < 100; ++i) {
    try { const r = await fetch(url); if (r.ok) return; } catch (e) { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error('the static server did not start: ' + url);
}

before(async () => {
  const port = await freePort();
  server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '-d', site], { stdio: 'ignore' });
  base = `http://127.0.0.1:${port}/index.html`;
  await waitForServer(base);
  context = await chromium.launchPersistentContext(fs.mkdtempSync(path.join(os.tmpdir(), 'splinekit-chromium-')), {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  page = await context.newPage();
  watch(page);
  await open(page, base);
});

after(async () => {
  if (context) await context.close();
  if (server) server.kill();
});

function watch(p) {
  p.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  p.on('pageerror', (e) => consoleErrors.push(String(e)));
}

async function open(p, url) {
  await p.goto(url);
  await p.waitForFunction(() => window.playground && window.playground.ready, null, { timeout: 30000 });
}

const samples = () => page.evaluate(() => window.playground.samples());
const spec = () => page.evaluate(() => window.playground.spec);

// The CLI's values at the page's parameters, from the page's exported document.
function cliEval(documentText, us, name) {
  const doc = path.join(out, name + '.json');
  const at = path.join(out, name + '.at');
  fs.writeFileSync(doc, documentText);
  fs.writeFileSync(at, us.map((u) => String(u)).join('\n') + '\n');
  const csv = execFileSync(cli, ['eval', doc, '--at=@' + at, '--format', 'csv'], { encoding: 'utf8' });
  const rows = csv.trim().split('\n').filter((l) => /^[-0-9.]/.test(l)).map((l) => l.split(',').map(Number));
  return rows;
}

function assertAgrees(s, rows, label) {
  assert.equal(rows.length, s.u.length, `${label}: row count`);
  let worst = 0;
  for (let i = 0; i < rows.length; ++i) {
    // `eval --format csv` prints one row of coordinates per parameter of --at
    assert.equal(rows[i].length, s.dim, `${label}: coordinates of row ${i}`);
    for (let c = 0; c < s.dim; ++c) {
      const a = s.pts[i * s.dim + c], b = rows[i][c];
      const e = Math.abs(a - b) / Math.max(1, Math.abs(b));
      worst = Math.max(worst, e);
    }
  }
  assert.ok(worst <= 1e-12, `${label}: page and CLI differ by ${worst}`);
  return worst;
}

async function dragPoint(i, dx, dy) {
  const sp = await spec();
  const p = sp.points[i];
  const [x, y] = await page.evaluate(([a, b]) => window.playground.toScreen(a, b), p);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 3 });
  await page.mouse.move(x + dx, y + dy, { steps: 3 });
  await page.mouse.up();
}

const families = [
  { family: 'bspline' },
  { family: 'bspline', closed: true, name: 'bspline_closed' },
  { family: 'nurbs' },
  { family: 'bezier' },
  { family: 'cubic' },
  { family: 'cubic', bc: 'not-a-knot', name: 'cubic_not_a_knot' },
  { family: 'cubic', bc: 'clamped', name: 'cubic_clamped' },
  { family: 'cubic', bc: 'periodic', name: 'cubic_periodic' },
  { family: 'hermite' },
  { family: 'cardinal' },
  { family: 'cardinal', closed: true, name: 'cardinal_closed' },
  { family: 'catmull-rom' },
  { family: 'kochanek-bartels' },
  { family: 'pchip' },
  { family: 'akima' },
  { family: 'makima' },
];

test('the page loads without console errors and shows the core version', async () => {
  const status = await page.textContent('#status');
  assert.match(status, /splinekit .* \(WebAssembly\)/);
  assert.deepEqual(consoleErrors, []);
});

for (const f of families) {
  const name = f.name || f.family;
  test(`${name}: dragging a control point changes the curve, which agrees with splinekit eval`, async () => {
    await page.selectOption('#family', f.family);
    if (f.bc) await page.selectOption('#bc', f.bc);
    if (f.closed && !f.bc) await page.check('#closed');
    const s0 = await samples();
    assert.ok(s0 && s0.u.length > 10, 'the curve is sampled');
    await dragPoint(2, 40, -30);
    const s1 = await samples();
    let moved = 0;
    for (let i = 0; i < Math.min(s0.pts.length, s1.pts.length); ++i) moved = Math.max(moved, Math.abs(s0.pts[i] - s1.pts[i]));
    assert.ok(moved > 1e-3, `${name}: the drag moved the curve (${moved})`);
    assert.ok(s1.pts.every(Number.isFinite), 'no NaN reaches the page');
    const doc = await page.evaluate(() => window.playground.exportDocument());
    assertAgrees(s1, cliEval(doc, s1.u, 'page_' + name), name);
    assert.equal((await page.evaluate(() => window.playground.errors())).build, '');
    await page.screenshot({ path: path.join(out, `playground_${name}.png`) });
  });
}

async function sliderChanges(family, id, value, field, index) {
  await page.selectOption('#family', family);
  const s0 = await samples();
  await page.fill('#' + id, String(value));
  const sp = await spec();
  const got = index === undefined ? sp[field] : sp[field][index];
  assert.equal(got, value, `${id} sets ${field}`);
  const s1 = await samples();
  let moved = 0;
  for (let i = 0; i < s0.pts.length; ++i) moved = Math.max(moved, Math.abs(s0.pts[i] - s1.pts[i]));
  assert.ok(moved > 1e-3, `${id} = ${value} changes the curve`);
  const doc = await page.evaluate(() => window.playground.exportDocument());
  assertAgrees(s1, cliEval(doc, s1.u, `slider_${id}`), id);
}

test('sliders change tension, alpha, T, C and B, and the curve', async () => {
  await sliderChanges('cardinal', 'tension', 0.5, 'tension');
  await page.click('[data-tension="3"]');
  assert.equal((await spec()).tension, 3);
  await sliderChanges('catmull-rom', 'alpha', 0.5, 'alpha');
  await sliderChanges('kochanek-bartels', 'T', 0.5, 'T', 0);
  await sliderChanges('kochanek-bartels', 'C', -0.5, 'C', 0);
  await sliderChanges('kochanek-bartels', 'B', 0.5, 'B', 0);
  // per key: select point 3 by a click, then only its T changes
  await page.selectOption('#family', 'kochanek-bartels');
  const p = (await spec()).points[3];
  const [x, y] = await page.evaluate(([a, b]) => window.playground.toScreen(a, b), p);
  await page.mouse.click(x, y);
  await page.fill('#T', '0.8');
  const sp = await spec();
  assert.deepEqual(sp.T, sp.points.map((_, i) => (i === 3 ? 0.8 : 0)));
  await page.screenshot({ path: path.join(out, 'playground_kochanek-bartels_tcb.png') });
});

test('dragging a knot on the knot axis updates the basis panel; knots crossed keep the last curve', async () => {
  await page.selectOption('#family', 'bspline');
  await page.evaluate(() => { const s = window.playground.spec; s.points = s.points.slice(0, 7); return window.playground.setSpec(s); });
  const b0 = await page.evaluate(() => window.playground.basis());
  const k0 = (await spec()).knots;
  const [x, y] = await page.evaluate(() => window.playground.knotScreen(4));
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 25, y, { steps: 4 });
  await page.mouse.up();
  const sp = await spec();
  assert.equal(sp.knotMode, 'custom');
  assert.ok(sp.knots[4] > k0[4], 'knot 4 moved right');
  const b1 = await page.evaluate(() => window.playground.basis());
  assert.equal(b1.stride, b0.stride);
  let diff = 0;
  for (let i = 0; i < b0.values.length; ++i) diff = Math.max(diff, Math.abs(b0.values[i] - b1.values[i]));
  assert.ok(diff > 1e-3, 'the basis functions changed');
  const s1 = await samples();
  assertAgrees(s1, cliEval(await page.evaluate(() => window.playground.exportDocument()), s1.u, 'knot_drag'), 'knot drag');
  await page.screenshot({ path: path.join(out, 'playground_bspline_knots.png') });
  // across its neighbour: the library's message, the last valid curve kept
  const [x2, y2] = await page.evaluate(() => window.playground.knotScreen(4));
  const [x3] = await page.evaluate(() => window.playground.knotScreen(6));
  await page.mouse.move(x2, y2);
  await page.mouse.down();
  await page.mouse.move(x3 + 30, y2); // one step: no valid position on the way
  await page.mouse.up();
  const err = await page.textContent('#knots-error');
  assert.match(err, /knots must be non-decreasing, but knots\[\d\] = .* and knots\[\d\] = /);
  const s2 = await samples();
  assert.deepEqual(s2, s1, 'the last valid curve is kept');
  await page.screenshot({ path: path.join(out, 'playground_bad_knots.png') });
  await page.evaluate(() => window.playground.undo());
  assert.equal(await page.textContent('#knots-error'), '');
});

test('a weight of zero or below and too few points show the library message and keep the curve', async () => {
  await page.selectOption('#family', 'nurbs');
  const p = (await spec()).points[2];
  const [x, y] = await page.evaluate(([a, b]) => window.playground.toScreen(a, b), p);
  await page.mouse.click(x, y);
  await page.fill('#weight', '3');
  await page.dispatchEvent('#weight', 'change');
  assert.equal((await spec()).weights[2], 3);
  const s1 = await samples();
  assertAgrees(s1, cliEval(await page.evaluate(() => window.playground.exportDocument()), s1.u, 'nurbs_weight'), 'weight 3');
  for (const w of ['0', '-1']) {
    await page.fill('#weight', w);
    await page.dispatchEvent('#weight', 'change');
    assert.match(await page.textContent('#weight-error'), new RegExp(`weights\\[2\\] = ${w} must be positive`));
    assert.deepEqual(await samples(), s1);
  }
  await page.selectOption('#family', 'bspline');
  const s2 = await samples();
  await page.fill('#degree', '7'); // 7 control points: degree 7 needs 8
  const e = await page.evaluate(() => window.playground.errors());
  assert.match(e.build, /degree 7 needs at least 8 control points, got 7/);
  assert.ok(e.shown.length > 0, 'the message is on the page');
  assert.deepEqual(await samples(), s2);
  await page.fill('#degree', '3');
  assert.equal((await page.evaluate(() => window.playground.errors())).build, '');
});

test('an invalid document is reported and the curve kept; a document made by the CLI imports', async () => {
  await page.selectOption('#family', 'cardinal');
  const s0 = await samples();
  await page.click('summary');
  await page.fill('#import-text', '{"version": 1, "type": "bspline", "knots": [0, 1]}');
  await page.click('#import');
  assert.match(await page.textContent('#import-error'), /missing field 'degree'/);
  assert.deepEqual(await samples(), s0);
  await page.fill('#import-text', '{"version": 1, "type": "bspline", "degree": 1, "knots": [0, 0, 2, 1], "control_points": [[0,0],[1,1]]}');
  await page.click('#import');
  assert.match(await page.textContent('#import-error'), /non-decreasing/);
  assert.deepEqual(await samples(), s0);

  // The CLI's own documents: an interpolated Kochanek-Bartels curve (ppoly) and the NURBS circle.
  const csv = path.join(out, 'cli_points.csv');
  fs.writeFileSync(csv, '0,0\n1,2\n3,3\n4,1\n6,2\n');
  const made = path.join(out, 'cli_made.json');
  execFileSync(cli, ['interpolate', '--method', 'kochanek-bartels', '--tension=0.3', '--bias=-0.2', csv, '-o', made]);
  for (const file of [made, path.join(root, 'examples', 'data', 'nurbs_circle.json'), path.join(root, 'examples', 'data', 'bspline_repeated.json')]) {
    const text = fs.readFileSync(file, 'utf8');
    await page.fill('#import-text', text);
    await page.click('#import');
    assert.equal(await page.textContent('#import-error'), '', path.basename(file));
    const s = await samples();
    assertAgrees(s, cliEval(text, s.u, 'import_' + path.basename(file, '.json')), 'import ' + path.basename(file));
  }
  await page.screenshot({ path: path.join(out, 'playground_import.png') });
});

test('the URL holds the state: a link reproduces the curve', async () => {
  await page.selectOption('#family', 'catmull-rom');
  await page.fill('#alpha', '0.5');
  await dragPoint(1, -20, 25);
  await page.waitForTimeout(400); // the link is written shortly after the last change
  const url = page.url();
  assert.match(url, /#%7B/);
  const before = { spec: await spec(), s: await samples() };
  const other = await context.newPage();
  watch(other);
  await open(other, url);
  const afterSpec = await other.evaluate(() => window.playground.spec);
  const afterSamples = await other.evaluate(() => window.playground.samples());
  assert.deepEqual(afterSpec, before.spec);
  assert.deepEqual(afterSamples, before.s);
  await other.close();
});

test('undo and redo restore the curve', async () => {
  await page.selectOption('#family', 'bezier');
  const s0 = await samples();
  await dragPoint(1, 30, 30);
  const s1 = await samples();
  await page.keyboard.press('Control+z');
  assert.deepEqual(await samples(), s0);
  await page.keyboard.press('Control+y');
  assert.deepEqual(await samples(), s1);
});

test('the exercises view shows the scope text exact values', async () => {
  await page.click('#show-exercises');
  const text = await page.textContent('#exercises-body');
  // The scope text's answers (/work/shared/spec): B_{0,2} on [0,1,2,3,4] is u then 2 - u, ...
  assert.match(text, /\(a\) knots \[0, 1, 2, 3, 4\].*u on \[0, 1\], 2 - u on \[1, 2\]/);
  assert.match(text, /valid u-range of degree 1: \[1, 3\]/);
  assert.match(text, /\(b\) knots \[0, 0, 1, 2, 3\].*1 - u on \[0, 1\]/);
  assert.match(text, /\(c\) knots \[0, 0, 0, 1, 2\].*0 everywhere/);
  assert.match(text, /x\(u\) = u, y\(u\) = u\^2 - u/);
  assert.match(text, /P′1 = \(-1, -3\), P′2 = \(-3, -2\)/);
  assert.match(text, /a = \(-6, -7\), b = \(8, 11\), c = \(-1, -3\), d = \(0, 2\)/);
  await page.screenshot({ path: path.join(out, 'playground_exercises.png') });
  await page.click('#close-exercises');
});

test('teaching views: hovering shows active basis functions, de Boor levels and a Hermite segment', async () => {
  await page.selectOption('#family', 'bspline');
  const box = await page.locator('#basis').boundingBox();
  await page.mouse.move(box.x + box.width * 0.45, box.y + 60);
  const active = await page.textContent('#active');
  assert.match(active, /active \(Bi,d, order d = degree \+ 1\)/);
  assert.match(active, /B\d+,4 = /);  // degree 3 = order 4, the scope text's B_{i,4}
  await page.check('#show-comb');
  await page.check('#show-markers');
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(out, 'playground_bspline_teaching.png') });
  await page.uncheck('#show-markers');
  await page.selectOption('#family', 'cardinal');
  await page.click('[data-tension="3"]');
  const p = (await spec()).points[1];
  const [x, y] = await page.evaluate(([a, b]) => window.playground.toScreen(a + 0.5, b), p);
  await page.mouse.move(x, y + 1);
  await page.mouse.move(x, y);
  const seg = await page.textContent('#segment');
  assert.match(seg, /segment \d+ on/);
  // the Hermite basis matrix, solved exactly in the core: rows a, b, c, d
  assert.ok(seg.replace(/\s/g, '').includes('M=2-211-33-2-100101000'), seg);
  await page.uncheck('#show-comb');
  await page.screenshot({ path: path.join(out, 'playground_cardinal_segment.png') });
});

test('benchmark: the drag update path of a 1,000-point natural cubic spline and a 500-point B-spline', async () => {
  const result = {};
  for (const [name, family, n] of [['natural cubic, 1000 points', 'cubic', 1000], ['cubic B-spline, 500 control points', 'bspline', 500]]) {
    await page.selectOption('#family', family);
    await page.evaluate(([fam, count]) => {
      const s = window.playground.spec;
      s.points = [];
      for (let i = 0; i < count; ++i) s.points.push([i * 0.05, Math.sin(i * 0.3) + 0.3 * Math.cos(i * 1.7)]);
      if (fam === 'cubic') s.bc = 'natural';
      return window.playground.setSpec(s);
    }, [family, n]);
    await page.evaluate(() => window.playground.benchmark(10, 10)); // warm-up
    result[name] = await page.evaluate(() => window.playground.benchmark(40, 250));
    const s = await samples();
    assertAgrees(s, cliEval(await page.evaluate(() => window.playground.exportDocument()), s.u, 'bench_' + family), name);
  }
  fs.writeFileSync(path.join(out, 'benchmark.json'), JSON.stringify(result, null, 2) + '\n');
  console.log('# update path, median ms per drag frame:', JSON.stringify(result));
});

test('no console errors during the whole run', async () => {
  assert.deepEqual(consoleErrors, []);
});
