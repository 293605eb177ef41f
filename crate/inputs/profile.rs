//! A measured road profile as a road input: elevations at increasing distances, linear between
//! them, read by the wheels as they pass. It stands behind the same road signal as a generated
//! ISO 8608 track ([`Track`]), so the transient integrators read both alike: at the sample times
//! (and RK4's midpoints), held linear between samples by the exact method.

use super::road::RoadProfile;
use crate::error::ModelError;

/// Most points of one profile.
pub const MAX_PROFILE_POINTS: usize = 1_000_000;
/// Largest elevation accepted, m (profiles may carry a surveyed level, not only the roughness).
pub const MAX_ELEVATION: f64 = 1.0e4;
/// Largest distance accepted, m.
pub const MAX_DISTANCE: f64 = 1.0e7;

/// What a road signal reads: the elevation along one track.
#[derive(Debug, Clone, PartialEq)]
pub enum Track {
    /// A generated ISO 8608 track, a sum of sinusoids.
    Random(RoadProfile),
    /// A measured profile, linear between its points.
    Measured(MeasuredProfile),
}

impl Track {
    /// Elevation at distance x, m.
    pub fn height(&self, x: f64) -> f64 {
        match self {
            Track::Random(p) => p.height(x),
            Track::Measured(p) => p.height(x),
        }
    }

    /// Elevations at x0, x0 + dx, …, `count` of them.
    pub fn heights(&self, x0: f64, dx: f64, count: usize) -> Vec<f64> {
        match self {
            Track::Random(p) => p.heights(x0, dx, count),
            Track::Measured(p) => p.heights(x0, dx, count),
        }
    }
}

/// One track of a measured profile: distances from its first point (m, strictly increasing, the
/// first 0) and elevations (m). Before the first point the road is level at the first elevation,
/// after the last at the last one.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    distance: Vec<f64>,
    elevation: Vec<f64>,
}

