//! Rigid links in the geometrically nonlinear solution ([`super::nonlinear`]): a node held
//! to another through a lever that turns with it (beam-model format 0.7, `rigid`), exactly
//! at any rotation (docs/method.md, "Springs at large rotations").
//!
//! The link holds x = x_t + R_t r0 and R = R_t (r0 the undeformed lever, R the nodes'
//! rotations from their undeformed orientation). Newton's increments move the nodes within
//! the constraints' null space at the current state, whose rows for a link are the linear
//! ones with the lever turned, R_t r0; after each increment the held node is put back on the
//! link exactly, so that the first-order rows leave no drift.

use nalgebra::{DMatrix, Matrix3, Vector3};

use super::constraints::{lever_map, null_space};
use super::statics::BeamAssembly;
use fem2beam_converters::beam_model::{BeamModel, Constraint};

/// One rigid link among the solver's nodes.
pub struct RigidLink {
    node: usize,
    to: usize,
    lever: Vector3<f64>,
    /// The rows of the assembly's constraint matrix that are this link's (translations
    /// first).
    rows: Vec<usize>,
}

/// The model's rigid links, placed among the assembly's nodes at `x0` (undeformed, basic).
pub fn rigid_links(
    model: &BeamModel,
    asm: &BeamAssembly,
    x0: &[Vector3<f64>],
) -> Result<Vec<RigidLink>, String> {
    let mut out = Vec::new();
    for (ci, c) in model.constraints.iter().enumerate() {
        if let Constraint::Rigid { node, to } = c {
            let (node, to) = (asm.index(*node)?, asm.index(*to)?);
            let rows: Vec<usize> = (0..asm.constraints.owner.len())
                .filter(|&r| asm.constraints.owner[r] == ci)
                .collect();
            out.push(RigidLink {
                node,
                to,
                lever: x0[node] - x0[to],
                rows,
            });
        }
    }
    Ok(out)
}

/// The motions the constraints allow at the state whose rotations are `r`: the assembly's
/// basis where the model has no rigid link, else the null space of its constraint rows with
/// each link's lever turned with the node it hangs from.
pub fn allowed_motions(
    asm: &BeamAssembly,
    links: &[RigidLink],
    r: &[Matrix3<f64>],
) -> DMatrix<f64> {
    if links.is_empty() {
        return asm.z.clone();
    }
    let mut c = asm.constraints.c.clone();
    for link in links {
        let turned = r[link.to] * link.lever;
        let a = lever_map(&turned.into());
        for (k, &row) in link.rows.iter().enumerate() {
            for j in 0..6 {
                c[(row, 6 * link.to + j)] = a[(k, j)];
            }
        }
    }
    null_space(&c)
}

/// Puts each link's node back on it exactly: its displacement the host's plus the turned
/// lever's change, its rotation the host's. `u` holds displacements from the undeformed
/// positions. A link hung from a linked node follows it whatever their order in the model:
/// as many passes as links reach the end of any chain of them.
pub fn place_on_links(links: &[RigidLink], u: &mut [Vector3<f64>], r: &mut [Matrix3<f64>]) {
    for _ in 0..links.len() {
        for link in links {
            u[link.node] = u[link.to] + r[link.to] * link.lever - link.lever;
            r[link.node] = r[link.to];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    /// A chain of links listed from its far end (node 2 hangs from node 1, which hangs from
    /// node 0) still follows node 0 exactly: each node where the rigid motion of node 0
    /// carries it.
    #[test]
    fn a_chain_of_links_follows_its_root_in_any_order() {
        let x0 = [
            Vector3::zeros(),
            Vector3::new(0.0, 0.3, 0.0),
            Vector3::new(0.2, 0.3, 0.1),
        ];
        let link = |node: usize, to: usize| RigidLink {
            node,
            to,
            lever: x0[node] - x0[to],
            rows: Vec::new(),
        };
        let links = [link(2, 1), link(1, 0)];
        let q = Rotation3::from_scaled_axis(Vector3::new(0.3, -0.9, 1.2)).into_inner();
        let shift = Vector3::new(0.1, -0.2, 0.05);
        let mut u = vec![shift, Vector3::zeros(), Vector3::zeros()];
        let mut r = vec![q, Matrix3::identity(), Matrix3::identity()];
        place_on_links(&links, &mut u, &mut r);
        for k in 1..3 {
            let want = q * x0[k] + shift - x0[k];
            assert!(
                (u[k] - want).norm() < 1e-14,
                "node {k}: {} against {want}",
                u[k]
            );
            assert!((r[k] - q).norm() < 1e-14);
        }
    }
}
