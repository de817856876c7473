//! What holds the built-up model while the reduction loads its tips (docs/method.md, "The
//! root"). The beam is a cantilever clamped at its root node, so the built-up model must be
//! held there too. A deck built for flight is not: a half model stands on symmetry SPCs and
//! a SUPORT, which names the reference of NASTRAN's free-body solutions and holds nothing.
//! The recipe's `root` per member says what holds it:
//! - `"spc"` (the default): the SPCs of the recipe's subcase, as the deck has them;
//! - `"clamp"`: every structural grid in the member's root plane clamped in all six
//!   components (the degrees of freedom a rigid element or MPC makes dependent left out);
//! - `{ rbe3 = N }`: the deck's RBE3 N, whose reference grid stands at the root, held at its
//!   reference grid; its interpolation is then solved for degrees of freedom of its
//!   independent grids instead (UM, chosen here when the card gives none), so that the
//!   section's weighted mean motion is held and the section itself is free to warp.
//!
//! The deck's supports and symmetry planes are reported for what they are either way.

use std::collections::{BTreeMap, HashSet};

use serde::Serialize;

use super::recipe::{MemberRecipe, RootChoice};
use super::tip::{local_width, GridRoles};
use super::ReferenceAxis;
use crate::bdf::cards::Components;
use crate::bdf::Deck;
use crate::fem::dofs::{dof, GridFrames};
use crate::fem::rigid;
use crate::fem::solve::spc_dofs;

/// What holds one member's root, for the report.
#[derive(Clone, Debug, Serialize, PartialEq)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum RootHold {
    /// The root plane at `station` clamped: `grids` grids; `left_out` those of its grids
    /// with a component that a rigid element or MPC makes dependent (the rest of their
    /// components are clamped).
    Clamp {
        member: String,
        station: f64,
        grids: usize,
        left_out: Vec<u32>,
        /// Structural grids the member owns inboard of the plane: they hang from the clamp
        /// and the beam does not carry them.
        inboard: usize,
    },
    /// The deck's RBE3 `eid` held at its reference grid `grid` in `components`; `um` the
    /// dependent degrees of freedom its interpolation was solved for (chosen here when
    /// `chosen`).
    Rbe3 {
        member: String,
        eid: u32,
        grid: u32,
        components: i64,
        um: Vec<(u32, i64)>,
        chosen: bool,
    },
}

impl RootHold {
    /// The member it holds.
    pub fn member(&self) -> &str {
        match self {
            RootHold::Clamp { member, .. } | RootHold::Rbe3 { member, .. } => member,
        }
    }

    /// One line for the report.
    pub fn describe(&self) -> String {
        match self {
            RootHold::Clamp {
                member,
                station,
                grids,
                left_out,
                inboard,
            } => {
                let out = if left_out.is_empty() {
                    String::new()
                } else {
                    format!(
                        "; {} of them dependent in a rigid element or MPC, clamped only in their other components (grid{} {})",
                        left_out.len(),
                        if left_out.len() > 1 { "s" } else { "" },
                        ids(left_out)
                    )
                };
                let hang = if *inboard > 0 {
                    format!("; {inboard} of the member's grids stand inboard of the plane and hang from the clamp (start the axis at the structure's root to hold them)")
                } else {
                    String::new()
                };
                format!("member {member}: root clamped (root = \"clamp\"): {grids} grids of the root plane at station {station:.6}, all six components{out}{hang}")
            }
            RootHold::Rbe3 {
                member,
                eid,
                grid,
                components,
                um,
                chosen,
            } => {
                let um: Vec<String> = um.iter().map(|(g, c)| format!("{g} ({c})")).collect();
                format!(
                    "member {member}: root held through the deck's RBE3 {eid} (root = {{ rbe3 = {eid} }}): its reference grid {grid} held in {components}, the interpolation solved for {} (UM{})",
                    um.join(", "),
                    if *chosen { ", chosen by fem2beam" } else { ", as the card gives it" }
                )
            }
        }
    }
}

