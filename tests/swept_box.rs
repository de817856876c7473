//! The swept_box sample (tools/make_swept_box.py): box_beam's box swept 30 degrees with its
//! ribs, its grid rows and its root streamwise, as a transport wing's are. Cut normal to the
//! axis, every plane cuts the ribs into pieces; cut along them (`cut = [0, 1, 0]`), each node
//! reads whole streamwise sections (docs/method.md, "Oblique sections"). References: the
//! thin-walled section of the box normal to its axis (as tests/reduce.rs states it), and the
//! built-up model as fem2beam solves it.
//!
//! Thin-walled theory for the normal section b x h = 200 x 100, skins t1 = 2, webs t2 = 3,
//! E = 7e4, nu = 0.3 (G = E / 2.6):
//!   EA = E (2 b t1 + 2 h t2)
//!   GJ = G 4 (b h)^2 / (2 b / t1 + 2 h / t2)               (Bredt-Batho)
//!   EI out of plane = E (2 b t1 (h/2)^2 + 2 t2 h^3 / 12)
//!   EI in plane     = E (2 t1 b^3 / 12 + 2 h t2 (b/2)^2)

mod common;

use std::path::Path;
use std::process::Command;

use fem2beam::bdf::{read_deck, ReadOptions};
use fem2beam::fem::solve::assemble;
use fem2beam::reduce::reading::{node_grids, NodeReading};
use fem2beam::reduce::recipe::{Interpolation, TipChoice};
use fem2beam::reduce::stiffness::{node_fits, section_stiffness, solve_tip_cases};
use fem2beam::reduce::tip::{find_tip, TipRequest};
use fem2beam::reduce::{Layout, ReferenceAxis};
use nalgebra::Vector3;

/// The axis: 2000 mm along (sin 30, cos 30, 0) from the root box's centre.
fn axis(nodes: usize) -> ReferenceAxis {
    ReferenceAxis::new(
        Vector3::zeros(),
        Vector3::new(1000.0, 2000.0 * 30f64.to_radians().cos(), 0.0),
        &Layout::Even(nodes),
    )
    .unwrap()
}

fn run(dir: &Path, recipe: &str) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["run", recipe, "--out"])
        .arg(dir)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr),
    )
}

/// Cut along the ribs, 15 nodes read over the streamwise sections: every element more than
/// one and a half box widths (300 mm) from the root and the tip has EA and both EIs within
/// 1% of thin-walled theory (measured within 0.13%), and GJ within 3% (measured +2.0% on
/// every one of them; box_beam, its ribs normal to the same box, +0.1%; the beam gives the
/// built-up tip twist to 0.1%, below, and whether the 2% is the swept built-up box's or the
/// oblique reading's is not separated).
#[test]
fn cut_along_its_ribs_the_swept_box_is_the_thin_walled_section() {
    let path = common::sample("swept_box/swept_box.bdf");
    let r = read_deck(&path, &ReadOptions::default());
    assert!(r.is_usable());
    let d = r.deck;
    let a = assemble(&d, 1).unwrap();
    let axis = axis(15).with_cut(Some(Vector3::y())).unwrap();
    let reading = NodeReading::all(d.grids.len());
    let (grids, used) = node_grids(&d, &axis, &reading).unwrap();
    assert_eq!(
        used,
        Interpolation::Sections,
        "the streamwise rows are sections"
    );
    let owned = vec![true; d.grids.len()];
    let tip = find_tip(
        &d,
        &TipRequest {
            axis: &axis,
            owned: &owned,
            selected: &owned,
            choice: TipChoice::Auto,
            grid: None,
        },
    )
    .unwrap();
    // The whole streamwise tip rib and box: 24 perimeter grids (the rib's interior grids
    // carry nothing along the axis).
    assert_eq!(tip.grids, 24, "{tip:?}");
    let tips = solve_tip_cases(&d, &a, &axis, tip, (None, None)).unwrap();
    let fits = node_fits(&d, &axis, &grids).unwrap();
    let k = section_stiffness(&a, &axis, &fits, &tips).unwrap();
    let theory = common::thin_walled_box(200.0, 100.0, 2.0, 3.0, 7.0e4);
    let bound = [0.01, 0.03, 0.01, 0.01];
    let names = ["EA", "GJ", "EI out of plane", "EI in plane"];
    let mut checked = 0;
    for el in &k {
        if el.station - el.length / 2.0 < 300.0 || el.station + el.length / 2.0 > 1700.0 {
            continue;
        }
        checked += 1;
        for i in 0..4 {
            let r = el.k[(i, i)] / theory[i];
            assert!(
                (r - 1.0).abs() < bound[i],
                "station {}: {} ratio {r}",
                el.station,
                names[i]
            );
        }
    }
    assert_eq!(checked, 8);
}

