//! Linear statics: K_ff u_f = P_f by a sparse Cholesky factorisation (faer, fill-reducing
//! ordering) shared by every subcase; displacements back in the g-set (CD components), SPC
//! forces, and the balance of applied load against reaction.

use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};

use super::assembly::Triplets;
use super::loads::{load_vector, resultant};
use super::solve::{dof_name, Assembled};
use super::FemError;
use crate::bdf::Deck;

/// One subcase's answer.
#[derive(Clone, Debug)]
pub struct StaticSolution {
    pub subcase: u32,
    pub load_set: u32,
    /// g-set displacements, CD components.
    pub u: Vec<f64>,
    /// Resultant of the applied loads about the basic origin (Fx, Fy, Fz, Mx, My, Mz).
    pub applied: [f64; 6],
    /// Forces of constraint at the SPC'd degrees of freedom (g-set, zero elsewhere).
    pub spc_force: Vec<f64>,
    /// Their resultant about the basic origin.
    pub spc_resultant: [f64; 6],
}

/// K_ff as a faer matrix (lower triangle) from g-set triplets.
fn reduced_matrix(a: &Assembled, k: &Triplets) -> Result<SparseColMat<usize, f64>, FemError> {
    let r = &a.reduction;
    Ok(super::sparse::compress(r.n_f(), |f| {
        r.reduce_each(k, |i, j, v| {
            if i >= j {
                f(i, j, v)
            }
        })
    })
    .into_faer())
}

/// The degrees of freedom that dominate the null space of a singular stiffness: a few steps
/// of inverse iteration on K + eps I, whose factorisation succeeds where K's fails.
fn mechanism(deck: &Deck, a: &Assembled, k: &SparseColMat<usize, f64>) -> String {
    let n = k.nrows();
    let diag_max = (0..n)
        .map(|j| k.as_ref().get(j, j).copied().unwrap_or(0.0).abs())
        .fold(0.0, f64::max);
    let mut t: Vec<Triplet<usize, usize, f64>> = Vec::new();
    for j in 0..n {
        for (i, v) in k.as_ref().row_idx_of_col(j).zip(k.as_ref().val_of_col(j)) {
            t.push(Triplet::new(i, j, *v));
        }
        t.push(Triplet::new(j, j, 1e-8 * diag_max.max(1e-300)));
    }
    let Ok(kr) = SparseColMat::try_new_from_triplets(n, n, &t) else {
        return String::new();
    };
    let Ok(llt) = kr.sp_cholesky(Side::Lower) else {
        return "the stiffness is indefinite (a negative stiffness)".into();
    };
    let mut x = Mat::<f64>::from_fn(n, 1, |i, _| 1.0 + ((i * 7919) % 13) as f64 / 13.0);
    for _ in 0..4 {
        llt.solve_in_place(x.as_mut());
        let norm = (0..n).map(|i| x[(i, 0)] * x[(i, 0)]).sum::<f64>().sqrt();
        for i in 0..n {
            x[(i, 0)] /= norm;
        }
    }
    let mut big: Vec<(f64, usize)> = (0..n).map(|i| (x[(i, 0)].abs(), i)).collect();
    big.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(std::cmp::Ordering::Equal));
    let top = big[0].0;
    let names: Vec<String> = big
        .iter()
        .take_while(|b| b.0 > 0.2 * top)
        .take(8)
        .map(|b| dof_name(deck, a.reduction.f_dofs[b.1]))
        .collect();
    format!(
        "the model is a mechanism (singular stiffness); it moves freely at {}",
        names.join(", ")
    )
}

/// Solves every subcase of the deck that uses the assembled model's constraints.
pub fn solve(
    deck: &Deck,
    a: &Assembled,
    subcases: &[u32],
) -> Result<Vec<StaticSolution>, FemError> {
    let mut loads = Vec::new();
    let mut ids = Vec::new();
    for &sc in subcases {
        let sid = deck
            .case
            .selection(sc, "LOAD")
            .ok_or_else(|| FemError::Model(format!("subcase {sc} selects no LOAD")))?;
        loads.push(load_vector(deck, &a.frames, sid, &a.m).map_err(|e| e.located(deck))?);
        ids.push((sc, sid));
    }
    let mut out = solve_loads(deck, a, loads)?;
    for (s, (sc, sid)) in out.iter_mut().zip(ids) {
        s.subcase = sc;
        s.load_set = sid;
    }
    Ok(out)
}

/// Solves for g-set load vectors (CD components) with one factorisation; the subcase and
/// load-set ids of the answers are left 0.
pub fn solve_loads(
    deck: &Deck,
    a: &Assembled,
    loads: Vec<Vec<f64>>,
) -> Result<Vec<StaticSolution>, FemError> {
    super::with_factor_parallelism(a.reduction.n_f(), || solve_loads_with(deck, a, loads))
}

fn solve_loads_with(
    deck: &Deck,
    a: &Assembled,
    loads: Vec<Vec<f64>>,
) -> Result<Vec<StaticSolution>, FemError> {
    let n = a.reduction.n_f();
    let k = reduced_matrix(a, &a.k)?;
    let llt = match k.sp_cholesky(Side::Lower) {
        Ok(l) => l,
        Err(_) => return Err(FemError::Model(mechanism(deck, a, &k))),
    };
    // Enforced displacements: P_f = T^T (P - K u_e).
    let ke: Option<Vec<f64>> = (!a.reduction.enforced.is_empty()).then(|| {
        let mut v = vec![0.0; a.reduction.n_g];
        for &(i, j, kv) in &a.k {
            v[i] += kv * a.reduction.enforced[j];
        }
        v
    });
    let mut rhs = Mat::<f64>::zeros(n, loads.len());
    for (c, p) in loads.iter().enumerate() {
        let pe: Vec<f64> = match &ke {
            Some(ke) => p.iter().zip(ke).map(|(a, b)| a - b).collect(),
            None => p.clone(),
        };
        for (i, v) in a.reduction.reduce_vector(&pe).into_iter().enumerate() {
            rhs[(i, c)] = v;
        }
    }
    llt.solve_in_place(rhs.as_mut());
    let mut out = Vec::new();
    for (c, p) in loads.into_iter().enumerate() {
        let uf: Vec<f64> = (0..n).map(|i| rhs[(i, c)]).collect();
        let u = a.reduction.expand(&uf);
        // Constraint forces: K u - P at the constrained degrees of freedom.
        let mut ku = vec![0.0; u.len()];
        for &(i, j, v) in &a.k {
            ku[i] += v * u[j];
        }
        let r: Vec<f64> = ku.iter().zip(&p).map(|(a, b)| a - b).collect();
        let mut q = vec![0.0; u.len()];
        for &(d, _) in &a.reduction.spc {
            q[d] = r[d];
        }
        for &d in &a.reduction.autospc {
            q[d] = r[d];
        }
        // What rigid elements carry from their dependent grids into the supports.
        for &(m, s, c) in &a.reduction.spc_terms {
            q[s] += c * r[m];
        }
        let applied = resultant(deck, &a.frames, &p);
        let spc_resultant = resultant(deck, &a.frames, &q);
        out.push(StaticSolution {
            subcase: 0,
            load_set: 0,
            u,
            applied,
            spc_force: q,
            spc_resultant,
        });
    }
    Ok(out)
}
