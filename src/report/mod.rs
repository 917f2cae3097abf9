//! Everything a person reads: SVG figures (and, in later stages, JSON, Markdown and CSV).
//!
//! Entry points: [`map_svg`], [`Canvas`].

mod map;
mod svg;

pub use map::map_svg;
pub use svg::{Canvas, Style};
