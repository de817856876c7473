//! The built-up model solver: degrees of freedom, element matrices, mass properties.
//!
//! Everything here works in the basic frame; CD frames enter only where NASTRAN puts them
//! (constraints, loads, output). Masses are kept in the deck's input units: PARAM WTMASS is
//! applied where a mass matrix enters dynamics, and NASTRAN's grid point weight generator
//! prints input units too.

pub mod assembly;
pub mod beam_mass;
pub mod constraints;
pub mod dofs;
pub mod elements;
pub mod error;
pub mod factor;
pub mod free_motion;
pub mod laminate;
pub mod loads;
pub mod mass;
pub mod mass_properties;
pub mod mesh_vtk;
pub mod modal;
pub mod rigid;
pub mod round_off;
pub mod section;
pub mod solve;
pub mod sparse;
pub mod statics;
pub mod sturm;

pub use error::FemError;

/// The index of GRID `id`, or an error naming the card (and its id) that refers to it.
pub fn grid_of(
    deck: &crate::bdf::Deck,
    id: u32,
    card: &'static str,
    eid: u32,
) -> Result<usize, FemError> {
    deck.grid_index(id)
        .ok_or_else(|| FemError::card(card, eid, format!("GRID {id} is not in the deck")))
}

/// Below this many unknowns faer's factorisations run on one thread: for such sizes waking
/// the pool costs more than it brings (wingbox_stitched, 16k unknowns: 0.21 s on one thread
/// against 0.26-0.36 s on two, measured on these machines).
pub const PARALLEL_FACTOR_MIN: usize = 60_000;

/// Runs `f` with faer's parallelism chosen for a problem of `n` unknowns, then restores it.
pub fn with_factor_parallelism<R>(n: usize, f: impl FnOnce() -> R) -> R {
    let before = faer::get_global_parallelism();
    let par = if n < PARALLEL_FACTOR_MIN {
        faer::Par::Seq
    } else {
        faer::Par::rayon(0)
    };
    faer::set_global_parallelism(par);
    let r = f();
    faer::set_global_parallelism(before);
    r
}
