// The exercise builder, for instructors: start from a ready exercise or a blank one, pick the car
// (this page's car, a preset, and ranges that draw each student's own car from a student id), the
// questions with their tolerances, the panels shown and whether the car is locked, and get the
// exercise's link and an embed snippet. The link holds the questions only; the page computes every
// answer when the student checks (lib/exercise.js).
import { el, clear, RESIZE_SNIPPET } from "../lib/dom.js";
import { KINDS, TRANSIENT_MEASURES, RIDE_MEASURES, CONTROLLERS, CONTROL_MEASURES, READY_EXERCISES, VERSION, validateExercise, exerciseLink, questionText } from "../lib/exercise.js";

export const id = "builder";
export const title = "Exercise builder";
export const needs = ["modes"];
/** No Export menu: the builder draws no figure (lib/export.js). */
export const exportFormats = null;

/** The fields of each question kind: [key, label, type, options(model, modes)]. */
function fieldsOf(kind, model, modes) {
  const modeOptions = () => modes.map((m) => [m.id, m.label]);
  const dofOptions = () => model.dofs.map((d) => [d.name, `${d.plain} ${d.description}`]);
  switch (kind) {
    case "frequency": return [["mode", "Mode", "select", modeOptions], ["unit", "Unit", "select", () => [["Hz", "Hz"], ["rad/s", "rad/s"]]]];
    case "dominant": return [["mode", "Mode", "select", modeOptions]];
    case "matrix": return [
      ["matrix", "Matrix", "select", () => model.matrices.map((m) => [m.key, m.key])],
      ["row", "Row", "select", dofOptions],
      ["col", "Column (a wheel for Ky, Cy; an actuator for Bu)", "select", () => [...dofOptions(), ...model.wheels.map((w) => [w.name, `${w.plain} ${w.corner}`]), ...model.info.actuators.map((a) => [a.name, `${a.plain} ${a.corner} actuator`])]],
      ["form", "Answer", "select", () => [["numeric", "a number"], ["symbolic", "an expression"]]],
    ];
    case "criticalSpeed": return [["mode", "Mode", "select", modeOptions], ["wavelength", "Wavelength (m)", "number"], ["unit", "Unit", "select", () => [["km/h", "km/h"], ["m/s", "m/s"]]],
      ["tracks", "Tracks", "select", () => [["inPhase", "in phase"], ["antiPhase", "anti-phase"], ["rightOnly", "right only"]]]];
    case "amplitudeRatio": return [["coordinate", "Coordinate", "select", dofOptions], ["frequencyHz", "Frequency (Hz)", "number"], ["wheels", "Driven wheels (comma-separated)", "list"]];
    case "transient": return [["case", "Case", "select", () => model.transientPresets.map((p) => [p.id, p.name])], ["measure", "Measure", "select", () => Object.entries(TRANSIENT_MEASURES).map(([k, m]) => [k, m.name])]];
    case "ride": return [["roadClass", "Road class", "select", () => model.roadClasses.map((c) => [c, c])], ["speedKmh", "Speed (km/h)", "number"], ["measure", "Measure", "select", () => Object.entries(RIDE_MEASURES).map(([k, m]) => [k, m.name])]];
    case "control": return [["controller", "Controller", "select", () => Object.keys(CONTROLLERS).map((k) => [k, k])], ["gain", "Gain (N·s/m)", "number"],
      ["roadClass", "Road class", "select", () => model.roadClasses.map((c) => [c, c])], ["speedKmh", "Speed (km/h)", "number"], ["measure", "Measure", "select", () => Object.entries(CONTROL_MEASURES).map(([k, m]) => [k, m.name])]];
    default: return [];
  }
}

