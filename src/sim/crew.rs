//! The team's side of replanning in flight: TOT* matched again by the timing stage over the
//! paths each member is offered, from where everyone is now (paper §IV.B: "in the same manner
//! as the initial path planning, the best appropriate path set is determined"). The
//! simulation keeps no timing rules of its own: stretching, loiter orbits, entry spreading,
//! the speed reserve and the final gate are the timing stage's.

use super::Replanner;
use crate::candidates::{Candidate, Source, normalise_costs};
use crate::geom::Polyline;
use crate::scenario::{Scenario, TargetIx};
use crate::timing::{TeamStatus, coordinate};

/// One path offered to a team member in flight, and the replanner that made it.
#[derive(Debug, Clone)]
pub struct Offer {
    /// From the member's position to its target, m.
    pub path: Polyline,
    /// Where it came from ([`Replanner::Retime`]: the member's current path).
    pub how: Replanner,
}

/// What the timing stage made of a team's offers.
#[derive(Debug, Clone)]
pub struct Rematched {
    /// TOT*, s from the common epoch.
    pub tot_s: f64,
    /// Per member, in the order of the offers: its timed path (stretched or with a loiter
    /// orbit where it must wait) and the replanner of the offer chosen.
    pub paths: Vec<(Polyline, Replanner)>,
}

/// Times one team. `state` is the situation now: its vehicles are the team's flying members
/// (in the order of `offers`, departing now from where they are, the way they point) and its
/// only target is the team's. `offers[k]` are member k's paths. The criterion, weights and
/// rules are those of the initial plan (`[planner.timing]`). Err: why no common time exists.
pub fn rematch(state: &Scenario, offers: &[Vec<Offer>]) -> Result<Rematched, String> {
    let target = &state.targets()[0];
    let radars = state.known_radars();
    let mut table = Vec::new();
    let mut made_by = Vec::new();
    for (k, member) in offers.iter().enumerate() {
        let vehicle = &state.vehicles()[k];
        let mut set: Vec<Candidate> = member
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let source = Source::InFlight(i as u32 + 1);
                Candidate::new(vehicle, target, source, o.path.clone(), &radars)
            })
            .collect();
        normalise_costs(&mut set, state.planner().lambda);
        table.extend(set);
        made_by.extend(member.iter().map(|o| o.how));
    }
    let assigned = vec![Some(TargetIx(0)); offers.len()];
    let (teams, _) = coordinate(state, &table, &assigned);
    let team = teams.into_iter().next().ok_or("no member to time")?;
    let (TeamStatus::Ok, Some(tot_s)) = (team.status, team.tot_s) else {
        let last = team
            .rejected
            .last()
            .map_or(String::new(), |r| format!(" ({r})"));
        return Err(format!("{}{last}", team.status.as_str()));
    };
    let mut paths = vec![None; offers.len()];
    for m in team.members {
        paths[m.vehicle.0] = Some((m.path, made_by[m.candidate]));
    }
    let paths = paths
        .into_iter()
        .collect::<Option<Vec<_>>>()
        .ok_or("a member was left without a timed path")?;
    Ok(Rematched { tot_s, paths })
}
