//! Replanning after a pop-up (paper §IV.B): the danger check, each member's new candidate
//! paths from its current state, and the team's TOT* matched again by the timing stage.
//!
//! Every replanner is one function from one [`Input`] (`local`: the chain of masses and the
//! scanning route; `global`: re-diffusion and the rebuilt roadmap), dispatched in [`run`];
//! [`new_paths`] chains them as `[sim] replan` asks and passes each path through the gate.
//! Adding a replanner is one [`Replanner`] variant, one function and one arm of [`run`].

mod global;
mod local;

pub use local::{chain_of_masses, scanning_route, span_inside};

use super::crew::Offer;
use super::track::Pose;
use super::{Event, EventKind};
use super::{Phase, Replanner, Sim, Strategies};
use crate::flyable::ease_corners;
use crate::gate::{Hazards, check_route, clear_as, flyable_to_entry};
use crate::geom::{Circle, KeepOut, Point, Polyline, depart};
use crate::plan::Plan;
use crate::refine::refine_replanned;
use crate::scenario::{Method, ReplanScope, ReplanStrategy, Scenario, TargetIx, Threat};
use crate::scenario::{ThreatIx, VehicleIx};
use crate::solve_log;
use std::time::Instant;

/// What every replanner is given: one vehicle's state, what is known now, and the pop-up.
pub struct Input<'a> {
    /// The scenario with every detected pop-up known.
    pub world: &'a Scenario,
    /// The scenario the plan was made for (its grid, for re-diffusion without a plan field).
    pub initial: &'a Scenario,
    /// The plan being flown.
    pub plan: &'a Plan,
    /// The vehicle replanned.
    pub vehicle: VehicleIx,
    /// Its target.
    pub target: TargetIx,
    /// Now, s.
    pub t_s: f64,
    /// Where the vehicle is and where it points.
    pub pose: Pose,
    /// Its remaining path, from `pose.at`.
    pub rest: Polyline,
    /// The pop-up that triggered the replanning.
    pub popup: &'a Threat,
    /// Every known critical area and obstacle (with the clearance margin).
    pub keep_out: &'a KeepOut,
}

impl Input<'_> {
    /// The vehicle's minimum turn radius, m.
    pub fn r_min_m(&self) -> f64 {
        self.world.vehicles()[self.vehicle].min_turn_radius_m
    }

    /// The vehicle and its pose, as [`super::state::state_scenario`] takes them.
    pub fn state(&self) -> (VehicleIx, Pose) {
        (self.vehicle, self.pose)
    }

    fn circle(&self) -> Circle {
        self.world.targets()[self.target].detection_circle()
    }

    /// `path` can be flown at the minimum turn radius from the current heading up to the
    /// entry point.
    fn flyable(&self, path: &Polyline) -> bool {
        flyable_leaving(self.pose.heading, Some(self.circle()), self.r_min_m(), path)
    }
}

/// The raw paths of one replanner for `input`, best first (not yet gated).
pub fn run(how: Replanner, input: &Input) -> Vec<Polyline> {
    match how {
        Replanner::ChainOfMasses => local::chain(input).into_iter().collect(),
        Replanner::Scanning => local::scan(input).into_iter().collect(),
        Replanner::Rediffusion => global::rediffusion(input).into_iter().collect(),
        Replanner::Voronoi => global::voronoi(input),
        // Not path finders: they re-time or reassign whole teams.
        Replanner::Reassignment | Replanner::Retime => Vec::new(),
    }
}

/// Which of a vehicle's new paths are wanted (see [`new_paths`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wanted {
    /// The first path the configured chain of replanners finds.
    First,
    /// Every path of every replanner in the chain.
    All,
    /// The paths of the plan's global method alone (re-diffusion for a field plan, the
    /// rebuilt roadmap otherwise).
    Global,
}

