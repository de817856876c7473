//! The planes where a member's ribs stand, for `nodes = "ribs"` (docs/method.md, "Nodes at
//! the ribs"). A rib holds its section's shape, so a node there reads a section that moves
//! as one body; between ribs a thin-walled section distorts, and a plate spar's is nearly a
//! line (issue 16). A rib is found as shells whose normal lies within 26 degrees of the
//! axis (|n . e1| >= 0.9, the test that also keeps ribs from carrying tip load), three or
//! more of them at one station within a tenth of the member's element width.

use super::elements::for_each_element;
use super::tip::local_width;
use nalgebra::Vector3;

use super::ReferenceAxis;
use crate::bdf::Deck;

/// How far a shell's normal may lie from the axis for it to count as a rib's.
const RIB_NORMAL: f64 = 0.9;

/// A rib: its station (the area-weighted mean of its shells' centroids) and how many shells
/// make it.
#[derive(Clone, Debug, PartialEq)]
pub struct Rib {
    pub station: f64,
    pub shells: usize,
}

/// The shells standing across the member among those whose grids it owns: (station, area,
/// unit normal turned toward the tip) of each shell whose normal lies within acos(`within`)
/// of `dir`.
fn rib_shells(
    deck: &Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
    (dir, within): (Vector3<f64>, f64),
) -> Vec<(f64, f64, Vector3<f64>)> {
    let x = &deck.frames.grid_basic;
    let e1 = dir;
    let mut shells = Vec::new();
    for_each_element(deck, |_, _, nodes| {
        let g: Vec<usize> = nodes.iter().filter_map(|&n| deck.grid_index(n)).collect();
        if g.len() < 3 || g.len() != nodes.len() || !g.iter().all(|&k| owned[k]) {
            return;
        }
        // The area vector: half the cross product of the diagonals (of the two sides for a
        // triangle).
        let n = if g.len() == 4 {
            (x[g[2]] - x[g[0]]).cross(&(x[g[3]] - x[g[1]])) * 0.5
        } else {
            (x[g[1]] - x[g[0]]).cross(&(x[g[2]] - x[g[0]])) * 0.5
        };
        let area = n.norm();
        let along = if area > 0.0 { n.dot(&e1) / area } else { 0.0 };
        if along.abs() >= within {
            let s = g.iter().map(|&k| axis.station(&x[k])).sum::<f64>() / g.len() as f64;
            shells.push((s, area, n / area * along.signum()));
        }
    });
    shells
}

/// How far the ribs may lean from the cutting planes before `nodes = "ribs"` refuses them
/// and the reduction warns: 3 degrees. A rib leaning more spans stations across the chord,
/// and the planes cut it into pieces.
const RIB_LEAN_DEG: f64 = 3.0;

/// Shells whose normal lies within 60 degrees of the axis stand across the member: ribs,
/// bulkheads, a streamwise root or tip closure (skins and spars lie along it, their normals
/// normal to it within a taper's angle).
const ACROSS: f64 = 0.5;

/// Where the member's ribs lean from its cutting planes by more than 3 degrees: the angle
/// and the ribs' normal. The ribs are the largest family of shells standing across the
/// member (normals within 60 degrees of the axis) that share one plane direction within 3
/// degrees: their area-weighted mean normal, when they hold a third of the across area and
/// three shells at least. A swept wing whose ribs run streamwise, cut normal to its axis;
/// not a blended body's sloping skins or canted fins, which scatter in direction.
pub fn rib_lean(deck: &Deck, axis: &ReferenceAxis, owned: &[bool]) -> Option<(f64, Vector3<f64>)> {
    let shells = rib_shells(deck, axis, owned, (axis.e(0), ACROSS));
    let n = dominant_normal(&shells)?;
    let lean = n.dot(&axis.cut).min(1.0).acos().to_degrees();
    (lean > RIB_LEAN_DEG).then_some((lean, n))
}

