//! A body on springs (issue 16, the wingbox_stitched class): box_beam with a fairing, a plate
//! 10 mm above its top skin, held by a CBUSH at every grid that is stiff across the plate
//! and soft along it. The fairing slides on its springs and carries no bending, so the box's
//! stiffness is thin-walled theory's (tests/reduce.rs); the nodes must not read the fairing,
//! and the reduction says that it left it out.

mod common;

use std::process::Command;

const FAIRING_PID: u32 = 9;

/// box_beam.bdf with a fairing over its top skin (grids 13 to 21 of each station, z = 50):
/// grids 500000 + the skin grid's id at z = 60, CQUAD4s of property 9 (1 mm of the box's
/// aluminium) between them, and a CBUSH from each to the skin grid below (`k_along` N/mm in
/// x and y, 1e6 N/mm in z).
fn faired_deck(k_along: f64) -> String {
    let src = std::fs::read_to_string(common::sample("box_beam/box_beam.bdf")).unwrap();
    let mut skin = Vec::new();
    for l in src.lines().filter(|l| l.starts_with("GRID,")) {
        let f: Vec<&str> = l.split(',').collect();
        let id: u32 = f[1].parse().unwrap();
        if (13..=21).contains(&(id % 100)) && id < 10000 {
            skin.push((id, f[3].to_string(), f[4].to_string()));
        }
    }
    let mut fairing = String::new();
    for (id, x, y) in &skin {
        let g = 500000 + id;
        fairing += &format!("GRID,{g},,{x},{y},60.0\n");
        fairing += &format!("CBUSH,{g},99,{g},{id},,,,0\n");
        let (j, station) = (id % 100, id / 100);
        if j < 21 && skin.iter().any(|s| s.0 == id + 100) {
            let n = [g, g + 1, g + 101, g + 100];
            fairing += &format!(
                "CQUAD4,{},{FAIRING_PID},{},{},{},{}\n",
                700000 + station * 100 + j,
                n[0],
                n[1],
                n[2],
                n[3]
            );
        }
    }
    fairing += &format!("PSHELL,{FAIRING_PID},1,1.0,1,,1\n");
    fairing += &format!("PBUSH,99,K,{k_along:e},{k_along:e},1.0e6\n");
    src.replace("ENDDATA", &format!("{fairing}ENDDATA"))
}

fn reduce(dir: &std::path::Path, extra: &str) -> (String, serde_json::Value) {
    reduce_deck(dir, &faired_deck(1.0), extra)
}

fn reduce_deck(dir: &std::path::Path, deck: &str, extra: &str) -> (String, serde_json::Value) {
    std::fs::write(dir.join("faired.bdf"), deck).unwrap();
    std::fs::write(
        dir.join("fem2beam.toml"),
        format!(
            "deck = \"faired.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [21]\n{extra}"
        ),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["reduce", dir.join("fem2beam.toml").to_str().unwrap()])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stdout}{stderr}");
    let model = common::read_json(dir.join("reduced/beam_21.json"));
    (stdout, model)
}

/// The largest departure from thin-walled theory of EA, GJ and both EIs over the elements
/// wholly beyond one box depth from the root and the tip (as tests/reduce.rs checks them).
fn worst_against_theory(model: &serde_json::Value) -> f64 {
    let theory = common::thin_walled_box(200.0, 100.0, 2.0, 3.0, 7.0e4);
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    let member = &model["members"][0];
    let station = |id: &serde_json::Value| {
        let nodes = member["nodes"].as_array().unwrap();
        let n = nodes.iter().find(|n| n["id"] == *id).unwrap();
        n["station"].as_f64().unwrap()
    };
    for el in member["elements"].as_array().unwrap() {
        let (a, b) = (station(&el["nodes"][0]), station(&el["nodes"][1]));
        if a.min(b) <= 100.0 || a.max(b) >= 1900.0 {
            continue;
        }
        checked += 1;
        let k: Vec<Vec<f64>> = serde_json::from_value(el["stiffness"].clone()).unwrap();
        for i in 0..4 {
            worst = worst.max((k[i][i] / theory[i] - 1.0).abs());
        }
    }
    assert_eq!(checked, 16);
    worst
}

#[test]
fn a_fairing_on_springs_is_left_out_of_the_reading_and_named() {
    let dir = tempfile::tempdir().unwrap();
    let (stdout, model) = reduce(dir.path(), "");
    // 40 bays by 8 panels of fairing on 41 x 9 bushes.
    assert!(
        stdout.contains("369 grids of 320 elements (property 9) hang on springs (369 CBUSH)"),
        "{stdout}"
    );
    // The box read alone: within 2% of thin-walled theory, the bound tests/reduce.rs holds
    // the bare box_beam to (measured 1.8%; the bare box, 1.3%: the bushes' 1 N/mm along the
    // skin still carry a little).
    // The set-up picture draws the fairing's grids apart, in both views.
    let svg = std::fs::read_to_string(dir.path().join("reduced/setup.svg")).unwrap();
    assert!(svg.contains("grids on springs, not read"));
    assert_eq!(
        svg.matches("fill=\"#ff7f0e\" fill-opacity").count(),
        2 * 369
    );
    let worst = worst_against_theory(&model);
    eprintln!("worst departure from theory {worst}");
    assert!(worst < 0.02, "worst departure from theory {worst}");
}

#[test]
fn a_fairing_the_recipe_chooses_is_read_without_the_warning() {
    // Chosen by `pids`, the fairing is read with the box, as asked: no warning, and the
    // sections' rigid motion then takes in a plate that slides against them. Measured: a
    // stiffness 93% off theory (the box alone, 1.8%; the bare box_beam, 1.3%): what the
    // default reading leaves out.
    let dir = tempfile::tempdir().unwrap();
    let (stdout, model) = reduce(dir.path(), "pids = [1, 2, 3, 9]\n");
    assert!(!stdout.contains("hang on springs"), "{stdout}");
    let worst = worst_against_theory(&model);
    eprintln!("read with the fairing: worst departure from theory {worst}");
    assert!(worst > 0.5, "read with the fairing: {worst}");
}

#[test]
fn a_fairing_on_a_free_box_is_left_out_too() {
    // The same deck with nothing grounded (its SPCs removed), held by the recipe's clamp:
    // the box, the largest body, is taken for the structure, the fairing still hangs, and
    // the clamp holds the box's 45 root grids, not the fairing's 9 (clamped with the box,
    // the fairing carried bending in its plane: 8.6% off theory).
    let free: String = faired_deck(1.0)
        .lines()
        .filter(|l| !l.starts_with("SPC1,") && !l.starts_with("SPC ="))
        .map(|l| format!("{l}\n"))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let (stdout, model) = reduce_deck(dir.path(), &free, "root = \"clamp\"\n");
    assert!(
        stdout.contains("369 grids of 320 elements (property 9) hang on springs (369 CBUSH)")
            && stdout.contains("root clamped (root = \"clamp\"): 45 grids of the root plane"),
        "{stdout}"
    );
    let worst = worst_against_theory(&model);
    assert!(worst < 0.02, "worst departure from theory {worst}");
}
