//! Small numerics every layer may use.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// The skew matrix of `v`: skew(v) w = v x w.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Whether the symmetric 6x6 `m` is positive definite, judged on `m` scaled to a unit
/// diagonal (D m D, D = diag(1/sqrt(m_ii))) so that blocks of different units (forces and
/// moments, lengths and angles) weigh alike: every diagonal term positive and a Cholesky
/// factorisation that succeeds.
pub fn positive_definite_scaled(m: &Matrix6<f64>) -> bool {
    if (0..6).any(|i| m[(i, i)].is_nan() || m[(i, i)] <= 0.0) {
        return false;
    }
    let d = Matrix6::from_diagonal(&Vector6::from_fn(|i, _| 1.0 / m[(i, i)].sqrt()));
    (d * m * d).cholesky().is_some()
}
