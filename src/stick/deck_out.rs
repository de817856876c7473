//! A beam model as a NASTRAN stick deck for SOL 103 (docs/method.md, "The stick deck"): a
//! GRID per node (basic, CD blank), an element per beam element, a CONM2 per node with mass,
//! SPC1 for the clamps and pins, RBE2 for the ties, and a general element for each spring.
//!
//! Elements are written one of two ways:
//! - [`ElementForm::Beam`]: CBEAM/PBEAM, which hold extension, both bendings with their
//!   product (I12), torsion, transverse shear (K1, K2), a neutral axis off the node line
//!   (N1, N2: extension-bending coupling) and a shear centre off it (the CBEAM's offsets).
//!   What PBEAM cannot hold (twist coupled to extension or bending, a whole 6x6 section's
//!   shear couplings, a measured flexibility no uniform section has) is dropped from that
//!   element and listed, per element, in the deck's comment block and in the notes.
//! - [`ElementForm::General`]: GENEL, the beam solver's own element exactly, whatever its
//!   section: the 6x6 stiffness of end b over end a held, and S the rigid-body map from a to
//!   b (QRG GENEL; the element is then [K, -K S; -S^T K, S^T K S]).
//!
//! PBEAM's material is E = G = 1 (MAT1 1), so that A holds EA, I1 and I2 hold EI, J holds
//! GJ and K1 A G, K2 A G the shear stiffnesses, in the model's units. The model's inertia
//! is written as it stands, with no WTMASS (give `wtmass` where the deck it came from had
//! one). Element inertia (slices along an element) is lumped to the element's two nodes by
//! the lever rule, each share at the slice's own centre of gravity: mass, centre of gravity
//! and inertia stay the model's, and only how they ride on the element's motion changes.

use std::collections::{BTreeMap, HashSet};

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::bdf::cards::general::{Genel, GenelForm};
use crate::bdf::cards::spring::ScalarEnd;
use crate::bdf::cards::{Card, Out};
use crate::bdf::writer::{write_card, FieldFormat};
use crate::beam::element::{flexibility_stiffness, Section};
use crate::numerics::skew;
use fem2beam_converters::beam_model::{BeamModel, Constraint, Element, LumpedInertia, Node};

/// How the beam elements are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementForm {
    /// CBEAM/PBEAM, what PBEAM cannot hold listed.
    Beam,
    /// GENEL: the beam solver's element exactly.
    General,
}

/// What the stick deck is written with.
#[derive(Clone, Debug)]
pub struct StickOptions {
    pub elements: ElementForm,
    /// EIGRL's ND.
    pub modes: usize,
    /// PARAM WTMASS, where the model's masses are in weight units.
    pub wtmass: Option<f64>,
}

/// The deck's text and what a reader of it must know: each element whose section PBEAM
/// could not hold whole, and how element inertia was lumped.
#[derive(Clone, Debug)]
pub struct StickDeck {
    pub text: String,
    pub notes: Vec<String>,
    /// How many CBEAM, GENEL (elements and springs), CONM2, SPC1 and RBE2 cards it holds.
    pub counts: BTreeMap<&'static str, usize>,
}

/// Couplings below this share of their diagonal terms (|k_ij| / sqrt(k_ii k_jj)) are the
/// measurement's round-off, not a section's property, and are not listed when dropped.
const NEGLIGIBLE_COUPLING: f64 = 1e-6;

/// The PBEAM of a beam element: (A, I1, I2, I12, J, K1, K2, N1, N2, shear centre [e2, e3])
/// with E = G = 1, and the couplings it drops, named.
struct BeamProperty {
    a: f64,
    i1: f64,
    i2: f64,
    i12: f64,
    j: f64,
    k: [f64; 2],
    na: [f64; 2],
    sc: [f64; 2],
    dropped: Vec<String>,
}

