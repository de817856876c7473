//! The planes where a member's ribs stand, for `nodes = "ribs"` (docs/method.md, "Nodes at
//! the ribs"). A rib holds its section's shape, so a node there reads a section that moves
//! as one body; between ribs a thin-walled section distorts, and a plate spar's is nearly a
//! line (issue 16). A rib is found as shells whose normal lies within 26 degrees of the
//! axis (|n . e1| >= 0.9, the test that also keeps ribs from carrying tip load), three or
//! more of them at one station within a tenth of the member's element width.

use super::selection::for_each_element;
use super::tip::local_width;
use super::ReferenceAxis;
use crate::bdf::Deck;

/// How far a shell's normal may lie from the axis for it to count as a rib's.
const RIB_NORMAL: f64 = 0.9;

/// A rib: its station (the area-weighted mean of its shells' centroids) and how many shells
/// make it.
#[derive(Clone, Debug, PartialEq)]
pub struct Rib {
    pub station: f64,
    pub shells: usize,
}

/// The member's ribs, root to tip, over the shells whose grids it owns (all of them).
pub fn ribs(deck: &Deck, axis: &ReferenceAxis, owned: &[bool]) -> Vec<Rib> {
    let x = &deck.frames.grid_basic;
    let e1 = axis.e(0);
    // (station, area) of every rib-like shell.
    let mut shells: Vec<(f64, f64)> = Vec::new();
    for_each_element(deck, |_, _, nodes| {
        let g: Vec<usize> = nodes.iter().filter_map(|&n| deck.grid_index(n)).collect();
        if g.len() < 3 || g.len() != nodes.len() || !g.iter().all(|&k| owned[k]) {
            return;
        }
        // The area vector: half the cross product of the diagonals (of the two sides for a
        // triangle).
        let n = if g.len() == 4 {
            (x[g[2]] - x[g[0]]).cross(&(x[g[3]] - x[g[1]])) * 0.5
        } else {
            (x[g[1]] - x[g[0]]).cross(&(x[g[2]] - x[g[0]])) * 0.5
        };
        let area = n.norm();
        if area > 0.0 && (n.dot(&e1) / area).abs() >= RIB_NORMAL {
            let s = g.iter().map(|&k| axis.station(&x[k])).sum::<f64>() / g.len() as f64;
            shells.push((s, area));
        }
    });
    shells.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<Rib> = Vec::new();
    let mut group: Vec<(f64, f64)> = Vec::new();
    let close = |group: &mut Vec<(f64, f64)>, out: &mut Vec<Rib>| {
        if group.len() >= 3 {
            let area: f64 = group.iter().map(|g| g.1).sum();
            out.push(Rib {
                station: group.iter().map(|g| g.0 * g.1).sum::<f64>() / area,
                shells: group.len(),
            });
        }
        group.clear();
    };
    // A tenth of the member's median element width along the axis (a NaN station takes
    // every element): rib grids that the deck's printed digits scatter stay one rib.
    let tol = 0.1 * local_width(deck, axis, owned, f64::NAN);
    for &(s, a) in &shells {
        if let Some(&(last, _)) = group.last() {
            if s - last > tol {
                close(&mut group, &mut out);
            }
        }
        group.push((s, a));
    }
    close(&mut group, &mut out);
    out
}

/// The node stations at the member's ribs: the root, each rib between the ends, the tip; a
/// rib within a tenth of the local element width of an end stands at that end. Errors when
/// no rib stands between the ends.
pub fn rib_stations(
    deck: &Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
) -> Result<(Vec<f64>, Vec<Rib>), String> {
    let l = axis.length();
    let found = ribs(deck, axis, owned);
    let (near_root, near_tip) = (
        0.1 * local_width(deck, axis, owned, 0.0),
        0.1 * local_width(deck, axis, owned, l),
    );
    let mut stations = vec![0.0];
    stations.extend(
        found
            .iter()
            .map(|r| r.station)
            .filter(|&s| s > near_root && s < l - near_tip),
    );
    stations.push(l);
    if stations.len() < 3 {
        return Err(format!(
            "nodes = \"ribs\": no rib stands between the root and the tip ({} rib plane{} found: shells normal to the axis, three or more at one station); give `nodes` or `stations`",
            found.len(),
            if found.len() == 1 { "" } else { "s" }
        ));
    }
    Ok((stations, found))
}
