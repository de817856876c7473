//! Fuzzing the command options (issue 17: a property test per input kind): a valid command
//! line of `beam`, `flutter`, `trim`, `vlm` or `solve` on real inputs (the Goland wing's
//! beam model and aero file, an AVL wing, the plate_wing deck) with one option's value
//! replaced by a hostile one (not a number, infinite, negative, zero, huge, tiny, garbage,
//! a malformed range or load), the option dropped, or given twice. Each run must exit 0, 1
//! or 2 (clap's usage error), never panic or abort; an exit 0 must print no number that is
//! not finite, and a refusal must leave no JSON behind.
//!
//! Each case is a process (most take under 0.1 s), so the default is 24 cases a command;
//! longer runs:
//! `PROPTEST_CASES=2000 cargo test --release --test fuzz_options`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_options -- --nocapture`
//! (README, "Fuzzing").

mod common;

#[path = "common/goland.rs"]
mod goland;

use proptest::prelude::*;

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::property;

/// The values an option may be given instead of its own.
const HOSTILE: &[&str] = &[
    "nan",
    "NaN",
    "inf",
    "-inf",
    "-1",
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e-308",
    "18446744073709551615",
    "-9223372036854775809",
    "abc",
    "",
    " ",
    "1,2",
    "3:1:0",
    "1:1:1",
    "0:0:2",
    "1:2:100000000",
    "nan:1:3",
    "1e9:1e10:5",
    "11:0,0,nan,0,0,0",
    "99999:1,0,0,0,0,0",
    "11:1,0,0",
    ":::",
    "2.5",
    "1e6",
];

/// The inputs every command line refers to, written once per case into a fresh folder.
struct Inputs {
    dir: tempfile::TempDir,
}

impl Inputs {
    fn new() -> Inputs {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("m.json"), goland::goland(10).to_json()).unwrap();
        std::fs::write(dir.path().join("a.toml"), goland::GOLAND_AERO).unwrap();
        std::fs::write(
            dir.path().join("w.avl"),
            "Wing\n0.0\n0 0 0\n4.0 1.0 4.0\n0.25 0 0\nSURFACE\nWing\n4 1.0 8 1.0\nYDUPLICATE\n0.0\nSECTION\n0 0 0 1.0 0\nSECTION\n0 2 0 1.0 0\n",
        )
        .unwrap();
        Inputs { dir }
    }

    fn path(&self, name: &str) -> String {
        self.dir.path().join(name).to_string_lossy().to_string()
    }
}

/// The valid command lines, as (option, value) pairs after the command and its file; a
/// value of None is a flag. The Goland model's tip is node 11.
fn valid(command: usize, inputs: &Inputs) -> (Vec<String>, Vec<(String, Option<String>)>) {
    let s = |x: &str| x.to_string();
    let o = |k: &str, v: &str| (s(k), Some(s(v)));
    match command {
        0 => (
            vec![s("beam"), inputs.path("m.json")],
            vec![
                o("--load", "11:0,0,1000,0,0,0"),
                o("--modes", "4"),
                o("--wtmass", "1"),
                o("--steps", "4"),
                (s("--nonlinear"), None),
            ],
        ),
        1 => (
            vec![
                s("flutter"),
                inputs.path("m.json"),
                s("--aero"),
                inputs.path("a.toml"),
            ],
            vec![
                o("--speeds", "100:160:5"),
                o("--density", "1.225"),
                o("--modes", "6"),
                o("--track", "4"),
                o("--inflow", "4"),
            ],
        ),
        2 => (
            vec![
                s("trim"),
                inputs.path("m.json"),
                s("--aero"),
                inputs.path("a.toml"),
            ],
            vec![
                o("--speed", "60"),
                o("--density", "1.225"),
                o("--gravity", "9.81"),
                o("--alpha", "2"),
                o("--thrust", "0"),
            ],
        ),
        3 => (
            vec![s("vlm"), inputs.path("w.avl")],
            vec![o("--alpha", "4"), o("--beta", "0")],
        ),
        _ => (
            vec![
                s("solve"),
                common::sample("plate_wing/plate_wing.bdf")
                    .to_string_lossy()
                    .to_string(),
            ],
            vec![o("--modes", "4"), o("--subcase", "1")],
        ),
    }
}

/// How one option of the valid line is spoiled.
#[derive(Clone, Debug)]
enum Spoil {
    Replace(usize, usize),
    Drop(usize),
    Twice(usize, usize),
}

