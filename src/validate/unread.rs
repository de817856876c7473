//! The built-up motion that the beam carries only as rigid lumped mass (docs/method.md,
//! "Motion no node reads"). A grid no member's nodes read (a control surface, a fin, a part
//! on springs, whatever `pids`, `eids` or `band` leave out) still puts its mass into its
//! slice, where the beam holds it rigidly to the section. A built-up mode that moves such
//! grids relative to their section (an aileron turning on its hinges, a fin bending) is one
//! the beam cannot carry: this measures how much of each mode's kinetic energy does that.

use nalgebra::Vector3;

use crate::bdf::Deck;
use crate::fem::solve::Assembled;
use crate::reduce::elements::for_each_element;
use crate::reduce::reading::NodeReading;
use fem2beam_converters::beam_model::BeamModel;

/// A grid no node reads, and the point of the beam's axes nearest it.
struct UnreadGrid {
    /// Deck grid index.
    grid: usize,
    member: usize,
    /// Between the member's nodes `segment` and `segment + 1`, at `fraction` along.
    segment: usize,
    fraction: f64,
    /// From that point of the axis to the grid, basic.
    arm: Vector3<f64>,
}

/// The grids no member's nodes read, each with the point of the beam axis nearest it.
pub struct Unread {
    grids: Vec<UnreadGrid>,
    /// The properties of each deck grid's elements (0 for a CONROD; none for a grid of no
    /// element, a mass point's).
    properties: Vec<Vec<u32>>,
}

/// Each vector's share of kinetic energy in unread motion (see [`Unread::shares`]).
#[derive(Clone, Debug, Default)]
pub struct UnreadShare {
    /// Over the vector's whole kinetic energy.
    pub share: f64,
    /// The properties whose grids carry most of it, largest first, with their shares of the
    /// whole (a grid of two properties counts in both; `None` for grids of no element).
    pub properties: Vec<(Option<u32>, f64)>,
}

impl Unread {
    /// The grids that no reading in `readings` feeds (one per member of `model`).
    pub fn of(deck: &Deck, model: &BeamModel, readings: &[NodeReading]) -> Unread {
        let n = deck.grids.items.len();
        let mut properties = vec![Vec::new(); n];
        for_each_element(deck, |_, pid, grids| {
            for g in grids.iter().filter_map(|&id| deck.grid_index(id)) {
                if !properties[g].contains(&pid) {
                    properties[g].push(pid);
                }
            }
        });
        let grids = (0..n)
            .filter(|&g| !readings.iter().any(|r| r.grids.get(g) == Some(&true)))
            .filter_map(|g| {
                let x = deck.frames.grid_basic[g];
                let (member, segment, fraction, on_axis) = nearest_axis_point(model, &x)?;
                Some(UnreadGrid {
                    grid: g,
                    member,
                    segment,
                    fraction,
                    arm: x - on_axis,
                })
            })
            .collect();
        Unread { grids, properties }
    }

    /// Per vector of `vectors` (g-set, CD components): the share of its kinetic energy,
    /// phi^T M phi with M the built-up mass matrix, that the unread grids' motion relative
    /// to the rigid motion of the axis point nearest them holds, r^T M r with r zero on every
    /// grid read. The axis point moves as the nodes either side of it, interpolated linearly
    /// (`at_nodes`: each vector read at every member's nodes, `[member][vector][node]`,
    /// (u, theta) in basic), and carries the grid as a rigid arm.
    pub fn shares(
        &self,
        a: &Assembled,
        at_nodes: &[Vec<Vec<[f64; 6]>>],
        vectors: &[&[f64]],
    ) -> Vec<UnreadShare> {
        vectors
            .iter()
            .enumerate()
            .map(|(v, phi)| {
                let mut r = vec![0.0; phi.len()];
                for u in &self.grids {
                    let nodes = &at_nodes[u.member][v];
                    let (na, nb) = (&nodes[u.segment], &nodes[u.segment + 1]);
                    let q = |c: usize| (1.0 - u.fraction) * na[c] + u.fraction * nb[c];
                    let theta = Vector3::new(q(3), q(4), q(5));
                    let carried = Vector3::new(q(0), q(1), q(2)) + theta.cross(&u.arm);
                    // CD components to basic and back: axes are orthonormal.
                    let axes = a.frames.axes(u.grid);
                    let at = |c: usize| {
                        Vector3::new(
                            phi[6 * u.grid + c],
                            phi[6 * u.grid + c + 1],
                            phi[6 * u.grid + c + 2],
                        )
                    };
                    let du = axes.transpose() * (axes * at(0) - carried);
                    let dt = axes.transpose() * (axes * at(3) - theta);
                    for c in 0..3 {
                        r[6 * u.grid + c] = du[c];
                        r[6 * u.grid + 3 + c] = dt[c];
                    }
                }
                self.share_of(a, phi, &r)
            })
            .collect()
    }

    /// r^T M r over phi^T M phi, and per property the share of its grids' part of it.
    fn share_of(&self, a: &Assembled, phi: &[f64], r: &[f64]) -> UnreadShare {
        let (mut mr, mut mphi) = (vec![0.0; r.len()], vec![0.0; phi.len()]);
        for &(i, j, v) in &a.m {
            if i < r.len() && j < r.len() {
                mr[i] += v * r[j];
                mphi[i] += v * phi[j];
            }
        }
        let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(a, b)| a * b).sum::<f64>();
        let whole = dot(phi, &mphi);
        if whole.is_nan() || whole <= 0.0 {
            return UnreadShare::default();
        }
        let mut by: Vec<(Option<u32>, f64)> = Vec::new();
        for u in &self.grids {
            let g = u.grid;
            let e: f64 = (6 * g..6 * g + 6).map(|i| r[i] * mr[i]).sum();
            let pids: Vec<Option<u32>> = if self.properties[g].is_empty() {
                vec![None]
            } else {
                self.properties[g].iter().map(|&p| Some(p)).collect()
            };
            for p in pids {
                match by.iter_mut().find(|(q, _)| *q == p) {
                    Some(slot) => slot.1 += e / whole,
                    None => by.push((p, e / whole)),
                }
            }
        }
        by.sort_by(|x, y| y.1.total_cmp(&x.1));
        UnreadShare {
            share: dot(r, &mr) / whole,
            properties: by,
        }
    }
}

/// A point of the beam's axes: on `member`, between its nodes `segment` and `segment + 1`,
/// at `fraction` along, at `point` (basic).
type AxisPoint = (usize, usize, f64, Vector3<f64>);

/// The point of `model`'s axes nearest `x`.
fn nearest_axis_point(model: &BeamModel, x: &Vector3<f64>) -> Option<AxisPoint> {
    let mut best: Option<(f64, AxisPoint)> = None;
    for (m, member) in model.members.iter().enumerate() {
        for (k, w) in member.nodes.windows(2).enumerate() {
            let (p, q) = (Vector3::from(w[0].position), Vector3::from(w[1].position));
            let d = q - p;
            let t = ((x - p).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
            let on = p + d * t;
            let dist = (x - on).norm();
            if t.is_finite() && best.is_none_or(|(b, _)| dist < b) {
                best = Some((dist, (m, k, t, on)));
            }
        }
    }
    best.map(|(_, p)| p)
}
