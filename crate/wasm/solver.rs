//! The numeric exports: the `Car` class, with one method per analysis, and the functional exports,
//! each of which builds a `Car` for the one call. Every method reads its options once, calls the
//! core and converts the core's result; nothing here checks a number. The first-view module
//! (feature "first" alone) carries the parameters, the model's facts, the matrices and the modes;
//! the items marked `cfg(feature = "solver")` are the responses, which only the solver module has.

use super::*;
use crate::analysis::modal::{self, identity, ModeTable, NaturalMode};
#[cfg(feature = "solver")]
use crate::analysis::{frf, frf_rk4, spectral};
use crate::model::assembly::System;
use crate::{options as read, output};
use std::cell::OnceCell;

/// The paper's car (section 3) with this project's assumed damping.
#[wasm_bindgen(js_name = defaultParameters, unchecked_return_type = "Required<CarParameters>")]
pub fn default_parameters() -> JsResult {
    to_js(&Parameters::default())
}

/// The validated parameters as a plain object; throws like `new Car`.
#[wasm_bindgen(js_name = validateParameters, unchecked_return_type = "Required<CarParameters>")]
pub fn validate_parameters(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue) -> JsResult {
    to_js(&parameters(&params)?)
}

/// Static facts about the model: parameters with units, coordinates, wheels, groups, the paper's table.
#[wasm_bindgen(js_name = modelInfo, unchecked_return_type = "ModelInfo")]
pub fn model_info() -> JsResult {
    to_js(&crate::info::model_info())
}

/// Ready-made cars, the paper's first, each with its source.
#[wasm_bindgen(unchecked_return_type = "Preset[]")]
pub fn presets() -> JsResult {
    to_js(&crate::model::presets::presets())
}

/// The paper's transient cases and common road events, as options for `transientResponse`.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = transientPresets, unchecked_return_type = "TransientPreset[]")]
pub fn transient_presets() -> JsResult {
    to_js(&crate::model::presets::transient_cases())
}

/// A validated car, assembled once, with one method per analysis. Its natural modes and their
/// identities are computed at most once, for every method that names modes.
#[wasm_bindgen]
pub struct Car {
    system: System,
    natural: OnceCell<Result<Vec<NaturalMode>, ModelError>>,
    names: OnceCell<ModeTable>,
    table: OnceCell<Result<ModeTable, ModelError>>,
    /// The closed loop of the last linear controller asked for: the page asks every analysis of
    /// one car under the same controller, and an LQR design is the costly part.
    #[cfg(feature = "solver")]
    closed: std::cell::RefCell<Option<(crate::analysis::control::Control, std::rc::Rc<System>)>>,
}

impl Car {
    fn natural(&self) -> Result<&[NaturalMode], JsValue> {
        let natural = self.natural.get_or_init(|| modal::natural_modes(&self.system));
        natural.as_deref().map_err(|e| js_error(e.clone()))
    }

    /// The undamped modes' identities, without the damped modes: for labels.
    fn names(&self) -> Result<&ModeTable, JsValue> {
        let natural = self.natural()?;
        Ok(self.names.get_or_init(|| identity::identify(&self.system, natural.to_vec(), Vec::new())))
    }

    /// The full mode table, damped modes paired.
    fn table(&self) -> Result<&ModeTable, JsValue> {
        let natural = self.natural()?;
        let table = self.table.get_or_init(|| Ok(identity::identify(&self.system, natural.to_vec(), modal::damped_modes(&self.system)?)));
        table.as_ref().map_err(|e| js_error(e.clone()))
    }
}

#[wasm_bindgen]
impl Car {
    /// Validates the 16 parameters once and assembles M, C, K, Ky, Cy once.
    #[wasm_bindgen(constructor)]
    pub fn new(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue) -> Result<Car, JsValue> {
        let system = System::new(&parameters(&params)?).map_err(js_error)?;
        Ok(Car {
            system,
            natural: OnceCell::new(),
            names: OnceCell::new(),
            table: OnceCell::new(),
            #[cfg(feature = "solver")]
            closed: std::cell::RefCell::new(None),
        })
    }

