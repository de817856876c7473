//! A beam model's aeroelastic system: its lowest modes as generalised coordinates, and one
//! strip per node of each lifting member (the dissertation's strip theory, eq. 2.4), as an
//! aero file describes them:
//!
//! ```toml
//! [[surface]]
//! member = "wing"
//! chord = 1.8288                      # or a table of [station, chord] pairs
//! axis = 0.33                         # the reference axis, fraction of chord from the LE
//! lift_slope = 6.2832                 # optional, 2 pi by default; a number or a table
//! alpha0 = -2.0                       # steady (trim) coefficients, optional: zero-lift
//! cm0 = -0.05                         #   angle (deg), moment about the quarter chord,
//! cd0 = 0.01                          #   drag, and the geometric twist (deg)
//! twist = 0.0
//!
//! [[control]]                         # a control surface, for trim
//! name = "aileron"
//! member = "wing"
//! from = 1800.0                       # stations it spans
//! to = 2700.0
//! cl_delta = 2.0                      # per radian of deflection
//! cm_delta = -0.4
//!
//! [body]                              # the aircraft's axes in basic (default: the
//! forward = [0.0, 1.0, 0.0]           #   dissertation's x to the right wingtip, y
//! up = [0.0, 0.0, 1.0]                #   forward, z up)
//! ```
//!
//! A node's strip spans half-way to its neighbours along the member. Its section lies in the
//! node's frame: e2 toward the leading edge, e3 up, so plunge is e3 . u and pitch (nose up)
//! is e1 . theta (with e1 and e3 reversed where e3 points down, [`NodeStrip::axes`]). The
//! strip sees the free stream's part normal to its span (sweep independence, as the trim's
//! strips do); there is no tip loss.

use std::path::Path;

use nalgebra::{DMatrix, Matrix2xX, Matrix3, Vector3};
use serde::Deserialize;

use super::section::Section;
use super::system::{Strip, Structure};
use crate::beam::modal;
use crate::beam::nonlinear::Deformed;
use fem2beam_converters::BeamModel;

/// A spanwise quantity: one value, or [station, value] pairs interpolated linearly (held
/// constant beyond the ends).
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum Spanwise {
    Constant(f64),
    Table(Vec<[f64; 2]>),
}

impl Spanwise {
    pub fn at(&self, station: f64) -> f64 {
        match self {
            Spanwise::Constant(v) => *v,
            Spanwise::Table(t) => {
                let i = t.partition_point(|p| p[0] <= station);
                if i == 0 {
                    t[0][1]
                } else if i == t.len() {
                    t[t.len() - 1][1]
                } else {
                    let (a, b) = (t[i - 1], t[i]);
                    a[1] + (b[1] - a[1]) * (station - a[0]) / (b[0] - a[0])
                }
            }
        }
    }

    pub(crate) fn check(&self, what: &str, member: &str) -> Result<(), String> {
        let bad = |m: String| Err(format!("surface {member}: {what}: {m}"));
        match self {
            Spanwise::Constant(v) if !v.is_finite() => bad(format!("{v} is not a number")),
            Spanwise::Table(t) if t.is_empty() => bad("the table is empty".into()),
            Spanwise::Table(t) if t.iter().flatten().any(|v| !v.is_finite()) => {
                bad("the table holds a value that is not a number".into())
            }
            Spanwise::Table(t) if t.windows(2).any(|w| w[1][0] <= w[0][0]) => {
                bad("the stations must increase".into())
            }
            _ => Ok(()),
        }
    }
}

fn two_pi() -> Spanwise {
    Spanwise::Constant(2.0 * std::f64::consts::PI)
}

fn zero() -> Spanwise {
    Spanwise::Constant(0.0)
}

/// One lifting member.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Surface {
    pub member: String,
    pub chord: Spanwise,
    pub axis: Spanwise,
    #[serde(default = "two_pi")]
    pub lift_slope: Spanwise,
    /// Zero-lift angle, degrees.
    #[serde(default = "zero")]
    pub alpha0: Spanwise,
    /// Moment coefficient about the quarter chord (nose up positive).
    #[serde(default = "zero")]
    pub cm0: Spanwise,
    #[serde(default = "zero")]
    pub cd0: Spanwise,
    /// Geometric incidence of the section, degrees, nose up.
    #[serde(default = "zero")]
    pub twist: Spanwise,
}

/// A control surface: the stations of a member it spans, and what a deflection (radians,
/// trailing edge down positive) adds to the section's lift and quarter-chord moment.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Control {
    pub name: String,
    pub member: String,
    pub from: f64,
    pub to: f64,
    pub cl_delta: f64,
    pub cm_delta: f64,
}

/// The aircraft's forward and up directions, in basic; pitch (nose up) is about
/// forward x up.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub forward: [f64; 3],
    pub up: [f64; 3],
}

impl Default for Body {
    fn default() -> Self {
        Body {
            forward: [0.0, 1.0, 0.0],
            up: [0.0, 0.0, 1.0],
        }
    }
}

