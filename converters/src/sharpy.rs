//! SHARPy's case inputs (its documentation, "The SHARPy Case files": the FEM file
//! `CASE.fem.h5` and the aerodynamics file `CASE.aero.h5`), held as the datasets those files
//! hold, under SHARPy's own names and shapes, and written as one JSON file. No pure-Rust
//! HDF5 writer is well kept, so the HDF5 files are made from the JSON by [`H5_SCRIPT`], a
//! short Python script that needs numpy and h5py (as SHARPy itself does).
//!
//! SHARPy's conventions, as its case-file documentation states them:
//! - elements of three nodes, connectivities ordered (first, last, middle);
//! - `stiffness_db` over (EA, GAy, GAz, GJ, EIy, EIz), i.e. force and moment against strain
//!   and curvature (gamma1, gamma2, gamma3, kappa1, kappa2, kappa3), in the material frame B:
//!   x along the element from its first node, y in the plane of x and `for_delta`;
//! - `mass_db` per unit length, [m I, -m skew(xi); m skew(xi), J] with xi the centre of
//!   gravity off the beam axis in B and J about the axis;
//! - lumped masses with their position off the node in B and their inertia about their own
//!   centre of gravity (SHARPy adds m skew(r)^T skew(r) itself);
//! - `boundary_conditions` 1 at the clamped (reference) node, -1 at a free end, 0 elsewhere.

use serde::{Deserialize, Serialize};

/// The script that writes `CASE.fem.h5` and `CASE.aero.h5` from the JSON.
pub const H5_SCRIPT: &str = include_str!("sharpy_h5.py");

/// The JSON's format name.
pub const FORMAT: &str = "fem2beam-sharpy-case";

/// The FEM file's datasets.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SharpyFem {
    pub num_node_elem: usize,
    pub num_elem: usize,
    pub num_node: usize,
    /// [num_node, 3], in the body frame A (the beam model's basic).
    pub coordinates: Vec<[f64; 3]>,
    /// [num_elem, 3]: (first, last, middle) node indices.
    pub connectivities: Vec<[usize; 3]>,
    pub stiffness_db: Vec<[[f64; 6]; 6]>,
    pub elem_stiffness: Vec<usize>,
    pub mass_db: Vec<[[f64; 6]; 6]>,
    pub elem_mass: Vec<usize>,
    /// [num_elem, 3, 3]: each element node's delta vector, in A.
    pub frame_of_reference_delta: Vec<[[f64; 3]; 3]>,
    pub structural_twist: Vec<[f64; 3]>,
    pub boundary_conditions: Vec<i32>,
    pub beam_number: Vec<usize>,
    /// [num_node, 6] (SHARPy reads one row per node).
    pub app_forces: Vec<[f64; 6]>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lumped_mass: Vec<f64>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lumped_mass_nodes: Vec<usize>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lumped_mass_inertia: Vec<[[f64; 3]; 3]>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lumped_mass_position: Vec<[f64; 3]>,
}

/// The aerodynamics file's datasets (element-node arrays are [num_elem, 3], in the
/// connectivities' order).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SharpyAero {
    /// The `airfoils` group: camber lines (x/c, y/c), named by their index.
    pub airfoils: Vec<Vec<[f64; 2]>>,
    pub chord: Vec<[f64; 3]>,
    /// Radians, a rotation about the material x axis.
    pub twist: Vec<[f64; 3]>,
    pub sweep: Vec<[f64; 3]>,
    pub airfoil_distribution: Vec<[usize; 3]>,
    /// Per element, -1 where the element lifts on no surface.
    pub surface_distribution: Vec<i64>,
    pub surface_m: Vec<usize>,
    pub m_distribution: String,
    pub aero_node: Vec<bool>,
    /// The beam's place along the chord from the leading edge, as a fraction of it.
    pub elastic_axis: Vec<[f64; 3]>,
    pub control_surface: Vec<[i64; 3]>,
    pub control_surface_type: Vec<i64>,
    pub control_surface_chord: Vec<i64>,
    pub control_surface_hinge_coord: Vec<f64>,
}

/// One beam-model member as the case holds it: its name and, for each of its nodes in
/// order, the SHARPy node index and the beam model's node id.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseMember {
    pub name: String,
    pub nodes: Vec<(usize, u32)>,
}

/// What fem2beam needs to read the case back as a beam model, beside SHARPy's datasets.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseOrigin {
    pub deck: String,
    pub units: String,
    /// The beam model's members, by `beam_number`.
    pub members: Vec<CaseMember>,
    /// Whether the node with boundary condition 1 is clamped (else it is only SHARPy's
    /// reference node of a free model).
    pub clamped: bool,
}

/// A whole case: the FEM file, the aerodynamics file where an aero file was given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SharpyCase {
    pub format: String,
    /// The case name: the HDF5 files are CASE.fem.h5 and CASE.aero.h5.
    pub case: String,
    pub fem2beam: CaseOrigin,
    pub fem: SharpyFem,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aero: Option<SharpyAero>,
}