    /// The validated parameters as a plain object.
    #[wasm_bindgen(unchecked_return_type = "Required<CarParameters>")]
    pub fn params(&self) -> JsResult {
        to_js(&self.system.params)
    }

    /// This car's coordinates and groups, and why its groups split or what couples them.
    #[wasm_bindgen(unchecked_return_type = "Structure")]
    pub fn structure(&self) -> JsResult {
        to_js(&crate::info::structure(&self.system))
    }

    /// M, C, K, Ky, Cy of M q̈ + C q̇ + K q = Ky y + Cy ẏ, numeric, with the groups.
    #[wasm_bindgen(js_name = systemMatrices, unchecked_return_type = "SystemMatrices")]
    pub fn system_matrices(&self) -> JsResult {
        to_js(&output::matrices(&self.system))
    }

    /// Undamped natural modes (eq. 20), ascending by frequency, mass-normalised, with their identities.
    #[wasm_bindgen(js_name = naturalModes, unchecked_return_type = "NaturalMode[]")]
    pub fn natural_modes(&self) -> JsResult {
        to_js(&output::modes(self.table()?))
    }

    /// Damped modes from the state-space eigenvalues of each group, each with its undamped mode's
    /// id; with `{ control }` the closed loop's poles (the solver module only).
    #[wasm_bindgen(js_name = dampedModes, unchecked_return_type = "DampedMode[]")]
    pub fn damped_modes(&self, #[wasm_bindgen(unchecked_param_type = "DampedModesOptions | undefined")] options: JsValue) -> JsResult {
        if options.is_undefined() || options.is_null() {
            return to_js(&output::damped(self.table()?));
        }
        self.controlled_poles(&options)
    }
}

/// The first-view module has no controllers: an options argument to `dampedModes` is the solver
/// module's to read.
#[cfg(not(feature = "solver"))]
impl Car {
    fn controlled_poles(&self, _options: &JsValue) -> JsResult {
        Err(js_error(crate::error::ModelError::option("options", "given", "no options in the first-view module: the solver module computes a controlled car's poles")))
    }
}

/// The responses: only in the solver module.
#[cfg(feature = "solver")]
#[wasm_bindgen]
impl Car {
    /// `dampedModes({ control })`: the passive car's damped modes, or a linear controller's poles.
    fn controlled_poles(&self, options: &JsValue) -> JsResult {
        let value = super::options(options)?;
        crate::options::keys_only(&value, crate::options::DAMPED_MODES_KEYS).map_err(js_error)?;
        match read::control(&value).map_err(js_error)? {
            crate::analysis::control::Control::Passive => to_js(&output::damped(self.table()?)),
            control => {
                let closed = self.closed_loop(&control)?;
                let damped = modal::damped_modes(&closed).map_err(js_error)?;
                to_js(&output::damped(&identity::identify(&closed, self.natural()?.to_vec(), damped)))
            }
        }
    }

