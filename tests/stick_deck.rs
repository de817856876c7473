//! Issue 20: the beam model as a NASTRAN stick deck. The deck is read back by fem2beam's own
//! bulk-data reader and solved by its built-up solver (CBEAM, GENEL, CONM2, RBE2 and SPC1 as
//! NASTRAN defines them; that solver meets MSC NASTRAN's eigenvalues on the BAH stick deck
//! to 1e-6, tests/modes.rs), and its frequencies are compared with the beam solver's on the
//! model itself: two codes that share no element, one of them checked against NASTRAN.

mod common;

use fem2beam::bdf::{read_deck, ReadOptions};
use fem2beam::fem::solve::{assemble, modes};
use fem2beam::stick::deck_out::{as_written, stick_deck, ElementForm, StickOptions};
use fem2beam_converters::beam_model::{
    BeamModel, Constraint, Element, ElementSlice, LumpedInertia, Member, Node,
};
use fem2beam_converters::{Header, Provenance};

fn frame(e1: [f64; 3], e2: [f64; 3]) -> [[f64; 3]; 3] {
    let e3 = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
    ];
    [e1, e2, e3]
}

/// A swept wing of four elements (its axis in the x-y plane, 30 degrees aft of y) with a
/// winglet standing on its tip and an aileron-like body on a 6x6 spring to the wing's third
/// node, clamped at the root. `coupled` adds twist couplings (k12, k23, k24) and a whole
/// 6x6 section with shear couplings, which PBEAM cannot hold.
fn model(coupled: bool, slices: bool) -> BeamModel {
    let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
    let e1 = [s, c, 0.0];
    let e2 = [-c, s, 0.0];
    let wing_frame = frame(e1, e2);
    let l = 500.0;
    let mut nodes = Vec::new();
    for k in 0..5 {
        let t = k as f64 * l;
        nodes.push(Node {
            id: k + 1,
            position: [300.0 + t * s, t * c, 0.0],
            frame: wing_frame,
            station: t,
        });
    }
    let section = |k: usize| {
        let taper = 1.0 - 0.15 * k as f64;
        let mut m = [
            [7.0e8 * taper, 0.0, 3.0e9, -2.0e9],
            [0.0, 4.0e12 * taper, 0.0, 0.0],
            [3.0e9, 0.0, 9.0e12 * taper, 1.5e12],
            [-2.0e9, 0.0, 1.5e12, 2.0e14 * taper],
        ];
        if coupled {
            m[0][1] = 2.0e9;
            m[1][0] = 2.0e9;
            m[1][2] = -1.0e12;
            m[2][1] = -1.0e12;
            m[1][3] = 3.0e12;
            m[3][1] = 3.0e12;
        }
        m
    };
    let elements: Vec<Element> = (0..4)
        .map(|k| Element {
            nodes: [k as u32 + 1, k as u32 + 2],
            length: l,
            stiffness: section(k),
            asymmetry: 0.0,
            shear: Some([4.0e7, 6.0e7]),
            shear_centre: Some([35.0, -4.0]),
            stiffness_6x6: None,
            flexibility_6x6: None,
            inertia: if slices {
                vec![ElementSlice {
                    at: 0.3 * l,
                    mass: 0.004,
                    cg_offset: [0.0, -40.0, 3.0],
                    inertia: [[30.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 31.0]],
                }]
            } else {
                vec![]
            },
        })
        .collect();
    let inertia = (1..=5)
        .map(|id| LumpedInertia {
            node: id,
            mass: 0.01 + 0.002 * id as f64,
            cg_offset: [5.0, -30.0 + id as f64, 2.0],
            inertia: [[40.0, -3.0, 1.0], [-3.0, 4.0, 0.5], [1.0, 0.5, 43.0]],
        })
        .collect();
    let wing = Member {
        name: "wing".into(),
        nodes,
        elements,
        inertia,
    };
    // The winglet: two elements up from the wing's tip, its own frame.
    let tip = [300.0 + 4.0 * l * s, 4.0 * l * c, 0.0];
    let wl_frame = frame([0.0, 0.0, 1.0], e2);
    let winglet = Member {
        name: "winglet".into(),
        nodes: (0..3)
            .map(|k| Node {
                id: 6 + k,
                position: [tip[0], tip[1], 150.0 * k as f64],
                frame: wl_frame,
                station: 150.0 * k as f64,
            })
            .collect(),
        elements: (0..2)
            .map(|k| Element {
                nodes: [6 + k, 7 + k],
                length: 150.0,
                stiffness: [
                    [2.0e8, 0.0, 0.0, 0.0],
                    [0.0, 3.0e11, 0.0, 0.0],
                    [0.0, 0.0, 5.0e11, 0.0],
                    [0.0, 0.0, 0.0, 4.0e12],
                ],
                asymmetry: 0.0,
                shear: None,
                shear_centre: None,
                stiffness_6x6: if coupled && k == 0 {
                    Some([
                        [2.0e8, 0.0, 0.0, 0.0, 1.0e6, 0.0],
                        [0.0, 3.0e11, 0.0, 0.0, 0.0, 2.0e8],
                        [0.0, 0.0, 5.0e11, 0.0, 0.0, 0.0],
                        [0.0, 0.0, 0.0, 4.0e12, 0.0, 0.0],
                        [1.0e6, 0.0, 0.0, 0.0, 3.0e7, 0.0],
                        [0.0, 2.0e8, 0.0, 0.0, 0.0, 2.0e7],
                    ])
                } else {
                    None
                },
                flexibility_6x6: None,
                inertia: vec![],
            })
            .collect(),
        inertia: (6..=8)
            .map(|id| LumpedInertia {
                node: id,
                mass: 0.003,
                cg_offset: [0.0, -10.0, 0.0],
                inertia: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            })
            .collect(),
    };
    // A body (one node, no element) behind the wing's third node.
    let body_at = [
        300.0 + 2.0 * l * s - 200.0 * c,
        2.0 * l * c + 200.0 * s,
        -10.0,
    ];
    let body = Member {
        name: "aileron".into(),
        nodes: vec![Node {
            id: 9,
            position: body_at,
            frame: wing_frame,
            station: 0.0,
        }],
        elements: vec![],
        inertia: vec![LumpedInertia {
            node: 9,
            mass: 0.02,
            cg_offset: [0.0; 3],
            inertia: [[90.0, 0.0, 2.0], [0.0, 6.0, 0.0], [2.0, 0.0, 95.0]],
        }],
    };
    let mut spring = [[0.0; 6]; 6];
    let diag = [5.0e4, 8.0e4, 3.0e4, 2.0e9, 6.0e8, 1.0e9];
    for (i, d) in diag.iter().enumerate() {
        spring[i][i] = *d;
    }
    spring[0][4] = 1.0e5;
    spring[4][0] = 1.0e5;
    spring[2][3] = -2.0e6;
    spring[3][2] = -2.0e6;
    BeamModel {
        header: Header::new(Provenance {
            deck: "synthetic".into(),
            recipe: None,
            fem2beam_version: "test".into(),
            units: "N, mm, t, s".into(),
        }),
        members: vec![wing, winglet, body],
        constraints: vec![
            Constraint::Clamped { node: 1 },
            Constraint::ClampedRelative { node: 6, to: 5 },
            Constraint::Spring {
                node: 9,
                to: Some(3),
                stiffness: Box::new(spring),
            },
        ],
    }
}