/// The section's 4x4 over (extension, torsion, k2, k3) as PBEAM constants. Extension-bending
/// couplings are a neutral axis off the node line: N = EA (eps + zn k2 - yn k3), so
/// zn = k13 / EA and yn = -k14 / EA, and the bending block about the neutral axis is the
/// Schur complement. About it, M2 = E (I2 k2 - I12 k3) and M3 = E (I1 k3 - I12 k2)
/// (k2 = -w'', k3 = v''), so I2 = k33', I1 = k44', I12 = -k34'.
fn beam_property(e: &Element) -> BeamProperty {
    let k = &e.stiffness;
    let ea = k[0][0];
    let (zn, yn) = (k[0][2] / ea, -k[0][3] / ea);
    let i2 = k[2][2] - k[0][2] * k[0][2] / ea;
    let i1 = k[3][3] - k[0][3] * k[0][3] / ea;
    let i12 = -(k[2][3] - k[0][2] * k[0][3] / ea);
    let sc = e.shear_centre.unwrap_or([0.0; 2]);
    let shear = e.shear.map_or([0.0; 2], |[ga2, ga3]| [ga2 / ea, ga3 / ea]);
    let mut dropped = Vec::new();
    let names = [
        "extension",
        "torsion",
        "out-of-plane bending",
        "in-plane bending",
    ];
    for (i, j) in [(0, 1), (1, 2), (1, 3)] {
        let c = k[i][j].abs() / (k[i][i] * k[j][j]).sqrt();
        if c > NEGLIGIBLE_COUPLING {
            dropped.push(format!(
                "{}-{} coupling k{}{} = {:.4e} ({:.2e} of its diagonal terms)",
                names[i],
                names[j],
                i + 1,
                j + 1,
                k[i][j],
                c
            ));
        }
    }
    if e.stiffness_6x6.is_some() && e.flexibility_6x6.is_none() {
        dropped.push(
            "its whole 6x6 section beyond its 4x4, shear and shear-centre summary (the shear couplings)"
                .into(),
        );
    }
    if e.flexibility_6x6.is_some() {
        dropped.push(
            "its measured flexibility, which no uniform section has: the PBEAM is its nearest elastic section"
                .into(),
        );
    }
    BeamProperty {
        a: ea,
        i1,
        i2,
        i12,
        j: k[1][1],
        k: shear,
        na: [yn - sc[0], zn - sc[1]],
        sc,
        dropped,
    }
}

fn reals(v: &[f64]) -> impl Iterator<Item = Out> + '_ {
    v.iter().map(|&x| Out::Real(x))
}

fn frame_of(n: &Node) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| n.frame[i][j])
}

/// The rigid-body map from `to`'s motion to a point `r` from it: u = u_to + theta_to x r,
/// theta = theta_to.
fn rigid_map(r: &Vector3<f64>) -> Matrix6<f64> {
    let mut s = Matrix6::identity();
    s.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(r)));
    s
}

/// A GENEL over `ui`'s six basic components, with `ud`'s six and S where given: K's lower
/// triangle by columns, S by rows.
fn genel(out: &mut String, eid: u32, ui: u32, k: &Matrix6<f64>, ud: Option<(u32, Matrix6<f64>)>) {
    let six = |grid: u32| (1..=6).map(move |component| ScalarEnd { grid, component });
    let g = Genel {
        eid,
        ui: six(ui).collect(),
        ud: ud.map_or(vec![], |(g, _)| six(g).collect()),
        form: GenelForm::Stiffness,
        kz: (0..6)
            .flat_map(|j| (j..6).map(move |i| 0.5 * (k[(i, j)] + k[(j, i)])))
            .collect(),
        s: ud.map_or(vec![], |(_, s)| {
            (0..6)
                .flat_map(|i| (0..6).map(move |j| s[(i, j)]))
                .collect()
        }),
    };
    write_card(out, g.card_name(), &g.to_fields(), FieldFormat::Large);
}

/// One node's mass, each part at its own centre of gravity (basic): (mass, CG, inertia
/// about that CG).
type Parts = Vec<(f64, Vector3<f64>, Matrix3<f64>)>;

