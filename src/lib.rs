//! # coplan — cooperative trajectory planning for teams of unmanned air vehicles
//!
//! A team must reach defended targets at the same time while staying out of radar threat
//! areas (Eun & Bang, AIAA 2004-6529). Data flows one way:
//! [`scenario`] → candidate paths → [`cost`] → assignment → timing → reports ([`report`]).
//! [`geom`], [`scenario`] and [`error`] are the floor everything stands on.

pub mod assign;
pub mod candidates;
pub(crate) mod convex;
pub mod cost;
pub mod error;
pub mod field;
pub mod flyable;
pub mod gate;
pub mod generator;
pub mod geom;
pub mod json_f64;
pub mod metrics;
pub mod objectives;
pub mod parallel;
pub mod plan;
pub mod progress;
pub mod refine;
pub mod report;
pub mod rng;
pub mod roadmap;
pub mod scenario;
pub mod sim;
pub mod solve_log;
pub mod suite;
pub mod sweep;
pub mod timing;

pub use error::{Error, Issue, Result, Rule};
pub use scenario::Scenario;

/// The names most programs need: `use coplan::prelude::*;`.
///
/// ```
/// use coplan::prelude::*;
/// let s = Scenario::paper()?;
/// let p = plan(&s, Method::Field);
/// assert!(p.ok(), "{}", p.status());
/// let sim = simulate(&s, &p);
/// assert!(sim.status.is_ok(), "{}", sim.status);
/// # Ok::<(), coplan::Error>(())
/// ```
pub mod prelude {
    pub use crate::candidates::{Candidate, Source};
    pub use crate::geom::Point;
    pub use crate::plan::{CandidateSet, Plan, generate_candidates, plan, plan_with};
    pub use crate::report::{write_plan, write_sim};
    pub use crate::scenario::{
        AssignOptions, AssignWeights, Method, Objective, Scenario, ScenarioFile, Target, TargetId,
        Threat, ThreatId, Vehicle, VehicleId,
    };
    pub use crate::sim::{Event, EventKind, SimStatus, Simulation, simulate};
    pub use crate::{Error, Result};
}
