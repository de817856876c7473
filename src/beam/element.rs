//! A straight beam element with the full coupled 4x4 section stiffness over (extension,
//! torsion, out-of-plane bending, in-plane bending) and, optionally, transverse shear
//! stiffness (Timoshenko). Two forms:
//! - [`beam_stiffness`]: Euler-Bernoulli kinematics, linear extension and twist, cubic
//!   Hermite bending, K_e = integral of B^T K B (3-point Gauss);
//! - [`flexibility_stiffness`]: the exact stiffness of a uniform element under end loads,
//!   from the complementary energy: the flexibility of end b over end a held,
//!   F = integral of Phi^T S Phi dx (S the section compliance, Phi the end loads' section
//!   forces), then K_e = G^T F^-1 G with G the rigid-body map of the end motions. With
//!   shear it is the Timoshenko element; without, it equals the Hermite element for an
//!   uncoupled section and is exact where the coupled one is not. A section may instead be
//!   a whole 6x6 over (extension, twist rate, k2, k3, g2, g3), shear couplings included, as
//!   the reduction measures it from an element's flexibility (docs/method.md, "The whole
//!   section").
//!
//! A section's shear centre may lie off the element's axis (the axis is where the user put
//! it, not where the structure's shear centre is): a transverse force through the axis then
//! twists the section by the torque it makes about the shear centre, T_sc = T - y_s V3 + z_s V2
//! (docs/method.md, "Shear centre"), which enters the compliance in T's place.
//!
//! Curvatures are the rates of the rotations about the local axes, as the reduction measures
//! them: k2 = d(phi2)/dx with phi2 = -w', k3 = d(phi3)/dx with phi3 = v'; shear strains
//! g2 = v' - phi3, g3 = w' + phi2.

use nalgebra::{DMatrix, Matrix3, Matrix4, Matrix6, SMatrix};

use fem2beam_converters::beam_model::Element;

/// What an element's section carries: the coupled 4x4 over (extension, torsion, out-of-plane
/// bending, in-plane bending) about the axis, the transverse shear stiffness (GA along e2,
/// GA along e3; none for shear-rigid) and where the shear centre lies off the axis (along e2,
/// e3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    pub k: Matrix4<f64>,
    pub shear: Option<[f64; 2]>,
    pub shear_centre: [f64; 2],
    /// The whole section compliance over (N, T, M2, M3, V2, V3), where the beam model
    /// carries a 6x6 section (`stiffness_6x6`): it is then the section, and `k`, `shear` and
    /// `shear_centre` only summarise it.
    pub whole: Option<Matrix6<f64>>,
    /// The element's measured flexibility, where the beam model carries one no uniform
    /// section has (`flexibility_6x6`): the element's stiffness is then taken from it, and
    /// the section above gives only the shape its own inertia moves with.
    pub flexibility: Option<Matrix6<f64>>,
}

impl Section {
    /// A section with its shear centre on the axis.
    pub fn new(k: Matrix4<f64>, shear: Option<[f64; 2]>) -> Self {
        Section {
            k,
            shear,
            shear_centre: [0.0; 2],
            whole: None,
            flexibility: None,
        }
    }

    /// The section of a beam-model element.
    pub fn of(e: &Element) -> Self {
        Section {
            k: Matrix4::from_fn(|i, j| e.stiffness[i][j]),
            shear: e.shear,
            shear_centre: e.shear_centre.unwrap_or([0.0; 2]),
            whole: e
                .stiffness_6x6
                .and_then(|k| Matrix6::from_fn(|i, j| k[i][j]).try_inverse()),
            flexibility: e.flexibility_6x6.map(|f| Matrix6::from_fn(|i, j| f[i][j])),
        }
    }

    /// The map from section forces about the axis (N, T, M2, M3, V2, V3) to the loads the
    /// 4x4 takes (N, T_sc, M2, M3): the torque about the shear centre, T - y_s V3 + z_s V2.
    pub fn torque_about_shear_centre(&self) -> SMatrix<f64, 4, 6> {
        let [ys, zs] = self.shear_centre;
        let mut a = SMatrix::<f64, 4, 6>::zeros();
        for i in 0..4 {
            a[(i, i)] = 1.0;
        }
        a[(1, 4)] = zs;
        a[(1, 5)] = -ys;
        a
    }

