// The page: a mesh uploaded once, controls that re-render it by id, errors beside the
// control that caused them, downloads and copies of the current request.

import "./style.css";
import { hasApiKey, listPresets, renderMesh, setApiKey, uploadMesh } from "./api";
import { fetchSample, listSamples } from "./samples";
import { Form } from "./controls";
import { SILHOUETTE_METHODS, WIREFRAME_METHODS } from "./fields";
import { attachOrbit } from "./orbit";
import { describe, type Placement } from "./problems";
import { applyPreset, buildRequest, withField } from "./request";
import { asCurl, asJson, copy, save } from "./share";
import { penTravel } from "./travel";
import type { MeshInfo, PresetName, Problem, RenderRequest, Sample } from "./types";
import { View, type Mode, type Variant } from "./view";
import { runJob, viewsRequest, type Kind } from "./views";

function $<T extends HTMLElement = HTMLElement>(id: string): T {
  const node = document.getElementById(id);
  if (!node) throw new Error(`#${id} missing from index.html`);
  return node as T;
}

const presetSelect = $<HTMLSelectElement>("preset");
const fileInput = $<HTMLInputElement>("mesh-file");
const keyInput = $<HTMLInputElement>("api-key");
const sampleSelect = $<HTMLSelectElement>("sample");
const meshError = $("mesh-error");
const meshInfo = $("mesh-info");
const viewError = $("view-error");
const image = $<HTMLImageElement>("image");
const stage = $("stage");
const figure = $("view");
const compare = $("compare");
const buttons = ["download-png", "download-svg", "copy-curl", "views-turntable", "views-sheet", "views-three"]
  .map((id) => $<HTMLButtonElement>(id));

let presets: Record<string, RenderRequest> = {};
let mesh: { info: MeshInfo; file: File } | null = null;
let uploading: AbortController | null = null;

const form = new Form($("form"), () => rerender());
const view = new View(figure, image, compare, {
  meshId: () => mesh?.info.id ?? null,
  reupload: async () => (mesh ? (await upload(mesh.file)) !== null : false),
  onStart: () => { clearViewErrors(); setText("timing", "Rendering…"); },
  onProblem: (problem) => place(describe(problem, { upload: false, paths: form.paths() }), { render: true }),
  onRendered: (r) => {
    setText("timing", `Rendered in ${Math.round(r.ms)} ms`);
    void showTravel(r.blob);
    setText("renderer", `· GL renderer: ${r.renderer}`);
    image.alt = `${mesh?.file.name ?? "The mesh"}, ${presetSelect.value} preset, azimuth ${form.value("camera.azimuth")}°, `
      + `elevation ${form.value("camera.elevation")}°`;
  },
});

/** For SVG: the paper drawn round the image and the pen-up travel as a number. */
async function showTravel(blob: Blob): Promise<void> {
  const svg = blob.type.startsWith("image/svg");
  // the request holds only what differs from the preset: the paper is the form's
  figure.classList.toggle("paper", svg && String(form.value("ui.page") ?? "") !== "");
  if (!svg) { setText("travel", ""); return; }
  const travel = penTravel(await blob.text());
  const digits = travel?.unit === "px" ? 0 : travel?.unit === "mm" ? 1 : 2;
  setText("travel", travel ? `· pen-up travel ${travel.length.toFixed(digits)} ${travel.unit} over ${travel.paths} paths` : "");
}

function setText(id: string, text: string): void {
  $(id).textContent = text;
}

function showError(slot: HTMLElement, text: string): void {
  slot.textContent = text;
  slot.hidden = !text;
  if (text) slot.scrollIntoView({ block: "nearest" });
}

function clearViewErrors(): void {
  form.clearErrors();
  showError(viewError, "");
  showError($("preset-error"), "");
}

