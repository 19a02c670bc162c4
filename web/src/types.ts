// The shapes the front end handles. Mesh info and field errors are the generated client's
// (inkmesh-client, named as in the OpenAPI document); a request and a problem are looser here.

import type { FieldError, MeshInfo } from "inkmesh-client";

export type { FieldError, MeshInfo };

export type PresetName = "toon" | "hidden_line" | "halo" | "wireframe" | "technical" | "lambert" | "flat" | "engraving"
  | "plotter" | "three_view" | "blueprint" | "ink" | "sketch";

/**
 * A RenderRequest as the page writes it: a preset plus the fields that differ from it. The
 * service merges the preset under these before validating, so a subtree may leave out its
 * union tag (`{"fill": {"color": ...}}` under the flat preset), which the schema's own
 * types (inkmesh-client's RenderRequest) cannot say.
 */
export type RenderRequest = {
  preset?: PresetName | null;
  output?: { [key: string]: unknown };
  camera?: { [key: string]: unknown };
  light?: { [key: string]: unknown };
  fill?: { [key: string]: unknown };
  lines?: { [key: string]: unknown };
};

/** RFC 9457 problem+json, with the members some kinds add (422, 415, 503). */
export type Problem = {
  type: string;
  title: string;
  status: number;
  detail: string;
  instance?: string;
  errors?: FieldError[];
  supported_formats?: string[];
  retry_after_s?: number;
};

/** GET /samples (a front-end endpoint, not in the API schema). */
export type Sample = { name: string; bytes: number; url: string };
