//! Flying the plan (paper §III.C, §IV.B): fixed-step unicycle flight of every member along its
//! timed path, pop-up threats sensed within `sensor_range_m` (once they have appeared) and
//! shared with everyone at once, replanning, re-timing so the team still arrives together,
//! drop-outs, and an event log.
//!
//! Speed follows a time-to-go law: v = (reference length left to the entry point)/(TOT* − t),
//! clamped to the envelope, so a member that gained or lost ground (fillets, replanning)
//! still arrives at TOT*. Replanning is instantaneous in simulated time; its wall time is
//! reported per event. Nothing here is random: the same scenario gives the same simulation.

mod crew;
mod log;
pub mod replan;
pub mod track;

use crate::flyable::ease_corners;
use crate::gate::{Hazards, check_route, clear_as, turn_ok};
use crate::geom::{Circle, KeepOut, Point, Polyline, depart, flyable_radius_leaving};
use crate::plan::Plan;
use crate::progress::{Meter, Task};
use crate::scenario::{
    Method, ReplanScope, ReplanStrategy, Scenario, TargetIx, Threat, ThreatIx, VehicleIx,
};
use crew::Offer;
pub use log::{Event, EventKind, Replanner, SimStatus, SimTeam, Simulation, Strategies};
use replan::{chain_of_masses, scanning_route};
use std::time::Instant;
use track::{Pose, Reference};

/// A vehicle's situation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Not part of any team.
    Idle,
    /// On its way.
    Flying,
    /// Inside its target's detection circle.
    Arrived,
    /// Sent home (no path, or its team fell apart).
    Returned,
    /// Left the mission (a configured drop-out).
    DroppedOut,
}

/// One vehicle's flight.
#[derive(Debug, Clone)]
pub struct Flight {
    /// Index in the scenario.
    pub vehicle: VehicleIx,
    /// Target index while in a team.
    pub target: Option<TargetIx>,
    /// Where it is in the mission.
    pub phase: Phase,
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// Positions at `t_s`, m.
    pub xy_m: Vec<Point>,
    /// First time inside the detection circle, s.
    pub arrival_s: Option<f64>,
    /// The path it was given at the start.
    pub initial_path: Polyline,
    /// The path it follows now (start of the latest plan to its target).
    pub path: Polyline,
    pose: Pose,
    reference: Reference,
    progress: usize,
    entry_s: f64,
    cross_track: CrossTrack,
}

/// How closely a vehicle followed its plan: the distance of each flown sample from the path
/// it was following then (the corners' fillets included, so a plan with sharp corners shows).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CrossTrack {
    /// Samples measured (while flying).
    pub samples: usize,
    /// Σ distance², m².
    sum_sq_m2: f64,
    /// Largest distance, m.
    pub max_m: f64,
}

impl CrossTrack {
    fn add(&mut self, d: f64) {
        self.samples += 1;
        self.sum_sq_m2 += d * d;
        self.max_m = self.max_m.max(d);
    }

    /// Root mean square distance, m (0 without samples).
    pub fn rms_m(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            (self.sum_sq_m2 / self.samples as f64).sqrt()
        }
    }
}

impl Flight {
    /// Cross-track distance between the planned and the flown path.
    pub fn cross_track(&self) -> CrossTrack {
        self.cross_track
    }
}

/// Which of a vehicle's new paths are wanted (see `Sim::new_paths`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Wanted {
    First,
    All,
    Global,
}

// The flights by vehicle, in a Vec or a slice of one.
impl std::ops::Index<VehicleIx> for [Flight] {
    type Output = Flight;
    fn index(&self, v: VehicleIx) -> &Flight {
        &self[v.0]
    }
}

impl std::ops::IndexMut<VehicleIx> for [Flight] {
    fn index_mut(&mut self, v: VehicleIx) -> &mut Flight {
        &mut self[v.0]
    }
}

impl std::ops::Index<VehicleIx> for Vec<Flight> {
    type Output = Flight;
    fn index(&self, v: VehicleIx) -> &Flight {
        &self.as_slice()[v]
    }
}

impl std::ops::IndexMut<VehicleIx> for Vec<Flight> {
    fn index_mut(&mut self, v: VehicleIx) -> &mut Flight {
        &mut self.as_mut_slice()[v]
    }
}

