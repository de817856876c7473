//! The `fem2beam check` command: exit codes (0 usable, 1 errors, 2 bad usage), the report on
//! stdout, and the JSON file, written whole.

mod common;
#[path = "common/goland.rs"]
mod goland;

use std::process::Command;

fn fem2beam() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fem2beam"))
}

#[test]
fn check_the_sample_deck() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("check.json");
    let out = fem2beam()
        .args([
            "check",
            common::sample("plate_wing/plate_wing.bdf")
                .to_str()
                .unwrap(),
            "--json",
        ])
        .arg(&json)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("usable: yes"));
    let v = common::read_json(&json);
    assert_eq!(v["schema"], "fem2beam-check/1");
    assert_eq!(v["usable"], true);
    // The sample's make-up (nastran_samples/plate_wing/SOURCE.md): 55 mesh grids + 1 tip grid.
    assert_eq!(v["counts"]["GRID"], 56);
    assert_eq!(v["counts"]["CQUAD4"], 40);
    assert_eq!(v["counts"]["CBAR"], 10);
    assert_eq!(v["sol"]["number"], 103);
    assert_eq!(v["files"].as_array().unwrap().len(), 2);
    assert!(v["errors"].as_array().unwrap().is_empty());
}

#[test]
fn a_deck_with_errors_exits_1_and_reports_them() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("check.json");
    let deck =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_decks/missing_grid.bdf");
    let out = fem2beam()
        .arg("check")
        .arg(&deck)
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("missing_grid.bdf:5: CQUAD4 10: references GRID 99"),
        "{stdout}"
    );
    let v = common::read_json(&json);
    let e = &v["errors"][0];
    assert_eq!(
        (e["line"].as_u64(), e["card"].as_str(), e["id"].as_i64()),
        (Some(5), Some("CQUAD4"), Some(10))
    );
}

