//! `fem2beam run RECIPE [--out DIR] [--modes N] [--match-mac M] [--require CHECKS]`: the
//! main job. Reads the deck, solves the
//! built-up model, reduces every node set of the recipe, validates each against the built-up
//! model, and writes into DIR (default reduced/ beside the recipe): the beam models
//! (`beam_<N>.json`), station tables, stiffness, mass, span and mode-shape plots,
//! `validation.md`, `reduction.json`, `validation.json`, and a short report as `report.md`
//! and `report.html` (opens in a browser; the plots are beside it). The report ends with
//! where the time went. With --require, exits 1 naming every check a node set misses.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::Args;

use super::reduce::{reduce_into, ReduceArgs};
use super::validate::{validate_into, SetValidation, ValidateArgs};
use fem2beam::fem::mass_properties::grid_point_weight;
use fem2beam::reduce::prepare::Prepared;
use fem2beam::report::atomic::write_atomic;
use fem2beam::report::folder::Staged;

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
    let Some(prep) = super::prepared(&a.recipe)? else {
        return Ok(ExitCode::from(1));
    };
    for d in prep.reading.diagnostics.items.iter() {
        say!("{}", d.render(&prep.reading.files));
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
    let outcome = job(&prep, &a, staged.path(), &out, &mut clock, start);
    if let Err(super::Stop::Output(e)) = &outcome {
        // (The stage goes with `staged`; the folder stays as it was.)
        return Err(e.clone());
    }
    let manifest = serde_json::json!({
        "schema": "fem2beam-run/1",
        "recipe": a.recipe.display().to_string(),
        "deck": prep.recipe.deck.display().to_string(),
        "fem2beam_version": env!("CARGO_PKG_VERSION"),
        "seconds": start.elapsed().as_secs_f64(),
        "outcome": match &outcome {
            Ok(()) => "complete".to_string(),
            Err(super::Stop::Input(e)) => format!("stopped: {e}"),
            Err(super::Stop::Output(_)) => unreachable!("returned above"),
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

fn job(
    prep: &Prepared,
    a: &RunArgs,
    out: &Path,
    shown: &Path,
    clock: &mut Vec<(&'static str, f64)>,
    start: Instant,
) -> Result<(), super::Stop> {
    let mut lap = Instant::now();
    let mut tick = |clock: &mut Vec<(&'static str, f64)>, what: &'static str| {
        clock.push((what, lap.elapsed().as_secs_f64()));
        lap = Instant::now();
    };
    let bar = fem2beam::report::progress::Progress::new(4);
    bar.step("tip-load cases");
    let mut tips = super::TipCache::new(prep);
    for mi in 0..prep.recipe.members.len() {
        tips.get(prep, mi)?;
    }
    tick(
        clock,
        "tip-load cases: one factorisation, six solves per member",
    );
    bar.step("reduce every node set");
    let reduce = ReduceArgs {
        recipe: a.recipe.clone(),
        nodes: None,
        out: Some(shown.to_path_buf()),
        json: Some(out.join("reduction.json")),
    };
    let (models, mut failed) = reduce_into(prep, &reduce, out, &mut tips)?;
    tick(clock, "reduce every node set (stiffness, inertia, plots)");
    bar.step("built-up modes");
    let fem_modes = fem2beam::fem::solve::modes(&prep.assembled, a.modes)?;
    tick(clock, "built-up modes");
    bar.step("validate");
    let validate = ValidateArgs {
        recipe: a.recipe.clone(),
        nodes: None,
        out: Some(shown.to_path_buf()),
        json: Some(out.join("validation.json")),
        modes: a.modes,
        match_mac: a.match_mac,
        require: a.require.clone(),
    };
    let (tables, sets, failed_here) = validate_into(
        prep,
        &validate,
        out,
        &mut tips,
        Some(&fem_modes),
        Some(&models),
    )?;
    tick(
        clock,
        "validate (built-up tip response, beam statics and modes, plots)",
    );
    bar.finish();
    let total = start.elapsed().as_secs_f64();
    failed.extend(failed_here);
    let md = report(prep, a, out, &models, &failed, &tables, &sets, clock, total)?;
    for (name, text) in [
        ("report.md", md.clone()),
        (
            "report.html",
            fem2beam::report::html::page("fem2beam report", &md),
        ),
    ] {
        let path = out.join(name);
        write_atomic(&path, text.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    say_inline!("{}", summary(&sets));
    say!(
        "wrote {} ({total:.2} s)",
        shown.join("report.html").display()
    );
    super::sets_outcome(&failed)?;
    super::validate::requirements_outcome(&sets)
}

/// The headline per node set: worst tip error over the members, mass and CG, worst
/// frequency error over the matched pairs with the count of built-up modes no beam mode
/// matches, and the lowest MAC over the pairs.
fn summary(sets: &[SetValidation]) -> String {
    let mut md = String::from(
        "| set | worst tip error | mass error | CG offset | worst frequency error (matched) | unmatched modes | lowest MAC |\n|---|---|---|---|---|---|---|\n",
    );
    for s in sets {
        let tip = s
            .members
            .iter()
            .flat_map(|m| m.tip.iter().map(move |t| (m, t)))
            .max_by(|a, b| a.1.error.abs().total_cmp(&b.1.error.abs()));
        let freq = s.modal.worst_matched();
        let unmatched = s.modal.unmatched();
        let m = &s.mass;
        let cg = (0..3)
            .map(|k| (m.beam_cg[k] - m.deck_cg[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        let _ = writeln!(
            md,
            "| {} | {} | {:+.2e} | {:.3e} | {} | {} of {} | {} |",
            s.set,
            tip.map_or("-".into(), |(m, t)| format!(
                "{:+.2}% ({}, {})",
                100.0 * t.error,
                m.member,
                t.case
            )),
            (m.beam_mass - m.deck_mass) / m.deck_mass,
            cg,
            freq.map_or("-".into(), |p| format!(
                "{:+.2}% (mode {})",
                100.0 * p.error.unwrap_or(0.0),
                p.mode
            )),
            unmatched,
            s.modal.modes.len(),
            s.modal
                .lowest_mac()
                .map_or("-".into(), |mac| format!("{mac:.4}")),
        );
    }
    md
}

#[allow(clippy::too_many_arguments)]
fn report(
    prep: &Prepared,
    a: &RunArgs,
    out: &Path,
    models: &[super::WrittenModel],
    failed: &[super::FailedSet],
    tables: &str,
    sets: &[SetValidation],
    clock: &[(&'static str, f64)],
    total: f64,
) -> Result<String, String> {
    let deck = &prep.reading.deck;
    let gp = grid_point_weight(deck, &prep.mass);
    let mut md = format!(
        "# fem2beam report: {}\n\nDeck `{}`, recipe `{}`, fem2beam {}. Units: {} (as in the deck; none converted).\n\n",
        a.recipe
            .parent()
            .and_then(|p| p.file_name())
            .map_or("recipe".into(), |n| n.to_string_lossy().to_string()),
        prep.recipe.deck.display(),
        a.recipe.display(),
        env!("CARGO_PKG_VERSION"),
        prep.recipe.units
    );
    let _ = writeln!(
        md,
        "## Built-up model\n\n{} grids, {} free degrees of freedom; mass {:.6e} at CG ({:.4}, {:.4}, {:.4}) (grid point weight generator).\n",
        deck.grids.len(),
        prep.assembled.reduction.n_f(),
        gp.total(),
        gp.cg[0],
        gp.cg[1],
        gp.cg[2]
    );
    if !prep.treated.is_empty() {
        let _ = writeln!(md, "## Element sets\n\n{}", treated_table(&prep.treated));
    }
    let _ = writeln!(md, "## Beam models\n");
    for m in models {
        let _ = writeln!(md, "- node set {}: `{}`", m.set, file_name(&m.path));
    }
    for f in failed {
        let _ = writeln!(
            md,
            "- **node set {}: failed**, no beam model: {}",
            f.set, f.why
        );
    }
    let _ = writeln!(md, "\n## Summary\n\nMass error is the beam's total against the deck's, relative; the CG offset is the distance between the two CGs, in the deck's length unit. The frequency error is over the built-up modes a beam mode matches one to one (MAC at least {}); the others are counted as unmatched, and the lowest MAC is over every pair. {}\n\n{}", a.match_mac, shear_note(prep), summary(sets));
    // The validation tables, less their own title.
    md += tables.split_once('\n').map_or(tables, |x| x.1);
    let _ = writeln!(md, "\n## Plots\n");
    // The plots this run wrote: the folder may hold older ones under other names.
    let since = std::time::SystemTime::now() - std::time::Duration::from_secs_f64(total + 1.0);
    let mut svgs: Vec<String> = std::fs::read_dir(out)
        .map_err(|e| format!("cannot list {}: {e}", out.display()))?
        .filter_map(|e| e.ok())
        .filter(|e| {
            e.metadata()
                .and_then(|m| m.modified())
                .is_ok_and(|t| t >= since)
        })
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".svg"))
        .collect();
    svgs.sort();
    for s in &svgs {
        let _ = writeln!(md, "![{s}]({s})\n");
    }
    let _ = writeln!(
        md,
        "## Where the time went\n\n| step | seconds | share |\n|---|---|---|"
    );
    for (what, t) in clock {
        let _ = writeln!(md, "| {what} | {t:.3} | {:.0}% |", 100.0 * t / total);
    }
    let _ = writeln!(md, "| total | {total:.3} | 100% |");
    Ok(md)
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map_or(p.display().to_string(), |n| n.to_string_lossy().to_string())
}

/// Which members carry the measured transverse shear (Timoshenko) and which are shear-rigid.
fn shear_note(prep: &Prepared) -> String {
    let rigid: Vec<&str> = prep
        .recipe
        .members
        .iter()
        .filter(|m| !m.shear)
        .map(|m| m.name.as_str())
        .collect();
    if rigid.is_empty() {
        "The elements carry the transverse shear stiffness measured from the built-up model (Timoshenko).".into()
    } else {
        format!(
            "Members {} are shear-rigid (Euler-Bernoulli, recipe `shear = false`): the built-up model's transverse shear flexibility is not in them.",
            rigid.join(", ")
        )
    }
}

/// The recipe's element sets and what their treatment did to the deck the run solved.
pub fn treated_table(treated: &[fem2beam::reduce::treatment::Treated]) -> String {
    use fem2beam::reduce::recipe::Treatment;
    let mut t = String::from("| set | as | elements | grids | effect |\n|---|---|---|---|---|\n");
    for s in treated {
        let (how, effect) = match s.treatment {
            Treatment::Keep => ("keep", "none".to_string()),
            Treatment::Exclude => (
                "exclude",
                format!(
                    "removed with their mass and pressures; {} grids left unconnected (AUTOSPC)",
                    s.orphaned
                ),
            ),
            Treatment::Rigid => (
                "rigid",
                match s.rbe2 {
                    Some((id, gn)) => format!(
                        "RBE2 {id} on grid {gn}; {} grids already driven by other rigid elements stay elastic",
                        s.left_elastic
                    ),
                    None => String::new(),
                },
            ),
        };
        let _ = writeln!(
            t,
            "| {} | {how} | {} | {} | {effect} |",
            s.name, s.elements, s.grids
        );
    }
    t
}
