//! `fem2beam reduce RECIPE [--nodes N] [--out DIR] [--json FILE]`: one beam model per node
//! count (`beam_<N>.json`, the converters crate's format) and a station table
//! (`stations_<N>.csv`: member, station, length, k11..k44 and the couplings, the shear
//! stiffness GA2, GA3 (empty when shear-rigid), the shear centre's offsets ys, zs along e2, e3
//! (empty where none is carried), asymmetry, and 1 for an end element).

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::json;

use fem2beam::reduce::model::reduce_member;
use fem2beam::report::atomic::write_atomic;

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
    let Some(prep) = super::prepared(&a.recipe)? else {
        return Ok(ExitCode::from(1));
    };
    for d in prep.reading.diagnostics.items.iter() {
        say!("{}", d.render(&prep.reading.files));
    }
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| super::default_out(&a.recipe));
    let mut tips = super::TipCache::new(&prep);
    super::finish(
        reduce_into(&prep, &a, &out, &mut tips)
            .and_then(|(_, failed)| super::sets_outcome(&failed)),
    )
}

/// Writes `setup.svg` (see [`fem2beam::report::setup`]) for the recipe's first node set:
/// the structure, each member's axis and nodes, the grids they read and the tip's grids.
/// Returns the first member's tip error, if any, for the caller to stop on after the picture
/// is written.
fn write_setup(
    prep: &fem2beam::reduce::prepare::Prepared,
    a: &ReduceArgs,
    out: &std::path::Path,
    tips: &mut super::TipCache,
) -> Result<Option<super::Stop>, super::Stop> {
    use fem2beam::reduce::model::member_reading;
    use fem2beam::reduce::reading::node_grids;
    use fem2beam::report::setup::{setup_svg, SetupMember};
    let (recipe, deck) = (&prep.recipe, &prep.reading.deck);
    let x = &deck.frames.grid_basic;
    let Some(set) = recipe.node_sets(a.nodes).into_iter().next() else {
        return Ok(None);
    };
    let mut members = Vec::new();
    let mut failure = None;
    for (mi, m) in recipe.members.iter().enumerate() {
        let axis = m.axis(&set.layouts[mi]).ok();
        let read = axis
            .as_ref()
            .and_then(|ax| {
                node_grids(deck, ax, &member_reading(deck, m, ax, &prep.owners[mi])).ok()
            })
            .map_or(Vec::new(), |(grids, _)| {
                let mut g: Vec<usize> = grids.iter().flat_map(|n| n.iter().map(|r| r.0)).collect();
                g.sort_unstable();
                g.dedup();
                g.into_iter().map(|g| x[g]).collect()
            });
        let tip = match tips.get(prep, mi) {
            Ok(t) => t.tip.loaded_grids().into_iter().map(|g| x[g]).collect(),
            Err(e) => {
                failure.get_or_insert(e);
                Vec::new()
            }
        };
        members.push(SetupMember {
            name: m.name.clone(),
            nodes: axis.map_or(Vec::new(), |ax| ax.nodes),
            read,
            tip,
        });
    }
    let edges: Vec<_> = fem2beam::reduce::selection::element_edges(deck)
        .into_iter()
        .map(|(i, j)| (x[i], x[j]))
        .collect();
    let frame = prep
        .axes
        .first()
        .map_or(nalgebra::Matrix3::identity(), |ax| ax.frame);
    let svg = setup_svg(
        &format!(
            "set-up of {} at node set {}",
            a.recipe.display(),
            set.name()
        ),
        &edges,
        &members,
        &frame,
    );
    let path = out.join("setup.svg");
    write_atomic(&path, svg.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(failure)
}

/// Reduces every node set into `out`: beam models, station tables, stiffness and mass plots.
/// Returns the beam models written, one per node set that could be reduced, in the recipe's
/// order, and the sets that could not (each named with why; the others go on). Every set
/// failing is an input error.
pub fn reduce_into(
    prep: &fem2beam::reduce::prepare::Prepared,
    a: &ReduceArgs,
    out: &std::path::Path,
    tips: &mut super::TipCache,
) -> Result<(Vec<super::WrittenModel>, Vec<super::FailedSet>), super::Stop> {
    let (recipe, deck, asm, mass) = (
        &prep.recipe,
        &prep.reading.deck,
        &prep.assembled,
        &prep.mass,
    );
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    // The set-up first, so that a recipe whose tip or nodes cannot be read still shows why.
    if let Some(e) = write_setup(prep, a, out, tips)? {
        return Err(e);
    }
    let mut written = Vec::new();
    let owners = &prep.owners;
    let mut summary = Vec::new();
    // Per member: (node count, stations, 4x4 per element, slice mass per unit length).
    type Curves = Vec<(usize, Vec<f64>, Vec<[[f64; 4]; 4]>, Vec<(f64, f64)>)>;
    let mut curves: std::collections::BTreeMap<String, Curves> = std::collections::BTreeMap::new();
    let mut failed = Vec::new();
    for set in recipe.node_sets(a.nodes) {
        let name = set.name();
        // The set's members, reduced; an input error fails this set alone.
        let mut set_curves = Vec::new();
        let mut set_summary = Vec::new();
        let reduced = super::per_set(&name, &mut failed, || {
            let mut members = Vec::new();
            let mut csv = String::from(
            "member,station,length,k11,k22,k33,k44,k12,k13,k14,k23,k24,k34,ga2,ga3,ys,zs,asymmetry,end_element\n",
        );
            for (mi, m) in recipe.members.iter().enumerate() {
                let layout = &set.layouts[mi];
                let n = layout.count();
                let tip_cases = tips.get(prep, mi)?;
                let red =
                    reduce_member(deck, asm, mass, m, &owners[mi], tip_cases, layout.clone())?;
                for w in &red.warnings {
                    say!("warning: {w}");
                }
                say!(
                    "member {} at {n} nodes (interpolation over {}):",
                    m.name,
                    match red.interpolation {
                        fem2beam::reduce::recipe::Interpolation::Sections => "sections",
                        fem2beam::reduce::recipe::Interpolation::Rbe3 => "the deck's RBE3s",
                        _ => "slices",
                    }
                );
                say!("  tip: {}", tip_cases.tip.describe());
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
                let last = red.stiffness.len().saturating_sub(1);
                for (idx, el) in red.stiffness.iter().enumerate() {
                    let k = &el.k;
                    // As written to the model: none when the recipe asks for shear-rigid elements.
                    let shear = red.member.elements[idx].shear;
                    let centre = red.member.elements[idx].shear_centre;
                    let near_end = u8::from(idx == 0 || idx == last);
                    say!(
                        "  {:>10.4} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>10} {:>10} {:>9.1e}",
                        el.station,
                        k[(0, 0)],
                        k[(1, 1)],
                        k[(2, 2)],
                        k[(3, 3)],
                        centre.map_or("-".into(), |c| format!("{:.4}", c[0])),
                        centre.map_or("-".into(), |c| format!("{:.4}", c[1])),
                        el.asymmetry
                    );
                    let _ = writeln!(
                    csv,
                    "{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{},{},{},{:e},{}",
                    m.name,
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
                    shear.map_or("".into(), |g| format!("{:e}", g[0])),
                    shear.map_or("".into(), |g| format!("{:e}", g[1])),
                    centre.map_or("".into(), |c| format!("{:e}", c[0])),
                    centre.map_or("".into(), |c| format!("{:e}", c[1])),
                    el.asymmetry,
                    near_end
                );
                }
                // A slice runs half-way to each neighbour: its width is half the two elements'
                // lengths beside its node (one at the ends).
                let lengths: Vec<f64> = red.member.elements.iter().map(|e| e.length).collect();
                let per_length: Vec<(f64, f64)> = red
                    .member
                    .nodes
                    .iter()
                    .zip(&red.member.inertia)
                    .enumerate()
                    .map(|(k, (node, i))| {
                        let before = if k > 0 { lengths[k - 1] } else { 0.0 };
                        let after = lengths.get(k).copied().unwrap_or(0.0);
                        (node.station, i.mass / (0.5 * (before + after)))
                    })
                    .collect();
                set_curves.push((
                    m.name.clone(),
                    (
                        n,
                        red.stiffness.iter().map(|e| e.station).collect(),
                        red.member.elements.iter().map(|e| e.stiffness).collect(),
                        per_length,
                    ),
                ));
                set_summary.push(
                    json!({ "member": m.name, "nodes": n, "warnings": red.warnings,
                "interpolation": red.interpolation,
                "root": prep.holds.iter().find(|h| h.member() == m.name),
                "tip": { "loading": tip_cases.tip.kind, "grids": tip_cases.tip.grids,
                         "note": tip_cases.tip.note, "described": tip_cases.tip.describe() },
                "readings": red.readings,
                "stations": red.stiffness.iter().map(|e| e.station).collect::<Vec<_>>(),
                "stiffness": red.member.elements.iter().map(|e| e.stiffness).collect::<Vec<_>>(),
                "mass": red.member.inertia.iter().map(|i| i.mass).collect::<Vec<_>>() }),
                );
                members.push(red);
            }
            Ok((members, csv))
        })?;
        let Some((members, csv)) = reduced else {
            continue;
        };
        let (model, joined) =
            fem2beam::reduce::model::join_reduced(super::header(prep, &a.recipe), members);
        for w in &joined {
            say!("warning: {w}");
        }
        // What the beam solver would refuse is not written: the set fails by name.
        if let Err(why) = fem2beam::beam::check::check_model(&model) {
            let why = format!("the reduced beam model is not one the beam solver takes: {why}");
            say!("node set {name}: error: {why}");
            failed.push(super::FailedSet { set: name, why });
            continue;
        }
        for (member, c) in set_curves {
            curves.entry(member).or_default().push(c);
        }
        summary.extend(set_summary);
        say!("  total mass {:.6e} ({})", model.total_mass(), recipe.units);
        let path = out.join(format!("beam_{name}.json"));
        write_atomic(&path, model.to_json().as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let csv_path = out.join(format!("stations_{name}.csv"));
        write_atomic(&csv_path, csv.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", csv_path.display()))?;
        written.push(super::WrittenModel {
            set: name,
            path,
            model,
        });
    }
    // Plots: every stiffness term and the mass per unit length along the span, one curve per
    // node set (the dissertation's Figures 2.6-2.11).
    let terms = [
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
    for (member, sets) in &curves {
        for (i, j, name) in terms {
            let series: Vec<fem2beam::report::svg::Series> = sets
                .iter()
                .map(|(n, st, k, _)| fem2beam::report::svg::Series {
                    name: format!("{n} nodes"),
                    points: st.iter().zip(k).map(|(s, k)| (*s, k[i][j])).collect(),
                })
                .collect();
            let svg = fem2beam::report::svg::line_plot(
                &format!("{member}: {name}"),
                &format!("station ({})", recipe.units),
                "stiffness",
                &series,
            );
            let path = out.join(format!("{member}_k{}{}.svg", i + 1, j + 1));
            write_atomic(&path, svg.as_bytes())
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
        let series: Vec<fem2beam::report::svg::Series> = sets
            .iter()
            .map(|(n, _, _, m)| fem2beam::report::svg::Series {
                name: format!("{n} nodes"),
                points: m.clone(),
            })
            .collect();
        let svg = fem2beam::report::svg::line_plot(
            &format!("{member}: mass per unit length"),
            &format!("station ({})", recipe.units),
            "mass / length",
            &series,
        );
        let path = out.join(format!("{member}_mass.svg"));
        write_atomic(&path, svg.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    // (`run` writes into a stage and names the folder it becomes.)
    say!("wrote {}", a.out.as_deref().unwrap_or(out).display());
    if let Some(path) = &a.json {
        let text = serde_json::to_string_pretty(
            &json!({ "schema": "fem2beam-reduce/1", "units": recipe.units, "reductions": summary }),
        )
        .map_err(|e| e.to_string())?;
        write_atomic(path, text.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if written.is_empty() {
        if let Some(f) = failed.first() {
            return Err(super::Stop::Input(format!("node set {}: {}", f.set, f.why)));
        }
    }
    Ok((written, failed))
}