/// Why a case file could not be read.
#[derive(Debug)]
pub enum CaseError {
    Json(serde_json::Error),
    /// The JSON is not a fem2beam SHARPy case, or its arrays disagree with its counts.
    Invalid(String),
}

impl std::fmt::Display for CaseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CaseError::Json(e) => write!(f, "not a SHARPy case file: {e}"),
            CaseError::Invalid(s) => write!(f, "not a valid SHARPy case: {s}"),
        }
    }
}

impl std::error::Error for CaseError {}

impl SharpyFem {
    /// Every mass and inertia times `w` (a model in weight units, PARAM WTMASS).
    pub fn scale_mass(&mut self, w: f64) {
        for m in self.mass_db.iter_mut().flatten().flatten() {
            *m *= w;
        }
        self.lumped_mass.iter_mut().for_each(|m| *m *= w);
        for j in self.lumped_mass_inertia.iter_mut().flatten().flatten() {
            *j *= w;
        }
    }
}

impl SharpyCase {
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a SHARPy case serialises")
    }

    /// Reads a case and checks its arrays against its counts and each other.
    pub fn from_json(text: &str) -> Result<SharpyCase, CaseError> {
        let case: SharpyCase = serde_json::from_str(text).map_err(CaseError::Json)?;
        if case.format != FORMAT {
            return Err(CaseError::Invalid(format!(
                "format is '{}', not '{FORMAT}'",
                case.format
            )));
        }
        case.check().map_err(CaseError::Invalid)?;
        Ok(case)
    }

    /// Every array's length against the counts, every index in range.
    pub fn check(&self) -> Result<(), String> {
        let f = &self.fem;
        let (ne, nn) = (f.num_elem, f.num_node);
        if f.num_node_elem != 3 {
            return Err(format!(
                "num_node_elem is {}; fem2beam writes three-node elements",
                f.num_node_elem
            ));
        }
        let per_elem = [
            ("connectivities", f.connectivities.len()),
            ("elem_stiffness", f.elem_stiffness.len()),
            ("elem_mass", f.elem_mass.len()),
            ("frame_of_reference_delta", f.frame_of_reference_delta.len()),
            ("structural_twist", f.structural_twist.len()),
            ("beam_number", f.beam_number.len()),
        ];
        let per_node = [
            ("coordinates", f.coordinates.len()),
            ("boundary_conditions", f.boundary_conditions.len()),
            ("app_forces", f.app_forces.len()),
        ];
        for (name, n, want) in per_elem
            .iter()
            .map(|&(a, b)| (a, b, ne))
            .chain(per_node.iter().map(|&(a, b)| (a, b, nn)))
        {
            if n != want {
                return Err(format!("{name} has {n} rows, not {want}"));
            }
        }
        if f.connectivities.iter().flatten().any(|&i| i >= nn) {
            return Err("a connectivity names a node beyond num_node".into());
        }
        if f.elem_stiffness.iter().any(|&i| i >= f.stiffness_db.len())
            || f.elem_mass.iter().any(|&i| i >= f.mass_db.len())
        {
            return Err("an element names a stiffness or mass beyond its database".into());
        }
        let nl = f.lumped_mass.len();
        if f.lumped_mass_nodes.len() != nl
            || f.lumped_mass_inertia.len() != nl
            || f.lumped_mass_position.len() != nl
            || f.lumped_mass_nodes.iter().any(|&i| i >= nn)
        {
            return Err("the lumped masses' arrays disagree or name a node beyond num_node".into());
        }
        if self.fem2beam.members.len() != f.beam_number.iter().max().map_or(0, |b| b + 1) {
            return Err("the members listed are not the beams numbered".into());
        }
        if self
            .fem2beam
            .members
            .iter()
            .flat_map(|m| &m.nodes)
            .any(|&(i, _)| i >= nn)
        {
            return Err("a member lists a node beyond num_node".into());
        }
        if let Some(a) = &self.aero {
            for (name, n) in [
                ("chord", a.chord.len()),
                ("twist", a.twist.len()),
                ("sweep", a.sweep.len()),
                ("airfoil_distribution", a.airfoil_distribution.len()),
                ("surface_distribution", a.surface_distribution.len()),
                ("elastic_axis", a.elastic_axis.len()),
                ("control_surface", a.control_surface.len()),
            ] {
                if n != ne {
                    return Err(format!("aero {name} has {n} rows, not {ne}"));
                }
            }
            if a.aero_node.len() != nn {
                return Err(format!(
                    "aero_node has {} rows, not {nn}",
                    a.aero_node.len()
                ));
            }
            if a.airfoil_distribution
                .iter()
                .flatten()
                .any(|&i| i >= a.airfoils.len())
            {
                return Err("an airfoil index is beyond the airfoils".into());
            }
            if a.surface_distribution
                .iter()
                .any(|&s| s < -1 || s >= a.surface_m.len() as i64)
            {
                return Err("a surface index is beyond surface_m".into());
            }
        }
        Ok(())
    }
}
