// The request the controls stand for, written as the preset plus what differs from it.
//
// The preset's resolved RenderRequest (GET /v1/presets) is the baseline: a control whose
// value equals the preset's is left out. Where the fill mode or the silhouette method is not
// the preset's, the service replaces that subtree rather than merging into it, so every
// active field of the subtree is written. The result is exactly what the controls show.

import { BANDS, FIELDS, LEVELS, STROKE_TYPES, sketchFlag, strokeFlag, type Value } from "./fields";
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

/** The line type whose stroke style `path` belongs to, if any. */
function strokeType(path: string): string | undefined {
  const match = /^lines\.([a-z_]+)\.stroke\./.exec(path);
  return match ? match[1] : undefined;
}

const UNIONS: [string, string][] = [["fill", "mode"], ["lines.silhouette", "method"]];

function sameColor(a: unknown, b: unknown): boolean {
  return typeof a === "string" && typeof b === "string" && a.toLowerCase() === b.toLowerCase();
}

/** A control whose value the service would not accept as it stands (an empty number box). */
export type Invalid = { path: string; message: string };

/** A number control's value, or what is wrong with it. */
function numberAt(form: Form, path: string): number | Invalid {
  const value = Number(form.value(path));
  const field = FIELDS.find((f) => f.path === path)!;
  return Number.isFinite(value) ? value : { path, message: `${field.label}: enter a number` };
}

const isInvalid = (x: unknown): x is Invalid => typeof x === "object" && x !== null && "message" in x;

type Change = { value: unknown } | Invalid | undefined;

/** lines.hidden.style_by_level from the level controls: undefined when it stays the preset's. */
function levelStyles(form: Form, baseline: RenderRequest | undefined): Change {
  const field = FIELDS.find((f) => f.path === "ui.level_styles")!;
  if (!form.active(field)) return undefined;
  const count = Number(form.value("ui.level_styles"));
  const base = get(baseline, "lines.hidden.style_by_level");
  if (count === 0) return base ? { value: null } : undefined;
  const styles = [];
  for (const level of LEVELS.slice(0, count)) {
    const width = numberAt(form, `ui.level${level}.width`);
    const dash = numberAt(form, `ui.level${level}.dash`);
    if (isInvalid(width)) return width;
    if (isInvalid(dash)) return dash;
    styles.push({ mode: String(form.value(`ui.level${level}.mode`)),
                  color: String(form.value(`ui.level${level}.color`)).toLowerCase(), width, dash });
  }
  const same = Array.isArray(base) && JSON.stringify(base.map((b: Json) => ({ ...b, color: String(b.color).toLowerCase() })))
    === JSON.stringify(styles);
  return same ? undefined : { value: styles };
}

/** fill.spacing and fill.angles from the band controls: undefined when they stay the preset's. */
function bandLists(form: Form, baseline: RenderRequest | undefined): { value: Json } | Invalid | undefined {
  const field = FIELDS.find((f) => f.path === "ui.custom_bands")!;
  if (!form.active(field)) return undefined;
  const base = { spacing: get(baseline, "fill.spacing") ?? null, angles: get(baseline, "fill.angles") ?? null };
  if (!form.value("ui.custom_bands")) {
    const drop = Object.fromEntries(Object.entries(base).filter(([, v]) => v !== null).map(([k]) => [k, null]));
    return Object.keys(drop).length ? { value: drop } : undefined;
  }
  const count = Math.round(Number(form.value("fill.bands")));
  const lists: Json = { spacing: [], angles: [] };
  for (const band of BANDS.slice(0, count)) {
    const spacing = numberAt(form, `ui.band${band}.spacing`);
    const angle = numberAt(form, `ui.band${band}.angle`);
    if (isInvalid(spacing)) return spacing;
    if (isInvalid(angle)) return angle;
    (lists.spacing as number[]).push(spacing);
    (lists.angles as number[]).push(angle);
  }
  const changed = Object.fromEntries(Object.entries(lists).filter(([k, v]) => JSON.stringify(v) !== JSON.stringify(base[k as keyof typeof base])));
  return Object.keys(changed).length ? { value: changed } : undefined;
}