/// The sample's recipe (cut along the ribs) against the built-up model: tips within 0.5%
/// (measured at most 0.11%), the first three modes within 1.5% and MAC above 0.97 (measured
/// +0.05, +0.17, -0.06% at 15 nodes, +0.18, +0.15, +1.19% at 29); the built-up fourth mode
/// (275 Hz, the first of the skin panels' own modes) is said to have no beam match, not
/// given a frequency error.
#[test]
fn the_swept_box_recipe_matches_the_built_up_box() {
    let dir = tempfile::tempdir().unwrap();
    let recipe = common::sample("swept_box/fem2beam.toml");
    let (code, said) = run(dir.path(), recipe.to_str().unwrap());
    assert_eq!(code, Some(0), "{said}");
    assert!(
        said.contains("cut by planes normal to (0.0000, 1.0000, 0.0000)"),
        "{said}"
    );
    assert!(!said.contains("ribs lean"), "{said}");
    let report = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(
        report.contains("Sections and slices are cut by oblique planes (`cut`; docs/method.md, \"Oblique sections\"): box normal to (0, 1, 0)."),
        "{report}"
    );
    let red = common::read_json(dir.path().join("reduction.json"));
    assert_eq!(
        red["reductions"][0]["cut"],
        serde_json::json!([0.0, 1.0, 0.0])
    );
    let val = common::read_json(dir.path().join("validation.json"));
    for set in val["validations"].as_array().unwrap() {
        for t in set["members"][0]["tip"].as_array().unwrap() {
            let e = t["error"].as_f64().unwrap();
            assert!(e.abs() < 0.005, "{}: {t}", set["set"]);
        }
        let modes = set["modes"].as_array().unwrap();
        for p in &modes[..3] {
            let (e, mac) = (p["error"].as_f64().unwrap(), p["mac"].as_f64().unwrap());
            assert!(e.abs() < 0.015 && mac > 0.97, "{}: {p}", set["set"]);
            assert_eq!(p["mode"], p["beam_mode"], "paired one to one");
        }
        assert_eq!(modes[3]["matched"], false, "{}", modes[3]["candidates"]);
        assert!(modes[3]["error"].is_null());
    }
}

/// The same deck cut normal to its axis: the reduction warns, naming the ribs' lean (30
/// degrees) and the cut that follows them, and `nodes = "ribs"` is refused with the same
/// advice rather than finding a rib per piece. (Its numbers, cut so: the in-plane tip +5.0%
/// at 15 nodes and the root read as a spring; SOURCE.md.)
#[test]
fn cut_across_its_ribs_the_swept_box_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let deck = common::sample("swept_box/swept_box.bdf");
    let head = format!(
        "deck = {:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"box\"\nstart = [0.0, 0.0, 0.0]\nend = [1000.0, 1732.0508, 0.0]\n",
        deck.to_str().unwrap()
    );
    let advice = "the ribs lean 30.0 degrees from the planes that cut the member into sections and slices (their mean normal (0.0000, 1.0000, 0.0000); the cut's (0.5000, 0.8660, 0.0000)), so each plane cuts them into pieces and no node reads a whole rib: give `cut = [0.0000, 1.0000, 0.0000]`";
    let normal = dir.path().join("normal.toml");
    std::fs::write(&normal, format!("{head}nodes = [15]\n")).unwrap();
    let (code, said) = run(&dir.path().join("a"), normal.to_str().unwrap());
    assert_eq!(code, Some(0), "{said}");
    assert!(
        said.contains(&format!("warning: member box: {advice}")),
        "{said}"
    );
    let ribs = dir.path().join("ribs.toml");
    std::fs::write(&ribs, format!("{head}nodes = \"ribs\"\n")).unwrap();
    let (code, said) = run(&dir.path().join("b"), ribs.to_str().unwrap());
    assert_eq!(code, Some(1), "{said}");
    assert!(
        said.contains(&format!("member box: nodes = \"ribs\": {advice}")),
        "{said}"
    );
    assert!(!dir.path().join("b").join("beam_8.json").exists());
}

/// With the cut along the ribs, `nodes = "ribs"` finds the sample's eight rib bays (ribs
/// every 247.4 mm of y, 285.7 mm of axis) and reads each node's rib section.
#[test]
fn nodes_at_the_streamwise_ribs() {
    let dir = tempfile::tempdir().unwrap();
    let deck = common::sample("swept_box/swept_box.bdf");
    let recipe = dir.path().join("ribs.toml");
    std::fs::write(
        &recipe,
        format!(
            "deck = {:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"box\"\nstart = [0.0, 0.0, 0.0]\nend = [1000.0, 1732.0508, 0.0]\nnodes = \"ribs\"\ncut = [0.0, 1.0, 0.0]\n",
            deck.to_str().unwrap()
        ),
    )
    .unwrap();
    let (code, said) = run(&dir.path().join("o"), recipe.to_str().unwrap());
    assert_eq!(code, Some(0), "{said}");
    let line = said
        .lines()
        .find(|l| l.contains("nodes at its ribs"))
        .unwrap_or_else(|| panic!("{said}"));
    let stations: Vec<f64> = line
        .split("nodes at stations ")
        .nth(1)
        .unwrap()
        .split(", ")
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(stations.len(), 8, "{line}");
    for (k, s) in stations.iter().enumerate() {
        let want = 2000.0 / 7.0 * k as f64;
        assert!((s - want).abs() < 1e-3, "{line}");
    }
}