fn spoil() -> impl Strategy<Value = Spoil> {
    prop_oneof![
        4 => (0usize..8, 0..HOSTILE.len()).prop_map(|(k, v)| Spoil::Replace(k, v)),
        1 => (0usize..8).prop_map(Spoil::Drop),
        1 => (0usize..8, 0..HOSTILE.len()).prop_map(|(k, v)| Spoil::Twice(k, v)),
    ]
}

/// Runs the binary with `args`, killed after a minute (a count nothing bounds runs on for
/// ever, as `--steps 18446744073709551615` did): its exit code and what it said, None as
/// the code when it had to be killed.
fn run_bounded(args: &[&str]) -> (Option<i32>, String, bool) {
    use std::io::Read;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    let mut killed = false;
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > std::time::Duration::from_secs(60) {
            child.kill().unwrap();
            killed = true;
            break child.wait().unwrap();
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    };
    let mut said = String::new();
    child
        .stdout
        .take()
        .unwrap()
        .read_to_string(&mut said)
        .unwrap();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut said)
        .unwrap();
    (status.code(), said, killed)
}

/// The words of `text` that are Rust's spelling of a number that is not finite.
fn not_finite_words(text: &str) -> Vec<&str> {
    text.split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| matches!(*w, "NaN" | "inf"))
        .collect()
}

fn exercise(command: usize, how: &Spoil) {
    let inputs = Inputs::new();
    let (head, mut options) = valid(command, &inputs);
    let n = options.len();
    match *how {
        Spoil::Replace(k, v) => {
            let slot = &mut options[k % n];
            slot.1 = Some(HOSTILE[v].to_string());
        }
        Spoil::Drop(k) => {
            options.remove(k % n);
        }
        Spoil::Twice(k, v) => {
            let name = options[k % n].0.clone();
            options.push((name, Some(HOSTILE[v].to_string())));
        }
    }
    let json = inputs.path("out.json");
    let mut args: Vec<String> = head;
    for (k, v) in options {
        args.push(k);
        args.extend(v);
    }
    args.extend(["--json".to_string(), json.clone()]);
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, said, killed) = run_bounded(&argv);
    assert!(!killed, "{argv:?} ran over a minute");
    assert!(
        matches!(code, Some(0) | Some(1) | Some(2)),
        "exit {code:?} for {argv:?}\n{said}"
    );
    assert!(!said.contains("panicked"), "{argv:?}\n{said}");
    if code == Some(0) {
        let bad = not_finite_words(&said);
        assert!(bad.is_empty(), "{argv:?} printed {bad:?}\n{said}");
        if let Ok(text) = std::fs::read_to_string(&json) {
            assert!(!text.contains("NaN"), "{argv:?}: {text}");
        }
    } else {
        assert!(
            !std::path::Path::new(&json).exists(),
            "{argv:?} refused but wrote its JSON\n{said}"
        );
    }
    let left: Vec<String> = std::fs::read_dir(inputs.dir.path())
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.contains(".tmp"))
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn beam_options() {
    property(file!(), "options: beam", 24, spoil(), |how| {
        exercise(0, &how);
        Ok(())
    });
}

#[test]
fn flutter_options() {
    property(file!(), "options: flutter", 24, spoil(), |how| {
        exercise(1, &how);
        Ok(())
    });
}

#[test]
fn trim_options() {
    property(file!(), "options: trim", 24, spoil(), |how| {
        exercise(2, &how);
        Ok(())
    });
}

#[test]
fn vlm_options() {
    property(file!(), "options: vlm", 24, spoil(), |how| {
        exercise(3, &how);
        Ok(())
    });
}

#[test]
fn solve_options() {
    property(file!(), "options: solve", 24, spoil(), |how| {
        exercise(4, &how);
        Ok(())
    });
}

/// The valid lines themselves run (else every spoiled case could be refused for the
/// wrong reason and the property would prove nothing).
#[test]
fn the_valid_command_lines_run() {
    for command in 0..5 {
        let inputs = Inputs::new();
        let (head, options) = valid(command, &inputs);
        let mut args = head;
        for (k, v) in options {
            args.push(k);
            args.extend(v);
        }
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, said) = common::fem2beam_says(&argv);
        assert_eq!(code, Some(0), "{argv:?}\n{said}");
    }
}