/** Put each message beside its control; the rest under the image. */
function place(placements: Placement[], { render }: { render: boolean }): void {
  const loose: string[] = [];
  for (const p of placements) {
    if (p.path === "mesh") showError(meshError, p.text);
    else if (p.path === null || !form.showError(p.path, p.text)) loose.push(p.text);
  }
  if (loose.length) showError(viewError, loose.join(" "));
  if (render) setText("timing", "The last render failed; see the message beside the control or above.");
}

function preset(): PresetName {
  return presetSelect.value as PresetName;
}

/** The current request, or null (with the error shown) when a control holds no value. */
function currentRequest(): RenderRequest | null {
  const built = buildRequest(form, preset(), presets[preset()]);
  if ("message" in built) {
    form.showError(built.path, built.message);
    return null;
  }
  $("request-json").textContent = asJson(built);
  return built;
}

function variants(): Variant[] {
  const request = currentRequest();
  if (!request) return [];
  if (view.mode === "silhouette" || view.mode === "smooth") {
    const silhouette = { enabled: true, width: form.value("lines.silhouette.width"), color: form.value("lines.silhouette.color") };
    const methods = view.mode === "smooth"
      ? SILHOUETTE_METHODS.filter(([method]) => method === "object_space" || method === "smooth")
      : SILHOUETTE_METHODS;
    return methods.map(([method, label]) => ({
      label, request: withField(request, "lines.silhouette", { ...silhouette, method }),
    }));
  }
  return WIREFRAME_METHODS.map(([method, label]) => ({
    label, request: withField(withField(request, "lines.wireframe.enabled", true), "lines.wireframe.method", method),
  }));
}

function rerender(delay?: number): void {
  currentRequest();
  view.schedule(currentRequest, variants, delay);
}

// ---- the mesh: upload once, then render by id ------------------------------------------

function describeMesh(info: MeshInfo, name: string): string {
  const n = (x: number): string => x.toLocaleString("en");
  const plural = (k: number, word: string): string => `${n(k)} ${word}${k === 1 ? "" : "s"}`;
  let text = `${name}: ${n(info.vertices)} vertices, ${n(info.faces)} faces, ${n(info.crease_edges)} crease edges, `
    + `${n(info.boundary_edges)} boundary edges${info.watertight ? ", watertight" : ""}.`;
  const materials = info.materials?.items ?? [];
  if (materials.length) {
    text += ` ${plural(materials.length, "material")}: `
      + materials.map((m) => `${m.name} (${m.base_color}${m.textured ? ", textured" : ""})`).join(", ") + ".";
  }
  const parts = info.parts ?? [];
  if (parts.length > 1) text += ` ${plural(parts.length, "part")}: ` + parts.map((p) => `${p.name} (${n(p.faces)} faces)`).join(", ") + ".";
  if (info.vertex_colors) text += " Vertex colors.";
  for (const warning of info.warnings ?? []) text += ` Warning: ${warning}`;
  return text;
}

async function upload(file: File): Promise<MeshInfo | null> {
  uploading?.abort();
  uploading = new AbortController();
  showError(meshError, "");
  meshInfo.textContent = `Uploading ${file.name}…`;
  fileInput.setAttribute("aria-busy", "true");
  try {
    const { data, error } = await uploadMesh({ body: { mesh: file }, signal: uploading.signal });
    if (error) {
      const still = mesh ? ` Still showing ${mesh.file.name}.` : "";
      place(describe(error, { upload: true, paths: form.paths() }).map((p) => ({ ...p, text: `${file.name}: ${p.text}${still}` })),
        { render: false });
      meshInfo.textContent = mesh ? describeMesh(mesh.info, mesh.file.name) : "";
      fileInput.setAttribute("aria-invalid", "true");
      return null;
    }
    fileInput.removeAttribute("aria-invalid");
    mesh = { info: data, file };
    meshInfo.textContent = describeMesh(data, file.name);
    return data;
  } catch (e) {
    if (uploading.signal.aborted) return null;
    showError(meshError, `${file.name}: the upload failed (${(e as Error).message}).`);
    return null;
  } finally {
    fileInput.removeAttribute("aria-busy");
  }
}

