//! Everything a person reads: SVG figures (and, in later stages, JSON, Markdown and CSV).
//!
//! Entry points: [`map_svg`], [`Canvas`].

mod chart;
mod field_map;
mod map;
mod raster;
mod roadmap_map;
mod svg;
mod tot;

pub use chart::{Chart, PANEL, SERIES, document, panel_origin};
pub use field_map::{field_svg, source_style};
pub use map::map_svg;
pub use raster::{field_json, field_png};
pub use roadmap_map::roadmap_svg;
pub use svg::{Canvas, Style};
pub use tot::tot_svg;
