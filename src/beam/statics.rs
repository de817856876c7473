//! Linear statics of a beam model: elements assembled over the members' nodes (basic
//! components, six per node; the exact element of [`super::element::flexibility_stiffness`],
//! Timoshenko where the model carries shear stiffness), nodal forces and moments, and the model's constraints by
//! Lagrange multipliers (the dissertation's eq. 3.4). The saddle-point system
//! [K C^T; C 0] [u; lambda] = [P; 0] is solved by the null-space method: u = Z q with Z an
//! orthonormal basis of C's null space, (Z^T K Z) q = Z^T P by Cholesky, then the
//! multipliers from C^T lambda = P - K u. A mechanism shows up as a Z^T K Z that is not
//! positive definite, and is named.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector, Matrix3, Matrix6};

use super::constraints::{
    constraint_rows, describe, lever_map, null_space, ConstraintRows, COMPONENT,
};
use super::element::{flexibility_stiffness, Section};
use fem2beam_converters::beam_model::{BeamModel, Constraint};

/// The assembled beam model: node ids (each once, in order of first appearance; members
/// that share a node id are joined there), stiffness (six basic components per node in the
/// order of `ids`) and the constraint rows.
pub struct BeamAssembly {
    pub ids: Vec<u32>,
    pub k: DMatrix<f64>,
    pub constraints: ConstraintRows,
    /// An orthonormal basis of the motions the constraints allow.
    pub z: DMatrix<f64>,
    slot: HashMap<u32, usize>,
}

impl BeamAssembly {
    /// The position of a node id in `ids`.
    pub fn index(&self, id: u32) -> Result<usize, String> {
        self.slot
            .get(&id)
            .copied()
            .ok_or(format!("node {id} is not in the model"))
    }
}

/// x_node - x_to: the lever of a tie between the two nodes (zero where either is unknown,
/// which the constraint rows then name).
fn lever(model: &BeamModel, node: u32, to: u32) -> [f64; 3] {
    let at = |id: u32| model.node(id).map(|n| n.position);
    match (at(node), at(to)) {
        (Some(a), Some(b)) => std::array::from_fn(|k| a[k] - b[k]),
        _ => [0.0; 3],
    }
}

/// What one constraint applies to its node (basic components; for a relative constraint,
/// `to` receives the opposite, and for a rigid link also the opposite force's moment about
/// `to`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Reaction {
    pub constraint: String,
    pub node: u32,
    /// The node a relative constraint ties `node` to; it receives `-load` (and, for a rigid
    /// link, the moment of `-load`'s force about it).
    pub to: Option<u32>,
    pub load: [f64; 6],
}

/// A static solution: displacements and rotations per node id, and the constraints' loads.
#[derive(Debug)]
pub struct BeamStatics {
    pub displacements: Vec<(u32, [f64; 6])>,
    pub reactions: Vec<Reaction>,
}

impl BeamStatics {
    /// The displacement and rotation of one node.
    pub fn at(&self, id: u32) -> Option<[f64; 6]> {
        self.displacements
            .iter()
            .find(|(n, _)| *n == id)
            .map(|x| x.1)
    }
}

/// Assembles the elements and the constraint rows.
pub fn assemble(model: &BeamModel) -> Result<BeamAssembly, String> {
    super::check::check_model(model)?;
    let mut ids = Vec::new();
    let mut slot = HashMap::new();
    // A node shared by two members (at one place: check_model) is one node.
    for m in &model.members {
        for n in &m.nodes {
            if slot.contains_key(&n.id) {
                continue;
            }
            slot.insert(n.id, ids.len());
            ids.push(n.id);
        }
    }
    let index = |id: u32| {
        slot.get(&id)
            .copied()
            .ok_or(format!("node {id} is not in the model"))
    };
    let n = 6 * ids.len();
    let mut k = DMatrix::zeros(n, n);
    for m in &model.members {
        for e in &m.elements {
            let a = m.nodes.iter().find(|x| x.id == e.nodes[0]).ok_or(format!(
                "member {}: element node {} is not among its nodes",
                m.name, e.nodes[0]
            ))?;
            let frame = Matrix3::from_fn(|i, j| a.frame[i][j]);
            let ke = flexibility_stiffness(&Section::of(e), e.length, &frame).ok_or(format!(
                "member {}: element {}-{}: the section stiffness is singular or a shear stiffness is not positive",
                m.name, e.nodes[0], e.nodes[1]
            ))?;
            let (ia, ib) = (index(e.nodes[0])?, index(e.nodes[1])?);
            for (p, gp) in [(0, ia), (1, ib)] {
                for (q, gq) in [(0, ia), (1, ib)] {
                    let mut v = k.view_mut((6 * gp, 6 * gq), (6, 6));
                    v += ke.view((6 * p, 6 * q), (6, 6));
                }
            }
        }
    }
    // Spring supports stiffen their node (basic components, as the assembly's); a spring to
    // another node acts on d = q_node + A q_to (A carries `to`'s motion to the node, see
    // `lever_map`): K_nn += K, K_nt += K A, K_tn += A^T K, K_tt += A^T K A.
    for c in &model.constraints {
        if let Constraint::Spring {
            node,
            to,
            stiffness,
        } = c
        {
            let name = describe(c);
            let i = index(*node).map_err(|e| format!("{name}: {e}"))?;
            let ks = Matrix6::from_fn(|r, c| stiffness[r][c]);
            let mut v = k.view_mut((6 * i, 6 * i), (6, 6));
            v += ks;
            if let Some(t) = to {
                let j = index(*t).map_err(|e| format!("{name}: {e}"))?;
                let am = lever_map(&lever(model, *node, *t));
                for (p, q, block) in [
                    (i, j, ks * am),
                    (j, i, am.transpose() * ks),
                    (j, j, am.transpose() * ks * am),
                ] {
                    let mut v = k.view_mut((6 * p, 6 * q), (6, 6));
                    v += block;
                }
            }
        }
    }
    // Finite numbers can still overflow in the products (a stiffness of 1e308 over a short
    // element); an eigen-solver fed an infinity does not come back, so stop here.
    if k.iter().any(|v| !v.is_finite()) {
        return Err(
            "the assembled stiffness overflows: a stiffness or length in the model is out of range"
                .into(),
        );
    }
    let constraints = constraint_rows(model, &index, n)?;
    let z = null_space(&constraints.c);
    Ok(BeamAssembly {
        ids,
        k,
        constraints,
        z,
        slot,
    })
}

