//! The field figure (`coplan field`): the potential on a log colour scale, critical and danger
//! areas, and every candidate streamline coloured by its source (paper Fig. 7, 8 and 12(b)).

use super::raster::{LOG_DECADES, colour_bar_png, field_png, top_decade};
use super::svg::{Canvas, Style};
use crate::candidates::{Candidate, Source};
use crate::field::Field;
use crate::scenario::{Scenario, TargetId};

const CRITICAL: Style = Style::line("#ffffff", 1.0);
const DANGER: Style = Style::line("#ffb74d", 1.0).dashed("4 3");
const STEADY: Style = Style::line("#ffffff", 2.2);
const REPULSE: Style = Style::line("#00e5ff", 2.0);
const SNAPSHOT: Style = Style::line("#ff9100", 1.8).dashed("8 4");
const SINK: Style = Style::line("#ff4081", 1.0);
const VOR: Style = Style::line("#c6ff00", 1.4);
/// The field ramp's dark end (see `raster::ramp`), under the legend's swatches.
const FIELD_BACKDROP: &str = "#440154";

/// The style of a candidate's source.
pub fn source_style(s: Source) -> Style {
    match s {
        Source::FieldSteady => STEADY,
        Source::FieldRepulse => REPULSE,
        Source::FieldSnapshot(_) => SNAPSHOT,
        Source::FieldSink(_) => SINK,
        Source::Voronoi(_) | Source::InFlight(_) => VOR,
    }
}

/// Draws `field`, the field of `target`, with the scenario's threats and the `candidates`
/// over it; the title names the target and the field (steady, or the snapshot's step).
pub fn field_svg(
    scenario: &Scenario,
    target: &TargetId,
    field: &Field,
    candidates: &[Candidate],
) -> String {
    let mut c = Canvas::new(*scenario.area(), 260.0);
    c.axes();
    c.image_over_area(&field_png(field));
    for t in scenario.known_threats() {
        super::map::threat_rings(&mut c, t, DANGER, CRITICAL, &format!("threat {}", t.id));
    }
    for o in scenario.obstacles() {
        c.polygon(o.polygon.vertices(), Style::line("#ffffff", 1.0));
    }
    for cand in candidates {
        super::map::candidate_path(&mut c, cand, source_style(cand.source));
    }
    for v in scenario.vehicles() {
        c.dot(
            v.start_m,
            5.0,
            Style::line("#000000", 1.0).filled("#43a047", 1.0),
        );
        c.label(v.start_m, 8.0, 14.0, &v.id.0);
    }
    super::map::target_markers(&mut c, scenario);
    // The swatches sit on the field's dark end: the streamlines and critical rings are light.
    let mut rows = vec![
        (STEADY, false, "steady streamline"),
        (REPULSE, false, "with repulsion (Eq. 7)"),
        (SNAPSHOT, false, "unsteady snapshot"),
        (SINK, false, "sink-at-start field"),
        (CRITICAL, true, "critical area"),
        (DANGER, true, "danger area"),
        (
            Style::line("#464646", 1.0).filled("#464646", 1.0),
            true,
            "held at 0 (with √2·h margin)",
        ),
    ];
    if super::map::any_refined(candidates) {
        rows.push((
            super::map::seed_style(STEADY),
            false,
            "seed, before refinement",
        ));
    }
    c.legend_on(&rows, Some(FIELD_BACKDROP));
    colour_bar(&mut c, field, rows.len());
    c.caption(&format!("target {target}: {}", field.kind.label()));
    if candidates.is_empty() {
        c.notice(&format!("no streamline reaches target {target}"));
    }
    c.finish(&format!(
        "coplan: potential field of target {target}, scenario {} ({})",
        scenario.name(),
        field.kind.label()
    ))
}

/// The field's colour scale beside the legend: u from its largest value down
/// [`LOG_DECADES`] decades, a label every three decades.
fn colour_bar(c: &mut Canvas, field: &Field, legend_rows: usize) {
    const HEIGHT_PX: f64 = 240.0;
    let top = top_decade(field);
    let labels: Vec<(f64, String)> = (0..=(LOG_DECADES as i32))
        .step_by(3)
        .map(|d| {
            let exponent = top - f64::from(d);
            (f64::from(d) / LOG_DECADES, format!("u = 10^{exponent:.1}"))
        })
        .collect();
    let top_px = c.below_legend(legend_rows) + 18.0;
    c.colour_bar(
        top_px,
        HEIGHT_PX,
        &colour_bar_png(64),
        "colour: log₁₀ u",
        &labels,
    );
}
