//! What every reduction starts from: the recipe, its deck read and usable, the built-up
//! model assembled for the recipe's subcase with its lumped mass, and which grids belong to
//! which member.

use std::collections::BTreeSet;
use std::path::Path;

use nalgebra::Vector3;

use super::deck_axis::from_rbe3;
use super::elements::for_each_element;
use super::hold::{deck_supports, hold_roots, RootHold};
use super::mount::{mounted_parts, solve_body, MountedBody};
use super::ownership::owned_grids;
use super::recipe::{MemberRecipe, Nodes, Recipe};
use super::ribs::rib_stations;
use super::treatment::{apply as apply_treatments, Treated};
use super::{Layout, ReferenceAxis};
use crate::bdf::reader::read_deck_with;
use crate::bdf::{Deck, ReadOptions, Reading};
use crate::fem::mass::{lumped_only, LumpedMass};
use crate::fem::solve::{assemble_held, Assembled};
use crate::fem::FemError;

/// A recipe ready to reduce.
pub struct Prepared {
    pub recipe: Recipe,
    pub reading: Reading,
    pub assembled: Assembled,
    /// The deck's mass lumped at its grids (under PARAM COUPMASS too), for the slices.
    pub mass: LumpedMass,
    /// Each member's axis (root and tip only) and the grids it owns.
    pub axes: Vec<ReferenceAxis>,
    pub owners: Vec<Vec<bool>>,
    /// What the recipe's element sets did to the deck.
    pub treated: Vec<Treated>,
    /// The mounted sets, their load cases solved (see [`super::mount`]).
    pub mounted: Vec<MountedBody>,
    /// What holds each member's root where the recipe says (see [`super::hold`]).
    pub holds: Vec<RootHold>,
    /// What the reduction found in the deck for the report: members' rib stations, the
    /// deck's supports and symmetry planes.
    pub notes: Vec<String>,
}

/// Why a recipe could not be prepared.
pub enum PrepareError {
    /// The recipe itself (message names the file).
    Recipe(String),
    /// The deck has errors: the reading carries them.
    Deck(Box<Reading>),
    /// The built-up model cannot be formed.
    Model(FemError),
}

