//! Inertia per span slice (dissertation Section 2.4.1; docs/method.md): mass, centre of
//! gravity and inertia about it, rotated into the local beam frame, from every mass of the
//! deck (the solver's lumped mass: elements with density and NSM, CONM1/CONM2 with offsets,
//! CMASS2; input units, as the grid point weight generator).

use nalgebra::{Matrix3, Matrix6, Vector3};

use super::ReferenceAxis;
use crate::bdf::Deck;
use crate::fem::mass::LumpedMass;
use crate::numerics::skew;
use fem2beam_converters::beam_model::ElementSlice;

/// The lumped inertia of one slice.
#[derive(Clone, Debug)]
pub struct SliceInertia {
    pub mass: f64,
    /// Centre of gravity in basic.
    pub cg: Vector3<f64>,
    /// Inertia tensor about the CG, basic axes.
    pub inertia_basic: Matrix3<f64>,
    /// The same in the local beam frame (e1, e2, e3).
    pub inertia_local: Matrix3<f64>,
}

/// The inertia of weighted grids (their 6x6 mass blocks times the weight, rigidly moved to
/// the origin); a grid on a slice plane gives half its mass to each side.
pub fn inertia_of(
    deck: &Deck,
    mass: &LumpedMass,
    grids: &[(usize, f64)],
    axis: &ReferenceAxis,
) -> SliceInertia {
    let (m, c, icg) = basic_inertia(deck, mass, grids);
    SliceInertia {
        mass: m,
        cg: c,
        inertia_basic: icg,
        inertia_local: axis.frame * icg * axis.frame.transpose(),
    }
}

/// The mass, centre of gravity and inertia about it (basic axes) of weighted grids, as
/// [`inertia_of`] finds them.
pub fn basic_inertia(
    deck: &Deck,
    mass: &LumpedMass,
    grids: &[(usize, f64)],
) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let mut m0 = Matrix6::zeros();
    for &(g, w) in grids {
        let b = mass.blocks[g] * w;
        let mut d = Matrix6::identity();
        d.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-skew(&deck.frames.grid_basic[g])));
        m0 += d.transpose() * b * d;
    }
    let m = m0[(0, 0)];
    let c = if m > 0.0 {
        Vector3::new(m0[(1, 5)] / m, -m0[(0, 5)] / m, m0[(0, 4)] / m)
    } else {
        Vector3::zeros()
    };
    let i0: Matrix3<f64> = m0.fixed_view::<3, 3>(3, 3).into_owned();
    let icg = i0 - m * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
    (m, c, icg)
}

/// How many span slices each element carries when the inertia is distributed: enough for
/// the cubic interpolation to move the mass as the element bends (docs/method.md,
/// "Distributed inertia").
pub const SLICES_PER_ELEMENT: usize = 4;

/// The member's inertia distributed over its elements: each element's span cut into
/// [`SLICES_PER_ELEMENT`] equal slices, each slice's mass, CG and inertia (as
/// [`inertia_of`]) at its middle, the CG relative to the element's axis there, local axes.
/// The first and last slices also take the mass before the root and beyond the tip, at its
/// own place. Empty slices are left out. `lengths` are the elements' (their nodes'
/// distance), one fewer than the axis's nodes.
pub fn element_slices(
    deck: &Deck,
    mass: &LumpedMass,
    axis: &ReferenceAxis,
    owned: &[bool],
    lengths: &[f64],
) -> Vec<Vec<ElementSlice>> {
    let s = axis.stations();
    let n = SLICES_PER_ELEMENT;
    // Every slice boundary inside the member, with the tolerance grid_slices uses.
    let mut planes = Vec::new();
    for (k, w) in s.windows(2).enumerate() {
        let width = (w[1] - w[0]) / n as f64;
        for j in 1..=n {
            if k + 1 < s.len() - 1 || j < n {
                planes.push((w[0] + width * j as f64, 1e-6 * width));
            }
        }
    }
    let bins = super::slices::grids_between(deck, axis, owned, &planes);
    let mut out = vec![Vec::new(); lengths.len()];
    for (i, grids) in bins.iter().enumerate() {
        let (k, j) = (i / n, i % n);
        let si = inertia_of(deck, mass, grids, axis);
        if si.mass <= 0.0 {
            continue;
        }
        let fraction = (j as f64 + 0.5) / n as f64;
        let at = fraction * lengths[k];
        // The axis point the slice stands at, on the element as the beam solver runs it:
        // from its first node along that node's e1 (the member's frame).
        let point = axis.nodes[k] + axis.frame.row(0).transpose() * at;
        out[k].push(ElementSlice {
            at,
            mass: si.mass,
            cg_offset: (axis.frame * (si.cg - point)).into(),
            inertia: std::array::from_fn(|r| std::array::from_fn(|c| si.inertia_local[(r, c)])),
        });
    }
    out
}
