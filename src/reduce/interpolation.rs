//! RBE3-style interpolation at a reference node (docs/method.md): the weighted least-squares
//! rigid motion (u_r, theta_r) of grids i with translations u_i,
//! min sum w_i |u_i - (u_r + theta_r x (x_i - x_r))|^2, a 6x6 system; and its transpose,
//! which spreads a load at the node over the grids as an RBE3 spider does.

use nalgebra::{Matrix3, Matrix3x6, Matrix6, Vector3, Vector6};

use super::ReferenceAxis;
use crate::numerics::skew;

/// S_i = [I, -skew(d_i)]: grid i's translation under a rigid motion (u_r, theta_r).
fn s_matrix(d: &Vector3<f64>) -> Matrix3x6<f64> {
    let mut s = Matrix3x6::zeros();
    s.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    s.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(d)));
    s
}

/// The centroid of grid positions `x` with weights `w`.
fn weighted_centroid(x: &[Vector3<f64>], w: &[f64]) -> Vector3<f64> {
    x.iter()
        .zip(w)
        .map(|(xi, wi)| xi * *wi)
        .sum::<Vector3<f64>>()
        / w.iter().sum::<f64>()
}

/// The 2-norm condition number of D A D with A the fit's normal matrix about the weighted
/// grids' centroid c and D = diag(1, 1, 1, 1/r, 1/r, 1/r), r their RMS distance from c: the
/// rotations measured over r. About the centroid, so that it is the grids' geometry alone:
/// the fitted rigid motion does not depend on where the node stands, nor should its quality.
/// Returns the condition and r.
fn scaled_condition(x: &[Vector3<f64>], w: &[f64]) -> (f64, f64) {
    let wsum: f64 = w.iter().sum();
    let c = weighted_centroid(x, w);
    let mut a = Matrix6::zeros();
    for (xi, wi) in x.iter().zip(w) {
        let s = s_matrix(&(xi - c));
        a += s.transpose() * s * *wi;
    }
    let r2: f64 = x
        .iter()
        .zip(w)
        .map(|(xi, wi)| wi * (xi - c).norm_squared())
        .sum::<f64>()
        / wsum;
    let r = r2.sqrt().max(f64::MIN_POSITIVE);
    let d = Matrix6::from_diagonal(&Vector6::new(1.0, 1.0, 1.0, 1.0 / r, 1.0 / r, 1.0 / r));
    let eig = (d * a * d).symmetric_eigenvalues();
    let (lo, hi) = eig.iter().fold((f64::MAX, 0.0f64), |(lo, hi), &v| {
        (lo.min(v.abs()), hi.max(v.abs()))
    });
    (hi / lo, r)
}

/// The condition number of a fit (see [`RigidFit::condition`]) above which its rotations are
/// read from too little: sections of the samples read 4 to 30; five by three grids over a
/// strip 100 times longer than deep, 7.5e3.
pub const ILL_CONDITIONED: f64 = 1e4;

/// The interpolation at `xr` over grid positions `x` with weights `w` (translations).
#[derive(Clone, Debug)]
pub struct RigidFit {
    xr: Vector3<f64>,
    x: Vec<Vector3<f64>>,
    w: Vec<f64>,
    a_inv: Matrix6<f64>,
    condition: f64,
    radius: f64,
}

impl RigidFit {
    pub fn new(xr: Vector3<f64>, x: Vec<Vector3<f64>>) -> Result<RigidFit, String> {
        let w = vec![1.0; x.len()];
        RigidFit::weighted(xr, x, w)
    }

    pub fn weighted(
        xr: Vector3<f64>,
        x: Vec<Vector3<f64>>,
        w: Vec<f64>,
    ) -> Result<RigidFit, String> {
        let mut a = Matrix6::zeros();
        for (xi, wi) in x.iter().zip(&w) {
            let s = s_matrix(&(xi - xr));
            a += s.transpose() * s * *wi;
        }
        let scale = a.norm();
        let a_inv = a
            .try_inverse()
            .ok_or("the slice's grids are collinear or too few")?;
        if a_inv.norm() * scale > 1e12 {
            return Err("the interpolation is ill-conditioned (grids nearly collinear)".into());
        }
        let (condition, radius) = scaled_condition(&x, &w);
        Ok(RigidFit {
            xr,
            x,
            w,
            a_inv,
            condition,
            radius,
        })
    }