/// Up to ten ids, for messages.
fn ids(v: &[u32]) -> String {
    let mut s: Vec<String> = v.iter().take(10).map(u32::to_string).collect();
    if v.len() > 10 {
        s.push("...".into());
    }
    s.join(", ")
}

/// Holds each member's root as its recipe asks. May change `deck` (an RBE3's UM). Returns
/// the g-DOFs to hold at zero besides the subcase's SPCs and what holds each member (none
/// for `"spc"`). Errors name the member.
pub fn hold_roots(
    deck: &mut Deck,
    members: &[MemberRecipe],
    axes: &[ReferenceAxis],
    owners: &[Vec<bool>],
    subcase: u32,
) -> Result<(Vec<usize>, Vec<RootHold>), String> {
    let mpc_set = deck.case.selection(subcase, "MPC");
    let spc: HashSet<usize> = spc_dofs(deck, deck.case.selection(subcase, "SPC"))
        .map_err(|e| e.to_string())?
        .into_iter()
        .map(|s| s.0)
        .collect();
    let mut held = Vec::new();
    let mut holds = Vec::new();
    let extent: f64 = axes.iter().map(ReferenceAxis::length).sum();
    for (k, m) in members.iter().enumerate() {
        let named = |e: String| format!("member {}: root: {e}", m.name);
        // A member whose root stands on an earlier one is tied to it there (the beam model's
        // ClampedRelative): holding its root too would clamp the joint.
        if m.root != RootChoice::Spc {
            if let Some(host) = axes[..k].iter().zip(members).find(|(a, _)| {
                let d = a.end - a.start;
                let t = ((axes[k].start - a.start).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
                (axes[k].start - (a.start + d * t)).norm() <= 1e-6 * extent
            }) {
                return Err(named(format!(
                    "the member starts on member {}, which holds it there: give `root` only to a member whose root is the structure's",
                    host.1.name
                )));
            }
        }
        match m.root {
            RootChoice::Spc => reversed_axis(deck, &axes[k], &owners[k], &spc).map_err(named)?,
            RootChoice::Clamp => {
                let frames = GridFrames::new(deck);
                let dependent: HashSet<usize> = rigid::equations(deck, &frames, mpc_set)
                    .map_err(|e| named(e.to_string()))?
                    .iter()
                    .map(|e| e.dependent)
                    .collect();
                let structure = super::selection::held_structure(deck, m, &owners[k]);
                let (station, grids, inboard) =
                    root_plane(deck, &axes[k], &structure).map_err(named)?;
                let mut left_out = Vec::new();
                for &g in &grids {
                    let free: Vec<usize> = (1..=6)
                        .map(|c| dof(g, c))
                        .filter(|d| !dependent.contains(d))
                        .collect();
                    if free.len() < 6 {
                        left_out.push(deck.grids.items[g].id);
                    }
                    held.extend(free);
                }
                holds.push(RootHold::Clamp {
                    member: m.name.clone(),
                    station,
                    grids: grids.len(),
                    left_out,
                    inboard,
                });
            }
            RootChoice::Rbe3(eid) => {
                let (hold, dofs) = hold_rbe3(deck, &axes[k], eid, (mpc_set, &spc), &m.name)
                    .map_err(|e| named(format!("RBE3 {eid}: {e}")))?;
                held.extend(dofs);
                holds.push(hold);
            }
        }
    }
    held.sort_unstable();
    held.dedup();
    Ok((held, holds))
}

/// A member held by the deck's SPCs whose held grids stand near its axis end, not its
/// start: the axis runs from the tip to the root, and the tip loads would go into the SPCs
/// (before: "the four stiffness cases give dependent strains"). Judged by the mean station
/// of the grids held in a translation (a GRDSET PS of rotations on every grid says nothing)
/// beyond three quarters of the length; a member held at both ends passes.
fn reversed_axis(
    deck: &Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
    spc: &HashSet<usize>,
) -> Result<(), String> {
    let x = &deck.frames.grid_basic;
    let held: Vec<f64> = (0..x.len())
        .filter(|&g| owned[g] && (1..=3).any(|c| spc.contains(&dof(g, c))))
        .map(|g| axis.station(&x[g]))
        .collect();
    if held.is_empty() {
        return Ok(());
    }
    let mean = held.iter().sum::<f64>() / held.len() as f64;
    let length = axis.length();
    if mean > 0.75 * length {
        return Err(format!(
            "the deck's SPCs hold the member's structure near its end ({} grid{} at mean station {mean:.6} of {length:.6}): the axis runs from the tip to the root; give the root as `start` and the tip as `end`",
            held.len(),
            if held.len() == 1 { "" } else { "s" }
        ));
    }
    Ok(())
}

/// The member's root plane: its structure's first load-carrying grid at or after the axis
/// start (within a tenth of the local element width, as the tip's end plane), and every
/// structural grid it owns within that tenth of it. Returns the plane's station, its grids
/// (deck indices) and how many structural grids the member owns inboard of it.
fn root_plane(
    deck: &Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
) -> Result<(f64, Vec<usize>, usize), String> {
    let x = &deck.frames.grid_basic;
    let roles = GridRoles::of(deck, axis);
    let s: Vec<f64> = x.iter().map(|p| axis.station(p)).collect();
    let tol = 0.1 * local_width(deck, axis, owned, 0.0);
    let first = (0..x.len())
        .filter(|&g| owned[g] && roles.carries[g] && s[g] >= -tol)
        .map(|g| s[g])
        .fold(f64::NAN, f64::min);
    if first.is_nan() {
        return Err(
            "the member owns no grid of an element that carries load along its axis at or after its start: check the axis's ends".into(),
        );
    }
    let grids: Vec<usize> = (0..x.len())
        .filter(|&g| owned[g] && roles.structural[g] && (s[g] - first).abs() <= tol)
        .collect();
    if grids.len() < 3 {
        return Err(format!(
            "the root plane at station {first:.6} holds {} structural grid{}: a clamp there would be a hinge; move the axis's start onto a section of the structure, or use root = {{ rbe3 = N }}",
            grids.len(),
            if grids.len() == 1 { "" } else { "s" }
        ));
    }
    let inboard = (0..x.len())
        .filter(|&g| owned[g] && roles.structural[g] && s[g] < first - tol)
        .count();
    Ok((first, grids, inboard))
}

/// Holds the deck's RBE3 `eid` at its reference grid, which must stand at the axis start
/// (`spc`: the subcase's SPC'd g-DOFs): gives it a UM when it has none (see [`rigid::rbe3_automatic_um`]). Returns what holds it
/// and the reference grid's degrees of freedom to hold.
fn hold_rbe3(
    deck: &mut Deck,
    axis: &ReferenceAxis,
    eid: u32,
    (mpc_set, spc): (Option<u32>, &HashSet<usize>),
    member: &str,
) -> Result<(RootHold, Vec<usize>), String> {
    let k = deck
        .rbe3
        .items
        .iter()
        .position(|e| e.eid == eid)
        .ok_or("no RBE3 of the deck has this id")?;
    let e = deck.rbe3.items[k].clone();
    let r = deck
        .grid_index(e.refgrid)
        .ok_or_else(|| format!("its reference grid {} is not a grid of the deck", e.refgrid))?;
    let xr = deck.frames.grid_basic[r];
    let tol = 1e-3 * axis.length();
    if (xr - axis.start).norm() > tol {
        return Err(format!(
            "its reference grid {} at ({:.6}, {:.6}, {:.6}) is not at the member's start ({:.6}, {:.6}, {:.6}): start the axis there",
            e.refgrid, xr.x, xr.y, xr.z, axis.start.x, axis.start.y, axis.start.z
        ));
    }
    let chosen = e.um.is_empty();
    if chosen {
        let frames = GridFrames::new(deck);
        // Degrees of freedom dependent elsewhere or held by an SPC cannot take the
        // interpolation's relation.
        let others = rigid::equations(deck, &frames, mpc_set).map_err(|e| e.to_string())?;
        let avoid: HashSet<usize> = others
            .iter()
            .filter(|q| !(q.card == "RBE3" && q.id == eid))
            .map(|q| q.dependent)
            .chain(spc.iter().copied())
            .collect();
        let um = rigid::rbe3_automatic_um(deck, &frames, &e, &avoid).map_err(|e| e.to_string())?;
        deck.rbe3.items[k].um = um;
    }
    let e = &deck.rbe3.items[k];
    let mut by_grid: BTreeMap<u32, Components> = BTreeMap::new();
    for &(g, c) in &e.um {
        by_grid.entry(g).or_insert(Components(0)).0 |= c.0;
    }
    let dofs: Vec<usize> = e.refc.iter().map(|c| dof(r, c)).collect();
    Ok((
        RootHold::Rbe3 {
            member: member.to_string(),
            eid,
            grid: e.refgrid,
            components: e.refc.code(),
            um: by_grid.into_iter().map(|(g, c)| (g, c.code())).collect(),
            chosen,
        },
        dofs,
    ))
}

/// What the deck's own supports are, in the reduction's words: its SUPORT/SUPORT1 (a
/// free-body reference that holds nothing here) and the symmetry planes its subcase's SPCs
/// make (three or more grids in one basic coordinate plane held in that plane's symmetric
/// or antisymmetric components). One line each, for the report.
pub fn deck_supports(deck: &Deck, subcase: u32) -> Vec<String> {
    let mut out = Vec::new();
    let suport1 = deck.case.selection(subcase, "SUPORT1");
    for s in &deck.suport.items {
        if s.sid.is_some() && s.sid != suport1 {
            continue;
        }
        let what: Vec<String> = s
            .entries
            .iter()
            .map(|(g, c)| format!("grid {g} ({})", c.code()))
            .collect();
        out.push(format!(
            "the deck's {} on {} names the reference of NASTRAN's free-body solutions (inertia relief, rigid-body modes) and holds nothing here: the tip cases need each member's root held (its `root`)",
            if s.sid.is_some() { "SUPORT1" } else { "SUPORT" },
            what.join(", ")
        ));
    }
    let frames = GridFrames::new(deck);
    let spc = spc_dofs(deck, deck.case.selection(subcase, "SPC")).unwrap_or_default();
    let mut held: BTreeMap<usize, u8> = BTreeMap::new();
    for &(d, _) in &spc {
        let basic = |g: usize| (frames.axes(g) - nalgebra::Matrix3::identity()).norm() < 1e-9;
        if d < 6 * deck.grids.len() && basic(d / 6) {
            *held.entry(d / 6).or_default() |= 1 << (d % 6);
        }
    }
    let x = &deck.frames.grid_basic;
    let size = x.iter().map(|p| p.norm()).fold(0.0, f64::max).max(1.0);
    let bits = |c: &[u8]| c.iter().fold(0u8, |b, &k| b | 1 << (k - 1));
    for (axis, name) in ["x", "y", "z"].iter().enumerate() {
        // In the plane normal to `axis`: symmetric motion has no normal translation and no
        // rotation about the plane's two axes; antisymmetric the reverse.
        let normal = axis as u8 + 1;
        let rotations: Vec<u8> = (4..=6).filter(|&r| r != normal + 3).collect();
        let symmetric = bits(&[normal, rotations[0], rotations[1]]);
        let antisymmetric = Components::ALL.0 & !symmetric;
        for (pattern, kind) in [(symmetric, "symmetric"), (antisymmetric, "antisymmetric")] {
            let grids: Vec<usize> = held
                .iter()
                .filter(|(_, &b)| b == pattern)
                .map(|(&g, _)| g)
                .collect();
            if grids.len() < 3 {
                continue;
            }
            // The plane at the grids' median; the deck's printed digits scatter them a little.
            let mut along: Vec<f64> = grids.iter().map(|&g| x[g][axis]).collect();
            along.sort_by(f64::total_cmp);
            let at = along[along.len() / 2];
            if along.iter().all(|v| (v - at).abs() <= 1e-4 * size) {
                out.push(format!(
                    "the deck holds {} grids in the plane {name} = {at:.6} in {}: a symmetry plane ({kind} motion of a half model); a member rooted there needs `root = \"clamp\"` to be held as a cantilever",
                    grids.len(),
                    Components(pattern).code()
                ));
            }
        }
    }
    out
}
