//! `fem2beam import DECK --from nastran [--out MODEL] [--units TEXT]`: a NASTRAN stick deck
//! (CBAR and CBEAM chains, RBE2 and RBAR, masses, SPCs) read as a beam-model file (see
//! `fem2beam::stick::deck_in`).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, ValueEnum};

use fem2beam::bdf::{read_deck, ReadOptions};
use fem2beam::stick::deck_in::beam_model_facing;

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Format {
    /// NASTRAN bulk data of a stick model.
    Nastran,
}

#[derive(Args, Debug)]
pub struct ImportArgs {
    /// The deck to read.
    pub deck: PathBuf,
    /// The format it is in.
    #[arg(long = "from", value_enum)]
    pub from: Format,
    /// The beam-model file to write (default: the deck's name with .json).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The deck's units, as the beam model states them (fem2beam converts none).
    #[arg(long, default_value = "the deck's (not stated)")]
    pub units: String,
    /// The leading edge's direction, basic X,Y,Z: each node's e2 (as an aero file reads it).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub forward: Option<String>,
}

pub fn run(a: ImportArgs) -> Result<ExitCode, String> {
    let Format::Nastran = a.from;
    let forward = match a.forward.as_deref().map(direction).transpose() {
        Ok(f) => f,
        Err(e) => {
            say!("error: --forward {e}");
            return Ok(ExitCode::from(2));
        }
    };
    let r = read_deck(&a.deck, &ReadOptions::default());
    for d in r.diagnostics.errors() {
        say!("{}", d.render(&r.files));
    }
    if !r.is_usable() {
        say!(
            "error: {}: the deck has errors; nothing written",
            a.deck.display()
        );
        return Ok(ExitCode::from(1));
    }
    let read = match beam_model_facing(&r.deck, &a.deck.display().to_string(), &a.units, forward) {
        Ok(m) => m,
        Err(e) => {
            say!("error: {}: {e}", a.deck.display());
            return Ok(ExitCode::from(1));
        }
    };
    let out = a.out.unwrap_or_else(|| a.deck.with_extension("json"));
    fem2beam::report::atomic::write_atomic(&out, read.model.to_json().as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    let m = &read.model;
    say!(
        "wrote {} ({} member(s), {} node(s), {} element(s), {} constraint(s), mass {:.6e})",
        out.display(),
        m.members.len(),
        m.members.iter().map(|m| m.nodes.len()).sum::<usize>(),
        m.members.iter().map(|m| m.elements.len()).sum::<usize>(),
        m.constraints.len(),
        m.total_mass()
    );
    for n in &read.notes {
        say!("note: {n}");
    }
    Ok(ExitCode::SUCCESS)
}

/// Three finite numbers, not all zero.
fn direction(s: &str) -> Result<nalgebra::Vector3<f64>, String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("{s}: expected X,Y,Z"))?;
    match v[..] {
        [x, y, z] if v.iter().all(|c| c.is_finite()) && v.iter().any(|&c| c != 0.0) => {
            Ok(nalgebra::Vector3::new(x, y, z))
        }
        _ => Err(format!("{s}: expected three finite numbers, not all zero")),
    }
}
