//! Issue 20: the beam model as SHARPy's case inputs. The fields are checked against SHARPy's
//! case-file documentation ("The SHARPy Case files": shapes, the (first, last, middle)
//! connectivities, the stiffness order EA, GAy, GAz, GJ, EIy, EIz, the mass matrix
//! [m I, -m skew(xi); m skew(xi), J], boundary conditions 1 and -1) and against SHARPy's own
//! definitions as its source states them (beam.py's generate_mass_matrix for a lumped mass,
//! aerogrid.py's generate_strip for a section), re-derived here by hand: the case's mass,
//! centre of gravity and inertia are the model's, its strips are the aero file's sections,
//! and the case read back is the model, frequencies and all.

use fem2beam::aero::aero_file::AeroFile;
use fem2beam::aero::sharpy_aero::sharpy_aero;
use fem2beam::stick::sharpy_fem::{model_of_case, sharpy_structure, SharpyError};
use fem2beam_converters::beam_model::{
    BeamModel, Constraint, Element, ElementSlice, LumpedInertia, Member, Node,
};
use fem2beam_converters::sharpy::{SharpyCase, FORMAT};
use fem2beam_converters::{Header, Provenance};
use nalgebra::{Matrix3, Vector3};

/// SHARPy's skew matrix (algebra.skew): skew(v) w = v x w.
fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

fn frame(e1: Vector3<f64>, e2: Vector3<f64>) -> [[f64; 3]; 3] {
    let e3 = e1.cross(&e2);
    [e1.into(), e2.into(), e3.into()]
}

/// 4-point Gauss-Legendre stations and weights on [0, 1].
const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// A right and a left wing (forward -x, up z) of three elements each, tied whole at the
/// root, which is clamped: a coupled section with shear and a shear centre off the axis, the
/// last element of each shear-rigid, twist along the span, tip masses off the axis. The
/// element inertia is `slices`: an even spread (four Gauss slices per element, the section's
/// inertia and CG offset alike), or one slice off the middle.
fn model(even: bool) -> BeamModel {
    model_of(3, even)
}

/// [`model`] with `n` elements on each wing (3.6 long).
fn model_of(n: u32, even: bool) -> BeamModel {
    let l = 3.6 / n as f64;
    let forward = Vector3::new(-1.0, 0.0, 0.0);
    let mut members = Vec::new();
    for (side, name, first) in [(1.0, "right", 1u32), (-1.0, "left", 1001)] {
        let e1 = Vector3::new(0.0, side, 0.0);
        let f = frame(e1, forward);
        let nodes: Vec<Node> = (0..=n)
            .map(|k| Node {
                id: first + k,
                position: [0.0, side * l * k as f64, 0.02 * k as f64 * 0.0],
                frame: f,
                station: l * k as f64,
            })
            .collect();
        let elements = (0..n)
            .map(|k| Element {
                nodes: [first + k, first + k + 1],
                length: l,
                stiffness: [
                    [4.0e7, 0.0, 2.0e5, -1.0e5],
                    [0.0, 3.0e4, 0.0, 0.0],
                    [2.0e5, 0.0, 6.0e4 * (1.0 - 0.6 * k as f64 / n as f64), 4.0e3],
                    [-1.0e5, 0.0, 4.0e3, 9.0e5],
                ],
                asymmetry: 0.0,
                shear: (k + 1 < n).then_some([2.0e6, 3.0e6]),
                shear_centre: Some([0.03, -0.005]),
                stiffness_6x6: None,
                flexibility_6x6: None,
                inertia: if even {
                    GAUSS4
                        .iter()
                        .map(|&(t, w)| ElementSlice {
                            at: t * l,
                            mass: 2.5 * l * w,
                            cg_offset: [0.0, -0.04, 0.01],
                            inertia: [
                                [0.30 * l * w, 0.0, 0.0],
                                [0.0, 0.02 * l * w, 0.001 * l * w],
                                [0.0, 0.001 * l * w, 0.31 * l * w],
                            ],
                        })
                        .collect()
                } else {
                    vec![ElementSlice {
                        at: 0.35 * l,
                        mass: 3.0,
                        cg_offset: [0.01, -0.05, 0.02],
                        inertia: [[0.4, 0.0, 0.0], [0.0, 0.45, 0.0], [0.0, 0.0, 0.8]],
                    }]
                },
            })
            .collect();
        members.push(Member {
            name: name.into(),
            nodes,
            elements,
            inertia: vec![LumpedInertia {
                node: first + n,
                mass: 1.5,
                cg_offset: [0.02, 0.1, -0.03],
                inertia: [[0.01, 0.002, 0.0], [0.002, 0.03, 0.0], [0.0, 0.0, 0.035]],
            }],
        });
    }
    BeamModel {
        header: Header::new(Provenance {
            deck: "two wings".into(),
            recipe: None,
            fem2beam_version: "test".into(),
            units: "N, m, kg".into(),
        }),
        members,
        constraints: vec![
            Constraint::Clamped { node: 1 },
            Constraint::ClampedRelative { node: 1001, to: 1 },
        ],
    }
}

