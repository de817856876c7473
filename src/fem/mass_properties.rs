//! Mass properties as NASTRAN's grid point weight generator (GPWG) forms them: the rigid-body
//! mass matrix M0 = D^T M D about the reference point (PARAM GRDPNT; the basic origin when it
//! is 0 or absent), the mass and centre of gravity per direction, and the inertia about the
//! centre of gravity. Input units, as NASTRAN prints them (PARAM WTMASS not applied).

use nalgebra::{Matrix3, Matrix6, Vector3};
use serde::Serialize;

use super::mass::LumpedMass;
use crate::bdf::Deck;
use crate::numerics::skew;

#[derive(Clone, Debug, Serialize)]
pub struct MassProperties {
    /// The GRDPNT grid, if one was named.
    pub reference_grid: Option<u32>,
    pub reference_point: [f64; 3],
    /// M0 about the reference point, basic components.
    pub m0: [[f64; 6]; 6],
    /// Mass seen along X, Y, Z (equal unless scalar masses act in one direction).
    pub mass: [f64; 3],
    /// Centre of gravity in basic.
    pub cg: [f64; 3],
    /// Inertia tensor about the centre of gravity, basic axes; off-diagonal terms are
    /// -integral(x y dm) (the tensor, not NASTRAN's printed I(S), whose products are +).
    pub inertia_cg: [[f64; 3]; 3],
    /// The same about the reference point.
    pub inertia_reference: [[f64; 3]; 3],
    /// PARAM WTMASS: multiply by it for mass units.
    pub wtmass: f64,
}

impl MassProperties {
    pub fn total(&self) -> f64 {
        self.mass[0]
    }
}

/// D for a grid at offset `d` from the reference point: its motion under a rigid motion of
/// the reference, u = u0 + theta x d.
fn rigid_body(d: &Vector3<f64>) -> Matrix6<f64> {
    let mut t = Matrix6::identity();
    t.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(d)));
    t
}

/// The grid point weight generator over the lumped mass of `deck`.
pub fn grid_point_weight(deck: &Deck, mass: &LumpedMass) -> MassProperties {
    let grdpnt = deck
        .param("GRDPNT")
        .and_then(|p| p.int())
        .filter(|&g| g > 0)
        .map(|g| g as u32);
    let r0 = grdpnt
        .and_then(|g| deck.grid_index(g))
        .map(|i| deck.frames.grid_basic[i])
        .unwrap_or_else(Vector3::zeros);
    let d = |g: usize| rigid_body(&(deck.frames.grid_basic[g] - r0));
    let mut m0 = Matrix6::zeros();
    for (g, b) in mass.blocks.iter().enumerate() {
        if b.iter().any(|&v| v != 0.0) {
            let dg = d(g);
            m0 += dg.transpose() * b * dg;
        }
    }
    for (a, b, c) in &mass.couplings {
        let (da, db) = (d(*a), d(*b));
        let ab = da.transpose() * c * db;
        m0 += ab + ab.transpose();
    }
    let mass3 = [m0[(0, 0)], m0[(1, 1)], m0[(2, 2)]];
    let safe = |m: f64| if m != 0.0 { m } else { f64::NAN };
    // The translation-rotation block is -m skew(c): read c from it (NASTRAN's table uses the
    // same terms per direction).
    let c = Vector3::new(
        m0[(1, 5)] / safe(mass3[1]),
        -m0[(0, 5)] / safe(mass3[0]),
        m0[(0, 4)] / safe(mass3[0]),
    );
    let i_ref: Matrix3<f64> = m0.fixed_view::<3, 3>(3, 3).into_owned();
    let m = mass3[0];
    let i_cg = i_ref - m * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
    let cg = r0 + c;
    MassProperties {
        reference_grid: grdpnt,
        reference_point: r0.into(),
        m0: std::array::from_fn(|i| std::array::from_fn(|j| m0[(i, j)])),
        mass: mass3,
        cg: cg.into(),
        inertia_cg: std::array::from_fn(|i| std::array::from_fn(|j| i_cg[(i, j)])),
        inertia_reference: std::array::from_fn(|i| std::array::from_fn(|j| i_ref[(i, j)])),
        wtmass: deck.wtmass(),
    }
}
