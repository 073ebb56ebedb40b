// SPDX-License-Identifier: MIT
// The playground's page: input handling and drawing only. Every curve, basis value,
// construction, length, closest point and exercise comes from the splinekit core compiled
// to WebAssembly (web/src/bindings.cpp); this file never evaluates a spline.
'use strict';

(function () {
  const $ = (id) => document.getElementById(id);
  let M = null; // the wasm module

  // ------------------------------------------------------------------ state ---------------
  const defaults = {
    bspline: [[0, 0], [1, 2], [3, 3], [5, 1], [7, 2], [8, 4], [10, 3]],
    bezier: [[0, 0], [2, 4], [6, 4], [8, 0]],
    interp: [[0, 0], [2, 3], [4, 1], [6, 4], [8, 2], [10, 3]],
    func: [[0, 0], [1, 0.2], [2, 2.5], [3, 2.6], [4, 2.7], [5, 4], [6, 4.1], [7, 1]],
  };
  function defaultSpec(family) {
    const s = { family, closed: false };
    if (family === 'bspline' || family === 'nurbs') {
      s.points = defaults.bspline.map((p) => p.slice());
      s.degree = 3;
      s.knotMode = 'clamped';
      s.knots = [];
      if (family === 'nurbs') s.weights = s.points.map(() => 1);
    } else if (family === 'bezier') {
      s.points = defaults.bezier.map((p) => p.slice());
    } else if (family === 'pchip' || family === 'akima' || family === 'makima') {
      s.points = defaults.func.map((p) => p.slice());
    } else {
      s.points = defaults.interp.map((p) => p.slice());
    }
    if (family === 'cubic') {
      s.bc = 'natural';
      s.parameterization = 'chord_length';
      s.startSlope = [1, 1];
      s.endSlope = [1, 1];
    }
    if (family === 'hermite') s.tangents = s.points.map(() => [2, 0]);
    if (family === 'cardinal') s.tension = 0;
    if (family === 'catmull-rom') s.alpha = 0;
    if (family === 'kochanek-bartels') {
      s.T = s.points.map(() => 0);
      s.C = s.points.map(() => 0);
      s.B = s.points.map(() => 0);
    }
    return s;
  }

  let spec = defaultSpec('bspline');
  let importedDocument = null; // a ppoly document (shown, not edited)
  let good = null; // the last valid curve: summary + samples
  let selected = -1; // selected control point
  let hoverU = null; // parameter under the pointer
  let pointer = null; // pointer in world coordinates
  const undoStack = [];
  const redoStack = [];
  let view = { x0: -1, y0: -1, scale: 50 }; // world -> canvas
  const errors = { build: '', import: '' };

  const isFunction = () => ['pchip', 'akima', 'makima'].includes(spec.family);
  const isBSplineForm = () => good && (good.summary.form === 'bspline' || good.summary.form === 'nurbs');
  const hasTangents = () => spec.family === 'hermite' || (spec.family === 'cubic' && spec.bc === 'clamped');

  // ------------------------------------------------------------------ the core --------------
  function parse(text) {
    return JSON.parse(text);
  }

  // Builds the curve from `spec`; on error keeps the last valid curve and shows the message.
  function rebuild() {
    const t0 = performance.now();
    let r;
    if (spec.family === 'document') {
      r = parse(M.importDocument(importedDocument));
    } else {
      // the points travel as one Float64Array, the rest as JSON
      const flat = new Float64Array(2 * spec.points.length);
      spec.points.forEach((p, i) => { flat[2 * i] = p[0]; flat[2 * i + 1] = p[1]; });
      r = parse(M.buildPoints(JSON.stringify(spec, (k, v) => (k === 'points' ? undefined : v)), flat));
    }
    const t1 = performance.now();
    if (!r.ok) {
      errors.build = r.error;
      showErrors();
      // the last valid curve is current again in the core
      if (good) restoreGood();
      draw();
      return false;
    }
    const n = samplesFor(r);
    const sr = parse(M.sample(n));
    if (!sr.ok) {
      errors.build = sr.error;
      showErrors();
      if (good) restoreGood();
      draw();
      return false;
    }
    const pts = Float64Array.from(M.samplePoints());
    const us = Float64Array.from(M.sampleParameters());
    errors.build = '';
    good = { summary: r, u: us, pts, dim: sr.dim, spec: JSON.stringify(spec), basis: null, comb: null };
    if (spec.family !== 'document' && spec.knotMode !== 'custom' && r.knots && r.knots.length) spec.knots = r.knots.slice();
    if (spec.family !== 'document' && spec.knotMode === 'custom') spec.knots = spec.knots.slice();
    const t2 = performance.now();
    if (isBSplineForm() && $('show-basis').checked) loadBasis();
    if ($('show-comb').checked) loadComb();
    timing.build = t1 - t0;
    timing.sample = t2 - t1;
    // The length (an adaptive quadrature to 1e-9) follows a moment later, off the drag path.
    good.length = null;
    clearTimeout(lengthTimer);
    lengthTimer = setTimeout(measureLength, drag ? 150 : 0);
    showErrors();
    updateUrl();
    draw();
    return true;
  }

  let lengthTimer = null;
  function measureLength() {
    if (!good || isFunction() || good.dim !== 2) return;
    const t0 = performance.now();
    good.length = parse(M.arcLength('[]'));
    timing.length = performance.now() - t0;
    drawInfo();
  }

  function restoreGood() {
    // The failed build left the previous curve current in the core (build() replaces it only
    // on success), so nothing is recomputed; the spec that produced it is kept for undo.
  }

  function samplesFor(r) {
    const pieces = r.breakpoints ? r.breakpoints.length - 1 : Math.max(1, (r.knots || []).length - 2 * r.degree - 1);
    return Math.min(20000, Math.max(400, pieces * 8));
  }

  function loadBasis() {
    const n = Math.min(4000, Math.max(600, good.summary.knots.length * 12));
    const r = parse(M.basisSamples(n));
    if (!r.ok) { good.basis = null; return; }
    good.basis = { count: r.count, stride: r.stride, n: r.basis, v: Float64Array.from(M.basisValues()) };
  }

  function loadComb() {
    if (isFunction() || good.dim !== 2) { good.comb = null; return; }
    const r = parse(M.curvatureComb(Math.min(600, good.u.length), 4));
    good.comb = r.ok ? Float64Array.from(M.combValues()) : null;
  }

  // ------------------------------------------------------------------ history & URL ---------
  function snapshot() {
    return JSON.stringify({ spec, importedDocument });
  }
  function pushUndo() {
    undoStack.push(snapshot());
    if (undoStack.length > 200) undoStack.shift();
    redoStack.length = 0;
  }
  function restore(text) {
    const s = JSON.parse(text);
    spec = s.spec;
    importedDocument = s.importedDocument;
    selected = -1;
    syncControls();
    rebuild();
  }
  function undo() {
    if (!undoStack.length) return;
    redoStack.push(snapshot());
    restore(undoStack.pop());
  }
  function redo() {
    if (!redoStack.length) return;
    undoStack.push(snapshot());
    restore(redoStack.pop());
  }
  // The link to the current curve; written a moment after the last change (browsers
  // throttle history updates, and a drag changes the curve every frame).
  let urlTimer = null;
  function updateUrl() {
    if (spec.family === 'document') return;
    clearTimeout(urlTimer);
    urlTimer = setTimeout(() => {
      const h = '#' + encodeURIComponent(JSON.stringify(spec));
      if (location.hash !== h) history.replaceState(null, '', h);
    }, 150);
  }
  function specFromUrl() {
    if (location.hash.length < 2) return null;
    try {
      const s = JSON.parse(decodeURIComponent(location.hash.slice(1)));
      if (s && typeof s.family === 'string' && Array.isArray(s.points)) return s;
    } catch (e) {
      errors.build = 'the link holds no readable curve: ' + e.message;
    }
    return null;
  }

  // ------------------------------------------------------------------ controls --------------
  function syncControls() {
    $('family').value = spec.family;
    $('closed').checked = !!spec.closed;
    document.querySelectorAll('.group').forEach((g) => {
      g.hidden = !g.dataset.for.split(' ').includes(spec.family);
    });
    if (spec.degree !== undefined) { $('degree').value = spec.degree; $('degree-out').textContent = spec.degree; }
    if (spec.knotMode) $('knotMode').value = spec.knotMode;
    if (spec.bc) $('bc').value = spec.bc;
    if (spec.parameterization) $('parameterization').value = spec.parameterization;
    if (spec.tension !== undefined) { $('tension').value = spec.tension; $('tension-out').textContent = spec.tension; }
    if (spec.alpha !== undefined) { $('alpha').value = spec.alpha; $('alpha-out').textContent = spec.alpha; }
    if (spec.family === 'nurbs') $('weight').value = selected >= 0 ? spec.weights[selected] : '';
    if (spec.family === 'kochanek-bartels') {
      const k = selected >= 0 ? selected : 0;
      for (const q of ['T', 'C', 'B']) { $(q).value = spec[q][k]; $(q + '-out').textContent = spec[q][k]; }
      $('kb-target').textContent = selected >= 0 ? `T, C, B of key ${selected}` : 'T, C, B of every key (select a point to set its own)';
    }
  }

  function change(mutate) {
    pushUndo();
    mutate();
    syncControls();
    rebuild();
  }

  function wireControls() {
    $('family').addEventListener('change', () => change(() => {
      spec = defaultSpec($('family').value);
      selected = -1;
      fitView();
    }));
    $('closed').addEventListener('change', () => change(() => { spec.closed = $('closed').checked; }));
    $('degree').addEventListener('input', () => change(() => { spec.degree = +$('degree').value; }));
    $('knotMode').addEventListener('change', () => change(() => { spec.knotMode = $('knotMode').value; }));
    $('bc').addEventListener('change', () => change(() => {
      spec.bc = $('bc').value;
      spec.closed = spec.bc === 'periodic';
    }));
    $('parameterization').addEventListener('change', () => change(() => { spec.parameterization = $('parameterization').value; }));
    $('tension').addEventListener('input', () => change(() => { spec.tension = +$('tension').value; }));
    $('alpha').addEventListener('input', () => change(() => { spec.alpha = +$('alpha').value; }));
    document.querySelectorAll('[data-tension]').forEach((b) => b.addEventListener('click', () => change(() => { spec.tension = +b.dataset.tension; })));
    document.querySelectorAll('[data-alpha]').forEach((b) => b.addEventListener('click', () => change(() => { spec.alpha = +b.dataset.alpha; })));
    for (const q of ['T', 'C', 'B']) {
      $(q).addEventListener('input', () => change(() => {
        const v = +$(q).value;
        if (selected >= 0) spec[q][selected] = v; else spec[q] = spec[q].map(() => v);
      }));
    }
    $('weight').addEventListener('change', () => {
      if (selected < 0) { errors.weight = 'select a control point first'; showErrors(); return; }
      change(() => { spec.weights[selected] = parseFloat($('weight').value); });
    });
    for (const id of ['show-basis', 'show-comb', 'show-polygon', 'show-construction', 'show-hull', 'show-closest', 'show-markers'])
      $(id).addEventListener('change', () => { rebuild(); if ($('show-markers').checked) animate(); });
    $('undo').addEventListener('click', undo);
    $('redo').addEventListener('click', redo);
    $('export-json').addEventListener('click', () => download('spline.json', exportDocument(), 'application/json'));
    $('export-svg').addEventListener('click', () => download('spline.svg', exportSvg(), 'image/svg+xml'));
    $('import').addEventListener('click', () => importText($('import-text').value));
    $('import-file').addEventListener('change', async (e) => {
      const f = e.target.files[0];
      if (f) { const t = await f.text(); $('import-text').value = t; importText(t); }
    });
    $('show-exercises').addEventListener('click', showExercises);
    $('close-exercises').addEventListener('click', () => { $('exercises').hidden = true; });
    window.addEventListener('keydown', onKey);
    window.addEventListener('resize', () => draw());
  }

  function showErrors() {
    const knotsy = /knot|degree|control point/i.test(errors.build) && (spec.family === 'bspline' || spec.family === 'nurbs');
    const weighty = /weight/i.test(errors.build);
    $('knots-error').textContent = knotsy ? errors.build : '';
    $('weight-error').textContent = weighty ? errors.build : (errors.weight || '');
    $('build-error').textContent = !knotsy && !weighty ? errors.build : '';
    $('import-error').textContent = errors.import;
    errors.weight = '';
  }

  function download(name, text, type) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([text], { type }));
    a.download = name;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  function exportDocument() {
    const r = parse(M.exportDocument());
    if (!r.ok) throw new Error(r.error);
    $('document').textContent = r.document;
    return r.document;
  }

  function importText(text) {
    const r = parse(M.importDocument(text));
    if (!r.ok) {
      errors.import = r.error;
      showErrors();
      // the document reader does not touch the current curve: rebuild it as it was
      rebuild();
      return false;
    }
    errors.import = '';
    pushUndo();
    if (r.spec.family === 'document') {
      spec = { family: 'document', points: [] };
      importedDocument = text;
    } else {
      spec = Object.assign({ closed: false }, r.spec);
      importedDocument = null;
    }
    selected = -1;
    syncControls();
    rebuild();
    fitView();
    draw();
    return true;
  }

  // ------------------------------------------------------------------ geometry of the view --
  const curveCanvas = () => $('curve');
  function fitView() {
    const c = curveCanvas();
    let xs = spec.points.map((p) => p[0]);
    let ys = spec.points.map((p) => p[1]);
    if (good && (!xs.length || spec.family === 'document')) {
      xs = []; ys = [];
      const d = good.dim;
      for (let i = 0; i < good.u.length; ++i) {
        xs.push(d === 1 ? good.u[i] : good.pts[2 * i]);
        ys.push(d === 1 ? good.pts[i] : good.pts[2 * i + 1]);
      }
    }
    if (!xs.length) return;
    const lo = [Math.min(...xs), Math.min(...ys)], hi = [Math.max(...xs), Math.max(...ys)];
    const w = c.clientWidth || 800, h = c.clientHeight || 500;
    curveHeight = c.clientHeight;
    const span = [Math.max(hi[0] - lo[0], 1e-9), Math.max(hi[1] - lo[1], 1e-9)];
    const scale = 0.7 * Math.min(w / span[0], h / span[1]);
    view = { scale, x0: (lo[0] + hi[0]) / 2 - w / 2 / scale, y0: (lo[1] + hi[1]) / 2 - h / 2 / scale };
  }
  // The canvas height is read once per frame (prep), not once per point.
  let curveHeight = 0;
  function toScreen(x, y) {
    return [(x - view.x0) * view.scale, curveHeight - (y - view.y0) * view.scale];
  }
  function toWorld(px, py) {
    return [px / view.scale + view.x0, (curveHeight - py) / view.scale + view.y0];
  }
  function handleOf(i) {
    if (spec.family === 'hermite') {
      const p = spec.points[i], t = spec.tangents[i];
      return [p[0] + t[0] / 3, p[1] + t[1] / 3];
    }
    if (spec.family === 'cubic' && spec.bc === 'clamped') {
      const n = spec.points.length;
      if (i === 0) return [spec.points[0][0] + spec.startSlope[0] / 3, spec.points[0][1] + spec.startSlope[1] / 3];
      if (i === n - 1) return [spec.points[n - 1][0] + spec.endSlope[0] / 3, spec.points[n - 1][1] + spec.endSlope[1] / 3];
    }
    return null;
  }

  // ------------------------------------------------------------------ pointer input ---------
  let drag = null;
  function hit(px, py) {
    let best = null, bestD = 12;
    spec.points.forEach((p, i) => {
      const [sx, sy] = toScreen(p[0], p[1]);
      const d = Math.hypot(sx - px, sy - py);
      if (d < bestD) { bestD = d; best = { kind: 'point', i }; }
      const h = hasTangents() ? handleOf(i) : null;
      if (h) {
        const [hx, hy] = toScreen(h[0], h[1]);
        const dh = Math.hypot(hx - px, hy - py);
        if (dh < bestD) { bestD = dh; best = { kind: 'handle', i }; }
      }
    });
    return best;
  }
  function localXY(canvas, e) {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }
  function wirePointer() {
    const c = curveCanvas();
    c.addEventListener('pointerdown', (e) => {
      const [px, py] = localXY(c, e);
      const h = hit(px, py);
      c.focus();
      if (h) {
        pushUndo();
        drag = h;
        selected = h.i;
        c.setPointerCapture(e.pointerId);
        syncControls();
        draw();
      }
    });
    c.addEventListener('pointermove', (e) => {
      const [px, py] = localXY(c, e);
      pointer = toWorld(px, py);
      if (drag) {
        const w = pointer;
        if (drag.kind === 'point') {
          spec.points[drag.i] = [w[0], w[1]];
        } else {
          const p = spec.points[drag.i];
          const t = [3 * (w[0] - p[0]), 3 * (w[1] - p[1])];
          if (spec.family === 'hermite') spec.tangents[drag.i] = t;
          else if (drag.i === 0) spec.startSlope = t;
          else spec.endSlope = t;
        }
        rebuild();
      } else {
        hoverFromPointer();
        draw();
      }
    });
    const end = () => { drag = null; };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('dblclick', (e) => {
      if (spec.family === 'document') return;
      const w = toWorld(...localXY(c, e));
      change(() => addPoint(w));
    });
    c.addEventListener('pointerleave', () => { pointer = null; draw(); });

    const b = $('basis');
    b.addEventListener('pointerdown', (e) => {
      const [px, py] = localXY(b, e);
      const k = knotHit(px, py);
      if (k !== null) {
        pushUndo();
        if (spec.knotMode !== 'custom') { spec.knotMode = 'custom'; syncControls(); }
        drag = { kind: 'knot', i: k };
        b.setPointerCapture(e.pointerId);
      }
    });
    b.addEventListener('pointermove', (e) => {
      const [px] = localXY(b, e);
      const u = basisU(px);
      if (drag && drag.kind === 'knot') {
        spec.knots[drag.i] = u;
        rebuild();
      } else if (good) {
        const d = good.summary.domain;
        hoverU = Math.min(d[1], Math.max(d[0], u));
        draw();
      }
    });
    b.addEventListener('pointerup', end);
    b.addEventListener('pointercancel', end);
  }

  function addPoint(w) {
    spec.points.push([w[0], w[1]]);
    if (spec.weights) spec.weights.push(1);
    if (spec.tangents) spec.tangents.push([2, 0]);
    for (const q of ['T', 'C', 'B']) if (spec[q]) spec[q].push(0);
    if (spec.knotMode === 'custom') spec.knotMode = 'clamped';
  }
  function removePoint(i) {
    spec.points.splice(i, 1);
    for (const q of ['weights', 'tangents', 'T', 'C', 'B']) if (spec[q]) spec[q].splice(i, 1);
    if (spec.knotMode === 'custom') spec.knotMode = 'clamped';
  }

  function hoverFromPointer() {
    if (!good || !pointer) return;
    if (isFunction() || good.dim === 1) {
      const d = good.summary.domain;
      hoverU = Math.min(d[1], Math.max(d[0], pointer[0]));
      return;
    }
    const r = parse(M.closestPoint(pointer[0], pointer[1]));
    if (r.ok) { hoverU = r.u; good.closest = r; }
  }

  function onKey(e) {
    if (e.target.tagName === 'TEXTAREA' || e.target.tagName === 'INPUT' && e.target.type === 'number') return;
    const ctrl = e.ctrlKey || e.metaKey;
    if (ctrl && e.key.toLowerCase() === 'z') { e.preventDefault(); e.shiftKey ? redo() : undo(); return; }
    if (ctrl && e.key.toLowerCase() === 'y') { e.preventDefault(); redo(); return; }
    if (e.key === 'Tab' && spec.points.length && document.activeElement === curveCanvas()) {
      e.preventDefault();
      selected = (selected + (e.shiftKey ? spec.points.length - 1 : 1)) % spec.points.length;
      syncControls(); draw(); return;
    }
    if (e.key === 'Escape') { selected = -1; syncControls(); draw(); return; }
    if (selected < 0 || document.activeElement !== curveCanvas()) return;
    if (e.key === 'Delete' || e.key === 'Backspace') { e.preventDefault(); const i = selected; selected = -1; change(() => removePoint(i)); return; }
    const step = (e.shiftKey ? 10 : 1) / view.scale;
    const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
    if (moves[e.key]) {
      e.preventDefault();
      change(() => { const p = spec.points[selected]; spec.points[selected] = [p[0] + moves[e.key][0], p[1] + moves[e.key][1]]; });
    }
  }

  // ------------------------------------------------------------------ basis panel -----------
  const knotAxisHeight = 34;
  let basisFrame = null; // [lo, hi, width] of the knot axis, fixed while a frame is drawn
  function basisRange() {
    if (basisFrame) return basisFrame;
    const t = spec.knots && spec.knots.length ? spec.knots : (good ? good.summary.knots : []);
    if (!t.length) return [0, 1];
    const finite = t.filter(Number.isFinite);
    let lo = Math.min(...finite), hi = Math.max(...finite);
    if (!(hi > lo)) hi = lo + 1;
    return [lo, hi];
  }
  function basisX(u) {
    const [lo, hi] = basisRange();
    const w = basisFrame ? basisFrame[2] : $('basis').clientWidth;
    return 30 + (u - lo) / (hi - lo) * (w - 60);
  }
  function basisU(px) {
    const b = $('basis'), [lo, hi] = basisRange();
    return lo + (px - 30) / (b.clientWidth - 60) * (hi - lo);
  }
  function knotHit(px, py) {
    const b = $('basis');
    if (!(spec.family === 'bspline' || spec.family === 'nurbs') || spec.closed) return null;
    if (py < b.clientHeight - knotAxisHeight) return null;
    let best = null, bestD = 8;
    (spec.knots || []).forEach((u, i) => {
      const d = Math.abs(basisX(u) - px);
      if (d < bestD || (d === bestD && best !== null)) { bestD = d; best = i; }
    });
    return best;
  }

  // ------------------------------------------------------------------ drawing ---------------
  const timing = { build: 0, sample: 0, length: 0, draw: 0 };
  function prep(canvas) {
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    const g = canvas.getContext('2d');
    if (canvas.id === 'curve') curveHeight = h;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    return g;
  }
  function curveXY(i) {
    return good.dim === 1 ? [good.u[i], good.pts[i]] : [good.pts[2 * i], good.pts[2 * i + 1]];
  }
  function pointAt(u) {
    const r = parse(M.evaluate(u));
    if (!r.ok) return null;
    return good.dim === 1 ? [u, r.point[0]] : r.point;
  }

  function draw() {
    if (!M) return;
    const t0 = performance.now();
    drawCurve();
    drawBasis();
    drawInfo();
    timing.draw = performance.now() - t0;
  }

  function drawCurve() {
    const c = curveCanvas();
    const g = prep(c);
    // grid
    g.strokeStyle = '#eee'; g.lineWidth = 1;
    const [wx0, wy1] = toWorld(0, 0), [wx1, wy0] = toWorld(c.clientWidth, c.clientHeight);
    for (let x = Math.ceil(wx0); x <= wx1; ++x) { const [sx] = toScreen(x, 0); g.beginPath(); g.moveTo(sx, 0); g.lineTo(sx, c.clientHeight); g.stroke(); }
    for (let y = Math.ceil(wy0); y <= wy1; ++y) { const [, sy] = toScreen(0, y); g.beginPath(); g.moveTo(0, sy); g.lineTo(c.clientWidth, sy); g.stroke(); }
    if (!good) return;
    let info = null;
    if (hoverU !== null && !drag) {
      const r = parse(M.inspect(hoverU));
      if (r.ok) info = r;
    }
    good.inspect = info;
    // convex hull of the active control points
    if (info && info.hull && $('show-hull').checked && info.hull.length >= 4) {
      g.fillStyle = 'rgba(255, 193, 7, 0.18)';
      g.beginPath();
      for (let i = 0; i < info.hull.length; i += 2) { const [sx, sy] = toScreen(info.hull[i], info.hull[i + 1]); i ? g.lineTo(sx, sy) : g.moveTo(sx, sy); }
      g.closePath(); g.fill();
    }
    // control polygon
    const showPolygon = $('show-polygon').checked && ['bspline', 'nurbs', 'bezier'].includes(spec.family);
    if (showPolygon) {
      g.strokeStyle = '#90a4ae'; g.setLineDash([4, 3]); g.beginPath();
      spec.points.forEach((p, i) => { const [sx, sy] = toScreen(p[0], p[1]); i ? g.lineTo(sx, sy) : g.moveTo(sx, sy); });
      if (spec.closed && spec.family === 'bspline') { const [sx, sy] = toScreen(spec.points[0][0], spec.points[0][1]); g.lineTo(sx, sy); }
      g.stroke(); g.setLineDash([]);
    }
    // curvature comb
    if ($('show-comb').checked && good.comb) {
      const v = good.comb;
      g.strokeStyle = 'rgba(156, 39, 176, 0.45)'; g.beginPath();
      for (let i = 0; i < v.length; i += 4) {
        const a = toScreen(v[i], v[i + 1]), b = toScreen(v[i + 2], v[i + 3]);
        g.moveTo(a[0], a[1]); g.lineTo(b[0], b[1]);
      }
      g.stroke();
      g.strokeStyle = 'rgba(156, 39, 176, 0.8)'; g.beginPath();
      for (let i = 0; i < v.length; i += 4) { const b = toScreen(v[i + 2], v[i + 3]); i ? g.lineTo(b[0], b[1]) : g.moveTo(b[0], b[1]); }
      g.stroke();
    }
    // the curve (never a non-finite point: the core rejects those before they get here)
    g.strokeStyle = errors.build ? '#e57373' : '#1565c0'; g.lineWidth = 2.2; g.beginPath();
    for (let i = 0; i < good.u.length; ++i) {
      const [x, y] = curveXY(i);
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      const [sx, sy] = toScreen(x, y);
      i ? g.lineTo(sx, sy) : g.moveTo(sx, sy);
    }
    g.stroke(); g.lineWidth = 1;
    // knots on the curve
    const marks = good.summary.breakpoints || (good.summary.knots || []).filter((u) => u >= good.summary.domain[0] && u <= good.summary.domain[1]);
    if (marks.length < 400) {
      g.fillStyle = '#0d47a1';
      for (const u of new Set(marks)) {
        const p = pointAt(u);
        if (!p) continue;
        const [sx, sy] = toScreen(p[0], p[1]);
        g.fillRect(sx - 2, sy - 2, 4, 4);
      }
    }
    // de Boor / de Casteljau construction at u
    if (info && $('show-construction').checked && info.construction.length) {
      const colors = ['#43a047', '#fb8c00', '#8e24aa', '#00897b', '#e53935', '#3949ab', '#6d4c41'];
      info.construction.forEach((level, l) => {
        g.strokeStyle = colors[l % colors.length]; g.fillStyle = g.strokeStyle;
        g.beginPath();
        level.forEach((p, i) => { const [sx, sy] = toScreen(p[0], p[1]); i ? g.lineTo(sx, sy) : g.moveTo(sx, sy); });
        g.stroke();
        level.forEach((p) => { const [sx, sy] = toScreen(p[0], p[1]); g.beginPath(); g.arc(sx, sy, 3, 0, 7); g.fill(); });
      });
    }
    if (info) {
      const p = good.dim === 1 ? [info.u, info.point[0]] : info.point;
      const [sx, sy] = toScreen(p[0], p[1]);
      g.fillStyle = '#d32f2f'; g.beginPath(); g.arc(sx, sy, 5, 0, 7); g.fill();
    }
    // closest point
    if ($('show-closest').checked && pointer && good.closest && !isFunction()) {
      const a = toScreen(pointer[0], pointer[1]), b = toScreen(good.closest.point[0], good.closest.point[1]);
      g.strokeStyle = '#ef6c00'; g.beginPath(); g.moveTo(a[0], a[1]); g.lineTo(b[0], b[1]); g.stroke();
      g.fillStyle = '#ef6c00'; g.beginPath(); g.arc(b[0], b[1], 4, 0, 7); g.fill();
    }
    // markers
    if ($('show-markers').checked && markers.arc && markers.par) {
      for (const [p, color] of [[markers.arc, '#2e7d32'], [markers.par, '#c2185b']]) {
        const [sx, sy] = toScreen(p[0], p[1]);
        g.fillStyle = color; g.beginPath(); g.arc(sx, sy, 6, 0, 7); g.fill();
      }
      g.fillStyle = '#333';
      g.fillText('● constant speed (arc length)', 10, 16);
      g.fillStyle = '#c2185b';
      g.fillText('● constant parameter step', 10, 30);
    }
    // control points and tangent handles
    spec.points.forEach((p, i) => {
      const [sx, sy] = toScreen(p[0], p[1]);
      const h = hasTangents() ? handleOf(i) : null;
      if (h) {
        const [hx, hy] = toScreen(h[0], h[1]);
        g.strokeStyle = '#7cb342'; g.beginPath(); g.moveTo(sx, sy); g.lineTo(hx, hy); g.stroke();
        g.fillStyle = '#7cb342'; g.beginPath(); g.arc(hx, hy, 4, 0, 7); g.fill();
      }
      g.fillStyle = i === selected ? '#d81b60' : '#37474f';
      g.beginPath(); g.arc(sx, sy, i === selected ? 6 : 5, 0, 7); g.fill();
      if (spec.family === 'nurbs') { g.fillStyle = '#555'; g.fillText('w=' + spec.weights[i], sx + 7, sy - 7); }
    });
  }

  function drawBasis() {
    const b = $('basis');
    const g = prep(b);
    const w = b.clientWidth, h = b.clientHeight;
    basisFrame = null;
    basisFrame = basisRange().concat([w]);
    try {
      drawBasisPanel(b, g, w, h);
    } finally {
      basisFrame = null;
    }
  }

  function drawBasisPanel(b, g, w, h) {
    const top = 14, bottom = h - knotAxisHeight;
    g.fillStyle = '#555';
    if (!good || !isBSplineForm()) {
      g.fillText(good && good.summary.breakpoints ? 'breakpoints (keys) of the piecewise polynomial:' : 'basis functions: B-spline and NURBS families', 10, 12);
      if (good && good.summary.breakpoints) {
        const x = good.summary.breakpoints, lo = x[0], hi = x[x.length - 1];
        g.strokeStyle = '#999'; g.beginPath(); g.moveTo(30, bottom); g.lineTo(w - 30, bottom); g.stroke();
        for (const u of x) { const sx = 30 + (u - lo) / (hi - lo || 1) * (w - 60); g.fillRect(sx - 1, bottom - 6, 2, 12); }
      }
      return;
    }
    const yOf = (v) => bottom - v * (bottom - top);
    const d = good.summary.domain;
    // valid u-range
    g.fillStyle = 'rgba(21, 101, 192, 0.07)';
    g.fillRect(basisX(d[0]), top, basisX(d[1]) - basisX(d[0]), bottom - top);
    g.fillStyle = '#555';
    g.fillText(`B_{i,${good.summary.degree + 1}}(u), order d = ${good.summary.degree + 1} (degree ${good.summary.degree}) as the scope text writes it; valid u-range [${fmt(d[0])}, ${fmt(d[1])}] shaded`, 10, 11);
    const info = good.inspect;
    const active = new Map();
    if (info && info.active) for (const a of info.active) active.set(a.index, a.value);
    if (good.basis && good.basis.n <= 800) {
      const B = good.basis, s = B.stride, p = s - 3;
      // one polyline per basis function, from the per-sample spans
      const paths = new Map();
      for (let r = 0; r < B.count; ++r) {
        const u = B.v[r * s], k = B.v[r * s + 1];
        for (let j = 0; j <= p; ++j) {
          const i = k - p + j;
          if (!paths.has(i)) paths.set(i, []);
          paths.get(i).push([u, B.v[r * s + 2 + j]]);
        }
      }
      for (const [i, pts] of paths) {
        g.strokeStyle = active.has(i) ? `hsl(${(i * 47) % 360}, 80%, 40%)` : `hsla(${(i * 47) % 360}, 50%, 55%, 0.55)`;
        g.lineWidth = active.has(i) ? 2.5 : 1.2;
        g.beginPath();
        let last = null;
        for (const [u, v] of pts) {
          const sx = basisX(u), sy = yOf(v);
          if (last !== null && u - last > (d[1] - d[0]) / 50) g.moveTo(sx, sy); else if (last === null) g.moveTo(sx, sy); else g.lineTo(sx, sy);
          last = u;
        }
        g.stroke();
      }
      g.lineWidth = 1;
    }
    if (info && info.active) {
      const sx = basisX(info.u);
      g.strokeStyle = '#d32f2f'; g.beginPath(); g.moveTo(sx, top); g.lineTo(sx, bottom); g.stroke();
      g.fillStyle = '#d32f2f';
      info.active.forEach((a) => { g.beginPath(); g.arc(sx, yOf(a.value), 3, 0, 7); g.fill(); });
    }
    // knot axis with multiplicities
    g.strokeStyle = '#666'; g.beginPath(); g.moveTo(20, bottom + 10); g.lineTo(w - 20, bottom + 10); g.stroke();
    const t = spec.family === 'document' ? good.summary.knots : spec.knots;
    const seen = new Map();
    (t || []).forEach((u, i) => {
      const key = String(u);
      const m = (seen.get(key) || 0) + 1;
      seen.set(key, m);
      const sx = basisX(u);
      g.fillStyle = drag && drag.kind === 'knot' && drag.i === i ? '#d81b60' : '#263238';
      g.beginPath(); g.moveTo(sx, bottom + 10 - 0); g.lineTo(sx - 5, bottom + 10 + 8 * m); g.lineTo(sx + 5, bottom + 10 + 8 * m); g.closePath(); g.fill();
    });
    g.fillStyle = '#263238';
    for (const [key, m] of seen) if (m > 1) g.fillText('×' + m, basisX(+key) + 6, bottom + 22);
    g.fillStyle = '#777';
    g.fillText('knot axis: drag a knot (switches to custom knots)', w - 280, h - 3);
  }

  function fmt(x) {
    return Number.isInteger(x) ? String(x) : x.toPrecision(6).replace(/0+$/, '').replace(/\.$/, '');
  }
  function vec(v) { return '(' + v.map(fmt).join(', ') + ')'; }

  function drawInfo() {
    if (!good) return;
    const s = good.summary;
    let html = `<b>${s.form}</b>, degree ${s.degree}, domain [${fmt(s.domain[0])}, ${fmt(s.domain[1])}]`;
    if (good.length) {
      const a = good.length;
      if (a.ok) html += `<br>length ${a.length.toPrecision(10)} (± ${a.error.toExponential(1)})`;
    }
    html += `<br>update: build ${timing.build.toFixed(2)} ms, sample ${timing.sample.toFixed(2)} ms, length ${timing.length.toFixed(2)} ms, draw ${timing.draw.toFixed(2)} ms`;
    $('readout').innerHTML = html;
    const info = good.inspect;
    let act = '';
    if (info) {
      act = `<b>at u = ${fmt(info.u)}</b>: C(u) = ${vec(info.point)}`;
      if (info.curvature !== undefined) act += `, κ = ${fmt(info.curvature)}`;
      if (info.active) act += '<br>active (B<sub>i,d</sub>, order d = degree + 1): ' + info.active.map((a) => `B<sub>${a.index},${s.degree + 1}</sub> = ${fmt(a.value)}`).join(', ');
    }
    $('active').innerHTML = act;
    $('continuity').innerHTML = s.continuity.length && s.continuity.length < 60
      ? '<b>continuity at the knots</b><br>' + s.continuity.map((c) => `u = ${fmt(c.u)}: ${c.continuity >= 99 ? 'C<sup>∞</sup> (same polynomial)' : c.continuity < 0 ? 'discontinuous' : 'C<sup>' + c.continuity + '</sup>'}${c.multiplicity ? ' (multiplicity ' + c.multiplicity + ')' : ''}`).join('<br>')
      : '';
    let seg = '';
    if (s.segments && info && info.segment !== undefined) {
      const r = parse(M.hermiteSegment(info.segment));
      if (r.ok) {
        seg = `<b>segment ${r.k}</b> on [${fmt(r.interval[0])}, ${fmt(r.interval[1])}]: Q(v) = a v³ + b v² + c v + d<br>` +
          `a = ${vec(r.a)}<br>b = ${vec(r.b)}<br>c = ${vec(r.c)}<br>d = ${vec(r.d)}<br>` +
          '[a; b; c; d] = M [P<sub>k</sub>; P<sub>k+1</sub>; P′<sub>k</sub>; P′<sub>k+1</sub>], M =' +
          '<table class="m">' + r.matrix.map((row) => '<tr>' + row.map((x) => `<td>${x}</td>`).join('') + '</tr>').join('') + '</table>';
      }
    }
    $('segment').innerHTML = seg;
  }

  // ------------------------------------------------------------------ markers ---------------
  const markers = { arc: null, par: null, running: false };
  function animate() {
    if (markers.running) return;
    markers.running = true;
    const start = performance.now();
    const step = (now) => {
      if (!$('show-markers').checked || !good) { markers.running = false; markers.arc = markers.par = null; draw(); return; }
      const f = ((now - start) / 4000) % 1;
      const d = good.summary.domain;
      markers.par = pointAt(d[0] + f * (d[1] - d[0]));
      const a = parse(M.arcLength(JSON.stringify([f])));
      markers.arc = a.ok ? pointAt(a.u[0]) : null;
      drawCurve();
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }

  // ------------------------------------------------------------------ SVG & exercises -------
  function exportSvg() {
    const c = curveCanvas();
    const w = c.clientWidth, h = c.clientHeight;
    let path = '';
    for (let i = 0; i < good.u.length; ++i) {
      const [sx, sy] = toScreen(...curveXY(i));
      path += (i ? 'L' : 'M') + sx.toFixed(2) + ' ' + sy.toFixed(2);
    }
    const poly = spec.points.map((p) => toScreen(p[0], p[1]).map((v) => v.toFixed(2)).join(',')).join(' ');
    const dots = spec.points.map((p) => { const [x, y] = toScreen(p[0], p[1]); return `<circle cx="${x.toFixed(2)}" cy="${y.toFixed(2)}" r="4" fill="#37474f"/>`; }).join('');
    return `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">` +
      `<rect width="100%" height="100%" fill="#fff"/>` +
      (['bspline', 'nurbs', 'bezier'].includes(spec.family) ? `<polyline points="${poly}" fill="none" stroke="#90a4ae" stroke-dasharray="4 3"/>` : '') +
      `<path d="${path}" fill="none" stroke="#1565c0" stroke-width="2.2"/>${dots}</svg>\n`;
  }

  function showExercises() {
    const r = parse(M.exercises());
    const body = $('exercises-body');
    if (!r.ok) { body.textContent = r.error; $('exercises').hidden = false; return; }
    const letters = 'abc';
    let html = '<h3>Compute B<sub>0,2</sub> by the Cox–de Boor recursion</h3>';
    r.basis.forEach((e, i) => {
      html += `<p>(${letters[i]}) knots [${e.knots.join(', ')}]: B<sub>0,2</sub> (order 2, degree 1) = `;
      if (!e.pieces.length) html += `<code>0</code> everywhere: knot ${e.knots[0]} has multiplicity ${e.multiplicity0}, above the order 2`;
      else html += e.pieces.map((p) => `<code class="piece">${p.polynomial}</code> on [${p.interval[0]}, ${p.interval[1]}]`).join(', ');
      if (e.domain) html += `<br>valid u-range of degree 1: [${e.domain[0]}, ${e.domain[1]}]`;
      if (e.domain_error) html += `<br><span class="note">the library: ${e.domain_error}</span>`;
      html += '</p>';
    });
    html += `<h3>The segment with Q(0) = (0,0), Q′(0) = (1,−1), Q(1) = (1,0)</h3><p><code class="seg">x(u) = ${r.segment[0]}</code>, <code class="seg">y(u) = ${r.segment[1]}</code></p>`;
    const c = r.cardinal;
    const pv = (v) => '(' + v.join(', ') + ')';
    html += `<h3>Cardinal segment between P1 and P2 for t = ${c.tension}; P0 = (0,0), P1 = (0,2), P2 = (1,3), P3 = (3,4)</h3>` +
      `<p>P′<sub>1</sub> = <code class="card">${pv(c.tangent1)}</code>, P′<sub>2</sub> = <code class="card">${pv(c.tangent2)}</code><br>` +
      `Q(u) = a u³ + b u² + c u + d with a = <code class="card">${pv(c.a)}</code>, b = <code class="card">${pv(c.b)}</code>, c = <code class="card">${pv(c.c)}</code>, d = <code class="card">${pv(c.d)}</code></p>`;
    body.innerHTML = html;
    $('exercises').hidden = false;
    return r;
  }

  // ------------------------------------------------------------------ test hooks ------------
  // The page's state for the browser tests (web/tests): numbers, not pixels.
  window.playground = {
    get spec() { return JSON.parse(JSON.stringify(spec)); },
    get summary() { return good && good.summary; },
    samples() { return good ? { u: Array.from(good.u), pts: Array.from(good.pts), dim: good.dim } : null; },
    basis() { return good && good.basis ? { count: good.basis.count, stride: good.basis.stride, values: Array.from(good.basis.v) } : null; },
    errors() { return { build: errors.build, import: errors.import, shown: [...document.querySelectorAll('.error')].map((e) => e.textContent).filter(Boolean) }; },
    exportDocument,
    exportSvg,
    importText,
    setSpec(s) { pushUndo(); spec = s; selected = -1; syncControls(); fitView(); return rebuild(); },
    toScreen(x, y) { const r = curveCanvas().getBoundingClientRect(); const [sx, sy] = toScreen(x, y); return [sx + r.left, sy + r.top]; },
    knotScreen(i) { const r = $('basis').getBoundingClientRect(); return [basisX(spec.knots[i]) + r.left, r.top + $('basis').clientHeight - knotAxisHeight + 16]; },
    undo, redo,
    exercises: showExercises,
    // The update path of a drag, timed: move point i by a little, rebuild, sample, draw.
    benchmark(frames, i) {
      const parts = { total: [], build: [], sample: [], draw: [] };
      for (let f = 0; f < frames; ++f) {
        const t0 = performance.now();
        const p = spec.points[i];
        spec.points[i] = [p[0] + (f % 2 ? -0.01 : 0.01), p[1]];
        rebuild();
        parts.total.push(performance.now() - t0);
        for (const k of ['build', 'sample', 'draw']) parts[k].push(timing[k]);
      }
      const median = (v) => { const w = v.slice().sort((a, b) => a - b); return w[w.length >> 1]; };
      const r = { frames, samples: good.u.length };
      for (const k in parts) r[k] = median(parts[k]);
      r.p95 = parts.total.slice().sort((a, b) => a - b)[Math.floor(frames * 0.95)];
      // the length readout, measured once (it runs after the drag, not in every frame)
      const t0 = performance.now();
      parse(M.arcLength('[]'));
      r.length_once = performance.now() - t0;
      return r;
    },
    ready: false,
  };

  // ------------------------------------------------------------------ start -----------------
  createSplinekit().then((module) => {
    M = module;
    const fromUrl = specFromUrl();
    if (fromUrl) spec = fromUrl;
    syncControls();
    wireControls();
    wirePointer();
    fitView();
    rebuild();
    $('status').textContent = 'splinekit ' + M.version() + ' (WebAssembly)';
    window.playground.ready = true;
  });
})();
