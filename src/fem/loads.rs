//! Static loads of a load set as a g-set vector (CD components): FORCE, MOMENT, PLOAD4 on
//! shells (uniform or corner pressures, consistent nodal forces), GRAV (M times the
//! acceleration, WTMASS applied), and LOAD combinations of them.

use nalgebra::Vector3;

use super::dofs::{dof, GridFrames};
use super::FemError;
use crate::bdf::cards::load::Pload4Target;
use crate::bdf::Deck;

/// Adds a basic-frame force (or moment) at grid `g` to the g-set vector in CD components.
fn add(p: &mut [f64], frames: &GridFrames, g: usize, v: Vector3<f64>, moment: bool) {
    let local = frames.axes(g).transpose() * v;
    let base = dof(g, if moment { 4 } else { 1 });
    for c in 0..3 {
        p[base + c] += local[c];
    }
}

/// Consistent nodal forces of a pressure on a quadrilateral (2x2 Gauss over the bilinear
/// surface) or a triangle (exact for linear pressure), along the element normal
/// (G1 -> G2 -> G3, right hand) or along `dir` when the card gives one.
fn pressure_forces(x: &[Vector3<f64>], p: &[f64], dir: Option<Vector3<f64>>) -> Vec<Vector3<f64>> {
    let mut f = vec![Vector3::zeros(); x.len()];
    if x.len() == 4 {
        let g = 1.0 / 3f64.sqrt();
        for (xi, eta) in [(-g, -g), (g, -g), (g, g), (-g, g)] {
            let n = [
                0.25 * (1.0 - xi) * (1.0 - eta),
                0.25 * (1.0 + xi) * (1.0 - eta),
                0.25 * (1.0 + xi) * (1.0 + eta),
                0.25 * (1.0 - xi) * (1.0 + eta),
            ];
            let dxi = ((x[1] - x[0]) * (1.0 - eta) + (x[2] - x[3]) * (1.0 + eta)) * 0.25;
            let deta = ((x[3] - x[0]) * (1.0 - xi) + (x[2] - x[1]) * (1.0 + xi)) * 0.25;
            let da = dxi.cross(&deta);
            let pg: f64 = (0..4).map(|k| n[k] * p[k]).sum();
            let force = match dir {
                Some(d) => d * (pg * da.norm()),
                None => da * pg,
            };
            for k in 0..4 {
                f[k] += force * n[k];
            }
        }
    } else {
        let da = (x[1] - x[0]).cross(&(x[2] - x[0])) * 0.5;
        let scale = match dir {
            Some(d) => d * da.norm(),
            None => da,
        };
        // integral N_i N_j dA = A (1 + delta_ij) / 12
        for (i, fi) in f.iter_mut().enumerate() {
            let s: f64 = (0..3)
                .map(|j| p[j] * if i == j { 2.0 } else { 1.0 })
                .sum::<f64>()
                / 12.0;
            *fi = scale * s;
        }
    }
    f
}

