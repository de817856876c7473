//! The plate_spar_wing sample (tools/make_plate_spar_wing.py): a flat plate spar in the chord
//! plane with ribs every 50 mm, spanwise CBEAM edge members, a slanted tip rod and a rigid tip
//! RBE2, and the deck's own RBE3 axis: the class of deck that stopped every recipe at "tip
//! section: the slice's grids are collinear or too few" (issue 16). The reference is the
//! built-up model as fem2beam solves it, and the section constants of the plate and the edge
//! members by hand.

mod common;

use std::process::Command;

use fem2beam::bdf::{read_deck, ReadOptions};
use fem2beam::reduce::model::member_tip;
use fem2beam::reduce::recipe::MemberRecipe;
use fem2beam::reduce::recipe::TipChoice;
use fem2beam::reduce::tip::TipKind;

/// `fem2beam run RECIPE` into a fresh folder: its reduction and validation JSON.
fn run(recipe: &str) -> (serde_json::Value, serde_json::Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["run", common::sample(recipe).to_str().unwrap(), "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        common::read_json(dir.path().join("reduction.json")),
        common::read_json(dir.path().join("validation.json")),
        stdout,
    )
}

/// Checks one run's validation against the built-up model and returns the wing's element
/// stiffness (4x4 per element).
fn check(recipe: &str) -> Vec<[[f64; 4]; 4]> {
    let (red, val, stdout) = run(recipe);
    let r = &red["reductions"][0];
    assert_eq!(r["tip"]["loading"]["kind"], "rigid", "{stdout}");
    assert_eq!(r["tip"]["loading"]["eid"], 40001);
    let v = &val["validations"][0];
    // Issue 16 asks tip errors under 1%: the vertical force and the torque are (measured
    // +0.11% and +0.06% at the rib stations, +0.10% and +0.05% at 16 nodes). The in-plane
    // force is not: +6.5% at the rib stations, +5.7% at 16 nodes. In the chord plane the
    // edge members act with the plate only through the soft ribs (E = 1.7 GPa), a frame
    // rather than a beam section, and the shear stiffness read bay by bay is lower than the
    // wing's as a whole; with aluminium ribs the same recipe gives +2.6%. Held here to 7% so
    // that a change is seen.
    for t in v["members"][0]["tip"].as_array().unwrap() {
        let (case, e) = (t["case"].as_str().unwrap(), t["error"].as_f64().unwrap());
        let bound = if case == "in-plane force" { 0.07 } else { 0.01 };
        assert!(e.abs() < bound, "{recipe}: {case}: {e}");
    }
    // The first four modes: within 2% and MAC above 0.99 (measured at most +1.56%, the
    // third, and MAC 0.995 or more).
    for p in v["modes"].as_array().unwrap() {
        let (e, mac) = (p["error"].as_f64().unwrap(), p["mac"].as_f64().unwrap());
        assert!(e.abs() < 0.02 && mac > 0.99, "{recipe}: {p}");
        assert_eq!(p["mode"], p["beam_mode"], "{recipe}: paired one to one");
    }
    r["stiffness"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| serde_json::from_value(k.clone()).unwrap())
        .collect()
}

/// The plate (71.7 GPa, 60 x 2.25 mm, centred on x = 44) and the two edge rods (3 mm
/// diameter, at x = 0 and x = 100): EA = E (A_plate + 2 A_rod), and in-plane bending about
/// the axis at x = 44 by the parallel-axis theorem, EI = E (t b^3 / 12 + A_rod (44^2 + 56^2)
/// + 2 pi r^4 / 4).
fn hand_section() -> (f64, f64) {
    let e = 71.7e3;
    let rod = std::f64::consts::PI * 1.5f64.powi(2);
    let rod_i = std::f64::consts::PI * 1.5f64.powi(4) / 4.0;
    let ea = e * (60.0 * 2.25 + 2.0 * rod);
    let ei = e
        * (2.25 * 60.0f64.powi(3) / 12.0 + rod * (44.0f64.powi(2) + 56.0f64.powi(2)) + 2.0 * rod_i);
    (ea, ei)
}

