//! The beam solver: reads a beam model (the converters crate's format), never the deck.

pub mod check;
pub mod constraints;
pub mod element;
pub mod inertia;
pub mod modal;
pub mod nonlinear;
pub mod rigid_link;
pub mod rotation;
pub mod spring_support;
pub mod statics;
