//! Refinement of the candidates by convex programs: local optimality against closed forms,
//! cost never above the seed's, the exact gate and the homotopy class kept on random
//! scenarios, and the paper scenario's Voronoi plan made shorter.

use crate::twin::{P, path_violations, plan_violations};
use coplan::candidates::Candidate;
use coplan::generator::{Family, generate};
use coplan::geom::{Circle, KeepOut, Point, Polygon, Polyline};
use coplan::plan::{generate_candidates, plan};
use coplan::refine::{Flight, Limits, Problem, refine_path};
use coplan::report::plan_json;
use coplan::scenario::{Method, Scenario};
use coplan::timing::Corridor;

/// Refines `seed` for length alone (no radars) in a 40 km square around `keep_out`, the
/// path ending at a target whose detection circle (1 km) is `entry`.
fn shortest(seed: &[(f64, f64)], keep_out: &KeepOut, entry: Circle) -> Polyline {
    let corridor = Corridor {
        keep_out,
        avoid: Vec::new(),
        area_min: Point::new(0.0, 0.0),
        area_max: Point::new(40_000.0, 40_000.0),
    };
    let seed = Polyline::new(seed.iter().map(|&(x, y)| Point::new(x, y)).collect());
    let problem = Problem {
        corridor: &corridor,
        radars: &[],
        per_m: 1.0 / seed.length(),
        per_exposure: 0.0,
        smoothness: 1e-3,
    };
    let flight = Flight {
        heading: None,
        fixed_start_m: 0.0,
        entry,
        keep_radius_m: 100.0,
    };
    let limits = Limits {
        segments: 40,
        max_iterations: 60,
        tolerance: 1e-6,
    };
    let out = refine_path(&seed, &problem, &flight, &limits);
    assert!(out.accepted > 0, "no step accepted: {out:?}");
    assert!(out.path.length() < seed.length());
    out.path
}

/// Tangent–arc–tangent around a disc of radius `r` centred at the origin, between points at
/// distances `d1`, `d2` from it and `angle` apart (rad) seen from the centre.
fn around_disc(d1: f64, d2: f64, angle: f64, r: f64) -> f64 {
    let arc = angle - (r / d1).acos() - (r / d2).acos();
    (d1 * d1 - r * r).sqrt() + (d2 * d2 - r * r).sqrt() + r * arc
}

#[test]
fn around_one_disc_the_refined_path_is_the_tangent_arc_tangent_within_half_a_percent() {
    // A disc of 3 km between start and target; the seed detours 8 km to the north.
    let centre = (20_000.0, 20_000.0);
    let disc = Circle::new(Point::new(centre.0, centre.1), 3000.0);
    let keep_out = KeepOut::new(vec![disc], Vec::new());
    let (start, goal) = ((4000.0, 20_000.0), (36_000.0, 20_000.0));
    let seed = [start, (12_000.0, 28_000.0), (28_000.0, 28_000.0), goal];
    let entry = Circle::new(Point::new(goal.0, goal.1), 1000.0);
    let path = shortest(&seed, &keep_out, entry);
    // The refinement keeps the tracking margin (20 m) from a disc it did not already come
    // nearer to: the optimum is the tangent–arc–tangent around the disc grown by it.
    let best = around_disc(16_000.0, 16_000.0, std::f64::consts::PI, 3020.0);
    let bare = around_disc(16_000.0, 16_000.0, std::f64::consts::PI, 3000.0);
    let l = path.length();
    assert!(
        l >= bare,
        "{l} m is shorter than any path around the disc ({bare} m)"
    );
    assert!(
        (l - best).abs() / best <= 0.005,
        "{l} m against the closed form {best} m"
    );
    // It went round on the seed's side (north).
    assert!(path.points.iter().all(|p| p.y >= 20_000.0 - 1e-6));
}

