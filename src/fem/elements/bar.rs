//! CBAR and CBEAM (constant or tapered): two-node beam with axial, torsion and two bending
//! planes, shear flexibility from K1/K2, rigid end offsets and pin flags, as the NASTRAN
//! QRG defines the element frame: x from end A to end B, v the orientation vector, z = x cross
//! v, y = z cross x; plane 1 (x-y) bends with I1, plane 2 (x-z) with I2.

use nalgebra::{DMatrix, Matrix3, Vector3};

use super::{to_local, ElementMatrix};
use crate::bdf::cards::Components;
use crate::numerics::skew;

/// Section constants of a bar.
#[derive(Clone, Debug)]
pub struct BarSection {
    pub e: f64,
    pub g: f64,
    pub a: f64,
    pub i1: f64,
    pub i2: f64,
    /// The product of inertia, integral of y z dA in element axes (PBAR/PBEAM I12).
    pub i12: f64,
    pub j: f64,
    /// Shear area factors; `None` for no shear flexibility (the QRG's blank K1, K2).
    pub k1: Option<f64>,
    pub k2: Option<f64>,
    /// A tapered beam's stations (x/XB, A, I1, I2, J, I12), increasing from 0 to 1, the
    /// constants linear between them; empty for a constant section (the fields above).
    pub taper: Vec<[f64; 6]>,
    /// The neutral axis (y, z) in element axes at ends A and B, measured from the element
    /// axis, which is the shear centre (PBEAM N1, N2; a PBEAML shape's centroid).
    pub neutral_axis: [[f64; 2]; 2],
}

/// Moves the axial force of a beam to its neutral axis: the section at an end turns
/// rigidly, so the axial displacement there is u_n = u - y_n rz + z_n ry (the element axis
/// being the shear centre). Only u moves: bending is of the section as a whole and
/// torsion and transverse shear act at the shear centre, so a transverse force through
/// the element axis twists nothing (Vlasov's thin-walled beam with warping left out).
pub fn offset_neutral_axis(k: &DMatrix<f64>, na: &[[f64; 2]; 2]) -> DMatrix<f64> {
    if na.iter().all(|e| e[0] == 0.0 && e[1] == 0.0) {
        return k.clone();
    }
    let mut t = DMatrix::identity(12, 12);
    for (end, [y, z]) in na.iter().enumerate() {
        let u = 6 * end;
        t[(u, u + 4)] = *z;
        t[(u, u + 5)] = -*y;
    }
    t.transpose() * k * &t
}

/// The element axes (rows: x, y, z in basic) from the end points and the orientation vector.
pub fn bar_axes(a: &Vector3<f64>, b: &Vector3<f64>, v: &Vector3<f64>) -> Option<Matrix3<f64>> {
    let x = (b - a).try_normalize(1e-300)?;
    let z = x.cross(v).try_normalize(1e-12 * v.norm())?;
    let y = z.cross(&x);
    Some(Matrix3::from_rows(&[
        x.transpose(),
        y.transpose(),
        z.transpose(),
    ]))
}

