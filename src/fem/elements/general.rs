//! The general element (GENEL): its stiffness over the UI and UD degrees of freedom, in the
//! components the card names (each grid's displacement frame), straight into g-set triplets.
//!
//! With K over the UI list and S the rigid-body matrix (u_i = S u_d), the element is
//! [K, -K S; -S^T K, S^T K S] over (u_i, u_d) (QRG GENEL, remark 1): forces at UI from their
//! motion relative to the UD's rigid motion, and at UD the reactions. A flexibility Z gives
//! K = Z^-1.

use nalgebra::DMatrix;

use crate::bdf::cards::general::{Genel, GenelForm};
use crate::bdf::Deck;
use crate::fem::FemError;

/// The full stiffness over (UI, UD), m + n square.
pub fn genel_stiffness(e: &Genel) -> Result<DMatrix<f64>, String> {
    let (m, n) = (e.ui.len(), e.ud.len());
    let square = DMatrix::from_row_slice(m, m, &e.square());
    let k = match e.form {
        GenelForm::Stiffness => square,
        GenelForm::Flexibility => square
            .clone()
            .cholesky()
            .map(|c| c.inverse())
            .ok_or("its flexibility Z is not positive definite")?,
    };
    let s = DMatrix::from_row_slice(m, n, &e.s);
    // The relative motion u_i - S u_d is [I, -S] (u_i, u_d).
    let mut g = DMatrix::zeros(m, m + n);
    g.view_mut((0, 0), (m, m)).fill_with_identity();
    g.view_mut((0, m), (m, n)).copy_from(&(-s));
    Ok(g.transpose() * k * g)
}

/// Every GENEL of the deck as g-set triplets.
pub fn general_elements(deck: &Deck, out: &mut Vec<(usize, usize, f64)>) -> Result<(), FemError> {
    for e in &deck.genel.items {
        let k = genel_stiffness(e).map_err(|m| FemError::card("GENEL", e.eid, m))?;
        let dofs =
            e.ui.iter()
                .chain(&e.ud)
                .map(|d| crate::fem::dofs::point_dof(deck, d.grid, d.component, "GENEL", e.eid))
                .collect::<Result<Vec<usize>, FemError>>()?;
        for (i, &a) in dofs.iter().enumerate() {
            for (j, &b) in dofs.iter().enumerate() {
                if k[(i, j)] != 0.0 {
                    out.push((a, b, k[(i, j)]));
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bdf::cards::spring::ScalarEnd;

    fn end(grid: u32, component: u8) -> ScalarEnd {
        ScalarEnd { grid, component }
    }

    /// A spring of stiffness k between grid 2's and grid 1's component 1, written as a GENEL
    /// in both forms, is the two-node spring [k, -k; -k, k].
    #[test]
    fn a_one_component_genel_is_a_spring() {
        let k = 250.0;
        for (form, kz) in [(GenelForm::Stiffness, k), (GenelForm::Flexibility, 1.0 / k)] {
            let e = Genel {
                eid: 1,
                ui: vec![end(2, 1)],
                ud: vec![end(1, 1)],
                form,
                kz: vec![kz],
                s: vec![1.0],
            };
            let m = genel_stiffness(&e).unwrap();
            let want = DMatrix::from_row_slice(2, 2, &[k, -k, -k, k]);
            assert!((m - want).norm() < 1e-9 * k);
        }
    }
}