pub fn prepare(recipe_path: &Path) -> Result<Prepared, PrepareError> {
    let recipe = Recipe::read(recipe_path).map_err(PrepareError::Recipe)?;
    // A deck or bulk file that is not there is the recipe's mistake: say which key.
    for (key, file) in
        std::iter::once(("deck", &recipe.deck)).chain(recipe.bulk.iter().map(|b| ("bulk", b)))
    {
        if !file.is_file() {
            return Err(PrepareError::Recipe(format!(
                "{}: `{key}` names {}, which is not a file{}",
                recipe_path.display(),
                file.display(),
                if file.exists() {
                    ""
                } else {
                    " (no such file: paths are relative to the recipe)"
                }
            )));
        }
    }
    let mut reading = read_deck_with(&recipe.deck, &recipe.bulk, &ReadOptions::default());
    if !reading.is_usable() {
        return Err(PrepareError::Deck(Box::new(reading)));
    }
    // A subcase the deck does not have would silently fall back to the global SPCs.
    let cases = &reading.deck.case.subcases;
    if !cases.is_empty() && !cases.iter().any(|c| c.id == recipe.subcase) {
        let ids: Vec<String> = cases.iter().map(|c| c.id.to_string()).collect();
        return Err(PrepareError::Recipe(format!(
            "{}: subcase {} is not in the deck's case control (it has {})",
            recipe_path.display(),
            recipe.subcase,
            ids.join(", ")
        )));
    }
    let treated = apply_treatments(&mut reading.deck, &recipe.element_sets)
        .map_err(|e| PrepareError::Recipe(format!("{}: {e}", recipe_path.display())))?;
    let deck = &reading.deck;
    selections_exist(deck, &recipe.members, !recipe.element_sets.is_empty())
        .map_err(|e| PrepareError::Recipe(format!("{}: {e}", recipe_path.display())))?;
    let mut recipe = recipe;
    on_deck_axes(deck, &mut recipe.members)
        .map_err(|e| PrepareError::Recipe(format!("{}: {e}", recipe_path.display())))?;
    let axes: Vec<ReferenceAxis> = recipe
        .members
        .iter()
        .map(|m| {
            m.axis(&Layout::Even(2)).map_err(|e| {
                PrepareError::Recipe(format!("{}: member {}: {e}", recipe_path.display(), m.name))
            })
        })
        .collect::<Result<_, _>>()?;
    // An attached member with a selection owns only its selection's grids.
    let only: Vec<Option<Vec<bool>>> = recipe
        .members
        .iter()
        .map(|m| {
            m.attach
                .as_ref()
                .and_then(|_| super::selection::selected_grids(deck, m))
        })
        .collect();
    let mut owners = owned_grids(deck, &axes, &only);
    let mut axes = axes;
    if recipe.members.iter().any(|m| m.chord_fraction.is_some()) {
        owners = place_on_chords(deck, &mut recipe.members, &mut axes, &only)
            .map_err(|e| PrepareError::Recipe(format!("{}: {e}", recipe_path.display())))?;
    }
    // Mounted parts: their grids belong to no member's slices or sections (see
    // super::mount).
    let parts = mounted_parts(deck, &recipe.element_sets, &recipe.members, &axes)
        .map_err(|e| PrepareError::Recipe(format!("{}: {e}", recipe_path.display())))?;
    for part in &parts {
        for owned in owners.iter_mut() {
            for &g in &part.grids {
                owned[g] = false;
            }
        }
    }
    let mut notes = nodes_at_ribs(deck, &mut recipe.members, &axes, &owners)
        .map_err(|e| PrepareError::Recipe(format!("{}: {e}", recipe_path.display())))?;
    mark_joints(&mut recipe.members, &axes);
    let (held, holds) = hold_roots(
        &mut reading.deck,
        &recipe.members,
        &axes,
        &owners,
        recipe.subcase,
    )
    .map_err(|e| PrepareError::Recipe(format!("{}: {e}", recipe_path.display())))?;
    let deck = &reading.deck;
    let assembled = assemble_held(deck, recipe.subcase, &held).map_err(PrepareError::Model)?;
    notes.extend(deck_supports(deck, recipe.subcase));
    // Lumped even under PARAM COUPMASS: the slices take each grid's own mass.
    let mass = lumped_only(deck).map_err(PrepareError::Model)?;
    let mounted = parts
        .into_iter()
        .map(|part| solve_body(deck, &assembled, &mass, part))
        .collect::<Result<_, _>>()
        .map_err(PrepareError::Model)?;
    Ok(Prepared {
        mounted,
        recipe,
        reading,
        assembled,
        mass,
        axes,
        owners,
        treated,
        holds,
        notes,
    })
}

/// Members on the deck's own RBE3 axis (`rbe3`): their ends, stations and readings.
fn on_deck_axes(deck: &Deck, members: &mut [MemberRecipe]) -> Result<(), String> {
    for m in members.iter_mut() {
        if let Some(ids) = m.rbe3 {
            let ax = from_rbe3(deck, ids).map_err(|e| format!("member {}: {e}", m.name))?;
            (m.start, m.end) = (ax.start.into(), ax.end.into());
            m.stations = vec![ax.stations];
            m.deck_axis = Some(ax.grids);
        }
    }
    Ok(())
}

/// Members placed on a chord fraction: their ends moved across the chord, the structure
/// shared out again along the moved axes, and again while the ends still move (the sharing
/// near a joint depends on where the axes run; two or three rounds). Returns the owners.
fn place_on_chords(
    deck: &Deck,
    members: &mut [MemberRecipe],
    axes: &mut [ReferenceAxis],
    only: &[Option<Vec<bool>>],
) -> Result<Vec<Vec<bool>>, String> {
    let named = |m: &str, e: String| format!("member {m}: {e}");
    let mut owners = owned_grids(deck, axes, only);
    for _ in 0..10 {
        let mut shift: f64 = 0.0;
        for (k, m) in members.iter_mut().enumerate() {
            if let Some(f) = m.chord_fraction {
                let (start, end) =
                    on_chord(deck, &axes[k], &owners[k], f).map_err(|e| named(&m.name, e))?;
                shift = shift.max(
                    (Vector3::from(start) - Vector3::from(m.start))
                        .norm()
                        .max((Vector3::from(end) - Vector3::from(m.end)).norm())
                        / axes[k].length(),
                );
                (m.start, m.end) = (start, end);
                axes[k] = m.axis(&Layout::Even(2)).map_err(|e| named(&m.name, e))?;
            }
        }
        owners = owned_grids(deck, axes, only);
        if shift <= 1e-9 {
            break;
        }
    }
    Ok(owners)
}

