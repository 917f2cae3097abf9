//! Every figure of a report, read back from its SVG: legends never cover plotted data.
//!
//! Charts (tot.svg, compare.svg): no data polyline, marker line or dot meets a legend box
//! (segment–box test written here, independent of the library's). Maps (map, field, roadmap,
//! sim): every drawn item sits in the group clipped at the legend column, the clip ends left
//! of every legend box, and the legend itself is outside the clipped group.

use crate::support::problem;
use coplan::generator::{Family, generate};
use coplan::plan::plan;
use coplan::scenario::{Method, Scenario};
use roxmltree::{Document, Node};

type Box2 = (f64, f64, f64, f64);

fn num(n: Node, attr: &str) -> f64 {
    n.attribute(attr)
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.0)
}

fn has_class(n: Node, class: &str) -> bool {
    n.attribute("class")
        .is_some_and(|c| c.split(' ').any(|w| w == class))
}

fn inside(n: Node, class: &str) -> bool {
    n.ancestors().any(|a| has_class(a, class))
}

/// Liang–Barsky: the segment a–b meets the closed box.
fn meets(a: (f64, f64), b: (f64, f64), (x0, y0, x1, y1): Box2) -> bool {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                lo = lo.max(t);
            } else {
                hi = hi.min(t);
            }
        }
    }
    lo <= hi
}

fn points(n: Node) -> Vec<(f64, f64)> {
    n.attribute("points")
        .unwrap_or("")
        .split_whitespace()
        .filter_map(|p| {
            let (x, y) = p.split_once(',')?;
            Some((x.parse().ok()?, y.parse().ok()?))
        })
        .collect()
}

fn legend_boxes(doc: &Document) -> Vec<Box2> {
    doc.descendants()
        .filter(|n| has_class(*n, "legend-box"))
        .map(|n| {
            let (x, y) = (num(n, "x"), num(n, "y"));
            (x, y, x + num(n, "width"), y + num(n, "height"))
        })
        .collect()
}

/// Data segments of a chart, px: polylines, marker lines, dots (as their horizontal diameter).
fn chart_marks(doc: &Document) -> Vec<((f64, f64), (f64, f64))> {
    let mut out = Vec::new();
    for n in doc.descendants().filter(|n| !inside(*n, "legend")) {
        match n.tag_name().name() {
            "polyline" => out.extend(points(n).windows(2).map(|w| (w[0], w[1]))),
            "line" if has_class(n, "marker") => {
                out.push(((num(n, "x1"), num(n, "y1")), (num(n, "x2"), num(n, "y2"))))
            }
            "circle" => {
                let (cx, cy, r) = (num(n, "cx"), num(n, "cy"), num(n, "r"));
                out.push(((cx - r, cy), (cx + r, cy)));
            }
            _ => {}
        }
    }
    out
}

fn check_chart(name: &str, svg: &str) {
    let doc = Document::parse(svg).unwrap();
    let boxes = legend_boxes(&doc);
    assert!(
        !boxes.is_empty() || !svg.contains("class=\"legend\""),
        "{name}"
    );
    let marks = chart_marks(&doc);
    for b in &boxes {
        if let Some(m) = marks.iter().find(|(p, q)| meets(*p, *q, *b)) {
            panic!("{name}: the legend at {b:?} covers data {m:?}");
        }
    }
}

fn check_map(name: &str, svg: &str) {
    let doc = Document::parse(svg).unwrap();
    let clip = doc
        .descendants()
        .find(|n| n.tag_name().name() == "clipPath")
        .and_then(|c| c.children().find(|n| n.tag_name().name() == "rect"))
        .unwrap_or_else(|| panic!("{name}: no clip of the drawing"));
    let right = num(clip, "x") + num(clip, "width");
    let boxes = legend_boxes(&doc);
    assert!(!boxes.is_empty(), "{name}: a legend");
    for b in &boxes {
        assert!(
            right < b.0,
            "{name}: the clip runs under the legend at {b:?}"
        );
    }
    for n in doc.descendants().filter(|n| has_class(*n, "legend")) {
        assert!(
            !inside(n.parent().unwrap(), "plot"),
            "{name}: legend clipped"
        );
    }
    let drawn = ["polyline", "polygon", "circle", "image", "path"];
    for n in doc
        .descendants()
        .filter(|n| drawn.contains(&n.tag_name().name()))
    {
        // The animation's moving markers are drawn over the finished map, inside the area.
        let moving = n.children().any(|c| c.has_tag_name("animateMotion"));
        if inside(n, "legend") || moving {
            continue;
        }
        assert!(
            inside(n, "plot"),
            "{name}: a <{}> outside the clipped drawing",
            n.tag_name().name()
        );
    }
}

