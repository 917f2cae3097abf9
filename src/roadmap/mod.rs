//! The Voronoi roadmap (paper §II, the conventional method): the Voronoi diagram of the known
//! threat centres clipped to the area, pruned of edges that cross a critical area or an
//! obstacle, hooked up to every start and target, costed by paper Eq. 1–3, and searched with
//! Yen's k-shortest loopless paths.
//!
//! Entry points: [`Roadmap::build`], [`Roadmap::candidates`], [`yen`].

mod graph;
mod voronoi;
mod yen;

pub use graph::{EdgeKind, PrunedEdge, Roadmap, RoadmapPair};
pub use voronoi::{VoronoiDiagram, VoronoiEdge, voronoi_diagram};
pub use yen::yen;
