// meo serve: the web editor. Starts `meo serve` on a free 127.0.0.1 port, sends "kick higher" from the
// page, checks the new motion, its program and checks appear in #history within 5 s, that editing
// motion_0 again branches, that two tabs at once are safe, and that the server refuses oversized
// requests and path traversal with 4xx. Writes OUTDIR/editor.png (docs/editor.png).
// node editor_test.mjs MEO CLIP OUTDIR
import { spawn } from 'node:child_process';
import http from 'node:http';
import { requireChromium, launch, watchErrors, withoutGpuRestartErrors, canvasPixels, foreground, check } from './common.mjs';

requireChromium();
const [meo, clip, out] = process.argv.slice(2);
const failures = [];

const server = spawn(meo, ['serve', clip, '--port', '0', '--context', 'a person kicks'], { stdio: ['ignore', 'pipe', 'pipe'] });
let serverErr = '';
server.stderr.on('data', (d) => { serverErr += d; });
const port = await new Promise((resolve, reject) => {
  let text = '';
  const timer = setTimeout(() => reject(new Error(`meo serve did not start: ${text} ${serverErr}`)), 60000);
  server.stdout.on('data', (d) => {
    text += d;
    const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(text);
    if (m) { clearTimeout(timer); resolve(Number(m[1])); }
  });
  server.on('exit', (code) => reject(new Error(`meo serve exited with ${code}: ${serverErr}`)));
});
const base = `http://127.0.0.1:${port}`;

// A raw request: the path goes out exactly as written (no URL normalisation).
function raw(method, path, body, headers) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: '127.0.0.1', port, method, path,
                               headers: headers || (body ? { 'Content-Type': 'application/json' } : {}) },
      (res) => {
        let text = '';
        res.on('data', (d) => { text += d; });
        res.on('end', () => resolve({ status: res.statusCode, text }));
      });
    req.on('error', (e) => resolve({ status: 0, text: String(e) }));
    if (body) req.write(body);
    req.end();
  });
}

async function historyCount(page) {
  return page.$$eval('#history li', (l) => l.length);
}

async function sendFrom(page, index, instruction) {
  await page.click(`#history li[data-index="${index}"]`);
  await page.waitForSelector(`#history li.selected[data-index="${index}"]`);
  await page.$eval('#instruction', (e) => { e.value = ''; });
  await page.type('#instruction', instruction);
  const before = await historyCount(page);
  const t0 = Date.now();
  await page.click('#send');
  await page.waitForFunction((n) => document.querySelectorAll('#history li').length > n, { timeout: 5000 }, before);
  await page.waitForFunction(() => window.meo.lastRoundTripMs > 0 && !document.getElementById('send').disabled,
                             { timeout: 5000 });
  return Date.now() - t0;
}

