//! Small numerics every layer may use.

use nalgebra::{Matrix3, Vector3};

/// The skew matrix of `v`: skew(v) w = v x w.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}
