//! `fem2beam run RECIPE [--out DIR] [--modes N] [--match-mac M] [--require CHECKS]`: the
//! main job. Reads the deck, solves the
//! built-up model, reduces every node set of the recipe, validates each against the built-up
//! model, and writes into DIR (default reduced/ beside the recipe): the beam models
//! (`beam_<N>.json`), station tables, stiffness, mass, span and mode-shape plots,
//! `validation.md`, `reduction.json`, `validation.json`, and a short report as `report.md`
//! and `report.html` (opens in a browser; the plots are beside it). The report ends with
//! where the time went. With --require, exits 1 naming every check a node set misses.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::Args;

use fem2beam::job::{Job, JobError, JobOptions};
use fem2beam::report::folder::Staged;
use fem2beam::report::run::{summary, write_report, RunRecord};

#[derive(Args, Debug)]
pub struct RunArgs {
    /// The recipe (TOML).
    pub recipe: PathBuf,
    /// Output folder (default: reduced/ beside the recipe).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// How many built-up modes to pair with beam modes.
    #[arg(long, default_value_t = 4, value_parser = super::options::at_least_one)]
    pub modes: usize,
    /// The MAC below which a pair of modes is "no match" rather than a frequency error.
    #[arg(long, default_value_t = fem2beam::validate::pairing::MATCH_MAC, value_parser = super::validate::match_mac)]
    pub match_mac: f64,
    /// Exit 1 when a node set misses any of these, each named: `tip=1%,freq=2%,mac=0.9,mass=0.1%`
    /// (any subset). A built-up mode with no matching beam mode misses `freq`.
    #[arg(long, value_parser = fem2beam::validate::gates::Requirements::parse)]
    pub require: Option<fem2beam::validate::gates::Requirements>,
}

pub fn run(a: RunArgs) -> Result<ExitCode, String> {
    let start = Instant::now();
    let options = JobOptions {
        modes: a.modes,
        match_mac: a.match_mac,
        require: a.require.clone(),
        ..JobOptions::new(&a.recipe)
    };
    let mut job = match super::prepared(options) {
        Ok(job) => job,
        Err(e) => return super::finish(Err(e)),
    };
    for d in job.prep.reading.diagnostics.items.iter() {
        say!("{}", d.render(&job.prep.reading.files));
    }
    let mut clock = vec![(
        "read, cross-reference and assemble the deck",
        start.elapsed().as_secs_f64(),
    )];
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| super::default_out(&a.recipe));
    // Written into a stage beside the folder and swapped in at the end, so that the folder
    // holds one run's files, old or new (issue 17, class 5).
    let staged =
        Staged::begin(&out).map_err(|e| format!("cannot write into {}: {e}", out.display()))?;
    let outcome = main_job(&mut job, staged.path(), &out, &mut clock, start);
    let outcome = match outcome {
        // (The stage goes with `staged`; the folder stays as it was.)
        Err(e @ JobError::Write { .. }) => return Err(e.to_string()),
        other => other,
    };
    let manifest = serde_json::json!({
        "schema": "fem2beam-run/1",
        "recipe": a.recipe.display().to_string(),
        "deck": job.prep.recipe.deck.display().to_string(),
        "fem2beam_version": env!("CARGO_PKG_VERSION"),
        "seconds": start.elapsed().as_secs_f64(),
        "outcome": match &outcome {
            Ok(()) => "complete".to_string(),
            Err(e) => format!("stopped: {e}"),
        },
    });
    staged.commit(manifest).map_err(|e| {
        format!(
            "cannot put the run's folder in place at {}: {e}",
            out.display()
        )
    })?;
    super::finish(outcome)
}

/// The main job into `out` (the stage; `shown` is the folder it becomes): tip-load cases,
/// every node set reduced, the built-up modes, every set validated, the report.
fn main_job(
    job: &mut Job,
    out: &Path,
    shown: &Path,
    clock: &mut Vec<(&'static str, f64)>,
    start: Instant,
) -> Result<(), JobError> {
    let mut lap = Instant::now();
    let mut tick = |clock: &mut Vec<(&'static str, f64)>, what: &'static str| {
        clock.push((what, lap.elapsed().as_secs_f64()));
        lap = Instant::now();
    };
    let bar = fem2beam::report::progress::Progress::new(4);
    bar.step("tip-load cases");
    job.solve_tip_cases()?;
    tick(
        clock,
        "tip-load cases: one factorisation, six solves per member",
    );
    bar.step("reduce every node set");
    let mut written = Vec::new();
    let (sets, mut failed) =
        super::reduce::reduce_into(job, out, Some(&out.join("reduction.json")), &mut written)?;
    tick(clock, "reduce every node set (stiffness, inertia, plots)");
    bar.step("built-up modes");
    let modes = job.built_up_modes()?;
    tick(clock, "built-up modes");
    bar.step("validate");
    let json = out.join("validation.json");
    let (md, v) =
        super::validate::validate_into(job, &sets, &modes, out, Some(&json), &mut written)?;
    tick(
        clock,
        "validate (built-up tip response, beam statics and modes, plots)",
    );
    bar.finish();
    failed.extend(v.failed.iter().cloned());
    let record = RunRecord {
        reductions: &sets,
        failed: &failed,
        validation_md: &md,
        validations: &v.sets,
        written: &written,
        clock,
        total: start.elapsed().as_secs_f64(),
    };
    write_report(out, job, &record)?;
    say_inline!("{}", summary(&v.sets));
    say!(
        "wrote {} ({:.2} s)",
        shown.join("report.html").display(),
        record.total
    );
    super::sets_outcome(&failed)?;
    super::validate::requirements_outcome(&v.sets)
}