/// `prefix.key`, or `key` without a prefix.
fn path(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// Checks a profile's distances (at least two, at most [`MAX_PROFILE_POINTS`], finite, strictly
/// increasing) and each track's elevations (finite, one per distance), naming the first bad
/// entry by its index under `prefix` (`road.distance[17]`, `left[3]`).
pub fn validate(prefix: &str, distance: &[f64], tracks: &[(&str, &[f64])]) -> Result<(), ModelError> {
    let field = path(prefix, "distance");
    if distance.len() < 2 || distance.len() > MAX_PROFILE_POINTS {
        return Err(ModelError::option(field, format!("{} values", distance.len()), format!("2 to {MAX_PROFILE_POINTS} distances, m")));
    }
    for (i, &d) in distance.iter().enumerate() {
        if !(d.is_finite() && d.abs() <= MAX_DISTANCE) {
            return Err(ModelError::option(format!("{field}[{i}]"), d, "a finite distance, |x| ≤ 1e7 m").with_range(-MAX_DISTANCE, MAX_DISTANCE, "m"));
        }
        if i > 0 && d <= distance[i - 1] {
            return Err(ModelError::option(format!("{field}[{i}]"), d, format!("a distance greater than the one before ({} m): distances increase", crate::numfmt::number(distance[i - 1]))));
        }
    }
    for (name, values) in tracks {
        let field = path(prefix, name);
        for (i, &y) in values.iter().enumerate() {
            if !(y.is_finite() && y.abs() <= MAX_ELEVATION) {
                return Err(ModelError::option(format!("{field}[{i}]"), y, "a finite elevation, |z| ≤ 1e4 m").with_range(-MAX_ELEVATION, MAX_ELEVATION, "m"));
            }
        }
        // The first index without a partner names the mismatch.
        if values.len() < distance.len() {
            return Err(ModelError::option(format!("{field}[{}]", values.len()), "missing", format!("an elevation for each of the {} distances", distance.len())));
        }
        if values.len() > distance.len() {
            return Err(ModelError::option(format!("{field}[{}]", distance.len()), values[distance.len()], format!("no more elevations than the {} distances", distance.len())));
        }
    }
    Ok(())
}

impl MeasuredProfile {
    /// A track from distances and elevations already checked by [`validate`]; distances are kept
    /// from the first point on.
    pub fn new(distance: &[f64], elevation: &[f64]) -> MeasuredProfile {
        let first = distance.first().copied().unwrap_or(0.0);
        MeasuredProfile { distance: distance.iter().map(|d| d - first).collect(), elevation: elevation.to_vec() }
    }

    /// From its first point to its last, m.
    pub fn length(&self) -> f64 {
        self.distance.last().copied().unwrap_or(0.0)
    }

    /// The segment [d_i, d_(i+1)] that holds x (the first or last one outside the profile).
    fn segment(&self, x: f64) -> usize {
        let n = self.distance.len();
        self.distance.partition_point(|&d| d <= x).clamp(1, n.max(2) - 1) - 1
    }

    /// Elevation at distance x from the first point, linear between points, m.
    pub fn height(&self, x: f64) -> f64 {
        let n = self.distance.len();
        if n == 0 {
            return 0.0;
        }
        if !(x > 0.0) || n == 1 {
            return self.elevation[0];
        }
        if x >= self.distance[n - 1] {
            return self.elevation[n - 1];
        }
        self.interpolate(self.segment(x), x)
    }

    fn interpolate(&self, i: usize, x: f64) -> f64 {
        let (d0, d1) = (self.distance[i], self.distance[i + 1]);
        let (z0, z1) = (self.elevation[i], self.elevation[i + 1]);
        z0 + (z1 - z0) * ((x - d0) / (d1 - d0))
    }

    /// Elevations at x0, x0 + dx, … (`count` of them, dx ≥ 0), walking the segments once.
    pub fn heights(&self, x0: f64, dx: f64, count: usize) -> Vec<f64> {
        let n = self.distance.len();
        if n < 2 {
            return vec![self.elevation.first().copied().unwrap_or(0.0); count];
        }
        let mut out = Vec::with_capacity(count);
        let mut i = self.segment(x0);
        for j in 0..count {
            let x = x0 + dx * j as f64;
            if !(x > 0.0) {
                out.push(self.elevation[0]);
            } else if x >= self.distance[n - 1] {
                out.push(self.elevation[n - 1]);
            } else {
                while i + 2 < n && self.distance[i + 1] <= x {
                    i += 1;
                }
                out.push(self.interpolate(i, x));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile() -> MeasuredProfile {
        MeasuredProfile::new(&[10.0, 10.5, 12.0, 13.0], &[0.0, 0.01, -0.02, 0.0])
    }

    #[test]
    fn elevations_are_linear_between_points_and_level_outside() {
        let p = profile();
        assert_eq!(p.length(), 3.0);
        assert_eq!(p.height(-1.0), 0.0);
        assert_eq!(p.height(0.5), 0.01);
        assert!((p.height(0.25) - 0.005).abs() < 1e-15);
        assert!((p.height(1.25) - (0.01 - 0.015)).abs() < 1e-15);
        assert_eq!(p.height(7.0), 0.0);
        // The walk over the segments gives what the search gives, inside and outside.
        let walked = p.heights(-0.3, 0.07, 60);
        for (j, z) in walked.iter().enumerate() {
            assert_eq!(*z, p.height(-0.3 + 0.07 * j as f64), "sample {j}");
        }
    }

    #[test]
    fn bad_profiles_are_refused_at_their_index() {
        let d = [0.0, 1.0, 2.0, 2.0];
        let e = validate("road", &d, &[("left", &[0.0; 4])]).unwrap_err();
        assert_eq!(e.parts().field, "road.distance[3]");
        let e = validate("", &[0.0, 1.0, f64::NAN], &[]).unwrap_err();
        assert_eq!(e.parts().field, "distance[2]");
        let e = validate("road", &[0.0, 1.0, 2.0], &[("left", &[0.0, 0.0, 0.0]), ("right", &[0.0, f64::INFINITY, 0.0])]).unwrap_err();
        assert_eq!(e.parts().field, "road.right[1]");
        let e = validate("", &[0.0, 1.0, 2.0], &[("left", &[0.0, 0.0])]).unwrap_err();
        assert_eq!((e.parts().field, e.parts().value), ("left[2]", "missing"));
        let e = validate("", &[0.0, 1.0], &[("left", &[0.0, 0.0, 0.5])]).unwrap_err();
        assert_eq!(e.parts().field, "left[2]");
        assert_eq!(validate("", &[0.0], &[]).unwrap_err().parts().field, "distance");
        assert!(validate("road", &[0.0, 0.5, 3.0], &[("left", &[0.0, 0.1, 0.2])]).is_ok());
    }
}
