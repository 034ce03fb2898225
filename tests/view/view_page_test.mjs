// meo view: the page loads from file:// without console errors, draws a non-blank canvas, frame 0
// differs from the middle frame, play() advances frames, the timeline has the edit's windows; the
// floor is at the motions' ground and the camera sees every joint of every shown motion over the
// clip (side by side too, and on a clip whose root starts 3 m from the origin); the page of one
// short clip is at most 1 MB. Writes
// OUTDIR/view_floor.png, view_side.png and view_far.png (docs/view_*.png).
// node view_page_test.mjs MEO CLIP OUTDIR
import { execFileSync } from 'node:child_process';
import { readFileSync, statSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { dirname } from 'node:path';
import { requireChromium, launch, watchErrors, withoutGpuRestartErrors, canvasPixels, foreground, differing, check } from './common.mjs';

requireChromium();
const [meo, clip, out] = process.argv.slice(2);
const failures = [];
const run = (args) => execFileSync(meo, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

run(['edit', clip, 'kick higher', '-o', `${out}/view_edited.bvh`, '--report', `${out}/view_report.json`]);
run(['view', clip, `${out}/view_edited.bvh`, '--report', `${out}/view_report.json`, '-o', `${out}/view.html`]);
run(['edit', clip, 'faster', '-o', `${out}/view_faster.bvh`, '--report', `${out}/view_faster.json`]);
run(['view', clip, `${out}/view_edited.bvh`, `${out}/view_faster.bvh`, '--report', `${out}/view_report.json`,
     '--report', `${out}/view_faster.json`, '-o', `${out}/view_speed.html`]);
console.log(`view.html: ${(statSync(`${out}/view.html`).size / 1e6).toFixed(2)} MB`);
// The page of one short clip: three.js bundled minified and tree-shaken (docs/WEB_EDITOR.md).
run(['view', clip, '-o', `${out}/view_one.html`]);
{
  const size = statSync(`${out}/view_one.html`).size;
  const esbuilt = readFileSync(`${out}/view_one.html`, 'utf8').includes('bundled by meo with esbuild');
  check(size <= 1e6, `the page of ${clip.split('/').pop()} alone is ${(size / 1e6).toFixed(2)} MB (at most 1 MB)` +
        (esbuilt ? '' : ': this meo was built without esbuild (npm ci, then reconfigure)'), failures);
}
// A clip whose root starts 2.96 m from the origin (the farthest in the data).
const far = `${dirname(dirname(clip))}/cmu-daz/indian/15.bvh`;
run(['view', far, '-o', `${out}/view_far.html`]);

// --report alone: the report's program runs again on the clip; the page holds the source and the edit.
run(['view', clip, '--report', `${out}/view_report.json`, '-o', `${out}/view_rerun.html`]);
{
  const html = readFileSync(`${out}/view_rerun.html`, 'utf8');
  const json = html.slice(html.indexOf('<script type="application/json" id="meo-data">') + 46, html.indexOf('</script>', html.indexOf('id="meo-data"')));
  const d = JSON.parse(json);
  check(d.motions.length === 2 && d.motions[1].label === 'kick higher' && d.motions[1].report.ops.length === 1,
        `--report alone re-runs the program (${d.motions.map((m) => m.name).join(', ')})`, failures);
}

// A bad argument is refused with a message naming it.
let refused = '';
try { run(['view', clip, '--report', `${out}/missing.json`, '-o', `${out}/never.html`]); } catch (e) { refused = String(e.stderr); }
check(/missing\.json/.test(refused), 'a missing report is refused, naming the file', failures);

const browser = await launch();
try {
  const page = await browser.newPage();
  const errors = watchErrors(page, 'view');
  await page.goto(pathToFileURL(`${out}/view.html`).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.meo && window.meo.frameCount() > 0 && window.meo.firstFrameAt() > 0,
                             { timeout: 15000 });
  const count = await page.evaluate(() => window.meo.frameCount());
  check(count > 100, `frameCount() = ${count}`, failures);
  check(await page.$('#view canvas') !== null, 'a canvas inside #view', failures);

  // Each picture is read after the page has drawn again since the seek (on a loaded machine the
  // first frame can be an empty scene drawn before the motions were decoded).
  const drawnAfter = async (f) => {
    const before = await page.evaluate((g) => { const d = window.meo.draws(); window.meo.seek(g); return d; }, f);
    await page.waitForFunction((d) => window.meo.draws() > d, { timeout: 15000 }, before);
  };
  await drawnAfter(0);
  // The skeletons must show within 10 s (a loaded machine's software GL can take several draws).
  let first = await canvasPixels(page);
  for (let t = 0; t < 50 && foreground(first) <= 500; ++t) {
    await new Promise((r) => setTimeout(r, 200));
    first = await canvasPixels(page);
  }
  const fg = foreground(first);
  check(fg > 500, `frame 0 draws the skeletons (${fg} of ${first.length / 4} pixels not background)`, failures);
  const mid = Math.floor(count / 2);
  await drawnAfter(mid);
  check(await page.evaluate(() => window.meo.frame()) === mid, `seek(${mid}) shows frame ${mid}`, failures);
  const middle = await canvasPixels(page);
  const diff = differing(first, middle);
  check(diff > 200, `frame 0 and frame ${mid} differ (${diff} pixels)`, failures);

  await page.evaluate(() => { window.meo.seek(0); window.meo.play(); });
  await new Promise((r) => setTimeout(r, 700));
  const played = await page.evaluate(() => { const f = window.meo.frame(); window.meo.pause(); return f; });
  check(played > 5, `play() advanced to frame ${played} in 0.7 s`, failures);

  // Two motions (the source and the edit), and the report's windows drawn on the timeline.
  const names = await page.evaluate(() => window.meo.motions());
  check(names.length === 2, `two motions: ${names.join(', ')}`, failures);
  const timelineLit = await page.evaluate(() => {
    const c = document.getElementById('timeline');
    const d = c.getContext('2d').getImageData(0, 0, c.width, Math.floor(c.height * 0.5)).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 60 || d[i + 1] > 60 || d[i + 2] > 60) n++;
    return n;
  });
  check(timelineLit > 50, `the timeline shows the edit windows and keyframes (${timelineLit} lit pixels)`, failures);

  // The decoded positions are a rigid body: every bone keeps its length (to the 1 mm packing) from
  // frame 0 to the middle frame, and the pelvis stands at a human height above the lowest joint.
  const bones = await page.evaluate((mid) => {
    const parents = JSON.parse(document.getElementById('meo-data').textContent).skeleton.parents;
    const len = (f, j) => {
      const a = window.meo.position(0, f, j), b = window.meo.position(0, f, parents[j]);
      return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    };
    let worst = 0, lowest = Infinity;
    for (let j = 1; j < parents.length; j++) worst = Math.max(worst, Math.abs(len(0, j) - len(mid, j)));
    for (let j = 0; j < parents.length; j++) lowest = Math.min(lowest, window.meo.position(0, 0, j)[1]);
    return { worst, pelvis: window.meo.position(0, 0, 0)[1] - lowest };
  }, mid);
  check(bones.worst < 0.004, `bone lengths agree between frames to ${(bones.worst * 1000).toFixed(1)} mm`, failures);
  check(bones.pelvis > 0.6 && bones.pelvis < 1.3, `pelvis ${bones.pelvis.toFixed(2)} m above the lowest joint`, failures);

  // Framing: the floor at the lowest joint of the shown motions, every joint in view over the clip;
  // side by side, the motions' bounds apart and still all in view.
  const framed = async (p, label) => {
    const fr = await p.evaluate(() => window.meo.framing());
    check(Math.abs(fr.floor - fr.bounds[1]) < 1e-6, `${label}: the floor at the motions' ground (y = ${fr.floor.toFixed(3)} m)`, failures);
    check(fr.inView >= 0.999, `${label}: ${(fr.inView * 100).toFixed(1)}% of the joints over the clip in view`, failures);
  };
  await page.evaluate(() => window.meo.seek(60));
  await framed(page, 'cmu-cc 007_01');
  await page.screenshot({ path: `${out}/view_floor.png` });
  await page.evaluate(() => window.meo.setSide(true));
  await framed(page, 'side by side');
  await page.screenshot({ path: `${out}/view_side.png` });
  await page.evaluate(() => window.meo.setSide(false));

  // Keyboard: right arrow steps one frame.
  await page.evaluate(() => window.meo.seek(10));
  await page.keyboard.press('ArrowRight');
  check(await page.evaluate(() => window.meo.frame()) === 11, 'ArrowRight steps one frame', failures);
  await page.keyboard.press('Space');
  await new Promise((r) => setTimeout(r, 300));
  check(await page.evaluate(() => window.meo.frame()) > 11, 'space plays', failures);

  // A speed edit is aligned through the time map rebuilt from its report: its last frame shows the
  // source's last moment (an identity map would show the source half way).
  const speed = await browser.newPage();
  const speedErrors = watchErrors(speed, 'speed view');
  await speed.goto(pathToFileURL(`${out}/view_speed.html`).href, { waitUntil: 'load' });
  await speed.waitForFunction(() => window.meo && window.meo.frameCount() > 0, { timeout: 15000 });
  const t = await speed.evaluate(() => {
    const n = window.meo.frameCount();
    return { n, last: window.meo.sourceTime(2, n - 1), src: window.meo.sourceTime(0, 156) };
  });
  check(t.n < count, `"faster" is shorter (${t.n} of ${count} frames)`, failures);
  check(Math.abs(t.last - t.src) < 0.03, `its last frame shows source second ${t.last.toFixed(3)} (the source ends at ${t.src.toFixed(3)})`, failures);
  const speedKept = await withoutGpuRestartErrors(speed, speedErrors);

  const farPage = await browser.newPage();
  const farErrors = watchErrors(farPage, 'far view');
  await farPage.goto(pathToFileURL(`${out}/view_far.html`).href, { waitUntil: 'load' });
  await farPage.waitForFunction(() => window.meo && window.meo.frameCount() > 0 && window.meo.firstFrameAt() > 0,
                                { timeout: 15000 });
  await framed(farPage, 'daz indian/15 (root 3 m from the origin)');
  await farPage.screenshot({ path: `${out}/view_far.png` });
  const farKept = await withoutGpuRestartErrors(farPage, farErrors);

  const kept = (await withoutGpuRestartErrors(page, errors)).concat(speedKept, farKept);
  check(kept.length === 0, `no console errors${kept.length ? ': ' + kept.join('; ') : ''}`, failures);
} finally {
  await browser.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
