//! The beam model: what the reduction produces and the beam solver reads. JSON, versioned by
//! the file's [`crate::Header`]. Units are the deck's, stated in the provenance.
//!
//! Frames: a node's `frame` holds its local axes as rows in the deck's basic system: e1
//! along the reference axis toward the tip, e2 toward the leading edge, e3 = e1 x e2.
//! Stiffness: the symmetric 4x4 over (extension, torsion, out-of-plane bending, in-plane
//! bending), k11..k44 as the dissertation's Tables 4.4 and 4.8 order them, in the element's
//! local frame (its first node's).

use serde::{Deserialize, Serialize};

use crate::{FormatError, Header};

/// One reference node.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Node {
    pub id: u32,
    /// Position in basic.
    pub position: [f64; 3],
    /// Local axes e1, e2, e3 as rows, in basic.
    pub frame: [[f64; 3]; 3],
    /// Distance along the member's axis from its root.
    pub station: f64,
}

/// One beam element between two nodes of a member.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Element {
    pub nodes: [u32; 2],
    pub length: f64,
    /// k11..k44 (extension, torsion, out-of-plane bending, in-plane bending), symmetric.
    pub stiffness: [[f64; 4]; 4],
    /// |K - K^T| / |K| of the matrix as solved, before it was symmetrised.
    pub asymmetry: f64,
    /// Transverse shear stiffness (GA along e2, GA along e3): a Timoshenko element. Absent,
    /// the element is shear-rigid (Euler-Bernoulli).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear: Option<[f64; 2]>,
    /// Where the section's shear centre lies off the element's axis, along e2 and e3: a
    /// transverse force through the axis twists the section by the torque it makes about
    /// the shear centre (format 0.4). Absent, the shear centre is on the axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_centre: Option<[f64; 2]>,
    /// The whole section, where the reduction measured it so (format 0.5): the symmetric 6x6
    /// stiffness over (extension, twist rate, out-of-plane curvature, in-plane curvature,
    /// shear strain along e2, along e3), in the element's local frame about its axis, its
    /// couplings included. Present, it is the section the solver uses, and `stiffness`,
    /// `shear` and `shear_centre` summarise it for tools that read only those: the 4x4 with
    /// the shear forces zero, the shear stiffness with bending and twist free, the shear
    /// centre from the twist a shear force makes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stiffness_6x6: Option<[[f64; 6]; 6]>,
    /// The element's own flexibility as measured, where no uniform section has it (format
    /// 0.8): end b's motion relative to end a's rigid motion, (u1, u2, u3, phi1, phi2, phi3)
    /// in the element's local frame, under end loads (F1, F2, F3, M1, M2, M3) at b, symmetric
    /// and positive definite. Present, the solver takes the element's stiffness from it, and
    /// the section fields above are the nearest elastic uniform section, for tables, for the
    /// shape the element's own inertia moves with and for tools that read only sections. A
    /// deep or tapered element can measure an elastic flexibility whose uniform section has a
    /// negative shear compliance; this carries the measurement without that section.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flexibility_6x6: Option<[[f64; 6]; 6]>,
    /// The element's own inertia, where the reduction distributed it (format 0.6): the span
    /// between its nodes cut into slices, each lumped at its station and moved with the
    /// element's interpolated motion (a consistent mass). Empty, the element is massless and
    /// the member's mass is lumped at its nodes.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inertia: Vec<ElementSlice>,
}

/// The inertia of one span slice of an element, lumped at a station along it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementSlice {
    /// Distance from the element's first node along its axis, within [0, length].
    pub at: f64,
    pub mass: f64,
    /// Centre of gravity relative to the axis point at `at`, in the element's local frame.
    pub cg_offset: [f64; 3],
    /// Inertia tensor about the CG, in the element's local frame.
    pub inertia: [[f64; 3]; 3],
}

/// The inertia lumped at a node: the mass of its span slice.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedInertia {
    pub node: u32,
    pub mass: f64,
    /// Centre of gravity relative to the node, in the node's local frame.
    pub cg_offset: [f64; 3],
    /// Inertia tensor about the CG, in the node's local frame.
    pub inertia: [[f64; 3]; 3],
}

