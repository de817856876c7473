//! The aero recipe (issue 6; the dissertation's Section 2.5): how `fem2beam aero` turns
//! airfoil polars, a vortex lattice and whole-aircraft reference data into the coefficients
//! at a beam model's nodes. It extends the aero file's surfaces with airfoil stations:
//!
//! ```toml
//! model = "reduced/beam_30.json"    # the beam model (paths are relative to the recipe)
//! alpha = [-4, -2, 0, 2, 4, 6]      # body angles of attack, degrees
//! design_alpha = 2.0                # where cd0 and cm0 are taken (default 0)
//! fit = [-4.0, 6.0]                 # angles the lift line is fitted over (default all)
//! lift = "vlm"                      # the lift distribution: "vlm" (scaled to the reference,
//!                                   #   eqs. 2.9-2.11, where there is one) or "polar" (2-D,
//!                                   #   the XFOIL route of Section 2.5.1)
//! symmetric = true                  # the model is half the aircraft: totals are doubled
//!
//! [[surface]]                       # as in the aero file: member, chord, axis, twist
//! member = "wing"
//! chord = [[0.0, 1000.0], [3000.0, 500.0]]
//! axis = 0.40
//! reynolds = 1.0e6                  # optional: which Re of the polars (number or table)
//! span_panels = 4                   # lattice strips per beam element (default [vlm]'s)
//! [[surface.airfoil]]               # airfoil stations; coefficients linear between them
//! at = 0.0
//! polar = ["polars/root_re1e6.txt"] # one file per Reynolds number
//! camber = "naca2412"               # the lattice's mean line: NACA 4-digit or a .dat file
//!
//! [vlm]
//! chord_panels = 8
//! chord_spacing = "cosine"          # "uniform", "cosine", "sine", "-sine" or AVL's Cspace
//! span_panels = 4
//!
//! [[region]]                        # correction regions (eqs. 2.5-2.8), per member, in
//! name = "wing"                     #   order of station; a member named by none is one
//! member = "wing"                   #   region
//! from = 0.0
//! to = 3000.0
//!
//! [reference]                       # whole-aircraft data
//! area = 2.25e6                     # S, c and the moment point (basic) of the table
//! chord = 750.0
//! point = [400.0, 0.0, 0.0]
//! table = [[-4.0, -0.30, 0.012, 0.05], [0.0, 0.0, 0.009, 0.0]]  # alpha, CL, CD, CM
//! # or file = "reference.csv" with the columns alpha, CL, CD, CM
//! ```
//!
//! `[[control]]` and `[body]` are the aero file's, passed through to the aero file written.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::aero_file::{Body, Control, Spanwise};
use super::airfoil::{naca4_mean_line, read_dat, CamberLine};
use super::polar::{read_polar, PolarSet};
use super::vlm::Spacing;

fn zero() -> Spanwise {
    Spanwise::Constant(0.0)
}

/// Where the lift distribution comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LiftSource {
    Vlm,
    Polar,
}

fn vlm() -> LiftSource {
    LiftSource::Vlm
}

/// An airfoil station along a member.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AirfoilStation {
    pub at: f64,
    pub polar: Vec<String>,
    #[serde(default)]
    pub camber: Option<String>,
}

/// A lifting member and its airfoils.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecipeSurface {
    pub member: String,
    pub chord: Spanwise,
    pub axis: Spanwise,
    #[serde(default = "zero")]
    pub twist: Spanwise,
    #[serde(default)]
    pub reynolds: Option<Spanwise>,
    #[serde(default)]
    pub span_panels: Option<usize>,
    pub airfoil: Vec<AirfoilStation>,
}

/// The lattice's panelling; a field left out takes [`Default`]'s value.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VlmSettings {
    pub chord_panels: usize,
    pub chord_spacing: String,
    pub span_panels: usize,
}

impl Default for VlmSettings {
    fn default() -> Self {
        VlmSettings {
            chord_panels: 8,
            chord_spacing: "cosine".into(),
            span_panels: 4,
        }
    }
}