/// The 12x12 stiffness of a tapered beam in element axes, by the flexibility method: end B's
/// 6x6 flexibility as a cantilever from A, integrated over the length (8-point Gauss per
/// segment between stations) with the constants linear between stations,
///   u: int 1/EA, rx: int 1/GJ, v and w: int 1/(K A G), and bending int B C B^T,
/// where the section moments (m1, m2) = B^T P_B are those that E [I1 I12; I12 I2] makes of
/// the curvatures (v'', w''), so C = (E [I1 I12; I12 I2])^-1; m1 = (L-s) Fy + Mz and
/// m2 = (L-s) Fz - My (ry = -dw/dx). Inverted, and spread to both ends by statics:
/// P_A = -G P_B, G = [I 0; skew(L e_x) I], so K = [G Kbb G^T, -G Kbb; -Kbb G^T, Kbb].
/// With I12 = 0 and one segment it is the uniform element below.
fn tapered_stiffness(s: &BarSection, l: f64) -> DMatrix<f64> {
    use nalgebra::{Matrix6, SMatrix};
    // 8-point Gauss-Legendre on [-1, 1].
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let mut f = Matrix6::<f64>::zeros();
    for seg in s.taper.windows(2) {
        let (a, b) = (seg[0], seg[1]);
        let h = (b[0] - a[0]) * l;
        let points = X.iter().zip(&W).flat_map(|(&x, &w)| [(-x, w), (x, w)]);
        for (xg, wg) in points {
            let t = 0.5 * (xg + 1.0);
            let w = 0.5 * wg * h;
            let at = |k: usize| a[k] + t * (b[k] - a[k]);
            let (area, i1, i2, j, i12) = (at(1), at(2), at(3), at(4), at(5));
            let x = (a[0] + t * (b[0] - a[0])) * l;
            let arm = l - x;
            f[(0, 0)] += w / (s.e * area);
            f[(3, 3)] += w / (s.g * j);
            for (tr, kshear) in [(1, s.k1), (2, s.k2)] {
                if let Some(kf) = kshear.filter(|&k| k > 0.0 && s.g > 0.0) {
                    f[(tr, tr)] += w / (kf * area * s.g);
                }
            }
            let c = (nalgebra::Matrix2::new(i1, i12, i12, i2) * s.e)
                .try_inverse()
                .unwrap_or_else(nalgebra::Matrix2::zeros);
            let mut bm = SMatrix::<f64, 6, 2>::zeros();
            bm[(1, 0)] = arm;
            bm[(5, 0)] = 1.0;
            bm[(2, 1)] = arm;
            bm[(4, 1)] = -1.0;
            f += bm * c * bm.transpose() * w;
        }
    }
    let kbb = f.try_inverse().unwrap_or_else(Matrix6::zeros);
    let mut g = Matrix6::<f64>::identity();
    // M_A gets r x F_B with r = (L, 0, 0): (0, -L Fz, L Fy).
    g[(4, 2)] = -l;
    g[(5, 1)] = l;
    let mut k = SMatrix::<f64, 12, 12>::zeros();
    k.fixed_view_mut::<6, 6>(0, 0)
        .copy_from(&(g * kbb * g.transpose()));
    k.fixed_view_mut::<6, 6>(0, 6).copy_from(&(-g * kbb));
    k.fixed_view_mut::<6, 6>(6, 0)
        .copy_from(&(-kbb * g.transpose()));
    k.fixed_view_mut::<6, 6>(6, 6).copy_from(&kbb);
    DMatrix::from_fn(12, 12, |i, j| k[(i, j)])
}

/// The 12x12 stiffness in element axes (DOFs: u, v, w, rx, ry, rz at A, then at B).
pub fn local_stiffness(s: &BarSection, l: f64) -> DMatrix<f64> {
    if !s.taper.is_empty() {
        return tapered_stiffness(s, l);
    }
    if s.i12 != 0.0 {
        // The two bending planes couple: one constant segment by the flexibility method.
        let station = |x: f64| [x, s.a, s.i1, s.i2, s.j, s.i12];
        let constant = BarSection {
            taper: vec![station(0.0), station(1.0)],
            ..s.clone()
        };
        return tapered_stiffness(&constant, l);
    }
    let mut k = DMatrix::zeros(12, 12);
    let mut put = |i: usize, j: usize, v: f64| {
        k[(i, j)] += v;
        if i != j {
            k[(j, i)] += v;
        }
    };
    let ea = s.e * s.a / l;
    put(0, 0, ea);
    put(6, 6, ea);
    put(0, 6, -ea);
    let gj = s.g * s.j / l;
    put(3, 3, gj);
    put(9, 9, gj);
    put(3, 9, -gj);
    // Bending (Timoshenko with phi = 12 E I / (K A G L^2)); plane 1: v and rz, plane 2: w
    // and ry, whose rotation is -dw/dx, hence the sign flip of the coupling terms.
    let planes = [(1, 5, s.i1, s.k1, 1.0), (2, 4, s.i2, s.k2, -1.0)];
    for (t, r, i, kshear, sg) in planes {
        let phi = match kshear {
            Some(kf) if kf > 0.0 && s.g > 0.0 && s.a > 0.0 => {
                12.0 * s.e * i / (kf * s.a * s.g * l * l)
            }
            _ => 0.0,
        };
        let c = s.e * i / (l * l * l * (1.0 + phi));
        let (ta, ra, tb, rb) = (t, r, t + 6, r + 6);
        put(ta, ta, 12.0 * c);
        put(tb, tb, 12.0 * c);
        put(ta, tb, -12.0 * c);
        put(ta, ra, sg * 6.0 * l * c);
        put(ta, rb, sg * 6.0 * l * c);
        put(tb, ra, -sg * 6.0 * l * c);
        put(tb, rb, -sg * 6.0 * l * c);
        put(ra, ra, (4.0 + phi) * l * l * c);
        put(rb, rb, (4.0 + phi) * l * l * c);
        put(ra, rb, (2.0 - phi) * l * l * c);
    }
    k
}

