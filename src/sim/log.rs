//! What a simulated flight leaves behind: the event log, the replanners named in it, the
//! teams with their final TOT*, and the verdict.

use super::Flight;
use crate::scenario::{Method, TargetIx, ThreatIx, VehicleIx};

/// One line of the event log.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// When, s.
    pub t_s: f64,
    /// What happened.
    pub kind: EventKind,
}

/// What happened.
#[derive(Debug, Clone, PartialEq)]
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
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
#[derive(Debug, Clone, PartialEq, Eq)]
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
#[derive(Debug, Clone, PartialEq)]
pub struct SimTeam {
    /// Target index.
    pub target: TargetIx,
    /// Current TOT*, s.
    pub tot_s: f64,
    /// Vehicle indices (members that dropped out or returned stay listed).
    pub members: Vec<VehicleIx>,
}

/// How the simulated mission ended.
#[derive(Debug, Clone, PartialEq)]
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
#[derive(Debug, Clone)]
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
}
