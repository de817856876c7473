//! The whole section of an element (docs/method.md, "The whole section"): the 6x6 section
//! compliance over (N, T, M2, M3, V2, V3) of the uniform element whose flexibility is the one
//! the six tip cases measure between its two nodes. Where the 4x4 route takes its bending and
//! torsion from the four shear-free cases and its shear and shear centre from the two
//! transverse forces, this reads all six together, couplings included, so that the beam
//! carries the measured flexibility of every element: the tip loads' response is the
//! built-up model's by construction, and it does not depend on where the axis is put.

use nalgebra::{Matrix2, Matrix3, Matrix4, Matrix6, Vector3, Vector6};

use crate::beam::element::element_flexibility;
use crate::numerics::positive_definite_scaled;

/// A section measured whole.
#[derive(Clone, Copy, Debug)]
pub struct WholeSection {
    /// Over (N, T, M2, M3, V2, V3), symmetrised.
    pub compliance: Matrix6<f64>,
    /// |C - C^T| / |C| of the element flexibility as measured, before it was symmetrised
    /// (forces and moments scaled by the element's length to one unit).
    pub asymmetry: f64,
}

/// The shear compliance a direction the tip cases do not resolve is given, over the one its
/// couplings with twist and bending give it: rigid in effect, and finite so that the section
/// has a stiffness.
pub const RIGID_SHEAR: f64 = 1e-4;

/// A shear direction taken as rigid (see [`WholeSection::shear_resolved`]).
#[derive(Clone, Copy, Debug)]
pub struct RigidShear {
    /// Unit vector over (e2, e3).
    pub direction: [f64; 2],
    /// The measured shear compliance past the couplings there, over the coupled one.
    pub measured: f64,
}

/// What the 4x4 route's fields would hold for a whole section: the 4x4 with the shear forces
/// zero, the shear stiffness with the twist and bending free, and the shear centre read from
/// the torque a shear force makes. The beam solver uses the whole section; these summarise it
/// for tables, plots and tools that read only the 4x4.
#[derive(Clone, Copy, Debug)]
pub struct Summary {
    pub k: Matrix4<f64>,
    pub shear: [f64; 2],
    pub shear_centre: [f64; 2],
}

impl WholeSection {
    /// The section of the element between nodes at `xa` and `xb` (basic, local axes `frame`
    /// as rows), from each tip case's (motion at a, motion at b, tip load at `xt`), motions
    /// and loads in basic. None where the loads are dependent or a number is not finite.
    pub fn measured(
        cases: &[(Vector6<f64>, Vector6<f64>, Vector6<f64>); 6],
        (xa, xb): (Vector3<f64>, Vector3<f64>),
        xt: Vector3<f64>,
        frame: &Matrix3<f64>,
    ) -> Option<Self> {
        let l = (xb - xa).norm();
        let mut d = Matrix6::zeros();
        let mut p = Matrix6::zeros();
        for (c, (ma, mb, load)) in cases.iter().enumerate() {
            let (ua, ub) = (top(ma), top(mb));
            let (ta, tb) = (bottom(ma), bottom(mb));
            // End b's motion over end a's rigid motion, and the loads that cross the element
            // (the tip load carried to b), in the element's frame.
            let du = frame * (ub - ua - ta.cross(&(xb - xa)));
            let dt = frame * (tb - ta);
            let f = top(load);
            let m = bottom(load) + (xt - xb).cross(&f);
            d.set_column(c, &stack(du, dt));
            p.set_column(c, &stack(frame * f, frame * m));
        }
        let measured = d * p.try_inverse()?;
        let scale = Matrix6::from_diagonal(&Vector6::new(1.0, 1.0, 1.0, l, l, l));
        let scaled = scale * measured * scale;
        let asymmetry = (scaled - scaled.transpose()).norm() / scaled.norm();
        let compliance = section_of_flexibility(&((measured + measured.transpose()) * 0.5), l)?;
        (compliance.iter().all(|v| v.is_finite()) && asymmetry.is_finite()).then_some(
            WholeSection {
                compliance,
                asymmetry,
            },
        )
    }

    /// Whether the compliance is positive definite (an elastic section's is): Cholesky on
    /// the matrix scaled to a unit diagonal.
    pub fn positive_definite(&self) -> bool {
        positive_definite_scaled(&self.compliance)
    }

