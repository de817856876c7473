//! Issue 18: the main job moved from the CLI into the library (`fem2beam::job`) must write
//! the same numbers. `fem2beam run` on box_beam and swept_wing is compared, file by file,
//! with the outputs of the release before the move (commit e978730), kept in
//! tests/data/golden/: every JSON value and every CSV field equal, numbers to 1e-9
//! relative, and the same list of files written. Only the run's time is left out; the
//! deck and recipe paths match because the run is started where the golden one was, in
//! the repository's root.
//!
//! A change meant to move the numbers (a better method) re-blesses the files, and says so
//! in its commit: `FEM2BEAM_BLESS=1 cargo test --release --test same_numbers`.

use std::path::Path;
use std::process::{Command, Stdio};

use serde_json::Value;

const SAMPLES: [&str; 2] = ["box_beam", "swept_wing"];

/// Relative tolerance on every number: the outputs are bitwise repeatable today, so this
/// only leaves room for a harmless reordering of a sum.
const RELATIVE: f64 = 1e-9;

fn run_sample(sample: &str, out: &Path) {
    let root = env!("CARGO_MANIFEST_DIR");
    let status = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .current_dir(root)
        .args([
            "run",
            &format!("nastran_samples/{sample}/fem2beam.toml"),
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success(), "{sample}: run failed");
}

fn same_number(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= RELATIVE * a.abs().max(b.abs())
}

/// The first place where `got` differs from `want`, by its JSON path.
fn json_difference(want: &Value, got: &Value, path: &str) -> Option<String> {
    match (want, got) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            (!same_number(a, b)).then(|| format!("{path}: {b} against {a}"))
        }
        (Value::Object(a), Value::Object(b)) => {
            let keys = |o: &serde_json::Map<String, Value>| {
                o.keys()
                    .filter(|k| k.as_str() != "seconds")
                    .cloned()
                    .collect::<Vec<_>>()
            };
            if keys(a) != keys(b) {
                return Some(format!("{path}: keys {:?} against {:?}", keys(b), keys(a)));
            }
            keys(a)
                .iter()
                .find_map(|k| json_difference(&a[k], &b[k], &format!("{path}.{k}")))
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                return Some(format!("{path}: {} items against {}", b.len(), a.len()));
            }
            a.iter()
                .zip(b)
                .enumerate()
                .find_map(|(i, (x, y))| json_difference(x, y, &format!("{path}[{i}]")))
        }
        (a, b) => (a != b).then(|| format!("{path}: {b} against {a}")),
    }
}

fn csv_difference(want: &str, got: &str) -> Option<String> {
    let (w, g): (Vec<&str>, Vec<&str>) = (want.lines().collect(), got.lines().collect());
    if w.len() != g.len() {
        return Some(format!("{} lines against {}", g.len(), w.len()));
    }
    for (line, (a, b)) in w.iter().zip(&g).enumerate() {
        let (fa, fb): (Vec<&str>, Vec<&str>) = (a.split(',').collect(), b.split(',').collect());
        let same = fa.len() == fb.len()
            && fa
                .iter()
                .zip(&fb)
                .all(|(x, y)| match (x.parse::<f64>(), y.parse::<f64>()) {
                    (Ok(x), Ok(y)) => same_number(x, y),
                    _ => x == y,
                });
        if !same {
            return Some(format!("line {}: {b} against {a}", line + 1));
        }
    }
    None
}

/// The JSON and CSV files of a folder, sorted.
fn numbered_files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".json") || n.ends_with(".csv"))
        .collect();
    v.sort();
    v
}

#[test]
fn run_writes_the_numbers_of_the_release_before() {
    let bless = std::env::var_os("FEM2BEAM_BLESS").is_some();
    let mut differences = Vec::new();
    for sample in SAMPLES {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join(sample);
        run_sample(sample, &out);
        let golden = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/golden")
            .join(sample);
        if bless {
            std::fs::create_dir_all(&golden).unwrap();
            for name in numbered_files(&out) {
                std::fs::copy(out.join(&name), golden.join(&name)).unwrap();
            }
            continue;
        }
        let names = numbered_files(&out);
        assert_eq!(
            names,
            numbered_files(&golden),
            "{sample}: the JSON and CSV files written"
        );
        for name in names {
            let got = std::fs::read_to_string(out.join(&name)).unwrap();
            let want = std::fs::read_to_string(golden.join(&name)).unwrap();
            let difference = if name.ends_with(".json") {
                let (w, g): (Value, Value) = (
                    serde_json::from_str(&want).unwrap(),
                    serde_json::from_str(&got).unwrap(),
                );
                json_difference(&w, &g, "")
            } else {
                csv_difference(&want, &got)
            };
            if let Some(d) = difference {
                differences.push(format!("{sample}/{name}: {d}"));
            }
        }
    }
    assert!(
        differences.is_empty(),
        "outputs differ from tests/data/golden:\n{}",
        differences.join("\n")
    );
}

/// The comparison itself: a number moved in the ninth digit or a key renamed is caught.
#[test]
fn the_comparison_sees_a_changed_number_and_a_renamed_key() {
    let want: Value = serde_json::json!({"a": [1.0, 2.5e3], "seconds": 1.0, "s": "x"});
    let same: Value = serde_json::json!({"a": [1.0, 2.5e3], "seconds": 9.0, "s": "x"});
    let moved: Value = serde_json::json!({"a": [1.0, 2.500001e3], "seconds": 1.0, "s": "x"});
    let renamed: Value = serde_json::json!({"b": [1.0, 2.5e3], "seconds": 1.0, "s": "x"});
    assert_eq!(json_difference(&want, &same, ""), None);
    assert!(json_difference(&want, &moved, "")
        .unwrap()
        .starts_with(".a[1]"));
    assert!(json_difference(&want, &renamed, "").is_some());
    assert!(csv_difference("k,1.0\n", "k,1.0000001\n").is_some());
    assert_eq!(csv_difference("k,1.0\n", "k,1e0\n"), None);
}
