// The derivation's figure: a labelled sketch of the car seen from the side and from the front,
// drawn to this car's proportions (L1, L2, B) with the model's own symbols for the masses, springs,
// dampers, lengths and coordinates. Which spring, damper, mass and length belongs where is the
// model's (modelInfo(): each wheel's springs, dampers and positions, each coordinate's body and
// inertia), so nothing here is typed in twice.

import { el } from "../lib/dom.js";

const SVG = "http://www.w3.org/2000/svg";
function svg(tag, attributes = {}, ...children) {
  const node = document.createElementNS(SVG, tag);
  for (const [key, value] of Object.entries(attributes)) if (value !== undefined && value !== null) node.setAttribute(key, String(value));
  for (const child of children) node.append(child);
  return node;
}

const SUBSCRIPTS = { 0: "₀", 1: "₁", 2: "₂", 3: "₃", 4: "₄", 5: "₅", 6: "₆", 7: "₇", 8: "₈", 9: "₉" };
/** "k_2" → "k₂", "B" → "B": a parameter's symbol as plain text. */
function plain(latex) {
  return String(latex).replace(/_\{?(\d+)\}?/g, (_, digits) => digits.split("").map((d) => SUBSCRIPTS[d]).join(""));
}

/** A parameter's symbol as plain text, by its name ("?" if the model has none). */
function symbolOf(model, name) {
  const parameter = model.parameters.find((p) => p.name === name);
  return parameter ? plain(parameter.latex) : "?";
}

/** The symbols the views label: each axle's wheel (its springs, dampers, distance from G3), masses and coordinates. */
function symbols(model) {
  const wheel = (axle) => model.wheels.find((w) => w.axle === axle) ?? {};
  const [front, rear] = [wheel("front"), wheel("rear")];
  const mass = (facts) => symbolOf(model, model.coordinateWhere({ ...facts, motion: "bounce" })?.inertia);
  const plainOf = (facts) => model.coordinateWhere(facts)?.plain ?? "?";
  return {
    tyreK: symbolOf(model, front.tyreSpring), tyreC: symbolOf(model, front.tyreDamper),
    frontK: symbolOf(model, front.spring), frontC: symbolOf(model, front.damper),
    rearK: symbolOf(model, rear.spring), rearC: symbolOf(model, rear.damper),
    frontM: mass({ role: "axle", axle: "front" }), rearM: mass({ role: "axle", axle: "rear" }), bodyM: mass({ role: "body" }),
    L1: symbolOf(model, front.axleDistance), L2: symbolOf(model, rear.axleDistance), B: symbolOf(model, front.halfTrack),
    x1: plainOf({ role: "axle", axle: "front", motion: "bounce" }), x2: plainOf({ role: "axle", axle: "rear", motion: "bounce" }), x3: plainOf({ role: "body", motion: "bounce" }),
    pitch: plainOf({ role: "body", motion: "pitch" }),
    bodyRoll: plainOf({ role: "body", motion: "roll" }), axleRoll: plainOf({ role: "axle", axle: "front", motion: "roll" }),
  };
}

function text(x, y, content, attributes = {}) {
  return svg("text", { x, y, class: "fig-sketch-text", ...attributes }, document.createTextNode(content));
}

/** A zig-zag spring from (x, y0) down to (x, y1). */
function spring(x, y0, y1) {
  const n = 6;
  const lead = (y1 - y0) * 0.15;
  const step = (y1 - y0 - 2 * lead) / n;
  const points = [[x, y0], [x, y0 + lead]];
  for (let k = 0; k < n; k += 1) points.push([x + (k % 2 ? -6 : 6), y0 + lead + step * (k + 0.5)]);
  points.push([x, y1 - lead], [x, y1]);
  return svg("polyline", { points: points.map((p) => p.join(",")).join(" "), class: "fig-sketch-spring" });
}

/** A dashpot from (x, y0) down to (x, y1): a cylinder and its rod. */
function damper(x, y0, y1) {
  const mid = (y0 + y1) / 2;
  return svg("g", { class: "fig-sketch-damper" },
    svg("line", { x1: x, y1: y0, x2: x, y2: mid - 2 }),
    svg("line", { x1: x - 5, y1: mid - 2, x2: x + 5, y2: mid - 2 }),
    svg("polyline", { points: `${x - 7},${mid - 8} ${x - 7},${mid + 8} ${x + 7},${mid + 8} ${x + 7},${mid - 8}`, fill: "none" }),
    svg("line", { x1: x, y1: mid + 8, x2: x, y2: y1 }));
}