/// Flies `plan` over `scenario` (the same scenario the plan was made for).
///
/// ```
/// use coplan::prelude::*;
/// let s = Scenario::paper()?;
/// let sim = simulate(&s, &plan(&s, Method::Voronoi));
/// // The paper's pop-up P1 is detected and the path through it replanned.
/// let detected = sim.events.iter().any(|e| matches!(e.kind, EventKind::PopupDetected { .. }));
/// assert!(detected && sim.status.is_ok(), "{}", sim.status);
/// # Ok::<(), coplan::Error>(())
/// ```
pub fn simulate(scenario: &Scenario, plan: &Plan) -> Simulation {
    let t0 = Instant::now();
    let mut sim = Sim::new(scenario, plan);
    let (budget, limit) = (sim.step_budget(), scenario.file().limits.max_sim_steps);
    if budget > limit {
        let mut out = sim.finish();
        out.status = SimStatus::NotFlown(format!(
            "not flown: the mission may take {budget:.3e} integration steps, more than [limits] max_sim_steps = {limit:.3e}; raise [sim] dt_s, lower substeps, or raise the limit"
        ));
        return out;
    }
    sim.run();
    let mut out = sim.finish();
    out.wall_ms = t0.elapsed().as_secs_f64() * 1e3;
    out
}

struct Sim<'a> {
    scenario: &'a Scenario,
    plan: &'a Plan,
    /// The scenario with every detected pop-up made known.
    world: Scenario,
    flights: Vec<Flight>,
    teams: Vec<SimTeam>,
    events: Vec<Event>,
    detected: Vec<bool>,
    dropped: Vec<bool>,
    min_clearance: Vec<f64>,
    t: f64,
}

impl<'a> Sim<'a> {
    fn new(scenario: &'a Scenario, plan: &'a Plan) -> Self {
        let n = scenario.vehicles().len();
        let mut flights: Vec<Flight> = VehicleIx::all(n)
            .map(|v| {
                let start = scenario.vehicles()[v].start_m;
                idle_flight(v, start, heading_of(scenario, v, None))
            })
            .collect();
        let mut teams = Vec::new();
        for t in plan.teams.iter().filter(|t| t.tot_s.is_some()) {
            for m in &t.members {
                let f = &mut flights[m.vehicle];
                f.target = Some(t.target);
                f.phase = Phase::Flying;
                f.initial_path = m.path.clone();
                f.pose.heading = heading_of(scenario, m.vehicle, Some(&m.path));
            }
            teams.push(SimTeam {
                target: t.target,
                tot_s: t.tot_s.unwrap_or(0.0),
                members: t.members.iter().map(|m| m.vehicle).collect(),
            });
        }
        let mut sim = Self {
            scenario,
            plan,
            world: scenario.clone(),
            flights,
            teams,
            events: Vec::new(),
            detected: vec![false; scenario.threats().len()],
            dropped: vec![false; scenario.sim_dropouts().len()],
            min_clearance: vec![f64::INFINITY; scenario.threats().len()],
            t: 0.0,
        };
        for v in VehicleIx::all(n) {
            if sim.flights[v].phase == Phase::Flying {
                let path = sim.flights[v].initial_path.clone();
                sim.set_path(v, path);
            }
        }
        sim
    }

    fn vehicle(&self, v: VehicleIx) -> &crate::scenario::Vehicle {
        &self.scenario.vehicles()[v]
    }

    /// Gives `v` a new path from where it is (the reference restarts at its first point).
    fn set_path(&mut self, v: VehicleIx, path: Polyline) {
        let r_min = self.vehicle(v).min_turn_radius_m;
        let circle = self.target_circle(v);
        // The corner at the entry point stays sharp: its fillet would cross the detection
        // circle before the entry point, and the vehicle would arrive early.
        let keep_out = self.world.known_keep_out().with_circles(circle);
        let reference = Reference::clear_of(&path, r_min, &keep_out);
        let entry_s = circle
            .and_then(|c| reference.polyline().first_entry(&c))
            .map_or(reference.length(), |(_, s)| s);
        let f = &mut self.flights[v];
        f.reference = reference;
        f.progress = 0;
        f.entry_s = entry_s;
        f.path = path;
    }

    fn target_circle(&self, v: VehicleIx) -> Option<Circle> {
        let t = self.flights[v].target?;
        Some(self.scenario.targets()[t].detection_circle())
    }

    fn team_of(&self, v: VehicleIx) -> Option<usize> {
        self.teams.iter().position(|t| t.members.contains(&v))
    }

    fn run(&mut self) {
        let o = &self.scenario.file().sim;
        let (dt, sub) = (o.dt_s, o.substeps.max(1));
        let h = dt / f64::from(sub);
        let t_max = self.t_max();
        self.record();
        // Time as a step count times h, so it always advances (t += h stalls for tiny h).
        let mut step: u64 = 0;
        let meter = Meter::start(Task::Simulation, t_max.ceil() as u64);
        while self.flights.iter().any(|f| f.phase == Phase::Flying) && self.t < t_max {
            for _ in 0..sub {
                self.advance(h);
                step += 1;
                self.t = step as f64 * h;
                self.dropouts();
                self.sense();
            }
            self.record();
            meter.set(self.t as u64, || {
                let flying = self.flights.iter().filter(|f| f.phase == Phase::Flying);
                format!("t = {:.0} s, {} flying", self.t, flying.count())
            });
        }
    }

