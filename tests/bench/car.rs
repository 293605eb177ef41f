//! The native cost of building a car and of what a car computes once for every analysis that
//! names modes: prints medians in µs, asserts nothing. `cargo bench --bench car`.

use fullcar::analysis::control::{lqr, LqrWeights};
use fullcar::analysis::modal::{damped_modes, mode_table, natural_modes};
use fullcar::options::{self, Value};
use fullcar::{Parameters, System};
use std::time::Instant;

fn median_us(runs: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn main() {
    let p = Parameters::default();
    let names = fullcar::model::params::PARAMETER_NAMES;
    let value = Value::Record(names.iter().zip(p.values()).map(|(k, v)| (k.to_string(), Value::Number(v))).collect());
    let sys = System::new(&p).unwrap();
    let seat = System::new(&Parameters { ms: 80.0, ..p }).unwrap();
    let rows = [
        ("parameters from the value tree, validated", median_us(2000, || { std::hint::black_box(options::parameters(&value).unwrap()); })),
        ("assembly (System::new, validates again)", median_us(2000, || drop(System::new(&p).unwrap()))),
        ("a car: parameters + assembly", median_us(2000, || drop(System::new(&options::parameters(&value).unwrap()).unwrap()))),
        ("natural modes", median_us(2000, || drop(natural_modes(&sys).unwrap()))),
        ("damped modes", median_us(2000, || drop(damped_modes(&sys).unwrap()))),
        ("mode table (natural + damped + identity)", median_us(2000, || drop(mode_table(&sys).unwrap()))),
        ("LQR design, paper's car (14 states)", median_us(200, || drop(lqr::design(&sys, &LqrWeights::default()).unwrap()))),
        ("LQR design, car with a seat (16 states)", median_us(200, || drop(lqr::design(&seat, &LqrWeights::default()).unwrap()))),
        ("one Lyapunov solve, 14 states", { let p = lqr::problem(&sys, &LqrWeights::default()).unwrap(); median_us(200, || drop(lqr::lyapunov(&p.a, &p.q).unwrap())) }),
        ("real Schur eigenvalues, 14 states", { let p = lqr::problem(&sys, &LqrWeights::default()).unwrap(); median_us(200, || drop(lqr::eigenvalues(p.a.clone()).unwrap())) }),
    ];
    println!("native (median µs)");
    for (what, us) in rows {
        println!("  {what:45} {us:9.2}");
    }
}
