// The mode view's geometry, pure (no DOM): where the car's parts are for a coordinate vector q.
// Displacements are linearised, as in the model (paper, section 2): a body point at (x forward of
// G3, y to the left) moves x3 + x·λ + y·γ, so the front body corners move x3 + L1·λ ∓ B·γ and the
// rear corners x3 − L2·λ ∓ B·γ (− on the right, where y1 and y3 are); the axle ends move x1 ∓ B·γ1
// and x2 ∓ B·γ2. Positive λ raises the front, positive γ the left side. A body whose mass centre
// G3 lies e to the left of the centre line (params.e) has its corners at −(B + e) and B − e from
// G3: the drawing's lateral y is from the centre line, and a body point at y is y − e from G3.
//
// Coordinates are found by position in the model's coordinate list, never by name: within each
// kind of motion the model lists the front axle, the rear axle, then the body (the paper's order
// X1..X7), so the bounces are front axle, rear axle, body, the one pitch is the body's and the
// rolls are front axle, rear axle, body. Wheels are placed from their axle and side.
// Also here, as pure functions: a mode's or a forced response's complex amplitudes, the drawing
// scale, the forced response's driven-wheel patterns and the slow-motion factor.

/** The largest corner displacement as drawn, m: mode shapes have no absolute size. */
export const CORNER_DRAWN = 0.15;
/** Road amplitude at each driven wheel for the forced response, m. */
export const FORCED_ROAD = 0.01;

/** Kinds of motion in the model's coordinate list, as modelInfo() names them. */
const BOUNCE = "bounce";
const PITCH = "pitch";
const ROLL = "roll";

/**
 * The position of each coordinate the drawing needs in the model's list `dofs` ([{ role, axle, motion }]):
 * { frontBounce, rearBounce, bodyBounce, pitch, frontRoll, rearRoll, bodyRoll, seatBounce }, the
 * seat's bounce -1 without a seat.
 * Throws if the model lacks one of the axles' or the body's coordinates.
 */
export function coordinateRoles(dofs) {
  // Each part by the model's own facts: the body a coordinate moves (its role and axle) and how.
  const find = (role, axle, motion) => dofs.findIndex((d) => d.role === role && (d.axle ?? null) === axle && d.motion === motion);
  const roles = {
    frontBounce: find("axle", "front", BOUNCE), rearBounce: find("axle", "rear", BOUNCE), bodyBounce: find("body", null, BOUNCE),
    pitch: find("body", null, PITCH),
    frontRoll: find("axle", "front", ROLL), rearRoll: find("axle", "rear", ROLL), bodyRoll: find("body", null, ROLL),
  };
  const missing = Object.entries(roles).filter(([, index]) => index < 0).map(([name]) => name);
  if (missing.length) throw new Error(`the mode view draws each axle's and the body's bounce and roll and the body's pitch; the model has no ${missing.join(", ")}`);
  return { ...roles, seatBounce: find("seat", null, BOUNCE) };
}

/**
 * The wheels from the model's road inputs ([{ name, axle, side }], axle "front"/"rear", side
 * "right"/"left"), in input order: [{ index, name, front: bool, right: bool }].
 */
export function wheelLayout(inputs) {
  return inputs.map((input, index) => ({ index, name: input.name, front: input.axle === "front", right: input.side === "right" }));
}

/** How far G3 lies to the left of the centre line, m (0 for the paper's symmetric body). */
export function bodyOffset(params) {
  return Number.isFinite(params?.e) ? params.e : 0;
}

/** A wheel's place in the plane: [x forward of G3, y to the left of the centre line], m. */
export function wheelPosition(wheel, { L1, L2, B }) {
  return [wheel.front ? L1 : -L2, wheel.right ? -B : B];
}

/** Vertical displacement of the body point (x, y) for the coordinate vector q. */
export function bodyAt(q, roles, x, y) {
  return q[roles.bodyBounce] + x * q[roles.pitch] + y * q[roles.bodyRoll];
}

