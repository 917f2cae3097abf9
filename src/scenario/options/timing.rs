//! Options of the simultaneous-arrival stage, `[planner.timing]`.

use crate::error::Issue;
use crate::error::Rule;
use crate::scenario::checks::Checks;
use serde::{Deserialize, Serialize};

/// What a team's time over target minimises (`[planner.timing] criterion`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TotCriterion {
    /// Σ of the members' coordination functions (default).
    #[default]
    Sum,
    /// The largest member cost.
    Max,
    /// The earliest time every member can make.
    Earliest,
}

/// How a path too short for TOT* at the slowest speed is lengthened
/// (`[planner.timing] stretch`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StretchMethod {
    /// Sequence of convex programs in clarabel, loiter orbits when that fails (default).
    #[default]
    Convex,
    /// Loiter orbits only.
    Loiter,
    /// Never: a team whose windows do not meet gets a status.
    None,
}

impl StretchMethod {
    /// The name in the file: `convex`, `loiter`, `none`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Convex => "convex",
            Self::Loiter => "loiter",
            Self::None => "none",
        }
    }
}

/// Options of the simultaneous-arrival stage, `[planner.timing]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TimingOptions {
    /// What TOT* minimises. Default `sum`.
    pub criterion: TotCriterion,
    /// Smallest angle between two members' entry points on the detection circle, degrees
    /// (≥ 0). Default 20: about 1 km apart on the paper's 3 km circle.
    pub entry_separation_deg: f64,
    /// A member whose entry point moves leaves its path this far outside the detection
    /// circle and flies straight to the new point, m (> 0). Default 3000.
    pub approach_m: f64,
    /// How paths are lengthened. Default `convex`.
    pub stretch: StretchMethod,
    /// Segments of a stretched path. Default 50.
    pub stretch_segments: u32,
    /// Time each member on the candidate the assignment chose, instead of re-picking among
    /// the member's candidates at TOT* (the paper's coordination functions minimise over
    /// them). Default false. With true, what is flown is what the assignment objective
    /// chose, so the objective can be measured alone; a team that cannot be timed on the
    /// kept candidates falls back to re-picking, and the report says why.
    pub keep_assigned_paths: bool,
}

impl Default for TimingOptions {
    fn default() -> Self {
        Self {
            criterion: TotCriterion::Sum,
            entry_separation_deg: 20.0,
            approach_m: 3000.0,
            stretch: StretchMethod::Convex,
            stretch_segments: 50,
            keep_assigned_paths: false,
        }
    }
}

impl TimingOptions {
    /// Every broken rule of `[planner.timing]`.
    pub fn validate(&self) -> Vec<Issue> {
        let item = "planner.timing";
        let mut c = Checks::default();
        c.range(
            (0.0..180.0).contains(&self.entry_separation_deg),
            item,
            "entry_separation_deg",
            self.entry_separation_deg,
            "is outside [0, 180)",
            "give the smallest angle between entry points in degrees, e.g. 20",
        );
        c.range(
            self.approach_m > 0.0,
            item,
            "approach_m",
            self.approach_m,
            "must be positive",
            "give the distance outside the detection circle where a member turns to its entry point, m",
        );
        if !(4..=2000).contains(&self.stretch_segments) {
            c.push(
                Rule::OutOfRange,
                item,
                "stretch_segments",
                self.stretch_segments.to_string(),
                "is outside 4..=2000",
                "give the number of segments of a stretched path, e.g. 50",
            );
        }
        c.in_ranges(item, &[("approach_m", self.approach_m, 0.0, 1e6)]);
        c.issues
    }
}