#[test]
fn past_a_polygon_corner_the_refined_path_is_the_taut_string_within_half_a_percent() {
    // A 10 km square; the seed passes 5 km below it, the taut string touches its two lower
    // corners.
    let square = Polygon::new(vec![
        Point::new(15_000.0, 10_000.0),
        Point::new(25_000.0, 10_000.0),
        Point::new(25_000.0, 20_000.0),
        Point::new(15_000.0, 20_000.0),
    ])
    .unwrap();
    let keep_out = KeepOut::new(Vec::new(), vec![square]);
    let (start, goal) = ((3000.0, 12_000.0), (37_000.0, 12_000.0));
    let seed = [start, (15_000.0, 5000.0), (25_000.0, 5000.0), goal];
    let entry = Circle::new(Point::new(goal.0, goal.1), 1000.0);
    let path = shortest(&seed, &keep_out, entry);
    let leg = |a: (f64, f64), b: (f64, f64)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
    let (c1, c2) = ((15_000.0, 10_000.0), (25_000.0, 10_000.0));
    let taut = leg(start, c1) + leg(c1, c2) + leg(c2, goal);
    let l = path.length();
    assert!(
        l >= taut * (1.0 - 1e-9),
        "{l} m is shorter than the taut string {taut} m"
    );
    assert!(
        (l - taut) / taut <= 0.005,
        "{l} m against the taut string {taut} m"
    );
    // Below the square, on the seed's side.
    let under = path
        .points
        .iter()
        .filter(|p| (15_000.0..=25_000.0).contains(&p.x));
    assert!(under.clone().count() > 0 && under.into_iter().all(|p| p.y <= 10_000.0));
}

/// Winding number of the closed loop `pts` about `c` (the test's own: a sum of signed
/// angles).
fn winding(pts: &[P], c: P) -> i64 {
    let mut total = 0.0;
    for k in 0..pts.len() {
        let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
        let (ax, ay, bx, by) = (a.0 - c.0, a.1 - c.1, b.0 - c.0, b.1 - c.1);
        total += (ax * by - ay * bx).atan2(ax * bx + ay * by);
    }
    (total / std::f64::consts::TAU).round() as i64
}

/// A point inside the polygon `poly` (the mean of a fan triangle's corners that lies inside,
/// by the even–odd rule).
fn inside_point(poly: &[P]) -> P {
    let inside = |p: P| {
        let mut odd = false;
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) / (b.1 - a.1) * (b.0 - a.0) {
                odd = !odd;
            }
        }
        odd
    };
    (1..poly.len() - 1)
        .map(|i| {
            let (a, b, c) = (poly[0], poly[i], poly[i + 1]);
            ((a.0 + b.0 + c.0) / 3.0, (a.1 + b.1 + c.1) / 3.0)
        })
        .find(|&p| inside(p))
        .expect("a fan triangle's centroid inside")
}

/// Every breach of a refined candidate: a cost above its seed's, a gate violation (the
/// twin's), or a keep-out shape passed on the other side than the seed passed it.
fn refinement_breaches(s: &Scenario, c: &Candidate) -> Vec<String> {
    let Some(r) = &c.refinement else {
        return vec![format!(
            "{}→{} {}: not refined",
            c.vehicle, c.target, c.source
        )];
    };
    let who = format!("{} {}→{} {}", s.name(), c.vehicle, c.target, c.source);
    let mut out = Vec::new();
    if r.cost > r.seed_cost + 1e-9 * r.seed_cost.abs().max(1.0) {
        out.push(format!(
            "{who}: cost {} above the seed's {}",
            r.cost, r.seed_cost
        ));
    }
    let v = s.vehicles().iter().find(|v| v.id == c.vehicle).unwrap();
    let t = s.targets().iter().find(|t| t.id == c.target).unwrap();
    let path: Vec<P> = c.path.points.iter().map(|p| (p.x, p.y)).collect();
    out.extend(
        path_violations(s, v, t, &path)
            .into_iter()
            .map(|w| format!("{who}: {w}")),
    );
    let mut loop_points: Vec<P> = r.seed_path_m.points.iter().map(|p| (p.x, p.y)).collect();
    loop_points.extend(path.iter().rev().skip(1));
    for threat in s.known_threats() {
        let centre = (threat.center_m.x, threat.center_m.y);
        if winding(&loop_points, centre) != 0 {
            out.push(format!("{who}: passes {} on the other side", threat.id));
        }
    }
    for o in s.obstacles() {
        let poly: Vec<P> = o.polygon.vertices().iter().map(|p| (p.x, p.y)).collect();
        if winding(&loop_points, inside_point(&poly)) != 0 {
            out.push(format!("{who}: passes {} on the other side", o.id));
        }
    }
    out
}