fn case_of(m: &BeamModel) -> SharpyCase {
    let s = sharpy_structure(m).unwrap();
    SharpyCase {
        format: FORMAT.into(),
        case: "two_wings".into(),
        fem2beam: s.origin,
        fem: s.fem,
        aero: None,
    }
}

fn rows(f: &[[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| f[i][j])
}

/// Mass, centre of gravity and inertia about it (basic) of parts (mass, cg, inertia about
/// their own cg).
fn properties(parts: &[(f64, Vector3<f64>, Matrix3<f64>)]) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let m: f64 = parts.iter().map(|p| p.0).sum();
    let c = parts.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / m;
    let j = parts
        .iter()
        .map(|(mi, ci, ji)| {
            let d = ci - c;
            ji + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *mi
        })
        .sum();
    (m, c, j)
}

/// The model's parts: every lumped inertia and slice at its cg, in basic.
fn model_parts(m: &BeamModel) -> Vec<(f64, Vector3<f64>, Matrix3<f64>)> {
    let mut parts = Vec::new();
    for mem in &m.members {
        for i in &mem.inertia {
            let n = m.node(i.node).unwrap();
            let f = rows(&n.frame);
            parts.push((
                i.mass,
                Vector3::from(n.position) + f.transpose() * Vector3::from(i.cg_offset),
                f.transpose() * rows(&i.inertia) * f,
            ));
        }
        for e in &mem.elements {
            let n = m.node(e.nodes[0]).unwrap();
            let f = rows(&n.frame);
            for s in &e.inertia {
                parts.push((
                    s.mass,
                    Vector3::from(n.position)
                        + f.transpose() * (Vector3::x() * s.at + Vector3::from(s.cg_offset)),
                    f.transpose() * rows(&s.inertia) * f,
                ));
            }
        }
    }
    parts
}

/// SHARPy's material frame of element k (x along it, z = x cross delta, y = z cross x), rows.
fn material(case: &SharpyCase, k: usize) -> Matrix3<f64> {
    let f = &case.fem;
    let c = f.connectivities[k];
    let x = (Vector3::from(f.coordinates[c[1]]) - Vector3::from(f.coordinates[c[0]])).normalize();
    let z = x
        .cross(&Vector3::from(f.frame_of_reference_delta[k][0]))
        .normalize();
    Matrix3::from_rows(&[x.transpose(), z.cross(&x).transpose(), z.transpose()])
}

