//! Spring supports in the geometrically nonlinear solution ([`super::nonlinear`]): a 6x6
//! spring that holds a node to the ground (a measured root, beam-model format 0.3) or ties it
//! to another node through a lever (an attachment, format 0.7), carried from the linear
//! solver's definition to large rotations (docs/method.md, "Springs at large rotations").
//!
//! The spring's deformation is its node's motion measured in the frame of what holds it:
//! grounded, d = (u, log R); tied to node t, d = (R_t^T (x - x_t) - r0, log(R_t^T R)), with
//! x the deformed positions, R the nodes' rotations from their undeformed orientation and r0
//! the undeformed lever x0 - x0_t. To first order these are the linear spring's
//! (u - u_t - theta_t x r0, theta - theta_t), and they do not change under a rigid motion of
//! the pair, so a tied spring turning with its host stores nothing. The energy d^T K d / 2
//! gives the internal force B^T K d and the tangent B^T K B + (dB^T / dq) K d, B = dd/dq by
//! central differences, as the co-rotational elements take theirs.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Rotation3, Vector3, Vector6};

use super::rotation::log_rotation;
use fem2beam_converters::beam_model::Constraint;

/// One spring support among the solver's nodes.
pub struct SpringSupport {
    /// The held node, then the node it is tied to (none for a grounded spring).
    nodes: Vec<usize>,
    /// Basic components, translations then rotations, as the beam model gives it.
    k: Matrix6<f64>,
    /// The undeformed lever from the tied-to node to the held node.
    lever: Vector3<f64>,
    /// The step for translations in the differences: a millionth of the model's size.
    step: f64,
}

impl SpringSupport {
    /// The spring support of a `spring` constraint, its nodes placed by `index` and
    /// positioned by `x0` (undeformed, basic); none for any other constraint. `size` is the
    /// model's length scale.
    pub fn of(
        c: &Constraint,
        index: impl Fn(u32) -> Result<usize, String>,
        x0: &[Vector3<f64>],
        size: f64,
    ) -> Result<Option<SpringSupport>, String> {
        let Constraint::Spring {
            node,
            to,
            stiffness,
            ..
        } = c
        else {
            return Ok(None);
        };
        let held = index(*node)?;
        let mut nodes = vec![held];
        let mut lever = Vector3::zeros();
        if let Some(t) = to {
            let t = index(*t)?;
            lever = x0[held] - x0[t];
            nodes.push(t);
        }
        Ok(Some(SpringSupport {
            nodes,
            k: Matrix6::from_fn(|i, j| stiffness[i][j]),
            lever,
            // The deformation is linear in the translations, so any step is exact but for
            // round-off; a model without a length (springs alone) takes a unit one.
            step: 1e-6
                * Some(size.max(lever.norm()))
                    .filter(|s| *s > 0.0)
                    .unwrap_or(1.0),
        }))
    }

    /// The solver's indices of the nodes the spring acts on: the held node, then the node
    /// it is tied to.
    pub fn nodes(&self) -> &[usize] {
        &self.nodes
    }

    /// The spring's deformation for the nodes' displacements `u` and rotations `r` (in the
    /// order of [`Self::nodes`]).
    fn deformation(&self, u: &[Vector3<f64>], r: &[Matrix3<f64>]) -> Vector6<f64> {
        let (du, dr) = match self.nodes.len() {
            1 => (u[0], r[0]),
            _ => {
                let rt = r[1].transpose();
                (rt * (self.lever + u[0] - u[1]) - self.lever, rt * r[0])
            }
        };
        let psi = log_rotation(&dr);
        Vector6::new(du.x, du.y, du.z, psi.x, psi.y, psi.z)
    }

    /// d(deformation)/d(dx, spin) of each node in turn, by central differences.
    fn b_matrix(&self, u: &[Vector3<f64>], r: &[Matrix3<f64>]) -> DMatrix<f64> {
        let m = 6 * self.nodes.len();
        let mut b = DMatrix::zeros(6, m);
        for k in 0..m {
            let h = if k % 6 < 3 { self.step } else { 1e-6 };
            let plus = self.deformation(&moved(u, k, h), &spun(r, k, h));
            let minus = self.deformation(&moved(u, k, -h), &spun(r, k, -h));
            b.set_column(k, &((plus - minus) / (2.0 * h)));
        }
        b
    }

    /// The internal force at the spring's nodes' freedoms (six per node, basic): B^T K d.
    pub fn internal_force(&self, u: &[Vector3<f64>], r: &[Matrix3<f64>]) -> DVector<f64> {
        let (us, rs) = self.gather(u, r);
        self.b_matrix(&us, &rs).transpose() * (self.k * self.deformation(&us, &rs))
    }

