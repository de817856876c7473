//! `fem2beam aero`'s method (issue 6; the dissertation's Section 2.5) on the Goland wing as
//! a beam model: the lattice laid out from the beam is the lattice itself, the corrections
//! meet the reference at every angle and keep each region's shape, and the aero file written
//! flies: trim's strips at the design angle carry the corrected coefficients.

#[path = "common/goland.rs"]
mod goland;

use std::path::Path;

use fem2beam::aero::distribution::distribute;
use fem2beam::aero::recipe;
use fem2beam::aero::vlm::{solve, Flight, Lattice, Reference, Section, Spacing, Surface};

const SEMISPAN: f64 = 6.096;
const CHORD: f64 = 1.8288;

/// A recipe on the 20-element Goland wing, with the NACA 0012 polar of Table D.3 and the
/// given extra TOML (reference data, regions); written with the model into `dir`.
fn setup(dir: &Path, extra: &str) -> std::path::PathBuf {
    std::fs::write(dir.join("goland.json"), goland::goland(20).to_json()).unwrap();
    let polar = Path::new(env!("CARGO_MANIFEST_DIR")).join("airfoils/xhale/naca0012_re150k.tsv");
    let text = format!(
        r#"model = "goland.json"
alpha = [-4.0, -2.0, 0.0, 2.0, 4.0, 6.0]
design_alpha = 2.0
symmetric = true
{extra}
[[surface]]
member = "wing"
chord = {CHORD}
axis = 0.33
[[surface.airfoil]]
at = 0.0
polar = ["{}"]

[vlm]
chord_panels = 4
chord_spacing = "uniform"
span_panels = 2
"#,
        polar.display()
    );
    let p = dir.join("recipe.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn run(
    extra: &str,
) -> (
    fem2beam::aero::distribution::Distribution,
    tempfile::TempDir,
) {
    let dir = tempfile::tempdir().unwrap();
    let loaded = recipe::load(&setup(dir.path(), extra)).unwrap();
    let d = distribute(&loaded, &goland::goland(20)).unwrap();
    (d, dir)
}

/// The lattice laid out from the beam's nodes (sections at the nodes, 2 strips per
/// element) is the lattice of the same rectangular wing laid out directly (40 uniform
/// strips on the semispan, mirrored): the same CL at every angle, to round-off, once the
/// strip forces have been gathered onto the nodes. Checked against the lattice itself,
/// whose own answers are checked against AVL and aerosandbox in tests/vlm.rs.
#[test]
fn the_beam_lattice_is_the_lattice_of_the_planform() {
    let (d, _dir) = run("lift = \"vlm\"");
    let wing = Surface {
        name: "wing".into(),
        sections: [0.0, SEMISPAN]
            .iter()
            .map(|&y| Section {
                leading_edge: [-0.33 * CHORD, y, 0.0],
                chord: CHORD,
                incidence_deg: 0.0,
            })
            .collect(),
        span_panels: 40,
        span_spacing: Spacing::Uniform,
        chord_panels: 4,
        chord_spacing: Spacing::Uniform,
        mirror: true,
        camber: vec![],
    };
    let lattice = Lattice::new(&[wing]).unwrap();
    assert_eq!(d.lattice_panels, lattice.panels.len());
    let r = Reference {
        area: 2.0 * SEMISPAN * CHORD,
        chord: CHORD,
        span: 2.0 * SEMISPAN,
        point: [0.0; 3],
    };
    for a in &d.angles {
        let s = solve(
            &lattice,
            &r,
            &Flight {
                alpha_deg: a.alpha_deg,
                beta_deg: 0.0,
            },
        )
        .unwrap();
        let ours = a.vlm_totals.unwrap().cl;
        eprintln!("alpha {}: CL {ours:.8} against {:.8}", a.alpha_deg, s.cl);
        assert!((ours - s.cl).abs() < 1e-12, "{ours} against {}", s.cl);
    }
}

/// A synthetic reference table (the test checks the implementation of eqs. 2.5-2.11, as
/// issue 6 asks, not aerodynamics): after correction the aircraft's CL, CD and CM equal the
/// table at every angle to round-off; eta is CL_ref over the lattice's CL (an unswept wing's
/// drag adds no lift); within each of the two regions every node's drag and moment about
/// the axis (with the scaled lift) are scaled alike (the shape is kept). At 0 deg the
/// symmetric wing carries neither lift nor moment, which eqs. 2.9 and 2.7 cannot scale:
/// that angle's drag is corrected, its lift and moment reported as not.
#[test]
fn corrections_meet_the_reference_and_keep_each_region_shape() {
    let reference = "lift = \"vlm\"
[reference]
area = 22.296
chord = 1.8288
point = [0.0, 0.0, 0.0]
table = [[-4.0, -0.30, 0.030, 0.040], [-2.0, -0.14, 0.022, 0.021], [0.0, 0.0, 0.020, 0.002],
         [2.0, 0.16, 0.023, -0.018], [4.0, 0.31, 0.031, -0.037], [6.0, 0.44, 0.045, -0.055]]

[[region]]
name = \"inboard\"
member = \"wing\"
from = 0.0
to = 3.048

[[region]]
name = \"outboard\"
member = \"wing\"
from = 3.048
to = 6.096
";
    let (d, _dir) = run(reference);
    for a in &d.angles {
        let r = a.reference.unwrap();
        let (t, b) = (a.after_totals, a.before_totals);
        eprintln!(
            "alpha {}: CL {:.6} -> {:.6}, CD {:.6} -> {:.6}, CM {:.6} -> {:.6} (eta {:?})",
            a.alpha_deg, b.cl, t.cl, b.cd, t.cd, b.cm, t.cm, a.eta
        );
        assert!((t.cd - r.cd).abs() < 1e-12, "CD {} against {}", t.cd, r.cd);
        if a.alpha_deg == 0.0 {
            assert!(a.warnings.iter().any(|w| w.contains("eta")));
            assert!(a.warnings.iter().any(|w| w.contains("moment")));
            continue;
        }
        assert!((t.cl - r.cl).abs() < 1e-12, "CL {} against {}", t.cl, r.cl);
        let eta = a.eta.unwrap();
        assert!((eta - r.cl / a.vlm_totals.unwrap().cl).abs() < 1e-9 * eta.abs());
        assert!((t.cm - r.cm).abs() < 1e-12, "CM {} against {}", t.cm, r.cm);
        for range in [0..=10, 10..=20] {
            let ratio = |k: usize| a.after.cd[k] / a.before.cd[k];
            // The moment about the axis, with the scaled lift, before and after eq. 2.8.
            let axis = |cm: f64, k: usize| cm + (0.33 - 0.25) * a.after.cl[k];
            let m_ratio = |k: usize| axis(a.after.cm[k], k) / axis(a.before.cm[k], k);
            let (r0, m0) = (ratio(*range.start()), m_ratio(*range.start()));
            for k in range {
                assert!((ratio(k) / r0 - 1.0).abs() < 1e-9);
                assert!((m_ratio(k) / m0 - 1.0).abs() < 1e-9);
            }
        }
    }
}

/// The aero file written flies: read back by the aero file reader and trimmed at the design
/// angle (2 deg, fixed) at 1 m/s (the Goland wing barely bends), trim's strips carry each
/// node's corrected lift coefficient within its fitted law's misfit (the recipe's lattice
/// lift is linear, so within 1e-6) and its corrected drag exactly.
#[test]
fn the_aero_file_written_gives_trim_the_corrected_coefficients() {
    use fem2beam::aero::aero_file::AeroFile;
    use fem2beam::aero::fitted_file::aero_file;
    use fem2beam::aeroelastic::trim::{trim, Flight as TrimFlight, TrimSetup};
    let dir = tempfile::tempdir().unwrap();
    let loaded = recipe::load(&setup(dir.path(), "lift = \"vlm\"")).unwrap();
    let model = goland::goland(20);
    let d = distribute(&loaded, &model).unwrap();
    let text = aero_file(&loaded.recipe, &d, "the test").unwrap();
    let aero = AeroFile::parse(&text, "written").unwrap();
    // Written by serde and read back, every node's law is the same number to the bit.
    for (k, n) in d.nodes.iter().enumerate() {
        let s = aero.surface.iter().find(|s| s.member == n.member).unwrap();
        assert_eq!(s.lift_slope.at(n.station), d.laws[k].lift_slope, "node {k}");
        assert_eq!(s.alpha0.at(n.station), d.laws[k].alpha0_deg, "node {k}");
        assert_eq!(s.cm0.at(n.station), d.laws[k].cm0, "node {k}");
        assert_eq!(s.cd0.at(n.station), d.laws[k].cd0, "node {k}");
    }
    let t = trim(
        &model,
        &aero,
        &TrimFlight {
            speed: 1.0,
            density: 1.225,
            gravity: 0.0,
            wtmass: 1.0,
        },
        &TrimSetup {
            controls: vec![],
            thrust_node: None,
            roll_controls: vec![],
            yaw_controls: vec![],
            alpha: Some(2f64.to_radians()),
            delta: None,
            thrust: None,
            flight_path: Default::default(),
            nonlinear: false,
        },
    )
    .unwrap();
    let design = d.angles.iter().find(|a| a.alpha_deg == 2.0).unwrap();
    for (k, s) in t.strips.iter().enumerate() {
        let want = design.after.cl[k];
        assert!(
            (s.cl - want).abs() < 1e-6 + d.laws[k].misfit,
            "node {}: trim's cl {} against {want}",
            s.node,
            s.cl
        );
        assert!((s.cd - design.after.cd[k]).abs() < 1e-15);
    }
}

/// Bad recipes are refused with the file named and what is wrong.
#[test]
fn bad_recipes_name_the_file_and_the_fault() {
    let dir = tempfile::tempdir().unwrap();
    let p = setup(dir.path(), "lift = \"vlm\"");
    let good = std::fs::read_to_string(&p).unwrap();
    for (from, to, says) in [
        ("design_alpha = 2.0", "design_alpha = 9.0", "design_alpha"),
        ("alpha = [-4.0, -2.0,", "alpha = [-2.0, -4.0,", "increase"),
        (
            "at = 0.0\npolar = [",
            "at = 0.0\npolar = [\"missing.txt\", ",
            "missing.txt",
        ),
        ("lift = \"vlm\"", "lift = \"strip\"", "lift"),
        ("chord_panels = 4", "chord_panels = 0", "panel"),
    ] {
        assert!(good.contains(from), "{from}");
        std::fs::write(&p, good.replace(from, to)).unwrap();
        let e = recipe::load(&p)
            .err()
            .unwrap_or_else(|| panic!("{to} was accepted"));
        assert!(e.contains("recipe.toml") || e.contains(says), "{e}");
        assert!(e.contains(says), "{to}: {e}");
    }
    // An angle beyond the polar (Table D.3 ends at 12 deg) is named with its node.
    std::fs::write(&p, good.replace("6.0]\n", "16.0]\n")).unwrap();
    let loaded = recipe::load(&p).unwrap();
    let e = distribute(&loaded, &goland::goland(20)).err().unwrap();
    assert!(e.contains("node") && e.contains("outside the polar"), "{e}");
}

/// The whole path from a beam model to the lattice's lift on a swept, tapered wing: the
/// swept_wing sample's 30-node wing (its sections normal to the 27-deg-swept 40% line),
/// laid out streamwise through its nodes (4 strips per element, 8 cosine-spaced chordwise
/// panels, mirrored), against aerosandbox 4.2.10's VortexLatticeMethod on the same
/// streamwise planform (root chord 1105.464 with its leading edge at x = -64.716, tip chord
/// 552.732 at (1529.613, 2673.020, 0); 116 uniform spanwise x 8 cosine chordwise panels,
/// S = 4.5e6 mm^2; run here on 2026-12-12): CL 0.1428659 at 2 deg. Within 1e-4.
#[test]
fn a_swept_beam_wing_lifts_as_aerosandbox_says() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let sample = Path::new(env!("CARGO_MANIFEST_DIR")).join("nastran_samples/swept_wing");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .arg("reduce")
        .arg(sample.join("fem2beam.toml"))
        .arg("--out")
        .arg(d)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let polar = Path::new(env!("CARGO_MANIFEST_DIR")).join("airfoils/xhale/naca0012_re150k.tsv");
    let text = format!(
        r#"model = "beam_30-6.json"
alpha = [0.0, 2.0]
symmetric = true
[[surface]]
member = "wing"
chord = [[0.0, 1000.0], [3000.0, 500.0]]
axis = 0.40
[[surface.airfoil]]
at = 0.0
polar = ["{}"]
[vlm]
chord_panels = 8
chord_spacing = "cosine"
span_panels = 4
[body]
forward = [-1.0, 0.0, 0.0]
up = [0.0, 0.0, 1.0]
"#,
        polar.display()
    );
    let p = d.join("recipe.toml");
    std::fs::write(&p, text).unwrap();
    let loaded = recipe::load(&p).unwrap();
    let model = fem2beam_converters::BeamModel::from_json(
        &std::fs::read_to_string(d.join("beam_30-6.json")).unwrap(),
    )
    .unwrap();
    let dist = distribute(&loaded, &model).unwrap();
    let cl = dist.angles[1].vlm_totals.unwrap().cl;
    eprintln!("CL {cl:.7} against aerosandbox's 0.1428659");
    assert!((cl / 0.1428659 - 1.0).abs() < 1e-4, "{cl}");
}

