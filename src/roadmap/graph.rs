//! The roadmap graph: Voronoi edges pruned by the keep-out, hook-up arcs from every start and
//! into every target, edge costs (paper Eq. 1–3), and Yen per (vehicle, target).

use super::voronoi::voronoi_diagram;
use super::yen::yen;
use crate::candidates::{Candidate, Source, normalise_costs};
use crate::cost::segment_exposure_exact;
use crate::geom::{KeepOut, Point, Polyline, Shape};
use crate::scenario::{Scenario, TargetId, VehicleId};
use petgraph::graph::{DiGraph, NodeIndex};

/// Most Voronoi nodes a start or target is hooked to (the nearest visible ones).
const HOOK_COUNT: usize = 4;
/// Nearest nodes examined for visibility when hooking up.
const HOOK_SEARCH: usize = 24;
/// Nodes on the ring around each known critical area (a regular polygon circumscribing it).
const RING_NODES: usize = 12;
/// Gap between a critical circle and the chords of its ring, as a fraction of its radius, on
/// top of twice the tracking margin (a flight follows a path within tens of metres, and the
/// corners of a ring are rounded inward).
const RING_GAP: f64 = 0.01;

/// What an edge of the roadmap is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum EdgeKind {
    /// A Voronoi edge.
    Voronoi,
    /// A straight edge to or between obstacle corners (the "modified edges" of paper
    /// Fig. 15(a), so a path can go around a real obstacle).
    Corner,
    /// A straight hook-up from a start or to a target.
    HookUp,
    /// An edge along, from or to the ring of nodes around a critical area: the tangents a
    /// shortest path takes around a threat where the Voronoi diagram has few edges (with
    /// no or one threat it has none).
    Tangent,
}

/// A Voronoi edge removed because it enters a keep-out region.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PrunedEdge {
    /// Endpoints, m.
    pub ends: [Point; 2],
    /// Why, e.g. `critical area of R7` or `obstacle ridge`.
    pub reason: String,
}

/// One undirected edge with its costs.
#[derive(Debug, Clone, Copy)]
struct Edge {
    a: usize,
    b: usize,
    kind: EdgeKind,
    length_m: f64,
    exposure: f64,
}

/// The k-shortest paths of one (vehicle, target) pair.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct RoadmapPair {
    /// The vehicle.
    pub vehicle: VehicleId,
    /// The target.
    pub target: TargetId,
    /// Candidates `voronoi:k1`, `voronoi:k2`, … in Yen's order, costed within the pair.
    pub candidates: Vec<Candidate>,
}

/// The pruned, hooked-up, costed roadmap of a scenario.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Roadmap {
    /// Node positions: Voronoi vertices and border cuts, then starts, then targets.
    pub nodes: Vec<Point>,
    /// Kept edges (Voronoi and hook-ups) as node index pairs, with their kind.
    pub edges: Vec<(usize, usize, EdgeKind)>,
    /// Voronoi edges removed by the keep-out, with the reason.
    pub pruned: Vec<PrunedEdge>,
    /// Node of each vehicle's start (scenario order).
    pub starts: Vec<usize>,
    /// Node of each target (scenario order).
    pub goals: Vec<usize>,
    graph: DiGraph<Point, f64>,
    /// Spatial exposure of each arc (m·km⁻⁴), by arc index of `graph`.
    arc_exposure: Vec<f64>,
}