#[test]
fn the_decks_rbe3_axis_reduces_through_its_rigid_tip() {
    let k = check("plate_spar_wing/fem2beam.toml");
    assert_eq!(k.len(), 11);
    let (ea, ei) = hand_section();
    // Away from the root and the tip (St Venant: a section depth or so), within 1% of the
    // hand values; measured +0.1% and +0.0%.
    for el in &k[2..9] {
        assert!(
            (el[0][0] / ea - 1.0).abs() < 0.01,
            "EA {} against {ea}",
            el[0][0]
        );
        assert!(
            (el[3][3] / ei - 1.0).abs() < 0.01,
            "EI {} against {ei}",
            el[3][3]
        );
    }
}

#[test]
fn a_straight_axis_on_the_rib_stations_gives_the_same_beam() {
    let own = check("plate_spar_wing/fem2beam.toml");
    let straight = check("plate_spar_wing/straight.toml");
    for (a, b) in own.iter().zip(&straight) {
        for i in 0..4 {
            assert!((a[i][i] / b[i][i] - 1.0).abs() < 1e-6, "{a:?} {b:?}");
        }
    }
}

/// Nodes 36.7 mm apart, most between the ribs (50 mm apart): each reads the ribs either side
/// of it, each rib's motion at the node interpolated, so the stiffness is the rib bays'
/// (before, one fit over both ribs read the slope between them as a rotation, and EI out of
/// plane came out 12 times too high in a bay holding two nodes).
#[test]
fn evenly_spaced_nodes_between_the_ribs_read_the_ribs() {
    let even = check("plate_spar_wing/even.toml");
    let (ea, ei) = hand_section();
    let ribs = check("plate_spar_wing/straight.toml");
    let ei_out = ribs[5][2][2];
    for el in &even[2..13] {
        assert!((el[0][0] / ea - 1.0).abs() < 0.01, "EA {}", el[0][0]);
        assert!((el[3][3] / ei - 1.0).abs() < 0.01, "EI in {}", el[3][3]);
        assert!(
            (el[2][2] / ei_out - 1.0).abs() < 0.02,
            "EI out {}",
            el[2][2]
        );
    }
}

/// With whole 6x6 sections (`whole.toml`): each element carries the flexibility its six tip
/// cases measure, so the tip responses are the built-up model's by construction (measured
/// within 0.01%, the in-plane force included, +6.5% with the 4x4) and the test is the modes,
/// which nothing was fitted to. Measured against the built-up model's first five: +0.03,
/// +0.04, +1.24, -0.40, +1.35% (with the 4x4: -0.04, -0.43, +1.53, -0.53, -3.01%), MAC 0.996
/// or more. The 4x4 the elements summarise is the 4x4 route's, EA and in-plane EI within 0.2%
/// of the hand values away from the ends.
#[test]
fn whole_sections_carry_the_in_plane_frame_and_the_fifth_mode() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args([
            "run",
            common::sample("plate_spar_wing/whole.toml")
                .to_str()
                .unwrap(),
        ])
        .args(["--modes", "5", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("whole 6x6 sections"), "{stdout}");
    let red = common::read_json(dir.path().join("reduction.json"));
    assert_eq!(red["reductions"][0]["section"], "6x6");
    let model = common::read_json(dir.path().join("beam_12.json"));
    let elements = model["members"][0]["elements"].as_array().unwrap();
    assert!(elements.iter().all(|e| e["stiffness_6x6"].is_array()));
    let (ea, ei) = hand_section();
    for e in &elements[2..9] {
        let k = &e["stiffness"];
        let (got_ea, got_ei) = (k[0][0].as_f64().unwrap(), k[3][3].as_f64().unwrap());
        assert!((got_ea / ea - 1.0).abs() < 0.01, "EA {got_ea} against {ea}");
        assert!((got_ei / ei - 1.0).abs() < 0.01, "EI {got_ei} against {ei}");
    }
    let v = common::read_json(dir.path().join("validation.json"));
    let v = &v["validations"][0];
    for t in v["members"][0]["tip"].as_array().unwrap() {
        let e = t["error"].as_f64().unwrap();
        assert!(e.abs() < 1e-3, "{t}");
    }
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 5);
    for p in modes {
        let (e, mac) = (p["error"].as_f64().unwrap(), p["mac"].as_f64().unwrap());
        assert!(e.abs() < 0.015 && mac > 0.99, "{p}");
        assert_eq!(p["mode"], p["beam_mode"], "paired one to one: {p}");
    }
}

