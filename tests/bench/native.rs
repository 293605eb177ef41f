//! Native benchmark of the solver core: prints medians, asserts nothing (timing belongs here,
//! not in tests). Run with `cargo bench --bench native` or `make bench`.

use fullcar::analysis::frf::{frequency_response, Harmonic};
use fullcar::analysis::modal::{matrix_iteration, natural_modes, IterationSettings};
use fullcar::inputs::signals::{Signal, WheelSignals};
use fullcar::analysis::spectral::{default_grid, ride_map, ride_rms, ride_spectrum, ride_vs_speed, Band, MapAxis, RoadSpectrum, TrackModel};
use fullcar::analysis::transient::{integrate, Method, TransientOptions};
use fullcar::analysis::modal::mode_table;
use fullcar::measures::record::transient_record;
use fullcar::options::{self, Value};
use fullcar::output;
use fullcar::{Parameters, System};
use std::hint::black_box;
use std::time::Instant;

fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn frequencies(n: usize) -> Vec<f64> {
    (0..n).map(|i| 0.1 + (30.0 - 0.1) * i as f64 / (n - 1) as f64).collect()
}

fn transient(sys: &System, duration: f64, step: f64, method: Method) {
    let mut wheels = WheelSignals::none();
    wheels.0[0].push(Signal::Pulse { height: 0.1, duration: 0.05, delay: 0.0 });
    let opts = TransientOptions { duration, time_step: step, method, wheels, initial_displacement: [0.0; fullcar::model::MAX_DOF], initial_velocity: [0.0; fullcar::model::MAX_DOF] };
    let t = integrate(sys, &opts).expect("transient");
    let _ = fullcar::measures::ride::ride_measures(sys, &t);
}

fn main() {
    let p = Parameters::default();
    let wheels = [Some(Harmonic { amplitude: 0.01, phase_deg: 0.0 }), None, None, None];
    let f1000 = frequencies(1000);
    let full_recompute = || {
        let sys = System::new(&p).unwrap();
        natural_modes(&sys).unwrap();
        frequency_response(&sys, &f1000, &wheels).unwrap();
        transient(&sys, 10.0, 1e-3, Method::Exact);
    };
    // The same work as the wasm benchmark's full recompute through the JS API, less the boundary:
    // each of its three functional calls reads and validates the parameters and builds its own
    // car; naturalModes gives the mode table (damped modes and identities included); the
    // transient run includes its ride measures and warnings; each result is laid out as the API's
    // tree. What is left between this and the wasm figure is wasm itself and the JS boundary.
    let names = fullcar::model::params::PARAMETER_NAMES;
    let value = Value::Record(names.iter().zip(p.values()).map(|(k, v)| (k.to_string(), Value::Number(v))).collect());
    let mut pulse = WheelSignals::none();
    pulse.0[0].push(Signal::Pulse { height: 0.1, duration: 0.05, delay: 0.0 });
    let run = TransientOptions { duration: 10.0, time_step: 1e-3, method: Method::Exact, wheels: pulse, initial_displacement: [0.0; fullcar::model::MAX_DOF], initial_velocity: [0.0; fullcar::model::MAX_DOF] };
    let api_full = || {
        let car = || System::new(&options::parameters(&value).unwrap()).unwrap();
        let sys = car();
        let table = mode_table(&sys).unwrap();
        black_box(output::modes(&table));
        let sys = car();
        let r = frequency_response(&sys, &f1000, &wheels).unwrap();
        black_box(output::frequency_response(&r));
        let sys = car();
        let record = transient_record(&sys, &run).unwrap();
        black_box(output::transient(&record, None));
    };
    // `--full-only`: one line, for the interleaved wasm/native rounds of `make bench`.
    if std::env::args().any(|a| a == "--full-only") {
        println!("native full {:.4}", median_ms(30, api_full));
        return;
    }
    let modes = median_ms(200, || {
        let sys = System::new(&p).unwrap();
        natural_modes(&sys).unwrap();
    });
    let iteration = median_ms(50, || {
        let sys = System::new(&p).unwrap();
        matrix_iteration(&sys, IterationSettings::default()).unwrap();
    });
    let sys = System::new(&p).unwrap();
    let frf = median_ms(100, || {
        frequency_response(&sys, &f1000, &wheels).unwrap();
    });
    let exact = median_ms(30, || transient(&sys, 10.0, 1e-3, Method::Exact));
    let rk4 = median_ms(30, || transient(&sys, 10.0, 1e-3, Method::Rk4));
    let full = median_ms(30, full_recompute);
    let full_api = median_ms(30, api_full);
    let road = RoadSpectrum { gd0: 256e-6, waviness: 2.0, speed: 20.0, tracks: TrackModel::Independent };
    let band = Band::default();
    let grid = default_grid(band);
    let spectrum = median_ms(50, || {
        ride_spectrum(&sys, &road, band, &grid).unwrap();
    });
    let rms_only = median_ms(50, || {
        ride_rms(&sys, &road, band).unwrap();
    });
    let speeds: Vec<f64> = (0..30).map(|i| 2.8 + 1.3 * i as f64).collect();
    let sweep = median_ms(10, || {
        ride_vs_speed(&sys, &road, &speeds, band).unwrap();
    });
    let axis = |name: &str, low: f64, high: f64| MapAxis { name: name.into(), values: (0..40).map(|i| low + (high - low) * i as f64 / 39.0).collect() };
    let (kx, cy) = (axis("k2", 15_000.0, 120_000.0), axis("c2", 300.0, 6_000.0));
    let map = median_ms(3, || {
        ride_map(&p, &road, &kx, &cy, band, &fullcar::analysis::control::Control::Passive).unwrap();
    });
    println!("native (median ms)");
    println!("  modal analysis (assembly + eigen)      {modes:8.4}");
    println!("  matrix iteration with sweeping         {iteration:8.4}");
    println!("  FRF, 1000 frequencies                  {frf:8.4}");
    println!("  transient 10 s at 1 ms, exact          {exact:8.4}");
    println!("  transient 10 s at 1 ms, rk4            {rk4:8.4}");
    println!("  full recompute (modes+FRF+exact)       {full:8.4}");
    println!("  the same as the API does it (3 cars, mode table, ride, result trees) {full_api:8.4}");
    println!("  rideSpectrum, 400 frequencies + RMS     {spectrum:8.4}");
    println!("  ride RMS only (adaptive quadrature)    {rms_only:8.4}");
    println!("  rideVsSpeed, 30 speeds                 {sweep:8.4}");
    println!("  rideMap, 40 × 40                       {map:8.4}");
    println!("growth (median ms)");
    for n in [250, 500, 1000, 2000, 4000] {
        let f = frequencies(n);
        let t = median_ms(30, || {
            frequency_response(&sys, &f, &wheels).unwrap();
        });
        println!("  FRF {n:5} frequencies                  {t:8.4}  ({:.2} µs each)", t * 1e3 / n as f64);
    }
    for d in [2.5, 5.0, 10.0, 20.0, 40.0] {
        let t = median_ms(10, || transient(&sys, d, 1e-3, Method::Exact));
        println!("  transient {:6} steps, exact         {t:8.4}  ({:.3} µs each)", (d / 1e-3) as usize, t * 1e3 / (d / 1e-3));
    }
}