/** Vertical displacement of a point of the front or rear axle at lateral position y. */
export function axleAt(q, roles, front, y) {
  return front ? q[roles.frontBounce] + y * q[roles.frontRoll] : q[roles.rearBounce] + y * q[roles.rearRoll];
}

/**
 * The body corner above each wheel and the axle end at each wheel, in input order:
 * { corners: [4], axleEnds: [4] } (m) for the coordinate vector q.
 */
export function cornerDisplacements(q, roles, wheels, params) {
  const corners = [];
  const axleEnds = [];
  for (const wheel of wheels) {
    const [x, y] = wheelPosition(wheel, params);
    corners.push(bodyAt(q, roles, x, y - bodyOffset(params)));
    axleEnds.push(axleAt(q, roles, wheel.front, y));
  }
  return { corners, axleEnds };
}

/**
 * Complex amplitudes of a motion, unscaled: { re: [n], im: [n], roadRe: [4], roadIm: [4],
 * frequencyHz }. A mode moves in phase (im = 0) and leaves the road still; a forced response has
 * an amplitude and a phase per coordinate and per driven wheel (`road` = [{ amplitude, phaseRad }]).
 */
export function modeMotion(mode, wheelCount) {
  const zero = new Array(wheelCount).fill(0);
  return { re: Array.from(mode.shape), im: mode.shape.map(() => 0), roadRe: zero, roadIm: zero.slice(), frequencyHz: mode.frequencyHz };
}

/** The motion of a steady forced response: amplitude a and phase φ give a·cos(ωt + φ). */
export function forcedMotion({ amplitude, phaseDeg, frequencyHz }, road) {
  const rad = (deg) => ((Number.isFinite(deg) ? deg : 0) * Math.PI) / 180;
  const re = Array.from(amplitude, (a, i) => a * Math.cos(rad(phaseDeg[i])));
  const im = Array.from(amplitude, (a, i) => a * Math.sin(rad(phaseDeg[i])));
  return {
    re, im,
    roadRe: road.map((r) => r.amplitude * Math.cos(r.phaseRad)),
    roadIm: road.map((r) => r.amplitude * Math.sin(r.phaseRad)),
    frequencyHz,
  };
}

/** The still car: nothing moves. */
export function restMotion(coordinateCount, wheelCount) {
  const zeros = (n) => new Array(n).fill(0);
  return { re: zeros(coordinateCount), im: zeros(coordinateCount), roadRe: zeros(wheelCount), roadIm: zeros(wheelCount), frequencyHz: 1 };
}

/**
 * The drawing scale: the factor that makes the largest amplitude of a body corner, an axle end or
 * a road input CORNER_DRAWN (15 cm) on screen; 1 for a car at rest.
 */
export function drawScale(motion, roles, wheels, params) {
  const re = cornerDisplacements(motion.re, roles, wheels, params);
  const im = cornerDisplacements(motion.im, roles, wheels, params);
  // The seat counts among the parts drawn: its own mode moves it alone.
  let largest = roles.seatBounce >= 0 ? Math.hypot(motion.re[roles.seatBounce], motion.im[roles.seatBounce]) : 0;
  for (let k = 0; k < wheels.length; k += 1) {
    largest = Math.max(largest, Math.hypot(re.corners[k], im.corners[k]), Math.hypot(re.axleEnds[k], im.axleEnds[k]),
      Math.hypot(motion.roadRe[k], motion.roadIm[k]));
  }
  return largest > 0 && Number.isFinite(largest) ? CORNER_DRAWN / largest : 1;
}

/** The coordinate vector at phase ωt = t, scaled: the real part of (re + i·im)·e^{iωt}. */
export function displacementAt(motion, scale, t) {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return {
    q: motion.re.map((re, i) => scale * (re * c - motion.im[i] * s)),
    road: motion.roadRe.map((re, k) => scale * (re * c - motion.roadIm[k] * s)),
  };
}