impl Roadmap {
    /// Builds the roadmap of the known threats, pruned by the known keep-out.
    pub fn build(scenario: &Scenario) -> Self {
        let keep_out = scenario.known_keep_out();
        let sites: Vec<Point> = scenario.known_threats().map(|t| t.center_m).collect();
        let names: Vec<String> = scenario.known_threats().map(|t| t.id.0.clone()).collect();
        let diagram = voronoi_diagram(&sites, scenario.area());
        let mut b = Builder::default();
        for e in &diagram.edges {
            let (p, q) = (e.ends[0], e.ends[1]);
            match blocker(&keep_out, p, q, &names, scenario) {
                Some(reason) => b.pruned.push(PrunedEdge {
                    ends: [p, q],
                    reason,
                }),
                None => {
                    let (i, j) = (b.node(p), b.node(q));
                    b.edges.push((i, j, EdgeKind::Voronoi));
                }
            }
        }
        let voronoi_nodes = b.nodes.len();
        let mut rings = b.add_obstacle_corners(scenario, &keep_out);
        let plain_nodes = b.nodes.len();
        let hulls = std::mem::take(&mut rings);
        rings = b.add_threat_rings(&keep_out, scenario.area(), voronoi_nodes, &hulls);
        rings.extend(hulls);
        let terminal = |b: &mut Builder, p: Point| {
            let me = b.hook(p, plain_nodes, &keep_out);
            b.join_tangents(me, &rings, &keep_out, EdgeKind::HookUp);
            me
        };
        let starts: Vec<usize> = scenario
            .vehicles()
            .iter()
            .map(|v| terminal(&mut b, v.start_m))
            .collect();
        let goals: Vec<usize> = scenario
            .targets()
            .iter()
            .map(|t| terminal(&mut b, t.position_m))
            .collect();
        // A start that sees a target directly gets that arc too: the only path in an open
        // field, and a short (if exposed) candidate elsewhere.
        for &s in &starts {
            for &g in &goals {
                if !keep_out.segment_hits(b.nodes[s], b.nodes[g]) {
                    b.edges.push((s, g, EdgeKind::HookUp));
                }
            }
        }
        let (graph, arc_exposure) = b.costed_graph(scenario, &starts, &goals);
        Self {
            arc_exposure,
            nodes: b.nodes,
            edges: b.edges,
            pruned: b.pruned,
            starts,
            goals,
            graph,
        }
    }

    /// Yen's k-shortest paths for every (vehicle, target) pair, as candidates
    /// (`planner.k_paths` each; targets outer, vehicles inner).
    pub fn candidates(&self, scenario: &Scenario) -> Vec<RoadmapPair> {
        let k = scenario.planner().k_paths as usize;
        let share = scenario.planner().roadmap.max_shared_fraction;
        let asked = if share < 1.0 { 4 * k } else { k };
        let mut out = Vec::new();
        for (t, target) in scenario.targets().iter().enumerate() {
            for (v, vehicle) in scenario.vehicles().iter().enumerate() {
                let paths = yen(
                    &self.graph,
                    NodeIndex::new(self.starts[v]),
                    NodeIndex::new(self.goals[t]),
                    asked,
                );
                let paths = self.diverse(paths, share, k);
                let mut candidates: Vec<Candidate> = paths
                    .iter()
                    .enumerate()
                    .map(|(rank, (_, nodes))| {
                        let path =
                            Polyline::new(nodes.iter().map(|n| self.nodes[n.index()]).collect());
                        Candidate::with_exposure(
                            vehicle,
                            target,
                            Source::Voronoi(rank as u32 + 1),
                            path,
                            self.path_exposure(nodes),
                        )
                    })
                    .collect();
                normalise_costs(&mut candidates, scenario.planner().lambda);
                out.push(RoadmapPair {
                    vehicle: vehicle.id.clone(),
                    target: target.id.clone(),
                    candidates,
                });
            }
        }
        out
    }
}

fn unit(p: Point) -> Point {
    let n = p.norm();
    if n > 0.0 { p * (1.0 / n) } else { p }
}

impl Roadmap {
    /// The first `k` of `paths` (cheapest first) none of which shares more than `share` of its
    /// length with a cheaper kept one.
    fn diverse(
        &self,
        paths: Vec<(f64, Vec<NodeIndex>)>,
        share: f64,
        k: usize,
    ) -> Vec<(f64, Vec<NodeIndex>)> {
        let mut kept: Vec<(f64, Vec<NodeIndex>)> = Vec::new();
        for p in paths {
            if kept.len() == k {
                break;
            }
            let length = self.length(&p.1, |_| true);
            let too_close = kept.iter().any(|q| {
                let shared: std::collections::BTreeSet<(usize, usize)> =
                    q.1.windows(2).map(|w| ordered(w[0], w[1])).collect();
                self.length(&p.1, |e| shared.contains(&e)) > share * length
            });
            if share >= 1.0 || !too_close {
                kept.push(p);
            }
        }
        kept
    }

    /// Spatial exposure of a node path: the sum of its arcs' (the same exact integrals).
    fn path_exposure(&self, nodes: &[NodeIndex]) -> f64 {
        nodes
            .windows(2)
            .filter_map(|w| self.graph.find_edge(w[0], w[1]))
            .map(|e| self.arc_exposure[e.index()])
            .sum()
    }

