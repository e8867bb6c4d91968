// End to end: `limner serve` with the demo scene, driven in Debian's headless Chromium by
// playwright-core. Opens the page, waits for the fully refined preview, checks the paint
// picker, moves a slider and sees a new image, saves tuned.json and finds the value in it,
// resets the value, orbits the camera with the mouse, and saves over the file keeping a backup.
//   node tests/e2e/serve_e2e.mjs path/to/limner
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const CHROMIUM = '/usr/bin/chromium';
const TOTAL_TIMEOUT_MS = 240_000;
const STEP_TIMEOUT_MS = 90_000;
const SLIDER = '/styles/watercolor/layers/0/k_diffuse';
const PAINT = '/styles/watercolor/layers/0/paint';

const started = Date.now();
const log = (message) => console.log(`[${((Date.now() - started) / 1000).toFixed(1)} s] ${message}`);
class Failure extends Error {}
const check = (condition, message) => { if (!condition) throw new Failure(message); };

const getAt = (root, pointer) => pointer.slice(1).split('/')
  .reduce((node, token) => (node !== null && typeof node === 'object' && token in node ? node[token] : undefined), root);

let server = null;
let browser = null;
let folder = null;
let serverOutput = '';

function cleanUp() {
  if (server && server.exitCode === null && server.signalCode === null) server.kill('SIGKILL');
  if (folder) fs.rmSync(folder, { recursive: true, force: true });
}

// Whatever hangs, the server and the browser go: playwright closes the browsers it
// launched when this process exits.
const watchdog = setTimeout(() => {
  console.error(`FAIL: the test ran past ${TOTAL_TIMEOUT_MS / 1000} s`);
  if (serverOutput) console.error(`server output:\n${serverOutput.slice(-4000)}`);
  cleanUp();
  process.exit(1);
}, TOTAL_TIMEOUT_MS);
watchdog.unref();

