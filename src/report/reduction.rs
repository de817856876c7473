//! The reduction's files: per node set the beam model (`beam_<N>.json`, the converters
//! crate's format) and the station table (`stations_<N>.csv`: member, station, length,
//! k11..k44 and the couplings, the shear stiffness GA2, GA3 (empty when shear-rigid), the
//! shear centre's offsets ys, zs along e2, e3 (empty where none is carried), asymmetry, and
//! 1 for an end element); per member the stiffness terms and the mass per unit length
//! along the span, one curve per node set (the dissertation's Figures 2.6-2.11); and, when
//! asked, `reduction.json`.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::json;

use super::atomic::write_atomic;
use super::svg::{line_plot, Series};
use crate::job::{Job, JobError, MemberReduction, SetReduction};
use fem2beam_converters::beam_model::{Constraint, Member};

/// Writes `text` to `path` whole, and records the path.
pub(crate) fn put(written: &mut Vec<PathBuf>, path: PathBuf, text: &str) -> Result<(), JobError> {
    write_atomic(&path, text.as_bytes()).map_err(|e| JobError::write(&path, e))?;
    written.push(path);
    Ok(())
}

/// Writes every set's beam model and station table, the plots, and `reduction.json` at
/// `json`; returns the paths written.
pub fn write_reduction(
    out: &Path,
    job: &Job,
    sets: &[SetReduction],
    json: Option<&Path>,
) -> Result<Vec<PathBuf>, JobError> {
    let mut written = Vec::new();
    for s in sets {
        let path = out.join(format!("beam_{}.json", s.set));
        put(&mut written, path, &s.model.to_json())?;
        let path = out.join(format!("stations_{}.csv", s.set));
        put(&mut written, path, &stations_csv(s))?;
    }
    written.extend(plots(out, &job.prep.recipe.units, sets)?);
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&json!({
            "schema": "fem2beam-reduce/1",
            "units": job.prep.recipe.units,
            "reductions": summary(job, sets),
        }))
        .map_err(|e| JobError::Input(e.to_string()))?;
        put(&mut written, path.to_path_buf(), &text)?;
    }
    Ok(written)
}

/// A set's station table: one row per element of every member. `measured_flexibility` is 1
/// where the element carries its measured flexibility beside its section (beam-model format
/// 0.8): the beam uses that, and the row's section is the nearest elastic one.
pub fn stations_csv(s: &SetReduction) -> String {
    let mut csv = String::from(
        "member,station,length,k11,k22,k33,k44,k12,k13,k14,k23,k24,k34,ga2,ga3,ys,zs,asymmetry,end_element,measured_flexibility\n",
    );
    let text = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
    for (red, member) in s.members.iter().zip(&s.model.members) {
        let last = red.stiffness.len().saturating_sub(1);
        for (idx, el) in red.stiffness.iter().enumerate() {
            let k = &el.k;
            // As written to the model: none when the recipe asks for shear-rigid elements.
            let shear = member.elements[idx].shear;
            let centre = member.elements[idx].shear_centre;
            let _ = writeln!(
                csv,
                "{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{},{},{},{:e},{},{}",
                red.name,
                el.station,
                el.length,
                k[(0, 0)],
                k[(1, 1)],
                k[(2, 2)],
                k[(3, 3)],
                k[(0, 1)],
                k[(0, 2)],
                k[(0, 3)],
                k[(1, 2)],
                k[(1, 3)],
                k[(2, 3)],
                text(shear.map(|g| g[0])),
                text(shear.map(|g| g[1])),
                text(centre.map(|c| c[0])),
                text(centre.map(|c| c[1])),
                el.asymmetry,
                u8::from(idx == 0 || idx == last),
                u8::from(member.elements[idx].flexibility_6x6.is_some())
            );
        }
    }
    csv
}

/// Each member's reduction in `reduction.json`: its nodes, warnings, how it read the
/// structure and its tip, what held its root, every node's reading, and per element the
/// station, the stiffness and per node the mass.
fn summary(job: &Job, sets: &[SetReduction]) -> Vec<serde_json::Value> {
    let mut v = Vec::new();
    for s in sets {
        for (red, member) in s.members.iter().zip(&s.model.members) {
            let tip = &red.tip;
            let mut entry = json!({
                "member": red.name, "nodes": red.nodes, "warnings": red.warnings,
                "interpolation": red.interpolation,
                "cut": red.cut,
                "section": if member.elements.iter().any(|e| e.stiffness_6x6.is_some()) {
                    "6x6"
                } else {
                    "4x4"
                },
                "root": job.prep.holds.iter().find(|h| h.member() == red.name),
                "tip": { "loading": tip.kind, "grids": tip.grids,
                         "note": tip.note, "described": tip.describe() },
                "readings": red.readings,
                "stations": red.stiffness.iter().map(|e| e.station).collect::<Vec<_>>(),
                "stiffness": member.elements.iter().map(|e| e.stiffness).collect::<Vec<_>>(),
                "inertia": inertia_form(member),
                "mass": member_masses(member) });
            let slices = slice_masses(member);
            if !slices.is_empty() {
                entry["slice_mass"] = json!(slices);
            }
            v.push(entry);
        }
        // Mounted parts follow the members in the model (see crate::reduce::mount).
        for part in &s.model.members[s.members.len().min(s.model.members.len())..] {
            let Some(node) = part.nodes.first() else {
                continue;
            };
            let held = s.model.constraints.iter().find_map(|c| match c {
                Constraint::Spring {
                    node: n,
                    to,
                    stiffness,
                } if *n == node.id => Some((*to, Some(stiffness.clone()))),
                Constraint::Rigid { node: n, to } if *n == node.id => Some((Some(*to), None)),
                _ => None,
            });
            v.push(json!({
                "member": part.name, "set": s.set, "mounted": true,
                "centre_of_gravity": node.position,
                "mass": part.inertia.iter().map(|i| i.mass).sum::<f64>(),
                "inertia": part.inertia.first().map(|i| i.inertia),
                "host_node": held.as_ref().and_then(|h| h.0),
                "spring": held.and_then(|h| h.1) }));
        }
    }
    v
}