    /// Length of the edges of `nodes` that satisfy `keep`, m.
    fn length(&self, nodes: &[NodeIndex], keep: impl Fn((usize, usize)) -> bool) -> f64 {
        nodes
            .windows(2)
            .filter(|w| keep(ordered(w[0], w[1])))
            .map(|w| self.nodes[w[0].index()].distance(self.nodes[w[1].index()]))
            .sum()
    }
}

fn ordered(a: NodeIndex, b: NodeIndex) -> (usize, usize) {
    (a.index().min(b.index()), a.index().max(b.index()))
}

/// Why segment p–q may not be used, naming the threat or obstacle; `None` if it is clear.
fn blocker(
    keep_out: &KeepOut,
    p: Point,
    q: Point,
    names: &[String],
    scenario: &Scenario,
) -> Option<String> {
    Some(match keep_out.first_hit(p, q)? {
        Shape::Circle(i) => format!("critical area of {}", names[i]),
        Shape::Polygon(o) => format!("obstacle {}", scenario.obstacles()[o].id),
    })
}

/// The nodes around one keep-out region (a critical circle's ring or an obstacle's pushed-out
/// corners): every corner of the polygon in order, and its node if the corner is in the area
/// and outside every keep-out.
#[derive(Default)]
struct Ring {
    points: Vec<Point>,
    nodes: Vec<Option<usize>>,
}

impl Ring {
    /// The nodes of the usable corners.
    fn node_ids(&self) -> impl Iterator<Item = usize> + '_ {
        self.nodes.iter().flatten().copied()
    }

    /// The line from corner `i` to `q` leaves the ring's polygon on one side: both
    /// neighbouring corners lie on the same side of it (or on it). Only such edges can be part
    /// of a shortest path that turns around the ring at `i`.
    fn tangent_at(&self, i: usize, q: Point) -> bool {
        let n = self.points.len();
        let a = self.points[i];
        let (prev, next) = (self.points[(i + n - 1) % n], self.points[(i + 1) % n]);
        let side = |c: Point| (q - a).cross(c - a);
        side(prev) * side(next) >= 0.0
    }
}

#[derive(Default)]
struct Builder {
    nodes: Vec<Point>,
    edges: Vec<(usize, usize, EdgeKind)>,
    pruned: Vec<PrunedEdge>,
}

impl Builder {
    /// The node at `p`, created if no node is within 1 mm (shared Voronoi vertices).
    fn node(&mut self, p: Point) -> usize {
        if let Some(i) = self.nodes.iter().position(|n| n.distance(p) < 1e-3) {
            return i;
        }
        self.nodes.push(p);
        self.nodes.len() - 1
    }

    /// Adds every obstacle corner, pushed outward by 1 % of the area's size beyond the
    /// keep-out's clearance margin, as a node joined
    /// (both ways) to its nearest visible nodes and to every corner it sees, and returns the
    /// corners of each obstacle as a ring. Pruning alone would leave the far side of a ridge
    /// unreachable (obstacle.toml has no Voronoi path without this).
    fn add_obstacle_corners(&mut self, scenario: &Scenario, keep_out: &KeepOut) -> Vec<Ring> {
        let area = scenario.area();
        let margin = 0.01 * area.width().max(area.height()) + keep_out.margin_m();
        let voronoi_nodes = self.nodes.len();
        let mut hulls = Vec::new();
        for o in scenario.obstacles() {
            let v = o.polygon.vertices();
            let mut ring = Ring::default();
            for i in 0..v.len() {
                let (prev, here, next) =
                    (v[(i + v.len() - 1) % v.len()], v[i], v[(i + 1) % v.len()]);
                let out = unit(here - prev) + unit(here - next);
                let q = here + unit(out) * margin;
                let usable = out.norm() > 1e-9 && area.contains(q) && !keep_out.contains(q);
                ring.points.push(q);
                ring.nodes.push(usable.then(|| self.node(q)));
            }
            hulls.push(ring);
        }
        let corners: Vec<usize> = hulls.iter().flat_map(Ring::node_ids).collect();
        for (k, &c) in corners.iter().enumerate() {
            let p = self.nodes[c];
            for j in self.visible_nearest(p, voronoi_nodes, keep_out, None) {
                self.edges.push((c, j, EdgeKind::Corner));
            }
            // Every visible pair of corners once (no parallel arcs: Yen bans arcs one by one).
            for &d in &corners[k + 1..] {
                if d != c && !keep_out.segment_hits(p, self.nodes[d]) {
                    self.edges.push((c, d, EdgeKind::Corner));
                }
            }
        }
        hulls
    }

