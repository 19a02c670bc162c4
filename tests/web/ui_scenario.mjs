// The browser half of test_web_ui.py: drives Debian's Chromium through the front end with
// playwright-core (from web/node_modules) and writes what it saw to OUT/results.json, plus
// screenshots. Stops at the first failing step, recording its error and a screenshot.
//
//   node ui_scenario.mjs URL MESH_PATH CHROMIUM OUT_DIR ASSET_PATH
//
// ASSET_PATH: a textured model whose texture colors the last step looks for on screen.

import { createRequire } from "node:module";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve, dirname } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(resolve(here, "../../web/package.json"));
const { chromium } = require("playwright-core");

const [url, meshPath, executablePath, out, assetPath] = process.argv.slice(2);
const results = { steps: [], console_errors: [] };
const FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
  "--enable-unsafe-swiftshader"];
const WAIT = { timeout: 60_000 };
const TEXTURE_COLORS = [[0, 200, 80], [200, 0, 200]]; // the two cells of the asset's checker texture

const userDataDir = mkdtempSync(join(tmpdir(), "inkmesh-chromium-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath, headless: true, args: FLAGS, viewport: { width: 1280, height: 800 },
  acceptDownloads: true, permissions: ["clipboard-read", "clipboard-write"],
});
const page = context.pages()[0] ?? (await context.newPage());
page.on("console", (msg) => {
  // a 4xx the page handles is logged by Chromium as a failed resource load: expected here
  if (msg.type() === "error" && !/Failed to load resource/.test(msg.text())) results.console_errors.push(msg.text());
});
page.on("pageerror", (err) => results.console_errors.push(String(err)));

/** Render count of the single view (#view) or of the comparison (#compare). */
const renders = (sel = "#view") => page.$eval(sel, (el) => Number(el.dataset.renders));
async function waitRender(after, sel = "#view") {
  await page.waitForFunction(([s, n]) => {
    const el = document.querySelector(s);
    return Number(el.dataset.renders) > n && el.dataset.status === "done";
  }, [sel, after], WAIT);
}
/** How many pixels of the image on screen lie within 24 levels of each of `colors` ([r, g, b]). */
const pixelsNear = (colors) => page.$eval("#image", (img, targets) => {
  const canvas = Object.assign(document.createElement("canvas"), { width: img.naturalWidth, height: img.naturalHeight });
  const g = canvas.getContext("2d");
  g.drawImage(img, 0, 0);
  const data = g.getImageData(0, 0, canvas.width, canvas.height).data;
  return targets.map((t) => {
    let n = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - t[0]) <= 24 && Math.abs(data[i + 1] - t[1]) <= 24 && Math.abs(data[i + 2] - t[2]) <= 24) n++;
    }
    return n;
  });
}, colors);
/** sha-256 and media type of the image on screen (its blob: URL). */
const shown = () => page.$eval("#image", async (img) => {
  const blob = await (await fetch(img.src)).blob();
  const digest = await crypto.subtle.digest("SHA-256", await blob.arrayBuffer());
  return { type: blob.type, sha256: [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, "0")).join(""),
           width: img.naturalWidth, height: img.naturalHeight };
});
async function downloadOf(button) {
  const [download] = await Promise.all([page.waitForEvent("download", WAIT), page.click(button)]);
  const path = await download.path();
  return { name: download.suggestedFilename(), head: readFileSync(path).subarray(0, 64).toString("latin1") };
}

async function step(name, fn) {
  const t0 = Date.now();
  try {
    results[name] = (await fn()) ?? true;
    results.steps.push({ name, ms: Date.now() - t0 });
  } catch (err) {
    results.failed = { step: name, error: String(err?.stack ?? err) };
    await page.screenshot({ path: join(out, `failed-${name}.png`) }).catch(() => {});
    throw err;
  }
}

