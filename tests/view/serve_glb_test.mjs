// meo serve: GLB downloads (GET /api/motions/N/glb, docs/WEB_EDITOR.md). A clip loaded from a .glb
// gets its motions back in that file as the template (an extra node the test put in it is kept); a
// BVH clip gets meo's own glTF. Each GLB is played by three.js's GLTFLoader and AnimationMixer in
// headless Chromium: its bones move between two times; the edit's GLB matches the source's outside
// the edit's windows and differs at its keyframe. A motion that does not exist gets a 404 naming it;
// a --template that is missing or of another rig is refused at start.
// node serve_glb_test.mjs MEO CLIP OUTDIR
import { execFileSync, spawnSync } from 'node:child_process';
import http from 'node:http';
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname } from 'node:path';
import { requireChromium, launch, watchErrors, startServe, check } from './common.mjs';

requireChromium();
const [meo, clip, out] = process.argv.slice(2);
const failures = [];
const threeDir = fileURLToPath(new URL('../../node_modules/three/', import.meta.url));

// GLB <-> { json, bin } (glTF 2.0 binary container: a JSON chunk, then a BIN chunk).
function readGlb(buf) {
  if (buf.length < 20 || buf.toString('latin1', 0, 4) !== 'glTF') throw new Error('not a GLB');
  const jsonLen = buf.readUInt32LE(12);
  const json = JSON.parse(buf.toString('utf8', 20, 20 + jsonLen));
  const binAt = 20 + jsonLen;
  const bin = binAt + 8 <= buf.length ? buf.subarray(binAt + 8, binAt + 8 + buf.readUInt32LE(binAt)) : Buffer.alloc(0);
  return { json, bin };
}
function writeGlb({ json, bin }) {
  let text = Buffer.from(JSON.stringify(json));
  text = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const chunk = (type, data) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(data.length, 0);
    h.write(type, 4, 'latin1');
    return Buffer.concat([h, data]);
  };
  const body = Buffer.concat([chunk('JSON', text), chunk('BIN\0', bin)]);
  const head = Buffer.alloc(12);
  head.write('glTF', 0, 'latin1');
  head.writeUInt32LE(2, 4);
  head.writeUInt32LE(12 + body.length, 8);
  return Buffer.concat([head, body]);
}

async function get(base, path) {
  const res = await fetch(base + path);
  return { status: res.status, type: res.headers.get('content-type') || '',
           disposition: res.headers.get('content-disposition') || '', body: Buffer.from(await res.arrayBuffer()) };
}

// The source as a GLB with one extra node, which only a template keeps.
execFileSync(meo, ['convert', clip, `${out}/serve_src_plain.glb`]);
const src = readGlb(readFileSync(`${out}/serve_src_plain.glb`));
src.json.nodes.push({ name: 'template_marker', translation: [0, 0, 0] });
src.json.scenes[src.json.scene || 0].nodes.push(src.json.nodes.length - 1);
writeFileSync(`${out}/serve_src.glb`, writeGlb(src));

// A --template that is not there, or does not fit the clip, is refused at start, naming it.
for (const [what, template] of [['missing', `${out}/no_such_template.glb`], ['other rig', `${out}/serve_other_rig.glb`]]) {
  if (what !== 'missing') execFileSync(meo, ['convert', `${dirname(dirname(clip))}/cmu-mb/131_02.bvh`, template]);
  const r = spawnSync(meo, ['serve', clip, '--template', template, '--port', '0'], { encoding: 'utf8', timeout: 30000 });
  check(r.status === 2 && r.stderr.includes(template), `${what} --template is refused: ${r.stderr.trim()}`, failures);
}

const glbs = {};  // name -> bytes, served to the page
const sessions = [];
try {
  for (const [label, input] of [['glb', `${out}/serve_src.glb`], ['bvh', clip]]) {
    const s = await startServe(meo, [input]);
    sessions.push(s);
    const edit = await fetch(`${s.base}/api/edit`, {
      method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ instruction: 'kick higher', from: 0 }),
    }).then((r) => r.json());
    check(edit.index === 1, `${label} clip: "kick higher" made motion_1`, failures);
    for (const i of [0, 1]) {
      const r = await get(s.base, `/api/motions/${i}/glb`);
      check(r.status === 200 && r.body.toString('latin1', 0, 4) === 'glTF' && r.type === 'model/gltf-binary' &&
            r.disposition.includes(`motion_${i}.glb`),
            `${label} clip: GET /api/motions/${i}/glb -> ${r.status}, ${r.body.length} bytes, ${r.type}`, failures);
      glbs[`${label}_${i}`] = r.body;
      writeFileSync(`${out}/serve_${label}_motion_${i}.glb`, r.body);
    }
    const made = readGlb(glbs[`${label}_1`]).json;
    if (label === 'glb') {
      check(made.nodes.some((n) => n.name === 'template_marker'), 'the .glb clip is the template: its extra node is kept', failures);
    } else {
      check(made.skins.length === 1 && made.animations.length === 1 && made.nodes.length > 20,
            `the BVH clip gets meo's own glTF (${made.nodes.length} nodes, one skin, one animation)`, failures);
    }
    glbs[`${label}_windows`] = edit.report.windows;
    glbs[`${label}_key`] = edit.report.keyframes[0];
    glbs[`${label}_fps`] = edit.fps;
    for (const path of ['/api/motions/99/glb', '/api/motions/2/glb']) {
      const r = await get(s.base, path);
      let msg = '';
      try { msg = JSON.parse(r.body.toString()).error; } catch { msg = ''; }
      check(r.status === 404 && /no motion \d+: this session has motions 0 to 1/.test(msg),
            `${label} clip: GET ${path} -> ${r.status} ${msg}`, failures);
    }
  }
} finally {
  for (const s of sessions) s.server.kill('SIGTERM');
}

