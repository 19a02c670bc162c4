// Every control of the form, as data: which RenderRequest field it sets, its label, range
// and initial value (the schema's default). controls.ts turns these into labelled inputs.
// Paths starting with "ui." are the page's own state, never sent.

export type Value = string | number | boolean;

export type Field = {
  id: string;
  label: string;
  path: string;
  kind: "range" | "number" | "select" | "color" | "checkbox";
  initial: Value;
  min?: number;
  max?: number;
  step?: number;
  unit?: string;
  /** select options: [value, label]; numeric selects carry numbers. */
  options?: [Value, string][];
  /** The option that stands for null (the schema's "not set"), e.g. "all levels". */
  none?: Value;
  /** Sent as the pattern [value, value] (a dash length for a dash array). */
  pair?: boolean;
  /** Shown only while the field at `path` has one of `values`. */
  when?: { path: string; values: Value[] };
  /** Disabled while this checkbox field (a path) is off. */
  requires?: string;
  /** Shown only while the select at `path` is `value`, but sent either way (one line type's
   * stroke controls out of several). */
  tab?: { path: string; value: Value };
  help?: string;
};

export type Section = { id: string; title: string; fields: Field[] };

const TOON = { path: "fill.mode", values: ["toon"] };
const COLORED = { path: "fill.mode", values: ["flat", "lambert", "gooch"] };
const SHADED = { path: "fill.mode", values: ["flat", "lambert", "toon", "gooch"] };
const LIT = { path: "fill.mode", values: ["lambert", "toon", "gooch"] };
const HATCH = { path: "fill.mode", values: ["hatch"] };
const SVG = { path: "output.format", values: ["svg"] };
const DRAWN_HIDDEN = { path: "lines.hidden.mode", values: ["dashed", "faint"] };

export const SILHOUETTE_METHODS: [string, string][] = [
  ["object_space", "object space (edges)"],
  ["smooth", "smooth (interpolated n·v)"],
  ["texture", "texture (sphere map)"],
  ["backface_lines", "back faces as lines"],
  ["backface_fill", "inverted hull"],
  ["image_space", "image space (buffers)"],
];

export const WIREFRAME_METHODS: [string, string][] = [
  ["polygon_offset", "polygon offset"],
  ["stencil", "stencil (exact)"],
  ["texture", "line texture"],
];

/** Line types whose chained strokes can be styled, with the prefix of their controls' ids
 * (the silhouette's controls keep the unprefixed ids). */
export const STROKE_TYPES: [string, string, string][] = [
  ["silhouette", "", "silhouettes"],
  ["crease", "crease-", "creases"],
  ["boundary", "boundary-", "boundaries"],
  ["material_boundary", "matb-", "material boundaries"],
  ["intersection", "intersection-", "intersections"],
  ["light_contour", "light-contour-", "light contours"],
  ["wireframe", "wire-", "wireframe"],
];

/** The page's checkboxes that switch a line type's stroke style (and its sketch passes) on. */
export const strokeFlag = (type: string): string => (type === "silhouette" ? "ui.stroke" : `ui.stroke_${type}`);
export const sketchFlag = (type: string): string => (type === "silhouette" ? "ui.sketch" : `ui.sketch_${type}`);

