//! The situation in flight as the planner's stages see it: a scenario whose vehicles depart
//! now from where they are, the way they point, with every detected pop-up known; and what is
//! left of a vehicle's path.

use super::track::Pose;
use super::{Flight, Sim};
use crate::gate::turn_ok;
use crate::geom::{Point, Polyline, flyable_radius_leaving};
use crate::scenario::{Method, Scenario, TargetIx, VehicleIx};
use crate::sim::crew::Offer;

/// The scenario of the current state at time `t_s`: the `vehicles` of `world` at their poses,
/// departing now (a vehicle still waiting for its departure time leaves then), and its
/// `targets`. `None` when no valid scenario results, also without the clearance margin (a
/// vehicle tracking a path along the margin may be inside it).
pub fn state_scenario(
    world: &Scenario,
    t_s: f64,
    vehicles: &[(VehicleIx, Pose)],
    targets: &[TargetIx],
) -> Option<Scenario> {
    let mut file = world.file().clone();
    file.vehicles = vehicles
        .iter()
        .map(|&(v, pose)| {
            let mut x = world.vehicles()[v].clone();
            x.start_m = pose.at;
            x.start_s = t_s.max(x.start_s);
            x.heading_deg = Some(pose.heading.to_degrees());
            x
        })
        .collect();
    file.targets = targets
        .iter()
        .map(|&t| world.targets()[t].clone())
        .collect();
    file.sim = Default::default();
    // Timing and the roadmap need no grid (a vehicle may fly along the area's edge).
    file.planner.method = Method::Voronoi;
    Scenario::new(file.clone(), "replanning").ok().or_else(|| {
        file.planner.clearance_m = 0.0;
        Scenario::new(file, "replanning").ok()
    })
}

impl Flight {
    /// The path still to fly: from where the vehicle is, through the rest of its current
    /// path (from the end of the segment nearest it, searched over the whole, short, path).
    pub(super) fn remaining(&self) -> Polyline {
        let p = &self.path.points;
        let k = (0..p.len().saturating_sub(1))
            .min_by(|&a, &b| {
                let da = crate::geom::point_segment_distance(self.pose.at, p[a], p[a + 1]);
                let db = crate::geom::point_segment_distance(self.pose.at, p[b], p[b + 1]);
                da.total_cmp(&db)
            })
            .unwrap_or(0);
        let mut pts = vec![self.pose.at];
        pts.extend_from_slice(&p[(k + 1).min(p.len())..]);
        pts.dedup();
        Polyline::new(pts)
    }
}

impl Sim<'_> {
    /// [`state_scenario`] of `vehicles` flying to `targets` now.
    pub(super) fn state_scenario(
        &self,
        vehicles: &[VehicleIx],
        targets: &[TargetIx],
    ) -> Option<Scenario> {
        let poses: Vec<(VehicleIx, Pose)> = vehicles
            .iter()
            .map(|&v| (v, self.flights[v].pose))
            .collect();
        state_scenario(&self.world, self.t, &poses, targets)
    }

    /// `state` (vehicles in the order of `members`) as the timing stage should see the
    /// members in flight: v_max lowered by [`IN_FLIGHT_RESERVE`] (not below v_min), and a
    /// member none of whose `offers` can be flown at its minimum turn radius from where it is
    /// (an escape begun inside the pop-up's danger area, or a chain of masses whose junction
    /// no easing rounds) timed at the radius its best offer needs, down to
    /// [`ESCAPE_RADIUS_SHARE`] of the minimum. The flight itself still turns no tighter than
    /// v/R_min allows; it rounds that corner wider and the time-to-go law absorbs it. Every
    /// radius so found is then scaled by `radius_share` (≤ 1).
    pub(super) fn in_flight_vehicles(
        &self,
        state: &Scenario,
        members: &[VehicleIx],
        offers: &[Vec<Offer>],
        radius_share: f64,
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
            x.min_turn_radius_m *= radius_share;
        }
        Scenario::new(file, "replanning").unwrap_or_else(|_| state.clone())
    }

    /// `state` with every detected pop-up's critical area grown towards its danger area, as
    /// far as the members' positions and their `offers` allow (the tracking margin twice from
    /// the nearest position, 45 m from the nearest offer, and the clearance margin on top of
    /// both): the timing stage's stretching,
    /// rounding and orbits then keep as far out as the replanners did. `None` when the grown
    /// state is not valid (a target inside it).
    pub(super) fn popups_as_danger(
        &self,
        state: &Scenario,
        members: &[VehicleIx],
        offers: &[Vec<Offer>],
    ) -> Option<Scenario> {
        let mut file = state.file().clone();
        // The state's clearance margin comes on top of the grown radius.
        let clearance = file.planner.clearance_m;
        for (k, threat) in file.threats.iter_mut().enumerate() {
            if self.scenario.threats()[k].known || !self.world.threats()[k].known {
                continue;
            }
            let centre = threat.center_m;
            let from_members = members
                .iter()
                .map(|&v| self.flights[v].pose.at.distance(centre))
                .fold(f64::INFINITY, f64::min)
                - 2.0 * crate::gate::TRACKING_MARGIN_M
                - clearance;
            let from_offers = offers
                .iter()
                .flatten()
                .map(|o| o.path.distance_to(centre))
                .fold(f64::INFINITY, f64::min)
                - 45.0
                - clearance;
            threat.critical_radius_m = from_members
                .min(from_offers)
                .min(threat.danger_radius_m)
                .max(threat.critical_radius_m);
        }
        Scenario::new(file, "replanning").ok()
    }
}

/// Share of v_max a re-timed member keeps in hand on top of the timing stage's reserve: a path
/// replanned in flight begins with a turn at the minimum radius, on which the tracking law
/// lags (the paper pop-up's scanning route arrived 1.05 s late with the plan's 1 % alone).
const IN_FLIGHT_RESERVE: f64 = 0.01;

/// Smallest turn radius a member escaping a pop-up is timed at, as a share of its minimum.
const ESCAPE_RADIUS_SHARE: f64 = 0.5;
