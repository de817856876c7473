//! Uniform cantilever wings as beam models (the Goland wing among them), for
//! tests/flutter.rs, tests/trim.rs, tests/cli.rs and benches/flutter.rs.

use fem2beam::aero::aero_file::AeroFile;
use fem2beam_converters::beam_model::{Constraint, Element, LumpedInertia, Member, Node};
use fem2beam_converters::{BeamModel, Header, Provenance};

/// The Goland wing (Goland, J. Appl. Mech. 12, 1945; the data as issue 7 states them):
/// semispan 6.096 m, chord 1.8288 m, elastic axis at 33% and CG at 43%
/// of chord, 35.71 kg/m, 8.64 kg m about the elastic axis, EI 9.77e6 N m^2, GJ 0.988e6 N m^2.
#[allow(dead_code)]
pub fn goland(elements: usize) -> BeamModel {
    uniform_wing(elements, 6.096, 35.71, 8.64, 0.1 * 1.8288, 9.77e6, 0.988e6)
}

/// A uniform wing along x (the dissertation's axes: e2 = y toward the leading edge, e3 =
/// z up), clamped at x = 0: `m` per length, `i_ea` per length about the reference axis,
/// the CG `d` aft of it, bending stiffness `ei`, torsion `gj`; extension and in-plane
/// bending stiff.
#[allow(dead_code)]
pub fn uniform_wing(
    elements: usize,
    span: f64,
    m: f64,
    i_ea: f64,
    d: f64,
    ei: f64,
    gj: f64,
) -> BeamModel {
    let i_cg = i_ea - m * d * d;
    let dx = span / elements as f64;
    let eye = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let nodes: Vec<Node> = (0..=elements)
        .map(|i| Node {
            id: i as u32 + 1,
            position: [i as f64 * dx, 0.0, 0.0],
            frame: eye,
            station: i as f64 * dx,
        })
        .collect();
    let elems = (0..elements)
        .map(|i| Element {
            nodes: [i as u32 + 1, i as u32 + 2],
            length: dx,
            stiffness: [
                [1e3 * ei.max(gj), 0.0, 0.0, 0.0],
                [0.0, gj, 0.0, 0.0],
                [0.0, 0.0, ei, 0.0],
                [0.0, 0.0, 0.0, 1e2 * ei.max(gj)],
            ],
            asymmetry: 0.0,
            shear: None,
            shear_centre: None,
            stiffness_6x6: None,
            flexibility_6x6: None,
            inertia: Vec::new(),
        })
        .collect();
    let inertia = (0..=elements)
        .map(|i| {
            let l = if i == 0 || i == elements {
                0.5 * dx
            } else {
                dx
            };
            LumpedInertia {
                node: i as u32 + 1,
                mass: m * l,
                // The CG 10% of chord aft (-e2) of the elastic axis.
                cg_offset: [0.0, -d, 0.0],
                inertia: [
                    [i_cg * l, 0.0, 0.0],
                    [0.0, m * l.powi(3) / 12.0, 0.0],
                    [0.0, 0.0, i_cg * l + m * l.powi(3) / 12.0],
                ],
            }
        })
        .collect();
    BeamModel {
        header: Header::new(Provenance {
            deck: "Goland wing".into(),
            recipe: None,
            fem2beam_version: "test".into(),
            units: "N, m, kg, s".into(),
        }),
        members: vec![Member {
            name: "wing".into(),
            nodes,
            elements: elems,
            inertia,
        }],
        constraints: vec![Constraint::Clamped { node: 1 }],
    }
}

/// The Goland wing's strips: chord 1.8288 m, elastic axis at 33% of chord.
pub const GOLAND_AERO: &str = "[[surface]]\nmember = \"wing\"\nchord = 1.8288\naxis = 0.33\n";

#[allow(dead_code)]
pub fn goland_aero() -> AeroFile {
    AeroFile::parse(GOLAND_AERO, "goland.toml").unwrap()
}

/// The Goland wing mirrored into a whole wing: right and left members sharing the root node
/// 1, the left one's nodes 1001.. running to its tip along -x (its e3 = e1 x e2 points
/// down), and a centre body of `body_mass` with inertia `body_inertia` (each axis) at the
/// root. No constraints: a free-flying model.
#[allow(dead_code)]
pub fn goland_full_span(elements: usize, body_mass: f64, body_inertia: f64) -> BeamModel {
    full_span(goland(elements), body_mass, body_inertia)
}

/// A half wing along +x (one member, root node 1) mirrored into a whole one, as
/// [`goland_full_span`] does.
#[allow(dead_code)]
pub fn full_span(half: BeamModel, body_mass: f64, body_inertia: f64) -> BeamModel {
    let mut model = half;
    model.constraints.clear();
    let right = model.members[0].clone();
    let mut left = right.clone();
    left.name = "left".into();
    let id = |i: u32| if i == 1 { 1 } else { 999 + i };
    let frame = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    for n in &mut left.nodes {
        n.id = id(n.id);
        n.position[0] = -n.position[0];
        n.frame = frame;
    }
    for e in &mut left.elements {
        e.nodes = [id(e.nodes[0]), id(e.nodes[1])];
    }
    for i in &mut left.inertia {
        i.node = id(i.node);
    }
    // The root slice is shared: each half lumps half of it, and the body sits there.
    let root = model.members[0]
        .inertia
        .iter_mut()
        .find(|i| i.node == 1)
        .unwrap();
    root.mass += body_mass;
    for k in 0..3 {
        root.inertia[k][k] += body_inertia;
    }
    // The body's mass at the root node, not at the slice's CG: move the slice's offset so
    // that mass times offset is unchanged.
    let slice = right.inertia.iter().find(|i| i.node == 1).unwrap().mass;
    root.cg_offset = [0.0, root.cg_offset[1] * slice / root.mass, 0.0];
    model.members[0].name = "right".into();
    model.members.push(left);
    model
}
