//! The Voronoi roadmap: Yen against the `pathfinding` oracle, the Voronoi property, exact
//! keep-out checks on every candidate, pruning of the corridor, and monotonicity in λ.

use crate::support::{all_problems, problem, xorshift};
use coplan::Scenario;
use coplan::geom::Point;
use coplan::roadmap::{Roadmap, voronoi_diagram, yen};
use coplan::scenario::Area;
use petgraph::graph::{DiGraph, NodeIndex};
use proptest::prelude::*;

/// Our Yen's costs on a graph given as arcs (from, to, weight).
fn our_costs(n: usize, arcs: &[(usize, usize, u32)], from: usize, to: usize, k: usize) -> Vec<u32> {
    let mut g: DiGraph<(), f64> = DiGraph::new();
    let ids: Vec<NodeIndex> = (0..n).map(|_| g.add_node(())).collect();
    for &(a, b, w) in arcs {
        g.add_edge(ids[a], ids[b], f64::from(w));
    }
    yen(&g, ids[from], ids[to], k)
        .iter()
        .map(|(c, _)| *c as u32)
        .collect()
}

/// `pathfinding`'s Yen on the same arcs.
fn oracle_costs(arcs: &[(usize, usize, u32)], from: usize, to: usize, k: usize) -> Vec<u32> {
    let succ = |n: &usize| {
        arcs.iter()
            .filter(|a| a.0 == *n)
            .map(|a| (a.1, a.2))
            .collect::<Vec<_>>()
    };
    pathfinding::directed::yen::yen(&from, succ, |n| *n == to, k)
        .into_iter()
        .map(|(_, c)| c)
        .collect()
}

#[test]
fn yen_matches_the_wikipedia_example() {
    // c d e f g h = 0 1 2 3 4 5
    let arcs = [
        (0, 1, 3),
        (0, 2, 2),
        (1, 3, 4),
        (2, 1, 1),
        (2, 3, 2),
        (2, 4, 3),
        (3, 4, 2),
        (3, 5, 1),
        (4, 5, 2),
    ];
    assert_eq!(our_costs(6, &arcs, 0, 5, 3), vec![5, 7, 8]);
    let all = our_costs(6, &arcs, 0, 5, 10);
    assert_eq!(all.len(), 7);
    assert_eq!(all, oracle_costs(&arcs, 0, 5, 10));
    assert!(our_costs(6, &arcs, 0, 5, 0).is_empty());
}

/// Every simple path's cost by depth-first enumeration, sorted: the exact oracle.
fn brute_force_costs(n: usize, arcs: &[(usize, usize, u32)], from: usize, to: usize) -> Vec<u32> {
    fn walk(
        at: usize,
        to: usize,
        arcs: &[(usize, usize, u32)],
        seen: &mut Vec<bool>,
        cost: u32,
        out: &mut Vec<u32>,
    ) {
        if at == to {
            out.push(cost);
            return;
        }
        for &(a, b, w) in arcs.iter().filter(|a| a.0 == at) {
            if !seen[b] {
                seen[b] = true;
                walk(b, to, arcs, seen, cost + w, out);
                seen[b] = false;
            }
            let _ = a;
        }
    }
    let mut seen = vec![false; n];
    seen[from] = true;
    let mut out = Vec::new();
    walk(from, to, arcs, &mut seen, 0, &mut out);
    out.sort_unstable();
    out
}

/// A seeded random digraph: 4–12 nodes, each arc present with probability 0.35.
fn random_graph(
    next: &mut impl FnMut() -> u64,
    weight: &mut impl FnMut(usize, &mut dyn FnMut() -> u64) -> u32,
) -> (usize, Vec<(usize, usize, u32)>, usize) {
    let n = 4 + (next() % 9) as usize;
    let mut arcs = Vec::new();
    for a in 0..n {
        for b in 0..n {
            if a != b && next() % 100 < 35 {
                let w = weight(arcs.len(), next);
                arcs.push((a, b, w));
            }
        }
    }
    (n, arcs, 1 + (next() % 8) as usize)
}

#[test]
fn yen_matches_brute_force_on_200_random_graphs_with_ties() {
    let mut next = xorshift(0x9e37_79b9_7f4a_7c15);
    for case in 0..200 {
        let (n, arcs, k) = random_graph(&mut next, &mut |_, rnd| 1 + (rnd() % 20) as u32);
        let mut expected = brute_force_costs(n, &arcs, 0, n - 1);
        expected.truncate(k);
        assert_eq!(
            our_costs(n, &arcs, 0, n - 1, k),
            expected,
            "case {case}: {arcs:?}, k = {k}"
        );
    }
}