/// The case's parts as SHARPy defines them: each element's mass per unit length (the 6x6 in
/// B about the axis, constant along it) integrated over the element, each lumped mass at
/// its position off its node in the frame of the node's first element, its inertia about
/// its own cg.
fn case_parts(case: &SharpyCase) -> Vec<(f64, Vector3<f64>, Matrix3<f64>)> {
    let f = &case.fem;
    let mut parts = Vec::new();
    for k in 0..f.num_elem {
        let c = f.connectivities[k];
        let (xa, xb) = (
            Vector3::from(f.coordinates[c[0]]),
            Vector3::from(f.coordinates[c[1]]),
        );
        let l = (xb - xa).norm();
        let b = material(case, k);
        let mm = f.mass_db[f.elem_mass[k]];
        let m = mm[0][0];
        if m == 0.0 {
            continue;
        }
        // m skew(xi) is the lower-left block.
        let xi = Vector3::new(mm[5][1], mm[3][2], mm[4][0]) / m;
        let j_axis = Matrix3::from_fn(|i, j| mm[3 + i][3 + j]);
        let j_section =
            j_axis - (Matrix3::identity() * xi.norm_squared() - xi * xi.transpose()) * m;
        let t = (xb - xa) / l;
        // A uniform line of mass m L about its middle, and the sections' own inertia.
        let spread = (Matrix3::identity() - t * t.transpose()) * (m * l * l * l / 12.0);
        parts.push((
            m * l,
            (xa + xb) * 0.5 + b.transpose() * xi,
            b.transpose() * j_section * b * l + spread,
        ));
    }
    for (i, &n) in f.lumped_mass_nodes.iter().enumerate() {
        let k = f
            .connectivities
            .iter()
            .position(|c| c.contains(&n))
            .unwrap();
        let b = material(case, k);
        parts.push((
            f.lumped_mass[i],
            Vector3::from(f.coordinates[n])
                + b.transpose() * Vector3::from(f.lumped_mass_position[i]),
            b.transpose() * rows(&f.lumped_mass_inertia[i]) * b,
        ));
    }
    parts
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1e-12)
}