let refused: File | null = null;  // the last file whose upload failed, retried with a new API key

async function useFile(file: File): Promise<void> {
  // the render in flight (of the previous mesh) goes on unless this upload succeeds
  refused = null;
  if (!(await upload(file))) {
    refused = file;
    return;
  }
  $("placeholder").hidden = true;
  image.hidden = false;
  for (const b of buttons) b.disabled = false;
  rerender(0);
}

fileInput.addEventListener("change", () => {
  const file = fileInput.files?.[0];
  if (file) void useFile(file);
});

let samples: Sample[] = [];
sampleSelect.addEventListener("change", async () => {
  const sample = samples.find((s) => s.name === sampleSelect.value);
  if (!sample) return;
  meshInfo.textContent = `Fetching ${sample.name}…`;
  const { data, error } = await fetchSample(sample);
  if (error) showError(meshError, `${sample.name}: ${error.detail}`);
  else await useFile(data);
});

// drop a file anywhere on the page
let dragDepth = 0;
const dropzone = $("dropzone");
document.addEventListener("dragenter", (e) => {
  if (!e.dataTransfer?.types.includes("Files")) return;
  dragDepth++;
  dropzone.hidden = false;
});
document.addEventListener("dragleave", () => {
  dragDepth = Math.max(0, dragDepth - 1);
  if (dragDepth === 0) dropzone.hidden = true;
});
document.addEventListener("dragover", (e) => e.preventDefault());
document.addEventListener("drop", (e) => {
  e.preventDefault();
  dragDepth = 0;
  dropzone.hidden = true;
  const file = e.dataTransfer?.files[0];
  if (file) void useFile(file);
});

// ---- presets, modes, orbit -------------------------------------------------------------

presetSelect.addEventListener("change", () => {
  const request = presets[preset()];
  if (request) applyPreset(form, request);
  rerender(0);
});

for (const radio of document.querySelectorAll<HTMLInputElement>('input[name="mode"]')) {
  radio.addEventListener("change", () => {
    view.mode = radio.value as Mode;
    figure.hidden = view.mode !== "single";
    compare.hidden = view.mode === "single";
    rerender(0);
  });
}

attachOrbit(
  stage,
  () => ({ azimuth: Number(form.value("camera.azimuth")), elevation: Number(form.value("camera.elevation")) }),
  (orbit, done) => {
    form.set("camera.azimuth", orbit.azimuth);
    form.set("camera.elevation", orbit.elevation);
    form.refresh();
    rerender(done ? 0 : undefined);
  },
);

// ---- downloads and copies --------------------------------------------------------------

async function download(format: "png" | "svg"): Promise<void> {
  const request = currentRequest();
  if (!request || !mesh) return;
  const wanted = withField(request, "output.format", format);
  const stem = mesh.file.name.replace(/\.[^.]+$/, "");
  const last = view.last;
  if (last && JSON.stringify(last.request) === JSON.stringify(wanted) && last.blob.type.includes(format)) {
    save(last.blob, `${stem}.${format}`);
    return;
  }
  setText("copied", `Rendering the ${format.toUpperCase()}…`);
  const { data, error } = await renderMesh({ path: { mesh_id: mesh.info.id }, body: wanted });
  setText("copied", "");
  if (error) place(describe(error, { upload: false, paths: form.paths() }), { render: true });
  else save(data, `${stem}.${format}`);
}

$("download-png").addEventListener("click", () => void download("png"));
$("download-svg").addEventListener("click", () => void download("svg"));

async function copyText(what: string, text: string): Promise<void> {
  const ok = await copy(text);
  setText("copied", ok ? `Copied ${what}.` : `Could not copy ${what}: open "The request" below and copy it by hand.`);
  window.setTimeout(() => setText("copied", ""), 4000);
}

