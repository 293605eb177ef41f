// The scheduler's progressive computations (a generator yields its result in parts): parts that
// each take longer than a frame's share reach the figure one frame at a time, in order, the last
// one included, and a change of car drops the old run, so no
// part computed from a freed car is ever shown. Run in Node with a stand-in solver and frames
// driven by hand.
import { test } from "node:test";
import assert from "node:assert/strict";

let frames = [];
globalThis.requestAnimationFrame = (callback) => frames.push(callback);
const { Scheduler } = await import("../../www/lib/scheduler.js");

/** Runs the frames requested so far (and those they request), at most `limit` of them. */
function runFrames(limit = 50) {
  for (let i = 0; i < limit && frames.length; i += 1) {
    const due = frames;
    frames = [];
    for (const callback of due) callback(performance.now());
  }
}

class StandInCar {
  static built = 0;
  constructor(params) {
    this.id = ++StandInCar.built;
    this.freed = false;
    this.values = params;
  }
  params() { return this.values; }
  free() { this.freed = true; }
}

test("a generator's parts reach the figure in order, the last included, and a new car drops the old run", () => {
  const scheduler = new Scheduler({ solver: { Car: StandInCar }, model: {} });
  const seen = [];
  const figure = {
    needs: ["grow"],
    computations: {
      *grow({ car }) {
        for (let part = 1; part <= 5; part += 1) {
          assert.equal(car.freed, false, "a part is never computed from a freed car");
          // Each part costs more than a frame's share (PROGRESS_MS), so a frame advances one part.
          const until = performance.now() + 10;
          while (performance.now() < until);
          yield { car: car.id, part };
        }
      },
    },
    mount: () => ({ update: (results) => { if (results.grow) seen.push({ ...results.grow, pending: Boolean(results.pending.grow) }); } }),
  };
  scheduler.useCar(new StandInCar({ k2: 1 }));
  scheduler.add("figure", figure, { dataset: {} });
  runFrames();
  const first = seen.filter((s) => s.car === 1).map((s) => s.part);
  assert.deepEqual([...new Set(first)], [1, 2, 3, 4, 5], "every part, in order");
  assert.equal(seen.at(-1).part, 5, "the figure ends on the last part");
  assert.equal(seen.at(-1).pending, false, "and no longer pending");

  // A new car while the old run is under way: the old run stops, the new one runs to its end.
  seen.length = 0;
  scheduler.useCar(new StandInCar({ k2: 2 }));
  runFrames(1);
  scheduler.useCar(new StandInCar({ k2: 3 }));
  runFrames();
  assert.ok(seen.every((s) => s.car !== 2 || s.part <= 2), "the second car's run was dropped early");
  assert.equal(seen.at(-1).car, 3);
  assert.equal(seen.at(-1).part, 5);
});

test("quick parts within one frame end on the last part, not on one before it", () => {
  const scheduler = new Scheduler({ solver: { Car: StandInCar }, model: {} });
  let last = null;
  const figure = {
    needs: ["quick"],
    computations: { *quick() { for (let part = 1; part <= 40; part += 1) yield { part }; } },
    mount: () => ({ update: (results) => { last = results; } }),
  };
  scheduler.useCar(new StandInCar({ k2: 1 }));
  scheduler.add("figure", figure, { dataset: {} });
  runFrames();
  assert.equal(last.quick.part, 40);
  assert.equal(Boolean(last.pending.quick), false);
});

test("on the first-view module only its results are computed; the rest wait for the solver, then use its car", () => {
  const built = [];
  class FirstCar extends StandInCar { constructor(params) { super(params); built.push("first"); } }
  class SolverCar extends StandInCar { constructor(params) { super(params); built.push("solver"); } }
  let asked = 0;
  const scheduler = new Scheduler({ solver: { Car: FirstCar }, loadSolver: () => { asked += 1; }, model: {} });
  const seen = [];
  const figure = {
    needs: ["modes", "frf"],
    computations: { frf: ({ car }) => `frf of ${car.constructor.name} ${car.values.k2}` },
    mount: () => ({ update: (results) => seen.push([results.modes, results.frf]) }),
  };
  // The shared "modes" reads car.naturalModes(); the stand-in answers with its class.
  FirstCar.prototype.naturalModes = function () { return `modes of FirstCar ${this.values.k2}`; };
  SolverCar.prototype.naturalModes = function () { return `modes of SolverCar ${this.values.k2}`; };
  assert.equal(scheduler.setCar({ k2: 1 }), null);
  scheduler.add("panel", figure, { dataset: {} });
  runFrames();
  assert.equal(scheduler.full(), false);
  assert.ok(asked >= 1, "the response asked for the solver module");
  assert.deepEqual(seen.at(-1), ["modes of FirstCar 1", undefined], "the first view's result is drawn, the response waits");
  scheduler.setSolver({ Car: SolverCar });
  runFrames();
  assert.equal(scheduler.full(), true);
  assert.deepEqual(seen.at(-1), ["modes of FirstCar 1", "frf of SolverCar 1"], "the response comes from the solver's car, built from the same parameters");
  // A change of car now builds the solver's Car, and every result comes from it.
  assert.equal(scheduler.setCar({ k2: 2 }), null);
  runFrames();
  assert.deepEqual(seen.at(-1), ["modes of SolverCar 2", "frf of SolverCar 2"]);
  assert.deepEqual(built, ["first", "solver", "solver"], "no first-view car is built once the solver is there");
});

test("an analysis that needs no car gets the solver module itself, waits for it, and a constant one is not redone for a new car", () => {
  let rated = 0;
  const first = { Car: StandInCar };
  const solver = { Car: StandInCar, rate: (data) => { rated += 1; return `rated ${data}`; } };
  const scheduler = new Scheduler({ solver: first, loadSolver: () => {}, model: {} });
  const seen = [];
  const figure = {
    needs: ["rating"],
    computations: { rating: Object.assign(({ solver: module, view }) => module.rate(view.data), { constant: true }) },
    mount: () => ({ update: (results) => seen.push(results.rating) }),
  };
  assert.equal(scheduler.setCar({ k2: 1 }), null);
  const view = { data: "profile 1" };
  scheduler.add("panel", figure, { dataset: {} }, { view });
  runFrames();
  assert.equal(seen.at(-1), undefined, "not on the first-view module, which has no such analysis");
  scheduler.setSolver(solver);
  runFrames();
  assert.equal(seen.at(-1), "rated profile 1", "computed by the solver module once it is there");
  assert.equal(scheduler.setCar({ k2: 2 }), null);
  runFrames();
  assert.equal(rated, 1, "a constant analysis is not redone for a new car");
});
