//! Nodal constraints as the rows of a constraint matrix C, C u = 0 (the dissertation's eqs. 3.3
//! and 3.14, linearised). The beam solver's degrees of freedom are basic components, so the
//! direction cosines D^bw of eq. 3.13 are already applied: a relative constraint is
//! u_node - u_to = 0 component by component, and a rigid link between nodes apart is
//! u_node - u_to - theta_to x r = 0, theta_node - theta_to = 0 with r = x_node - x_to (the
//! small-rotation form of a rigid lever; docs/method.md, "Members off the axis"). Statics
//! border K with C (eq. 3.4); modes work in the null space of C, which is the same
//! Lagrange-multiplier problem with the multipliers eliminated.

use nalgebra::DMatrix;

use fem2beam_converters::beam_model::{BeamModel, Constraint};

/// NASTRAN's names of the six components.
pub const COMPONENT: [&str; 6] = ["T1", "T2", "T3", "R1", "R2", "R3"];

/// The constraint matrix over the assembly's degrees of freedom (six per node, in the order
/// of the node ids), one row per tied component, with a label naming each row.
pub struct ConstraintRows {
    pub c: DMatrix<f64>,
    pub labels: Vec<String>,
    /// For each row, the constraint it belongs to (its index in the model's list).
    pub owner: Vec<usize>,
}

/// A readable name for a constraint, as in error messages.
pub fn describe(c: &Constraint) -> String {
    match c.parts() {
        (n, None, 0) => format!("spring at node {n}"),
        (n, Some(t), 0) => format!("spring from node {t} to node {n}"),
        (n, None, _) if matches!(c, Constraint::Held { .. }) => {
            let code: String = (1..=6u8)
                .filter(|&k| c.held()[k as usize - 1])
                .map(|k| char::from(b'0' + k))
                .collect();
            format!("node {n} held in {code}")
        }
        (n, None, 6) => format!("clamped node {n}"),
        (n, None, _) => format!("pinned node {n}"),
        (n, Some(t), 6) if matches!(c, Constraint::Rigid { .. }) => {
            format!("rigid link from node {t} to node {n}")
        }
        (n, Some(t), 6) => format!("clamped node {n} to node {t}"),
        (n, Some(t), _) => format!("pinned node {n} to node {t}"),
    }
}

