//! The deck's own reference axis (issue 4): RBE3 elements already in the deck, or in a bulk
//! data file beside it, whose reference grids become the beam's nodes and whose independent
//! grids, with their weights, feed each node's interpolation. Industrial decks often carry
//! one, placed where their analysts read the wing's motion.

use nalgebra::Vector3;

use super::node_grid::NodeGrids;
use crate::bdf::Deck;

/// A member's axis read from RBE3s: root and tip, each node's station (the root's 0) and
/// the grids with weights each node reads, in station order.
#[derive(Clone, Debug)]
pub struct DeckAxis {
    pub start: Vector3<f64>,
    pub end: Vector3<f64>,
    pub stations: Vec<f64>,
    pub grids: NodeGrids,
}

/// The axis of the RBE3s with ids in `[first, last]`. The root is the reference grid of the
/// lowest id, the tip the reference grid furthest from it; every reference grid must lie on
/// the line between them (within 1e-3 of its length: a polyline axis is not supported), and
/// no two at one station. Each node reads its RBE3's independent grids of the groups that
/// carry a translation, with the group's weight.
pub fn from_rbe3(deck: &Deck, [first, last]: [u32; 2]) -> Result<DeckAxis, String> {
    let x = &deck.frames.grid_basic;
    let grid = |id: u32, what: &str| {
        deck.grid_index(id)
            .ok_or_else(|| format!("RBE3 axis: {what} grid {id} is not in the deck"))
    };
    // (RBE3 id, reference grid position, the grids it reads with their weights)
    type Rbe3Node = (u32, Vector3<f64>, Vec<(usize, f64)>);
    let mut nodes: Vec<Rbe3Node> = Vec::new();
    for e in deck
        .rbe3
        .items
        .iter()
        .filter(|e| (first..=last).contains(&e.eid))
    {
        let xr = x[grid(e.refgrid, "reference")?];
        let mut reads = Vec::new();
        for g in &e.groups {
            if ![1, 2, 3].iter().any(|&c| g.components.contains(c)) {
                continue;
            }
            for &id in &g.grids {
                reads.push((grid(id, "independent")?, g.weight));
            }
        }
        if reads.is_empty() {
            return Err(format!(
                "RBE3 {}: no independent grid carries a translation",
                e.eid
            ));
        }
        nodes.push((e.eid, xr, reads));
    }
    if nodes.len() < 3 {
        return Err(format!(
            "RBE3 axis: the ids {first}..{last} hold {} RBE3s, and an axis needs 3 or more",
            nodes.len()
        ));
    }
    let start = nodes[0].1;
    let end = nodes
        .iter()
        .map(|n| n.1)
        .max_by(|a, b| (a - start).norm().total_cmp(&(b - start).norm()))
        .expect("three nodes");
    let length = (end - start).norm();
    let e1 = (end - start) / length;
    for (eid, xr, _) in &nodes {
        let off = (xr - start) - e1 * (xr - start).dot(&e1);
        if off.norm() > 1e-3 * length {
            return Err(format!(
                "RBE3 {eid}: its reference grid is {:.6} off the line from the root to the tip reference grid (a straight axis is needed; a polyline axis is not supported)",
                off.norm()
            ));
        }
    }
    nodes.sort_by(|a, b| (a.1 - start).dot(&e1).total_cmp(&(b.1 - start).dot(&e1)));
    let stations: Vec<f64> = nodes.iter().map(|n| (n.1 - start).dot(&e1)).collect();
    if let Some(w) = stations
        .windows(2)
        .position(|w| w[1] - w[0] <= 1e-6 * length)
    {
        return Err(format!(
            "RBE3 {} and {}: their reference grids stand at one station",
            nodes[w].0,
            nodes[w + 1].0
        ));
    }
    if stations[0] < -1e-6 * length {
        return Err(format!(
            "RBE3 {}: its reference grid lies before the root (the lowest id's)",
            nodes[0].0
        ));
    }
    Ok(DeckAxis {
        start,
        end,
        stations,
        grids: nodes.into_iter().map(|n| n.2.into()).collect(),
    })
}
