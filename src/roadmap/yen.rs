//! Yen's k-shortest loopless paths (Yen 1971) on a petgraph directed graph with non-negative
//! f64 arc costs. petgraph's own `k_shortest_path` returns only the costs of walks, not
//! loopless paths, so this is written here; each spur search is petgraph's A* over an
//! edge-filtered *view* of the graph, never a copy, guided by the exact distances to the
//! target in the unfiltered graph (one reverse Dijkstra per call).
//!
//! Contract: at most `k` paths, fewer if fewer exist, none for `k = 0`; sorted by cost, then
//! number of arcs, then node sequence, so the order is deterministic.

use petgraph::graph::{DiGraph, EdgeReference, NodeIndex};
use petgraph::visit::{EdgeFiltered, EdgeRef, Reversed};

/// A path: its total cost and its nodes from source to target.
pub type CostedPath = (f64, Vec<NodeIndex>);

/// Arcs and nodes a spur search may not use (masks by index, set and cleared per spur).
struct Bans {
    arcs: Vec<bool>,
    nodes: Vec<bool>,
}

impl Bans {
    fn allows(&self, e: EdgeReference<'_, f64>) -> bool {
        !self.arcs[e.id().index()]
            && !self.nodes[e.source().index()]
            && !self.nodes[e.target().index()]
    }
}

/// The `k` cheapest loopless paths from `source` to `target`.
///
/// Complexity: O(k·n·(m + n log n)) for n nodes and m arcs in the worst case (an A* per spur
/// node); the exact heuristic makes each spur search expand little more than its own path.
pub fn yen<N>(
    graph: &DiGraph<N, f64>,
    source: NodeIndex,
    target: NodeIndex,
    k: usize,
) -> Vec<CostedPath> {
    let mut found: Vec<CostedPath> = Vec::new();
    if k == 0 {
        return found;
    }
    // Removing arcs only lengthens paths, so the whole graph's distances to the target are an
    // admissible, consistent heuristic for every filtered view.
    let mut to_target = vec![f64::INFINITY; graph.node_count()];
    for (n, d) in petgraph::algo::dijkstra(Reversed(graph), target, None, |e| *e.weight()) {
        to_target[n.index()] = d;
    }
    let mut bans = Bans {
        arcs: vec![false; graph.edge_count()],
        nodes: vec![false; graph.node_count()],
    };
    let Some(first) = shortest(graph, source, target, &bans, &to_target) else {
        return found;
    };
    found.push(first);
    let mut pending: Vec<CostedPath> = Vec::new();
    while found.len() < k {
        let last = found.last().map(|p| p.1.clone()).unwrap_or_default();
        for i in 0..last.len().saturating_sub(1) {
            let (spur, root) = (last[i], &last[..=i]);
            // Arcs leaving the spur node along any found path sharing this root are banned;
            // so are the root's other nodes (loopless).
            let arcs: Vec<usize> = found
                .iter()
                .filter(|p| p.1.len() > i + 1 && p.1[..=i] == *root)
                .filter_map(|p| graph.find_edge(p.1[i], p.1[i + 1]))
                .map(|e| e.index())
                .collect();
            set(&mut bans, &arcs, &root[..i], true);
            let spur_path = shortest(graph, spur, target, &bans, &to_target);
            set(&mut bans, &arcs, &root[..i], false);
            let Some((spur_cost, spur_path)) = spur_path else {
                continue;
            };
            let mut nodes = root[..i].to_vec();
            nodes.extend(spur_path);
            let cost = path_cost(graph, &nodes).unwrap_or(spur_cost);
            if !found.iter().chain(&pending).any(|p| p.1 == nodes) {
                pending.push((cost, nodes));
            }
        }
        let Some(best) = (0..pending.len()).min_by(|&a, &b| order(&pending[a], &pending[b])) else {
            break;
        };
        found.push(pending.swap_remove(best));
    }
    found
}

fn set(bans: &mut Bans, arcs: &[usize], nodes: &[NodeIndex], on: bool) {
    arcs.iter().for_each(|&a| bans.arcs[a] = on);
    nodes.iter().for_each(|n| bans.nodes[n.index()] = on);
}

/// Deterministic order: cost, then number of arcs, then node sequence.
fn order(a: &CostedPath, b: &CostedPath) -> std::cmp::Ordering {
    a.0.total_cmp(&b.0)
        .then(a.1.len().cmp(&b.1.len()))
        .then_with(|| a.1.cmp(&b.1))
}

/// Sum of arc costs along `nodes` (the cheapest arc between each consecutive pair).
fn path_cost<N>(graph: &DiGraph<N, f64>, nodes: &[NodeIndex]) -> Option<f64> {
    nodes
        .windows(2)
        .map(|w| {
            graph
                .edges_connecting(w[0], w[1])
                .map(|e| *e.weight())
                .min_by(f64::total_cmp)
        })
        .sum()
}

/// A* guided by `to_target` on the view without the banned arcs and nodes.
fn shortest<N>(
    graph: &DiGraph<N, f64>,
    from: NodeIndex,
    to: NodeIndex,
    bans: &Bans,
    to_target: &[f64],
) -> Option<CostedPath> {
    let view = EdgeFiltered::from_fn(graph, |e: EdgeReference<'_, f64>| bans.allows(e));
    petgraph::algo::astar(
        &view,
        from,
        |n| n == to,
        |e| *e.weight(),
        |n| to_target[n.index()],
    )
}
