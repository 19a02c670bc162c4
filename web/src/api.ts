// The service's API as the front end uses it: upload once, render by id, presets — through
// the generated TypeScript client (`inkmesh-client`, clients/typescript) — plus the page's
// own /samples, which is not part of the API schema.
//
// One adjustment to the generated client's conventions: it returns a failed fetch (network
// error, abort) as `error` with no `response`; here those throw, so an `error` is always the
// service's problem+json.

import { listPresets as listPresetsSdk, renderMesh as renderMeshSdk, uploadMesh as uploadMeshSdk } from "inkmesh-client";
import type { RenderRequest as SchemaRequest } from "inkmesh-client";
import type { MeshInfo, Problem, RenderRequest } from "./types";

export type Result<T> =
  | { data: T; error: undefined; response: Response }
  | { data: undefined; error: Problem; response: Response };

type Call = { signal?: AbortSignal };

// The API key, when the service has them (INKMESH_API_KEYS_FILE): typed into the page and
// held only here, in memory: never in a URL, a cookie or storage. Sent as a header.
let apiKey = "";

/** Use `key` (trimmed; empty: none) for every API call from now on. */
export function setApiKey(key: string): void {
  apiKey = key.trim();
}

/** Whether a key is set (the curl commands then name a variable in its place). */
export function hasApiKey(): boolean {
  return apiKey !== "";
}

function auth(): { headers?: Record<string, string> } {
  return apiKey ? { headers: { Authorization: `Bearer ${apiKey}` } } : {};
}
type Generated = { data?: unknown; error?: unknown; response?: Response };

function problemOf(error: unknown, response: Response): Problem {
  if (error && typeof error === "object" && typeof (error as Problem).detail === "string") {
    const p = error as Problem;
    return { ...p, type: p.type || "about:blank", title: p.title || response.statusText, status: response.status };
  }
  const text = typeof error === "string" ? error.trim().slice(0, 300) : "";
  return { type: "about:blank", title: response.statusText || "HTTP error", status: response.status,
           detail: text || `the server answered ${response.status} ${response.statusText}` };
}

async function settle<T>(call: Promise<Generated>): Promise<Result<T>> {
  const { data, error, response } = await call;
  if (!response) throw error instanceof Error ? error : new Error(String(error ?? "fetch failed"));
  if (!response.ok) return { data: undefined, error: problemOf(error, response), response };
  return { data: data as T, error: undefined, response };
}

/** POST /v1/meshes: parse and store a mesh; its id is the hash of its format and bytes. */
export function uploadMesh(options: { body: { mesh: File | Blob; format?: string } } & Call): Promise<Result<MeshInfo>> {
  return settle(uploadMeshSdk({ body: options.body, signal: options.signal, ...auth() }));
}

/** POST /v1/meshes/{mesh_id}/render: the image (PNG or SVG by output.format) as a Blob. */
export function renderMesh(options: { path: { mesh_id: string }; body?: RenderRequest } & Call): Promise<Result<Blob>> {
  // a partial request (the preset fills in the rest) is not a SchemaRequest to tsc; see types.ts
  const body = options.body as SchemaRequest | undefined;
  return settle(renderMeshSdk({ path: options.path, body, signal: options.signal, parseAs: "blob", ...auth() }));
}

/** GET /v1/presets: every preset, resolved into a full RenderRequest. */
export function listPresets(options: Call = {}): Promise<Result<Record<string, RenderRequest>>> {
  return settle(listPresetsSdk({ signal: options.signal, ...auth() }));
}
