//! Natural modes of a beam model: the elements' stiffness and the model's inertia (lumped at
//! the nodes, or the elements' own; see [`super::inertia`]), dense; and
//! the modes about a deformed state (a trim), with the co-rotational tangent stiffness and
//! the inertia turned with the nodes.

use nalgebra::{DMatrix, Matrix3};

use super::inertia::mass_matrix;
use super::nonlinear::{tangent_stiffness, Deformed};
use super::statics::{assemble, BeamAssembly};
use crate::fem::modal::dense_modes;
use fem2beam_converters::beam_model::BeamModel;

/// A beam mode: frequency and the mass-normalised shape, six basic components per node in
/// the order of `ids`.
#[derive(Debug)]
pub struct BeamMode {
    pub frequency_hz: f64,
    pub shape: Vec<f64>,
}

/// The constrained eigenproblem in the null space of C (the multipliers eliminated).
fn constrained_modes(
    asm: &BeamAssembly,
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
    n: usize,
) -> Result<Vec<BeamMode>, String> {
    let z = &asm.z;
    let kr = z.transpose() * k * z;
    let mr = z.transpose() * m * z;
    let found = dense_modes(&kr, &mr, n).map_err(|e| e.to_string())?;
    Ok(found
        .into_iter()
        .map(|md| BeamMode {
            frequency_hz: md.frequency_hz,
            shape: (z * md.shape).as_slice().to_vec(),
        })
        .collect())
}

/// The lowest `n` modes; masses are scaled by `wtmass` (the beam model keeps input units).
pub fn modes(
    model: &BeamModel,
    wtmass: f64,
    n: usize,
) -> Result<(Vec<u32>, Vec<BeamMode>), String> {
    let asm = assemble(model)?;
    let m = mass_matrix(model, &asm, wtmass, None)?;
    let out = constrained_modes(&asm, &asm.k, &m, n)?;
    Ok((asm.ids, out))
}

/// The lowest `n` modes of small motions about the deformed state `d` (of the nonlinear
/// solver): its tangent stiffness, the inertia turned with the nodes. The loads that hold
/// the state are taken as fixed in direction: their own stiffness is not included.
pub fn modes_about(
    model: &BeamModel,
    wtmass: f64,
    n: usize,
    d: &Deformed,
) -> Result<(Vec<u32>, Vec<BeamMode>), String> {
    let asm = assemble(model)?;
    let k = tangent_stiffness(model, &asm, d)?;
    let r: Vec<Matrix3<f64>> = d
        .rotations
        .iter()
        .map(|m| Matrix3::from_fn(|a, b| m[a][b]))
        .collect();
    let m = mass_matrix(model, &asm, wtmass, Some(&r))?;
    let out = constrained_modes(&asm, &k, &m, n)?;
    Ok((asm.ids, out))
}
