// Many views of the current style through async jobs: a turntable that plays as an animated
// WebP, a contact sheet to download, a three-view drawing. Each is one request with
// `Prefer: respond-async`; the job's progress (views done / total) drives the progress bar.

import { getJob, getJobResult, renderMesh as renderMeshSdk } from "inkmesh-client";
import type { RenderRequest as SchemaRequest } from "inkmesh-client";
import type { Problem, RenderRequest } from "./types";

export type Kind = "turntable" | "sheet" | "three_view";
export type Outcome = { blob: Blob; error?: undefined } | { blob?: undefined; error: Problem };

const POLL_MS = 150;
const SIDE = 320; // pixels per view: 36 of them stay quick on a CPU renderer

/** The multi-view request of `kind` for the style `request` shows (its camera left out:
 * the views give the cameras). */
export function viewsRequest(kind: Kind, request: RenderRequest, elevation: number): RenderRequest & { [k: string]: unknown } {
  const { camera: _camera, output, ...style } = request;
  const background = output?.background;
  const base = { ...style, output: { width: SIDE, height: SIDE, ...(background ? { background } : {}) } };
  if (kind === "turntable") {
    return { ...base, turntable: { frames: 36, elevation }, output: { ...base.output, format: "webp", fps: 12 } };
  }
  if (kind === "sheet") {
    return { ...base, turntable: { frames: 8, elevation }, output: { ...base.output, layout: "sheet", columns: 4, gap: 8, labels: true } };
  }
  return { preset: "three_view", output: { width: SIDE, height: SIDE, format: "svg", labels: true, iso: true } };
}

function problem(error: unknown, response: Response | undefined): Problem {
  if (error && typeof error === "object" && typeof (error as Problem).detail === "string") return error as Problem;
  return { type: "about:blank", title: "HTTP error", status: response?.status ?? 0,
           detail: `the server answered ${response?.status ?? "nothing"}` };
}

/** Run `body` as a job on `meshId`; `progress(done, total)` as it grows. */
export async function runJob(meshId: string, body: RenderRequest, progress: (done: number, total: number) => void,
                             signal: AbortSignal): Promise<Outcome> {
  const started = await renderMeshSdk({ path: { mesh_id: meshId }, body: body as SchemaRequest, signal,
                                        headers: { Prefer: "respond-async" } });
  if (started.response?.status !== 202 || !started.data || !("state" in started.data)) {
    return { error: problem(started.error, started.response) };
  }
  const id = started.data.id;
  progress(0, started.data.progress.total);
  for (;;) {
    await new Promise((resolve) => setTimeout(resolve, POLL_MS));
    if (signal.aborted) throw new DOMException("aborted", "AbortError");
    const { data, error, response } = await getJob({ path: { job_id: id }, signal });
    if (!data) return { error: problem(error, response) };
    progress(data.progress.done, data.progress.total);
    if (data.state === "failed") return { error: (data.error as Problem | null) ?? problem(null, response) };
    if (data.state === "cancelled") return { error: problem(null, response) };
    if (data.state === "done") break;
  }
  const result = await getJobResult({ path: { job_id: id }, signal, parseAs: "blob" });
  if (!(result.data instanceof Blob)) return { error: problem(result.error, result.response) };
  return { blob: result.data };
}
