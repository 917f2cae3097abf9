//! The timing stage of the plan: for each team of the assignment, TOT* over the members'
//! candidates, distinct entry points, stretching where speed alone cannot meet TOT*, and the
//! turn-radius check and repair. Time is measured to the entry point (the crossing of the
//! target's detection circle), from the common epoch.

use super::coordination::{Criterion, MemberOptions, PathTiming, TeamTot, tot_star_after};
use super::entry::{angle_on, redirect, redirect_along_ring, spread_angles_weighted};
use super::stretch::{Corridor, StretchSettings, insert_loiter, loiter_turn_m, stretch};
use crate::candidates::Candidate;
use crate::cost::{ExposureRule, spatial_exposure};
use crate::flyable::{depart_as_flown, departure_of, without_departure};
use crate::gate::{Hazards, TURN_MARGIN, check_path, clear_as, flyable_to_entry, turn_ok};
use crate::geom::{Circle, KeepOut, Point, Polyline, fillet, flyable_radius_leaving};
use crate::scenario::{
    Scenario, StretchMethod, TargetIx, TimingOptions, TotCriterion, Vehicle, VehicleIx,
};
use crate::solve_log;
use std::time::Instant;

/// Members are timed at most this fraction below their top speed, so that in flight a member
/// can make up what the turns and the tracking law cost it (a critical member planned at
/// exactly v_max arrived 1.1 s late after its departure turn).
pub const SPEED_RESERVE: f64 = 0.01;

/// How a member's path was made long enough for TOT*.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum StretchUsed {
    /// Speed alone.
    None,
    /// Convex programs (this many solved).
    Convex {
        /// Subproblems solved.
        solves: usize,
    },
    /// A loiter orbit.
    Loiter,
}

impl StretchUsed {
    /// The name used in files: `none`, `convex`, `loiter`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Convex { .. } => "convex",
            Self::Loiter => "loiter",
        }
    }
}

/// One member's timed plan.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TimedMember {
    /// The vehicle.
    pub vehicle: VehicleIx,
    /// Index of the chosen candidate in the candidate table.
    pub candidate: usize,
    /// The path as flown, start to target, m.
    pub path: Polyline,
    /// Where the path first crosses the detection circle, m.
    pub entry: Point,
    /// Arc length from the start to the entry point, m.
    pub length_to_entry_m: f64,
    /// Constant speed, m/s.
    pub speed_mps: f64,
    /// Arrival at the entry point from the common epoch, s.
    pub arrival_s: f64,
    /// Time-integrated exposure of the whole path at `speed_mps`, s·km⁻⁴ (contract units).
    pub exposure: f64,
    /// The entry point was moved to keep members apart (the approach was redirected).
    pub redirected: bool,
    /// How the path was lengthened.
    pub stretch: StretchUsed,
    /// Why a loiter orbit was flown instead of a convex stretch (None without an orbit).
    #[serde(default)]
    pub loiter_reason: Option<String>,
    /// Largest turn radius with which the section up to the entry point can be flown, m.
    #[serde(with = "crate::json_f64")]
    pub flyable_radius_m: f64,
}

/// How a team's timing went.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum TeamStatus {
    /// Every member arrives at TOT*.
    Ok,
    /// The members' windows cannot meet (stretching disabled or impossible).
    NoCommonTime,
    /// The entry points cannot be spread the configured angle apart.
    EntryCrowded,
    /// This vehicle's path could be neither stretched nor given a loiter orbit.
    StretchFailed(VehicleIx),
    /// This vehicle's path cannot be flown at its minimum turn radius, even after smoothing.
    TurnRadius(VehicleIx),
    /// Every candidate of this vehicle breaks a hard constraint once timed (the final gate).
    Unsafe(VehicleIx),
}

impl TeamStatus {
    /// The name used in files.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::NoCommonTime => "no_common_time",
            Self::EntryCrowded => "entry_crowded",
            Self::StretchFailed(_) => "stretch_failed",
            Self::TurnRadius(_) => "turn_radius",
            Self::Unsafe(_) => "unsafe",
        }
    }
}

