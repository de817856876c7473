//! The reduction of a built-up model to a beam (dissertation Section 2.3; docs/method.md): a
//! reference axis with nodes, span slices, RBE3-style interpolation of the structure's motion
//! at each node, unit tip loads, cross-sectional stiffness from loads and strains, and the
//! inertia of each slice.

pub mod axis;
pub mod bodies;
pub mod deck_axis;
pub mod elements;
pub mod hold;
pub mod inertia;
pub mod interpolation;
pub mod model;
pub mod mount;
pub mod node_grid;
pub mod ownership;
pub mod prepare;
pub mod reading;
pub mod recipe;
pub mod ribs;
pub mod root;
pub mod sections;
pub mod selection;
pub mod slices;
pub mod stiffness;
pub mod tip;
pub mod treatment;
pub mod whole_section;

pub use axis::{Layout, ReferenceAxis};
