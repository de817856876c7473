//! `nodes = "ribs"` (issue 16): a node on each plane where a rib stands. References: the
//! samples' generators (nastran_samples/*/SOURCE.md: plate_spar_wing's ribs every 50 mm from
//! y = 0 to 550, box_beam's every 200 mm from x = 0 to 2000) and the corpus README's rib
//! stations for bwb's wing.

mod common;

use std::path::Path;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// The stations the reduction put its nodes at, from the beam model's nodes.
fn node_stations(model: &Path) -> Vec<f64> {
    let m = common::read_json(model);
    m["members"][0]["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["station"].as_f64().unwrap())
        .collect()
}

fn close(got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{got:?} against {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= tol, "{got:?} against {want:?}");
    }
}

#[test]
fn plate_spar_nodes_at_its_ribs_are_the_rib_stations_recipe() {
    let dir = tempfile::tempdir().unwrap();
    let deck = common::sample("plate_spar_wing/plate_spar_wing.bdf");
    let rp = write(
        dir.path(),
        "ribs.toml",
        &format!("deck = {deck:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"wing\"\nstart = [44.0, 0.0, 0.0]\nend = [44.0, 550.0, 0.0]\nnodes = \"ribs\"\n"),
    );
    let out = dir.path().join("ribs");
    let (code, text) = common::fem2beam_says(&["reduce", &rp, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{text}");
    // Twelve ribs, the root's and the tip's among them.
    assert!(
        text.contains("member wing: nodes at its ribs (nodes = \"ribs\"): 12 rib planes found, nodes at stations 0.0000, 50.0000, 100.0000"),
        "{text}"
    );
    let want: Vec<f64> = (0..12).map(|k| 50.0 * k as f64).collect();
    close(&node_stations(&out.join("beam_12.json")), &want, 1e-9);
    // The same beam as the recipe that lists the rib stations by hand.
    let by_hand = dir.path().join("straight");
    let (code, text) = common::fem2beam_says(&[
        "reduce",
        common::sample("plate_spar_wing/straight.toml")
            .to_str()
            .unwrap(),
        "--out",
        by_hand.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{text}");
    // (The rib stations are means over the ribs' shells: equal to round-off.)
    common::same_tables(
        &common::station_table(&out.join("stations_12.csv")),
        &common::station_table(&by_hand.join("stations_12.csv")),
        1e-9,
    );
}

#[test]
fn box_beam_ribs_and_a_deck_without_ribs() {
    let dir = tempfile::tempdir().unwrap();
    let deck = common::sample("box_beam/box_beam.bdf");
    let rp = write(
        dir.path(),
        "ribs.toml",
        &format!("deck = {deck:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = \"ribs\"\n"),
    );
    let out = dir.path().join("ribs");
    let (code, text) = common::fem2beam_says(&["reduce", &rp, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{text}");
    let want: Vec<f64> = (0..11).map(|k| 200.0 * k as f64).collect();
    close(&node_stations(&out.join("beam_11.json")), &want, 1e-9);
    // plate_wing is a plate and a spar cap: no rib to stand a node on.
    let deck = common::sample("plate_wing/plate_wing.bdf");
    let rp = write(
        dir.path(),
        "plate.toml",
        &format!("deck = {deck:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"w\"\nstart = [0.0, 0.0, 0.0]\nend = [1000.0, 0.0, 0.0]\nnodes = \"ribs\"\n"),
    );
    let (code, text) = common::fem2beam_says(&[
        "reduce",
        &rp,
        "--out",
        dir.path().join("p").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{text}");
    assert!(
        text.contains("member w: nodes = \"ribs\": no rib stands between the root and the tip (0 rib planes found"),
        "{text}"
    );
    // A word that is not "ribs" is named with what is expected.
    let rp = write(
        dir.path(),
        "typo.toml",
        &format!("deck = {deck:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"w\"\nstart = [0.0, 0.0, 0.0]\nend = [1000.0, 0.0, 0.0]\nnodes = \"rib\"\n"),
    );
    let (code, text) = common::fem2beam_says(&["reduce", &rp]);
    assert_eq!(code, Some(1), "{text}");
    assert!(
        text.contains("a list of node counts, or \"ribs\""),
        "{text}"
    );
}
