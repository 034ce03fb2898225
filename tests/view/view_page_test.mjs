// meo view: the page loads from file:// without console errors, draws a non-blank canvas, frame 0
// differs from the middle frame, play() advances frames, the timeline has the edit's windows.
// node view_page_test.mjs MEO CLIP OUTDIR
import { execFileSync } from 'node:child_process';
import { statSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { requireChromium, launch, watchErrors, canvasPixels, foreground, differing, check } from './common.mjs';

requireChromium();
const [meo, clip, out] = process.argv.slice(2);
const failures = [];
const run = (args) => execFileSync(meo, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

run(['edit', clip, 'kick higher', '-o', `${out}/view_edited.bvh`, '--report', `${out}/view_report.json`]);
run(['view', clip, `${out}/view_edited.bvh`, '--report', `${out}/view_report.json`, '-o', `${out}/view.html`]);
console.log(`view.html: ${(statSync(`${out}/view.html`).size / 1e6).toFixed(2)} MB`);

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

  await page.evaluate(() => window.meo.seek(0));
  const first = await canvasPixels(page);
  const fg = foreground(first);
  check(fg > 500, `frame 0 draws the skeletons (${fg} of ${first.length / 4} pixels not background)`, failures);
  const mid = Math.floor(count / 2);
  await page.evaluate((f) => window.meo.seek(f), mid);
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

  // Keyboard: right arrow steps one frame.
  await page.evaluate(() => window.meo.seek(10));
  await page.keyboard.press('ArrowRight');
  check(await page.evaluate(() => window.meo.frame()) === 11, 'ArrowRight steps one frame', failures);
  await page.keyboard.press('Space');
  await new Promise((r) => setTimeout(r, 300));
  check(await page.evaluate(() => window.meo.frame()) > 11, 'space plays', failures);

  check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join('; ') : ''}`, failures);
} finally {
  await browser.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
