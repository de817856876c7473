//! A shell's section as the CQUAD4 and CTRIA3 elements take it: the laminate's membrane,
//! bending and shear stiffness in the element axes (see fem::laminate), the drilling
//! penalty and the offset of the reference plane.

use crate::fem::laminate::Laminate;

/// A shell's section in the element axes, the drilling penalty factor and the offset.
#[derive(Clone, Copy, Debug)]
pub struct ShellSection {
    pub lam: Laminate,
    /// Drilling penalty: 1e-6 K6ROT.
    pub drill: f64,
    pub zoffs: f64,
}

impl ShellSection {
    /// A homogeneous isotropic shell (tests, samples).
    #[allow(clippy::too_many_arguments)]
    pub fn isotropic(
        e: f64,
        nu: f64,
        t: f64,
        bending_ratio: f64,
        shear: f64,
        bending: bool,
        drill: f64,
        zoffs: f64,
    ) -> ShellSection {
        ShellSection {
            lam: Laminate::isotropic(e, nu, t, bending_ratio, shear, bending),
            drill,
            zoffs,
        }
    }
}