/// One team's timing.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TimedTeam {
    /// The target.
    pub target: TargetIx,
    /// The vehicles, as assigned.
    pub vehicles: Vec<VehicleIx>,
    /// How it went.
    pub status: TeamStatus,
    /// TOT*, s from the common epoch (when a common time exists).
    pub tot_s: Option<f64>,
    /// The vehicle that sets TOT* (cannot arrive earlier on its path).
    pub critical: Option<VehicleIx>,
    /// The members' timed plans (empty unless a common time was found).
    pub members: Vec<TimedMember>,
    /// Each member's candidates as the coordination functions saw them (lengths and
    /// exposures to the entry point), for figures.
    pub coordination: Vec<MemberOptions>,
    /// Exposure weight w of the coordination cost L + w·E.
    pub exposure_weight: f64,
    /// Candidates dropped on the way, in order: `vehicle source: why` (the constraint that
    /// blocked each one).
    pub rejected: Vec<String>,
    /// Why TOT* is where it is (when the team was timed).
    pub tot: Option<TotExplained>,
}

impl TimedTeam {
    /// The earliest time the team could arrive together: the earliest common arrival over the
    /// members' candidates as the coordination functions saw them, or on the paths flown when
    /// those arrive earlier (a redirected entry point can shorten a path, so TOT* on the flown
    /// paths can precede the candidates' earliest common time). None without either.
    pub fn earliest_tot_s(&self) -> Option<f64> {
        let on_candidates = super::coordination::tot_star(
            &self.coordination,
            self.exposure_weight,
            Criterion::Earliest,
        )
        .map(|e| e.tot_s);
        let on_flown = self
            .members
            .iter()
            .zip(&self.coordination)
            .map(|(m, o)| o.depart_s + m.length_to_entry_m / o.v_max)
            .reduce(f64::max);
        match (on_candidates, on_flown) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}

/// Timing of every team: `assigned[v]` is the target of vehicle `v` (None: not sent);
/// `candidates` is the table the assignment chose from; `chosen[v]` is the candidate the
/// assignment chose for vehicle `v` (empty: no preference). With `[planner.timing]
/// keep_assigned_paths` a member is timed on its chosen candidate alone (see [`time_team`]);
/// otherwise on all its candidates for the target. Also returns the wall time, ms.
pub fn coordinate(
    scenario: &Scenario,
    candidates: &[Candidate],
    assigned: &[Option<TargetIx>],
    chosen: &[Option<usize>],
) -> (Vec<TimedTeam>, f64) {
    let t0 = Instant::now();
    let keep_out = scenario.known_keep_out();
    let keep = scenario.planner().timing.keep_assigned_paths;
    let teams = TargetIx::all(scenario.targets().len())
        .filter_map(|t| {
            let subject = &scenario.targets()[t].id.0;
            let vehicles: Vec<VehicleIx> = VehicleIx::all(assigned.len())
                .filter(|&v| assigned[v.0] == Some(t))
                .collect();
            let kept: Vec<Option<usize>> = vehicles
                .iter()
                .map(|v| chosen.get(v.0).copied().flatten().filter(|_| keep))
                .collect();
            (!vehicles.is_empty()).then(|| {
                solve_log::about(subject, || {
                    time_team(scenario, candidates, &keep_out, t, vehicles, &kept)
                })
            })
        })
        .collect();
    (teams, t0.elapsed().as_secs_f64() * 1e3)
}

/// The member's candidates for the target, as (candidate index, path, length and spatial
/// exposure to the entry point).
#[derive(Clone)]
struct Options {
    index: Vec<usize>,
    paths: Vec<Polyline>,
    timing: Vec<PathTiming>,
}

fn member_options(
    scenario: &Scenario,
    candidates: &[Candidate],
    vehicle: VehicleIx,
    target: TargetIx,
) -> Options {
    let (v, t) = (&scenario.vehicles()[vehicle], &scenario.targets()[target]);
    let circle = t.detection_circle();
    let radars = scenario.known_radars();
    let mut out = Options {
        index: Vec::new(),
        paths: Vec::new(),
        timing: Vec::new(),
    };
    for (i, c) in candidates.iter().enumerate() {
        if c.vehicle != v.id || c.target != t.id {
            continue;
        }
        out.timing.push(to_entry(&c.path, &circle, &radars));
        out.index.push(i);
        out.paths.push(c.path.clone());
    }
    out
}

/// Length and spatial exposure of `path` up to its entry into `circle`.
fn to_entry(path: &Polyline, circle: &Circle, radars: &[crate::cost::Radar]) -> PathTiming {
    let section = path.split_at_entry(circle).0;
    PathTiming {
        length_m: section.length(),
        spatial_exposure: spatial_exposure(&section, radars, ExposureRule::Exact),
    }
}

fn criterion(c: TotCriterion) -> Criterion {
    match c {
        TotCriterion::Sum => Criterion::SumCost,
        TotCriterion::Max => Criterion::MaxCost,
        TotCriterion::Earliest => Criterion::Earliest,
    }
}

/// Exposure weight w of the coordination cost L + w·E (E time-integrated, s·km⁻⁴): the λ
/// trade of Eq. 3 with length and exposure scaled by the team's largest values.
fn exposure_weight(lambda: f64, options: &[Options], vehicles: &[&Vehicle]) -> f64 {
    let mut l_ref: f64 = 0.0;
    let mut e_ref: f64 = 0.0;
    for (o, v) in options.iter().zip(vehicles) {
        let mid = 0.5 * (v.speed_mps.min + v.speed_mps.max);
        for p in &o.timing {
            l_ref = l_ref.max(p.length_m);
            e_ref = e_ref.max(p.spatial_exposure / mid);
        }
    }
    if e_ref <= 0.0 || l_ref <= 0.0 {
        return 0.0;
    }
    (1.0 - lambda) / lambda.max(1e-9) * l_ref / e_ref
}

/// One team's timing. A member with a `kept` candidate is timed on it alone; when the team
/// cannot be timed that way it is timed again on every candidate, and `rejected` says why
/// the kept ones were left.
fn time_team(
    scenario: &Scenario,
    candidates: &[Candidate],
    keep_out: &KeepOut,
    target: TargetIx,
    vehicles: Vec<VehicleIx>,
    kept: &[Option<usize>],
) -> TimedTeam {
    let all: Vec<Options> = vehicles
        .iter()
        .map(|&v| member_options(scenario, candidates, v, target))
        .collect();
    let restricted: Vec<Options> = all
        .iter()
        .zip(kept)
        .map(
            |(o, k)| match k.and_then(|c| o.index.iter().position(|&i| i == c)) {
                Some(at) => o.only(at),
                None => o.clone(),
            },
        )
        .collect();
    if restricted.iter().zip(&all).all(|(r, a)| r.index == a.index) {
        return time_team_on(scenario, candidates, keep_out, target, vehicles, all);
    }
    let on_kept = time_team_on(
        scenario,
        candidates,
        keep_out,
        target,
        vehicles.clone(),
        restricted,
    );
    if on_kept.status == TeamStatus::Ok {
        return on_kept;
    }
    let mut team = time_team_on(scenario, candidates, keep_out, target, vehicles, all);
    let why = format!(
        "the assignment's paths kept (keep_assigned_paths): {}{}; timing re-picked",
        on_kept.status.as_str(),
        on_kept
            .rejected
            .last()
            .map_or(String::new(), |r| format!(" ({r})"))
    );
    team.rejected.insert(0, why);
    team
}

fn time_team_on(
    scenario: &Scenario,
    candidates: &[Candidate],
    keep_out: &KeepOut,
    target: TargetIx,
    vehicles: Vec<VehicleIx>,
    mut options: Vec<Options>,
) -> TimedTeam {
    let opts = &scenario.planner().timing;
    let vs: Vec<&Vehicle> = vehicles.iter().map(|&v| &scenario.vehicles()[v]).collect();
    let w = exposure_weight(scenario.planner().lambda, &options, &vs);
    let team_opts = |options: &[Options]| {
        member_options_of(&vs, options.iter().map(|o| o.timing.clone()), opts)
    };
    let mut team = TimedTeam {
        target,
        vehicles: vehicles.clone(),
        status: TeamStatus::NoCommonTime,
        tot_s: None,
        critical: None,
        members: Vec::new(),
        coordination: team_opts(&options),
        exposure_weight: w,
        rejected: Vec::new(),
        tot: None,
    };
    let memo = SectionMemo::default();
    let attempt = Attempt {
        scenario,
        keep_out,
        target,
        vehicles: &vehicles,
        vs: &vs,
        w,
        memo: &memo,
    };
    // Fall back instead of giving up: a candidate that timing or the gate rejects is dropped
    // from its member's options and the team is timed again, until a plan passes or a member
    // runs out of candidates. A candidate that could not be lengthened first gets one try at
    // a later TOT, when it can fly a whole loiter orbit (a path that starts near its target
    // cannot gain less than about an orbit and stay flyable). Each round removes a candidate
    // or raises the floor once for it, so this ends.
    let mut not_before_s = f64::NEG_INFINITY;
    let mut raised = 0;
    loop {
        match attempt.run(&options, not_before_s) {
            Ok((tot_s, critical, members, why)) => {
                team.status = TeamStatus::Ok;
                team.tot_s = Some(tot_s);
                team.tot = Some(why);
                team.critical = Some(critical);
                team.members = members;
                return team;
            }
            Err(blocked) => {
                team.status = blocked.status;
                let Some((k, path)) = blocked.culprit else {
                    return team;
                };
                if let Some(later) = blocked.orbit_tot_s.filter(|&t| t > not_before_s) {
                    if raised < MAX_TOT_RAISES {
                        raised += 1;
                        not_before_s = later;
                        continue;
                    }
                }
                (not_before_s, raised) = (f64::NEG_INFINITY, 0);
                team.rejected.push(format!(
                    "{} {}: {}",
                    vs[k].id, candidates[options[k].index[path]].source, blocked.reason
                ));
                options[k].remove(path);
                if options[k].index.is_empty() {
                    return team;
                }
            }
        }
    }
}

/// How often one candidate may raise its team's TOT floor before it is dropped.
const MAX_TOT_RAISES: usize = 2;

/// The coordination inputs of the members `vs`, with each member's path timings.
fn member_options_of(
    vs: &[&Vehicle],
    timings: impl IntoIterator<Item = Vec<PathTiming>>,
    opts: &TimingOptions,
) -> Vec<MemberOptions> {
    vs.iter()
        .zip(timings)
        .map(|(v, paths)| MemberOptions {
            v_min: v.speed_mps.min,
            v_max: v.speed_mps.max * (1.0 - SPEED_RESERVE),
            depart_s: v.start_s,
            paths,
            stretch: opts.stretch != StretchMethod::None,
        })
        .collect()
}

impl Options {
    /// Only the option at position `k`.
    fn only(&self, k: usize) -> Self {
        Self {
            index: vec![self.index[k]],
            paths: vec![self.paths[k].clone()],
            timing: vec![self.timing[k]],
        }
    }

