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

// The viewer canvas as RGBA bytes after two animation frames (the frame just drawn).
export async function canvasPixels(page) {
  return page.evaluate(async () => {
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const c = document.querySelector('#view canvas');
    const w = 320, h = Math.round((320 * c.height) / c.width);
    const o = document.createElement('canvas');
    o.width = w;
    o.height = h;
    const g = o.getContext('2d');
    g.drawImage(c, 0, 0, w, h);
    return Array.from(g.getImageData(0, 0, w, h).data);
  });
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
