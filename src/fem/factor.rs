//! The stiffness factor and what its diagonal says (docs/method.md, "Checks on a static
//! solution"). faer's sparse Cholesky (AMD ordering) factors P K P^T = L L^T; the factor's
//! diagonal D_k = L_kk^2 is what is left of K's diagonal once the unknowns eliminated before
//! it have taken their share. A ratio K_ii / D_i far above 1 says that unknown i is nearly
//! a combination of the others: a mechanism the factorisation passed on round-off. NASTRAN
//! prints the same ratio and stops past PARAM MAXRATIO (default 1e7) unless PARAM BAILOUT
//! is -1 (its Quick Reference Guide, PARAM MAXRATIO).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, supernodal::SupernodalLltRef, CholeskySymbolicParams, LltRef,
    SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::SparseColMat;
use faer::{Conj, MatMut, Side};

/// NASTRAN's default PARAM MAXRATIO.
pub const MAXRATIO: f64 = 1e7;

/// A Cholesky factor of a symmetric positive definite sparse matrix.
pub struct Factor {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
}

/// Why a matrix has no Cholesky factor.
#[derive(Debug)]
pub enum NotFactored {
    /// A pivot was zero or negative: the matrix is singular or indefinite.
    NotPositive,
    /// The ordering or the memory for the factor failed.
    Failed(String),
}

impl Factor {
    /// Factors the lower triangle of `a`.
    pub fn new(a: &SparseColMat<usize, f64>) -> Result<Self, NotFactored> {
        let symbolic = factorize_symbolic_cholesky(
            a.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| NotFactored::Failed(format!("{e:?}")))?;
        let mut values = Vec::new();
        values
            .try_reserve_exact(symbolic.len_val())
            .map_err(|_| NotFactored::Failed("no memory for the factor".into()))?;
        values.resize(symbolic.len_val(), 0.0);
        let par = faer::get_global_parallelism();
        let mut mem = MemBuffer::try_new(
            symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()),
        )
        .map_err(|_| NotFactored::Failed("no memory for the factorisation".into()))?;
        symbolic
            .factorize_numeric_llt(
                &mut values,
                a.as_ref(),
                Side::Lower,
                Default::default(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .map_err(|_| NotFactored::NotPositive)?;
        Ok(Self { symbolic, values })
    }

    /// Solves A x = b for each column of `rhs`, in place.
    pub fn solve_in_place(&self, rhs: MatMut<'_, f64>) {
        let par = faer::get_global_parallelism();
        let mut mem = MemBuffer::new(
            self.symbolic
                .solve_in_place_scratch::<f64>(rhs.ncols(), par),
        );
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            par,
            MemStack::new(&mut mem),
        );
    }

    /// The factor's diagonal D (L_kk^2) of each unknown, in the matrix's own order.
    pub fn pivots(&self) -> Vec<f64> {
        let mut d = vec![0.0; self.symbolic.nrows()];
        for (k, l) in stored_diagonal(&self.symbolic, &self.values)
            .into_iter()
            .enumerate()
        {
            d[self.original(k)] = l * l;
        }
        d
    }

    /// The unknown of the matrix's own order at elimination step k.
    fn original(&self, k: usize) -> usize {
        match self.symbolic.perm() {
            Some(p) => p.arrays().0[k],
            None => k,
        }
    }
}

/// The stored diagonal of a factor in elimination order: L_kk for L L^T, D_k for L D L^T,
/// which faer keeps where L's diagonal stands in both. A simplicial column's first stored
/// row is its diagonal; a supernode's dense block starts with its diagonal block.
pub fn stored_diagonal(symbolic: &SymbolicCholesky<usize>, values: &[f64]) -> Vec<f64> {
    let n = symbolic.nrows();
    let mut out = Vec::with_capacity(n);
    match symbolic.raw() {
        SymbolicCholeskyRaw::Simplicial(s) => {
            for &p in &s.factor().col_ptr()[..n] {
                out.push(values[p]);
            }
        }
        SymbolicCholeskyRaw::Supernodal(s) => {
            let l = SupernodalLltRef::new(s, values);
            for i in 0..s.n_supernodes() {
                let block = l.supernode(i).val();
                for j in 0..block.ncols() {
                    out.push(block[(j, j)]);
                }
            }
        }
    }
    out
}