/// The tip choices on this deck: its rigid tip by default, its RBE3 9012 when asked, and no
/// end plane, whose load-carrying grids (the plate's edge and the edge members' ends) lie
/// nearly on a line.
#[test]
fn tip_choices_are_found_or_refused_by_name() {
    let r = read_deck(
        &common::sample("plate_spar_wing/plate_spar_wing.bdf"),
        &ReadOptions::default(),
    );
    assert!(r.is_usable());
    let d = &r.deck;
    let all = vec![true; d.grids.len()];
    let member = |tip: TipChoice| MemberRecipe {
        name: "wing".into(),
        start: [44.0, 0.0, 0.0],
        end: [44.0, 550.0, 0.0],
        tip,
        ..Default::default()
    };
    let auto = member_tip(d, &member(TipChoice::Auto), &all).unwrap();
    assert_eq!(
        auto.kind,
        TipKind::Rigid {
            card: "RBE2",
            eid: 40001,
            grid: 200004
        }
    );
    let rbe3 = member_tip(d, &member(TipChoice::Rbe3), &all).unwrap();
    assert_eq!(rbe3.kind, TipKind::Rbe3 { eid: 9012 });
    let plane = member_tip(d, &member(TipChoice::Plane), &all)
        .expect_err("a degenerate end plane is refused");
    assert!(
        plane.to_string().contains("station 550") && plane.to_string().contains("tip = \"region\""),
        "{plane}"
    );
    let region = member_tip(d, &member(TipChoice::Region), &all).unwrap();
    assert!(matches!(region.kind, TipKind::Region { .. }), "{region:?}");
    // A grid the recipe names is loaded directly.
    let given = member_tip(
        d,
        &MemberRecipe {
            tip_grid: Some(9012),
            ..member(TipChoice::Auto)
        },
        &all,
    )
    .unwrap();
    assert_eq!(given.kind, TipKind::Grid { grid: 9012 });
}

/// A recipe that cannot load its tip still writes its set-up picture: the structure, the
/// axis and its nodes, so the user sees why; `reduce` exits 1 naming the tip's trouble.
#[test]
fn the_set_up_picture_is_written_when_the_tip_fails() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(
        common::sample("plate_spar_wing/plate_spar_wing.bdf"),
        dir.path().join("plate_spar_wing.bdf"),
    )
    .unwrap();
    let recipe = std::fs::read_to_string(common::sample("plate_spar_wing/straight.toml")).unwrap()
        + "tip = \"plane\"\n";
    std::fs::write(dir.path().join("r.toml"), recipe).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["reduce", dir.path().join("r.toml").to_str().unwrap()])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(
        stdout.contains("tip = \"plane\": the end plane at station 550"),
        "{stdout}"
    );
    let svg = std::fs::read_to_string(dir.path().join("reduced/setup.svg")).unwrap();
    // Twelve nodes drawn in each of the two views, and no tip grid (none was found).
    assert_eq!(
        svg.matches("r=\"4\" fill=\"white\"").count(),
        2 * 12 + 1,
        "{svg}"
    );
    assert_eq!(
        svg.matches("fill=\"#d62728\"").count(),
        1,
        "the legend's square alone"
    );
    assert!(!dir.path().join("reduced/beam_12.json").exists());
}

/// Read at the nodes' planes, the 16 even nodes between the ribs find only the plate and its
/// two edge members there (nearly a line): the 14 inner nodes read their slices, and the
/// reduction names them.
#[test]
fn planes_without_ribs_fall_back_to_slices_and_say_so() {
    let dir = tempfile::tempdir().unwrap();
    let even = std::fs::read_to_string(common::sample("plate_spar_wing/even.toml")).unwrap();
    let deck = common::sample("plate_spar_wing/plate_spar_wing.bdf");
    let text = even.replace(
        "deck = \"plate_spar_wing.bdf\"",
        &format!("deck = {:?}", deck.to_str().unwrap()),
    ) + "interpolation = \"planes\"\n";
    assert!(text.contains(deck.to_str().unwrap()));
    let recipe = dir.path().join("planes.toml");
    std::fs::write(&recipe, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["reduce", recipe.to_str().unwrap(), "--out"])
        .arg(dir.path().join("o"))
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{said}");
    assert!(
        said.contains("warning: member wing: node(s) 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15 at 16 nodes stand where no section fixes a rigid motion well in their plane (no rib there): they read their slices"),
        "{said}"
    );
    assert!(said.contains("member wing at 16 nodes (interpolation over the nodes' planes)"));
}
