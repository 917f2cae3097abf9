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
pub mod sensing;
mod state;
pub mod track;

use crate::geom::{Circle, Point, Polyline};
use crate::plan::Plan;
use crate::progress::{Meter, Task};
use crate::scenario::{Scenario, TargetIx, ThreatIx, VehicleIx};
pub use log::{Event, EventKind, Replanner, SimStatus, SimTeam, Simulation, Strategies};
use std::time::Instant;
use track::{Pose, Reference};

/// A vehicle's situation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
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
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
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
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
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
    let ((), solves) = crate::solve_log::in_stage("simulation", || sim.run());
    let mut out = sim.finish();
    out.solver_log = solves;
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
    /// Pop-ups detected whose critical radius is still being estimated (`paper` model).
    observing: Vec<sensing::Observation>,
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
            observing: Vec::new(),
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
        let (reference, entry_s) = self.reference_for(v, &path);
        let f = &mut self.flights[v];
        f.reference = reference;
        f.progress = 0;
        f.entry_s = entry_s;
        f.path = path;
    }

    /// The reference `v` would follow along `path` (fillets at its minimum turn radius, kept
    /// clear of the keep-out), and the arc length of its entry into the detection circle, m.
    fn reference_for(&self, v: VehicleIx, path: &Polyline) -> (Reference, f64) {
        let r_min = self.vehicle(v).min_turn_radius_m;
        let circle = self.target_circle(v);
        // The corner at the entry point stays sharp: its fillet would cross the detection
        // circle before the entry point, and the vehicle would arrive early.
        let keep_out = self.world.known_keep_out().with_circles(circle);
        let heading = self.flights[v].pose.heading;
        let reference = Reference::clear_of(path, r_min, &keep_out, Some(heading));
        let entry_s = circle
            .and_then(|c| reference.polyline().first_entry(&c))
            .map_or(reference.length(), |(_, s)| s);
        (reference, entry_s)
    }

    /// Flown from where `v` is now, `path` keeps out of every known critical area and obstacle:
    /// the path-following law's own track ([`track::dry_run`], 5 m steps) up to the detection
    /// circle. A path with a corner the vehicle cannot turn (an escape begun inside a pop-up's
    /// danger area, a chain of masses doubling back) is rounded wider in flight, possibly
    /// through what its corner avoided.
    fn flies_clear(&self, v: VehicleIx, path: &Polyline) -> bool {
        let track = self.dry_track(v, path);
        let bare = self.world.known_keep_out_bare();
        track.windows(2).all(|w| !bare.segment_hits(w[0], w[1]))
    }

    /// The track `v` flies from where it is along `path` ([`track::dry_run`], 5 m steps) up to
    /// its detection circle, or for 1.5 times the reference's length to it and 10 R_min more.
    fn dry_track(&self, v: VehicleIx, path: &Polyline) -> Vec<Point> {
        let (reference, entry_s) = self.reference_for(v, path);
        let r_min = self.vehicle(v).min_turn_radius_m;
        let l = self.scenario.file().sim.tracking_length_m;
        let circle = self.target_circle(v);
        let arrived = |p: Point| circle.is_some_and(|c| c.contains(p));
        let flight_m = 1.5 * entry_s + 10.0 * r_min;
        let pose = self.flights[v].pose;
        track::dry_run(pose, &reference, l, r_min, flight_m, 5.0, arrived)
    }

    /// Length of the track `v` flies along `path` to its detection circle ([`Self::dry_track`]),
    /// m; `None` when the track does not reach it.
    fn track_to_entry_m(&self, v: VehicleIx, path: &Polyline) -> Option<f64> {
        let track = self.dry_track(v, path);
        let circle = self.target_circle(v)?;
        let last = *track.last()?;
        circle
            .contains(last)
            .then(|| track.windows(2).map(|w| w[0].distance(w[1])).sum())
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
            if !self.observing.is_empty() {
                self.observe();
            }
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

    /// Records where flying vehicle `v` is now, when it stops flying between two samples:
    /// its track ends where it turned home or dropped out [mixed-4474: U3, sent home 25 m
    /// inside a pop-up's critical area, had a track that ended 4.5 m outside it].
    fn record_last(&mut self, v: VehicleIx) {
        let t = self.t;
        let f = &mut self.flights[v];
        if f.phase == Phase::Flying && f.t_s.last().is_some_and(|&last| last < t) {
            f.t_s.push(t);
            f.xy_m.push(f.pose.at);
            f.cross_track.add(f.path.distance_to(f.pose.at));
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
            self.record_last(v);
            self.flights[v].phase = Phase::DroppedOut;
            self.events.push(Event {
                t_s: self.t,
                kind: EventKind::DroppedOut { vehicle: v },
            });
            self.after_dropout(v);
        }
    }

    fn flying_members(&self, team: usize) -> Vec<VehicleIx> {
        self.teams[team]
            .members
            .iter()
            .copied()
            .filter(|&m| self.flights[m].phase == Phase::Flying)
            .collect()
    }

    fn send_home(&mut self, v: VehicleIx, reason: &str) {
        self.record_last(v);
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
                self.detected_popup(k, range_m);
            }
        }
    }
}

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
