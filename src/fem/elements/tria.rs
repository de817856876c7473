//! CTRIA3 shells: constant-strain membrane (as NASTRAN's TRIA3), MITC3 plate bending
//! (P.-S. Lee and K.-J. Bathe, "Development of MITC isotropic triangular shell finite
//! elements", Computers & Structures 82, 2004): linear rotations, constant curvature, and
//! covariant transverse shear tied at the three edge midpoints, which keeps the element free
//! of shear locking; the drilling tie and penalty and the offsets as for CQUAD4. No residual
//! bending flexibility: the wingbox's QUAD4s needed it, and no corpus deck tests a TRIA3's.

use nalgebra::{DMatrix, Matrix2, Matrix3, SMatrix, Vector2, Vector3};

use super::shell_section::ShellSection;
use super::ElementMatrix;

/// The triangle's frame (rows e1 along G1-G2, e2, e3 normal) and its corners in it.
pub fn tria_frame(x: &[Vector3<f64>; 3]) -> Option<(Matrix3<f64>, [[f64; 2]; 3])> {
    let e1 = (x[1] - x[0]).try_normalize(1e-300)?;
    let e3 = e1.cross(&(x[2] - x[0])).try_normalize(1e-300)?;
    let e2 = e3.cross(&e1);
    let r = Matrix3::from_rows(&[e1.transpose(), e2.transpose(), e3.transpose()]);
    let p = std::array::from_fn(|k| {
        let d = r * (x[k] - x[0]);
        [d.x, d.y]
    });
    Some((r, p))
}

/// The 18x18 stiffness in the element frame over (u, v, w, rx, ry, rz) per corner.
pub fn tria_local_stiffness(p: &[[f64; 2]; 3], s: &ShellSection) -> Result<DMatrix<f64>, String> {
    let idx = |n: usize, c: usize| 6 * n + c;
    let lam = &s.lam;
    // J = [x,r y,r; x,s y,s] for nodes at (r, s) = (0,0), (1,0), (0,1).
    let j = Matrix2::new(
        p[1][0] - p[0][0],
        p[1][1] - p[0][1],
        p[2][0] - p[0][0],
        p[2][1] - p[0][1],
    );
    let det = j.determinant();
    if det <= 0.0 {
        return Err("the element is degenerate".into());
    }
    let area = 0.5 * det;
    let jinv = j.try_inverse().ok_or("singular Jacobian")?;
    // Cartesian derivatives of the linear shape functions (constant).
    let dn: [Vector2<f64>; 3] = [
        jinv * Vector2::new(-1.0, -1.0),
        jinv * Vector2::new(1.0, 0.0),
        jinv * Vector2::new(0.0, 1.0),
    ];
    let mut b = SMatrix::<f64, 6, 18>::zeros();
    for n in 0..3 {
        let d = dn[n];
        b[(0, idx(n, 0))] = d.x;
        b[(1, idx(n, 1))] = d.y;
        b[(2, idx(n, 0))] = d.y;
        b[(2, idx(n, 1))] = d.x;
        if lam.bending {
            b[(3, idx(n, 4))] = d.x;
            b[(4, idx(n, 3))] = -d.y;
            b[(5, idx(n, 4))] = d.y;
            b[(5, idx(n, 3))] = -d.x;
        }
    }
    let c6 = lam.abd();
    let mut k18 = b.transpose() * c6 * b * area;
    if lam.bending {
        // gamma_r(r, s) = (w2 - w1) + x,r . beta(r, s), gamma_s = (w3 - w1) + x,s . beta(r, s),
        // with beta = (ry, -rx) interpolated linearly; rows over the 18 DOFs.
        let xr = [p[1][0] - p[0][0], p[1][1] - p[0][1]];
        let xs = [p[2][0] - p[0][0], p[2][1] - p[0][1]];
        let gamma = |dir: [f64; 2], wa: usize, wb: usize, r: f64, s_: f64| -> [f64; 18] {
            let mut row = [0.0; 18];
            row[idx(wa, 2)] -= 1.0;
            row[idx(wb, 2)] += 1.0;
            let n = [1.0 - r - s_, r, s_];
            for k in 0..3 {
                row[idx(k, 4)] += dir[0] * n[k]; // beta_x = ry
                row[idx(k, 3)] -= dir[1] * n[k]; // beta_y = -rx
            }
            row
        };
        let er1 = gamma(xr, 0, 1, 0.5, 0.0);
        let es2 = gamma(xs, 0, 2, 0.0, 0.5);
        let es3 = gamma(xs, 0, 2, 0.5, 0.5);
        let er3 = gamma(xr, 0, 1, 0.5, 0.5);
        let c: [f64; 18] = std::array::from_fn(|k| (es2[k] - er1[k]) - (es3[k] - er3[k]));
        for (r, s_) in [
            (1.0 / 6.0, 1.0 / 6.0),
            (2.0 / 3.0, 1.0 / 6.0),
            (1.0 / 6.0, 2.0 / 3.0),
        ] {
            let mut nat = SMatrix::<f64, 2, 18>::zeros();
            for k in 0..18 {
                nat[(0, k)] = er1[k] + c[k] * s_;
                nat[(1, k)] = es2[k] - c[k] * r;
            }
            let bs = jinv * nat;
            k18 += bs.transpose() * lam.s * bs * (area / 3.0);
        }
    }
    let mut k = DMatrix::from_fn(18, 18, |i, j| k18[(i, j)]);
    // Drilling penalty against the element's in-plane rotation (constant for the CST).
    let mut omega = [0.0; 18];
    for n in 0..3 {
        omega[idx(n, 1)] += 0.5 * dn[n].x;
        omega[idx(n, 0)] -= 0.5 * dn[n].y;
    }
    super::add_drilling_penalty(&mut k, &omega, s.drill * lam.a[(2, 2)] * area);
    super::add_drilling_tie(&mut k, &omega, super::DRILLING_TIE * lam.a[(2, 2)] * area);
    Ok(k)
}

/// A CTRIA3's stiffness at its grids (basic), the section already in element axes.
pub fn tria_stiffness(
    grids: [usize; 3],
    x: &[Vector3<f64>; 3],
    s: &ShellSection,
) -> Result<ElementMatrix, String> {
    let (r, p) = tria_frame(x).ok_or("the element is degenerate (corners collinear)")?;
    let kl = tria_local_stiffness(&p, s)?;
    let t = super::to_element_plane(&r, &[s.zoffs; 3]);
    Ok(ElementMatrix {
        grids: grids.to_vec(),
        k: t.transpose() * kl * &t,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn six_zero_energy_modes() {
        let s = ShellSection::isotropic(
            1.0e6,
            0.3,
            0.05,
            1.0,
            1e6 / 2.6 * 0.05 * 5.0 / 6.0,
            true,
            1e-4,
            0.0,
        );
        let x = [
            Vector3::new(0.1, 0.0, 0.3),
            Vector3::new(1.3, 0.4, -0.2),
            Vector3::new(0.2, 1.1, 0.5),
        ];
        let e = tria_stiffness([0, 1, 2], &x, &s).unwrap();
        let eig = e.k.clone().symmetric_eigen();
        let max = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
        assert_eq!(
            eig.eigenvalues
                .iter()
                .filter(|v| v.abs() < 1e-9 * max)
                .count(),
            6
        );
    }
}
