// Drawing the mode view: the 3-D view (perspective, orbiting) and the orthographic side and front
// views of one scene (geometry.js sceneAt) on 2-D canvases. World coordinates in metres: X forward
// of G3, Y to the left, Z up. Nothing here loops over metres: the per-frame work is a fixed number
// of parts plus a ground grid bounded by the screen (camera.js groundGrid).

import { viewCamera, groundGrid, Z_AXLE, Z_BODY, BODY_THICKNESS, WHEEL_RADIUS } from "./camera.js";

/** The colours of the figure, read from its CSS custom properties (with light-theme fallbacks). */
export function readColours(element) {
  const style = getComputedStyle(element);
  const get = (name, fallback) => style.getPropertyValue(name).trim() || fallback;
  return {
    fg: get("--fig-fg", "#1d2125"),
    muted: get("--fig-muted", "#5b636b"),
    bg: get("--fig-bg", "#ffffff"),
    faint: get("--fig-faint", "#9aa1a8"),
    border: get("--fig-border", "#d5d9dd"),
    g1: get("--fig-g1", "#1f77b4"),
    g2: get("--fig-g2", "#d95f02"),
    accent: get("--fig-accent", "#6a3d9a"),
  };
}

/** Sizes the canvas's backing store to its CSS size × devicePixelRatio; returns the ratio. */
function sizeCanvas(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const width = Math.max(50, Math.round(canvas.clientWidth * ratio));
  const height = Math.max(50, Math.round(canvas.clientHeight * ratio));
  if (canvas.width !== width || canvas.height !== height) {
    canvas.width = width;
    canvas.height = height;
  }
  return ratio;
}

