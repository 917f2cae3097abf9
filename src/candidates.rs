//! The candidate table: every path any generator proposes for a (vehicle, target) pair, with
//! where it came from and its costs (paper Eq. 1–3).

use crate::cost::{self, ExposureRule, Radar, TimeWindow};
use crate::geom::{Point, Polyline};
use crate::scenario::{Target, TargetId, Vehicle, VehicleId};
use serde::{Deserialize, Serialize};

/// Which generator produced a path, and how. Displays as the tag used in files
/// (`field:steady`, `field:repulse`, `field:t5000`, `field:sink:07`, `voronoi:k1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Source {
    /// Streamline of the steady field.
    FieldSteady,
    /// Streamline of the steady field with the repulsive term (Eq. 7).
    FieldRepulse,
    /// Streamline of the unsteady field after this many explicit steps.
    FieldSnapshot(u32),
    /// Streamline of the sink-at-start field leaving along this initial direction.
    FieldSink(u32),
    /// The k-th shortest Voronoi path (1-based).
    Voronoi(u32),
    /// The k-th path offered to a member when the simulation replans in flight (1-based).
    InFlight(u32),
}

impl Source {
    /// Whether the potential field generated it (steady, repulse, snapshot or sink).
    pub fn is_field(&self) -> bool {
        !matches!(self, Self::Voronoi(_) | Self::InFlight(_))
    }
}

impl std::fmt::Display for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::FieldSteady => write!(f, "field:steady"),
            Self::FieldRepulse => write!(f, "field:repulse"),
            Self::FieldSnapshot(step) => write!(f, "field:t{step}"),
            Self::FieldSink(d) => write!(f, "field:sink:{d:02}"),
            Self::Voronoi(k) => write!(f, "voronoi:k{k}"),
            Self::InFlight(k) => write!(f, "in_flight:{k}"),
        }
    }
}

impl std::str::FromStr for Source {
    type Err = String;

    /// The tag of [`Source`]'s `Display` back to the source (`voronoi:k3`, `field:sink:07`).
    fn from_str(tag: &str) -> Result<Self, String> {
        let number = |rest: &str| {
            rest.parse::<u32>()
                .map_err(|_| format!("bad source `{tag}`"))
        };
        match tag {
            "field:steady" => Ok(Self::FieldSteady),
            "field:repulse" => Ok(Self::FieldRepulse),
            _ => {
                if let Some(d) = tag.strip_prefix("field:sink:") {
                    number(d).map(Self::FieldSink)
                } else if let Some(step) = tag.strip_prefix("field:t") {
                    number(step).map(Self::FieldSnapshot)
                } else if let Some(k) = tag.strip_prefix("voronoi:k") {
                    number(k).map(Self::Voronoi)
                } else if let Some(k) = tag.strip_prefix("in_flight:") {
                    number(k).map(Self::InFlight)
                } else {
                    Err(format!("unknown source `{tag}`"))
                }
            }
        }
    }
}

impl<'de> Deserialize<'de> for Source {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        String::deserialize(d)?
            .parse()
            .map_err(serde::de::Error::custom)
    }
}

impl Serialize for Source {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// One candidate path with its costs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Candidate {
    /// The vehicle that would fly it.
    pub vehicle: VehicleId,
    /// The target it leads to.
    pub target: TargetId,
    /// Where it came from.
    pub source: Source,
    /// From the vehicle's start to the target, m.
    #[serde(rename = "path_m")]
    pub path: Polyline,
    /// Length, m.
    pub length_m: f64,
    /// Arc length to the first crossing of the target's detection circle, m (where the
    /// time over target is measured).
    pub length_to_entry_m: f64,
    /// Spatial exposure Σ power·∫ ds/d⁴, m·km⁻⁴ (independent of speed).
    pub spatial_exposure: f64,
    /// Time-integrated exposure at the vehicle's nominal speed (mid-envelope), s·km⁻⁴.
    pub exposure: f64,
    /// λ-weighted normalised cost within its (vehicle, target) set (Eq. 2–3), in [0, 1].
    pub cost: f64,
    /// Arrival window at the detection circle [L_e/v_max, L_e/v_min] (L_e the length to
    /// the entry point), s after departure.
    #[serde(
        serialize_with = "window_pair",
        deserialize_with = "pair_window",
        rename = "tot_window_s"
    )]
    pub window: TimeWindow,
    /// The seed this candidate was refined from and how (None: not refined).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refinement: Option<crate::refine::Refinement>,
}

