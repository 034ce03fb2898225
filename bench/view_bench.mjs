// meo view / meo serve numbers for docs/BENCHMARKS.md: page size and time to first frame for a 3 s
// and a 10-minute clip at 120 fps (made by looping a real clip back and forth), the playback rate
// of the 10-minute page, and the editor's round trip from Send to the new motion drawn.
// node bench/view_bench.mjs [MEO] [CLIP]     (defaults: build/bin/meo, cmu-cc/007_01.bvh)
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { pathToFileURL } from 'node:url';
import { launch } from '../tests/view/common.mjs';

const meo = process.argv[2] || 'build/bin/meo';
const mocap = process.env.MEO_MOCAP_DIR || new URL('../../shared/data/mocap', import.meta.url).pathname;
const clip = process.argv[3] || `${mocap}/cmu-cc/007_01.bvh`;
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
for (const [name, seconds] of [['3 s', 3], ['10 min', 600]]) {
  const bvh = `${dir}/clip_${seconds}.bvh`;
  loopedClip(seconds, bvh);
  const t0 = Date.now();
  execFileSync(meo, ['view', bvh, '-o', `${dir}/view_${seconds}.html`, '--input-fps', '120']);
  const writeMs = Date.now() - t0;
  const size = statSync(`${dir}/view_${seconds}.html`).size;
  const firsts = [];
  let fps = 0;
  for (let run = 0; run < 3; run++) {
    const page = await browser.newPage();
    await page.goto(pathToFileURL(`${dir}/view_${seconds}.html`).href, { waitUntil: 'load', timeout: 60000 });
    await page.waitForFunction(() => window.meo && window.meo.firstFrameAt() > 0, { timeout: 60000 });
    firsts.push(await page.evaluate(() => window.meo.timings()));
    if (run === 0) {
      // Playback: frames drawn per second, and frames of the clip advanced per second, over 1.5 s.
      const r = await page.evaluate(async () => {
        window.meo.seek(0);
        window.meo.play();
        const d0 = window.meo.draws(), f0 = window.meo.frame(), t0 = performance.now();
        await new Promise((res) => setTimeout(res, 1500));
        const dt = (performance.now() - t0) / 1000;
        return { drawn: (window.meo.draws() - d0) / dt, advanced: (window.meo.frame() - f0) / dt };
      });
      fps = r;
    }
    await page.close();
  }
  firsts.sort((a, b) => a.first - b.first);
  rows.push({ name, frames: Math.round(seconds * 120), mb: size / 1e6, writeMs, firstMs: firsts[1], fps });
}
for (const r of rows) {
  console.log(`view ${r.name} (${r.frames} frames at 120 fps): page ${r.mb.toFixed(1)} MB, meo view ${r.writeMs} ms, ` +
              `first frame ${r.firstMs.first.toFixed(0)} ms after navigation (median of 3; HTML parsed at ${r.firstMs.script.toFixed(0)}, motions decoded at ${r.firstMs.decoded.toFixed(0)}), playing: ${r.fps.drawn.toFixed(0)} ` +
              `draws/s, ${r.fps.advanced.toFixed(0)} clip frames/s`);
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
