//! CSHEAR: a shear panel, which carries shear in its plane (PSHEAR's extensional
//! effectiveness F1, F2 adds rods on its edges, in the assembly). Its one strain is the shear
//! strain at the centre of the bilinear field on the panel's mean plane,
//! gamma = sum_n (dN_n/dy u_n + dN_n/dx v_n), and its energy G t A gamma^2 / 2: a rank-one
//! stiffness that moves rigidly without strain for any four corners. On a rectangle or a
//! parallelogram it is NASTRAN's constant shear flow round the edges; NASTRAN's CSHEAR shares
//! the flows of a tapered panel out differently (its Theoretical Manual), which this does not
//! reproduce. A warped panel is taken on its mean plane, its corners offset rigidly to it.

use nalgebra::{DMatrix, Vector2, Vector3};

use super::shell::{jacobian, quad_frame, shape_derivs};
use super::ElementMatrix;

/// The stiffness of a shear panel with shear stiffness `gt` (G t) at corners `x` (basic).
pub fn shear_panel_stiffness(
    grids: [usize; 4],
    x: &[Vector3<f64>; 4],
    gt: f64,
) -> Result<ElementMatrix, String> {
    let (r, _, p, h) = quad_frame(x).ok_or("the panel is degenerate (corners collinear)")?;
    // The bilinear map at the centre (xi = eta = 0).
    let (_, dxi, deta) = shape_derivs(0.0, 0.0);
    let j = jacobian(&p, &dxi, &deta);
    if j.determinant() <= 0.0 {
        return Err("the panel is inverted or too distorted (non-positive Jacobian)".into());
    }
    let jinv = j.try_inverse().ok_or("the panel is degenerate")?;
    let area = 0.5 * (x[2] - x[0]).cross(&(x[3] - x[1])).norm();
    // gamma as a row over the 24 element-plane DOFs (u, v, w, rx, ry, rz per corner).
    let mut g = DMatrix::zeros(1, 24);
    for n in 0..4 {
        let d = jinv * Vector2::new(dxi[n], deta[n]);
        g[(0, 6 * n)] = d.y;
        g[(0, 6 * n + 1)] = d.x;
    }
    let kl = g.transpose() * &g * (gt * area);
    let t = super::to_element_plane(&r, &h.map(|hn| -hn));
    Ok(ElementMatrix {
        grids: grids.to_vec(),
        k: t.transpose() * kl * &t,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn energy(k: &DMatrix<f64>, u: &[f64]) -> f64 {
        let v = nalgebra::DVector::from_column_slice(u);
        0.5 * (v.transpose() * k * &v)[(0, 0)]
    }

    /// Rigid motions of any four corners are free of strain; pure shear of a rectangle a x b
    /// stores G t a b gamma^2 / 2, uniform strains of a rectangle none.
    #[test]
    fn rigid_motions_are_free_and_shear_is_exact() {
        let quads = [
            [
                [0.0, 0.0, 0.0],
                [3.0, 0.0, 0.0],
                [3.0, 2.0, 0.0],
                [0.0, 2.0, 0.0],
            ],
            [
                [0.0, 0.0, 0.0],
                [4.0, 0.5, 0.2],
                [3.5, 3.0, -0.1],
                [-0.5, 2.0, 0.3],
            ],
        ];
        for q in quads {
            let x = q.map(Vector3::from);
            let k = shear_panel_stiffness([0, 1, 2, 3], &x, 7.0).unwrap().k;
            let scale = k.norm();
            let th = Vector3::new(0.3, -0.2, 0.5);
            let mut u = vec![0.0; 24];
            for (n, xn) in x.iter().enumerate() {
                let d = Vector3::new(1.0, -2.0, 0.5) + th.cross(xn);
                for c in 0..3 {
                    u[6 * n + c] = d[c];
                    u[6 * n + 3 + c] = th[c];
                }
            }
            assert!(energy(&k, &u) < 1e-12 * scale, "rigid motion");
        }
        let x = quads[0].map(Vector3::from);
        let k = shear_panel_stiffness([0, 1, 2, 3], &x, 7.0).unwrap().k;
        let (gamma, mut u) = (1e-3, vec![0.0; 24]);
        for (n, xn) in x.iter().enumerate() {
            u[6 * n] = gamma * xn.y;
        }
        let want = 0.5 * 7.0 * 6.0 * gamma * gamma;
        assert!((energy(&k, &u) - want).abs() < 1e-12 * want);
        for (n, xn) in x.iter().enumerate() {
            u[6 * n] = gamma * xn.x;
            u[6 * n + 1] = -0.3 * gamma * xn.y;
        }
        assert!(energy(&k, &u) < 1e-12 * want, "uniform normal strain");
    }
}