/// The parts as one: their total mass, common CG and inertia about it (parallel axes).
fn combined(parts: &Parts) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let m: f64 = parts.iter().map(|p| p.0).sum();
    if m == 0.0 {
        return (0.0, Vector3::zeros(), Matrix3::zeros());
    }
    let cg = parts.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / m;
    let j = parts.iter().fold(Matrix3::zeros(), |acc, (mi, c, i)| {
        let d = c - cg;
        acc + i + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *mi
    });
    (m, cg, j)
}

/// The deck being written: its bulk data, the next element id, what it holds and what its
/// reader must know.
struct Writer<'a> {
    bulk: String,
    eid: u32,
    counts: BTreeMap<&'static str, usize>,
    notes: Vec<String>,
    /// Each node once (a node two members share is one GRID).
    nodes: BTreeMap<u32, &'a Node>,
}

impl Writer<'_> {
    fn pos(&self, id: u32) -> Vector3<f64> {
        Vector3::from(self.nodes[&id].position)
    }
    fn next(&mut self, card: &'static str) -> u32 {
        *self.counts.entry(card).or_default() += 1;
        self.eid += 1;
        self.eid
    }
}

/// Writes `model` as a stick deck; the model must pass the beam check.
pub fn stick_deck(model: &BeamModel, o: &StickOptions) -> Result<StickDeck, String> {
    crate::beam::check::check_model(model)?;
    let mut w = Writer {
        bulk: String::new(),
        eid: 0,
        counts: BTreeMap::new(),
        notes: Vec::new(),
        nodes: BTreeMap::new(),
    };
    for n in model.members.iter().flat_map(|m| &m.nodes) {
        w.nodes.entry(n.id).or_insert(n);
    }
    write_card(
        &mut w.bulk,
        "EIGRL",
        &[Out::id(1), Out::Blank, Out::Blank, Out::Int(o.modes as i64)],
        FieldFormat::Small,
    );
    if let Some(x) = o.wtmass {
        let f = [Out::text("WTMASS"), Out::Real(x)];
        write_card(&mut w.bulk, "PARAM", &f, FieldFormat::Small);
    }
    for n in w.nodes.values() {
        let mut f = vec![Out::id(n.id), Out::Blank];
        f.extend(reals(&n.position));
        write_card(&mut w.bulk, "GRID", &f, FieldFormat::Large);
    }
    let dropped = elements(&mut w, model, o.elements)?;
    masses(&mut w, model)?;
    constraints(&mut w, model)?;
    let mut text = header(model, o);
    if !dropped.is_empty() {
        text.push_str("$ What PBEAM cannot hold, dropped from these elements:\n");
        for l in &dropped {
            text.push_str(&format!("$   {l}\n"));
        }
    }
    text.push_str(&w.bulk);
    text.push_str("ENDDATA\n");
    Ok(StickDeck {
        text,
        notes: w.notes,
        counts: w.counts,
    })
}

/// The comment block and the executive and case control, up to BEGIN BULK.
fn header(model: &BeamModel, o: &StickOptions) -> String {
    let p = &model.header.provenance;
    let mut text = format!(
        "$ fem2beam stick deck of {} (beam-model format {}.{}, fem2beam {}), written by fem2beam {}\n$ units: {}\n",
        p.deck,
        model.header.version.0,
        model.header.version.1,
        p.fem2beam_version,
        env!("CARGO_PKG_VERSION"),
        p.units
    );
    text.push_str(match o.elements {
        ElementForm::Beam => "$ elements: CBEAM/PBEAM on MAT1 1 (E = G = 1: A is EA, I1 and I2 are EI, J is GJ, K1 A and K2 A\n$ the shear stiffnesses); each CBEAM's offsets put its line on the shear centre\n",
        ElementForm::General => "$ elements: GENEL, the beam solver's element exactly (K of end b over end a held, S rigid)\n",
    });
    text.push_str("SOL 103\nCEND\n");
    text.push_str(&format!("TITLE = fem2beam stick model of {}\n", p.deck));
    text.push_str("ECHO = NONE\nMETHOD = 1\n");
    let spc = model
        .constraints
        .iter()
        .any(|c| matches!(c.parts(), (_, None, n) if n > 0));
    if spc {
        text.push_str("SPC = 1\n");
    }
    text.push_str("DISPLACEMENT = ALL\nBEGIN BULK\n");
    text
}