/// The replanners to try, in order: `[sim] replan` (`auto`: chain of masses, scanning route,
/// then the plan's global method), or the global method alone for [`Wanted::Global`].
fn chain(strategy: ReplanStrategy, method: Method, wanted: Wanted) -> Vec<Replanner> {
    let global = match method {
        Method::Field => Replanner::Rediffusion,
        _ => Replanner::Voronoi,
    };
    match (strategy, wanted) {
        (_, Wanted::Global) => vec![global],
        (ReplanStrategy::Auto, _) => vec![Replanner::ChainOfMasses, Replanner::Scanning, global],
        (ReplanStrategy::ChainOfMasses, _) => vec![Replanner::ChainOfMasses],
        (ReplanStrategy::Scanning, _) => vec![Replanner::Scanning],
        (ReplanStrategy::Rediffusion, _) => vec![Replanner::Rediffusion],
        (ReplanStrategy::Voronoi, _) => vec![Replanner::Voronoi],
    }
}

/// New paths for `input`'s vehicle around its pop-up, each with its replanner. Each path (a
/// graph or grid path with its corners too sharp for the turn radius eased, as the plan's
/// candidates are) begins with the turn from the vehicle's current heading, and counts only
/// when that whole path passes the gate: clear of everything known now (the detected pop-ups
/// included) and in the area. Within one replanner's paths the flyable ones come first.
pub fn new_paths(input: &Input, wanted: Wanted) -> Vec<(Polyline, Replanner)> {
    let strategy = input.initial.file().sim.replan;
    let hazards = Hazards::known(input.world);
    let r_min = input.r_min_m();
    // Easing keeps out of the pop-up's danger area too, which the replanners avoid.
    let ease_keep_out = input
        .keep_out
        .clone()
        .with_circles([input.popup.danger_circle()]);
    let gated = |p: Polyline, how: Replanner| {
        // The chain of masses and the scanning route are smooth where they bend round the
        // pop-up; easing would replace their arcs by chords the vehicle cuts inside.
        let graph = matches!(how, Replanner::Voronoi | Replanner::Rediffusion);
        let p = if graph {
            ease_corners(&p, r_min, &input.circle(), &ease_keep_out)
        } else {
            p
        };
        let p = depart(&p, input.pose.heading, r_min, clear_as(&hazards, &p));
        check_route(&hazards, &p)
            .is_empty()
            .then(|| (refined(input, &hazards, p), how))
    };
    let mut found = Vec::new();
    for how in chain(strategy, input.plan.method, wanted) {
        let (mut good, rest): (Vec<_>, Vec<_>) = run(how, input)
            .into_iter()
            .filter_map(|p| gated(p, how))
            .partition(|(p, _)| input.flyable(p));
        good.extend(rest);
        found.extend(good);
        if wanted == Wanted::First && !found.is_empty() {
            found.truncate(1);
            break;
        }
    }
    found
}

/// Offers that turn away from the pop-up first, for an affected member none of whose offers
/// flies clear: an arc at R_min from where the vehicle is, to the side away from the
/// pop-up's centre, then the global method's paths from the arc's end with the arc in front,
/// each whole offer through the gate. The turns tried grow by 30° up to 150° (a longer turn
/// runs into whatever lies on that side); the first whose offers include one that `clear`
/// accepts (the flight's dry run keeps out of every known keep-out) gives them all.
/// [found by the campaign on seeds 4600..5000: in cluttered-4642 U5 detected P31 1008 m
/// away, 407 m outside its critical circle and 26° right of its heading; every replanned
/// path went right, round the south of P31, and the turn onto it cut 171 m into the
/// critical area; a left turn of 109° would have ended inside R6.]
fn escape_offers(input: &Input, clear: impl Fn(&Polyline) -> bool) -> Vec<Offer> {
    let pose = input.pose;
    let ahead = Point::from_angle(pose.heading);
    let to_centre = input.popup.center_m - pose.at;
    // Away from the centre: right when it lies to the left, left otherwise.
    let away = if ahead.cross(to_centre) > 0.0 {
        -1.0
    } else {
        1.0
    };
    let hazards = Hazards::known(input.world);
    for degrees in [30.0f64, 60.0, 90.0, 120.0, 150.0] {
        let turn = away * degrees.to_radians();
        let arc = super::track::arc_points(pose.at, ahead, turn, input.r_min_m());
        let (Some(&end), true) = (
            arc.last(),
            check_route(&hazards, &Polyline::new(arc.clone())).is_empty(),
        ) else {
            continue;
        };
        let escaped = Input {
            pose: Pose {
                at: end,
                heading: pose.heading + turn,
            },
            rest: Polyline::new(vec![end, input.world.targets()[input.target].position_m]),
            ..*input
        };
        let offers: Vec<Offer> = new_paths(&escaped, Wanted::Global)
            .into_iter()
            .filter_map(|(path, how)| {
                let mut points = arc[..arc.len() - 1].to_vec();
                points.extend_from_slice(&path.points);
                let path = Polyline::new(points);
                check_route(&hazards, &path)
                    .is_empty()
                    .then_some(Offer { path, how })
            })
            .collect();
        if offers.iter().any(|o| clear(&o.path)) {
            return offers;
        }
    }
    Vec::new()
}