    /// This car under the `control` of an analysis' options: the closed loop of a linear law
    /// (designed once per controller, see `closed`), or the car itself when passive.
    fn controlled(&self, value: &crate::options::Value) -> Result<std::borrow::Cow<'_, System>, JsValue> {
        let control = read::control(value).map_err(js_error)?;
        self.closed_loop(&control)
    }

    fn closed_loop(&self, control: &crate::analysis::control::Control) -> Result<std::borrow::Cow<'_, System>, JsValue> {
        use crate::analysis::control::Control;
        if *control == Control::Passive {
            return Ok(std::borrow::Cow::Borrowed(&self.system));
        }
        if let Some((last, closed)) = self.closed.borrow().as_ref() {
            if last == control {
                return Ok(std::borrow::Cow::Owned(System::clone(closed)));
            }
        }
        let closed = control.closed_loop(&self.system).map_err(js_error)?;
        *self.closed.borrow_mut() = Some((*control, std::rc::Rc::new(closed.clone())));
        Ok(std::borrow::Cow::Owned(closed))
    }

    /// The LQ-optimal actuator gain for the weights `{ heave, pitch, roll, travel, tyre, force }`
    /// (missing ones take the defaults), with its closed-loop poles and the cost's Q, R and N.
    #[wasm_bindgen(js_name = lqrDesign, unchecked_return_type = "LqrDesign")]
    pub fn lqr_design(&self, #[wasm_bindgen(unchecked_param_type = "LqrWeights | undefined")] weights: JsValue) -> JsResult {
        let w = read::lqr_weights(&super::options(&weights)?, "weights").map_err(js_error)?;
        let design = crate::analysis::control::lqr::design(&self.system, &w).map_err(js_error)?;
        Ok(out_to_js(&output::lqr_design(&design, self.system.n())))
    }

    /// The front quarter car under a controller `{ control, frequenciesHz }`: body acceleration,
    /// suspension travel, tyre load and force per metre of road, and Hedrick & Butsuen's
    /// invariant points.
    #[wasm_bindgen(js_name = quarterCarResponse, unchecked_return_type = "QuarterCarResponse")]
    pub fn quarter_car_response(&self, #[wasm_bindgen(unchecked_param_type = "QuarterCarOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let frequencies = read::quarter_car(&value).map_err(js_error)?;
        let control = read::control(&value).map_err(js_error)?;
        let car = crate::analysis::control::quarter::QuarterCar::front(&self.system.params);
        let r = crate::analysis::control::quarter::quarter_response(&car, &control, &frequencies).map_err(js_error)?;
        Ok(out_to_js(&output::quarter_response(&r)))
    }

    /// The paper's matrix iteration with sweeping, per group, with its convergence history.
    #[wasm_bindgen(js_name = matrixIteration, unchecked_return_type = "IteratedMode[]")]
    pub fn matrix_iteration(&self, #[wasm_bindgen(unchecked_param_type = "IterationOptions | undefined")] options: JsValue) -> JsResult {
        let settings = read::iteration(&super::options(&options)?).map_err(js_error)?;
        let modes = modal::matrix_iteration(&self.system, settings).map_err(js_error)?;
        to_js(&output::iterated(&modes, self.names()?))
    }

    /// Quarter-car and half-car reductions (paper, Figure 1) with their natural frequencies.
    #[wasm_bindgen(js_name = reducedModels, unchecked_return_type = "ReducedModels")]
    pub fn reduced_models(&self) -> JsResult {
        let models = crate::analysis::reduced::reduced_models(&self.system.params).map_err(js_error)?;
        to_js(&output::ReducedSet(&models))
    }

    /// Steady-state response to harmonic road input (section 4), nondimensional as in eq. (24).
    #[wasm_bindgen(js_name = frequencyResponse, unchecked_return_type = "FrequencyResponse")]
    pub fn frequency_response(&self, #[wasm_bindgen(unchecked_param_type = "FrequencyResponseOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let (frequencies, wheels) = read::frequency_response(&value).map_err(js_error)?;
        let r = frf::frequency_response(&*self.controlled(&value)?, &frequencies, &wheels).map_err(js_error)?;
        Ok(out_to_js(&Out::Record(output::frequency_response(&r))))
    }

    /// The paper's method: RK4 to steady state at each frequency, as a cross-check.
    #[wasm_bindgen(js_name = frequencyResponseRk4, unchecked_return_type = "FrequencyResponseRk4")]
    pub fn frequency_response_rk4(&self, #[wasm_bindgen(unchecked_param_type = "FrequencyResponseOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let (frequencies, wheels) = read::frequency_response(&value).map_err(js_error)?;
        let r = frf_rk4::frequency_response_rk4(&*self.controlled(&value)?, &frequencies, &wheels).map_err(js_error)?;
        Ok(out_to_js(&output::frequency_response_rk4(&r)))
    }

    /// Steady-state motion at one frequency, physical units, for animating the forced response.
    #[wasm_bindgen(js_name = forcedShape, unchecked_return_type = "ForcedShape")]
    pub fn forced_shape(&self, #[wasm_bindgen(unchecked_param_type = "ForcedShapeOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let (frequency, wheels) = read::forced_shape(&value).map_err(js_error)?;
        let r = frf::forced_shape(&*self.controlled(&value)?, frequency, &wheels).map_err(js_error)?;
        Ok(out_to_js(&output::forced_shape(&r)))
    }

    /// The response to a sinusoidal road of one wavelength over a range of speeds (eq. 21: f = V/L).
    #[wasm_bindgen(js_name = roadSpeedResponse, unchecked_return_type = "RoadSpeedResponse")]
    pub fn road_speed_response(&self, #[wasm_bindgen(unchecked_param_type = "RoadSpeedOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let opts = read::road_speed(&value).map_err(js_error)?;
        let r = frf::road_speed_response(&*self.controlled(&value)?, &opts, self.names()?).map_err(js_error)?;
        Ok(out_to_js(&output::road_speed_response(&r)))
    }

    /// Transient response (section 5) to per-wheel signals and/or a road, by RK4 or the exact
    /// method; `outputs` names the series to return (all by default).
    #[wasm_bindgen(js_name = transientResponse, unchecked_return_type = "TransientResponse")]
    pub fn transient_response(&self, #[wasm_bindgen(unchecked_param_type = "TransientOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let opts = read::transient(&value, &self.system).map_err(js_error)?;
        let outputs = read::outputs(&value, &output::TRANSIENT_SERIES).map_err(js_error)?;
        let contact = read::tyre_contact(&value).map_err(js_error)?;
        let control = read::control(&value).map_err(js_error)?;
        let record = match control {
            crate::analysis::control::Control::SemiActive(_) => crate::measures::record::transient_record_controlled(&self.system, &opts, contact, &control),
            _ => crate::measures::record::transient_record_closed(&*self.closed_loop(&control)?, &opts, contact, control.name()),
        }
        .map_err(js_error)?;
        Ok(out_to_js(&output::transient(&record, outputs.as_deref())))
    }

    /// Ride on an ISO 8608 random road in the frequency domain: PSDs, RMS, loads and comfort.
    #[wasm_bindgen(js_name = rideSpectrum, unchecked_return_type = "RideSpectrum")]
    pub fn ride_spectrum(&self, #[wasm_bindgen(unchecked_param_type = "RideSpectrumOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let (road, band, grid) = read::ride_spectrum(&value).map_err(js_error)?;
        let grid = grid.unwrap_or_else(|| spectral::default_grid(band));
        let r = spectral::ride_spectrum(&*self.controlled(&value)?, &road, band, &grid).map_err(js_error)?;
        Ok(out_to_js(&output::ride_spectrum(&r)))
    }

    /// The spectral ride measures against speed.
    #[wasm_bindgen(js_name = rideVsSpeed, unchecked_return_type = "RideVsSpeed")]
    pub fn ride_vs_speed(&self, #[wasm_bindgen(unchecked_param_type = "RideVsSpeedOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let (road, speeds, band) = read::ride_vs_speed(&value).map_err(js_error)?;
        let r = spectral::ride_vs_speed(&*self.controlled(&value)?, &road, &speeds, band).map_err(js_error)?;
        Ok(out_to_js(&output::ride_vs_speed(&r)))
    }

    /// A design map: the spectral ride measures over a grid of two parameters.
    #[wasm_bindgen(js_name = rideMap, unchecked_return_type = "RideMap")]
    pub fn ride_map(&self, #[wasm_bindgen(unchecked_param_type = "RideMapOptions")] options: JsValue) -> JsResult {
        let value = super::options(&options)?;
        let (road, x, y, band) = read::ride_map(&value).map_err(js_error)?;
        let control = read::control(&value).map_err(js_error)?;
        let r = spectral::ride_map(&self.system.params, &road, &x, &y, band, &control).map_err(js_error)?;
        Ok(out_to_js(&output::ride_map(&r)))
    }

    /// A recorded body acceleration beside this car: its bounce from the PSD's peak and the ISO 8608 road class that explains it at a speed.
    #[wasm_bindgen(js_name = estimateRide, unchecked_return_type = "RideEstimate")]
    pub fn estimate_ride(&self, #[wasm_bindgen(unchecked_param_type = "NumberList")] samples: JsValue, #[wasm_bindgen(unchecked_param_type = "RideEstimateOptions")] options: JsValue) -> JsResult {
        let samples = read_samples(&samples)?;
        let opts = read::ride_estimate(&super::options(&options)?).map_err(js_error)?;
        let r = crate::measures::vibration::estimate_ride(&self.system, &samples, &opts).map_err(js_error)?;
        Ok(out_to_js(&output::ride_estimate(&r)))
    }
}