    /// Adds a ring of [`RING_NODES`] nodes around every critical circle (a regular polygon
    /// whose chords keep [`RING_GAP`] of the radius and twice the tracking margin outside it;
    /// corners outside the area or
    /// in another keep-out are left out), joined along the ring, to every other ring and
    /// obstacle (`hulls`) by the visible edges tangent at both ends, and to the nearest
    /// visible Voronoi nodes by edges tangent at the ring. A shortest path around
    /// discs runs along tangents and arcs; these edges are their polygonal version, so the
    /// roadmap has a near-shortest path where the diagram has few edges.
    fn add_threat_rings(
        &mut self,
        keep_out: &KeepOut,
        area: &crate::scenario::Area,
        voronoi_nodes: usize,
        hulls: &[Ring],
    ) -> Vec<Ring> {
        let rings: Vec<Ring> = keep_out
            .circles()
            .iter()
            .map(|c| {
                let gap = RING_GAP * c.radius + 2.0 * crate::gate::TRACKING_MARGIN_M;
                self.ring(c.center, c.radius + gap, area, keep_out)
            })
            .collect();
        for (r, ring) in rings.iter().enumerate() {
            for i in 0..RING_NODES {
                let (Some(a), Some(b)) = (ring.nodes[i], ring.nodes[(i + 1) % RING_NODES]) else {
                    continue;
                };
                if !keep_out.segment_hits(self.nodes[a], self.nodes[b]) {
                    self.edges.push((a, b, EdgeKind::Tangent));
                }
            }
            for other in rings[r + 1..].iter().chain(hulls) {
                self.join_rings(ring, other, keep_out);
            }
            let corners: Vec<usize> = hulls.iter().flat_map(Ring::node_ids).collect();
            for (i, node) in ring.nodes.iter().enumerate() {
                let Some(a) = *node else { continue };
                let p = self.nodes[a];
                let near = self.visible_nearest(p, voronoi_nodes, keep_out, None);
                let seen: Vec<usize> = near
                    .into_iter()
                    .filter(|&q| !corners.contains(&q) && ring.tangent_at(i, self.nodes[q]))
                    .collect();
                self.edges
                    .extend(seen.into_iter().map(|q| (a, q, EdgeKind::Tangent)));
            }
        }
        rings
    }

    /// The ring of nodes around a circle of `radius` (the chords' distance from `centre`).
    fn ring(
        &mut self,
        centre: Point,
        radius: f64,
        area: &crate::scenario::Area,
        keep_out: &KeepOut,
    ) -> Ring {
        let half = std::f64::consts::PI / RING_NODES as f64;
        let corner = radius / half.cos();
        let points: Vec<Point> = (0..RING_NODES)
            .map(|i| {
                let t = 2.0 * half * i as f64;
                centre + Point::new(corner * t.cos(), corner * t.sin())
            })
            .collect();
        let nodes = points
            .iter()
            .map(|&p| (area.contains(p) && !keep_out.contains(p)).then(|| self.node(p)))
            .collect();
        Ring { points, nodes }
    }

    /// The visible edges between two rings that are tangent to both.
    fn join_rings(&mut self, a: &Ring, b: &Ring, keep_out: &KeepOut) {
        for (i, na) in a.nodes.iter().enumerate() {
            let Some(na) = *na else { continue };
            for (j, nb) in b.nodes.iter().enumerate() {
                let Some(nb) = *nb else { continue };
                let (p, q) = (self.nodes[na], self.nodes[nb]);
                if a.tangent_at(i, q) && b.tangent_at(j, p) && !keep_out.segment_hits(p, q) {
                    self.edges.push((na, nb, EdgeKind::Tangent));
                }
            }
        }
    }

