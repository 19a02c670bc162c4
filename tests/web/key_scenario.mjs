// The browser half of test_web_keys.py: the page against a service with API keys. Without a
// key the presets and the upload are refused (401, shown); with the key typed into the
// page everything works, the key travels only in the Authorization header, never in a URL
// or in storage, and "Copy as curl" names a variable instead of the key.
//
//   node key_scenario.mjs URL MESH_PATH CHROMIUM OUT_DIR KEY

import { createRequire } from "node:module";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve, dirname } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(resolve(here, "../../web/package.json"));
const { chromium } = require("playwright-core");

const [url, meshPath, executablePath, out, key] = process.argv.slice(2);
const results = {};
const WAIT = { timeout: 60_000 };
const userDataDir = mkdtempSync(join(tmpdir(), "inkmesh-chromium-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath, headless: true, viewport: { width: 1280, height: 800 },
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--enable-unsafe-swiftshader"],
  permissions: ["clipboard-read", "clipboard-write"],
});
const page = context.pages()[0] ?? (await context.newPage());
const requests = [];
page.on("request", (r) => requests.push({ url: r.url(), auth: r.headers()["authorization"] ?? null }));

try {
  await page.goto(url + "/");
  await page.waitForSelector("body[data-ready=true]", WAIT);
  results.without_key = { preset_error: await page.textContent("#preset-error") };
  await page.setInputFiles("#mesh-file", meshPath);
  await page.waitForFunction(() => !document.querySelector("#mesh-error").hidden, null, WAIT);
  results.without_key.mesh_error = await page.textContent("#mesh-error");

  await page.fill("#api-key", key);
  await page.press("#api-key", "Tab");  // the change event
  await page.waitForFunction(() => document.querySelector("#preset").options.length > 1, null, WAIT);
  // the refused upload is retried with the key (picking the same file again fires no change)
  await page.waitForFunction(() => {
    const el = document.querySelector("#view");
    return Number(el.dataset.renders) > 0 && el.dataset.status === "done";
  }, null, WAIT);
  await page.click("#copy-curl");
  results.with_key = {
    presets: await page.$$eval("#preset option", (os) => os.map((o) => o.value)),
    image: await page.$eval("#image", (img) => img.naturalWidth),
    curl: await page.evaluate(() => navigator.clipboard.readText()),
    storage: await page.evaluate(() => JSON.stringify({ ...localStorage }) + JSON.stringify({ ...sessionStorage })),
    cookies: (await context.cookies()).length,
    location: page.url(),
  };
  const api = requests.filter((r) => new URL(r.url).pathname.startsWith("/v1/"));
  results.requests = {
    urls_with_key: requests.filter((r) => r.url.includes(key)).length,
    authorized: api.filter((r) => r.auth === `Bearer ${key}`).map((r) => new URL(r.url).pathname),
    unauthorized: api.filter((r) => r.auth === null).map((r) => new URL(r.url).pathname),
  };
} catch (err) {
  results.failed = String(err?.stack ?? err);
  await page.screenshot({ path: join(out, "failed-keys.png") }).catch(() => {});
} finally {
  writeFileSync(join(out, "results.json"), JSON.stringify(results, null, 2));
  await context.close();
  rmSync(userDataDir, { recursive: true, force: true });
}