const browser = await launch();
try {
  const page = await browser.newPage();
  const errors = watchErrors(page, 'tab 1');
  await page.goto(base + '/', { waitUntil: 'load' });
  await page.waitForFunction(() => document.querySelectorAll('#history li').length === 1 && window.meo.frameCount() > 0,
                             { timeout: 15000 });
  check(await page.$('#view canvas') !== null, 'the editor has a canvas inside #view', failures);
  check(foreground(await canvasPixels(page)) > 500, 'the editor draws motion_0', failures);

  // 1. "kick higher" on motion_0.
  const ms = await sendFrom(page, 0, 'kick higher');
  check(await historyCount(page) === 2, `"kick higher" made motion_1 (${ms} ms from the click)`, failures);
  const trip = await page.evaluate(() => window.meo.lastRoundTripMs);
  console.log(`round trip send -> motion drawn: ${trip.toFixed(0)} ms`);
  const program = await page.$eval('#program', (e) => e.value);
  check(/load_motion\("motion_0"\)/.test(program) && /save_motion\("motion_1"\)/.test(program),
        'its program is shown', failures);
  const report = await page.$eval('#report', (e) => e.textContent);
  check(/pass|FAIL/.test(report) && /windows/.test(report), `its checks are shown: ${report.slice(0, 120)}`, failures);
  const li1 = await page.$eval('#history li[data-index="1"]', (e) => e.textContent);
  check(/kick higher/.test(li1) && /checks/.test(li1), `history line: ${li1}`, failures);
  // The picture for docs/editor.png: at the edit's keyframe, where the edit and the source differ.
  const key = JSON.parse((await raw('GET', '/api/session')).text).motions[1].report.keyframes[0];
  await page.evaluate((f) => window.meo.seek(f), key);
  await canvasPixels(page);
  await page.screenshot({ path: `${out}/editor.png` });

  // 2. Editing motion_1, then motion_0 again: motion_3 branches from motion_0.
  await sendFrom(page, 1, 'kick higher');
  await sendFrom(page, 0, 'faster');
  const s = JSON.parse((await raw('GET', '/api/session')).text);
  const from = s.motions.map((m) => m.loaded_from);
  check(JSON.stringify(from) === JSON.stringify([-1, 0, 1, 0]), `loaded_from of each motion: ${from}`, failures);
  check(await historyCount(page) === 4, 'four motions listed', failures);

  // The selected motion is the one drawn, with the source.
  check(await page.evaluate(() => window.meo.motions().length) >= 2, 'the selected motion is drawn with motion_0', failures);

  // 3. Two tabs editing at once.
  const page2 = await browser.newPage();
  const errors2 = watchErrors(page2, 'tab 2');
  await page2.goto(base + '/', { waitUntil: 'load' });
  await page2.waitForFunction(() => document.querySelectorAll('#history li').length === 4, { timeout: 15000 });
  const both = await Promise.all([
    page.evaluate(() => fetch('/api/edit', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ instruction: 'kick higher', from: 0 }) }).then((r) => r.json())),
    page2.evaluate(() => fetch('/api/edit', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify({ instruction: 'slower', from: 0 }) }).then((r) => r.json())),
  ]);
  const indices = both.map((e) => e.index).sort();
  check(JSON.stringify(indices) === '[4,5]', `two tabs at once got motions ${indices}`, failures);
  const after = JSON.parse((await raw('GET', '/api/session')).text);
  check(after.motions.length === 6 && after.motions.every((m, i) => m.index === i && m.name === `motion_${i}`),
        'the session has six consistent motions', failures);
  await page2.waitForFunction(() => document.querySelectorAll('#history li').length === 6, { timeout: 5000 });
  check(true, "tab 2 lists tab 1's motions", failures);
  await sendFrom(page2, 5, 'kick higher');
  check(await historyCount(page2) === 7, 'tab 2 sees every motion after its edit', failures);

  // Downloads are made in memory, by index.
  const bvh = await raw('GET', '/api/motions/1/bvh');
  check(bvh.status === 200 && bvh.text.startsWith('HIERARCHY'), 'motion_1 downloads as BVH', failures);

  // 4. Refusals.
  for (const path of ['/../../etc/passwd', '/%2e%2e/%2e%2e/etc/passwd', '/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd',
                      '/api/motions/..%2f..%2fetc%2fpasswd', '/api/motions/1/../../../etc/passwd', '/api/motions/99',
                      '/api/motions/-1/bvh']) {
    const r = await raw('GET', path);
    check(r.status >= 400 && r.status < 500 && !r.text.includes('root:'), `GET ${path} -> ${r.status}`, failures);
  }
  const big = JSON.stringify({ instruction: 'x'.repeat(3 << 20) });
  const r413 = await raw('POST', '/api/edit', big);
  check(r413.status === 413, `a 3 MiB request -> ${r413.status}`, failures);
  const rLong = await raw('POST', '/api/edit', JSON.stringify({ instruction: 'x'.repeat(10000) }));
  check(rLong.status === 413, `a 10000-byte instruction -> ${rLong.status}`, failures);
  const rBad = await raw('POST', '/api/edit', '{not json');
  check(rBad.status === 400, `malformed JSON -> ${rBad.status}`, failures);
  const rFrom = await raw('POST', '/api/edit', JSON.stringify({ instruction: 'kick higher', from: 42 }));
  check(rFrom.status === 404, `"from": 42 -> ${rFrom.status}`, failures);
  const rProg = await raw('POST', '/api/run', JSON.stringify({ program: 'import os' }));
  check(rProg.status === 422, `a bad program -> ${rProg.status}: ${rProg.text.slice(0, 80)}`, failures);

  // Requests other sites could make: a plain-text POST (a cross-site form), a foreign Host (DNS rebinding).
  const rText = await raw('POST', '/api/edit', JSON.stringify({ instruction: 'kick higher' }), { 'Content-Type': 'text/plain' });
  check(rText.status === 415, `a text/plain POST -> ${rText.status}`, failures);
  const rHost = await raw('GET', '/api/session', null, { Host: 'evil.example:80' });
  check(rHost.status === 403, `a foreign Host header -> ${rHost.status}`, failures);
  const countNow = JSON.parse((await raw('GET', '/api/session')).text).motions.length;
  check(countNow === 7, `refused requests changed nothing (${countNow} motions)`, failures);

  const all = (await withoutGpuRestartErrors(page, errors)).concat(await withoutGpuRestartErrors(page2, errors2));
  check(all.length === 0, `no console errors${all.length ? ': ' + all.join('; ') : ''}`, failures);
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
