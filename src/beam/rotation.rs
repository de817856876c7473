//! Rotation vectors of rotation matrices, for the large-rotation solution
//! ([`super::nonlinear`], [`super::spring_support`]).

use nalgebra::{Matrix3, Rotation3, Vector3};

/// The rotation vector of a rotation matrix. The angle comes from atan2 of the skew and
/// symmetric parts, accurate for the small element rotations where acos of the trace loses
/// half the digits; near a half turn, where the skew part vanishes, nalgebra's own.
pub fn log_rotation(m: &Matrix3<f64>) -> Vector3<f64> {
    let s = Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) * 0.5;
    let (sin, cos) = (s.norm(), (m.trace() - 1.0) * 0.5);
    let angle = sin.atan2(cos);
    if angle > 3.0 {
        return Rotation3::from_matrix_unchecked(*m).scaled_axis();
    }
    // angle / sin(angle), by its series where sin is tiny.
    let ratio = if angle < 1e-4 {
        1.0 + angle * angle / 6.0
    } else {
        angle / sin
    };
    s * ratio
}
