use crate::geom::{Point, Polyline};

/// Metres per kilometre: exposure measures distance to the radar in km (file contract).
const M_PER_KM: f64 = 1000.0;

/// A radar as exposure sees it: centre (m) and relative power (dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Radar {
    /// Centre, m.
    pub center: Point,
    /// Relative power: scales the exposure.
    pub power: f64,
}

/// How the per-segment integral ∫ ds / d⁴ is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ExposureRule {
    /// The exact closed form (default).
    #[default]
    Exact,
    /// The paper's discrete sum: the composite midpoint rule with this many samples per
    /// segment (3 samples = the points at 1/6, 1/2 and 5/6 of the edge). Its error is bounded
    /// by [`discrete_error_bound`].
    Discrete(u32),
}

/// Spatial exposure of a path, Σ over every radar and every segment of power·∫ ds / d⁴
/// (s in m, d in km; units m·km⁻⁴). Every radar is summed: none overwrites another.
pub fn spatial_exposure(path: &Polyline, radars: &[Radar], rule: ExposureRule) -> f64 {
    let mut total = 0.0;
    for (a, b) in path.segments() {
        for radar in radars {
            let s = match rule {
                ExposureRule::Exact => segment_exposure_exact(a, b, radar.center),
                ExposureRule::Discrete(n) => segment_exposure_discrete(a, b, radar.center, n),
            };
            total += radar.power * s;
        }
    }
    total
}

/// Exact ∫ ds / d⁴ along segment `a`–`b` from a radar at `c` (s in m, d in km).
///
/// With x the coordinate along the segment and h the perpendicular distance,
/// ∫ dx/(x²+h²)² = x/(2h²(x²+h²)) + atan(x/h)/(2h³). That textbook form cancels
/// catastrophically far from the radar, so it is evaluated in angles: with x = h·tan θ the
/// integral is [Δ + cos Σ·sin Δ]/(2h³) (Δ = θ₁ − θ₀, Σ = θ₁ + θ₀), rewritten with the
/// complementary angles φ = atan2(h, x) as [(Δ − sin Δ) + 2 sin²((φ₀+φ₁)/2)·sin Δ]/(2h³),
/// whose terms are all non-negative. Returns +∞ if the segment passes through the centre.
pub fn segment_exposure_exact(a: Point, b: Point, c: Point) -> f64 {
    let len = a.distance(b);
    if len == 0.0 {
        return 0.0;
    }
    let dir = (b - a) * (1.0 / len);
    let mut x0 = (a - c).dot(dir);
    let mut x1 = x0 + len;
    let h = (a - c).cross(dir).abs();
    // Mirror so that the segment leans towards +x: then φ₀ + φ₁ ≤ π and Σ ≥ 0.
    if x0 + x1 < 0.0 {
        (x0, x1) = (-x1, -x0);
    }
    let integral_m3 = if h <= 1e-12 * len.max(x1.abs()) {
        on_line_integral(x0, x1)
    } else {
        let (phi0, phi1) = (h.atan2(x0), h.atan2(x1));
        let delta = phi0 - phi1;
        let half_sum = 0.5 * (phi0 + phi1);
        (delta_minus_sin(delta) + 2.0 * half_sum.sin().powi(2) * delta.sin()) / (2.0 * h.powi(3))
    };
    integral_m3 * M_PER_KM.powi(4)
}

/// ∫ dx / x⁴ from x0 to x1 (0 ≤ x0 < x1 after mirroring, or through the origin → ∞).
fn on_line_integral(x0: f64, x1: f64) -> f64 {
    if x0 <= 0.0 {
        return f64::INFINITY;
    }
    (x0.powi(-3) - x1.powi(-3)) / 3.0
}

/// Δ − sin Δ without cancellation for small Δ (Taylor series; relative error < 1e-16 below 0.1).
fn delta_minus_sin(d: f64) -> f64 {
    if d.abs() < 0.1 {
        let d2 = d * d;
        d * d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0 * (1.0 - d2 / 72.0)))
    } else {
        d - d.sin()
    }
}

/// The paper's discrete sum: composite midpoint rule with `samples` points (at least 1).
pub fn segment_exposure_discrete(a: Point, b: Point, c: Point, samples: u32) -> f64 {
    let n = samples.max(1);
    let step = a.distance(b) / f64::from(n);
    (0..n)
        .map(|i| {
            let t = (f64::from(i) + 0.5) / f64::from(n);
            let d_km = (a + (b - a) * t).distance(c) / M_PER_KM;
            step / d_km.powi(4)
        })
        .sum()
}

/// Bound on |discrete − exact| for one segment and a unit-power radar (m·km⁻⁴).
///
/// The composite midpoint rule on f(x) = (x² + h²)⁻² errs by at most L·(L/n)²/24·max|f''|, and
/// f'' = (20x² − 4h²)/r⁸ gives |f''| ≤ 20/r⁶ ≤ 20/d_min⁶, with d_min the segment's distance
/// to the radar: |E| ≤ 5·L³/(6·n²·d_min⁶), converted to km⁻⁴.
pub fn discrete_error_bound(a: Point, b: Point, c: Point, samples: u32) -> f64 {
    let n = f64::from(samples.max(1));
    let len = a.distance(b);
    let d_min = crate::geom::point_segment_distance(c, a, b);
    5.0 * len.powi(3) / (6.0 * n * n * d_min.powi(6)) * M_PER_KM.powi(4)
}
