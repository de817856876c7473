//! Aeroelastic stability of a beam model: unsteady strip aerodynamics at its nodes
//! (Theodorsen's thin-airfoil theory, with Peters' finite-state inflow for a time-domain
//! state-space model), flutter sweeps with mode tracking, and divergence (the dissertation's
//! Section 2.6 and eq. 2.4).

pub mod about_trim;
pub mod flutter;
pub mod modal_system;
pub mod peters;
pub mod system;
pub mod theodorsen;
pub mod trim;
