//! The members' inertia half lumped at the nodes and half on the elements (`mass =
//! "mixed"`; docs/method.md, "Mixed inertia"), on box_beam at 6 nodes (400 mm apart, the
//! box 200 x 100 mm): against the built-up model as fem2beam solves it.

mod common;

/// box_beam's recipe at 6 nodes with `mass = "<form>"`: the validation's JSON.
fn validated(dir: &std::path::Path, form: &str) -> serde_json::Value {
    let deck = common::sample("box_beam/box_beam.bdf");
    let recipe = dir.join(format!("{form}.toml"));
    std::fs::write(
        &recipe,
        format!("deck = {:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [6]\nmass = \"{form}\"\n", deck.to_str().unwrap()),
    )
    .unwrap();
    let json = dir.join(format!("{form}.json"));
    let (code, said) = common::fem2beam_says(&[
        "validate",
        recipe.to_str().unwrap(),
        "--out",
        dir.join(form).to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{said}");
    common::read_json(json)
}

fn errors(v: &serde_json::Value) -> Vec<f64> {
    v["validations"][0]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["error"].as_f64().unwrap())
        .collect()
}

/// Measured: lumped +0.11, +0.11, -0.98, +0.17%; mixed +0.04, +0.05, +0.16, +0.59%;
/// distributed -0.02, -0.01, +1.34, +1.02%. The mixed inertia's first three (both bendings
/// and the second out-of-plane) within 0.25%, its fourth within 1%, and the mass and CG
/// the deck's.
#[test]
fn mixed_inertia_on_a_coarse_box_beam() {
    let dir = tempfile::tempdir().unwrap();
    let lumped = errors(&validated(dir.path(), "lumped"));
    let v = validated(dir.path(), "mixed");
    let mixed = errors(&v);
    for (k, e) in mixed.iter().enumerate().take(3) {
        assert!(e.abs() < 2.5e-3, "mode {}: {mixed:?}", k + 1);
    }
    assert!(mixed[3].abs() < 0.01, "{mixed:?}");
    // The lumped beam's second out-of-plane mode is the one the mixed inertia mends.
    assert!(lumped[2] < -0.005, "{lumped:?}");
    let mass = &v["validations"][0]["mass"];
    let (b, d) = (
        mass["beam_mass"].as_f64().unwrap(),
        mass["deck_mass"].as_f64().unwrap(),
    );
    assert!((b / d - 1.0).abs() < 1e-12, "{mass}");
    for k in 0..3 {
        let (bc, dc) = (
            mass["beam_cg"][k].as_f64().unwrap(),
            mass["deck_cg"][k].as_f64().unwrap(),
        );
        assert!((bc - dc).abs() < 1e-9 * 2000.0, "{mass}");
    }
}
