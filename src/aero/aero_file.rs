//! The aero file: what the strips of each lifting member of a beam model carry (the
//! dissertation's strip theory, eq. 2.4), read by `flutter` and `trim` and written by
//! `fem2beam aero` (`aero::fitted_file`):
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

use std::path::Path;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// A spanwise quantity: one value, or [station, value] pairs interpolated linearly (held
/// constant beyond the ends).
#[derive(Clone, Debug, Deserialize, Serialize)]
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
#[derive(Clone, Debug, Deserialize, Serialize)]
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
#[derive(Clone, Debug, Deserialize, Serialize)]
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
#[derive(Clone, Debug, Deserialize, Serialize)]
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
#[derive(Clone, Debug, Deserialize, Serialize)]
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
