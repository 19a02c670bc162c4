// "Copy as JSON", "Copy as curl", and saving a Blob as a download.

import type { RenderRequest } from "./types";

function shellQuote(text: string): string {
  return "'" + text.replace(/'/g, "'\\''") + "'";
}

export function asJson(request: RenderRequest): string {
  return JSON.stringify(request, null, 2);
}

/** Upload once, then render by id: the two commands this page runs, for a terminal. */
export function asCurl(request: RenderRequest, mesh: { id: string; name: string }, origin: string,
                       keyed = false): string {
  const format = (request.output?.format as string | undefined) ?? "png";
  const stem = mesh.name.replace(/\.[^.]+$/, "") || "mesh";
  // the key itself never leaves the page: the commands read it from a variable
  const auth = keyed ? `-H "Authorization: Bearer $INKMESH_API_KEY" ` : "";
  return [
    `# upload once (the id is the sha256 of the format and the bytes), then render by id`,
    ...(keyed ? ["# export INKMESH_API_KEY=<your key> first"] : []),
    `curl -s ${auth}-F mesh=@${shellQuote(mesh.name)} ${origin}/v1/meshes`,
    `curl -s ${auth}-H 'Content-Type: application/json' -d ${shellQuote(JSON.stringify(request))} \\`,
    `     ${origin}/v1/meshes/${mesh.id}/render -o ${shellQuote(`${stem}.${format}`)}`,
  ].join("\n");
}

/** Put `text` on the clipboard; falls back to a hidden textarea and execCommand. */
export async function copy(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    const area = document.createElement("textarea");
    area.value = text;
    area.setAttribute("readonly", "");
    area.style.position = "fixed";
    area.style.opacity = "0";
    document.body.append(area);
    area.select();
    const ok = document.execCommand("copy");
    area.remove();
    return ok;
  }
}

export function save(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
