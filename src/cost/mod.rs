//! Path costs (paper Eq. 1–3): length, radar exposure, normalisation over a candidate set,
//! the λ-weighted total, and the arrival-time window.
//!
//! Units: lengths in m, speeds in m/s, times in s. Exposure follows the file contract:
//! Σ_threats power·∫ dt / d⁴ with d in **kilometres** and t in seconds. It is computed from the
//! speed-free *spatial* exposure S = Σ power·∫ ds / d⁴ (s in m, d in km), so a path flown at a
//! constant speed v has exposure S / v.
//!
//! Entry points: [`spatial_exposure`], [`exposure`], [`normalise`], [`weighted_total`],
//! [`TimeWindow`].

mod exposure;

pub use exposure::{
    ExposureRule, Radar, discrete_error_bound, segment_exposure_discrete, segment_exposure_exact,
    spatial_exposure,
};

use crate::geom::Polyline;

/// Time-integrated exposure of `path` flown at constant `speed_mps` (s·km⁻⁴).
pub fn exposure(path: &Polyline, radars: &[Radar], speed_mps: f64, rule: ExposureRule) -> f64 {
    spatial_exposure(path, radars, rule) / speed_mps
}

/// Paper Eq. 2: min–max normalisation over a candidate set, each value mapped to [0, 1].
/// When all values are equal (including a single candidate) every result is 0.
pub fn normalise(values: &[f64]) -> Vec<f64> {
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let span = max - min;
    values
        .iter()
        .map(|v| if span > 0.0 { (v - min) / span } else { 0.0 })
        .collect()
}

/// Paper Eq. 3: λ·Ĵ_len + (1 − λ)·Ĵ_exp, with λ ∈ [0, 1] the weight of length.
pub fn weighted_total(length_hat: f64, exposure_hat: f64, lambda: f64) -> f64 {
    lambda * length_hat + (1.0 - lambda) * exposure_hat
}

/// The interval of arrival times (s after departure) a vehicle can achieve on a path of fixed
/// length by speed alone: [L / v_max, L / v_min].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeWindow {
    /// Earliest arrival, s (flying at v_max).
    pub earliest_s: f64,
    /// Latest arrival, s (flying at v_min).
    pub latest_s: f64,
}

impl TimeWindow {
    /// The window of a path of `length_m` for speeds in [`v_min`, `v_max`] (m/s, 0 < min ≤ max).
    pub fn new(length_m: f64, v_min: f64, v_max: f64) -> Self {
        Self {
            earliest_s: length_m / v_max,
            latest_s: length_m / v_min,
        }
    }

    /// `t_s` lies in the window (inclusive).
    pub fn contains(&self, t_s: f64) -> bool {
        (self.earliest_s..=self.latest_s).contains(&t_s)
    }
}