/// Shapes, connectivities, boundary conditions, the stiffness order and the delta vectors,
/// as the case-file documentation defines them.
#[test]
#[allow(clippy::needless_range_loop)] // i and j name the matrix's rows and columns
fn the_fem_fields_follow_sharpys_case_files() {
    let m = model(true);
    let case = case_of(&m);
    let f = &case.fem;
    // Two members of three elements sharing their root: 6 elements, 2 x 7 - 1 nodes.
    assert_eq!((f.num_node_elem, f.num_elem, f.num_node), (3, 6, 13));
    for (k, c) in f.connectivities.iter().enumerate() {
        let x = |i: usize| Vector3::from(f.coordinates[i]);
        // (first, last, middle): the middle node halfway.
        assert!(
            (x(c[2]) - (x(c[0]) + x(c[1])) * 0.5).norm() < 1e-12,
            "element {k}"
        );
        assert!((x(c[1]) - x(c[0])).norm() > 1.19, "element {k}");
    }
    assert_eq!(f.connectivities[0], [0, 2, 1]);
    assert_eq!(
        f.connectivities[3][0], 0,
        "the left wing starts on the shared root"
    );
    // One reference node (the clamp), -1 at both tips only.
    let ones: Vec<usize> = (0..13).filter(|&i| f.boundary_conditions[i] == 1).collect();
    assert_eq!(ones, vec![0]);
    let tips: Vec<usize> = (0..13)
        .filter(|&i| f.boundary_conditions[i] == -1)
        .collect();
    assert_eq!(tips, vec![f.connectivities[2][1], f.connectivities[5][1]]);
    assert_eq!(f.beam_number, vec![0, 0, 0, 1, 1, 1]);
    // The delta vector is e2 (toward the leading edge, -x here), on both wings.
    for d in &f.frame_of_reference_delta {
        for v in d {
            assert!((Vector3::from(*v) - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
        }
    }
    // The stiffness over (EA, GAy, GAz, GJ, EIy, EIz): an uncoupled section lands on the
    // diagonal in that order.
    let mut plain = model(true);
    for mem in &mut plain.members {
        for e in &mut mem.elements {
            e.stiffness = [
                [4.0e7, 0.0, 0.0, 0.0],
                [0.0, 3.0e4, 0.0, 0.0],
                [0.0, 0.0, 6.0e4, 0.0],
                [0.0, 0.0, 0.0, 9.0e5],
            ];
            e.shear = Some([2.0e6, 3.0e6]);
            e.shear_centre = None;
        }
    }
    let k = case_of(&plain).fem.stiffness_db[0];
    let want = [4.0e7, 2.0e6, 3.0e6, 3.0e4, 6.0e4, 9.0e5];
    for i in 0..6 {
        assert!(
            close(k[i][i], want[i], 1e-12),
            "{i}: {} against {}",
            k[i][i],
            want[i]
        );
        for j in 0..6 {
            if i != j {
                assert!(k[i][j].abs() < 1e-9 * want[i], "{i}{j}: {}", k[i][j]);
            }
        }
    }
    // The coupled section: symmetric, EA-EIz coupling where SHARPy's order puts it (F1-M3),
    // and the shear centre's twist-shear coupling at F2/F3-M1.
    let k = f.stiffness_db[0];
    for i in 0..6 {
        for j in 0..6 {
            assert!(close(k[i][j], k[j][i], 1e-12));
        }
    }
    assert!(close(k[0][5], -1.0e5, 1e-9), "EA-EIz coupling {}", k[0][5]);
    assert!(close(k[0][4], 2.0e5, 1e-9), "EA-EIy coupling {}", k[0][4]);
    assert!(k[1][3].abs() > 1.0 && k[2][3].abs() > 1.0);
}

/// The case's mass, centre of gravity and inertia, integrated as SHARPy defines its mass
/// per unit length and lumped masses, are the model's, for an even spread and for mass
/// bunched off an element's middle (the centre of gravity along the element is kept too).
#[test]
fn the_cases_mass_properties_are_the_models() {
    for even in [true, false] {
        let m = model(even);
        let case = case_of(&m);
        let (mw, cw, jw) = properties(&model_parts(&m));
        let (mg, cg, jg) = properties(&case_parts(&case));
        assert!(close(mg, mw, 1e-12), "even {even}: mass {mg} against {mw}");
        assert!(
            (cg - cw).norm() < 1e-12 * cw.norm().max(1.0),
            "even {even}: cg {cg} against {cw}"
        );
        assert!(
            (jg - jw).norm() < 1e-10 * jw.norm(),
            "even {even}: inertia\n{jg}\nagainst\n{jw}"
        );
        // A lumped mass's matrix as SHARPy builds it: [m I, -m skew(r); m skew(r), J + m skew(r)^T skew(r)]
        // is the rigid body's about the node: check the tip's against the model's.
        let f = &case.fem;
        let r = Vector3::from(f.lumped_mass_position[0]);
        let j =
            rows(&f.lumped_mass_inertia[0]) + skew(&r).transpose() * skew(&r) * f.lumped_mass[0];
        let node = m.node(4).unwrap();
        let fr = rows(&node.frame);
        let c = fr.transpose() * Vector3::new(0.02, 0.1, -0.03);
        let want = fr.transpose()
            * rows(&[[0.01, 0.002, 0.0], [0.002, 0.03, 0.0], [0.0, 0.0, 0.035]])
            * fr
            + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * 1.5;
        let b = material(&case, 2);
        assert!(
            (b.transpose() * j * b - want).norm() < 1e-12,
            "tip mass about its node"
        );
    }
}

fn hz(m: &BeamModel) -> Vec<f64> {
    fem2beam::beam::modal::modes(m, 1.0, 10)
        .unwrap()
        .1
        .iter()
        .map(|x| x.frequency_hz)
        .collect()
}

fn worst(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}

/// The case read back is the model: an even spread exactly (its four Gauss slices are what
/// the read-back lays), the shear-rigid elements within the rigid shear's share; mass
/// bunched off the middle moves the frequencies by what spreading it costs, which the
/// export prints.
#[test]
fn the_case_reads_back_to_the_models_frequencies() {
    let m = model(true);
    let case = case_of(&m);
    let text = case.to_json();
    let back = model_of_case(&SharpyCase::from_json(&text).unwrap()).unwrap();
    let (want, got) = (hz(&m), hz(&back));
    assert!(worst(&got, &want) < 1e-6, "{got:?} against {want:?}");
    assert!(close(back.total_mass(), m.total_mass(), 1e-12));
    let bunched = model(false);
    let (want, got) = (
        hz(&bunched),
        hz(&model_of_case(&case_of(&bunched)).unwrap()),
    );
    let w = worst(&got, &want);
    println!(
        "one heavy slice per element at 0.35 L, spread evenly: frequencies move by up to {:.3}%",
        100.0 * w
    );
    assert!(
        w > 1e-6 && w < 0.1,
        "spreading one slice moves the frequencies by {w}"
    );
}

/// Our samples' beams (a clamped box, a swept wing with its winglet tied on) read back to
/// their frequencies, and a model SHARPy's FEM file cannot hold is refused by name.
#[test]
fn our_samples_survive_and_the_unholdable_is_named() {
    let dir = env!("CARGO_MANIFEST_DIR");
    for name in ["box_beam/beam_21.json", "swept_wing/beam_40-7.json"] {
        let text = std::fs::read_to_string(format!("{dir}/tests/data/golden/{name}")).unwrap();
        let m = BeamModel::from_json(&text).unwrap();
        let back = model_of_case(&case_of(&m)).unwrap();
        let (want, got) = (hz(&m), hz(&back));
        assert!(
            worst(&got, &want) < 1e-5,
            "{name}: {got:?} against {want:?}"
        );
    }
    let mut m = model(true);
    m.constraints.push(Constraint::Pinned { node: 1003 });
    let e = sharpy_structure(&m).unwrap_err();
    assert!(matches!(e, SharpyError::Constraint(_)), "{e}");
    assert!(e.to_string().contains("node 1003 is pinned"), "{e}");
    let mut m = model(true);
    m.constraints.push(Constraint::Clamped { node: 4 });
    assert!(sharpy_structure(&m)
        .unwrap_err()
        .to_string()
        .contains("2 clamped nodes"));
    // A clamp on a node the model does not have (the fuzzer's find): an error, not a panic.
    let mut m = model(true);
    m.constraints[0] = Constraint::Clamped { node: 5555 };
    assert!(sharpy_structure(&m).is_err());
    // A negative mass per length is an error, not a massless element.
    let mut case = case_of(&model(true));
    case.fem.mass_db[1][0][0] = -1.0;
    let e = model_of_case(&case).unwrap_err().to_string();
    assert!(
        e.contains("element 1: its mass per length is negative"),
        "{e}"
    );
    // A file whose arrays disagree with its counts is not read.
    let mut case = case_of(&model(true));
    case.fem.beam_number.pop();
    let e = SharpyCase::from_json(&case.to_json()).unwrap_err();
    assert!(
        e.to_string().contains("beam_number has 5 rows, not 6"),
        "{e}"
    );
}

/// Both wings' aero file: a 0.5 chord with the beam at 35%, twisted from 4 degrees nose up at
/// the root to 2 degrees nose down at the tip.
const TWISTED: &str = r#"
[body]
forward = [-1.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]
[[surface]]
member = "right"
chord = 0.5
axis = 0.35
twist = [[0.0, 4.0], [3.6, -2.0]]
[[surface]]
member = "left"
chord = 0.5
axis = 0.35
twist = [[0.0, 4.0], [3.6, -2.0]]
"#;

/// SHARPy's strip of each element node (aerogrid.py's generate_strip, re-derived: the chord
/// along the material y from -a c to (1 - a) c, turned about x by the twist, then about z
/// so that its first point faces the stream) is the aero file's section: leading edge `axis`
/// chords ahead of the node along e2, pitched nose up by the twist, on both wings.
#[test]
fn sharpys_strips_are_the_aero_files_sections() {
    let m = model(true);
    let aero = AeroFile::parse(TWISTED, "test").unwrap();
    let s = sharpy_structure(&m).unwrap();
    let (a, _) = sharpy_aero(&m, &aero, &s, 6).unwrap();
    let stream = Vector3::new(1.0, 0.0, 0.0);
    let f = &s.fem;
    for k in 0..f.num_elem {
        let b = rows(&{
            let r = s.frames[k];
            std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)]))
        });
        for j in 0..3 {
            let n = f.connectivities[k][j];
            let (c, ea, tw) = (a.chord[k][j], a.elastic_axis[k][j], a.twist[k][j]);
            // In B: the strip's ends before the turns.
            let first = Vector3::new(0.0, -ea * c, 0.0);
            let last = Vector3::new(0.0, (1.0 - ea) * c, 0.0);
            let rx = Matrix3::new(
                1.0,
                0.0,
                0.0,
                0.0,
                tw.cos(),
                -tw.sin(),
                0.0,
                tw.sin(),
                tw.cos(),
            );
            // The turn about z that puts y along the stream's projection: here the stream
            // is normal to the span, so y (toward the leading edge) turns half round.
            let y_b = b.row(1).transpose();
            let z_b = b.row(2).transpose();
            let angle = z_b.dot(&stream.cross(&y_b)).atan2(stream.dot(&y_b));
            let rz = Matrix3::new(
                (-angle).cos(),
                -(-angle).sin(),
                0.0,
                (-angle).sin(),
                (-angle).cos(),
                0.0,
                0.0,
                0.0,
                1.0,
            );
            let x = Vector3::from(f.coordinates[n]);
            let le = x + b.transpose() * (rz * rx * first);
            let te = x + b.transpose() * (rz * rx * last);
            // The aero file's section: leading edge 0.35 c ahead (-x), the chord pitched
            // nose up (leading edge up) by the twist at the node's station.
            let station = (x.y).abs();
            let twist = (4.0 - 6.0 * station / 3.6f64).to_radians();
            let ahead = Vector3::new(-twist.cos(), 0.0, twist.sin());
            let want_le = x + ahead * (0.35 * 0.5);
            let want_te = x - ahead * (0.65 * 0.5);
            assert!(
                (le - want_le).norm() < 1e-12,
                "element {k} node {j}: LE {le} against {want_le}"
            );
            assert!(
                (te - want_te).norm() < 1e-12,
                "element {k} node {j}: TE {te} against {want_te}"
            );
        }
    }
    assert_eq!(a.surface_distribution, vec![0, 0, 0, 1, 1, 1]);
    assert_eq!(a.surface_m, vec![6, 6]);
    assert!(a.aero_node.iter().all(|&x| x));
}