    fn remove(&mut self, k: usize) {
        self.index.remove(k);
        self.paths.remove(k);
        self.timing.remove(k);
    }
}

/// Why one attempt at timing a team failed, and which member's candidate to blame (member
/// position in the team, candidate position in its options), if any one is.
struct Blocked {
    status: TeamStatus,
    culprit: Option<(usize, usize)>,
    reason: String,
    /// The earliest TOT, s, at which the culprit could fly a whole loiter orbit, when its
    /// failure was one of lengthening (a short path cannot gain less than an orbit and stay
    /// flyable, so a later TOT may be the repair).
    orbit_tot_s: Option<f64>,
}

/// What one attempt at timing a team needs besides the options.
struct Attempt<'a> {
    scenario: &'a Scenario,
    keep_out: &'a KeepOut,
    target: TargetIx,
    vehicles: &'a [VehicleIx],
    vs: &'a [&'a Vehicle],
    w: f64,
    /// Sections already timed in this team's attempts.
    memo: &'a SectionMemo,
}

impl Attempt<'_> {
    /// TOT* over the options, spread entry points, TOT* again on the fixed paths, then each
    /// member timed and gated. Ok: (TOT*, the critical vehicle, the members).
    fn run(
        &self,
        options: &[Options],
        not_before_s: f64,
    ) -> Result<(f64, VehicleIx, Vec<TimedMember>, TotExplained), Blocked> {
        let scenario = self.scenario;
        let opts = &scenario.planner().timing;
        let circle = scenario.targets()[self.target].detection_circle();
        let crit = criterion(opts.criterion);
        let team = member_options_of(self.vs, options.iter().map(|o| o.timing.clone()), opts);
        let Some(tot) = tot_star_after(&team, self.w, crit, not_before_s) else {
            return Err(Blocked {
                status: TeamStatus::NoCommonTime,
                culprit: None,
                reason: "the members' arrival windows do not meet".into(),
                orbit_tot_s: None,
            });
        };
        let why = TotExplained::of(&tot, &team);
        let chosen: Vec<usize> = tot.members.iter().map(|m| m.path).collect();
        let paths: Vec<&Polyline> = chosen
            .iter()
            .zip(options)
            .map(|(&k, o)| &o.paths[k])
            .collect();
        let hazards = Hazards::known(scenario);
        let spread = spread_members(&paths, self.vs, &circle, opts, self.keep_out, &hazards)
            .map_err(|k| Blocked {
                status: TeamStatus::EntryCrowded,
                culprit: k.map(|k| (k, chosen[k])),
                reason: "no clear approach to the spread entry point".into(),
                orbit_tot_s: None,
            })?;
        // TOT* again on the fixed (possibly redirected) paths.
        let radars = scenario.known_radars();
        let fixed = spread
            .iter()
            .map(|(p, _)| vec![to_entry(p, &circle, &radars)]);
        let fixed_team = member_options_of(self.vs, fixed, opts);
        let Some(tot) = tot_star_after(&fixed_team, self.w, crit, not_before_s) else {
            let k = spread.iter().position(|(_, moved)| *moved);
            return Err(Blocked {
                status: TeamStatus::NoCommonTime,
                culprit: k.map(|k| (k, chosen[k])),
                reason: "the redirected approach leaves no common arrival time".into(),
                orbit_tot_s: None,
            });
        };
        let corridor = Corridor::in_area(self.keep_out, vec![circle], scenario.area());
        let mut members = Vec::new();
        for (k, (path, redirected)) in spread.into_iter().enumerate() {
            let v = self.vs[k];
            let section_m = path.split_at_entry(&circle).0.length();
            // With 1 % to spare, so the orbit lies inside the speed envelope, not on its edge.
            let orbit_s = v.start_s
                + (section_m + 1.01 * loiter_turn_m(v.min_turn_radius_m))
                    / (v.speed_mps.max * (1.0 - SPEED_RESERVE));
            let blame = |status: TeamStatus, reason: String| Blocked {
                orbit_tot_s: matches!(
                    status,
                    TeamStatus::StretchFailed(_) | TeamStatus::TurnRadius(_)
                )
                .then_some(orbit_s),
                status,
                culprit: Some((k, chosen[k])),
                reason,
            };
            let vehicle = self.vehicles[k];
            let member = Member {
                vehicle,
                candidate: options[k].index[chosen[k]],
                path,
                redirected,
            };
            let m = solve_log::about(&v.id.0, || {
                time_member(
                    v, member, tot.tot_s, &circle, &corridor, opts, &radars, self.memo,
                )
            })
            .map_err(|()| {
                blame(
                    TeamStatus::StretchFailed(vehicle),
                    "could be neither stretched nor given a loiter orbit".into(),
                )
            })?;
            if !turn_ok(m.flyable_radius_m, v.min_turn_radius_m) {
                return Err(blame(
                    TeamStatus::TurnRadius(vehicle),
                    format!(
                        "needs a turn radius of {:.0} m (minimum {:.0} m)",
                        m.flyable_radius_m, v.min_turn_radius_m
                    ),
                ));
            }
            let violations = check_path(&hazards, vehicle, self.target, &m.path, m.speed_mps);
            if let Some(first) = violations.first() {
                return Err(blame(TeamStatus::Unsafe(vehicle), first.to_string()));
            }
            members.push(m);
        }
        Ok((tot.tot_s, self.vehicles[tot.critical], members, why))
    }
}

