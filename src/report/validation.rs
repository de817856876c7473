//! The validation's files: `validation.md` (the dissertation's Tables 2.1-2.3 per node set,
//! and the flutter onsets side by side), the span and mode-shape plots
//! (`<member>_span_<load>.svg`, `<member>_<N>_mode<k>.svg`), the cross-MAC matrix
//! (`<member>_<N>_mac.svg`, matched pairs outlined) and, when asked, `validation.json`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::json;

use super::reduction::put;
use super::svg::{line_plot, matrix_plot, Series};
use crate::job::{FailedSet, Job, JobError, SetValidation};

/// Writes `validation.md`, the plots and, at `json`, every number; returns the Markdown and
/// the paths written.
pub fn write_validation(
    out: &Path,
    job: &Job,
    sets: &[SetValidation],
    failed: &[FailedSet],
    json: Option<&Path>,
) -> Result<(String, Vec<PathBuf>), JobError> {
    let units = &job.prep.recipe.units;
    let mut md = format!(
        "# Validation of the beam models of {}\n\nUnits: {units}.\n",
        job.options.recipe.display()
    );
    md += &tables(sets);
    let mut written = plots(out, units, sets)?;
    put(&mut written, out.join("validation.md"), &md)?;
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&json!({
            "schema": "fem2beam-validate/3",
            "units": units,
            "validations": sets,
            "failed": failed,
        }))
        .map_err(|e| JobError::Input(e.to_string()))?;
        put(&mut written, path.to_path_buf(), &text)?;
    }
    Ok((md, written))
}

/// Tables 2.1-2.3, one row per node set (and member, and load or mode).
fn tables(sets: &[SetValidation]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "\n## Tip response (Table 2.1)\n\nEach member's tip loaded in turn on the whole beam model and on the built-up model.\n\n| set | member | nodes | load | beam | built-up | error |\n|---|---|---|---|---|---|---|");
    for s in sets {
        for m in &s.members {
            for t in &m.tip {
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {} | {:.6e} | {:.6e} | {:+.2}% |",
                    s.set,
                    m.member,
                    m.nodes,
                    t.case,
                    t.beam,
                    t.built_up,
                    100.0 * t.error
                );
            }
        }
    }
    md += &modes_table(sets);
    if sets.iter().any(|s| s.flutter.is_some()) {
        let _ = writeln!(md, "\n## Flutter\n\nThe recipe's strips on both models: the beam's modes, and the built-up model's read at the same nodes.\n\n| set | beam speed | built-up speed | error | beam Hz | built-up Hz | error |\n|---|---|---|---|---|---|---|");
        let cell = |c: &Option<crate::aeroelastic::flutter::Crossing>,
                    f: fn(&crate::aeroelastic::flutter::Crossing) -> f64| {
            c.as_ref()
                .map_or("none".to_string(), |c| format!("{:.6e}", f(c)))
        };
        let pct = |e: Option<f64>| e.map_or("-".to_string(), |e| format!("{:+.2}%", 100.0 * e));
        for s in sets {
            if let Some(f) = &s.flutter {
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {} | {} | {} | {} |",
                    s.set,
                    cell(&f.beam, |c| c.speed),
                    cell(&f.built_up, |c| c.speed),
                    pct(f.speed_error),
                    cell(&f.beam, |c| c.frequency_hz),
                    cell(&f.built_up, |c| c.frequency_hz),
                    pct(f.frequency_error)
                );
            }
        }
    }
    let _ = writeln!(md, "\n## Mass (Table 2.2)\n\n| set | beam mass | deck mass | beam CG | deck CG |\n|---|---|---|---|---|");
    for s in sets {
        let mc = &s.mass;
        let _ = writeln!(
            md,
            "| {} | {:.6e} | {:.6e} | ({:.4}, {:.4}, {:.4}) | ({:.4}, {:.4}, {:.4}) |",
            s.set,
            mc.beam_mass,
            mc.deck_mass,
            mc.beam_cg[0],
            mc.beam_cg[1],
            mc.beam_cg[2],
            mc.deck_cg[0],
            mc.deck_cg[1],
            mc.deck_cg[2]
        );
    }
    md
}

