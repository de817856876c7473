//! How a member's reference nodes read the built-up motion: which grids (the recipe's
//! selection, see [`super::selection`]) and over what (issue 4's interpolation). Each node is
//! an RBE3-style rigid fit, over either
//! - the sections normal to the axis either side of it, weighted by linear interpolation
//!   ([`super::sections`]): the default wherever the mesh is built of such sections, or
//! - its slice, centred on it ([`super::slices::fit_slices`]): the dissertation's RBE3 over
//!   the structure of its region, and the reading of a mesh without such sections, or
//! - the section in its own plane, a rib's ([`super::slices::fit_planes`]): what nodes at
//!   the ribs read where the mesh has no sections.
//!
//! The reduction and the validation read through the same choice, so that the built-up
//! motion at the nodes means the same in the stiffness and in the comparison.

use super::node_grid::{NodeGrid, NodeGrids};
use super::recipe::Interpolation;
use super::sections::Sections;
use super::slices::{fit_planes, fit_slices};
use super::ReferenceAxis;
use crate::bdf::Deck;

/// The grids a member's nodes read and how.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeReading {
    /// Deck grid indices that feed the interpolation.
    pub grids: Vec<bool>,
    pub interpolation: Interpolation,
    /// The deck's own RBE3s, node by node, when the member's axis is theirs.
    pub rbe3: Option<NodeGrids>,
    /// The member's rib stations (`nodes = "ribs"`): `Auto` reads each node's plane where
    /// the mesh has no sections and the nodes stand there (not under `--nodes N`).
    pub ribs: Option<Vec<f64>>,
    /// The grids (with their weights) the member's tip reads its motion from, where it
    /// spreads its loads over grids (see [`super::tip::Tip::reading`]): the tip node reads
    /// them too, so that the node's motion is the tip's the loads and the validation see.
    pub tip: Option<Vec<(usize, f64)>>,
}

impl NodeReading {
    /// Every grid, read as the recipe default does.
    pub fn all(n_grids: usize) -> NodeReading {
        NodeReading {
            grids: vec![true; n_grids],
            interpolation: Interpolation::Auto,
            rbe3: None,
            ribs: None,
            tip: None,
        }
    }
}

/// The typical extent of the shells along the axis (their median), for the crowding check.
pub fn element_width(deck: &Deck, axis: &ReferenceAxis) -> Option<f64> {
    let mut w: Vec<f64> = deck
        .cquad4
        .items
        .iter()
        .map(|e| e.nodes.to_vec())
        .chain(deck.ctria3.items.iter().map(|e| e.nodes.to_vec()))
        .filter_map(|nodes| {
            let s: Vec<f64> = nodes
                .iter()
                .filter_map(|&n| deck.grid_index(n))
                .map(|g| axis.station(&deck.frames.grid_basic[g]))
                .collect();
            let span = s.iter().cloned().fold(f64::MIN, f64::max)
                - s.iter().cloned().fold(f64::MAX, f64::min);
            (span > 1e-9 * axis.length()).then_some(span)
        })
        .collect();
    if w.is_empty() {
        return None;
    }
    w.sort_by(|a, b| a.partial_cmp(b).unwrap());
    Some(w[w.len() / 2])
}

/// The shortest distance between neighbouring nodes of `axis`.
pub fn closest_spacing(axis: &ReferenceAxis) -> f64 {
    axis.stations()
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min)
}

/// The elements' width along the axis when the closest two nodes are nearer than it: the
/// set is crowded (the dissertation's 40-node X-56A set, Section 2.3.2).
pub fn crowded(deck: &Deck, axis: &ReferenceAxis) -> Option<f64> {
    element_width(deck, axis).filter(|w| closest_spacing(axis) < w * (1.0 - 1e-9))
}

/// The stations of the sections the member's selected structure is built of along `axis`
/// (see [`Sections::find`]), or none.
pub fn section_stations(deck: &Deck, axis: &ReferenceAxis, grids: &[bool]) -> Option<Vec<f64>> {
    element_width(deck, axis)
        .and_then(|w| Sections::find(deck, axis, grids, w))
        .map(|s| s.stations())
}

/// For each node of `axis`, the grids it reads with their weights, and which interpolation
/// that is (`Sections`, `Slice`, `Planes` or `Rbe3`, never `Auto`). A member on the deck's RBE3 axis
/// reads its RBE3s; else `Auto` takes the sections when the mesh has them, else each node's
/// plane for nodes at the ribs, else the slices; `Sections` insists (an error names why not).
/// The tip node reads the tip's own grids where `reading` has them ([`NodeReading::tip`]).
pub fn node_grids(
    deck: &Deck,
    axis: &ReferenceAxis,
    reading: &NodeReading,
) -> Result<(NodeGrids, Interpolation), String> {
    let sections =
        || element_width(deck, axis).and_then(|w| Sections::find(deck, axis, &reading.grids, w));
    let slices = || {
        let s = fit_slices(deck, axis, &reading.grids);
        (
            s.into_iter().map(NodeGrid::from).collect(),
            Interpolation::Slice,
        )
    };
    let planes = || {
        let (grids, _) = fit_planes(deck, axis, &reading.grids, plane_depth(deck, axis));
        (
            grids.into_iter().map(NodeGrid::from).collect(),
            Interpolation::Planes,
        )
    };
    let at_ribs = || {
        reading.ribs.as_ref().is_some_and(|r| {
            let s = axis.stations();
            r.len() == s.len()
                && r.iter()
                    .zip(&s)
                    .all(|(a, b)| (a - b).abs() <= 1e-9 * axis.length())
        })
    };
    if let Some(own) = &reading.rbe3 {
        if own.len() != axis.nodes.len() {
            return Err(format!(
                "the axis is the deck's {} RBE3s: it cannot have {} nodes (--nodes does not apply)",
                own.len(),
                axis.nodes.len()
            ));
        }
        return Ok((own.clone(), Interpolation::Rbe3));
    }
    let (mut grids, interpolation) = match reading.interpolation {
        Interpolation::Slice => slices(),
        Interpolation::Planes => planes(),
        Interpolation::Sections => sections()
            .map(|s| (s.bracketing(axis), Interpolation::Sections))
            .ok_or_else(|| {
                "interpolation = \"sections\": the selected structure is not built of sections normal to the axis (under 90% of its grids stand in sections a tenth of an element deep)".to_string()
            })?,
        Interpolation::Rbe3 => return Err("`interpolation = \"rbe3\"` needs the member's `rbe3` ids".into()),
        Interpolation::Auto => match sections() {
            Some(s) => (s.bracketing(axis), Interpolation::Sections),
            None if at_ribs() => planes(),
            None => slices(),
        },
    };
    if let (Some(tip), Some(last)) = (&reading.tip, grids.last_mut()) {
        *last = NodeGrid::from(tip.clone());
    }
    Ok((grids, interpolation))
}

/// How deep a node's plane is read: a tenth of the elements' width along the axis.
fn plane_depth(deck: &Deck, axis: &ReferenceAxis) -> f64 {
    0.1 * element_width(deck, axis).unwrap_or(0.0)
}

/// Reading each node's plane (`Planes`), the nodes (from 0) whose plane holds no section
/// that fixes a rigid motion well, and which read their slices instead.
pub fn planes_fell_back(deck: &Deck, axis: &ReferenceAxis, reading: &NodeReading) -> Vec<usize> {
    fit_planes(deck, axis, &reading.grids, plane_depth(deck, axis)).1
}
