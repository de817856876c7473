//! The main job as a library: a recipe prepared once ([`Job::prepare`]: the deck read,
//! the built-up model assembled and held), every node set reduced
//! ([`Job::reduce_sets`]), and each beam model validated against the built-up model
//! ([`Job::validate_sets`]). Nothing here prints or writes a file: the results are typed
//! values, and the report layer writes them (`fem2beam run` is these three calls and
//! its writers). `examples/main_job.rs` runs it from Rust.
//!
//! A node set that cannot be reduced or validated is a [`FailedSet`] beside the others,
//! which go on; the job itself stops with a [`JobError`] only when nothing can be done.

pub mod reduction;
pub mod validation;

use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::aero::aero_file::AeroFile;
use crate::bdf::Reading;
use crate::fem::FemError;
use crate::reduce::model::member_tip_cases;
use crate::reduce::prepare::{prepare, PrepareError, Prepared};
use crate::reduce::stiffness::TipCases;
use crate::validate::flutter::FlutterCase;
use crate::validate::gates::Requirements;
use crate::validate::pairing::MATCH_MAC;

pub use reduction::{MemberReduction, SetReduction};
pub use validation::{MemberValidation, SetValidation};

/// What the job is asked to do: the recipe, and what the command line may change in it.
#[derive(Clone, Debug)]
pub struct JobOptions {
    /// The recipe (TOML); the deck and the files it names are relative to it.
    pub recipe: PathBuf,
    /// One node count for every member instead of the recipe's node sets.
    pub nodes: Option<usize>,
    /// How many built-up modes to pair with beam modes.
    pub modes: usize,
    /// The MAC below which a pair of modes is "no match" rather than a frequency error.
    pub match_mac: f64,
    /// The checks a node set must pass (`--require`); a miss is listed in its validation.
    pub require: Option<Requirements>,
}

impl JobOptions {
    /// The recipe's own node sets, four modes, the default match MAC, nothing required.
    pub fn new(recipe: impl Into<PathBuf>) -> JobOptions {
        JobOptions {
            recipe: recipe.into(),
            nodes: None,
            modes: 4,
            match_mac: MATCH_MAC,
            require: None,
        }
    }
}

