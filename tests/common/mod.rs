//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod beams;

use std::path::PathBuf;

/// The public-deck corpus named by FEM2BEAM_CORPUS, or `None` (and a note) when unset.
pub fn corpus(test: &str) -> Option<PathBuf> {
    let Some(dir) = std::env::var_os("FEM2BEAM_CORPUS") else {
        eprintln!("{test}: skipped, FEM2BEAM_CORPUS is not set");
        return None;
    };
    let dir = PathBuf::from(dir);
    let dir = if dir.is_relative() && !dir.exists() {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(dir)
    } else {
        dir
    };
    assert!(
        dir.is_dir(),
        "FEM2BEAM_CORPUS={} is not a folder",
        dir.display()
    );
    Some(dir)
}

/// The main decks of the corpus: every `.bdf` file (the `.inc`/`.blk` files are included).
pub fn corpus_decks(dir: &std::path::Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for case in std::fs::read_dir(dir).unwrap() {
        let case = case.unwrap().path();
        if !case.is_dir() {
            continue;
        }
        for f in std::fs::read_dir(&case).unwrap() {
            let f = f.unwrap().path();
            if f.extension().is_some_and(|e| e == "bdf") {
                out.push(f);
            }
        }
    }
    out.sort();
    out
}

/// Bulk data of a straight line of `n` elements `card` (CBAR or CBEAM) along basic x, from
/// x = 0 to `length`, on property 1 with the orientation vector along basic y: grids 1 to
/// n + 1, elements 1 to n.
pub fn beam_line(card: &str, n: usize, length: f64) -> String {
    let mut d = String::new();
    for i in 0..=n {
        d.push_str(&format!(
            "GRID,{},,{:e},0.,0.\n",
            i + 1,
            length * i as f64 / n as f64
        ));
    }
    for i in 0..n {
        d.push_str(&format!(
            "{card},{},1,{},{},0.,1.,0.\n",
            i + 1,
            i + 1,
            i + 2
        ));
    }
    d
}

/// A deck read from `text` (named `name` in diagnostics), which must have no errors.
pub fn read_usable(text: &str, name: &str) -> fem2beam::bdf::Reading {
    let r = fem2beam::bdf::read_deck_text(
        text,
        name,
        std::path::Path::new("."),
        &fem2beam::bdf::ReadOptions::default(),
    );
    assert!(r.is_usable(), "{name}: {:?}", r.diagnostics);
    r
}

pub fn sample(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("nastran_samples")
        .join(rel)
}

/// The four box grids the store hangs from: the bottom skin at y = -50 and 50 mm, on the
/// ribs at x = 1400 and 1600 mm.
pub const HANGERS: [&str; 4] = ["2803", "3203", "3207", "2807"];

/// box_beam.bdf with a store under it: a 10 mm plate (PSHELL 9) on four grids beside the
/// [`HANGERS`], each tied to its box grid by a CBUSH of `k` (PBUSH 98, translations
/// only), and a CONM2 of 1 kg (inertia 2, 3, 4 t mm^2) on a hub grid 100 mm below the plate
/// that an RBE2 ties to the plate's corners.
pub fn store_deck(k: f64) -> String {
    let src = std::fs::read_to_string(sample("box_beam/box_beam.bdf")).unwrap();
    let mut at = std::collections::HashMap::new();
    for l in src.lines().filter(|l| l.starts_with("GRID,")) {
        let f: Vec<&str> = l.split(',').collect();
        at.insert(f[1].to_string(), f[3..6].join(","));
    }
    let mut add = String::new();
    for (i, g) in HANGERS.iter().enumerate() {
        add += &format!("GRID,{},,{}\n", 9001 + i, at[*g]);
        add += &format!("CBUSH,{},98,{g},{},,,,0\n", 9201 + i, 9001 + i);
    }
    add +=
        "GRID,9005,,1500.0,0.0,-150.0\nCQUAD4,9101,9,9001,9002,9003,9004\nPSHELL,9,1,10.0,1,,1\n";
    add += &format!("PBUSH,98,K,{k},{k},{k}\n");
    add += "RBE2,9401,9005,123456,9001,9002,9003,9004\n";
    add += "CONM2,9301,9005,0,1.0e-3,,,,\n,2.0,0.0,3.0,0.0,0.0,4.0\n";
    src.replace("ENDDATA", &format!("{add}ENDDATA"))
}

