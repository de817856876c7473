//! Fuzzing the reduction recipe (issue 17: a property test per input kind): box_beam's
//! recipe with a selection, a frame, a cut, a tip load, explicit stations, mixed inertia
//! and a store mounted on its bushes (tests/mounted.rs), one number replaced
//! (huge, zero, negative, tiny, not a number) or one line dropped, reduced by the binary.
//! Each run must exit 0 or 1, never panic or abort; an exit 0 must have written beam models
//! whose every number is finite; no temporary file may be left behind.
//!
//! Each case is a whole reduction (0.3 s), so the default is 24 cases a property; longer runs:
//! `PROPTEST_CASES=2000 cargo test --release --test fuzz_recipe`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_recipe -- --nocapture`
//! (README, "Fuzzing").

mod common;

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::{property, replacement, with_line_dropped, with_number_replaced};

const VALID: &str = r#"deck = "box_beam.bdf"
units = "N, mm, t, s"
subcase = 1

[[member]]
name = "beam"
start = [0.0, 0.0, 0.0]
end = [2000.0, 0.0, 0.0]
stations = [[0.0, 400.0, 800.0, 1000.0, 1200.0, 1600.0, 2000.0]]
band = [-150.0, 150.0]
pids = [1, 2, 3]
up = [0.0, 0.0, 1.0]
cut = [0.1, 0.0, 1.0e-3]
tip_force = 10.0
tip_moment = 5000.0
mass = "mixed"

[[element_set]]
name = "store"
pids = [9, 98]
as = "mounted"
host = "beam"
"#;

/// Reduces `recipe` beside a copy of the box beam: the exit code, what was said and the
/// output folder (in the returned temporary folder).
fn reduce(recipe: &str) -> (Option<i32>, String, std::path::PathBuf, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("box_beam.bdf"), common::store_deck(15.8)).unwrap();
    let path = dir.path().join("recipe.toml");
    std::fs::write(&path, recipe).unwrap();
    let out = dir.path().join("out");
    let (code, said) = common::fem2beam_says(&[
        "reduce",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    (code, said, out, dir)
}

/// Reduces `recipe`; panics on a crash or a non-finite number written.
fn exercise(recipe: &str) {
    let (code, said, out, _dir) = reduce(recipe);
    assert!(
        matches!(code, Some(0) | Some(1)),
        "exit {code:?} for\n{recipe}\n{said}"
    );
    assert!(!said.contains("panicked"), "{said}");
    let written: Vec<std::path::PathBuf> = std::fs::read_dir(&out)
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    for p in &written {
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        assert!(!name.contains(".tmp"), "left behind: {name}");
        if name.starts_with("beam_") && name.ends_with(".json") {
            let text = std::fs::read_to_string(p).unwrap();
            assert!(
                !text.contains("null") && !text.contains("NaN"),
                "{name} holds a number that is not finite, for\n{recipe}"
            );
        }
    }
    if code == Some(0) {
        assert!(
            written
                .iter()
                .any(|p| p.to_string_lossy().ends_with(".json")),
            "exit 0 without a beam model, for\n{recipe}\n{said}"
        );
    }
}

#[test]
fn the_recipe_is_valid() {
    let (code, said, out, _dir) = reduce(VALID);
    assert_eq!(code, Some(0), "{said}");
    let model = common::read_json(out.join("beam_7.json"));
    assert_eq!(model["members"][0]["nodes"].as_array().unwrap().len(), 7);
    assert_eq!(model["members"][1]["name"], "store", "{model}");
}

#[test]
fn a_number_replaced_is_reduced_or_refused() {
    property(
        file!(),
        "recipe: a number replaced",
        24,
        (
            0usize..64,
            replacement("\"x\"", &["4999", "3", "2000.0", "99"]),
        ),
        |(k, v)| {
            exercise(&with_number_replaced(VALID, k, &v));
            Ok(())
        },
    );
}

#[test]
fn a_line_dropped_is_reduced_or_refused() {
    property(file!(), "recipe: a line dropped", 24, 0usize..22, |k| {
        exercise(&with_line_dropped(VALID, k));
        Ok(())
    });
}
