//! Which structure feeds a member's interpolation (issue 4's recipe): all the grids it owns by
//! default, or only those of chosen properties or elements, and only within a chordwise band
//! about the axis (the main box alone, say: the choice moves in-plane stiffness by over 10%
//! on real wings). Masses are never selected away: every mass belongs to its slice.

use super::bodies::{describe_hung, Bodies};
use super::elements::for_each_element;
use super::recipe::MemberRecipe;
use super::ReferenceAxis;
use crate::bdf::Deck;

/// The grids that only springs (CBUSH, CELAS) touch: ground points, and masses hung on
/// springs. They do not move with the section they stand in (a ground point beside a root
/// grid on a bush reads zero and halved the root's measured motion), so no node reads them.
fn spring_only(deck: &Deck) -> Vec<bool> {
    let n = deck.grids.len();
    let (mut spring, mut other) = (vec![false; n], vec![false; n]);
    let mark = |ids: &[u32], to: &mut Vec<bool>| {
        for g in ids.iter().filter_map(|&id| deck.grid_index(id)) {
            to[g] = true;
        }
    };
    for e in &deck.cbush.items {
        mark(&[e.ga], &mut spring);
        mark(e.gb.as_slice(), &mut spring);
    }
    let ends = deck
        .celas1
        .items
        .iter()
        .flat_map(|e| e.ends.iter())
        .chain(deck.celas2.items.iter().flat_map(|e| e.ends.iter()));
    let ids: Vec<u32> = ends.flatten().map(|e| e.grid).collect();
    mark(&ids, &mut spring);
    let bushes: std::collections::HashSet<u32> = deck.cbush.items.iter().map(|e| e.eid).collect();
    for_each_element(deck, |eid, _, nodes| {
        if !bushes.contains(&eid) {
            mark(nodes, &mut other);
        }
    });
    (0..n).map(|g| spring[g] && !other[g]).collect()
}

/// The grids that feed a member's interpolation: those it owns, narrowed to the grids of its
/// selected properties and elements (their union, when either is given; else without the
/// bodies that hang on springs, see [`Bodies::hung_on_springs`]), and to its chordwise band
/// (offset along the member's e2 from the axis, deck length units).
pub fn interpolated_grids(
    deck: &Deck,
    m: &MemberRecipe,
    axis: &ReferenceAxis,
    owned: &[bool],
) -> Vec<bool> {
    let mut keep = interpolation_candidates(deck, owned);
    if let Some(hung) = hung_on_springs(deck, m, &keep) {
        for (k, h) in keep.iter_mut().zip(hung) {
            *k &= !h;
        }
    }
    if let Some(chosen) = selected_grids(deck, m) {
        for (k, c) in keep.iter_mut().zip(&chosen) {
            *k &= *c;
        }
    }
    if let Some([lo, hi]) = m.band {
        let (o, e2) = (axis.nodes[0], axis.e(1));
        for (g, k) in keep.iter_mut().enumerate() {
            let y = (deck.frames.grid_basic[g] - o).dot(&e2);
            *k &= y >= lo && y <= hi;
        }
    }
    keep
}

/// The grids of the elements a member's `pids` and `eids` select (their union); none when
/// the recipe gives neither.
pub fn selected_grids(deck: &Deck, m: &MemberRecipe) -> Option<Vec<bool>> {
    if m.pids.is_none() && m.eids.is_none() {
        return None;
    }
    let mut chosen = vec![false; deck.grids.len()];
    let pids = m.pids.as_deref().unwrap_or(&[]);
    let eids = m.eids.as_deref().unwrap_or(&[]);
    for_each_element(deck, |eid, pid, nodes| {
        if pids.contains(&pid) || eids.contains(&eid) {
            for n in nodes {
                if let Some(g) = deck.grid_index(*n) {
                    chosen[g] = true;
                }
            }
        }
    });
    Some(chosen)
}

/// Of a member's `candidates`, the grids of bodies that hang on more springs than the
/// structure its root holds (see [`super::bodies`]); none where the recipe chose the structure
/// by `pids` or `eids`, or nothing hangs.
fn hung_on_springs(deck: &Deck, m: &MemberRecipe, candidates: &[bool]) -> Option<Vec<bool>> {
    hung_with_bodies(deck, m, candidates).map(|(hung, _)| hung)
}

/// [`hung_on_springs`] with the bodies it found them in.
fn hung_with_bodies(
    deck: &Deck,
    m: &MemberRecipe,
    candidates: &[bool],
) -> Option<(Vec<bool>, Bodies)> {
    if m.pids.is_some()
        || m.eids.is_some()
        || (deck.cbush.is_empty() && deck.celas1.is_empty() && deck.celas2.is_empty())
    {
        return None;
    }
    let bodies = Bodies::of(deck);
    let hung = bodies.hung_on_springs(candidates)?;
    Some((hung, bodies))
}

/// The grids of the structure a member's root holds: those it owns but the bodies that hang
/// on springs off it (see [`Bodies::hung_on_springs`]). What the recipe's clamp holds: a
/// fairing on its bushes clamped at the root would carry the box's bending in its own plane.
pub fn held_structure(deck: &Deck, m: &MemberRecipe, owned: &[bool]) -> Vec<bool> {
    let mut keep = owned.to_vec();
    if let Some(hung) = hung_on_springs(deck, m, &interpolation_candidates(deck, owned)) {
        for (k, h) in keep.iter_mut().zip(hung) {
            *k &= !h;
        }
    }
    keep
}

/// A member's grids that an interpolation may read: those it owns but the grids only springs
/// touch.
fn interpolation_candidates(deck: &Deck, owned: &[bool]) -> Vec<bool> {
    let mut candidates = owned.to_vec();
    for (k, s) in candidates.iter_mut().zip(spring_only(deck)) {
        *k &= !s;
    }
    candidates
}

/// What the member's reading leaves out because it hangs on springs, as a sentence for the
/// reduction's warnings; none when nothing is left out.
pub fn hung_note(deck: &Deck, m: &MemberRecipe, owned: &[bool]) -> Option<String> {
    let (hung, bodies) = hung_with_bodies(deck, m, &interpolation_candidates(deck, owned))?;
    Some(describe_hung(deck, &hung, &bodies))
}
