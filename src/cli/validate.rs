//! `fem2beam validate RECIPE [--nodes N] [--out DIR] [--json FILE] [--modes N]
//! [--match-mac M] [--require CHECKS]`: reduces as the recipe says and compares each beam
//! model with the built-up model (the dissertation's Tables 2.1-2.3): tip deflection and
//! twist under a vertical force, an in-plane force and a torque, and the displacement along
//! the span; the total mass and CG; the first modes paired one to one by MAC, a pair below
//! the match MAC reported as no match. Writes `validation.md`, SVG plots
//! (`<member>_span_<case>.svg`, `<member>_<N>_mode<k>.svg`, the cross-MAC `<member>_<N>_mac.svg`)
//! and, with --json, every number. With --require, exits 1 naming every check a node set
//! misses (after writing everything).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Args;

use fem2beam::fem::solve::ModalSolution;
use fem2beam::job::validation::Validated;
use fem2beam::job::{Job, JobError, JobOptions, SetReduction, SetValidation};
use fem2beam::report::validation::write_validation;
use fem2beam::validate::gates::Requirements;

#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// The recipe (TOML).
    pub recipe: PathBuf,
    /// Use this node count instead of the recipe's.
    #[arg(long, value_parser = super::options::node_count)]
    pub nodes: Option<usize>,
    /// Output folder (default: reduced/ beside the recipe).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write every number as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// How many built-up modes to pair with beam modes (Table 2.3).
    #[arg(long, default_value_t = 4, value_parser = super::options::at_least_one)]
    pub modes: usize,
    /// The MAC below which a pair of modes is "no match" rather than a frequency error.
    #[arg(long, default_value_t = fem2beam::validate::pairing::MATCH_MAC, value_parser = match_mac)]
    pub match_mac: f64,
    /// Exit 1 when a node set misses any of these, each named: `tip=1%,freq=2%,mac=0.9,mass=0.1%`
    /// (any subset). A built-up mode with no matching beam mode misses `freq`.
    #[arg(long, value_parser = Requirements::parse)]
    pub require: Option<Requirements>,
}

/// `--match-mac`: a MAC in (0, 1].
pub fn match_mac(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(m) if m > 0.0 && m <= 1.0 => Ok(m),
        _ => Err(format!("{text:?}: a MAC is a number in (0, 1], as 0.8")),
    }
}

pub fn run(a: ValidateArgs) -> Result<ExitCode, String> {
    let options = JobOptions {
        nodes: a.nodes,
        modes: a.modes,
        match_mac: a.match_mac,
        require: a.require.clone(),
        ..JobOptions::new(&a.recipe)
    };
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| super::default_out(&a.recipe));
    super::finish(super::prepared(options).and_then(|mut job| {
        // The built-up modes do not depend on the member or the node count: solved once.
        let modes = job.built_up_modes()?;
        let (sets, failed) = job.reduce_sets()?;
        for s in &sets {
            for w in s
                .members
                .iter()
                .flat_map(|m| &m.warnings)
                .chain(&s.warnings)
            {
                say!("warning: {w}");
            }
        }
        super::say_failed(&failed);
        let json = a.json.as_deref();
        let (md, v) = validate_into(&mut job, &sets, &modes, &out, json, &mut Vec::new())?;
        say_inline!("{md}");
        let every: Vec<_> = failed.iter().chain(&v.failed).cloned().collect();
        super::sets_outcome(&every)?;
        requirements_outcome(&v.sets)
    }))
}

/// Validates the reduced `sets` against the built-up model and its `modes`, and writes
/// `validation.md`, the plots and `validation.json` at `json` into `out`; prints the
/// built-up tip cases' warnings and the sets that failed here. Returns the Markdown and
/// the validations, and adds each path written to `written`.
pub fn validate_into(
    job: &mut Job,
    sets: &[SetReduction],
    modes: &ModalSolution,
    out: &Path,
    json: Option<&Path>,
    written: &mut Vec<PathBuf>,
) -> Result<(String, Validated), JobError> {
    std::fs::create_dir_all(out).map_err(|e| JobError::write(out, e))?;
    let v = job.validate_sets(sets, modes)?;
    for w in &v.warnings {
        say!("warning: {w}");
    }
    super::say_failed(&v.failed);
    let (md, paths) = write_validation(out, job, &v.sets, &v.failed, json)?;
    written.extend(paths);
    Ok((md, v))
}

/// Exit 1 when a node set missed a check of `--require`, after every file is written; each
/// missed check is printed on its own line.
pub fn requirements_outcome(sets: &[SetValidation]) -> Result<(), JobError> {
    let missed: usize = sets.iter().map(|s| s.missed.len()).sum();
    if missed == 0 {
        return Ok(());
    }
    for s in sets {
        for m in &s.missed {
            say!("node set {}: missed --require {m}", s.set);
        }
    }
    let names: Vec<&str> = sets
        .iter()
        .filter(|s| !s.missed.is_empty())
        .map(|s| s.set.as_str())
        .collect();
    Err(JobError::Input(format!(
        "{missed} check{} of --require missed in node set{} {} (above); the files were written",
        if missed > 1 { "s" } else { "" },
        if names.len() > 1 { "s" } else { "" },
        names.join(", ")
    )))
}