/// The stick deck's first `n` frequencies, solved by fem2beam's built-up solver.
fn deck_hz(text: &str, n: usize) -> Vec<f64> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stick.bdf");
    std::fs::write(&path, text).unwrap();
    let r = read_deck(&path, &ReadOptions::default());
    assert!(r.is_usable(), "{:?}\n{text}", r.diagnostics);
    let a = assemble(&r.deck, 1).expect("the stick deck assembles");
    let s = modes(&a, n).expect("modes");
    s.modes.iter().map(|m| m.frequency_hz).collect()
}

fn beam_hz(m: &BeamModel, n: usize) -> Vec<f64> {
    let (_, modes) = fem2beam::beam::modal::modes(m, 1.0, n).unwrap();
    modes.iter().map(|m| m.frequency_hz).collect()
}

fn options(elements: ElementForm) -> StickOptions {
    StickOptions {
        elements,
        modes: 8,
        wtmass: None,
    }
}

fn worst(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / y)
        .fold(0.0, f64::max)
}

/// Without twist couplings, CBEAM/PBEAM holds every element whole (the neutral axis off
/// the node line, the product of inertia, the shear, the shear centre off the line), and
/// GENEL holds it too: both decks' first eight frequencies are the beam solver's within
/// 1e-6, the springs, ties and offset inertias written as NASTRAN reads them.
#[test]
fn a_stick_deck_has_the_beam_models_frequencies() {
    let m = model(false, false);
    let want = beam_hz(&m, 8);
    for form in [ElementForm::Beam, ElementForm::General] {
        let deck = stick_deck(&m, &options(form)).unwrap();
        assert!(deck.notes.is_empty(), "{:?}", deck.notes);
        let got = deck_hz(&deck.text, 8);
        assert!(
            worst(&got, &want) < 1e-6,
            "{form:?}: {got:?} against {want:?}"
        );
    }
}