#[test]
fn yen_matches_pathfinding_on_200_random_graphs_without_ties() {
    // Arc weights are distinct powers of two, so no two paths cost the same. (With ties,
    // pathfinding 4.16 can return a wrong path: see the regression test below.)
    let mut next = xorshift(0x2545_f491_4f6c_dd1d);
    for case in 0..200 {
        let (n, arcs, k) = random_graph(&mut next, &mut |i, _| 1u32 << (i % 31));
        let arcs: Vec<_> = arcs.into_iter().take(31).collect();
        assert_eq!(
            our_costs(n, &arcs, 0, n - 1, k),
            oracle_costs(&arcs, 0, n - 1, k),
            "case {case}: {arcs:?}, k = {k}"
        );
    }
}

#[test]
fn yen_explores_deviations_of_tied_paths_before_choosing_the_next() {
    // Three paths tie at 39; the sixth cheapest (42, 0-6-2-4-5-7) deviates from the third of
    // them. pathfinding 4.16 accepts tied paths in a batch but picks the next path before
    // exploring their deviations, and returns 49 here.
    let arcs = [
        (0, 2, 19),
        (0, 4, 4),
        (0, 5, 17),
        (0, 6, 5),
        (1, 2, 9),
        (1, 6, 19),
        (1, 7, 3),
        (2, 0, 6),
        (2, 3, 11),
        (2, 4, 8),
        (3, 0, 10),
        (3, 6, 6),
        (4, 2, 2),
        (4, 3, 8),
        (4, 5, 13),
        (5, 1, 19),
        (5, 2, 1),
        (5, 3, 7),
        (5, 6, 8),
        (5, 7, 9),
        (6, 0, 19),
        (6, 2, 7),
        (6, 4, 12),
        (7, 1, 5),
        (7, 2, 5),
        (7, 4, 9),
        (7, 5, 11),
    ];
    assert_eq!(our_costs(8, &arcs, 0, 7, 6), vec![26, 26, 39, 39, 39, 42]);
    assert_eq!(
        brute_force_costs(8, &arcs, 0, 7)[..6],
        [26, 26, 39, 39, 39, 42]
    );
}

fn layout() -> impl Strategy<Value = Vec<Point>> {
    let free = prop::collection::vec((0.0..10_000.0f64, 0.0..10_000.0f64), 0..30).prop_map(|v| {
        v.into_iter()
            .map(|(x, y)| Point::new(x, y))
            .collect::<Vec<_>>()
    });
    let collinear = (1usize..12, 0.0..10_000.0f64).prop_map(|(n, y)| {
        (0..n)
            .map(|i| Point::new(500.0 + 800.0 * i as f64, y))
            .collect()
    });
    let with_duplicates = prop::collection::vec((0.0..10_000.0f64, 0.0..10_000.0f64), 1..10)
        .prop_map(|v| v.iter().chain(&v).map(|&(x, y)| Point::new(x, y)).collect());
    prop_oneof![free, collinear, with_duplicates]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn voronoi_vertices_are_equidistant_from_their_three_nearest_sites(sites in layout()) {
        let area = Area { min_m: Point::new(0.0, 0.0), max_m: Point::new(10_000.0, 10_000.0) };
        let d = voronoi_diagram(&sites, &area);
        for (v, gens) in &d.vertices {
            let gens: Vec<usize> = gens.iter().map(|g| g.expect("a vertex inside the area comes from real sites")).collect();
            let r: Vec<f64> = gens.iter().map(|&g| v.distance(sites[g])).collect();
            let scale = r[0].max(1.0);
            prop_assert!((r[0] - r[1]).abs() <= 1e-6 * scale && (r[0] - r[2]).abs() <= 1e-6 * scale, "{r:?}");
            let nearest = sites.iter().map(|s| v.distance(*s)).fold(f64::INFINITY, f64::min);
            prop_assert!(nearest >= r[0] - 1e-6 * scale, "a site is nearer than the generators");
        }
        for e in &d.edges {
            for p in e.ends {
                prop_assert!(area.contains(p));
            }
        }
    }
}

#[test]
fn no_candidate_enters_a_keep_out_and_walled_has_no_path() {
    for path in all_problems() {
        let s = Scenario::load(&path).unwrap();
        let keep_out = s.known_keep_out();
        let roadmap = Roadmap::build(&s);
        for pair in roadmap.candidates(&s) {
            let walled = path.ends_with("walled.toml");
            assert_eq!(
                pair.candidates.is_empty(),
                walled,
                "{}: {} → {}",
                path.display(),
                pair.vehicle,
                pair.target
            );
            let v = s.vehicles().iter().find(|v| v.id == pair.vehicle).unwrap();
            let t = s.targets().iter().find(|t| t.id == pair.target).unwrap();
            assert!(pair.candidates.len() <= s.planner().k_paths as usize);
            for c in &pair.candidates {
                assert!(
                    keep_out.path_is_clear(&c.path),
                    "{} {}",
                    path.display(),
                    c.source
                );
                assert!(keep_out.circle_clearance(&c.path) >= 0.0);
                assert_eq!(
                    (c.path.points[0], *c.path.points.last().unwrap()),
                    (v.start_m, t.position_m)
                );
                // The exposure summed over roadmap arcs equals the exact integral over the path.
                let exact = coplan::cost::spatial_exposure(
                    &c.path,
                    &s.known_radars(),
                    coplan::cost::ExposureRule::Exact,
                );
                assert!(
                    (c.spatial_exposure - exact).abs() <= 1e-9 * exact.max(1e-300),
                    "{} vs {exact}",
                    c.spatial_exposure
                );
            }
            let costs: Vec<f64> = pair.candidates.iter().map(|c| c.length_m).collect();
            assert!(costs.iter().all(|l| l.is_finite()));
        }
    }
}