    /// The section with the shear the tip cases do not resolve taken as rigid (docs/method.md,
    /// "Shear below resolution"). Where the shear-free block A (N, T, M2, M3) is positive
    /// definite but the shear compliance left after its couplings, the Schur complement
    /// D - B^T A^-1 B, is not, that shear is a small difference of large numbers: a shear
    /// force at an axis off the shear centre twists the section, and the coupling carries
    /// nearly all of D. Each direction of the complement that is not positive is set to
    /// [`RIGID_SHEAR`] of the compliance the couplings give along it, which keeps A and B
    /// (bending, torsion and the shear centre) as measured. None where A is not positive
    /// definite or no direction needed it; else the section and, per direction set, its unit
    /// vector over (e2, e3) and what was measured there over the coupled compliance.
    pub fn shear_resolved(&self, l: f64) -> Option<(WholeSection, Vec<RigidShear>, f64)> {
        let s = &self.compliance;
        let a = s.fixed_view::<4, 4>(0, 0).into_owned();
        let scale = Matrix4::from_diagonal(&a.diagonal().map(|v| 1.0 / v.abs().sqrt()));
        if a.diagonal().iter().any(|v| v.is_nan() || *v <= 0.0)
            || (scale * a * scale).cholesky().is_none()
        {
            return None;
        }
        let b = s.fixed_view::<4, 2>(0, 4).into_owned();
        let coupled = b.transpose() * a.try_inverse()? * b;
        let schur = s.fixed_view::<2, 2>(4, 4).into_owned() - coupled;
        let eigen =
            Matrix2::from_fn(|i, j| 0.5 * (schur[(i, j)] + schur[(j, i)])).symmetric_eigen();
        let mut fixed = Matrix2::zeros();
        let mut set = Vec::new();
        for k in 0..2 {
            let v = eigen.eigenvectors.column(k).into_owned();
            let along = |m: &Matrix2<f64>| (v.transpose() * m * v)[(0, 0)];
            let reference = along(&coupled).max(along(&(schur + coupled)));
            let mut lambda = eigen.eigenvalues[k];
            if lambda.is_nan() || lambda <= RIGID_SHEAR * reference {
                set.push(RigidShear {
                    direction: [v[0], v[1]],
                    measured: lambda / reference,
                });
                lambda = RIGID_SHEAR * reference;
            }
            fixed += v * v.transpose() * lambda;
        }
        if set.is_empty() || set.iter().any(|r| !r.measured.is_finite()) {
            return None;
        }
        let mut compliance = *s;
        compliance
            .fixed_view_mut::<2, 2>(4, 4)
            .copy_from(&(coupled + fixed));
        let section = WholeSection {
            compliance,
            asymmetry: self.asymmetry,
        };
        // How far the element's own response to each end load moves (the diagonal of its
        // flexibility): what the tip cases' own readings lose to the repair.
        let (before, after) = (
            element_flexibility(&self.compliance, l),
            element_flexibility(&section.compliance, l),
        );
        let moved = (0..6)
            .map(|i| ((after[(i, i)] - before[(i, i)]) / before[(i, i)]).abs())
            .fold(0.0, f64::max);
        (section.positive_definite() && moved.is_finite()).then_some((section, set, moved))
    }

    /// The 4x4 route's fields for this section (see [`Summary`]). None where the 4x4 block
    /// is singular.
    pub fn summary(&self) -> Option<Summary> {
        let s = &self.compliance;
        let k: Matrix4<f64> = s.fixed_view::<4, 4>(0, 0).into_owned().try_inverse()?;
        let s4v = s.fixed_view::<4, 2>(0, 4).into_owned();
        // S_4V = K^-1 A_4V: the torque row of A_4V holds (z_s, -y_s).
        let a4v = k * s4v;
        let schur = s.fixed_view::<2, 2>(4, 4).into_owned() - s4v.transpose() * k * s4v;
        Some(Summary {
            k: (k + k.transpose()) * 0.5,
            shear: [1.0 / schur[(0, 0)], 1.0 / schur[(1, 1)]],
            shear_centre: [-a4v[(1, 1)], a4v[(1, 0)]],
        })
    }
}

