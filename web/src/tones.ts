// Tone ramps as the renderer builds them from a count: `count` colors from dark × color up
// to color, evenly spaced in brightness (api_schemas ToneCount), as #rrggbb.

function channels(hex: string): [number, number, number] {
  const h = hex.replace("#", "");
  const full = h.length === 3 ? [...h].map((c) => c + c).join("") : h.slice(0, 6);
  const n = Number.parseInt(full.padEnd(6, "0"), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

function hex(rgb: number[]): string {
  return "#" + rgb.map((c) => Math.round(Math.max(0, Math.min(255, c))).toString(16).padStart(2, "0")).join("");
}

/** (count,) colors, dark to light: color × (dark + (1 - dark) · i / (count - 1)). */
export function toneRamp(color: string, dark: number, count: number): string[] {
  const base = channels(color);
  return Array.from({ length: count }, (_, i) => {
    const k = dark + (1 - dark) * (count > 1 ? i / (count - 1) : 1);
    return hex(base.map((c) => c * k));
  });
}
