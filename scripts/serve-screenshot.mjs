// The docs' pictures of the preview page (docs/serve.md): starts `limner serve`
// on a scene, opens the page in Debian's headless Chromium (playwright-core from
// tests/e2e, installed by scripts/install-deps.sh), waits for the last preview
// level, optionally opens the layer breakdown or picks a view, and writes a
// screenshot of the whole window.
//   node scripts/serve-screenshot.mjs LIMNER OUT.png [SCENE] [--breakdown] [--view aov:dir1]
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const repository = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const TIMEOUT_MS = 180_000;

function usage(message) {
  console.error(`serve-screenshot: ${message}\n` +
    'usage: node scripts/serve-screenshot.mjs LIMNER OUT.png [SCENE] [--breakdown] [--view VIEW]');
  process.exit(2);
}

const [limner, out, ...rest] = process.argv.slice(2);
if (!limner || !out) usage('give the limner binary and the picture to write');
if (!fs.existsSync(limner)) usage(`no limner binary at ${limner}`);
let scene = null, breakdown = false, view = null;
for (let i = 0; i < rest.length; ++i) {
  if (rest[i] === '--breakdown') breakdown = true;
  else if (rest[i] === '--view') view = rest[++i] ?? usage('--view needs a value (color, layer:K, aov:NAME)');
  else if (!scene) scene = rest[i];
  else usage(`unexpected argument ${rest[i]}`);
}

const server = spawn(path.resolve(limner), ['serve', ...(scene ? [scene] : []), '--port', '0'],
  { stdio: ['ignore', 'pipe', 'inherit'] });
let browser = null;
const watchdog = setTimeout(() => { console.error('serve-screenshot: timed out'); finish(1); }, TIMEOUT_MS);

async function finish(code) {
  clearTimeout(watchdog);
  if (browser) await browser.close().catch(() => {});
  server.kill('SIGKILL');
  process.exit(code);
}

const url = await new Promise((resolve) => {
  let stdout = '';
  server.stdout.on('data', (chunk) => {
    stdout += chunk;
    const match = /limner: serving .* at (http:\/\/\S+)/.exec(stdout);
    if (match) resolve(match[1]);
  });
  server.on('exit', (code) => { console.error(`serve-screenshot: limner serve exited (${code})`); process.exit(1); });
});

try {
  const { chromium } = await import(path.join(repository, 'tests/e2e/node_modules/playwright-core/index.mjs'));
  browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
  });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.goto(url);
  const levels = (await (await fetch(new URL('/api/scene', url))).json()).levels.length;
  const waitForLast = () => page.waitForFunction((last) => {
    const img = document.getElementById('preview');
    return img.dataset.level === String(last) && img.complete;
  }, levels - 1, { timeout: TIMEOUT_MS, polling: 100 });
  await waitForLast();
  if (view) {
    // The header names the view once an image of it is shown; the last level of it is the one to keep.
    await page.selectOption('#view', view);
    const label = await page.$eval('#view', (select) => select.options[select.selectedIndex].text);
    await page.waitForFunction(([last, name]) => {
      const img = document.getElementById('preview');
      return document.getElementById('status').textContent.includes(name) && img.dataset.level === String(last) &&
        img.complete && document.getElementById('refining').hidden;
    }, [levels - 1, label], { timeout: TIMEOUT_MS, polling: 100 });
  }
  if (breakdown) {
    await page.click('#breakdown-toggle');
    await page.waitForFunction(() => {
      const images = [...document.querySelectorAll('#breakdown img')];
      return images.length > 0 && images.every((image) => image.complete && image.naturalWidth > 0);
    }, null, { timeout: TIMEOUT_MS, polling: 200 });
  }
  await page.screenshot({ path: out });
  console.log(`serve-screenshot: wrote ${out}`);
  await finish(0);
} catch (error) {
  console.error(`serve-screenshot: ${error.message}`);
  await finish(1);
}
