// meo view / meo serve numbers for docs/BENCHMARKS.md: page size and time to first frame for a 3 s,
// a 10 s and a 10-minute clip at 120 fps (made by looping a real clip back and forth), the playback
// rate, and the editor's round trip from Send to the new motion drawn. With --before OLD_MEO the
// pages of another meo (an older build) are measured in the same run, in turn with this one's.
// node bench/view_bench.mjs [MEO] [CLIP] [--before OLD_MEO] [--no-editor]
//   (defaults: build/bin/meo, cmu-cc/007_01.bvh)
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { pathToFileURL } from 'node:url';
import { launch } from '../tests/view/common.mjs';

const argv = process.argv.slice(2);
const flag = (name) => { const i = argv.indexOf(name); return i < 0 ? null : argv.splice(i, name === '--before' ? 2 : 1).slice(-1)[0]; };
const before = flag('--before');
const noEditor = flag('--no-editor') !== null;
const meo = argv[0] || 'build/bin/meo';
const mocap = process.env.MEO_MOCAP_DIR || new URL('../../shared/data/mocap', import.meta.url).pathname;
const clip = argv[1] || `${mocap}/cmu-cc/007_01.bvh`;
const builds = before ? [['before', before], ['after', meo]] : [['this', meo]];
const dir = mkdtempSync(`${tmpdir()}/meo-view-bench-`);

// A BVH of `seconds` at 120 fps: the clip's frames forwards then backwards, over and over.
function loopedClip(seconds, path) {
  const text = readFileSync(clip, 'utf8');
  const at = text.indexOf('MOTION');
  const lines = text.slice(at).split('\n').slice(3).filter((l) => l.trim().length);
  const pingpong = lines.concat(lines.slice(1, -1).reverse());
  const n = Math.round(seconds * 120);
  const out = [];
  for (let i = 0; i < n; i++) out.push(pingpong[i % pingpong.length]);
  writeFileSync(path, `${text.slice(0, at)}MOTION\nFrames: ${n}\nFrame Time: ${1 / 120}\n${out.join('\n')}\n`);
}

const browser = await launch();
const rows = [];
for (const [name, seconds] of [['3 s', 3], ['10 s', 10], ['10 min', 600]]) {
  const bvh = `${dir}/clip_${seconds}.bvh`;
  loopedClip(seconds, bvh);
  for (const [build, bin] of builds) {
    const html = `${dir}/view_${build}_${seconds}.html`;
    const t0 = Date.now();
    execFileSync(bin, ['view', bvh, '-o', html, '--input-fps', '120']);
    const writeMs = Date.now() - t0;
    const size = statSync(html).size;
    rows.push({ name, build, html, frames: Math.round(seconds * 120), mb: size / 1e6, writeMs, firsts: [], fps: null });
  }
}
// Five loads of each page, the builds' pages in turn, so that load on the machine falls on both alike.
for (let run = 0; run < 5; run++) {
  for (const r of rows) {
    const page = await browser.newPage();
    await page.goto(pathToFileURL(r.html).href, { waitUntil: 'load', timeout: 60000 });
    await page.waitForFunction(() => window.meo && window.meo.firstFrameAt() > 0, { timeout: 60000 });
    r.firsts.push(await page.evaluate(() => window.meo.timings()));
    if (run === 0) {
      // Playback: frames drawn per second, and frames of the clip advanced per second, over 1.5 s.
      r.fps = await page.evaluate(async () => {
        window.meo.seek(0);
        window.meo.play();
        const d0 = window.meo.draws(), f0 = window.meo.frame(), t0 = performance.now();
        await new Promise((res) => setTimeout(res, 1500));
        const dt = (performance.now() - t0) / 1000;
        return { drawn: (window.meo.draws() - d0) / dt, advanced: (window.meo.frame() - f0) / dt };
      });
    }
    await page.close();
  }
}
for (const r of rows) {
  r.firsts.sort((a, b) => a.first - b.first);
  const m = r.firsts[2];
  console.log(`view ${r.name} (${r.frames} frames at 120 fps), ${r.build}: page ${r.mb.toFixed(2)} MB, meo view ${r.writeMs} ms, ` +
              `first frame ${m.first.toFixed(0)} ms after navigation (median of 5, min ${r.firsts[0].first.toFixed(0)}, ` +
              `max ${r.firsts[4].first.toFixed(0)}; script started at ${m.script.toFixed(0)}, motions decoded at ` +
              `${m.decoded.toFixed(0)}), playing: ${r.fps.drawn.toFixed(0)} draws/s, ${r.fps.advanced.toFixed(0)} clip frames/s`);
}
if (before) {
  for (const name of ['3 s', '10 s', '10 min']) {
    const [b, a] = ['before', 'after'].map((k) => rows.find((r) => r.name === name && r.build === k));
    console.log(`view ${name}: page ${(b.mb / a.mb).toFixed(2)}x smaller, first frame ${(b.firsts[2].first / a.firsts[2].first).toFixed(2)}x sooner`);
  }
}
if (noEditor) {
  await browser.close();
  process.exit(0);
}

// The editor: Send -> the new motion drawn, five edits from motion_0.
const server = spawn(meo, ['serve', clip, '--port', '0', '--infiller', 'diffusion'], { stdio: ['ignore', 'pipe', 'inherit'] });
const port = await new Promise((resolve) => {
  let text = '';
  server.stdout.on('data', (d) => {
    text += d;
    const m = /127\.0\.0\.1:(\d+)\//.exec(text);
    if (m) resolve(Number(m[1]));
  });
});
const page = await browser.newPage();
await page.goto(`http://127.0.0.1:${port}/`);
await page.waitForFunction(() => document.querySelectorAll('#history li').length === 1 && window.meo.frameCount() > 0);
const trips = [], infill = [];
for (let i = 0; i < 5; i++) {
  await page.click('#history li[data-index="0"]');
  await page.$eval('#instruction', (e) => { e.value = 'kick higher'; });
  const before = await page.$$eval('#history li', (l) => l.length);
  await page.evaluate(() => { window.meo.lastRoundTripMs = 0; });
  await page.click('#send');
  await page.waitForFunction((n) => document.querySelectorAll('#history li').length > n && window.meo.lastRoundTripMs > 0,
                             { timeout: 20000 }, before);
  trips.push(await page.evaluate(() => window.meo.lastRoundTripMs));
  const s = await page.evaluate(() => fetch('/api/session').then((r) => r.json()));
  const rep = s.motions[s.motions.length - 1].report;
  infill.push(`${rep.infiller} ${rep.milliseconds.total.toFixed(0)} ms`);
}
server.kill('SIGTERM');
await browser.close();
const sorted = [...trips].sort((a, b) => a - b);
console.log(`editor round trip (Send -> new motion drawn), "kick higher" x5: median ${sorted[2].toFixed(0)} ms, ` +
            `min ${sorted[0].toFixed(0)}, max ${sorted[4].toFixed(0)} (edits: ${infill.join(', ')})`);