function strokeFields(type: string, prefix: string, noun: string): Field[] {
  const at = `lines.${type}.stroke`;
  const on = strokeFlag(type);
  const sketch = sketchFlag(type);
  const tab = { path: "ui.stroke_type", value: type };
  const notes: Record<string, string> = {
    silhouette: "Drawn from the vector drawing along the chained strokes (object space or smooth silhouettes; no halo).",
    wireframe: "Needs the polygon offset wireframe method; no halo.",
  };
  const fields: Field[] = [
    { id: `${prefix}stroke-on`, label: `Style the ${noun}`, path: on, kind: "checkbox", initial: false,
      help: notes[type] ?? "Drawn from the vector drawing along the chained strokes; no halo." },
    { id: `${prefix}taper-start`, label: "Taper at the start", path: `${at}.taper.start`, kind: "range", initial: 0, min: 0, max: 100, step: 1, unit: "px", requires: on },
    { id: `${prefix}taper-end`, label: "Taper at the end", path: `${at}.taper.end`, kind: "range", initial: 0, min: 0, max: 100, step: 1, unit: "px", requires: on },
    { id: `${prefix}depth-near`, label: "Width near", path: `${at}.thickness_by_depth.near`, kind: "range", initial: 1, min: 0, max: 3, step: 0.05, unit: "×", requires: on },
    { id: `${prefix}depth-far`, label: "Width far", path: `${at}.thickness_by_depth.far`, kind: "range", initial: 1, min: 0, max: 3, step: 0.05, unit: "×", requires: on },
    { id: `${prefix}stroke-dash`, label: "Dash length", path: `${at}.dash`, kind: "number", initial: 0, min: 0, max: 256, step: 1, unit: "px", none: 0, pair: true, requires: on,
      help: "Dash and gap along the stroke; 0 = solid." },
    { id: `${prefix}stroke-caps`, label: "Caps", path: `${at}.caps`, kind: "select", initial: "round", requires: on,
      options: [["round", "round"], ["butt", "butt"], ["square", "square"]] },
    { id: `${prefix}stroke-opacity`, label: "Opacity", path: `${at}.opacity`, kind: "range", initial: 1, min: 0.05, max: 1, step: 0.05, requires: on },
    { id: `${prefix}sketch-on`, label: "Sketchy passes", path: sketch, kind: "checkbox", initial: false, requires: on },
    { id: `${prefix}sketch-amplitude`, label: "Sketch amplitude", path: `${at}.sketch.amplitude`, kind: "range", initial: 1.5, min: 0.1, max: 8, step: 0.1, unit: "px", requires: sketch },
    { id: `${prefix}sketch-wavelength`, label: "Sketch wavelength", path: `${at}.sketch.wavelength`, kind: "range", initial: 40, min: 5, max: 200, step: 1, unit: "px", requires: sketch },
    { id: `${prefix}sketch-passes`, label: "Sketch passes", path: `${at}.sketch.passes`, kind: "number", initial: 2, min: 1, max: 8, step: 1, requires: sketch },
    { id: `${prefix}sketch-seed`, label: "Sketch seed", path: `${at}.sketch.seed`, kind: "number", initial: 0, min: 0, max: 1000000, step: 1, requires: sketch },
  ];
  return fields.map((f) => ({ ...f, tab }));
}

const STROKES: Section = {
  id: "stroke", title: "Stroke styles", fields: [
    { id: "stroke-type", label: "Line type", path: "ui.stroke_type", kind: "select", initial: "silhouette",
      options: STROKE_TYPES.map(([type, , noun]) => [type, noun] as [Value, string]),
      help: "Each line type keeps its own stroke style; pick one to edit it." },
    ...STROKE_TYPES.flatMap(([type, prefix, noun]) => strokeFields(type, prefix, noun)),
  ],
};

/** Occlusion levels that can each have a style of their own (lines.hidden.style_by_level). */
export const LEVELS = [1, 2, 3];

function levelFields(level: number): Field[] {
  const at = `ui.level${level}`;
  const when = { path: "ui.level_styles", values: LEVELS.filter((n) => n >= level) };
  const behind = level === 1 ? "1 surface" : `${level} surfaces`;
  return [
    { id: `level${level}-mode`, label: `Behind ${behind}: style`, path: `${at}.mode`, kind: "select", initial: "dashed", when,
      options: [["dashed", "dashed"], ["faint", "faint (solid)"]] },
    { id: `level${level}-color`, label: `Behind ${behind}: color`, path: `${at}.color`, kind: "color", initial: "#7f7f7f", when },
    { id: `level${level}-width`, label: `Behind ${behind}: width`, path: `${at}.width`, kind: "range", initial: 1, min: 0.5, max: 8, step: 0.05, unit: "px", when },
    { id: `level${level}-dash`, label: `Behind ${behind}: dash`, path: `${at}.dash`, kind: "number", initial: 6, min: 1, max: 256, step: 1, unit: "px", when },
  ];
}

/** Hatch bands that can each have their own spacing and angle (fill.spacing, fill.angles). */
export const BANDS = [1, 2, 3, 4, 5, 6, 7, 8];

