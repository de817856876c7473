//! Issue 17, class 5: a run's folder holds one run's files, old or new. Two runs on one
//! folder leave one complete set (the manifest lists exactly the files there); a run killed
//! midway leaves the old folder as it was; a folder holding files fem2beam did not write is
//! never replaced.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};

fn recipe(dir: &Path) -> String {
    let p = dir.join("box.toml");
    std::fs::write(
        &p,
        format!(
            "deck = {:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [11, 21]\n",
            common::sample("box_beam/box_beam.bdf")
        ),
    )
    .unwrap();
    p.to_str().unwrap().to_string()
}

fn run(recipe: &str, out: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_fem2beam"));
    c.args(["run", recipe, "--out", out.to_str().unwrap()])
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

/// The folder's files but the manifest, sorted.
fn files(out: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n != "fem2beam-run.json")
        .collect();
    v.sort();
    v
}

/// The folder is one run's: its manifest lists exactly its files, the run completed, and no
/// stage is left beside it.
fn one_complete_run(out: &Path) -> serde_json::Value {
    let m = common::read_json(out.join("fem2beam-run.json"));
    assert_eq!(m["schema"], "fem2beam-run/1");
    assert_eq!(m["outcome"], "complete", "{m}");
    let listed: Vec<String> = m["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap().to_string())
        .collect();
    assert_eq!(listed, files(out));
    assert!(
        listed.contains(&"report.html".to_string()) && listed.contains(&"beam_21.json".to_string())
    );
    m
}

fn stages(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n.starts_with(".out.fem2beam-"))
        .collect()
}

#[test]
fn two_runs_on_one_folder_leave_one_complete_set() {
    let dir = tempfile::tempdir().unwrap();
    let rp = recipe(dir.path());
    let out = dir.path().join("out");
    let a = run(&rp, &out).spawn().unwrap();
    let b = run(&rp, &out).spawn().unwrap();
    for c in [a, b] {
        let o = c.wait_with_output().unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    one_complete_run(&out);
    assert!(stages(dir.path()).is_empty(), "{:?}", stages(dir.path()));
}

#[test]
fn a_killed_run_leaves_the_old_folder_as_it_was() {
    let dir = tempfile::tempdir().unwrap();
    let rp = recipe(dir.path());
    let out = dir.path().join("out");
    assert!(run(&rp, &out).status().unwrap().success());
    let before = one_complete_run(&out);
    let report = std::fs::read(out.join("report.md")).unwrap();
    // Killed once it has written into its stage (a run here takes under a second: watch
    // for the stage's first file, and try again if the run finished first).
    let mut killed = false;
    for _ in 0..10 {
        let mut c = run(&rp, &out).spawn().unwrap();
        loop {
            let writing = stages(dir.path()).iter().any(|s| {
                std::fs::read_dir(dir.path().join(s)).is_ok_and(|mut d| d.next().is_some())
            });
            if writing {
                c.kill().unwrap();
                killed = c.wait().unwrap().code().is_none();
                break;
            }
            if c.try_wait().unwrap().is_some() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_micros(200));
        }
        if killed {
            break;
        }
    }
    assert!(killed, "no run could be caught while writing");
    assert_eq!(stages(dir.path()).len(), 1);
    assert_eq!(one_complete_run(&out), before);
    assert_eq!(std::fs::read(out.join("report.md")).unwrap(), report);
    // The next run puts its own folder in place and removes the killed run's stage.
    assert!(run(&rp, &out).status().unwrap().success());
    assert_ne!(one_complete_run(&out), before);
    assert!(stages(dir.path()).is_empty(), "{:?}", stages(dir.path()));
}

#[test]
fn a_folder_of_other_files_is_never_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let rp = recipe(dir.path());
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = run(&rp, &out).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("notes.txt, which fem2beam did not write"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    assert_eq!(files(&out), vec!["notes.txt".to_string()]);
}
