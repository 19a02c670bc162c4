// The form: labelled inputs built from fields.ts, their values by RenderRequest path, which
// of them currently apply (fill mode, enabling checkboxes), and an error slot beside each.

import { BANDS, FIELDS, SECTIONS, type Field, type Value } from "./fields";
import { toneRamp } from "./tones";

type Input = HTMLInputElement | HTMLSelectElement;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Partial<HTMLElementTagNameMap[K]> = {},
  ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
}

/** #rgb / #rrggbbaa as #rrggbb: all an <input type=color> holds. */
function toHex6(color: string): string {
  const h = color.replace("#", "");
  return "#" + (h.length === 3 || h.length === 4 ? [...h.slice(0, 3)].map((c) => c + c).join("") : h.slice(0, 6)).toLowerCase();
}

function format(field: Field, value: Value): string {
  if (typeof value !== "number") return String(value);
  const digits = field.step !== undefined && field.step < 1 ? String(field.step).split(".")[1]?.length ?? 0 : 0;
  return value.toFixed(digits) + (field.unit ?? "");
}

export class Form {
  private readonly inputs = new Map<string, Input>(); // by path
  private readonly wrappers = new Map<string, HTMLElement>(); // by path
  private readonly outputs = new Map<string, HTMLOutputElement>();
  private readonly errors = new Map<string, HTMLElement>(); // by path
  readonly toneList: HTMLElement;
  private toneColors: string[] = [];

  constructor(root: HTMLElement, private readonly onChange: (field: Field | null) => void) {
    this.toneList = el("div", { id: "tone-list", className: "tone-list" });
    this.toneList.setAttribute("role", "group");
    this.toneList.setAttribute("aria-label", "Tone colors, dark to light");
    for (const section of SECTIONS) {
      const set = el("fieldset", { id: `section-${section.id}`, className: "section" }, el("legend", {}, section.title));
      for (const field of section.fields) set.append(this.build(field));
      root.append(set);
    }
    this.wrappers.get("ui.custom_tones")!.after(this.toneList);
    this.errors.set("fill.tones", el("p", { className: "error", id: "tone-list-error", hidden: true }));
    this.toneList.after(this.errors.get("fill.tones")!);
    this.refresh();
  }

  private build(field: Field): HTMLElement {
    const wrap = el("div", { className: `field field-${field.kind}` });
    const errorId = `${field.id}-error`;
    let input: Input;
    if (field.kind === "select") {
      input = el("select", { id: field.id });
      for (const [value, label] of field.options ?? []) input.append(el("option", { value: String(value) }, label));
    } else {
      input = el("input", { id: field.id, type: field.kind });
      if (field.min !== undefined) input.min = String(field.min);
      if (field.max !== undefined) input.max = String(field.max);
      if (field.step !== undefined) input.step = String(field.step);
    }
    input.dataset.path = field.path;
    const described = [errorId];
    const label = el("label", { htmlFor: field.id }, field.label);
    if (field.kind === "checkbox") {
      wrap.append(input, label);
    } else {
      wrap.append(label);
      if (field.kind === "range") {
        const out = el("output", { id: `${field.id}-value` });
        out.htmlFor.add(field.id);
        label.append(" ", out);
        this.outputs.set(field.path, out);
      }
      wrap.append(input);
    }
    if (field.help) {
      wrap.append(el("p", { className: "help", id: `${field.id}-help` }, field.help));
      described.unshift(`${field.id}-help`);
    }
    const error = el("p", { className: "error", id: errorId, hidden: true });
    error.setAttribute("aria-live", "polite");
    wrap.append(error);
    input.setAttribute("aria-describedby", described.join(" "));
    this.inputs.set(field.path, input);
    this.wrappers.set(field.path, wrap);
    this.errors.set(field.path, error);
    this.write(field, field.initial);
    const changed = (): void => {
      this.clearError(field.path);
      if (field.path === "ui.custom_tones" || field.path === "fill.tones.count") this.syncTones(field.path === "ui.custom_tones");
      if (field.path === "ui.custom_bands" && this.value("ui.custom_bands")) this.fillBands(null, null);
      this.refresh();
      this.onChange(field);
    };
    input.addEventListener(field.kind === "range" || field.kind === "color" ? "input" : "change", changed);
    if (field.kind === "number") input.addEventListener("input", changed);
    return wrap;
  }

  private write(field: Field, value: Value): void {
    const input = this.inputs.get(field.path)!;
    if (input instanceof HTMLInputElement && field.kind === "checkbox") input.checked = Boolean(value);
    else input.value = field.kind === "color" ? toHex6(String(value)) : String(value);
  }

  /** The control's value, typed as the request wants it (numbers, booleans, strings). */
  value(path: string): Value | undefined {
    const field = FIELDS.find((f) => f.path === path);
    const input = this.inputs.get(path);
    if (!field || !input) return undefined;
    if (field.kind === "checkbox") return (input as HTMLInputElement).checked;
    if (field.kind === "range" || field.kind === "number") return input.value.trim() === "" ? NaN : Number(input.value);
    if (field.kind === "select" && typeof field.initial === "number") return Number(input.value);
    return input.value;
  }