/// Builds C. Refuses unknown nodes, a node tied to itself, relative constraints other than a
/// rigid link between nodes that are not collocated (tolerance 1e-6 of the model's extent),
/// and rows that repeat what earlier rows already hold (a redundant constraint makes the
/// bordered system singular, so it is named instead).
pub fn constraint_rows(
    model: &BeamModel,
    index: &dyn Fn(u32) -> Result<usize, String>,
    ndof: usize,
) -> Result<ConstraintRows, String> {
    let positions: Vec<(u32, [f64; 3])> = model
        .members
        .iter()
        .flat_map(|m| m.nodes.iter().map(|n| (n.id, n.position)))
        .collect();
    // The model's extent: the diagonal of its bounding box.
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for (_, p) in &positions {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let extent = if positions.is_empty() {
        0.0
    } else {
        dist(&lo, &hi)
    };
    let position = |id: u32| positions.iter().find(|p| p.0 == id).map(|p| p.1);
    let mut rows: Vec<Vec<(usize, f64)>> = Vec::new();
    let mut labels = Vec::new();
    let mut owner = Vec::new();
    for (ci, c) in model.constraints.iter().enumerate() {
        let (node, to, _) = c.parts();
        let name = describe(c);
        let rigid = matches!(c, Constraint::Rigid { .. });
        // A spring between two nodes acts through a lever too (see [`lever_map`]).
        let apart_ok = rigid || matches!(c, Constraint::Spring { .. });
        // The lever r = x_node - x_to of a rigid link; zero for collocated ties.
        let mut lever = [0.0; 3];
        let i = index(node).map_err(|e| format!("{name}: {e}"))?;
        let j = match to {
            None => None,
            Some(t) if t == node => return Err(format!("{name}: a node cannot be tied to itself")),
            Some(t) => {
                let j = index(t).map_err(|e| format!("{name}: {e}"))?;
                let (a, b) = (position(node), position(t));
                if let (Some(a), Some(b)) = (a, b) {
                    let d = dist(&a, &b);
                    if !apart_ok && d > 1e-6 * extent.max(f64::MIN_POSITIVE) {
                        return Err(format!(
                            "{name}: the nodes are {d:.6e} apart; a relative constraint ties collocated nodes (a `rigid` link ties nodes apart)"
                        ));
                    }
                    if rigid {
                        lever = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
                    }
                }
                Some(j)
            }
        };
        // Row k ties component k of q_node + A q_to (A = -I for a tie of collocated nodes,
        // the lever's map for a rigid link).
        let a = lever_map(&lever);
        let held = c.held();
        for (k, comp) in COMPONENT.iter().enumerate().filter(|(k, _)| held[*k]) {
            let mut row = vec![(6 * i + k, 1.0)];
            if let Some(j) = j {
                row.extend(
                    (0..6)
                        .filter(|&c| a[(k, c)] != 0.0)
                        .map(|c| (6 * j + c, a[(k, c)])),
                );
            }
            rows.push(row);
            labels.push(format!("{name}, {comp}"));
            owner.push(ci);
        }
    }
    let mut c = DMatrix::zeros(rows.len(), ndof);
    for (r, row) in rows.iter().enumerate() {
        for &(d, v) in row {
            c[(r, d)] += v;
        }
    }
    if let Some(r) = first_dependent_row(&c) {
        return Err(format!(
            "{}: this component is already held by the constraints before it; remove the repeat",
            labels[r]
        ));
    }
    Ok(ConstraintRows { c, labels, owner })
}

/// An orthonormal basis of the null space of C: the motions the constraints allow. Degrees
/// of freedom that no row touches are free as they are (identity columns); only the touched
/// ones need an eigen-decomposition of their block of C^T C.
pub fn null_space(c: &DMatrix<f64>) -> DMatrix<f64> {
    let n = c.ncols();
    let touched: Vec<usize> = (0..n)
        .filter(|&j| c.column(j).iter().any(|&v| v != 0.0))
        .collect();
    if touched.is_empty() {
        // An unconstrained (free-flying) model: every motion is allowed.
        return DMatrix::identity(n, n);
    }
    let block = c.select_columns(&touched);
    let eig = (block.transpose() * &block).symmetric_eigen();
    let top = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
    let keep: Vec<usize> = (0..touched.len())
        .filter(|&k| eig.eigenvalues[k] <= 1e-10 * top)
        .collect();
    let free = n - touched.len();
    let mut z = DMatrix::zeros(n, free + keep.len());
    let mut col = 0;
    for j in 0..n {
        if touched.binary_search(&j).is_err() {
            z[(j, col)] = 1.0;
            col += 1;
        }
    }
    for &k in &keep {
        for (a, &j) in touched.iter().enumerate() {
            z[(j, col)] = eig.eigenvectors[(a, k)];
        }
        col += 1;
    }
    z
}

/// The first row of `c` that lies in the span of the rows before it (modified Gram-Schmidt).
fn first_dependent_row(c: &DMatrix<f64>) -> Option<usize> {
    let mut basis: Vec<nalgebra::DVector<f64>> = Vec::new();
    for r in 0..c.nrows() {
        let mut v = c.row(r).transpose();
        let scale = v.norm();
        for b in &basis {
            let p = b.dot(&v);
            v -= b * p;
        }
        let left = v.norm();
        if left <= 1e-10 * scale {
            return Some(r);
        }
        basis.push(v / left);
    }
    None
}

/// The map A from `to`'s (u, theta) to minus its motion carried rigidly to a point `lever`
/// from it: -(u + theta x lever, theta) = A (u, theta), with theta x r = -`[r]x` theta. A tie
/// through a lever measures node - carried = q_node + A q_to.
pub fn lever_map(lever: &[f64; 3]) -> nalgebra::Matrix6<f64> {
    let [x, y, z] = *lever;
    // [r]x, the cross-product matrix: [r]x v = r x v.
    let r = nalgebra::Matrix3::new(0.0, -z, y, z, 0.0, -x, -y, x, 0.0);
    let mut a = -nalgebra::Matrix6::identity();
    a.fixed_view_mut::<3, 3>(0, 3).copy_from(&r);
    a
}

fn dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_repeated_row_is_found_and_the_null_space_is_orthonormal() {
        // Row 2 is row 0 minus row 1: dependent.
        let c = DMatrix::from_row_slice(3, 4, &[1., 0., 0., 0., 0., 1., 0., 0., 1., -1., 0., 0.]);
        assert_eq!(first_dependent_row(&c), Some(2));
        let c = c.rows(0, 2).into_owned();
        assert_eq!(first_dependent_row(&c), None);
        let z = null_space(&c);
        assert_eq!(z.ncols(), 2);
        assert!((&c * &z).norm() < 1e-12);
        assert!((z.transpose() * &z - DMatrix::identity(2, 2)).norm() < 1e-12);
    }
}
