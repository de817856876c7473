//! Span slices: each reference node owns the structure between the planes normal to the axis
//! half-way to its neighbours (the root and tip nodes own half a slice). A grid on a plane
//! (within 1e-6 of the spacing) belongs half to each side, so that a slice of a regular mesh
//! is symmetric about its node and the interpolation there is not biased.
//!
//! Those slices carry the inertia: together they hold every mass once. The interpolation
//! reads each node's motion over a slice centred on it ([`fit_slices`]): an off-centre slice
//! reads the motion of its own centre, not the node's (uneven stations: EA 47% low between a
//! 50 mm and a 100 mm spacing on box_beam with the inertia slices).

use super::interpolation::{RigidFit, ILL_CONDITIONED};
use super::tip::local_width;
use super::ReferenceAxis;
use crate::bdf::Deck;

/// For each node, its grids (deck indices) with their weights (1, or 1/2 on a plane), among
/// the grids `owned` by the member. The nodes may stand at any increasing stations.
pub fn grid_slices(deck: &Deck, axis: &ReferenceAxis, owned: &[bool]) -> Vec<Vec<(usize, f64)>> {
    let s = axis.stations();
    // The planes half-way between neighbours; plane j lies between nodes j and j + 1.
    let planes: Vec<(f64, f64)> = s
        .windows(2)
        .map(|w| (0.5 * (w[0] + w[1]), 1e-6 * (w[1] - w[0])))
        .collect();
    grids_between(deck, axis, owned, &planes)
}

/// The grids `owned` by the member between consecutive `planes` (station, and how near a
/// grid must be to stand on it), with their weights (1, or 1/2 on a plane): one list more
/// than planes, the first taking everything before the first plane and the last everything
/// beyond the last.
pub fn grids_between(
    deck: &Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
    planes: &[(f64, f64)],
) -> Vec<Vec<(usize, f64)>> {
    let mut out = vec![Vec::new(); planes.len() + 1];
    for (g, x) in deck.frames.grid_basic.iter().enumerate() {
        if !owned[g] {
            continue;
        }
        let u = axis.station(x);
        // The first plane at or beyond u: u lies in slice k, unless on a plane.
        let k = planes.partition_point(|&(p, _)| p < u);
        let near = |j: usize| (u - planes[j].0).abs() < planes[j].1;
        if k < planes.len() && near(k) {
            out[k].push((g, 0.5));
            out[k + 1].push((g, 0.5));
        } else if k > 0 && near(k - 1) {
            out[k - 1].push((g, 0.5));
            out[k].push((g, 0.5));
        } else {
            out[k].push((g, 1.0));
        }
    }
    out
}

/// For each node, the grids its interpolation reads: those within half the spacing to its
/// nearer neighbour on either side (weight 1/2 on that boundary, within 1e-6 of it), so that
/// the slice is centred on the node; the end nodes also take everything beyond them. With
/// evenly spaced nodes these are the inertia slices of [`grid_slices`]. The two end nodes,
/// whose slices are one-sided, read the section in their end plane alone (within a tenth of
/// the elements' width, as the tip and the root clamp take theirs) when it fixes a rigid
/// motion, so that a clamped root reads as clamped and the end elements are not biased
/// (box_beam: the root element's EI 23% high from the half-slice, 2% from the plane).
pub fn fit_slices(deck: &Deck, axis: &ReferenceAxis, owned: &[bool]) -> Vec<Vec<(usize, f64)>> {
    let s = axis.stations();
    let n = s.len();
    let half: Vec<f64> = (0..n)
        .map(|k| {
            let before = if k > 0 {
                s[k] - s[k - 1]
            } else {
                f64::INFINITY
            };
            let after = if k + 1 < n {
                s[k + 1] - s[k]
            } else {
                f64::INFINITY
            };
            0.5 * before.min(after)
        })
        .collect();
    let mut out = vec![Vec::new(); n];
    for (g, x) in deck.frames.grid_basic.iter().enumerate() {
        if !owned[g] {
            continue;
        }
        let u = axis.station(x);
        // Only the nodes either side of u can reach it.
        let j = s.partition_point(|&v| v < u);
        for k in j.saturating_sub(1)..(j + 1).min(n) {
            let d = u - s[k];
            let outward = (k == 0 && d < 0.0) || (k + 1 == n && d > 0.0);
            let tol = 1e-6 * 2.0 * half[k];
            if outward || d.abs() < half[k] - tol {
                out[k].push((g, 1.0));
            } else if (d.abs() - half[k]).abs() <= tol {
                out[k].push((g, 0.5));
            }
        }
    }
    let x = &deck.frames.grid_basic;
    for k in [0, n - 1] {
        // The end plane as the tip and the root clamp take theirs: within a tenth of the
        // elements' width there, so that a rib's grids scattered by the deck's printed
        // digits stay one section.
        let tol = (0.1 * local_width(deck, axis, owned, s[k])).min(0.5 * half[k]);
        let plane: Vec<(usize, f64)> = out[k]
            .iter()
            .filter(|&&(g, _)| (axis.station(&x[g]) - s[k]).abs() <= tol)
            .map(|&(g, _)| (g, 1.0))
            .collect();
        if RigidFit::new(axis.nodes[k], plane.iter().map(|&(g, _)| x[g]).collect()).is_ok() {
            out[k] = plane;
        }
    }
    out
}

/// For each node, the grids of its own plane: those within `depth` of its station (a tenth
/// of the elements' width, so that a rib's grids scattered by the deck's printed digits stay
/// one section), when they fix a rigid motion well (condition at most [`ILL_CONDITIONED`]);
/// else the grids its slice reads ([`fit_slices`]). A rib holds its section's shape, so a
/// node on a rib reads a section that moves as one body; its slice would take in the skins
/// either side, which distort between ribs. Returns the grids and the nodes that fell back.
pub fn fit_planes(
    deck: &Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
    depth: f64,
) -> (Vec<Vec<(usize, f64)>>, Vec<usize>) {
    let x = &deck.frames.grid_basic;
    let mut out = fit_slices(deck, axis, owned);
    let mut fell_back = Vec::new();
    let mut planes = vec![Vec::new(); axis.nodes.len()];
    let s = axis.stations();
    for (g, p) in x.iter().enumerate() {
        if !owned[g] {
            continue;
        }
        let u = axis.station(p);
        let j = s.partition_point(|&v| v < u - depth);
        for (k, &sk) in s.iter().enumerate().skip(j) {
            if sk > u + depth {
                break;
            }
            planes[k].push(g);
        }
    }
    for (k, plane) in planes.into_iter().enumerate() {
        let fit = RigidFit::new(axis.nodes[k], plane.iter().map(|&g| x[g]).collect());
        if fit.is_ok_and(|f| f.condition() <= ILL_CONDITIONED) {
            out[k] = plane.into_iter().map(|g| (g, 1.0)).collect();
        } else {
            fell_back.push(k);
        }
    }
    (out, fell_back)
}