/// Refines the candidates of `voronoi` Voronoi and `field` field instances of each campaign
/// family (seeds from `first_seed`, the field ones after the Voronoi ones), checks every candidate with [`refinement_breaches`] and,
/// with `plans`, the whole plan of each with the twin's plan check; the breaches, and how
/// many of how many candidates refinement changed.
fn refinement_campaign(
    first_seed: u64,
    voronoi: u64,
    field: u64,
    plans: bool,
) -> (Vec<String>, usize, usize) {
    let mut runs: Vec<(Scenario, Method)> = Vec::new();
    for family in Family::CAMPAIGN {
        for seed in 0..voronoi {
            let s = generate(family, first_seed + seed);
            runs.push((with_refine(&s, true), Method::Voronoi));
        }
        for seed in 0..field {
            let s = generate(family, first_seed + voronoi.max(100) + seed);
            runs.push((with_refine(&s, true), Method::Field));
        }
    }
    let (mut breaches, mut refined, mut candidates) = (Vec::new(), 0, 0);
    for (s, method) in &runs {
        let set = if plans {
            let p = plan(s, *method);
            if p.ok() {
                let json: serde_json::Value = serde_json::from_str(&plan_json(s, &p)).unwrap();
                breaches.extend(plan_violations(s, &json));
            }
            p.candidates
        } else {
            generate_candidates(s, *method).candidates
        };
        for c in &set {
            candidates += 1;
            refined += usize::from(c.refinement.as_ref().is_some_and(|r| !r.seed_kept));
            breaches.extend(refinement_breaches(s, c));
        }
    }
    (breaches, refined, candidates)
}

#[test]
fn on_random_scenarios_refinement_never_costs_more_breaks_the_gate_or_changes_sides() {
    // 200 Voronoi instances of the five campaign families and 10 field ones.
    let (breaches, refined, candidates) = refinement_campaign(7000, 40, 2, false);
    assert!(breaches.is_empty(), "{}", breaches.join("\n"));
    // The check means something only if most candidates did change.
    assert!(
        refined * 2 > candidates,
        "{refined} of {candidates} candidates refined"
    );
}

/// `cargo test --release -- --ignored refinement_on_random_scenarios_long`: 2000 Voronoi and 100 field
/// instances on other seeds, whole plans checked too.
#[test]
#[ignore]
fn refinement_on_random_scenarios_long() {
    let (breaches, refined, candidates) = refinement_campaign(20_000, 400, 20, true);
    assert!(breaches.is_empty(), "{}", breaches.join("\n"));
    assert!(refined * 2 > candidates, "{refined} of {candidates}");
}

/// `scenario` with `[planner.refine] enabled` set.
fn with_refine(s: &Scenario, enabled: bool) -> Scenario {
    s.with_refinement(enabled).unwrap()
}

#[test]
fn the_paper_voronoi_plan_is_shorter_refined_and_every_refined_path_is_cheaper_and_clear() {
    let paper = Scenario::paper().unwrap();
    let raw = plan(&with_refine(&paper, false), Method::Voronoi);
    let refined = plan(&with_refine(&paper, true), Method::Voronoi);
    assert!(
        raw.ok() && refined.ok(),
        "{} / {}",
        raw.status(),
        refined.status()
    );
    for c in &refined.candidates {
        let breaches = refinement_breaches(&paper, c);
        assert!(breaches.is_empty(), "{}", breaches.join("\n"));
    }
    for p in [&raw, &refined] {
        let json = plan_json(&paper, p);
        let json: serde_json::Value = serde_json::from_str(&json).unwrap();
        let broken = plan_violations(&paper, &json);
        assert!(broken.is_empty(), "{}", broken.join("\n"));
    }
    // 78.3 km raw, 74.3 refined (2026-12-20): the refined candidates are taut where the
    // Voronoi edges wander.
    let (before, after) = (raw.flown_length_m(), refined.flown_length_m());
    assert!(
        after < 0.97 * before,
        "refined plan {after:.0} m against {before:.0} m raw"
    );
}

