// A caller of every export of the three wasm modules, type-checked against www/pkg/*.d.ts by
// tests/node/types.test.mjs (`tsc --noEmit -p tests/types`): realistic options in, fields of the
// results read out. It is checked, not run.
import initFirst, * as first from "../../www/pkg/fullcar_first.js";
import initSolver, * as solver from "../../www/pkg/fullcar.js";
import initText, * as text from "../../www/pkg/fullcar_text.js";
import type { CarParameters, Control, FrequencyResponseOptions, Signal, TransientOptions, NaturalMode } from "../../www/pkg/fullcar.js";

export async function firstView(wasm: BufferSource): Promise<number[]> {
  await initFirst();
  first.initSync({ module: wasm });
  const params: CarParameters = first.defaultParameters();
  const checked = first.validateParameters({ ...params, k2: 60_000 });
  const info = first.modelInfo();
  const names: string[] = info.parameters.map((p) => `${p.name} (${p.unit})`);
  const preset = first.presets()[0];
  const car = new first.Car(preset.params);
  const modes: NaturalMode[] = car.naturalModes();
  const matrices = car.systemMatrices();
  const structure = car.structure();
  const damped = car.dampedModes(undefined);
  const again = first.naturalModes(checked)[0].frequencyHz + first.systemMatrices(checked).M[0][0] + first.dampedModes(checked, undefined)[0].dampingRatio;
  console.log(names.length, structure, matrices.dofs.join(", "), car.params().m3, again);
  car.free();
  return modes.map((m) => m.frequencyHz).concat(damped.map((d) => d.dampedFrequencyHz));
}

