// The generated TypeScript client against a live inkmesh server. Run by
// tests/contract/test_typescript_client.py, which starts the server and sets
// INKMESH_TEST_URL and INKMESH_TEST_MESHES (the shared meshes directory).
import assert from "node:assert/strict";
import { readFile } from "node:fs/promises";
import { join } from "node:path";
import { before, test } from "node:test";

import {
  createClient,
  createConfig,
  cancelJob,
  deleteMesh,
  getJob,
  getJobResult,
  getMesh,
  getPreset,
  listPresets,
  render,
  renderMesh,
  uploadMesh,
  type MeshInfo,
  type RenderRequest,
  type ValidationProblem,
} from "../src/index.js";
import { pngSize, svgSize } from "./images.js";

const baseUrl = process.env.INKMESH_TEST_URL;
const meshesDir = process.env.INKMESH_TEST_MESHES;
if (!baseUrl || !meshesDir) {
  throw new Error("set INKMESH_TEST_URL and INKMESH_TEST_MESHES (or run: bash scripts/test.sh tests/contract)");
}
const client = createClient(createConfig({ baseUrl }));
const SIDE = 96;

let suzanne: MeshInfo;
let suzanneBytes: Uint8Array<ArrayBuffer>;

before(async () => {
  suzanneBytes = new Uint8Array(await readFile(join(meshesDir, "suzanne.obj")));
  const { data, error } = await uploadMesh({ client, body: { mesh: new File([suzanneBytes], "suzanne.obj") } });
  assert.equal(error, undefined);
  assert.ok(data);
  suzanne = data;
});

test("an upload returns the mesh's stats, and the stored mesh reads back", async () => {
  assert.equal(suzanne.format, "obj");
  assert.equal(suzanne.id.length, 64);
  const { data } = await getMesh({ client, path: { mesh_id: suzanne.id } });
  assert.equal(data?.faces, suzanne.faces);
});

for (const format of ["png", "svg"] as const) {
  test(`every preset renders by id as ${format}`, async () => {
    const { data: presets } = await listPresets({ client });
    assert.ok(presets);
    const names = Object.keys(presets);
    assert.ok(names.includes("toon") && names.includes("technical"), names.join());
    for (const name of names) {
      const { data, response } = await renderMesh({
        client,
        path: { mesh_id: suzanne.id },
        body: { preset: name as NonNullable<RenderRequest["preset"]>, output: { format, width: SIDE, height: SIDE } },
      });
      const plotter = (presets[name]?.output?.units ?? "px") !== "px"; // paper units: SVG only
      if (plotter && format === "png") {
        assert.equal(response.status, 422, name);
        continue;
      }
      assert.equal(response.status, 200, name);
      assert.equal(response.headers.get("content-type"), format === "png" ? "image/png" : "image/svg+xml");
      assert.ok(data instanceof Blob, name);
      if (plotter) {
        assert.match(await data.text(), /<svg\b[^>]*\bwidth="(210mm|793\.7)" height="(297mm|1122\.52)"/, name); // A4
        continue;
      }
      const size: [number, number] = format === "png" ? pngSize(new Uint8Array(await data.arrayBuffer())) : svgSize(await data.text());
      const side: number = presets[name]?.output?.projection_method ? 2 * SIDE : SIDE; // a drawing sheet: 2 × 2 tiles
      assert.deepEqual(size, [side, side], name);
    }
  });
}

test("one parameter overrides the preset in a multipart render", async () => {
  const { data: technical } = await getPreset({ client, path: { name: "technical" } });
  assert.equal(technical?.output?.width, 800);
  const { data, response } = await render({
    client,
    body: {
      mesh: new File([suzanneBytes], "suzanne.obj"),
      params: { preset: "technical", output: { width: 120, height: 72 } },
    },
  });
  assert.equal(response.status, 200);
  assert.ok(data instanceof Blob);
  assert.deepEqual(pngSize(new Uint8Array(await data.arrayBuffer())), [120, 72]);
});

