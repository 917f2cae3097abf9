//! The global replanners: the plan's own generators run again from where the vehicle is, with
//! every detected pop-up known (paper §IV.B: re-diffusion of the field with a sink at the
//! vehicle; the Voronoi roadmap rebuilt).

use super::Input;
use crate::geom::Polyline;
use crate::sim::state::state_scenario;

/// Re-diffusion: the previous steady field of the target, warm-started with the pop-up as a
/// zero region and a sink where the vehicle is; the shortest clear streamline. (A plan made
/// without the field has no previous field: the initial scenario's steady field is solved
/// first, once per replanning.)
pub(super) fn rediffusion(input: &Input) -> Option<Polyline> {
    let t = input.target;
    let target = &input.world.targets()[t];
    let solved;
    let previous = match input.plan.field.as_ref().and_then(|f| f.steady.get(t.0)) {
        Some(f) => f,
        None => {
            let grid = crate::field::goal_grid(input.initial, target);
            solved = crate::field::steady_field(&grid, &input.initial.planner().field).0;
            &solved
        }
    };
    let at = input.pose.at;
    let steps = input.initial.file().sim.rediffusion_steps;
    let field = crate::field::rediffuse(input.world, target, previous, &[at], steps);
    crate::field::replan_paths(input.world, &field, at, target.position_m)
        .into_iter()
        .next()
}

/// Voronoi replanning: the roadmap rebuilt with the pop-up, from where the vehicle is; its k
/// shortest paths, shortest first.
pub(super) fn voronoi(input: &Input) -> Vec<Polyline> {
    let Some(s) = state_scenario(input.world, input.t_s, &[input.state()], &[input.target]) else {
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