    /// The section compliance over (N, T, M2, M3, V2, V3): the whole one where the section
    /// carries it, else A^T K^-1 A with A [`Self::torque_about_shear_centre`], plus 1/GA on
    /// the shear forces. None when K is singular or a shear stiffness is not positive.
    pub fn compliance(&self) -> Option<Matrix6<f64>> {
        if let Some(s) = self.whole {
            return Some(s);
        }
        let a = self.torque_about_shear_centre();
        let mut s = a.transpose() * self.k.try_inverse()? * a;
        if let Some([ga2, ga3]) = self.shear {
            if ga2 <= 0.0 || ga3 <= 0.0 {
                return None;
            }
            s[(4, 4)] += 1.0 / ga2;
            s[(5, 5)] += 1.0 / ga3;
        }
        Some(s)
    }
}

/// The element stiffness over (u, v, w, phi1, phi2, phi3) at both ends, in basic, for
/// section stiffness `k`, length `l` and local axes `frame` (rows e1, e2, e3 in basic).
pub fn beam_stiffness(k: &Matrix4<f64>, l: f64, frame: &Matrix3<f64>) -> DMatrix<f64> {
    let mut ke = SMatrix::<f64, 12, 12>::zeros();
    let gauss = [
        (0.5 - 0.5 * (0.6f64).sqrt(), 5.0 / 18.0),
        (0.5, 8.0 / 18.0),
        (0.5 + 0.5 * (0.6f64).sqrt(), 5.0 / 18.0),
    ];
    for (s, w) in gauss {
        // Second derivatives of the Hermite functions in x (the slopes' functions carry L).
        let h1 = (-6.0 + 12.0 * s) / (l * l);
        let h2 = (-4.0 + 6.0 * s) / l;
        let h3 = (6.0 - 12.0 * s) / (l * l);
        let h4 = (-2.0 + 6.0 * s) / l;
        let mut b = SMatrix::<f64, 4, 12>::zeros();
        b[(0, 0)] = -1.0 / l; // extension: (u_b - u_a) / L
        b[(0, 6)] = 1.0 / l;
        b[(1, 3)] = -1.0 / l; // twist rate
        b[(1, 9)] = 1.0 / l;
        // k2 = -w'' with w' = -phi2 at the ends.
        b[(2, 2)] = -h1;
        b[(2, 4)] = h2;
        b[(2, 8)] = -h3;
        b[(2, 10)] = h4;
        // k3 = v'' with v' = phi3 at the ends.
        b[(3, 1)] = h1;
        b[(3, 5)] = h2;
        b[(3, 7)] = h3;
        b[(3, 11)] = h4;
        ke += b.transpose() * k * b * (w * l);
    }
    to_basic(&ke, frame)
}

/// The exact stiffness of a uniform element of `section` (or of the measured flexibility
/// it carries, [`Section::flexibility`]); basic components.
pub fn flexibility_stiffness(
    section: &Section,
    l: f64,
    frame: &Matrix3<f64>,
) -> Option<DMatrix<f64>> {
    Some(to_basic(&local_flexibility_stiffness(section, l)?, frame))
}

/// [`flexibility_stiffness`] in the element's own frame.
pub fn local_flexibility_stiffness(section: &Section, l: f64) -> Option<SMatrix<f64, 12, 12>> {
    let f = match section.flexibility {
        Some(f) => f,
        None => element_flexibility(&section.compliance()?, l),
    };
    let kf = f.try_inverse()?;
    let g = relative_motion(l);
    let ke = g.transpose() * kf * g;
    Some((ke + ke.transpose()) * 0.5)
}

/// End b's motion relative to end a's rigid motion, from both ends' (u, theta) in the
/// element's frame: u_b - u_a - theta_a x (L e1), and theta_b - theta_a;
/// theta x e1 = (0, theta3, -theta2).
pub fn relative_motion(l: f64) -> SMatrix<f64, 6, 12> {
    let mut g = SMatrix::<f64, 6, 12>::zeros();
    for i in 0..6 {
        g[(i, i)] = -1.0;
        g[(i, 6 + i)] = 1.0;
    }
    g[(1, 5)] = -l;
    g[(2, 4)] = l;
    g
}

/// The flexibility of a uniform element of length `l` and section compliance `s` (over N,
/// T, M2, M3, V2, V3): end b's motion relative to end a's rigid motion, in the element's
/// frame, under end loads (F1, F2, F3, M1, M2, M3) at b. F = integral of Phi^T S Phi dx
/// (3-point Gauss, exact for the quadratic integrand).
pub fn element_flexibility(s: &Matrix6<f64>, l: f64) -> Matrix6<f64> {
    flexibility_to(s, l, l)
}

