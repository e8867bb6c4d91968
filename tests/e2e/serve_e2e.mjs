// End to end: `limner serve` with the demo scene, driven in Debian's headless Chromium by
// playwright-core. Opens the page, waits for the fully refined preview, checks the paint
// picker, moves a slider and sees a new image, saves tuned.json and finds the value in it,
// resets the value, orbits the camera with the mouse, and saves over the file keeping a backup;
// a colour derived from others (render.background) reads "auto".
// Then, on a small scene of its own with a phong style: switches the look to watercolor and
// a light's type, edits a layer of the new look, marks an animated key, and has an error
// marked on the control it names.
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

const servers = [];
let browser = null;
let folder = null;
let serverOutput = '';

const running = (server) => server.exitCode === null && server.signalCode === null;

function cleanUp() {
  for (const server of servers) if (running(server)) server.kill('SIGKILL');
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

function startServer(limner, cwd, scene = []) {
  return new Promise((resolve, reject) => {
    const server = spawn(limner, ['serve', ...scene, '--port', '0'], { cwd, stdio: ['ignore', 'pipe', 'pipe'] });
    servers.push(server);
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

// Waits until the preview shows the last level of a generation newer than `after`; fails at
// once when the page shows an error instead (an edit the server refused).
async function waitForFinal(page, lastLevel, after) {
  await page.waitForFunction(([level, generation]) => {
    const img = document.getElementById('preview');
    return !document.getElementById('error').hidden ||
      (img.dataset.level === String(level) && Number(img.dataset.generation) > generation && img.complete);
  }, [lastLevel, after], { timeout: STEP_TIMEOUT_MS, polling: 50 });
  await checkNoError(page, `waiting for a generation after ${after}`);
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

// Waits until the panel has a row for `pointer` (it is rebuilt when the schema changes).
async function waitForRow(page, pointer) {
  await page.waitForSelector(`.entry[data-entry="${pointer}"]`, { timeout: STEP_TIMEOUT_MS });
}

async function checkNoError(page, what) {
  if (await page.locator('#error').isVisible()) throw new Failure(`${what}: the page shows an error: ${await page.textContent('#error')}`);
}

// Sets a slider to 80 % (or 20 %) of its range, as a drag would; returns the value sent (the
// range input snaps to its step: the value the page sends is what it reads back).
async function moveSlider(page, pointer, old) {
  return page.locator(`input[type=range][data-path="${pointer}"]`).evaluate((input, before) => {
    const lo = Number(input.min), hi = Number(input.max);
    const wanted = Math.abs(before - (lo + 0.8 * (hi - lo))) > 0.1 * (hi - lo) ? lo + 0.8 * (hi - lo) : lo + 0.2 * (hi - lo);
    input.value = String(wanted);
    input.dispatchEvent(new Event('input', { bubbles: true }));
    input.dispatchEvent(new Event('change', { bubbles: true }));
    return Number(input.value);
  }, old);
}

// A phong teapot's style and lights on a small sphere, so that its renders are quick; light 1's
// intensity is animated.
const PHONG_SCENE = {
  render: { width: 160, height: 120, spp: 2, paper: '#f7f1e3' },
  camera: { type: 'perspective', fov: 30, position: [2.3, 2.0, 4.0], look_at: [0, 0, 0] },
  lights: [
    { type: 'directional', direction: [0.45, -0.75, -0.5], color: '#fff4e0', intensity: 1.0 },
    { type: 'ambient', color: '#c8d4ff', intensity: 0.18 },
  ],
  objects: [{ name: 'ball', mesh: 'builtin:sphere', style: 'porcelain' }],
  styles: { porcelain: { look: 'phong', diffuse_color: '#b5532f', k_specular: 0.5, shininess: 25 } },
  animation: { frames: [1, 2], tracks: [{ path: 'lights.1.intensity', keys: [[1, 0.18], [2, 0.3]] }] },
};
const LOOK = '/styles/porcelain/look';
const LAYER_SLIDER = '/styles/porcelain/layers/0/k_diffuse';
const LAYER_SPECULAR = '/styles/porcelain/layers/0/k_specular';

// Kind switches (a style's look, a light's type, set or reset) replace the object by the new kind, the page
// edits the layers the server wrote out, and an error marks the control it names.
async function switchKinds(limner) {
  const sceneFile = path.join(folder, 'phong.json');
  fs.writeFileSync(sceneFile, JSON.stringify(PHONG_SCENE, null, 2));
  const { source, url } = await startServer(limner, folder, [sceneFile]);
  log(`limner serve: ${source} at ${url}`);
  const initial = await api(url, '/api/scene');
  const lastLevel = initial.levels.length - 1;
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const pageErrors = [];
  page.on('pageerror', (error) => pageErrors.push(error.message));
  const posted = [];  // the documents the page sends
  page.on('request', (request) => {
    if (request.method() === 'POST' && new URL(request.url()).pathname === '/api/scene') posted.push(JSON.parse(request.postData()).document);
  });
  await page.goto(url);
  const generation0 = await waitForFinal(page, lastLevel, -1);
  const phong = await previewBytes(page);

  // An animated key says so; one no track sets does not.
  const badge = page.locator('.entry[data-entry="/lights/1/intensity"] .badge.animated');
  check(await badge.count() === 1, 'lights[1].intensity, set by animation track 0, has no "animated" badge');
  check((await badge.getAttribute('title')).includes('track 0 (lights.1.intensity)'), 'the animated badge does not name its track');
  check(await page.locator('.entry[data-entry="/lights/0/intensity"] .badge.animated').count() === 0,
    'lights[0].intensity is marked animated');

  // 1. look: phong → watercolor. The phong keys go; the server writes the default layers.
  await page.selectOption(`select[data-path="${LOOK}"]`, 'watercolor');
  const generation1 = await waitForFinal(page, lastLevel, generation0);
  await checkNoError(page, 'look = watercolor');
  const switched = await api(url, '/api/scene');
  const style = switched.document.styles.porcelain;
  check(JSON.stringify(Object.keys(style)) === '["look","layers"]' && style.look === 'watercolor' && Array.isArray(style.layers),
    `after look = watercolor the style is ${JSON.stringify(style)}`);
  await waitForRow(page, LAYER_SLIDER);
  const watercolor = await previewBytes(page);
  check(watercolor !== phong, 'the preview did not change after look = watercolor');
  log(`look: phong → watercolor (generation ${generation1}), style keys ${Object.keys(style).join(', ')}`);

  // 2. An edit of a layer the server wrote out: the page sends them as the server has them.
  const old = getAt(switched.document, LAYER_SLIDER) ??
    switched.schema.find((e) => e.path === LAYER_SLIDER).default;
  const value = await moveSlider(page, LAYER_SLIDER, old);
  const generation2 = await waitForFinal(page, lastLevel, generation1);
  await checkNoError(page, `${LAYER_SLIDER} = ${value}`);
  const sent = posted.at(-1).styles.porcelain.layers;
  check(Array.isArray(sent) && sent.length === style.layers.length && sent[0].kind === style.layers[0].kind,
    `the page sent layers ${JSON.stringify(sent)}`);
  const edited = await api(url, '/api/scene');
  check(Math.abs(getAt(edited.document, LAYER_SLIDER) - value) < 1e-9, `the server has ${LAYER_SLIDER} = ${getAt(edited.document, LAYER_SLIDER)}`);
  check(await previewBytes(page) !== watercolor, `the preview did not change after ${LAYER_SLIDER}: ${old} → ${value}`);
  log(`${LAYER_SLIDER}: ${old} → ${value} (generation ${generation2})`);

  // 3. A light's type: directional → point drops its direction, keeps its colour.
  await page.click('details[data-group="/lights/0"] > summary');  // a light's section starts closed
  await page.selectOption('select[data-path="/lights/0/type"]', 'point');
  await waitForFinal(page, lastLevel, generation2);
  await checkNoError(page, 'lights[0].type = point');
  const light = (await api(url, '/api/scene')).document.lights[0];
  check(light.type === 'point' && !('direction' in light) && light.color === '#fff4e0', `after type = point the light is ${JSON.stringify(light)}`);
  await waitForRow(page, '/lights/0/position');
  log(`lights[0].type: directional → point (generation ${generation2 + 1}): ${JSON.stringify(light)}`);
  // Its reset goes back to directional, which has no position.
  await page.fill('input[data-path="/lights/0/position"][data-part="1"]', '3');
  const positioned = await waitForFinal(page, lastLevel, generation2 + 1);
  await page.click('[data-reset="/lights/0/type"]');
  const generation3 = await waitForFinal(page, lastLevel, positioned);
  const reset = (await api(url, '/api/scene')).document.lights[0];
  check(!('type' in reset) && !('position' in reset) && reset.color === '#fff4e0', `after resetting its type the light is ${JSON.stringify(reset)}`);
  log(`lights[0].type reset (generation ${generation3}): ${JSON.stringify(reset)}`);

  // 4. A value the server refuses: the error names the key, and its row is marked until it is put right.
  const box = `input[type=number][data-path="${LAYER_SPECULAR}"]`;
  await page.fill(box, '5');
  await page.waitForSelector('#error:not([hidden])', { timeout: STEP_TIMEOUT_MS });
  const message = await page.textContent('#error');
  check(message.includes('k_specular'), `the error does not name k_specular: ${message}`);
  const marked = await page.$$eval('.invalid', (nodes) => nodes.map((n) => n.dataset.entry ?? n.dataset.group));
  check(JSON.stringify(marked) === JSON.stringify([LAYER_SPECULAR]), `the error "${message}" marks ${JSON.stringify(marked)}`);
  log(`refused: "${message}" marks ${marked}`);
  await page.fill(box, '0.5');
  await page.waitForSelector('#error', { state: 'hidden', timeout: STEP_TIMEOUT_MS });
  const generation4 = await waitForFinal(page, lastLevel, generation3);
  await checkNoError(page, `${LAYER_SPECULAR} = 0.5`);
  check(await page.locator('.invalid').count() === 0, 'a row stays marked after the value was put right');
  log(`put right: generation ${generation4}`);

  check(pageErrors.length === 0, `the page threw: ${pageErrors.join('; ')}`);
  await page.close();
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

  // A colour derived from others (the background is the paper unless set) reads "auto", not "null".
  const background = `.entry[data-entry="/render/background"] input.hex`;
  check(await page.inputValue(background) === '' && await page.getAttribute(background, 'placeholder') === 'auto',
    `render.background, absent, shows "${await page.inputValue(background)}" instead of an empty "auto" box`);

  // 2. The paint picker shows every paint as a swatch, the layer's paint highlighted.
  const picker = `.entry[data-entry="${PAINT}"]`;
  const swatches = await page.locator(`${picker} .swatch`).count();
  check(swatches === initial.paints.length && swatches >= 12, `paint picker shows ${swatches} swatches, expected ${initial.paints.length}`);
  const current = await page.locator(`${picker} .swatch.current`).getAttribute('data-paint');
  check(current === getAt(initial.document, PAINT), `highlighted paint ${current}, the document has ${getAt(initial.document, PAINT)}`);
  check(await page.locator(`${picker} .swatch`).first().getAttribute('title'), 'swatches have no name on hover');
  log(`paint picker: ${swatches} swatches, ${current} highlighted`);

  // 3. Move the slider: a new generation with different pixels.
  const old = getAt(initial.document, SLIDER) ?? sliderEntry.default;
  const value = await moveSlider(page, SLIDER, old);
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
  await page.close();

  await switchKinds(path.resolve(limner));
}

let failed = false;
try {
  await main();
  log('PASS: limner serve in Chromium tunes, renders, resets, orbits, saves, switches kinds and marks errors');
} catch (error) {
  failed = true;
  console.error(`FAIL: ${error instanceof Failure ? error.message : error.stack}`);
  if (serverOutput) console.error(`server output (last 4000 characters):\n${serverOutput.slice(-4000)}`);
} finally {
  if (browser) await Promise.race([browser.close().catch(() => {}), new Promise((r) => setTimeout(r, 10_000))]);
  await Promise.all(servers.filter(running).map((server) => {
    const exited = new Promise((r) => server.once('exit', r));
    server.kill('SIGTERM');
    return Promise.race([exited, new Promise((r) => setTimeout(r, 5000))]);
  }));
  cleanUp();
}
process.exit(failed ? 1 : 0);
