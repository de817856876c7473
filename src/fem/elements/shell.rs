//! CQUAD4 shells (PSHELL or PCOMP sections, see fem::laminate), as a flat facet on the
//! element's mean plane:
//! - membrane: bilinear with Taylor's incompatible modes (QM6: 1 - xi^2, 1 - eta^2, their
//!   Jacobian frozen at the centre so that the patch test passes), condensed;
//! - bending: Mindlin plate, curvatures from bilinear rotations, transverse shear by MITC4
//!   assumed strains tied at the edge midpoints (Bathe & Dvorkin 1985), free of locking,
//!   with MacNeal's residual bending flexibility in series as NASTRAN's QUAD4 has it;
//! - drilling: the corners' mean normal rotation tied to the element's in-plane rotation at
//!   its centre (Hughes & Brezzi), and a small penalty on each corner's (K6ROT scales it);
//!   the six rigid-body modes are kept;
//! - warping and ZOFFS: rigid offsets from each grid to the element plane.
//!
//! Rotations follow the right-hand rule: u = z theta_y, v = -z theta_x.

use nalgebra::{DMatrix, Matrix2, Matrix3, SMatrix, Vector3};

use super::shell_section::ShellSection;
use super::ElementMatrix;
use crate::bdf::cards::shell::ShellOrientation;
use crate::bdf::Deck;
use crate::fem::laminate::{self, Laminate};
use crate::fem::FemError;

const G: f64 = 0.577_350_269_189_625_8; // 1/sqrt(3)
const NODES: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// The bilinear shape functions and their derivatives in xi and eta at (xi, eta).
pub(super) fn shape_derivs(xi: f64, eta: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let mut n = [0.0; 4];
    let mut dxi = [0.0; 4];
    let mut deta = [0.0; 4];
    for (k, &(a, b)) in NODES.iter().enumerate() {
        n[k] = 0.25 * (1.0 + a * xi) * (1.0 + b * eta);
        dxi[k] = 0.25 * a * (1.0 + b * eta);
        deta[k] = 0.25 * b * (1.0 + a * xi);
    }
    (n, dxi, deta)
}

/// The Jacobian of the bilinear map at corners `x`, from the shape derivatives.
pub(super) fn jacobian(x: &[[f64; 2]; 4], dxi: &[f64; 4], deta: &[f64; 4]) -> Matrix2<f64> {
    let mut j = Matrix2::zeros();
    for k in 0..4 {
        j[(0, 0)] += dxi[k] * x[k][0];
        j[(0, 1)] += dxi[k] * x[k][1];
        j[(1, 0)] += deta[k] * x[k][0];
        j[(1, 1)] += deta[k] * x[k][1];
    }
    j
}

/// A quadrilateral's frame (rows e1, e2, e3), centroid, projected corners and heights.
pub type QuadFrame = (Matrix3<f64>, Vector3<f64>, [[f64; 2]; 4], [f64; 4]);

/// The local frame of a quadrilateral: rows e1, e2, e3 (normal from the diagonals), the
/// centroid, the in-plane coordinates of the projected corners and their heights (warp).
pub fn quad_frame(x: &[Vector3<f64>; 4]) -> Option<QuadFrame> {
    let c = (x[0] + x[1] + x[2] + x[3]) / 4.0;
    let e3 = (x[2] - x[0]).cross(&(x[3] - x[1])).try_normalize(1e-300)?;
    let side = (x[1] + x[2]) - (x[0] + x[3]);
    let e1 = (side - e3 * side.dot(&e3)).try_normalize(1e-300)?;
    let e2 = e3.cross(&e1);
    let r = Matrix3::from_rows(&[e1.transpose(), e2.transpose(), e3.transpose()]);
    let mut p = [[0.0; 2]; 4];
    let mut h = [0.0; 4];
    for k in 0..4 {
        let d = r * (x[k] - c);
        p[k] = [d.x, d.y];
        h[k] = d.z;
    }
    Some((r, c, p, h))
}

