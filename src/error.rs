//! Errors: the input or the environment is wrong. A computation that ran and found something
//! (no path, infeasible timing) is a status of that stage, never an [`Error`].

use std::path::PathBuf;

/// Everything that can go wrong before planning starts.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written. The message names the file; the OS's reason is
    /// the error's `source` (printed after it by `{:#}` in anyhow, or walked by the caller).
    #[error("cannot read {path}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the OS said.
        source: std::io::Error,
    },
    /// The text is not a scenario: not UTF-8, not TOML/JSON, a missing or unknown key.
    #[error("{origin}: {message}")]
    Parse {
        /// Where the text came from (file path or `built-in`).
        origin: String,
        /// What is wrong and where.
        message: String,
    },
    /// The scenario parsed but breaks validation rules; every problem is listed.
    #[error("{origin}: invalid scenario ({} problem{}):\n{}", issues.len(),
        if issues.len() == 1 { "" } else { "s" }, list(issues))]
    Invalid {
        /// Where the text came from.
        origin: String,
        /// Every rule broken, in file order.
        issues: Vec<Issue>,
    },
}

/// One broken validation rule: the item, the field, its value, what is wrong, and the fix.
#[derive(Debug, Clone, PartialEq)]
pub struct Issue {
    /// Which rule (for programs and tests).
    pub rule: Rule,
    /// The item, e.g. `vehicle U2` or `area`.
    pub item: String,
    /// The field, e.g. `start_m` or `speed_mps.min`.
    pub field: String,
    /// The offending value as written.
    pub value: String,
    /// What is wrong with it.
    pub problem: String,
    /// What to do about it.
    pub fix: String,
}

impl std::fmt::Display for Issue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: `{}` = {} {}; {}",
            clip(&self.item),
            self.field,
            clip(&self.value),
            self.problem,
            self.fix
        )
    }
}

/// The validation rules of the file contract (docs/scenario-format.md lists them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// A number is NaN or infinite.
    NonFinite,
    /// `area.min_m` is not below `area.max_m` on both axes.
    AreaOrder,
    /// The area is larger than coplan's coordinate range.
    AreaTooLarge,
    /// No `[[vehicle]]`.
    NoVehicle,
    /// No `[[target]]`.
    NoTarget,
    /// An id is empty or used twice.
    DuplicateId,
    /// A radius or range is zero or negative.
    NonPositive,
    /// `danger_radius_m < critical_radius_m`.
    DangerBelowCritical,
    /// `speed_mps.min > speed_mps.max` or `speed_mps.min <= 0`.
    SpeedRange,
    /// A point lies outside the area.
    OutsideArea,
    /// A start or target lies inside a critical area.
    InsideCritical,
    /// A start or target lies inside an obstacle.
    InsideObstacle,
    /// An obstacle polygon is degenerate or self-intersecting.
    BadPolygon,
    /// A value is outside its allowed interval (λ, team sizes, priority, times, k).
    OutOfRange,
    /// The diffusion grid would not fit in memory.
    GridTooLarge,
    /// The work would exceed a `[limits]` budget.
    TooMuchWork,
    /// A name or id is too long or holds control characters.
    BadText,
    /// A start or target lies closer to the area's edge than one grid cell.
    OnEdge,
    /// A start lies inside a target's detection circle.
    InsideDetection,
    /// An array stands where the format wants a table (`{ min = …, max = … }`).
    NotATable,
    /// A key the format does not define (a typo, or an option of another version).
    UnknownKey,
    /// The option names a part this build leaves out (a cargo feature not enabled).
    NotBuilt,
}

/// At most 80 characters of a value echoed from the input (an id of 100 000 characters must
/// not flood the terminal).
fn clip(s: &str) -> std::borrow::Cow<'_, str> {
    if s.chars().count() <= 80 {
        s.into()
    } else {
        format!(
            "{}… ({} characters)",
            s.chars().take(60).collect::<String>(),
            s.chars().count()
        )
        .into()
    }
}

fn list(issues: &[Issue]) -> String {
    issues
        .iter()
        .map(|i| format!("  - {i}"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Result with coplan's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
