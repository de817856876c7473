//! Inertia per span slice (dissertation Section 2.4.1; docs/method.md): mass, centre of
//! gravity and inertia about it, rotated into the local beam frame, from every mass of the
//! deck (the solver's lumped mass: elements with density and NSM, CONM1/CONM2 with offsets,
//! CMASS2; input units, as the grid point weight generator).

use nalgebra::{Matrix3, Matrix6, Vector3};

use super::ReferenceAxis;
use crate::bdf::Deck;
use crate::fem::mass::LumpedMass;
use crate::numerics::skew;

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
    SliceInertia {
        mass: m,
        cg: c,
        inertia_basic: icg,
        inertia_local: axis.frame * icg * axis.frame.transpose(),
    }
}
