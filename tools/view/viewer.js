// meo's motion viewer and web editor (docs/WEB_EDITOR.md). Runs after the bundled three.js, which
// leaves one object, THREE, in scope. The page's data (<script id="meo-data">) holds the skeleton
// and, for `meo view`, every motion; `meo serve` pages fetch motions from the JSON API instead.
// Contract for automation: a canvas inside #view; window.meo = { frame(), frameCount(), seek(f),
// play(), pause() }; editor elements #instruction, #context, #send, #history (one li per motion).
// A seek while the page is switching to another motion (an edit or a selection in flight, or before
// the first motion is shown) is also applied to the motion it switches to.
(() => {
  'use strict';
  const {
    WebGLRenderer, Scene, PerspectiveCamera, Color, HemisphereLight, DirectionalLight, GridHelper,
    InstancedMesh, SphereGeometry, CylinderGeometry, MeshLambertMaterial, Matrix4, Vector3, Quaternion,
    DynamicDrawUsage, OrbitControls,
  } = THREE;

  const $ = (id) => document.getElementById(id);
  const timings = { script: performance.now() };  // ms after navigation, for bench/view_bench.mjs
  const data = JSON.parse($('meo-data').textContent);
  timings.parsed = performance.now();
  const serve = document.body.classList.contains('mode-serve');
  const parents = data.skeleton.parents;
  const J = parents.length;
  const COLORS = ['#a0a0a0', '#ff7043', '#42a5f5', '#66bb6a', '#ab47bc', '#ffca28', '#26c6da', '#ec407a'];
  const colorOf = (i) => (i === 0 ? COLORS[0] : COLORS[1 + ((i - 1) % (COLORS.length - 1))]);

  // ---- motion data -------------------------------------------------------------------------------
  function decodeBytes(b64) {
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(b64);
    const bin = atob(b64);
    const n = bin.length;
    const bytes = new Uint8Array(n);
    for (let i = 0; i < n; i++) bytes[i] = bin.charCodeAt(i);
    return bytes;
  }
  // World positions (frames x J x 3, metres) from the root (Float32) and the joints (Int16 mm from
  // it, per channel deltas, deflated: docs/WEB_EDITOR.md).
  async function decodePositions(j) {
    const root = decodeFloat32(j.root);
    const packed = decodeBytes(j.joints_mm_deflate);
    const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('deflate'));
    const delta = new Uint16Array(await new Response(stream).arrayBuffer());
    const n = j.frames, C = J * 3;
    if (delta.length !== n * C) throw new Error(`${j.name}: joint data holds ${delta.length} values, not ${n * C}`);
    const out = new Float32Array(n * C);
    for (let c = 0; c < C; c++) {
      const axis = c % 3;
      let v = 0;
      for (let f = 0, k = c * n; f < n; f++, k++) {
        v = (v + delta[k]) & 0xffff;
        out[f * C + c] = root[f * 3 + axis] + ((v << 16) >> 16) * 0.001;
      }
    }
    return out;
  }
  function decodeFloat32(b64) {
    const bytes = decodeBytes(b64);
    return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength >> 2);
  }

  async function makeMotion(j, index) {
    const pos = await decodePositions(j);
    return {
      index,
      name: j.name,
      label: j.label || '',
      fps: j.fps,
      frames: j.frames,
      pos,
      times: j.source_times ? decodeFloat32(j.source_times) : null,
      contacts: j.contacts || { left: [], right: [] },
      report: j.report || null,
      loadedFrom: j.loaded_from,
      color: colorOf(index),
      visible: true,
      figure: null,
    };
  }

  // Seconds of the source that frame f of m shows.
  const srcTime = (m, f) => (m.times ? m.times[f] : f / m.fps);
  // The frame of m that shows source time t (nearest; time maps are non-decreasing).
  function frameAt(m, t) {
    if (!m.times) return Math.min(m.frames - 1, Math.max(0, Math.round(t * m.fps)));
    const a = m.times;
    let lo = 0, hi = m.frames - 1;
    if (t <= a[0]) return 0;
    if (t >= a[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= t) lo = mid; else hi = mid;
    }
    return t - a[lo] <= a[hi] - t ? lo : hi;
  }

  // ---- scene ---------------------------------------------------------------------------------------
  const view = $('view');
  const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  view.prepend(renderer.domElement);
  const scene = new Scene();
  scene.background = new Color('#2a2d33');
  scene.add(new HemisphereLight(0xffffff, 0x444455, 2.2));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 6, 4);
  scene.add(sun);
  const grid = new GridHelper(40, 40, 0x666a72, 0x41454c);
  scene.add(grid);
  const camera = new PerspectiveCamera(40, 1, 0.05, 500);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;

  const jointGeo = new SphereGeometry(0.035, 12, 8);
  const boneGeo = new CylinderGeometry(1, 1, 1, 10);
  const tmpM = new Matrix4(), tmpQ = new Quaternion(), tmpA = new Vector3(), tmpB = new Vector3();
  const tmpD = new Vector3(), tmpS = new Vector3(), UP = new Vector3(0, 1, 0);
  const identityQ = new Quaternion();

  function figureFor(m) {
    if (m.figure) return m.figure;
    const mat = new MeshLambertMaterial({ color: m.color });
    const joints = new InstancedMesh(jointGeo, mat, J);
    const bones = new InstancedMesh(boneGeo, mat, J - 1);
    joints.instanceMatrix.setUsage(DynamicDrawUsage);
    bones.instanceMatrix.setUsage(DynamicDrawUsage);
    joints.frustumCulled = false;
    bones.frustumCulled = false;
    scene.add(joints, bones);
    m.figure = { joints, bones };
    return m.figure;
  }

  // Poses m's figure at frame f, shifted by dx along x. No allocation.
  function pose(m, f, dx) {
    const fig = figureFor(m);
    const p = m.pos;
    const base = f * J * 3;
    let b = 0;
    for (let j = 0; j < J; j++) {
      const o = base + j * 3;
      tmpA.set(p[o] + dx, p[o + 1], p[o + 2]);
      tmpS.set(1, 1, 1);
      tmpM.compose(tmpA, identityQ, tmpS);
      fig.joints.setMatrixAt(j, tmpM);
      const q = parents[j];
      if (q < 0) continue;
      const r = base + q * 3;
      tmpB.set(p[r] + dx, p[r + 1], p[r + 2]);
      tmpD.subVectors(tmpA, tmpB);
      const len = tmpD.length();
      if (len > 1e-6) tmpQ.setFromUnitVectors(UP, tmpD.multiplyScalar(1 / len)); else tmpQ.identity();
      tmpS.set(0.022, Math.max(len, 1e-4), 0.022);
      tmpA.add(tmpB).multiplyScalar(0.5);
      tmpM.compose(tmpA, tmpQ, tmpS);
      fig.bones.setMatrixAt(b++, tmpM);
    }
    fig.joints.instanceMatrix.needsUpdate = true;
    fig.bones.instanceMatrix.needsUpdate = true;
    fig.joints.visible = fig.bones.visible = true;
  }

  // ---- state -----------------------------------------------------------------------------------------
  const motions = [];  // by index (serve: the session's motion index)
  const state = { lead: -1, frame: 0, playing: false, speed: 1, loop: true, side: false, follow: false, align: true };
  let lastTick = 0, shownFrame = -1, dirty = true, staticTimeline = null, firstFrameAt = 0;
  let onDrawn = [];  // callbacks after the next drawn frame (editor round trip)
  let draws = 0;  // frames rendered (bench/view_bench.mjs reads the rate while playing)
  let switching = 0;  // edits and selections in flight, each ending on another lead motion
  let pendingSeek = null;  // a seek asked for meanwhile: setLead applies it to the new lead motion
  const lead = () => motions[state.lead];
  const visibleMotions = () => motions.filter((m) => m && m.visible);

  function rootOf(m, f, out) {
    const o = f * J * 3;
    return out.set(m.pos[o], m.pos[o + 1], m.pos[o + 2]);
  }

  // Bounds of m over its clip, every joint, frames sampled (and the last):
  // [minX, minY, minZ, maxX, maxY, maxZ], metres. Cached: a motion's positions never change.
  function boundsOf(m) {
    if (m.bounds) return m.bounds;
    const b = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    const step = Math.max(1, Math.floor(m.frames / 400));
    const add = (f) => {
      for (let j = 0; j < J; j++) {
        const o = (f * J + j) * 3;
        for (let c = 0; c < 3; c++) {
          const v = m.pos[o + c];
          if (v < b[c]) b[c] = v;
          if (v > b[c + 3]) b[c + 3] = v;
        }
      }
    };
    for (let f = 0; f < m.frames; f += step) add(f);
    add(m.frames - 1);
    m.bounds = b;
    return b;
  }

  const SIDE_GAP = 0.4;  // metres between the bounds of motions shown side by side
  // Each shown motion's shift along x (m.dx): 0, or side by side each one's bounds after the
  // previous one's. No allocation (called every drawn frame).
  function placeMotions() {
    let cursor = null;
    for (const m of motions) {
      if (!m || !m.visible) continue;
      m.dx = 0;
      if (!state.side) continue;
      const b = boundsOf(m);
      if (cursor === null) {
        cursor = b[3] + SIDE_GAP;
      } else {
        m.dx = cursor - b[0];
        cursor += b[3] - b[0] + SIDE_GAP;
      }
    }
  }

  // The union of the shown motions' bounds over the clip (placed as drawn), or null.
  function shownBounds() {
    placeMotions();
    let u = null;
    for (const m of motions) {
      if (!m || !m.visible) continue;
      const b = boundsOf(m);
      const s = [b[0] + m.dx, b[1], b[2], b[3] + m.dx, b[4], b[5]];
      u = u ? [0, 1, 2].map((c) => Math.min(u[c], s[c])).concat([3, 4, 5].map((c) => Math.max(u[c], s[c]))) : s;
    }
    return u;
  }

  // The floor at the shown motions' ground (their lowest joint), and the camera fitted to all of
  // them over the whole clip, 3/4 in front from the side; the Fit view button calls it again.
  function frameCamera() {
    const u = shownBounds();
    if (!u) return;
    grid.position.y = u[1];
    const c = new Vector3((u[0] + u[3]) / 2, (u[1] + u[4]) / 2, (u[2] + u[5]) / 2);
    const r = Math.max(0.5, 0.5 * Math.hypot(u[3] - u[0], u[4] - u[1], u[5] - u[2]));
    const vfov = (camera.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * camera.aspect);
    const sphere = r / Math.sin(Math.min(vfov, hfov) / 2);  // the bounding sphere always fits
    const dir = new Vector3(0.55, 0.3, 1.0).normalize();
    const corners = [];
    for (let k = 0; k < 8; k++) corners.push(new Vector3(u[k & 1 ? 3 : 0], u[k & 2 ? 4 : 1], u[k & 4 ? 5 : 2]));
    const v = new Vector3();
    const place = (d) => {
      camera.position.copy(c).addScaledVector(dir, d);
      camera.lookAt(c);
      camera.near = Math.max(0.01, d / 500);
      camera.far = Math.max(500, d * 10);
      camera.updateProjectionMatrix();
      camera.updateMatrixWorld();
    };
    // The nearest distance at which the box's corners stay inside 92% of the view (bisection).
    let lo = sphere * 0.2, hi = sphere;
    for (let i = 0; i < 24; i++) {
      const d = (lo + hi) / 2;
      place(d);
      const fits = corners.every((p) => {
        v.copy(p).project(camera);
        return Math.abs(v.x) <= 0.92 && Math.abs(v.y) <= 0.92 && v.z < 1 && v.z > -1;
      });
      if (fits) hi = d; else lo = d;
    }
    place(hi);
    controls.target.copy(c);
    controls.update();
    dirty = true;
  }

  // Share of the shown motions' joints (every sampled frame) that the camera sees, for tests.
  function framedShare() {
    placeMotions();
    camera.updateMatrixWorld();
    let inside = 0, all = 0;
    const v = new Vector3();
    for (const m of motions) {
      if (!m || !m.visible) continue;
      const step = Math.max(1, Math.floor(m.frames / 100));
      for (let f = 0; f < m.frames; f += step) {
        for (let j = 0; j < J; j++) {
          const o = (f * J + j) * 3;
          v.set(m.pos[o] + m.dx, m.pos[o + 1], m.pos[o + 2]).project(camera);
          all++;
          if (Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1 && v.z < 1) inside++;
        }
      }
    }
    return all ? inside / all : 0;
  }

  function resize() {
    const w = view.clientWidth || 640, h = view.clientHeight || 360;
    renderer.setSize(w, h, true);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    const tl = $('timeline');
    tl.width = Math.max(1, Math.round(tl.clientWidth * (window.devicePixelRatio || 1)));
    tl.height = Math.round(64 * (window.devicePixelRatio || 1));
    staticTimeline = null;
    dirty = true;
  }
  window.addEventListener('resize', resize);

  // ---- drawing -----------------------------------------------------------------------------------
  const followPrev = new Vector3(), followNow = new Vector3();
  let followValid = false;

  function drawFigures() {
    const L = lead();
    if (!L) return;
    const F = Math.min(L.frames - 1, Math.max(0, Math.floor(state.frame)));
    const t = srcTime(L, F);
    placeMotions();
    for (const m of motions) {
      if (!m) continue;
      if (!m.visible) {
        if (m.figure) m.figure.joints.visible = m.figure.bones.visible = false;
        continue;
      }
      const f = m === L ? F : state.align ? frameAt(m, t) : Math.min(m.frames - 1, F);
      pose(m, f, m.dx);
    }
    if (state.follow) {
      rootOf(L, F, followNow);
      if (followValid) {
        tmpD.subVectors(followNow, followPrev);
        tmpD.y = 0;
        camera.position.add(tmpD);
        controls.target.add(tmpD);
        controls.update();
      }
      followPrev.copy(followNow);
      followValid = true;
    } else {
      followValid = false;
    }
    shownFrame = F;
  }

  // Frame of the lead motion showing frame f of motion m (through the time maps when aligned).
  function toLead(m, f) {
    const L = lead();
    if (!L || !m || m === L || !state.align) return f;
    return frameAt(L, srcTime(m, Math.min(m.frames - 1, Math.max(0, f))));
  }

  function buildStaticTimeline() {
    const tl = $('timeline');
    const c = document.createElement('canvas');
    c.width = tl.width;
    c.height = tl.height;
    const g = c.getContext('2d');
    const L = lead();
    if (!L) return c;
    const W = c.width, H = c.height, n = Math.max(1, L.frames - 1);
    const x = (f) => (f / n) * W;
    g.fillStyle = '#15171a';
    g.fillRect(0, 0, W, H);
    const edits = visibleMotions().filter((m) => m.report);
    const laneH = Math.max(6, Math.floor((H * 0.6) / Math.max(1, edits.length)));
    edits.forEach((m, k) => {
      const loaded = motions[m.loadedFrom] || null;
      const y = k * laneH;
      g.fillStyle = m.color + '55';
      for (const w of Array.isArray(m.report.windows) ? m.report.windows : []) {
        const a = toLead(loaded, w.first), b = toLead(loaded, w.last);
        g.fillRect(x(a), y + 1, Math.max(2, x(b) - x(a)), laneH - 2);
      }
      g.fillStyle = m.color;
      const keys = Array.isArray(m.report.keyframes) ? m.report.keyframes : [];
      for (const f of keys) g.fillRect(x(toLead(loaded, f)) - 1, y + 1, 3, laneH - 2);
      for (const op of Array.isArray(m.report.ops) ? m.report.ops : []) {
        if (!op || op.op !== 'do_change_speed') continue;
        const a = toLead(loaded, op.first_frame), b = toLead(loaded, op.last_frame);
        g.strokeStyle = m.color;
        g.strokeRect(x(a) + 0.5, y + 1.5, Math.max(2, x(b) - x(a)), laneH - 3);
      }
    });
    // Foot contacts of the lead motion: left above right.
    const cy = H * 0.62, ch = H * 0.17;
    const lanes = [['left', cy, '#7fb3ff'], ['right', cy + ch + 1, '#ffb37f']];
    for (const [side, y, col] of lanes) {
      g.fillStyle = col + '99';
      for (const [a, b] of L.contacts[side] || []) g.fillRect(x(a), y, Math.max(1, x(b) - x(a)), ch);
    }
    // Lane labels at the left edge, outlined in the background colour so that they read over the
    // bars without hiding them.
    const dpr = window.devicePixelRatio || 1;
    const label = (text, y, h, col) => {
      const size = Math.round(Math.max(10 * dpr, Math.min(h * 0.85, 12 * dpr)));
      g.font = `${size}px sans-serif`;
      g.lineJoin = 'round';
      g.lineWidth = 3 * dpr;
      g.strokeStyle = '#15171a';
      const ty = y + h / 2 + size * 0.35;
      g.strokeText(text, 4 * dpr, ty);
      g.fillStyle = col;
      g.fillText(text, 4 * dpr, ty);
    };
    edits.forEach((m, k) => {
      const retimed = (Array.isArray(m.report.ops) ? m.report.ops : []).some((op) => op && op.op === 'do_change_speed');
      label(`${m.label || m.name}: edit windows (shaded), keys (bars)${retimed ? ', retime (outlined)' : ''}`,
            k * laneH, laneH, m.color);
    });
    label('left foot contacts', cy, ch, '#7fb3ff');
    label('right foot contacts', cy + ch + 1, ch, '#ffb37f');
    return c;
  }

  function drawTimeline() {
    const tl = $('timeline');
    const g = tl.getContext('2d');
    if (!staticTimeline) staticTimeline = buildStaticTimeline();
    g.drawImage(staticTimeline, 0, 0);
    const L = lead();
    if (!L) return;
    const x = (Math.floor(state.frame) / Math.max(1, L.frames - 1)) * tl.width;
    g.fillStyle = '#fff';
    g.fillRect(x - 1, 0, 2, tl.height);
  }

  let shownText = '';
  function drawUi() {
    const L = lead();
    if (!L) return;
    const F = Math.min(L.frames - 1, Math.max(0, Math.floor(state.frame)));
    const text = `${F} / ${L.frames - 1}`;
    if (text !== shownText) {
      shownText = text;
      $('frame').textContent = text;
      $('scrub').max = String(L.frames - 1);
      $('scrub').value = String(F);
      $('hud').textContent = `${L.name}  ${(F / L.fps).toFixed(2)} s` +
        (L.times ? `  (source ${srcTime(L, F).toFixed(2)} s)` : '');
    }
    $('play').textContent = state.playing ? 'Pause' : 'Play';
  }

  function tick(now) {
    requestAnimationFrame(tick);
    const L = lead();
    if (!L) return;
    if (state.playing) {
      // rAF times can precede the performance.now() play() read: never step backwards.
      const dt = Math.max(0, Math.min(0.25, (now - lastTick) / 1000));
      state.frame += dt * L.fps * state.speed;
      if (state.frame > L.frames - 1) {
        if (state.loop) state.frame = state.frame % L.frames;
        else { state.frame = L.frames - 1; state.playing = false; }
      }
    }
    lastTick = now;
    const F = Math.floor(state.frame);
    if (F !== shownFrame || dirty) {
      drawFigures();
      drawTimeline();
      drawUi();
      dirty = true;
    }
    if (dirty) {
      renderer.render(scene, camera);
      draws++;
      dirty = false;
      if (!firstFrameAt) timings.first = firstFrameAt = performance.now();
      if (onDrawn.length) {
        const cbs = onDrawn;
        onDrawn = [];
        for (const cb of cbs) cb();
      }
    }
  }
  controls.addEventListener('change', () => { dirty = true; });
  // A lost WebGL context (the GPU process restarted, a driver reset) comes back empty: draw again
  // as soon as it is restored instead of waiting for the next seek or play.
  let contextLosses = 0;
  renderer.domElement.addEventListener('webglcontextlost', () => { contextLosses++; $('gpu-lost').hidden = false; });
  renderer.domElement.addEventListener('webglcontextrestored', () => { dirty = true; $('gpu-lost').hidden = true; });
  // The timeline's 2D canvas (and its cached picture) can be lost with the GPU process too.
  $('timeline').addEventListener('contextrestored', () => { staticTimeline = null; dirty = true; });

  // ---- controls ----------------------------------------------------------------------------------
  const clampFrame = (L, f) => Math.min(L.frames - 1, Math.max(0, Math.floor(Number(f) || 0)));
  function seek(f) {
    const L = lead();
    if (switching > 0 || !L) pendingSeek = f;
    if (!L) return;
    state.frame = clampFrame(L, f);
    dirty = true;
  }
  // Runs `work` (async) as a switch to another motion: seeks meanwhile wait for its setLead.
  async function switchingTo(work) {
    switching++;
    try {
      return await work();
    } finally {
      if (--switching === 0) pendingSeek = null;
    }
  }
  function play() {
    const L = lead();
    if (L && !state.loop && state.frame >= L.frames - 1) state.frame = 0;
    state.playing = true;
    lastTick = performance.now();
    dirty = true;
  }
  function pause() { state.playing = false; dirty = true; }

  $('play').onclick = () => (state.playing ? pause() : play());
  $('prev').onclick = () => { pause(); seek(Math.floor(state.frame) - 1); };
  $('next').onclick = () => { pause(); seek(Math.floor(state.frame) + 1); };
  $('scrub').oninput = (e) => seek(e.target.value);
  $('speed').onchange = (e) => { state.speed = Number(e.target.value); };
  $('loop').onchange = (e) => { state.loop = e.target.checked; };
  $('side').onchange = (e) => { state.side = e.target.checked; frameCamera(); };
  $('reframe').onclick = () => frameCamera();
  $('follow').onchange = (e) => { state.follow = e.target.checked; dirty = true; };
  $('align').onchange = (e) => { state.align = e.target.checked; staticTimeline = null; dirty = true; };
  const tl = $('timeline');
  const scrubTimeline = (e) => {
    const L = lead();
    if (!L) return;
    const r = tl.getBoundingClientRect();
    seek(((e.clientX - r.left) / Math.max(1, r.width)) * (L.frames - 1));
  };
  tl.addEventListener('pointerdown', (e) => { tl.setPointerCapture(e.pointerId); scrubTimeline(e); });
  tl.addEventListener('pointermove', (e) => { if (e.buttons) scrubTimeline(e); });
  window.addEventListener('keydown', (e) => {
    const tag = (e.target && e.target.tagName) || '';
    if (tag === 'TEXTAREA' || tag === 'INPUT' || tag === 'SELECT') return;
    const step = e.shiftKey ? 10 : 1;
    if (e.key === ' ') { e.preventDefault(); state.playing ? pause() : play(); }
    else if (e.key === 'ArrowRight') { e.preventDefault(); pause(); seek(Math.floor(state.frame) + step); }
    else if (e.key === 'ArrowLeft') { e.preventDefault(); pause(); seek(Math.floor(state.frame) - step); }
    else if (e.key === 'Home') seek(0);
    else if (e.key === 'End') seek(Infinity);
  });

  function renderLegend() {
    const el = $('legend');
    el.textContent = '';
    for (const m of motions) {
      if (!m) continue;
      const row = document.createElement('div');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = m.visible;
      box.onchange = () => { m.visible = box.checked; staticTimeline = null; dirty = true; };
      const sw = document.createElement('i');
      sw.style.background = m.color;
      const name = document.createElement('span');
      name.textContent = `${m.name}${m.label ? ': ' + m.label : ''}${m.index === state.lead ? '  (timeline)' : ''}`;
      name.style.cursor = 'pointer';
      name.onclick = () => setLead(m.index);
      row.append(box, sw, name);
      el.append(row);
    }
  }

  // The motion the timeline and frame counter follow; others are shown at the same source moment.
  function setLead(i) {
    const old = lead();
    const t = old ? srcTime(old, Math.floor(state.frame)) : 0;
    state.lead = i;
    const L = lead();
    state.frame = old && state.align ? frameAt(L, t) : Math.min(L.frames - 1, Math.floor(state.frame));
    if (pendingSeek !== null && switching > 0) state.frame = clampFrame(L, pendingSeek);  // only while switching
    staticTimeline = null;
    shownText = '';
    dirty = true;
    renderLegend();
  }

  window.meo = {
    frame: () => Math.floor(state.frame),
    frameCount: () => (lead() ? lead().frames : 0),
    seek,
    play,
    pause,
    motions: () => motions.filter((m) => m).map((m) => m.name),
    firstFrameAt: () => firstFrameAt,
    // The floor's height (metres), the shown motions' bounds, the share of their joints in view.
    framing: () => ({ floor: grid.position.y, bounds: shownBounds(), inView: framedShare() }),
    reframe: frameCamera,
    setSide: (on) => { state.side = !!on; $('side').checked = state.side; frameCamera(); },
    draws: () => draws,
    contextLosses: () => contextLosses,
    timings: () => timings,
    // Seconds of the source that frame f of motion i shows (its time map).
    sourceTime: (i, f) => (motions[i] ? srcTime(motions[i], f) : null),
    // Metres, as decoded: [x, y, z] of joint j at frame f of the motion with this index.
    position: (i, f, j) => {
      const m = motions[i];
      const o = (f * J + j) * 3;
      return m ? [m.pos[o], m.pos[o + 1], m.pos[o + 2]] : null;
    },
  };

  resize();
  requestAnimationFrame((now) => { lastTick = now; tick(now); });

  if (!serve) {
    Promise.all(data.motions.map((j, i) => makeMotion(j, i))).then((ms) => {
      ms.forEach((m, i) => { motions[i] = m; });
      timings.decoded = performance.now();
      if (motions.length) {
        state.lead = motions.length - 1;
        if (pendingSeek !== null) seek(pendingSeek);
        pendingSeek = null;
        frameCamera();
        renderLegend();
      }
    }, (err) => { console.error(`meo view: ${err.message}`); });
    return;
  }

  // ---- editor (meo serve) ----------------------------------------------------------------------
  const entries = [];
  let selected = 0;
  if (data.context) $('context').value = data.context;

  function setStatus(text, error) {
    $('status').textContent = text;
    $('status').className = error ? 'error' : '';
  }

  async function api(method, path, body) {
    const res = await fetch(path, {
      method,
      headers: body ? { 'Content-Type': 'application/json' } : {},
      body: body ? JSON.stringify(body) : undefined,
    });
    const json = await res.json().catch(() => ({ error: `HTTP ${res.status}` }));
    if (!res.ok) throw new Error(json.error || `HTTP ${res.status}`);
    return json;
  }

  async function ensureMotion(i) {
    if (motions[i]) return motions[i];
    const j = await api('GET', `/api/motions/${i}`);
    const m = await makeMotion(j, i);
    if (!motions[i]) motions[i] = m;
    return motions[i];
  }

  function checksText(e) {
    const f = e.report && e.report.fidelity;
    return f && f.total ? `${f.passed}/${f.total} checks` : '';
  }

  function renderHistory() {
    const ul = $('history');
    ul.textContent = '';
    for (const e of entries) {
      const li = document.createElement('li');
      li.dataset.index = String(e.index);
      li.style.borderLeftColor = colorOf(e.index);
      if (e.index === selected) li.classList.add('selected');
      const what = e.index === 0 ? 'the source' : `"${e.instruction}" on motion_${e.loaded_from}`;
      li.textContent = `motion_${e.index}  ${what}`;
      const checks = checksText(e);
      if (checks) {
        const s = document.createElement('span');
        const f = e.report.fidelity;
        s.className = 'checks' + (f.passed < f.total ? ' fail' : '');
        s.textContent = ` · ${checks}`;
        li.append(s);
      }
      if (e.dropped) {
        // The session's memory budget dropped its frames (docs/LIMITS.md, "Session memory budget").
        const s = document.createElement('span');
        s.className = 'checks fail';
        s.textContent = ' · frames dropped (memory budget)';
        li.append(s);
      }
      li.onclick = () => select(e.index);
      ul.append(li);
    }
  }

  function renderReport(e) {
    const el = $('report');
    el.textContent = '';
    $('program-of').textContent = e.index === 0 ? '(motion_0 is the source)' : `(made motion_${e.index})`;
    $('program').value = e.program || '';
    $('download').href = `/api/motions/${e.index}/bvh`;
    $('download').setAttribute('download', `motion_${e.index}.bvh`);
    $('download-glb').href = `/api/motions/${e.index}/glb`;
    $('download-glb').setAttribute('download', `motion_${e.index}.glb`);
    const r = e.report;
    if (!r) return;
    const add = (text, cls) => {
      const d = document.createElement('div');
      d.textContent = text;
      if (cls) d.className = cls;
      el.append(d);
    };
    if (e.reading) add(`read as: ${e.reading}`);
    for (const op of r.ops || []) {
      add(`${op.fidelity.passed ? 'pass' : 'FAIL'}  ${op.call}: ${op.fidelity.check}`, op.fidelity.passed ? 'pass' : 'fail');
    }
    const w = (r.windows || []).map((x) => `${x.first}-${x.last}`).join(', ');
    add(`windows (frames of ${r.load}): ${w || 'none'}; keyframes: ${Array.isArray(r.keyframes) ? r.keyframes.length : r.keyframes}`);
    add(`infill: ${r.infiller}; ` +
        `g-MPJPE ${(r.g_mpjpe * 100).toFixed(1)} cm; ${r.frames_in} -> ${r.frames_out} frames; ` +
        `${r.milliseconds ? r.milliseconds.total.toFixed(0) : '?'} ms`);
    const p = r.plausibility;  // docs/MEO_LANGUAGE.md, "Plausibility"
    if (p && (p.planted_frames > 0 || !p.plausible)) {
      add(`feet: planted on ${p.planted_kept} of ${p.planted_frames} source-planted frames, ` +
          `worst rise ${(p.worst_rise_m * 100).toFixed(1)} cm, through the floor ` +
          `${(Math.max(0, p.worst_penetration_m) * 100).toFixed(1)} cm${p.plausible ? '' : ': ' + p.problem}`,
          p.plausible ? 'pass' : 'fail');
    }
    for (const warn of r.warnings || []) add(`warning: ${warn}`, 'fail');
  }

  const select = (i) => switchingTo(() => showEntry(i));
  async function showEntry(i) {
    selected = i;
    renderHistory();
    renderReport(entries[i]);
    if (entries[i].dropped) {
      setStatus(`motion_${i}'s frames were dropped to keep the session within its memory budget; ` +
                'its program and report are kept (re-run the program to make it again)', true);
      return;
    }
    await Promise.all([ensureMotion(0), ensureMotion(i)]);
    for (const m of motions) if (m) m.visible = m.index === 0 || m.index === i;
    setLead(i);
  }

  async function refresh() {
    const s = await api('GET', '/api/session');
    entries.length = 0;
    for (const e of s.motions) entries.push(e);
    renderHistory();
  }

  async function afterEdit(e, started) {
    await refresh();
    await select(e.index);
    await new Promise((resolve) => onDrawn.push(resolve));
    const ms = performance.now() - started;
    window.meo.lastRoundTripMs = ms;
    setStatus(`motion_${e.index} in ${ms.toFixed(0)} ms${e.reading ? ': ' + e.reading : ''}`);
  }

  async function send() {
    const instruction = $('instruction').value.trim();
    if (!instruction) { setStatus('type an instruction first', true); return; }
    const started = performance.now();
    $('send').disabled = true;
    setStatus(`editing motion_${selected}...`);
    try {
      await switchingTo(async () => {
        const e = await api('POST', '/api/edit', { instruction, context: $('context').value, from: selected });
        await afterEdit(e, started);
      });
    } catch (err) {
      setStatus(err.message, true);
    } finally {
      $('send').disabled = false;
    }
  }

  async function rerun() {
    const started = performance.now();
    $('rerun').disabled = true;
    setStatus('running the program...');
    try {
      await switchingTo(async () => {
        const e = await api('POST', '/api/run', { program: $('program').value });
        await afterEdit(e, started);
      });
    } catch (err) {
      setStatus(err.message, true);
    } finally {
      $('rerun').disabled = false;
    }
  }

  $('send').onclick = send;
  $('rerun').onclick = rerun;
  $('instruction').addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && !e.shiftKey) { e.preventDefault(); send(); }
  });

  // Other tabs edit the same session: pick up their motions.
  setInterval(async () => {
    try {
      const s = await api('GET', '/api/session');
      if (s.motions.length !== entries.length ||
          s.motions.some((e, i) => entries[i] && e.dropped !== entries[i].dropped)) {
        entries.length = 0;
        for (const e of s.motions) entries.push(e);
        renderHistory();
      }
    } catch (err) {
      setStatus(`the server does not answer: ${err.message}`, true);
    }
  }, 2000);

  (async () => {
    try {
      await refresh();
      await select(entries.length - 1);
      frameCamera();
      dirty = true;
    } catch (err) {
      setStatus(err.message, true);
    }
  })();
})();