#[test]
fn bad_usage_exits_2() {
    let out = fem2beam().args(["check"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = fem2beam()
        .args(["check", "x.bdf", "--no-such-flag"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_missing_deck_is_an_error_not_a_panic() {
    let out = fem2beam()
        .args(["check", "/nonexistent/deck.bdf"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("cannot read '/nonexistent/deck.bdf'"));
}

#[test]
fn an_unwritable_json_path_leaves_nothing_behind() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("no/such/dir/check.json");
    let out = fem2beam()
        .args([
            "check",
            common::sample("plate_wing/plate_wing.bdf")
                .to_str()
                .unwrap(),
            "--json",
        ])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot write"));
    assert!(!json.exists());
}

#[test]
fn solve_the_sample_deck() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("solve.json");
    let csv = dir.path().join("csv");
    let out = fem2beam()
        .args([
            "solve",
            common::sample("plate_wing/plate_wing.bdf")
                .to_str()
                .unwrap(),
            "--json",
        ])
        .arg(&json)
        .arg("--csv")
        .arg(&csv)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let v = common::read_json(&json);
    assert_eq!(v["schema"], "fem2beam-solve/1");
    // By hand (SOURCE.md): plate 1.112e-3 + cap 1.39e-4 + CONM2 1e-4 = 1.351e-3 t.
    let m = v["mass"]["total"].as_f64().unwrap();
    assert!((m - 1.351e-3).abs() < 1e-12, "{m}");
    let sc = &v["subcases"][0];
    assert_eq!(sc["id"], 1);
    assert_eq!(sc["displacements"].as_array().unwrap().len(), 56);
    // FORCE 1 N along z and MOMENT 50 N mm about x at grid 900 (1000, 100, 0.5): the applied
    // resultant about the origin is (0, 0, 1, 50 + 100, -1000, 0), and the reactions cancel it.
    let applied: Vec<f64> = sc["applied_load"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let want = [0.0, 0.0, 1.0, 150.0, -1000.0, 0.0];
    for k in 0..6 {
        assert!((applied[k] - want[k]).abs() < 1e-9, "{applied:?}");
        // Balance to 1e-6 relative (issue 3's criterion).
        assert!(
            (applied[k] + sc["spc_force"][k].as_f64().unwrap()).abs()
                < 1e-6 * applied[k].abs().max(1.0)
        );
    }
    assert_eq!(v["modes"].as_array().unwrap().len(), 6, "EIGRL 20: ND = 6");
    // The Sturm check just above the sixth mode: six eigenvalues below, none missed.
    assert_eq!(v["sturm"]["below"], 6);
    assert_eq!(v["sturm"]["complete"], true);
    assert!(stdout.contains("Sturm check: 6 eigenvalue(s) below"));
    assert!(csv.join("subcase_1_displacements.csv").exists() && csv.join("modes.csv").exists());
}

#[test]
fn reduce_the_box_beam_recipe() {
    let dir = tempfile::tempdir().unwrap();
    let out = fem2beam()
        .args([
            "reduce",
            common::sample("box_beam/fem2beam.toml").to_str().unwrap(),
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    for n in [11, 21, 41] {
        let text = std::fs::read_to_string(dir.path().join(format!("beam_{n}.json"))).unwrap();
        let model = fem2beam_converters::BeamModel::from_json(&text).unwrap();
        assert_eq!(model.members[0].nodes.len(), n);
        assert_eq!(model.members[0].elements.len(), n - 1);
        // By hand (box_beam/SOURCE.md): 8.748e-3 t.
        assert!(
            (model.total_mass() - 8.748e-3).abs() < 1e-12,
            "{}",
            model.total_mass()
        );
        assert!(dir.path().join(format!("stations_{n}.csv")).exists());
    }
    // Plots of every stiffness term and of the mass, one curve per node set.
    for name in [
        "beam_k11",
        "beam_k22",
        "beam_k33",
        "beam_k44",
        "beam_k12",
        "beam_mass",
    ] {
        let svg = std::fs::read_to_string(dir.path().join(format!("{name}.svg"))).unwrap();
        assert_eq!(svg.matches("<polyline").count(), 3, "{name}");
    }
    let csv = std::fs::read_to_string(dir.path().join("stations_21.csv")).unwrap();
    assert!(
        csv.lines().nth(1).unwrap().ends_with(",1,0")
            && csv.lines().nth(2).unwrap().ends_with(",0,0"),
        "near_end flags, and no element carries a measured flexibility"
    );
    // Mid-span EA of the 21-node model against thin-walled theory, E (2 b t1 + 2 h t2).
    let text = std::fs::read_to_string(dir.path().join("beam_21.json")).unwrap();
    let model = fem2beam_converters::BeamModel::from_json(&text).unwrap();
    let ea = model.members[0].elements[10].stiffness[0][0];
    assert!((ea / 9.8e7 - 1.0).abs() < 0.015, "{ea}");
}

#[test]
fn validate_the_box_beam_recipe() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("v.json");
    let out = fem2beam()
        .args([
            "validate",
            common::sample("box_beam/fem2beam.toml").to_str().unwrap(),
            "--nodes",
            "21",
            "--out",
        ])
        .arg(dir.path())
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let md = std::fs::read_to_string(dir.path().join("validation.md")).unwrap();
    assert!(
        md.contains("Table 2.1")
            && md.contains("Table 2.2")
            && md.contains("| 21 | beam | 21 | torsion moment |"),
        "{md}"
    );
    let v = common::read_json(&json);
    let tips = v["validations"][0]["members"][0]["tip"].as_array().unwrap();
    assert_eq!(tips.len(), 3);
    // The torsion case has no shear term: within issue 5's 1% (see tests/validate.rs).
    assert!(tips[2]["error"].as_f64().unwrap().abs() < 0.01);
    assert!((v["validations"][0]["mass"]["beam_mass"].as_f64().unwrap() - 8.748e-3).abs() < 1e-12);
}

/// Issue 24: `--require` gates. On box_beam, 21 nodes meet tip 1%, frequencies 2%, MAC 0.99
/// and mass 0.01% (measured: tips +0.09% at most, modes -0.01% to +0.78%, MAC 0.9967 at
/// least, the mass exact), so the run exits 0; 3 nodes miss freq 2% on the second vertical
/// bending (measured -11.8%) and exit 1 naming it. The sixth built-up mode (323 Hz) has no
/// beam counterpart (best MAC 0.0006 at 21 nodes): it is reported as no match, not as a
/// frequency error, and misses freq.
#[test]
fn require_gates_exit_1_naming_each_missed_check() {
    let recipe = common::sample("box_beam/fem2beam.toml");
    let validate = |nodes: &str, extra: &[&str]| {
        let dir = tempfile::tempdir().unwrap();
        let json = dir.path().join("v.json");
        let out = fem2beam()
            .args([
                "validate",
                recipe.to_str().unwrap(),
                "--nodes",
                nodes,
                "--out",
            ])
            .arg(dir.path())
            .arg("--json")
            .arg(&json)
            .args(extra)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        (out.status.code(), stdout, common::read_json(&json))
    };
    let (code, stdout, _) = validate("21", &["--require", "tip=1%,freq=2%,mac=0.99,mass=0.01%"]);
    assert_eq!(code, Some(0), "{stdout}");
    let (code, stdout, v) = validate("3", &["--require", "freq=2%"]);
    assert_eq!(code, Some(1), "{stdout}");
    assert!(
        stdout.contains("node set 3: missed --require freq: built-up mode 3")
            && stdout.contains("check")
            && stdout.contains("the files were written"),
        "{stdout}"
    );
    assert!(v["validations"][0]["missed"][0]
        .as_str()
        .unwrap()
        .starts_with("freq:"));
    let (code, stdout, v) = validate("21", &["--modes", "6"]);
    assert_eq!(code, Some(0), "{stdout}");
    let sixth = &v["validations"][0]["modes"][5];
    assert_eq!(sixth["matched"], false, "{sixth}");
    assert!(
        sixth["error"].is_null() && sixth["mac"].as_f64().unwrap() < 0.1,
        "{sixth}"
    );
    assert!(stdout.contains("| 21 | 6 | 323."), "{stdout}");
    let (code, stdout, _) = validate("21", &["--modes", "6", "--require", "freq=2%"]);
    assert_eq!(code, Some(1), "{stdout}");
    assert!(
        stdout.contains("built-up mode 6 (323.") && stdout.contains("has no matching beam mode"),
        "{stdout}"
    );
    // A check it cannot read is bad usage, before any work.
    let out = fem2beam()
        .args(["validate", recipe.to_str().unwrap(), "--require", "freq=2"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("give a percentage"));
}

#[test]
fn run_the_main_job_on_the_box_beam() {
    let dir = tempfile::tempdir().unwrap();
    let out = fem2beam()
        .args([
            "run",
            common::sample("box_beam/fem2beam.toml").to_str().unwrap(),
            "--require",
            "tip=1%",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    // Every set's tips within 1% (measured +0.13% at most): --require passes.
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    // Every node set's beam model, the validation of each, and the report.
    for n in [11, 21, 41] {
        assert!(dir.path().join(format!("beam_{n}.json")).exists());
        assert!(dir.path().join(format!("beam_{n}_mode1.svg")).exists());
    }
    for f in [
        "report.md",
        "report.html",
        "validation.md",
        "validation.json",
        "reduction.json",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    let html = std::fs::read_to_string(dir.path().join("report.html")).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && html.contains("<img src=\"beam_k11.svg\""));
    assert!(html.contains("Where the time went"));
    // box_beam's reduction warns of nothing, so its report has no section of warnings.
    assert!(!stdout.contains("warning:"), "{stdout}");
    assert!(!html.contains("What the reduction warned of"));
    // The span plots: the built-up curve and one beam curve per node set.
    let svg = std::fs::read_to_string(dir.path().join("beam_span_torsion_moment.svg")).unwrap();
    assert_eq!(svg.matches("<polyline").count(), 4);
    let v = common::read_json(dir.path().join("validation.json"));
    let sets = v["validations"].as_array().unwrap();
    assert_eq!(sets.len(), 3);
    for s in sets {
        // Torsion within issue 5's 1%; the beam's total mass is the deck's, 8.748e-3 t by hand.
        let member = &s["members"][0];
        assert!(
            member["tip"][2]["error"].as_f64().unwrap().abs() < 0.01,
            "{s}"
        );
        assert!((s["mass"]["beam_mass"].as_f64().unwrap() - 8.748e-3).abs() < 1e-12);
        // The span curve ends near the tip value of Table 2.1: within 0.5%, because the table
        // reads the loaded tip section (skins and webs, not the rib's interior) and the span
        // curve reads each node's own fit, as the reduction does (measured 0.13%).
        let span = &member["span"][2];
        let last = span["built_up"]
            .as_array()
            .unwrap()
            .last()
            .unwrap()
            .as_f64()
            .unwrap();
        let tip = member["tip"][2]["built_up"].as_f64().unwrap();
        assert!((last - tip).abs() < 5e-3 * tip.abs(), "{last} vs {tip}");
    }
}

/// A node set that cannot be reduced (300 slices over a mesh of 50 mm elements leave slices
/// empty) does not stop the others: `run` writes the good set's files, names the failed set
/// in its output and its report, and exits 1.
#[test]
fn run_goes_on_past_a_node_set_that_fails() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(
        common::sample("box_beam/box_beam.bdf"),
        dir.path().join("box_beam.bdf"),
    )
    .unwrap();
    let recipe = dir.path().join("fem2beam.toml");
    std::fs::write(
        &recipe,
        "deck = \"box_beam.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [11, 300]\ninterpolation = \"slice\"\n",
    )
    .unwrap();
    let out_dir = dir.path().join("out");
    let out = fem2beam()
        .args(["run", recipe.to_str().unwrap(), "--out"])
        .arg(&out_dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(
        stdout.contains(
            "node set 300: error: member beam: node 2 at 300 nodes has no grids in its slice"
        ),
        "{stdout}"
    );
    assert!(stdout.contains("node set 300 failed (see above); the other sets were written"));
    assert!(out_dir.join("beam_11.json").exists() && !out_dir.join("beam_300.json").exists());
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(report.contains("**node set 300: failed**"), "{report}");
    let v = common::read_json(out_dir.join("validation.json"));
    assert_eq!(v["validations"].as_array().unwrap().len(), 1);
}

#[test]
fn beam_solves_a_reduced_model_linear_nonlinear_and_modal() {
    let dir = tempfile::tempdir().unwrap();
    let recipe = common::sample("box_beam/fem2beam.toml");
    let run = fem2beam()
        .args([
            "validate",
            recipe.to_str().unwrap(),
            "--nodes",
            "21",
            "--out",
        ])
        .arg(dir.path())
        .arg("--json")
        .arg(dir.path().join("v.json"))
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(0));
    let reduce = fem2beam()
        .args(["reduce", recipe.to_str().unwrap(), "--nodes", "21", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(reduce.status.code(), Some(0));
    let v = common::read_json(dir.path().join("v.json"));
    // Table 2.1's vertical tip force is 1 (the reduction's unit load) along e3 = Z.
    let built_up = v["validations"][0]["members"][0]["tip"][0]["built_up"]
        .as_f64()
        .unwrap();
    let json = dir.path().join("beam.json");
    let model = dir.path().join("beam_21.json");
    let out = fem2beam()
        .arg("beam")
        .arg(&model)
        .args(["--load", "21:0,0,1", "--modes", "4", "--json"])
        .arg(&json)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let b = common::read_json(&json);
    assert_eq!(b["schema"], "fem2beam-beam/1");
    let nodes = b["statics"]["nodes"].as_array().unwrap();
    let w = nodes.iter().find(|n| n["node"] == 21).unwrap()["t"][2]
        .as_f64()
        .unwrap();
    // The beam's tip deflection against the built-up model's (Table 2.1: 0.05% measured).
    assert!((w / built_up - 1.0).abs() < 0.01, "{w} vs {built_up}");
    // The reaction balances the load.
    let r = &b["statics"]["reactions"][0]["load"];
    assert!((r[2].as_f64().unwrap() + 1.0).abs() < 1e-9);
    assert_eq!(b["modes"].as_array().unwrap().len(), 4);
    // Nonlinear with a small load gives the linear answer; a bad load is a usage error.
    let out = fem2beam()
        .arg("beam")
        .arg(&model)
        .args(["--load", "21:0,0,1", "--nonlinear", "--json"])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let b = common::read_json(&json);
    let nodes = b["statics"]["nodes"].as_array().unwrap();
    let wn = nodes.iter().find(|n| n["node"] == 21).unwrap()["t"][2]
        .as_f64()
        .unwrap();
    assert!((wn / w - 1.0).abs() < 1e-4, "{wn} vs {w}");
    let out = fem2beam()
        .arg("beam")
        .arg(&model)
        .args(["--load", "21:x"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("NODE:FX"));
}

#[test]
fn flutter_of_the_goland_wing_from_its_beam_model_file() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("goland.json");
    std::fs::write(&model, goland::goland(20).to_json()).unwrap();
    let aero = dir.path().join("aero.toml");
    std::fs::write(&aero, goland::GOLAND_AERO).unwrap();
    let json = dir.path().join("flutter.json");
    let out = fem2beam()
        .arg("flutter")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args([
            "--speeds",
            "100:160:61",
            "--density",
            "1.225",
            "--modes",
            "8",
            "--json",
        ])
        .arg(&json)
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let v = common::read_json(&json);
    assert_eq!(v["schema"], "fem2beam-flutter/1");
    assert_eq!(v["wake"], "peters-6");
    // Goland's 137 m/s at sea level (tests/flutter.rs cites it), within issue 7's 3%.
    let speed = v["flutter"]["speed"].as_f64().unwrap();
    assert!((speed / 137.0 - 1.0).abs() < 0.03, "{speed}");
    assert_eq!(
        v["branches"].as_array().unwrap()[0]["roots"]
            .as_array()
            .unwrap()
            .len(),
        61
    );
    for f in ["flutter.md", "vg.svg", "vf.svg"] {
        assert!(dir.path().join(f).is_file(), "{f}");
    }
    assert!(stdout.contains("Flutter: mode 2"), "{stdout}");
    // About the nonlinear trim at each speed (2 deg fixed, with weight): still Goland's.
    let out = fem2beam()
        .arg("flutter")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args([
            "--speeds",
            "130:142:13",
            "--density",
            "1.225",
            "--modes",
            "8",
        ])
        .args([
            "--about-trim",
            "--gravity",
            "9.81",
            "--alpha",
            "2",
            "--json",
        ])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let v = common::read_json(&json);
    assert_eq!(v["about_trim"], true);
    let about = v["flutter"]["speed"].as_f64().unwrap();
    assert!((about / speed - 1.0).abs() < 0.01, "{about} vs {speed}");
    // Trimmed at each speed (lift = weight) instead: the lead-in below the first speed
    // reuses the first speed's trim, which exists where a trim at a crawl would not.
    let out = fem2beam()
        .arg("flutter")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args([
            "--speeds",
            "130:142:7",
            "--density",
            "1.225",
            "--modes",
            "8",
        ])
        .args(["--about-trim", "--gravity", "9.81"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("Flutter: mode 2"));
    // A surface on a member the model lacks is an input error naming it; a bad speed range
    // is refused with the form it expects.
    std::fs::write(
        &aero,
        "[[surface]]\nmember = \"tail\"\nchord = 1.0\naxis = 0.3\n",
    )
    .unwrap();
    let out = fem2beam()
        .arg("flutter")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args(["--speeds", "100:160:61", "--density", "1.225"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("surface tail"));
    let out = fem2beam()
        .arg("flutter")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args(["--speeds", "160:100:5", "--density", "1.225"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("A:B:N"));
}

#[test]
fn trim_a_beam_model_file_and_refuse_an_unknown_control() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("goland.json");
    std::fs::write(&model, goland::goland(20).to_json()).unwrap();
    let aero = dir.path().join("aero.toml");
    std::fs::write(
        &aero,
        format!("{}cd0 = 0.01\nalpha0 = -1.0\n", goland::GOLAND_AERO),
    )
    .unwrap();
    let json = dir.path().join("trim.json");
    let args = [
        "--speed",
        "60",
        "--density",
        "1.225",
        "--gravity",
        "9.81",
        "--thrust-node",
        "1",
    ];
    let out = fem2beam()
        .arg("trim")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args(args)
        .arg("--json")
        .arg(&json)
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let v = common::read_json(&json);
    assert_eq!(v["schema"], "fem2beam-trim/2");
    assert_eq!(
        v["enforced"],
        serde_json::json!([true, true, false, false, false])
    );
    // Level flight: lift plus the thrust's vertical part is the weight of the Goland wing's
    // 35.71 kg/m over 6.096 m, and the thrust is the drag over cos alpha.
    let w = 35.71 * 6.096 * 9.81;
    assert!((v["weight"].as_f64().unwrap() / w - 1.0).abs() < 1e-9);
    let (alpha, thrust) = (
        v["alpha_deg"].as_f64().unwrap().to_radians(),
        v["thrust"].as_f64().unwrap(),
    );
    let (lift, drag) = (
        v["aero"]["lift"].as_f64().unwrap(),
        v["aero"]["drag"].as_f64().unwrap(),
    );
    assert!(((lift + thrust * alpha.sin()) / w - 1.0).abs() < 1e-9);
    assert!(thrust > 0.0 && (thrust * alpha.cos() / drag - 1.0).abs() < 1e-9);
    assert_eq!(v["flight_path_deg"], 0.0);
    let md = std::fs::read_to_string(dir.path().join("trim.md")).unwrap();
    assert!(
        md.contains("theta = alpha + gamma")
            && md.contains("| flight-path angle gamma (deg) | 0.000000 |"),
        "{md}"
    );
    for f in ["trim.md", "lift.svg"] {
        assert!(dir.path().join(f).is_file(), "{f}");
    }
    let out = fem2beam()
        .arg("trim")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args(args)
        .args(["--control", "elevator"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("control elevator"));
    // Gliding: the thrust held at zero, the flight path free; tan gamma = -D / L.
    let out = fem2beam()
        .arg("trim")
        .arg(&model)
        .arg("--aero")
        .arg(&aero)
        .args(args)
        .args(["--thrust", "0", "--flight-path", "free", "--json"])
        .arg(&json)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let v = common::read_json(&json);
    let gamma = v["flight_path_deg"].as_f64().unwrap().to_radians();
    let (lift, drag) = (
        v["aero"]["lift"].as_f64().unwrap(),
        v["aero"]["drag"].as_f64().unwrap(),
    );
    assert!(
        gamma < 0.0 && (gamma.tan() * lift / -drag - 1.0).abs() < 1e-8,
        "{v}"
    );
    // A descent given as a negative angle reads; a steep one is refused as bad usage.
    for (path, code) in [("-2.5", Some(0)), ("95", Some(2))] {
        let out = fem2beam()
            .arg("trim")
            .arg(&model)
            .arg("--aero")
            .arg(&aero)
            .args(args)
            .args(["--flight-path", path])
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            code,
            "{path}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// `fem2beam aero` on the swept_wing sample's recipe (its 30-node beam model reduced
/// first): exit 0, the report, plots and JSON written, and the aero file it writes read by
/// `fem2beam flutter`. The lattice's lift slopes (a swept wing of aspect ratio 6, its tip
/// unloaded) all lie below the 2 pi of the hand-written aero.toml, so the same strips
/// flutter later with them (measured: 5.51e5 against 4.42e5 mm/s). An unreadable recipe is
/// refused with its name, exit 1, and nothing written.
#[test]
fn aero_writes_the_aero_file_that_flutter_reads() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = fem2beam()
        .arg("reduce")
        .arg(common::sample("swept_wing/fem2beam.toml"))
        .arg("--out")
        .arg(d)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let model = d.join("beam_30-6.json");
    let airfoils = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("airfoils");
    let recipe = std::fs::read_to_string(common::sample("swept_wing/aero_recipe.toml"))
        .unwrap()
        .replace(
            "model = \"reduced/beam_30-6.json\"",
            &format!("model = \"{}\"", model.display()),
        )
        .replace("../../airfoils", &airfoils.display().to_string());
    let recipe_path = d.join("aero_recipe.toml");
    std::fs::write(&recipe_path, recipe).unwrap();
    let json = d.join("aero.json");
    let out = fem2beam()
        .arg("aero")
        .arg(&recipe_path)
        .arg("--out")
        .arg(d.join("aero"))
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    for f in [
        "aero.toml",
        "aero.md",
        "lift.svg",
        "drag.svg",
        "moment.svg",
        "cl.svg",
        "cd.svg",
        "cm.svg",
    ] {
        assert!(d.join("aero").join(f).is_file(), "{f}");
    }
    let v = common::read_json(&json);
    assert_eq!(v["schema"], "fem2beam-aero/1");
    assert_eq!(v["nodes"].as_array().unwrap().len(), 36);
    let onset = |aero: &std::path::Path| {
        let j = d.join("f.json");
        let out = fem2beam()
            .arg("flutter")
            .arg(&model)
            .arg("--aero")
            .arg(aero)
            .args([
                "--speeds",
                "3e5:6e5:31",
                "--density",
                "1.225e-12",
                "--modes",
                "8",
            ])
            .arg("--json")
            .arg(&j)
            .arg("--out")
            .arg(d.join("flutter"))
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stdout)
        );
        let v = common::read_json(&j);
        v["flutter"]["speed"].as_f64().expect("a flutter onset")
    };
    let (ours, hand) = (
        onset(&d.join("aero").join("aero.toml")),
        onset(&common::sample("swept_wing/aero.toml")),
    );
    eprintln!("flutter: {ours:.4e} with the written aero file, {hand:.4e} with aero.toml");
    let slopes = v["laws"].as_array().unwrap();
    assert!(slopes
        .iter()
        .all(|l| l["lift_slope"].as_f64().unwrap() < 2.0 * std::f64::consts::PI));
    assert!(ours > hand * 1.05, "{ours} against {hand}");
    // A recipe that is not one.
    std::fs::write(&recipe_path, "model = 3\n").unwrap();
    let out = fem2beam()
        .arg("aero")
        .arg(&recipe_path)
        .arg("--out")
        .arg(d.join("bad"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("aero_recipe.toml"));
    assert!(!d.join("bad").exists());
}

/// `fem2beam solve` on a deck of scalar points only (the chain of tests/scalar_points.rs):
/// their displacements in the JSON, SLOAD 10 on point 2 giving u1 = 10 / 1000 and u2 = u1
/// + 10 / 500, and no grids to print.
#[test]
fn solve_writes_scalar_point_displacements() {
    let dir = tempfile::tempdir().unwrap();
    let deck = dir.path().join("spoint.bdf");
    std::fs::write(
        &deck,
        "SOL 101\nCEND\nLOAD = 1\nBEGIN BULK\nSPOINT,1,THRU,2\nCELAS2,1,1000.,1,0\n\
         CELAS2,2,500.,1,0,2,0\nCMASS2,3,2.,1,0\nSLOAD,1,2,10.\nENDDATA\n",
    )
    .unwrap();
    let json = dir.path().join("solve.json");
    let out = fem2beam()
        .args(["solve", deck.to_str().unwrap(), "--json"])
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
    let v = common::read_json(&json);
    let points = v["subcases"][0]["scalar_points"].as_array().unwrap();
    let u: Vec<f64> = points.iter().map(|p| p["u"].as_f64().unwrap()).collect();
    assert_eq!(points[1]["point"], 2);
    assert!(
        (u[0] - 0.01).abs() < 1e-12 && (u[1] - 0.03).abs() < 1e-12,
        "{u:?}"
    );
    assert_eq!(v["mass"]["total"], 0.0);
}

/// Issue 17, class 2: a closed stdout (`fem2beam run ... | head -1`) is no panic. The pipe's
/// reading end is closed before the command prints anything, so every print meets a broken
/// pipe; each command still ends with its own exit code and writes every file it would have
/// (the run's folder is the same list of files as a run whose output is read).
#[test]
fn a_closed_stdout_is_not_a_panic_and_every_file_is_written() {
    use std::process::Stdio;
    let quiet = |args: &[&str]| {
        let mut child = fem2beam()
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        out.status.code()
    };
    let recipe = common::sample("box_beam/fem2beam.toml");
    let (closed, open) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let run = |dir: &std::path::Path| {
        [
            "run",
            recipe.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]
        .map(String::from)
    };
    let args = run(closed.path());
    assert_eq!(quiet(&args.each_ref().map(|s| s.as_str())), Some(0));
    let args = run(open.path());
    let read = fem2beam()
        .args(args.each_ref().map(|s| s.as_str()))
        .output()
        .unwrap();
    assert_eq!(read.status.code(), Some(0));
    let names = |d: &std::path::Path| {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(closed.path()), names(open.path()));
    let deck = common::sample("plate_wing/plate_wing.bdf");
    assert_eq!(quiet(&["check", deck.to_str().unwrap()]), Some(0));
    assert_eq!(quiet(&["solve", deck.to_str().unwrap()]), Some(0));
    // A deck with errors still exits 1 through a closed pipe.
    let bad = closed.path().join("bad.bdf");
    std::fs::write(
        &bad,
        "BEGIN BULK\nGRID,1,,0.,0.,0.\nCBAR,1,9,1,2,0.,0.,1.\nENDDATA\n",
    )
    .unwrap();
    assert_eq!(quiet(&["check", bad.to_str().unwrap()]), Some(1));
}

/// Issue 17, class 1: a plate of 5 x 5 CQUAD4 pinned (SPC1 123) along its root line is a
/// hinge. Its Cholesky factorisation passes on round-off and gave a peak translation of
/// 3.0e11 with reactions of Fz 0.41 against an applied 1.0; its residual |K u - P| / |P|
/// is of order one (measured 2.66), so `solve` refuses it, naming the grids that move,
/// and the same plate clamped (123456) solves with its residual and load balance printed
/// at round-off. The hinge's factor-diagonal ratio (1.5e13) passes NASTRAN's MAXRATIO
/// 1e7 too; a free plate and one held only in rotation fail the factorisation and are named
/// by their mechanism. PARAM,BAILOUT,-1 keeps the hinge's answer with a warning.
#[test]
fn a_plate_pinned_along_a_line_is_refused_as_a_mechanism() {
    let dir = tempfile::tempdir().unwrap();
    let mut deck = String::from("SOL 101\nCEND\nSUBCASE 1\n  SPC = 1\n  LOAD = 2\nBEGIN BULK\n");
    let id = |i: usize, j: usize| 1 + i * 6 + j;
    for i in 0..6 {
        for j in 0..6 {
            deck += &format!("GRID,{},,{}.,{}.,0.\n", id(i, j), 10 * i, 10 * j);
        }
    }
    for i in 0..5 {
        for j in 0..5 {
            deck += &format!(
                "CQUAD4,{},1,{},{},{},{}\n",
                1 + 5 * i + j,
                id(i, j),
                id(i + 1, j),
                id(i + 1, j + 1),
                id(i, j + 1)
            );
        }
    }
    deck += "PSHELL,1,1,1.0,1,,1\nMAT1,1,70000.,,0.3,2.7-9\nFORCE,2,36,,1.0,0.,0.,1.\n";
    let solve = |name: &str, spc: &str, extra: &str| {
        let path = dir.path().join(name);
        // No components: a free plate, with no SPC in its subcase.
        let text = if spc.is_empty() {
            format!("{}{extra}ENDDATA\n", deck.replace("  SPC = 1\n", ""))
        } else {
            format!("{deck}SPC1,1,{spc},1,2,3,4,5,6\n{extra}ENDDATA\n")
        };
        std::fs::write(&path, text).unwrap();
        let json = dir.path().join(format!("{name}.json"));
        let out = fem2beam()
            .args(["solve", path.to_str().unwrap(), "--json"])
            .arg(&json)
            .output()
            .unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stdout).to_string(),
            json,
        )
    };
    let (code, stdout, json) = solve("pinned.bdf", "123", "");
    assert_eq!(code, Some(1), "{stdout}");
    assert!(
        stdout.contains("residual |K u - P| / |P| is")
            && stdout.contains("the model is a mechanism")
            && stdout.contains("GRID 36 component 3"),
        "{stdout}"
    );
    assert!(!json.exists(), "nothing written for a refused solve");
    // The hinge runs along basic y through the origin: the rigid rotation about y is free.
    assert!(
        stdout.contains("nothing holds it in rotation about y ("),
        "{stdout}"
    );
    // The same plate pinned along its far edge, x = 50, and loaded at the near corner: no
    // rigid motion about the basic origin is free by itself, and the hinge is named as the
    // line it turns about.
    let text = deck.replace("FORCE,2,36,", "FORCE,2,6,");
    let hinge = |pins: &str, says: &str| {
        let path = dir.path().join("hinge.bdf");
        std::fs::write(&path, format!("{text}SPC1,1,123,{pins}\nENDDATA\n")).unwrap();
        let out = fem2beam()
            .args(["solve", path.to_str().unwrap()])
            .output()
            .unwrap();
        let said = String::from_utf8_lossy(&out.stdout).to_string();
        assert_eq!(out.status.code(), Some(1), "{said}");
        assert!(said.contains(says), "{said}");
    };
    hinge(
        "31,32,33,34,35,36",
        "nothing holds it in rotation about the line through (50, 0, 0) along (0, 1, 0)",
    );
    // Pinned along its diagonal: a hinge through the origin off the basic axes.
    hinge(
        "1,8,15,22,29,36",
        "nothing holds it in rotation about the line through (0, 0, 0) along (0.7071, 0.7071, 0)",
    );
    // The factor's pivot ratio names the hinge too, past NASTRAN's MAXRATIO.
    assert!(
        stdout.contains("passes PARAM MAXRATIO 1.0e7 at"),
        "{stdout}"
    );
    // A free plate and a plate held only in rotation: the factorisation fails outright,
    // and the message names the grids and components that move.
    // Each names the rigid motions nothing holds: all six for the free plate, the three
    // translations for the plate held in rotation only.
    let motions = [
        "translation x, translation y, translation z, rotation about x, rotation about y, rotation about z",
        "translation x, translation y, translation z (",
    ];
    for ((name, spc), free) in [("free.bdf", ""), ("rotations.bdf", "456")]
        .iter()
        .zip(motions)
    {
        let (code, stdout, json) = solve(name, spc, "");
        assert_eq!(code, Some(1), "{name}: {stdout}");
        assert!(
            stdout.contains("the model is a mechanism") && stdout.contains("component "),
            "{name}: {stdout}"
        );
        assert!(
            stdout.contains(&format!("nothing holds it in {free}")),
            "{name}: {stdout}"
        );
        assert!(!json.exists(), "{name}: nothing written");
    }
    let (code, stdout, json) = solve("clamped.bdf", "123456", "");
    assert_eq!(code, Some(0), "{stdout}");
    let v = common::read_json(&json);
    let case = &v["subcases"][0];
    assert!(case["residual"].as_f64().unwrap() < 1e-10, "{case}");
    assert!(case["load_balance"].as_f64().unwrap() < 1e-10, "{case}");
    assert!(stdout.contains("; residual "), "{stdout}");
    // A clamped plate's pivots stay far below MAXRATIO, and nothing holds it to ground
    // but its supports, so its loads and reactions must balance.
    assert!(case["max_ratio"].as_f64().unwrap() < 1e7, "{case}");
    assert_eq!(case["grounded"], serde_json::json!([]), "{case}");
    // PARAM MAXRATIO is read: at 10 the clamped plate's own ratios (largest 6.5e2) pass it.
    let (code, stdout, _) = solve("maxratio.bdf", "123456", "PARAM,MAXRATIO,10.\n");
    assert_eq!(code, Some(1), "{stdout}");
    assert!(
        stdout.contains("passes PARAM MAXRATIO 1.0e1 at"),
        "{stdout}"
    );
    // A MAXRATIO that is not a positive number is a mistake, not the default.
    let (code, stdout, _) = solve("badratio.bdf", "123456", "PARAM,MAXRATIO,-5.\n");
    assert_eq!(code, Some(1), "{stdout}");
    assert!(
        stdout.contains("PARAM MAXRATIO -5 must be a positive number"),
        "{stdout}"
    );
    // A spring to ground at the loaded corner (1000 against the plate's own 7.7 per unit
    // deflection there) carries most of the load: the balance is reported, not refused.
    let (code, stdout, json) = solve("grounded.bdf", "123456", "CELAS2,900,1000.,36,3\n");
    assert_eq!(code, Some(0), "{stdout}");
    let case = &common::read_json(&json)["subcases"][0];
    assert!(case["load_balance"].as_f64().unwrap() > 0.5, "{case}");
    assert!(
        case["grounded"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!("translation z")),
        "{case}"
    );
    assert!(stdout.contains("elements to ground resist"), "{stdout}");
    let (code, stdout, _) = solve("bailout.bdf", "123", "PARAM,BAILOUT,-1\n");
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("warning: subcase 1:") && stdout.contains("PARAM BAILOUT -1"),
        "{stdout}"
    );
}

/// Issue 17, class 3: a beam-model file is checked against itself before it is solved. The
/// Goland wing's file (20 elements of 0.3048 m) with a misspelt key, an element's length
/// that is not the distance between its nodes, and an element whose nodes run from the tip
/// toward the root, a second member reusing the first's node ids elsewhere and a node id
/// given twice in one member: each is exit 1 naming the key (with serde's line), the element or the node.
#[test]
fn a_beam_model_file_that_contradicts_itself_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let good: serde_json::Value = serde_json::from_str(&goland::goland(20).to_json()).unwrap();
    let beam = |v: &serde_json::Value| {
        let path = dir.path().join("m.json");
        std::fs::write(&path, serde_json::to_string_pretty(v).unwrap()).unwrap();
        let out = fem2beam().arg("beam").arg(&path).output().unwrap();
        (
            out.status.code(),
            format!(
                "{}{}",
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            ),
        )
    };
    assert_eq!(beam(&good).0, Some(0));
    let mut typo = good.clone();
    let e = typo["members"][0]["elements"][0].as_object_mut().unwrap();
    let v = e.remove("asymmetry").unwrap();
    e.insert("asymetry".into(), v);
    let (code, out) = beam(&typo);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("unknown field `asymetry`") && out.contains("line"),
        "{out}"
    );
    let mut long = good.clone();
    long["members"][0]["elements"][3]["length"] = serde_json::json!(1.0);
    let (code, out) = beam(&long);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("element 4-5: the length 1 is not the distance between its nodes"),
        "{out}"
    );
    let mut reversed = good.clone();
    reversed["members"][0]["elements"][0]["nodes"] = serde_json::json!([2, 1]);
    let (code, out) = beam(&reversed);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("element 2-1: its nodes run from the tip toward the root"),
        "{out}"
    );
    // A node id names one node: a second member that reuses the first's ids somewhere else
    // would be joined to it where it is not.
    let mut twice = good.clone();
    let mut copy = twice["members"][0].clone();
    copy["name"] = serde_json::json!("copy");
    for n in copy["nodes"].as_array_mut().unwrap() {
        n["position"][2] = serde_json::json!(0.5);
    }
    twice["members"].as_array_mut().unwrap().push(copy);
    let (code, out) = beam(&twice);
    assert_eq!(code, Some(1), "{out}");
    assert!(
        out.contains("node 1 is in member")
            && out.contains("and in member copy at [0.0, 0.0, 0.5]: a node in two members joins them there and must stand at one place"),
        "{out}"
    );
    // A whole 6x6 section, and an element's measured flexibility, must be an elastic one:
    // symmetric and positive definite.
    let unit: Vec<Vec<f64>> = (0..6)
        .map(|i| (0..6).map(|j| if i == j { 1.0 } else { 0.0 }).collect())
        .collect();
    let mut indefinite = unit.clone();
    indefinite[2][4] = 2.0;
    indefinite[4][2] = 2.0;
    let mut skew = unit.clone();
    skew[0][1] = 0.5;
    for (k6, says) in [
        (
            indefinite,
            "element 2-3: stiffness_6x6 is not positive definite",
        ),
        (skew, "element 2-3: stiffness_6x6 is not symmetric"),
    ] {
        let mut whole = good.clone();
        whole["members"][0]["elements"][1]["stiffness_6x6"] = serde_json::json!(k6);
        let (code, out) = beam(&whole);
        assert_eq!(code, Some(1), "{out}");
        assert!(out.contains(says), "{out}");
        let mut measured = good.clone();
        measured["members"][0]["elements"][1]["flexibility_6x6"] = serde_json::json!(k6);
        let (code, out) = beam(&measured);
        assert_eq!(code, Some(1), "{out}");
        assert!(
            out.contains(&says.replace("stiffness_6x6", "flexibility_6x6")),
            "{out}"
        );
    }
    let mut repeated = good.clone();
    let node = repeated["members"][0]["nodes"][1].clone();
    repeated["members"][0]["nodes"][2]["id"] = node["id"].clone();
    let (code, out) = beam(&repeated);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("node 2 is given twice"), "{out}");
}

/// Issue 17, class 7: a result is checked finite before it is printed or written. The Goland
/// wing with one element's section set to the unit matrix (finite and positive definite)
/// under a tip force of 1e308: its displacements overflow. Before, `beam` wrote them into its
/// JSON as null and exited 0. A deck whose masses overflow is refused by `solve` the same way.
#[test]
fn a_result_that_is_not_finite_is_not_written() {
    let dir = tempfile::tempdir().unwrap();
    let mut model: serde_json::Value = serde_json::from_str(&goland::goland(20).to_json()).unwrap();
    let e = &mut model["members"][0]["elements"][5];
    e["stiffness"] = serde_json::json!([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0]
    ]);
    e.as_object_mut().unwrap().remove("shear");
    let path = dir.path().join("m.json");
    std::fs::write(&path, serde_json::to_string_pretty(&model).unwrap()).unwrap();
    let tip = model["members"][0]["nodes"]
        .as_array()
        .unwrap()
        .last()
        .unwrap()["id"]
        .clone();
    let json = dir.path().join("out.json");
    let load = format!("{tip}:0,0,1e308,0,0,0");
    let (code, text) = common::fem2beam_says(&[
        "beam",
        path.to_str().unwrap(),
        "--load",
        &load,
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{text}");
    assert!(
        text.contains("linear statics: displacements: [")
            && text.contains("is not a finite number: nothing is written"),
        "{text}"
    );
    assert!(!json.exists());
    // `solve` too: two CONM2 of 1e308 each overflow the total mass.
    let deck = dir.path().join("heavy.bdf");
    std::fs::write(
        &deck,
        "SOL 103\nCEND\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n\
         CONM2,1,1,,1.+308\nCONM2,2,2,,1.+308\nCELAS2,3,1.,1,1,2,1\nENDDATA\n",
    )
    .unwrap();
    let (code, text) = common::fem2beam_says(&[
        "solve",
        deck.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{text}");
    assert!(
        text.contains("mass properties: m0[0][0] is not a finite number"),
        "{text}"
    );
    assert!(!json.exists());
}