    /// When the simulation stops at the latest, s: three times the latest TOT* plus ten
    /// minutes.
    fn t_max(&self) -> f64 {
        self.teams.iter().map(|t| t.tot_s).fold(0.0, f64::max) * 3.0 + 600.0
    }

    /// Integration steps the flight may take at most, all vehicles together.
    fn step_budget(&self) -> f64 {
        let o = &self.scenario.file().sim;
        self.t_max() / (o.dt_s / f64::from(o.substeps.max(1))) * self.flights.len() as f64
    }

    /// Records a sample of every vehicle still flying or arrived this step.
    fn record(&mut self) {
        let t = self.t;
        for f in &mut self.flights {
            if f.phase == Phase::Flying || f.t_s.is_empty() {
                f.t_s.push(t);
                f.xy_m.push(f.pose.at);
            }
            if f.phase == Phase::Flying {
                f.cross_track.add(f.path.distance_to(f.pose.at));
            }
        }
    }

    fn advance(&mut self, h: f64) {
        let l = self.scenario.file().sim.tracking_length_m;
        for v in VehicleIx::all(self.flights.len()) {
            let depart = self.vehicle(v).start_s;
            if self.flights[v].phase != Phase::Flying || self.t < depart {
                continue;
            }
            let (vmin, vmax) = (self.vehicle(v).speed_mps.min, self.vehicle(v).speed_mps.max);
            let r_min = self.vehicle(v).min_turn_radius_m;
            let tot = self.team_of(v).map_or(self.t, |k| self.teams[k].tot_s);
            let f = &mut self.flights[v];
            f.progress = f.reference.progress(f.pose.at, f.progress, 40);
            let left = (f.entry_s - f.reference.s[f.progress]).max(0.0);
            let to_go = tot - self.t;
            let speed = if to_go > 1e-6 {
                (left / to_go).clamp(vmin, vmax)
            } else {
                vmax
            };
            let omega = track::turn_rate(f.pose, speed, &f.reference, f.progress, l, r_min);
            f.pose = track::step(f.pose, speed, omega, h);
            let at = f.pose.at;
            // A pop-up's area counts from the moment it appears.
            let now = self.t + h;
            for (k, threat) in self.scenario.threats().iter().enumerate() {
                if threat.known || now >= threat.appears_s {
                    let c = at.distance(threat.center_m) - threat.critical_radius_m;
                    self.min_clearance[k] = self.min_clearance[k].min(c);
                }
            }
            if self.target_circle(v).is_some_and(|c| c.contains(at)) {
                let f = &mut self.flights[v];
                f.phase = Phase::Arrived;
                f.arrival_s = Some(self.t + h);
                // The track ends with its first sample inside the circle.
                f.t_s.push(self.t + h);
                f.xy_m.push(at);
                let target = f.target.unwrap_or(TargetIx(0));
                self.events.push(Event {
                    t_s: self.t + h,
                    kind: EventKind::Arrived { vehicle: v, target },
                });
            }
        }
    }

    fn dropouts(&mut self) {
        let due: Vec<(usize, VehicleIx)> = self
            .scenario
            .sim_dropouts()
            .iter()
            .enumerate()
            .filter(|(k, d)| !self.dropped[*k] && d.1 <= self.t)
            .map(|(k, d)| (k, d.0))
            .collect();
        for (k, v) in due {
            self.dropped[k] = true;
            if self.flights[v].phase != Phase::Flying {
                continue;
            }
            self.flights[v].phase = Phase::DroppedOut;
            self.events.push(Event {
                t_s: self.t,
                kind: EventKind::DroppedOut { vehicle: v },
            });
            self.after_dropout(v);
        }
    }