/// A road profile's ratings, no car needed: each track's PSD, fitted ISO 8608 line and class, IRI, and the tracks' coherence.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = roadAnalysis, unchecked_return_type = "RoadAnalysis")]
pub fn road_analysis(#[wasm_bindgen(unchecked_param_type = "RoadProfile")] profile: JsValue) -> JsResult {
    let (distance, left, right) = read::road_analysis(&super::options(&profile)?).map_err(js_error)?;
    let r = crate::measures::road_rating::analyse(&distance, &left, right.as_deref()).map_err(js_error)?;
    Ok(out_to_js(&output::road_analysis(&r)))
}

/// The coherence model's γ (and γ²) against wavenumber for a track width, no car needed.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = trackCoherence, unchecked_return_type = "TrackCoherence")]
pub fn track_coherence(#[wasm_bindgen(unchecked_param_type = "TrackCoherenceOptions")] options: JsValue) -> JsResult {
    let (wavenumber, track_width, model) = read::track_coherence(&super::options(&options)?).map_err(js_error)?;
    let coherence = wavenumber.iter().map(|&n| model.at(n, track_width)).collect();
    Ok(out_to_js(&output::track_coherence(&wavenumber, coherence)))
}

/// M, C, K, Ky, Cy of M q̈ + C q̇ + K q = Ky y + Cy ẏ, numeric, with the groups (the symbolic
/// entries are `symbolicMatrices` in the text module).
#[wasm_bindgen(js_name = systemMatrices, unchecked_return_type = "SystemMatrices")]
pub fn system_matrices(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue) -> JsResult {
    Car::new(params)?.system_matrices()
}