/// `fem2beam export --to sharpy` writes the case and the script beside it, says what it did
/// not write and what the case costs; a model it cannot hold leaves nothing behind.
#[test]
fn the_export_command_writes_the_case_and_its_script() {
    let dir = tempfile::tempdir().unwrap();
    let root = env!("CARGO_MANIFEST_DIR");
    let out = dir.path().join("swept.json");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args([
            "export",
            &format!("{root}/tests/data/golden/swept_wing/beam_40-7.json"),
        ])
        .args([
            "--to",
            "sharpy",
            "--aero",
            &format!("{root}/nastran_samples/swept_wing/aero.toml"),
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "{said}");
    assert!(
        said.contains("45 elements of three nodes, 91 nodes"),
        "{said}"
    );
    assert!(
        said.contains("control surfaces not written: aileron"),
        "{said}"
    );
    assert!(said.contains("within 0.001%"), "{said}");
    let case = SharpyCase::from_json(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(case.case, "swept");
    assert_eq!(case.aero.as_ref().unwrap().surface_m.len(), 2);
    // With --wtmass, the masses SHARPy takes: the model's (weights) times WTMASS.
    let heavy = dir.path().join("swept_wtmass.json");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args([
            "export",
            &format!("{root}/tests/data/golden/swept_wing/beam_40-7.json"),
        ])
        .args(["--to", "sharpy", "--wtmass", "0.25", "--out"])
        .arg(&heavy)
        .output()
        .unwrap();
    assert!(run.status.success());
    assert!(String::from_utf8_lossy(&run.stdout).contains("multiplied by WTMASS 0.25"));
    let scaled = SharpyCase::from_json(&std::fs::read_to_string(&heavy).unwrap()).unwrap();
    for (a, b) in scaled.fem.lumped_mass.iter().zip(&case.fem.lumped_mass) {
        assert!(close(*a, 0.25 * b, 1e-12), "{a} against {b}");
    }
    let script = std::fs::read_to_string(dir.path().join("fem2beam_sharpy_h5.py")).unwrap();
    assert!(script.starts_with("#!/usr/bin/env python3"));
    // Where a Python with h5py is named, the script makes the two files SHARPy reads.
    if let Ok(python) = std::env::var("FEM2BEAM_PYTHON") {
        let made = std::process::Command::new(&python)
            .arg(dir.path().join("fem2beam_sharpy_h5.py"))
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            made.status.success(),
            "{}",
            String::from_utf8_lossy(&made.stderr)
        );
        assert!(
            dir.path().join("swept.fem.h5").exists() && dir.path().join("swept.aero.h5").exists()
        );
    }
    // A pinned tip: refused by name, nothing written.
    let mut m = model(true);
    m.constraints.push(Constraint::Pinned { node: 1003 });
    let model_path = dir.path().join("pinned.json");
    std::fs::write(&model_path, m.to_json()).unwrap();
    let bad = dir.path().join("pinned_case.json");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .arg("export")
        .arg(&model_path)
        .args(["--to", "sharpy", "--out"])
        .arg(&bad)
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&run.stdout);
    assert_eq!(run.status.code(), Some(1), "{said}");
    assert!(said.contains("node 1003 is pinned"), "{said}");
    assert!(!bad.exists());
}

