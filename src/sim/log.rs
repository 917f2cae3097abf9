//! What a simulated flight leaves behind: the event log, the replanners named in it, the
//! teams with their final TOT*, and the verdict.

use super::{Flight, Phase, Sim};
use crate::gate::{Hazards, check_route};
use crate::geom::Polyline;
use crate::scenario::{Method, TargetIx, ThreatIx, VehicleIx};
use std::time::Instant;

/// One line of the event log.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Event {
    /// When, s.
    pub t_s: f64,
    /// What happened.
    pub kind: EventKind,
}

/// What happened.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum EventKind {
    /// A vehicle sensed a pop-up threat at `range_m` from its centre.
    PopupDetected {
        /// Vehicle index.
        vehicle: VehicleIx,
        /// Threat index.
        threat: ThreatIx,
        /// Distance to the threat's centre, m.
        range_m: f64,
    },
    /// The `paper` pop-up model's estimate, after `[sim] estimate_s` of observation: the radii
    /// the team plans with from now on.
    PopupEstimated {
        /// Threat index.
        threat: ThreatIx,
        /// Received-power samples the estimate used.
        samples: usize,
        /// Estimated critical radius, m.
        critical_radius_m: f64,
        /// Danger radius: the distance at detection, m (at least the critical radius).
        danger_radius_m: f64,
    },
    /// The danger check after a detection: the vehicles whose remaining path enters the new
    /// threat's danger area (empty: none, followed by `no_replan_needed`).
    DangerCheck {
        /// Threat index.
        threat: ThreatIx,
        /// Vehicles to replan.
        vehicles: Vec<VehicleIx>,
    },
    /// No current path enters the new threat's danger area.
    NoReplanNeeded {
        /// Threat index.
        threat: ThreatIx,
    },
    /// New paths for these vehicles, and the teams re-timed.
    Replanned {
        /// Vehicle indices.
        vehicles: Vec<VehicleIx>,
        /// How, one entry per method used (in the order of their names).
        strategy: Strategies,
        /// Wall time of the replanning, ms (not deterministic).
        wall_ms: f64,
        /// TOT* of each affected team after re-timing, (target, s).
        tot_s: Vec<(TargetIx, f64)>,
    },
    /// Inside the detection circle.
    Arrived {
        /// Vehicle index.
        vehicle: VehicleIx,
        /// Target index.
        target: TargetIx,
    },
    /// Sent home.
    Returned {
        /// Vehicle index.
        vehicle: VehicleIx,
        /// Why.
        reason: String,
    },
    /// A configured drop-out.
    DroppedOut {
        /// Vehicle index.
        vehicle: VehicleIx,
    },
}

impl EventKind {
    /// The contract's name of the kind.
    pub fn name(&self) -> &'static str {
        match self {
            Self::PopupDetected { .. } => "popup_detected",
            Self::PopupEstimated { .. } => "popup_estimated",
            Self::DangerCheck { .. } => "danger_check",
            Self::NoReplanNeeded { .. } => "no_replan_needed",
            Self::Replanned { .. } => "replanned",
            Self::Arrived { .. } => "arrived",
            Self::Returned { .. } => "returned",
            Self::DroppedOut { .. } => "dropped_out",
        }
    }
}

/// One way of giving vehicles new paths or times in flight.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Replanner {
    /// The chain of masses around the pop-up.
    ChainOfMasses,
    /// The scanning route (paper Fig. 10).
    Scanning,
    /// The field re-diffused with the pop-up.
    Rediffusion,
    /// The roadmap rebuilt with the pop-up.
    Voronoi,
    /// A new assignment of the vehicles still flying (after a drop-out).
    Reassignment,
    /// New times only, same paths (after a drop-out the team survives).
    Retime,
}

impl Replanner {
    /// The contract's name, e.g. `chain_of_masses`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::ChainOfMasses => "chain_of_masses",
            Self::Scanning => "scanning",
            Self::Rediffusion => "rediffusion",
            Self::Voronoi => "voronoi",
            Self::Reassignment => "reassignment",
            Self::Retime => "retime",
        }
    }
}

/// The methods of one replanning, each once, in the order of their names; shown joined by
/// "+" (the contract's `strategy`, e.g. `chain_of_masses+scanning`).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Strategies(Vec<Replanner>);

impl Strategies {
    /// The methods used, each once, sorted by name.
    pub fn new(mut used: Vec<Replanner>) -> Self {
        used.sort_unstable_by_key(|r| r.as_str());
        used.dedup();
        Self(used)
    }

    /// The methods, sorted by name.
    pub fn used(&self) -> &[Replanner] {
        &self.0
    }
}

impl std::fmt::Display for Strategies {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.0.iter().map(|r| r.as_str()).collect();
        f.pad(&names.join("+"))
    }
}

/// A team as the simulation keeps it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SimTeam {
    /// Target index.
    pub target: TargetIx,
    /// Current TOT*, s.
    pub tot_s: f64,
    /// Vehicle indices (members that dropped out or returned stay listed).
    pub members: Vec<VehicleIx>,
}

