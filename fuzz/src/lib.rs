//! The path every fuzz input takes, shared by the AFL target and the regression tests.

use coplan::Scenario;
use coplan::scenario::{Format, Method};

/// Loads `data` as a scenario and, when it is valid, plans it with `both` (the field, the
/// roadmap, the pooled assignment and its fallbacks) on a grid of at most about 48 × 48 cells
/// and under tight `[limits]`, so one input takes milliseconds; the coarsened scenario is
/// validated again by the same rules before it is planned.
pub fn check_then_plan(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let format = if text.trim_start().starts_with('{') {
        Format::Json
    } else {
        Format::Toml
    };
    let Ok(s) = Scenario::from_str_as(text, format, "fuzz") else {
        return;
    };
    let mut file = s.file().clone();
    let l = &mut file.limits;
    l.max_field_cell_solves = l.max_field_cell_solves.min(2e6);
    l.max_explicit_updates = l.max_explicit_updates.min(2e8);
    l.max_roadmap_work = l.max_roadmap_work.min(2e5);
    l.max_sim_steps = l.max_sim_steps.min(2e6);
    file.planner.assign.node_limit = file.planner.assign.node_limit.min(2000);
    file.planner.assign.time_limit_s =
        Some(file.planner.assign.time_limit_s.map_or(2.0, |t| t.min(2.0)));
    let side = file.area.width().max(file.area.height());
    file.planner.grid_cell_m = file.planner.grid_cell_m.max(side / 48.0);
    file.planner.field.snapshot_steps.truncate(1);
    file.planner.field.sink_directions = file.planner.field.sink_directions.min(4);
    file.planner.k_paths = file.planner.k_paths.min(3);
    let Ok(s) = Scenario::new(file, "fuzz") else {
        return;
    };
    let p = coplan::plan::plan(&s, Method::Both);
    let _ = coplan::report::plan_json(&s, &p);
}