/// `path`, a gated replanned path, refined by convex programs when `[planner.refine]` is
/// enabled ([`refine_replanned`]): the refined path when it passes the same gate and is still
/// flyable when the seed was, else `path`.
fn refined(input: &Input, hazards: &Hazards, path: Polyline) -> Polyline {
    let opts = &input.initial.planner().refine;
    if !opts.enabled {
        return path;
    }
    let out = refine_replanned(
        input.world,
        &input.world.vehicles()[input.vehicle],
        &input.world.targets()[input.target],
        &path,
        input.pose.heading,
        input.popup.danger_circle(),
        opts,
    );
    let keeps = check_route(hazards, &out.path).is_empty()
        && (input.flyable(&out.path) || !input.flyable(&path));
    if keeps { out.path } else { path }
}

/// `path` can be flown at `r_min_m` leaving at `heading` (rad) up to its entry into
/// `circle` (a corner that cannot is cut short in flight, through whatever lies inside it).
pub(super) fn flyable_leaving(
    heading: f64,
    circle: Option<Circle>,
    r_min_m: f64,
    path: &Polyline,
) -> bool {
    let heading = Some(Point::from_angle(heading));
    circle.is_none_or(|c| flyable_to_entry(path, &c, heading, r_min_m))
}

impl Sim<'_> {
    /// Danger check, then new paths for every vehicle whose remaining path enters the
    /// pop-up's danger area, and TOT* matched again for their teams by the timing stage
    /// (`[sim] replan_scope`: with `team` every flying member of those teams gets a new
    /// candidate set, with `affected` only the affected vehicles get a new path).
    pub(super) fn replan(&mut self, threat: ThreatIx) {
        let subject = format!("{} at {:.0} s", self.world.threats()[threat].id, self.t);
        solve_log::about(&subject, || self.replan_around(threat));
    }

    /// [`Self::replan`] without its solve-log subject.
    fn replan_around(&mut self, threat: ThreatIx) {
        let t0 = Instant::now();
        let popup = self.world.threats()[threat].clone();
        let danger = popup.danger_circle();
        let affected: Vec<VehicleIx> = VehicleIx::all(self.flights.len())
            .filter(|&v| self.flights[v].phase == Phase::Flying)
            .filter(|&v| self.flights[v].remaining().hits_circle(&danger))
            .collect();
        self.events.push(Event {
            t_s: self.t,
            kind: EventKind::DangerCheck {
                threat,
                vehicles: affected.clone(),
            },
        });
        if affected.is_empty() {
            self.events.push(Event {
                t_s: self.t,
                kind: EventKind::NoReplanNeeded { threat },
            });
            return;
        }
        let mut teams: Vec<usize> = affected.iter().filter_map(|&v| self.team_of(v)).collect();
        teams.sort_unstable();
        teams.dedup();
        let scope = self.scenario.file().sim.replan_scope;
        let (mut vehicles, mut strategies, mut tots) = (Vec::new(), Vec::new(), Vec::new());
        for k in teams {
            if let Some((members, used, tot)) = self.replan_team(k, &popup, &affected, scope) {
                vehicles.extend(members);
                strategies.extend(used);
                tots.push((self.teams[k].target, tot));
            }
        }
        if strategies.is_empty() {
            return; // every affected vehicle was sent home (logged as `returned`)
        }
        vehicles.sort_unstable();
        self.push_replanned(vehicles, Strategies::new(strategies), t0, tots);
    }

    /// The paths offered to flying member `v` after `popup`, by `scope`: with `team` the
    /// affected get every replanner's path and the others their current path and the global
    /// method's; with `affected` the affected get the first path found and the others keep
    /// theirs. Unfiltered: see [`Sim::filtered`] (offers whose flight from here would enter a
    /// known critical area or obstacle, then offers into the pop-up's danger area, the danger
    /// check's own rule, then offers not flyable from here count only when the member has no
    /// other).
    fn offers(
        &self,
        v: VehicleIx,
        popup: &Threat,
        affected: &[VehicleIx],
        scope: ReplanScope,
    ) -> Vec<Offer> {
        let hit = affected.contains(&v);
        let wanted = match (scope, hit) {
            (ReplanScope::Team, true) => Wanted::All,
            (ReplanScope::Team, false) => Wanted::Global,
            (ReplanScope::Affected, true) => Wanted::First,
            (ReplanScope::Affected, false) => return vec![self.kept(v)],
        };
        let Some(target) = self.flights[v].target else {
            return Vec::new();
        };
        let keep_out = self.world.known_keep_out();
        let input = Input {
            world: &self.world,
            initial: self.scenario,
            plan: self.plan,
            vehicle: v,
            target,
            t_s: self.t,
            pose: self.flights[v].pose,
            rest: self.flights[v].remaining(),
            popup,
            keep_out: &keep_out,
        };
        let mut offers: Vec<Offer> = new_paths(&input, wanted)
            .into_iter()
            .map(|(path, how)| Offer { path, how })
            .collect();
        if hit && !offers.iter().any(|o| self.flies_clear(v, &o.path)) {
            offers.extend(escape_offers(&input, |p| self.flies_clear(v, p)));
        }
        if !hit {
            offers.insert(0, self.kept(v));
        }
        distinct(offers)
    }

    /// `offers` of member `v` filtered, each filter applying only when some offer passes it.
    fn filtered(
        &self,
        v: VehicleIx,
        popup: &Threat,
        offers: Vec<Offer>,
        flyable_first: bool,
    ) -> Vec<Offer> {
        // The filters in order of what matters most: flown from here (the tracking law's own
        // track), the offer keeps out of every known critical area and obstacle; it keeps out
        // of the pop-up's danger area; it can be flown at R_min (else timing relaxes the
        // radius, see `in_flight_vehicles`, and the flight rounds the corner wider).
        // With `flyable_first`, the last two swap (a team whose offers out of the danger area
        // cannot be timed at R_min tries again).
        // Each test runs once per offer (the first is a dry run of the flight).
        let danger = popup.danger_circle();
        let mut judged: Vec<(Offer, [bool; 3])> = offers
            .into_iter()
            .map(|o| {
                let passes = [
                    self.flies_clear(v, &o.path),
                    !o.path.hits_circle(&danger),
                    self.flyable_from_here(v, &o.path),
                ];
                (o, passes)
            })
            .collect();
        let order = if flyable_first { [0, 2, 1] } else { [0, 1, 2] };
        for rule in order {
            if judged.iter().any(|(_, passes)| passes[rule]) {
                judged.retain(|(_, passes)| passes[rule]);
            }
        }
        judged.into_iter().map(|(o, _)| o).collect()
    }

    /// New paths and TOT* for team `k` after `popup`: the offers of its flying members by
    /// `scope`, matched by the timing stage. With `team`, when timing finds no common time
    /// over the full sets, the `affected` offers are tried; then (either scope) the offers
    /// that put flyability before the danger area. When that fails too, the affected
    /// members fly their first new path; TOT* stays (the status says so when they miss it),
    /// unless the members' tracks cannot make it and can meet at another time, the nearest
    /// of which it moves to ([`Sim::tot_on_tracks`]). An
    /// affected member with no path around the pop-up is sent home. Returns the members
    /// given paths, the replanners used and TOT*, or `None` when none is left flying.
    fn replan_team(
        &mut self,
        k: usize,
        popup: &Threat,
        affected: &[VehicleIx],
        scope: ReplanScope,
    ) -> Option<(Vec<VehicleIx>, Vec<Replanner>, f64)> {
        let mut members = self.flying_members(k);
        let mut raw: Vec<Vec<Offer>> = members
            .iter()
            .map(|&v| self.offers(v, popup, affected, scope))
            .collect();
        for (&v, o) in members.iter().zip(&raw) {
            if o.is_empty() {
                self.send_home(v, "no path around the pop-up threat");
            }
        }
        let keep: Vec<bool> = raw.iter().map(|o| !o.is_empty()).collect();
        let mut flags = keep.iter();
        members.retain(|_| *flags.next().unwrap_or(&false));
        raw.retain(|o| !o.is_empty());
        if members.is_empty() {
            return None;
        }
        let filter_all = |sim: &Self, sets: &[Vec<Offer>], flyable_first: bool| {
            members
                .iter()
                .zip(sets)
                .map(|(&v, o)| sim.filtered(v, popup, o.clone(), flyable_first))
                .collect::<Vec<_>>()
        };
        let mut offers = filter_all(self, &raw, false);
        let target = self.teams[k].target;
        let mut matched = self.rematch_team(&members, target, &offers);
        // The offer sets timed so far (each failed): timing the same set again would fail the
        // same way [mixed-3356: the flyable-first filter kept the first set, and timing it
        // again cost 4 of one replanning's 12 s of stretch programs].
        let mut tried = vec![offers.clone()];
        // When timing finds no common time, the narrower sets (`team` scope) and then the same
        // sets filtered with flyability before the danger area are tried.
        for attempt in 0..2 {
            if matched.is_ok() {
                break;
            }
            let other = match attempt {
                0 if scope == ReplanScope::Team => {
                    let narrow: Vec<Vec<Offer>> = members
                        .iter()
                        .map(|&v| self.offers(v, popup, affected, ReplanScope::Affected))
                        .collect();
                    filter_all(self, &narrow, false)
                }
                0 => continue,
                _ => filter_all(self, &raw, true),
            };
            if tried.contains(&other) {
                continue;
            }
            tried.push(other.clone());
            if other.iter().all(|o| !o.is_empty()) {
                let timed = self.rematch_team(&members, target, &other);
                if timed.is_ok() {
                    (matched, offers) = (timed, other);
                }
            }
        }
        let (used, tot) = match matched {
            Ok(r) => {
                // The replanners that made new paths (`retime` alone when every member keeps
                // its path).
                let mut used: Vec<Replanner> = r.paths.iter().map(|(_, how)| *how).collect();
                if used.iter().any(|&h| h != Replanner::Retime) {
                    used.retain(|&h| h != Replanner::Retime);
                }
                for (&v, (path, _)) in members.iter().zip(r.paths) {
                    self.set_path(v, path);
                }
                self.teams[k].tot_s = r.tot_s;
                (used, r.tot_s)
            }
            Err(_) => {
                let mut used = Vec::new();
                for (&v, o) in members.iter().zip(&offers) {
                    if affected.contains(&v) {
                        self.set_path(v, o[0].path.clone());
                        used.push(o[0].how);
                    }
                }
                let old = self.teams[k].tot_s;
                let paths: Vec<Polyline> = members
                    .iter()
                    .map(|&v| self.flights[v].remaining())
                    .collect();
                let tot = self
                    .tot_on_tracks(target, &members, &paths, old)
                    .unwrap_or(old);
                self.teams[k].tot_s = tot;
                (used, tot)
            }
        };
        Some((members, used, tot))
    }

    /// [`flyable_leaving`] for flying vehicle `v` from its current heading to its target.
    pub(super) fn flyable_from_here(&self, v: VehicleIx, path: &Polyline) -> bool {
        let r_min = self.vehicle(v).min_turn_radius_m;
        flyable_leaving(
            self.flights[v].pose.heading,
            self.target_circle(v),
            r_min,
            path,
        )
    }
}

/// `offers` with every path that an earlier offer already has left out (the first offer of a
/// path keeps its replanner). The rebuilt roadmap's k paths can coincide once eased from the
/// vehicle's position, and timing a path again repeats its stretch programs [mixed-3356: five
/// of seven offers were one path, and timing them took 6 of a replanning's 11 s].
fn distinct(offers: Vec<Offer>) -> Vec<Offer> {
    let mut kept: Vec<Offer> = Vec::with_capacity(offers.len());
    for o in offers {
        if kept.iter().all(|k| k.path != o.path) {
            kept.push(o);
        }
    }
    kept
}