/// Why TOT* is where it is, on the members' coordination functions over their candidates
/// (as `tot.svg` draws them): the time that minimises the criterion, its value there (Σφ for
/// the default criterion), the two best other times examined, each member's φ there and the
/// arrival window its candidates could reach. TOT* itself is then matched again on the
/// chosen paths to their (possibly redirected) entry points, where it can move.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TotExplained {
    /// The time that minimises the criterion over the candidates, s.
    pub tot_s: f64,
    /// The criterion's value there.
    pub value: f64,
    /// The two best other times examined, s, with the criterion's value at each.
    pub runners_up: Vec<(f64, f64)>,
    /// Times examined (every path's window opening).
    pub examined: usize,
    /// Each member's φ at TOT*, in member order.
    pub phi: Vec<f64>,
    /// Each member's reachable arrival window over its candidates, s from the common epoch:
    /// earliest, latest (None: no latest, its paths may be stretched).
    pub windows_s: Vec<(f64, Option<f64>)>,
}

impl TotExplained {
    /// The explanation of `tot` over the members' options `team`.
    fn of(tot: &TeamTot, team: &[MemberOptions]) -> Self {
        let window = |m: &MemberOptions| {
            let lengths = m.paths.iter().map(|p| p.length_m);
            let shortest = lengths.clone().fold(f64::INFINITY, f64::min);
            let longest = lengths.fold(0.0, f64::max);
            let latest = (!m.stretch).then(|| m.depart_s + longest / m.v_min);
            (m.depart_s + shortest / m.v_max, latest)
        };
        TotExplained {
            tot_s: tot.tot_s,
            value: tot.value,
            runners_up: tot.runners_up.clone(),
            examined: tot.examined,
            phi: tot.members.iter().map(|c| c.cost).collect(),
            windows_s: team.iter().map(window).collect(),
        }
    }
}

