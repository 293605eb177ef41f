// Every figure of the page, by the panel name its module exports as `id`, in page order: the one
// list that the page (app.js) and the example pages (examples/harness.js) load figures from.
export const FIGURES = {
  parameters: () => import("./parameters.js"),
  derivation: () => import("./derivation.js"),
  matrices: () => import("./matrices.js"),
  frequencies: () => import("./frequencies.js"),
  modes: () => import("./modes/index.js"),
  iteration: () => import("./iteration.js"),
  reduced: () => import("./reduced.js"),
  frf: () => import("./frf.js"),
  road: () => import("./road.js"),
  transient: () => import("./transient.js"),
  ride: () => import("./ride.js"),
  profile: () => import("./profile.js"),
  design: () => import("./design.js"),
  control: () => import("./control.js"),
  measured: () => import("./measured.js"),
  builder: () => import("./builder.js"),
};