/// The g-set load vector of load set `sid` (a LOAD combination or a plain set).
pub fn load_vector(
    deck: &Deck,
    frames: &GridFrames,
    sid: u32,
    mass_g: &super::assembly::Triplets,
) -> Result<Vec<f64>, FemError> {
    let mut p = vec![0.0; super::dofs::n_dofs(deck)];
    let sets: Vec<(f64, u32)> = match deck.load_combinations.items.iter().find(|l| l.sid == sid) {
        Some(l) => l.terms.iter().map(|&(s, li)| (l.scale * s, li)).collect(),
        None => vec![(1.0, sid)],
    };
    let grid = |id: u32, card: &'static str, s: u32| super::grid_of(deck, id, card, s);
    for (scale, set) in sets {
        for f in deck.point_loads.items.iter().filter(|f| f.sid == set) {
            let g = grid(f.grid, f.card_name_static(), f.sid)?;
            let pos = deck.frames.grid_basic[g];
            let axes = deck
                .frames
                .get(f.cid)
                .ok_or_else(|| {
                    FemError::card("FORCE", f.sid, format!("CID {} is not resolved", f.cid))
                })?
                .axes_at(&pos);
            let v = axes * Vector3::from(f.n) * (f.scale * scale);
            if !v.iter().all(|x| x.is_finite()) {
                return Err(FemError::card(
                    f.card_name_static(),
                    f.sid,
                    format!(
                        "on grid {}: F x N = {:e} x ({:e}, {:e}, {:e}){} overflows: the load is not finite",
                        f.grid,
                        f.scale,
                        f.n[0],
                        f.n[1],
                        f.n[2],
                        if scale == 1.0 { String::new() } else { format!(" scaled by LOAD {scale:e}") }
                    ),
                ));
            }
            add(&mut p, frames, g, v, f.moment);
        }
        // SLOAD: on a scalar point, or on component 1 of a grid (QRG SLOAD).
        for l in deck.sload.items.iter().filter(|l| l.sid == set) {
            for &(point, f) in &l.loads {
                let component = if deck.scalar_index(point).is_some() {
                    0
                } else {
                    1
                };
                let k = super::dofs::point_dof(deck, point, component, "SLOAD", l.sid)?;
                p[k] += f * scale;
            }
        }
        pressure_loads(deck, frames, set, scale, &mut p)?;
        gravity_loads(deck, frames, set, scale, mass_g, &mut p)?;
    }
    // (A PLOAD4's or GRAV's product can overflow as well: none is solved for.)
    if let Some(k) = p.iter().position(|v| !v.is_finite()) {
        return Err(FemError::Model(format!(
            "load set {sid}: the load on {} is not finite (a pressure or an acceleration overflows)",
            super::solve::dof_name(deck, k)
        )));
    }
    Ok(p)
}

/// PLOAD4 pressures of load set `set` on their shells, times `scale`, into `p`.
fn pressure_loads(
    deck: &Deck,
    frames: &GridFrames,
    set: u32,
    scale: f64,
    p: &mut [f64],
) -> Result<(), FemError> {
    let grid = |id: u32, card: &'static str, s: u32| super::grid_of(deck, id, card, s);
    for l in deck.pload4.items.iter().filter(|l| l.sid == set) {
        let eids: Vec<u32> = match l.target {
            Pload4Target::Element { eid, .. } => vec![eid],
            Pload4Target::Range { eid1, eid2 } => (eid1..=eid2).collect(),
        };
        for eid in eids {
            let nodes: Vec<u32> = if let Some(i) = deck.cquad4.find(eid, |e| e.eid) {
                deck.cquad4.items[i].nodes.to_vec()
            } else if let Some(i) = deck.ctria3.find(eid, |e| e.eid) {
                deck.ctria3.items[i].nodes.to_vec()
            } else if matches!(l.target, Pload4Target::Range { .. }) {
                continue; // THRU ranges may span ids that are not shells
            } else {
                return Err(FemError::card(
                    "PLOAD4",
                    l.sid,
                    format!("element {eid} is not a CQUAD4 or CTRIA3"),
                ));
            };
            let g: Vec<usize> = nodes
                .iter()
                .map(|&n| grid(n, "PLOAD4", l.sid))
                .collect::<Result<_, _>>()?;
            let x: Vec<Vector3<f64>> = g.iter().map(|&k| deck.frames.grid_basic[k]).collect();
            let dir = match l.n {
                None => None,
                Some(n) => {
                    let axes = deck
                        .frames
                        .get(l.cid)
                        .ok_or_else(|| {
                            FemError::card(
                                "PLOAD4",
                                l.sid,
                                format!("CID {} is not resolved", l.cid),
                            )
                        })?
                        .axes_at(&x[0]);
                    Some((axes * Vector3::from(n)).normalize())
                }
            };
            let pr: Vec<f64> = l.p[..g.len()].iter().map(|v| v * scale).collect();
            for (k, f) in pressure_forces(&x, &pr, dir).into_iter().enumerate() {
                add(p, frames, g[k], f, false);
            }
        }
    }
    Ok(())
}