/// Approach distances a redirection tries, in units of `[timing] approach_m`, in order.
const APPROACH_FACTORS: [f64; 5] = [1.0, 2.0, 0.5, 4.0, 0.25];

/// Weight of a member's displacement once its redirection was blocked: the others make room.
const PINNED: f64 = 1e6;

/// Each member's path with its entry point spread from the others (and whether it was
/// redirected). A member whose redirected approach is blocked (by a keep-out, the area or
/// the circle itself) is pinned near its natural entry and the others are spread around it;
/// when that leaves a member blocked still, redirections may follow the approach ring
/// ([`redirect_along_ring`]). `Err(None)` when the circle cannot hold the team at the
/// configured separation, `Err(Some(k))` when member `k`'s approach is blocked even when
/// pinned and along the ring.
fn spread_members(
    chosen: &[&Polyline],
    vs: &[&Vehicle],
    circle: &Circle,
    opts: &TimingOptions,
    keep_out: &KeepOut,
    hazards: &Hazards,
) -> Result<Vec<(Polyline, bool)>, Option<usize>> {
    let natural: Vec<f64> = chosen
        .iter()
        .map(|p| {
            p.first_entry(circle)
                .map_or(0.0, |(e, _)| angle_on(circle, e))
        })
        .collect();
    let sep = opts.entry_separation_deg.to_radians();
    let mut weights = vec![1.0; chosen.len()];
    // Following the approach ring is a detour: tried only once pinning did not help.
    let mut along_ring = false;
    loop {
        let spread = spread_angles_weighted(&natural, &weights, sep).ok_or(None)?;
        let placed = chosen
            .iter()
            .zip(natural.iter().zip(&spread))
            .enumerate()
            .map(|(k, (path, (&a, &b)))| {
                if angle_gap(a, b) <= 1e-9 {
                    return Ok(((*path).clone(), false));
                }
                let v = vs[k];
                let admits = clear_as(hazards, path);
                let approaches = APPROACH_FACTORS.map(|f| opts.approach_m * f);
                // Each redirection from the path as it is, then from the path without its
                // departure turn: a turn point inside the turn keeps only its first chords
                // and leaves a corner no turn radius can fly (mixed-3569: 3 m against 360 m),
                // where a whole new turn towards the new leg can be flown.
                let sources: Vec<Polyline> = std::iter::once((*path).clone())
                    .chain(without_departure(v, path))
                    .collect();
                // Straight legs in first, then (once allowed) along the approach ring.
                let straight = sources.iter().flat_map(|src| {
                    approaches
                        .iter()
                        .filter_map(move |&d| redirect(src, circle, b, d, keep_out))
                });
                let ring = sources.iter().flat_map(|src| {
                    approaches
                        .iter()
                        .filter(|_| along_ring)
                        .filter_map(move |&d| redirect_along_ring(src, circle, b, d, keep_out))
                });
                let mut admitted = straight
                    .chain(ring)
                    .filter(|p| admits(p))
                    // A redirection that cuts into the departure turn begins it again.
                    .map(|p| depart_as_flown(v, &p, &clear_as(hazards, &p)));
                // The first that can be flown at the turn radius, else the first admitted.
                let first = admitted.next().ok_or(k)?;
                let flyable =
                    |p: &Polyline| flyable_to_entry(p, circle, v.heading(), v.min_turn_radius_m);
                if flyable(&first) {
                    return Ok((first, true));
                }
                Ok((admitted.find(|p| flyable(p)).unwrap_or(first), true))
            })
            .collect::<Result<Vec<_>, usize>>();
        match placed {
            Ok(paths) => return Ok(paths),
            Err(k) if weights[k] < PINNED => weights[k] = PINNED,
            Err(_) if !along_ring => along_ring = true,
            Err(k) => return Err(Some(k)),
        }
    }
}