    /// The condition number of the fit's normal matrix with the rotations measured over the
    /// grids' RMS distance from their centroid, so that it does not depend on the length unit
    /// or on where the node stands: near
    /// 1 for grids spread round the node, large when they lie nearly on a line (the rotation
    /// about it is then read from noise).
    pub fn condition(&self) -> f64 {
        self.condition
    }

    /// Each grid's weight, in the order of the grids fitted.
    pub fn weights(&self) -> &[f64] {
        &self.w
    }

    /// The weighted grids' RMS distance from their centroid: the size of what the fit reads.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// (u_r, theta_r) from the grids' translations (basic).
    pub fn motion(&self, u: &[Vector3<f64>]) -> Vector6<f64> {
        let mut b = Vector6::zeros();
        for ((xi, ui), wi) in self.x.iter().zip(u).zip(&self.w) {
            b += s_matrix(&(xi - self.xr)).transpose() * ui * *wi;
        }
        self.a_inv * b
    }

    /// How far the grids' translations `u` are from the rigid motion they fit: (sum w_i
    /// |u_i - (u_r + theta_r x (x_i - x_r))|^2, sum w_i |u_i|^2). The fit is a weighted least
    /// squares, so the rigid part and the rest are orthogonal and their squares add up to
    /// the whole (docs/method.md, "Modes the sections do not carry").
    pub fn residual(&self, u: &[Vector3<f64>]) -> (f64, f64) {
        let m = self.motion(u);
        let (ur, th) = (m.fixed_rows::<3>(0), m.fixed_rows::<3>(3));
        self.x
            .iter()
            .zip(u)
            .zip(&self.w)
            .fold((0.0, 0.0), |(r, t), ((xi, ui), wi)| {
                let rigid = ur + th.cross(&(xi - self.xr));
                (
                    r + wi * (ui - rigid).norm_squared(),
                    t + wi * ui.norm_squared(),
                )
            })
    }

    /// The forces on the grids that carry the load (F, M) at the node: f_i = w_i S_i A^-1 P,
    /// so that the work sum f_i . u_i equals P . (u_r, theta_r).
    pub fn spread(&self, load: &Vector6<f64>) -> Vec<Vector3<f64>> {
        let q = self.a_inv * load;
        self.x
            .iter()
            .zip(&self.w)
            .map(|(xi, wi)| s_matrix(&(xi - self.xr)) * q * *wi)
            .collect()
    }
}

/// A reference node's fit: one rigid fit over the grids it reads, or, for a node between two
/// sections, the two sections' fits interpolated linearly, weights 1 - t and t. A node reads
/// the same quantity wherever it stands between two sections: each section's own rigid
/// motion. One fit over both sections' grids would read the chord slope between them into
/// the rotation, weighted by their spread along the axis, t (1 - t) h^2, against the
/// sections' own spread across it; that mixes the shear strain into the rotation by an amount
/// that changes with where the node stands, and the curvatures from neighbouring nodes then
/// alias with the mesh: on the coarse MDO wingbox (4-grid sections, 0.77 m apart, 0.3 m
/// deep) 11 of 17 node counts from 8 to 37 left a mode unpaired (MAC 0.60 to 0.80; the
/// first mode +12% at 14 nodes) while their tip deflections were within 3%; on a plate spar
/// between ribs it read EI out of plane 12 times too high. On a node at a section, both read the same.
///
/// The rotation is the linear interpolation of the sections' rotations. The translation is
/// each section's own, moved toward the node by half its rotation times the distance along
/// the axis, then interpolated: with d_a, d_b the node's offsets along the axis from the
/// sections, u = (1 - t) (u_a + theta_a x d_a / 2) + t (u_b + theta_b x d_b / 2). Linear
/// interpolation of the sections' translations errs by +kappa h^2 t (1 - t) / 2 under a
/// constant curvature kappa (h the sections' spacing) and moving each fully to the node by
/// its rotation by the same with the other sign; the mean of the two is exact for it.
// One per reference node, a few dozen at most: the variants' sizes do not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum NodeFit {
    One(RigidFit),
    Between {
        split: usize,
        t: f64,
        below: (RigidFit, Vector3<f64>),
        above: (RigidFit, Vector3<f64>),
    },
}

