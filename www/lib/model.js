// The car as the page knows it: every coordinate, wheel, group and parameter fact, learnt once from
// the solver's modelInfo() (and its presets) after the solver loads. This is the only JavaScript
// that knows the car's vocabulary; figures ask it for names, symbols, groups and wheel patterns,
// so a model that grows (another coordinate, another wheel) changes no figure.

/** The line colour of a part of the car, by the body it belongs to (style.css defines these). */
function colourOfCoordinate(dof) {
  if (dof.motion === "pitch") return "--c-pitch";
  if (/^front\b/.test(dof.description)) return "--c-front";
  if (/^rear\b/.test(dof.description)) return "--c-rear";
  return "--c-body";
}

/**
 * Build the model object from the solver's answers:
 * `info` = modelInfo(), `presets` = presets(), `transientPresets` = transientPresets(),
 * `defaults` = defaultParameters().
 */
export function createModel({ info, presets = [], transientPresets = [], defaults = null }) {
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
  // The parameters whose zero value removes part of the model (a seat, a bar, an offset): the
  // car's structure can only change when one of them turns zero or non-zero.
  const switches = info.parameters.filter((p) => p.optional).map((p) => p.name);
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
    /** A key that changes whenever a car's structure may: which switch parameters are non-zero. */
    structureKey: (params) => switches.map((name) => (params?.[name] ? 1 : 0)).join(""),
    /** One coordinate's facts by name. */
    dof: (name) => byName.get(name),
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