test("a multi-view request renders a sprite with its frame rectangles", async () => {
  const { data, response } = await renderMesh({
    client,
    path: { mesh_id: suzanne.id },
    body: {
      views: [{ name: "front", azimuth: 0 }, { name: "side", azimuth: 90, projection: "orthographic" }],
      output: { layout: "sprite", width: 48, height: 32 },
    },
  });
  assert.equal(response.status, 200);
  assert.ok(data instanceof Blob);
  assert.deepEqual(pngSize(new Uint8Array(await data.arrayBuffer())), [96, 32]);
  const sprite = JSON.parse(response.headers.get("x-inkmesh-sprite") ?? "{}");
  assert.deepEqual(sprite.frames.map((f: { name: string; x: number }) => [f.name, f.x]), [["front", 0], ["side", 48]]);
});

test("an async job reports progress, returns the sync bytes, and cancels", async () => {
  const body: RenderRequest = { turntable: { frames: 4 }, output: { layout: "sprite", width: 32, height: 32 } };
  const { data: accepted, response } = await renderMesh({
    client, path: { mesh_id: suzanne.id }, body, headers: { Prefer: "respond-async" },
  });
  assert.equal(response.status, 202);
  assert.ok(accepted && "state" in accepted);
  assert.equal(response.headers.get("location"), `/v1/jobs/${accepted.id}`);
  let state = accepted.state;
  for (let i = 0; i < 600 && state !== "done" && state !== "failed"; i++) {
    await new Promise((resolve) => setTimeout(resolve, 50));
    const { data } = await getJob({ client, path: { job_id: accepted.id } });
    state = data?.state ?? "failed";
  }
  assert.equal(state, "done");
  const { data: result } = await getJobResult({ client, path: { job_id: accepted.id } });
  const { data: sync } = await renderMesh({ client, path: { mesh_id: suzanne.id }, body });
  assert.ok(result instanceof Blob && sync instanceof Blob);
  assert.deepEqual(new Uint8Array(await result.arrayBuffer()), new Uint8Array(await sync.arrayBuffer()));
  const { data: after } = await cancelJob({ client, path: { job_id: accepted.id } });
  assert.equal(after?.state, "done");
});

test("a bad mesh is a typed 400 problem", async () => {
  const broken = new File([new TextEncoder().encode("v 0 0 0\nv 1 0 0\nf 1 2 9\n")], "broken.obj");
  const { data, error, response } = await uploadMesh({ client, body: { mesh: broken } });
  assert.equal(data, undefined);
  assert.equal(response.status, 400);
  assert.ok(error);
  assert.equal(error.status, 400);
  assert.equal(error.type, "urn:inkmesh:problem:invalid-mesh");
  assert.ok(error.detail.length > 0);
});

test("invalid params are a typed 422 problem naming the field", async () => {
  const { error, response } = await renderMesh({
    client,
    path: { mesh_id: suzanne.id },
    body: { output: { width: 0 } },
  });
  assert.equal(response.status, 422);
  assert.equal(error?.type, "urn:inkmesh:problem:invalid-params", JSON.stringify(error));
  const problem = error as ValidationProblem; // the 422 of this operation is a ValidationProblem
  assert.deepEqual(problem.errors.map((e) => e.loc), [["body", "output", "width"]]);
});

test("a deleted mesh is a typed 404 problem", async () => {
  const copy = new File([suzanneBytes, "\n# a copy to delete\n"], "copy.obj");
  const { data: info } = await uploadMesh({ client, body: { mesh: copy } });
  assert.ok(info);
  const { response } = await deleteMesh({ client, path: { mesh_id: info.id } });
  assert.equal(response.status, 204);
  const { error } = await getMesh({ client, path: { mesh_id: info.id } });
  assert.equal(error?.status, 404);
});