/// A member: a wing, a winglet, a centre body, with its nodes in order from the root; or a
/// part carried as one body (a control surface on its hinges, a store): one node at its
/// centre of gravity, no element, its inertia there, held by a constraint to its host.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Member {
    pub name: String,
    pub nodes: Vec<Node>,
    pub elements: Vec<Element>,
    pub inertia: Vec<LumpedInertia>,
}

/// How a node is held (the dissertation's Section 3.1). Absolute constraints hold a node to
/// the ground; relative ones tie two collocated nodes, usually of different members, so that
/// they move as one point (joined or braced wings, a suspension), and a rigid link ties two
/// nodes apart. Any number and mix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Constraint {
    /// All six degrees of freedom fixed.
    Clamped { node: u32 },
    /// Translations fixed, rotations free.
    Pinned { node: u32 },
    /// The listed components (1-3 the translations, 4-6 the rotations, basic) fixed and
    /// the others free: an SPC of some components, as a stick deck's root held in
    /// everything but plunge and pitch (format 0.9).
    Held { node: u32, components: Vec<u8> },
    /// `node` and `to` share all six degrees of freedom.
    ClampedRelative { node: u32, to: u32 },
    /// `node` and `to` share their translations and rotate freely of each other.
    PinnedRelative { node: u32, to: u32 },
    /// `node` moves rigidly with `to`, wherever they stand: u_node = u_to + theta_to x
    /// (x_node - x_to), theta_node = theta_to (NASTRAN's RBE2 on all six components, to
    /// first order in the rotations). A fin, a tail or a pylon whose root stands off its
    /// host's axis (format 0.7).
    Rigid { node: u32, to: u32 },
    /// `node` held by a grounded spring: force and moment = -stiffness (u, theta), basic
    /// components, translations then rotations (a built-up root that is not rigid; format
    /// 0.3). With `to`, the spring ties `node` to that node instead of the ground, through a
    /// rigid lever: (u, theta) is then `node`'s motion less `to`'s carried to it, u - u_to -
    /// theta_to x (x_node - x_to), theta - theta_to (an attachment that is not rigid, format
    /// 0.7).
    Spring {
        node: u32,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        to: Option<u32>,
        stiffness: Box<[[f64; 6]; 6]>,
    },
}

impl Constraint {
    /// The node held, the node it is tied to (none for an absolute constraint), and how many
    /// components are tied (none for a spring, which ties nothing and stiffens its node);
    /// which ones, [`Constraint::held`] says.
    pub fn parts(&self) -> (u32, Option<u32>, usize) {
        match *self {
            Constraint::Spring { node, to, .. } => (node, to, 0),
            Constraint::Held {
                node,
                ref components,
            } => (node, None, components.len()),
            Constraint::Clamped { node } => (node, None, 6),
            Constraint::Pinned { node } => (node, None, 3),
            Constraint::ClampedRelative { node, to } => (node, Some(to), 6),
            Constraint::PinnedRelative { node, to } => (node, Some(to), 3),
            Constraint::Rigid { node, to } => (node, Some(to), 6),
        }
    }

    /// Which of the six components (translations, then rotations) are tied.
    pub fn held(&self) -> [bool; 6] {
        match self {
            Constraint::Held { components, .. } => {
                std::array::from_fn(|k| components.contains(&(k as u8 + 1)))
            }
            c => {
                let n = c.parts().2;
                std::array::from_fn(|k| k < n)
            }
        }
    }
}

/// A whole beam model file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamModel {
    pub header: Header,
    pub members: Vec<Member>,
    pub constraints: Vec<Constraint>,
}

