//! Coordination functions and TOT* (McLain & Beard; algorithms.md §5).
//!
//! A path of length L (m) with spatial exposure S (m·km⁻⁴), flown from departure time d to
//! arrive at θ, has speed v = L/(θ − d), feasible for v ∈ [v_min, v_max], i.e.
//! θ ∈ [d + L/v_max, d + L/v_min]. Its exposure is S/v = S·(θ − d)/L, so its cost
//! L + w·S·(θ − d)/L is affine and non-decreasing in θ. A vehicle's coordination function
//! φ_i(θ) is the cheapest of its feasible paths, and the team's Σφ (or max φ) is
//! non-decreasing between the points where a path's window opens: the optimum is at one of
//! those, so enumerating them is exact.

use crate::solve_log::{self, Call, Size, Solver, Verdict};

/// One path as timing sees it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PathTiming {
    /// Length, m.
    pub length_m: f64,
    /// Spatial exposure Σ power·∫ ds/d⁴, m·km⁻⁴.
    pub spatial_exposure: f64,
}

/// A team member: its speed envelope, departure time and candidate paths.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MemberOptions {
    /// Slowest speed, m/s.
    pub v_min: f64,
    /// Fastest speed, m/s.
    pub v_max: f64,
    /// Departure from the common epoch, s.
    pub depart_s: f64,
    /// The candidate paths.
    pub paths: Vec<PathTiming>,
    /// Paths may be stretched: a path is then feasible for every θ from its earliest arrival
    /// on, flown at v_min and lengthened to v_min·(θ − d) once θ passes its latest arrival.
    pub stretch: bool,
}

/// What the team minimises over θ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Criterion {
    /// Σ φ_i(θ) (default).
    #[default]
    SumCost,
    /// max φ_i(θ).
    MaxCost,
    /// The earliest θ at which every member has a feasible path.
    Earliest,
}

/// A member's choice at TOT*.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MemberChoice {
    /// Index of the chosen path.
    pub path: usize,
    /// Speed, m/s.
    pub speed_mps: f64,
    /// φ_i(TOT*).
    pub cost: f64,
}

/// The team's time over target.
#[derive(Debug, Clone, PartialEq)]
pub struct TeamTot {
    /// TOT*, s from the common epoch.
    pub tot_s: f64,
    /// The criterion's value at TOT*.
    pub value: f64,
    /// Each member's choice.
    pub members: Vec<MemberChoice>,
    /// The member that cannot arrive earlier on its chosen path (its earliest arrival is
    /// latest; ties: the lowest index), which sets TOT* for `Earliest` and often for the others.
    pub critical: usize,
    /// The two best other times examined and the criterion's value at each (the runner-ups,
    /// best first; fewer when fewer times suit every member).
    pub runners_up: Vec<(f64, f64)>,
    /// Times examined (the window openings, and the floor when there is one).
    pub examined: usize,
}

/// φ(θ) of one member with exposure weight `w`: the cheapest path feasible at θ and its cost,
/// or `None` when no path can arrive at θ.
pub fn coordination_cost(m: &MemberOptions, w: f64, theta: f64) -> Option<(usize, f64)> {
    let flight = theta - m.depart_s;
    m.paths
        .iter()
        .enumerate()
        .filter(|(_, p)| flight > 0.0 && in_window(p.length_m / flight, m))
        .map(|(k, p)| {
            let flown = p
                .length_m
                .max(m.v_min * flight * f64::from(u8::from(m.stretch)));
            (k, flown + w * p.spatial_exposure * flight / p.length_m)
        })
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
}

/// Speed inside the envelope (or below it when stretching is allowed), with a relative
/// tolerance for θ computed from the same bound.
fn in_window(v: f64, m: &MemberOptions) -> bool {
    (m.stretch || v >= m.v_min * (1.0 - 1e-12)) && v <= m.v_max * (1.0 + 1e-12)
}