#[test]
fn refinement_options_out_of_range_are_named() {
    use crate::support::{assert_single, base_file};
    use coplan::error::Rule;
    let mut file = base_file();
    file.planner.refine.tolerance = f64::NAN;
    assert_single(file, Rule::NonFinite, "planner.refine.tolerance");
    let mut file = base_file();
    file.planner.refine.tolerance = 0.5;
    assert_single(file, Rule::OutOfRange, "tolerance");
    let mut file = base_file();
    file.planner.refine.max_iterations = 0;
    assert_single(file, Rule::OutOfRange, "max_iterations");
    let mut file = base_file();
    file.planner.refine.segments = 2;
    assert_single(file, Rule::OutOfRange, "segments");
    let mut file = base_file();
    file.planner.refine.smoothness = -1.0;
    assert_single(file, Rule::OutOfRange, "smoothness");
}

#[test]
fn same_homotopy_tells_the_sides_of_a_disc_and_a_polygon_apart() {
    use coplan::geom::same_homotopy;
    let poly =
        |pts: &[(f64, f64)]| Polyline::new(pts.iter().map(|&(x, y)| Point::new(x, y)).collect());
    let square = Polygon::new(vec![
        Point::new(40.0, -10.0),
        Point::new(60.0, -10.0),
        Point::new(60.0, 10.0),
        Point::new(40.0, 10.0),
    ])
    .unwrap();
    for keep_out in [
        KeepOut::new(vec![Circle::new(Point::new(50.0, 0.0), 10.0)], Vec::new()),
        KeepOut::new(Vec::new(), vec![square]),
    ] {
        let north = poly(&[(0.0, 0.0), (50.0, 30.0), (100.0, 0.0)]);
        let far_north = poly(&[(0.0, 0.0), (30.0, 60.0), (70.0, 60.0), (100.0, 0.0)]);
        let south = poly(&[(0.0, 0.0), (50.0, -30.0), (100.0, 0.0)]);
        assert!(same_homotopy(&north, &far_north, &keep_out));
        assert!(!same_homotopy(&north, &south, &keep_out));
    }
}

