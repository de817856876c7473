//! A part carried as one body on its measured spring (the recipe's `as = "mounted"`, issue
//! 16's control surfaces on hinges; docs/method.md, "Mounted parts"). The reference is a
//! store of known springs by hand and the built-up model as fem2beam solves it.

mod common;

use std::path::Path;

/// The bushes' stiffness (N/mm, each translation): soft, so that the store's own modes
/// (16 to 49 Hz on them) fall among the box's (its first bending 27.6 Hz).
const K: f64 = 15.8;

fn recipe(dir: &Path, sets: &str) -> std::path::PathBuf {
    std::fs::write(dir.join("store.bdf"), common::store_deck(K)).unwrap();
    let path = dir.join("fem2beam.toml");
    std::fs::write(
        &path,
        format!("deck = \"store.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [11, 21]\npids = [1, 2, 3]\n{sets}"),
    )
    .unwrap();
    path
}

const MOUNTED: &str = "[[element_set]]\nname = \"store\"\npids = [9, 98]\nas = \"mounted\"\n";

fn run(recipe: &Path) -> (Option<i32>, String) {
    common::fem2beam_says(&["run", recipe.to_str().unwrap()])
}

/// The 6x6 of springs `k` (translations) at `points`, about `cg`: sum T_i^T k T_i with
/// T_i = [I, -[r_i]x], r_i = x_i - x_cg.
fn springs_by_hand(points: &[[f64; 3]], cg: [f64; 3], k: f64) -> [[f64; 6]; 6] {
    let mut out = [[0.0; 6]; 6];
    for p in points {
        let r = [p[0] - cg[0], p[1] - cg[1], p[2] - cg[2]];
        // Rows of T: u_i = u - r x theta... written out: T = [I | -skew(r)].
        let skew = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]];
        let t: [[f64; 6]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                if j < 3 {
                    f64::from(u8::from(i == j))
                } else {
                    -skew[i][j - 3]
                }
            })
        });
        for a in 0..6 {
            for b in 0..6 {
                out[a][b] += k * (0..3).map(|i| t[i][a] * t[i][b]).sum::<f64>();
            }
        }
    }
    out
}

#[test]
fn a_store_on_bushes_is_carried_on_the_bushes_it_hangs_from() {
    let dir = tempfile::tempdir().unwrap();
    let (code, text) = run(&recipe(dir.path(), MOUNTED));
    assert_eq!(code, Some(0), "{text}");
    assert!(
        text.contains("element set store: mounted on node"),
        "{text}"
    );
    let reduced = dir.path().join("reduced");
    for set in ["11", "21"] {
        let model = common::read_json(reduced.join(format!("beam_{set}.json")));
        let store = model["members"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["name"] == "store")
            .unwrap_or_else(|| panic!("no store member: {model}"));
        // Its mass by hand: the plate 200 x 100 x 10 mm at 2.7e-9 t/mm^3 and the CONM2; its
        // CG between them, 100 mm apart: z = -50 - 100 (1e-3 / 1.54e-3).
        let m = store["inertia"][0]["mass"].as_f64().unwrap();
        assert!((m - 1.54e-3).abs() < 1e-12, "{m}");
        let cg: Vec<f64> = serde_json::from_value(store["nodes"][0]["position"].clone()).unwrap();
        let z = -50.0 - 100.0 * 1.0e-3 / 1.54e-3;
        assert!(
            (cg[0] - 1500.0).abs() < 1e-9 && cg[1].abs() < 1e-9 && (cg[2] - z).abs() < 1e-9,
            "{cg:?}"
        );
        // The spring against the box: the four bushes by hand about the CG, each term
        // within 0.5% of the diagonal it couples (measured within 0.08%; the box and the
        // plate add their own small flexibility in series).
        let spring = model["constraints"]
            .as_array()
            .unwrap()
            .iter()
            .find_map(|c| c.get("spring"))
            .unwrap_or_else(|| panic!("no spring: {model}"));
        let kk: Vec<Vec<f64>> = serde_json::from_value(spring["stiffness"].clone()).unwrap();
        let points: Vec<[f64; 3]> = [
            [1400.0, -50.0],
            [1600.0, -50.0],
            [1600.0, 50.0],
            [1400.0, 50.0],
        ]
        .iter()
        .map(|p| [p[0], p[1], -50.0])
        .collect();
        let hand = springs_by_hand(&points, [1500.0, 0.0, z], K);
        for a in 0..6 {
            for b in 0..6 {
                let scale = (hand[a][a] * hand[b][b]).sqrt();
                assert!(
                    (kk[a][b] - hand[a][b]).abs() < 5e-3 * scale,
                    "set {set}: K{}{} {} against {} by hand",
                    a + 1,
                    b + 1,
                    kk[a][b],
                    hand[a][b]
                );
            }
        }
    }
    // The reduction's summary names the part, its host node and its spring, per set.
    let summary = common::read_json(reduced.join("reduction.json"));
    let parts: Vec<&serde_json::Value> = summary["reductions"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["mounted"] == true)
        .collect();
    assert_eq!(parts.len(), 2, "{summary}");
    for p in parts {
        assert_eq!(p["member"], "store", "{p}");
        assert!((p["mass"].as_f64().unwrap() - 1.54e-3).abs() < 1e-12, "{p}");
        assert!(p["host_node"].as_u64().is_some(), "{p}");
        let k33 = p["spring"][2][2].as_f64().unwrap();
        assert!((k33 / (4.0 * K) - 1.0).abs() < 5e-3, "{p}");
    }
    // The modes against the built-up model: the first four (the store swaying and rolling
    // on its bushes, the box bending with it) within 0.3% and MAC 0.99 (measured at most
    // 0.08%). Lumped into its slices, rigid, the store's first mode came out +180% and the
    // third and fourth found no beam mode.
    let v = common::read_json(reduced.join("validation.json"));
    for s in v["validations"].as_array().unwrap() {
        let mass = &s["mass"];
        let (b, d) = (
            mass["beam_mass"].as_f64().unwrap(),
            mass["deck_mass"].as_f64().unwrap(),
        );
        assert!((b / d - 1.0).abs() < 1e-12, "set {}: {mass}", s["set"]);
        for p in &s["modes"].as_array().unwrap()[..4] {
            let e = p["error"].as_f64().unwrap_or(f64::NAN);
            assert!(e.abs() < 0.003, "set {}: {p}", s["set"]);
            assert!(p["mac"].as_f64().unwrap() > 0.99, "set {}: {p}", s["set"]);
        }
    }
}

