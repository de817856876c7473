//! Flutter about the trim (the dissertation's Section 2.6: "at each search speed, the
//! models are linearized about their trim condition"): at each speed the beam model is
//! trimmed with the geometrically nonlinear structure, and the aeroelastic system is formed
//! from the modes of small motions about that deformed state, with the strips in their
//! turned sections. Modes are tracked across speeds in the nodes' motions, as the modal
//! basis changes from speed to speed.

use super::flutter::Linearised;
use super::modal_system::{modal_system_about, ModeCharacter};
use super::system::AeroelasticSystem;
use super::trim::{trim, Flight, TrimSetup, Trimmed};
use crate::aero::aero_file::AeroFile;
use fem2beam_converters::BeamModel;

/// What a linearisation about the trim needs.
pub struct AboutTrim<'a> {
    pub model: &'a BeamModel,
    pub aero: &'a AeroFile,
    /// The flight condition; its speed is replaced by each sweep speed.
    pub flight: Flight,
    /// The trim's unknowns and fixed values; the structure is taken nonlinear.
    pub setup: TrimSetup,
    pub modes: usize,
    /// Free flight: the modes of the unconstrained model about the trimmed shape.
    pub free: bool,
}

impl AboutTrim<'_> {
    /// The trim at speed `u`, the system linearised about it and its modes' characters.
    pub fn at(&self, u: f64) -> Result<(Linearised, Trimmed, Vec<ModeCharacter>), String> {
        let flight = Flight {
            speed: u,
            ..self.flight.clone()
        };
        let setup = TrimSetup {
            nonlinear: true,
            ..self.setup.clone()
        };
        let t = trim(self.model, self.aero, &flight, &setup)
            .map_err(|e| format!("trim at {u}: {e}"))?;
        let state = t.state.as_ref().ok_or("the nonlinear trim kept no state")?;
        let ms = modal_system_about(
            self.model,
            self.aero,
            self.modes,
            flight.wtmass,
            self.free,
            Some(state),
        )?;
        let sys = AeroelasticSystem::new(ms.structure, &ms.strips, flight.density)?;
        Ok(((sys, Some(ms.shapes)), t, ms.modes))
    }

    /// For [`super::flutter::sweep_with`].
    pub fn system(&self, u: f64) -> Result<Linearised, String> {
        self.at(u).map(|x| x.0)
    }
}