#[test]
fn the_corridor_loses_its_squeezed_edge() {
    let s = Scenario::load(&problem("corridor.toml")).unwrap();
    let roadmap = Roadmap::build(&s);
    let gap = Point::new(7500.0, 5000.0);
    let squeezed = roadmap
        .pruned
        .iter()
        .find(|e| coplan::geom::point_segment_distance(gap, e.ends[0], e.ends[1]) < 50.0);
    let squeezed = squeezed.expect("the Voronoi edge between R1 and R2 is pruned");
    assert!(
        squeezed.reason.contains("critical area of R"),
        "{}",
        squeezed.reason
    );
    // No kept edge passes through the gap.
    assert!(
        roadmap
            .edges
            .iter()
            .all(|&(a, b, _)| coplan::geom::point_segment_distance(
                gap,
                roadmap.nodes[a],
                roadmap.nodes[b]
            ) > 50.0)
    );
}

#[test]
fn the_obstacle_prunes_edges_through_the_ridge() {
    let s = Scenario::load(&problem("obstacle.toml")).unwrap();
    let roadmap = Roadmap::build(&s);
    assert!(roadmap.pruned.iter().any(|e| e.reason == "obstacle ridge"));
}

fn best_at(s: &Scenario, lambda: f64) -> Vec<(f64, f64)> {
    let mut file = s.file().clone();
    file.planner.lambda = lambda;
    file.planner.k_paths = 1;
    let s = Scenario::new(file, "λ").unwrap();
    Roadmap::build(&s)
        .candidates(&s)
        .iter()
        .map(|p| (p.candidates[0].length_m, p.candidates[0].spatial_exposure))
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn raising_lambda_never_lengthens_nor_lowering_it_raises_exposure(a in 0.0..1.0f64, b in 0.0..1.0f64, which in 0usize..2) {
        let name = ["paper.toml", "two_targets.toml"][which];
        let s = Scenario::load(&problem(name)).unwrap();
        let (lo, hi) = (a.min(b), a.max(b));
        for ((len_lo, exp_lo), (len_hi, exp_hi)) in best_at(&s, lo).into_iter().zip(best_at(&s, hi)) {
            prop_assert!(len_hi <= len_lo * (1.0 + 1e-12), "λ {lo} → {hi}: length {len_lo} → {len_hi}");
            prop_assert!(exp_lo <= exp_hi * (1.0 + 1e-12), "λ {lo} → {hi}: exposure {exp_lo} vs {exp_hi}");
        }
    }
}

#[test]
fn the_diversity_filter_drops_paths_that_share_most_of_their_length() {
    let s = Scenario::paper().unwrap();
    let all = Roadmap::build(&s).candidates(&s);
    let mut file = s.file().clone();
    file.planner.roadmap.max_shared_fraction = 0.5;
    let s2 = Scenario::new(file, "diverse").unwrap();
    let roadmap = Roadmap::build(&s2);
    let diverse = roadmap.candidates(&s2);
    let changed = diverse.iter().zip(&all).any(|(d, p)| {
        d.candidates
            .iter()
            .map(|c| &c.path)
            .ne(p.candidates.iter().map(|c| &c.path))
    });
    assert!(changed, "the filter dropped nothing on the paper scenario");
    for (pair, plain) in diverse.iter().zip(&all) {
        assert_eq!(
            pair.candidates[0].path, plain.candidates[0].path,
            "the best path is always kept"
        );
        // Every later path shares at most half its length with each earlier one.
        for (i, c) in pair.candidates.iter().enumerate() {
            for earlier in &pair.candidates[..i] {
                let same = |(a, b): (Point, Point)| {
                    earlier
                        .path
                        .segments()
                        .any(|(p, q)| (p == a && q == b) || (p == b && q == a))
                };
                let shared: f64 = c
                    .path
                    .segments()
                    .filter(|&s| same(s))
                    .map(|(a, b)| a.distance(b))
                    .sum();
                assert!(
                    shared <= 0.5 * c.length_m + 1e-6,
                    "{}: shares {shared} of {}",
                    c.source,
                    c.length_m
                );
            }
        }
    }
}