/// Every beam element, as a GENEL or a CBEAM/PBEAM (MAT1 1 after them); returns a line per
/// element whose PBEAM drops something.
fn elements(w: &mut Writer, model: &BeamModel, form: ElementForm) -> Result<Vec<String>, String> {
    let mut dropped = Vec::new();
    let mut count = 0;
    for m in &model.members {
        for e in &m.elements {
            count += 1;
            let f = frame_of(w.nodes[&e.nodes[0]]);
            let ab = w.pos(e.nodes[1]) - w.pos(e.nodes[0]);
            let off = ab.cross(&f.row(0).transpose()).norm() / ab.norm();
            if off > 1e-6 {
                w.notes.push(format!(
                    "member {}: element {}-{} runs {:.3} degrees off its first node's e1, which the beam solver takes as its axis{}",
                    m.name,
                    e.nodes[0],
                    e.nodes[1],
                    off.asin().to_degrees(),
                    if form == ElementForm::Beam { "; the CBEAM follows the chord" } else { "; the GENEL keeps the solver's axis" }
                ));
            }
            match form {
                ElementForm::General => {
                    let k =
                        flexibility_stiffness(&Section::of(e), e.length, &f).ok_or_else(|| {
                            format!(
                                "member {}: element {}-{}: its section is singular",
                                m.name, e.nodes[0], e.nodes[1]
                            )
                        })?;
                    let kbb = Matrix6::from_fn(|r, c| k[(6 + r, 6 + c)]);
                    let kba = Matrix6::from_fn(|r, c| k[(6 + r, c)]);
                    // K_ba = -K_bb S.
                    let s = -kbb
                        .try_inverse()
                        .ok_or("an element's end stiffness is singular")?
                        * kba;
                    let eid = w.next("GENEL");
                    genel(&mut w.bulk, eid, e.nodes[1], &kbb, Some((e.nodes[0], s)));
                }
                ElementForm::Beam => {
                    let eid = w.next("CBEAM");
                    let b = beam_property(e);
                    // About the neutral axis the bending block must stay positive definite,
                    // or PBEAM would hold a section no body has.
                    if !(b.i1 > 0.0 && b.i2 > 0.0 && b.i1 * b.i2 > b.i12 * b.i12) {
                        return Err(format!(
                            "member {}: element {}-{}: its bending stiffness about the neutral axis is not positive definite (I1 {:.4e}, I2 {:.4e}, I12 {:.4e}), which PBEAM cannot hold: check the section, or write it with `--elements general`",
                            m.name, e.nodes[0], e.nodes[1], b.i1, b.i2, b.i12
                        ));
                    }
                    if !b.dropped.is_empty() {
                        dropped.push(format!(
                            "member {} element {eid} ({}-{}): {}",
                            m.name,
                            e.nodes[0],
                            e.nodes[1],
                            b.dropped.join("; ")
                        ));
                    }
                    cbeam(&mut w.bulk, eid, e.nodes, &f, &b);
                }
            }
        }
    }
    if form == ElementForm::Beam && count > 0 {
        let f = [Out::id(1), Out::Real(1.0), Out::Real(1.0)];
        write_card(&mut w.bulk, "MAT1", &f, FieldFormat::Small);
    }
    if !dropped.is_empty() {
        w.notes.push(format!(
            "{} of {count} elements carry what PBEAM cannot hold, dropped from their PBEAM and listed in the deck's comment block (the first: {}); `--elements general` writes every element exactly as a GENEL",
            dropped.len(),
            dropped[0]
        ));
    }
    Ok(dropped)
}

