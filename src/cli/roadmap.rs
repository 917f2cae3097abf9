//! `coplan roadmap`: the Voronoi roadmap, its k-shortest paths, and a figure.

use anyhow::Result;
use coplan::Scenario;
use coplan::roadmap::Roadmap;
use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

/// Builds and draws the roadmap of `s` to `output`; with `refine` (or `[planner.refine]
/// enabled`) the k paths are refined and drawn over their seeds.
pub fn run(s: &Scenario, output: &Path, refine: bool) -> Result<ExitCode> {
    let t0 = Instant::now();
    let roadmap = Roadmap::build(s);
    let mut pairs = roadmap.candidates(s);
    let ms = t0.elapsed().as_secs_f64() * 1e3;
    let voronoi = roadmap
        .edges
        .iter()
        .filter(|e| e.2 == coplan::roadmap::EdgeKind::Voronoi)
        .count();
    outln!(
        "roadmap: {} nodes, {voronoi} Voronoi edges kept, {} pruned, built and searched in {ms:.2} ms",
        roadmap.nodes.len(),
        roadmap.pruned.len()
    );
    for e in &roadmap.pruned {
        outln!(
            "  pruned ({:.0}, {:.0})–({:.0}, {:.0}): enters the {}",
            e.ends[0].x,
            e.ends[0].y,
            e.ends[1].x,
            e.ends[1].y,
            e.reason
        );
    }
    for p in &pairs {
        let status = if p.candidates.is_empty() {
            "NO PATH"
        } else {
            "ok"
        };
        outln!(
            "{} → {}: {} path(s), {status}",
            p.vehicle,
            p.target,
            p.candidates.len()
        );
        super::print_candidates(&p.candidates);
    }
    if refine || s.planner().refine.enabled {
        for p in &mut pairs {
            super::refine_drawn(s, &mut p.candidates);
        }
    }
    super::write_file(output, &coplan::report::roadmap_svg(s, &roadmap, &pairs))?;
    outln!("wrote {}", output.display());
    let none = pairs.iter().all(|p| p.candidates.is_empty());
    Ok(if none {
        super::nothing_usable("roadmap: no roadmap path reaches any target")
    } else {
        ExitCode::SUCCESS
    })
}