function bandFields(band: number): Field[] {
  // band 1 is the darkest (index 0 of the request's lists)
  const when = { path: "fill.bands", values: BANDS.filter((n) => n >= band) };
  return [
    { id: `band${band}-spacing`, label: `Band ${band} spacing`, path: `ui.band${band}.spacing`, kind: "number", initial: 0, min: 0, max: 256, step: 0.05, unit: "px", when, requires: "ui.custom_bands",
      help: band === 1 ? "Band 1 is the darkest; spacing 0 leaves a band blank." : undefined },
    { id: `band${band}-angle`, label: `Band ${band} angle`, path: `ui.band${band}.angle`, kind: "number", initial: 45, min: -360, max: 360, step: 1, unit: "°", when, requires: "ui.custom_bands" },
  ];
}

export const SECTIONS: Section[] = [
  {
    id: "fill", title: "Fill", fields: [
      { id: "fill-mode", label: "Fill mode", path: "fill.mode", kind: "select", initial: "toon",
        options: [["none", "none (lines only)"], ["flat", "flat"], ["lambert", "Lambert"], ["toon", "toon"], ["gooch", "Gooch (cool to warm)"], ["hatch", "hatching (tone from lines)"]] },
      { id: "fill-source", label: "Colors", path: "fill.source", kind: "select", initial: "auto", when: SHADED,
        options: [["auto", "asset (when it has colors)"], ["asset", "asset (always)"], ["uniform", "uniform (the color below)"]],
        help: "The uploaded model's own materials, textures and vertex colors, or one color for all." },
      { id: "fill-smoothing", label: "Shading smoothing", path: "fill.smoothing", kind: "range", initial: 0, min: 0, max: 32, step: 1, when: LIT,
        help: "Smooths the shading normals of scanned surfaces; the lines stay on the geometry." },
      { id: "hatch-space", label: "Hatch space", path: "fill.space", kind: "select", initial: "screen", when: HATCH,
        options: [["screen", "screen (fixed to the image)"], ["object", "object (follows the surface)"]],
        help: "Object-space hatching is drawn in PNG and as the SVG's raster layer; the SVG's vector hatch is screen space." },
      { id: "hatch-bands", label: "Hatch bands", path: "fill.bands", kind: "number", initial: 4, min: 2, max: 8, step: 1, when: HATCH },
      { id: "hatch-width", label: "Hatch line width", path: "fill.width", kind: "range", initial: 1, min: 0.25, max: 4, step: 0.05, unit: "px", when: HATCH },
      { id: "hatch-cross", label: "Cross-hatch the darkest", path: "fill.cross_from", kind: "number", initial: 2, min: 0, max: 8, step: 1, when: HATCH,
        help: "How many of the darkest bands get a second, crossing direction (at most the number of bands)." },
      { id: "bands-custom", label: "Pick each band's spacing and angle", path: "ui.custom_bands", kind: "checkbox", initial: false, when: HATCH },
      ...BANDS.flatMap(bandFields),
      { id: "tone-count", label: "Tones", path: "fill.tones.count", kind: "number", initial: 3, min: 2, max: 16, step: 1, when: TOON },
      { id: "tone-color", label: "Lightest tone", path: "fill.tones.color", kind: "color", initial: "#f0a040", when: TOON },
      { id: "tone-dark", label: "Darkest tone brightness", path: "fill.tones.dark", kind: "range", initial: 0.35, min: 0, max: 1, step: 0.05, when: TOON },
      { id: "tone-custom", label: "Pick each tone", path: "ui.custom_tones", kind: "checkbox", initial: false, when: TOON },
      { id: "ramp-filter", label: "Ramp filter", path: "fill.ramp_filter", kind: "select", initial: "nearest", when: TOON,
        options: [["nearest", "nearest (hard bands)"], ["linear", "linear (smoothed)"]] },
      { id: "spec-on", label: "Specular highlight", path: "fill.specular.enabled", kind: "checkbox", initial: true, when: TOON },
      { id: "spec-threshold", label: "Highlight threshold (h·n)", path: "fill.specular.threshold", kind: "range", initial: 0.97, min: 0.5, max: 0.995, step: 0.005, when: TOON, requires: "fill.specular.enabled" },
      { id: "spec-color", label: "Highlight color", path: "fill.specular.color", kind: "color", initial: "#ffffff", when: TOON, requires: "fill.specular.enabled" },
      { id: "fill-color", label: "Surface color", path: "fill.color", kind: "color", initial: "#d0d0d0", when: COLORED },
      { id: "fill-ambient", label: "Ambient", path: "fill.ambient", kind: "range", initial: 0.15, min: 0, max: 1, step: 0.05, when: { path: "fill.mode", values: ["lambert"] } },
      { id: "gooch-cool", label: "Cool color", path: "fill.cool", kind: "color", initial: "#1f3fa8", when: { path: "fill.mode", values: ["gooch"] } },
      { id: "gooch-warm", label: "Warm color", path: "fill.warm", kind: "color", initial: "#d8b030", when: { path: "fill.mode", values: ["gooch"] } },
      { id: "gooch-alpha", label: "Cool end's share of the color", path: "fill.alpha", kind: "range", initial: 0.35, min: 0, max: 1, step: 0.05, when: { path: "fill.mode", values: ["gooch"] } },
      { id: "gooch-beta", label: "Warm end's share of the color", path: "fill.beta", kind: "range", initial: 0.45, min: 0, max: 1, step: 0.05, when: { path: "fill.mode", values: ["gooch"] } },
    ],
  },
  {
    id: "silhouette", title: "Silhouette", fields: [
      { id: "sil-on", label: "Draw silhouettes", path: "lines.silhouette.enabled", kind: "checkbox", initial: true },
      { id: "sil-method", label: "Silhouette method", path: "lines.silhouette.method", kind: "select", initial: "object_space", options: SILHOUETTE_METHODS, requires: "lines.silhouette.enabled" },
      { id: "sil-width", label: "Silhouette width", path: "lines.silhouette.width", kind: "range", initial: 2.5, min: 0.5, max: 16, step: 0.05, unit: "px", requires: "lines.silhouette.enabled" },
      { id: "sil-color", label: "Silhouette color", path: "lines.silhouette.color", kind: "color", initial: "#000000", requires: "lines.silhouette.enabled" },
      { id: "sil-offset", label: "Hull push", path: "lines.silhouette.offset", kind: "number", initial: 0, min: 0, max: 64, step: 0.5, unit: "px", none: 0,
        when: { path: "lines.silhouette.method", values: ["backface_fill"] }, requires: "lines.silhouette.enabled",
        help: "How far the back faces are pushed toward the viewer (the line's thickness); 0 = the width." },
      { id: "sil-depth-threshold", label: "Depth jump", path: "lines.silhouette.depth_threshold", kind: "range", initial: 0.02, min: 0.005, max: 0.25, step: 0.005,
        when: { path: "lines.silhouette.method", values: ["image_space"] }, requires: "lines.silhouette.enabled",
        help: "As a fraction of the model's diameter." },
      { id: "sil-normal-threshold", label: "Normal change", path: "lines.silhouette.normal_threshold", kind: "range", initial: 50, min: 1, max: 180, step: 1, unit: "°",
        when: { path: "lines.silhouette.method", values: ["image_space"] }, requires: "lines.silhouette.enabled" },
    ],
  },
  {
    id: "crease", title: "Creases and boundaries", fields: [
      { id: "crease-on", label: "Draw creases", path: "lines.crease.enabled", kind: "checkbox", initial: true },
      { id: "crease-angle", label: "Crease angle", path: "lines.crease.angle", kind: "range", initial: 60, min: 0, max: 180, step: 1, unit: "°", requires: "lines.crease.enabled",
        help: "Between the two face normals: 0° = flat, 90° = a cube edge (Blender's value is 180° minus this)." },
      { id: "crease-width", label: "Crease width", path: "lines.crease.width", kind: "range", initial: 1.5, min: 0.5, max: 16, step: 0.05, unit: "px", requires: "lines.crease.enabled" },
      { id: "crease-color", label: "Crease color", path: "lines.crease.color", kind: "color", initial: "#000000", requires: "lines.crease.enabled" },
      { id: "boundary-on", label: "Draw boundaries", path: "lines.boundary.enabled", kind: "checkbox", initial: true },
      { id: "boundary-width", label: "Boundary width", path: "lines.boundary.width", kind: "range", initial: 1.5, min: 0.5, max: 16, step: 0.05, unit: "px", requires: "lines.boundary.enabled" },
      { id: "boundary-color", label: "Boundary color", path: "lines.boundary.color", kind: "color", initial: "#000000", requires: "lines.boundary.enabled" },
      { id: "matb-on", label: "Draw material boundaries", path: "lines.material_boundary.enabled", kind: "checkbox", initial: false,
        help: "Where two materials or two parts of the model meet." },
      { id: "matb-width", label: "Material boundary width", path: "lines.material_boundary.width", kind: "range", initial: 1.5, min: 0.5, max: 16, step: 0.05, unit: "px", requires: "lines.material_boundary.enabled" },
      { id: "matb-color", label: "Material boundary color", path: "lines.material_boundary.color", kind: "color", initial: "#000000", requires: "lines.material_boundary.enabled" },
    ],
  },
  {
    id: "wireframe", title: "Wireframe, hidden lines, halos", fields: [
      { id: "wire-on", label: "Draw wireframe", path: "lines.wireframe.enabled", kind: "checkbox", initial: false },
      { id: "wire-method", label: "Wireframe method", path: "lines.wireframe.method", kind: "select", initial: "polygon_offset", options: WIREFRAME_METHODS, requires: "lines.wireframe.enabled" },
      { id: "wire-width", label: "Wireframe width", path: "lines.wireframe.width", kind: "range", initial: 1, min: 0.5, max: 8, step: 0.05, unit: "px", requires: "lines.wireframe.enabled" },
      { id: "wire-color", label: "Wireframe color", path: "lines.wireframe.color", kind: "color", initial: "#000000", requires: "lines.wireframe.enabled" },
      { id: "hidden-mode", label: "Hidden lines", path: "lines.hidden.mode", kind: "select", initial: "off",
        options: [["off", "removed"], ["dashed", "dashed"], ["faint", "faint"], ["show", "shown (x-ray)"]] },
      { id: "hidden-levels", label: "Hidden lines down to", path: "lines.hidden.levels", kind: "select", initial: 0, none: 0,
        when: DRAWN_HIDDEN,
        options: [[0, "every level"], [1, "1 surface deep"], [2, "2 surfaces deep"], [3, "3 surfaces deep"]],
        help: "Occlusion levels: how many surfaces may lie in front of a hidden line." },
      { id: "hidden-color", label: "Hidden-line color", path: "lines.hidden.color", kind: "color", initial: "#7f7f7f", when: DRAWN_HIDDEN },
      { id: "hidden-width", label: "Hidden-line width", path: "lines.hidden.width", kind: "range", initial: 1, min: 0.5, max: 8, step: 0.05, unit: "px", when: DRAWN_HIDDEN },
      { id: "hidden-dash", label: "Hidden-line dash", path: "lines.hidden.dash", kind: "number", initial: 6, min: 1, max: 256, step: 1, unit: "px", when: { path: "lines.hidden.mode", values: ["dashed"] } },
      { id: "level-styles", label: "Style by level", path: "ui.level_styles", kind: "select", initial: 0, when: DRAWN_HIDDEN,
        options: [[0, "one style for every level"], [1, "level 1, then the rest"], [2, "levels 1 and 2"], [3, "levels 1, 2 and 3"]],
        help: "A style of its own for lines behind 1, 2, 3 surfaces; deeper levels take the last one." },
      ...LEVELS.flatMap(levelFields),
      { id: "halo-width", label: "Halo width", path: "lines.halo.width", kind: "range", initial: 0, min: 0, max: 16, step: 0.5, unit: "px", help: "Gap cut around nearer lines; 0 = off." },
      { id: "halo-shorten", label: "Shorten halos near line ends", path: "lines.halo.shorten", kind: "checkbox", initial: true,
        help: "Keeps corners where lines meet closed." },
      { id: "offset-factor", label: "Fill push (slope factor)", path: "lines.offset.factor", kind: "range", initial: 1, min: 0, max: 16, step: 0.25,
        help: "How far the fill is pushed behind the lines, per unit of depth slope." },
      { id: "offset-units", label: "Fill push (constant)", path: "lines.offset.units", kind: "number", initial: 1, min: 0, max: 4096, step: 1 },
    ],
  },
  STROKES,
  {
    id: "more-lines", title: "Intersections and light contours", fields: [
      { id: "intersection-on", label: "Draw intersections", path: "lines.intersection.enabled", kind: "checkbox", initial: false,
        help: "Where surfaces of the mesh cross (two parts, or a surface through itself)." },
      { id: "intersection-width", label: "Intersection width", path: "lines.intersection.width", kind: "range", initial: 1.5, min: 0.5, max: 16, step: 0.05, unit: "px", requires: "lines.intersection.enabled" },
      { id: "intersection-color", label: "Intersection color", path: "lines.intersection.color", kind: "color", initial: "#000000", requires: "lines.intersection.enabled" },
      { id: "light-contour-on", label: "Draw light contours", path: "lines.light_contour.enabled", kind: "checkbox", initial: false,
        help: "The shadow terminator (n·l = 0) of the light." },
      { id: "light-contour-width", label: "Light contour width", path: "lines.light_contour.width", kind: "range", initial: 1.5, min: 0.5, max: 16, step: 0.05, unit: "px", requires: "lines.light_contour.enabled" },
      { id: "light-contour-color", label: "Light contour color", path: "lines.light_contour.color", kind: "color", initial: "#000000", requires: "lines.light_contour.enabled" },
    ],
  },
  {
    id: "camera", title: "Camera", fields: [
      { id: "azimuth", label: "Azimuth", path: "camera.azimuth", kind: "range", initial: 35, min: -180, max: 180, step: 1, unit: "°", help: "Or drag on the image, or use the arrow keys on it." },
      { id: "elevation", label: "Elevation", path: "camera.elevation", kind: "range", initial: 20, min: -90, max: 90, step: 1, unit: "°" },
      { id: "projection", label: "Projection", path: "camera.projection", kind: "select", initial: "perspective", options: [["perspective", "perspective"], ["orthographic", "orthographic"]] },
    ],
  },
  {
    id: "output", title: "Output", fields: [
      { id: "format", label: "Format", path: "output.format", kind: "select", initial: "png", options: [["png", "PNG (raster)"], ["svg", "SVG (vector)"]] },
      { id: "svg-fill", label: "SVG surface", path: "output.svg_fill", kind: "select", initial: "none", when: { path: "output.format", values: ["svg"] },
        options: [["none", "none (lines only)"], ["raster", "raster layer"], ["vector", "vector regions (hatch: lines)"]] },
      { id: "page", label: "Paper", path: "ui.page", kind: "select", initial: "", when: SVG,
        options: [["", "none (the image's size)"], ["A4", "A4 (210 × 297 mm)"], ["A3", "A3 (297 × 420 mm)"], ["letter", "letter (8.5 × 11 in)"]] },
      { id: "units", label: "Units", path: "output.units", kind: "select", initial: "px", when: SVG,
        options: [["px", "px"], ["mm", "mm"], ["in", "in"]] },
      { id: "margin", label: "Margin", path: "output.margin", kind: "number", initial: 0, min: 0, max: 1000, step: 0.5, when: { path: "ui.page", values: ["A4", "A3", "letter"] },
        help: "In the units above, on every side of the paper." },
      { id: "pen-order", label: "Pen order", path: "output.pen_order", kind: "select", initial: "none", when: SVG,
        options: [["none", "drawing order"], ["optimize", "optimized for plotters (merge, order)"]] },
      { id: "width", label: "Width", path: "output.width", kind: "number", initial: 800, min: 1, max: 4096, step: 1, unit: "px" },
      { id: "height", label: "Height", path: "output.height", kind: "number", initial: 800, min: 1, max: 4096, step: 1, unit: "px" },
      { id: "background", label: "Background", path: "output.background", kind: "color", initial: "#ffffff", requires: "!ui.transparent" },
      { id: "transparent", label: "Transparent background", path: "ui.transparent", kind: "checkbox", initial: false },
      { id: "antialias", label: "Antialiasing", path: "output.antialias", kind: "select", initial: 4, options: [[1, "off"], [2, "2 samples"], [4, "4 samples"]] },
    ],
  },
];

export const FIELDS: Field[] = SECTIONS.flatMap((s) => s.fields);