/** A spring and a damper side by side between two heights, labelled on the outside. */
function strut(x, y0, y1, springLabel, damperLabel, side) {
  const sx = x - 9;
  const dx = x + 9;
  const labelX = side < 0 ? sx - 12 : dx + 12;
  const anchor = side < 0 ? "end" : "start";
  const mid = (y0 + y1) / 2;
  return svg("g", {}, spring(sx, y0, y1), damper(dx, y0, y1),
    text(labelX, mid - 2, springLabel, { "text-anchor": anchor }), text(labelX, mid + 13, damperLabel, { "text-anchor": anchor }));
}

/** An upward arrow for a displacement coordinate. */
function upArrow(x, y, label, anchor = "start") {
  return svg("g", { class: "fig-sketch-coordinate" },
    svg("line", { x1: x, y1: y + 18, x2: x, y2: y - 8 }),
    svg("polyline", { points: `${x - 4},${y - 2} ${x},${y - 9} ${x + 4},${y - 2}`, fill: "none" }),
    text(anchor === "end" ? x - 5 : x + 5, y - 2, label, { "text-anchor": anchor, class: "fig-sketch-text fig-sketch-coord-label" }));
}

/** A curved arrow about (x, y) for a rotation, with the arrow head at the end that moves up. */
function turnArrow(x, y, r, label, upAt) {
  const a = upAt > 0 ? [x - r, y] : [x + r, y];
  const b = upAt > 0 ? [x + r * 0.7, y - r * 0.7] : [x - r * 0.7, y - r * 0.7];
  const sweep = upAt > 0 ? 1 : 0;
  return svg("g", { class: "fig-sketch-coordinate" },
    svg("path", { d: `M ${a[0]} ${a[1]} A ${r} ${r} 0 0 ${sweep} ${b[0]} ${b[1]}`, fill: "none" }),
    svg("circle", { cx: b[0], cy: b[1], r: 2.6 }),
    text(x, y - r - 5, label, { "text-anchor": "middle", class: "fig-sketch-text fig-sketch-coord-label" }));
}

/** A dimension line between x0 and x1 at height y, labelled in its middle. */
function dimension(x0, x1, y, label) {
  return svg("g", { class: "fig-sketch-dimension" },
    svg("line", { x1: x0, y1: y, x2: x1, y2: y }),
    svg("line", { x1: x0, y1: y - 5, x2: x0, y2: y + 5 }),
    svg("line", { x1: x1, y1: y - 5, x2: x1, y2: y + 5 }),
    text((x0 + x1) / 2, y - 5, label, { "text-anchor": "middle" }));
}

/** The side view, front to the right: the body on the front and rear struts, the axles on their tyres. */
function sideView(model, { L1, L2 }) {
  const width = 380;
  const height = 250;
  const margin = 62;
  const scale = (width - 2 * margin) / (L1 + L2);
  const g3 = margin + L2 * scale;
  const front = g3 + L1 * scale;
  const rear = g3 - L2 * scale;
  const ground = 232;
  const axleY = 182;
  const bodyBottom = 120;
  const bodyTop = 82;
  const names = symbols(model);
  const chart = svg("svg", { viewBox: `0 0 ${width} ${height}`, class: "fig-sketch-svg", role: "img",
    "aria-label": `Side view: the body ${names.bodyM} with its centre of mass G₃, ${names.L1} behind the front axle and ${names.L2} ahead of the rear axle; front struts ${names.frontK}, ${names.frontC}; rear struts ${names.rearK}, ${names.rearC}; axles ${names.frontM} and ${names.rearM} on tyres ${names.tyreK}, ${names.tyreC}; coordinates ${names.x1}, ${names.x2}, ${names.x3} up and ${names.pitch} front up.` });
  chart.append(
    svg("line", { x1: 8, y1: ground, x2: width - 8, y2: ground, class: "fig-sketch-ground" }),
    svg("rect", { x: rear - 34, y: bodyTop, width: front - rear + 68, height: bodyBottom - bodyTop, rx: 8, class: "fig-sketch-body" }),
    text((rear + front) / 2 - 40, bodyTop + 24, `body ${names.bodyM}`, { "text-anchor": "middle" }),
    svg("circle", { cx: g3, cy: (bodyTop + bodyBottom) / 2, r: 4, class: "fig-sketch-cg" }),
    text(g3, bodyBottom - 5, "G₃", { "text-anchor": "middle" }),
    dimension(g3, front, bodyTop - 40, names.L1),
    dimension(rear, g3, bodyTop - 40, names.L2),
    svg("line", { x1: g3, y1: bodyTop - 46, x2: g3, y2: bodyTop, class: "fig-sketch-leader" }),
    svg("line", { x1: front, y1: bodyTop - 46, x2: front, y2: bodyTop, class: "fig-sketch-leader" }),
    svg("line", { x1: rear, y1: bodyTop - 46, x2: rear, y2: bodyTop, class: "fig-sketch-leader" }),
  );
  for (const [x, k, c, m, q, side] of [[front, names.frontK, names.frontC, names.frontM, names.x1, 1], [rear, names.rearK, names.rearC, names.rearM, names.x2, -1]]) {
    chart.append(
      strut(x, bodyBottom, axleY - 8, k, c, side),
      svg("rect", { x: x - 22, y: axleY - 8, width: 44, height: 16, rx: 4, class: "fig-sketch-axle" }),
      text(x, axleY + 4, m, { "text-anchor": "middle", class: "fig-sketch-text fig-sketch-on-fill" }),
      strut(x, axleY + 8, ground, names.tyreK, names.tyreC, side),
      upArrow(x + side * 34, axleY - 4, q, side > 0 ? "start" : "end"),
    );
  }
  chart.append(upArrow(g3 - 40, bodyTop + 12, names.x3, "end"), turnArrow(g3 + 26, (bodyTop + bodyBottom) / 2 + 4, 14, `${names.pitch} (front up)`, 1));
  chart.append(text(width - 10, ground + 14, "front →", { "text-anchor": "end", class: "fig-sketch-text fig-sketch-muted" }));
  return chart;
}

