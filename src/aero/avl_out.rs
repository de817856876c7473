//! A beam model's lifting members as an AVL geometry file (AVL's avl_doc.txt: the header,
//! then SURFACE blocks of SECTIONs), the lattice fem2beam solves for it: each member's
//! sections cut streamwise through its nodes, in AVL's axes (x aft, y along pitch, z up),
//! with their incidence and the panels between them. Flat sections: the aero file's lift
//! slope, zero-lift angle and moment are the strips', which AVL's thin surfaces do not take.
//! Every surface is COMPONENT 1, as one lifting system, so that AVL applies no vortex core
//! between a wing and its winglet (fem2beam's lattice has none).

use std::fmt::Write as _;

use super::aero_file::AeroFile;
use super::beam_lattice::{surfaces, LatticeAxes, MemberSections};
use super::strips::{node_strips, NodeStrip};
use super::vlm::{Lattice, Reference, Spacing, Surface};
use fem2beam_converters::BeamModel;
use nalgebra::Vector3;

/// How the lattice is laid out.
#[derive(Clone, Copy, Debug)]
pub struct AvlOptions {
    pub chord_panels: usize,
    pub span_panels: usize,
    /// Mirrored about y = 0 (a half model): AVL's YDUPLICATE 0.
    pub mirror: bool,
}

/// The AVL file's text and the lattice it holds (as fem2beam solves it).
pub struct AvlFile {
    pub text: String,
    pub surfaces: Vec<Surface>,
    pub reference: Reference,
}

/// Each surface's run of node strips as the lattice takes it: flat sections, the aero
/// file's twist and leading edge.
fn member_sections<'a>(
    model: &BeamModel,
    aero: &AeroFile,
    strips: &'a [NodeStrip],
    span_panels: usize,
) -> Vec<MemberSections<'a>> {
    let mut out = Vec::new();
    let mut start = 0;
    while start < strips.len() {
        let si = strips[start].surface;
        let end = start
            + strips[start..]
                .iter()
                .take_while(|s| s.surface == si)
                .count();
        let run = &strips[start..end];
        let s = &aero.surface[si];
        out.push(MemberSections {
            name: s.member.clone(),
            strips: run,
            positions: run
                .iter()
                .map(|n| {
                    model
                        .node(n.node)
                        .map_or(Vector3::zeros(), |x| x.position.into())
                })
                .collect(),
            axis: run.iter().map(|n| s.axis.at(n.station)).collect(),
            twist_deg: run.iter().map(|n| s.twist.at(n.station)).collect(),
            camber: vec![],
            span_panels,
        });
        start = end;
    }
    out
}

fn spacing(s: Spacing) -> f64 {
    match s {
        Spacing::Uniform => 0.0,
        Spacing::Cosine => 1.0,
        Spacing::Sine => 2.0,
        Spacing::NegativeSine => -2.0,
        Spacing::Avl(p) => p,
    }
}

/// The AVL file of `model`'s lifting members (those `aero` names), about its body axes.
pub fn avl_file(model: &BeamModel, aero: &AeroFile, o: &AvlOptions) -> Result<AvlFile, String> {
    let strips = node_strips(model, aero)?;
    let members = member_sections(model, aero, &strips, o.span_panels);
    let axes = LatticeAxes::new(
        &Vector3::from(aero.body.forward),
        &Vector3::from(aero.body.up),
    );
    let surfaces = surfaces(&members, &axes, o.chord_panels, Spacing::Cosine, o.mirror)?;
    // Reference: the planform's area (both halves of a mirrored one), its span across the
    // stream between its outermost sections (the strips' own leading edges stand half a
    // strip inside them), and their ratio for the chord; the moment about the lattice's
    // origin.
    let lattice = Lattice::new(&surfaces)?;
    let area: f64 = lattice.strips.iter().map(|s| s.chord * s.width).sum();
    let (lo, hi) = surfaces
        .iter()
        .flat_map(|s| &s.sections)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, s| {
            (a.0.min(s.leading_edge[1]), a.1.max(s.leading_edge[1]))
        });
    let span = if o.mirror {
        2.0 * hi.abs().max(lo.abs())
    } else {
        hi - lo
    };
    let reference = Reference {
        area,
        chord: area / span,
        span,
        point: [0.0; 3],
    };
    let mut t = String::new();
    let p = &model.header.provenance;
    let _ = writeln!(t, "fem2beam beam model of {}", p.deck);
    let _ = writeln!(
        t,
        "# units: {}; AVL's axes: x aft, y along pitch, z up",
        p.units
    );
    let _ = writeln!(t, "#Mach\n0.0\n#IYsym IZsym Zsym\n0 0 0.0");
    let _ = writeln!(
        t,
        "#Sref Cref Bref\n{:e} {:e} {:e}",
        area, reference.chord, span
    );
    let _ = writeln!(t, "#Xref Yref Zref\n0.0 0.0 0.0");
    for s in &surfaces {
        let _ = writeln!(t, "#\nSURFACE\n{}", s.name);
        let _ = writeln!(
            t,
            "#Nchord Cspace\n{} {}",
            s.chord_panels,
            spacing(s.chord_spacing)
        );
        let _ = writeln!(t, "COMPONENT\n1");
        if s.mirror {
            let _ = writeln!(t, "YDUPLICATE\n0.0");
        }
        for sec in &s.sections {
            let [x, y, z] = sec.leading_edge;
            let _ = writeln!(t, "SECTION\n#Xle Yle Zle Chord Ainc Nspan Sspace");
            // The panels toward the next section (the last section's are not used).
            let n = s.span_panels;
            let _ = writeln!(
                t,
                "{x:e} {y:e} {z:e} {:e} {:e} {n} {}",
                sec.chord,
                sec.incidence_deg,
                spacing(s.span_spacing)
            );
        }
    }
    Ok(AvlFile {
        text: t,
        surfaces,
        reference,
    })
}