function startServer(limner, cwd) {
  return new Promise((resolve, reject) => {
    server = spawn(limner, ['serve', '--port', '0'], { cwd, stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '';
    const timer = setTimeout(() => reject(new Failure(`limner serve printed no URL within 60 s:\n${serverOutput}`)), 60_000);
    server.stdout.on('data', (chunk) => {
      stdout += chunk;
      serverOutput += chunk;
      const match = /limner: serving (.*) at (http:\/\/\S+)/.exec(stdout);
      if (match) { clearTimeout(timer); resolve({ source: match[1], url: match[2] }); }
    });
    server.stderr.on('data', (chunk) => { serverOutput += chunk; });
    server.on('error', (error) => { clearTimeout(timer); reject(new Failure(`cannot start ${limner}: ${error.message}`)); });
    server.on('exit', (code, signal) => {
      clearTimeout(timer);
      reject(new Failure(`limner serve exited (code ${code}, signal ${signal}) before printing its URL:\n${serverOutput}`));
    });
  });
}

async function api(url, pathname) {
  const response = await fetch(new URL(pathname, url));
  check(response.ok, `GET ${pathname} answered ${response.status}`);
  return response.json();
}

// The preview's bytes, read back from the page (the <img> shows a blob: URL).
async function previewBytes(page) {
  return page.evaluate(async () => {
    const response = await fetch(document.getElementById('preview').src);
    const bytes = new Uint8Array(await response.arrayBuffer());
    let text = '';
    for (const b of bytes) text += String.fromCharCode(b);
    return btoa(text);
  });
}

// Waits until the preview shows the last level of a generation newer than `after`.
async function waitForFinal(page, lastLevel, after) {
  await page.waitForFunction(([level, generation]) => {
    const img = document.getElementById('preview');
    return img.dataset.level === String(level) && Number(img.dataset.generation) > generation && img.complete;
  }, [lastLevel, after], { timeout: STEP_TIMEOUT_MS, polling: 50 });
  return Number(await page.getAttribute('#preview', 'data-generation'));
}

async function save(page, file, overwrite) {
  await page.fill('#save-path', file);
  await page.setChecked('#save-overwrite', overwrite);
  await page.evaluate(() => { document.getElementById('save-result').textContent = ''; });
  await page.click('#save');
  await page.waitForFunction(() => {
    const result = document.getElementById('save-result');
    return result.classList.contains('ok') || result.classList.contains('failed');
  }, null, { timeout: STEP_TIMEOUT_MS });
  const text = await page.textContent('#save-result');
  check(await page.evaluate(() => document.getElementById('save-result').classList.contains('ok')), `Save failed: ${text}`);
  return text;
}

async function main() {
  const limner = process.argv[2];
  check(limner, 'usage: node tests/e2e/serve_e2e.mjs path/to/limner');
  check(fs.existsSync(limner), `no limner binary at ${limner}`);
  check(fs.existsSync(CHROMIUM), `${CHROMIUM} is missing: run scripts/install-deps.sh (Debian package chromium)`);
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (error) {
    throw new Failure(`playwright-core is not installed in tests/e2e/node_modules (${error.message}): ` +
      'run scripts/install-deps.sh, or npm ci --prefix tests/e2e');
  }

  folder = fs.mkdtempSync(path.join(os.tmpdir(), 'limner-e2e-'));
  const { source, url } = await startServer(path.resolve(limner), folder);
  log(`limner serve: ${source} at ${url} (cwd ${folder})`);
  const initial = await api(url, '/api/scene');
  const lastLevel = initial.levels.length - 1;
  const sliderEntry = initial.schema.find((e) => e.path === SLIDER);
  check(sliderEntry, `the schema has no entry ${SLIDER}`);

  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const pageErrors = [];
  page.on('pageerror', (error) => pageErrors.push(error.message));
  await page.goto(url);

  // 1. The page builds its panel and refines the preview to the last level.
  const generation0 = await waitForFinal(page, lastLevel, -1);
  const before = await previewBytes(page);
  check(before.length > 100, 'the preview image is empty');
  log(`final preview level ${lastLevel} of generation ${generation0}: ${before.length} base64 bytes; ` +
    `status "${await page.textContent('#status')}"`);

  // 2. The paint picker shows every paint as a swatch, the layer's paint highlighted.
  const picker = `.entry[data-entry="${PAINT}"]`;
  const swatches = await page.locator(`${picker} .swatch`).count();
  check(swatches === initial.paints.length && swatches >= 12, `paint picker shows ${swatches} swatches, expected ${initial.paints.length}`);
  const current = await page.locator(`${picker} .swatch.current`).getAttribute('data-paint');
  check(current === getAt(initial.document, PAINT), `highlighted paint ${current}, the document has ${getAt(initial.document, PAINT)}`);
  check(await page.locator(`${picker} .swatch`).first().getAttribute('title'), 'swatches have no name on hover');
  log(`paint picker: ${swatches} swatches, ${current} highlighted`);

  // 3. Move the slider: a new generation with different pixels.
  const slider = page.locator(`input[type=range][data-path="${SLIDER}"]`);
  const lo = sliderEntry.slider_min, hi = sliderEntry.slider_max;
  const old = getAt(initial.document, SLIDER) ?? sliderEntry.default;
  const wanted = Math.abs(old - (lo + 0.8 * (hi - lo))) > 0.1 * (hi - lo) ? lo + 0.8 * (hi - lo) : lo + 0.2 * (hi - lo);
  // The range input snaps to its step: the value the page sends is what it reads back.
  const value = await slider.evaluate((input, v) => {
    input.value = String(v);
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.dispatchEvent(new Event('change', { bubbles: true }));
    return Number(input.value);
  }, wanted);
  check(Math.abs(value - old) > 1e-9, `the slider did not move (${old} → ${value})`);
  const generation1 = await waitForFinal(page, lastLevel, generation0);
  const after = await previewBytes(page);
  check(after !== before, `the preview did not change after ${SLIDER}: ${old} → ${value}`);
  check(await page.locator(`.entry[data-entry="${SLIDER}"].changed`).count() === 1 || Math.abs(value - sliderEntry.default) < 1e-12,
    'the changed value has no mark');
  log(`${SLIDER}: ${old} → ${value}; generation ${generation1} shows a different image`);

  // 4. Save to a new file: the value is in it.
  const saved = await save(page, 'tuned.json', false);
  const tunedPath = path.join(folder, 'tuned.json');
  check(fs.existsSync(tunedPath), `Save said "${saved}" but ${tunedPath} does not exist`);
  const tuned = JSON.parse(fs.readFileSync(tunedPath, 'utf8'));
  const savedValue = getAt(tuned, SLIDER);
  check(typeof savedValue === 'number' && Math.abs(savedValue - value) < 1e-9, `tuned.json has ${SLIDER} = ${savedValue}, expected ${value}`);
  log(`saved: "${saved}"; tuned.json has ${SLIDER} = ${savedValue}`);

  // 5. Reset removes the key from the document (the default takes over).
  await page.click(`[data-reset="${SLIDER}"]`);
  const generation2 = await waitForFinal(page, lastLevel, generation1);
  const reset = await api(url, '/api/scene');
  check(reset.generation >= generation2, `the server is at generation ${reset.generation}, the page showed ${generation2}`);
  check(getAt(reset.document, SLIDER) === undefined, `after reset the document still has ${SLIDER} = ${getAt(reset.document, SLIDER)}`);
  check(await page.locator(`.entry[data-entry="${SLIDER}"].present`).count() === 0, 'the reset entry still looks set');
  log(`reset: ${SLIDER} removed (generation ${generation2})`);

  // 6. Orbit: a left drag on the preview moves document.camera.position, keeping look_at.
  const box = await page.locator('#preview').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width / 2 + 10 * i, box.y + box.height / 2 + 3 * i);
  await page.mouse.up();
  const generation3 = await waitForFinal(page, lastLevel, generation2);
  const orbited = await api(url, '/api/scene');
  const p0 = initial.camera.position, p1 = orbited.document.camera.position;
  check(Array.isArray(p1) && p1.some((x, i) => Math.abs(x - p0[i]) > 1e-3), `the drag did not move the camera: ${JSON.stringify(p1)}`);
  const distance = (a, b) => Math.hypot(...a.map((x, i) => x - b[i]));
  const l0 = initial.camera.look_at, l1 = orbited.document.camera.look_at;
  check(distance(l0, l1) < 1e-6, `orbit moved look_at: ${JSON.stringify(l0)} → ${JSON.stringify(l1)}`);
  check(Math.abs(distance(p0, l0) - distance(p1, l1)) < 1e-3, 'orbit changed the distance to look_at');
  log(`orbit: camera ${JSON.stringify(p0)} → ${JSON.stringify(p1)} (generation ${generation3})`);

  // 7. Save over tuned.json: the old file is kept as tuned.json.bak.
  const overwritten = await save(page, 'tuned.json', true);
  const backup = path.join(folder, 'tuned.json.bak');
  check(fs.existsSync(backup), `Save over tuned.json said "${overwritten}" but kept no tuned.json.bak`);
  check(Math.abs(getAt(JSON.parse(fs.readFileSync(backup, 'utf8')), SLIDER) - value) < 1e-9, 'tuned.json.bak is not the first save');
  check(getAt(JSON.parse(fs.readFileSync(tunedPath, 'utf8')), SLIDER) === undefined, 'the second save still has the reset value');
  log(`saved over: "${overwritten}"`);

  check(pageErrors.length === 0, `the page threw: ${pageErrors.join('; ')}`);
  const errorBar = await page.locator('#error').isVisible();
  check(!errorBar, `the page shows an error: ${await page.textContent('#error')}`);
}

let failed = false;
try {
  await main();
  log('PASS: limner serve in Chromium tunes, renders, resets, orbits and saves');
} catch (error) {
  failed = true;
  console.error(`FAIL: ${error instanceof Failure ? error.message : error.stack}`);
  if (serverOutput) console.error(`server output (last 4000 characters):\n${serverOutput.slice(-4000)}`);
} finally {
  if (browser) await Promise.race([browser.close().catch(() => {}), new Promise((r) => setTimeout(r, 10_000))]);
  if (server && server.exitCode === null && server.signalCode === null) {
    const exited = new Promise((r) => server.once('exit', r));
    server.kill('SIGTERM');
    await Promise.race([exited, new Promise((r) => setTimeout(r, 5000))]);
  }
  cleanUp();
}
process.exit(failed ? 1 : 0);
