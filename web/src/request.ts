// The request the controls stand for, written as the preset plus what differs from it.
//
// The preset's resolved RenderRequest (GET /v1/presets) is the baseline: a control whose
// value equals the preset's is left out. Where the fill mode or the silhouette method is not
// the preset's, the service replaces that subtree rather than merging into it, so every
// active field of the subtree is written. The result is exactly what the controls show.

import { FIELDS, type Value } from "./fields";
import type { Form } from "./controls";
import type { PresetName, RenderRequest } from "./types";

type Json = { [key: string]: unknown };

export function get(obj: unknown, path: string): unknown {
  let cur: unknown = obj;
  for (const key of path.split(".")) {
    if (cur === null || typeof cur !== "object") return undefined;
    cur = (cur as Json)[key];
  }
  return cur;
}

export function set(obj: Json, path: string, value: unknown): void {
  const keys = path.split(".");
  let cur = obj;
  for (const key of keys.slice(0, -1)) {
    if (typeof cur[key] !== "object" || cur[key] === null) cur[key] = {};
    cur = cur[key] as Json;
  }
  cur[keys[keys.length - 1]!] = value;
}

const STROKE = "lines.silhouette.stroke";

const UNIONS: [string, string][] = [["fill", "mode"], ["lines.silhouette", "method"]];

function sameColor(a: unknown, b: unknown): boolean {
  return typeof a === "string" && typeof b === "string" && a.toLowerCase() === b.toLowerCase();
}

/** A control whose value the service would not accept as it stands (an empty number box). */
export type Invalid = { path: string; message: string };

export function buildRequest(form: Form, preset: PresetName, baseline: RenderRequest | undefined): RenderRequest | Invalid {
  const out: Json = { preset };
  const replaced = UNIONS.filter(([root, tag]) => form.value(`${root}.${tag}`) !== get(baseline, `${root}.${tag}`))
    .map(([root]) => root + ".");
  const custom = Boolean(form.value("ui.custom_tones"));
  const stroke = Boolean(form.value("ui.stroke"));
  const sketch = stroke && Boolean(form.value("ui.sketch"));
  for (const field of FIELDS) {
    if (field.path.startsWith("ui.") || !form.active(field)) continue;
    if (!stroke && field.path.startsWith(`${STROKE}.`)) continue;
    if (!sketch && field.path.startsWith(`${STROKE}.sketch.`)) continue;
    if (custom && field.path.startsWith("fill.tones.")) continue;
    let value: Value | null | undefined = form.value(field.path);
    if (field.none !== undefined && value === field.none) value = null;
    if (field.pair && typeof value === "number") {
      const pattern = [value, value];
      if (JSON.stringify(pattern) !== JSON.stringify(get(baseline, field.path))) set(out, field.path, pattern);
      continue;
    }
    if (typeof value === "number" && !Number.isFinite(value)) {
      return { path: field.path, message: `${field.label}: enter a number` };
    }
    if (field.path === "output.margin" && !form.active(FIELDS.find((f) => f.path === "ui.page")!)) continue;
    if (field.kind === "number" && typeof value === "number" && field.step === 1) value = Math.round(value);
    const whole = replaced.some((root) => field.path.startsWith(root));
    const base = get(baseline, field.path) ?? null;
    if (!whole && (value === base || sameColor(value, base))) continue;
    set(out, field.path, value);
  }
  if (custom && String(form.value("fill.mode")) === "toon") set(out, "fill.tones", form.tones());
  const page = String(form.value("ui.page") ?? "");
  const svg = form.value("output.format") === "svg";
  if (svg && page !== (get(baseline, "output.page") ?? "")) set(out, "output.page", page === "" ? null : page);
  // switched off here but styled by the preset: say so, or the preset's style stays
  if (!stroke && get(baseline, STROKE)) set(out, STROKE, null);
  else if (stroke && !sketch && get(baseline, `${STROKE}.sketch`)) set(out, `${STROKE}.sketch`, null);
  if (form.value("ui.transparent") && get(baseline, "output.background") !== "transparent") {
    set(out, "output.background", "transparent");
  }
  return out as RenderRequest;
}

/** Set every control to the preset's values (fields of another fill mode are kept). */
export function applyPreset(form: Form, request: RenderRequest): void {
  for (const field of FIELDS) {
    const value = get(request, field.path);
    if (typeof value === "string" || typeof value === "number" || typeof value === "boolean") form.set(field.path, value);
    else if (value === null && field.none !== undefined) form.set(field.path, field.none);
  }
  form.set("ui.stroke", Boolean(get(request, STROKE)));
  form.set("ui.sketch", Boolean(get(request, `${STROKE}.sketch`)));
  const dash = get(request, `${STROKE}.dash`);
  if (Array.isArray(dash) && typeof dash[0] === "number") form.set(`${STROKE}.dash`, dash[0]);
  const tones = get(request, "fill.tones");
  if (Array.isArray(tones)) form.setTones(tones as string[]);
  else if (tones) form.setTones(null);
  const page = get(request, "output.page");
  form.set("ui.page", typeof page === "string" ? page : "");
  const background = get(request, "output.background");
  form.set("ui.transparent", background === "transparent");
  if (background === "transparent") form.set("output.background", "#ffffff");
  form.refresh();
}

/** A copy of `request` with `path` set (for the comparison renders and downloads). */
export function withField(request: RenderRequest, path: string, value: unknown): RenderRequest {
  const copy = structuredClone(request) as Json;
  set(copy, path, value);
  return copy as RenderRequest;
}
