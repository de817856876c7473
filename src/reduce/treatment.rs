//! Element sets the reduction treats specially (issue 4's recipe): control surfaces kept as
//! the deck has them, excluded from the built-up model, or made rigid. The dissertation's
//! Figures 2.12-2.14 compare the X-56A wing's stiffness with and without its control
//! surfaces: their small deflections relative to the wing make the local spikes in both
//! bending stiffnesses (Section 2.3.2).
//!
//! The treatment changes the deck the reduction and the validation solve, never the file.

use std::collections::HashSet;

use nalgebra::Vector3;

use super::elements::for_each_element;
use super::recipe::{ElementSet, Treatment};
use crate::bdf::cards::fields::Components;
use crate::bdf::cards::load::Pload4Target;
use crate::bdf::cards::rigid::Rbe2;
use crate::bdf::Deck;

/// What one element set's treatment did, for the report.
#[derive(Clone, Debug, PartialEq)]
pub struct Treated {
    pub name: String,
    pub treatment: Treatment,
    /// Elements the set selects.
    pub elements: usize,
    /// Their grids.
    pub grids: usize,
    /// Exclude: grids no remaining structural element, CBUSH, CONM2, RBE2 or RBE3 touches
    /// (AUTOSPC takes their free components, as NASTRAN would).
    pub orphaned: usize,
    /// Rigid: the RBE2 made (its id and independent grid), and the grids left out of it
    /// because another rigid element or MPC already drives them.
    pub rbe2: Option<(u32, u32)>,
    pub left_elastic: usize,
}

/// Applies every set's treatment to `deck`, in the recipe's order. Errors name the set.
pub fn apply(deck: &mut Deck, sets: &[ElementSet]) -> Result<Vec<Treated>, String> {
    sets.iter().map(|s| apply_one(deck, s)).collect()
}

fn apply_one(deck: &mut Deck, set: &ElementSet) -> Result<Treated, String> {
    let named = |e: String| format!("element set {}: {e}", set.name);
    let pids = set.pids.as_deref().unwrap_or(&[]);
    let eids = set.eids.as_deref().unwrap_or(&[]);
    if pids.is_empty() && eids.is_empty() {
        return Err(named("names no `pids` and no `eids`".into()));
    }
    let mut chosen: HashSet<u32> = HashSet::new();
    let mut grids: Vec<u32> = Vec::new();
    for_each_element(deck, |eid, pid, nodes| {
        if pids.contains(&pid) || eids.contains(&eid) {
            chosen.insert(eid);
            grids.extend_from_slice(nodes);
        }
    });
    if chosen.is_empty() {
        return Err(named("selects no element of the deck".into()));
    }
    grids.sort_unstable();
    grids.dedup();
    let mut done = Treated {
        name: set.name.clone(),
        treatment: set.treatment,
        elements: chosen.len(),
        grids: grids.len(),
        orphaned: 0,
        rbe2: None,
        left_elastic: 0,
    };
    if set.host.is_some() && set.treatment != Treatment::Mounted {
        return Err(named(
            "`host` names the member a mounted set hangs on: it needs `as = \"mounted\"`".into(),
        ));
    }
    match set.treatment {
        // A mounted set stays in the built-up model as it is; the reduction carries it
        // (see super::mount).
        Treatment::Keep | Treatment::Mounted => {}
        Treatment::Exclude => {
            exclude(deck, &chosen);
            let touched = touched_grids(deck);
            done.orphaned = grids.iter().filter(|g| !touched.contains(g)).count();
        }
        Treatment::Rigid => {
            let (id, gn, left) = make_rigid(deck, &grids).map_err(named)?;
            done.rbe2 = Some((id, gn));
            done.left_elastic = left;
        }
    }
    Ok(done)
}

/// Removes the chosen elements, with the pressures that load them. Their mass goes with
/// them (element mass is the elements' own); CONM2s on their grids stay.
fn exclude(deck: &mut Deck, chosen: &HashSet<u32>) {
    let keep = |eid: u32| !chosen.contains(&eid);
    deck.cquad4.retain(|e| keep(e.eid));
    deck.ctria3.retain(|e| keep(e.eid));
    deck.cshear.retain(|e| keep(e.eid));
    deck.cbar.retain(|e| keep(e.eid));
    deck.cbeam.retain(|e| keep(e.eid));
    deck.crod.retain(|e| keep(e.eid));
    deck.conrod.retain(|e| keep(e.eid));
    deck.cbush.retain(|e| keep(e.eid));
    deck.pload4.retain(|p| match p.target {
        Pload4Target::Element { eid, .. } => keep(eid),
        _ => true,
    });
}

