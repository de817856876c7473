//! Aerodynamics of the beam model (issue 6; dissertation Section 2.5): airfoils and their
//! polars, the aero file and the strips it lays on a beam model, the unsteady loads on a
//! strip's section (Theodorsen), the steady vortex-lattice method that gives the 3-D lift distribution, the
//! regional corrections to whole-aircraft data, and the recipe that turns them into the
//! coefficients at a beam model's nodes (`fem2beam aero`).

pub mod aero_file;
pub mod airfoil;
pub mod avl_file;
pub mod avl_out;
pub mod beam_lattice;
pub mod correction;
pub mod distribution;
pub mod fitted_file;
pub mod polar;
pub mod recipe;
pub mod section;
pub mod section_cut;
pub mod sharpy_aero;
pub mod strip;
pub mod strips;
pub mod vlm;