impl VlmSettings {
    /// The chordwise spacing: a name, or AVL's Cspace as a number in [-3, 3].
    pub fn spacing(&self) -> Result<Spacing, String> {
        match self.chord_spacing.trim() {
            "uniform" => Ok(Spacing::Uniform),
            "cosine" => Ok(Spacing::Cosine),
            "sine" => Ok(Spacing::Sine),
            "-sine" => Ok(Spacing::NegativeSine),
            s => match s.parse::<f64>() {
                Ok(p) => Spacing::from_avl(p).map_err(|e| format!("[vlm] chord_spacing {e}")),
                Err(_) => Err(format!(
                    "[vlm] chord_spacing '{s}': uniform, cosine, sine (finer at the leading edge), -sine (at the trailing edge), or AVL's Cspace from -3 to 3"
                )),
            },
        }
    }
}

/// A correction region: the nodes of a member between two stations.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Region {
    pub name: String,
    pub member: String,
    pub from: f64,
    pub to: f64,
}

/// Whole-aircraft coefficients against the angle of attack.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceData {
    pub area: f64,
    pub chord: f64,
    pub point: [f64; 3],
    #[serde(default)]
    pub table: Option<Vec<[f64; 4]>>,
    #[serde(default)]
    pub file: Option<String>,
}

/// The recipe as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroRecipe {
    pub model: String,
    pub alpha: Vec<f64>,
    #[serde(default)]
    pub design_alpha: f64,
    #[serde(default)]
    pub fit: Option<[f64; 2]>,
    #[serde(default = "vlm")]
    pub lift: LiftSource,
    #[serde(default)]
    pub symmetric: bool,
    pub surface: Vec<RecipeSurface>,
    #[serde(default)]
    pub control: Vec<Control>,
    #[serde(default)]
    pub body: Body,
    #[serde(default)]
    pub vlm: VlmSettings,
    #[serde(default)]
    pub region: Vec<Region>,
    #[serde(default)]
    pub reference: Option<ReferenceData>,
}

/// An airfoil station read: its polars and mean line.
pub struct LoadedStation {
    pub at: f64,
    pub polars: PolarSet,
    /// Where the polars came from, for messages.
    pub source: String,
    pub camber: Option<CamberLine>,
}

/// A recipe with its files read.
pub struct Loaded {
    pub recipe: AeroRecipe,
    pub model_path: PathBuf,
    /// Per surface, its stations in order of `at`.
    pub stations: Vec<Vec<LoadedStation>>,
    /// The reference table's rows (alpha, CL, CD, CM), in increasing alpha.
    pub reference: Option<Vec<[f64; 4]>>,
}

/// Reads a recipe and the polars, mean lines and reference table it names. Errors name
/// the file (and its line, where the reader knows it).
pub fn load(path: &Path) -> Result<Loaded, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let origin = path.display().to_string();
    let recipe: AeroRecipe = toml::from_str(&text).map_err(|e| format!("{origin}: {e}"))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    check(&recipe).map_err(|e| format!("{origin}: {e}"))?;
    let mut stations = Vec::new();
    for s in &recipe.surface {
        let mut loaded = Vec::new();
        for a in &s.airfoil {
            let mut polars = Vec::new();
            for p in &a.polar {
                polars.push(read_polar(&dir.join(p)).map_err(|e| {
                    format!("{origin}: surface {} station {}: {e}", s.member, a.at)
                })?);
            }
            let polars = PolarSet::new(polars)
                .map_err(|e| format!("{origin}: surface {} station {}: {e}", s.member, a.at))?;
            let camber = match &a.camber {
                None => None,
                Some(c) => Some(mean_line(dir, c).map_err(|e| {
                    format!("{origin}: surface {} station {}: {e}", s.member, a.at)
                })?),
            };
            loaded.push(LoadedStation {
                at: a.at,
                polars,
                source: a.polar.join(", "),
                camber,
            });
        }
        stations.push(loaded);
    }
    let reference = match &recipe.reference {
        None => None,
        Some(r) => Some(reference_rows(dir, r).map_err(|e| format!("{origin}: [reference]: {e}"))?),
    };
    Ok(Loaded {
        model_path: dir.join(&recipe.model),
        recipe,
        stations,
        reference,
    })
}

