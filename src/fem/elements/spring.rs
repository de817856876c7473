//! Springs: CELAS1/CELAS2 between two scalar degrees of freedom (in the grids' CD frames),
//! and CBUSH, six uncoupled springs in the bush's element axes.

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};

use super::ElementMatrix;

/// A scalar spring k between (grid, component direction) ends; a missing end is ground.
/// `dir` is the component's unit vector in basic (translation or rotation, per `rot`).
pub fn scalar_spring(ends: &[(usize, Vector3<f64>, bool)], k: f64) -> ElementMatrix {
    let n = ends.len();
    let mut v = nalgebra::DVector::zeros(6 * n);
    for (e, (_, dir, rot)) in ends.iter().enumerate() {
        let sign = if e == 0 { 1.0 } else { -1.0 };
        let base = 6 * e + if *rot { 3 } else { 0 };
        for c in 0..3 {
            v[base + c] = sign * dir[c];
        }
    }
    ElementMatrix {
        grids: ends.iter().map(|e| e.0).collect(),
        k: &v * v.transpose() * k,
    }
}

/// A scalar element of value `v` (a spring's k, a mass's m) between the g-set degrees of
/// freedom of its ends, `ends` (one end: to ground): v on each, -v between two. The ends
/// name (point, component) as CELAS and CMASS cards do: component 0 is a scalar point.
pub fn scalar_element(
    deck: &crate::bdf::Deck,
    ends: &[Option<crate::bdf::cards::spring::ScalarEnd>; 2],
    v: f64,
    card: &'static str,
    eid: u32,
    out: &mut Vec<(usize, usize, f64)>,
) -> Result<(), crate::fem::FemError> {
    let mut d = Vec::new();
    for e in ends.iter().flatten() {
        d.push(crate::fem::dofs::point_dof(
            deck,
            e.grid,
            e.component,
            card,
            eid,
        )?);
    }
    for (i, &a) in d.iter().enumerate() {
        for (j, &b) in d.iter().enumerate() {
            out.push((a, b, if i == j { v } else { -v }));
        }
    }
    Ok(())
}

/// A CBUSH between grids (or grid and ground): stiffness `k` (K1-K6) along the element axes
/// `axes` (rows in basic), the spring located at the element's point; no offsets here.
pub fn bush(grids: &[usize], axes: &Matrix3<f64>, k: &[f64; 6]) -> ElementMatrix {
    let n = grids.len();
    let mut out = DMatrix::zeros(6 * n, 6 * n);
    for (c, &kc) in k.iter().enumerate() {
        if kc == 0.0 {
            continue;
        }
        let dir = axes.row(c % 3).transpose();
        let mut v = Vector6::zeros();
        v.fixed_rows_mut::<3>(if c < 3 { 0 } else { 3 })
            .copy_from(&dir);
        let mut full = nalgebra::DVector::zeros(6 * n);
        full.rows_mut(0, 6).copy_from(&v);
        if n == 2 {
            full.rows_mut(6, 6).copy_from(&(-v));
        }
        out += &full * full.transpose() * kc;
    }
    ElementMatrix {
        grids: grids.to_vec(),
        k: out,
    }
}
