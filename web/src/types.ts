// The RenderRequest fields the front end sets, named as in the service's OpenAPI document
// (components/schemas). Every field is optional: a request names a preset and overrides.

export type PresetName = "toon" | "hidden_line" | "halo" | "wireframe" | "technical" | "lambert" | "flat";

/** A partial RenderRequest as JSON: what the controls differ in from the preset. */
export type RenderRequest = {
  preset?: PresetName | null;
  output?: { [key: string]: unknown };
  camera?: { [key: string]: unknown };
  light?: { [key: string]: unknown };
  fill?: { [key: string]: unknown };
  lines?: { [key: string]: unknown };
};

/** POST /v1/meshes and GET /v1/meshes/{id}. */
export type MeshInfo = {
  id: string;
  format: string;
  bytes: number;
  vertices: number;
  faces: number;
  bounds: number[][];
  boundary_edges: number;
  non_manifold_edges: number;
  crease_edges: number;
  watertight: boolean;
};

/** One entry of a 422's `errors`: pydantic's field path and reason. */
export type FieldError = { loc: (string | number)[]; msg: string; type: string };

/** RFC 9457 application/problem+json, as the service sends it. */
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
