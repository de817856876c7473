//! Sections normal to the axis: the runs of grids that stand at one station, as a mesh built
//! section by section has them (skins and webs meshed between ribs, spanwise rows of grids).
//! A node between two sections reads both, weighted by linear interpolation to the node: one
//! fit over both, or, where the sections are thin across, each section's rigid motion at the
//! node interpolated (see [`super::interpolation::NodeFit`]).
//!
//! Reading the sections either side of each node, rather than every grid of its slice, keeps
//! the reading of a node free of where the slice boundaries fall against the mesh. Measured
//! (the built-up models as fem2beam solves them): box_beam's third mode +2.19% -> +0.49% at
//! 21 nodes, where the slices alternate between one grid row and two half rows; swept_wing's
//! tip errors under 0.6% at every node set (up to 0.99% over slices). Crowded sets, with
//! nodes closer than the elements are wide, would leave slices empty; the dissertation's
//! FEM2Stick lets its crowded RBE3s reach into neighbouring regions instead (Section 2.3.2),
//! and so do the sections.

use super::interpolation::{RigidFit, ILL_CONDITIONED};
use super::node_grid::{NodeGrid, NodeGrids};
use super::ReferenceAxis;
use crate::bdf::Deck;

/// The member's sections, by increasing station: (station, grids).
pub struct Sections(Vec<(f64, Vec<usize>)>);

impl Sections {
    /// The sections among the `selected` grids: runs of grids whose stations each lie within
    /// a tenth of the elements' `width` of the last (a section's coordinates agree only to the
    /// deck's printed digits), each standing at the mean of its stations, and each fixing a
    /// rigid motion well (a few stray grids of another member's structure make no section, nor
    /// does a cut through a plate spar and its edge members between two ribs, whose grids lie
    /// nearly on a line: its rotation about that line would be read from noise). None
    /// when under 90% of the grids fall in sections a tenth of the width deep: the mesh is not
    /// built of sections normal to this axis (a wing meshed streamwise, read along a swept
    /// axis).
    pub fn find(
        deck: &Deck,
        axis: &ReferenceAxis,
        selected: &[bool],
        width: f64,
    ) -> Option<Sections> {
        let gap = 0.1 * width;
        let x = &deck.frames.grid_basic;
        let mut at: Vec<(f64, usize)> = (0..x.len())
            .filter(|&g| selected[g])
            .map(|g| (axis.station(&x[g]), g))
            .collect();
        at.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut runs: Vec<Vec<(f64, usize)>> = Vec::new();
        for (u, g) in at {
            match runs.last_mut() {
                Some(run) if u - run[run.len() - 1].0 < gap => run.push((u, g)),
                _ => runs.push(vec![(u, g)]),
            }
        }
        let total: usize = runs.iter().map(Vec::len).sum();
        let compact: usize = runs
            .iter()
            .filter(|r| r[r.len() - 1].0 - r[0].0 <= gap)
            .map(Vec::len)
            .sum();
        if total == 0 || (compact as f64) < 0.9 * total as f64 {
            return None;
        }
        let sections: Vec<(f64, Vec<usize>)> = runs
            .into_iter()
            .map(|run| {
                let mean = run.iter().map(|r| r.0).sum::<f64>() / run.len() as f64;
                (mean, run.into_iter().map(|r| r.1).collect::<Vec<usize>>())
            })
            .filter(|(u, gs)| {
                let at = axis.start + axis.e(0) * *u;
                RigidFit::new(at, gs.iter().map(|&g| x[g]).collect())
                    .is_ok_and(|f| f.condition() <= ILL_CONDITIONED)
            })
            .collect();
        (sections.len() >= 2).then_some(Sections(sections))
    }

    /// The sections' stations, increasing.
    pub fn stations(&self) -> Vec<f64> {
        self.0.iter().map(|(u, _)| *u).collect()
    }

    /// For each node, the grids it reads: the one section it stands on (within 1e-6 of the
    /// length), else the two bracketing it with weights 1 - t and t, t its fraction of the way
    /// from the one to the other (split where the second begins); beyond the first or last
    /// section, that section.
    pub fn bracketing(&self, axis: &ReferenceAxis) -> NodeGrids {
        let tol = 1e-6 * axis.length();
        let planes = &self.0;
        let whole = |i: usize| -> NodeGrid {
            planes[i]
                .1
                .iter()
                .map(|&g| (g, 1.0))
                .collect::<Vec<_>>()
                .into()
        };
        axis.stations()
            .iter()
            .map(|&s| {
                let p = planes.partition_point(|(u, _)| *u < s - tol);
                if p == planes.len() {
                    whole(p - 1)
                } else if p == 0 || (planes[p].0 - s).abs() <= tol {
                    whole(p)
                } else {
                    let ((ub, below), (ua, above)) = (&planes[p - 1], &planes[p]);
                    let t = (s - ub) / (ua - ub);
                    NodeGrid {
                        grids: below
                            .iter()
                            .map(|&g| (g, 1.0 - t))
                            .chain(above.iter().map(|&g| (g, t)))
                            .collect(),
                        split: Some(below.len()),
                    }
                }
            })
            .collect()
    }
}
