//! Which structure feeds a member's interpolation (issue 4's recipe): all the grids it owns by
//! default, or only those of chosen properties or elements, and only within a chordwise band
//! about the axis (the main box alone, say: the choice moves in-plane stiffness by over 10%
//! on real wings). Masses are never selected away: every mass belongs to its slice.

use super::recipe::MemberRecipe;
use super::ReferenceAxis;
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

/// The grids that only springs (CBUSH, CELAS) touch: ground points, and masses hung on
/// springs. They do not move with the section they stand in (a ground point beside a root
/// grid on a bush reads zero and halved the root's measured motion), so no node reads them.
fn spring_only(deck: &Deck) -> Vec<bool> {
    let n = deck.grids.len();
    let (mut spring, mut other) = (vec![false; n], vec![false; n]);
    let mark = |ids: &[u32], to: &mut Vec<bool>| {
        for g in ids.iter().filter_map(|&id| deck.grid_index(id)) {
            to[g] = true;
        }
    };
    for e in &deck.cbush.items {
        mark(&[e.ga], &mut spring);
        mark(e.gb.as_slice(), &mut spring);
    }
    let ends = deck
        .celas1
        .items
        .iter()
        .flat_map(|e| e.ends.iter())
        .chain(deck.celas2.items.iter().flat_map(|e| e.ends.iter()));
    let ids: Vec<u32> = ends.flatten().map(|e| e.grid).collect();
    mark(&ids, &mut spring);
    let bushes: std::collections::HashSet<u32> = deck.cbush.items.iter().map(|e| e.eid).collect();
    for_each_element(deck, |eid, _, nodes| {
        if !bushes.contains(&eid) {
            mark(nodes, &mut other);
        }
    });
    (0..n).map(|g| spring[g] && !other[g]).collect()
}

/// The grids that feed a member's interpolation: those it owns, narrowed to the grids of its
/// selected properties and elements (their union, when either is given), and to its
/// chordwise band (offset along the member's e2 from the axis, deck length units).
pub fn interpolated_grids(
    deck: &Deck,
    m: &MemberRecipe,
    axis: &ReferenceAxis,
    owned: &[bool],
) -> Vec<bool> {
    let mut keep = owned.to_vec();
    for (k, s) in keep.iter_mut().zip(spring_only(deck)) {
        *k &= !s;
    }
    if m.pids.is_some() || m.eids.is_some() {
        let mut chosen = vec![false; deck.grids.len()];
        let pids = m.pids.as_deref().unwrap_or(&[]);
        let eids = m.eids.as_deref().unwrap_or(&[]);
        for_each_element(deck, |eid, pid, nodes| {
            if pids.contains(&pid) || eids.contains(&eid) {
                for n in nodes {
                    if let Some(g) = deck.grid_index(*n) {
                        chosen[g] = true;
                    }
                }
            }
        });
        for (k, c) in keep.iter_mut().zip(&chosen) {
            *k &= *c;
        }
    }
    if let Some([lo, hi]) = m.band {
        let (o, e2) = (axis.nodes[0], axis.e(1));
        for (g, k) in keep.iter_mut().enumerate() {
            let y = (deck.frames.grid_basic[g] - o).dot(&e2);
            *k &= y >= lo && y <= hi;
        }
    }
    keep
}
