//! The unsteady loads on one airfoil section (Theodorsen's thin-airfoil theory, as in
//! Hodges and Pierce, chapter 5, and the dissertation's eq. 2.4 without control
//! surfaces). The section moves by s = (h, theta): h the plunge, positive up (Theodorsen
//! takes it down), theta the pitch, nose up, both at the reference axis, which stands a
//! semichords aft of mid-chord. Per unit span, lift L (up) and moment M (nose up, about the
//! reference axis) are
//!
//!   [L; M] = -Ma s'' - Cnc s' + g (w - lambda0),     w = e_w . s' + U theta
//!
//! Ma and Cnc the apparent mass and damping (non-circulatory), g = rho U b cla (1, b(a+1/2))
//! the circulatory lift and moment per unit downwash, w the downwash at three-quarter chord,
//! and lambda0 the induced inflow: Theodorsen's C(k) for harmonic motion, Peters' states
//! in the time domain, zero for quasi-steady flow.

use nalgebra::{Matrix2, Vector2};

/// An airfoil section: semichord b, reference-axis position a (semichords aft of
/// mid-chord, Theodorsen's a: -1 at the leading edge), and the circulatory lift slope
/// (2 pi for thin-airfoil theory; a polar's own slope otherwise).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    pub semichord: f64,
    pub a: f64,
    pub lift_slope: f64,
}

impl Section {
    /// Apparent mass: pi rho b^2 [1, b a; b a, b^2 (1/8 + a^2)].
    pub fn apparent_mass(&self, rho: f64) -> Matrix2<f64> {
        let (b, a) = (self.semichord, self.a);
        Matrix2::new(1.0, b * a, b * a, b * b * (0.125 + a * a))
            * (std::f64::consts::PI * rho * b * b)
    }

    /// Non-circulatory damping: pi rho b^2 U [0, -1; 0, b(1/2 - a)].
    pub fn apparent_damping(&self, rho: f64, u: f64) -> Matrix2<f64> {
        let (b, a) = (self.semichord, self.a);
        Matrix2::new(0.0, -1.0, 0.0, b * (0.5 - a)) * (std::f64::consts::PI * rho * b * b * u)
    }

    /// The circulatory load per unit downwash, g = rho U b cla (1, b(a + 1/2)).
    pub fn circulation(&self, rho: f64, u: f64) -> Vector2<f64> {
        let (b, a) = (self.semichord, self.a);
        Vector2::new(1.0, b * (a + 0.5)) * (rho * u * b * self.lift_slope)
    }

    /// The downwash at three-quarter chord per unit rate: w = e_w . s' + U theta, with
    /// e_w = (-1, b(1/2 - a)) (a rising section sees the air come down on it).
    pub fn downwash_rate(&self) -> Vector2<f64> {
        Vector2::new(-1.0, self.semichord * (0.5 - self.a))
    }
}

/// The pitch component of s: w gains U times it.
pub const PITCH: Vector2<f64> = Vector2::new(0.0, 1.0);
