//! Which member each grid belongs to: the one whose reference axis (as a segment) is
//! nearest; a tie goes to the member listed first. With one member it owns every grid. A
//! member attached off its host's axis (a fin) may be limited to the grids of its own
//! selection: its axis, standing beside the host's structure, would otherwise be nearest to
//! the host's grids around its root.

use super::ReferenceAxis;
use crate::bdf::Deck;
use nalgebra::Vector3;

/// Distance from `x` to the segment from `a` to `b`.
pub(super) fn segment_distance(x: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d = b - a;
    let t = ((x - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
    (x - (a + d * t)).norm()
}

/// For each member, a mask of the grids it owns; `only[k]`, where given, the grids member k
/// may own.
pub fn owned_grids(
    deck: &Deck,
    axes: &[ReferenceAxis],
    only: &[Option<Vec<bool>>],
) -> Vec<Vec<bool>> {
    let n = deck.grids.len();
    let mut out = vec![vec![false; n]; axes.len()];
    for (g, x) in deck.frames.grid_basic.iter().enumerate() {
        let mut best = (f64::MAX, 0);
        for (k, a) in axes.iter().enumerate() {
            if only.get(k).and_then(Option::as_ref).is_some_and(|o| !o[g]) {
                continue;
            }
            let d = segment_distance(x, &a.start, &a.end);
            if d < best.0 - 1e-9 * a.length() {
                best = (d, k);
            }
        }
        if let Some(m) = out.get_mut(best.1) {
            m[g] = true;
        }
    }
    out
}