    /// Joins node `me` to every ring node it sees along a tangent of that ring.
    fn join_tangents(&mut self, me: usize, rings: &[Ring], keep_out: &KeepOut, kind: EdgeKind) {
        let p = self.nodes[me];
        for ring in rings {
            for (i, node) in ring.nodes.iter().enumerate() {
                let Some(n) = *node else { continue };
                if ring.tangent_at(i, p) && !keep_out.segment_hits(p, self.nodes[n]) {
                    self.edges.push((me, n, kind));
                }
            }
        }
    }

    /// The nearest `HOOK_COUNT` nodes among the first `limit` that `p` can see.
    fn visible_nearest(
        &self,
        p: Point,
        limit: usize,
        keep_out: &KeepOut,
        skip: Option<usize>,
    ) -> Vec<usize> {
        let mut near: Vec<usize> = (0..limit).filter(|&i| Some(i) != skip).collect();
        near.sort_by(|&a, &b| {
            self.nodes[a]
                .distance(p)
                .total_cmp(&self.nodes[b].distance(p))
                .then(a.cmp(&b))
        });
        near.into_iter()
            .take(HOOK_SEARCH)
            .filter(|&i| !keep_out.segment_hits(p, self.nodes[i]))
            .take(HOOK_COUNT)
            .collect()
    }

    /// A new terminal node at `p` joined to its nearest visible Voronoi nodes.
    fn hook(&mut self, p: Point, voronoi_nodes: usize, keep_out: &KeepOut) -> usize {
        let visible = self.visible_nearest(p, voronoi_nodes, keep_out, None);
        self.nodes.push(p);
        let me = self.nodes.len() - 1;
        self.edges
            .extend(visible.into_iter().map(|i| (me, i, EdgeKind::HookUp)));
        me
    }

    /// Arcs with cost λ·L/ΔL + (1 − λ)·E/ΔE (paper Eq. 2–3 over all edges; see
    /// docs/algorithms.md for why the range scales but no minimum is subtracted). Voronoi
    /// edges get both directions; hook-ups only leave a start and only enter a target, so no
    /// path can pass through another vehicle's start or another target.
    fn costed_graph(
        &self,
        scenario: &Scenario,
        starts: &[usize],
        goals: &[usize],
    ) -> (DiGraph<Point, f64>, Vec<f64>) {
        let radars = scenario.known_radars();
        let edges: Vec<Edge> = self
            .edges
            .iter()
            .map(|&(a, b, kind)| {
                let (p, q) = (self.nodes[a], self.nodes[b]);
                let exposure = radars
                    .iter()
                    .map(|r| r.power * segment_exposure_exact(p, q, r.center))
                    .sum();
                Edge {
                    a,
                    b,
                    kind,
                    length_m: p.distance(q),
                    exposure,
                }
            })
            .collect();
        let range = |f: fn(&Edge) -> f64| {
            let (lo, hi) = edges
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    (l.min(v), h.max(v))
                });
            if hi > lo { hi - lo } else { hi.abs().max(1.0) }
        };
        let (dl, de) = (range(|e| e.length_m), range(|e| e.exposure));
        let lambda = scenario.planner().lambda;
        let mut g = DiGraph::with_capacity(self.nodes.len(), 2 * edges.len());
        for p in &self.nodes {
            g.add_node(*p);
        }
        let is_start = |i: usize| starts.contains(&i);
        let is_goal = |i: usize| goals.contains(&i);
        let mut arc_exposure = Vec::with_capacity(2 * edges.len());
        for e in &edges {
            let w = lambda * e.length_m / dl + (1.0 - lambda) * e.exposure / de;
            let (a, b) = (NodeIndex::new(e.a), NodeIndex::new(e.b));
            let arcs: &[(NodeIndex, NodeIndex)] = match e.kind {
                EdgeKind::Voronoi | EdgeKind::Corner | EdgeKind::Tangent => &[(a, b), (b, a)],
                // Hook-ups are stored (terminal, other node).
                EdgeKind::HookUp if is_start(e.a) => &[(a, b)],
                EdgeKind::HookUp if is_goal(e.a) => &[(b, a)],
                EdgeKind::HookUp => &[],
            };
            for &(from, to) in arcs {
                g.add_edge(from, to, w);
                arc_exposure.push(e.exposure);
            }
        }
        (g, arc_exposure)
    }
}