/**
 * The scene at phase t (m; X forward of G3, Y left, Z up, displacements only): the body's extent,
 * and per wheel its place, the road height under it, its axle end and its body corner.
 */
export function sceneAt(motion, scale, t, roles, wheels, params) {
  const { q, road } = displacementAt(motion, scale, t);
  const { corners, axleEnds } = cornerDisplacements(q, roles, wheels, params);
  const front = params.L1 + 0.75;
  const rear = -params.L2 - 0.75;
  const halfWidth = params.B + 0.1;
  const parts = wheels.map((wheel, k) => {
    const [x, y] = wheelPosition(wheel, params);
    return { ...wheel, x, y, road: road[k], axleEnd: axleEnds[k], corner: corners[k] };
  });
  return {
    front, rear, halfWidth, wheels: parts, params,
    /** G3 in the drawing's plane: [x, y] from the centre line. */
    g3: [0, bodyOffset(params)],
    /** The seat, where the car has one: its place (ls ahead of G3, bs left of it), the body's
     * displacement under it and its own bounce xs. */
    seat: roles.seatBounce >= 0 ? seatAt(q, roles, params) : null,
    bodyDz: (x, y) => bodyAt(q, roles, x, y - bodyOffset(params)),
    axleDz: (front, y) => axleAt(q, roles, front, y),
  };
}

/** The seat's place [x, y] in the drawing's plane, the body's displacement under it and its own. */
function seatAt(q, roles, params) {
  const x = Number.isFinite(params?.ls) ? params.ls : 0;
  const fromG3 = Number.isFinite(params?.bs) ? params.bs : 0;
  return { x, y: fromG3 + bodyOffset(params), base: bodyAt(q, roles, x, fromG3), dz: q[roles.seatBounce] };
}

/** The motions' frequency shown at a slow-motion factor: the speeds offered, fastest first. */
export const SPEEDS = [1, 1 / 2, 1 / 4, 1 / 10, 1 / 20, 1 / 50];

/** The slow-motion factor: the chosen one, or (auto) the fastest that shows at most ≈1 Hz. */
export function speedFor(frequencyHz, choice) {
  if (choice !== "auto" && SPEEDS[Number(choice)] !== undefined) return SPEEDS[Number(choice)];
  return SPEEDS.find((s) => frequencyHz * s <= 1.05) ?? SPEEDS[SPEEDS.length - 1];
}

/**
 * The road inputs of a forced response: per wheel { amplitude, phaseRad } (0 for an undriven
 * wheel) from the wheels option `{ [name]: { amplitude, phaseDeg } }` given to the solver.
 */
export function roadInputs(wheels, option) {
  return wheels.map((w) => {
    const driven = option?.[w.name];
    return driven ? { amplitude: driven.amplitude, phaseRad: (driven.phaseDeg * Math.PI) / 180 } : { amplitude: 0, phaseRad: 0 };
  });
}

/**
 * The driven-wheel choices of the forced response, from the wheels: each wheel alone, all four in
 * phase (pure bounce input), and the right side up while the left is down (pure roll input).
 * Each is { key, wheels: [{ index, phaseDeg }] }.
 */
export function drivenChoices(wheels) {
  const single = wheels.map((w) => ({ key: `wheel${w.index}`, kind: "single", wheel: w, wheels: [{ index: w.index, phaseDeg: 0 }] }));
  return [
    ...single,
    { key: "bounce", kind: "bounce", wheels: wheels.map((w) => ({ index: w.index, phaseDeg: 0 })) },
    { key: "roll", kind: "roll", wheels: wheels.map((w) => ({ index: w.index, phaseDeg: w.right ? 0 : 180 })) },
  ];
}

/** The solver's wheels option for a driven-wheel choice, every driven wheel at FORCED_ROAD. */
export function wheelsOption(choice, wheels) {
  const option = {};
  for (const { index, phaseDeg } of choice.wheels) option[wheels[index].name] = { amplitude: FORCED_ROAD, phaseDeg };
  return option;
}
