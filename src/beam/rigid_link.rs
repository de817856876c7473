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
/// positions. Links are taken in the model's order, so a link hung from a linked node
/// follows it.
pub fn place_on_links(links: &[RigidLink], u: &mut [Vector3<f64>], r: &mut [Matrix3<f64>]) {
    for link in links {
        u[link.node] = u[link.to] + r[link.to] * link.lever - link.lever;
        r[link.node] = r[link.to];
    }
}