impl NodeFit {
    /// The fit at `xr` over `x` with weights `w`; with `split`, the grids before it are one
    /// section (weight 1 - t each), those from it the other (weight t each), on `axis`.
    pub fn new(
        xr: Vector3<f64>,
        x: Vec<Vector3<f64>>,
        w: Vec<f64>,
        split: Option<usize>,
        axis: &ReferenceAxis,
    ) -> Result<NodeFit, String> {
        match split {
            Some(k) if k > 0 && k < x.len() => {
                let t = w[k];
                // The node's offset along the axis from where a section's plane meets it.
                let offset = |xs: &[Vector3<f64>]| {
                    let c = xs.iter().sum::<Vector3<f64>>() / xs.len() as f64;
                    axis.e(0) * axis.along(&(xr - c))
                };
                let (da, db) = (offset(&x[..k]), offset(&x[k..]));
                let (xa, xb) = (x[..k].to_vec(), x[k..].to_vec());
                Ok(NodeFit::Between {
                    split: k,
                    t,
                    below: (RigidFit::new(xr, xa)?, da),
                    above: (RigidFit::new(xr, xb)?, db),
                })
            }
            _ => Ok(NodeFit::One(RigidFit::weighted(xr, x, w)?)),
        }
    }

    /// (u_r, theta_r) from the grids' translations (basic), in the order given to [`NodeFit::new`].
    pub fn motion(&self, u: &[Vector3<f64>]) -> Vector6<f64> {
        match self {
            NodeFit::One(f) => f.motion(u),
            NodeFit::Between {
                split,
                t,
                below,
                above,
            } => {
                // Each fit gives its section's rigid motion at the node; back off half of the
                // rotation's share of the way there.
                let part = |(fit, d): &(RigidFit, Vector3<f64>), u: &[Vector3<f64>]| {
                    let m = fit.motion(u);
                    let th: Vector3<f64> = m.fixed_rows::<3>(3).into_owned();
                    let back = th.cross(d) * 0.5;
                    Vector6::new(
                        m[0] - back.x,
                        m[1] - back.y,
                        m[2] - back.z,
                        m[3],
                        m[4],
                        m[5],
                    )
                };
                part(below, &u[..*split]) * (1.0 - t) + part(above, &u[*split..]) * *t
            }
        }
    }

    /// How far the grids' translations are from their sections' rigid motions (see
    /// [`RigidFit::residual`]); between two sections, the two added.
    pub fn residual(&self, u: &[Vector3<f64>]) -> (f64, f64) {
        match self {
            NodeFit::One(f) => f.residual(u),
            NodeFit::Between {
                split,
                below,
                above,
                ..
            } => {
                let (a, b) = (
                    below.0.residual(&u[..*split]),
                    above.0.residual(&u[*split..]),
                );
                (a.0 + b.0, a.1 + b.1)
            }
        }
    }

    /// The size of the section it reads (see [`RigidFit::radius`]); between two sections, the
    /// larger.
    pub fn radius(&self) -> f64 {
        match self {
            NodeFit::One(f) => f.radius(),
            NodeFit::Between { below, above, .. } => below.0.radius().max(above.0.radius()),
        }
    }

