// Shared by the viewer and editor tests (docs/WEB_EDITOR.md): finds Chromium, launches it headless
// through puppeteer-core (never downloads a browser), reads the viewer's canvas pixels.
import { existsSync } from 'node:fs';
import puppeteer from 'puppeteer-core';

export const CHROMIUM = process.env.MEO_CHROMIUM || '/usr/bin/chromium';

// Exit 77 (ctest skip) only when the browser is absent.
export function requireChromium() {
  if (!existsSync(CHROMIUM)) {
    console.log(`SKIP: ${CHROMIUM} not found`);
    process.exit(77);
  }
}

export async function launch() {
  return puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--headless=new', '--no-sandbox', '--use-gl=swiftshader', '--enable-unsafe-swiftshader',
           '--window-size=1280,800', '--allow-file-access-from-files'],
    defaultViewport: { width: 1280, height: 800 },
  });
}

// Console errors and uncaught exceptions of a page, collected as they happen.
export function watchErrors(page, label) {
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`${label}: console error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`${label}: page error: ${e.stack || e.message}`));
  return errors;
}

// The viewer canvas as RGBA bytes after two animation frames (the frame just drawn; a lost context is
// waited for), 320 pixels
// wide, top row first. It reads the WebGL drawing buffer itself (the viewer keeps it): a copy drawn
// onto a 2D canvas reads back blank after Chromium's GPU process has restarted.
export async function canvasPixels(page) {
  return page.evaluate(async () => {
    const c = document.querySelector('#view canvas');
    const gl = c.getContext('webgl2');
    const frame = () => new Promise((r) => requestAnimationFrame(r));
    for (let t = performance.now(); gl.isContextLost() && performance.now() - t < 10000;) await frame();
    await frame();
    await frame();
    if (gl.isContextLost()) throw new Error('the WebGL context stayed lost for 10 s');
    const W = gl.drawingBufferWidth, H = gl.drawingBufferHeight;
    const all = new Uint8Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.UNSIGNED_BYTE, all);
    const w = 320, h = Math.round((320 * H) / W);
    const px = new Array(w * h * 4);
    for (let y = 0; y < h; y++) {
      const sy = H - 1 - Math.floor(((y + 0.5) * H) / h);
      for (let x = 0; x < w; x++) {
        const s = (sy * W + Math.floor(((x + 0.5) * W) / w)) * 4, d = (y * w + x) * 4;
        px[d] = all[s]; px[d + 1] = all[s + 1]; px[d + 2] = all[s + 2]; px[d + 3] = all[s + 3];
      }
    }
    return px;
  });
}

// Console errors a restart of Chromium's GPU process causes (seen on a loaded CI machine, and made
// by killing that process): three.js reports each program whose link the dead process answered,
// with an empty program log. They are dropped only when the page saw its WebGL context lost
// (window.meo.contextLosses()); the checks after still need the restored page to draw.
export async function withoutGpuRestartErrors(page, errors) {
  const losses = await page.evaluate(() => (window.meo && window.meo.contextLosses ? window.meo.contextLosses() : 0));
  if (!losses) return errors;
  const restart = /THREE\.WebGLProgram: Shader Error \d+ - VALIDATE_STATUS false\s+Material Name: [^\n]*\nMaterial Type: \w+\s+Program Info Log:\s*$/;
  const kept = errors.filter((e) => !restart.test(e.replace(/^[^:]*: console error: /, '')));
  console.log(`note: the WebGL context was lost ${losses} time(s) (Chromium's GPU process restarted); ` +
              `${errors.length - kept.length} shader error(s) from the dead process are not counted`);
  return kept;
}

// Pixels that differ from the most common colour (the background), and between two pictures.
export function foreground(px) {
  const counts = new Map();
  for (let i = 0; i < px.length; i += 4) {
    const k = (px[i] << 16) | (px[i + 1] << 8) | px[i + 2];
    counts.set(k, (counts.get(k) || 0) + 1);
  }
  let bg = 0, best = -1;
  for (const [k, n] of counts) if (n > best) { best = n; bg = k; }
  let fg = 0;
  for (let i = 0; i < px.length; i += 4) {
    const k = (px[i] << 16) | (px[i + 1] << 8) | px[i + 2];
    if (k !== bg) fg++;
  }
  return fg;
}

export function differing(a, b) {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30) n++;
  }
  return n;
}

export function check(cond, message, failures) {
  if (cond) console.log(`ok: ${message}`);
  else { console.log(`FAIL: ${message}`); failures.push(message); }
}

// Starts `meo serve ARGS --port 0` and resolves to { server, port, base } once it listens.
export async function startServe(meo, args) {
  const { spawn } = await import('node:child_process');
  const server = spawn(meo, ['serve', ...args, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let err = '';
  server.stderr.on('data', (d) => { err += d; });
  const port = await new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`meo serve did not start: ${text} ${err}`)), 60000);
    server.stdout.on('data', (d) => {
      text += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(text);
      if (m) { clearTimeout(timer); resolve(Number(m[1])); }
    });
    server.on('exit', (code) => { clearTimeout(timer); reject(new Error(`meo serve exited with ${code}: ${err}`)); });
  });
  return { server, port, base: `http://127.0.0.1:${port}` };
}
