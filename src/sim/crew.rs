//! The team's side of replanning in flight: TOT* matched again by the timing stage over the
//! paths each member is offered, from where everyone is now (paper §IV.B: "in the same manner
//! as the initial path planning, the best appropriate path set is determined"). The
//! simulation keeps no timing rules of its own: stretching, loiter orbits, entry spreading,
//! the speed reserve and the final gate are the timing stage's.

use super::{Phase, Replanner, Sim, SimTeam, Strategies};
use crate::candidates::{Candidate, Source, normalise_costs};
use crate::cost::TimeWindow;
use crate::geom::Polyline;
use crate::scenario::{Method, Scenario, TargetIx, VehicleIx};
use crate::solve_log;
use crate::timing::{TeamStatus, coordinate};
use std::time::Instant;

/// One path offered to a team member in flight, and the replanner that made it.
#[derive(Debug, Clone, PartialEq)]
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
    let (teams, _) = coordinate(state, &table, &assigned, &[]);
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

impl Sim<'_> {
    /// The member's current path from where it is, offered as it stands.
    pub(super) fn kept(&self, v: VehicleIx) -> Offer {
        Offer {
            path: self.flights[v].remaining(),
            how: Replanner::Retime,
        }
    }

    /// The rest of the dropped vehicle's team carries on if it is still large enough, else
    /// every vehicle still flying is reassigned from where it is (Voronoi roadmap: fast).
    pub(super) fn after_dropout(&mut self, v: VehicleIx) {
        let subject = format!("{} dropout at {:.0} s", self.vehicle(v).id, self.t);
        solve_log::about(&subject, || self.carry_on_without(v));
    }

    /// [`Self::after_dropout`] without its solve-log subject.
    fn carry_on_without(&mut self, v: VehicleIx) {
        let Some(k) = self.team_of(v) else {
            return;
        };
        let target = self.teams[k].target;
        let flying = self.flying_members(k);
        if flying.len() as u32 >= self.scenario.targets()[target].team_min {
            let t0 = Instant::now();
            let offers: Vec<Vec<Offer>> = flying.iter().map(|&v| vec![self.kept(v)]).collect();
            // Timing matches TOT* again over the members' current paths; without a common
            // time they keep flying to the old one.
            if let Ok(r) = self.rematch_team(&flying, target, &offers) {
                for (&v, (path, _)) in flying.iter().zip(r.paths) {
                    self.set_path(v, path);
                }
                self.teams[k].tot_s = r.tot_s;
            }
            let tots = vec![(target, self.teams[k].tot_s)];
            self.push_replanned(flying, Strategies::new(vec![Replanner::Retime]), t0, tots);
            return;
        }
        self.reassign();
    }

    /// Every vehicle still available (flying, or idle at its start) replanned from its
    /// current state by the whole planner.
    fn reassign(&mut self) {
        let t0 = Instant::now();
        let flying: Vec<VehicleIx> = VehicleIx::all(self.flights.len())
            .filter(|&v| matches!(self.flights[v].phase, Phase::Flying | Phase::Idle))
            .collect();
        let unreached: Vec<TargetIx> = self
            .teams
            .iter()
            .filter(|t| {
                t.members
                    .iter()
                    .all(|&m| self.flights[m].arrival_s.is_none())
            })
            .map(|t| t.target)
            .collect();
        let replanned = self
            .state_scenario(&flying, &unreached)
            .map(|s| crate::plan::plan(&s, Method::Voronoi));
        let Some(p) = replanned.filter(|p| p.ok()) else {
            for v in flying {
                if self.flights[v].phase == Phase::Flying {
                    self.send_home(
                        v,
                        "its team fell below its minimum size and no reassignment exists",
                    );
                }
            }
            return;
        };
        // Map the sub-scenario's positions back (its vehicles are `flying`, its targets
        // `unreached`, in order).
        self.teams.retain(|t| !unreached.contains(&t.target));
        let mut tots = Vec::new();
        for team in &p.teams {
            let target = unreached[team.target.0];
            let tot = team.tot_s.unwrap_or(self.t);
            let members: Vec<VehicleIx> =
                team.members.iter().map(|m| flying[m.vehicle.0]).collect();
            for (m, &v) in team.members.iter().zip(&members) {
                self.flights[v].target = Some(target);
                self.flights[v].phase = Phase::Flying;
                self.set_path(v, m.path.clone());
            }
            self.teams.push(SimTeam {
                target,
                tot_s: tot,
                members,
            });
            tots.push((target, tot));
        }
        let sent: Vec<VehicleIx> = p
            .teams
            .iter()
            .flat_map(|t| t.members.iter().map(|m| flying[m.vehicle.0]))
            .collect();
        for &v in flying.iter().filter(|v| !sent.contains(v)) {
            if self.flights[v].phase == Phase::Flying {
                self.send_home(v, "not needed by the reassignment");
            }
        }
        self.push_replanned(
            sent,
            Strategies::new(vec![Replanner::Reassignment]),
            t0,
            tots,
        );
    }

    /// TOT* of `members` (flying to `target`) matched by the timing stage over `offers`,
    /// from the current state, and checked against the tracks the members will fly
    /// ([`Self::tot_on_tracks`]: moved when a track cannot make it, Err when the tracks
    /// cannot meet). A vehicle inside the clearance margin (tracking may put it there) cannot
    /// keep the margin: its state is then timed without it.
    pub(super) fn rematch_team(
        &self,
        members: &[VehicleIx],
        target: TargetIx,
        offers: &[Vec<Offer>],
    ) -> Result<Rematched, String> {
        let state = self
            .state_scenario(members, &[target])
            .ok_or("the current state is not a valid scenario")?;
        let state = self
            .popups_as_danger(&state, members, offers)
            .unwrap_or(state);
        let timed = rematch(
            &self.in_flight_vehicles(&state, members, offers, 1.0),
            offers,
        );
        let timed = match timed {
            // The timing stage's own changes (stretching, a spread entry point) may sharpen a
            // corner of an offer flyable as it stands: timed once more at a radius the flight
            // rounds wider, the time-to-go law absorbing the difference.
            Err(why) if why.starts_with("turn_radius") => rematch(
                &self.in_flight_vehicles(&state, members, offers, RETRY_RADIUS_SHARE),
                offers,
            ),
            timed => timed,
        };
        let mut r = timed?;
        let paths: Vec<Polyline> = r.paths.iter().map(|(p, _)| p.clone()).collect();
        r.tot_s = self
            .tot_on_tracks(target, members, &paths, r.tot_s)
            .ok_or("tracks: flown as tracked, the timed paths cannot meet at one time")?;
        Ok(r)
    }

    /// TOT* for `members` flying `paths` to `target` from where they are, `tot` the time they
    /// were timed for. Each member's speed envelope reaches a window of times along the track
    /// it flies to its detection circle ([`Self::track_to_entry_m`]: a corner or orbit
    /// tighter than it can turn is flown wider, so the track can be longer than the path).
    /// `tot` stays when it lies in every window, when a member of the team has arrived, or
    /// when a track does not reach its circle; otherwise TOT* moves to the nearest time in
    /// every window, [`ENVELOPE_MARGIN`] inside each end, and `None` when the windows do not
    /// meet. [found by the campaigns: mixed-3356, U1 alone for T1 and 6 s from its circle
    /// when P12 appeared, was offered only paths with corners tighter than R_min; it flew the
    /// first, too short for the old TOT* even at v_min, and arrived 2 s early. teams-5094
    /// under the paper pop-up model: U5, not yet departed, was timed at a radius below its
    /// R_min for an escape corner, and its loiter at that radius, flown wider, made its track
    /// 0.9 km longer than its path: it could not arrive before 214 s, and U6 not after 206 s.]
    pub(super) fn tot_on_tracks(
        &self,
        target: TargetIx,
        members: &[VehicleIx],
        paths: &[Polyline],
        tot: f64,
    ) -> Option<f64> {
        let arrived = self.teams.iter().filter(|t| t.target == target).any(|t| {
            t.members
                .iter()
                .any(|&m| self.flights[m].phase == Phase::Arrived)
        });
        if arrived {
            return Some(tot);
        }
        let mut windows = Vec::with_capacity(members.len());
        for (&v, path) in members.iter().zip(paths) {
            let Some(left) = self.track_to_entry_m(v, path) else {
                return Some(tot);
            };
            let departs = self.t.max(self.vehicle(v).start_s);
            windows.push((departs, left, self.vehicle(v).speed_mps));
        }
        let meet = |margin: f64| {
            windows.iter().fold(
                (f64::NEG_INFINITY, f64::INFINITY),
                |(lo, hi), &(departs, left, speed)| {
                    let w = TimeWindow::new(
                        left,
                        speed.min * (1.0 + margin),
                        speed.max * (1.0 - margin),
                    );
                    (lo.max(departs + w.earliest_s), hi.min(departs + w.latest_s))
                },
            )
        };
        let (lo, hi) = meet(0.0);
        if (lo..=hi).contains(&tot) {
            return Some(tot);
        }
        let (lo, hi) = meet(ENVELOPE_MARGIN);
        (lo <= hi).then(|| tot.clamp(lo, hi))
    }
}

/// Share of each end of a member's speed envelope that [`Sim::tot_on_tracks`] keeps in
/// hand when it moves TOT*: the time-to-go law steers its speed by the reference's length,
/// not the track's, and needs room to make up the difference.
const ENVELOPE_MARGIN: f64 = 0.02;

/// Share of the minimum turn radius a team is timed at once more when the timing stage's own
/// changes to the offers broke the turn radius.
const RETRY_RADIUS_SHARE: f64 = 0.9;