/// |a − b| on the circle, rad.
fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// Who a member is, as the team knows it before timing.
struct Member {
    vehicle: VehicleIx,
    candidate: usize,
    path: Polyline,
    redirected: bool,
}

impl TimedMember {
    /// The stretching used, with the reason when it is a loiter orbit: `none`, `convex`,
    /// `loiter (the convex stretch failed: …)`.
    pub fn stretch_text(&self) -> String {
        match &self.loiter_reason {
            Some(why) => format!("loiter ({why})"),
            None => self.stretch.as_str().to_string(),
        }
    }
}

/// Speed and, when needed, stretching of one member's path for `tot_s`; then the turn check
/// with smoothing at the same length as the repair.
#[allow(clippy::too_many_arguments)]
fn time_member(
    v: &Vehicle,
    member: Member,
    tot_s: f64,
    circle: &Circle,
    corridor: &Corridor,
    opts: &TimingOptions,
    radars: &[crate::cost::Radar],
    memo: &SectionMemo,
) -> Result<TimedMember, ()> {
    let (section, rest) = member.path.split_at_entry(circle);
    let flight = tot_s - v.start_s;
    let key = SectionKey::of(member.vehicle, &section, flight);
    let TimedSection {
        section,
        used,
        loiter_reason,
    } = memo.get_or_time(key, || time_section(v, section, flight, corridor, opts))?;
    let heading = v.heading();
    let length_to_entry_m = section.length();
    let speed_mps = length_to_entry_m / flight;
    let entry = section.points.last().copied().unwrap_or(v.start_m);
    let flyable_radius_m = flyable_radius_leaving(&section, heading);
    let mut points = section.points;
    points.extend_from_slice(rest.points.get(1..).unwrap_or(&[]));
    let path = Polyline::new(points);
    let exposure = spatial_exposure(&path, radars, ExposureRule::Exact) / speed_mps;
    Ok(TimedMember {
        vehicle: member.vehicle,
        candidate: member.candidate,
        path,
        entry,
        length_to_entry_m,
        speed_mps,
        arrival_s: v.start_s + length_to_entry_m / speed_mps,
        exposure,
        redirected: member.redirected,
        stretch: used,
        loiter_reason,
        flyable_radius_m,
    })
}

