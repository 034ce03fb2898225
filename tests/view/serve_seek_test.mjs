// meo serve: a seek() made right after an edit is sent lands on that frame of the new motion, once
// the page has switched to it (docs/WEB_EDITOR.md); the same for a seek right after clicking a motion
// in #history. "faster" retimes the clip, so the page's alignment by source time alone would show
// another frame. Checks window.meo.frame(), the frame counter and the timeline's motion.
// node serve_seek_test.mjs MEO CLIP OUTDIR
import { requireChromium, launch, watchErrors, withoutGpuRestartErrors, startServe, check } from './common.mjs';

requireChromium();
const [meo, clip] = process.argv.slice(2);
const failures = [];
const { server, base } = await startServe(meo, [clip]);

const browser = await launch();
try {
  const page = await browser.newPage();
  const errors = watchErrors(page, 'editor');
  await page.goto(base + '/', { waitUntil: 'load' });
  await page.waitForFunction(() => document.querySelectorAll('#history li').length === 1 && window.meo.frameCount() > 0,
                             { timeout: 15000 });
  const shown = () => page.evaluate(() => ({
    frame: window.meo.frame(), count: window.meo.frameCount(), counter: document.getElementById('frame').textContent,
  }));
  const target = 60;
  await page.type('#instruction', 'faster');
  // Send, then seek at once: the edit is still in flight when the seek is made.
  await page.evaluate((f) => { document.getElementById('send').click(); window.meo.seek(f); }, target);
  await page.waitForFunction(() => document.querySelectorAll('#history li').length === 2 && window.meo.lastRoundTripMs > 0 &&
                             !document.getElementById('send').disabled, { timeout: 10000 });
  const s = await page.evaluate(() => fetch('/api/session').then((r) => r.json()));
  const made = s.motions[1];
  check(made && made.frames < s.motions[0].frames, `"faster" made motion_1 (${made && made.frames} of ${s.motions[0].frames} frames)`, failures);
  let now = await shown();
  check(now.count === made.frames, `the page shows motion_1 (${now.count} frames)`, failures);
  check(now.frame === target && now.counter.startsWith(`${target} /`),
        `seek(${target}) right after Send: frame ${now.frame}, counter "${now.counter}"`, failures);
  // What aligning by source time alone would have shown: the frame of motion_1 at motion_0's frame 100.
  const aligned = await page.evaluate((f) => {
    const t = window.meo.sourceTime(0, f);
    let best = 0;
    for (let g = 0; g < window.meo.frameCount(); g++) {
      if (Math.abs(window.meo.sourceTime(1, g) - t) < Math.abs(window.meo.sourceTime(1, best) - t)) best = g;
    }
    return best;
  }, target);
  check(aligned !== target, `(aligned by source time it would have been frame ${aligned})`, failures);

  // Click motion_0 in the history, then seek at once.
  const back = 40;
  await page.evaluate((f) => { document.querySelector('#history li[data-index="0"]').click(); window.meo.seek(f); }, back);
  await page.waitForFunction((n) => window.meo.frameCount() === n, { timeout: 5000 }, s.motions[0].frames);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  now = await shown();
  check(now.frame === back && now.counter.startsWith(`${back} /`),
        `seek(${back}) right after selecting motion_0: frame ${now.frame}, counter "${now.counter}"`, failures);

  // Later seeks are plain seeks.
  await page.evaluate(() => window.meo.seek(7));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  now = await shown();
  check(now.frame === 7 && now.counter.startsWith('7 /'), `a later seek(7): frame ${now.frame}`, failures);
  const kept = await withoutGpuRestartErrors(page, errors);
  check(kept.length === 0, `no console errors${kept.length ? ': ' + kept.join('; ') : ''}`, failures);
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
