//! The deck's elements as the reduction walks them: every element that carries structure,
//! with its property and grids, whatever its card.

use crate::bdf::Deck;

/// Calls `f(eid, pid, grids)` for every element that carries structure: shells, shear
/// panels, bars, beams, rods and bushes (a CBAR or CBEAM without PID takes its EID, as
/// NASTRAN does; a CONROD has no property and reports 0; a grounded CBUSH reports its one
/// grid).
pub fn for_each_element(deck: &Deck, mut f: impl FnMut(u32, u32, &[u32])) {
    for e in &deck.cquad4.items {
        f(e.eid, e.pid, &e.nodes);
    }
    for e in &deck.ctria3.items {
        f(e.eid, e.pid, &e.nodes);
    }
    for e in &deck.cshear.items {
        f(e.eid, e.pid, &e.nodes);
    }
    for e in &deck.cbar.items {
        f(e.eid, e.pid.unwrap_or(e.eid), &[e.ga, e.gb]);
    }
    for e in &deck.cbeam.items {
        f(e.eid, e.pid.unwrap_or(e.eid), &[e.ga, e.gb]);
    }
    for e in &deck.crod.items {
        f(e.eid, e.pid, &e.nodes);
    }
    for e in &deck.conrod.items {
        f(e.eid, 0, &e.nodes);
    }
    for e in &deck.cbush.items {
        match e.gb {
            Some(gb) => f(e.eid, e.pid, &[e.ga, gb]),
            None => f(e.eid, e.pid, &[e.ga]),
        }
    }
}

/// Every element's edges as pairs of grid indices, each once (a shell's sides, a line
/// element's one edge), for pictures of the structure.
pub fn element_edges(deck: &Deck) -> Vec<(usize, usize)> {
    let mut edges = std::collections::BTreeSet::new();
    for_each_element(deck, |_, _, nodes| {
        let g: Vec<usize> = nodes.iter().filter_map(|&n| deck.grid_index(n)).collect();
        let n = g.len();
        let sides = if n > 2 { n } else { n.saturating_sub(1) };
        for k in 0..sides {
            let (a, b) = (g[k], g[(k + 1) % n]);
            if a != b {
                edges.insert((a.min(b), a.max(b)));
            }
        }
    });
    edges.into_iter().collect()
}