fn check_report(s: &Scenario) {
    let plans: Vec<_> = [Method::Field, Method::Voronoi]
        .into_iter()
        .map(|m| plan(s, m))
        .collect();
    let p = &plans[0];
    let sim = coplan::sim::simulate(s, p);
    let mut files = coplan::report::plan_files(s, p);
    files.extend(coplan::report::plan_files(s, &plans[1]));
    files.extend(coplan::report::sim_files(s, &sim));
    files.push(("compare.svg", coplan::report::compare_svg(s, &plans)));
    for (name, text) in files.iter().filter(|f| f.0.ends_with(".svg")) {
        let label = format!("{} {name}", s.name());
        match *name {
            "tot.svg" | "compare.svg" => check_chart(&label, text),
            _ => check_map(name, text),
        }
    }
}

#[test]
fn legends_never_cover_plotted_data() {
    let mut scenarios = vec![Scenario::paper().unwrap()];
    for name in ["two_targets.toml", "corridor.toml", "walled.toml"] {
        scenarios.push(Scenario::load(&problem(name)).unwrap());
    }
    // Random layouts put threats on the area's edge and teams of every size.
    for (k, family) in Family::CAMPAIGN.into_iter().enumerate() {
        scenarios.push(generate(family, 9100 + k as u64));
    }
    for s in &scenarios {
        check_report(s);
    }
}

#[test]
fn the_field_figure_has_a_colour_bar_and_names_its_target_and_field() {
    let s = Scenario::paper().unwrap();
    let p = plan(&s, Method::Field);
    let files = coplan::report::plan_files(&s, &p);
    let svg = &files.iter().find(|f| f.0 == "field.svg").unwrap().1;
    let doc = Document::parse(svg).unwrap();
    let caption = doc
        .descendants()
        .find(|n| has_class(*n, "caption"))
        .and_then(|n| n.text())
        .expect("a caption");
    assert_eq!(caption, "target T1: steady");
    let bar = doc
        .descendants()
        .find(|n| n.attribute("id") == Some("colour-bar"))
        .expect("a colour bar");
    assert!(bar.descendants().any(|n| n.has_tag_name("image")));
    // Labels every three decades from the field's largest value (the goal's 1000) down twelve.
    let labels: Vec<&str> = bar
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .collect();
    assert_eq!(
        labels,
        [
            "colour: log₁₀ u",
            "u = 10^3.0",
            "u = 10^0.0",
            "u = 10^-3.0",
            "u = 10^-6.0",
            "u = 10^-9.0"
        ]
    );
}

#[test]
fn the_exporters_are_the_report_files_in_order() {
    use coplan::report::{Exporter, PLAN_EXPORTERS, PLAN_FILES, SIM_EXPORTERS, SIM_FILES};
    let plan_names: Vec<&str> = PLAN_EXPORTERS.iter().map(|e| e.file_name()).collect();
    assert_eq!([plan_names, vec!["summary.md"]].concat(), PLAN_FILES);
    let sim_names: Vec<&str> = SIM_EXPORTERS.iter().map(|e| e.file_name()).collect();
    assert_eq!(sim_names, SIM_FILES);
    // An exporter that does not apply writes nothing: a Voronoi plan has no field figure.
    let s = Scenario::paper().unwrap();
    let p = plan(&s, Method::Voronoi);
    let names: Vec<&str> = coplan::report::plan_files(&s, &p)
        .iter()
        .map(|f| f.0)
        .collect();
    assert!(!names.contains(&"field.svg") && names.contains(&"roadmap.svg"));
}
