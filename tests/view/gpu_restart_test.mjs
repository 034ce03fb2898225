// meo view after Chromium's GPU process dies (a driver reset on a desktop; a loaded CI machine once
// lost it while the first shaders linked): the page sees its WebGL context lost and restored, and
// draws the skeletons again by itself, with no seek or play (docs/WEB_EDITOR.md). The process is
// killed twice: once after the first frame, once while a second page starts. Only this browser's
// own GPU process is killed (a child of its browser process), never another test's.
// node gpu_restart_test.mjs MEO CLIP OUTDIR
import { execFileSync } from 'node:child_process';
import { pathToFileURL } from 'node:url';
import { requireChromium, launch, watchErrors, withoutGpuRestartErrors, canvasPixels, foreground, check } from './common.mjs';

requireChromium();
const [meo, clip, out] = process.argv.slice(2);
const failures = [];
execFileSync(meo, ['view', clip, '-o', `${out}/gpu_restart.html`], { stdio: ['ignore', 'pipe', 'pipe'] });
const url = pathToFileURL(`${out}/gpu_restart.html`).href;

// Kills the GPU process among the descendants of the browser process `browserPid` (Chromium starts
// it from a zygote); true if there was one.
function killGpuProcess(browserPid) {
  const rows = execFileSync('ps', ['-e', '-o', 'pid=,ppid=,args='], { encoding: 'utf8' }).split('\n')
    .map((l) => l.trim().match(/^(\d+)\s+(\d+)\s+(.*)$/)).filter(Boolean)
    .map((m) => ({ pid: Number(m[1]), ppid: Number(m[2]), args: m[3] }));
  const ours = new Set([browserPid]);
  for (let grew = true; grew;) {
    grew = false;
    for (const r of rows) if (ours.has(r.ppid) && !ours.has(r.pid)) { ours.add(r.pid); grew = true; }
  }
  const gpu = rows.filter((r) => ours.has(r.pid) && r.args.includes('--type=gpu-process'));
  for (const r of gpu) process.kill(r.pid, 'SIGKILL');
  return gpu.length > 0;
}

// Exit 77 (ctest skip) when this Chromium cannot show what the test is about: no GPU process of
// its own to kill, or no context restored after that process died.
// A check that already failed is not hidden by the skip.
function skip(why) {
  if (failures.length) {
    console.log(`${failures.length} check(s) failed before: ${why}`);
    process.exit(1);
  }
  console.log(`SKIP: ${why}`);
  process.exit(77);
}

// Waits until the page has seen `n` context losses and a restored context, then until it draws
// the skeletons again by itself.
async function redrawn(page, n) {
  await page.waitForFunction((k) => window.meo.contextLosses() >= k, { timeout: 15000 }, n);
  const restored = await page.waitForFunction(() => !document.querySelector('#view canvas').getContext('webgl2').isContextLost(),
                                              { timeout: 20000 }).then(() => true, () => false);
  if (!restored) skip('this Chromium did not restore the WebGL context within 20 s of its GPU process dying');
  let fg = 0;
  for (let t = 0; t < 50 && fg <= 500; ++t) {
    fg = foreground(await canvasPixels(page));
    if (fg <= 500) await new Promise((r) => setTimeout(r, 200));
  }
  return fg;
}

const browser = await launch();
try {
  const pid = browser.process().pid;
  const page = await browser.newPage();
  const errors = watchErrors(page, 'view');
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.meo && window.meo.firstFrameAt() > 0, { timeout: 15000 });
  const before = foreground(await canvasPixels(page));
  check(before > 500, `the skeletons are drawn (${before} pixels not background)`, failures);
  if (!killGpuProcess(pid)) skip('no GPU process of this browser\'s own to kill (an in-process GPU?)');
  console.log('ok: killed this browser\'s GPU process after the first frame');
  const after = await redrawn(page, 1);
  check(after > 500, `drawn again after the restore, with no seek (${after} pixels not background)`, failures);
  check(await page.evaluate(() => document.getElementById('gpu-lost').hidden), 'the "context lost" notice is hidden again', failures);

  // The second page: the process dies while the page starts (before or while its shaders link).
  const second = await browser.newPage();
  const errors2 = watchErrors(second, 'second view');
  const loading = second.goto(url, { waitUntil: 'load' });
  await second.waitForFunction(() => window.meo !== undefined, { timeout: 15000, polling: 5 });
  check(killGpuProcess(pid), 'killed the GPU process while the second page started', failures);
  await loading;
  const started = await redrawn(second, 1);
  check(started > 500, `the second page draws once restored (${started} pixels not background)`, failures);
  const kept = (await withoutGpuRestartErrors(page, errors)).concat(await withoutGpuRestartErrors(second, errors2));
  check(kept.length === 0, `no other console errors${kept.length ? ': ' + kept.join('; ') : ''}`, failures);
} finally {
  await browser.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