/// The 24x24 stiffness in the element frame over (u, v, w, rx, ry, rz) per corner, at the
/// projected corners `p`.
pub fn quad_local_stiffness(p: &[[f64; 2]; 4], s: &ShellSection) -> Result<DMatrix<f64>, String> {
    let mut k = DMatrix::zeros(24, 24);
    let idx = |node: usize, c: usize| 6 * node + c;
    let lam = &s.lam;
    // Generalised strains (eps_x, eps_y, gamma_xy, k_x, k_y, k_xy) over the 24 element DOFs
    // and the 4 incompatible membrane modes; constitutive [A B; B D].
    let c6 = lam.abd();
    let (_, d0xi, d0eta) = shape_derivs(0.0, 0.0);
    let j0 = jacobian(p, &d0xi, &d0eta);
    let det0 = j0.determinant();
    let j0inv = j0.try_inverse().ok_or("the element is degenerate")?;
    let mut kuu = SMatrix::<f64, 24, 24>::zeros();
    let mut kua = SMatrix::<f64, 24, 4>::zeros();
    let mut kaa = SMatrix::<f64, 4, 4>::zeros();
    let mut w_mindlin = SMatrix::<f64, 4, 4>::zeros();
    let mut area = 0.0;
    let gauss = [(-G, -G), (G, -G), (G, G), (-G, G)];
    let ds = lam.s;
    // MITC4 covariant transverse shear at the tying points, as rows over the 24 DOFs.
    // Edge (a, b) along a natural direction: gamma = (w_b - w_a)/2 + dx/2 . beta_mid, with
    // beta = (ry, -rx).
    let tie = |a: usize, b: usize| -> [f64; 24] {
        let mut r = [0.0; 24];
        let dx = 0.5 * (p[b][0] - p[a][0]);
        let dy = 0.5 * (p[b][1] - p[a][1]);
        r[idx(a, 2)] -= 0.5;
        r[idx(b, 2)] += 0.5;
        for n in [a, b] {
            r[idx(n, 4)] += 0.5 * dx; // beta_x = ry
            r[idx(n, 3)] -= 0.5 * dy; // beta_y = -rx
        }
        r
    };
    let (ga, gc, gb, gd) = (tie(0, 1), tie(3, 2), tie(0, 3), tie(1, 2));
    for &(xi, eta) in &gauss {
        let (_, dxi, deta) = shape_derivs(xi, eta);
        let j = jacobian(p, &dxi, &deta);
        let det = j.determinant();
        if det <= 0.0 {
            return Err("the element is inverted or too distorted (non-positive Jacobian)".into());
        }
        area += det;
        let jinv = j.try_inverse().ok_or("singular Jacobian")?;
        let mut b = SMatrix::<f64, 6, 24>::zeros();
        for n in 0..4 {
            let d = jinv * nalgebra::Vector2::new(dxi[n], deta[n]);
            b[(0, idx(n, 0))] = d.x;
            b[(1, idx(n, 1))] = d.y;
            b[(2, idx(n, 0))] = d.y;
            b[(2, idx(n, 1))] = d.x;
            if lam.bending {
                // k_x = d(ry)/dx, k_y = -d(rx)/dy, k_xy = d(ry)/dy - d(rx)/dx
                b[(3, idx(n, 4))] = d.x;
                b[(4, idx(n, 3))] = -d.y;
                b[(5, idx(n, 4))] = d.y;
                b[(5, idx(n, 3))] = -d.x;
            }
        }
        let mut bi = SMatrix::<f64, 6, 4>::zeros();
        for (m, dn) in [
            nalgebra::Vector2::new(-2.0 * xi, 0.0),
            nalgebra::Vector2::new(0.0, -2.0 * eta),
        ]
        .iter()
        .enumerate()
        {
            let d = j0inv * dn * (det0 / det);
            bi[(0, m)] = d.x; // u mode m
            bi[(2, m)] += d.y;
            bi[(1, 2 + m)] = d.y; // v mode m
            bi[(2, 2 + m)] += d.x;
        }
        kuu += b.transpose() * c6 * b * det;
        kua += b.transpose() * c6 * bi * det;
        kaa += bi.transpose() * c6 * bi * det;
        if lam.bending {
            // MITC4 interpolates the tying strains (gamma_xi along eta, gamma_eta along xi);
            // the Cartesian strains are J^-1 of them. Their Mindlin weight, integrated:
            let mut n = SMatrix::<f64, 2, 4>::zeros();
            n[(0, 0)] = 0.5 * (1.0 - eta);
            n[(0, 1)] = 0.5 * (1.0 + eta);
            n[(1, 2)] = 0.5 * (1.0 - xi);
            n[(1, 3)] = 0.5 * (1.0 + xi);
            let bn = jinv * n;
            w_mindlin += bn.transpose() * ds * bn * det;
        }
    }
    if lam.bending {
        let t = SMatrix::<f64, 4, 24>::from_fn(|r, c| [ga, gc, gb, gd][r][c]);
        let w = residual_bending_flexibility(&j0, area, &lam.d, &w_mindlin)?;
        kuu += t.transpose() * w * t;
    }
    let kaa_inv = kaa.try_inverse().ok_or("singular incompatible modes")?;
    let kc = kuu - kua * kaa_inv * kua.transpose();
    for a in 0..24 {
        for b in 0..24 {
            k[(a, b)] += kc[(a, b)];
        }
    }
    // ---- drilling penalty: rz_i - omega(centre), omega = (dv/dx - du/dy) / 2 ----
    let mut omega = [0.0; 24];
    for n in 0..4 {
        let d = j0inv * nalgebra::Vector2::new(d0xi[n], d0eta[n]);
        omega[idx(n, 1)] += 0.5 * d.x;
        omega[idx(n, 0)] -= 0.5 * d.y;
    }
    // The in-plane shear stiffness A66 = G t for an isotropic shell.
    super::add_drilling_penalty(&mut k, &omega, s.drill * lam.a[(2, 2)] * area);
    super::add_drilling_tie(&mut k, &omega, super::DRILLING_TIE * lam.a[(2, 2)] * area);
    Ok(k)
}

