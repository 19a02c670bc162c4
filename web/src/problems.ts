// The service's problem+json errors in plain words, and which control each one is about.

import { FIELDS } from "./fields";
import type { FieldError, Problem } from "./types";

/** Where an error belongs: beside a control (by request path), the mesh picker, or the view. */
export type Placement = { path: string; text: string } | { path: "mesh"; text: string } | { path: null; text: string };

const LABELS = new Map(FIELDS.map((f) => [f.path, f.label]));
LABELS.set("fill.tones", "Tone colors");

function sentence(text: string): string {
  const t = text.trim();
  return t ? t[0]!.toUpperCase() + t.slice(1) + (/[.!?]$/.test(t) ? "" : ".") : t;
}

/** pydantic's reason, made readable: "Input should be less than or equal to 2048" → "must be at most 2048". */
function reason(msg: string): string {
  return msg
    .replace(/^Input should be less than or equal to/, "must be at most")
    .replace(/^Input should be greater than or equal to/, "must be at least")
    .replace(/^Input should be less than/, "must be less than")
    .replace(/^Input should be greater than/, "must be greater than")
    .replace(/^String should match pattern .*$/, "is not a CSS hex color (#rgb, #rrggbb or #rrggbbaa)")
    .replace(/^Input should be/, "must be")
    .replace(/^Value error, /, "");
}

/**
 * The control a 422 field path names. pydantic's path also carries the body's name and the
 * tags of unions (`["body", "lines", "silhouette", "object_space", "width"]`), so a control
 * matches when its path is a subsequence of the location that ends where the location does
 * (or the location goes on into a list, as for tone colors); the longest match wins.
 */
export function controlFor(loc: (string | number)[], paths: string[]): string | null {
  const parts = loc.map(String);
  let best: string | null = null;
  for (const path of paths) {
    const want = path.split(".");
    let i = 0;
    let last = -1;
    for (let j = 0; j < parts.length && i < want.length; j++) {
      if (parts[j] === want[i]) { i++; last = j; }
    }
    const tail = parts.slice(last + 1);
    const ends = tail.every((p) => /^\d+$/.test(p) || p.startsWith("list["));
    if (i === want.length && ends && (!best || path.length > best.length)) best = path;
  }
  return best;
}

function fieldError(error: FieldError, paths: string[]): Placement {
  const path = controlFor(error.loc, paths);
  const where = error.loc.filter((p) => p !== "body" && p !== "params").join(".");
  if (path) return { path, text: sentence(`${LABELS.get(path) ?? where} ${reason(error.msg)}`) };
  return { path: null, text: sentence(`${where || "the request"}: ${reason(error.msg)}`) };
}

const UPLOAD_TITLES: Record<number, string> = {
  400: "This file is not a mesh the service can use",
  413: "This mesh is too large for the service",
  415: "This file type is not supported",
};

/** Plain-words messages for a problem from an upload (`upload`) or a render. */
export function describe(problem: Problem, { upload, paths }: { upload: boolean; paths: string[] }): Placement[] {
  if (problem.status === 422 && problem.errors?.length) return problem.errors.map((e) => fieldError(e, paths));
  const detail = sentence(problem.detail || problem.title);
  if (upload || problem.status === 400 || problem.status === 415) {
    const head = UPLOAD_TITLES[problem.status] ?? "The upload failed";
    const formats = problem.supported_formats?.length ? ` Supported formats: ${problem.supported_formats.join(", ")}.` : "";
    return [{ path: "mesh", text: `${head}: ${detail}${formats}` }];
  }
  if (problem.status === 503) {
    return [{ path: null, text: `The service is busy; try again in ${problem.retry_after_s ?? 1} s. (${detail})` }];
  }
  if (problem.status === 504) return [{ path: null, text: `The render took too long: ${detail}` }];
  return [{ path: null, text: `The render failed (${problem.status} ${problem.title}): ${detail}` }];
}