fn window_pair<S: serde::Serializer>(w: &TimeWindow, s: S) -> Result<S::Ok, S::Error> {
    [w.earliest_s, w.latest_s].serialize(s)
}

fn pair_window<'de, D: serde::Deserializer<'de>>(d: D) -> Result<TimeWindow, D::Error> {
    let [earliest_s, latest_s] = <[f64; 2]>::deserialize(d)?;
    Ok(TimeWindow {
        earliest_s,
        latest_s,
    })
}

impl Candidate {
    /// Costs `path` for `vehicle` (cost is set later by [`normalise_costs`]).
    pub fn new(
        vehicle: &Vehicle,
        target: &Target,
        source: Source,
        path: Polyline,
        radars: &[Radar],
    ) -> Self {
        let spatial_exposure = cost::spatial_exposure(&path, radars, ExposureRule::Exact);
        Self::with_exposure(vehicle, target, source, path, spatial_exposure)
    }

    /// Like [`Candidate::new`], with the spatial exposure (m·km⁻⁴) already known (the roadmap
    /// sums it over its edges).
    pub fn with_exposure(
        vehicle: &Vehicle,
        target: &Target,
        source: Source,
        path: Polyline,
        spatial_exposure: f64,
    ) -> Self {
        let length_m = path.length();
        let length_to_entry_m = path
            .first_entry(&target.detection_circle())
            .map_or(length_m, |(_, flown)| flown);
        let v = vehicle.speed_mps;
        Self {
            vehicle: vehicle.id.clone(),
            target: target.id.clone(),
            source,
            length_m,
            length_to_entry_m,
            spatial_exposure,
            exposure: spatial_exposure / (0.5 * (v.min + v.max)),
            cost: 0.0,
            window: TimeWindow::new(length_to_entry_m, v.min, v.max),
            path,
            refinement: None,
        }
    }
}

/// Sets each candidate's cost to λ·L̂ + (1 − λ)·Ê, normalised over `set` (one pair's
/// candidates).
pub fn normalise_costs(set: &mut [Candidate], lambda: f64) {
    let lengths = cost::normalise(&set.iter().map(|c| c.length_m).collect::<Vec<_>>());
    let exposures = cost::normalise(&set.iter().map(|c| c.exposure).collect::<Vec<_>>());
    for ((c, l), e) in set.iter_mut().zip(lengths).zip(exposures) {
        c.cost = cost::weighted_total(l, e, lambda);
    }
}

/// Number of equal arc-length samples compared by [`near_duplicate`].
const DUPLICATE_SAMPLES: usize = 64;

/// Two paths are near-duplicates when, sampled at equal fractions of their lengths, no pair
/// of samples is farther apart than `tol_m`.
pub fn near_duplicate(a: &Polyline, b: &Polyline, tol_m: f64) -> bool {
    let (sa, sb) = (
        resample(a, DUPLICATE_SAMPLES),
        resample(b, DUPLICATE_SAMPLES),
    );
    sa.iter().zip(&sb).all(|(p, q)| p.distance(*q) <= tol_m)
}

/// `n + 1` points at equal arc-length fractions 0, 1/n, …, 1.
pub fn resample(path: &Polyline, n: usize) -> Vec<Point> {
    let total = path.length();
    let mut out = Vec::with_capacity(n + 1);
    let mut segs = path.segments().peekable();
    let (mut flown, mut current) = (0.0, segs.next());
    for k in 0..=n {
        let want = total * k as f64 / n as f64;
        while let Some((a, b)) = current {
            let len = a.distance(b);
            if flown + len >= want || segs.peek().is_none() {
                let t = if len > 0.0 {
                    ((want - flown) / len).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                out.push(a + (b - a) * t);
                break;
            }
            flown += len;
            current = segs.next();
        }
    }
    out
}