/// Why the job stopped.
#[derive(Debug, Error)]
pub enum JobError {
    /// The recipe, or a file it names, cannot be read (the message names the file).
    #[error("{0}")]
    Recipe(String),
    /// The deck has errors; the reading holds them with their files and lines.
    #[error("the deck has errors")]
    Deck(Box<Reading>),
    /// The built-up model cannot be solved as the recipe asks.
    #[error(transparent)]
    Model(#[from] FemError),
    /// The model cannot be reduced or validated as the recipe asks (the message says why).
    #[error("{0}")]
    Input(String),
    /// No node set could be reduced, or none validated: each set with why and the warnings
    /// that led to it (the first is the message).
    #[error("node set {}: {}", .0[0].set, .0[0].why)]
    EverySetFailed(Vec<FailedSet>),
    /// An output file could not be written.
    #[error("cannot write {}: {source}", .path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}

impl JobError {
    /// A write error naming its file.
    pub fn write(path: &Path, source: std::io::Error) -> JobError {
        JobError::Write {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// A node set that could not be reduced or validated, and why: the others go on. Its
/// members' warnings up to the failure are kept, since they often name the cause (a
/// section that is not positive definite, named element by element, before the beam model
/// it makes is refused).
#[derive(Clone, Debug, serde::Serialize)]
pub struct FailedSet {
    pub set: String,
    pub why: String,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

/// The recipe's `[flutter]`, read: the strips and the sweep.
pub struct FlutterRun {
    pub aero: AeroFile,
    pub case: FlutterCase,
}

/// A recipe prepared for the job, and each member's tip-load cases once solved (one
/// factorisation, six solves per member, shared by the reduction and the validation).
pub struct Job {
    pub options: JobOptions,
    pub prep: Prepared,
    pub flutter: Option<FlutterRun>,
    tips: Vec<Option<TipCases>>,
}

impl Job {
    /// Reads the recipe and its deck, applies its element sets, assembles and holds the
    /// built-up model, and checks the whole recipe (its `[flutter]` and aero file too)
    /// before any work.
    pub fn prepare(options: JobOptions) -> Result<Job, JobError> {
        let prep = prepare(&options.recipe).map_err(|e| match e {
            PrepareError::Recipe(m) => JobError::Recipe(m),
            PrepareError::Deck(r) => JobError::Deck(r),
            PrepareError::Model(e) => JobError::Model(e),
        })?;
        let flutter = match &prep.recipe.flutter {
            None => None,
            Some(f) => {
                let at = |e: String| {
                    JobError::Recipe(format!("{}: [flutter]: {e}", options.recipe.display()))
                };
                let aero = AeroFile::read(&f.aero).map_err(at)?;
                let speeds = crate::aeroelastic::flutter::parse_speeds(&f.speeds).map_err(at)?;
                let wake = if f.inflow == 0 {
                    crate::aeroelastic::system::Wake::QuasiSteady
                } else {
                    crate::aeroelastic::system::Wake::Peters(f.inflow)
                };
                Some(FlutterRun {
                    aero,
                    case: FlutterCase {
                        speeds,
                        density: f.density,
                        wake,
                        track: f.track,
                    },
                })
            }
        };
        let tips = prep.recipe.members.iter().map(|_| None).collect();
        Ok(Job {
            options,
            prep,
            flutter,
            tips,
        })
    }

    /// Member `member`'s tip-load cases, solved the first time they are asked for.
    pub fn tip_cases(&mut self, member: usize) -> Result<&TipCases, JobError> {
        if self.tips[member].is_none() {
            let p = &self.prep;
            self.tips[member] = Some(member_tip_cases(
                &p.reading.deck,
                &p.assembled,
                &p.recipe.members[member],
                &p.owners[member],
            )?);
        }
        Ok(self.tips[member].as_ref().expect("solved above"))
    }

    /// Every member's tip-load cases (the first error stops).
    pub fn solve_tip_cases(&mut self) -> Result<(), JobError> {
        for mi in 0..self.tips.len() {
            self.tip_cases(mi)?;
        }
        Ok(())
    }

    /// The built-up model's first modes, as many as the options ask.
    pub fn built_up_modes(&self) -> Result<crate::fem::solve::ModalSolution, JobError> {
        Ok(crate::fem::solve::modes(
            &self.prep.assembled,
            self.options.modes,
        )?)
    }

    /// The provenance every beam model of this job carries.
    pub fn header(&self) -> fem2beam_converters::Header {
        fem2beam_converters::Header::new(fem2beam_converters::Provenance {
            deck: self.prep.recipe.deck.display().to_string(),
            recipe: Some(self.options.recipe.display().to_string()),
            fem2beam_version: env!("CARGO_PKG_VERSION").to_string(),
            units: self.prep.recipe.units.clone(),
        })
    }
}

/// Runs one node set's work, which gathers its warnings in the vector it is handed; an
/// input error (the set cannot be reduced or validated) is recorded in `failed` with those
/// warnings and gives `None`, so that the other sets go on. A write error stops.
fn per_set<T>(
    set: &str,
    failed: &mut Vec<FailedSet>,
    work: impl FnOnce(&mut Vec<String>) -> Result<T, JobError>,
) -> Result<Option<T>, JobError> {
    let mut warnings = Vec::new();
    match work(&mut warnings) {
        Ok(t) => Ok(Some(t)),
        Err(e @ JobError::Write { .. }) => Err(e),
        Err(e) => {
            failed.push(FailedSet {
                set: set.to_string(),
                why: e.to_string(),
                warnings,
            });
            Ok(None)
        }
    }
}

/// The sets' results and the sets that failed; every set failing stops the job with all
/// of them.
fn unless_every_set_failed<T>(
    done: Vec<T>,
    failed: Vec<FailedSet>,
) -> Result<(Vec<T>, Vec<FailedSet>), JobError> {
    if done.is_empty() && !failed.is_empty() {
        return Err(JobError::EverySetFailed(failed));
    }
    Ok((done, failed))
}
