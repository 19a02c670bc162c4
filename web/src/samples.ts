// The service's sample meshes (GET /samples, INKMESH_SAMPLES_DIR): the page's own endpoint,
// not part of the API schema, so not in the generated client.

import type { Result } from "./api";
import type { Problem, Sample } from "./types";

async function settle<T>(response: Response, parse: (r: Response) => Promise<T>): Promise<Result<T>> {
  if (response.ok) return { data: await parse(response), error: undefined, response };
  const body = (await response.json().catch(() => ({}))) as Partial<Problem>;
  return { data: undefined, response, error: { type: body.type ?? "about:blank", title: body.title ?? response.statusText,
    status: response.status, detail: body.detail ?? `the server answered ${response.status}` } };
}

/** Every sample mesh, sorted by name; empty when the service has none. */
export async function listSamples(options: { signal?: AbortSignal } = {}): Promise<Result<Sample[]>> {
  return settle(await fetch("/samples", { signal: options.signal }), (r) => r.json() as Promise<Sample[]>);
}

/** One sample mesh's bytes, as a File named like it (so its extension gives the format). */
export async function fetchSample(sample: Sample, options: { signal?: AbortSignal } = {}): Promise<Result<File>> {
  return settle(await fetch(sample.url, { signal: options.signal }), async (r) => new File([await r.blob()], sample.name));
}
