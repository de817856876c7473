//! The yardstick of the static checks: K u against the magnitudes that cancel in it, row by
//! row, so that "K u is zero" means zero to round-off whatever the model's scale (a free
//! rigid motion, a grounded one; docs/method.md, "Checks on a static solution").

use super::assembly::Triplets;

/// Below this share of its rows' magnitudes, K R is round-off: the stiffness does not
/// resist the rigid motion R (NASTRAN's GROUNDCHECK asks the same of K).
pub const GROUNDING_LIMIT: f64 = 1e-8;

/// K u over g-set triplets, and the largest of its rows' magnitudes sum_j |K_ij u_j|: the
/// scale against which K u is round-off.
pub fn times_stiffness(k: &Triplets, u: &[f64]) -> (Vec<f64>, f64) {
    let (mut ku, mut scale) = (vec![0.0; u.len()], vec![0.0; u.len()]);
    for &(i, j, v) in k {
        ku[i] += v * u[j];
        scale[i] += (v * u[j]).abs();
    }
    (ku, largest(&scale))
}

/// The largest magnitude of a vector (0 for an empty one), NaN if any entry is: f64::max
/// alone would pass over a NaN and let a broken solution look sound.
pub fn largest(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| {
        if m.is_nan() || x.is_nan() {
            f64::NAN
        } else {
            m.max(x.abs())
        }
    })
}