/** The front view, from ahead (the car's right on the left, as in the mode view's front view). */
function frontView(model, { B }) {
  const width = 380;
  const height = 250;
  const margin = 80;
  const scale = (width - 2 * margin) / (2 * B);
  const centre = width / 2;
  const right = centre - B * scale;
  const left = centre + B * scale;
  const ground = 232;
  const axleY = 182;
  const bodyBottom = 120;
  const bodyTop = 82;
  const names = symbols(model);
  const wheel = (side) => model.wheels.find((w) => w.axle === "front" && w.side === side);
  const chart = svg("svg", { viewBox: `0 0 ${width} ${height}`, class: "fig-sketch-svg", role: "img",
    "aria-label": `Front view from ahead: springs ${names.frontK} and dampers ${names.frontC} and tyres ${names.tyreK}, ${names.tyreC} at ${names.B} either side of the centre line; the front axle ${names.frontM} rolls by ${names.axleRoll}, the body by ${names.bodyRoll} (left up); road inputs ${wheel("right")?.plain ?? ""} on the right and ${wheel("left")?.plain ?? ""} on the left.` });
  chart.append(
    svg("line", { x1: 8, y1: ground, x2: width - 8, y2: ground, class: "fig-sketch-ground" }),
    svg("rect", { x: right - 40, y: bodyTop, width: left - right + 80, height: bodyBottom - bodyTop, rx: 8, class: "fig-sketch-body" }),
    svg("line", { x1: centre, y1: bodyTop - 44, x2: centre, y2: ground, class: "fig-sketch-leader" }),
    svg("circle", { cx: centre, cy: (bodyTop + bodyBottom) / 2, r: 4, class: "fig-sketch-cg" }),
    dimension(right, centre, bodyTop - 34, names.B),
    dimension(centre, left, bodyTop - 34, names.B),
    svg("rect", { x: right - 16, y: axleY - 8, width: left - right + 32, height: 16, rx: 4, class: "fig-sketch-axle" }),
    text(centre, axleY + 4, `front axle ${names.frontM}`, { "text-anchor": "middle", class: "fig-sketch-text fig-sketch-on-fill" }),
    turnArrow(centre + 30, (bodyTop + bodyBottom) / 2 + 4, 14, `${names.bodyRoll} (left up)`, 1),
    turnArrow(centre + 60, axleY + 30, 12, names.axleRoll, 1),
  );
  for (const [x, side, key] of [[right, -1, "right"], [left, 1, "left"]]) {
    chart.append(strut(x, bodyBottom, axleY - 8, names.frontK, names.frontC, side), strut(x, axleY + 8, ground, names.tyreK, names.tyreC, side));
    const w = wheel(key);
    if (w) chart.append(text(x, ground + 15, `${w.plain} (${key})`, { "text-anchor": "middle", class: "fig-sketch-text fig-sketch-muted" }));
  }
  return chart;
}

/** The sketch: side and front views with a caption. */
export function carSketch(model, params) {
  return el("figure", { class: "fig-sketch" },
    el("div", { class: "fig-sketch-views" }, sideView(model, params), frontView(model, params)),
    el("figcaption", { class: "fig-caption" },
      "The model drawn to this car's proportions: a body on four springs and dampers, two rigid axles on four tyres. ",
      "Every spring and damper acts vertically; the seven coordinates are measured from static equilibrium. Side view with the front to the right; front view from ahead, so the car's right is on the left."));
}