/// Table 2.3: each built-up mode against the beam mode the one-to-one pairing gave it; a
/// pair below the match MAC is "no match" with its best candidates, and the beam modes no
/// match uses are listed.
fn modes_table(sets: &[SetValidation]) -> String {
    let mut md = String::new();
    let threshold = sets.first().map_or(0.8, |s| s.modal.match_mac);
    let _ = writeln!(md, "\n## Modes (Table 2.3)\n\nEach built-up mode is paired with a different beam mode, the pairing of greatest total MAC over the nodes' six components among the pairs that match; a pair of MAC below {threshold} is not the same mode and has no frequency error. A built-up mode's section distortion is the share of its motion, on the grids the nodes read, that their sections' rigid motions do not carry: what no beam can carry. Its unread motion is the share of its kinetic energy in grids no node reads (parts left out of the reading, which the beam holds rigid as lumped mass) moving relative to the section beside them: what this beam does not carry.\n\n| set | built-up mode | Hz | beam mode | Hz | error | MAC | section distortion | unread motion |\n|---|---|---|---|---|---|---|---|---|");
    for s in sets {
        for p in &s.modal.modes {
            let beam = p.beam_mode.map_or("-".into(), |j| j.to_string());
            let hz = p.beam_hz.map_or("-".into(), |f| format!("{f:.4}"));
            let error = match p.error {
                Some(e) => format!("{:+.2}%", 100.0 * e),
                None => {
                    let best: Vec<String> = p
                        .candidates
                        .iter()
                        .map(|c| format!("{} at {:.2}", c.beam_mode, c.mac))
                        .collect();
                    format!("no match (best beam modes: {})", best.join(", "))
                }
            };
            let _ = writeln!(
                md,
                "| {} | {} | {:.4} | {beam} | {hz} | {error} | {:.4} | {:.1}% | {:.1}% |",
                s.set,
                p.mode,
                p.built_up_hz,
                p.mac,
                100.0 * p.section_distortion,
                100.0 * p.unread_motion
            );
        }
    }
    for s in sets {
        if let Some(w) = crate::validate::distorted_modes(&s.modal.modes) {
            let _ = writeln!(md, "\nSet {}: {w}.", s.set);
        }
        if let Some(w) = crate::validate::unread_modes(&s.modal.modes) {
            let _ = writeln!(md, "\nSet {}: {w}.", s.set);
        }
    }
    for s in sets
        .iter()
        .filter(|s| !s.modal.unpaired_beam_modes.is_empty())
    {
        let list: Vec<String> = s
            .modal
            .unpaired_beam_modes
            .iter()
            .map(|u| {
                format!(
                    "{} ({:.4} Hz, best MAC {:.2})",
                    u.beam_mode, u.beam_hz, u.best_mac
                )
            })
            .collect();
        let _ = writeln!(
            md,
            "\nSet {}: beam modes among the first {} that match no built-up mode: {}.",
            s.set,
            s.modal.modes.len(),
            list.join(", ")
        );
    }
    if sets.iter().any(|s| !s.missed.is_empty()) {
        let _ = writeln!(md, "\n## Requirements missed\n");
        for s in sets {
            for m in &s.missed {
                let _ = writeln!(md, "- set {}: {m}", s.set);
            }
        }
    }
    md
}

const COMPONENT: [&str; 6] = ["u", "v", "w", "twist", "theta_2", "theta_3"];

/// Per member: the displacement along the span under each tip load (the built-up curve at
/// the finest node set, the beam's at each), and each node set's mode shapes beside the
/// built-up ones.
fn plots(out: &Path, units: &str, sets: &[SetValidation]) -> Result<Vec<PathBuf>, JobError> {
    let mut written = Vec::new();
    let Some(first) = sets.first() else {
        return Ok(written);
    };
    for (mi, member) in first.members.iter().map(|m| &m.member).enumerate() {
        for (name, svg) in span_plots(units, sets, mi, member) {
            put(&mut written, out.join(name), &svg)?;
        }
        for s in sets {
            let name = format!("{member}_{}_mac.svg", s.set);
            put(&mut written, out.join(name), &mac_plot(s, mi, member))?;
            for (name, svg) in mode_plots(units, s, mi, member) {
                put(&mut written, out.join(name), &svg)?;
            }
        }
    }
    Ok(written)
}