/// The motion at `x` relative to end a's rigid motion under end loads at b (a held): the
/// unit-load integral over [0, x] of Phi_x^T S Phi_l, Phi_y the section forces from end
/// loads at y (3-point Gauss, exact for its quadratic integrand). At x = l it is the
/// element's flexibility.
pub fn flexibility_to(s: &Matrix6<f64>, l: f64, x: f64) -> Matrix6<f64> {
    let mut f = Matrix6::zeros();
    let r = (0.6f64).sqrt();
    for (xi, w) in [(-r, 5.0 / 9.0), (0.0, 8.0 / 9.0), (r, 5.0 / 9.0)] {
        let at = 0.5 * x * (1.0 + xi);
        f += forces_from_loads_at(x, at).transpose()
            * s
            * forces_from_loads_at(l, at)
            * (0.5 * x * w);
    }
    f
}

/// Section forces (N, T, M2, M3, V2, V3) at `x` (not beyond `to`) from end loads
/// (F1, F2, F3, M1, M2, M3) at `to` on the axis: the force itself and
/// M = M_to + (to - x) e1 x F, e1 x F = (0, -F3, F2).
fn forces_from_loads_at(to: f64, x: f64) -> SMatrix<f64, 6, 6> {
    let mut p = SMatrix::<f64, 6, 6>::zeros();
    p[(0, 0)] = 1.0; // N = F1
    p[(1, 3)] = 1.0; // T = M1
    p[(2, 4)] = 1.0; // M2 = M2_to - (to - x) F3
    p[(2, 2)] = -(to - x);
    p[(3, 5)] = 1.0; // M3 = M3_to + (to - x) F2
    p[(3, 1)] = to - x;
    p[(4, 1)] = 1.0; // V2 = F2
    p[(5, 2)] = 1.0; // V3 = F3
    p
}

