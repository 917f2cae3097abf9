//! Everything a person reads: SVG figures (and, in later stages, JSON, Markdown and CSV).
//!
//! Entry points: [`map_svg`], [`Canvas`].

mod chart;
mod compare;
mod field_map;
mod folder;
mod front;
mod lambda;
mod map;
mod objectives;
mod plan_json;
mod raster;
mod roadmap_map;
mod sim_files;
mod solves;
mod summary;
mod svg;
mod tot;

pub use chart::{Chart, PANEL, SERIES, document, panel_origin, vehicle_colour};
pub use compare::{compare_json, compare_md, compare_svg, plan_label};
pub use field_map::{field_svg, source_style};
pub use folder::{
    Export, Exporter, PLAN_EXPORTERS, PLAN_FILES, ReportFile, SIM_EXPORTERS, SIM_FILES, WriteError,
    files_of, plan_files, sim_files, write_folder, write_plan, write_sim,
};
pub use front::{front_json, front_md, front_svg};
pub use lambda::{lambda_json, lambda_md, lambda_svg};
pub use map::{map_svg, plan_map_svg};
pub use objectives::{
    aggregate_json, aggregate_md, aggregate_svg, objectives_json, objectives_md, objectives_svg,
};
pub use plan_json::{
    Archive, PlanFile, Provenance, candidates_csv, plan_file, plan_json, pretty_json, provenance,
    read_plan, with_provenance,
};
pub use raster::{field_json, field_png};
pub use roadmap_map::roadmap_svg;
pub use sim_files::{event_text, read_sim, sim_animation_svg, sim_json, sim_md, sim_svg};
pub use solves::solver_table;
pub use summary::summary_md;
pub use svg::{Canvas, Style};
pub use tot::{criterion_symbol, tot_explained_text, tot_svg, window_text};

/// `m` in whole metres, or `absent` when it is not finite (no shape, a straight path).
pub fn whole_metres_or(m: f64, absent: &str) -> String {
    if m.is_finite() {
        format!("{m:.0}")
    } else {
        absent.to_string()
    }
}

/// `n` and the noun, in the plural unless `n` is 1: "1 vehicle", "3 targets", "0 obstacles".
///
/// ```
/// assert_eq!(coplan::report::count(1, "vehicle"), "1 vehicle");
/// assert_eq!(coplan::report::count(0, "obstacle"), "0 obstacles");
/// ```
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("{n} {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// A relative optimality gap for people: "gap 0" when proven, else "gap 1.2e-3 (0.12 %)".
///
/// ```
/// assert_eq!(coplan::report::gap_text(0.0), "gap 0");
/// assert_eq!(coplan::report::gap_text(0.0012), "gap 1.2e-3 (0.12 %)");
/// ```
pub fn gap_text(gap: f64) -> String {
    if gap == 0.0 {
        "gap 0".into()
    } else {
        format!("gap {gap:.1e} ({:.2} %)", 100.0 * gap)
    }
}