/// MacNeal's blending of the residual bending flexibility between the two tying strains of
/// one direction (MacNeal 1978): the antisymmetric pair takes this fraction of it for a square
/// element, more for one short in that direction. The value is not in any text we can read;
/// 0.034 is what a public re-implementation of the QUAD4 (pycafe's CQUAD4F) calibrated
/// against MSC Nastran plate results. The wingbox deck's peak error moves 0.80% -> 0.56% of
/// the peak from its other value, 0.0227, and is 8.4% without the flexibility at all
/// (measured before the drilling tie, which makes it 0.76%).
pub const RBF_EPSILON: f64 = 0.034;

/// The transverse shear weight W over the four tying strains (gamma_xi on the edges eta = -1,
/// +1; gamma_eta on xi = -1, +1), the element's shear energy being 1/2 g^T W g.
///
/// NASTRAN's QUAD4 adds to the shear flexibility "to account for a deficiency in the bending
/// strain energy" (R. H. MacNeal, "A simple quadrilateral shell element", Computers &
/// Structures 8, 1978): bilinear rotations give a curvature constant along the element, so a
/// bending moment varying along it (a shear force) is missed. A beam strip of length L with
/// the flexibility L^2 / (12 D) added to its shear flexibility is the exact cubic beam for
/// nodal loads; here it goes in series with the Mindlin shear, flexibilities adding:
/// W = (W_mindlin^-1 + Z_rbf)^-1. Per direction of length L (between the edge midpoints)
/// and bending stiffness D_L, the pair's mean strain takes Z = L^4 / (24 A D_L) and the
/// difference a fraction 3 eps / (eps + (1 - eps) (L / L_other)^2) of it (MacNeal samples at
/// eta = +-1/sqrt(3), we tie at +-1: a factor 3 on the difference's flexibility).
///
/// A constant curvature leaves the tying strains zero, so the patch tests are untouched;
/// the added flexibility falls as L^2, so the element still converges.
fn residual_bending_flexibility(
    j0: &Matrix2<f64>,
    area: f64,
    d: &Matrix3<f64>,
    w_mindlin: &SMatrix<f64, 4, 4>,
) -> Result<SMatrix<f64, 4, 4>, String> {
    let singular = || "singular transverse shear".to_string();
    let mut z = w_mindlin.try_inverse().ok_or_else(singular)?;
    // The element's lengths along xi and eta: twice the centre's covariant base vectors.
    let g = [j0.row(0).transpose(), j0.row(1).transpose()];
    let len = [2.0 * g[0].norm(), 2.0 * g[1].norm()];
    for dir in 0..2 {
        let u = g[dir] / g[dir].norm();
        // Curvature k along u alone: (k_x, k_y, k_xy) = (u_x^2, u_y^2, 2 u_x u_y) k.
        let v = Vector3::new(u.x * u.x, u.y * u.y, 2.0 * u.x * u.y);
        let d_l = v.dot(&(d * v));
        if d_l <= 0.0 {
            return Err("the section has no bending stiffness along the element".into());
        }
        let zb = len[dir].powi(4) / (24.0 * area * d_l);
        let r2 = (len[dir] / len[1 - dir]).powi(2);
        let anti = 3.0 * RBF_EPSILON / (RBF_EPSILON + (1.0 - RBF_EPSILON) * r2);
        // Mean mode (1, 1) / sqrt 2 takes zb, difference (1, -1) / sqrt 2 takes anti zb.
        let (a, b) = (2 * dir, 2 * dir + 1);
        let (same, cross) = (0.5 * zb * (1.0 + anti), 0.5 * zb * (1.0 - anti));
        z[(a, a)] += same;
        z[(b, b)] += same;
        z[(a, b)] += cross;
        z[(b, a)] += cross;
    }
    z.try_inverse().ok_or_else(singular)
}

