//! fem2beam turns a built-up NASTRAN finite-element model of an aircraft into a beam ("stick")
//! model for nonlinear aeroelastic analysis, and shows that the beam model is faithful.
//!
//! The flow (see docs/architecture.md): [`bdf`] reads a deck as NASTRAN would; later stages solve
//! the built-up model, reduce it to beam properties, and validate the beam model.

pub mod aero;
pub mod aeroelastic;
pub mod bdf;
pub mod beam;
pub mod fem;
pub mod finite;
pub mod job;
pub mod numerics;
pub mod reduce;
pub mod report;
pub mod stick;
pub mod validate;