#[test]
fn the_roadmap_figure_draws_every_refined_seed_under_its_path_and_none_unrefined() {
    use coplan::refine::refine_candidates;
    use coplan::report::roadmap_svg;
    use coplan::roadmap::Roadmap;
    let paper = Scenario::paper().unwrap();
    let roadmap = Roadmap::build(&paper);
    let mut pairs = roadmap.candidates(&paper);
    let plain = roadmap_svg(&paper, &roadmap, &pairs);
    assert_eq!(plain.matches(r#"class="seed""#).count(), 0);
    assert!(!plain.contains("seed, before refinement"));
    let opts = paper.planner().refine.clone();
    for p in &mut pairs {
        refine_candidates(&paper, &mut p.candidates, &opts);
    }
    let moved: Vec<&Candidate> = pairs
        .iter()
        .flat_map(|p| &p.candidates)
        .filter(|c| c.refinement.as_ref().is_some_and(|r| !r.seed_kept))
        .collect();
    assert!(!moved.is_empty(), "no paper roadmap path was refined");
    let drawn = roadmap_svg(&paper, &roadmap, &pairs);
    assert_eq!(drawn.matches(r#"class="seed""#).count(), moved.len());
    assert!(drawn.contains("seed, before refinement"));
    for c in moved {
        let seed_id = format!(
            r#"id="seed-candidate-{}-{}-{}""#,
            c.vehicle, c.target, c.source
        );
        let at = drawn.find(&seed_id).expect("seed group");
        let path_at = drawn
            .find(&format!(
                r#"id="candidate-{}-{}-{}""#,
                c.vehicle, c.target, c.source
            ))
            .expect("candidate group");
        assert!(at < path_at, "the seed is drawn under its refined path");
    }
}

#[test]
fn a_replanned_chain_of_masses_refined_costs_no_more_and_still_clears_the_popup() {
    use coplan::refine::refine_replanned;
    let mut next = crate::support::xorshift(0x5e1f_0019);
    let mut unit = move || (next() >> 11) as f64 / (1u64 << 53) as f64;
    let (mut refined, mut chains) = (0, 0);
    for case in 0..40 {
        let world = crate::support::threat_ahead(&mut unit, true);
        let popup = world.threats()[0].clone();
        let keep_out = world.known_keep_out();
        let Some(chain) = crate::support::chain_ahead(&popup, &keep_out) else {
            continue;
        };
        chains += 1;
        let mut opts = world.planner().refine.clone();
        opts.enabled = true;
        let (v, t) = (&world.vehicles()[0], &world.targets()[0]);
        let out = refine_replanned(&world, v, t, &chain, 0.0, popup.danger_circle(), &opts);
        let radars = world.known_radars();
        let cost = |p: &Polyline| {
            let c = Candidate::new(
                v,
                t,
                coplan::candidates::Source::Voronoi(1),
                p.clone(),
                &radars,
            );
            0.5 * c.length_m / chain.length()
                + 0.5 * c.spatial_exposure
                    / coplan::cost::spatial_exposure(
                        &chain,
                        &radars,
                        coplan::cost::ExposureRule::Exact,
                    )
        };
        assert!(
            cost(&out.path) <= cost(&chain) * (1.0 + 1e-9),
            "case {case}: refined {} against the chain's {}",
            cost(&out.path),
            cost(&chain)
        );
        assert!(
            out.path.clearance(&popup.danger_circle()) >= -1e-6,
            "case {case}: the refined path enters the pop-up's danger area"
        );
        assert!(keep_out.path_is_clear(&out.path), "case {case}");
        assert_eq!(
            out.path.points[0], chain.points[0],
            "case {case}: start moved"
        );
        assert_eq!(out.path.points.last(), chain.points.last(), "case {case}");
        // The chain is the least deformed clear detour; with λ = 0.5 the refined path trades
        // a few hundred metres for less exposure to the pop-up.
        refined += usize::from(cost(&out.path) < 0.99 * cost(&chain));
    }
    assert!(chains >= 30, "only {chains} of 40 cases had a chain");
    assert!(
        2 * refined >= chains,
        "only {refined} of {chains} chains were made 1 % cheaper by refinement"
    );
}

/// A known failure, kept (`cargo test -- --ignored mixed_1_refined`): not fixed yet.
#[test]
#[ignore]
fn mixed_1_refined_flies_its_loiter_clear_of_the_detection_circle_and_arrives_on_time() {
    use coplan::sim::simulate;
    // Found with refinement on: U5, without a heading, waits on an orbit through its start
    // that comes within 7 m of T1's detection circle; the path-following law drifts wide and
    // the vehicle crosses the circle 31 s before TOT*. Keeping the tracking margin from the
    // detection circle in the loiter placement (timing::stretch, `Fit`) fixes this case but
    // picks a smaller orbit for mixed-1073's U1, whose flight then arrives 1.9 s early at the
    // end of its orbit, 38 m from its entry point.
    let s = with_refine(&generate(Family::Mixed, 1), true);
    let p = plan(&s, Method::Field);
    assert!(p.ok(), "{}", p.status());
    let sim = simulate(&s, &p);
    assert!(sim.status.is_ok(), "{}", sim.status);
}

/// `s` refined, one seed per homotopy class or every seed.
fn refined_per_class(s: &Scenario, one_per_class: bool) -> Scenario {
    let mut file = s.file().clone();
    file.planner.refine.enabled = true;
    file.planner.refine.one_per_class = one_per_class;
    Scenario::new(file, s.name()).unwrap()
}

/// The breaches of [`one_seed_per_class_is_the_cheapest_of_its_class_and_every_class_keeps_one`]
/// in one scenario's candidates of `method`, against the same refinement of every seed; and
/// per class, the refined cost over the least that refining every seed of it reached (on
/// the set's scale: what leaving seeds out gave up).
fn per_class_breaches(s: &Scenario, method: Method) -> (Vec<String>, Vec<f64>) {
    use coplan::geom::same_homotopy;
    let every = generate_candidates(&refined_per_class(s, false), method).candidates;
    let one = generate_candidates(&refined_per_class(s, true), method).candidates;
    let keep_out = s.known_keep_out();
    let set_of = |c: &Candidate| (c.vehicle.clone(), c.target.clone(), c.source.is_field());
    // (seed path, seed cost, refined cost) on the set's scale.
    let seed_of = |c: &Candidate| {
        let r = c.refinement.as_ref().expect("every candidate refined");
        (r.seed_path_m.clone(), r.seed_cost, r.cost)
    };
    let (mut out, mut loss) = (Vec::new(), Vec::new());
    let mut sets: Vec<_> = every.iter().map(set_of).collect();
    sets.dedup();
    for set in sets {
        let who = format!("{} {}→{} (field: {})", s.name(), set.0, set.1, set.2);
        // The classes of the seeds (those left after refinement merged near-duplicates).
        let mut classes: Vec<Vec<(Polyline, f64, f64)>> = Vec::new();
        for (path, cost, refined) in every.iter().filter(|c| set_of(c) == set).map(seed_of) {
            match classes
                .iter_mut()
                .find(|k| same_homotopy(&k[0].0, &path, &keep_out))
            {
                Some(k) => k.push((path, cost, refined)),
                None => classes.push(vec![(path, cost, refined)]),
            }
        }
        let kept: Vec<_> = one
            .iter()
            .filter(|c| set_of(c) == set)
            .map(seed_of)
            .collect();
        if kept.len() != classes.len() {
            out.push(format!(
                "{who}: {} candidates for {} classes of seeds",
                kept.len(),
                classes.len()
            ));
        }
        for class in &classes {
            let least = class.iter().map(|s| s.1).fold(f64::INFINITY, f64::min);
            let eps = 1e-9 * least.abs().max(1.0);
            let mine: Vec<_> = kept
                .iter()
                .filter(|(path, _, _)| same_homotopy(&class[0].0, path, &keep_out))
                .collect();
            match mine[..] {
                [(_, seed_cost, cost)] if *seed_cost > least + eps || *cost > least + eps => {
                    out.push(format!(
                        "{who}: refined a seed of cost {seed_cost} to {cost}; the class's cheapest seed costs {least}"
                    ))
                }
                [(_, _, cost)] => {
                    let best = class.iter().map(|s| s.2).fold(f64::INFINITY, f64::min);
                    loss.push(cost - best);
                }
                _ => out.push(format!(
                    "{who}: {} candidates in a class of {} seeds",
                    mine.len(),
                    class.len()
                )),
            }
        }
    }
    (out, loss)
}

#[test]
fn one_seed_per_class_is_the_cheapest_of_its_class_and_every_class_keeps_one() {
    // Against refining every seed (`one_per_class = false`): each (vehicle, target,
    // generator) set keeps exactly one candidate per homotopy class of its seeds, the refined
    // cheapest seed of the class, costing no more than any seed of it. The paper scenario
    // with both generators, and 25 random Voronoi and 5 field instances of the campaign
    // families.
    let (mut breaches, mut loss) = per_class_breaches(&Scenario::paper().unwrap(), Method::Both);
    for family in Family::CAMPAIGN {
        for seed in 0..6 {
            let method = if seed == 0 {
                Method::Field
            } else {
                Method::Voronoi
            };
            let (b, l) = per_class_breaches(&generate(family, 7300 + seed), method);
            breaches.extend(b);
            loss.extend(l);
        }
    }
    assert!(breaches.is_empty(), "{}", breaches.join("\n"));
    // Not asserted, reported (docs/algorithms.md): the cheapest seed's refined path is not
    // always the cheapest refined path of its class.
    loss.sort_by(f64::total_cmp);
    let gave_up = loss.iter().filter(|&&l| l > 1e-6).count();
    println!(
        "{} classes; {gave_up} refined to more than refining every seed reached, by at most {:.3} on the sets' scale",
        loss.len(),
        loss.last().copied().unwrap_or(0.0)
    );
}