/** A new question of a kind, with defaults the builder's fields start from. */
function blankQuestion(kind, model) {
  const defaults = {
    frequency: { mode: "1.1", unit: "Hz" }, dominant: { mode: "1.1" },
    matrix: { matrix: "K", row: model.dofNames[0], col: model.dofNames[0], form: "numeric" },
    criticalSpeed: { mode: "1.1", wavelength: 10, unit: "km/h", tracks: "inPhase" },
    amplitudeRatio: { coordinate: model.coordinateWhere({ role: "body", motion: "bounce" })?.name ?? model.dofNames[0], frequencyHz: 1.5, wheels: model.wheelNames.slice() },
    transient: { case: model.transientPresets[0]?.id ?? "", measure: "peakAcceleration" },
    ride: { roadClass: "C", speedKmh: 72, measure: "weightedBodyAcceleration" },
    control: { controller: "skyhook", gain: 2000, roadClass: "C", speedKmh: 72, measure: "weightedBodyAcceleration" },
  };
  return { kind, ...defaults[kind], tol: { rel: 0.01 } };
}

/** The address of the page itself (the builder's example page links to index.html beside it). */
function pageAddress() {
  if (location.pathname.includes("/examples/")) return new URL("../index.html", location.href).href;
  return location.href.split(/[?#]/)[0];
}

/** The builder's fields: input() and select() with a label; an input's edit refreshes the link, a choice renders the form again. */
function fieldMakers(refresh, render) {
  const input = (labelText, value, onInput, attributes = {}) => {
    const field = el(attributes.rows ? "textarea" : "input", { value: value ?? "", ...attributes });
    if (attributes.rows) field.value = value ?? "";
    field.addEventListener("input", () => { onInput(field.value); refresh(); });
    return el("label", { class: "builder-field" }, el("span", {}, labelText), field);
  };
  const select = (labelText, options, value, onChange) => {
    const field = el("select", {}, options.map(([v, text]) => el("option", { value: v }, text)));
    field.value = value ?? "";
    field.addEventListener("change", () => { onChange(field.value); render(); });
    return el("label", { class: "builder-field" }, el("span", {}, labelText), field);
  };
  return { input, select };
}

/** The car's fieldset: the preset, this page's car, the values drawn for each student, the seed and the lock. */
function carFieldset(spec, model, ctx, { input, select }, render) {
  const car = el("fieldset", { class: "builder-car" }, el("legend", {}, "The car"));
  car.append(select("Preset", model.presets.map((p) => [p.id, p.name]), spec.preset ?? model.presets[0].id, (v) => { spec.preset = v; }));
  const useThis = el("button", { type: "button", title: "The values where this page's car differs from its preset" }, "Use this page's car");
  useThis.addEventListener("click", () => {
    const info = ctx.car();
    spec.preset = info.presetId;
    spec.params = Object.fromEntries(Object.entries(info.params).filter(([name, value]) => value !== info.base[name]));
    render();
  });
  car.append(useThis, el("p", { class: "note" }, `Set values: ${Object.entries(spec.params ?? {}).map(([k, v]) => `${k} = ${v}`).join(", ") || "none (the preset's car)"}.`));
  car.append(input("Each student's own values (one per line: name low high)", Object.entries(spec.random ?? {}).map(([k, [a, b]]) => `${k} ${a} ${b}`).join("\n"), (v) => {
    spec.random = {};
    for (const line of v.split("\n")) {
      const [name, low, high] = line.trim().split(/\s+/);
      if (name) spec.random[name] = [Number(low), Number(high)];
    }
  }, { rows: 3, spellcheck: "false" }));
  car.append(input("Seed (any word; with the student id it picks each car)", spec.seed ?? "", (v) => { spec.seed = v; }));
  car.append(select("Students may change", [["none", "nothing (the car is locked)"], ["all", "every value"]], spec.lock === true ? "none" : "all", (v) => { spec.lock = v === "none" ? true : []; }));
  return car;
}

/** Which panels the student sees beside the exercise, one checkbox each (the builder itself is never one). */
function panelsFieldset(spec, panels, refresh) {
  const shown = el("fieldset", { class: "builder-panels" }, el("legend", {}, "Panels shown beside the exercise"));
  for (const name of panels.filter((n) => n !== "builder")) {
    const box = el("input", { type: "checkbox", checked: (spec.panels ?? []).includes(name) });
    box.addEventListener("change", () => {
      spec.panels = panels.filter((n) => (n === name ? box.checked : (spec.panels ?? []).includes(n)));
      refresh();
    });
    shown.append(el("label", { class: "builder-check" }, box, ` ${name}`));
  }
  return shown;
}

/** The tries before the worked solution, the pass mark, and whether the solution may be asked for. */
function rulesFieldset(spec, { input }, refresh) {
  const rules = el("fieldset", { class: "builder-rules" }, el("legend", {}, "Tries and solutions"));
  rules.append(
    input("Worked solution after this many wrong tries (0: never by itself)", String(spec.tries ?? 3), (v) => { spec.tries = Number(v); }, { type: "number", min: "0", max: "20", step: "1" }),
    input("Pass mark (%)", String(spec.pass ?? 80), (v) => { spec.pass = Number(v); }, { type: "number", min: "0", max: "100" }),
  );
  const allow = el("input", { type: "checkbox", checked: spec.solution !== false });
  allow.addEventListener("change", () => { spec.solution = allow.checked; refresh(); });
  rules.append(el("label", { class: "builder-check" }, allow, " Students may ask for the worked solution"));
  return rules;
}

/** One question's editor: its kind, its fields, the tolerance, a changed car and Remove. */
function questionEditor(q, index, { spec, model, modes, fields: { input, select }, render }) {
  const box = el("div", { class: "builder-question" }, el("p", { class: "builder-question-text" }, `${index + 1}. ${questionText(q, model)}`));
  box.append(select("Kind", Object.entries(KINDS).map(([k, kind]) => [k, kind.name]), q.kind, (v) => { spec.questions[index] = blankQuestion(v, model); }));
  for (const [key, label, type, options] of fieldsOf(q.kind, model, modes)) {
    if (type === "select") box.append(select(label, options(), q[key], (v) => { q[key] = v; }));
    else if (type === "number") box.append(input(label, String(q[key]), (v) => { q[key] = Number(v); }, { type: "number", step: "any" }));
    else box.append(input(label, (q[key] ?? []).join(","), (v) => { q[key] = v.split(",").map((w) => w.trim()).filter(Boolean); }));
  }
  q.tol ??= { rel: 0.01 };
  const tolKind = q.tol.sig ? "sig" : "rel";
  if (q.kind !== "dominant") box.append(select("Tolerance", [["rel", "relative (%)"], ["sig", "significant figures"]], tolKind, (v) => { q.tol = v === "sig" ? { sig: 3 } : { rel: 0.01 }; }));
  if (q.kind !== "dominant") box.append(input(tolKind === "sig" ? "Significant figures" : "Relative tolerance (%)", String(tolKind === "sig" ? q.tol.sig : q.tol.rel * 100),
    (v) => { q.tol = tolKind === "sig" ? { sig: Math.round(Number(v)) } : { rel: Number(v) / 100 }; }, { type: "number", step: "any", min: "0" }));
  box.append(input("For a changed car only (e.g. c1=0 c2=0)", Object.entries(q.car ?? {}).map(([k, v]) => `${k}=${v}`).join(" "), (v) => {
    const pairs = v.split(/[\s,]+/).filter(Boolean).map((pair) => pair.split("="));
    if (pairs.length) q.car = Object.fromEntries(pairs.map(([k, x]) => [k, Number(x)]));
    else delete q.car;
  }));
  const remove = el("button", { type: "button" }, "Remove");
  remove.addEventListener("click", () => { spec.questions.splice(index, 1); render(); });
  box.append(remove);
  return box;
}

/** A read-only text (the link, the snippet) with a button that copies it. */
function copyField(labelText, text, name) {
  const area = el("textarea", { readonly: true, rows: name === "link" ? 3 : 5, class: `builder-${name}`, spellcheck: "false" });
  area.value = text;
  const button = el("button", { type: "button" }, `Copy the ${name}`);
  button.addEventListener("click", async () => {
    try {
      await navigator.clipboard.writeText(text);
      button.textContent = "Copied";
    } catch {
      area.select();
      button.textContent = "Select and copy";
    }
    setTimeout(() => { button.textContent = `Copy the ${name}`; }, 1500);
  });
  return el("div", { class: "builder-copy" }, el("label", {}, labelText, area), button);
}

/** Mount the builder. */
export function mount(container, ctx) {
  const { model } = ctx;
  let modes = [];
  let spec = structuredClone(READY_EXERCISES[0]);
  const root = el("div", { class: "builder" });
  container.append(root);

  const start = el("select", { "aria-label": "Start from" },
    READY_EXERCISES.map((r, i) => el("option", { value: String(i) }, `Ready: ${r.title}`)), el("option", { value: "blank" }, "A blank exercise"));
  start.addEventListener("change", () => {
    spec = start.value === "blank"
      ? { v: VERSION, title: "Exercise", intro: "", panels: ["parameters"], lock: true, tries: 3, solution: true, pass: 80, questions: [blankQuestion("frequency", model)] }
      : structuredClone(READY_EXERCISES[Number(start.value)]);
    render();
  });
  const form = el("div", { class: "builder-form" });
  const output = el("div", { class: "builder-output" });
  root.append(el("label", { class: "builder-start" }, "Start from ", start), form, output);

  const fields = fieldMakers(() => refresh(), () => render());
  const { input } = fields;

  function render() {
    clear(form);
    form.append(
      input("Title", spec.title, (v) => { spec.title = v; }),
      input("Introduction", spec.intro, (v) => { spec.intro = v; }, { rows: 2 }),
    );
    form.append(carFieldset(spec, model, ctx, fields, render));
    // The questions.
    const questions = el("fieldset", { class: "builder-questions" }, el("legend", {}, "Questions"));
    spec.questions.forEach((q, index) => questions.append(questionEditor(q, index, { spec, model, modes, fields, render })));
    const add = el("select", { "aria-label": "Add a question" }, el("option", { value: "" }, "Add a question…"), Object.entries(KINDS).map(([k, kind]) => el("option", { value: k }, kind.name)));
    add.addEventListener("change", () => {
      if (!add.value) return;
      spec.questions.push(blankQuestion(add.value, model));
      render();
    });
    questions.append(add);
    form.append(questions);
    // What the student sees.
    form.append(panelsFieldset(spec, ctx.panels, refresh));
    form.append(rulesFieldset(spec, fields, refresh));
    refresh();
  }

  /** Validate and show the link and snippet (or what is wrong). */
  function refresh() {
    clear(output);
    const checked = validateExercise(spec, { parameters: model.parameters.map((p) => p.name), panels: ctx.panels, dofs: model.dofNames, matrices: model.matrixColumns(), wheels: model.wheelNames, roads: model.roads });
    if (checked.error) {
      output.append(el("p", { class: "field-error", role: "alert" }, checked.error));
      return;
    }
    const link = exerciseLink(pageAddress(), checked.spec);
    const snippet = `<iframe src="${link}" title="${checked.spec.title.replace(/"/g, "&quot;")}" width="100%" height="900" style="border:0"></iframe>\n${RESIZE_SNIPPET}`;
    output.append(
      copyField("The exercise's link (it holds the questions, never the answers)", link, "link"),
      copyField("Embed snippet (an iframe that fits its exercise)", snippet, "snippet"),
      el("p", {}, el("a", { href: link, target: "_blank", rel: "noopener", class: "builder-open" }, "Open the exercise as a student sees it ↗")),
    );
  }

  render();
  return {
    update(results) {
      const next = results.modes ?? [];
      const changed = next.map((m) => m.label).join() !== modes.map((m) => m.label).join();
      modes = [...next].sort((a, b) => a.id.localeCompare(b.id));
      if (changed) render();
    },
    destroy() {
      root.remove();
    },
  };
}