  set(path: string, value: Value): void {
    const field = FIELDS.find((f) => f.path === path);
    if (field) this.write(field, value);
  }

  /** Custom tone colors, dark to light (only meaningful while "pick each tone" is on). */
  tones(): string[] {
    return [...this.toneColors];
  }

  setTones(colors: string[] | null): void {
    this.set("ui.custom_tones", colors !== null);
    if (colors) {
      this.set("fill.tones.count", colors.length);
      this.toneColors = [...colors];
    }
    this.syncTones(false);
  }

  /** Set the per-band spacing and angle controls: from the lists given, the rest from the
   * service's defaults (the lightest band blank, band k 4 × width × 1.5^k apart, 45°). */
  fillBands(spacing: number[] | null, angles: number[] | null): void {
    const count = Math.round(Number(this.value("fill.bands")) || 4);
    const width = Number(this.value("fill.width")) || 1;
    for (const band of BANDS) {
      const k = band - 1;
      const fallback = k === count - 1 ? 0 : Math.round(4 * width * 1.5 ** k * 100) / 100;
      this.set(`ui.band${band}.spacing`, spacing?.[k] ?? fallback);
      this.set(`ui.band${band}.angle`, angles?.[k] ?? 45);
    }
  }

  /** Rebuild the tone pickers: from the ramp when just switched on, else keep and resize. */
  private syncTones(fromRamp: boolean): void {
    const count = Math.max(2, Math.min(16, Math.round(Number(this.value("fill.tones.count")) || 3)));
    const ramp = toneRamp(String(this.value("fill.tones.color")), Number(this.value("fill.tones.dark")), count);
    if (fromRamp || this.toneColors.length === 0) this.toneColors = ramp;
    else this.toneColors = ramp.map((c, i) => this.toneColors[i] ?? c);
    this.toneList.replaceChildren();
    this.toneColors.forEach((color, i) => {
      const id = `tone-${i}`;
      const input = el("input", { id, type: "color", value: color });
      input.addEventListener("input", () => {
        this.toneColors[i] = input.value;
        this.clearError("fill.tones");
        this.onChange(null);
      });
      this.toneList.append(el("span", { className: "tone" }, input, el("label", { htmlFor: id }, `Tone ${i + 1}`)));
    });
  }

  /** Whether the field applies to the current fill mode etc.: its `when` holds, and the
   * field `when` names applies too (a level's style only while hidden lines are drawn). */
  private visible(field: Field): boolean {
    if (!field.when) return true;
    if (!field.when.values.includes(this.value(field.when.path) as Value)) return false;
    const parent = FIELDS.find((f) => f.path === field.when!.path);
    return !parent || this.visible(parent);
  }

  /** Whether the field is on the tab shown now (fields on another tab still apply). */
  private onTab(field: Field): boolean {
    return !field.tab || this.value(field.tab.path) === field.tab.value;
  }

  private enabled(field: Field): boolean {
    if (!field.requires) return true;
    const on = Boolean(this.value(field.requires.replace(/^!/, "")));
    return field.requires.startsWith("!") ? !on : on;
  }

  /** Whether the field applies to the request now: shown, and not switched off. */
  active(field: Field): boolean {
    return this.visible(field) && this.enabled(field);
  }

  refresh(): void {
    for (const field of FIELDS) {
      const wrap = this.wrappers.get(field.path)!;
      wrap.hidden = !this.visible(field) || !this.onTab(field);
      this.inputs.get(field.path)!.disabled = !this.enabled(field);
      const out = this.outputs.get(field.path);
      if (out) out.value = format(field, this.value(field.path) ?? "");
    }
    const custom = this.visible(FIELDS.find((f) => f.path === "ui.custom_tones")!) && Boolean(this.value("ui.custom_tones"));
    this.toneList.hidden = !custom;
    for (const path of ["fill.tones.color", "fill.tones.dark"]) this.inputs.get(path)!.disabled = custom;
  }

  input(path: string): Input | undefined {
    return this.inputs.get(path);
  }

  /** Show a plain-words error beside the control at `path`; false when there is none. */
  showError(path: string, text: string): boolean {
    const slot = this.errors.get(path);
    if (!slot) return false;
    slot.textContent = text;
    slot.hidden = false;
    const input = path === "fill.tones" ? this.toneList : this.inputs.get(path);
    input?.setAttribute("aria-invalid", "true");
    const field = FIELDS.find((f) => f.path === path);
    if (field?.tab) { this.set(field.tab.path, field.tab.value); this.refresh(); }
    const wrap = this.wrappers.get(path);
    if (wrap?.hidden) wrap.hidden = false;
    slot.scrollIntoView({ block: "nearest" });
    return true;
  }

  clearError(path: string): void {
    const slot = this.errors.get(path);
    if (slot) { slot.hidden = true; slot.textContent = ""; }
    (path === "fill.tones" ? this.toneList : this.inputs.get(path))?.removeAttribute("aria-invalid");
  }

  clearErrors(): void {
    for (const path of this.errors.keys()) this.clearError(path);
  }

  /** The paths that have an error slot (for matching a 422's field paths). */
  paths(): string[] {
    return [...this.errors.keys()];
  }
}
