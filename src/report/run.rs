//! The main job's report, `report.md` and `report.html` (opens in a browser; the plots are
//! beside it): the deck and recipe, the built-up model's size and mass, the element sets,
//! the beam models written and the sets that failed, a summary per node set, the
//! validation's tables, every plot, and where the time went.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::reduction::put;
use crate::fem::mass_properties::grid_point_weight;
use crate::job::{FailedSet, Job, JobError, SetReduction, SetValidation};
use crate::reduce::recipe::{MassForm, SectionForm};

/// What the run did, for its report.
pub struct RunRecord<'a> {
    pub reductions: &'a [SetReduction],
    pub failed: &'a [FailedSet],
    /// `validation.md` as written.
    pub validation_md: &'a str,
    pub validations: &'a [SetValidation],
    /// Every file the run wrote before the report (its plots are shown).
    pub written: &'a [PathBuf],
    /// Each step and its seconds, and the whole run's (none: no table of the time).
    pub clock: &'a [(&'static str, f64)],
    pub total: f64,
}

/// Writes `report.md` and `report.html` into `out`; returns the Markdown and the paths.
pub fn write_report(
    out: &Path,
    job: &Job,
    run: &RunRecord,
) -> Result<(String, Vec<PathBuf>), JobError> {
    let md = report(job, run);
    let mut written = Vec::new();
    put(&mut written, out.join("report.md"), &md)?;
    let html = super::html::page("fem2beam report", &md);
    put(&mut written, out.join("report.html"), &html)?;
    Ok((md, written))
}

