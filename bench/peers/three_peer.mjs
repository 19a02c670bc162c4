// bench/peers.py's three.js peer process: Debian's /usr/bin/chromium driven by playwright-core
// (from web/node_modules; no browser is ever downloaded). Reads JSON lines on stdin:
// {"setup": {...}} once, then {"frames": k}; answers one JSON line each.
import { createRequire } from 'node:module';
import { readFileSync, writeFileSync } from 'node:fs';
import { createInterface } from 'node:readline';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '..', '..', 'web', 'package.json'));
const { chromium } = require('playwright-core');
const meshDir = process.argv[2];
const types = { '.js': 'text/javascript', '.html': 'text/html', '.bin': 'application/octet-stream' };

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--use-angle=gl-egl', '--ignore-gpu-blocklist', '--enable-unsafe-swiftshader', '--no-sandbox'],
});
const page = await browser.newPage();
page.on('console', (m) => process.stderr.write(`three.js page: ${m.text()}\n`));
page.on('pageerror', (e) => process.stderr.write(`three.js page error: ${e}\n`));
await page.route('http://peers.local/**', (route) => {
  const url = new URL(route.request().url()).pathname;
  const file = url.startsWith('/three/') ? path.join(here, 'node_modules', url)
    : url.startsWith('/mesh/') ? path.join(meshDir, url.slice(6)) : path.join(here, url);
  route.fulfill({ body: readFileSync(file), contentType: types[path.extname(file)] || 'text/plain' });
});
await page.goto('http://peers.local/index.html');
await page.waitForFunction(() => window.ready === true);
const lines = createInterface({ input: process.stdin });
for await (const line of lines) {
  const msg = JSON.parse(line);
  if (msg.setup) {
    console.log(JSON.stringify({ renderer: await page.evaluate((p) => window.setup(p), msg.setup) }));
  } else if (msg.snapshot) {
    writeFileSync(msg.snapshot, Buffer.from(await page.evaluate(() => window.snapshot())));
    console.log('{}');
  } else if (msg.frames) {
    console.log(JSON.stringify({ times: await page.evaluate((k) => window.frames(k), msg.frames) }));
  }
}
await browser.close();