/// A CQUAD4's stiffness at its grids (basic).
pub fn quad_stiffness(
    grids: [usize; 4],
    x: &[Vector3<f64>; 4],
    s: &ShellSection,
) -> Result<ElementMatrix, String> {
    let (r, _, p, h) = quad_frame(x).ok_or("the element is degenerate (corners collinear)")?;
    let kl = quad_local_stiffness(&p, s)?;
    // Corner n moves the element-plane point at offset d_n = (zoffs - h_n) e3 rigidly.
    let t = super::to_element_plane(&r, &h.map(|hn| s.zoffs - hn));
    let k = t.transpose() * kl * &t;
    Ok(ElementMatrix {
        grids: grids.to_vec(),
        k,
    })
}

/// The angle from the element's e1 axis to the material x axis: THETA from the G1-G2 side,
/// or MCID's x axis projected on the element plane.
fn material_angle(
    deck: &Deck,
    orientation: ShellOrientation,
    r: &Matrix3<f64>,
    x: &[Vector3<f64>],
) -> Result<f64, String> {
    let e1 = r.row(0).transpose();
    let e2 = r.row(1).transpose();
    let e3 = r.row(2).transpose();
    let dir = match orientation {
        ShellOrientation::Theta(theta) => {
            let side = x[1] - x[0];
            let side = (side - e3 * side.dot(&e3)).normalize();
            let (c, s) = (theta.to_radians().cos(), theta.to_radians().sin());
            side * c + e3.cross(&side) * s
        }
        ShellOrientation::Mcid(cid) => {
            let f = deck
                .frames
                .get(cid)
                .ok_or(format!("MCID {cid} is not resolved"))?;
            let centre = x.iter().sum::<Vector3<f64>>() / x.len() as f64;
            let mx = f.axes_at(&centre).column(0).into_owned();
            let p = mx - e3 * mx.dot(&e3);
            if p.norm() < 1e-8 {
                return Err(format!("MCID {cid}'s x axis is normal to the element"));
            }
            p.normalize()
        }
    };
    Ok(dir.dot(&e2).atan2(dir.dot(&e1)))
}

/// The section of property `pid` (PSHELL or PCOMP), in its material axes, and whether it is
/// isotropic (then the material angle does not matter).
fn section_of(
    deck: &Deck,
    pid: u32,
    eid: u32,
    card: &'static str,
) -> Result<(Laminate, bool), FemError> {
    if let Some(i) = deck.pshell.find(pid, |p| p.pid) {
        let p = &deck.pshell.items[i];
        let iso = [p.mid1, p.mid2.filter(|&m| m > 0).map(|m| m as u32), p.mid3]
            .into_iter()
            .flatten()
            .all(|m| deck.mat1.find(m, |x| x.mid).is_some());
        return Ok((laminate::pshell(deck, p)?, iso));
    }
    if let Some(i) = deck.pcomp.find(pid, |p| p.pid) {
        return Ok((laminate::pcomp(deck, &deck.pcomp.items[i])?, false));
    }
    Err(FemError::card(
        card,
        eid,
        format!("property {pid} is not a PSHELL or PCOMP in the deck"),
    ))
}

