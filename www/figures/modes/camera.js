// The mode view's cameras, pure (no DOM): a perspective camera orbiting the car (yaw, elevation),
// orthographic side and front views, each fitted to the car's size, and a ground grid whose
// spacing follows the screen, not the metres, so the work per frame is bounded whatever L1, L2, B.

/** The 3-D view's starting orientation, rad. */
export const DEFAULT_YAW = -0.72;
export const DEFAULT_ELEVATION = 0.42;
const MIN_ELEVATION = 0.03;
const MAX_ELEVATION = 1.45;
/** Grid lines are at least this far apart on screen (px at the fitted scale). */
const GRID_PIXELS = 48;
/** And never more than this many per direction. */
const GRID_MAX_LINES = 64;

/** Drawing heights (m); the model has no heights, these only place the parts on the screen. */
export const Z_AXLE = 0.33;
export const Z_BODY = 0.95;
export const BODY_THICKNESS = 0.2;
export const WHEEL_RADIUS = 0.31;

function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function normalize(a) { const n = Math.hypot(...a); return [a[0] / n, a[1] / n, a[2] / n]; }

/** An elevation kept between just above the ground and just below the zenith. */
export function clampElevation(elevation) {
  return Math.min(MAX_ELEVATION, Math.max(MIN_ELEVATION, elevation));
}

/**
 * A camera on a canvas of width × height px: looking along `forward` (or from yaw/elevation around
 * `target`), fitted so that `extent` = [across, up] metres fill the canvas. project(p) gives
 * [x px, y px, depth, px per metre there].
 */
export function makeCamera({ width, height, target, extent, yaw, elevation, forward, up, perspective }) {
  const f = normalize(forward ?? [-Math.cos(elevation) * Math.cos(yaw), -Math.cos(elevation) * Math.sin(yaw), -Math.sin(elevation)]);
  const r = normalize(cross(f, up ?? [0, 0, 1]));
  const u = cross(r, f);
  // Far enough that the whole car is in front of the eye, whatever its size.
  const distance = Math.max(16, 2.6 * Math.max(extent[0], extent[1]));
  const eye = [target[0] - f[0] * distance, target[1] - f[1] * distance, target[2] - f[2] * distance];
  const pixelsPerMetre = Math.min(width / extent[0], height / extent[1]);
  const cx = width / 2;
  const cy = height / 2;
  return {
    project(p) {
      const d = sub(p, eye);
      const zc = dot(d, f);
      const k = perspective ? distance / zc : 1;
      return [cx + pixelsPerMetre * k * dot(d, r), cy - pixelsPerMetre * k * dot(d, u), zc, pixelsPerMetre * k];
    },
    pixelsPerMetre,
  };
}

/**
 * The camera of one view ("main", "side" or "front") fitted to the scene (its front, rear and
 * halfWidth, m) on a canvas of width × height px; the main view orbits at yaw/elevation.
 */
export function viewCamera(kind, scene, { width, height }, { yaw, elevation } = {}) {
  const length = scene.front - scene.rear;
  const breadth = 2 * scene.halfWidth;
  const centreX = (scene.front + scene.rear) / 2;
  if (kind === "side") {
    return makeCamera({ width, height, target: [centreX, 0, 0.62], extent: [length + 0.5, 1.75], forward: [0, 1, 0] });
  }
  if (kind === "front") {
    return makeCamera({ width, height, target: [0, 0, 0.62], extent: [breadth + 1.1, 1.75], forward: [-1, 0, 0] });
  }
  // A car of ordinary size keeps the 6.2 m × 3.1 m frame; a very long or wide one is fitted whole.
  const largest = Math.max(length, breadth);
  const extent = [Math.max(length + 1.2, breadth + 1.2), Math.max(3.1, 0.5 * largest)];
  return makeCamera({ width, height, target: [centreX, 0, 0.45], extent, yaw, elevation, perspective: true });
}

/** The smallest of 1, 2, 5 × 10ⁿ that is at least `value` (> 0). */
export function niceStep(value) {
  const power = 10 ** Math.floor(Math.log10(value));
  for (const m of [1, 2, 5, 10]) if (m * power >= value * (1 - 1e-12)) return m * power;
  return 10 * power;
}

/** Multiples of `step` in [low, high], at most GRID_MAX_LINES of them. */
function multiples(low, high, step) {
  const first = Math.ceil(low / step);
  const last = Math.floor(high / step);
  const count = Math.min(GRID_MAX_LINES, Math.max(0, last - first + 1));
  return Array.from({ length: count }, (_, k) => (first + k) * step);
}

/**
 * The ground grid under the car: segments [[x, y, 0], [x, y, 0]] over the rectangle x in
 * [rear − 0.6, front + 0.6], y in ±(B + 0.9), spaced so that neighbouring lines are about
 * GRID_PIXELS apart at `pixelsPerMetre`, plus the rectangle's edges. The count is bounded by the
 * screen's size (at most 2·GRID_MAX_LINES + 4 segments), never by the car's metres.
 */
export function groundGrid(scene, pixelsPerMetre) {
  const x0 = scene.rear - 0.6;
  const x1 = scene.front + 0.6;
  const y1 = scene.params.B + 0.9;
  const y0 = -y1;
  let step = niceStep(GRID_PIXELS / Math.max(pixelsPerMetre, Number.MIN_VALUE));
  if (!Number.isFinite(step) || step <= 0) step = Math.max(x1 - x0, y1 - y0);
  const segments = [];
  for (const x of [x0, ...multiples(x0, x1, step), x1]) segments.push([[x, y0, 0], [x, y1, 0]]);
  for (const y of [y0, ...multiples(y0, y1, step), y1]) segments.push([[x0, y, 0], [x1, y, 0]]);
  return segments;
}
