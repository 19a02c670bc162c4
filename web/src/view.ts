// The render loop: a change schedules a render (debounced); a new render aborts the one in
// flight (AbortController). One image, or one per method in a comparison, all by mesh id.

import { renderMesh } from "./api";
import type { Problem, RenderRequest } from "./types";

export type Mode = "single" | "silhouette" | "smooth" | "wireframe";
export type Variant = { label: string; request: RenderRequest };
export type Rendered = { blob: Blob; request: RenderRequest; ms: number; renderer: string };

export type ViewDeps = {
  meshId: () => string | null;
  /** The mesh was evicted from the store (404): upload it again; false when that failed. */
  reupload: () => Promise<boolean>;
  onStart: () => void;
  onProblem: (problem: Problem) => void;
  onRendered: (r: Rendered) => void;
};

const DEBOUNCE_MS = 150;

type Outcome = { ok: true; rendered: Rendered } | { ok: false; problem: Problem } | { ok: false; aborted: true };

async function renderOnce(meshId: string, request: RenderRequest, signal: AbortSignal): Promise<Outcome> {
  const t0 = performance.now();
  try {
    const { data, error, response } = await renderMesh({ path: { mesh_id: meshId }, body: request, signal });
    if (error) return { ok: false, problem: error };
    return { ok: true, rendered: { blob: data, request, ms: performance.now() - t0,
                                   renderer: response.headers.get("X-Inkmesh-Renderer") ?? "unknown" } };
  } catch (e) {
    if (signal.aborted) return { ok: false, aborted: true };
    return { ok: false, problem: { type: "about:blank", title: "Network error", status: 0,
                                   detail: `the service could not be reached (${(e as Error).message})` } };
  }
}

export class View {
  mode: Mode = "single";
  private timer: number | undefined;
  private controller: AbortController | null = null;
  private urls: string[] = [];
  last: Rendered | null = null;

  constructor(
    private readonly figure: HTMLElement,
    private readonly image: HTMLImageElement,
    private readonly compare: HTMLElement,
    private readonly deps: ViewDeps,
  ) {}

  /** Render `request` (or the comparison's variants) after the debounce. */
  schedule(request: () => RenderRequest | null, variants: () => Variant[], delay = DEBOUNCE_MS): void {
    window.clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      const r = request();
      if (r) void (this.mode === "single" ? this.single(r) : this.many(variants()));
    }, delay);
  }

  private begin(): AbortSignal | null {
    this.controller?.abort();
    if (!this.deps.meshId()) return null;
    this.controller = new AbortController();
    this.deps.onStart();
    return this.controller.signal;
  }

  private async withRetry(request: RenderRequest, signal: AbortSignal): Promise<Outcome> {
    let outcome = await renderOnce(this.deps.meshId()!, request, signal);
    if (!outcome.ok && "problem" in outcome && outcome.problem.status === 404 && (await this.deps.reupload())) {
      outcome = await renderOnce(this.deps.meshId()!, request, signal);
    }
    return outcome;
  }

  private show(img: HTMLImageElement, blob: Blob): void {
    const url = URL.createObjectURL(blob);
    this.urls.push(url);
    img.src = url;
  }

  private release(keep: number): void {
    while (this.urls.length > keep) URL.revokeObjectURL(this.urls.shift()!);
  }

  private async single(request: RenderRequest): Promise<void> {
    const signal = this.begin();
    if (!signal) return;
    this.figure.dataset.status = "rendering";
    this.figure.setAttribute("aria-busy", "true");
    const outcome = await this.withRetry(request, signal);
    if (signal.aborted) return;
    this.figure.removeAttribute("aria-busy");
    if (outcome.ok) {
      this.release(0);
      this.show(this.image, outcome.rendered.blob);
      await this.image.decode().catch(() => undefined);
      if (signal.aborted) return;
      this.last = outcome.rendered;
      this.figure.dataset.status = "done";
      this.figure.dataset.renders = String(Number(this.figure.dataset.renders ?? 0) + 1);
      this.deps.onRendered(outcome.rendered);
    } else if ("problem" in outcome) {
      this.figure.dataset.status = "error";
      this.deps.onProblem(outcome.problem);
    }
  }

  private async many(variants: Variant[]): Promise<void> {
    const signal = this.begin();
    if (!signal) return;
    this.compare.dataset.status = "rendering";
    this.compare.setAttribute("aria-busy", "true");
    this.release(0);
    const figures = variants.map((v) => {
      const img = document.createElement("img");
      img.alt = `Rendered with ${v.label}`;
      const caption = document.createElement("figcaption");
      caption.textContent = `${v.label}: rendering…`;
      const fig = document.createElement("figure");
      fig.className = "variant";
      fig.append(img, caption);
      return { fig, img, caption, variant: v };
    });
    this.compare.replaceChildren(...figures.map((f) => f.fig));
    const outcomes = await Promise.all(figures.map(async (f) => {
      const outcome = await this.withRetry(f.variant.request, signal);
      if (signal.aborted) return outcome;
      if (outcome.ok) {
        this.show(f.img, outcome.rendered.blob);
        f.caption.textContent = `${f.variant.label} · ${Math.round(outcome.rendered.ms)} ms`;
      } else if ("problem" in outcome) {
        f.caption.textContent = `${f.variant.label}: failed — ${outcome.problem.detail}`;
        f.fig.classList.add("failed");
      }
      return outcome;
    }));
    if (signal.aborted) return;
    this.compare.removeAttribute("aria-busy");
    const failed = outcomes.find((o) => !o.ok && "problem" in o);
    this.compare.dataset.status = failed ? "error" : "done";
    this.compare.dataset.renders = String(Number(this.compare.dataset.renders ?? 0) + 1);
    if (failed && "problem" in failed) this.deps.onProblem(failed.problem);
    const first = outcomes.find((o) => o.ok);
    if (first && first.ok) this.deps.onRendered({ ...first.rendered, ms: Math.max(...outcomes.map((o) => (o.ok ? o.rendered.ms : 0))) });
  }
}