/// How the simulated mission ended.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum SimStatus {
    /// Every team arrived together, every track clear.
    Ok,
    /// Not flown at all; why, with the fix.
    NotFlown(String),
    /// Flown, with these problems (a team that did not arrive together, a breach, ...).
    Problems(Vec<String>),
}

impl SimStatus {
    /// The mission went as planned.
    pub fn is_ok(&self) -> bool {
        *self == Self::Ok
    }
}

impl std::fmt::Display for SimStatus {
    /// The contract's `status` string: `ok`, or the reasons joined by "; ".
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Ok => f.write_str("ok"),
            Self::NotFlown(why) => f.write_str(why),
            Self::Problems(all) => f.write_str(&all.join("; ")),
        }
    }
}

/// The whole simulated mission.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Simulation {
    /// Method of the plan flown.
    pub method: Method,
    /// How it ended.
    pub status: SimStatus,
    /// Sample spacing, s.
    pub dt_s: f64,
    /// One flight per vehicle (scenario order).
    pub flights: Vec<Flight>,
    /// The event log in time order.
    pub events: Vec<Event>,
    /// Teams with their final TOT*.
    pub teams: Vec<SimTeam>,
    /// Smallest distance of any vehicle from each threat's critical circle, m (negative would
    /// be a breach), by threat index; pop-ups included from the start.
    pub min_clearance_m: Vec<f64>,
    /// Wall time of the whole simulation, ms.
    pub wall_ms: f64,
    /// Every optimiser call of the flight's replanning, aggregated per event
    /// ([`crate::solve_log`]).
    pub solver_log: Vec<crate::solve_log::SolveRecord>,
}

