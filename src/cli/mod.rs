//! clap commands. Exit codes: 0 success, 1 the input has errors, 2 bad usage (clap's own).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use fem2beam::job::{FailedSet, Job, JobError, JobOptions};

/// `println!` that goes on when stdout is closed (`fem2beam run ... | head -1`): what could
/// not be printed is lost, as the reader of the pipe chose, and the command still writes
/// every file and ends with its own exit code. `println!` would panic there.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// `print!` as [`say!`] is `println!`.
macro_rules! say_inline {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($t)*);
    }};
}

mod aero;
mod beam;
mod check;
mod export;
mod flutter;
mod import;
mod options;
mod reduce;
mod run;
mod solve;
mod trim;
mod validate;
mod vlm;

#[derive(Parser, Debug)]
#[command(
    name = "fem2beam",
    version,
    about = "NASTRAN built-up model to validated beam model"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Read a deck, cross-reference it, and report card counts, warnings and errors.
    Check(check::CheckArgs),
    /// Solve the built-up model: statics per subcase, modes, mass properties.
    Solve(solve::SolveArgs),
    /// Reduce the built-up model to beam models, as a recipe says.
    Reduce(reduce::ReduceArgs),
    /// Reduce, then compare the beam models with the built-up model (tip loads, mass, modes).
    Validate(validate::ValidateArgs),
    /// The main job: read, solve, reduce every node set, validate, and write a report.
    Run(run::RunArgs),
    /// Solve a beam-model file: statics (linear or nonlinear) under nodal loads, and modes.
    Beam(beam::BeamArgs),
    /// Flutter and divergence of a beam-model file with unsteady strip aerodynamics.
    Flutter(flutter::FlutterArgs),
    /// Trim a beam-model file in level flight: angle of attack, thrust, control deflection.
    Trim(trim::TrimArgs),
    /// Spanwise aerodynamic coefficients of a beam model: polars, vortex lattice, and the
    /// corrections to whole-aircraft data; writes the aero file.
    Aero(aero::AeroArgs),
    /// Solve an AVL geometry file with fem2beam's vortex lattice (laid out as AVL's).
    Vlm(vlm::VlmArgs),
    /// Write a beam-model file in another tool's format: a NASTRAN stick deck (SOL 103),
    /// VTK, AVL or SHARPy.
    Export(export::ExportArgs),
    /// Read a stick deck (NASTRAN CBAR/CBEAM chains with their masses) as a beam-model file.
    Import(import::ImportArgs),
}

pub fn run(cli: Cli) -> Result<ExitCode, String> {
    match cli.command {
        Command::Check(a) => check::run(a),
        Command::Export(a) => export::run(a),
        Command::Import(a) => import::run(a),
        Command::Solve(a) => solve::run(a),
        Command::Reduce(a) => reduce::run(a),
        Command::Validate(a) => validate::run(a),
        Command::Run(a) => run::run(a),
        Command::Beam(a) => beam::run(a),
        Command::Flutter(a) => flutter::run(a),
        Command::Trim(a) => trim::run(a),
        Command::Aero(a) => aero::run(a),
        Command::Vlm(a) => vlm::run(a),
    }
}

/// The exit code for a job's outcome: what the input cannot give is printed (exit 1); a
/// recipe that cannot be read and a file that cannot be written are an `Err` for main.
fn finish(r: Result<(), JobError>) -> Result<ExitCode, String> {
    match r {
        Ok(()) => Ok(ExitCode::SUCCESS),
        Err(e @ (JobError::Recipe(_) | JobError::Write { .. })) => Err(e.to_string()),
        Err(JobError::Deck(r)) => {
            for d in r.diagnostics.errors() {
                say!("{}", d.render(&r.files));
            }
            Ok(ExitCode::from(1))
        }
        Err(e) => {
            if let JobError::EverySetFailed(failed) = &e {
                say_failed(failed);
            }
            say!("error: {e}");
            Ok(ExitCode::from(1))
        }
    }
}

/// The outcome of a command over node sets: every set done, or an input error naming the
/// sets that failed (exit 1, the others' files written).
fn sets_outcome(failed: &[FailedSet]) -> Result<(), JobError> {
    if failed.is_empty() {
        return Ok(());
    }
    let names: Vec<&str> = failed.iter().map(|f| f.set.as_str()).collect();
    Err(JobError::Input(format!(
        "node set{} {} failed (see above); the other sets were written",
        if names.len() > 1 { "s" } else { "" },
        names.join(", ")
    )))
}

/// Each failed set, as the user reads it: the warnings that led to it, then why.
fn say_failed(failed: &[FailedSet]) {
    for f in failed {
        for w in &f.warnings {
            say!("warning: {w}");
        }
        say!("node set {}: error: {}", f.set, f.why);
    }
}

/// The output folder when none is given: reduced/ beside the recipe.
fn default_out(recipe: &std::path::Path) -> std::path::PathBuf {
    recipe
        .parent()
        .unwrap_or(std::path::Path::new("."))
        .join("reduced")
}

/// The recipe's job prepared (see [`Job::prepare`]), with what the preparation did said:
/// the element sets' treatment, what holds each root, and what was found in the deck.
fn prepared(options: JobOptions) -> Result<Job, JobError> {
    let job = Job::prepare(options)?;
    let p = &job.prep;
    for t in &p.treated {
        say!(
            "element set {}: {:?} ({} elements, {} grids)",
            t.name,
            t.treatment,
            t.elements,
            t.grids
        );
    }
    for h in &p.holds {
        say!("{}", h.describe());
    }
    for n in &p.notes {
        say!("note: {n}");
    }
    Ok(job)
}

/// A result holding a number that is not finite, named by its path (issue 17, class 7):
/// checked before anything of it is printed or written, since serde_json would write the
/// number as null and a table as NaN.
fn non_finite<T: serde::Serialize + ?Sized>(what: &str, value: &T) -> Option<String> {
    fem2beam::finite::first_non_finite(value)
        .map(|path| format!("{what}: {path} is not a finite number: nothing is written"))
}

/// Writes a command's JSON whole (a temporary file, then a rename).
fn write_json(path: &std::path::Path, value: &serde_json::Value) -> Result<(), String> {
    let text = serde_json::to_string_pretty(value).map_err(|e| e.to_string())?;
    fem2beam::report::atomic::write_atomic(path, text.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Why a beam-model file and its aero file cannot be flown: a file that cannot be read at
/// all (an error for main), or one that reads but is not valid (exit 1).
enum FlightInput {
    Unreadable(String),
    Invalid(String),
}

/// A beam-model file and the aero file that flies it, each checked (see [`FlightInput`]).
fn beam_and_aero(
    model: &std::path::Path,
    aero: &std::path::Path,
) -> Result<
    (
        fem2beam_converters::BeamModel,
        fem2beam::aero::aero_file::AeroFile,
    ),
    FlightInput,
> {
    let text = std::fs::read_to_string(model)
        .map_err(|e| FlightInput::Unreadable(format!("cannot read {}: {e}", model.display())))?;
    let m = fem2beam_converters::BeamModel::from_json(&text)
        .map_err(|e| e.to_string())
        .and_then(|m| fem2beam::beam::check::check_model(&m).map(|_| m))
        .map_err(|e| FlightInput::Invalid(format!("{}: {e}", model.display())))?;
    let a = fem2beam::aero::aero_file::AeroFile::read(aero).map_err(FlightInput::Invalid)?;
    Ok((m, a))
}