/// A store modelled as a stick: three CBAR grids along the box's bottom edge (beside grids
/// 2803, 3003, 3203), each on a CBUSH to the box and carrying a CONM2.
fn stick_store_deck() -> String {
    let src = std::fs::read_to_string(common::sample("box_beam/box_beam.bdf")).unwrap();
    let mut add = String::new();
    for (i, (g, x)) in [("2803", 1400.0), ("3003", 1500.0), ("3203", 1600.0)]
        .iter()
        .enumerate()
    {
        add += &format!("GRID,{},,{x:.1},-50.0,-50.0\n", 9011 + i);
        add += &format!("CBUSH,{},98,{g},{},,,,0\n", 9211 + i, 9011 + i);
        add += &format!("CONM2,{},{},0,1.0e-4\n", 9311 + i, 9011 + i);
    }
    add += "CBAR,9501,97,9011,9012,0.0,1.0,0.0\nCBAR,9502,97,9012,9013,0.0,1.0,0.0\n";
    add += "PBAR,97,1,100.0,1000.0,1000.0,2000.0\n";
    add += &format!("PBUSH,98,K,{K},{K},{K}\n");
    src.replace("ENDDATA", &format!("{add}ENDDATA"))
}

#[test]
fn a_store_on_a_line_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let path = recipe(
        dir.path(),
        "[[element_set]]\nname = \"stick\"\npids = [97, 98]\nas = \"mounted\"\n",
    );
    std::fs::write(dir.path().join("store.bdf"), stick_store_deck()).unwrap();
    let (code, text) = run(&path);
    assert_ne!(code, Some(0), "{text}");
    assert!(
        text.contains("element set stick: its grids with mass do not fix a rigid motion")
            && text.contains("a store modelled as a stick of beams"),
        "{text}"
    );
}

/// A store the deck holds itself (its hub on an SPC) does not move under its loads: the
/// beam clamps it, and says why, instead of tying it to the box.
#[test]
fn a_store_the_deck_holds_is_clamped() {
    let dir = tempfile::tempdir().unwrap();
    let path = recipe(dir.path(), MOUNTED);
    let deck = common::store_deck(K).replace("ENDDATA", "SPC1,1,123456,9005\nENDDATA");
    std::fs::write(dir.path().join("store.bdf"), deck).unwrap();
    let (code, text) = run(&path);
    assert_eq!(code, Some(0), "{text}");
    assert!(
        text.contains("element set store: it does not move under its own inertial loads, so the deck holds it"),
        "{text}"
    );
    let model = common::read_json(dir.path().join("reduced").join("beam_11.json"));
    let store = model["members"][1]["nodes"][0]["id"].clone();
    assert!(
        model["constraints"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["clamped"]["node"] == store),
        "{model}"
    );
}

#[test]
fn a_mounted_set_is_refused_where_it_cannot_be_carried() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "[[element_set]]\nname = \"store\"\npids = [9, 98]\nas = \"mounted\"\nhost = \"pylon\"\n",
            "element set store: `host` names pylon, which is no member of the recipe",
        ),
        (
            "[[element_set]]\nname = \"store\"\npids = [9, 98]\nas = \"keep\"\nhost = \"beam\"\n",
            "element set store: `host` names the member a mounted set hangs on: it needs `as = \"mounted\"`",
        ),
        // The bushes alone: each of their grids is shared with the box or the plate.
        (
            "[[element_set]]\nname = \"bushes\"\npids = [98]\nas = \"mounted\"\n",
            "element set bushes: every grid of its elements is shared with other elements",
        ),
    ];
    for (set, why) in cases {
        let (code, text) = run(&recipe(dir.path(), set));
        assert_ne!(code, Some(0), "{set}: {text}");
        assert!(text.contains(why), "{set}: {text}");
        assert!(!dir.path().join("reduced").join("beam_11.json").exists());
    }
}