/// GRAV accelerations of load set `set`, times `scale`: P = M a over the translations.
fn gravity_loads(
    deck: &Deck,
    frames: &GridFrames,
    set: u32,
    scale: f64,
    mass_g: &super::assembly::Triplets,
    p: &mut [f64],
) -> Result<(), FemError> {
    for gr in deck.grav.items.iter().filter(|g| g.sid == set) {
        let axes = deck
            .frames
            .get(gr.cid)
            .ok_or_else(|| {
                FemError::card("GRAV", gr.sid, format!("CID {} is not resolved", gr.cid))
            })?
            .axes;
        let a = axes * Vector3::from(gr.n) * (gr.a * scale);
        // P = M a over the translational DOFs (CD components of a at each grid).
        let mut acc = vec![0.0; p.len()];
        for g in 0..deck.grids.len() {
            let local = frames.axes(g).transpose() * a;
            for c in 0..3 {
                acc[dof(g, 1) + c] = local[c];
            }
        }
        for &(i, j, v) in mass_g {
            p[i] += v * acc[j];
        }
    }
    Ok(())
}

trait CardName {
    fn card_name_static(&self) -> &'static str;
}

impl CardName for crate::bdf::cards::load::PointLoad {
    fn card_name_static(&self) -> &'static str {
        if self.moment {
            "MOMENT"
        } else {
            "FORCE"
        }
    }
}

/// The resultant (Fx, Fy, Fz, Mx, My, Mz) about the basic origin of a g-set vector of forces
/// in CD components.
pub fn resultant(deck: &Deck, frames: &GridFrames, p: &[f64]) -> [f64; 6] {
    let mut r = [0.0; 6];
    for g in 0..deck.grids.len() {
        let axes = frames.axes(g);
        let f = axes * Vector3::new(p[6 * g], p[6 * g + 1], p[6 * g + 2]);
        let m = axes * Vector3::new(p[6 * g + 3], p[6 * g + 4], p[6 * g + 5])
            + deck.frames.grid_basic[g].cross(&f);
        for c in 0..3 {
            r[c] += f[c];
            r[3 + c] += m[c];
        }
    }
    r
}

/// The six rigid motions of the model (translations along, then rotations about, the basic
/// axes through the basic origin) as g-set displacements in CD components: the transpose
/// of [`resultant`], so that `resultant(p)[c] = p . motion[c]`. Scalar points do not move.
pub fn rigid_motions(deck: &Deck, frames: &GridFrames, n_g: usize) -> [Vec<f64>; 6] {
    std::array::from_fn(|c| {
        let mut u = vec![0.0; n_g];
        let e = Vector3::ith(c % 3, 1.0);
        for g in 0..deck.grids.len() {
            let (t, r) = if c < 3 {
                (e, Vector3::zeros())
            } else {
                (e.cross(&deck.frames.grid_basic[g]), e)
            };
            let axes = frames.axes(g).transpose();
            let (t, r) = (axes * t, axes * r);
            u[6 * g..6 * g + 3].copy_from_slice(t.as_slice());
            u[6 * g + 3..6 * g + 6].copy_from_slice(r.as_slice());
        }
        u
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_uniform_pressure_gives_p_times_area_along_the_normal() {
        let x = [
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(2.0, 0.0, 0.0),
            Vector3::new(2.5, 1.0, 0.0),
            Vector3::new(0.0, 1.0, 0.0),
        ];
        let f = pressure_forces(&x, &[3.0; 4], None);
        let total: Vector3<f64> = f.iter().sum();
        assert!((total - Vector3::new(0.0, 0.0, 3.0 * 2.25)).norm() < 1e-12);
        let t = pressure_forces(&x[..3], &[3.0; 3], None);
        let total: Vector3<f64> = t.iter().sum();
        // triangle (0,0), (2,0), (2.5,1): area = (2 x 1 - 0 x 2.5) / 2 = 1
        assert!((total.z - 3.0 * 1.0).abs() < 1e-12);
    }
}