/// Unknowns whose ratio of matrix to factor diagonal passes `limit`, worst first: (unknown,
/// ratio). An unknown with no stiffness of its own (K_ii = 0) has no ratio.
pub fn excessive_ratios(diagonal: &[f64], pivots: &[f64], limit: f64) -> Vec<(usize, f64)> {
    let mut out: Vec<(usize, f64)> = diagonal
        .iter()
        .zip(pivots)
        .enumerate()
        .filter(|(_, (k, _))| **k > 0.0)
        .map(|(i, (k, d))| (i, k / d))
        .filter(|(_, r)| r.is_nan() || *r > limit)
        .collect();
    out.sort_by(|a, b| b.1.total_cmp(&a.1));
    out
}

/// The largest ratio of matrix to factor diagonal, and its unknown.
pub fn max_ratio(diagonal: &[f64], pivots: &[f64]) -> Option<(usize, f64)> {
    excessive_ratios(diagonal, pivots, f64::NEG_INFINITY)
        .first()
        .copied()
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    /// An arrow matrix: a hub (unknown 0) tied to n leaves. AMD eliminates the hub last,
    /// so each leaf keeps its own diagonal (ratio 1) and the hub is left with
    /// K_00 - sum a_i^2 / K_ii (the Schur complement), whatever the ordering chose.
    #[test]
    fn the_pivots_of_an_arrow_come_back_in_the_matrix_order() {
        let n = 40;
        let mut t = vec![Triplet::new(0, 0, 100.0)];
        let mut schur = 100.0;
        for i in 1..n {
            let (kii, a) = (2.0 + i as f64, 1.0 + 0.1 * i as f64);
            t.push(Triplet::new(i, i, kii));
            t.push(Triplet::new(i, 0, a));
            schur -= a * a / kii;
        }
        let k = SparseColMat::try_new_from_triplets(n, n, &t).unwrap();
        let f = Factor::new(&k).unwrap();
        let d = f.pivots();
        assert!(
            (d[0] - schur).abs() < 1e-12 * schur,
            "{} against {schur}",
            d[0]
        );
        for (i, di) in d.iter().enumerate().skip(1) {
            assert!((di - (2.0 + i as f64)).abs() < 1e-12, "leaf {i}: {di}");
        }
        // The solve agrees with the matrix: K x = b back.
        let b: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
        let mut x = faer::Mat::<f64>::from_fn(n, 1, |i, _| b[i]);
        f.solve_in_place(x.as_mut());
        let mut kx = vec![0.0; n];
        for tr in &t {
            kx[tr.row] += tr.val * x[(tr.col, 0)];
            if tr.row != tr.col {
                kx[tr.col] += tr.val * x[(tr.row, 0)];
            }
        }
        for i in 0..n {
            assert!(
                (kx[i] - b[i]).abs() < 1e-10,
                "{i}: {} against {}",
                kx[i],
                b[i]
            );
        }
    }

    /// A stiff spring k grounded through a soft one eps k: the pair is nearly a free rigid
    /// body. In either elimination order one pivot is left with eps k / (1 + eps) of a
    /// diagonal (1 + eps) k, the ratio (1 + eps) / eps; the pivots' product is the
    /// determinant eps k^2.
    #[test]
    fn a_stiff_spring_on_a_soft_one_shows_in_the_ratio_and_the_determinant() {
        let (k, eps) = (3.0e6, 1e-9);
        let diagonal = [k + eps * k, k];
        let t = [
            Triplet::new(0, 0, diagonal[0]),
            Triplet::new(1, 0, -k),
            Triplet::new(1, 1, diagonal[1]),
        ];
        let a = SparseColMat::try_new_from_triplets(2, 2, &t).unwrap();
        let d = Factor::new(&a).unwrap().pivots();
        let det = d[0] * d[1];
        assert!((det - eps * k * k).abs() < 1e-6 * eps * k * k, "{det}");
        let r = max_ratio(&diagonal, &d).unwrap();
        let expected = (1.0 + eps) / eps;
        assert!((r.1 - expected).abs() < 1e-6 * expected, "{r:?}");
        assert_eq!(excessive_ratios(&diagonal, &d, MAXRATIO).len(), 1);
        assert!(excessive_ratios(&diagonal, &d, 2.0 / eps).is_empty());
    }

    #[test]
    fn a_singular_matrix_is_not_factored() {
        let t = [
            Triplet::new(0, 0, 1.0),
            Triplet::new(1, 0, -1.0),
            Triplet::new(1, 1, 1.0),
        ];
        let a = SparseColMat::try_new_from_triplets(2, 2, &t).unwrap();
        assert!(matches!(Factor::new(&a), Err(NotFactored::NotPositive)));
    }
}
