//! The vortex lattice of a beam model's lifting members (the dissertation's Section 2.5.2),
//! and the lattice's strip forces gathered back onto the nodes' strips (half-way to the
//! neighbours, as the trim and flutter strips are), as force per unit span.
//!
//! The aero file gives each node's section normal to the reference axis (leading edge
//! `axis` chords ahead of the node along e2); those sections span the member's planform,
//! between a leading-edge and a trailing-edge polyline. The lattice cuts that planform
//! streamwise through every node, as AVL lays out its sections: the trailing legs then run
//! along the strips' own edges. (Sheared strips would put other strips' control points on
//! the legs, and at a swept root the normal section crosses the plane of symmetry.) Each
//! section's incidence sets its normal where the strip's is, and its airfoil's mean line
//! is its camber.
//!
//! The lattice works in AVL's axes: x aft (-forward), y along pitch (forward x up), z up.

use nalgebra::{Matrix3, Vector3};

use super::airfoil::CamberLine;
use super::strips::NodeStrip;
use super::vlm::{Lattice, Section, Solution, Spacing, Surface};

/// The body's axes: basic to the lattice's and back.
#[derive(Clone, Copy, Debug)]
pub struct LatticeAxes {
    /// Rows: x (aft), y (pitch), z (up), in basic.
    pub rows: Matrix3<f64>,
}

impl LatticeAxes {
    pub fn new(forward: &Vector3<f64>, up: &Vector3<f64>) -> LatticeAxes {
        let (f, u) = (forward.normalize(), up.normalize());
        let aft = -f;
        LatticeAxes {
            rows: Matrix3::from_rows(&[aft.transpose(), f.cross(&u).transpose(), u.transpose()]),
        }
    }
    pub fn to_lattice(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.rows * v
    }
    pub fn to_basic(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.rows.transpose() * v
    }
}

/// One member's strips (consecutive node strips of one surface, in station order) with the
/// nodes' positions, twist (deg) and mean lines, as the lattice needs them.
pub struct MemberSections<'a> {
    pub name: String,
    pub strips: &'a [NodeStrip],
    pub positions: Vec<Vector3<f64>>,
    pub axis: Vec<f64>,
    pub twist_deg: Vec<f64>,
    /// One per node, or empty for flat sections.
    pub camber: Vec<CamberLine>,
    pub span_panels: usize,
}

/// The lattice of the members, mirrored about the body's plane of symmetry for a half model.
pub fn lattice(
    members: &[MemberSections],
    axes: &LatticeAxes,
    chord_panels: usize,
    chord_spacing: Spacing,
    mirror: bool,
) -> Result<Lattice, String> {
    Lattice::new(&surfaces(
        members,
        axes,
        chord_panels,
        chord_spacing,
        mirror,
    )?)
}

