//! What a timed plan does, in physical units, computed the same way for every generator and
//! every assignment objective: lengths (m), exposure (the time integral of Eq. 1 at the flown
//! speed, s·km⁻⁴), flight time to the entry point (s), time over target (s), arrival spread
//! (s), clearance from the known critical areas and obstacles (m) and the turn radius each
//! path needs (m). Normalised costs are not here: they depend on the candidate set they were
//! normalised over, so they cannot be compared across methods or summed across them.

use crate::geom::{KeepOut, Polyline};
use crate::scenario::Scenario;
use crate::timing::TimedTeam;
use serde::Serialize;

/// One member's flown path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MemberMetrics {
    /// The vehicle's id.
    pub vehicle: String,
    /// The target's id.
    pub target: String,
    /// Whole path, start to target, m.
    pub length_m: f64,
    /// Start to the entry point on the detection circle, m.
    pub length_to_entry_m: f64,
    /// Time-integrated exposure of the whole path at the flown speed, s·km⁻⁴.
    pub exposure: f64,
    /// From departure to the entry point, s.
    pub flight_time_s: f64,
    /// Arrival at the entry point from the common epoch, s.
    pub arrival_s: f64,
    /// Smallest distance to a known critical circle up to the entry point, m (null: none).
    pub clearance_critical_m: Option<f64>,
    /// Smallest distance to an obstacle up to the entry point, m (null: none).
    pub clearance_obstacle_m: Option<f64>,
    /// The smallest turn radius the path up to the entry point needs: the largest radius it
    /// can be flown with, m (null: straight).
    pub turn_radius_m: Option<f64>,
}

/// One team.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TeamMetrics {
    /// The target's id.
    pub target: String,
    /// Time over target, s (null: not timed).
    pub tot_s: Option<f64>,
    /// Latest minus earliest member arrival, s.
    pub arrival_spread_s: f64,
    /// The members, in team order.
    pub members: Vec<MemberMetrics>,
}

/// A whole plan: every team, and the totals and worst cases over every member.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanMetrics {
    /// The teams, in target order.
    pub teams: Vec<TeamMetrics>,
    /// Σ of the members' whole lengths, m.
    pub total_length_m: f64,
    /// The longest member path, m.
    pub worst_length_m: f64,
    /// Σ of the members' exposures, s·km⁻⁴.
    pub total_exposure: f64,
    /// The most exposed member, s·km⁻⁴.
    pub worst_exposure: f64,
    /// The latest TOT* of any team, s: when the mission's last strike begins.
    pub latest_tot_s: Option<f64>,
    /// The largest arrival spread of any team, s.
    pub arrival_spread_s: f64,
    /// The smallest clearance from a critical area of any member, m.
    pub clearance_critical_m: Option<f64>,
    /// The smallest clearance from an obstacle of any member, m.
    pub clearance_obstacle_m: Option<f64>,
    /// The tightest turn radius any member needs, m.
    pub turn_radius_m: Option<f64>,
}

/// The metrics of `teams`, timed on `scenario`.
pub fn plan_metrics(scenario: &Scenario, teams: &[TimedTeam]) -> PlanMetrics {
    let (critical, obstacles) = split(&scenario.known_keep_out_bare());
    let teams: Vec<TeamMetrics> = teams
        .iter()
        .map(|t| team_metrics(scenario, t, &critical, &obstacles))
        .collect();
    let members: Vec<&MemberMetrics> = teams.iter().flat_map(|t| &t.members).collect();
    let sum = |f: fn(&MemberMetrics) -> f64| members.iter().fold(0.0, |s, m| s + f(m));
    let max = |f: fn(&MemberMetrics) -> f64| members.iter().fold(0.0, |s: f64, m| s.max(f(m)));
    let min =
        |f: fn(&MemberMetrics) -> Option<f64>| members.iter().filter_map(|m| f(m)).reduce(f64::min);
    PlanMetrics {
        total_length_m: sum(|m| m.length_m),
        worst_length_m: max(|m| m.length_m),
        total_exposure: sum(|m| m.exposure),
        worst_exposure: max(|m| m.exposure),
        latest_tot_s: teams.iter().filter_map(|t| t.tot_s).reduce(f64::max),
        arrival_spread_s: teams.iter().fold(0.0, |s, t| s.max(t.arrival_spread_s)),
        clearance_critical_m: min(|m| m.clearance_critical_m),
        clearance_obstacle_m: min(|m| m.clearance_obstacle_m),
        turn_radius_m: min(|m| m.turn_radius_m),
        teams,
    }
}

/// The metrics of one team.
pub fn team_metrics_of(scenario: &Scenario, team: &TimedTeam) -> TeamMetrics {
    let bare = scenario.known_keep_out_bare();
    let (critical, obstacles) = split(&bare);
    team_metrics(scenario, team, &critical, &obstacles)
}

/// The critical discs and the obstacles of `bare` as two keep-outs, for separate clearances.
fn split(bare: &KeepOut) -> (KeepOut, KeepOut) {
    (
        KeepOut::new(bare.circles().to_vec(), Vec::new()),
        KeepOut::new(Vec::new(), bare.polygons().to_vec()),
    )
}

fn team_metrics(
    scenario: &Scenario,
    team: &TimedTeam,
    critical: &KeepOut,
    obstacles: &KeepOut,
) -> TeamMetrics {
    let target = &scenario.targets()[team.target];
    let circle = target.detection_circle();
    let members: Vec<MemberMetrics> = team
        .members
        .iter()
        .map(|m| {
            let to_entry: Polyline = m.path.split_at_entry(&circle).0;
            let v = &scenario.vehicles()[m.vehicle];
            MemberMetrics {
                vehicle: v.id.to_string(),
                target: target.id.to_string(),
                length_m: m.path.length(),
                length_to_entry_m: m.length_to_entry_m,
                exposure: m.exposure,
                flight_time_s: m.arrival_s - v.start_s,
                arrival_s: m.arrival_s,
                clearance_critical_m: finite(critical.circle_clearance(&to_entry)),
                clearance_obstacle_m: finite(obstacles.clearance(&to_entry)),
                turn_radius_m: finite(m.flyable_radius_m),
            }
        })
        .collect();
    let (lo, hi) = members
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), m| {
            (l.min(m.arrival_s), h.max(m.arrival_s))
        });
    TeamMetrics {
        target: target.id.to_string(),
        tot_s: team.tot_s,
        arrival_spread_s: if members.is_empty() { 0.0 } else { hi - lo },
        members,
    }
}

/// `v` when finite (no shape, or a straight path, give +∞).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}