    /// The worse of its fits' conditions (see [`RigidFit::condition`]).
    pub fn condition(&self) -> f64 {
        match self {
            NodeFit::One(f) => f.condition(),
            NodeFit::Between { below, above, .. } => below.0.condition().max(above.0.condition()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_a_rigid_motion_and_spreads_a_statically_equivalent_load() {
        let x: Vec<Vector3<f64>> = vec![
            Vector3::new(0.0, -1.0, -0.5),
            Vector3::new(0.0, 1.0, -0.5),
            Vector3::new(0.0, 1.0, 0.5),
            Vector3::new(0.2, -1.0, 0.5),
        ];
        let xr = Vector3::new(0.05, 0.0, 0.0);
        let fit = RigidFit::new(xr, x.clone()).unwrap();
        let (ur, th) = (
            Vector3::new(0.1, -0.2, 0.3),
            Vector3::new(0.01, 0.02, -0.03),
        );
        let u: Vec<Vector3<f64>> = x.iter().map(|xi| ur + th.cross(&(xi - xr))).collect();
        let m = fit.motion(&u);
        assert!(
            (m.fixed_rows::<3>(0) - ur).norm() < 1e-12
                && (m.fixed_rows::<3>(3) - th).norm() < 1e-12
        );
        let p = Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        let f = fit.spread(&p);
        let total: Vector3<f64> = f.iter().sum();
        let moment: Vector3<f64> = x.iter().zip(&f).map(|(xi, fi)| (xi - xr).cross(fi)).sum();
        assert!((total - Vector3::new(1.0, 2.0, 3.0)).norm() < 1e-12);
        assert!((moment - Vector3::new(4.0, 5.0, 6.0)).norm() < 1e-12);
    }

    /// The condition does not depend on the length unit, and grows as the grids close on a
    /// line: a square section reads near 1, a thin strip (aspect a) about a^2.
    /// For a rectangle of b x h, the rotation about its long side has the smallest moment of
    /// the grids; scaled by their RMS radius this gives (b/h)^2 within a grid-dependent factor.
    #[test]
    fn condition_measures_how_far_from_a_line_the_grids_are() {
        let rect = |b: f64, h: f64, scale: f64| {
            let mut x = Vec::new();
            for j in 0..5 {
                for k in 0..3 {
                    let y = b * (j as f64 / 4.0 - 0.5);
                    let z = h * (k as f64 / 2.0 - 0.5);
                    x.push(Vector3::new(0.0, y, z) * scale);
                }
            }
            RigidFit::new(Vector3::zeros(), x).unwrap().condition()
        };
        let square = rect(1.0, 1.0, 1.0);
        assert!(square < 10.0, "{square}");
        assert!((rect(1.0, 1.0, 1000.0) / square - 1.0).abs() < 1e-9);
        // Five by three grids over a strip of aspect a: 0.75 a^2.
        let strip = rect(100.0, 1.0, 1.0);
        assert!((strip / 7501.0 - 1.0).abs() < 1e-3, "{strip}");
        assert!(rect(200.0, 1.0, 1.0) > 1e4);
    }

    #[test]
    fn a_squashed_section_is_told_from_its_rigid_motion() {
        // Four corners (0, +-1, +-0.5) translated by u = (0.1, 0.2, 0.3) and squashed by
        // 0.1 (0, y, -z), a field orthogonal to every rigid motion of these grids (its sums
        // of y, z and y z vanish). By hand: the rigid part 4 |u|^2 = 0.56, the squash
        // 0.01 * 4 * (1 + 0.25) = 0.05, so the fit reads u and leaves 0.05 of 0.61.
        let x: Vec<Vector3<f64>> = [(-1.0, -0.5), (1.0, -0.5), (1.0, 0.5), (-1.0, 0.5)]
            .iter()
            .map(|&(y, z)| Vector3::new(0.0, y, z))
            .collect();
        let fit = RigidFit::new(Vector3::zeros(), x.clone()).unwrap();
        let ur = Vector3::new(0.1, 0.2, 0.3);
        let u: Vec<Vector3<f64>> = x
            .iter()
            .map(|xi| ur + Vector3::new(0.0, xi.y, -xi.z) * 0.1)
            .collect();
        assert!((fit.motion(&u).fixed_rows::<3>(0) - ur).norm() < 1e-12);
        let (off, all) = fit.residual(&u);
        assert!(
            (off - 0.05).abs() < 1e-12 && (all - 0.61).abs() < 1e-12,
            "{off} {all}"
        );
        let rigid: Vec<Vector3<f64>> = x.iter().map(|_| ur).collect();
        assert!(fit.residual(&rigid).0 < 1e-24);
    }
}