/// Members with a node at each rib (`nodes = "ribs"`): their one node set, from the deck,
/// and a note for each saying what was found.
fn nodes_at_ribs(
    deck: &Deck,
    members: &mut [MemberRecipe],
    axes: &[ReferenceAxis],
    owners: &[Vec<bool>],
) -> Result<Vec<String>, String> {
    let mut notes = Vec::new();
    for (k, m) in members.iter_mut().enumerate() {
        if m.nodes == Nodes::Ribs {
            let (stations, found) = rib_stations(deck, &axes[k], &owners[k])
                .map_err(|e| format!("member {}: {e}", m.name))?;
            let listed: Vec<String> = stations.iter().map(|s| format!("{s:.4}")).collect();
            notes.push(format!(
                "member {}: nodes at its ribs (nodes = \"ribs\"): {} rib planes found, nodes at stations {}",
                m.name,
                found.len(),
                listed.join(", ")
            ));
            m.stations = vec![stations];
        }
    }
    Ok(notes)
}

/// Marks each member at whose axis end another member's root stands, a joint (see
/// [`MemberRecipe::joint_at_tip`]): within 1e-6 of the members' total length, as the beam
/// model joins them.
fn mark_joints(members: &mut [MemberRecipe], axes: &[ReferenceAxis]) {
    let extent: f64 = axes.iter().map(ReferenceAxis::length).sum();
    for (k, m) in members.iter_mut().enumerate() {
        let end = axes[k].end;
        m.joint_at_tip = axes
            .iter()
            .enumerate()
            .any(|(j, o)| j != k && (o.nodes[0] - end).norm() <= 1e-6 * extent);
    }
}

/// The ends of `axis` placed at the fraction `f` of the chord from the leading edge. At each
/// end the structure's end section gives its leading and trailing edges, the grids
/// furthest along e2 either way; the end goes to
/// LE + f (TE - LE) between those grids, at the given end's height (its e3 offset). So the
/// given line need only be near the intended one: the edges are the structure's own points.
fn on_chord(
    deck: &crate::bdf::Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
    f: f64,
) -> Result<([f64; 3], [f64; 3]), String> {
    if !(0.0..=1.0).contains(&f) {
        return Err(format!("chord_fraction {f} is not between 0 and 1"));
    }
    let x = &deck.frames.grid_basic;
    let (o, e2, e3, l) = (axis.nodes[0], axis.e(1), axis.e(2), axis.length());
    let end = *axis.nodes.last().expect("two nodes at least");
    // The end section: the owned grids from the extreme station inward while the gaps
    // between their stations stay under half an element's width (a section a little askew
    // of the given line still counts whole; the next column of grids does not).
    let gap = 0.5 * super::reading::element_width(deck, axis).unwrap_or(0.02 * l);
    let mut order: Vec<(f64, usize)> = (0..x.len())
        .filter(|&g| owned[g])
        .map(|g| (axis.station(&x[g]), g))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    let cluster = |from_top: bool| -> Vec<usize> {
        let seq: Vec<(f64, usize)> = if from_top {
            order.iter().rev().copied().collect()
        } else {
            order.clone()
        };
        let mut out = Vec::new();
        for (k, &(s, g)) in seq.iter().enumerate() {
            if k > 0 && (s - seq[k - 1].0).abs() > gap {
                break;
            }
            out.push(g);
        }
        out
    };
    let place = |from_top: bool, at: Vector3<f64>| -> Result<[f64; 3], String> {
        let near_end = cluster(from_top);
        let across = |g: &usize| (x[*g] - o).dot(&e2);
        let le = near_end
            .iter()
            .max_by(|a, b| across(a).total_cmp(&across(b)));
        let te = near_end
            .iter()
            .min_by(|a, b| across(a).total_cmp(&across(b)));
        let (Some(&le), Some(&te)) = (le, te) else {
            return Err("the member owns no structure: cannot find its chord".into());
        };
        let p = x[le] + (x[te] - x[le]) * f;
        Ok((p + e3 * (at - p).dot(&e3)).into())
    };
    Ok((place(false, o)?, place(true, end)?))
}

