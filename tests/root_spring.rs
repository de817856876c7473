//! A built-up root that is not rigid (issue 16): box_beam with every root grid held by a
//! CBUSH of 5e4 N/mm on each translation to a clamped ground grid instead of an SPC. The
//! reduction measures the root's 6x6 spring from the tip cases and the beam model holds its
//! root by it; the reference is the bushes by hand and the built-up model as fem2beam solves
//! it.

mod common;

use std::process::Command;

/// box_beam.bdf with each `SPC1,1,123456,G` made a ground grid, its SPC1 and a CBUSH.
fn flexible_root_deck(k: f64) -> String {
    let src = std::fs::read_to_string(common::sample("box_beam/box_beam.bdf")).unwrap();
    let mut at = std::collections::HashMap::new();
    for l in src.lines().filter(|l| l.starts_with("GRID,")) {
        let f: Vec<&str> = l.split(',').collect();
        at.insert(f[1].to_string(), f[3..6].join(","));
    }
    let mut out = String::new();
    for l in src.lines() {
        if let Some(g) = l.strip_prefix("SPC1,1,123456,") {
            let ground: u32 = 900000 + g.parse::<u32>().unwrap();
            out += &format!("GRID,{ground},,{}\nSPC1,1,123456,{ground}\n", at[g]);
            out += &format!("CBUSH,{},99,{g},{ground},,,,0\n", ground - 100000);
        } else if l.starts_with("ENDDATA") {
            out += &format!("PBUSH,99,K,{k:e},{k:e},{k:e}\nENDDATA\n");
        } else {
            out += l;
            out.push('\n');
        }
    }
    out
}

#[test]
fn a_root_on_springs_is_measured_and_carried_by_the_beam() {
    let k = 5.0e4;
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("flexroot.bdf"), flexible_root_deck(k)).unwrap();
    std::fs::write(
        dir.path().join("fem2beam.toml"),
        "deck = \"flexroot.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [11, 21]\n",
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["run", dir.path().join("fem2beam.toml").to_str().unwrap()])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(
        stdout.contains("the built-up root is not rigid"),
        "{stdout}"
    );
    let reduced = dir.path().join("reduced");
    let model = common::read_json(reduced.join("beam_21.json"));
    let spring = &model["constraints"][0]["spring"];
    assert_eq!(spring["node"], 1, "{model}");
    // By hand: 45 root grids (the 24 of the perimeter and the root rib's 21) on bushes of k
    // each way, so 45 k along each axis; about Y (out-of-plane bending) k sum z^2 over them:
    // 18 skin grids at z = +-50, 6 web grids at z = -25, 0, 25, 21 rib grids (7 at each of
    // z = -25, 0, 25): 56250 mm^2. Measured: 2.250000e6 and 2.812500e9, to the digits
    // printed.
    let kk: Vec<Vec<f64>> = serde_json::from_value(spring["stiffness"].clone()).unwrap();
    for (i, row) in kk.iter().enumerate().take(3) {
        let kii = row[i];
        assert!(
            (kii / (45.0 * k) - 1.0).abs() < 1e-4,
            "K{}{}: {kii}",
            i + 1,
            i + 1
        );
    }
    assert!(
        (kk[4][4] / (k * 56250.0) - 1.0).abs() < 1e-3,
        "K55: {}",
        kk[4][4]
    );
    // The beam on its root spring against the built-up model: tip deflections and twist
    // within 0.5% (measured at most 0.13%); clamped, the beam was 4.5% short of the
    // built-up deflection under both forces (the root's share of the tip motion is 6.9%).
    let v = common::read_json(reduced.join("validation.json"));
    for s in v["validations"].as_array().unwrap() {
        for t in s["members"][0]["tip"].as_array().unwrap() {
            let e = t["error"].as_f64().unwrap();
            assert!(e.abs() < 0.005, "set {}: {t}", s["set"]);
        }
        // The first two modes (bending both ways) within 1% (measured +0.19% or better).
        for p in &s["modes"].as_array().unwrap()[..2] {
            let e = p["error"].as_f64().unwrap();
            assert!(e.abs() < 0.01, "set {}: {p}", s["set"]);
        }
    }
}
