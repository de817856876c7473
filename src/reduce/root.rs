//! The root's flexibility (docs/method.md, "The root"): where the built-up model does not
//! hold the member's root section rigidly (skins on springs beside a root fitting that holds
//! only the spar webs, a root rib on a flexible carry-through), the root node moves under the
//! tip loads, and a clamped beam would be stiffer than the structure it stands for. The six
//! tip cases measure the root's flexibility: the root node's motion q_c (read through its fit
//! as every node's is) against the load that reaches the root, r_c = (F, M + (x_tip - x_root)
//! x F), gives C = Q R^-1, and the beam is held by the spring K = C^-1.
//!
//! A member attached to a host off its axis (a fin on a wing, docs/method.md, "Members off
//! the axis") is measured the same way, its root's motion taken relative to the host node's
//! rigid motion carried to the root, q = q_root - (u_h + theta_h x (x_root - x_h), theta_h):
//! the flexibility of the structure between them, which a rigid link would leave out.

use nalgebra::{Matrix6, Vector3, Vector6};

use super::interpolation::NodeFit;
use super::node_grid::NodeGrid;
use super::stiffness::{fitted_motion, NodeFits, TipCases};
use super::ReferenceAxis;
use crate::bdf::Deck;
use crate::fem::solve::Assembled;

/// Below this share of the tip's motion the root is taken as clamped.
pub const RIGID_ROOT: f64 = 1e-3;

/// A measured root spring.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RootSpring {
    /// Basic components, translations then rotations: (F, M) = -K (u, theta) on the node.
    pub stiffness: [[f64; 6]; 6],
    /// The largest share of the tip's motion that the root's motion makes, over the cases
    /// (translations and rotations times the member's length together).
    pub share: f64,
    /// |C - C^T| / |C| of the measured flexibility, before it is symmetrised.
    pub asymmetry: f64,
}

/// The host node an attached member's root is measured against: the grids it reads, its
/// fit and where it stands.
pub struct HostNode<'a> {
    pub grids: &'a NodeGrid,
    pub fit: &'a NodeFit,
    pub at: Vector3<f64>,
}

impl HostNode<'_> {
    /// The host node's rigid motion (u, theta) in a solution, read through its fit.
    pub fn motion(&self, a: &Assembled, u_g: &[f64]) -> Vector6<f64> {
        fitted_motion(
            a,
            std::slice::from_ref(self.grids),
            std::slice::from_ref(self.fit),
            u_g,
        )[0]
    }
}

/// A rigid motion (u, theta) of the point `from`, carried to the point `to`.
pub fn carried(q: &Vector6<f64>, from: &Vector3<f64>, to: &Vector3<f64>) -> Vector6<f64> {
    let th: Vector3<f64> = q.fixed_rows::<3>(3).into_owned();
    let u = q.fixed_rows::<3>(0) + th.cross(&(to - from));
    Vector6::new(u.x, u.y, u.z, th.x, th.y, th.z)
}

/// The root spring of a member from its solved tip cases, or none where the root moves less
/// than [`RIGID_ROOT`] of the tip (a clamped root section reads zero). With a `host`, the
/// root's and the tip's motions are taken relative to the host node's: the spring of the
/// attachment.
pub fn root_spring(
    deck: &Deck,
    a: &Assembled,
    axis: &ReferenceAxis,
    (grids, fits): &NodeFits,
    tips: &TipCases,
    host: Option<&HostNode>,
) -> Option<RootSpring> {
    let (xr, xt) = (axis.nodes[0], tips.tip.point);
    let l = axis.length();
    let mut q = Matrix6::zeros();
    let mut r = Matrix6::zeros();
    let mut share: f64 = 0.0;
    for (c, (p, u_g)) in tips.cases.iter().zip(&tips.displacements).enumerate() {
        let host_motion = host.map(|h| (h.motion(a, u_g), h.at));
        let relative =
            |x: &Vector3<f64>| host_motion.map_or(Vector6::zeros(), |(q, at)| carried(&q, &at, x));
        let root = fitted_motion(a, &grids[..1], &fits[..1], u_g)[0] - relative(&xr);
        let f: Vector3<f64> = p.fixed_rows::<3>(0).into_owned();
        let m = p.fixed_rows::<3>(3) + (xt - xr).cross(&f);
        r.set_column(c, &Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z));
        q.set_column(c, &root);
        // What the root's rigid motion alone does at the tip, against the tip's motion.
        let th: Vector3<f64> = root.fixed_rows::<3>(3).into_owned();
        let at_tip = root.fixed_rows::<3>(0) + th.cross(&(xt - xr));
        let tip = tips.tip.motion(deck, a, u_g) - relative(&xt);
        let scaled =
            |u: Vector3<f64>, t: Vector3<f64>| (u.norm_squared() + (t * l).norm_squared()).sqrt();
        let whole = scaled(
            tip.fixed_rows::<3>(0).into_owned(),
            tip.fixed_rows::<3>(3).into_owned(),
        );
        if whole > 0.0 {
            share = share.max(scaled(at_tip, th) / whole);
        }
    }
    if share.is_nan() || share < RIGID_ROOT {
        return None;
    }
    spring_from(&q, &r, l, share)
}

/// The spring K = C^-1 of the flexibility C = Q R^-1 that motions Q (columns (u, theta))
/// under loads R (columns (F, M)) measure, rotations and moments scaled by the length `l`
/// so that its blocks share a unit: q' = S q, r' = S^-1 r, C' = S C S. Directions that do
/// not move (or move against the load, by noise) are held stiff: a flexibility of 1e-9 of
/// the largest. None where R is singular.
pub fn spring_from(q: &Matrix6<f64>, r: &Matrix6<f64>, l: f64, share: f64) -> Option<RootSpring> {
    let s = Matrix6::from_diagonal(&Vector6::new(1.0, 1.0, 1.0, l, l, l));
    let c = s * q * r.try_inverse()? * s;
    let asymmetry = (c - c.transpose()).norm() / c.norm();
    let eig = ((c + c.transpose()) * 0.5).symmetric_eigen();
    let top = eig.eigenvalues.amax();
    let lambda = eig.eigenvalues.map(|v| 1.0 / v.max(1e-9 * top));
    let k_scaled =
        eig.eigenvectors * Matrix6::from_diagonal(&lambda) * eig.eigenvectors.transpose();
    let k = s * k_scaled * s;
    let k = (k + k.transpose()) * 0.5;
    Some(RootSpring {
        stiffness: std::array::from_fn(|i| std::array::from_fn(|j| k[(i, j)])),
        share,
        asymmetry,
    })
}
