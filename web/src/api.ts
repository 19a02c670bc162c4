// The service's API as the front end uses it: upload once, render by id, presets.
//
// Shaped like the functions @hey-api/openapi-ts generates from the OpenAPI document
// (operation ids upload_mesh, render_mesh, list_presets; options { path, body, signal };
// results { data, error, response }), so swapping in the generated `inkmesh-client`
// changes this file only. Network failures and aborts throw; HTTP errors come back as
// `error`, the problem+json body.

import type { MeshInfo, Problem, RenderRequest, Sample } from "./types";

export type Result<T> =
  | { data: T; error: undefined; response: Response }
  | { data: undefined; error: Problem; response: Response };

type Call = { signal?: AbortSignal };

async function problemOf(response: Response): Promise<Problem> {
  const text = await response.text();
  try {
    const body = JSON.parse(text) as Partial<Problem>;
    if (typeof body.detail === "string") {
      return { title: response.statusText, type: "about:blank", ...body, status: response.status } as Problem;
    }
  } catch {
    // not JSON: a proxy's page, say; fall through
  }
  return {
    type: "about:blank",
    title: response.statusText || "HTTP error",
    status: response.status,
    detail: text.trim().slice(0, 300) || `the server answered ${response.status} ${response.statusText}`,
  };
}

async function settle<T>(response: Response, parse: (r: Response) => Promise<T>): Promise<Result<T>> {
  if (!response.ok) return { data: undefined, error: await problemOf(response), response };
  return { data: await parse(response), error: undefined, response };
}

/** POST /v1/meshes: parse and store a mesh; its id is the hash of its format and bytes. */
export async function uploadMesh(options: { body: { mesh: File | Blob; format?: string } } & Call): Promise<Result<MeshInfo>> {
  const form = new FormData();
  form.append("mesh", options.body.mesh);
  if (options.body.format) form.append("format", options.body.format);
  const response = await fetch("/v1/meshes", { method: "POST", body: form, signal: options.signal });
  return settle(response, (r) => r.json() as Promise<MeshInfo>);
}

/** POST /v1/meshes/{mesh_id}/render: the image (PNG or SVG by output.format) as a Blob. */
export async function renderMesh(options: { path: { mesh_id: string }; body?: RenderRequest } & Call): Promise<Result<Blob>> {
  const response = await fetch(`/v1/meshes/${encodeURIComponent(options.path.mesh_id)}/render`, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(options.body ?? {}),
    signal: options.signal,
  });
  return settle(response, (r) => r.blob());
}

/** GET /v1/presets: every preset, resolved into a full RenderRequest. */
export async function listPresets(options: Call = {}): Promise<Result<Record<string, RenderRequest>>> {
  const response = await fetch("/v1/presets", { signal: options.signal });
  return settle(response, (r) => r.json() as Promise<Record<string, RenderRequest>>);
}

/** GET /samples: the service's sample meshes (INKMESH_SAMPLES_DIR; empty when unset). */
export async function listSamples(options: Call = {}): Promise<Result<Sample[]>> {
  const response = await fetch("/samples", { signal: options.signal });
  return settle(response, (r) => r.json() as Promise<Sample[]>);
}

/** One sample mesh's bytes, as a File named like it (so its extension gives the format). */
export async function fetchSample(sample: Sample, options: Call = {}): Promise<Result<File>> {
  const response = await fetch(sample.url, { signal: options.signal });
  return settle(response, async (r) => new File([await r.blob()], sample.name));
}
