//! The strips of a beam model's lifting members, one per node, as an aero file lays them
//! out. A node's strip spans half-way to its neighbours along the member. Its section lies
//! in the node's frame: e2 toward the leading edge, e3 up, so plunge is e3 . u and pitch
//! (nose up) is e1 . theta (with e1 and e3 reversed where e3 points down,
//! [`NodeStrip::axes`]). The strip sees the free stream's part normal to its span (sweep
//! independence); there is no tip loss.

use nalgebra::{Matrix3, Vector3};

use super::aero_file::AeroFile;
use super::section::Section;
use fem2beam_converters::BeamModel;

/// The strip each node of a surface's member carries, with its node id, in basic
/// components of the node's six degrees of freedom (the motion rows pick them).
pub struct NodeStrip {
    pub node: u32,
    /// The surface (index in the aero file) and the node's station along its member.
    pub surface: usize,
    pub station: f64,
    pub section: Section,
    pub width: f64,
    /// The section's aerodynamic axes in basic: span, toward the leading edge, up (plunge)
    /// as columns. They are the node's frame, except where its e3 points down (a left wing
    /// whose e1 runs to its tip has e3 = e1 x e2 down): there e1 and e3 are reversed, so
    /// that lift, twist and camber keep their sense on both wings.
    pub axes: Matrix3<f64>,
    /// Plunge direction and pitch axis (nose up) in basic: the axes' third and first.
    pub up: Vector3<f64>,
    pub pitch_axis: Vector3<f64>,
}

/// The strips of every surface.
pub fn node_strips(model: &BeamModel, aero: &AeroFile) -> Result<Vec<NodeStrip>, String> {
    let mut out = Vec::new();
    for (si, s) in aero.surface.iter().enumerate() {
        let m = model
            .members
            .iter()
            .find(|m| m.name == s.member)
            .ok_or_else(|| {
                format!(
                    "surface {}: the beam model has no member of that name",
                    s.member
                )
            })?;
        let mut nodes: Vec<_> = m.nodes.iter().collect();
        nodes.sort_by(|a, b| a.station.total_cmp(&b.station));
        if nodes.len() < 2 {
            return Err(format!(
                "surface {}: the member has fewer than two nodes",
                s.member
            ));
        }
        for (i, n) in nodes.iter().enumerate() {
            let lo = if i == 0 {
                n.station
            } else {
                0.5 * (n.station + nodes[i - 1].station)
            };
            let hi = if i + 1 == nodes.len() {
                n.station
            } else {
                0.5 * (n.station + nodes[i + 1].station)
            };
            let chord = s.chord.at(n.station);
            let axis = s.axis.at(n.station);
            if chord <= 0.0 {
                return Err(format!(
                    "surface {}: the chord at node {} is not positive",
                    s.member, n.id
                ));
            }
            let f = |r: usize| Vector3::new(n.frame[r][0], n.frame[r][1], n.frame[r][2]);
            let sense = if f(2).dot(&Vector3::from(aero.body.up)) < 0.0 {
                -1.0
            } else {
                1.0
            };
            let axes = Matrix3::from_columns(&[f(0) * sense, f(1), f(2) * sense]);
            out.push(NodeStrip {
                node: n.id,
                surface: si,
                station: n.station,
                section: Section {
                    semichord: 0.5 * chord,
                    a: 2.0 * axis - 1.0,
                    lift_slope: s.lift_slope.at(n.station),
                },
                width: hi - lo,
                axes,
                up: axes.column(2).into_owned(),
                pitch_axis: axes.column(0).into_owned(),
            });
        }
    }
    Ok(out)
}