/// The headline per node set (printed by `fem2beam run` too): worst tip error over the members, mass and CG, worst
/// frequency error over the matched pairs with the count of built-up modes no beam mode
/// matches, and the lowest MAC over the pairs.
pub fn summary(sets: &[SetValidation]) -> String {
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
                "{:+.2}% (mode {}{})",
                100.0 * p.error.unwrap_or(0.0),
                p.mode,
                if p.section_distortion > crate::validate::DISTORTED {
                    format!(
                        ", its sections distort {:.0}%",
                        100.0 * p.section_distortion
                    )
                } else if p.unread_motion > crate::validate::UNREAD {
                    format!(
                        ", {:.0}% of it moves parts no node reads",
                        100.0 * p.unread_motion
                    )
                } else {
                    String::new()
                }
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

fn report(job: &Job, run: &RunRecord) -> String {
    let (prep, options) = (&job.prep, &job.options);
    let deck = &prep.reading.deck;
    let gp = grid_point_weight(deck, &prep.mass);
    let mut md = format!(
        "# fem2beam report: {}\n\nDeck `{}`, recipe `{}`, fem2beam {}. Units: {} (as in the deck; none converted).\n\n",
        options
            .recipe
            .parent()
            .and_then(|p| p.file_name())
            .map_or("recipe".into(), |n| n.to_string_lossy().to_string()),
        prep.recipe.deck.display(),
        options.recipe.display(),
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
    for s in run.reductions {
        let _ = writeln!(md, "- node set {}: `beam_{}.json`", s.set, s.set);
    }
    for f in run.failed {
        let _ = writeln!(
            md,
            "- **node set {}: failed**, no beam model: {}",
            f.set, f.why
        );
    }
    let _ = writeln!(md, "\n## Summary\n\nMass error is the beam's total against the deck's, relative; the CG offset is the distance between the two CGs, in the deck's length unit. The frequency error is over the built-up modes a beam mode matches one to one (MAC at least {}); the others are counted as unmatched, and the lowest MAC is over every pair. {}\n\n{}", options.match_mac, shear_note(job, run.reductions), summary(run.validations));
    md += &reduction_warnings(run.reductions);
    // The validation tables, less their own title.
    let tables = run.validation_md;
    md += tables.split_once('\n').map_or(tables, |x| x.1);
    let _ = writeln!(md, "\n## Plots\n");
    let mut svgs: Vec<String> = run
        .written
        .iter()
        .map(|p| file_name(p))
        .filter(|n| n.ends_with(".svg"))
        .collect();
    svgs.sort();
    svgs.dedup();
    for s in &svgs {
        let _ = writeln!(md, "![{s}]({s})\n");
    }
    // (A caller that kept no clock, as examples/main_job.rs, gets no table of it.)
    let total = run.total;
    if run.clock.is_empty() || total <= 0.0 {
        return md;
    }
    let _ = writeln!(
        md,
        "## Where the time went\n\n| step | seconds | share |\n|---|---|---|"
    );
    for (what, t) in run.clock {
        let _ = writeln!(md, "| {what} | {t:.3} | {:.0}% |", 100.0 * t / total);
    }
    let _ = writeln!(md, "| total | {total:.3} | 100% |");
    md
}

/// What the reduction warned of, each warning once with the node sets that gave it, as a
/// section of the report (none when nothing was said): a reader of the report alone must
/// see what the run said of its sections, its root and its attachments.
fn reduction_warnings(reductions: &[SetReduction]) -> String {
    let mut said: Vec<(&str, Vec<&str>)> = Vec::new();
    for s in reductions {
        let all = s
            .members
            .iter()
            .flat_map(|m| &m.warnings)
            .chain(&s.warnings);
        for w in all {
            match said.iter_mut().find(|(t, _)| *t == w.as_str()) {
                Some((_, sets)) if !sets.contains(&s.set.as_str()) => sets.push(&s.set),
                Some(_) => {}
                None => said.push((w, vec![&s.set])),
            }
        }
    }
    if said.is_empty() {
        return String::new();
    }
    let mut md = String::from("\n## What the reduction warned of\n\n");
    for (w, sets) in said {
        let which = if sets.len() == reductions.len() && sets.len() > 1 {
            "every node set".to_string()
        } else {
            format!("node set {}", sets.join(", "))
        };
        let _ = writeln!(md, "- {which}: {}", w.replace('\n', " "));
    }
    md
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map_or(p.display().to_string(), |n| n.to_string_lossy().to_string())
}

/// Which members carry the measured transverse shear (Timoshenko), which are shear-rigid,
/// which carry whole 6x6 sections (whose tip responses match as their tip nodes read them), which are
/// cut by oblique planes, and which carry distributed inertia.
fn shear_note(job: &Job, reductions: &[SetReduction]) -> String {
    let members = &job.prep.recipe.members;
    let rigid: Vec<&str> = members
        .iter()
        .filter(|m| !m.shear)
        .map(|m| m.name.as_str())
        .collect();
    let mut note = if rigid.is_empty() {
        "The elements carry the transverse shear stiffness measured from the built-up model (Timoshenko).".to_string()
    } else {
        format!(
            "Members {} are shear-rigid (Euler-Bernoulli, recipe `shear = false`): the built-up model's transverse shear flexibility is not in them.",
            rigid.join(", ")
        )
    };
    let (mut whole, mut kept) = (Vec::new(), Vec::new());
    for m in members
        .iter()
        .filter(|m| m.section == SectionForm::SixBySix)
    {
        let carried = reductions.iter().any(|s| {
            s.model
                .members
                .iter()
                .filter(|b| b.name == m.name)
                .any(|b| b.elements.iter().any(|e| e.stiffness_6x6.is_some()))
        });
        if carried { &mut whole } else { &mut kept }.push(m.name.as_str());
    }
    let who = |names: &[&str], one: &str, many: &str| {
        if names.len() == 1 {
            format!("Member {} {one}", names[0])
        } else {
            format!("Members {} {many}", names.join(", "))
        }
    };
    if !whole.is_empty() {
        note += &format!(
            " {} whole 6x6 sections (`section = \"6x6\"`): each element has the flexibility its six tip cases measure, so the tip responses are the built-up model's as the tip node reads them and the modes are the check (the tip node reads the grids that carry the tip loads, or at a joint its end plane, through which the validation then reads the built-up tip too; symmetrising a measured flexibility keeps each load's own response, so the tips differ mostly where a member carries another's loads otherwise than its own tip cases loaded it, at a joint or an attachment, which the reduction's warnings below name).",
            who(&whole, "carries", "carry")
        );
    }
    if !kept.is_empty() {
        note += &format!(
            " {} for whole 6x6 sections and kept the 4x4: the measured ones were not positive definite (see the reduction's warnings).",
            who(&kept, "asked", "asked")
        );
    }
    let cut: Vec<String> = members
        .iter()
        .filter_map(|m| {
            let c = m.cut?;
            Some(format!(
                "{} normal to ({}, {}, {})",
                m.name, c[0], c[1], c[2]
            ))
        })
        .collect();
    if !cut.is_empty() {
        note += &format!(
            " Sections and slices are cut by oblique planes (`cut`; docs/method.md, \"Oblique sections\"): {}.",
            cut.join("; ")
        );
    }
    let distributed: Vec<&str> = members
        .iter()
        .filter(|m| m.mass == MassForm::Distributed)
        .map(|m| m.name.as_str())
        .collect();
    if !distributed.is_empty() {
        note += &format!(
            " {} distributed inertia (`mass = \"distributed\"`; docs/method.md, \"Distributed inertia\"): each element carries its own span slices, moved with its interpolated motion, instead of masses lumped at the nodes.",
            who(&distributed, "carries", "carry")
        );
    }
    note
}

/// The recipe's element sets and what their treatment did to the deck the run solved.
pub fn treated_table(treated: &[crate::reduce::treatment::Treated]) -> String {
    use crate::reduce::recipe::Treatment;
    let mut t = String::from("| set | as | elements | grids | effect |\n|---|---|---|---|---|\n");
    for s in treated {
        let (how, effect) = match s.treatment {
            Treatment::Keep => ("keep", "none".to_string()),
            Treatment::Mounted => (
                "mounted",
                "kept in the built-up model; in the beam model one body at its centre of gravity on the spring its inertial loads measure against its host (see the warnings)".to_string(),
            ),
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
