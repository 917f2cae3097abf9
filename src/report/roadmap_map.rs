//! The roadmap figure (`coplan roadmap`): the Voronoi diagram (pruned edges faint, dashed and
//! titled with the reason), hook-ups, and the k paths of every vehicle in distinct colours
//! (paper Fig. 3 and 11(a)).

use super::svg::{Canvas, Style};
use crate::roadmap::{EdgeKind, Roadmap, RoadmapPair};
use crate::scenario::Scenario;

const VORONOI: Style = Style::line("#546e7a", 1.0);
const PRUNED: Style = Style::line("#e53935", 1.0).dashed("3 3");
const CORNER: Style = Style::line("#5d4037", 1.0).dashed("6 2");
const TANGENT: Style = Style::line("#b39ddb", 0.5).dashed("1 2");
const HOOK: Style = Style::line("#90a4ae", 0.8).dashed("2 2");
const CRITICAL: Style = Style::line("#b00020", 1.0).filled("#d32f2f", 0.35);
const DANGER: Style = Style::line("#ef6c00", 0.8).filled("#ffb74d", 0.10);

/// Draws the roadmap of `scenario` with the candidate paths of `pairs`.
pub fn roadmap_svg(scenario: &Scenario, roadmap: &Roadmap, pairs: &[RoadmapPair]) -> String {
    let mut c = Canvas::new(*scenario.area(), 240.0);
    c.axes();
    for t in scenario.known_threats() {
        super::map::labelled_threat(&mut c, t, DANGER, CRITICAL, &format!("threat {}", t.id));
    }
    for o in scenario.obstacles() {
        c.polygon(o.polygon.vertices(), super::map::OBSTACLE);
    }
    for (i, e) in roadmap.pruned.iter().enumerate() {
        c.open_group(
            &format!("pruned-{i}"),
            "pruned",
            &format!("pruned: enters the {}", e.reason),
        );
        c.polyline(&e.ends, PRUNED);
        c.close_group();
    }
    c.open_group("roadmap-edges", "roadmap", "Voronoi edges and hook-ups");
    for &(a, b, kind) in &roadmap.edges {
        let style = match kind {
            EdgeKind::Voronoi => VORONOI,
            EdgeKind::Corner => CORNER,
            EdgeKind::Tangent => TANGENT,
            EdgeKind::HookUp => HOOK,
        };
        c.polyline(&[roadmap.nodes[a], roadmap.nodes[b]], style);
    }
    c.close_group();
    let mut legend: Vec<(Style, bool, String)> = vec![
        (VORONOI, false, "Voronoi edge".into()),
        (PRUNED, false, "pruned (crosses keep-out)".into()),
        (HOOK, false, "hook-up".into()),
        (CORNER, false, "around an obstacle".into()),
        (TANGENT, false, "around a critical area".into()),
    ];
    if pairs.iter().any(|p| super::map::any_refined(&p.candidates)) {
        legend.push((
            super::map::seed_style(VORONOI),
            false,
            "seed, before refinement".into(),
        ));
    }
    for (vi, v) in scenario.vehicles().iter().enumerate() {
        let colour = super::chart::vehicle_colour(crate::scenario::VehicleIx(vi));
        for pair in pairs.iter().filter(|p| p.vehicle == v.id) {
            for (rank, cand) in pair.candidates.iter().enumerate() {
                let width = if rank == 0 { 2.6 } else { 1.3 };
                super::map::candidate_path(&mut c, cand, Style::line(colour, width));
            }
        }
        c.dot(
            v.start_m,
            5.0,
            Style::line("#000000", 1.0).filled(colour, 1.0),
        );
        c.label(v.start_m, 8.0, 14.0, &v.id.0);
        legend.push((
            Style::line(colour, 2.0),
            false,
            format!("{} paths (k1 bold)", v.id),
        ));
    }
    super::map::target_markers(&mut c, scenario);
    let rows: Vec<(Style, bool, &str)> = legend
        .iter()
        .map(|(s, m, t)| (*s, *m, t.as_str()))
        .collect();
    c.legend(&rows);
    if pairs.iter().all(|p| p.candidates.is_empty()) {
        c.notice("no roadmap path reaches any target");
    }
    c.finish(&format!(
        "coplan: Voronoi roadmap, scenario {}",
        scenario.name()
    ))
}