impl Sim<'_> {
    pub(super) fn push_replanned(
        &mut self,
        vehicles: Vec<VehicleIx>,
        strategy: Strategies,
        t0: Instant,
        tot_s: Vec<(TargetIx, f64)>,
    ) {
        self.events.push(Event {
            t_s: self.t,
            kind: EventKind::Replanned {
                vehicles,
                strategy,
                wall_ms: t0.elapsed().as_secs_f64() * 1e3,
                tot_s,
            },
        });
    }

    /// The vehicle that first detected pop-up `k` and its range, when that range lay inside
    /// the pop-up's critical radius (it appeared on the vehicle, or its critical radius
    /// exceeds the sensor range).
    fn seen_from_inside(&self, k: ThreatIx) -> Option<(VehicleIx, f64)> {
        let first = self.first_detection(k)?;
        (first.1 < self.scenario.threats()[k].critical_radius_m).then_some(first)
    }

    /// The first detection of pop-up `k`: the vehicle and its range, m.
    fn first_detection(&self, k: ThreatIx) -> Option<(VehicleIx, f64)> {
        self.events.iter().find_map(|e| match e.kind {
            EventKind::PopupDetected {
                vehicle,
                threat,
                range_m,
            } if threat == k => Some((vehicle, range_m)),
            _ => None,
        })
    }

    /// A vehicle whose track was inside the critical area of pop-up `k` after it appeared and
    /// by the time any vehicle first detected it, and that time, s: no one knew of the area
    /// before it was in it [mixed-4474: P43 appeared 4.5 m ahead of U3, whose 1001 m sensor
    /// range could not see its 1283 m critical circle; U12 detected it half a second later].
    fn entered_before_detection(&self, k: ThreatIx) -> Option<(VehicleIx, f64)> {
        let threat = &self.scenario.threats()[k];
        let detected_s = self.events.iter().find_map(|e| match e.kind {
            EventKind::PopupDetected { threat, .. } if threat == k => Some(e.t_s),
            _ => None,
        })?;
        let inside = |f: &&Flight| {
            f.t_s.iter().zip(&f.xy_m).any(|(&t, p)| {
                (threat.appears_s..=detected_s).contains(&t)
                    && p.distance(threat.center_m) < threat.critical_radius_m
            })
        };
        let f = self.flights.iter().find(inside)?;
        Some((f.vehicle, detected_s))
    }

    /// The vehicle whose track entered the critical area of pop-up `k` (after it appeared)
    /// when no vehicle ever detected it: a critical radius wider than the sensor range lets a
    /// vehicle in unwarned (cluttered-3390: 1381 m against 1059 m).
    /// A known threat is never one of these: it was on the map from the start [mixed-3424:
    /// a breach of a known disc was explained as unavoidable].
    fn entered_unseen(&self, k: ThreatIx) -> Option<VehicleIx> {
        let threat = &self.scenario.threats()[k];
        if threat.known {
            return None;
        }
        let detected = self.first_detection(k).is_some();
        let inside = |f: &&Flight| {
            f.t_s.iter().zip(&f.xy_m).any(|(&t, p)| {
                t >= threat.appears_s && p.distance(threat.center_m) < threat.critical_radius_m
            })
        };
        (!detected)
            .then(|| self.flights.iter().find(inside).map(|f| f.vehicle))
            .flatten()
    }

    /// Why vehicle `v` has not arrived, in words: the reason it was sent home, else that it
    /// was still flying when the simulation stopped.
    fn missing_reason(&self, v: VehicleIx) -> String {
        let id = &self.vehicle(v).id;
        let reason = self.events.iter().rev().find_map(|e| match &e.kind {
            EventKind::Returned { vehicle, reason } if *vehicle == v => Some(reason.clone()),
            _ => None,
        });
        match (self.flights[v].phase, reason) {
            (Phase::DroppedOut, _) => format!("{id} dropped out"),
            (_, Some(r)) => format!("{id} returned: {r}"),
            _ => format!("{id} still flying at {:.1} s", self.t),
        }
    }

    pub(super) fn finish(self) -> Simulation {
        let mut problems = Vec::new();
        for t in &self.teams {
            let arrivals: Vec<f64> = t
                .members
                .iter()
                .filter_map(|&m| self.flights[m].arrival_s)
                .collect();
            let id = &self.scenario.targets()[t.target].id;
            let flying = t
                .members
                .iter()
                .filter(|&&m| self.flights[m].phase != Phase::DroppedOut)
                .count();
            if arrivals.len() < flying || arrivals.is_empty() {
                let why: Vec<String> = t
                    .members
                    .iter()
                    .filter(|&&m| self.flights[m].arrival_s.is_none())
                    .map(|&m| self.missing_reason(m))
                    .collect();
                problems.push(format!(
                    "{id}: not every member arrived ({})",
                    why.join(", ")
                ));
            } else {
                let spread = arrivals.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
                    - arrivals.iter().fold(f64::INFINITY, |a, &b| a.min(b));
                // The arrival farthest from TOT*: a team of one, or a team re-timed without
                // success, may arrive together but not when it was timed to.
                let off = arrivals
                    .iter()
                    .map(|a| a - t.tot_s)
                    .fold(0.0_f64, |m, d| if d.abs() > m.abs() { d } else { m });
                if spread > 1.0 {
                    problems.push(format!("{id}: arrivals spread over {spread:.2} s"));
                } else if off.abs() > 1.0 {
                    problems.push(format!(
                        "{id}: arrived {:.2} s {} TOT* {:.1} s",
                        off.abs(),
                        if off > 0.0 { "after" } else { "before" },
                        t.tot_s
                    ));
                }
            }
        }
        // The gate on every flown track: out of every known critical area and obstacle (pop-ups
        // count from their appearance, through the clearances below). The area is the planned
        // paths' bound; a track may leave it by its tracking error where a path runs along the
        // edge.
        let hazards = Hazards::flown(self.scenario);
        for f in &self.flights {
            let track = Polyline::new(f.xy_m.clone());
            if let Some(v) = check_route(&hazards, &track).into_iter().find(|v| {
                matches!(
                    v,
                    crate::gate::Violation::CriticalArea { .. }
                        | crate::gate::Violation::Obstacle { .. }
                )
            }) {
                problems.push(format!("track of {}: {v}", self.vehicle(f.vehicle).id));
            }
        }
        if let Some((k, c)) = self
            .min_clearance
            .iter()
            .enumerate()
            .find(|(_, c)| **c < 0.0)
        {
            let threat = &self.scenario.threats()[k];
            problems.push(format!(
                "breach of the critical area of {} by {:.1} m{}",
                threat.id,
                -c,
                self.seen_from_inside(ThreatIx(k))
                    .map(|(v, range_m)| format!(
                        " ({} appeared {range_m:.0} m from {}, inside its {:.0} m critical \
                         radius: no path could have avoided it)",
                        threat.id,
                        self.vehicle(v).id,
                        threat.critical_radius_m
                    ))
                    .or_else(
                        || self.entered_before_detection(ThreatIx(k)).map(|(v, t_s)| {
                            format!(
                                " ({} was first detected at {t_s:.1} s, when {} was already inside \
                             its {:.0} m critical radius: no path could have avoided it)",
                                threat.id,
                                self.vehicle(v).id,
                                threat.critical_radius_m
                            )
                        })
                    )
                    .or_else(|| self.entered_unseen(ThreatIx(k)).map(|v| format!(
                        " ({} was never detected: {} entered its {:.0} m critical radius \
                         without coming within its {:.0} m sensor range: no path could have \
                         avoided it)",
                        threat.id,
                        self.vehicle(v).id,
                        threat.critical_radius_m,
                        self.vehicle(v).sensor_range_m
                    )))
                    .unwrap_or_default()
            ));
        }
        Simulation {
            method: self.plan.method,
            status: if problems.is_empty() {
                SimStatus::Ok
            } else {
                SimStatus::Problems(problems)
            },
            dt_s: self.scenario.file().sim.dt_s,
            flights: self.flights,
            events: self.events,
            teams: self.teams,
            min_clearance_m: self.min_clearance,
            wall_ms: 0.0,
            solver_log: Vec::new(),
        }
    }
}
