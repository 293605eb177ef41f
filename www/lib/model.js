// The car as the page knows it: every coordinate, wheel, group and parameter fact, learnt once from
// the solver's modelInfo() (and its presets) after the solver loads. This is the only JavaScript
// that knows the car's vocabulary; figures ask it for names, symbols, groups and wheel patterns,
// so a model that grows (another coordinate, another wheel) changes no figure.

import { learnSignals } from "./signals.js";

/** The line colour of a part of the car, by the body it belongs to (style.css defines these). */
function colourOfCoordinate(dof) {
  if (dof.motion === "pitch") return "--c-pitch";
  if (dof.axle === "front") return "--c-front";
  if (dof.axle === "rear") return "--c-rear";
  return "--c-body";
}

/**
 * Build the model object from the solver's answers:
 * `info` = modelInfo(), `presets` = presets(), `transientPresets` = transientPresets(),
 * `defaults` = defaultParameters().
 */
export function createModel({ info, presets = [], transientPresets = [], defaults = null }) {
  learnSignals(info);
  // Every coordinate the model can have (modelInfo lists them all); `dofs` are the current car's.
  const allDofs = info.dofs.map((dof) => ({ ...dof }));
  const byName = new Map(allDofs.map((dof) => [dof.name, dof]));
  const dofs = [];
  const dofNames = [];
  const groups = [];
  /** Take a car's coordinates and groups (the solver's car.structure()), in place. */
  function follow(next) {
    dofs.splice(0, dofs.length, ...next.dofs.map((name) => byName.get(name)).filter(Boolean));
    dofs.forEach((dof, index) => { dof.index = index; });
    dofNames.splice(0, dofNames.length, ...dofs.map((dof) => dof.name));
    groups.splice(0, groups.length, ...next.groups.map((group) => ({ ...group, indices: group.dofs.map((name) => byName.get(name)?.index ?? -1) })));
  }
  follow({ dofs: info.dofs.filter((dof) => !dof.optional).map((dof) => dof.name), groups: info.groups });
  // The extensions a car's parameters switch on, by the solver's rule (modelInfo().extensions, the
  // table Extensions::of evaluates): the car's structure changes only when one of them does. A
  // parameter left out takes its default, as it does in the solver.
  function extensionsOf(params) {
    const on = new Set();
    for (const x of info.extensions) {
      const value = Number(params?.[x.parameter] ?? defaults?.[x.parameter] ?? 0);
      const switched = x.when === "positive" ? value > 0 : value !== 0;
      if (switched && (!x.requires || on.has(x.requires))) on.add(x.name);
    }
    return on;
  }
  const wheels = info.inputs.map((input, index) => ({ ...input, index }));
  const wheelByName = new Map(wheels.map((wheel) => [wheel.name, wheel]));
  const colours = new Map([
    ...allDofs.map((dof) => [dof.name, colourOfCoordinate(dof)]),
    ...wheels.map((wheel) => [wheel.name, `--c-w${wheel.index + 1}`]),
  ]);
  return {
    info,
    parameters: info.parameters,
    dampingSource: info.dampingSource,
    paperTable: info.paperTable,
    presets,
    transientPresets,
    defaults,
    dofs,
    dofNames,
    /** The current car's structure (car.structure()): its explanation of the groups, what couples them. */
    structure: null,
    /** Follow a car's structure: its coordinates, groups and why they split. */
    follow(next) {
      follow(next);
      this.structure = next;
    },
    /** A key that changes whenever a car's structure may: which extensions its parameters switch on. */
    structureKey: (params) => {
      const on = extensionsOf(params);
      return info.extensions.map((x) => (on.has(x.name) ? 1 : 0)).join("");
    },
    /** The names of the extensions a car's parameters switch on ("seat", "frontBar", …), as a Set. */
    extensionsOf,
    /** One coordinate's facts by name. */
    dof: (name) => byName.get(name),
    /** The first coordinate (of every one a car can have) with the given facts, e.g. { role: "axle", axle: "front", motion: "bounce" }. */
    coordinateWhere: (facts) => allDofs.find((dof) => Object.entries(facts).every(([key, value]) => dof[key] === value)),
    /** The ranges the page's fields keep to: { speedKmh, plotFrequencyHz }, each { min, max, unit }. */
    ranges: info.ranges,
    /** ISO 8608's classes, "A" …, and the road's other names (modelInfo().roads). */
    roadClasses: info.roads.classes.map((c) => c.class),
    roads: info.roads,
    groups,
    /** One group by number (1, 2, …). */
    group: (number) => groups.find((g) => g.group === number),
    wheels,
    /** The matrices of the equations of motion: [{ key, latex, name, columns, quantity }] (modelInfo().matrices). */
    matrices: info.matrices,
    /** Each matrix's column names for the current car: its coordinates, the wheels or the actuators. */
    matrixColumns() {
      const names = { dofs: dofNames, inputs: wheels.map((w) => w.name), actuators: info.actuators.map((a) => a.name) };
      return Object.fromEntries(info.matrices.map((m) => [m.key, [...names[m.columns]]]));
    },
    /** The same list under modelInfo()'s name for it. */
    inputs: wheels,
    wheelNames: wheels.map((wheel) => wheel.name),
    /** One wheel's facts by name. */
    wheel: (name) => wheelByName.get(name),
    /** The names of the wheels on an axle and/or side, e.g. { axle: "front" } or { side: "right" }. */
    wheelsWhere: ({ axle, side } = {}) => wheels.filter((w) => (!axle || w.axle === axle) && (!side || w.side === side)).map((w) => w.name),
    /** The CSS custom property of a coordinate's or wheel's line colour (or of the i-th corner). */
    colour: (name) => colours.get(name) ?? "--fg-muted",
    /** The colour of the i-th corner's quantities (suspension travel, tyre load): its wheel's. */
    cornerColour: (index) => `--c-w${index + 1}`,
  };
}