/// Undamped natural modes (eq. 20), ascending by frequency, mass-normalised.
#[wasm_bindgen(js_name = naturalModes, unchecked_return_type = "NaturalMode[]")]
pub fn natural_modes(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue) -> JsResult {
    Car::new(params)?.natural_modes()
}

/// The paper's matrix iteration with sweeping, per group, with its convergence history.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = matrixIteration, unchecked_return_type = "IteratedMode[]")]
pub fn matrix_iteration(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "IterationOptions | undefined")] options: JsValue) -> JsResult {
    Car::new(params)?.matrix_iteration(options)
}

/// Damped modes from the eigenvalues of the state-space matrix of each group; with `{ control }`
/// the closed loop's poles (the solver module only).
#[wasm_bindgen(js_name = dampedModes, unchecked_return_type = "DampedMode[]")]
pub fn damped_modes(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "DampedModesOptions | undefined")] options: JsValue) -> JsResult {
    Car::new(params)?.damped_modes(options)
}

/// The LQ-optimal actuator gain of a car for the weights, with its closed-loop poles.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = lqrDesign, unchecked_return_type = "LqrDesign")]
pub fn lqr_design(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "LqrWeights | undefined")] weights: JsValue) -> JsResult {
    Car::new(params)?.lqr_design(weights)
}

/// The front quarter car under a controller, with Hedrick & Butsuen's invariant points.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = quarterCarResponse, unchecked_return_type = "QuarterCarResponse")]
pub fn quarter_car_response(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "QuarterCarOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.quarter_car_response(options)
}