/// The section compliance S of a uniform element of length `l` whose flexibility (see
/// [`crate::beam::element::element_flexibility`]) is `c`. With T the map from end loads at b
/// to the section forces at the element's middle and B = T^-1 Phi', where Phi' is the rate
/// of the section forces along the element (a transverse end force makes a moment growing
/// with the distance from b), F = L T^T S T + (L^3 / 12) B^T (T^T S T) B. B takes the
/// transverse forces to end moments and the moments to nothing, so the moment block of
/// X = T^T S T is F's over L, and the rest follows: X = (F - (L^3 / 12) B^T X B) / L,
/// S = T^-T X T^-1.
pub fn section_of_flexibility(c: &Matrix6<f64>, l: f64) -> Option<Matrix6<f64>> {
    let mut t = Matrix6::zeros();
    t[(0, 0)] = 1.0; // N = F1
    t[(1, 3)] = 1.0; // T = M1
    t[(2, 4)] = 1.0; // M2 = M2_b - (L/2) F3
    t[(2, 2)] = -0.5 * l;
    t[(3, 5)] = 1.0; // M3 = M3_b + (L/2) F2
    t[(3, 1)] = 0.5 * l;
    t[(4, 1)] = 1.0; // V2 = F2
    t[(5, 2)] = 1.0; // V3 = F3
    let mut b = Matrix6::zeros();
    b[(5, 1)] = 1.0; // F2 -> M3 at b
    b[(4, 2)] = -1.0; // F3 -> -M2 at b
    let mut moments = Matrix6::zeros();
    moments
        .fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&c.fixed_view::<3, 3>(3, 3));
    let x = (c - b.transpose() * (moments / l) * b * (l * l * l / 12.0)) / l;
    let ti = t.try_inverse()?;
    Some(ti.transpose() * x * ti)
}

fn top(v: &Vector6<f64>) -> Vector3<f64> {
    v.fixed_rows::<3>(0).into_owned()
}

fn bottom(v: &Vector6<f64>) -> Vector3<f64> {
    v.fixed_rows::<3>(3).into_owned()
}