/// The length of the shortest path from `a` to `b` that stays in `area` and clear of
/// `keep_out`, by Dijkstra (the `pathfinding` crate) over the visibility graph of `a`, `b`,
/// the obstacle corners and 256 points around each critical circle (on a circle just large
/// enough that their chords stay outside it). An upper bound on the true shortest length,
/// above it by at most 1/cos(π/256) − 1 = 0.008 %. `None` if `b` cannot be reached.
fn shortest_clear_length(
    keep_out: &coplan::geom::KeepOut,
    area: &Area,
    a: Point,
    b: Point,
) -> Option<f64> {
    const AROUND: usize = 256;
    let mut nodes = vec![a, b];
    let grow = 1.0 / (std::f64::consts::PI / AROUND as f64).cos();
    for c in keep_out.circles() {
        let r = c.radius * grow + 0.01;
        nodes.extend((0..AROUND).map(|i| {
            let t = std::f64::consts::TAU * i as f64 / AROUND as f64;
            c.center + Point::new(r * t.cos(), r * t.sin())
        }));
    }
    for poly in keep_out.polygons() {
        let v = poly.vertices();
        let centre = v.iter().fold(Point::new(0.0, 0.0), |s, p| s + *p) * (1.0 / v.len() as f64);
        for p in v {
            let out = *p - centre;
            nodes.push(*p + out * (0.01 / out.norm()));
        }
    }
    nodes.retain(|p| area.contains(*p) && !keep_out.contains(*p));
    let mm = |p: Point, q: Point| (p.distance(q) * 1000.0).round() as u64;
    let (_, cost) = pathfinding::directed::dijkstra::dijkstra(
        &0usize,
        |&i| {
            let p = nodes[i];
            (0..nodes.len())
                .filter(|&j| j != i && !keep_out.segment_hits(p, nodes[j]))
                .map(|j| (j, mm(p, nodes[j])))
                .collect::<Vec<_>>()
        },
        |&i| i == 1,
    )?;
    Some(cost as f64 / 1000.0)
}

/// A generated scenario keeping only its first `threats` known threats (no pop-ups), with
/// λ = 1: the costs are lengths alone, so the best path is the roadmap's shortest (at lower λ
/// the exposure term may rightly choose a longer way round a threat).
fn with_few_threats(s: &Scenario, threats: usize) -> Scenario {
    let mut file = s.file().clone();
    let known: Vec<_> = file
        .threats
        .iter()
        .filter(|t| t.known)
        .take(threats)
        .cloned()
        .collect();
    file.threats = known;
    file.planner.lambda = 1.0;
    Scenario::new(file, "sparse").unwrap()
}

#[test]
fn with_sparse_threats_the_roadmap_finds_a_path_within_a_tenth_of_the_shortest() {
    // Issue 16: with 0–2 threats the diagram has no or one edge; before the rings of tangent
    // nodes 33 of these 295 pairs were more than 10 % longer than the shortest path, some had
    // none at all.
    use coplan::generator::{Family, generate};
    let mut worst = (1.0, String::new());
    let (mut pairs, mut over) = (0, 0);
    for seed in 0..40u64 {
        for family in [Family::Open, Family::Obstacles] {
            let s = with_few_threats(&generate(family, seed), (seed % 3) as usize);
            let keep_out = s.known_keep_out();
            for pair in Roadmap::build(&s).candidates(&s) {
                let v = s.vehicles().iter().find(|v| v.id == pair.vehicle).unwrap();
                let t = s.targets().iter().find(|t| t.id == pair.target).unwrap();
                let Some(best) =
                    shortest_clear_length(&keep_out, s.area(), v.start_m, t.position_m)
                else {
                    assert!(pair.candidates.is_empty());
                    continue;
                };
                pairs += 1;
                let ours = pair
                    .candidates
                    .iter()
                    .map(|c| c.length_m)
                    .fold(f64::INFINITY, f64::min);
                let ratio = ours / best;
                if ratio > 1.10 {
                    over += 1;
                    eprintln!(
                        "{} {}→{} {ratio:.3} obstacles {} threats {} ours {ours:.0} best {best:.0}",
                        s.name(),
                        pair.vehicle,
                        pair.target,
                        s.obstacles().len(),
                        s.known_threats().count()
                    );
                }
                if ratio > worst.0 {
                    worst = (
                        ratio,
                        format!("{} {}→{}", s.name(), pair.vehicle, pair.target),
                    );
                }
            }
        }
    }
    eprintln!(
        "{pairs} pairs, {over} over 1.10, worst {:.4} at {}",
        worst.0, worst.1
    );
    assert!(worst.0 <= 1.10, "worst {:.4} at {}", worst.0, worst.1);
}