/// `section` (the path up to the entry point) as `v` flies it to arrive `flight` s after
/// its departure: corners rounded, then stretched by convex programs or given a loiter orbit
/// when it is too short, then smoothed when a turn is too tight. Err when it could be
/// neither stretched nor loitered.
fn time_section(
    v: &Vehicle,
    mut section: Polyline,
    flight: f64,
    corridor: &Corridor,
    opts: &TimingOptions,
) -> Result<TimedSection, ()> {
    let (v_min, v_max) = (v.speed_mps.min, v.speed_mps.max);
    let heading = v.heading();
    let radius_of = |p: &Polyline| flyable_radius_leaving(p, heading);
    // The departure turn is flown as built: neither rounded again nor reshaped.
    let departure_m = departure_of(v, &section);
    let settings = StretchSettings {
        segments: opts.stretch_segments as usize,
        min_turn_radius_m: v.min_turn_radius_m * TURN_MARGIN,
        start_heading: heading,
        fixed_start_m: departure_m,
        useless_below_radius_m: v.min_turn_radius_m,
        ..StretchSettings::default()
    };
    // The path as the vehicle flies it: every corner rounded (at TURN_MARGIN × the minimum
    // radius where there is room), so the length, the speed and the arrival are those of the
    // flight — a sharp corner of a polyline is cut short by the turn, by kilometres at a
    // near-reversal. Rounded first, so stretching sees the flyable length. Kept sharp where
    // the rounding would leave the corridor.
    if turn_ok(radius_of(&section), v.min_turn_radius_m) {
        let head = section.slice(0.0, departure_m);
        // The direction flown into the rounded part: the heading, or the turn's last chord.
        let into = match head.points.as_slice() {
            [.., a, b] => Some((*b - *a) * (1.0 / a.distance(*b))),
            _ => heading,
        };
        let tail = fillet(
            &section.slice(departure_m, f64::INFINITY),
            v.min_turn_radius_m * TURN_MARGIN,
            into,
        );
        let mut points = head.points;
        points.extend_from_slice(tail.points.get(1..).unwrap_or(&[]));
        let rounded = Polyline::new(points);
        if corridor.admits(&rounded) {
            section = rounded;
        }
    }
    let mut used = StretchUsed::None;
    let mut loiter_reason = None;
    let unstretched = section.clone();
    // From the length aimed at to as long as the speed envelope allows (a whole orbit may
    // not fit below it).
    let longest_m = v_max * (1.0 - SPEED_RESERVE) * flight;
    // At TURN_MARGIN × the minimum radius where an orbit fits, else at the minimum.
    let loiter = |section: &Polyline, target_m: f64| {
        let l = section.length();
        let extra = (target_m - l)..=(longest_m - l).max(target_m - l);
        [TURN_MARGIN, 1.0].into_iter().find_map(|k| {
            insert_loiter(
                section,
                extra.clone(),
                k * v.min_turn_radius_m,
                heading,
                corridor,
            )
        })
    };
    let target = (v_min * (1.0 + 2.0 * settings.tolerance)).min(v_max) * flight;
    if section.length() < v_min * flight {
        // Aim a little above v_min so the accepted length band keeps the speed in range.
        let convex = match opts.stretch {
            StretchMethod::Convex => stretch(&section, target, corridor, &settings)
                .map_err(|e| format!("the convex stretch failed: {}", e.text())),
            _ => Err(format!(
                "[planner.timing] stretch = \"{}\"",
                opts.stretch.as_str()
            )),
        };
        match convex {
            Ok(s) => {
                section = s.path;
                used = StretchUsed::Convex { solves: s.solves };
            }
            Err(why) => {
                section = loiter(&section, target).ok_or(())?;
                used = StretchUsed::Loiter;
                loiter_reason = Some(why);
            }
        }
    }
    if !turn_ok(radius_of(&section), v.min_turn_radius_m) && used != StretchUsed::Loiter {
        let l = section.length();
        // The band of lengths the speed envelope allows; empty when v_min and v_max are
        // within the tolerance of each other (a fixed speed), which left `clamp` with
        // min > max (a fuzz finding: speed_mps = { min = 80, max = 80 }): then v_min's length.
        let shortest = v_min * flight;
        let longest = (v_max * flight / (1.0 + settings.tolerance)).max(shortest);
        let smooth_m = l.clamp(shortest, longest);
        if let Ok(s) = stretch(&section, smooth_m, corridor, &settings) {
            if radius_of(&s.path) > radius_of(&section) {
                section = s.path;
            }
        }
    }
    // A stretch that left a flyable section unflyable is no repair: a loiter orbit, if one
    // fits, keeps the section as it could be flown.
    let stretched = matches!(used, StretchUsed::Convex { .. });
    if stretched
        && !turn_ok(radius_of(&section), v.min_turn_radius_m)
        && turn_ok(radius_of(&unstretched), v.min_turn_radius_m)
    {
        if let Some(p) = loiter(&unstretched, target) {
            section = p;
            used = StretchUsed::Loiter;
            loiter_reason =
                Some("the convex stretch left turns tighter than the minimum radius".into());
        }
    }
    Ok(TimedSection {
        section,
        used,
        loiter_reason,
    })
}