/// A mean line named in the recipe reaches the lattice: with `camber = "naca2412"` the
/// Goland wing's nodes fit a zero-lift angle near thin-airfoil theory's -2.077 deg (the
/// thin-airfoil integral over the 2412 mean line); tests/vlm.rs shows the lattice's own 2%
/// excess at aspect ratio 10, and this wing's is 6.7: the middle node within 5%. Without
/// it, zero within 0.01 deg (the lattice's lift is a sine of the angle, which a line fitted
/// over -4 to 6 deg meets slightly off zero).
#[test]
fn the_recipe_camber_sets_the_nodes_zero_lift_angle() {
    let dir = tempfile::tempdir().unwrap();
    let p = setup(dir.path(), "lift = \"vlm\"");
    let text = std::fs::read_to_string(&p).unwrap().replace(
        "naca0012_re150k.tsv\"]\n",
        "naca0012_re150k.tsv\"]\ncamber = \"naca2412\"\n",
    );
    std::fs::write(&p, text).unwrap();
    let d = distribute(&recipe::load(&p).unwrap(), &goland::goland(20)).unwrap();
    let mid = d.laws[10].alpha0_deg;
    eprintln!(
        "alpha0 at mid-span {mid:.4} deg, root {:.4}",
        d.laws[0].alpha0_deg
    );
    assert!((mid / -2.077 - 1.0).abs() < 0.05, "{mid}");
    let (flat, _dir) = run("lift = \"vlm\"");
    assert!(flat.laws.iter().all(|l| l.alpha0_deg.abs() < 0.01));
}

/// A member that runs along the stream (here the Goland wing seen with the body's forward
/// axis along its span) has no span to lift over: the lattice refuses it by name.
#[test]
fn a_member_along_the_stream_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let p = setup(
        dir.path(),
        "lift = \"vlm\"\n[body]\nforward = [1.0, 0.0, 0.0]\nup = [0.0, 0.0, 1.0]\n",
    );
    let e = distribute(&recipe::load(&p).unwrap(), &goland::goland(20)).expect_err("refused");
    assert!(
        e.contains("member wing") && e.contains("along the stream"),
        "{e}"
    );
}
