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

/// What the air does at a strip: the local angle of attack (radians, the section's twist
/// not included), the speed of the air's part normal to the span, and the lift and drag
/// directions, in basic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripFlow {
    pub alpha: f64,
    pub normal_speed: f64,
    pub lift_dir: Vector3<f64>,
    pub drag_dir: Vector3<f64>,
}

/// The flow at a strip whose `axes` (span, toward the leading edge, up, as columns) see
/// the air's velocity `v` (basic): the angle atan2(v . e3, -v . e2); sweep independence,
/// so that only v's part normal to e1, v_n, makes loads; lift normal to v_n and e1, drag
/// along v_n. Where v runs along the span (|v_n| below 1e-12 |v|), lift is along e3 and
/// drag along -e2, and the speed is kept as it is, so that the loads vanish with it.
pub fn strip_flow(axes: &Matrix3<f64>, v: &Vector3<f64>) -> StripFlow {
    let (e1, e2, e3) = (
        axes.column(0).into_owned(),
        axes.column(1).into_owned(),
        axes.column(2).into_owned(),
    );
    let vn = v - e1 * v.dot(&e1);
    let normal_speed = vn.norm();
    let alpha = v.dot(&e3).atan2(-v.dot(&e2));
    let (lift_dir, drag_dir) = if normal_speed <= 1e-12 * v.norm() {
        (e3, -e2)
    } else {
        (vn.cross(&e1).normalize(), vn / normal_speed)
    };
    StripFlow {
        alpha,
        normal_speed,
        lift_dir,
        drag_dir,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stream from ahead and below at atan(0.1): that angle, lift normal to the stream
    /// and the span and upward, drag along the stream; a spanwise part added to the stream
    /// (sweep) changes neither the angle nor the normal speed.
    #[test]
    fn a_swept_stream_acts_by_its_part_normal_to_the_span() {
        let axes = Matrix3::identity(); // span x, leading edge y, up z
        let v = Vector3::new(0.0, -10.0, 1.0);
        let f = strip_flow(&axes, &v);
        assert!((f.alpha - 0.1f64.atan()).abs() < 1e-15);
        assert!((f.normal_speed - 101f64.sqrt()).abs() < 1e-13);
        assert!(f.lift_dir.dot(&v).abs() < 1e-13 && f.lift_dir.z > 0.0);
        assert!((f.drag_dir - v / v.norm()).norm() < 1e-15);
        let swept = strip_flow(&axes, &(v + Vector3::new(7.0, 0.0, 0.0)));
        assert_eq!(swept.alpha, f.alpha);
        assert!((swept.normal_speed - f.normal_speed).abs() < 1e-13);
        // Along the span: no normal speed, lift up and drag aft by convention.
        let along = strip_flow(&axes, &Vector3::new(5.0, 0.0, 0.0));
        assert_eq!(along.normal_speed, 0.0);
        assert_eq!(
            (along.lift_dir, along.drag_dir),
            (Vector3::z(), -Vector3::y())
        );
    }
}
