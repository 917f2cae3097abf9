//! Exposure against an independent fine numerical integration; the discrete rule's bound;
//! every threat summed; normalisation, weighting and time windows against closed forms.

use coplan::cost::{
    ExposureRule, Radar, TimeWindow, discrete_error_bound, exposure, normalise,
    segment_exposure_discrete, segment_exposure_exact, spatial_exposure, weighted_total,
};
use coplan::geom::{Point, Polyline, point_segment_distance};
use proptest::prelude::*;

/// ∫ ds / d_km⁴ along a–b by composite 20-point Gauss–Legendre (independent of the closed
/// form). Panels double in width away from the foot of the perpendicular, so each spans at
/// most its distance from the integrand's peak and the rule converges to ~1e-15.
fn numeric_exposure(a: Point, b: Point, c: Point) -> f64 {
    let len = a.distance(b);
    let dir = (b - a) * (1.0 / len);
    let foot = (c - a).dot(dir);
    let h = (c - a).cross(dir).abs();
    let f = |s: f64| ((a + dir * s).distance(c) / 1000.0).powi(-4);
    let (nodes, weights) = gauss_legendre(20);
    let mut total = 0.0;
    for (lo, hi, sign) in [(foot, len, 1.0), (foot, 0.0, -1.0)] {
        // Integrate from the foot outwards to each end, on graded panels (clipped to [0, len]).
        let mut inner = 0.0;
        let mut width = h / 8.0;
        while inner < (hi - lo) * sign {
            let outer = (inner + width).min((hi - lo) * sign);
            let (p, q) = (
                (lo + sign * inner).clamp(0.0, len),
                (lo + sign * outer).clamp(0.0, len),
            );
            let (mid, half) = (0.5 * (p + q), 0.5 * (q - p).abs());
            total += half
                * nodes
                    .iter()
                    .zip(&weights)
                    .map(|(x, w)| w * f(mid + half * x))
                    .sum::<f64>();
            inner = outer;
            width *= 2.0;
        }
    }
    total
}

/// Nodes and weights of n-point Gauss–Legendre on [−1, 1], by Newton's method on Pₙ.
fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut xs, mut ws) = (Vec::new(), Vec::new());
    for i in 1..=n {
        let mut x = (std::f64::consts::PI * (i as f64 - 0.25) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                (p0, p1) = (p1, ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k);
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        xs.push(x);
        ws.push(2.0 / ((1.0 - x * x) * dp * dp));
    }
    (xs, ws)
}

fn coord() -> impl Strategy<Value = f64> {
    -20_000.0..20_000.0f64
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn closed_form_matches_numerical_integration(ax in coord(), ay in coord(), bx in coord(), by in coord(),
                                                 cx in coord(), cy in coord()) {
        let (a, b, c) = (Point::new(ax, ay), Point::new(bx, by), Point::new(cx, cy));
        prop_assume!(point_segment_distance(c, a, b) > 100.0 && a.distance(b) > 1.0);
        let exact = segment_exposure_exact(a, b, c);
        let numeric = numeric_exposure(a, b, c);
        prop_assert!((exact - numeric).abs() <= 1e-9 * numeric, "exact {exact} numeric {numeric}");
    }

    #[test]
    fn discrete_rule_within_its_bound(ax in coord(), ay in coord(), bx in coord(), by in coord(),
                                      cx in coord(), cy in coord(), n in 1u32..12) {
        let (a, b, c) = (Point::new(ax, ay), Point::new(bx, by), Point::new(cx, cy));
        prop_assume!(point_segment_distance(c, a, b) > 100.0);
        let err = (segment_exposure_discrete(a, b, c, n) - segment_exposure_exact(a, b, c)).abs();
        prop_assert!(err <= discrete_error_bound(a, b, c, n) * (1.0 + 1e-9) + 1e-12);
    }
}