$("copy-json").addEventListener("click", () => {
  const request = currentRequest();
  if (request) void copyText("the request as JSON", asJson(request));
});
$("copy-curl").addEventListener("click", () => {
  const request = currentRequest();
  if (request && mesh) void copyText("the curl commands", asCurl(request, { id: mesh.info.id, name: mesh.file.name }, location.origin, hasApiKey()));
});

// ---- many views: a turntable, a sheet, a three-view drawing, through async jobs -------

let viewsJob: AbortController | null = null;

async function views(kind: Kind): Promise<void> {
  const request = currentRequest();
  if (!request || !mesh) return;
  viewsJob?.abort();
  const job = (viewsJob = new AbortController());
  const bar = $<HTMLProgressElement>("views-progress");
  const picture = $<HTMLImageElement>("views-image");
  showError($("views-error"), "");
  bar.hidden = false;
  bar.value = 0;
  const body = viewsRequest(kind, request, Number(form.value("camera.elevation")));
  try {
    const outcome = await runJob(mesh.info.id, body, (done, total) => {
      bar.max = total;
      bar.value = done;
      setText("views-status", `${done} of ${total} views rendered`);
    }, job.signal);
    if (outcome.error) {
      showError($("views-error"), outcome.error.detail);
      setText("views-status", "");
      return;
    }
    const stem = mesh.file.name.replace(/\.[^.]+$/, "");
    if (kind === "sheet") {
      save(outcome.blob, `${stem}-sheet.png`);
      setText("views-status", "Sheet downloaded.");
      return;
    }
    if (picture.src) URL.revokeObjectURL(picture.src);
    picture.src = URL.createObjectURL(outcome.blob);
    picture.alt = kind === "turntable" ? `${mesh.file.name} turning around, 36 frames` : `${mesh.file.name}: front, top, right and isometric views`;
    picture.dataset.kind = kind;
    picture.hidden = false;
    setText("views-status", kind === "turntable" ? "Turntable: an animated WebP, 36 frames." : "Three-view drawing (third angle).");
  } catch (e) {
    if (!job.signal.aborted) showError($("views-error"), `The job failed (${(e as Error).message}).`);
  } finally {
    if (viewsJob === job) bar.hidden = true;
  }
}

$("views-turntable").addEventListener("click", () => void views("turntable"));
$("views-sheet").addEventListener("click", () => void views("sheet"));
$("views-three").addEventListener("click", () => void views("three_view"));

// ---- start -----------------------------------------------------------------------------

async function loadPresets(): Promise<void> {
  const p = await listPresets().catch(() => null);
  if (p?.data) {
    presets = p.data;
    presetSelect.replaceChildren(...Object.keys(presets).map((name) => new Option(name.replace("_", " "), name)));
    presetSelect.value = "toon" in presets ? "toon" : Object.keys(presets)[0] ?? "toon";
    applyPreset(form, presets[preset()]!);
    showError($("preset-error"), "");
  } else {
    showError($("preset-error"), `Presets could not be loaded (${(p?.error as Problem | undefined)?.detail ?? "service unreachable"}); the controls still work.`);
  }
}

// the key stays in this page's memory (api.ts); a new one retries what needed it
keyInput.addEventListener("change", () => {
  setApiKey(keyInput.value);
  if (!Object.keys(presets).length) void loadPresets();
  if (refused) void useFile(refused);
  else if (mesh) rerender(0);
});

async function start(): Promise<void> {
  const [, s] = await Promise.all([loadPresets(), listSamples().catch(() => null)]);
  if (s?.data?.length) {
    samples = s.data;
    for (const sample of samples) sampleSelect.append(new Option(sample.name, sample.name));
    $("samples-field").hidden = false;
  }
  currentRequest();
  document.body.dataset.ready = "true";
}

void start();