/// The section of one shell element in its element axes (the material angle applied).
#[allow(clippy::too_many_arguments)] // one element's card fields and geometry, used once
fn element_section(
    deck: &Deck,
    pid: u32,
    eid: u32,
    card: &'static str,
    orientation: ShellOrientation,
    r: &Matrix3<f64>,
    x: &[Vector3<f64>],
    zoffs: f64,
    k6rot: f64,
) -> Result<ShellSection, FemError> {
    let (lam, iso) = section_of(deck, pid, eid, card)?;
    let lam = if iso {
        lam
    } else {
        let phi =
            material_angle(deck, orientation, r, x).map_err(|m| FemError::card(card, eid, m))?;
        lam.rotated(phi)
    };
    Ok(ShellSection {
        lam,
        drill: 1e-6 * k6rot,
        zoffs,
    })
}

/// Every CQUAD4 and CTRIA3 of the deck.
pub fn shell_matrices(deck: &Deck) -> Result<Vec<ElementMatrix>, FemError> {
    use rayon::prelude::*;
    let k6rot = deck.param("K6ROT").and_then(|p| p.real()).unwrap_or(100.0);
    let grids = |nodes: &[u32], card: &'static str, eid: u32| -> Result<Vec<usize>, FemError> {
        nodes
            .iter()
            .map(|&n| crate::fem::grid_of(deck, n, card, eid))
            .collect()
    };
    let mut out: Vec<ElementMatrix> = deck
        .cquad4
        .items
        .par_iter()
        .map(|e| {
            if e.corners.is_some() {
                return Err(FemError::card(
                    "CQUAD4",
                    e.eid,
                    "corner thicknesses are not supported yet",
                ));
            }
            let g = grids(&e.nodes, "CQUAD4", e.eid)?;
            let g = [g[0], g[1], g[2], g[3]];
            let x = g.map(|k| deck.frames.grid_basic[k]);
            let (r, ..) = quad_frame(&x)
                .ok_or_else(|| FemError::card("CQUAD4", e.eid, "the element is degenerate"))?;
            let s = element_section(
                deck,
                e.pid,
                e.eid,
                "CQUAD4",
                e.orientation,
                &r,
                &x,
                e.zoffs,
                k6rot,
            )?;
            quad_stiffness(g, &x, &s).map_err(|m| FemError::card("CQUAD4", e.eid, m))
        })
        .collect::<Result<_, _>>()?;
    let trias: Vec<ElementMatrix> = deck
        .ctria3
        .items
        .par_iter()
        .map(|e| {
            if e.corners.is_some() {
                return Err(FemError::card(
                    "CTRIA3",
                    e.eid,
                    "corner thicknesses are not supported yet",
                ));
            }
            let g = grids(&e.nodes, "CTRIA3", e.eid)?;
            let g = [g[0], g[1], g[2]];
            let x = g.map(|k| deck.frames.grid_basic[k]);
            let (r, _) = super::tria::tria_frame(&x)
                .ok_or_else(|| FemError::card("CTRIA3", e.eid, "the element is degenerate"))?;
            let s = element_section(
                deck,
                e.pid,
                e.eid,
                "CTRIA3",
                e.orientation,
                &r,
                &x,
                e.zoffs,
                k6rot,
            )?;
            super::tria::tria_stiffness(g, &x, &s).map_err(|m| FemError::card("CTRIA3", e.eid, m))
        })
        .collect::<Result<_, _>>()?;
    out.extend(trias);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section() -> ShellSection {
        ShellSection::isotropic(
            1.0e6,
            0.25,
            0.1,
            1.0,
            1.0e6 / 2.5 * 0.1 * 5.0 / 6.0,
            true,
            1e-4,
            0.0,
        )
    }

    fn zero_modes(k: &DMatrix<f64>) -> usize {
        let eig = k.clone().symmetric_eigen();
        let max = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
        eig.eigenvalues
            .iter()
            .filter(|v| v.abs() < 1e-9 * max)
            .count()
    }

    #[test]
    fn six_zero_energy_modes_flat_distorted_and_warped() {
        let s = section();
        let flat = [
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(2.0, 0.2, 0.0),
            Vector3::new(2.4, 1.5, 0.0),
            Vector3::new(-0.3, 1.1, 0.0),
        ];
        let warped = [
            Vector3::new(0.0, 0.0, 0.05),
            Vector3::new(2.0, 0.2, -0.05),
            Vector3::new(2.4, 1.5, 0.05),
            Vector3::new(-0.3, 1.1, -0.05),
        ];
        let tilted: [Vector3<f64>; 4] =
            warped.map(|v| nalgebra::Rotation3::from_euler_angles(0.3, -0.7, 1.1) * v);
        for x in [flat, warped, tilted] {
            let e = quad_stiffness([0, 1, 2, 3], &x, &s).unwrap();
            assert!((&e.k - e.k.transpose()).norm() < 1e-9 * e.k.norm());
            assert_eq!(zero_modes(&e.k), 6, "{x:?}");
        }
    }

    /// Patch test (MacNeal & Harder 1985, the irregular five-element patch): a linear
    /// membrane field imposed on the boundary is reproduced exactly inside.
    #[test]
    fn membrane_and_bending_patch_tests() {
        let pts = [
            [0.0, 0.0],
            [0.24, 0.0],
            [0.24, 0.12],
            [0.0, 0.12],
            [0.04, 0.02],
            [0.18, 0.03],
            [0.16, 0.08],
            [0.08, 0.08],
        ];
        let quads = [
            [0, 1, 5, 4],
            [1, 2, 6, 5],
            [2, 3, 7, 6],
            [3, 0, 4, 7],
            [4, 5, 6, 7],
        ];
        let s = ShellSection::isotropic(
            1.0e6,
            0.25,
            0.001,
            1.0,
            1e6 / 2.5 * 0.001 * 5.0 / 6.0,
            true,
            1e-4,
            0.0,
        );
        let n = 6 * pts.len();
        let mut k = DMatrix::zeros(n, n);
        for q in &quads {
            let x = q.map(|i| Vector3::new(pts[i][0], pts[i][1], 0.0));
            let e = quad_stiffness(*q, &x, &s).unwrap();
            for (a, &ga) in q.iter().enumerate() {
                for (b, &gb) in q.iter().enumerate() {
                    for i in 0..6 {
                        for j in 0..6 {
                            k[(6 * ga + i, 6 * gb + j)] += e.k[(6 * a + i, 6 * b + j)];
                        }
                    }
                }
            }
        }
        // Membrane: u = 1e-3 (x + y/2), v = 1e-3 (y + x/2); drilling rotation = the field's.
        // Bending: w = 1e-3 (x^2 + x y + y^2) / 2, rx = dw/dy, ry = -dw/dx (Kirchhoff: the
        // constant-curvature plate patch test).
        let exact = |x: f64, y: f64| -> [f64; 6] {
            let u = 1e-3 * (x + y / 2.0);
            let v = 1e-3 * (y + x / 2.0);
            let w = 1e-3 * (x * x + x * y + y * y) / 2.0;
            let rx = 1e-3 * (x / 2.0 + y);
            let ry = -1e-3 * (x + y / 2.0);
            [u, v, w, rx, ry, 0.0]
        };
        let boundary = [0usize, 1, 2, 3];
        let mut fixed = vec![false; n];
        let mut u = vec![0.0; n];
        for &b in &boundary {
            let e = exact(pts[b][0], pts[b][1]);
            for c in 0..6 {
                fixed[6 * b + c] = true;
                u[6 * b + c] = e[c];
            }
        }
        let free: Vec<usize> = (0..n).filter(|&i| !fixed[i]).collect();
        let kff = k.select_rows(&free).select_columns(&free);
        let mut rhs = nalgebra::DVector::zeros(free.len());
        for (a, &i) in free.iter().enumerate() {
            rhs[a] = -(0..n)
                .filter(|&j| fixed[j])
                .map(|j| k[(i, j)] * u[j])
                .sum::<f64>();
        }
        let sol = kff.lu().solve(&rhs).unwrap();
        for (a, &i) in free.iter().enumerate() {
            u[i] = sol[a];
        }
        for node in 4..8 {
            let e = exact(pts[node][0], pts[node][1]);
            for c in 0..5 {
                let got = u[6 * node + c];
                // Round-off: the field's scale is 1e-4; measured errors are below 1e-11 of it.
                assert!(
                    (got - e[c]).abs() < 1e-10 * 1e-4,
                    "node {node} comp {c}: {got} vs {}",
                    e[c]
                );
            }
        }
    }
}
