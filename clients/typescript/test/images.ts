// Byte-level checks of rendered images.
import assert from "node:assert/strict";

const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/** [width, height] from a PNG's IHDR chunk; asserts the signature. */
export function pngSize(bytes: Uint8Array): [number, number] {
  assert.deepEqual([...bytes.subarray(0, 8)], PNG_SIGNATURE, "PNG signature");
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  assert.equal(new TextDecoder().decode(bytes.subarray(12, 16)), "IHDR");
  return [view.getUint32(16), view.getUint32(20)];
}

/** [width, height] of an SVG document whose root element is <svg> (after an XML declaration). */
export function svgSize(text: string): [number, number] {
  const root = /^\s*(?:<\?xml[^>]*\?>\s*)?(?:<!--[\s\S]*?-->\s*)*<svg\b([^>]*)>/.exec(text);
  assert.ok(root, `no <svg> root element: ${text.slice(0, 120)}`);
  const attrs = root[1] ?? "";
  assert.match(attrs, /xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
  const attr = (name: string): number => Number(new RegExp(`\\b${name}="([\\d.]+)(?:px)?"`).exec(attrs)?.[1]);
  return [attr("width"), attr("height")];
}