/// A local 12x12 turned into basic components by the local axes `frame` (rows e1, e2, e3).
fn to_basic(ke: &SMatrix<f64, 12, 12>, frame: &Matrix3<f64>) -> DMatrix<f64> {
    let mut t = DMatrix::zeros(12, 12);
    for blk in 0..4 {
        t.view_mut((3 * blk, 3 * blk), (3, 3)).copy_from(frame);
    }
    let kd = DMatrix::from_fn(12, 12, |i, j| ke[(i, j)]);
    t.transpose() * kd * t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A section given whole, as its own 4x4's compliance, is the same element: the whole
    /// route and the 4x4 route meet where the section is a 4x4 one.
    #[test]
    fn a_section_given_whole_is_the_same_element() {
        let mut k = Matrix4::from_diagonal(&nalgebra::Vector4::new(5e6, 2e3, 3e3, 8e4));
        k[(1, 2)] = 400.0;
        k[(2, 1)] = 400.0;
        let four = Section {
            k,
            shear: Some([2e5, 9e4]),
            shear_centre: [0.05, -0.02],
            whole: None,
            flexibility: None,
        };
        let whole = Section {
            whole: four.compliance(),
            ..four
        };
        let frame = *nalgebra::Rotation3::from_euler_angles(0.1, 0.4, -0.7).matrix();
        let (a, b) = (
            flexibility_stiffness(&four, 0.7, &frame).unwrap(),
            flexibility_stiffness(&whole, 0.7, &frame).unwrap(),
        );
        assert!((&a - &b).amax() <= 1e-12 * a.amax(), "{}", (&a - &b).amax());
    }

    #[test]
    fn a_cantilever_bends_and_twists_as_beam_theory_says() {
        // One element, clamped at A: tip force P along e3 gives w = P L^3 / 3 EI2 and
        // phi2 = -P L^2 / 2 EI2; along e2, v = P L^3 / 3 EI3; a torque T gives phi1 = T L / GJ.
        let (ea, gj, ei2, ei3, l) = (1e6, 2e3, 3e3, 5e3, 2.0);
        let k = Matrix4::from_diagonal(&nalgebra::Vector4::new(ea, gj, ei2, ei3));
        let ke = beam_stiffness(&k, l, &Matrix3::identity());
        let free: Vec<usize> = (6..12).collect();
        let flex = ke
            .select_rows(&free)
            .select_columns(&free)
            .try_inverse()
            .unwrap();
        let near = |a: f64, b: f64| (a - b).abs() < 1e-9 * b.abs();
        assert!(near(flex[(2, 2)], l.powi(3) / (3.0 * ei2)));
        assert!(near(flex[(4, 2)], -l * l / (2.0 * ei2)));
        assert!(near(flex[(1, 1)], l.powi(3) / (3.0 * ei3)));
        assert!(near(flex[(5, 1)], l * l / (2.0 * ei3)));
        assert!(near(flex[(3, 3)], l / gj));
        assert!(near(flex[(0, 0)], l / ea));
    }

    #[test]
    fn the_flexibility_element_is_hermite_without_shear_and_timoshenko_with() {
        let (ea, gj, ei2, ei3, l) = (1e6, 2e3, 3e3, 5e3, 2.0);
        let k = Matrix4::from_diagonal(&nalgebra::Vector4::new(ea, gj, ei2, ei3));
        let frame = Matrix3::identity();
        let h = beam_stiffness(&k, l, &frame);
        let f = flexibility_stiffness(&Section::new(k, None), l, &frame).unwrap();
        assert!((&h - &f).norm() < 1e-9 * h.norm());
        // Timoshenko cantilever: w = P L^3 / 3 EI + P L / GA; the slope is unchanged.
        let (ga2, ga3) = (7e3, 4e3);
        let t = flexibility_stiffness(&Section::new(k, Some([ga2, ga3])), l, &frame).unwrap();
        let free: Vec<usize> = (6..12).collect();
        let flex = t
            .select_rows(&free)
            .select_columns(&free)
            .try_inverse()
            .unwrap();
        let near = |a: f64, b: f64| (a - b).abs() < 1e-9 * b.abs();
        assert!(near(flex[(2, 2)], l.powi(3) / (3.0 * ei2) + l / ga3));
        assert!(near(flex[(1, 1)], l.powi(3) / (3.0 * ei3) + l / ga2));
        assert!(near(flex[(4, 2)], -l * l / (2.0 * ei2)));
        // Rigid-body motions strain nothing: six zero eigenvalues.
        let eig = t.symmetric_eigen();
        let top = eig.eigenvalues.amax();
        assert_eq!(
            eig.eigenvalues
                .iter()
                .filter(|v| v.abs() < 1e-9 * top)
                .count(),
            6
        );
    }

    #[test]
    fn a_force_off_the_shear_centre_twists_the_cantilever_by_its_torque() {
        // Shear centre at (ys, zs) off the axis; a tip force P along e3 through the axis makes
        // the torque -ys P about the shear centre: phi1 = -ys P L / GJ, and the axis, a
        // distance -ys from the shear centre along e2, rises by ys^2 P L / GJ beyond the
        // bending and shear w = P L^3 / 3 EI2 + P L / GA3. Along e2, the torque is zs P.
        let (ea, gj, ei2, ei3, l) = (1e6, 2e3, 3e3, 5e3, 2.0);
        let (ga2, ga3, ys, zs) = (7e3, 4e3, 0.3, -0.1);
        let k = Matrix4::from_diagonal(&nalgebra::Vector4::new(ea, gj, ei2, ei3));
        let section = Section {
            k,
            shear: Some([ga2, ga3]),
            shear_centre: [ys, zs],
            whole: None,
            flexibility: None,
        };
        let t = flexibility_stiffness(&section, l, &Matrix3::identity()).unwrap();
        let free: Vec<usize> = (6..12).collect();
        let flex = t
            .select_rows(&free)
            .select_columns(&free)
            .try_inverse()
            .unwrap();
        let near = |a: f64, b: f64| (a - b).abs() < 1e-9 * b.abs().max(1e-12);
        assert!(near(flex[(3, 2)], -ys * l / gj));
        assert!(near(
            flex[(2, 2)],
            l.powi(3) / (3.0 * ei2) + l / ga3 + ys * ys * l / gj
        ));
        assert!(near(flex[(3, 1)], zs * l / gj));
        assert!(near(
            flex[(1, 1)],
            l.powi(3) / (3.0 * ei3) + l / ga2 + zs * zs * l / gj
        ));
        // A pure torque twists it as if the shear centre were on the axis.
        assert!(near(flex[(3, 3)], l / gj));
    }
}