/// How a member carries its inertia: at its nodes, on its elements, or half of each.
fn inertia_form(member: &Member) -> &'static str {
    let on_elements = member.elements.iter().any(|e| !e.inertia.is_empty());
    match (member.inertia.is_empty(), on_elements) {
        (true, _) => "distributed",
        (false, true) => "mixed",
        (false, false) => "lumped",
    }
}

/// The masses of the elements' slices (root to tip), where they carry any beside the nodes.
fn slice_masses(member: &Member) -> Vec<f64> {
    if member.inertia.is_empty() {
        return Vec::new();
    }
    member
        .elements
        .iter()
        .flat_map(|e| e.inertia.iter().map(|i| i.mass))
        .collect()
}

/// The member's masses as its beam model carries them: one per node where they are lumped
/// (the nodes' half where mixed, the slices' then in `slice_mass`), one per element slice
/// (root to tip) where they are distributed.
fn member_masses(member: &Member) -> Vec<f64> {
    if member.inertia.is_empty() {
        member
            .elements
            .iter()
            .flat_map(|e| e.inertia.iter().map(|i| i.mass))
            .collect()
    } else {
        member.inertia.iter().map(|i| i.mass).collect()
    }
}

/// Mass per unit length along the member: at each node, where the masses are lumped (a
/// slice runs half-way to each neighbour, so its width is half the two elements' lengths
/// beside its node, one at the ends); at each element's middle, where they are distributed
/// (its slices' mass over its length: a slice narrower than the mesh's grid rows may hold
/// none or one, so slice by slice the line would alias the mesh).
fn mass_per_length(member: &Member) -> Vec<(f64, f64)> {
    let lengths: Vec<f64> = member.elements.iter().map(|e| e.length).collect();
    if member.inertia.is_empty() {
        return member
            .elements
            .iter()
            .zip(&member.nodes)
            .map(|(e, a)| {
                let m: f64 = e.inertia.iter().map(|i| i.mass).sum();
                (a.station + 0.5 * e.length, m / e.length)
            })
            .collect();
    }
    member
        .nodes
        .iter()
        .zip(&member.inertia)
        .enumerate()
        .map(|(k, (node, i))| {
            let before = if k > 0 { lengths[k - 1] } else { 0.0 };
            let after = lengths.get(k).copied().unwrap_or(0.0);
            (node.station, i.mass / (0.5 * (before + after)))
        })
        .collect()
}

/// The stiffness terms plotted, with their names.
const TERMS: [(usize, usize, &str); 10] = [
    (0, 0, "k11 (extension)"),
    (1, 1, "k22 (torsion)"),
    (2, 2, "k33 (out-of-plane bending)"),
    (3, 3, "k44 (in-plane bending)"),
    (0, 1, "k12"),
    (0, 2, "k13"),
    (0, 3, "k14"),
    (1, 2, "k23"),
    (1, 3, "k24"),
    (2, 3, "k34"),
];

/// Every stiffness term and the mass per unit length along the span, per member (by name,
/// in name order), one curve per node set.
fn plots(out: &Path, units: &str, sets: &[SetReduction]) -> Result<Vec<PathBuf>, JobError> {
    let mut by_member: BTreeMap<&str, Vec<(&MemberReduction, &Member)>> = BTreeMap::new();
    for s in sets {
        for (red, member) in s.members.iter().zip(&s.model.members) {
            by_member.entry(&red.name).or_default().push((red, member));
        }
    }
    let mut written = Vec::new();
    let station = format!("station ({units})");
    for (name, curves) in by_member {
        for (i, j, term) in TERMS {
            let series: Vec<Series> = curves
                .iter()
                .map(|(red, member)| Series {
                    name: format!("{} nodes", red.nodes),
                    points: red
                        .stiffness
                        .iter()
                        .zip(&member.elements)
                        .map(|(s, e)| (s.station, e.stiffness[i][j]))
                        .collect(),
                })
                .collect();
            let svg = line_plot(&format!("{name}: {term}"), &station, "stiffness", &series);
            let path = out.join(format!("{name}_k{}{}.svg", i + 1, j + 1));
            put(&mut written, path, &svg)?;
        }
        let series: Vec<Series> = curves
            .iter()
            .map(|(red, member)| Series {
                name: format!("{} nodes", red.nodes),
                points: mass_per_length(member),
            })
            .collect();
        let title = format!("{name}: mass per unit length");
        let svg = line_plot(&title, &station, "mass / length", &series);
        put(&mut written, out.join(format!("{name}_mass.svg")), &svg)?;
    }
    Ok(written)
}
