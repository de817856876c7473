//! Element stiffness matrices in the basic frame, one file per element family. Each gives
//! its grids and a dense matrix over their six components (basic), grid by grid; the general
//! element (GENEL), whose components are its grids' own, goes to g-set triplets instead.

pub mod bar;
pub mod general;
pub mod rod;
pub mod shear_panel;
pub mod shell;
pub mod shell_section;
pub mod spring;
pub mod tria;

use nalgebra::{DMatrix, Matrix3};

/// An element's stiffness: the grids (indices into the deck's grid table) and the matrix
/// over 6 components of each, in the basic frame.
#[derive(Clone, Debug)]
pub struct ElementMatrix {
    pub grids: Vec<usize>,
    pub k: DMatrix<f64>,
}

/// The block-diagonal transformation from basic to element axes for `n` 3-vectors:
/// u_local = L u_basic, with the element axes as the rows of `axes`.
pub fn to_local(axes: &Matrix3<f64>, n: usize) -> DMatrix<f64> {
    let mut t = DMatrix::zeros(3 * n, 3 * n);
    for b in 0..n {
        t.view_mut((3 * b, 3 * b), (3, 3)).copy_from(axes);
    }
    t
}

/// Adds the shells' drilling penalty (kd / n) sum_n (rz_n - omega)^2 to `k` (six DOFs per
/// node, rz the sixth), where `omega` is the element's in-plane rotation as a row over its
/// DOFs. `kd` is the whole element's weight: NASTRAN's K6ROT term is
/// 1e-6 K6ROT G integral (rz - omega)^2 dV, here by the nodal rule (weight A/n per node).
pub fn add_drilling_penalty(k: &mut DMatrix<f64>, omega: &[f64], kd: f64) {
    let n = omega.len() / 6;
    for node in 0..n {
        let mut g: Vec<f64> = omega.iter().map(|v| -v).collect();
        g[6 * node + 5] += 1.0;
        for (a, &ga) in g.iter().enumerate() {
            if ga == 0.0 {
                continue;
            }
            for (b, &gb) in g.iter().enumerate() {
                k[(a, b)] += kd / n as f64 * ga * gb;
            }
        }
    }
}

/// The drilling tie's weight, as a fraction of Hughes and Brezzi's G t A ("On drilling
/// degrees of freedom", CMAME 72, 1989). Any weight above zero is stable; this one is the
/// smallest power of ten at which MacNeal-Harder's twisted cantilever is within 0.2%, since
/// NASTRAN's QUAD4 has no such tie and every step up moves us from it where plates meet at
/// an angle (the wingbox deck: 0.56% of the peak untied, 0.76% at 0.1, 0.78% at 1).
/// Measured on the twisted cantilever (48x8, load along z): 3.9 untied, 1.30 at 1e-3, 1.03
/// at 1e-2, 1.002 at 0.1, 0.999 at 1.
pub const DRILLING_TIE: f64 = 0.1;

/// Adds kt (mean_n rz_n - omega)^2 to `k`: the element's mean drilling rotation tied to its
/// in-plane rotation at the centre, one constraint per element.
///
/// Why: with only the K6ROT penalty (1e-4 G t A at its default) a grid's rotation about the
/// shell's normal is nearly free, and where the normal turns from element to element (a
/// twisted or curved shell) that rotation is a bending slope for the neighbours: it relieves
/// their bending for almost nothing. One constraint per element does not lock the
/// membrane, where one per corner would.
pub fn add_drilling_tie(k: &mut DMatrix<f64>, omega: &[f64], kt: f64) {
    let n = omega.len() / 6;
    let mut g: Vec<f64> = omega.iter().map(|v| -v).collect();
    for node in 0..n {
        g[6 * node + 5] += 1.0 / n as f64;
    }
    for (a, &ga) in g.iter().enumerate() {
        if ga == 0.0 {
            continue;
        }
        for (b, &gb) in g.iter().enumerate() {
            k[(a, b)] += kt * ga * gb;
        }
    }
}

/// From grid DOFs (basic) to a plate element's DOFs in its plane (rows of `r` its axes):
/// node n's plane point sits at `dz[n]` along e3 from its grid, moved rigidly with it.
pub fn to_element_plane(r: &Matrix3<f64>, dz: &[f64]) -> DMatrix<f64> {
    let n = dz.len();
    let mut t = DMatrix::zeros(6 * n, 6 * n);
    let mut rr = nalgebra::Matrix6::zeros();
    rr.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    rr.fixed_view_mut::<3, 3>(3, 3).copy_from(r);
    for (node, &z) in dz.iter().enumerate() {
        let mut block = nalgebra::Matrix6::identity();
        block
            .fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-crate::numerics::skew(&nalgebra::Vector3::new(0.0, 0.0, z))));
        t.view_mut((6 * node, 6 * node), (6, 6))
            .copy_from(&(block * rr));
    }
    t
}