fn stack(a: Vector3<f64>, b: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::beam::element::Section;
    use nalgebra::Rotation3;

    /// A coupled section: bending-torsion and extension-bending couplings, shear, and a shear
    /// centre off the axis (a swept composite box's kind).
    fn section() -> Section {
        let mut k = Matrix4::from_diagonal(&nalgebra::Vector4::new(8.0e7, 2.0e5, 6.0e5, 9.0e6));
        k[(1, 2)] = 1.5e5;
        k[(2, 1)] = 1.5e5;
        k[(0, 3)] = 2.0e6;
        k[(3, 0)] = 2.0e6;
        Section {
            k,
            shear: Some([3.0e6, 1.2e6]),
            shear_centre: [0.12, -0.03],
            whole: None,
            flexibility: None,
        }
    }

    fn close(a: &Matrix6<f64>, b: &Matrix6<f64>, tol: f64) -> bool {
        (0..6).all(|i| {
            (0..6).all(|j| {
                let scale = (a[(i, i)] * a[(j, j)]).abs().sqrt();
                (a[(i, j)] - b[(i, j)]).abs() <= tol * scale
            })
        })
    }

    /// The inversion undoes the element flexibility's integral for any section.
    #[test]
    fn the_section_of_an_elements_flexibility_is_the_section() {
        let s = section().compliance().unwrap();
        for l in [0.05, 1.0, 7.5] {
            let back = section_of_flexibility(&element_flexibility(&s, l), l).unwrap();
            assert!(close(&back, &s, 1e-9), "l = {l}: {back} against {s}");
        }
    }

    /// The summary of a section built from a 4x4, shear and a shear centre gives them back.
    #[test]
    fn the_summary_of_a_4x4_section_is_its_fields() {
        let sec = section();
        let whole = WholeSection {
            compliance: sec.compliance().unwrap(),
            asymmetry: 0.0,
        };
        assert!(whole.positive_definite());
        let sum = whole.summary().unwrap();
        for i in 0..4 {
            for j in 0..4 {
                let scale = (sec.k[(i, i)] * sec.k[(j, j)]).sqrt();
                assert!(
                    (sum.k[(i, j)] - sec.k[(i, j)]).abs() < 1e-9 * scale,
                    "{i}{j}"
                );
            }
        }
        for (got, want) in sum.shear.iter().zip(sec.shear.unwrap()) {
            assert!((got - want).abs() < 1e-9 * want, "{:?}", sum.shear);
        }
        for (got, want) in sum.shear_centre.iter().zip(sec.shear_centre) {
            assert!((got - want).abs() < 1e-9, "{:?}", sum.shear_centre);
        }
    }

    /// A section whose shear compliance past its twist coupling is read slightly negative (a
    /// shear centre far off the axis): the resolved section keeps the 4x4 block and the
    /// couplings exactly, is positive definite, and is rigid in that shear to RIGID_SHEAR of
    /// the coupled compliance; a section that needs nothing, or whose 4x4 block is not
    /// positive definite, is not resolved.
    #[test]
    fn shear_below_resolution_is_taken_as_rigid() {
        let mut sec = section();
        sec.shear_centre = [2.5, -0.03];
        let exact = sec.compliance().unwrap();
        let fine = WholeSection {
            compliance: exact,
            asymmetry: 0.0,
        };
        assert!(fine.positive_definite() && fine.shear_resolved(0.8).is_none());
        let a = exact.fixed_view::<4, 4>(0, 0).into_owned();
        let b = exact.fixed_view::<4, 2>(0, 4).into_owned();
        let coupled = b.transpose() * a.try_inverse().unwrap() * b;
        let mut noisy = exact;
        noisy[(4, 4)] = coupled[(0, 0)] * 0.97; // 3% under what the twist coupling alone gives
        let bad = WholeSection {
            compliance: noisy,
            asymmetry: 0.0,
        };
        assert!(!bad.positive_definite());
        let (fixed, set, _) = bad.shear_resolved(0.8).unwrap();
        assert!(fixed.positive_definite());
        assert_eq!(set.len(), 1);
        assert!(set[0].direction[0].abs() > 0.99, "{:?}", set[0]);
        assert!(
            set[0].measured < 0.0 && set[0].measured > -0.05,
            "{:?}",
            set[0]
        );
        let c = fixed.compliance;
        assert!(close(
            &Matrix6::from_fn(|i, j| if i < 4 || j < 4 { c[(i, j)] } else { 0.0 }),
            &Matrix6::from_fn(|i, j| if i < 4 || j < 4 { noisy[(i, j)] } else { 0.0 }),
            1e-12
        ));
        let schur = c.fixed_view::<2, 2>(4, 4).into_owned() - coupled;
        let v = nalgebra::Vector2::new(set[0].direction[0], set[0].direction[1]);
        let left = (v.transpose() * schur * v)[(0, 0)] / (v.transpose() * coupled * v)[(0, 0)];
        assert!((left - RIGID_SHEAR).abs() < 1e-6, "{left}");
        let mut broken = exact;
        broken[(1, 1)] = -broken[(1, 1)];
        let broken = WholeSection {
            compliance: broken,
            asymmetry: 0.0,
        };
        assert!(broken.shear_resolved(0.8).is_none());
    }

    /// Node motions made by a uniform element under six tip loads, on a frame turned off the
    /// basic axes and with end a moving rigidly, read back as the element's section: checks
    /// the frames, the moment arm to the tip and the relative motion.
    #[test]
    fn a_uniform_elements_motion_reads_as_its_section() {
        let s = section().compliance().unwrap();
        let frame = *Rotation3::from_euler_angles(0.3, -0.2, 1.1).matrix();
        let (e1, l) = (frame.row(0).transpose(), 0.8);
        let xa = Vector3::new(1.0, 2.0, -0.5);
        let xb = xa + e1 * l;
        let xt = xb + e1 * 3.0;
        let f = element_flexibility(&s, l);
        let loads: [Vector6<f64>; 6] = std::array::from_fn(|c| {
            let mut p = Vector6::zeros();
            p[c] = if c < 3 { 1.0 } else { 2.0 };
            p[(c + 1) % 6] += 0.3;
            p
        });
        let cases = loads.map(|p| {
            let ma = Vector6::new(1e-3, -2e-3, 5e-4, 2e-4, -1e-4, 3e-4);
            let (ua, ta) = (top(&ma), bottom(&ma));
            let force = top(&p);
            let at_b = stack(
                frame * force,
                frame * (bottom(&p) + (xt - xb).cross(&force)),
            );
            let rel = f * at_b;
            let ub = ua + ta.cross(&(xb - xa)) + frame.transpose() * top(&rel);
            let tb = ta + frame.transpose() * bottom(&rel);
            (ma, stack(ub, tb), p)
        });
        let whole = WholeSection::measured(&cases, (xa, xb), xt, &frame).unwrap();
        assert!(whole.asymmetry < 1e-9, "{}", whole.asymmetry);
        assert!(close(&whole.compliance, &s, 1e-8), "{}", whole.compliance);
    }
}