/// Releases pinned components (PA at end A, PB at end B, element axes) by static
/// condensation: the released DOFs carry no force.
pub fn release_pins(k: &DMatrix<f64>, pa: Components, pb: Components) -> DMatrix<f64> {
    let released: Vec<usize> = pa
        .iter()
        .map(|c| (c - 1) as usize)
        .chain(pb.iter().map(|c| (c + 5) as usize))
        .collect();
    if released.is_empty() {
        return k.clone();
    }
    let kept: Vec<usize> = (0..12).filter(|i| !released.contains(i)).collect();
    let krr = k.select_rows(&kept).select_columns(&kept);
    let krc = k.select_rows(&kept).select_columns(&released);
    let kcc = k.select_rows(&released).select_columns(&released);
    let Some(kcc_inv) = kcc.clone().try_inverse() else {
        return k.clone();
    };
    let cond = krr - &krc * kcc_inv * krc.transpose();
    let mut out = DMatrix::zeros(12, 12);
    for (a, &i) in kept.iter().enumerate() {
        for (b, &j) in kept.iter().enumerate() {
            out[(i, j)] = cond[(a, b)];
        }
    }
    out
}

/// The bar's stiffness at its grids (basic): ends offset by `wa`, `wb` from grids at `xa`,
/// `xb`, orientation vector `v` (basic).
#[allow(clippy::too_many_arguments)]
pub fn bar_stiffness(
    grids: [usize; 2],
    xa: &Vector3<f64>,
    xb: &Vector3<f64>,
    wa: &Vector3<f64>,
    wb: &Vector3<f64>,
    v: &Vector3<f64>,
    s: &BarSection,
    pins: (Components, Components),
) -> Result<ElementMatrix, String> {
    let (ea, eb) = (xa + wa, xb + wb);
    let l = (eb - ea).norm();
    if l.is_nan() || l <= 0.0 {
        return Err("its ends coincide (zero length)".into());
    }
    let axes = bar_axes(&ea, &eb, v).ok_or("the orientation vector is parallel to the bar")?;
    let kl = offset_neutral_axis(&local_stiffness(s, l), &s.neutral_axis);
    let kl = release_pins(&kl, pins.0, pins.1);
    let t = to_local(&axes, 4);
    let mut k = t.transpose() * kl * &t;
    // Rigid offsets: u_end = u_grid + theta x w, i.e. [I, -skew(w)] per end.
    if *wa != Vector3::zeros() || *wb != Vector3::zeros() {
        let mut o = DMatrix::identity(12, 12);
        o.view_mut((0, 3), (3, 3)).copy_from(&(-skew(wa)));
        o.view_mut((6, 9), (3, 3)).copy_from(&(-skew(wb)));
        k = o.transpose() * k * o;
    }
    Ok(ElementMatrix {
        grids: grids.to_vec(),
        k,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section() -> BarSection {
        BarSection {
            e: 2.0e11,
            g: 8.0e10,
            a: 1e-2,
            i1: 2e-6,
            i2: 5e-6,
            i12: 0.0,
            j: 3e-6,
            k1: None,
            k2: None,
            taper: vec![],
            neutral_axis: [[0.0; 2]; 2],
        }
    }

    #[test]
    fn cantilever_tip_deflection_matches_beam_theory() {
        // Clamp end A, load end B: v = P L^3 / 3 E I1 (plane 1), w with I2, axial P L / E A.
        let s = section();
        let l = 2.0;
        let k = local_stiffness(&s, l);
        let free: Vec<usize> = (6..12).collect();
        let kff = k.select_rows(&free).select_columns(&free);
        let flex = kff.try_inverse().unwrap();
        assert!((flex[(1, 1)] - l.powi(3) / (3.0 * s.e * s.i1)).abs() < 1e-12 * flex[(1, 1)]);
        assert!((flex[(2, 2)] - l.powi(3) / (3.0 * s.e * s.i2)).abs() < 1e-12 * flex[(2, 2)]);
        assert!((flex[(0, 0)] - l / (s.e * s.a)).abs() < 1e-12 * flex[(0, 0)]);
        // A tip moment about z turns the tip by M L / E I1 and moves it by M L^2 / 2 E I1 in +y.
        assert!((flex[(5, 5)] - l / (s.e * s.i1)).abs() < 1e-12 * flex[(5, 5)]);
        assert!((flex[(1, 5)] - l * l / (2.0 * s.e * s.i1)).abs() < 1e-12 * flex[(5, 5)]);
        // About y: a positive moment lifts the tip by -M L^2 / 2 E I2 (w down).
        assert!((flex[(2, 4)] + l * l / (2.0 * s.e * s.i2)).abs() < 1e-12 * flex[(4, 4)]);
    }

    #[test]
    fn a_tapered_beam_of_constant_section_is_the_uniform_beam() {
        let mut s = section();
        s.k1 = Some(0.8);
        let uniform = local_stiffness(&s, 2.0);
        s.taper = vec![
            [0.0, s.a, s.i1, s.i2, s.j, 0.0],
            [0.4, s.a, s.i1, s.i2, s.j, 0.0],
            [1.0, s.a, s.i1, s.i2, s.j, 0.0],
        ];
        let tapered = local_stiffness(&s, 2.0);
        assert!((&tapered - &uniform).norm() < 1e-9 * uniform.norm());
    }

    #[test]
    fn a_tapered_cantilever_deflects_as_its_integral() {
        // I1 falling linearly to (1 - a) of its root value: the tip deflection under a tip
        // force is P L^3 / (E I0) int_0^1 (1 - u)^2 / (1 - a u) du, in closed form
        // [(2a - a^2)/2 + 2 (a - 1) a - (a - 1)^2 ln(1 - a)] / a^3 (-> 1/3 as a -> 0).
        let mut s = section();
        let (l, a) = (2.0, 0.5f64);
        s.taper = vec![
            [0.0, s.a, s.i1, s.i2, s.j, 0.0],
            [1.0, s.a, (1.0 - a) * s.i1, s.i2, s.j, 0.0],
        ];
        let k = local_stiffness(&s, l);
        let free: Vec<usize> = (6..12).collect();
        let flex = k
            .select_rows(&free)
            .select_columns(&free)
            .try_inverse()
            .unwrap();
        let integral = ((2.0 * a - a * a) / 2.0 + 2.0 * (a - 1.0) * a
            - (a - 1.0).powi(2) * (1.0 - a).ln())
            / a.powi(3);
        let want = l.powi(3) / (s.e * s.i1) * integral;
        assert!(
            (flex[(1, 1)] / want - 1.0).abs() < 1e-8,
            "{} {want}",
            flex[(1, 1)]
        );
        // Plane 2 is untapered: the uniform answer.
        assert!((flex[(2, 2)] - l.powi(3) / (3.0 * s.e * s.i2)).abs() < 1e-9 * flex[(2, 2)]);
        // Six rigid-body modes survive the statics that spread Kbb to both ends.
        let scale = k.norm();
        let e = k.symmetric_eigen();
        let zero = e
            .eigenvalues
            .iter()
            .filter(|v| v.abs() < 1e-6 * scale)
            .count();
        assert_eq!(zero, 6);
    }

    /// A section whose principal axes sit at phi from the element's: with I1 = P1 cos^2 +
    /// P2 sin^2, I2 = P1 sin^2 + P2 cos^2 and I12 = (P1 - P2) sin cos (the integral of
    /// y z dA over the section turned by phi), it is the same bar as the principal section
    /// with its orientation vector turned by phi. Checked with and without shear
    /// flexibility (equal K1 and K2: shear flexibility is isotropic in the section then).
    #[test]
    fn a_product_of_inertia_is_a_turned_section() {
        let (p1, p2, phi) = (8e-6f64, 2e-6f64, 0.6f64);
        let (c, sn) = (phi.cos(), phi.sin());
        for k in [None, Some(0.85)] {
            let principal = BarSection {
                i1: p1,
                i2: p2,
                k1: k,
                k2: k,
                ..section()
            };
            let coupled = BarSection {
                i1: p1 * c * c + p2 * sn * sn,
                i2: p1 * sn * sn + p2 * c * c,
                i12: (p1 - p2) * sn * c,
                ..principal.clone()
            };
            let (xa, xb) = (Vector3::zeros(), Vector3::new(1.5, 0.0, 0.0));
            let bar = |s: &BarSection, v: Vector3<f64>| {
                let z = Vector3::zeros();
                let none = (Components(0), Components(0));
                bar_stiffness([0, 1], &xa, &xb, &z, &z, &v, s, none)
                    .unwrap()
                    .k
            };
            let turned = bar(&principal, Vector3::new(0.0, c, sn));
            let k = bar(&coupled, Vector3::new(0.0, 1.0, 0.0));
            assert!((&k - &turned).norm() < 1e-9 * turned.norm(), "{k:?}");
            // Not the uncoupled section of the same I1 and I2.
            let uncoupled = bar(
                &BarSection {
                    i12: 0.0,
                    ..coupled.clone()
                },
                Vector3::y(),
            );
            assert!((&uncoupled - &turned).norm() > 1e-3 * turned.norm());
        }
    }

    #[test]
    fn six_rigid_body_modes_in_any_orientation() {
        let s = section();
        let xa = Vector3::new(0.3, -1.0, 2.0);
        let xb = Vector3::new(1.5, 0.7, 2.4);
        let e = bar_stiffness(
            [0, 1],
            &xa,
            &xb,
            &Vector3::new(0.0, 0.1, 0.0),
            &Vector3::zeros(),
            &Vector3::new(0.0, 0.0, 1.0),
            &s,
            (Components(0), Components(0)),
        )
        .unwrap();
        let eig = e.k.clone().symmetric_eigen();
        let zero = eig
            .eigenvalues
            .iter()
            .filter(|v| v.abs() < 1e-6 * e.k.norm())
            .count();
        assert_eq!(zero, 6);
        assert!((&e.k - e.k.transpose()).norm() < 1e-9 * e.k.norm());
    }

    #[test]
    fn a_pinned_end_carries_no_moment() {
        // Pin rz at B: a propped cantilever in plane 1 becomes a plain cantilever stiffness
        // 3 E I / L^3 at B.
        let s = section();
        let k = release_pins(
            &local_stiffness(&s, 1.0),
            Components(0),
            Components::parse("6", false).unwrap(),
        );
        assert!((k[(7, 7)] - 3.0 * s.e * s.i1).abs() < 1e-6 * k[(7, 7)]);
        assert_eq!(k[(11, 11)], 0.0);
    }
}