/** Drawing primitives in world coordinates for one canvas and camera. */
function painter(ctx, camera, ratio) {
  const P = (p) => camera.project(p);
  const line = (a, b, colour, lineWidth, dash) => {
    const A = P(a);
    const B = P(b);
    ctx.beginPath();
    ctx.setLineDash(dash ?? []);
    ctx.moveTo(A[0], A[1]);
    ctx.lineTo(B[0], B[1]);
    ctx.strokeStyle = colour;
    ctx.lineWidth = lineWidth;
    ctx.stroke();
    ctx.setLineDash([]);
  };
  const polygon = (points, fill, stroke, alpha = 1, lineWidth = 1) => {
    const projected = points.map(P);
    ctx.beginPath();
    projected.forEach(([x, y], k) => (k ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.closePath();
    if (fill) {
      ctx.globalAlpha = alpha;
      ctx.fillStyle = fill;
      ctx.fill();
      ctx.globalAlpha = 1;
    }
    if (stroke) {
      ctx.strokeStyle = stroke;
      ctx.lineWidth = lineWidth;
      ctx.stroke();
    }
    return projected;
  };
  const text = (p, label, colour, align = "center", size = 12) => {
    const T = P(p);
    ctx.font = `${Math.round(size * ratio)}px system-ui, sans-serif`;
    ctx.fillStyle = colour;
    ctx.textAlign = align;
    ctx.textBaseline = "middle";
    ctx.fillText(label, T[0], T[1]);
  };
  /**
   * A label that nothing drawn before it hides: on a halo of the background, and kept inside the
   * canvas (a wheel's label at an extreme view or car would otherwise leave it).
   */
  const label = (p, words, colour, halo, size = 11) => {
    const T = P(p);
    ctx.font = `${Math.round(size * ratio)}px system-ui, sans-serif`;
    const width = ctx.measureText(words).width;
    const height = size * ratio * 1.3;
    const inset = 3 * ratio;
    const x = Math.min(Math.max(T[0], inset + width / 2), ctx.canvas.width - inset - width / 2);
    const y = Math.min(Math.max(T[1], inset + height / 2), ctx.canvas.height - inset - height / 2);
    ctx.globalAlpha = 0.85;
    ctx.fillStyle = halo;
    ctx.fillRect(x - width / 2 - 2 * ratio, y - height / 2, width + 4 * ratio, height);
    ctx.globalAlpha = 1;
    ctx.fillStyle = colour;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(words, x, y);
  };
  return { ctx, P, line, polygon, text, label, ratio, px: camera.pixelsPerMetre };
}

/** Both ends of a segment on screen, the segment between them and its unit normal. */
function screenSegment(P, a, b) {
  const A = P(a);
  const B = P(b);
  const dx = B[0] - A[0];
  const dy = B[1] - A[1];
  const length = Math.hypot(dx, dy) || 1;
  return { A, B, dx, dy, nx: -dy / length, ny: dx / length };
}

/** A zigzag spring from a to b. */
function spring(p, a, b, colour, coils = 6) {
  const { ctx } = p;
  const { A, B, dx, dy, nx, ny } = screenSegment(p.P, a, b);
  const amplitude = (0.045 * (A[3] + B[3])) / 2;
  const lead = 0.12;
  ctx.beginPath();
  ctx.moveTo(A[0], A[1]);
  ctx.lineTo(A[0] + dx * lead, A[1] + dy * lead);
  const n = coils * 2;
  for (let k = 1; k <= n; k += 1) {
    const f = lead + ((1 - 2 * lead) * (k - 0.5)) / n;
    const sign = k % 2 ? 1 : -1;
    ctx.lineTo(A[0] + dx * f + nx * amplitude * sign, A[1] + dy * f + ny * amplitude * sign);
  }
  ctx.lineTo(A[0] + dx * (1 - lead), A[1] + dy * (1 - lead));
  ctx.lineTo(B[0], B[1]);
  ctx.strokeStyle = colour;
  ctx.lineWidth = Math.max(1, 0.012 * A[3]);
  ctx.stroke();
}

/** A damper from a (its cylinder) to b (its piston rod). */
function damper(p, a, b, colour) {
  const { ctx } = p;
  const { A, B, dx, dy, nx, ny } = screenSegment(p.P, a, b);
  const w = (0.035 * (A[3] + B[3])) / 2;
  const at = (f, side) => [A[0] + dx * f + nx * w * side, A[1] + dy * f + ny * w * side];
  const stroke = (from, to) => { ctx.moveTo(...from); ctx.lineTo(...to); };
  ctx.strokeStyle = colour;
  ctx.lineWidth = Math.max(1, 0.012 * A[3]);
  ctx.beginPath();
  // cylinder fixed to the lower end, open towards the upper end
  stroke([A[0], A[1]], at(0.3, 0));
  stroke(at(0.3, -1), at(0.3, 1));
  stroke(at(0.3, -1), at(0.68, -1));
  stroke(at(0.3, 1), at(0.68, 1));
  // piston and rod fixed to the upper end
  stroke(at(0.5, -0.75), at(0.5, 0.75));
  stroke(at(0.5, 0), [B[0], B[1]]);
  ctx.stroke();
}

/** The ground: a faint grid spaced by the screen (main view) or a line (orthographic views). */
function drawGround(p, kind, scene, colours) {
  if (kind === "main") {
    for (const [a, b] of groundGrid(scene, p.px)) p.line(a, b, colours.border, 1);
  } else if (kind === "side") {
    p.line([scene.rear - 1, 0, 0], [scene.front + 1, 0, 0], colours.faint, 1);
  } else {
    p.line([0, -scene.halfWidth - 1, 0], [0, scene.halfWidth + 1, 0], colours.faint, 1);
  }
}

/** The road patch under each wheel (tinted where driven), far to near, with its label in 3-D. */
function drawRoad(p, kind, wheels, frame) {
  const { colours } = frame;
  for (const w of wheels) {
    const z = w.road;
    const patch = [[w.x - 0.28, w.y - 0.16, z], [w.x + 0.28, w.y - 0.16, z], [w.x + 0.28, w.y + 0.16, z], [w.x - 0.28, w.y + 0.16, z]];
    const driven = frame.driven(w.index);
    p.polygon(patch, driven ? colours.accent : colours.faint, colours.muted, driven ? 0.7 : 0.35);
    if (Math.abs(z) > 1e-6) p.line([w.x, w.y, 0], [w.x, w.y, z], colours.muted, 1, [3, 3]);
  }
}

/** Each wheel's name beside its road patch, drawn last so that no part of the car covers it. */
function drawWheelLabels(p, kind, wheels, colours) {
  if (kind !== "main") return;
  for (const w of wheels) p.label([w.x + 0.5 * Math.sign(w.x), w.y * 1.55, w.road], w.label, colours.muted, colours.bg, 11);
}

/** One wheel: a disc at the axle end and the tyre spring k1 from the road to the axle end. */
function drawWheel(p, kind, wheel, zEnd, colours) {
  const ring = [];
  for (let k = 0; k < 24; k += 1) {
    const a = (k / 24) * 2 * Math.PI;
    ring.push([wheel.x + WHEEL_RADIUS * Math.cos(a), wheel.y + 0.11 * Math.sign(wheel.y), zEnd + WHEEL_RADIUS * Math.sin(a)]);
  }
  p.polygon(ring, colours.fg, colours.muted, kind === "main" ? 0.12 : 0.08, 1);
  spring(p, [wheel.x, wheel.y, wheel.road], [wheel.x, wheel.y, zEnd], colours.fg, 4);
}

/** The two axles (beams between their ends) with their wheels; far parts first. */
function drawAxles(p, kind, scene, colours) {
  const depth = (point) => p.P(point)[2];
  const axles = [true, false].map((front) => {
    const ends = scene.wheels.filter((w) => w.front === front);
    return { ends, depth: ends.length ? depth([ends[0].x, 0, Z_AXLE]) : 0 };
  }).filter((axle) => axle.ends.length === 2).sort((a, b) => b.depth - a.depth);
  for (const { ends } of axles) {
    const placed = ends.map((w) => ({ w, z: Z_AXLE + w.axleEnd, depth: depth([w.x, w.y, Z_AXLE + w.axleEnd]) }))
      .sort((a, b) => b.depth - a.depth);
    drawWheel(p, kind, placed[0].w, placed[0].z, colours);
    p.line([placed[0].w.x, placed[0].w.y, placed[0].z], [placed[1].w.x, placed[1].w.y, placed[1].z], colours.muted, Math.max(2, 0.07 * p.px));
    drawWheel(p, kind, placed[1].w, placed[1].z, colours);
  }
}

/** Suspension: spring k2/k3 and damper c2/c3 side by side at each corner, far ones first. */
function drawSuspension(p, kind, wheels, colours) {
  for (const w of wheels) {
    const lower = Z_AXLE + w.axleEnd;
    const upper = Z_BODY + w.corner;
    const sideways = kind === "front";
    const offset = (sign) => (sideways ? [0, 0.09 * sign * Math.sign(w.y)] : [0.1 * sign, 0]);
    const [sx, sy] = offset(-1);
    const [dx, dy] = offset(1);
    spring(p, [w.x + sx, w.y + sy, lower], [w.x + sx, w.y + sy, upper], colours.fg, 6);
    damper(p, [w.x + dx, w.y + dy, lower], [w.x + dx, w.y + dy, upper], colours.muted);
  }
}

/** The body: a box of which only the faces towards the camera are drawn. */
function drawBody(p, scene, colour, colours) {
  const { front, rear, halfWidth } = scene;
  const corner = (x, y, top) => [x, y, Z_BODY + scene.bodyDz(x, y) + (top ? BODY_THICKNESS : 0)];
  const v = [
    corner(rear, -halfWidth, false), corner(front, -halfWidth, false), corner(front, halfWidth, false), corner(rear, halfWidth, false),
    corner(rear, -halfWidth, true), corner(front, -halfWidth, true), corner(front, halfWidth, true), corner(rear, halfWidth, true),
  ];
  const faces = [
    { idx: [4, 5, 6, 7], shade: 0.25 }, // top
    { idx: [0, 1, 5, 4], shade: 0.3 }, // right side (−Y)
    { idx: [3, 7, 6, 2], shade: 0.3 }, // left side
    { idx: [1, 2, 6, 5], shade: 0.36 }, // front
    { idx: [0, 4, 7, 3], shade: 0.36 }, // rear
    { idx: [0, 3, 2, 1], shade: 0.2 }, // bottom
  ];
  for (const face of faces) {
    const projected = face.idx.map((k) => p.P(v[k]));
    let area = 0;
    for (let k = 0; k < projected.length; k += 1) {
      const [x0, y0] = projected[k];
      const [x1, y1] = projected[(k + 1) % projected.length];
      area += x0 * y1 - x1 * y0;
    }
    if (area <= 0) continue; // faces away (screen y points down, so front faces wind positively)
    p.polygon(face.idx.map((k) => v[k]), colour, colours.fg, face.shade, 1);
  }
}

/** Where the seat's mass is drawn above the body's top at rest, m, and its half-size. */
const SEAT_HEIGHT = 0.35;
const SEAT_HALF = 0.14;

/** The driver's seat, where the car has one: a small mass on a spring (ks) standing on the body. */
function drawSeat(p, scene, colour, colours) {
  const seat = scene.seat;
  if (!seat) return;
  const top = Z_BODY + BODY_THICKNESS;
  const base = [seat.x, seat.y, top + seat.base];
  const z = top + SEAT_HEIGHT + seat.dz;
  spring(p, base, [seat.x, seat.y, z - SEAT_HALF], colours.fg, 5);
  const h = SEAT_HALF;
  // A cube: its top and the two faces that look along −X and −Y are enough at this size.
  const faces = [
    [[seat.x - h, seat.y - h, z + h], [seat.x + h, seat.y - h, z + h], [seat.x + h, seat.y + h, z + h], [seat.x - h, seat.y + h, z + h]],
    [[seat.x - h, seat.y - h, z - h], [seat.x + h, seat.y - h, z - h], [seat.x + h, seat.y - h, z + h], [seat.x - h, seat.y - h, z + h]],
    [[seat.x + h, seat.y - h, z - h], [seat.x + h, seat.y + h, z - h], [seat.x + h, seat.y + h, z + h], [seat.x + h, seat.y - h, z + h]],
  ];
  for (const face of faces) p.polygon(face, colour, colours.fg, 0.7, 1);
  p.text([seat.x, seat.y, z + h + 0.12], "mₛ", colours.fg, "center", 11);
}

/** The body at rest as a dashed outline: its top (3-D) or its silhouette beside the view. */
function drawRestOutline(p, kind, scene, colours) {
  const { front, rear, halfWidth } = scene;
  const top = Z_BODY + BODY_THICKNESS;
  const outline = kind === "side"
    ? [[rear, -halfWidth - 0.5, Z_BODY], [front, -halfWidth - 0.5, Z_BODY], [front, -halfWidth - 0.5, top], [rear, -halfWidth - 0.5, top]]
    : kind === "front"
      ? [[front + 0.5, -halfWidth, Z_BODY], [front + 0.5, halfWidth, Z_BODY], [front + 0.5, halfWidth, top], [front + 0.5, -halfWidth, top]]
      : [[rear, -halfWidth, top], [front, -halfWidth, top], [front, halfWidth, top], [rear, halfWidth, top]];
  p.ctx.setLineDash([4 * p.ratio, 4 * p.ratio]);
  p.polygon(outline, null, colours.faint, 1, 1);
  p.ctx.setLineDash([]);
}

/** G3, the body's centre of mass, on the top face, and the view's labels. */
function drawLabels(p, kind, scene, frame) {
  const { colours, labels } = frame;
  const [gx, gy] = scene.g3 ?? [0, 0];
  const g = [gx, gy, Z_BODY + scene.bodyDz(gx, gy) + BODY_THICKNESS];
  const G = p.P(g);
  p.ctx.beginPath();
  p.ctx.arc(G[0], G[1], 4 * p.ratio, 0, 2 * Math.PI);
  p.ctx.fillStyle = colours.fg;
  p.ctx.fill();
  p.text([gx, gy, g[2] + 0.16], "G₃", colours.fg, "center", 12);
  const { L1, L2, B } = scene.params;
  if (kind === "side") {
    p.text([scene.front + 0.1, 0, 1.55], "front →", colours.muted, "right", 11);
    p.text([L1, 0, -0.12], "front axle", colours.muted, "center", 10);
    p.text([-L2, 0, -0.12], "rear axle", colours.muted, "center", 10);
  } else if (kind === "front") {
    p.text([0, -B, -0.12], labels.right, colours.muted, "center", 10);
    p.text([0, B, -0.12], labels.left, colours.muted, "center", 10);
  } else {
    p.text([scene.front + 0.35, 0, Z_BODY + 0.1], "front", colours.muted, "center", 11);
  }
}

/**
 * Draws one view ("main", "side", "front") of `frame` = { scene, colours, bodyColour,
 * driven(index), labels: { right, left }, yaw, elevation } on `canvas`.
 */
export function drawView(canvas, kind, frame) {
  const ratio = sizeCanvas(canvas);
  const ctx = canvas.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const { scene, colours } = frame;
  const camera = viewCamera(kind, scene, canvas, frame);
  const p = painter(ctx, camera, ratio);
  drawGround(p, kind, scene, colours);
  // Parts that sit at one wheel, ordered far to near so nearer ones cover farther ones.
  const wheels = scene.wheels.map((w) => ({ ...w, depth: p.P([w.x, w.y, Z_AXLE])[2] })).sort((a, b) => b.depth - a.depth);
  drawRoad(p, kind, wheels, frame);
  drawAxles(p, kind, scene, colours);
  drawSuspension(p, kind, wheels, colours);
  drawBody(p, scene, frame.bodyColour, colours);
  drawSeat(p, scene, frame.bodyColour, colours);
  drawRestOutline(p, kind, scene, colours);
  drawLabels(p, kind, scene, frame);
  drawWheelLabels(p, kind, wheels, colours);
}