/// Grids that a structural element (a CBUSH among them), a CONM2, an RBE2 or an RBE3 still references
/// (the count reported is of the others; AUTOSPC decides what is free).
fn touched_grids(deck: &Deck) -> HashSet<u32> {
    let mut t = HashSet::new();
    for_each_element(deck, |_, _, nodes| t.extend(nodes.iter().copied()));
    for e in &deck.conm2.items {
        t.insert(e.g);
    }
    for e in &deck.rbe2.items {
        t.insert(e.gn);
        t.extend(e.gm.iter().copied());
    }
    for e in &deck.rbe3.items {
        t.insert(e.refgrid);
        for g in &e.groups {
            t.extend(g.grids.iter().copied());
        }
    }
    t
}

/// Grids whose motion some rigid element or MPC of the deck already makes dependent: a
/// degree of freedom can be dependent only once.
fn driven_grids(deck: &Deck) -> HashSet<u32> {
    let mut d = HashSet::new();
    for e in &deck.rbe2.items {
        d.extend(e.gm.iter().copied());
    }
    for e in &deck.rbe3.items {
        d.insert(e.refgrid);
        d.extend(e.um.iter().map(|(g, _)| *g));
    }
    for e in &deck.rbar.items {
        if e.cma.0 != 0 {
            d.insert(e.ga);
        }
        if e.cmb.0 != 0 {
            d.insert(e.gb);
        }
    }
    for e in &deck.mpc.items {
        if let Some(t) = e.terms.first() {
            d.insert(t.grid);
        }
    }
    d
}

/// One RBE2 (all six components) over the set's grids: the grid nearest their centroid is
/// independent; grids another rigid element or MPC already drives stay out and remain tied
/// to the rigid body through their elements. Returns the RBE2's id, its independent grid and
/// how many grids stayed out.
fn make_rigid(deck: &mut Deck, grids: &[u32]) -> Result<(u32, u32, usize), String> {
    let driven = driven_grids(deck);
    let free: Vec<u32> = grids
        .iter()
        .copied()
        .filter(|g| !driven.contains(g))
        .collect();
    if free.len() < 2 {
        return Err("fewer than two of its grids are free to make rigid".into());
    }
    let pos = |g: u32| -> Vector3<f64> {
        let i = deck
            .grid_index(g)
            .expect("element grids are cross-referenced");
        deck.frames.grid_basic[i]
    };
    let centroid = free.iter().map(|&g| pos(g)).sum::<Vector3<f64>>() / free.len() as f64;
    let gn = *free
        .iter()
        .min_by(|a, b| {
            (pos(**a) - centroid)
                .norm()
                .total_cmp(&(pos(**b) - centroid).norm())
        })
        .expect("two or more grids");
    let id = max_element_id(deck) + 1;
    let loc = deck.rbe2.locs.last().copied().unwrap_or_default();
    deck.rbe2.push(
        Rbe2 {
            eid: id,
            gn,
            cm: Components::ALL,
            gm: free.iter().copied().filter(|&g| g != gn).collect(),
            alpha: 0.0,
        },
        loc,
    );
    Ok((id, gn, grids.len() - free.len()))
}

/// The largest element id of any kind (rigid elements share the element id space).
fn max_element_id(deck: &Deck) -> u32 {
    let mut m = 0;
    for_each_element(deck, |eid, _, _| m = m.max(eid));
    let others = [
        deck.rbe2.items.iter().map(|e| e.eid).max(),
        deck.rbe3.items.iter().map(|e| e.eid).max(),
        deck.rbar.items.iter().map(|e| e.eid).max(),
        deck.cbush.items.iter().map(|e| e.eid).max(),
        deck.conm2.items.iter().map(|e| e.eid).max(),
        deck.celas1.items.iter().map(|e| e.eid).max(),
        deck.celas2.items.iter().map(|e| e.eid).max(),
    ];
    others.into_iter().flatten().fold(m, u32::max)
}