try {
  await step("loaded", async () => {
    await page.goto(url + "/");
    await page.waitForSelector("body[data-ready=true]", WAIT);
    return {
      title: await page.title(),
      presets: await page.$$eval("#preset option", (os) => os.map((o) => o.value)),
      samples: await page.$$eval("#sample option", (os) => os.map((o) => o.value).filter(Boolean)),
      paths: await page.$$eval("[data-path]", (els) => els.map((el) => el.dataset.path)),
      duplicate_ids: await page.$$eval("[id]", (els) => els.map((el) => el.id).filter((id, i, ids) => ids.indexOf(id) !== i)),
      unlabelled: await page.$$eval("input, select, button", (els) => els
        .filter((el) => !el.labels?.length && !el.getAttribute("aria-label") && !(el.tagName === "BUTTON" && el.textContent.trim()))
        .map((el) => el.id || el.outerHTML.slice(0, 60))),
    };
  });

  await step("first_render", async () => {
    const t0 = Date.now();
    await page.setInputFiles("#mesh-file", meshPath);
    await waitRender(0);
    return { ms: Date.now() - t0, image: await shown(), timing: await page.textContent("#timing"),
             renderer: await page.textContent("#renderer"), mesh_info: await page.textContent("#mesh-info") };
  });
  await page.screenshot({ path: join(out, "wide-1280x800.png") });

  await step("crease", async () => {
    const before = await shown();
    const n = await renders();
    await page.fill("#crease-angle", "20");
    await waitRender(n);
    return { before: before.sha256, after: (await shown()).sha256, label: await page.textContent("#crease-angle-value"),
             request: JSON.parse(await page.textContent("#request-json")) };
  });

  await step("stroke", async () => {
    const before = await shown();
    let n = await renders();
    await page.check("#stroke-on");
    await page.fill("#taper-start", "30");
    await page.fill("#stroke-dash", "8");
    await page.dispatchEvent("#stroke-dash", "change");
    await waitRender(n);
    const result = { before: before.sha256, after: (await shown()).sha256,
                     request: JSON.parse(await page.textContent("#request-json")) };
    n = await renders();
    await page.uncheck("#stroke-on");
    await waitRender(n);
    result.off = JSON.parse(await page.textContent("#request-json"));
    return result;
  });

  await step("keyboard_orbit", async () => {
    const n = await renders();
    await page.focus("#stage");
    await page.keyboard.press("ArrowLeft");
    await waitRender(n);
    return { azimuth: await page.inputValue("#azimuth") };
  });

  await step("drag_orbit", async () => {
    const n = await renders();
    const box = await page.locator("#stage").boundingBox();
    const x = box.x + box.width / 2, y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 40, y + 20, { steps: 4 });
    await page.mouse.up();
    await waitRender(n);
    return { azimuth: await page.inputValue("#azimuth"), elevation: await page.inputValue("#elevation") };
  });

  await step("abort", async () => {
    // hold the next render 1.5 s in the browser; a change meanwhile must abort it
    const failed = [];
    const onFailed = (r) => { if (r.url().endsWith("/render")) failed.push(r.failure()?.errorText); };
    page.on("requestfailed", onFailed);
    await page.route("**/render", async (route) => {
      await new Promise((r) => setTimeout(r, 1500));
      await route.continue().catch(() => {});
    }, { times: 1 });
    const n = await renders();
    await page.fill("#halo-width", "2");
    await page.waitForTimeout(500);
    await page.fill("#halo-width", "0");
    await waitRender(n);
    await page.waitForTimeout(1500);
    page.off("requestfailed", onFailed); // later steps abort renders of their own
    return { failed, renders: (await renders()) - n, halo: await page.inputValue("#halo-width") };
  });

  await step("field_error", async () => {
    await page.fill("#width", "3000");
    await page.waitForSelector("#width-error:not([hidden])", WAIT);
    const text = await page.textContent("#width-error");
    const invalid = await page.getAttribute("#width", "aria-invalid");
    const n = await renders();
    await page.fill("#width", "800");
    await waitRender(n);
    return { text, invalid, cleared: await page.$eval("#width-error", (el) => el.hidden) };
  });

  await step("svg", async () => {
    const n = await renders();
    await page.selectOption("#format", "svg");
    await waitRender(n);
    return { shown: (await shown()).type, download: await downloadOf("#download-svg") };
  });

  await step("png_download", async () => downloadOf("#download-png"));

  await step("copy_json", async () => {
    await page.click("#copy-json");
    await page.waitForFunction(() => document.querySelector("#copied").textContent.startsWith("Copied"), null, WAIT);
    return JSON.parse(await page.evaluate(() => navigator.clipboard.readText()));
  });

  await step("copy_curl", async () => {
    await page.click("#copy-curl");
    await page.waitForFunction(() => document.querySelector("#copied").textContent.includes("curl"), null, WAIT);
    return page.evaluate(() => navigator.clipboard.readText());
  });

  await step("compare", async () => {
    await page.selectOption("#format", "png");
    await page.check('input[name="mode"][value="silhouette"]');
    await waitRender(0, "#compare");
    return page.$$eval("#compare figure", (figs) => figs.map((f) => ({
      caption: f.querySelector("figcaption").textContent, loaded: f.querySelector("img").naturalWidth > 0 })));
  });
  await page.screenshot({ path: join(out, "compare-silhouettes-1280x800.png") });

  await step("compare_wireframe", async () => {
    const n = await renders("#compare");
    await page.check('input[name="mode"][value="wireframe"]');
    await waitRender(n, "#compare");
    return page.$$eval("#compare figure", (figs) => figs.map((f) => ({
      caption: f.querySelector("figcaption").textContent, loaded: f.querySelector("img").naturalWidth > 0 })));
  });
  await page.screenshot({ path: join(out, "compare-wireframes-1280x800.png") });

  await step("compare_smooth", async () => {
    const n = await renders("#compare");
    await page.check('input[name="mode"][value="smooth"]');
    await waitRender(n, "#compare");
    return page.$$eval("#compare figure", (figs) => figs.map((f) => ({
      caption: f.querySelector("figcaption").textContent, loaded: f.querySelector("img").naturalWidth > 0 })));
  });

  await step("bad_upload", async () => {
    await page.check('input[name="mode"][value="single"]');
    await page.setInputFiles("#mesh-file", { name: "broken.obj", mimeType: "text/plain",
                                             buffer: Buffer.from("this is not a mesh\nv 1 2\n") });
    await page.waitForSelector("#mesh-error:not([hidden])", WAIT);
    return { text: await page.textContent("#mesh-error"), timing: await page.textContent("#timing") };
  });
  await page.screenshot({ path: join(out, "bad-upload-1280x800.png") });

  await step("narrow", async () => {
    await page.setViewportSize({ width: 390, height: 844 });
    await page.waitForTimeout(300);
    await page.screenshot({ path: join(out, "narrow-390x844.png") });
    await page.screenshot({ path: join(out, "narrow-390x844-full.png"), fullPage: true });
    return page.evaluate(() => ({ scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth }));
  });
  await page.setViewportSize({ width: 1280, height: 800 });
  await step("sample", async () => {
    const n = await renders();
    await page.selectOption("#sample", "spot.obj");
    await waitRender(n);
    return { mesh_info: await page.textContent("#mesh-info"), error_hidden: await page.$eval("#mesh-error", (el) => el.hidden) };
  });

  /** Click a "Many views" button; every progress text seen until the job ends. */
  async function viewsJob(button) {
    await page.evaluate(() => {
      window.__seen = [];
      const status = document.querySelector("#views-status");
      new MutationObserver(() => window.__seen.push(status.textContent)).observe(status, { childList: true, characterData: true, subtree: true });
    });
    await page.click(button);
    await page.waitForFunction(() => document.querySelector("#views-progress").hidden, null, WAIT);
    const picture = await page.$eval("#views-image", async (img) => {
      if (img.hidden || !img.src) return null;
      const blob = await (await fetch(img.src)).blob();
      return { type: blob.type, kind: img.dataset.kind, width: img.naturalWidth, height: img.naturalHeight };
    });
    return { seen: await page.evaluate(() => window.__seen), picture,
             error: await page.$eval("#views-error", (el) => (el.hidden ? "" : el.textContent)) };
  }
  await step("views_turntable", async () => viewsJob("#views-turntable"));
  await page.screenshot({ path: join(out, "turntable-1280x800.png") });
  await step("views_three", async () => viewsJob("#views-three"));
  await step("views_sheet", async () => {
    const [download] = await Promise.all([page.waitForEvent("download", WAIT), page.click("#views-sheet")]);
    return { name: download.suggestedFilename(), head: readFileSync(await download.path()).subarray(0, 8).toString("latin1") };
  });

  await step("plotter", async () => {
    let n = await renders();
    await page.selectOption("#preset", "plotter");
    await waitRender(n);
    // the travel is read from the SVG after it is shown (asynchronously): wait for it
    await page.waitForFunction(() => document.querySelector("#travel").textContent.includes("pen-up travel"), null, WAIT);
    const optimized = { image: await shown(), travel: await page.textContent("#travel"),
                        paper: await page.$eval("#view", (el) => el.classList.contains("paper")),
                        request: JSON.parse(await page.textContent("#request-json")) };
    await page.screenshot({ path: join(out, "plotter-1280x800.png") });
    n = await renders();
    await page.selectOption("#pen-order", "none");
    await waitRender(n);
    await page.waitForFunction((before) => document.querySelector("#travel").textContent !== before,
                               optimized.travel, WAIT);
    return { optimized, none: await page.textContent("#travel"),
             controls: await page.$$eval("#hatch-space, #hatch-bands, #page, #units, #margin, #pen-order",
                                         (els) => els.map((el) => [el.id, el.value])) };
  });

  await step("presets_shown_exactly", async () => {
    // every preset, once applied, is exactly what the controls send back: nothing rounded
    // to a control's step, nothing the controls cannot show
    const seen = {};
    for (const name of await page.$$eval("#preset option", (os) => os.map((o) => o.value))) {
      const n = await renders();
      await page.selectOption("#preset", name);
      await page.waitForFunction(([n0]) => {
        const el = document.querySelector("#view");
        return Number(el.dataset.renders) > n0 && ["done", "error"].includes(el.dataset.status);
      }, [n], WAIT);
      seen[name] = { request: JSON.parse(await page.textContent("#request-json")),
                     status: await page.$eval("#view", (el) => el.dataset.status) };
    }
    return seen;
  });

  await step("stroke_types", async () => {
    let n = await renders();
    await page.selectOption("#preset", "ink"); // styles silhouettes, creases and boundaries
    await waitRender(n);
    const checked = (sel) => page.$eval(sel, (el) => el.checked);
    const shownNow = (sel) => page.$eval(sel, (el) => !el.closest(".field").hidden);
    const applied = { request: JSON.parse(await page.textContent("#request-json")),
                      types: await page.$$eval("#stroke-type option", (os) => os.map((o) => o.value)),
                      flags: [await checked("#stroke-on"), await checked("#crease-stroke-on"), await checked("#boundary-stroke-on"),
                              await checked("#intersection-stroke-on")] };
    await page.selectOption("#stroke-type", "boundary");
    const tab = { boundary: await shownNow("#boundary-taper-start"), silhouette: await shownNow("#taper-start") };
    n = await renders();
    await page.uncheck("#boundary-stroke-on");
    await waitRender(n);
    const dropped = JSON.parse(await page.textContent("#request-json"));
    n = await renders();
    await page.check("#light-contour-on");
    await waitRender(n);
    const before = await shown();
    await page.selectOption("#stroke-type", "light_contour");
    n = await renders();
    await page.check("#light-contour-stroke-on");
    await page.fill("#light-contour-stroke-dash", "5");
    await page.dispatchEvent("#light-contour-stroke-dash", "change");
    await waitRender(n);
    await page.locator("#section-stroke").screenshot({ path: join(out, "strokes-section.png") });
    return { applied, tab, dropped, before: before.sha256, after: (await shown()).sha256,
             styled: JSON.parse(await page.textContent("#request-json")) };
  });

  await step("level_styles", async () => {
    let n = await renders();
    await page.selectOption("#preset", "blueprint"); // hidden lines dashed, two levels styled
    await waitRender(n);
    const applied = { styles: await page.inputValue("#level-styles"), color2: await page.inputValue("#level2-color"),
                      request: JSON.parse(await page.textContent("#request-json")) };
    const before = await shown();
    n = await renders();
    await page.fill("#level1-width", "3");
    await waitRender(n);
    const widened = { request: JSON.parse(await page.textContent("#request-json")), image: (await shown()).sha256 };
    n = await renders();
    await page.selectOption("#hidden-mode", "off"); // the preset's levels must go with it
    await waitRender(n);
    return { applied, before: before.sha256, widened, off: JSON.parse(await page.textContent("#request-json")),
             hidden: await page.$eval("#level1-width", (el) => el.closest(".field").hidden) };
  });

  await step("hatch_bands", async () => {
    let n = await renders();
    await page.selectOption("#fill-mode", "hatch");
    await waitRender(n);
    await page.check("#bands-custom");
    const defaults = await page.$$eval("#band1-spacing, #band2-spacing, #band3-spacing, #band4-spacing, #band5-spacing",
                                       (els) => els.map((el) => [el.value, !el.closest(".field").hidden]));
    const before = await shown();
    n = await renders();
    await page.fill("#band1-spacing", "3");
    await page.dispatchEvent("#band1-spacing", "change");
    await page.fill("#band2-angle", "-30");
    await page.dispatchEvent("#band2-angle", "change");
    await waitRender(n);
    await page.screenshot({ path: join(out, "hatch-bands-1280x800.png") });
    return { defaults, before: before.sha256, after: (await shown()).sha256,
             request: JSON.parse(await page.textContent("#request-json")) };
  });

  await step("asset_colors", async () => {
    let n = await renders();
    await page.selectOption("#preset", "toon"); // back to a PNG of the whole frame
    await waitRender(n);
    n = await renders();
    await page.selectOption("#fill-mode", "flat"); // flat: exactly the asset's color on every pixel
    await waitRender(n);
    n = await renders();
    await page.setInputFiles("#mesh-file", assetPath);
    await waitRender(n);
    const asset = { mesh_info: await page.textContent("#mesh-info"), colors: await page.inputValue("#fill-source"),
                    near: await pixelsNear(TEXTURE_COLORS) };
    const m = await renders();
    await page.selectOption("#fill-source", "uniform");
    await waitRender(m);
    return { ...asset, uniform_near: await pixelsNear(TEXTURE_COLORS) };
  });
  await page.screenshot({ path: join(out, "asset-colors-1280x800.png") });

} catch {
  // recorded in results.failed
} finally {
  writeFileSync(join(out, "results.json"), JSON.stringify(results, null, 2));
  await context.close();
  rmSync(userDataDir, { recursive: true, force: true });
}