/// Member `mi`'s displacement along the span under each tip load: the built-up curve at
/// the finest node set, the beam's at each. (file name, SVG) per load.
fn span_plots(
    units: &str,
    sets: &[SetValidation],
    mi: usize,
    member: &str,
) -> Vec<(String, String)> {
    let finest = sets
        .iter()
        .max_by_key(|s| s.members[mi].nodes)
        .expect("one set at least");
    let mut plots = Vec::new();
    for (k, curve) in finest.members[mi].span.iter().enumerate() {
        let mut series = vec![Series {
            name: "built-up".into(),
            points: curve
                .stations
                .iter()
                .copied()
                .zip(curve.built_up.iter().copied())
                .collect(),
        }];
        for s in sets {
            let c = &s.members[mi].span[k];
            series.push(Series {
                name: format!("beam, {} nodes", s.members[mi].nodes),
                points: c
                    .stations
                    .iter()
                    .copied()
                    .zip(c.beam.iter().copied())
                    .collect(),
            });
        }
        let what = COMPONENT[curve.component - 1];
        let svg = line_plot(
            &format!(
                "{member}: {what} along the span under the tip {}",
                curve.case
            ),
            &format!("station ({units})"),
            what,
            &series,
        );
        plots.push((
            format!("{member}_span_{}.svg", curve.case.replace(' ', "_")),
            svg,
        ));
    }
    plots
}

/// Set `s`'s cross-MAC of member `mi`, the matched pairs outlined.
fn mac_plot(s: &SetValidation, mi: usize, member: &str) -> String {
    let rows: Vec<String> = s
        .modal
        .modes
        .iter()
        .map(|p| format!("{}: {:.4} Hz", p.mode, p.built_up_hz))
        .collect();
    let cols: Vec<String> = s
        .modal
        .beam_hz
        .iter()
        .enumerate()
        .map(|(j, f)| format!("{}\n{f:.4}", j + 1))
        .collect();
    let marked: Vec<Option<usize>> = s
        .modal
        .modes
        .iter()
        .map(|p| p.beam_mode.filter(|_| p.matched).map(|j| j - 1))
        .collect();
    matrix_plot(
        &format!(
            "{member}, set {}: MAC of the modes (matched pairs outlined)",
            s.set
        ),
        "built-up mode",
        "beam mode (Hz)",
        &rows,
        &cols,
        &s.modal.member_cross_mac[mi],
        &marked,
    )
}

/// Set `s`'s mode shapes of member `mi`, each built-up mode beside its beam mode: w, v and
/// the twist times the member's length. (file name, SVG) per mode.
fn mode_plots(units: &str, s: &SetValidation, mi: usize, member: &str) -> Vec<(String, String)> {
    let m = &s.members[mi];
    let stations: Vec<f64> = m.span.first().map_or(Vec::new(), |c| c.stations.clone());
    let length = stations.last().copied().unwrap_or(1.0);
    let mut plots = Vec::new();
    for p in &s.modal.modes {
        let mut series = Vec::new();
        for (c, label) in [(2, "w"), (1, "v"), (3, "twist x L")] {
            let scale = if c >= 3 { length } else { 1.0 };
            let beam = p.beam_shape.get(mi);
            for (who, shape) in [("built-up", p.built_up_shape.get(mi)), ("beam", beam)] {
                let Some(shape) = shape else { continue };
                series.push(Series {
                    name: format!("{who} {label}"),
                    points: stations
                        .iter()
                        .zip(shape.iter())
                        .map(|(x, v)| (*x, v[c] * scale))
                        .collect(),
                });
            }
        }
        let beam = match (p.beam_mode, p.beam_hz) {
            (Some(j), Some(f)) if p.matched => {
                format!("beam {j} {f:.2} Hz, MAC {:.3}", p.mac)
            }
            (Some(j), Some(f)) => {
                format!("no match: assigned beam {j} {f:.2} Hz, MAC {:.3}", p.mac)
            }
            _ => "no beam mode".into(),
        };
        let svg = line_plot(
            &format!(
                "{member}, set {}: mode {} {:.2} Hz, {beam}",
                s.set, p.mode, p.built_up_hz
            ),
            &format!("station ({units})"),
            "shape (largest motion 1)",
            &series,
        );
        plots.push((format!("{member}_{}_mode{}.svg", s.set, p.mode), svg));
    }
    plots
}
