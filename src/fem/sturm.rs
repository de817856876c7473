//! The Sturm check of a modal solution (issue 3): how many eigenvalues of K x = lambda M x
//! lie below a shift sigma, from the inertia of K - sigma M. An LDL^T factorisation is a
//! congruence, so by Sylvester's law of inertia the negative pivots of D count the negative
//! eigenvalues of K - sigma M, which are the pencil's eigenvalues below sigma (M positive
//! semi-definite: a massless direction is an infinite eigenvalue, positive in K - sigma M).
//! Counted just above the highest mode found, it says whether any mode below was missed,
//! as NASTRAN's Lanczos checks its band.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymmetricOrdering,
};
use faer::{Par, Side};
use nalgebra::DMatrix;

use super::modal::SymSparse;
use super::FemError;

/// The check's outcome: the shift, the eigenvalues below it, and the modes found there.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SturmCheck {
    pub shift: f64,
    pub below: usize,
    pub found: usize,
}

impl SturmCheck {
    /// No mode below the shift was missed.
    pub fn complete(&self) -> bool {
        self.below == self.found
    }
}

/// The shift just above the highest eigenvalue found, where a repeated pair would still
/// count both.
pub fn shift_above(highest: f64) -> f64 {
    highest + 1e-6 * highest.abs().max(1.0)
}

/// The eigenvalues of the sparse pencil below `sigma`: the negative pivots of K - sigma M,
/// factorised by faer's sparse LDL^T (AMD ordering, no pivoting: a pivot that vanishes,
/// sigma on an eigenvalue, is an error).
pub fn sparse_below(k: &SymSparse, m: &SymSparse, sigma: f64) -> Result<usize, FemError> {
    let n = k.n;
    let fail = |what: String| FemError::Model(format!("Sturm count at {sigma:e}: {what}"));
    let a = k.lower_plus(m, -sigma);
    let symbolic = factorize_symbolic_cholesky(
        a.symbolic(),
        Side::Lower,
        SymmetricOrdering::Amd,
        CholeskySymbolicParams::default(),
    )
    .map_err(|e| fail(format!("{e:?}")))?;
    let mut values = vec![0.0; symbolic.len_val()];
    let par = Par::rayon(0);
    let mut mem =
        MemBuffer::new(symbolic.factorize_numeric_ldlt_scratch::<f64>(par, Default::default()));
    symbolic
        .factorize_numeric_ldlt(
            &mut values,
            a.as_ref(),
            Side::Lower,
            LdltRegularization::default(),
            par,
            MemStack::new(&mut mem),
            Default::default(),
        )
        .map_err(|e| fail(format!("{e:?}")))?;
    let pivots = super::factor::stored_diagonal(&symbolic, &values);
    if pivots.len() != n {
        return Err(fail(format!("{} pivots for {n} unknowns", pivots.len())));
    }
    if let Some(p) = pivots.iter().find(|p| !p.is_finite() || **p == 0.0) {
        return Err(fail(format!(
            "a pivot is {p}: the shift sits on an eigenvalue"
        )));
    }
    Ok(pivots.iter().filter(|&&p| p < 0.0).count())
}

/// The same for a dense pencil: the negative eigenvalues of K - sigma M.
pub fn dense_below(k: &DMatrix<f64>, m: &DMatrix<f64>, sigma: f64) -> usize {
    let a = k - m * sigma;
    let a = (&a + a.transpose()) * 0.5;
    a.symmetric_eigenvalues()
        .iter()
        .filter(|&&e| e < 0.0)
        .count()
}