/// A section timed by [`time_section`].
#[derive(Clone)]
struct TimedSection {
    section: Polyline,
    used: StretchUsed,
    loiter_reason: Option<String>,
}

/// What [`time_section`] depends on besides the team's corridor and options: the vehicle,
/// the section's vertices and the flight time, to the bit.
#[derive(PartialEq, Eq, Hash)]
struct SectionKey {
    vehicle: usize,
    points: Vec<[u64; 2]>,
    flight: u64,
}

impl SectionKey {
    fn of(vehicle: VehicleIx, section: &Polyline, flight: f64) -> Self {
        Self {
            vehicle: vehicle.0,
            points: section
                .points
                .iter()
                .map(|p| [p.x.to_bits(), p.y.to_bits()])
                .collect(),
            flight: flight.to_bits(),
        }
    }
}

/// The sections timed within one team's attempts. A team is timed again after each rejected
/// candidate, and the members' candidates often share the section up to the entry point
/// (they part after it, or one redirection serves them all): each is timed once
/// [mixed-3790, field: U4's seven candidates had one redirected section, and its 14 timings
/// of 36 convex programs each took 9 of the plan's 9.3 s]. The results are the same either
/// way: timing a section is a function of the key.
#[derive(Default)]
struct SectionMemo(
    std::cell::RefCell<std::collections::HashMap<SectionKey, Result<TimedSection, ()>>>,
);

impl SectionMemo {
    fn get_or_time(
        &self,
        key: SectionKey,
        time: impl FnOnce() -> Result<TimedSection, ()>,
    ) -> Result<TimedSection, ()> {
        if let Some(done) = self.0.borrow().get(&key) {
            return done.clone();
        }
        let done = time();
        self.0.borrow_mut().insert(key, done.clone());
        done
    }
}