/// Every property and element id a member's selection names belongs to an element of the
/// (treated) deck, and some element is left at all: an id that selects nothing would
/// otherwise surface as a tip that cannot be found.
fn selections_exist(deck: &Deck, members: &[MemberRecipe], treated: bool) -> Result<(), String> {
    let (mut pids, mut eids) = (BTreeSet::new(), BTreeSet::new());
    for_each_element(deck, |eid, pid, _| {
        pids.insert(pid);
        eids.insert(eid);
    });
    let after = if treated {
        " after the element sets' treatments"
    } else {
        ""
    };
    if eids.is_empty() {
        return Err(format!("no structural element is left in the deck{after}"));
    }
    for m in members {
        for (key, given, known) in [("pids", &m.pids, &pids), ("eids", &m.eids, &eids)] {
            let missing: Vec<String> = given
                .iter()
                .flatten()
                .filter(|id| !known.contains(id))
                .map(u32::to_string)
                .collect();
            if !missing.is_empty() {
                let (plural, list) = (missing.len() > 1, missing.join(", "));
                let said = if key == "pids" {
                    let some: Vec<String> = known.iter().take(12).map(u32::to_string).collect();
                    format!(
                        "propert{} {list}, which no element of the deck uses{after} (its elements' properties are {}{})",
                        if plural { "ies" } else { "y" },
                        some.join(", "),
                        if known.len() > 12 { ", ..." } else { "" }
                    )
                } else {
                    format!(
                        "element{} {list}, which {} not a structural element of the deck{after}",
                        if plural { "s" } else { "" },
                        if plural { "are" } else { "is" }
                    )
                };
                return Err(format!("member {}: `{key}` names {said}", m.name));
            }
        }
        band_holds_grids(deck, m)?;
    }
    Ok(())
}

/// A member's `band` must hold some of the grids its `pids` and `eids` pick (all grids when
/// neither is given): a band that misses the structure used to stop at the tip with "picks
/// no grid". Said with where those grids lie along e2, so the band can be put right.
fn band_holds_grids(deck: &Deck, m: &MemberRecipe) -> Result<(), String> {
    let Some([lo, hi]) = m.band else {
        return Ok(());
    };
    // A member whose axis is not yet known (the deck's RBE3s) is checked where it is.
    let Ok(axis) = m.axis(&Layout::Even(2)) else {
        return Ok(());
    };
    let unbanded = MemberRecipe {
        band: None,
        ..m.clone()
    };
    let all = vec![true; deck.grids.len()];
    let picked = super::selection::interpolated_grids(deck, &unbanded, &axis, &all);
    let (o, e2) = (axis.nodes[0], axis.e(1));
    let offsets: Vec<f64> = (0..picked.len())
        .filter(|&g| picked[g])
        .map(|g| (deck.frames.grid_basic[g] - o).dot(&e2))
        .collect();
    if offsets.is_empty() || offsets.iter().any(|&y| y >= lo && y <= hi) {
        return Ok(());
    }
    let (min, max) = offsets
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &y| {
            (a.min(y), b.max(y))
        });
    Err(format!(
        "member {}: `band` [{lo}, {hi}] holds none of the {} grids its selection picks: along its e2 ({:.4}, {:.4}, {:.4}) they lie {min:.6} to {max:.6} from the axis; give a band within that",
        m.name,
        offsets.len(),
        e2.x,
        e2.y,
        e2.z
    ))
}