/// TOT* of `team` under `criterion` with exposure weight `w`, by exact enumeration of the
/// window openings (the earliest of equal optima); `None` when no θ suits every member.
pub fn tot_star(team: &[MemberOptions], w: f64, criterion: Criterion) -> Option<TeamTot> {
    tot_star_after(team, w, criterion, f64::NEG_INFINITY)
}

/// [`tot_star`] over θ ≥ `not_before_s` only (s from the common epoch): the floor is one more
/// point to examine, and Σφ is non-decreasing from it to the next opening, so this is exact
/// too.
pub fn tot_star_after(
    team: &[MemberOptions],
    w: f64,
    criterion: Criterion,
    not_before_s: f64,
) -> Option<TeamTot> {
    let mut openings: Vec<f64> = team
        .iter()
        .flat_map(|m| {
            m.paths
                .iter()
                .map(move |p| m.depart_s + p.length_m / m.v_max)
        })
        .chain(not_before_s.is_finite().then_some(not_before_s))
        .filter(|&theta| theta >= not_before_s)
        .collect();
    openings.sort_by(f64::total_cmp);
    openings.dedup();
    let size = Size {
        variables: 1,
        constraints: team.len() as u64,
        nonzeros: team.iter().map(|m| m.paths.len() as u64).sum(),
    };
    solve_log::timed(|| {
        if solve_log::forced(Solver::TotEnumeration) {
            return (None, Call::forced(Solver::TotEnumeration, size));
        }
        let best = enumerate(team, w, criterion, &openings);
        let (status, verdict) = match &best {
            Some(_) => ("optimal", Verdict::Optimal),
            None => ("no common time", Verdict::Failed),
        };
        let examined = openings.len() as u64;
        let mut call = Call::new(Solver::TotEnumeration, size, status, verdict, examined);
        call.finals.objective = best.as_ref().map(|b| b.value);
        call.stop = "every window opening examined".into();
        (best, call)
    })
}

/// The best of `openings` for the team (the earliest of equal optima) with the runner-ups.
fn enumerate(
    team: &[MemberOptions],
    w: f64,
    criterion: Criterion,
    openings: &[f64],
) -> Option<TeamTot> {
    let mut best: Option<TeamTot> = None;
    // Every time that suits each member, with the criterion's value there.
    let mut suited: Vec<(f64, f64)> = Vec::new();
    for &theta in openings {
        let Some(choices) = team
            .iter()
            .map(|m| coordination_cost(m, w, theta))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let value = match criterion {
            Criterion::SumCost => choices.iter().map(|c| c.1).sum(),
            Criterion::MaxCost => choices
                .iter()
                .map(|c| c.1)
                .fold(f64::NEG_INFINITY, f64::max),
            Criterion::Earliest => theta,
        };
        suited.push((theta, value));
        if best
            .as_ref()
            .is_none_or(|b| value < b.value - 1e-12 * b.value.abs().max(1.0))
        {
            best = Some(team_tot(team, theta, value, &choices));
        }
    }
    let mut best = best?;
    best.examined = openings.len();
    // A stable sort by value keeps the earlier of equal values first.
    suited.retain(|&(theta, _)| theta != best.tot_s);
    suited.sort_by(|a, b| a.1.total_cmp(&b.1));
    suited.truncate(2);
    best.runners_up = suited;
    Some(best)
}

fn team_tot(team: &[MemberOptions], theta: f64, value: f64, choices: &[(usize, f64)]) -> TeamTot {
    let members: Vec<MemberChoice> = team
        .iter()
        .zip(choices)
        .map(|(m, &(k, cost))| MemberChoice {
            path: k,
            speed_mps: (m.paths[k].length_m / (theta - m.depart_s)).max(m.v_min),
            cost,
        })
        .collect();
    let earliest =
        |i: usize| team[i].depart_s + team[i].paths[members[i].path].length_m / team[i].v_max;
    let critical = (0..team.len())
        .max_by(|&a, &b| earliest(a).total_cmp(&earliest(b)).then(b.cmp(&a)))
        .unwrap_or(0);
    TeamTot {
        tot_s: theta,
        value,
        members,
        critical,
        runners_up: Vec::new(),
        examined: 0,
    }
}