impl BeamModel {
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a beam model serialises")
    }

    /// Reads a beam model, refusing other formats, newer major versions and any key it does
    /// not know (a misspelt `shaer` would otherwise leave every element shear-rigid, and a
    /// newer minor version's field would be dropped unseen). Errors carry serde's line and
    /// column in the file.
    pub fn from_json(text: &str) -> Result<BeamModel, FormatError> {
        // A byte-order mark (some Windows editors write one) is not JSON.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let v: serde_json::Value = serde_json::from_str(text).map_err(FormatError::Json)?;
        let header = v
            .get("header")
            .ok_or_else(|| FormatError::NotABeamModel("(no header)".into()))?;
        let h = Header::from_json(&header.to_string())?;
        serde_json::from_str(text).map_err(|e| {
            let unknown = ["unknown field", "unknown variant"];
            if h.version.1 > crate::FORMAT_VERSION.1
                && unknown.iter().any(|u| e.to_string().contains(u))
            {
                FormatError::TooNew {
                    found: h.version,
                    supported: crate::FORMAT_VERSION,
                }
            } else {
                FormatError::Invalid(e)
            }
        })
    }

    /// The node with this id, in whichever member it stands.
    pub fn node(&self, id: u32) -> Option<&Node> {
        self.members
            .iter()
            .flat_map(|m| &m.nodes)
            .find(|n| n.id == id)
    }

    /// The total mass of every member.
    pub fn total_mass(&self) -> f64 {
        let lumped: f64 = self
            .members
            .iter()
            .flat_map(|m| &m.inertia)
            .map(|i| i.mass)
            .sum();
        let distributed: f64 = self
            .members
            .iter()
            .flat_map(|m| &m.elements)
            .flat_map(|e| &e.inertia)
            .map(|i| i.mass)
            .sum();
        lumped + distributed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Provenance;

    #[test]
    fn a_model_round_trips_and_old_readers_refuse_new_majors() {
        let m = BeamModel {
            header: Header::new(Provenance {
                deck: "box.bdf".into(),
                recipe: Some("fem2beam.toml".into()),
                fem2beam_version: "0.1.0".into(),
                units: "N, mm, t".into(),
            }),
            members: vec![Member {
                name: "wing".into(),
                nodes: vec![Node {
                    id: 1,
                    position: [0.0; 3],
                    frame: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
                    station: 0.0,
                }],
                elements: vec![Element {
                    nodes: [1, 2],
                    length: 1.0,
                    stiffness: [
                        [1.0, 0.0, 0.0, 0.0],
                        [0.0, 2.0, 0.0, 0.0],
                        [0.0, 0.0, 3.0, 0.0],
                        [0.0, 0.0, 0.0, 4.0],
                    ],
                    asymmetry: 0.0,
                    shear: Some([5.0, 6.0]),
                    shear_centre: Some([0.1, -0.2]),
                    stiffness_6x6: None,
                    flexibility_6x6: None,
                    inertia: vec![ElementSlice {
                        at: 0.25,
                        mass: 0.5,
                        cg_offset: [0.0, 0.2, 0.0],
                        inertia: [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]],
                    }],
                }],
                inertia: vec![LumpedInertia {
                    node: 1,
                    mass: 2.5,
                    cg_offset: [0.0, 0.1, 0.0],
                    inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
                }],
            }],
            constraints: vec![
                Constraint::Clamped { node: 1 },
                Constraint::PinnedRelative { node: 1, to: 2 },
                Constraint::Rigid { node: 3, to: 1 },
            ],
        };
        let text = m.to_json();
        assert!(text.contains("\"pinned_relative\""));
        assert!(text.contains("\"rigid\""));
        assert_eq!(BeamModel::from_json(&text).unwrap(), m);
        // Lumped and element inertia alike.
        assert_eq!(m.total_mass(), 3.0);
        // A file of an older minor version (no element inertia) still reads.
        let mut old: serde_json::Value = serde_json::from_str(&text).unwrap();
        old["header"]["version"] = serde_json::json!([0, 5]);
        old["members"][0]["elements"][0]
            .as_object_mut()
            .unwrap()
            .remove("inertia");
        let read = BeamModel::from_json(&old.to_string()).unwrap();
        assert!(read.members[0].elements[0].inertia.is_empty());
        // A newer minor version's constraint kind is named as too new, not as a typo.
        let mut minor: serde_json::Value = serde_json::from_str(&text).unwrap();
        minor["header"]["version"][1] = serde_json::json!(crate::FORMAT_VERSION.1 + 1);
        minor["constraints"][0] = serde_json::json!({"gimbal": {"node": 1}});
        assert!(matches!(
            BeamModel::from_json(&minor.to_string()),
            Err(FormatError::TooNew { .. })
        ));
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["header"]["version"][0] = serde_json::json!(crate::FORMAT_VERSION.0 + 1);
        let newer = v.to_string();
        assert!(matches!(
            BeamModel::from_json(&newer),
            Err(FormatError::TooNew { .. })
        ));
    }
}