/// Grid id of point (i, j) of a structured mesh with `ny` cells across: 1 + i (ny + 1) + j.
pub fn grid_id(ny: usize, i: usize, j: usize) -> usize {
    1 + i * (ny + 1) + j
}

/// Bulk-data text of a structured shell mesh: GRIDs at `pos(u, v)` for u, v in [0, 1], and
/// CQUAD4 with property 1 (or, with `triangles`, two CTRIA3 a cell); `quad_tail` is appended
/// to every CQUAD4 line (",30." for THETA, say).
pub fn structured_mesh(
    nx: usize,
    ny: usize,
    pos: impl Fn(f64, f64) -> [f64; 3],
    triangles: bool,
    quad_tail: &str,
) -> String {
    use std::fmt::Write;
    let mut d = String::new();
    for i in 0..=nx {
        for j in 0..=ny {
            let p = pos(i as f64 / nx as f64, j as f64 / ny as f64);
            writeln!(
                d,
                "GRID,{},,{:e},{:e},{:e}",
                grid_id(ny, i, j),
                p[0],
                p[1],
                p[2]
            )
            .unwrap();
        }
    }
    let id = |i: usize, j: usize| grid_id(ny, i, j);
    let mut eid = 1;
    for i in 0..nx {
        for j in 0..ny {
            if triangles {
                writeln!(
                    d,
                    "CTRIA3,{eid},1,{},{},{}",
                    id(i, j),
                    id(i + 1, j),
                    id(i + 1, j + 1)
                )
                .unwrap();
                writeln!(
                    d,
                    "CTRIA3,{},1,{},{},{}",
                    eid + 1,
                    id(i, j),
                    id(i + 1, j + 1),
                    id(i, j + 1)
                )
                .unwrap();
                eid += 2;
            } else {
                writeln!(
                    d,
                    "CQUAD4,{eid},1,{},{},{},{}{quad_tail}",
                    id(i, j),
                    id(i + 1, j),
                    id(i + 1, j + 1),
                    id(i, j + 1)
                )
                .unwrap();
                eid += 1;
            }
        }
    }
    d
}

/// A JSON file a command wrote.
pub fn read_json(path: impl AsRef<std::path::Path>) -> serde_json::Value {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Runs the fem2beam binary: its exit code, and its stdout and stderr together.
pub fn fem2beam_says(args: &[&str]) -> (Option<i32>, String) {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code(),
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        ),
    )
}

/// The station table's numbers, row by row (member name dropped).
pub fn station_table(path: &std::path::Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .skip(1)
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

/// Every number of `a` within `tol` of `b`'s, relative to its column's largest magnitude.
pub fn same_tables(a: &[Vec<f64>], b: &[Vec<f64>], tol: f64) {
    assert_eq!(a.len(), b.len());
    for c in 0..a[0].len() {
        let scale = a.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        for (ra, rb) in a.iter().zip(b) {
            let (x, y) = (ra[c], rb[c]);
            if x.is_nan() && y.is_nan() {
                continue;
            }
            assert!(
                (x - y).abs() <= tol * scale.max(f64::MIN_POSITIVE),
                "column {c}: {x} against {y}"
            );
        }
    }
}

/// Thin-walled theory for a rectangular box of midline b x h, skins t1, webs t2, modulus e,
/// G = E / 2.6 (nu = 0.3): [EA, GJ (Bredt-Batho), EI out of plane, EI in plane], as
/// tests/reduce.rs states them for box_beam.
pub fn thin_walled_box(b: f64, h: f64, t1: f64, t2: f64, e: f64) -> [f64; 4] {
    let g = e / 2.6;
    [
        e * (2.0 * b * t1 + 2.0 * h * t2),
        g * 4.0 * (b * h).powi(2) / (2.0 * b / t1 + 2.0 * h / t2),
        e * (2.0 * b * t1 * (h / 2.0).powi(2) + 2.0 * t2 * h.powi(3) / 12.0),
        e * (2.0 * t1 * b.powi(3) / 12.0 + 2.0 * h * t2 * (b / 2.0).powi(2)),
    ]
}