    /// The rest of the dropped vehicle's team carries on if it is still large enough, else
    /// every vehicle still flying is reassigned from where it is (Voronoi roadmap: fast).
    fn after_dropout(&mut self, v: VehicleIx) {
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

    fn flying_members(&self, team: usize) -> Vec<VehicleIx> {
        self.teams[team]
            .members
            .iter()
            .copied()
            .filter(|&m| self.flights[m].phase == Phase::Flying)
            .collect()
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

    /// The scenario of the current state: the `vehicles` at their positions departing now,
    /// the `targets`, every detected pop-up known.
    fn state_scenario(&self, vehicles: &[VehicleIx], targets: &[TargetIx]) -> Option<Scenario> {
        let mut file = self.world.file().clone();
        file.vehicles = vehicles
            .iter()
            .map(|&v| {
                let mut x = self.vehicle(v).clone();
                x.start_m = self.flights[v].pose.at;
                // A vehicle still waiting for its departure time leaves then.
                x.start_s = self.t.max(x.start_s);
                x.heading_deg = Some(self.flights[v].pose.heading.to_degrees());
                x
            })
            .collect();
        file.targets = targets
            .iter()
            .map(|&t| self.scenario.targets()[t].clone())
            .collect();
        file.sim = Default::default();
        // Timing and the roadmap need no grid (a vehicle may fly along the area's edge).
        file.planner.method = Method::Voronoi;
        Scenario::new(file.clone(), "replanning").ok().or_else(|| {
            // A vehicle tracking a path along the margin may be inside it now.
            file.planner.clearance_m = 0.0;
            Scenario::new(file, "replanning").ok()
        })
    }

    fn send_home(&mut self, v: VehicleIx, reason: &str) {
        self.flights[v].phase = Phase::Returned;
        self.events.push(Event {
            t_s: self.t,
            kind: EventKind::Returned {
                vehicle: v,
                reason: reason.to_string(),
            },
        });
    }

    /// Pop-ups that have appeared and come within a flying vehicle's sensor range.
    fn sense(&mut self) {
        for (k, threat) in self.scenario.threats().iter().enumerate() {
            let k = ThreatIx(k);
            if threat.known || self.detected[k.0] || threat.appears_s > self.t {
                continue;
            }
            let seen = VehicleIx::all(self.flights.len())
                .filter(|&v| self.flights[v].phase == Phase::Flying)
                .map(|v| (v, self.flights[v].pose.at.distance(threat.center_m)))
                .filter(|&(v, d)| d <= self.vehicle(v).sensor_range_m)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((v, range_m)) = seen {
                self.detected[k.0] = true;
                self.events.push(Event {
                    t_s: self.t,
                    kind: EventKind::PopupDetected {
                        vehicle: v,
                        threat: k,
                        range_m,
                    },
                });
                self.learn(k);
                self.replan(k);
            }
        }
    }

    /// The pop-up becomes known to everyone.
    fn learn(&mut self, threat: ThreatIx) {
        let mut file = self.world.file().clone();
        file.threats[threat.0].known = true;
        if let Ok(s) = Scenario::new(file, "world") {
            self.world = s;
        }
    }

    /// Danger check, then new paths for every vehicle whose remaining path enters the
    /// pop-up's danger area, and TOT* matched again for their teams by the timing stage
    /// (`[sim] replan_scope`: with `team` every flying member of those teams gets a new
    /// candidate set, with `affected` only the affected vehicles get a new path).
    fn replan(&mut self, threat: ThreatIx) {
        let t0 = Instant::now();
        let popup = self.scenario.threats()[threat].clone();
        let danger = popup.danger_circle();
        let affected: Vec<VehicleIx> = VehicleIx::all(self.flights.len())
            .filter(|&v| self.flights[v].phase == Phase::Flying)
            .filter(|&v| self.remaining(v).hits_circle(&danger))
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

    /// New paths and TOT* for team `k` after `popup`: the offers of its flying members by
    /// `scope`, matched by the timing stage. With `team`, when timing finds no common time
    /// over the full sets, the `affected` offers are tried. When that fails too, the affected
    /// members fly their first new path and TOT* stays (the arrival spread says so). An
    /// affected member with no path around the pop-up is sent home. Returns the members
    /// given paths, the replanners used and TOT*, or `None` when none is left flying.
    fn replan_team(
        &mut self,
        k: usize,
        popup: &Threat,
        affected: &[VehicleIx],
        scope: ReplanScope,
    ) -> Option<(Vec<VehicleIx>, Vec<Replanner>, f64)> {
        let keep_out = self.world.known_keep_out();
        let offers_by = |sim: &Self, scope: ReplanScope, v: VehicleIx| -> Vec<Offer> {
            let hit = affected.contains(&v);
            let wanted = match (scope, hit) {
                (ReplanScope::Team, true) => Wanted::All,
                (ReplanScope::Team, false) => Wanted::Global,
                (ReplanScope::Affected, true) => Wanted::First,
                (ReplanScope::Affected, false) => return vec![sim.kept(v)],
            };
            let mut offers: Vec<Offer> = sim
                .new_paths(v, popup, &keep_out, wanted)
                .into_iter()
                .map(|(path, how)| Offer { path, how })
                .collect();
            if !hit {
                offers.insert(0, sim.kept(v));
            }
            // The danger check's own rule: a new path into the pop-up's danger area would be
            // affected at once. Such offers count only when a member has no other.
            let danger = popup.danger_circle();
            if offers.iter().any(|o| !o.path.hits_circle(&danger)) {
                offers.retain(|o| !o.path.hits_circle(&danger));
            }
            // Flyable offers only, where the member has one: the timing stage would spend
            // its convex programs smoothing the others (as the plan's candidates are made
            // flyable before they are costed).
            if offers.iter().any(|o| sim.flyable_from_here(v, &o.path)) {
                offers.retain(|o| sim.flyable_from_here(v, &o.path));
            }
            offers
        };
        let mut members = self.flying_members(k);
        let mut offers: Vec<Vec<Offer>> =
            members.iter().map(|&v| offers_by(self, scope, v)).collect();
        for (&v, o) in members.iter().zip(&offers) {
            if o.is_empty() {
                self.send_home(v, "no path around the pop-up threat");
            }
        }
        let keep: Vec<bool> = offers.iter().map(|o| !o.is_empty()).collect();
        let mut flags = keep.iter();
        members.retain(|_| *flags.next().unwrap_or(&false));
        offers.retain(|o| !o.is_empty());
        if members.is_empty() {
            return None;
        }
        let target = self.teams[k].target;
        let mut matched = self.rematch_team(&members, target, &offers);
        if matched.is_err() && scope == ReplanScope::Team {
            let narrow: Vec<Vec<Offer>> = members
                .iter()
                .map(|&v| offers_by(self, ReplanScope::Affected, v))
                .collect();
            if narrow.iter().all(|o| !o.is_empty()) {
                matched = self.rematch_team(&members, target, &narrow);
                offers = narrow;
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
                (used, self.teams[k].tot_s)
            }
        };
        Some((members, used, tot))
    }

    /// `path` can be flown at `v`'s minimum turn radius from its current heading up to the
    /// entry point (a corner that cannot is cut short in flight, through whatever lies inside
    /// it).
    fn flyable_from_here(&self, v: VehicleIx, path: &Polyline) -> bool {
        let heading = Some(Point::from_angle(self.flights[v].pose.heading));
        self.target_circle(v).is_none_or(|c| {
            turn_ok(
                flyable_radius_leaving(&path.split_at_entry(&c).0, heading),
                self.vehicle(v).min_turn_radius_m,
            )
        })
    }

    /// `state` (vehicles in the order of `members`) as the timing stage should see the
    /// members in flight: v_max lowered by [`IN_FLIGHT_RESERVE`] (not below v_min), and a
    /// member none of whose `offers` can be flown at its minimum turn radius from where it is
    /// (an escape begun inside the pop-up's danger area, or a chain of masses whose junction
    /// no easing rounds) timed at the radius its best offer needs, down to
    /// [`ESCAPE_RADIUS_SHARE`] of the minimum. The flight itself still turns no tighter than
    /// v/R_min allows; it rounds that corner wider and the time-to-go law absorbs it.
    fn in_flight_vehicles(
        &self,
        state: &Scenario,
        members: &[VehicleIx],
        offers: &[Vec<Offer>],
    ) -> Scenario {
        let mut file = state.file().clone();
        for ((x, &v), own) in file.vehicles.iter_mut().zip(members).zip(offers) {
            x.speed_mps.max = (x.speed_mps.max * (1.0 - IN_FLIGHT_RESERVE)).max(x.speed_mps.min);
            let heading = Some(Point::from_angle(self.flights[v].pose.heading));
            let best = self.target_circle(v).map_or(f64::INFINITY, |c| {
                own.iter()
                    .map(|o| flyable_radius_leaving(&o.path.split_at_entry(&c).0, heading))
                    .fold(0.0, f64::max)
            });
            if !turn_ok(best, x.min_turn_radius_m) {
                x.min_turn_radius_m = (0.99 * best).max(ESCAPE_RADIUS_SHARE * x.min_turn_radius_m);
            }
        }
        Scenario::new(file, "replanning").unwrap_or_else(|_| state.clone())
    }

    /// The member's current path from where it is, offered as it stands.
    fn kept(&self, v: VehicleIx) -> Offer {
        Offer {
            path: self.remaining(v),
            how: Replanner::Retime,
        }
    }

    /// TOT* of `members` (flying to `target`) matched by the timing stage over `offers`,
    /// from the current state. A vehicle inside the clearance margin (tracking may put it
    /// there) cannot keep the margin: its state is then timed without it.
    fn rematch_team(
        &self,
        members: &[VehicleIx],
        target: TargetIx,
        offers: &[Vec<Offer>],
    ) -> Result<crew::Rematched, String> {
        let state = self
            .state_scenario(members, &[target])
            .ok_or("the current state is not a valid scenario")?;
        let state = self
            .popups_as_danger(&state, members, offers)
            .unwrap_or(state);
        crew::rematch(&self.in_flight_vehicles(&state, members, offers), offers)
    }

    /// `state` with every detected pop-up's critical area grown towards its danger area, as
    /// far as the members' positions and their `offers` allow (the tracking margin twice from
    /// the nearest position, 1 m from the nearest offer): the timing stage's stretching,
    /// rounding and orbits then keep as far out as the replanners did. `None` when the grown
    /// state is not valid (a target inside it).
    fn popups_as_danger(
        &self,
        state: &Scenario,
        members: &[VehicleIx],
        offers: &[Vec<Offer>],
    ) -> Option<Scenario> {
        let mut file = state.file().clone();
        for (k, threat) in file.threats.iter_mut().enumerate() {
            if self.scenario.threats()[k].known || !self.detected[k] {
                continue;
            }
            let centre = threat.center_m;
            let from_members = members
                .iter()
                .map(|&v| self.flights[v].pose.at.distance(centre))
                .fold(f64::INFINITY, f64::min)
                - 2.0 * crate::gate::TRACKING_MARGIN_M;
            let from_offers = offers
                .iter()
                .flatten()
                .map(|o| o.path.distance_to(centre))
                .fold(f64::INFINITY, f64::min)
                - 45.0;
            threat.critical_radius_m = from_members
                .min(from_offers)
                .min(threat.danger_radius_m)
                .max(threat.critical_radius_m);
        }
        Scenario::new(file, "replanning").ok()
    }

    fn push_replanned(
        &mut self,
        vehicles: Vec<VehicleIx>,
        strategy: Strategies,
        t0: Instant,
        tot_s: Vec<(TargetIx, f64)>,
    ) {
        self.events.push(Event {
            t_s: self.t,
            kind: EventKind::Replanned {
                vehicles,
                strategy,
                wall_ms: t0.elapsed().as_secs_f64() * 1e3,
                tot_s,
            },
        });
    }

    /// The path `v` still has to fly: from where it is, through the rest of its current path.
    fn remaining(&self, v: VehicleIx) -> Polyline {
        let f = &self.flights[v];
        let p = &f.path.points;
        // The segment nearest the vehicle, searched over the whole (short) path.
        let k = (0..p.len().saturating_sub(1))
            .min_by(|&a, &b| {
                let da = crate::geom::point_segment_distance(f.pose.at, p[a], p[a + 1]);
                let db = crate::geom::point_segment_distance(f.pose.at, p[b], p[b + 1]);
                da.total_cmp(&db)
            })
            .unwrap_or(0);
        let mut pts = vec![f.pose.at];
        pts.extend_from_slice(&p[(k + 1).min(p.len())..]);
        pts.dedup();
        Polyline::new(pts)
    }

    /// New paths for `v` around `popup`, each with its replanner, gated (see below):
    /// [`Wanted::First`] the first the configured strategy chain finds; [`Wanted::All`] every
    /// one the chain's strategies find; [`Wanted::Global`] those of the plan's global method
    /// alone (re-diffusion for a field plan, the rebuilt roadmap otherwise).
    fn new_paths(
        &self,
        v: VehicleIx,
        popup: &Threat,
        keep_out: &KeepOut,
        wanted: Wanted,
    ) -> Vec<(Polyline, Replanner)> {
        let o = &self.scenario.file().sim;
        let threats: Vec<Threat> = self.world.known_threats().cloned().collect();
        let rest = self.remaining(v);
        let r_min = self.vehicle(v).min_turn_radius_m;
        let pose = self.flights[v].pose;
        let masses = o.chain_masses as usize;
        let chain = || chain_of_masses(&rest, popup, &threats, keep_out, masses, 2.0 * r_min);
        // Its turns a little wider than the minimum: drawn as chords, an arc at exactly R_min
        // fails the timing stage's turn check (392 m for 400 m on the paper pop-up).
        let scan = || scanning_route(pose, &rest, popup, keep_out, SCAN_TURN_MARGIN * r_min);
        // Each strategy's path (a graph or grid path with its corners too sharp for the turn
        // radius eased, as the plan's candidates are) begins with the turn from the vehicle's
        // current heading, and counts only when that whole path passes the gate: clear of
        // everything known now (the detected pop-ups included) and in the area; else the
        // next strategy is tried.
        let hazards = Hazards::known(&self.world);
        let circle = self.flights[v]
            .target
            .map(|t| self.world.targets()[t].detection_circle());
        // Easing keeps out of the pop-up's danger area too, which the replanners avoid.
        let ease_keep_out = keep_out.clone().with_circles([popup.danger_circle()]);
        let tag = |p: Option<Polyline>, how: Replanner| {
            let p = p?;
            // The chain of masses and the scanning route are smooth where they bend round
            // the pop-up; easing would replace their arcs by chords the vehicle cuts inside.
            let graph = matches!(how, Replanner::Voronoi | Replanner::Rediffusion);
            let p = match circle {
                Some(c) if graph => ease_corners(&p, r_min, &c, &ease_keep_out),
                _ => p,
            };
            let p = depart(&p, pose.heading, r_min, clear_as(&hazards, &p));
            check_route(&hazards, &p).is_empty().then_some((p, how))
        };
        let flyable = |(p, _): &(Polyline, Replanner)| self.flyable_from_here(v, p);
        // The roadmap's paths that pass the gate, flyable ones first.
        let voronoi = || {
            let (mut good, rest): (Vec<_>, Vec<_>) = self
                .voronoi(v)
                .into_iter()
                .filter_map(|p| tag(Some(p), Replanner::Voronoi))
                .partition(&flyable);
            good.extend(rest);
            good
        };
        let global = || match self.plan.method {
            Method::Field => tag(self.rediffusion(v), Replanner::Rediffusion)
                .into_iter()
                .collect(),
            _ => voronoi(),
        };
        let local = || {
            let chain = tag(chain(), Replanner::ChainOfMasses);
            let scan = std::iter::once_with(|| tag(scan(), Replanner::Scanning)).flatten();
            chain.into_iter().chain(scan)
        };
        let found: Vec<(Polyline, Replanner)> = match (o.replan, wanted) {
            (_, Wanted::Global) => global(),
            (ReplanStrategy::ChainOfMasses, _) => {
                tag(chain(), Replanner::ChainOfMasses).into_iter().collect()
            }
            (ReplanStrategy::Scanning, _) => tag(scan(), Replanner::Scanning).into_iter().collect(),
            (ReplanStrategy::Rediffusion, _) => tag(self.rediffusion(v), Replanner::Rediffusion)
                .into_iter()
                .collect(),
            (ReplanStrategy::Voronoi, _) => voronoi(),
            (ReplanStrategy::Auto, Wanted::First) => {
                let first = local().next();
                first.map_or_else(global, |p| vec![p])
            }
            (ReplanStrategy::Auto, Wanted::All) => local().chain(global()).collect(),
        };
        match wanted {
            Wanted::First => found.into_iter().take(1).collect(),
            _ => found,
        }
    }

    /// Re-diffusion: the previous steady field of the target, warm-started with the pop-up as
    /// a zero region and a sink where the vehicle is; the shortest clear streamline.
    /// (A plan made without the field has no previous field: the initial scenario's steady
    /// field is solved first, once per replanning.)
    fn rediffusion(&self, v: VehicleIx) -> Option<Polyline> {
        let t = self.flights[v].target?;
        let target = &self.world.targets()[t];
        let solved;
        let previous = match self.plan.field.as_ref().and_then(|f| f.steady.get(t.0)) {
            Some(f) => f,
            None => {
                let grid = crate::field::goal_grid(self.scenario, target);
                solved = crate::field::steady_field(&grid, &self.scenario.planner().field).0;
                &solved
            }
        };
        let at = self.flights[v].pose.at;
        let steps = self.scenario.file().sim.rediffusion_steps;
        let field = crate::field::rediffuse(&self.world, target, previous, &[at], steps);
        crate::field::replan_paths(&self.world, &field, at, target.position_m)
            .into_iter()
            .next()
    }

    /// Voronoi replanning: the roadmap rebuilt with the pop-up, from where the vehicle is;
    /// its k shortest paths, shortest first.
    fn voronoi(&self, v: VehicleIx) -> Vec<Polyline> {
        let Some(s) = self.flights[v]
            .target
            .and_then(|t| self.state_scenario(&[v], &[t]))
        else {
            return Vec::new();
        };
        let roadmap = crate::roadmap::Roadmap::build(&s);
        let mut found: Vec<crate::candidates::Candidate> = roadmap
            .candidates(&s)
            .into_iter()
            .flat_map(|p| p.candidates)
            .collect();
        found.sort_by(|a, b| a.length_m.total_cmp(&b.length_m));
        found.into_iter().map(|c| c.path).collect()
    }

    /// The vehicle that first detected pop-up `k` and its range, when that range lay inside
    /// the pop-up's critical radius (it appeared on the vehicle, or its critical radius
    /// exceeds the sensor range).
    fn seen_from_inside(&self, k: ThreatIx) -> Option<(VehicleIx, f64)> {
        let first = self.events.iter().find_map(|e| match e.kind {
            EventKind::PopupDetected {
                vehicle,
                threat,
                range_m,
            } if threat == k => Some((vehicle, range_m)),
            _ => None,
        })?;
        (first.1 < self.scenario.threats()[k].critical_radius_m).then_some(first)
    }

    /// Why vehicle `v` has not arrived, in words: the reason it was sent home, else that it
    /// was still flying when the simulation stopped.
    fn missing_reason(&self, v: VehicleIx) -> String {
        let id = &self.vehicle(v).id;
        let reason = self.events.iter().rev().find_map(|e| match &e.kind {
            EventKind::Returned { vehicle, reason } if *vehicle == v => Some(reason.clone()),
            _ => None,
        });
        match (self.flights[v].phase, reason) {
            (Phase::DroppedOut, _) => format!("{id} dropped out"),
            (_, Some(r)) => format!("{id} returned: {r}"),
            _ => format!("{id} still flying at {:.1} s", self.t),
        }
    }

    fn finish(self) -> Simulation {
        let mut problems = Vec::new();
        for t in &self.teams {
            let arrivals: Vec<f64> = t
                .members
                .iter()
                .filter_map(|&m| self.flights[m].arrival_s)
                .collect();
            let id = &self.scenario.targets()[t.target].id;
            let flying = t
                .members
                .iter()
                .filter(|&&m| self.flights[m].phase != Phase::DroppedOut)
                .count();
            if arrivals.len() < flying || arrivals.is_empty() {
                let why: Vec<String> = t
                    .members
                    .iter()
                    .filter(|&&m| self.flights[m].arrival_s.is_none())
                    .map(|&m| self.missing_reason(m))
                    .collect();
                problems.push(format!(
                    "{id}: not every member arrived ({})",
                    why.join(", ")
                ));
            } else {
                let spread = arrivals.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
                    - arrivals.iter().fold(f64::INFINITY, |a, &b| a.min(b));
                if spread > 1.0 {
                    problems.push(format!("{id}: arrivals spread over {spread:.2} s"));
                }
            }
        }
        // The gate on every flown track: out of every known critical area and obstacle (pop-ups
        // count from their appearance, through the clearances below). The area is the planned
        // paths' bound; a track may leave it by its tracking error where a path runs along the
        // edge.
        let hazards = Hazards::flown(self.scenario);
        for f in &self.flights {
            let track = Polyline::new(f.xy_m.clone());
            if let Some(v) = check_route(&hazards, &track).into_iter().find(|v| {
                matches!(
                    v,
                    crate::gate::Violation::CriticalArea { .. }
                        | crate::gate::Violation::Obstacle { .. }
                )
            }) {
                problems.push(format!("track of {}: {v}", self.vehicle(f.vehicle).id));
            }
        }
        if let Some((k, c)) = self
            .min_clearance
            .iter()
            .enumerate()
            .find(|(_, c)| **c < 0.0)
        {
            let threat = &self.scenario.threats()[k];
            problems.push(format!(
                "breach of the critical area of {} by {:.1} m{}",
                threat.id,
                -c,
                self.seen_from_inside(ThreatIx(k))
                    .map(|(v, range_m)| format!(
                        " ({} appeared {range_m:.0} m from {}, inside its {:.0} m critical \
                         radius: no path could have avoided it)",
                        threat.id,
                        self.vehicle(v).id,
                        threat.critical_radius_m
                    ))
                    .unwrap_or_default()
            ));
        }
        Simulation {
            method: self.plan.method,
            status: if problems.is_empty() {
                SimStatus::Ok
            } else {
                SimStatus::Problems(problems)
            },
            dt_s: self.scenario.file().sim.dt_s,
            flights: self.flights,
            events: self.events,
            teams: self.teams,
            min_clearance_m: self.min_clearance,
            wall_ms: 0.0,
        }
    }
}

/// Radius of the scanning route's turns, as a multiple of the minimum turn radius.
const SCAN_TURN_MARGIN: f64 = 1.05;

/// Share of v_max a re-timed member keeps in hand on top of the timing stage's reserve: a path
/// replanned in flight begins with a turn at the minimum radius, on which the tracking law
/// lags (the paper pop-up's scanning route arrived 1.05 s late with the plan's 1 % alone).
const IN_FLIGHT_RESERVE: f64 = 0.01;

/// Smallest turn radius a member escaping a pop-up is timed at, as a share of its minimum.
const ESCAPE_RADIUS_SHARE: f64 = 0.5;

fn idle_flight(v: VehicleIx, start: Point, heading: f64) -> Flight {
    Flight {
        vehicle: v,
        target: None,
        phase: Phase::Idle,
        t_s: Vec::new(),
        xy_m: Vec::new(),
        arrival_s: None,
        initial_path: Polyline::new(vec![start]),
        path: Polyline::new(vec![start]),
        pose: Pose { at: start, heading },
        reference: Reference::new(&Polyline::new(vec![start]), 1.0),
        progress: 0,
        entry_s: 0.0,
        cross_track: CrossTrack::default(),
    }
}

/// The vehicle's initial heading: from the file, else along its path's first segment.
fn heading_of(scenario: &Scenario, v: VehicleIx, path: Option<&Polyline>) -> f64 {
    if let Some(deg) = scenario.vehicles()[v].heading_deg {
        return deg.to_radians();
    }
    path.and_then(|p| p.segments().next())
        .map_or(0.0, |(a, b)| (b - a).y.atan2((b - a).x))
}
