//! The swept_wing sample (tools/make_swept_wing.py): a tapered, swept wing box with spar caps,
//! an aileron on hinges and actuator rods, NSM, payload masses and a canted winglet as a
//! second member, reduced at four node sets and validated against its built-up model (issue
//! 5's criteria, the dissertation's Tables 2.1-2.3). The reference is the built-up model as
//! fem2beam solves it, whose solver is checked against NASTRAN in tests/corpus.rs.

mod common;

use std::process::Command;

/// `fem2beam validate RECIPE` into `dir`: its JSON and its printed report.
fn validate(recipe: &std::path::Path, dir: &std::path::Path) -> (serde_json::Value, String) {
    let json = dir.join("v.json");
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["validate", recipe.to_str().unwrap(), "--out"])
        .arg(dir)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (common::read_json(&json), stdout.to_string())
}

fn validation() -> (serde_json::Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let v = validate(&common::sample("swept_wing/fem2beam.toml"), dir.path());
    // Span and mode-shape plots for both members.
    for f in [
        "wing_span_torsion_moment.svg",
        "winglet_span_vertical_force.svg",
        "wing_20-5_mode1.svg",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    v
}

#[test]
fn swept_wing_beam_models_match_the_built_up_model() {
    let (v, stdout) = validation();
    // The wing is meshed in 100 mm bays: 30 evenly spaced nodes (103 mm apart) are the most
    // that fit, and the 40-node set (77 mm) is crowded and says so, as the dissertation's
    // X-56A sets do (Section 2.3.2: elements 3% of the semispan, 30 nodes the most).
    let crowded: Vec<&str> = stdout
        .lines()
        .filter(|l| l.contains("less than one full column"))
        .collect();
    assert_eq!(crowded.len(), 1, "{stdout}");
    assert!(
        crowded[0].contains("member wing: 40 nodes"),
        "{}",
        crowded[0]
    );
    let sets = v["validations"].as_array().unwrap();
    let names: Vec<&str> = sets.iter().map(|s| s["set"].as_str().unwrap()).collect();
    assert_eq!(names, ["10-4", "20-5", "30-6", "40-7"]);
    for s in sets {
        let set = s["set"].as_str().unwrap();
        // Tip displacement and twist: issue 5 asks under 1% for the 20- and 30-node sets;
        // measured at most 0.81% and 0.74% (every member, every load), 1.10% and 0.73% at
        // 10 and 40 nodes. Nodes on the ribs (11, every 300 mm) or on every section (31)
        // give 0.88% and 0.64%: a node between two sections reads what one on a section
        // does. (When one fit over both sections' grids took part of the chord slope for the
        // rotation, these were 0.52%, 0.24%, 0.23% and 0.43%, by a share that changed with
        // where the nodes fell.)
        let tip_bound = if set == "10-4" { 0.015 } else { 0.01 };
        for m in s["members"].as_array().unwrap() {
            for t in m["tip"].as_array().unwrap() {
                let e = t["error"].as_f64().unwrap();
                assert!(e.abs() < tip_bound, "set {set}, {}: {t}", m["member"]);
            }
        }
        // Mass within 0.1% and CG within 1% of the root chord (1000 mm): the slices carry
        // every mass of the deck at its place, so both agree to round-off.
        let mass = &s["mass"];
        let (mb, md) = (
            mass["beam_mass"].as_f64().unwrap(),
            mass["deck_mass"].as_f64().unwrap(),
        );
        assert!((mb - md).abs() < 1e-9 * md, "{mass}");
        for k in 0..3 {
            let (a, b) = (
                mass["beam_cg"][k].as_f64().unwrap(),
                mass["deck_cg"][k].as_f64().unwrap(),
            );
            assert!((a - b).abs() < 1e-6 * 1000.0, "{mass}");
        }
        // The first four modes pair one to one with MAC above 0.99. Issue 5 asks frequency
        // errors under 2% for the 20- and 30-node sets: measured at most 0.87% over the first
        // three modes (-2.65% at 10 nodes, its third mode; +1.60% with 11 nodes on the
        // ribs). The fourth, torsion with the aileron, is +1.57%, +1.97% and +2.04% at 20, 30
        // and 40 nodes: the beam carries the aileron as rigid lumped mass, while the built-up
        // aileron (1.5 mm wedge skins, three elements chordwise) bends on its hinges. It was
        // +2.24%, +2.71% and +2.36% while one fit over two sections read part of the chord
        // slope as rotation, and +1.49% to +1.96% before the QUAD4 took the residual bending
        // flexibility NASTRAN's has (8.4% -> 0.76% on the wingbox deck, tests/statics.rs).
        // With the aileron excluded the fourth mode is within 0.73% at 20 and 30 nodes (the
        // next test). Held to 3% at 10 and 40 nodes (the dissertation's Model B, Section
        // 2.4.2, also concentrates the control surfaces' inertia on the reference beam).
        for (k, p) in s["modes"].as_array().unwrap().iter().enumerate() {
            assert_eq!(
                p["beam_mode"].as_u64().unwrap(),
                k as u64 + 1,
                "set {set}: {p}"
            );
            assert!(p["mac"].as_f64().unwrap() > 0.99, "set {set}: {p}");
            let bound = match set {
                "20-5" | "30-6" => 0.02,
                _ => 0.03,
            };
            assert!(p["error"].as_f64().unwrap().abs() < bound, "set {set}: {p}");
            // The aileron is read by no node: the share of each mode's kinetic energy in its
            // motion relative to the wing's sections (validate::unread). Measured: under 0.2%
            // for the first three, 3.6 to 3.8% for the fourth, all of it the aileron's plates
            // (property 4); with the aileron removed (the next test) the fourth's error falls
            // from 1.6-2.0% to 0.7%. Under the 5% that names a mode.
            let unread = p["unread_motion"].as_f64().unwrap();
            if k < 3 {
                assert!(unread < 0.002, "set {set}: {p}");
            } else {
                assert!((0.03..0.045).contains(&unread), "set {set}: {p}");
                assert_eq!(p["unread_properties"][0][0], 4, "set {set}: {p}");
            }
        }
    }
}

/// Built-up mode 5 (75.5 Hz), which no beam mode matches, is the aileron's own: 94% of its
/// kinetic energy moves the aileron relative to the wing's sections, and the validation
/// names the mode and the aileron's property at every node set.
#[test]
fn swept_wing_aileron_mode_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args([
            "validate",
            common::sample("swept_wing/fem2beam.toml").to_str().unwrap(),
        ])
        .args(["--modes", "5", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    for set in ["10-4", "20-5", "30-6", "40-7"] {
        assert!(
            stdout.contains(&format!("node set {set}: built-up mode(s) 5 (75.5132 Hz, 94%: property 4 94%): that share of their kinetic energy is in grids no node reads")),
            "{stdout}"
        );
    }
}

#[test]
fn swept_wing_beam_models_flutter_where_the_built_up_model_does() {
    // The recipe's [flutter]: the same strips (aero.toml) on both models, moved by the
    // beam's four modes and by the built-up model's four read at the nodes (validate's
    // default). Measured: the flutter near 482 m/s, speeds +2.05% (10 nodes), +1.75%,
    // +1.85% and +1.24%, frequencies within 0.47%. Held to 2% at 20 and 30 nodes, the sets
    // issue 5 names, and 2.5% at 10 and 40 (the 40-node set is crowded, see above). Before
    // the QUAD4's residual bending flexibility, +1.70%, +1.14%, +1.82% and +1.91%; with one
    // fit over two sections, +1.70%, +1.21%, +1.83% and +2.05%.
    let (v, _) = validation();
    for s in v["validations"].as_array().unwrap() {
        let set = s["set"].as_str().unwrap();
        let bound = if set == "20-5" || set == "30-6" {
            0.02
        } else {
            0.025
        };
        let f = &s["flutter"];
        let (beam, built) = (&f["beam"], &f["built_up"]);
        assert!(beam.is_object() && built.is_object(), "{}: {f}", s["set"]);
        let speed = f["speed_error"].as_f64().unwrap();
        let freq = f["frequency_error"].as_f64().unwrap();
        assert!(speed.abs() < bound, "{set}: flutter speed {speed}");
        assert!(freq.abs() < 0.005, "{}: flutter frequency {freq}", s["set"]);
        assert_eq!(beam["mode"], built["mode"], "{}", s["set"]);
    }
}

/// The same reduction with the aileron (plates 4, push rods 7) excluded from the deck, as
/// the dissertation's "without control surfaces" (Figures 2.12-2.14): what is left of the
/// fourth mode's error is the reduction's, not the lumped aileron's. Measured: every one of
/// the first four frequencies within 0.81% at 20, 30 and 40 nodes, the fourth within 0.73%
/// at 20 and 30; at 10 nodes -2.52% (its third mode) and -1.88%.
#[test]
fn swept_wing_without_its_aileron_matches_in_every_mode() {
    let dir = tempfile::tempdir().unwrap();
    let sample = common::sample("swept_wing");
    let recipe = std::fs::read_to_string(sample.join("fem2beam.toml")).unwrap();
    let deck = sample.join("swept_wing.bdf");
    let recipe = recipe.replace(
        "deck = \"swept_wing.bdf\"",
        &format!("deck = {:?}", deck.to_str().unwrap()),
    );
    let cut = recipe.find("[flutter]").unwrap();
    let recipe = format!(
        "{}\n[[element_set]]\nname = \"aileron\"\npids = [4, 7]\nas = \"exclude\"\n",
        &recipe[..cut]
    );
    let path = dir.path().join("no_aileron.toml");
    std::fs::write(&path, recipe).unwrap();
    let (v, _) = validate(&path, dir.path());
    for s in v["validations"].as_array().unwrap() {
        let set = s["set"].as_str().unwrap();
        for (k, p) in s["modes"].as_array().unwrap().iter().enumerate() {
            assert_eq!(p["beam_mode"].as_u64().unwrap(), k as u64 + 1, "{set}: {p}");
            // Without the aileron, what no node reads (the payload's pylon grid on its RBE3,
            // grids of no element) moves with the wing: measured at most 0.21%.
            assert!(p["unread_motion"].as_f64().unwrap() < 0.005, "{set}: {p}");
            let bound = if set == "10-4" { 0.03 } else { 0.01 };
            assert!(p["error"].as_f64().unwrap().abs() < bound, "{set}: {p}");
        }
    }
}

/// The aileron on its hinges (nastran_samples/swept_wing/aileron_mounted.toml, issue 16's
/// control surfaces): the built-up model keeps it as the deck has it, and the beam carries
/// it as one body at its centre of gravity on the spring its own inertial loads measure
/// against the wing's nearest node (`as = "mounted"`), the members' inertia half lumped and
/// half on the elements (`mass = "mixed"`). Measured: the first four modes within 1.00% at
/// 20, 30 and 40 nodes (the fourth -0.68, -1.00, -0.64%, against +1.57, +1.97, +2.04% with
/// the aileron lumped rigid into its slices) and at 10 nodes -0.33, -0.26, +0.24, -2.05%
/// (the third -2.65% lumped: the mixed inertia's share); MAC 0.998 or more; the aileron's
/// motion no node reads at most 0.1% of any mode's (the fourth's 3.6% lumped, most of it the aileron).
#[test]
fn swept_wing_with_its_aileron_mounted_matches_every_set() {
    let dir = tempfile::tempdir().unwrap();
    let (v, stdout) = validate(
        &common::sample("swept_wing/aileron_mounted.toml"),
        dir.path(),
    );
    assert_eq!(
        stdout
            .matches("element set aileron: mounted on node")
            .count(),
        4,
        "{stdout}"
    );
    assert!(!stdout.contains("bends aileron"), "{stdout}");
    for s in v["validations"].as_array().unwrap() {
        let set = s["set"].as_str().unwrap();
        // The beam's members at their nodes: the wing, the winglet and the aileron's one.
        let shape = s["modes"][3]["beam_shape"].as_array().unwrap();
        assert_eq!(shape.len(), 3, "{set}");
        assert_eq!(shape[2].as_array().unwrap().len(), 1, "{set}");
        let mass = &s["mass"];
        let (b, d) = (
            mass["beam_mass"].as_f64().unwrap(),
            mass["deck_mass"].as_f64().unwrap(),
        );
        assert!((b / d - 1.0).abs() < 1e-9, "{set}: {mass}");
        for (k, p) in s["modes"].as_array().unwrap().iter().enumerate() {
            assert_eq!(p["beam_mode"].as_u64().unwrap(), k as u64 + 1, "{set}: {p}");
            assert!(p["mac"].as_f64().unwrap() > 0.995, "{set}: {p}");
            assert!(p["unread_motion"].as_f64().unwrap() < 0.002, "{set}: {p}");
            let bound = if set == "10-4" { 0.022 } else { 0.011 };
            assert!(p["error"].as_f64().unwrap().abs() < bound, "{set}: {p}");
        }
    }
}