/// An aero file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroFile {
    pub surface: Vec<Surface>,
    #[serde(default)]
    pub control: Vec<Control>,
    #[serde(default)]
    pub body: Body,
}

impl AeroFile {
    pub fn parse(text: &str, origin: &str) -> Result<AeroFile, String> {
        let f: AeroFile = toml::from_str(text).map_err(|e| format!("{origin}: {e}"))?;
        if f.surface.is_empty() {
            return Err(format!("{origin}: no [[surface]]"));
        }
        for s in &f.surface {
            s.chord.check("chord", &s.member)?;
            s.axis.check("axis", &s.member)?;
            s.lift_slope.check("lift_slope", &s.member)?;
            s.alpha0.check("alpha0", &s.member)?;
            s.cm0.check("cm0", &s.member)?;
            s.cd0.check("cd0", &s.member)?;
            s.twist.check("twist", &s.member)?;
        }
        for c in &f.control {
            if !f.surface.iter().any(|s| s.member == c.member) {
                return Err(format!(
                    "{origin}: control {}: no surface on member {}",
                    c.name, c.member
                ));
            }
            if !(c.from < c.to && c.cl_delta.is_finite() && c.cm_delta.is_finite()) {
                return Err(format!(
                    "{origin}: control {}: needs from < to and finite cl_delta, cm_delta",
                    c.name
                ));
            }
        }
        let (fw, up) = (Vector3::from(f.body.forward), Vector3::from(f.body.up));
        if fw.norm() == 0.0 || up.norm() == 0.0 || fw.normalize().dot(&up.normalize()).abs() > 1e-6
        {
            return Err(format!(
                "{origin}: [body] forward and up must be perpendicular, non-zero vectors"
            ));
        }
        Ok(f)
    }

    pub fn read(path: &Path) -> Result<AeroFile, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        // (A byte-order mark is not TOML.)
        let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
        AeroFile::parse(text, &path.display().to_string())
    }
}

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

/// What an in-vacuo mode does where the air sees it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ModeCharacter {
    pub frequency_hz: f64,
    /// Shares of the strips' motion in plunge and in pitch (pitch times semichord), by
    /// strip width: sum w h^2 and sum w (b theta)^2 over their total.
    pub bending: f64,
    pub torsion: f64,
    /// "symmetric" or "antisymmetric" about the body's plane of symmetry (through the
    /// origin, normal to forward x up) where strips stand in mirrored pairs (a whole
    /// aircraft); "" otherwise.
    pub symmetry: &'static str,
}

/// A beam model ready for flutter: the modal structure (mass-normalised: M = I,
/// K = diag omega^2), the strips, and each mode's character.
pub struct ModalSystem {
    pub structure: Structure,
    pub strips: Vec<Strip>,
    pub modes: Vec<ModeCharacter>,
    /// The mode shapes as columns, six basic components per node.
    pub shapes: DMatrix<f64>,
}

/// Each mode's bending and torsion shares, and its symmetry where strips pair up.
fn characters(
    strips: &[(Vector3<f64>, Strip)],
    freqs: &[f64],
    span: &Vector3<f64>,
) -> Vec<ModeCharacter> {
    // Mirrored pairs across the body's plane of symmetry (through the origin, normal to
    // `span` = forward x up): p and p - 2 (p . span) span, p on the positive side.
    let scale = strips
        .iter()
        .map(|(p, _)| p.norm())
        .fold(0.0, f64::max)
        .max(1e-300);
    let mut pairs = Vec::new();
    for (i, (p, _)) in strips.iter().enumerate() {
        let side = p.dot(span);
        if side > 1e-6 * scale {
            let mirror = p - span * (2.0 * side);
            if let Some(j) = strips
                .iter()
                .position(|(q, _)| (q - mirror).norm() < 1e-6 * scale)
            {
                pairs.push((i, j));
            }
        }
    }
    freqs
        .iter()
        .enumerate()
        .map(|(j, &f)| {
            let (mut h2, mut t2) = (0.0, 0.0);
            for (_, s) in strips {
                let b = s.section.semichord;
                h2 += s.width * s.motion[(0, j)].powi(2);
                t2 += s.width * (b * s.motion[(1, j)]).powi(2);
            }
            let total = (h2 + t2).max(f64::MIN_POSITIVE);
            let symmetry = if pairs.is_empty() {
                ""
            } else {
                let dot: f64 = pairs
                    .iter()
                    .map(|&(a, b)| {
                        strips[a].1.motion[(0, j)] * strips[b].1.motion[(0, j)]
                            + strips[a].1.motion[(1, j)] * strips[b].1.motion[(1, j)]
                    })
                    .sum();
                if dot >= 0.0 {
                    "symmetric"
                } else {
                    "antisymmetric"
                }
            };
            ModeCharacter {
                frequency_hz: f,
                bending: h2 / total,
                torsion: t2 / total,
                symmetry,
            }
        })
        .collect()
}

/// The modal structure (lowest `modes` modes) and the strips moving with them. `free`
/// drops the model's constraints, so that the six rigid-body modes are among the
/// coordinates.
pub fn modal_system(
    model: &BeamModel,
    aero: &AeroFile,
    modes: usize,
    wtmass: f64,
    free: bool,
) -> Result<ModalSystem, String> {
    modal_system_about(model, aero, modes, wtmass, free, None)
}

