//! Real modes of K phi = lambda M phi on the f-set. Small models are solved dense: with
//! C = K + s M positive definite (s > 0 small), C = L L^T and the symmetric standard problem
//! L^-1 M L^-T y = theta y gives lambda = 1/theta - s; rigid-body modes come out with lambda
//! near zero, massless degrees of freedom with theta = 0 (dropped).

use nalgebra::{DMatrix, DVector};

use super::FemError;

/// One mode: eigenvalue (rad/s)^2, frequency, and the mass-normalised f-set shape.
#[derive(Clone, Debug)]
pub struct Mode {
    pub eigenvalue: f64,
    pub frequency_hz: f64,
    pub shape: DVector<f64>,
}

/// The lowest `n` modes (or fewer), dense.
pub fn dense_modes(k: &DMatrix<f64>, m: &DMatrix<f64>, n: usize) -> Result<Vec<Mode>, FemError> {
    if k.iter().chain(m.iter()).any(|v| !v.is_finite()) {
        return Err(FemError::Model(
            "the stiffness or mass is not finite: a number in the model is out of range".into(),
        ));
    }
    let (tk, tm) = (k.trace(), m.trace());
    if tm.is_nan() || tm <= 0.0 {
        return Err(FemError::Model(
            "the model has no mass on its free degrees of freedom".into(),
        ));
    }
    // K's scale over M's: the shift's scale. Out of floating-point range (masses of 1e-308
    // against stiffnesses of 1e5) the shift loop below never ended.
    let scale = tk / tm;
    if !scale.is_finite() || scale <= 0.0 {
        return Err(FemError::Model(format!(
            "the stiffness's trace over the mass's is {scale:.3e}: the masses and stiffnesses are too far apart for double precision (check the mass factor WTMASS and the units)"
        )));
    }
    let mut s = 1e-8 * scale;
    let chol = loop {
        let c = k + m * s;
        if let Some(ch) = c.cholesky() {
            break ch;
        }
        s *= 100.0;
        if s.is_nan() || s > scale {
            return Err(FemError::Model(
                "K + s M is not positive definite: the stiffness has a negative direction".into(),
            ));
        }
    };
    let l = chol.l();
    let linv = l
        .clone()
        .try_inverse()
        .ok_or_else(|| FemError::Model("singular factor".into()))?;
    let a = &linv * m * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    // nalgebra's iteration does not end on a NaN.
    if a.iter().any(|v| !v.is_finite()) {
        return Err(FemError::Model(
            "the mass-normalised system is not finite: the masses and stiffnesses are too far apart for double precision".into(),
        ));
    }
    let eig = a.symmetric_eigen();
    let mut idx: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    idx.sort_by(|&i, &j| {
        eig.eigenvalues[j]
            .partial_cmp(&eig.eigenvalues[i])
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let theta_max = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
    let mut out = Vec::new();
    for i in idx {
        let theta = eig.eigenvalues[i];
        if theta <= 1e-12 * theta_max || out.len() >= n {
            break;
        }
        let lambda = 1.0 / theta - s;
        let mut x = linv.transpose() * eig.eigenvectors.column(i);
        let gm = (x.transpose() * m * &x)[(0, 0)];
        x /= gm.sqrt();
        out.push(Mode {
            eigenvalue: lambda,
            frequency_hz: lambda.max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
            shape: x,
        });
    }
    Ok(out)
}

/// A symmetric sparse matrix stored whole (both triangles), column by column.
pub struct SymSparse {
    pub n: usize,
    col_ptr: Vec<usize>,
    rows: Vec<u32>,
    vals: Vec<f64>,
}

impl SymSparse {
    /// From triplets over both triangles (duplicates add up).
    pub fn from_triplets(n: usize, t: &[(usize, usize, f64)]) -> SymSparse {
        Self::from_compressed(crate::fem::sparse::compress(n, |f| {
            t.iter().for_each(|&(i, j, v)| f(i, j, v))
        }))
    }
    /// T^T A T of a g-set matrix, streamed through the constraint reduction (no
    /// intermediate list of reduced triplets).
    pub fn reduced(r: &crate::fem::constraints::Reduction, a: &[(usize, usize, f64)]) -> SymSparse {
        Self::from_compressed(crate::fem::sparse::compress(r.n_f(), |f| {
            r.reduce_each(a, f)
        }))
    }
    fn from_compressed(c: crate::fem::sparse::Compressed) -> SymSparse {
        SymSparse {
            n: c.n,
            col_ptr: c.col_ptr,
            rows: c.rows.into_iter().map(|i| i as u32).collect(),
            vals: c.vals,
        }
    }
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for (j, &xj) in x.iter().enumerate() {
            if xj == 0.0 {
                continue;
            }
            for k in self.col_ptr[j]..self.col_ptr[j + 1] {
                y[self.rows[k] as usize] += self.vals[k] * xj;
            }
        }
    }
    pub fn trace(&self) -> f64 {
        (0..self.n)
            .map(|j| {
                (self.col_ptr[j]..self.col_ptr[j + 1])
                    .filter(|&k| self.rows[k] as usize == j)
                    .map(|k| self.vals[k])
                    .sum::<f64>()
            })
            .sum()
    }
    /// The lower triangle of self + s other, for faer's factorisations.
    pub(crate) fn lower_plus(
        &self,
        other: &SymSparse,
        s: f64,
    ) -> faer::sparse::SparseColMat<usize, f64> {
        crate::fem::sparse::compress(self.n, |f| {
            for (m, factor) in [(self, 1.0), (other, s)] {
                for j in 0..m.n {
                    for k in m.col_ptr[j]..m.col_ptr[j + 1] {
                        let i = m.rows[k] as usize;
                        if i >= j {
                            f(i, j, m.vals[k] * factor);
                        }
                    }
                }
            }
        })
        .into_faer()
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The lowest `n` modes of a large model: shift-invert Lanczos on (K + s M)^-1 M in the M
/// inner product, with full reorthogonalisation, restarted with a longer basis until every
/// wanted Ritz pair has a residual below 1e-8 relative.
pub fn sparse_modes(k: &SymSparse, m: &SymSparse, n: usize) -> Result<Vec<Mode>, FemError> {
    use faer::linalg::solvers::Solve;
    let size = k.n;
    let n = n.min(size);
    let (tk, tm) = (k.trace(), m.trace());
    if tm.is_nan() || tm <= 0.0 {
        return Err(FemError::Model(
            "the model has no mass on its free degrees of freedom".into(),
        ));
    }
    let mut s = 1e-8 * tk / tm;
    let llt = loop {
        let c = k.lower_plus(m, s);
        match c.sp_cholesky(faer::Side::Lower) {
            Ok(l) => break l,
            Err(_) if s < tk / tm => s *= 100.0,
            Err(_) => {
                return Err(FemError::Model(
                    "K + s M is not positive definite: the stiffness has a negative direction"
                        .into(),
                ))
            }
        }
    };
    let solve = |rhs: &[f64]| -> Vec<f64> {
        let mut x = faer::Mat::<f64>::from_fn(size, 1, |i, _| rhs[i]);
        llt.solve_in_place(x.as_mut());
        (0..size).map(|i| x[(i, 0)]).collect()
    };
    let mut steps = (2 * n + 20).min(size);
    loop {
        let (q, alpha, beta) = lanczos(m, &solve, size, steps);
        let j = alpha.len();
        let mut t = DMatrix::zeros(j, j);
        for i in 0..j {
            t[(i, i)] = alpha[i];
            if i + 1 < j {
                t[(i, i + 1)] = beta[i];
                t[(i + 1, i)] = beta[i];
            }
        }
        let eig = t.symmetric_eigen();
        let mut order: Vec<usize> = (0..j).collect();
        order.sort_by(|&a, &b| {
            eig.eigenvalues[b]
                .partial_cmp(&eig.eigenvalues[a])
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let want = n.min(j);
        let last_beta = beta.last().copied().unwrap_or(0.0);
        let converged = order[..want].iter().all(|&i| {
            let theta = eig.eigenvalues[i];
            (last_beta * eig.eigenvectors[(j - 1, i)]).abs() <= 1e-8 * theta.abs()
        });
        if converged || j < steps || steps >= size {
            let mut out = Vec::new();
            for &i in &order[..want] {
                let theta = eig.eigenvalues[i];
                if theta <= 0.0 {
                    continue;
                }
                out.push(ritz_mode(
                    m,
                    &q,
                    eig.eigenvectors.column(i).as_slice(),
                    theta,
                    s,
                ));
            }
            return Ok(out);
        }
        steps = (steps * 2).min(size);
    }
}

/// The Lanczos basis of K + s M's inverse in M's inner product: up to `steps` M-orthonormal
/// vectors q_j (fewer where the space is exhausted) and the tridiagonal's alpha and beta,
/// fully reorthogonalised, twice. `solve` applies (K + s M)^-1.
#[allow(clippy::type_complexity)]
fn lanczos(
    m: &SymSparse,
    solve: &dyn Fn(&[f64]) -> Vec<f64>,
    size: usize,
    steps: usize,
) -> (Vec<Vec<f64>>, Vec<f64>, Vec<f64>) {
    let mut q: Vec<Vec<f64>> = Vec::with_capacity(steps);
    let mut mq: Vec<Vec<f64>> = Vec::with_capacity(steps);
    let (mut alpha, mut beta) = (Vec::new(), Vec::new());
    // Start in the range of the operator, so that massless directions carry no weight.
    let start: Vec<f64> = (0..size)
        .map(|i| 1.0 + ((i * 7919) % 101) as f64 / 101.0)
        .collect();
    let mut tmp = vec![0.0; size];
    m.mul(&start, &mut tmp);
    let mut r = solve(&tmp);
    let mut mr = vec![0.0; size];
    m.mul(&r, &mut mr);
    let mut b = dot(&r, &mr).sqrt();
    for _ in 0..steps {
        if b.is_nan() || b <= 0.0 {
            break;
        }
        let qj: Vec<f64> = r.iter().map(|v| v / b).collect();
        let mqj: Vec<f64> = mr.iter().map(|v| v / b).collect();
        let mut w = solve(&mqj);
        let a = dot(&w, &mqj);
        for (wi, qi) in w.iter_mut().zip(&qj) {
            *wi -= a * qi;
        }
        if let Some(prev) = q.last() {
            for (wi, pi) in w.iter_mut().zip(prev) {
                *wi -= b * pi;
            }
        }
        q.push(qj);
        mq.push(mqj);
        // Full reorthogonalisation, twice (Kahan's "twice is enough").
        for _ in 0..2 {
            for (qi, mqi) in q.iter().zip(&mq) {
                let c = dot(&w, mqi);
                for (wk, qk) in w.iter_mut().zip(qi) {
                    *wk -= c * qk;
                }
            }
        }
        alpha.push(a);
        m.mul(&w, &mut mr);
        b = dot(&w, &mr).max(0.0).sqrt();
        beta.push(b);
        r = w;
    }
    (q, alpha, beta)
}

/// The mode of Ritz value `theta` (of the shifted inverse; eigenvalue 1 / theta - s) and
/// Ritz vector `y` over the basis `q`, mass-normalised.
fn ritz_mode(m: &SymSparse, q: &[Vec<f64>], y: &[f64], theta: f64, s: f64) -> Mode {
    let size = q.first().map_or(0, |v| v.len());
    let mut x = DVector::zeros(size);
    for (qc, yc) in q.iter().zip(y) {
        for (xk, qk) in x.iter_mut().zip(qc) {
            *xk += yc * qk;
        }
    }
    let mut mx = vec![0.0; size];
    m.mul(x.as_slice(), &mut mx);
    let gm = dot(x.as_slice(), &mx);
    x /= gm.sqrt();
    let lambda = 1.0 / theta - s;
    Mode {
        eigenvalue: lambda,
        frequency_hz: lambda.max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
        shape: x,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Masses 1e-308 against stiffnesses of 1e5 (a beam's `--wtmass 1e-308`): the shift
    /// K / M overflows. The shift loop never ended; now it is an error naming the cause.
    #[test]
    fn masses_out_of_range_against_the_stiffness_are_refused() {
        let k = DMatrix::from_diagonal(&DVector::from_vec(vec![1e5, 2e5, 3e5]));
        let m = DMatrix::from_diagonal(&DVector::from_vec(vec![1e-308, 2e-308, 1e-308]));
        let e = dense_modes(&k, &m, 2).unwrap_err().to_string();
        assert!(e.contains("too far apart for double precision"), "{e}");
        // In range, the same system's modes are K / M's.
        let m = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2.0, 1.0]));
        let modes = dense_modes(&k, &m, 2).unwrap();
        assert!((modes[0].eigenvalue / 1e5 - 1.0).abs() < 1e-9);
    }
}
