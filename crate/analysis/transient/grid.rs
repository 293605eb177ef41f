//! The road inputs at the sample times (and RK4's midpoints) for every wheel, with one evaluation
//! of a random-road track shared by the wheels that run over it.

use crate::inputs::profile::Track;
use crate::inputs::signals::{Signal, WheelSignals};
use crate::model::INPUTS;
use std::sync::Arc;

/// The inputs on the half-step grid t = j·h/2, j = 0..2N, for every wheel. RK4 reads the
/// midpoints (odd j); the exact method reads only the sample times (even j), so with
/// `midpoints` false the odd entries are left at zero and cost nothing.
pub(super) fn input_grid(wheels: &WheelSignals, h: f64, steps: usize, midpoints: bool) -> Vec<[f64; INPUTS]> {
    let count = 2 * steps + 1;
    let stride = if midpoints { 1 } else { 2 };
    let samples = (count - 1) / stride + 1;
    let mut grid = vec![[0.0; INPUTS]; count];
    // Road distance between two entries read, for a wheel moving at `speed`.
    let spacing = |speed: f64| speed * h / 2.0 * stride as f64;
    let tracks = shared_tracks(wheels, spacing, samples);
    for (r, list) in wheels.0.iter().enumerate() {
        for s in list {
            match s {
                Signal::Road { profile, speed, offset } => {
                    let dx = spacing(*speed);
                    let shared = tracks.iter().find_map(|t| t.slice(profile, dx, -offset, samples));
                    let own;
                    let heights = match shared {
                        Some(heights) => heights,
                        None => {
                            own = profile.heights(-offset, dx, samples);
                            &own[..]
                        }
                    };
                    for (j, z) in heights.iter().enumerate() {
                        grid[j * stride][r] += z;
                    }
                }
                Signal::Impulse { .. } => {}
                other => {
                    for (j, row) in grid.iter_mut().enumerate().step_by(stride) {
                        row[r] += other.value(j as f64 * h / 2.0);
                    }
                }
            }
        }
    }
    grid
}

/// One road profile sampled once for every wheel that runs over it at the same spacing.
struct SharedTrack {
    profile: Arc<Track>,
    dx: f64,
    start: f64,
    heights: Vec<f64>,
}

impl SharedTrack {
    /// The `samples` heights from x0 on, if this track holds them.
    fn slice(&self, profile: &Arc<Track>, dx: f64, x0: f64, samples: usize) -> Option<&[f64]> {
        if !Arc::ptr_eq(&self.profile, profile) || self.dx != dx {
            return None;
        }
        let lead = whole_samples(x0 - self.start, dx)?;
        self.heights.get(lead..lead + samples)
    }
}

/// `distance / dx` if it is a whole number of samples (to rounding), else None.
fn whole_samples(distance: f64, dx: f64) -> Option<usize> {
    let n = distance / dx;
    let whole = n.round();
    ((0.0..=1e7).contains(&whole) && (n - whole).abs() <= 1e-9 * whole.max(1.0)).then_some(whole as usize)
}

/// The front and rear wheels of a track meet the same profile a wheelbase apart. When that delay
/// is a whole number of samples, the profile is evaluated once, from the earliest point any wheel
/// needs, and each wheel reads its stretch of it (the heights are a sum of 200 sinusoids per
/// sample, the costly part of a random-road run).
fn shared_tracks(wheels: &WheelSignals, dx_of: impl Fn(f64) -> f64, samples: usize) -> Vec<SharedTrack> {
    let mut groups: Vec<(&Arc<Track>, f64, Vec<f64>)> = Vec::new();
    for s in wheels.0.iter().flatten() {
        if let Signal::Road { profile, speed, offset } = s {
            let dx = dx_of(*speed);
            match groups.iter_mut().find(|(p, d, _)| Arc::ptr_eq(p, profile) && *d == dx) {
                Some((_, _, starts)) => starts.push(-offset),
                None => groups.push((profile, dx, vec![-offset])),
            }
        }
    }
    groups
        .into_iter()
        .filter(|(_, _, starts)| starts.len() > 1)
        .filter_map(|(profile, dx, starts)| {
            let start = starts.iter().copied().fold(f64::INFINITY, f64::min);
            let leads: Option<Vec<usize>> = starts.iter().map(|&x0| whole_samples(x0 - start, dx)).collect();
            let longest = leads?.into_iter().max()? + samples;
            // Only when the wheels' stretches overlap: at a crawl or a tiny step the delay can be
            // many runs long, and one long evaluation would cost more than one per wheel.
            (longest < starts.len() * samples)
                .then(|| SharedTrack { profile: profile.clone(), dx, start, heights: profile.heights(start, dx, longest) })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_road_grid_equals_each_wheels_direct_sum() {
        // The grid shares one evaluation of a track between its front and rear wheels when the
        // wheelbase delay is a whole number of samples (3.5 m at 20 m/s and 1 ms: 175) and not
        // otherwise (21.3 m/s); either way each entry must equal the wheel's own direct sum of
        // cosines, Signal::value.
        let random = |seed| Track::Random(crate::inputs::road::RoadProfile::iso8608(crate::inputs::road::class_gd0('C').unwrap(), seed));
        let right = std::sync::Arc::new(random(3));
        let left = std::sync::Arc::new(random(4));
        // 0.01 m/s: a delay of 350 s, far longer than the run, so nothing is shared.
        for speed in [20.0, 21.3, 0.01] {
            let wheels = crate::inputs::signals::road_profile_wheels(right.clone(), left.clone(), speed, 0.0, 3.5);
            for midpoints in [false, true] {
                let (h, steps) = (1e-3, 1200);
                let grid = input_grid(&wheels, h, steps, midpoints);
                for j in (0..grid.len()).step_by(if midpoints { 7 } else { 14 }) {
                    for r in 0..INPUTS {
                        let direct: f64 = wheels.0[r].iter().map(|s| s.value(j as f64 * h / 2.0)).sum();
                        assert!((grid[j][r] - direct).abs() < 1e-12, "speed {speed}, sample {j}, wheel {r}");
                    }
                }
            }
        }
    }
}
