//! What the team learns of a pop-up threat it detects (`[sim] popup_model`, paper §III.C).
//!
//! With `known` the file's radii are known at once. With `paper` the danger radius is the
//! distance at detection, and the critical radius is estimated from the radar power the
//! vehicles receive while they keep flying for `estimate_s` seconds:
//!
//! - One-way free-space propagation: the power a vehicle receives at distance d from the radar
//!   falls as 1/d². The critical area is where it exceeds the level P_c at which the radar's
//!   weapon can engage (a property of the radar type the vehicles know), so in dB relative to
//!   P_c a sample is p = 20·log10(r_c/d) + ε, ε ~ N(0, σ²) with σ = `power_noise_db`.
//! - Each sample gives y = p + 20·log10 d = 20·log10 r_c + ε. The estimator is their mean,
//!   ȳ (the maximum-likelihood estimate of 20·log10 r_c, unbiased in dB), raised by
//!   [`ESTIMATE_Z`] standard errors σ/√n so it covers the true radius with ≈ 97.7 %
//!   probability: r̂_c = 10^((ȳ + Z·σ/√n)/20). Without noise r̂_c is exact.
//!
//! The simulated samples are deterministic: the noise of sample n by vehicle v of threat k is a
//! hash of (k, v, n) ([`crate::rng`]).

use super::Sim;
use super::{Event, EventKind, Phase};
use crate::rng::{mix2, normal};
use crate::scenario::{PopupModel, Scenario, ThreatIx, VehicleIx};

/// Standard errors the estimate is raised by: a one-sided 97.7 % bound.
pub const ESTIMATE_Z: f64 = 2.0;

/// One received-power sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Distance from the radar, m.
    pub distance_m: f64,
    /// Received power, dB relative to the critical level.
    pub power_db: f64,
}

/// The sample a vehicle at `distance_m` from a radar of critical radius `critical_radius_m`
/// receives with noise `noise_db` (dB, already drawn).
pub fn sample(critical_radius_m: f64, distance_m: f64, noise_db: f64) -> Sample {
    Sample {
        distance_m,
        power_db: 20.0 * (critical_radius_m / distance_m).log10() + noise_db,
    }
}

/// The critical radius estimated from `samples` of noise σ = `noise_db` (module docs), m;
/// `None` without samples.
pub fn estimate_critical_radius(samples: &[Sample], noise_db: f64) -> Option<f64> {
    if samples.is_empty() {
        return None;
    }
    let n = samples.len() as f64;
    let mean_db = samples
        .iter()
        .map(|s| s.power_db + 20.0 * s.distance_m.log10())
        .sum::<f64>()
        / n;
    Some(10f64.powf((mean_db + ESTIMATE_Z * noise_db / n.sqrt()) / 20.0))
}

/// A pop-up being observed before its critical radius is estimated.
#[derive(Debug, Clone)]
pub(super) struct Observation {
    threat: ThreatIx,
    /// Detection time, s.
    since_s: f64,
    /// Distance of the detecting vehicle at detection, m: the danger radius.
    range_m: f64,
    samples: Vec<Sample>,
}

impl Sim<'_> {
    /// Pop-up `k` detected at `range_m`: known at once, or observed first (`paper`).
    pub(super) fn detected_popup(&mut self, k: ThreatIx, range_m: f64) {
        let o = &self.scenario.file().sim;
        match o.popup_model {
            PopupModel::Known => {
                let t = &self.scenario.threats()[k];
                self.learn(k, t.critical_radius_m, t.danger_radius_m);
                self.replan(k);
            }
            PopupModel::Paper => {
                self.observing.push(Observation {
                    threat: k,
                    since_s: self.t,
                    range_m,
                    samples: Vec::new(),
                });
                self.observe();
            }
        }
    }

    /// Every flying vehicle within sensor range of a pop-up under observation takes a sample;
    /// observations `estimate_s` old are concluded.
    pub(super) fn observe(&mut self) {
        let (noise, wait) = {
            let o = &self.scenario.file().sim;
            (o.power_noise_db, o.estimate_s)
        };
        for i in 0..self.observing.len() {
            let k = self.observing[i].threat;
            let truth = &self.scenario.threats()[k];
            for v in VehicleIx::all(self.flights.len()) {
                let d = self.flights[v].pose.at.distance(truth.center_m);
                if self.flights[v].phase != Phase::Flying
                    || d > self.vehicle(v).sensor_range_m
                    || d <= 0.0
                {
                    continue;
                }
                let obs = &mut self.observing[i];
                let hash = mix2(mix2(k.0 as u64, v.0 as u64), obs.samples.len() as u64);
                obs.samples
                    .push(sample(truth.critical_radius_m, d, noise * normal(hash)));
            }
        }
        let (due, wait_more): (Vec<Observation>, Vec<Observation>) = self
            .observing
            .drain(..)
            .partition(|o| self.t - o.since_s >= wait - 1e-9);
        self.observing = wait_more;
        for o in due {
            self.conclude(o, noise);
        }
    }

    /// The estimate of an observation: logged, made known, and the danger check run.
    fn conclude(&mut self, o: Observation, noise_db: f64) {
        // Without a sample (the observers left) the nearest approach so far stands in: the
        // vehicle there received no more than the critical level, or it would have sampled.
        let estimate = estimate_critical_radius(&o.samples, noise_db).unwrap_or(o.range_m);
        let critical = self.swallowing_nothing(o.threat, estimate);
        let danger = o.range_m.max(critical);
        self.events.push(Event {
            t_s: self.t,
            kind: EventKind::PopupEstimated {
                threat: o.threat,
                samples: o.samples.len(),
                critical_radius_m: critical,
                danger_radius_m: danger,
            },
        });
        self.learn(o.threat, critical, danger);
        self.replan(o.threat);
    }

    /// `radius_m` of pop-up `k`, cut to 1 m more than `[planner] clearance_m` short of the
    /// nearest target or vehicle start it would swallow: the planner cannot plan for a target
    /// inside a critical area (the flown tracks are still checked against the true radius).
    fn swallowing_nothing(&self, k: ThreatIx, radius_m: f64) -> f64 {
        let centre = self.scenario.threats()[k].center_m;
        let targets = self.scenario.targets().iter().map(|t| t.position_m);
        let starts = self.scenario.vehicles().iter().map(|v| v.start_m);
        let nearest = targets
            .chain(starts)
            .map(|p| p.distance(centre))
            .fold(f64::INFINITY, f64::min);
        let clearance = self.scenario.file().planner.clearance_m;
        radius_m.min(nearest - clearance - 1.0).max(1.0)
    }

    /// Pop-up `k` becomes known to everyone with these radii (m).
    pub(super) fn learn(&mut self, k: ThreatIx, critical_radius_m: f64, danger_radius_m: f64) {
        let mut file = self.world.file().clone();
        let t = &mut file.threats[k.0];
        t.known = true;
        t.critical_radius_m = critical_radius_m;
        t.danger_radius_m = danger_radius_m.max(critical_radius_m);
        if let Ok(s) = Scenario::new(file, "world") {
            self.world = s;
        }
    }
}