/// With twist couplings and a whole 6x6 section, GENEL still carries the beam solver's
/// elements exactly; PBEAM drops the couplings, and the deck and its notes say which
/// elements lost what. The dropped terms move the frequencies (so the listing matters).
#[test]
fn what_pbeam_cannot_hold_is_listed_and_genel_holds_it() {
    let m = model(true, false);
    let want = beam_hz(&m, 8);
    let general = stick_deck(&m, &options(ElementForm::General)).unwrap();
    let got = deck_hz(&general.text, 8);
    assert!(worst(&got, &want) < 1e-6, "{got:?} against {want:?}");
    let beam = stick_deck(&m, &options(ElementForm::Beam)).unwrap();
    assert_eq!(beam.notes.len(), 1, "{:?}", beam.notes);
    assert!(
        beam.notes[0].starts_with("5 of 6 elements carry what PBEAM cannot hold"),
        "{}",
        beam.notes[0]
    );
    assert!(beam
        .text
        .contains("$   member wing element 1 (1-2): extension-torsion coupling k12 = 2.0000e9"));
    assert!(beam
        .text
        .contains("$   member winglet element 5 (6-7): its whole 6x6 section"));
    // Read back (`import`), the GENEL deck is the model again: each GENEL between two
    // nodes an element (the body's spring across its lever one too), masses and ties as
    // written.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("general.bdf");
    std::fs::write(&path, &general.text).unwrap();
    let r = read_deck(&path, &ReadOptions::default());
    let back = fem2beam::stick::deck_in::beam_model_of(&r.deck, "general.bdf", "").unwrap();
    let again = beam_hz(&back.model, 8);
    assert!(worst(&again, &want) < 1e-6, "{again:?} against {want:?}");
    let dropped = deck_hz(&beam.text, 8);
    assert!(
        worst(&dropped, &want) > 1e-3,
        "{dropped:?} against {want:?}"
    );
    // The model as written, by the beam solver, is the deck: what the CLI compares.
    let written = beam_hz(&as_written(&m, ElementForm::Beam), 8);
    assert!(
        worst(&dropped, &written) < 1e-6,
        "{dropped:?} against {written:?}"
    );
}

