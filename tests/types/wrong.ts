// Calls the types must refuse: tests/node/types.test.mjs type-checks this file and expects an
// error on every line whose comment starts "refused:", so the declarations are shown not to be `any`.
import * as solver from "../../www/pkg/fullcar.js";

const params = solver.defaultParameters();
const car = new solver.Car({ ...params, k_2: 60_000 }); // refused: no parameter k_2
new solver.Car({ m1: 100 }); // refused: the paper's parameters are required
car.frequencyResponse({ frequenciesHz: [1, 2], wheels: {}, frequencyHz: 3 }); // refused: an unknown option key
car.frequencyResponse({ frequenciesHz: "1 Hz", wheels: {} }); // refused: a string where numbers go
car.transientResponse({ duration: 1, timeStep: 1e-3, method: "euler" }); // refused: not a method
car.transientResponse({ duration: 1, timeStep: 1e-3, wheels: { y1: { kind: "pulse", height: 0.1 } } }); // refused: a pulse needs its duration
car.rideMap({ roadClass: "C", speedMps: 20, x: { name: "k9", values: [1] }, y: { name: "c2", values: [1] } }); // refused: no parameter k9
const wrongField: string = car.naturalModes()[0].frequencyHz; // refused: a number, not a string
const missing = car.rideSpectrum({ roadClass: "C", speedMps: 20 }).rms.notAMeasure; // refused: no such result field
export { wrongField, missing };