export function buildRequest(form: Form, preset: PresetName, baseline: RenderRequest | undefined): RenderRequest | Invalid {
  const out: Json = { preset };
  const replaced = UNIONS.filter(([root, tag]) => form.value(`${root}.${tag}`) !== get(baseline, `${root}.${tag}`))
    .map(([root]) => root + ".");
  const custom = Boolean(form.value("ui.custom_tones"));
  const styled = new Set(STROKE_TYPES.map(([type]) => type).filter((type) => Boolean(form.value(strokeFlag(type)))));
  const sketched = new Set([...styled].filter((type) => Boolean(form.value(sketchFlag(type)))));
  for (const field of FIELDS) {
    if (field.path.startsWith("ui.") || !form.active(field)) continue;
    const type = strokeType(field.path);
    if (type && !styled.has(type)) continue;
    if (type && !sketched.has(type) && field.path.startsWith(`lines.${type}.stroke.sketch.`)) continue;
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
    // a part the preset leaves unset (null), at the values that mean "unset": leave it so
    const parent = get(baseline, field.path.slice(0, field.path.lastIndexOf(".")));
    if (parent === null && value === field.initial) continue;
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
  for (const [type] of STROKE_TYPES) {
    const at = `lines.${type}.stroke`;
    if (!styled.has(type) && get(baseline, at)) set(out, at, null);
    else if (styled.has(type) && !sketched.has(type) && get(baseline, `${at}.sketch`)) set(out, `${at}.sketch`, null);
  }
  const levels = levelStyles(form, baseline);
  if (levels && "message" in levels) return levels;
  if (levels) set(out, "lines.hidden.style_by_level", levels.value);
  if (!["dashed", "faint"].includes(String(form.value("lines.hidden.mode")))) {
    // no hidden lines drawn: the preset's levels would be refused with them
    for (const key of ["levels", "style_by_level"]) {
      if (get(baseline, `lines.hidden.${key}`) != null) set(out, `lines.hidden.${key}`, null);
    }
  }
  const bands = bandLists(form, baseline);
  if (bands && "message" in bands) return bands;
  if (bands) for (const [key, value] of Object.entries(bands.value)) set(out, `fill.${key}`, value);
  if (form.value("ui.transparent") && get(baseline, "output.background") !== "transparent") {
    set(out, "output.background", "transparent");
  }
  return out as RenderRequest;
}

/** Whether a part of the request above `path` is null (e.g. a line type's stroke style). */
function underNull(request: unknown, path: string): boolean {
  const keys = path.split(".");
  return keys.slice(1).some((_, i) => get(request, keys.slice(0, i + 1).join(".")) === null);
}

/** Set every control to the preset's values (fields of another fill mode are kept). */
export function applyPreset(form: Form, request: RenderRequest): void {
  for (const field of FIELDS) {
    const value = get(request, field.path);
    if (typeof value === "string" || typeof value === "number" || typeof value === "boolean") form.set(field.path, value);
    else if (value === null && field.none !== undefined) form.set(field.path, field.none);
    else if (underNull(request, field.path)) form.set(field.path, field.initial); // unset by the preset
  }
  for (const [type] of STROKE_TYPES) {
    const at = `lines.${type}.stroke`;
    form.set(strokeFlag(type), Boolean(get(request, at)));
    form.set(sketchFlag(type), Boolean(get(request, `${at}.sketch`)));
    const dash = get(request, `${at}.dash`);
    if (Array.isArray(dash) && typeof dash[0] === "number") form.set(`${at}.dash`, dash[0]);
  }
  const styles = get(request, "lines.hidden.style_by_level");
  form.set("ui.level_styles", Array.isArray(styles) ? styles.length : 0);
  if (Array.isArray(styles)) {
    styles.forEach((style: Json, i: number) => {
      for (const key of ["mode", "color", "width", "dash"]) form.set(`ui.level${i + 1}.${key}`, style[key] as Value);
    });
  }
  const spacing = get(request, "fill.spacing");
  const angles = get(request, "fill.angles");
  form.set("ui.custom_bands", Array.isArray(spacing) || Array.isArray(angles));
  form.fillBands(Array.isArray(spacing) ? spacing as number[] : null, Array.isArray(angles) ? angles as number[] : null);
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
