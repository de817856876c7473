//! Uniform beam models built directly in the beam-model format, for checks against
//! closed-form beam theory.

use fem2beam_converters::beam_model::{
    BeamModel, Constraint, Element, ElementSlice, LumpedInertia, Member, Node,
};
use fem2beam_converters::{Header, Provenance};
use nalgebra::Vector3;

/// A uniform section and its distributed inertia.
#[derive(Clone, Copy)]
pub struct Uniform {
    /// EA, GJ, EI out of plane (about e2), EI in plane (about e3).
    pub k: [f64; 4],
    /// Mass per unit length.
    pub mass: f64,
    /// Polar mass moment of inertia per unit length about the section's CG.
    pub polar: f64,
    /// The CG's offset from the axis along e2 and e3.
    pub cg: [f64; 2],
}

impl Uniform {
    pub fn stiffness(k: [f64; 4]) -> Uniform {
        Uniform {
            k,
            mass: 0.0,
            polar: 0.0,
            cg: [0.0; 2],
        }
    }
}

/// The local frame of a member along `e1`: e2 = Z x e1 (toward the leading edge of a wing
/// along +X), or X for a vertical member; e3 = e1 x e2.
pub fn frame_along(e1: Vector3<f64>) -> [[f64; 3]; 3] {
    let e1 = e1.normalize();
    let z = Vector3::z();
    let e2 = if z.cross(&e1).norm() < 1e-9 {
        Vector3::x()
    } else {
        z.cross(&e1).normalize()
    };
    let e3 = e1.cross(&e2);
    [e1.into(), e2.into(), e3.into()]
}

/// A straight uniform member from `start` to `end` in `elements` equal elements, node ids
/// from `first_id`; masses lumped at the nodes (half an element at each end).
pub fn uniform_member(
    name: &str,
    first_id: u32,
    start: [f64; 3],
    end: [f64; 3],
    elements: usize,
    s: Uniform,
) -> Member {
    let (a, b) = (Vector3::from(start), Vector3::from(end));
    let l = (b - a).norm();
    let h = l / elements as f64;
    let frame = frame_along(b - a);
    let nodes: Vec<Node> = (0..=elements)
        .map(|k| Node {
            id: first_id + k as u32,
            position: (a + (b - a) * (k as f64 / elements as f64)).into(),
            frame,
            station: k as f64 * h,
        })
        .collect();
    let k4 = std::array::from_fn(|i| std::array::from_fn(|j| if i == j { s.k[i] } else { 0.0 }));
    let elements_out = (0..elements)
        .map(|k| Element {
            nodes: [first_id + k as u32, first_id + k as u32 + 1],
            length: h,
            stiffness: k4,
            asymmetry: 0.0,
            shear: None,
            shear_centre: None,
            stiffness_6x6: None,
            flexibility_6x6: None,
            inertia: Vec::new(),
        })
        .collect();
    let inertia = if s.mass > 0.0 || s.polar > 0.0 {
        (0..=elements)
            .map(|k| {
                let w = if k == 0 || k == elements { 0.5 * h } else { h };
                LumpedInertia {
                    node: first_id + k as u32,
                    mass: s.mass * w,
                    cg_offset: [0.0, s.cg[0], s.cg[1]],
                    inertia: [[s.polar * w, 0.0, 0.0], [0.0; 3], [0.0; 3]],
                }
            })
            .collect()
    } else {
        Vec::new()
    };
    Member {
        name: name.into(),
        nodes,
        elements: elements_out,
        inertia,
    }
}

/// The member with its inertia distributed over its elements instead of lumped at its nodes:
/// `slices` equal slices per element of the uniform section `s`, each with the rotary
/// inertia of its own length about e2 and e3 (a uniform rod's, m w^2 / 12).
#[allow(dead_code)] // not every test binary distributes its masses
pub fn distributed(mut member: Member, s: Uniform, slices: usize) -> Member {
    member.inertia.clear();
    for e in &mut member.elements {
        let w = e.length / slices as f64;
        let m = s.mass * w;
        e.inertia = (0..slices)
            .map(|k| ElementSlice {
                at: (k as f64 + 0.5) * w,
                mass: m,
                cg_offset: [0.0, s.cg[0], s.cg[1]],
                inertia: [
                    [s.polar * w, 0.0, 0.0],
                    [0.0, m * w * w / 12.0, 0.0],
                    [0.0, 0.0, m * w * w / 12.0],
                ],
            })
            .collect();
    }
    member
}

/// A beam model of the given members and constraints.
pub fn model(members: Vec<Member>, constraints: Vec<Constraint>) -> BeamModel {
    BeamModel {
        header: Header::new(Provenance {
            deck: "(built in the test)".into(),
            recipe: None,
            fem2beam_version: "test".into(),
            units: "N, m, kg, s".into(),
        }),
        members,
        constraints,
    }
}