/// The lattice's surfaces, one per member, cut streamwise through its nodes as AVL's
/// sections (what [`lattice`] solves, and what an AVL file of the model holds).
pub fn surfaces(
    members: &[MemberSections],
    axes: &LatticeAxes,
    chord_panels: usize,
    chord_spacing: Spacing,
    mirror: bool,
) -> Result<Vec<Surface>, String> {
    let mut surfaces = Vec::new();
    for m in members {
        let (mut leading, mut trailing) = (Vec::new(), Vec::new());
        for (i, s) in m.strips.iter().enumerate() {
            let chord = 2.0 * s.section.semichord;
            let lead = s.axes.column(1).into_owned();
            let le = m.positions[i] + lead * (m.axis[i] * chord);
            leading.push(axes.to_lattice(&le));
            trailing.push(axes.to_lattice(&(le - lead * chord)));
        }
        // A member must cross the stream to be cut streamwise.
        let run = leading[leading.len() - 1] - leading[0];
        if run.yz().norm() <= 1e-6 * run.norm() {
            return Err(format!(
                "member {}: it runs along the stream, so it has no span to lift over",
                m.name
            ));
        }
        let mut sections = Vec::new();
        for (i, p) in m.positions.iter().enumerate() {
            let p = axes.to_lattice(p);
            let (le, te) = (streamwise(&leading, &p), streamwise(&trailing, &p));
            if te.x <= le.x {
                return Err(format!(
                    "member {}: at node {} the planform has no streamwise chord",
                    m.name, m.strips[i].node
                ));
            }
            sections.push(Section {
                leading_edge: le.into(),
                chord: te.x - le.x,
                incidence_deg: 0.0,
            });
        }
        // Each section's incidence puts the lattice's normal where the strip's is: e3 turned
        // nose up by the twist about e1, so that both see the stream's component v . n
        // alike. AVL's incidence pitches the streamwise chord; about a leading edge swept at
        // phi from x, that turns the normal by psi with tan psi = tan(inc) / sin(phi).
        let n = sections.len();
        let edge: Vec<Vector3<f64>> = sections
            .iter()
            .map(|s| Vector3::from(s.leading_edge))
            .collect();
        let le = |i: usize| edge[i];
        let mut sense = 1.0;
        for (i, section) in sections.iter_mut().enumerate() {
            let span = (le((i + 1).min(n - 1)) - le(i.saturating_sub(1))).normalize();
            let up = Vector3::x().cross(&span);
            let sin_phi = up.norm();
            if sin_phi < 1e-9 {
                // The leading edge runs along the stream here: no plane to turn about.
                section.incidence_deg = m.twist_deg[i];
                continue;
            }
            let up = up / sin_phi;
            let x_perp = (Vector3::x() - span * span.x).normalize();
            let (e2, e3) = (
                m.strips[i].axes.column(1).into_owned(),
                m.strips[i].axes.column(2).into_owned(),
            );
            let t = m.twist_deg[i].to_radians();
            let mut normal = axes.to_lattice(&(e3 * t.cos() - e2 * t.sin()));
            if i == 0 {
                sense = if normal.dot(&up) < 0.0 { -1.0 } else { 1.0 };
            }
            normal *= sense;
            let psi = normal.dot(&x_perp).atan2(normal.dot(&up));
            section.incidence_deg = (psi.tan() * sin_phi).atan().to_degrees();
        }
        // The mean line lies toward the lattice's up (chord x span); where that is the
        // section's down (a member running toward -y), it changes sign.
        let mut camber = m.camber.clone();
        if sense < 0.0 {
            for c in &mut camber {
                c.z.iter_mut().for_each(|z| *z = -*z);
            }
        }
        surfaces.push(Surface {
            name: m.name.clone(),
            sections,
            span_panels: m.span_panels,
            span_spacing: Spacing::Uniform,
            chord_panels,
            chord_spacing,
            mirror,
            camber,
        });
    }
    Ok(surfaces)
}

/// The point of a polyline (an edge of the planform) that lies streamwise of `p`: where
/// its projection on the plane normal to x passes through p's, found on the segment that
/// comes nearest (the end segments extended).
fn streamwise(edge: &[Vector3<f64>], p: &Vector3<f64>) -> Vector3<f64> {
    let yz = |v: &Vector3<f64>| nalgebra::Vector2::new(v.y, v.z);
    let last = edge.len() - 2;
    let mut best = (f64::INFINITY, edge[0]);
    for (j, w) in edge.windows(2).enumerate() {
        let (a, d) = (yz(&w[0]), yz(&w[1]) - yz(&w[0]));
        let t = if d.norm_squared() > 0.0 {
            (yz(p) - a).dot(&d) / d.norm_squared()
        } else {
            0.0
        };
        let t = t.clamp(
            if j == 0 { f64::NEG_INFINITY } else { 0.0 },
            if j == last { f64::INFINITY } else { 1.0 },
        );
        let q = w[0] + (w[1] - w[0]) * t;
        let gap = (yz(&q) - yz(p)).norm();
        if gap < best.0 {
            best = (gap, q);
        }
    }
    best.1
}

/// Each node strip's share of the lattice's force, per unit span, in basic: the strips of
/// member `k` (the lattice's surface `k`) on its own side, each given to the node strip
/// that holds its middle.
pub fn node_forces(
    members: &[MemberSections],
    lattice: &Lattice,
    solution: &Solution,
    axes: &LatticeAxes,
) -> Vec<Vec<Vector3<f64>>> {
    let mut out: Vec<Vec<Vector3<f64>>> = members
        .iter()
        .map(|m| vec![Vector3::zeros(); m.strips.len()])
        .collect();
    let stations: Vec<Vec<f64>> = members
        .iter()
        .map(|m| m.strips.iter().map(|s| s.station).collect())
        .collect();
    for (strip, force) in lattice.strips.iter().zip(&solution.strip_force) {
        if !strip.primary {
            continue;
        }
        let st = &stations[strip.surface];
        let k = strip.section;
        let s = st[k] + strip.u * (st[k + 1] - st[k]);
        // The node strip whose span (half-way to the neighbours) holds s.
        let i = st.windows(2).filter(|w| 0.5 * (w[0] + w[1]) <= s).count();
        out[strip.surface][i] += axes.to_basic(force);
    }
    for (m, f) in members.iter().zip(&mut out) {
        for (s, fi) in m.strips.iter().zip(f.iter_mut()) {
            *fi /= s.width;
        }
    }
    out
}