/// Element inertia is lumped to the element's nodes by the lever rule at each slice's own
/// centre of gravity: the deck's mass, centre of gravity and inertia (fem2beam's GPWG of
/// the deck) are the beam model's, to round-off.
#[test]
fn lumped_slices_keep_the_models_mass_properties() {
    let m = model(false, true);
    let deck = stick_deck(&m, &options(ElementForm::Beam)).unwrap();
    assert!(
        deck.notes
            .iter()
            .any(|n| n.starts_with("4 inertia slices along elements lumped")),
        "{:?}",
        deck.notes
    );
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stick.bdf");
    std::fs::write(&path, &deck.text).unwrap();
    let r = read_deck(&path, &ReadOptions::default());
    // Its frequencies are those of the model with its slices lumped so.
    let written = beam_hz(&as_written(&m, ElementForm::General), 8);
    let general = stick_deck(&m, &options(ElementForm::General)).unwrap();
    let got = deck_hz(&general.text, 8);
    assert!(worst(&got, &written) < 1e-6, "{got:?} against {written:?}");
    let lumped = fem2beam::fem::mass::lumped_mass(&r.deck).unwrap();
    let built = fem2beam::fem::mass_properties::grid_point_weight(&r.deck, &lumped);
    // The model's own, by hand: every lumped inertia and slice at its CG in basic.
    let mut parts: Vec<(f64, [f64; 3], [[f64; 3]; 3])> = Vec::new();
    let to_basic = |f: &[[f64; 3]; 3], v: [f64; 3]| -> [f64; 3] {
        std::array::from_fn(|j| (0..3).map(|i| f[i][j] * v[i]).sum())
    };
    let turn = |f: &[[f64; 3]; 3], t: &[[f64; 3]; 3]| -> [[f64; 3]; 3] {
        std::array::from_fn(|a| {
            std::array::from_fn(|b| {
                let mut v = 0.0;
                for i in 0..3 {
                    for j in 0..3 {
                        v += f[i][a] * t[i][j] * f[j][b];
                    }
                }
                v
            })
        })
    };
    for mem in &m.members {
        let node = |id: u32| mem.nodes.iter().find(|n| n.id == id).unwrap();
        for i in &mem.inertia {
            let n = node(i.node);
            let d = to_basic(&n.frame, i.cg_offset);
            let cg = std::array::from_fn(|k| n.position[k] + d[k]);
            parts.push((i.mass, cg, turn(&n.frame, &i.inertia)));
        }
        for e in &mem.elements {
            let a = node(e.nodes[0]);
            for sl in &e.inertia {
                let mut local = sl.cg_offset;
                local[0] += sl.at;
                let d = to_basic(&a.frame, local);
                let cg = std::array::from_fn(|k| a.position[k] + d[k]);
                parts.push((sl.mass, cg, turn(&a.frame, &sl.inertia)));
            }
        }
    }
    let total: f64 = parts.iter().map(|p| p.0).sum();
    let cg: [f64; 3] =
        std::array::from_fn(|k| parts.iter().map(|p| p.0 * p.1[k]).sum::<f64>() / total);
    let mut j = [[0.0; 3]; 3];
    for (mi, c, i) in &parts {
        let d: [f64; 3] = std::array::from_fn(|k| c[k] - cg[k]);
        let dd: f64 = d.iter().map(|x| x * x).sum();
        for a in 0..3 {
            for b in 0..3 {
                let delta = if a == b { dd } else { 0.0 };
                j[a][b] += i[a][b] + mi * (delta - d[a] * d[b]);
            }
        }
    }
    assert!((total - m.total_mass()).abs() < 1e-12 * total);
    assert!(
        (built.mass[0] - total).abs() < 1e-12 * total,
        "{:?}",
        built.mass
    );
    for k in 0..3 {
        assert!((built.cg[k] - cg[k]).abs() < 1e-9, "{:?} {cg:?}", built.cg);
    }
    for (row, want) in built.inertia_cg.iter().zip(&j) {
        let scale = want.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for (x, y) in row.iter().zip(want) {
            assert!((x - y).abs() < 1e-9 * scale, "{x} {y}");
        }
    }
}

