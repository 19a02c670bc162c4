// Camera orbit on the image: drag with a pointer, or arrow keys when the image has focus
// (Shift for bigger steps). Azimuth wraps to [-180, 180]; elevation is clamped to ±90.

export type Orbit = { azimuth: number; elevation: number };

const DEG_PER_PX = 0.5;

export function wrap(azimuth: number): number {
  return ((((azimuth + 180) % 360) + 360) % 360) - 180;
}

export function clampElevation(elevation: number): number {
  return Math.max(-90, Math.min(90, elevation));
}

export function attachOrbit(target: HTMLElement, get: () => Orbit, set: (o: Orbit, done: boolean) => void): void {
  let start: { x: number; y: number; orbit: Orbit } | null = null;
  target.addEventListener("pointerdown", (e) => {
    if (e.button !== 0) return;
    start = { x: e.clientX, y: e.clientY, orbit: get() };
    target.setPointerCapture(e.pointerId);
    target.classList.add("dragging");
    e.preventDefault();
  });
  const move = (e: PointerEvent, done: boolean): void => {
    if (!start) return;
    const dx = e.clientX - start.x;
    const dy = e.clientY - start.y;
    // dragging right turns the mesh right: the camera moves left around it
    set({ azimuth: Math.round(wrap(start.orbit.azimuth - dx * DEG_PER_PX)),
          elevation: Math.round(clampElevation(start.orbit.elevation + dy * DEG_PER_PX)) }, done);
    if (done) { start = null; target.classList.remove("dragging"); }
  };
  target.addEventListener("pointermove", (e) => move(e, false));
  target.addEventListener("pointerup", (e) => move(e, true));
  target.addEventListener("pointercancel", (e) => move(e, true));
  target.addEventListener("keydown", (e) => {
    const step = e.shiftKey ? 15 : 5;
    const o = get();
    const next: Record<string, Orbit> = {
      ArrowLeft: { azimuth: wrap(o.azimuth + step), elevation: o.elevation },
      ArrowRight: { azimuth: wrap(o.azimuth - step), elevation: o.elevation },
      ArrowUp: { azimuth: o.azimuth, elevation: clampElevation(o.elevation - step) },
      ArrowDown: { azimuth: o.azimuth, elevation: clampElevation(o.elevation + step) },
    };
    const orbit = next[e.key];
    if (!orbit) return;
    e.preventDefault();
    set(orbit, true);
  });
}
