//! The swept_wing sample (tools/make_swept_wing.py): a tapered, swept wing box with spar caps,
//! an aileron on hinges and actuator rods, NSM, payload masses and a canted winglet as a
//! second member, reduced at four node sets and validated against its built-up model (issue
//! 5's criteria, the dissertation's Tables 2.1-2.3). The reference is the built-up model as
//! fem2beam solves it, whose solver is checked against NASTRAN in tests/corpus.rs.

mod common;

use std::process::Command;

fn validation() -> (serde_json::Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("v.json");
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args([
            "validate",
            common::sample("swept_wing/fem2beam.toml").to_str().unwrap(),
            "--out",
        ])
        .arg(dir.path())
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    // Span and mode-shape plots for both members.
    for f in [
        "wing_span_torsion_moment.svg",
        "winglet_span_vertical_force.svg",
        "wing_20-5_mode1.svg",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    (
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap(),
        stdout.to_string(),
    )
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
        // measured at most 0.27% and 0.23% (every member, every load), and 0.48% and 0.44%
        // at 10 and 40 nodes.
        for m in s["members"].as_array().unwrap() {
            for t in m["tip"].as_array().unwrap() {
                let e = t["error"].as_f64().unwrap();
                assert!(e.abs() < 0.01, "set {set}, {}: {t}", m["member"]);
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
        // errors under 2% for the 20- and 30-node sets: measured at most 1.49% and 1.96%.
        // The 30-node worst is the fourth mode, torsion with the aileron, which the beam
        // carries as lumped mass: with the aileron excluded (pids 4 and 7, `as = "exclude"`)
        // that mode is +0.19%. 1.77% at 40 nodes, and 2.19% at 10 (its third mode), whose
        // bound says so. Before the shear stiffness's outliers were set aside the 30-node
        // set's fourth mode was +2.10% and its third +1.61%.
        for (k, p) in s["modes"].as_array().unwrap().iter().enumerate() {
            assert_eq!(
                p["beam_mode"].as_u64().unwrap(),
                k as u64 + 1,
                "set {set}: {p}"
            );
            assert!(p["mac"].as_f64().unwrap() > 0.99, "set {set}: {p}");
            let bound = if set == "10-4" { 0.025 } else { 0.02 };
            assert!(p["error"].as_f64().unwrap().abs() < bound, "set {set}: {p}");
        }
    }
}

#[test]
fn swept_wing_beam_models_flutter_where_the_built_up_model_does() {
    // The recipe's [flutter]: the same strips (aero.toml) on both models, moved by the
    // beam's four modes and by the built-up model's four read at the nodes (validate's
    // default). Measured: the torsion flutter near 485 m/s, speeds +1.54% (10 nodes),
    // +1.42%, +0.64% and +1.86%, frequencies within 0.3%; with six modes (near 460 m/s)
    // 1.05%, 0.01%, 0.69% and 0.34%. Held to issue 5's 2%.
    let (v, _) = validation();
    for s in v["validations"].as_array().unwrap() {
        let f = &s["flutter"];
        let (beam, built) = (&f["beam"], &f["built_up"]);
        assert!(beam.is_object() && built.is_object(), "{}: {f}", s["set"]);
        let speed = f["speed_error"].as_f64().unwrap();
        let freq = f["frequency_error"].as_f64().unwrap();
        assert!(speed.abs() < 0.02, "{}: flutter speed {speed}", s["set"]);
        assert!(freq.abs() < 0.005, "{}: flutter frequency {freq}", s["set"]);
        assert_eq!(beam["mode"], built["mode"], "{}", s["set"]);
    }
}