/// Quarter-car and half-car reductions (paper, Figure 1) with their natural frequencies.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = reducedModels, unchecked_return_type = "ReducedModels")]
pub fn reduced_models(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue) -> JsResult {
    Car::new(params)?.reduced_models()
}

/// Steady-state response to harmonic road input (section 4), nondimensional as in eq. (24).
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = frequencyResponse, unchecked_return_type = "FrequencyResponse")]
pub fn frequency_response(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "FrequencyResponseOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.frequency_response(options)
}

/// The paper's method: RK4 to steady state at each frequency, as a cross-check.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = frequencyResponseRk4, unchecked_return_type = "FrequencyResponseRk4")]
pub fn frequency_response_rk4(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "FrequencyResponseOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.frequency_response_rk4(options)
}

/// Steady-state motion at one frequency, physical units, for animating the forced response.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = forcedShape, unchecked_return_type = "ForcedShape")]
pub fn forced_shape(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "ForcedShapeOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.forced_shape(options)
}

/// The response to a sinusoidal road of one wavelength over a range of speeds (eq. 21: f = V/L).
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = roadSpeedResponse, unchecked_return_type = "RoadSpeedResponse")]
pub fn road_speed_response(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "RoadSpeedOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.road_speed_response(options)
}

/// Transient response (section 5) to per-wheel signals and/or a road, by RK4 or the exact method.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = transientResponse, unchecked_return_type = "TransientResponse")]
pub fn transient_response(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "TransientOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.transient_response(options)
}

/// Ride on an ISO 8608 random road in the frequency domain: PSDs, RMS, loads and comfort.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = rideSpectrum, unchecked_return_type = "RideSpectrum")]
pub fn ride_spectrum(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "RideSpectrumOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.ride_spectrum(options)
}

/// The spectral ride measures against speed.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = rideVsSpeed, unchecked_return_type = "RideVsSpeed")]
pub fn ride_vs_speed(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "RideVsSpeedOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.ride_vs_speed(options)
}

/// A design map: the spectral ride measures over a grid of two parameters.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = rideMap, unchecked_return_type = "RideMap")]
pub fn ride_map(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "RideMapOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.ride_map(options)
}

/// A recorded body acceleration beside the car: its bounce from the PSD's peak and the ISO 8608 road class that explains it at a speed.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = estimateRide, unchecked_return_type = "RideEstimate")]
pub fn estimate_ride(#[wasm_bindgen(unchecked_param_type = "CarParameters")] params: JsValue, #[wasm_bindgen(unchecked_param_type = "NumberList")] samples: JsValue, #[wasm_bindgen(unchecked_param_type = "RideEstimateOptions")] options: JsValue) -> JsResult {
    Car::new(params)?.estimate_ride(samples, options)
}

/// A recorded acceleration evaluated to ISO 2631-1 with an ISO 8041-1 weighting: weighted series, RMS, running RMS, MTVV, VDV, crest factor, comfort band, PSD, third octaves.
#[cfg(feature = "solver")]
#[wasm_bindgen(js_name = evaluateVibration, unchecked_return_type = "VibrationEvaluation")]
pub fn evaluate_vibration(#[wasm_bindgen(unchecked_param_type = "NumberList")] samples: JsValue, #[wasm_bindgen(unchecked_param_type = "VibrationOptions")] options: JsValue) -> JsResult {
    let samples = read_samples(&samples)?;
    let (step, weighting) = read::vibration(&super::options(&options)?).map_err(js_error)?;
    let e = crate::measures::vibration::evaluate_vibration(&samples, step, weighting).map_err(js_error)?;
    Ok(out_to_js(&output::vibration(&e)))
}

/// A record's samples read from JS and checked (finite, at most the record limit).
#[cfg(feature = "solver")]
fn read_samples(samples: &JsValue) -> Result<Vec<f64>, JsValue> {
    super::reader::read_samples(samples).and_then(|v| crate::options::record_samples(&v)).map_err(js_error)
}