/// [`modal_system`] about a deformed state `about` (a nonlinear trim): the modes of small
/// motions about it ([`modal::modes_about`]), and the strips in their turned sections at
/// their displaced nodes.
pub fn modal_system_about(
    model: &BeamModel,
    aero: &AeroFile,
    modes: usize,
    wtmass: f64,
    free: bool,
    about: Option<&Deformed>,
) -> Result<ModalSystem, String> {
    let mut m = model.clone();
    if free {
        m.constraints.clear();
    }
    let (ids, found) = match about {
        Some(d) => modal::modes_about(&m, wtmass, modes, d)?,
        None => modal::modes(&m, wtmass, modes)?,
    };
    if found.is_empty() {
        return Err("the beam model has no modes".into());
    }
    let freqs: Vec<f64> = found.iter().map(|m| m.frequency_hz).collect();
    let slot: std::collections::HashMap<u32, usize> =
        ids.iter().enumerate().map(|(k, &id)| (id, k)).collect();
    let mut ms = shapes_system(
        model,
        aero,
        &freqs,
        about.map(|d| (d, &slot)),
        &|j, node| {
            let k = *slot.get(&node)?;
            Some(std::array::from_fn(|c| found[j].shape[6 * k + c]))
        },
    )?;
    ms.shapes = DMatrix::from_fn(6 * ids.len(), found.len(), |i, j| found[j].shape[i]);
    Ok(ms)
}

/// The modal system of any mass-normalised modes given at the beam's nodes: frequencies
/// (Hz) and `shape_at(mode, node)`, six basic components (the beam's own modes, or the
/// built-up model's read at the reference nodes). `about`: a deformed state and where its
/// nodes stand in it, turning and moving the strips with their nodes.
pub fn shapes_system(
    model: &BeamModel,
    aero: &AeroFile,
    freqs_hz: &[f64],
    about: Option<(&Deformed, &std::collections::HashMap<u32, usize>)>,
    shape_at: &dyn Fn(usize, u32) -> Option<[f64; 6]>,
) -> Result<ModalSystem, String> {
    let n = freqs_hz.len();
    if n == 0 {
        return Err("the beam model has no modes".into());
    }
    let omega2: Vec<f64> = freqs_hz
        .iter()
        .map(|f| (2.0 * std::f64::consts::PI * f).powi(2))
        .collect();
    let structure = Structure {
        mass: DMatrix::identity(n, n),
        damping: DMatrix::zeros(n, n),
        stiffness: DMatrix::from_diagonal(&nalgebra::DVector::from_vec(omega2)),
    };
    let positions: std::collections::HashMap<u32, [f64; 3]> = model
        .members
        .iter()
        .flat_map(|m| m.nodes.iter().map(|n| (n.id, n.position)))
        .collect();
    let mut strips = Vec::new();
    for mut ns in node_strips(model, aero)? {
        let mut p = Vector3::from(positions[&ns.node]);
        if let Some((d, slot)) = about {
            let k = *slot
                .get(&ns.node)
                .ok_or_else(|| format!("node {} is not in the deformed state", ns.node))?;
            let r = Matrix3::from_fn(|a, b| d.rotations[k][a][b]);
            ns.axes = r * ns.axes;
            ns.up = ns.axes.column(2).into_owned();
            ns.pitch_axis = ns.axes.column(0).into_owned();
            p += Vector3::from(d.displacements[k]);
        }
        let mut shapes = Vec::with_capacity(n);
        for j in 0..n {
            shapes.push(
                shape_at(j, ns.node).ok_or_else(|| format!("no mode shape at node {}", ns.node))?,
            );
        }
        let motion = Matrix2xX::from_fn(n, |r, j| {
            let sh = &shapes[j];
            if r == 0 {
                ns.up.dot(&Vector3::new(sh[0], sh[1], sh[2]))
            } else {
                ns.pitch_axis.dot(&Vector3::new(sh[3], sh[4], sh[5]))
            }
        });
        if ns.width > 0.0 {
            // The free stream (along -forward) less its part along the span.
            let v = -Vector3::from(aero.body.forward).normalize();
            let e1 = ns.axes.column(0);
            let speed_ratio = (v - e1 * v.dot(&e1)).norm().min(1.0);
            if speed_ratio < 1e-6 {
                return Err(format!(
                    "node {}: its strip's span runs along the free stream (check [body] forward)",
                    ns.node
                ));
            }
            strips.push((
                p,
                Strip {
                    section: ns.section,
                    width: ns.width,
                    motion,
                    speed_ratio,
                },
            ));
        }
    }
    let span = Vector3::from(aero.body.forward)
        .cross(&Vector3::from(aero.body.up))
        .normalize();
    let modes = characters(&strips, freqs_hz, &span);
    Ok(ModalSystem {
        structure,
        strips: strips.into_iter().map(|(_, s)| s).collect(),
        modes,
        shapes: DMatrix::zeros(0, n),
    })
}