/// A CBEAM along its first node's e2, offset to the shear centre, and its PBEAM (the same
/// id), uniform: end B repeats end A.
fn cbeam(bulk: &mut String, eid: u32, nodes: [u32; 2], f: &Matrix3<f64>, b: &BeamProperty) {
    let w = f.transpose() * Vector3::new(0.0, b.sc[0], b.sc[1]);
    let mut c = vec![
        Out::id(eid),
        Out::id(eid),
        Out::id(nodes[0]),
        Out::id(nodes[1]),
    ];
    c.extend(reals(&[f[(1, 0)], f[(1, 1)], f[(1, 2)]]));
    c.extend([Out::Blank, Out::Blank, Out::Blank]);
    if w.norm() > 0.0 {
        c.extend(reals(w.as_slice()));
        c.extend(reals(w.as_slice()));
    }
    write_card(bulk, "CBEAM", &c, FieldFormat::Large);
    let end = [b.a, b.i1, b.i2, b.i12, b.j, 0.0];
    let mut pb = vec![Out::id(eid), Out::id(1)];
    pb.extend(reals(&end));
    pb.extend(reals(&[0.0; 8]));
    pb.extend([Out::text("NO"), Out::Real(1.0)]);
    pb.extend(reals(&end));
    pb.extend(reals(&[0.0; 8]));
    pb.extend(reals(&[b.k[0], b.k[1], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    pb.extend(reals(&[0.0; 4]));
    pb.extend(reals(&[b.na[0], b.na[1], b.na[0], b.na[1]]));
    write_card(bulk, "PBEAM", &pb, FieldFormat::Large);
}

/// A CONM2 per node that carries mass: every mass as the beam solver's point masses (element
/// slices split by the lever rule), combined at the node.
fn masses(w: &mut Writer, model: &BeamModel) -> Result<(), String> {
    let ids: Vec<u32> = w.nodes.keys().copied().collect();
    let index = |id: u32| {
        ids.binary_search(&id)
            .map_err(|_| format!("node {id} is not in the model"))
    };
    let mut mass: BTreeMap<u32, Parts> = BTreeMap::new();
    for p in crate::beam::inertia::point_masses(model, &index, None)? {
        let id = ids[p.node];
        let cg = w.pos(id) + p.offset;
        mass.entry(id).or_default().push((p.mass, cg, p.inertia));
    }
    let slices: usize = model
        .members
        .iter()
        .flat_map(|m| &m.elements)
        .map(|e| e.inertia.len())
        .sum();
    if slices > 0 {
        w.notes.push(format!(
            "{slices} inertia slices along elements lumped to their elements' two nodes by the lever rule, each share at the slice's centre of gravity: the deck's mass, centre of gravity and inertia are the model's, its mass matrix lumped where the beam solver's moves the slices with the element"
        ));
    }
    for (node, parts) in &mass {
        let (m, cg, j) = combined(parts);
        if m == 0.0 {
            continue;
        }
        let x = cg - w.pos(*node);
        let eid = w.next("CONM2");
        // QRG CONM2: the products of inertia enter the mass matrix with a minus sign.
        let mut c = vec![Out::id(eid), Out::id(*node), Out::Int(0), Out::Real(m)];
        c.extend(reals(x.as_slice()));
        c.push(Out::Blank);
        let products = [-j[(1, 0)], -j[(2, 0)], -j[(2, 1)]];
        c.extend(reals(&[
            j[(0, 0)],
            products[0],
            j[(1, 1)],
            products[1],
            products[2],
            j[(2, 2)],
        ]));
        write_card(&mut w.bulk, "CONM2", &c, FieldFormat::Large);
    }
    Ok(())
}

/// SPC1 for the grounded constraints, RBE2 for the ties, a GENEL for each spring. A node is
/// the dependent of one rigid element at most (NASTRAN refuses more), and a dependent node
/// takes no SPC.
fn constraints(w: &mut Writer, model: &BeamModel) -> Result<(), String> {
    let mut dependent = HashSet::new();
    for c in &model.constraints {
        let (node, to, n) = c.parts();
        match (c, to) {
            (Constraint::Spring { stiffness, .. }, _) => {
                let k = Matrix6::from_fn(|r, c| stiffness[r][c]);
                // The spring acts on the node's motion less `to`'s carried to it.
                let ud = to.map(|t| (t, rigid_map(&(w.pos(node) - w.pos(t)))));
                let eid = w.next("GENEL");
                genel(&mut w.bulk, eid, node, &k, ud);
            }
            (_, None) => {
                let comps = (1..=6usize)
                    .filter(|&k| c.held()[k - 1])
                    .fold(0i64, |a, k| 10 * a + k as i64);
                *w.counts.entry("SPC1").or_default() += 1;
                let f = [Out::id(1), Out::Int(comps), Out::id(node)];
                write_card(&mut w.bulk, "SPC1", &f, FieldFormat::Small);
            }
            (_, Some(t)) => {
                if !dependent.insert(node) {
                    return Err(format!(
                        "node {node} is tied by more than one constraint; NASTRAN takes a grid as the dependent of one rigid element only: tie it once"
                    ));
                }
                let eid = w.next("RBE2");
                let comps = if n == 6 { 123456 } else { 123 };
                let f = [Out::id(eid), Out::id(t), Out::Int(comps), Out::id(node)];
                write_card(&mut w.bulk, "RBE2", &f, FieldFormat::Small);
            }
        }
    }
    for c in &model.constraints {
        if let (n, None, k) = c.parts() {
            if k > 0 && dependent.contains(&n) {
                return Err(format!(
                    "node {n} is both held (SPC) and tied to another node, which NASTRAN refuses: hold the node it is tied to instead"
                ));
            }
        }
    }
    Ok(())
}

/// The beam model a stick deck holds: `model` with what the deck drops dropped (in the beam
/// form, the twist couplings and the whole sections or measured flexibilities PBEAM cannot
/// hold) and its element inertia lumped at the nodes as the deck lumps it. Its modes by the
/// beam solver are the deck's (tests/stick_deck.rs), so comparing them with `model`'s says
/// what writing the deck costs.
pub fn as_written(model: &BeamModel, form: ElementForm) -> BeamModel {
    let mut out = model.clone();
    for m in &mut out.members {
        let mut lumped = Vec::new();
        for e in &mut m.elements {
            if form == ElementForm::Beam {
                for (i, j) in [(0, 1), (1, 2), (1, 3)] {
                    e.stiffness[i][j] = 0.0;
                    e.stiffness[j][i] = 0.0;
                }
                e.stiffness_6x6 = None;
                e.flexibility_6x6 = None;
            }
            let frame = |id: u32| m.nodes.iter().find(|n| n.id == id).map(frame_of);
            let (Some(fa), Some(fb)) = (frame(e.nodes[0]), frame(e.nodes[1])) else {
                continue;
            };
            // As the beam solver's point masses place them: node b at L e1 from node a.
            let ab = fa.row(0).transpose() * e.length;
            for s in e.inertia.drain(..) {
                let d = fa.transpose() * (Vector3::x() * s.at + Vector3::from(s.cg_offset));
                let j = fa.transpose() * Matrix3::from_fn(|r, c| s.inertia[r][c]) * fa;
                let t = (s.at / e.length).clamp(0.0, 1.0);
                for (node, f, w, x) in [(e.nodes[0], fa, 1.0 - t, d), (e.nodes[1], fb, t, d - ab)] {
                    if w > 0.0 {
                        let jl = f * j * f.transpose() * w;
                        let xl = f * x;
                        lumped.push(LumpedInertia {
                            node,
                            mass: s.mass * w,
                            cg_offset: [xl[0], xl[1], xl[2]],
                            inertia: std::array::from_fn(|r| std::array::from_fn(|c| jl[(r, c)])),
                        });
                    }
                }
            }
        }
        m.inertia.extend(lumped);
    }
    out
}