/// A position-weighted sum of a field's numbers: the case's fingerprint.
fn fingerprint(values: impl Iterator<Item = f64>) -> f64 {
    values
        .enumerate()
        .map(|(i, v)| v * (1.0 + (i as f64 * 0.618).sin()))
        .sum()
}

fn fingerprints(case: &SharpyCase) -> [f64; 6] {
    let f = &case.fem;
    [
        fingerprint(f.coordinates.iter().flatten().cloned()),
        fingerprint(f.stiffness_db.iter().flatten().flatten().cloned()),
        fingerprint(f.mass_db.iter().flatten().flatten().cloned()),
        fingerprint(
            f.frame_of_reference_delta
                .iter()
                .flatten()
                .flatten()
                .cloned(),
        ),
        fingerprint(f.lumped_mass_position.iter().flatten().cloned()),
        fingerprint(f.lumped_mass_inertia.iter().flatten().flatten().cloned()),
    ]
}

/// SHARPy itself on the case: SHARPy 2.4 (the ic-sharpy wheel from PyPI, its xbeam library),
/// BeamLoader then Modal (use_undamped_modes, no rigid-body modes), run on 2026-12-24 on the
/// case this writer made of the two wings of 24 elements each (tests/data/sharpy/README.md
/// says how). Its frequencies against the beam solver's on the model: the first eight
/// within 2e-4, the ninth and tenth (in-plane, where SHARPy's quadratic elements and the
/// beam solver's differ most) within 2e-3; at 12 elements a wing the ninth differed by 0.53%,
/// at 24 by 0.13%, the two element formulations converging on each other. The fingerprint
/// says the case is still the one SHARPy solved.
#[test]
fn sharpy_finds_the_models_frequencies() {
    const SHARPY_HZ: [f64; 10] = [
        4.733_360_011_103_715_5,
        4.733_361_036_589_92,
        18.538_901_374_080_428,
        18.538_903_462_808_34,
        20.895_089_826_902_66,
        20.895_090_079_178_4,
        29.331_020_858_263_713,
        29.331_021_379_566_34,
        62.102_476_502_974_84,
        62.102_476_571_713_09,
    ];
    const CASE: [f64; 6] = [
        -0.094_425_458_856_862_93,
        3_980_356_754_308.559,
        390.793_754_585_996_6,
        -144.720_129_808_034_84,
        0.289_329_181_619_570_8,
        0.139_262_731_055_235_5,
    ];
    let m = model_of(24, true);
    let case = case_of(&m);
    let got = fingerprints(&case);
    for (k, (g, w)) in got.iter().zip(CASE).enumerate() {
        assert!(
            close(*g, w, 1e-9),
            "field {k}: the case is not the one SHARPy solved ({g:e} against {w:e}); run SHARPy on it again"
        );
    }
    let ours = hz(&m);
    for (k, (o, s)) in ours.iter().zip(SHARPY_HZ).enumerate() {
        let tol = if k < 8 { 2e-4 } else { 2e-3 };
        assert!(
            ((o - s) / s).abs() < tol,
            "mode {}: the beam solver's {o} Hz against SHARPy's {s} Hz",
            k + 1
        );
    }
}