// A local server for the page: three.js from node_modules and the downloaded GLBs.
const files = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://x');
  if (url.pathname === '/') {
    res.setHeader('Content-Type', 'text/html');
    return res.end(`<!doctype html><script type="importmap">{"imports": {"three": "/three/build/three.module.js"}}</script>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from '/three/examples/jsm/loaders/GLTFLoader.js';
window.THREE = THREE;
window.GLTFLoader = GLTFLoader;
window.ready = true;
</script>`);
  }
  if (url.pathname === '/favicon.ico') {
    res.statusCode = 204;
    return res.end();
  }
  if (url.pathname.startsWith('/glb/') && glbs[url.pathname.slice(5)]) {
    res.setHeader('Content-Type', 'model/gltf-binary');
    return res.end(glbs[url.pathname.slice(5)]);
  }
  if (url.pathname.startsWith('/three/') && !url.pathname.includes('..')) {
    try {
      const body = readFileSync(threeDir + url.pathname.slice(7));
      res.setHeader('Content-Type', 'text/javascript');
      return res.end(body);
    } catch { /* 404 below */ }
  }
  res.statusCode = 404;
  res.end();
});
await new Promise((r) => files.listen(0, '127.0.0.1', r));
const base = `http://127.0.0.1:${files.address().port}`;

const browser = await launch();
try {
  const page = await browser.newPage();
  const errors = watchErrors(page, 'gltf page');
  await page.goto(base + '/', { waitUntil: 'load' });
  await page.waitForFunction(() => window.ready === true, { timeout: 15000 });
  // World positions of every bone of a GLB, played by an AnimationMixer at each time (seconds).
  const play = (name, times) => page.evaluate(async (name, times) => {
    const buf = await fetch(`/glb/${name}`).then((r) => r.arrayBuffer());
    const gltf = await new window.GLTFLoader().parseAsync(buf, '');
    const bones = [];
    gltf.scene.traverse((o) => { if (o.isBone) bones.push(o); });
    const clip = gltf.animations[0];
    const mixer = new window.THREE.AnimationMixer(gltf.scene);
    mixer.clipAction(clip).play();
    const v = new window.THREE.Vector3();
    const at = times.map((t) => {
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      return bones.map((b) => b.getWorldPosition(v).toArray().concat(b.quaternion.toArray()));
    });
    return { animations: gltf.animations.length, duration: clip ? clip.duration : 0, tracks: clip ? clip.tracks.length : 0,
             bones: bones.map((b) => b.name), at };
  }, name, times);
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  for (const label of ['glb', 'bvh']) {
    const fps = glbs[`${label}_fps`], key = glbs[`${label}_key`];
    const w = glbs[`${label}_windows`][0];
    // Outside the edit: the frame half way between the clip's start and the first window.
    const calm = Math.floor(w.first / 2);
    const times = [0.5, 1.0, key / fps, calm / fps];
    const a = await play(`${label}_0`, times), b = await play(`${label}_1`, times);
    check(a.animations === 1 && a.tracks > 10 && a.bones.length > 10,
          `${label}: GLTFLoader reads motion_0 (${a.bones.length} bones, ${a.tracks} tracks, ${a.duration.toFixed(2)} s)`, failures);
    let moved = 0, movedBone = '';
    a.at[0].forEach((p, j) => { const d = dist(p, a.at[1][j]); if (d > moved) { moved = d; movedBone = a.bones[j]; } });
    check(moved > 0.05, `${label}: bones move from 0.5 s to 1.0 s (${movedBone} by ${(moved * 100).toFixed(1)} cm)`, failures);
    // Their own rotations too (local quaternions), not only the root carrying them.
    let turned = 0, turnedBone = '';
    a.at[0].forEach((p, j) => {
      const q = a.at[1][j];
      const dot = Math.min(1, Math.abs(p[3] * q[3] + p[4] * q[4] + p[5] * q[5] + p[6] * q[6]));
      const deg = (2 * Math.acos(dot) * 180) / Math.PI;
      if (j > 0 && deg > turned) { turned = deg; turnedBone = a.bones[j]; }
    });
    check(turned > 10, `${label}: and turn (${turnedBone} by ${turned.toFixed(0)} degrees)`, failures);
    const most = (x, y) => Math.max(...x.map((p, j) => dist(p, y[j])));
    const atKey = most(a.at[2], b.at[2]), atCalm = most(a.at[3], b.at[3]);
    check(atKey > 0.05, `${label}: the edit's GLB differs from the source's at its keyframe ${key} (up to ${(atKey * 100).toFixed(1)} cm)`, failures);
    check(atCalm < 0.002, `${label}: and matches it at frame ${calm}, outside the edit (within ${(atCalm * 1000).toFixed(2)} mm)`, failures);
  }
  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join('; ') : ''}`, failures);
} finally {
  await browser.close();
  files.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
