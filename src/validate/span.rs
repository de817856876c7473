//! The built-up model's motion read at a member's reference nodes with the reduction's own
//! RBE3-style fits (the same interpolation as the stiffness, dissertation Section 2.3.1), and
//! the displacement along the span under the Table 2.1 tip loads, beam against built-up.

use nalgebra::{Matrix3, Vector3};

use super::BuiltUpTip;
use crate::bdf::Deck;
use crate::beam::statics::solve as beam_solve;
use crate::fem::solve::Assembled;
use crate::fem::FemError;
use crate::reduce::reading::{node_grids, NodeReading};
use crate::reduce::stiffness::{distortion, fitted_motion, node_fits, NodeFits};
use crate::reduce::{Layout, ReferenceAxis};
use fem2beam_converters::beam_model::{BeamModel, Member};

/// Built-up vectors (six components per grid, CD frames) interpolated at the member's nodes
/// as the reduction read them (`reading`): per vector, per node, (u, theta) in basic.
pub fn at_nodes(
    deck: &Deck,
    a: &Assembled,
    m: &Member,
    reading: &NodeReading,
    vectors: &[&[f64]],
) -> Result<Vec<Vec<[f64; 6]>>, FemError> {
    Ok(read_at(a, &member_fits(deck, m, reading)?, vectors))
}

/// Built-up vectors read through a member's `fits` (see [`member_fits`]): per vector, per
/// node, (u, theta) in basic.
pub fn read_at(a: &Assembled, fits: &NodeFits, vectors: &[&[f64]]) -> Vec<Vec<[f64; 6]>> {
    let (grids, fits) = fits;
    vectors
        .iter()
        .map(|phi| {
            fitted_motion(a, grids, fits, phi)
                .iter()
                .map(|m| std::array::from_fn(|k| m[k]))
                .collect()
        })
        .collect()
}

/// Per vector, how much of its motion on the grids a member's `fits` read their sections'
/// rigid motions do not carry, and the whole (see [`crate::reduce::stiffness::distortion`]).
pub fn distortions(a: &Assembled, fits: &NodeFits, vectors: &[&[f64]]) -> Vec<(f64, f64)> {
    let (grids, fits) = fits;
    vectors
        .iter()
        .map(|phi| distortion(a, grids, fits, phi))
        .collect()
}

/// The reduction's fits at the member's nodes: its axis, the nodes at the model's own
/// stations (evenly spaced or not), each reading what `reading` gives it.
pub fn member_fits(deck: &Deck, m: &Member, reading: &NodeReading) -> Result<NodeFits, FemError> {
    let (Some(first), Some(last)) = (m.nodes.first(), m.nodes.last()) else {
        return Err(FemError::Model("the member has no nodes".into()));
    };
    // A mounted part's one node reads its own grids (see crate::reduce::mount).
    if let ([node], Some([grids])) = (m.nodes.as_slice(), reading.rbe3.as_deref()) {
        let x = &deck.frames.grid_basic;
        let fit = crate::reduce::interpolation::RigidFit::weighted(
            node.position.into(),
            grids.iter().map(|&(g, _)| x[g]).collect(),
            grids.iter().map(|&(_, w)| w).collect(),
        )
        .map_err(|e| FemError::Model(format!("member {}: {e}", m.name)))?;
        return Ok((
            vec![grids.clone()],
            vec![crate::reduce::interpolation::NodeFit::One(fit)],
        ));
    }
    let stations = Layout::Stations(m.nodes.iter().map(|n| n.station).collect());
    let axis = ReferenceAxis::new(first.position.into(), last.position.into(), &stations)
        .map_err(FemError::Model)?;
    let (slices, _) = node_grids(deck, &axis, reading).map_err(FemError::Model)?;
    node_fits(deck, &axis, &slices)
}

/// (u, theta) in basic to the local frame `frame` (rows e1, e2, e3).
pub fn to_local(frame: &Matrix3<f64>, v: [f64; 6]) -> [f64; 6] {
    let t = frame * Vector3::new(v[0], v[1], v[2]);
    let r = frame * Vector3::new(v[3], v[4], v[5]);
    [t.x, t.y, t.z, r.x, r.y, r.z]
}

/// One tip-load case's loaded component along the span, beam against built-up.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SpanCurve {
    pub case: &'static str,
    /// The component (1-6, the member's local frame) the case loads.
    pub component: usize,
    pub stations: Vec<f64>,
    pub beam: Vec<f64>,
    pub built_up: Vec<f64>,
}

/// The displacement along the span under each Table 2.1 tip load.
pub fn span_response(
    deck: &Deck,
    a: &Assembled,
    model: &BeamModel,
    member: usize,
    reading: &NodeReading,
    built: &BuiltUpTip,
) -> Result<Vec<SpanCurve>, FemError> {
    let m = &model.members[member];
    let tip = m
        .nodes
        .last()
        .ok_or_else(|| FemError::Model("the member has no nodes".into()))?;
    let frame = Matrix3::from_fn(|i, j| m.nodes[0].frame[i][j]);
    let vectors: Vec<&[f64]> = built.solutions.iter().map(|v| v.as_slice()).collect();
    let fem = at_nodes(deck, a, m, reading, &vectors)?;
    let mut out = Vec::new();
    for (((name, p, comp), at), _) in built.cases.iter().zip(&fem).zip(&built.motion) {
        let beam = beam_solve(model, &[(tip.id, std::array::from_fn(|k| p[k]))])
            .map_err(FemError::Model)?;
        let c = comp - 1;
        out.push(SpanCurve {
            case: name,
            component: *comp,
            stations: m.nodes.iter().map(|n| n.station).collect(),
            beam: m
                .nodes
                .iter()
                .map(|n| to_local(&frame, beam.at(n.id).unwrap_or([0.0; 6]))[c])
                .collect(),
            built_up: at.iter().map(|v| to_local(&frame, *v)[c]).collect(),
        });
    }
    Ok(out)
}