    /// The tangent, B^T K B with the geometric part (dB^T / dq) f by central differences,
    /// the spring's force f = K d held.
    pub fn tangent(&self, u: &[Vector3<f64>], r: &[Matrix3<f64>]) -> DMatrix<f64> {
        let (us, rs) = self.gather(u, r);
        let b = self.b_matrix(&us, &rs);
        let f = self.k * self.deformation(&us, &rs);
        let mut kt = b.transpose() * self.k * &b;
        for j in 0..kt.ncols() {
            let h = if j % 6 < 3 { 10.0 * self.step } else { 1e-5 };
            let plus = self
                .b_matrix(&moved(&us, j, h), &spun(&rs, j, h))
                .transpose()
                * f;
            let minus = self
                .b_matrix(&moved(&us, j, -h), &spun(&rs, j, -h))
                .transpose()
                * f;
            let col = kt.column(j) + (plus - minus) / (2.0 * h);
            kt.set_column(j, &col);
        }
        kt
    }

    /// The displacements and rotations of the spring's own nodes.
    fn gather(
        &self,
        u: &[Vector3<f64>],
        r: &[Matrix3<f64>],
    ) -> (Vec<Vector3<f64>>, Vec<Matrix3<f64>>) {
        (
            self.nodes.iter().map(|&i| u[i]).collect(),
            self.nodes.iter().map(|&i| r[i]).collect(),
        )
    }
}

/// The displacements with freedom k (six per node, translations first) moved by h.
fn moved(u: &[Vector3<f64>], k: usize, h: f64) -> Vec<Vector3<f64>> {
    let mut out = u.to_vec();
    if k % 6 < 3 {
        out[k / 6][k % 6] += h;
    }
    out
}

/// The rotations with a spatial spin h about axis k % 6 - 3 of node k / 6.
fn spun(r: &[Matrix3<f64>], k: usize, h: f64) -> Vec<Matrix3<f64>> {
    let mut out = r.to_vec();
    if k % 6 >= 3 {
        let mut w = Vector3::zeros();
        w[k % 6 - 3] = h;
        out[k / 6] = Rotation3::from_scaled_axis(w).into_inner() * out[k / 6];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spring(to: Option<u32>) -> Constraint {
        let mut k = [[0.0; 6]; 6];
        for (i, d) in [3e5, 2e5, 4e5, 7e3, 5e3, 9e3].iter().enumerate() {
            k[i][i] = *d;
        }
        k[0][4] = 1e4;
        k[4][0] = 1e4;
        Constraint::Spring {
            node: 1,
            to,
            stiffness: Box::new(k),
        }
    }

    /// Undeformed, the tangent is the linear spring's stiffness: K grounded, and A^T K A
    /// tied through the lever (A the map of both nodes' motions to d, first order).
    #[test]
    fn undeformed_the_tangent_is_the_linear_springs() {
        let x0 = [Vector3::new(0.3, 0.1, 0.2), Vector3::new(0.1, -0.2, 0.0)];
        let index = |id: u32| Ok(id as usize - 1);
        let (u, r) = ([Vector3::zeros(); 2], [Matrix3::identity(); 2]);
        for to in [None, Some(2)] {
            let s = SpringSupport::of(&spring(to), index, &x0, 1.0)
                .unwrap()
                .unwrap();
            let kt = s.tangent(&u, &r);
            let Constraint::Spring { stiffness, .. } = spring(to) else {
                unreachable!()
            };
            let k = DMatrix::from_fn(6, 6, |i, j| stiffness[i][j]);
            let lin = match to {
                None => k,
                Some(_) => {
                    // d = q_node - q_to - (theta_to x lever, 0): theta x r = -[r]x theta.
                    let lever = x0[0] - x0[1];
                    let mut a = DMatrix::zeros(6, 12);
                    for i in 0..6 {
                        a[(i, i)] = 1.0;
                        a[(i, 6 + i)] = -1.0;
                    }
                    let rx = Matrix3::new(
                        0.0, -lever.z, lever.y, lever.z, 0.0, -lever.x, -lever.y, lever.x, 0.0,
                    );
                    a.view_mut((0, 9), (3, 3)).copy_from(&rx);
                    a.transpose() * k * a
                }
            };
            let scale = lin.amax();
            assert!(
                (&kt - &lin).amax() < 1e-6 * scale,
                "{to:?}: {kt} against {lin}"
            );
        }
    }

    /// A tied spring turned rigidly with its host, lever and all, stores nothing.
    #[test]
    fn a_rigid_turn_of_the_pair_stores_nothing() {
        let x0 = [Vector3::new(0.3, 0.1, 0.2), Vector3::new(0.1, -0.2, 0.0)];
        let s = SpringSupport::of(&spring(Some(2)), |id| Ok(id as usize - 1), &x0, 1.0)
            .unwrap()
            .unwrap();
        let q = Rotation3::from_scaled_axis(Vector3::new(0.4, -1.1, 0.7)).into_inner();
        let shift = Vector3::new(0.05, 0.2, -0.1);
        // Each node's displacement under the rigid motion x -> q x + shift.
        let u: Vec<Vector3<f64>> = x0.iter().map(|x| q * x + shift - x).collect();
        let f = s.internal_force(&u, &[q, q]);
        assert!(f.amax() < 1e-6, "{f}");
    }
}