/// The command: `fem2beam export MODEL --to nastran` writes the deck, says what it holds and
/// what writing it costs in frequency; a file that is not a beam model is an error naming
/// it, and nothing is written.
#[test]
fn the_export_command_writes_the_deck_and_says_what_it_costs() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("coupled.json");
    std::fs::write(&json, model(true, true).to_json()).unwrap();
    let out = dir.path().join("coupled.bdf");
    let (code, stdout) = common::fem2beam_says(&[
        "export",
        json.to_str().unwrap(),
        "--to",
        "nastran",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("(6 CBEAM, 9 CONM2, 1 GENEL, 1 RBE2, 1 SPC1)"),
        "{stdout}"
    );
    assert!(
        stdout.contains("note: 5 of 6 elements carry what PBEAM cannot hold"),
        "{stdout}"
    );
    assert!(
        stdout.contains("differ from the beam model's by up to"),
        "{stdout}"
    );
    assert!(out.exists());
    let (code, stdout) = common::fem2beam_says(&[
        "export",
        json.to_str().unwrap(),
        "--to",
        "nastran",
        "--elements",
        "general",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("(9 CONM2, 7 GENEL, 1 RBE2, 1 SPC1)"),
        "{stdout}"
    );
    // Only the slices' lumping is left.
    assert!(!stdout.contains("PBEAM cannot hold"), "{stdout}");
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, "{\"header\": 1}").unwrap();
    let none = dir.path().join("none.bdf");
    let (code, stdout) = common::fem2beam_says(&[
        "export",
        bad.to_str().unwrap(),
        "--to",
        "nastran",
        "--out",
        none.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{stdout}");
    assert!(
        stdout.contains("error: ") && stdout.contains("bad.json"),
        "{stdout}"
    );
    assert!(!none.exists());
}

/// A GENEL whose matrix is one value short is refused at its card, with the count it needs.
#[test]
fn a_genel_short_of_values_is_named() {
    let deck = "SOL 103\nCEND\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGENEL,7,,2,1,2,2\n,UD,,1,1,1,2\n,K,1.,0.\n,S,1.,0.,0.,1.\nENDDATA\n";
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("short.bdf");
    std::fs::write(&path, deck).unwrap();
    let r = read_deck(&path, &ReadOptions::default());
    assert!(!r.is_usable());
    let said: Vec<String> = r.diagnostics.errors().map(|d| d.render(&r.files)).collect();
    assert!(
        said.iter().any(|d| d.contains("short.bdf:8")
            && d.contains("GENEL")
            && d.contains("2 values in K or Z; 2 UI degrees of freedom need 3")),
        "{said:?}"
    );
}

/// The BAH jet-transport wing's stick deck (the corpus's bah_stick: five CBARs on PBAR, ten
/// CONM2 hung fore and aft on RBE2s, the fuselage's mass and pitch inertia on the root grid,
/// a tail of RBARs carrying nothing, the root held in 1246) read as a beam model: the beam
/// solver's frequencies against MSC NASTRAN's in bah_plane.f06 (two rigid-body modes, plunge
/// and pitch, then 2.454016, 3.753996, 8.702604, 9.002153, 14.50673, 22.15915 Hz), within
/// 1e-5: the beam element is exact for the uniform bar, as NASTRAN's is.
#[test]
fn bah_stick_read_as_a_beam_model_has_nastrans_frequencies() {
    let Some(dir) = common::corpus("bah_stick_read_as_a_beam_model_has_nastrans_frequencies")
    else {
        return;
    };
    let path = dir.join("bah_stick/bah_plane.bdf");
    let r = read_deck(&path, &ReadOptions::default());
    assert!(r.is_usable());
    let read =
        fem2beam::stick::deck_in::beam_model_of(&r.deck, "bah_plane.bdf", "N, m, kg, s").unwrap();
    let m = &read.model;
    assert_eq!(m.members.len(), 1);
    assert_eq!(m.members[0].nodes.len(), 6);
    assert_eq!(
        m.constraints,
        [Constraint::Held {
            node: 1,
            components: vec![1, 2, 4, 6]
        }]
    );
    assert!(
        read.notes
            .iter()
            .any(|n| n.starts_with("10 grid(s) of mass hang on the stick's nodes")),
        "{:?}",
        read.notes
    );
    let hz = beam_hz(m, 8);
    assert!(
        hz[0].abs() < 1e-3 && hz[1].abs() < 1e-3,
        "rigid-body modes {hz:?}"
    );
    assert!(read
        .notes
        .iter()
        .any(|n| n.contains("give the forward direction")));
    // Facing its leading edge (+X), e2 is +X and the frequencies the same; along the span,
    // refused.
    let facing = |f: [f64; 3]| {
        fem2beam::stick::deck_in::beam_model_facing(&r.deck, "bah", "", Some(f.into()))
    };
    let faced = facing([1.0, 0.0, 0.0]).unwrap();
    assert_eq!(faced.model.members[0].nodes[0].frame[1], [1.0, 0.0, 0.0]);
    assert!(worst(&beam_hz(&faced.model, 8)[2..], &hz[2..]) < 1e-9);
    assert!(facing([0.0, 1.0, 0.0]).is_err_and(|e| e.contains("runs along the elements")));
    let f06 = [2.454016, 3.753996, 8.702604, 9.002153, 14.50673, 22.15915];
    for (got, want) in hz[2..].iter().zip(f06) {
        assert!((got - want).abs() < 1e-5 * want, "{hz:?} against {f06:?}");
    }
    // Written back out, the stick deck solves to the same frequencies in fem2beam's
    // built-up solver (its own check against the same f06: tests/modes.rs).
    let deck = stick_deck(m, &options(ElementForm::Beam)).unwrap();
    let back = deck_hz(&deck.text, 8);
    for (got, want) in back[2..].iter().zip(f06) {
        assert!((got - want).abs() < 1e-5 * want, "{back:?} against {f06:?}");
    }
}

/// The deck's static response to each load at `node` (a unit force along each basic axis and
/// a unit moment about each), solved by the built-up solver, at that node.
fn deck_statics(text: &str, node: u32, scale: &[f64; 6]) -> Vec<[f64; 6]> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stick.bdf");
    std::fs::write(&path, text).unwrap();
    let r = read_deck(&path, &ReadOptions::default());
    let a = assemble(&r.deck, 1).expect("the stick deck assembles");
    let g = r.deck.grid_index(node).unwrap();
    let n = fem2beam::fem::dofs::n_dofs(&r.deck);
    let loads: Vec<Vec<f64>> = (0..6)
        .map(|c| {
            let mut p = vec![0.0; n];
            p[6 * g + c] = scale[c];
            p
        })
        .collect();
    fem2beam::fem::statics::solve_loads(&r.deck, &a, loads)
        .unwrap()
        .iter()
        .map(|s| std::array::from_fn(|k| s.u[6 * g + k]))
        .collect()
}

/// Issue 20's round trip on our samples' own beam models (box_beam, and swept_wing with its
/// winglet tied to the wing's tip): each node set's stick deck solved by the built-up
/// solver, against the beam solver: the first six frequencies and every member's tip
/// response to unit tip forces and moments (its largest component in each case). The GENEL
/// deck is the model, within 1e-6. The PBEAM deck is the model as written (`as_written`:
/// the twist couplings dropped), within 1e-6; on box_beam, whose sections have none, that
/// is the model itself, and on swept_wing (k23 up to 1.4e-2 of its diagonals) it moves the
/// sixth frequency of the 10-4 set by +0.13%, as `export` says. Imported again, each deck
/// is the model as written, within 1e-6.
#[test]
fn our_samples_beams_survive_the_round_trip() {
    for (recipe, sets, uncoupled) in [
        (
            "nastran_samples/box_beam/fem2beam.toml",
            vec!["beam_11.json", "beam_21.json"],
            true,
        ),
        (
            "nastran_samples/swept_wing/fem2beam.toml",
            vec!["beam_10-4.json", "beam_20-5.json"],
            false,
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        let recipe = concat!(env!("CARGO_MANIFEST_DIR"), "/").to_string() + recipe;
        let (code, said) =
            common::fem2beam_says(&["reduce", &recipe, "--out", out.to_str().unwrap()]);
        assert_eq!(code, Some(0), "{said}");
        for set in sets {
            let text = std::fs::read_to_string(out.join(set)).unwrap();
            let m = BeamModel::from_json(&text).unwrap();
            for form in [ElementForm::Beam, ElementForm::General] {
                let written = as_written(&m, form);
                let deck = stick_deck(&m, &options(form)).unwrap();
                let got = deck_hz(&deck.text, 6);
                let want = beam_hz(&written, 6);
                assert!(
                    worst(&got, &want) < 1e-6,
                    "{set} {form:?}: {got:?} against {want:?}"
                );
                if form == ElementForm::General || uncoupled {
                    let model = beam_hz(&m, 6);
                    assert!(
                        worst(&got, &model) < 1e-6,
                        "{set} {form:?}: {got:?} against {model:?}"
                    );
                }
                for mem in &written.members {
                    let tip = mem.nodes.last().unwrap().id;
                    let scale = [1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0];
                    let got = deck_statics(&deck.text, tip, &scale);
                    for (c, u) in got.iter().enumerate() {
                        let mut load = [0.0; 6];
                        load[c] = scale[c];
                        let beam =
                            fem2beam::beam::statics::solve(&written, &[(tip, load)]).unwrap();
                        let b = beam.at(tip).unwrap();
                        let k = (0..6)
                            .max_by(|&i, &j| b[i].abs().total_cmp(&b[j].abs()))
                            .unwrap();
                        assert!(
                            (u[k] - b[k]).abs() < 1e-6 * b[k].abs(),
                            "{set} {form:?} {} tip load {c}: {u:?} against {b:?}",
                            mem.name
                        );
                    }
                }
            }
            // Read back (`import`), each deck is the model as written again.
            for form in [ElementForm::Beam, ElementForm::General] {
                let deck = stick_deck(&m, &options(form)).unwrap();
                let path = dir.path().join("stick.bdf");
                std::fs::write(&path, &deck.text).unwrap();
                let r = read_deck(&path, &ReadOptions::default());
                let back = fem2beam::stick::deck_in::beam_model_of(&r.deck, "stick.bdf", "")
                    .unwrap_or_else(|e| panic!("{set}: {e}"));
                let (got, want) = (beam_hz(&back.model, 6), beam_hz(&as_written(&m, form), 6));
                assert!(
                    worst(&got, &want) < 1e-6,
                    "{set} {form:?} read back: {got:?} against {want:?}"
                );
            }
            if !uncoupled && set == "beam_10-4.json" {
                let (a, b) = (
                    beam_hz(&m, 6),
                    beam_hz(&as_written(&m, ElementForm::Beam), 6),
                );
                assert!((b[5] / a[5] - 1.0 - 0.0013).abs() < 2e-4, "{a:?} {b:?}");
            }
        }
    }
}

/// A stick deck whose masses are weights (PARAM WTMASS) is read with its masses as it gives
/// them, and the import says which factor the beam commands need; coupled mass (COUPMASS)
/// is lumped, and said so.
#[test]
fn import_names_the_decks_mass_factors() {
    let deck = "SOL 103\nCEND\nBEGIN BULK\nPARAM,WTMASS,0.00259\nPARAM,COUPMASS,1\nGRID,1,,0.,0.,0.\nGRID,2,,0.,10.,0.\nGRID,3,,0.,20.,0.\nMAT1,1,1.e7,,0.3,0.1\nPBAR,1,1,1.,0.1,0.2,0.05\nCBAR,1,1,1,2,0.,0.,1.\nCBAR,2,1,2,3,0.,0.,1.\nCONM2,9,3,,5.\nSPC1,1,123456,1\nENDDATA\n";
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("weights.bdf");
    std::fs::write(&path, deck.replace("CEND\n", "CEND\nSPC = 1\n")).unwrap();
    let r = read_deck(&path, &ReadOptions::default());
    assert!(r.is_usable());
    let read = fem2beam::stick::deck_in::beam_model_of(&r.deck, "weights.bdf", "lbf, in").unwrap();
    assert!(
        read.notes
            .iter()
            .any(|n| n.contains("give `--wtmass 0.00259`")),
        "{:?}",
        read.notes
    );
    assert!(
        read.notes.iter().any(|n| n.contains("COUPMASS")),
        "{:?}",
        read.notes
    );
    // The bars' own mass (rho A L = 0.1 x 1 x 20) lumped at their grids, and the CONM2.
    assert!(
        (read.model.total_mass() - 7.0).abs() < 1e-12,
        "{}",
        read.model.total_mass()
    );
    assert_eq!(read.model.constraints, [Constraint::Clamped { node: 1 }]);
}

/// A section whose bending block about its neutral axis is not positive definite (an
/// extension-bending coupling past what any body has) is refused by the PBEAM writer, named,
/// rather than written as a negative I.
#[test]
fn a_section_no_body_has_is_not_written_as_pbeam() {
    let mut m = model(false, false);
    let k = &mut m.members[0].elements[1].stiffness;
    let c = 1.01 * (k[0][0] * k[2][2]).sqrt();
    k[0][2] = c;
    k[2][0] = c;
    let err = stick_deck(&m, &options(ElementForm::Beam)).unwrap_err();
    assert!(
        err.contains(
            "element 2-3: its bending stiffness about the neutral axis is not positive definite"
        ),
        "{err}"
    );
}