/// A mean line from a NACA 4-digit designation (`naca2412` or `2412`) or a .dat file.
fn mean_line(dir: &Path, name: &str) -> Result<CamberLine, String> {
    let digits = name
        .strip_prefix("naca")
        .or_else(|| name.strip_prefix("NACA"))
        .unwrap_or(name)
        .trim();
    if digits.len() == 4 && digits.chars().all(|c| c.is_ascii_digit()) {
        return naca4_mean_line(digits, 200);
    }
    let (airfoil, _) = read_dat(&dir.join(name))?.normalised();
    Ok(airfoil.camber_line(200))
}

/// The reference rows, from the table or the file, checked.
fn reference_rows(dir: &Path, r: &ReferenceData) -> Result<Vec<[f64; 4]>, String> {
    if !(r.area > 0.0 && r.chord > 0.0) {
        return Err("[reference] area and chord must be positive".into());
    }
    let rows = match (&r.table, &r.file) {
        (Some(t), None) => t.clone(),
        (None, Some(f)) => {
            let p = read_polar(&dir.join(f))?;
            (0..p.alpha_deg.len())
                .map(|k| [p.alpha_deg[k], p.cl[k], p.cd[k], p.cm[k]])
                .collect()
        }
        _ => return Err("[reference] needs exactly one of table and file".into()),
    };
    if rows.len() < 2 || rows.iter().flatten().any(|v| !v.is_finite()) {
        return Err("[reference] needs two rows or more of finite numbers".into());
    }
    if rows.windows(2).any(|w| w[1][0] <= w[0][0]) {
        return Err("[reference] the angles of attack must increase".into());
    }
    Ok(rows)
}

/// What the recipe must say before anything is read.
fn check(r: &AeroRecipe) -> Result<(), String> {
    if r.alpha.is_empty() || r.alpha.iter().any(|a| !a.is_finite()) {
        return Err("alpha: give one angle or more".into());
    }
    if r.alpha.windows(2).any(|w| w[1] <= w[0]) {
        return Err("alpha: the angles must increase".into());
    }
    let (lo, hi) = (r.alpha[0], r.alpha[r.alpha.len() - 1]);
    if !(lo..=hi).contains(&r.design_alpha) {
        return Err(format!(
            "design_alpha {} lies outside the angles {lo} to {hi}",
            r.design_alpha
        ));
    }
    if r.surface.is_empty() {
        return Err("no [[surface]]".into());
    }
    for s in &r.surface {
        for (what, v) in [("chord", &s.chord), ("axis", &s.axis), ("twist", &s.twist)] {
            v.check(what, &s.member)?;
        }
        if let Some(re) = &s.reynolds {
            re.check("reynolds", &s.member)?;
        }
        if s.airfoil.is_empty() {
            return Err(format!("surface {}: no [[surface.airfoil]]", s.member));
        }
        if s.airfoil.windows(2).any(|w| w[1].at <= w[0].at) {
            return Err(format!(
                "surface {}: the airfoil stations must increase",
                s.member
            ));
        }
        if let Some(a) = s.airfoil.iter().find(|a| a.polar.is_empty()) {
            return Err(format!(
                "surface {}: station {} names no polar",
                s.member, a.at
            ));
        }
        if s.span_panels == Some(0) {
            return Err(format!(
                "surface {}: span_panels must be positive",
                s.member
            ));
        }
    }
    if r.vlm.chord_panels == 0 || r.vlm.span_panels == 0 {
        return Err("[vlm] panel counts must be positive".into());
    }
    r.vlm.spacing()?;
    for g in &r.region {
        if !r.surface.iter().any(|s| s.member == g.member) {
            return Err(format!(
                "region {}: no surface on member {}",
                g.name, g.member
            ));
        }
        if g.to <= g.from {
            return Err(format!("region {}: needs from < to", g.name));
        }
    }
    Ok(())
}