/// SHARPy's steady UVLM on the case with its aerodynamics file: SHARPy 2.4 (BeamLoader,
/// AerogridLoader with its aligned grid and a straight horseshoe wake, StaticUvlm, rho 1.225,
/// 10 m/s along x), run on 2026-12-24 on the two wings of 24 elements each with [`TWISTED`]
/// and 8 uniform chordwise panels: total force 24.4935042 N up and 0.225588763 N along the
/// stream, CL 0.111082 and CDi 0.0010231 on Sref 3.6. fem2beam's lattice of the same model
/// and aero file (its AVL export, 8 cosine panels along the chord and 2 between nodes, as
/// SHARPy's two per element) gives both within 0.3%: the twist's sign and the beam's place
/// along the chord reach SHARPy as the aero file means them (a twist of the wrong sense would
/// give the opposite lift).
#[test]
fn sharpys_uvlm_lifts_as_our_lattice() {
    use fem2beam::aero::avl_out::{avl_file, AvlOptions};
    use fem2beam::aero::vlm::{self, Flight, Lattice};
    const SHARPY_CL: f64 = 0.111_081_651_914_456_97;
    const SHARPY_CDI: f64 = 0.001_023_078_289_252_932_3;
    let m = model_of(24, true);
    let aero = AeroFile::parse(TWISTED, "test").unwrap();
    let s = sharpy_structure(&m).unwrap();
    let (a, _) = sharpy_aero(&m, &aero, &s, 8).unwrap();
    // The case SHARPy solved (its aero datasets' fingerprint).
    let got = [
        fingerprint(a.chord.iter().flatten().cloned()),
        fingerprint(a.twist.iter().flatten().cloned()),
        fingerprint(a.elastic_axis.iter().flatten().cloned()),
    ];
    for (g, w) in got.iter().zip(AERO_FINGERPRINT) {
        assert!(
            close(*g, w, 1e-9),
            "the aero case is not the one SHARPy solved: {g:e} against {w:e}"
        );
    }
    let o = AvlOptions {
        chord_panels: 8,
        span_panels: 2,
        mirror: false,
    };
    let file = avl_file(&m, &aero, &o).unwrap();
    let flight = Flight {
        alpha_deg: 0.0,
        beta_deg: 0.0,
    };
    let ours = vlm::solve(
        &Lattice::new(&file.surfaces).unwrap(),
        &file.reference,
        &flight,
    )
    .unwrap();
    assert!((file.reference.area - 3.6).abs() < 1e-12);
    assert!(
        ((ours.cl - SHARPY_CL) / SHARPY_CL).abs() < 3e-3,
        "CL {} against SHARPy's {SHARPY_CL}",
        ours.cl
    );
    assert!(
        ((ours.cdi - SHARPY_CDI) / SHARPY_CDI).abs() < 3e-3,
        "CDi {} against SHARPy's {SHARPY_CDI}",
        ours.cdi
    );
}

const AERO_FINGERPRINT: [f64; 3] = [
    72.164_237_159_807_91,
    -0.009_827_024_383_348_107,
    50.514_966_011_865_55,
];

/// Not a check: writes the cases SHARPy was run on into the folder FEM2BEAM_SHARPY_DUMP
/// names (the two wings of 12 and 24 elements each) and prints their beam solver
/// frequencies and fingerprints (tests/data/sharpy/README.md).
#[test]
#[ignore = "a tool: FEM2BEAM_SHARPY_DUMP=DIR cargo test --release --test export_sharpy -- --ignored"]
fn dump_the_cases_sharpy_solves() {
    let dir = std::env::var("FEM2BEAM_SHARPY_DUMP").expect("FEM2BEAM_SHARPY_DUMP names a folder");
    for n in [12, 24] {
        let m = model_of(n, true);
        let mut case = case_of(&m);
        case.case = format!("two_wings_{n}");
        std::fs::write(format!("{dir}/two_wings_{n}.json"), case.to_json()).unwrap();
        std::fs::write(format!("{dir}/two_wings_{n}_model.json"), m.to_json()).unwrap();
        println!("{n}: {:?} {:?}", hz(&m), fingerprints(&case));
    }
}
