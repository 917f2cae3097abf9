//! Everything a person reads: SVG figures (and, in later stages, JSON, Markdown and CSV).
//!
//! Entry points: [`map_svg`], [`Canvas`].

mod chart;
mod compare;
mod field_map;
mod folder;
mod map;
mod plan_json;
mod raster;
mod roadmap_map;
mod sim_files;
mod summary;
mod svg;
mod tot;

pub use chart::{Chart, PANEL, SERIES, document, panel_origin};
pub use compare::{compare_json, compare_md, compare_svg};
pub use field_map::{field_svg, source_style};
pub use folder::{
    PLAN_FILES, ReportFile, SIM_FILES, WriteError, plan_files, sim_files, write_folder, write_plan,
    write_sim,
};
pub use map::{map_svg, plan_map_svg};
pub use plan_json::{PlanFile, candidates_csv, plan_file, plan_json, pretty_json};
pub use raster::{field_json, field_png};
pub use roadmap_map::roadmap_svg;
pub use sim_files::{event_text, sim_animation_svg, sim_json, sim_md, sim_svg};
pub use summary::summary_md;
pub use svg::{Canvas, Style};
pub use tot::tot_svg;
