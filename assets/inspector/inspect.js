// modescope inspect: draws the data modescope computed (data.js) and nothing else. Every number on
// the page comes from there; this file only maps, filters and draws. State lives in the URL hash.
(function () {
  'use strict';
  const D = window.MODESCOPE_INSPECT;
  if (!D) throw new Error('inspect: data.js did not load (it must sit beside index.html)');

  // ---- the renderer's look (renderer/ and viewer/scene_view.cpp) ----
  const kBackground = '#faf9f8', kGrid = '#e2e2de', kText = 'rgb(30,30,30)', kAgent = 'rgb(220,30,30)';
  const kOther = [150, 150, 150], kFan = [40, 90, 200];
  const W = D.view.width, H = D.view.height, unit = H / 40, dot = Math.max(3, unit * 0.35);
  const G = D.mode_colors.length;

  // ---- data, indexed once ----
  const frames = D.frames;
  const frameIndexOf = new Map(frames.map((f, i) => [f.frame, i]));
  const stepIndexOf = new Map(frames.map((f, i) => [f.step, i]));
  const M = D.view.world_to_px;
  function worldToView(x, y) {
    const w = M[6] * x + M[7] * y + M[8];
    return [(M[0] * x + M[1] * y + M[2]) / w, (M[3] * x + M[4] * y + M[5]) / w];
  }
  function inFront(x, y) { return M[6] * x + M[7] * y + M[8] > 1e-9; }
  // Per pedestrian, its view position at each step it is present.
  const track = new Map();
  for (const f of frames) {
    for (const [id, x, y] of f.peds) {
      if (!track.has(id)) track.set(id, new Map());
      track.get(id).set(f.step, { x, y, px: worldToView(x, y) });
    }
  }
  // The fans' sources: the model's samples, then each predictions file's (inspect --predictions).
  const kPredictionColors = [[0, 140, 130], [150, 80, 20], [120, 60, 170], [90, 120, 30]];
  // Without a model (inspect --predictions alone) the sources are the files'.
  const sources = (D.model ? [{ name: 'model', k: D.k, color: kFan }] : []).concat((D.predictions || []).map((p, i) =>
    ({ name: p.name, k: p.k, color: kPredictionColors[i % kPredictionColors.length] })));
  const firstFile = D.model ? 1 : 0;  // the source index of the first predictions file
  const cssOf = c => 'rgb(' + c.join(',') + ')';
  const fanCache = new Map();
  function fanOf(fi, src = 0) {  // [agent][K + 2][1 + pred][2] in metres, decoded on first use
    const fan = src < firstFile ? frames[fi].fan : (frames[fi].fans || [])[src - firstFile];
    if (!fan) return null;
    const key = fi + ':' + src;
    if (!fanCache.has(key)) {
      const bin = atob(fan.cm), bytes = new Uint8Array(bin.length);
      for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
      fanCache.set(key, { agents: fan.agents, cm: new Int16Array(bytes.buffer), k: sources[src].k });
    }
    return fanCache.get(key);
  }

  // ---- state, and the URL that holds it ----
  const state = { fi: 0, selected: -1, modes: Array(G).fill(true), scenarios: Array(D.scenarios.length).fill(true),
                  fans: Array(sources.length).fill(true), zoom: 1, tx: 0, ty: 0, playing: false,
                  // Edges that matter (D.effects_measured): under minEffect metres drawn thin and grey, unless every edge is shown.
                  minEffect: D.min_effect_m || 0, every: !(D.min_effect_m > 0) };
  // Each edge's own effect (the modes table's effect_m, metres; null: no full window), beside it.
  for (const f of frames) (f.edges || []).forEach((e, i) => { e.effect = f.effect_m ? f.effect_m[i] : undefined; });
  // How an edge is drawn: in its mode, or (edges that matter shown) 'nothing' under the threshold, 'unknown' unmeasured.
  function styleOf(e) {
    if (!D.effects_measured || state.every || e.effect === undefined) return 'mode';
    if (e.effect === null) return 'unknown';
    return Number(e.effect) < state.minEffect - 1e-12 ? 'nothing' : 'mode';
  }
  function readHash() {
    const h = new URLSearchParams(location.hash.slice(1));
    if (h.has('f') && frameIndexOf.has(Number(h.get('f')))) state.fi = frameIndexOf.get(Number(h.get('f')));
    if (h.has('a')) state.selected = Number(h.get('a'));
    const mask = (key, arr) => { if (h.has(key)) h.get(key).split('').forEach((c, i) => { if (i < arr.length) arr[i] = c === '1'; }); };
    mask('m', state.modes);
    mask('s', state.scenarios);
    mask('p', state.fans);
    if (h.has('e')) state.minEffect = Math.max(0, Number(h.get('e')) / 100 || 0);
    if (h.has('v')) state.every = h.get('v') === 'all';
    if (h.has('z')) state.zoom = Math.min(40, Math.max(0.2, Number(h.get('z')) || 1));
    if (h.has('x')) state.tx = Number(h.get('x')) || 0;
    if (h.has('y')) state.ty = Number(h.get('y')) || 0;
  }
  function writeHash() {
    const bits = a => a.map(b => (b ? '1' : '0')).join('');
    const h = new URLSearchParams({ f: frames[state.fi].frame });
    if (state.selected >= 0) h.set('a', state.selected);
    if (state.modes.includes(false)) h.set('m', bits(state.modes));
    if (state.scenarios.includes(false)) h.set('s', bits(state.scenarios));
    if (state.fans.includes(false)) h.set('p', bits(state.fans));
    if (D.effects_measured && Math.abs(state.minEffect - (D.min_effect_m || 0)) > 1e-9) h.set('e', Math.round(state.minEffect * 100));
    if (D.effects_measured && state.every !== !(D.min_effect_m > 0)) h.set('v', state.every ? 'all' : 'matter');
    if (state.zoom !== 1 || state.tx || state.ty) {
      h.set('z', state.zoom.toFixed(3));
      h.set('x', state.tx.toFixed(1));
      h.set('y', state.ty.toFixed(1));
    }
    history.replaceState(null, '', '#' + h.toString());
  }

  // ---- the page ----
  const canvas = document.getElementById('view'), ctx = canvas.getContext('2d');
  canvas.width = W;
  canvas.height = H;
  const tooltip = document.getElementById('tooltip');
  const timeline = document.getElementById('timeline');
  timeline.max = frames.length - 1;
  document.getElementById('scene-name').textContent = D.scene;
  document.getElementById('model-name').textContent = D.model ? 'model ' + D.model +
    (D.runs ? ' and ' + (D.runs - 1) + ' more runs of its recipe (consensus modes, mean agreement ' + D.mean_agreement + ')' : '') +
    ', K = ' + D.k + ' sampled futures per window'
    : 'no model: the forecasts of ' + sources.map(s => s.name).join(', ') + ' (no edges: their modes are a model\'s)';
  let image = null;
  if (D.view.image) {
    image = new Image();
    image.onload = draw;
    image.src = D.view.image;
  }
  function swatch(color) {
    const s = document.createElement('span');
    s.className = 'swatch';
    s.style.background = color;
    return s;
  }
  function addFilter(parent, id, name, color, arr, i) {
    const label = document.createElement('label'), box = document.createElement('input');
    label.className = 'filter';
    box.type = 'checkbox';
    box.id = id;
    box.checked = arr[i];
    box.addEventListener('change', () => { arr[i] = box.checked; changed(); });
    label.append(box);
    if (color) label.append(swatch(color));
    label.append(document.createTextNode(name));
    parent.append(label);
    return box;
  }
  const modeBoxes = D.mode_names.map((n, g) => addFilter(document.getElementById('mode-filters'), 'mode-' + (g + 1), n,
                                                          D.mode_colors[g], state.modes, g));
  const scenarioBoxes = D.scenarios.map((n, s) => addFilter(document.getElementById('scenario-filters'), 'scenario-' + n,
                                                            n, null, state.scenarios, s));
  // With several sources: a box per fan, by name (fan-0 the model's, or without one the first file's).
  const fanBoxes = [];
  if (sources.length > 1) {
    const section = document.createElement('section'), list = document.createElement('div');
    section.append(Object.assign(document.createElement('h2'), { textContent: 'Forecasts' }), list);
    document.getElementById('legend').before(section);
    sources.forEach((s, i) => fanBoxes.push(addFilter(list, 'fan-' + i, s.name + ' (K = ' + s.k + ')',
                                                      cssOf(s.color), state.fans, i)));
  }
  // Edges that matter: a toggle between every edge and the edges that move the forecast, and the threshold.
  let effectControls = null;
  if (D.effects_measured) {
    const section = document.createElement('section');
    section.id = 'effect-section';
    section.append(Object.assign(document.createElement('h2'), { textContent: 'Edges that matter' }));
    const row = document.createElement('div');
    row.className = 'row';
    const radio = (id, text, every) => {
      const label = document.createElement('label'), r = document.createElement('input');
      r.type = 'radio';
      r.name = 'edge-set';
      r.id = id;
      r.addEventListener('change', () => { if (r.checked) { state.every = every; changed(); } });
      label.append(r, document.createTextNode(text));
      row.append(label);
      return r;
    };
    const every = radio('show-every', 'every edge', true), matter = radio('show-matter', 'edges that matter', false);
    const slider = Object.assign(document.createElement('input'),
                                 { id: 'min-effect', type: 'range', min: 0, max: 50, step: 1 });
    slider.setAttribute('aria-label', 'threshold in centimetres');
    const label = Object.assign(document.createElement('div'), { id: 'min-effect-label' });
    const counts = Object.assign(document.createElement('div'), { id: 'effect-counts', className: 'hint' });
    slider.addEventListener('input', () => { state.minEffect = Number(slider.value) / 100; changed(); });
    section.append(row, slider, label, counts, Object.assign(document.createElement('p'), {
      className: 'hint',
      textContent: 'An edge\'s effect: how far it moves its agent\'s forecast final position, the edge as the model ' +
                   'has it against the neighbour left out (the modes table\'s effect_m).' }));
    document.getElementById('legend').before(section);
    effectControls = { every, matter, slider, label, counts };
  }
  function syncEffectControls() {
    if (!effectControls) return;
    effectControls.every.checked = state.every;
    effectControls.matter.checked = !state.every;
    effectControls.slider.value = Math.round(state.minEffect * 100);
    effectControls.slider.disabled = state.every;
    effectControls.label.textContent = 'does nothing: under ' + Math.round(state.minEffect * 100) + ' cm';
  }
  const legend = document.getElementById('legend');
  legend.append(Object.assign(document.createElement('h2'), { textContent: 'Legend' }));
  D.mode_names.forEach((n, g) => {
    const row = document.createElement('div');
    row.append(swatch(D.mode_colors[g]), document.createTextNode(n));
    legend.append(row);
  });
  if (D.runs) {
    const row = document.createElement('div');
    row.append(swatch('rgb(160,160,160)'), document.createTextNode(D.min_agreement >= 1 ? 'the ' + D.runs + ' runs disagree'
      : 'fewer than ' + Math.round(100 * D.min_agreement) + ' % of ' + D.runs + ' runs agree'));
    legend.append(row);
  }
  if (D.effects_measured) {
    for (const [c, n] of [['rgb(160,160,160)', 'does nothing (edges that matter shown)'],
                          ['rgb(200,200,200)', 'effect unknown, no full window (dashed)']]) {
      const row = document.createElement('div');
      row.append(swatch(c), document.createTextNode(n));
      legend.append(row);
    }
  }
  const modelRows = D.model ? [['rgba(40,90,200,0.6)', D.k + ' sampled futures'], ['rgb(40,90,200)', 'single forecast']] : [];
  [['rgb(220,30,30)', 'selected pedestrian']].concat(modelRows, [[kText, 'ground truth (dashed)']],
    sources.slice(firstFile).map(s => [cssOf(s.color), s.name + ': its ' + s.k + ' futures, bold ' +
                                       (D.predictions_single || 'its sample 0')])).forEach(([c, n]) => {
    const row = document.createElement('div');
    row.append(swatch(c), document.createTextNode(n));
    legend.append(row);
  });

  // ---- drawing ----
  const rgba = (c, a) => 'rgba(' + c[0] + ',' + c[1] + ',' + c[2] + ',' + a + ')';
  function hexAlpha(hex, a) {
    return rgba([parseInt(hex.slice(1, 3), 16), parseInt(hex.slice(3, 5), 16), parseInt(hex.slice(5, 7), 16)], a);
  }
  function line(points, width, color, dash) {
    if (points.length < 2) return;
    ctx.beginPath();
    ctx.moveTo(points[0][0], points[0][1]);
    for (let i = 1; i < points.length; ++i) ctx.lineTo(points[i][0], points[i][1]);
    ctx.lineWidth = width;
    ctx.strokeStyle = color;
    ctx.setLineDash(dash || []);
    ctx.stroke();
    ctx.setLineDash([]);
  }
  function disc(p, r, color) {
    ctx.beginPath();
    ctx.arc(p[0], p[1], r, 0, 2 * Math.PI);
    ctx.fillStyle = color;
    ctx.fill();
  }
  // View points of a world path, cut at the first point behind the camera.
  function path(world) {
    const out = [];
    for (const [x, y] of world) {
      if (!inFront(x, y)) break;
      out.push(worldToView(x, y));
    }
    return out;
  }
  function visible(e) { return state.modes[e[2] - 1] && state.scenarios[e[6]]; }
  // The edges drawn at this frame, each with its drawn segment in view pixels.
  function drawnEdges() {
    const f = frames[state.fi], out = [];
    for (const e of f.edges) {
      if (!visible(e)) continue;
      if (state.selected >= 0 && e[0] !== state.selected) continue;
      const a = track.get(e[0]).get(f.step).px, b = track.get(e[1]).get(f.step).px;
      const end = state.selected >= 0 ? b : [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      out.push({ e, a, b: end });
    }
    return out;
  }
  function drawGrid() {
    // Top view only: a 1 m grid over the visible part of the world.
    const inv = invert3(M), corner = (u, v) => {
      const w = inv[6] * u + inv[7] * v + inv[8];
      return [(inv[0] * u + inv[1] * v + inv[2]) / w, (inv[3] * u + inv[4] * v + inv[5]) / w];
    };
    const a = corner(0, H), b = corner(W, 0);
    const x0 = Math.min(a[0], b[0]), x1 = Math.max(a[0], b[0]), y0 = Math.min(a[1], b[1]), y1 = Math.max(a[1], b[1]);
    for (let x = Math.floor(x0); x <= x1; ++x) line([worldToView(x, y0), worldToView(x, y1)], 1 / state.zoom, kGrid);
    for (let y = Math.floor(y0); y <= y1; ++y) line([worldToView(x0, y), worldToView(x1, y)], 1 / state.zoom, kGrid);
  }
  function invert3(m) {
    const [a, b, c, d, e, f, g, h, i] = m;
    const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
    const det = a * A + b * B + c * C;
    return [A / det, -(b * i - c * h) / det, (b * f - c * e) / det, B / det, (a * i - c * g) / det,
            -(a * f - c * d) / det, C / det, -(a * h - b * g) / det, (a * e - b * d) / det];
  }
  let drawCount = 0;
  let fansDrawn = [];  // the sources whose fan the last draw showed (the tests read it)
  function draw() {
    const f = frames[state.fi];
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = kBackground;
    ctx.fillRect(0, 0, W, H);
    ctx.setTransform(state.zoom, 0, 0, state.zoom, state.tx, state.ty);
    if (image && image.complete && D.view.image_size) {
      const [x, y] = D.view.image_top_left, [w, h] = D.view.image_size;
      ctx.drawImage(image, x, y, w, h);
      if (D.dim > 0) { ctx.fillStyle = 'rgba(255,255,255,' + D.dim + ')'; ctx.fillRect(x, y, w, h); }
    } else if (!D.view.image) {
      drawGrid();
    }
    const sel = state.selected;
    // Trails: each pedestrian's last trail_steps steps.
    for (const [id] of f.peds) {
      const t = track.get(id), pts = [];
      for (let s = f.step - D.trail_steps; s <= f.step; ++s) if (t.has(s)) pts.push(t.get(s).px);
      line(pts, id === sel ? unit * 0.2 : unit * 0.1, id === sel ? kAgent : rgba(kOther, 0.7));
    }
    // Edges: each agent's half-edge toward its neighbour in its mode's colour, or the selected agent's whole edges.
    const neighbourMode = new Map();
    for (const d of drawnEdges()) {
      const e = d.e, p = e[3][e[2] - 1];
      // Several runs (D.runs): an edge they do not agree on is thin and grey, its mode not claimed.
      if (D.runs && e[8] < D.min_agreement - 1e-9) {
        line([d.a, d.b], unit * 0.06, rgba(kOther, 0.8));
        continue;
      }
      // Edges that matter shown: one that moves the forecast less than the threshold is thin and grey, an unmeasured one dashed.
      const style = styleOf(e);
      if (style === 'nothing') {
        line([d.a, d.b], unit * 0.06, rgba(kOther, 0.8));
        continue;
      }
      if (style === 'unknown') {
        line([d.a, d.b], unit * 0.08, hexAlpha(D.mode_colors[e[2] - 1], 0.7), [unit * 0.35, unit * 0.25]);
        if (sel >= 0) neighbourMode.set(e[1], e[2] - 1);
        continue;
      }
      line([d.a, d.b], unit * (sel >= 0 ? 0.18 : 0.14), hexAlpha(D.mode_colors[e[2] - 1], D.runs ? 1 : 0.25 + 0.75 * p));
      if (sel >= 0) neighbourMode.set(e[1], e[2] - 1);
    }
    if (effectControls) {
      const n = { mode: 0, nothing: 0, unknown: 0 };
      for (const d of drawnEdges()) {
        const e = d.e;
        if (e.effect === undefined) continue;
        if (e.effect === null) ++n.unknown;
        else if (Number(e.effect) < state.minEffect - 1e-12) ++n.nothing;
        else ++n.mode;
      }
      effectControls.counts.textContent = 'at this frame: ' + n.mode + ' edges matter, ' + n.nothing + ' do nothing, ' +
                                          n.unknown + ' unmeasured';
    }
    // The selected agent's window: each shown source's K futures and single forecast, the ground truth once.
    fansDrawn = [];
    let truth = null;
    for (let src = 0; src < sources.length && sel >= 0; ++src) {
      const fan = fanOf(state.fi, src);
      const a = fan ? fan.agents.indexOf(sel) : -1;
      if (a < 0) continue;
      const K = fan.k, T = D.pred_steps + 1, cm = fan.cm;
      const pathOf = s => {
        const w = [];
        for (let t = 0; t < T; ++t) {
          const o = (((a * (K + 2)) + s) * T + t) * 2;
          w.push([cm[o] / 100, cm[o + 1] / 100]);
        }
        return path(w);
      };
      if (!truth) truth = pathOf(K + 1);
      if (!state.fans[src]) continue;
      const c = sources[src].color;
      for (let s = 0; s < K; ++s) line(pathOf(s), unit * 0.07, rgba(c, 0.25));
      line(pathOf(K), unit * 0.22, rgba(c, 1));
      fansDrawn.push(src);
    }
    if (truth) line(truth, unit * 0.14, kText, [unit * 0.5, unit * 0.35]);
    // Pedestrians on top: the selected one red, its neighbours in their mode's colour, others grey.
    for (const [id] of f.peds) {
      const p = track.get(id).get(f.step).px;
      if (image) disc(p, (id === sel ? dot * 1.5 : dot) + Math.max(1, unit * 0.1), 'rgba(255,255,255,0.9)');
      if (id === sel) { disc(p, dot * 1.5, kAgent); continue; }
      const g = neighbourMode.has(id) ? neighbourMode.get(id) : -1;
      disc(p, dot, g >= 0 ? D.mode_colors[g] : (sel >= 0 ? rgba(kOther, 1) : kText));
    }
    ++drawCount;
    if (drawCount === 1) document.body.dataset.firstDrawMs = performance.now().toFixed(1);
    updatePanel();
  }

  // ---- the panel ----
  const fmtTime = s => (s * D.step_s).toFixed(1);
  function updatePanel() {
    const f = frames[state.fi];
    document.getElementById('frame-label').textContent =
      'frame ' + f.frame + '   t = ' + fmtTime(f.step) + ' s   (' + (state.fi + 1) + ' of ' + frames.length + ')';
    timeline.value = state.fi;
    const selected = document.getElementById('selected'), detail = document.getElementById('selected-detail');
    if (state.selected < 0) {
      selected.textContent = 'none';
      detail.textContent = '';
      return;
    }
    const present = track.get(state.selected) && track.get(state.selected).has(f.step);
    selected.textContent = 'pedestrian ' + state.selected + (present ? '' : ' (not present at this frame)');
    const fan = fanOf(state.fi);
    const edges = f.edges.filter(e => e[0] === state.selected);
    detail.textContent = edges.length + ' edges' +
      (fan && fan.agents.includes(state.selected) ? ', sampled futures of the window ending its observation here'
                                                  : ', no window ends its observation here');
  }
  function edgeText(e) {
    const probs = e[3].map((p, g) => 'p' + (g + 1) + ' ' + p.toFixed(3)).join('  ');
    return 'edge ' + e[0] + ' -> ' + e[1] + '\n' +
           'mode ' + e[2] + (D.runs ? ' (consensus of ' + D.runs + ' runs, ' + Math.round(e[8] * D.runs) + ' agree)' : '') + '\n' +
           probs + (D.runs ? ' (first run)' : '') + '\n' +
           'distance ' + e[4] + ' m\n' +
           'relative speed ' + e[5] + ' m/s\n' +
           'scenario ' + D.scenarios[e[6]] + '\n' +
           'interaction ' + (e[7] >= 0 ? D.interaction_types[e[7]] : '- (no full window)') + ownEffectText(e) + effectText(e);
  }
  // The edge's effect_m: what the slider compares.
  function ownEffectText(e) {
    if (!D.effects_measured || e.effect === undefined) return '';
    if (e.effect === null) return '\neffect - (no full window to measure it)';
    return '\neffect ' + e.effect + ' m (' + (Number(e.effect) < state.minEffect - 1e-12 ? 'does nothing' : 'matters') +
           ' at ' + Math.round(state.minEffect * 100) + ' cm)';
  }

  // The edge's effect on its agent's forecast (inspect --effects), at a window's last observed step.
  function effectText(e) {
    const f = frames[state.fi];
    if (!f.effects) return '';
    const x = f.effects.find(r => r[0] === e[0] && r[1] === e[1]);
    if (!x) return '';
    const part = (name, v) => name + ' ' + (v === null ? '-' : v);
    return '\neffect on its forecast ' + x[2] + ' m (' + [part('away', x[3]), part('along', x[4]), part('side', x[5])].join(', ') + ')';
  }

  // ---- input ----
  function screenToView(sx, sy) { return [(sx - state.tx) / state.zoom, (sy - state.ty) / state.zoom]; }
  function viewToScreen(p) { return [p[0] * state.zoom + state.tx, p[1] * state.zoom + state.ty]; }
  function eventPoint(ev) {
    const r = canvas.getBoundingClientRect();
    return [(ev.clientX - r.left) * (W / r.width), (ev.clientY - r.top) * (H / r.height)];
  }
  function pedAt(sx, sy) {
    const f = frames[state.fi];
    let best = -1, bestD = 12;
    for (const [id] of f.peds) {
      const q = viewToScreen(track.get(id).get(f.step).px), d = Math.hypot(q[0] - sx, q[1] - sy);
      if (d < bestD) { best = id; bestD = d; }
    }
    return best;
  }
  function edgeAt(sx, sy) {
    let best = null, bestD = 6;
    for (const d of drawnEdges()) {
      const a = viewToScreen(d.a), b = viewToScreen(d.b), vx = b[0] - a[0], vy = b[1] - a[1];
      const t = Math.max(0, Math.min(1, ((sx - a[0]) * vx + (sy - a[1]) * vy) / (vx * vx + vy * vy || 1)));
      const dist = Math.hypot(a[0] + t * vx - sx, a[1] + t * vy - sy);
      if (dist < bestD) { best = d.e; bestD = dist; }
    }
    return best;
  }
  function changed() {
    syncEffectControls();
    draw();
    writeHash();
  }
  function goTo(fi) {
    state.fi = Math.max(0, Math.min(frames.length - 1, fi));
    tooltip.hidden = true;
    changed();
  }
  let drag = null;
  canvas.addEventListener('mousedown', ev => { drag = { p: eventPoint(ev), tx: state.tx, ty: state.ty, moved: false }; });
  window.addEventListener('mouseup', ev => {
    if (!drag) return;
    const wasDrag = drag.moved;
    drag = null;
    canvas.classList.remove('panning');
    if (wasDrag) { writeHash(); return; }
    const [sx, sy] = eventPoint(ev);
    if (ev.target !== canvas) return;
    state.selected = pedAt(sx, sy);  // -1 (a click on no one) clears the selection
    tooltip.hidden = true;
    changed();
  });
  canvas.addEventListener('mousemove', ev => {
    const [sx, sy] = eventPoint(ev);
    if (drag) {
      const dx = sx - drag.p[0], dy = sy - drag.p[1];
      if (Math.hypot(dx, dy) > 3) drag.moved = true;
      if (drag.moved) {
        canvas.classList.add('panning');
        state.tx = drag.tx + dx;
        state.ty = drag.ty + dy;
        draw();
      }
      return;
    }
    const e = edgeAt(sx, sy);
    if (!e) { tooltip.hidden = true; return; }
    tooltip.textContent = edgeText(e);
    tooltip.dataset.agent = e[0];
    tooltip.dataset.neighbor = e[1];
    const r = canvas.getBoundingClientRect();
    tooltip.style.left = (ev.clientX - r.left + 14) + 'px';
    tooltip.style.top = (ev.clientY - r.top + 14) + 'px';
    tooltip.hidden = false;
  });
  canvas.addEventListener('mouseleave', () => { tooltip.hidden = true; });
  canvas.addEventListener('wheel', ev => {
    ev.preventDefault();
    const [sx, sy] = eventPoint(ev), v = screenToView(sx, sy);
    state.zoom = Math.min(40, Math.max(0.2, state.zoom * Math.exp(-ev.deltaY * 0.0015)));
    state.tx = sx - v[0] * state.zoom;
    state.ty = sy - v[1] * state.zoom;
    changed();
  }, { passive: false });
  document.getElementById('reset-view').addEventListener('click', () => {
    state.zoom = 1; state.tx = 0; state.ty = 0;
    changed();
  });
  timeline.addEventListener('input', () => goTo(Number(timeline.value)));
  window.addEventListener('keydown', ev => {
    if (ev.target.tagName === 'SELECT' || ev.target.id === 'min-effect') return;  // their own keys
    if (ev.key === 'ArrowRight') { goTo(state.fi + 1); ev.preventDefault(); }
    else if (ev.key === 'ArrowLeft') { goTo(state.fi - 1); ev.preventDefault(); }
    else if (ev.key === ' ') { togglePlay(); ev.preventDefault(); }
  });
  const playButton = document.getElementById('play'), speed = document.getElementById('speed');
  let lastTick = 0, carry = 0;
  function tick(now) {
    if (!state.playing) return;
    if (lastTick) carry += (now - lastTick) / 1000 / D.step_s * Number(speed.value);
    lastTick = now;
    if (carry >= 1) {
      const n = Math.floor(carry);
      carry -= n;
      if (state.fi + n >= frames.length) { togglePlay(); return; }
      goTo(state.fi + n);
    }
    requestAnimationFrame(tick);
  }
  function togglePlay() {
    state.playing = !state.playing;
    playButton.textContent = state.playing ? 'pause' : 'play';
    lastTick = 0;
    carry = 0;
    if (state.playing) requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', togglePlay);
  window.addEventListener('hashchange', () => {
    readHash();
    modeBoxes.forEach((b, g) => { b.checked = state.modes[g]; });
    scenarioBoxes.forEach((b, s) => { b.checked = state.scenarios[s]; });
    syncEffectControls();
    draw();
  });

  // For tests and benchmarks: the state, the mapping, and a timed scrub; nothing here changes what is drawn.
  window.inspector = {
    state, frames,
    frameIndex: () => state.fi,
    drawCount: () => drawCount,
    drawnEdges: () => drawnEdges().map(d => d.e),
    // Per drawn edge: [agent, neighbour, its effect_m (a string, null, or undefined without effects), its style].
    drawnStyles: () => drawnEdges().map(d => [d.e[0], d.e[1], d.e.effect === undefined ? 'none' : d.e.effect, styleOf(d.e)]),
    drawnFans: () => fansDrawn.map(s => sources[s].name),
    viewToScreen: p => viewToScreen(p),
    worldToView,
    // Scrubbing: the next n frames, one per animation frame as a user dragging the timeline sees
    // them; resolves to the frames per second reached and the median milliseconds of one draw.
    scrub(n) {
      return new Promise(resolve => {
        const times = [];
        let done = 0, t0 = 0;
        const step = now => {
          if (!t0) t0 = now;
          const a = performance.now();
          goTo((state.fi + 1) % frames.length);
          times.push(performance.now() - a);
          if (++done < n) { requestAnimationFrame(step); return; }
          times.sort((x, y) => x - y);
          resolve({ fps: (n - 1) / ((now - t0) / 1000), draw_ms: times[Math.floor(times.length / 2)] });
        };
        requestAnimationFrame(step);
      });
    },
  };
  readHash();
  modeBoxes.forEach((b, g) => { b.checked = state.modes[g]; });
  scenarioBoxes.forEach((b, s) => { b.checked = state.scenarios[s]; });
  syncEffectControls();
  draw();
  writeHash();
})();
