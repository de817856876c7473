//! Fuzzing the aero recipe and what runs it: tests/aero_recipe.rs's Goland recipe (with
//! reference data and two regions) with one number replaced (huge, zero, negative, not a
//! number), a line dropped, or raw text, read and then distributed over the Goland wing's
//! beam model. Each must give a distribution or an error, never panic.
//!
//! Longer runs: `PROPTEST_CASES=10000 cargo test --release --test fuzz_aero_recipe`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_aero_recipe -- --nocapture`
//! (README, "Fuzzing").

#[path = "common/goland.rs"]
mod goland;

use std::path::Path;

use fem2beam::aero::distribution::distribute;
use fem2beam::aero::recipe;

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::{property, replacement, with_line_dropped, with_number_replaced};

fn valid() -> String {
    let polar = Path::new(env!("CARGO_MANIFEST_DIR")).join("airfoils/xhale/naca0012_re150k.tsv");
    format!(
        r#"model = "goland.json"
alpha = [-4.0, -2.0, 0.0, 2.0, 4.0]
design_alpha = 2.0
fit = [-4.0, 4.0]
symmetric = true
lift = "vlm"

[[surface]]
member = "wing"
chord = [[0.0, 1.8288], [6.096, 1.5]]
axis = 0.33
twist = [[0.0, 1.0], [6.096, -1.0]]
[[surface.airfoil]]
at = 0.0
polar = ["{p}"]
camber = "naca2412"
[[surface.airfoil]]
at = 6.0
polar = ["{p}"]

[vlm]
chord_panels = 2
chord_spacing = "cosine"
span_panels = 1

[[region]]
name = "inboard"
member = "wing"
from = 0.0
to = 3.048

[[region]]
name = "outboard"
member = "wing"
from = 3.048
to = 6.096

[reference]
area = 22.296
chord = 1.8288
point = [0.0, 0.0, 0.0]
table = [[-4.0, -0.30, 0.030, 0.040], [0.0, 0.01, 0.020, 0.002], [4.0, 0.31, 0.031, -0.037]]
"#,
        p = polar.display()
    )
}

fn exercise(text: &str) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("goland.json"), goland::goland(6).to_json()).unwrap();
    let p = dir.path().join("recipe.toml");
    std::fs::write(&p, text).unwrap();
    if let Ok(loaded) = recipe::load(&p) {
        if let Ok(d) = distribute(&loaded, &goland::goland(6)) {
            let _ = fem2beam::aero::fitted_file::aero_file(&loaded.recipe, &d, "fuzz");
        }
    }
}

#[test]
fn the_recipe_is_valid() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("goland.json"), goland::goland(6).to_json()).unwrap();
    let p = dir.path().join("recipe.toml");
    std::fs::write(&p, valid()).unwrap();
    let d = distribute(&recipe::load(&p).unwrap(), &goland::goland(6)).unwrap();
    assert_eq!(d.nodes.len(), 7);
}

#[test]
fn a_number_replaced_never_panics() {
    property(
        file!(),
        "aero recipe: a number replaced",
        256,
        (0usize..200, replacement("\"x\"", &["100000"])),
        |(k, v)| {
            exercise(&with_number_replaced(&valid(), k, &v));
            Ok(())
        },
    );
}

#[test]
fn a_line_dropped_never_panics() {
    property(
        file!(),
        "aero recipe: a line dropped",
        256,
        0usize..80,
        |k| {
            exercise(&with_line_dropped(&valid(), k));
            Ok(())
        },
    );
}

#[test]
fn raw_text_never_panics() {
    property(
        file!(),
        "aero recipe: raw text",
        256,
        "\\PC{0,200}",
        |s: String| {
            exercise(&s);
            Ok(())
        },
    );
}
