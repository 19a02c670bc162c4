// Pen-up travel of a plotter SVG, read from the file as a plotter would: per layer (one pen
// per top-level <g>), the gaps between one path's last point and the next path's first,
// summed, in the document's unit (its width attribute's: px, mm or in).

export type Travel = { length: number; unit: string; paths: number };

const NUM = /[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/g;

function polylines(d: string): number[][][] {
  const out: number[][][] = [];
  for (const [, cmd, args] of d.matchAll(/([MLZ])([^MLZ]*)/g)) {
    const nums = (args!.match(NUM) ?? []).map(Number);
    const pts: number[][] = [];
    for (let i = 0; i + 1 < nums.length; i += 2) pts.push([nums[i]!, nums[i + 1]!]);
    if (cmd === "M") out.push(pts);
    else if (cmd === "L") out[out.length - 1]?.push(...pts);
    else if (cmd === "Z") { const line = out[out.length - 1]; if (line?.[0]) line.push(line[0]); }
  }
  return out;
}

export function penTravel(svgText: string): Travel | null {
  const doc = new DOMParser().parseFromString(svgText, "image/svg+xml");
  const root = doc.documentElement;
  if (root.nodeName !== "svg") return null;
  const unit = (root.getAttribute("width") ?? "").replace(/[\d.\s]/g, "") || "px";
  let length = 0;
  let paths = 0;
  for (const layer of Array.from(root.children).filter((n) => n.nodeName === "g")) {
    let last: number[] | null = null;
    // the layer's own strokes (a halo's background strokes set their own stroke)
    for (const path of Array.from(layer.querySelectorAll("path")).filter((p) => !p.hasAttribute("stroke"))) {
      for (const line of polylines(path.getAttribute("d") ?? "")) {
        if (!line.length) continue;
        if (last) length += Math.hypot(line[0]![0]! - last[0]!, line[0]![1]! - last[1]!);
        last = line[line.length - 1]!;
        paths += 1;
      }
    }
  }
  return { length, unit, paths };
}