/// The area-weighted mean normal of the largest family of `shells` whose normals lie
/// within 3 degrees of one of them (the candidates a sample of at most 2000 shells), if it
/// holds a third of their area and three shells at least.
fn dominant_normal(shells: &[(f64, f64, Vector3<f64>)]) -> Option<Vector3<f64>> {
    let near = RIB_LEAN_DEG.to_radians().cos();
    let total: f64 = shells.iter().map(|s| s.1).sum();
    let step = shells.len().div_ceil(2000).max(1);
    let family = |c: Vector3<f64>| shells.iter().filter(move |s| s.2.dot(&c) >= near);
    let (best, area) = shells
        .iter()
        .step_by(step)
        .map(|s| (s.2, family(s.2).map(|f| f.1).sum::<f64>()))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    if family(best).count() < 3 || area < total / 3.0 {
        return None;
    }
    family(best)
        .map(|f| f.2 * f.1)
        .sum::<Vector3<f64>>()
        .try_normalize(1e-300)
}

/// What to say of ribs that lean `lean` degrees from the cut, their mean normal `n`.
pub fn lean_advice(lean: f64, n: &Vector3<f64>, axis: &ReferenceAxis) -> String {
    format!(
        "the ribs lean {lean:.1} degrees from the planes that cut the member into sections and slices (their mean normal ({:.4}, {:.4}, {:.4}); the cut's ({:.4}, {:.4}, {:.4})), so each plane cuts them into pieces and no node reads a whole rib: give `cut = [{:.4}, {:.4}, {:.4}]` to cut the member along its ribs (docs/method.md, \"Oblique sections\")",
        n.x, n.y, n.z, axis.cut.x, axis.cut.y, axis.cut.z, n.x, n.y, n.z
    )
}

/// The member's ribs, root to tip, over the shells whose grids it owns (all of them).
pub fn ribs(deck: &Deck, axis: &ReferenceAxis, owned: &[bool]) -> Vec<Rib> {
    let mut shells: Vec<(f64, f64)> = // The cutting planes' normal: a swept wing's streamwise ribs stand in its `cut`.
    rib_shells(deck, axis, owned, (axis.cut, RIB_NORMAL))
        .into_iter()
        .map(|(s, a, _)| (s, a))
        .collect();
    shells.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<Rib> = Vec::new();
    let mut group: Vec<(f64, f64)> = Vec::new();
    let close = |group: &mut Vec<(f64, f64)>, out: &mut Vec<Rib>| {
        if group.len() >= 3 {
            let area: f64 = group.iter().map(|g| g.1).sum();
            out.push(Rib {
                station: group.iter().map(|g| g.0 * g.1).sum::<f64>() / area,
                shells: group.len(),
            });
        }
        group.clear();
    };
    // A tenth of the member's median element width along the axis (a NaN station takes
    // every element): rib grids that the deck's printed digits scatter stay one rib.
    let tol = 0.1 * local_width(deck, axis, owned, f64::NAN);
    for &(s, a) in &shells {
        if let Some(&(last, _)) = group.last() {
            if s - last > tol {
                close(&mut group, &mut out);
            }
        }
        group.push((s, a));
    }
    close(&mut group, &mut out);
    out
}

/// The node stations at the member's ribs: the root, each rib between the ends, the tip; a
/// rib within a tenth of the local element width of an end stands at that end. Errors when
/// no rib stands between the ends.
pub fn rib_stations(
    deck: &Deck,
    axis: &ReferenceAxis,
    owned: &[bool],
) -> Result<(Vec<f64>, Vec<Rib>), String> {
    let l = axis.length();
    if let Some((lean, n)) = rib_lean(deck, axis, owned) {
        return Err(format!("nodes = \"ribs\": {}", lean_advice(lean, &n, axis)));
    }
    let found = ribs(deck, axis, owned);
    let (near_root, near_tip) = (
        0.1 * local_width(deck, axis, owned, 0.0),
        0.1 * local_width(deck, axis, owned, l),
    );
    let mut stations = vec![0.0];
    stations.extend(
        found
            .iter()
            .map(|r| r.station)
            .filter(|&s| s > near_root && s < l - near_tip),
    );
    stations.push(l);
    if stations.len() < 3 {
        return Err(format!(
            "nodes = \"ribs\": no rib stands between the root and the tip ({} rib plane{} found: shells normal to the axis, three or more at one station); give `nodes` or `stations`",
            found.len(),
            if found.len() == 1 { "" } else { "s" }
        ));
    }
    Ok((stations, found))
}
