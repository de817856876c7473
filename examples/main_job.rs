//! The main job through the library, as `fem2beam run` does it without the staged folder,
//! the printing and the progress bar:
//!
//! ```sh
//! cargo run --release --example main_job -- nastran_samples/box_beam/fem2beam.toml /tmp/box
//! ```
//!
//! reduces every node set of the recipe, validates each beam model against the built-up
//! model, writes the beam models, tables, plots and report into the folder, and prints each
//! set's worst frequency error.

use std::path::PathBuf;

use fem2beam::job::{Job, JobError, JobOptions};
use fem2beam::report::reduction::write_reduction;
use fem2beam::report::run::{write_report, RunRecord};
use fem2beam::report::validation::write_validation;

fn main() -> Result<(), JobError> {
    let mut args = std::env::args().skip(1);
    let recipe = args
        .next()
        .unwrap_or("nastran_samples/box_beam/fem2beam.toml".into());
    let out = PathBuf::from(args.next().unwrap_or("main_job_out".into()));
    std::fs::create_dir_all(&out).map_err(|e| JobError::write(&out, e))?;

    let mut job = Job::prepare(JobOptions::new(recipe))?;
    let (sets, failed) = job.reduce_sets()?;
    let modes = job.built_up_modes()?;
    let validated = job.validate_sets(&sets, &modes)?;

    let mut written = write_reduction(&out, &job, &sets, None)?;
    let (md, plots) = write_validation(&out, &job, &validated.sets, &validated.failed, None)?;
    written.extend(plots);
    let record = RunRecord {
        reductions: &sets,
        failed: &failed,
        validation_md: &md,
        validations: &validated.sets,
        written: &written,
        clock: &[],
        total: 0.0,
    };
    write_report(&out, &job, &record)?;

    for v in &validated.sets {
        match v.modal.worst_matched() {
            Some(p) => println!(
                "node set {}: worst matched frequency error {:+.2}% (mode {})",
                v.set,
                100.0 * p.error.unwrap_or(0.0),
                p.mode
            ),
            None => println!("node set {}: no mode matched", v.set),
        }
    }
    println!("wrote {}", out.join("report.html").display());
    Ok(())
}