/// Z^T K Z, factored; a mechanism or an indefinite section is an error naming the node and
/// component that moves most in the offending direction.
pub fn reduced_cholesky(
    asm: &BeamAssembly,
) -> Result<nalgebra::Cholesky<f64, nalgebra::Dyn>, String> {
    let kr = asm.z.transpose() * &asm.k * &asm.z;
    let kr = (&kr + kr.transpose()) * 0.5;
    if kr.iter().any(|v| !v.is_finite()) {
        return Err("the stiffness overflows: a number in the model is out of range".into());
    }
    if let Some(ch) = kr.clone().cholesky() {
        return Ok(ch);
    }
    let eig = kr.symmetric_eigen();
    let (low, value) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .fold(
            (0, f64::INFINITY),
            |a, (i, &v)| if v < a.1 { (i, v) } else { a },
        );
    let top = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
    let u = &asm.z * eig.eigenvectors.column(low);
    let d = u.iamax();
    let (node, comp) = (asm.ids[d / 6], COMPONENT[d % 6]);
    Err(if value < -1e-9 * top {
        format!(
            "the beam model's stiffness is not positive definite; the worst direction moves node {node} {comp} most (check the section stiffness near it)"
        )
    } else {
        format!(
            "the beam model is a mechanism: node {node} {comp} moves without straining any element; add a constraint that holds it"
        )
    })
}

/// A beam model assembled and factored once, for many load cases (a trim iteration).
pub struct Factored {
    pub asm: BeamAssembly,
    chol: nalgebra::Cholesky<f64, nalgebra::Dyn>,
}

impl Factored {
    pub fn new(model: &BeamModel) -> Result<Factored, String> {
        let asm = assemble(model)?;
        let chol = reduced_cholesky(&asm)?;
        Ok(Factored { asm, chol })
    }

    /// The load vector (six basic components per node, in the order of `asm.ids`) of
    /// nodal forces and moments.
    pub fn load_vector(&self, loads: &[(u32, [f64; 6])]) -> Result<DVector<f64>, String> {
        let mut p = DVector::zeros(self.asm.k.nrows());
        for (id, f) in loads {
            let i = self.asm.index(*id)?;
            for c in 0..6 {
                p[6 * i + c] += f[c];
            }
        }
        Ok(p)
    }

    /// u = Z (Z^T K Z)^-1 Z^T p.
    pub fn displacements(&self, p: &DVector<f64>) -> DVector<f64> {
        let z = &self.asm.z;
        z * self.chol.solve(&(z.transpose() * p))
    }
}

/// Displacements and rotations for one load case: nodal forces and moments, basic.
pub fn solve(model: &BeamModel, loads: &[(u32, [f64; 6])]) -> Result<BeamStatics, String> {
    let f = Factored::new(model)?;
    let p = f.load_vector(loads)?;
    let u = f.displacements(&p);
    let asm = f.asm;
    // C^T lambda = P - K u: the multipliers, by least squares on C's independent rows.
    let c = &asm.constraints.c;
    let residual = &p - &asm.k * &u;
    let lambda = if c.nrows() == 0 {
        DVector::zeros(0)
    } else {
        (c * c.transpose())
            .cholesky()
            .ok_or("the constraint rows are dependent")?
            .solve(&(c * residual))
    };
    let mut reactions: Vec<Reaction> = model
        .constraints
        .iter()
        .map(|con| Reaction {
            constraint: describe(con),
            node: con.parts().0,
            to: con.parts().1,
            load: [0.0; 6],
        })
        .collect();
    for (r, &ci) in asm.constraints.owner.iter().enumerate() {
        // Row r ties component k of the constraint's node; its multiplier is the load the
        // structure puts on the constraint, so the constraint puts -lambda on the node.
        let k = asm
            .constraints
            .c
            .row(r)
            .iter()
            .position(|&v| v != 0.0)
            .unwrap_or(0)
            % 6;
        reactions[ci].load[k] = -lambda[r];
    }
    // A spring puts -K d on its node, d its motion (less its other node's carried to it).
    for (r, con) in reactions.iter_mut().zip(&model.constraints) {
        if let Constraint::Spring {
            node,
            to,
            stiffness,
        } = con
        {
            let i = asm.index(*node)?;
            let mut d: nalgebra::Vector6<f64> = u.fixed_rows::<6>(6 * i).into_owned();
            if let Some(t) = to {
                let j = asm.index(*t)?;
                d += lever_map(&lever(model, *node, *t)) * u.fixed_rows::<6>(6 * j);
            }
            r.load = std::array::from_fn(|a| -(0..6).map(|b| stiffness[a][b] * d[b]).sum::<f64>());
        }
    }
    let displacements = asm
        .ids
        .iter()
        .enumerate()
        .map(|(i, &id)| (id, std::array::from_fn(|c| u[6 * i + c])))
        .collect();
    Ok(BeamStatics {
        displacements,
        reactions,
    })
}
