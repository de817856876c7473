//! The flutter boundary of a beam model beside its built-up model's (the mission's "flutter
//! boundaries side by side"): the same strips at the same reference nodes, moved once by the
//! beam's modes and once by the built-up model's modes read at the nodes through the
//! reduction's own fits (as the mode pairing reads them). The two differ only by the
//! structure, so the comparison measures the reduction.

use std::collections::HashMap;

use crate::aero::aero_file::AeroFile;
use crate::aeroelastic::flutter::{sweep, Crossing};
use crate::aeroelastic::modal_system::{modal_system, shapes_system};
use crate::aeroelastic::system::{AeroelasticSystem, Wake};
use crate::bdf::Deck;
use crate::fem::solve::{Assembled, ModalSolution};
use crate::fem::FemError;
use crate::reduce::reading::NodeReading;
use fem2beam_converters::BeamModel;

/// What to sweep: speeds, density and the wake, in the deck's units.
#[derive(Clone, Debug)]
pub struct FlutterCase {
    pub speeds: Vec<f64>,
    pub density: f64,
    pub wake: Wake,
    /// Modes followed across the sweep.
    pub track: usize,
}

/// The two flutter onsets (None where a model does not flutter in the speeds) and the
/// beam's errors against the built-up's.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FlutterComparison {
    pub beam: Option<Crossing>,
    pub built_up: Option<Crossing>,
    pub speed_error: Option<f64>,
    pub frequency_error: Option<f64>,
    pub beam_divergence: Option<f64>,
    pub built_up_divergence: Option<f64>,
}

/// Sweeps both models. The beam keeps as many modes as the built-up solution holds, so
/// that the two systems have the same size.
pub fn flutter(
    deck: &Deck,
    a: &Assembled,
    model: &BeamModel,
    readings: &[NodeReading],
    fem: &ModalSolution,
    aero: &AeroFile,
    case: &FlutterCase,
) -> Result<FlutterComparison, FemError> {
    let vectors: Vec<&[f64]> = fem.shapes_g.iter().map(|v| v.as_slice()).collect();
    // node id -> [mode] of (u, theta) in basic.
    let mut at: HashMap<u32, Vec<[f64; 6]>> = HashMap::new();
    for (m, r) in model.members.iter().zip(readings) {
        let per_mode = super::span::at_nodes(deck, a, m, r, &vectors)?;
        for (k, n) in m.nodes.iter().enumerate() {
            at.insert(n.id, per_mode.iter().map(|mode| mode[k]).collect());
        }
    }
    let freqs: Vec<f64> = fem.modes.iter().map(|m| m.frequency_hz).collect();
    let built = shapes_system(model, aero, &freqs, None, &|j, node| {
        at.get(&node).map(|v| v[j])
    })
    .map_err(FemError::Model)?;
    let beam =
        modal_system(model, aero, freqs.len(), deck.wtmass(), false).map_err(FemError::Model)?;
    let run = |ms: crate::aeroelastic::modal_system::ModalSystem| {
        let sys = AeroelasticSystem::new(ms.structure, &ms.strips, case.density)?;
        sweep(&sys, &case.speeds, case.track, case.wake)
    };
    let b = run(beam).map_err(FemError::Model)?;
    let f = run(built).map_err(FemError::Model)?;
    let rel = |x: Option<f64>, y: Option<f64>| match (x, y) {
        (Some(x), Some(y)) if y != 0.0 => Some(x / y - 1.0),
        _ => None,
    };
    Ok(FlutterComparison {
        speed_error: rel(
            b.flutter.as_ref().map(|c| c.speed),
            f.flutter.as_ref().map(|c| c.speed),
        ),
        frequency_error: rel(
            b.flutter.as_ref().map(|c| c.frequency_hz),
            f.flutter.as_ref().map(|c| c.frequency_hz),
        ),
        beam: b.flutter,
        built_up: f.flutter,
        beam_divergence: b.divergence,
        built_up_divergence: f.divergence,
    })
}
