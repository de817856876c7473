//! `fem2beam reduce RECIPE [--nodes N] [--out DIR] [--json FILE]`: one beam model per node
//! count (`beam_<N>.json`, the converters crate's format) and a station table
//! (`stations_<N>.csv`, see [`fem2beam::report::reduction`]), the set-up picture and the
//! stiffness and mass plots; per member, what each node read and the stiffness measured.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Args;

use fem2beam::job::{Job, JobError, JobOptions, SetReduction};
use fem2beam::reduce::recipe::Interpolation;
use fem2beam::report::reduction::write_reduction;
use fem2beam::report::setup::write_setup;

#[derive(Args, Debug)]
pub struct ReduceArgs {
    /// The recipe (TOML).
    pub recipe: PathBuf,
    /// Use this node count for every member instead of the recipe's.
    #[arg(long, value_parser = super::options::node_count)]
    pub nodes: Option<usize>,
    /// Output folder (default: reduced/ beside the recipe).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write a summary of every number as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

pub fn run(a: ReduceArgs) -> Result<ExitCode, String> {
    let options = JobOptions {
        nodes: a.nodes,
        ..JobOptions::new(&a.recipe)
    };
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| super::default_out(&a.recipe));
    super::finish(super::prepared(options).and_then(|mut job| {
        for d in job.prep.reading.diagnostics.items.iter() {
            say!("{}", d.render(&job.prep.reading.files));
        }
        let (_, failed) = reduce_into(&mut job, &out, a.json.as_deref(), &mut Vec::new())?;
        say!("wrote {}", out.display());
        super::sets_outcome(&failed)
    }))
}

/// Reduces every node set and writes into `out`: the set-up picture first (so that a recipe
/// whose tip or nodes cannot be read still shows why), then each set's beam model and
/// station table, the plots, and `reduction.json` at `json`, adding each path to
/// `written`. Prints what each set's members read and measured, and the sets that failed.
pub fn reduce_into(
    job: &mut Job,
    out: &Path,
    json: Option<&Path>,
    written: &mut Vec<PathBuf>,
) -> Result<(Vec<SetReduction>, Vec<fem2beam::job::FailedSet>), JobError> {
    std::fs::create_dir_all(out).map_err(|e| JobError::write(out, e))?;
    let (setup, failure) = write_setup(job, out)?;
    written.push(setup);
    if let Some(e) = failure {
        return Err(e);
    }
    let (sets, failed) = job.reduce_sets()?;
    for s in &sets {
        say_set(s, &job.prep.recipe.units);
    }
    super::say_failed(&failed);
    written.extend(write_reduction(out, job, &sets, json)?);
    Ok((sets, failed))
}

/// One set as the user reads it: per member its warnings, the tip, what every node read
/// and the stiffness of every element; then the model's warnings and total mass.
fn say_set(s: &SetReduction, units: &str) {
    for (red, member) in s.members.iter().zip(&s.model.members) {
        for w in &red.warnings {
            say!("warning: {w}");
        }
        let cut = red.cut.map_or(String::new(), |c| {
            format!(
                "; cut by planes normal to ({:.4}, {:.4}, {:.4})",
                c[0], c[1], c[2]
            )
        });
        say!(
            "member {} at {} nodes (interpolation over {}{cut}{}):",
            red.name,
            red.nodes,
            match red.interpolation {
                Interpolation::Sections => "sections",
                Interpolation::Rbe3 => "the deck's RBE3s",
                Interpolation::Planes => "the nodes' planes",
                _ => "slices",
            },
            if member.elements.iter().any(|e| e.stiffness_6x6.is_some()) {
                "; whole 6x6 sections, their 4x4 summary below"
            } else {
                ""
            },
        );
        if member.inertia.is_empty() && member.elements.iter().any(|e| !e.inertia.is_empty()) {
            say!("  inertia distributed over the elements, in slices that move with them");
        }
        say!("  tip: {}", red.tip.describe());
        say!(
            "  {:>4} {:>10} {:>6} {:>21} {:>9}",
            "node",
            "station",
            "grids",
            "read from stations",
            "condition"
        );
        for r in &red.readings {
            say!(
                "  {:>4} {:>10.4} {:>6} {:>10.4} {:>10.4} {:>9.1e}",
                r.node,
                r.station,
                r.grids,
                r.from,
                r.to,
                r.condition
            );
        }
        say!(
            "  {:>10} {:>12} {:>12} {:>12} {:>12} {:>10} {:>10} {:>9}",
            "station",
            "k11 (EA)",
            "k22 (GJ)",
            "k33 (EI out)",
            "k44 (EI in)",
            "sc e2",
            "sc e3",
            "asym"
        );
        for (el, written) in red.stiffness.iter().zip(&member.elements) {
            let (k, centre) = (&el.k, written.shear_centre);
            let offset = |i: usize| centre.map_or("-".into(), |c| format!("{:.4}", c[i]));
            say!(
                "  {:>10.4} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>10} {:>10} {:>9.1e}",
                el.station,
                k[(0, 0)],
                k[(1, 1)],
                k[(2, 2)],
                k[(3, 3)],
                offset(0),
                offset(1),
                el.asymmetry
            );
        }
    }
    for w in &s.warnings {
        say!("warning: {w}");
    }
    say!("  total mass {:.6e} ({units})", s.model.total_mass());
}