#[test]
fn far_field_has_no_cancellation() {
    // h ≪ x: the integrand is ≈ 1/x⁴, ∫ = (1/x0³ − 1/x1³)/3 (m⁻³) × 10¹² (km⁴ → m⁴).
    let c = Point::new(0.0, 0.0);
    let (a, b) = (Point::new(1e5, 0.5), Point::new(2e5, 0.5));
    let approx = (1e5f64.powi(-3) - 2e5f64.powi(-3)) / 3.0 * 1e12;
    let exact = segment_exposure_exact(a, b, c);
    assert!(
        (exact - approx).abs() < 1e-9 * approx,
        "{exact} vs {approx}"
    );
    // Symmetric case through the foot: ∫_{−L}^{L} dx/(x²+h²)² = [L/(h²(L²+h²)) + atan(L/h)/h³].
    let (h, l) = (2000.0f64, 3000.0f64);
    let closed = (l / (h * h * (l * l + h * h)) + (l / h).atan() / h.powi(3)) * 1e12;
    let got = segment_exposure_exact(Point::new(-l, h), Point::new(l, h), c);
    assert!((got - closed).abs() < 1e-12 * closed);
}

#[test]
fn paper_three_point_rule_is_the_one_sixth_half_five_sixth_sum() {
    let (a, b, c) = (
        Point::new(0.0, 1000.0),
        Point::new(3000.0, 1000.0),
        Point::new(1000.0, 0.0),
    );
    let three: f64 = [1.0 / 6.0, 0.5, 5.0 / 6.0]
        .iter()
        .map(|t| 1000.0 / ((a + (b - a) * *t).distance(c) / 1000.0).powi(4))
        .sum();
    assert!((segment_exposure_discrete(a, b, c, 3) - three).abs() < 1e-12 * three);
}

#[test]
fn every_threat_is_summed() {
    let path = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(10_000.0, 0.0)]);
    let r1 = Radar {
        center: Point::new(3000.0, 2000.0),
        power: 1.0,
    };
    let r2 = Radar {
        center: Point::new(7000.0, -1500.0),
        power: 2.0,
    };
    for rule in [ExposureRule::Exact, ExposureRule::Discrete(3)] {
        let e1 = spatial_exposure(&path, &[r1], rule);
        let e2 = spatial_exposure(&path, &[r2], rule);
        let both = spatial_exposure(&path, &[r1, r2], rule);
        let swapped = spatial_exposure(&path, &[r2, r1], rule);
        assert!(e1 > 0.0 && e2 > 0.0);
        assert!(
            (both - (e1 + e2)).abs() < 1e-12 * both,
            "{rule:?}: {both} vs {e1} + {e2}"
        );
        assert!((swapped - both).abs() < 1e-12 * both);
        // Power scales linearly.
        let r2_unit = Radar { power: 1.0, ..r2 };
        assert!((spatial_exposure(&path, &[r2_unit], rule) * 2.0 - e2).abs() < 1e-12 * e2);
    }
}

#[test]
fn exposure_is_time_integrated() {
    let path = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(5000.0, 0.0)]);
    let r = [Radar {
        center: Point::new(2500.0, 1000.0),
        power: 1.0,
    }];
    let slow = exposure(&path, &r, 50.0, ExposureRule::Exact);
    let fast = exposure(&path, &r, 100.0, ExposureRule::Exact);
    assert!((slow - 2.0 * fast).abs() < 1e-12 * slow);
}

#[test]
fn normalisation_and_weighting() {
    assert_eq!(normalise(&[10.0, 20.0, 15.0]), vec![0.0, 1.0, 0.5]);
    assert_eq!(normalise(&[7.0]), vec![0.0]);
    assert_eq!(normalise(&[3.0, 3.0]), vec![0.0, 0.0]);
    assert_eq!(weighted_total(1.0, 0.0, 0.25), 0.25);
    assert_eq!(weighted_total(0.0, 1.0, 0.25), 0.75);
}

#[test]
fn time_window() {
    let w = TimeWindow::new(12_000.0, 40.0, 60.0);
    assert_eq!((w.earliest_s, w.latest_s), (200.0, 300.0));
    assert!(w.contains(250.0) && !w.contains(199.0) && !w.contains(301.0));
}
