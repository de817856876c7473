//! Validation of a beam model against the built-up model it came from (the dissertation's
//! Tables 2.1 and 2.2): the same tip loads on both, and the mass and centre of gravity.

use nalgebra::{Vector3, Vector6};

pub mod flutter;
pub mod span;

use span::to_local;

use crate::bdf::Deck;
use crate::beam::statics::solve as beam_solve;
use crate::fem::mass::LumpedMass;
use crate::fem::mass_properties::grid_point_weight;
use crate::fem::solve::Assembled;
use crate::fem::statics::solve_loads;
use crate::fem::FemError;
use crate::reduce::tip::Tip;
use fem2beam_converters::beam_model::{BeamModel, Member};

/// One tip-load comparison.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TipComparison {
    pub case: &'static str,
    /// Which component of the tip node's motion (1-6, local frame) is compared.
    pub component: usize,
    pub beam: f64,
    pub built_up: f64,
    pub error: f64,
}

/// The three tip loads of Table 2.1 in a member's local frame: a vertical force (e3), an
/// in-plane force (e2) and a torsion moment (e1); magnitudes 1 and the member's length.
pub fn tip_cases(member: &Member) -> [(&'static str, Vector6<f64>, usize); 3] {
    let n = &member.nodes;
    let f = |r: usize| Vector3::new(n[0].frame[r][0], n[0].frame[r][1], n[0].frame[r][2]);
    let l = n.last().map_or(1.0, |t| t.station);
    let with = |v: Vector3<f64>, moment: bool| {
        if moment {
            Vector6::new(0.0, 0.0, 0.0, v.x, v.y, v.z)
        } else {
            Vector6::new(v.x, v.y, v.z, 0.0, 0.0, 0.0)
        }
    };
    [
        ("vertical force", with(f(2), false), 3),
        ("in-plane force", with(f(1), false), 2),
        ("torsion moment", with(f(0) * l, true), 4),
    ]
}

/// The built-up model's tip motion under the Table 2.1 loads: the load entering through the
/// member's `tip` (the reduction's, see [`crate::reduce::tip`]), the motion read back through
/// it, in the tip's local frame. It depends on the member's ends, not its node count: solve it once.
pub struct BuiltUpTip {
    pub cases: [(&'static str, Vector6<f64>, usize); 3],
    /// Per case: the tip's (u, theta) in its local frame.
    pub motion: Vec<[f64; 6]>,
    /// Per case: the whole built-up solution (six components per grid, CD frames), for the
    /// displacement along the span.
    pub solutions: Vec<Vec<f64>>,
}

pub fn built_up_tip(
    deck: &Deck,
    a: &Assembled,
    member: &Member,
    tip: &Tip,
) -> Result<BuiltUpTip, FemError> {
    let tip_node = member
        .nodes
        .last()
        .ok_or_else(|| FemError::Model("the member has no nodes".into()))?;
    let frame = nalgebra::Matrix3::from_fn(|i, j| tip_node.frame[i][j]);
    let cases = tip_cases(member);
    let loads: Vec<Vec<f64>> = cases
        .iter()
        .map(|(_, p, _)| tip.load_vector(deck, a, p))
        .collect();
    let solved = solve_loads(deck, a, loads)?;
    let motion = solved
        .iter()
        .map(|s| {
            let m = tip.motion(deck, a, &s.u);
            to_local(&frame, std::array::from_fn(|k| m[k]))
        })
        .collect();
    Ok(BuiltUpTip {
        cases,
        motion,
        solutions: solved.into_iter().map(|s| s.u).collect(),
    })
}

/// The beam's tip response under the same loads, against the built-up model's (Table 2.1).
pub fn tip_response(
    model: &BeamModel,
    member: usize,
    built: &BuiltUpTip,
) -> Result<Vec<TipComparison>, FemError> {
    let m = &model.members[member];
    let tip_node = m
        .nodes
        .last()
        .ok_or_else(|| FemError::Model("the member has no nodes".into()))?;
    let frame = nalgebra::Matrix3::from_fn(|i, j| tip_node.frame[i][j]);
    let mut out = Vec::new();
    for ((name, p, comp), fem) in built.cases.iter().zip(&built.motion) {
        let beam = beam_solve(model, &[(tip_node.id, std::array::from_fn(|k| p[k]))])
            .map_err(FemError::Model)?;
        let ub = beam.at(tip_node.id).unwrap_or([0.0; 6]);
        let (b, f) = (to_local(&frame, ub)[comp - 1], fem[comp - 1]);
        out.push(TipComparison {
            case: name,
            component: *comp,
            beam: b,
            built_up: f,
            error: (b - f) / f,
        });
    }
    Ok(out)
}

/// Total mass and CG of the beam model against the grid point weight generator (Table 2.2).
#[derive(Clone, Debug, serde::Serialize)]
pub struct MassComparison {
    pub beam_mass: f64,
    pub deck_mass: f64,
    pub beam_cg: [f64; 3],
    pub deck_cg: [f64; 3],
}

pub fn mass(deck: &Deck, lumped: &LumpedMass, model: &BeamModel) -> MassComparison {
    let gp = grid_point_weight(deck, lumped);
    let mut m = 0.0;
    let mut first = Vector3::zeros();
    for mem in &model.members {
        for i in &mem.inertia {
            // By the node it names, not by its place in the list (the beam solver refuses an
            // inertia at a node of no member's).
            let Some(node) = mem.nodes.iter().find(|n| n.id == i.node) else {
                continue;
            };
            let frame = nalgebra::Matrix3::from_fn(|r, c| node.frame[r][c]);
            let cg = Vector3::from(node.position) + frame.transpose() * Vector3::from(i.cg_offset);
            m += i.mass;
            first += cg * i.mass;
        }
    }
    let cg = if m > 0.0 { first / m } else { Vector3::zeros() };
    MassComparison {
        beam_mass: m,
        deck_mass: gp.total(),
        beam_cg: cg.into(),
        deck_cg: gp.cg,
    }
}

/// One built-up mode and the beam mode that pairs with it (Table 2.3).
#[derive(Clone, Debug, serde::Serialize)]
pub struct ModePair {
    pub mode: usize,
    pub built_up_hz: f64,
    pub beam_mode: usize,
    pub beam_hz: f64,
    pub error: f64,
    pub mac: f64,
    /// Both shapes per member at its nodes, (u, theta) in the member's local frame, each
    /// scaled to a largest translation (or twist times the member's length) of 1, the
    /// beam's sign matched to the built-up's.
    pub built_up_shape: Vec<Vec<[f64; 6]>>,
    pub beam_shape: Vec<Vec<[f64; 6]>>,
}

/// MAC(a, b) = (a . b)^2 / ((a . a)(b . b)) (docs/method.md).
pub fn mac(a: &[f64], b: &[f64]) -> f64 {
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab * ab / (aa * bb)
    }
}

/// The built-up model's modes `fem` (from [`crate::fem::solve::modes`], solved once),
/// interpolated at every member's nodes with the reduction's own fits (`readings`: what each
/// member's nodes read), paired with the beam's by highest MAC over all the nodes' six
/// components.
pub fn modes(
    deck: &Deck,
    a: &Assembled,
    model: &BeamModel,
    readings: &[crate::reduce::reading::NodeReading],
    fem: &crate::fem::solve::ModalSolution,
) -> Result<Vec<ModePair>, FemError> {
    let vectors: Vec<&[f64]> = fem.shapes_g.iter().map(|v| v.as_slice()).collect();
    // [member][mode][node]: (u, theta) in basic.
    let built: Vec<Vec<Vec<[f64; 6]>>> = model
        .members
        .iter()
        .zip(readings)
        .map(|(m, r)| span::at_nodes(deck, a, m, r, &vectors))
        .collect::<Result<_, _>>()?;
    let (ids, beam) = crate::beam::modal::modes(model, deck.wtmass(), fem.modes.len() + 4)
        .map_err(FemError::Model)?;
    let slot: std::collections::HashMap<u32, usize> =
        ids.iter().enumerate().map(|(k, &id)| (id, k)).collect();
    // [mode][member][node] of the beam.
    let beam_at: Vec<Vec<Vec<[f64; 6]>>> = beam
        .iter()
        .map(|b| {
            model
                .members
                .iter()
                .map(|m| {
                    m.nodes
                        .iter()
                        .map(|n| {
                            let k = slot.get(&n.id).copied().unwrap_or(0);
                            std::array::from_fn(|c| b.shape[6 * k + c])
                        })
                        .collect()
                })
                .collect()
        })
        .collect();
    let flat = |per_member: &mut dyn Iterator<Item = &Vec<[f64; 6]>>| -> Vec<f64> {
        per_member
            .flat_map(|v| v.iter().flatten().copied())
            .collect()
    };
    let beam_flat: Vec<Vec<f64>> = beam_at.iter().map(|b| flat(&mut b.iter())).collect();
    let mut out = Vec::new();
    for (i, f) in fem.modes.iter().enumerate() {
        let shape = flat(&mut built.iter().map(|m| &m[i]));
        let (j, best) = beam_flat
            .iter()
            .enumerate()
            .map(|(j, b)| (j, mac(&shape, b)))
            .fold((0, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        let bhz = beam[j].frequency_hz;
        let dot: f64 = shape.iter().zip(&beam_flat[j]).map(|(a, b)| a * b).sum();
        let sign = if dot < 0.0 { -1.0 } else { 1.0 };
        let fem_i: Vec<Vec<[f64; 6]>> = built.iter().map(|m| m[i].clone()).collect();
        out.push(ModePair {
            mode: i + 1,
            built_up_hz: f.frequency_hz,
            beam_mode: j + 1,
            beam_hz: bhz,
            error: (bhz - f.frequency_hz) / f.frequency_hz,
            mac: best,
            built_up_shape: local_shapes(model, &fem_i, 1.0),
            beam_shape: local_shapes(model, &beam_at[j], sign),
        });
    }
    Ok(out)
}

/// A mode's shape per member (six basic components per node) in each member's local frame,
/// scaled so that its largest translation, or twist times its member's length, is `sign`.
fn local_shapes(model: &BeamModel, shape: &[Vec<[f64; 6]>], sign: f64) -> Vec<Vec<[f64; 6]>> {
    let local: Vec<(Vec<[f64; 6]>, f64)> = model
        .members
        .iter()
        .zip(shape)
        .map(|(m, nodes)| {
            let frame =
                nalgebra::Matrix3::from_fn(|i, j| m.nodes.first().map_or(0.0, |n| n.frame[i][j]));
            let l = m.nodes.last().map_or(1.0, |n| n.station);
            (nodes.iter().map(|v| to_local(&frame, *v)).collect(), l)
        })
        .collect();
    let top = local
        .iter()
        .flat_map(|(nodes, l)| {
            nodes
                .iter()
                .flat_map(move |v| [v[0].abs(), v[1].abs(), v[2].abs(), v[3].abs() * l])
        })
        .fold(0.0f64, f64::max);
    let s = if top > 0.0 { sign / top } else { sign };
    local
        .into_iter()
        .map(|(nodes, _)| nodes.iter().map(|v| v.map(|x| x * s)).collect())
        .collect()
}