export async function solverModule(): Promise<void> {
  await initSolver(new URL("../../www/pkg/fullcar_bg.wasm", import.meta.url));
  const params: CarParameters = { ...solver.defaultParameters(), ms: 80 };
  const car = new solver.Car(params);
  const skyhook: Control = { kind: "skyhook", gain: 2000 };
  const harmonic: FrequencyResponseOptions = { frequenciesHz: [0.5, 1, 2, 5, 12], wheels: { y1: { amplitude: 0.01 }, y3: { amplitude: 0.01, phaseDeg: 90 } }, control: skyhook };

  const frf = car.frequencyResponse(harmonic);
  const bounce: Float64Array = frf.amplitude.x3;
  const rk4 = car.frequencyResponseRk4({ ...harmonic, frequenciesHz: new Float64Array([1.2]) });
  const shape = car.forcedShape({ frequencyHz: 1.2, wheels: harmonic.wheels });
  const speeds = car.roadSpeedResponse({ wavelength: 5, speedsMps: [5, 10, 20, 30], tracks: "antiPhase" });
  console.log(bounce[0], frf.actuatorForce, rk4.steps[0], shape.unbounded, speeds.criticalSpeeds.map((c) => c.speedMps));

  const pulse: Signal = { kind: "pulse", height: 0.1, duration: 0.05 };
  const run: TransientOptions = {
    duration: 2,
    timeStep: 1e-3,
    method: "exact",
    wheels: { y1: pulse, y2: [pulse, { kind: "step", height: 0.02, delay: 0.5 }] },
    road: { kind: "bump", length: 0.5, height: 0.05, speed: 10, sides: "left" },
    outputs: ["time", "bodyAcceleration", "energy"],
    tyreContact: "unilateral",
    control: { kind: "lqr", weights: { heave: 1, force: 1e-8 } },
  };
  const transient = car.transientResponse(run);
  console.log(transient.time?.length, transient.ride.weightedRms, transient.stats.steps, transient.contactEvents.length, transient.warnings);

  const road = { roadClass: "C", tracks: "coherent", coherence: { preset: "C" } } as const;
  const spectrum = car.rideSpectrum({ ...road, speedMps: 20, bandHz: [0.5, 50] });
  const sweep = car.rideVsSpeed({ ...road, speedsMps: [10, 20, 30] });
  const map = car.rideMap({ roadClass: "B", speedMps: 25, x: { name: "k2", values: [3e4, 6e4] }, y: { name: "c2", values: [1000, 3000] } });
  console.log(spectrum.rms.bodyAcceleration, spectrum.comfort, sweep.tyreLoadRatio, map.weightedBodyAcceleration.length);

  const iterated = car.matrixIteration({ tolerance: 1e-10 });
  const reduced = car.reducedModels();
  const lqr = car.lqrDesign({ heave: 1, travel: 10 });
  const quarter = car.quarterCarResponse({ frequenciesHz: [1, 10], control: { kind: "hybrid", gain: 2500, alpha: 0.5 } });
  const poles = car.dampedModes({ control: { kind: "semiActive", law: "skyhook", cMin: 300, cMax: 4000, gain: 2000 } });
  console.log(iterated[0].history.length, reduced.quarterFront.frequenciesHz, lqr.gain[0][0], quarter.invariantPoints.bodyAccelerationHz, poles.length);

  const samples = new Float64Array(120_000).map((_, k) => Math.sin((2 * Math.PI * 2 * k) / 1000));
  const estimate = car.estimateRide(samples, { sampleRateHz: 1000, speedMps: 20 });
  const vibration = solver.evaluateVibration(samples, { timeStep: 1e-3, weighting: "Wk" });
  console.log(estimate.road.roadClass, estimate.bounce.frequencyHz, vibration.vdv, vibration.comfort ?? "no band");

  const distance = Array.from({ length: 2048 }, (_, i) => i * 0.1);
  const rating = solver.roadAnalysis({ distance, left: distance.map((x) => 0.005 * Math.sin(0.7 * x)) });
  const coherence = solver.trackCoherence({ wavenumber: [0, 0.1, 1], trackWidth: 1.5, coherence: { omegaP: 2, p: 1 } });
  console.log(rating.left.roadClass, rating.right?.iri, coherence.squared[1]);

  // The functional exports: one call, one car.
  const cases = solver.transientPresets();
  console.log(
    cases.map((c) => c.id),
    solver.validateParameters(params).ms,
    solver.modelInfo().dofs.length,
    solver.presets().length,
    solver.systemMatrices(params).K.length,
    solver.naturalModes(params)[0].label,
    solver.dampedModes(params, { control: skyhook })[0].mode,
    solver.matrixIteration(params, undefined)[0].converged,
    solver.lqrDesign(params, undefined).residual,
    solver.quarterCarResponse(params, { frequenciesHz: [1] }).tyreLoad,
    solver.reducedModels(params).halfPitch.dofs,
    solver.frequencyResponse(params, harmonic).referenceWheel,
    solver.frequencyResponseRk4(params, harmonic).amplitude.x1,
    solver.forcedShape(params, { frequencyHz: 10, wheels: { y2: { amplitude: 0.005 } } }).phaseDeg,
    solver.roadSpeedResponse(params, { wavelength: 10, speedsMps: [10, 20] }).rearLagDeg,
    solver.transientResponse(params, { duration: 1, timeStep: 1e-3, road: { kind: "iso8608", roadClass: "C", speed: 20 } }).ride.comfort,
    solver.rideSpectrum(params, { gd0: 64e-6, speedMps: 20 }).meanActuatorPower,
    solver.rideVsSpeed(params, { roadClass: "D", speedsMps: [10, 20] }).speedMps,
    solver.rideMap(params, { roadClass: "C", speedMps: 20, x: { name: "k3", values: [4e4] }, y: { name: "c3", values: [2000] } }).x.name,
    solver.estimateRide(params, samples, { timeStep: 1e-3, speedMps: 20, tracks: "identical" }).psd,
  );
  car.free();
}

export async function textModule(): Promise<string> {
  await initText();
  const car: CarParameters = { ...solver.defaultParameters(), kr1: 20_000 };
  const symbolic = text.symbolicMatrices(car);
  const paperCar = text.symbolicMatrices(undefined);
  const derivation = text.derivation(car);
  const errata = text.errata();
  text.initSync({ module: new Uint8Array() });
  return [Object.keys(symbolic.symbolic).join(), Object.keys(paperCar.sources).length, Object.keys(derivation).join(), errata.length].join("; ");
}
