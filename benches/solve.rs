//! Benchmark of the built-up solver (release): wingbox_stitched SOL 101 end to end (needs
//! FEM2BEAM_CORPUS), and a flat CQUAD4 plate of about 200k degrees of freedom: assembly,
//! factorisation with one static solve, and 20 modes. Median of a few runs; compare runs of
//! the same session only (the machines are shared).
//!
//! `cargo bench --bench solve [-- --grid 182 --runs 3]`

use std::fmt::Write;
use std::path::PathBuf;
use std::time::Instant;

use fem2beam::bdf::{read_deck, read_deck_text, ReadOptions};
use fem2beam::fem::solve::{assemble, modes};
use fem2beam::fem::statics;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn plate_deck(n: usize) -> String {
    let mut d = String::from("SOL 101\nCEND\nSPC = 1\nLOAD = 2\nBEGIN BULK\nMAT1,1,7.e4,,.3,2.7e-9\nPSHELL,1,1,2.,1,,1\n");
    let id = |i: usize, j: usize| 1 + i * (n + 1) + j;
    for i in 0..=n {
        for j in 0..=n {
            writeln!(
                d,
                "GRID,{},,{:e},{:e},0.",
                id(i, j),
                10.0 * i as f64,
                10.0 * j as f64
            )
            .unwrap();
        }
    }
    let mut e = 1;
    for i in 0..n {
        for j in 0..n {
            writeln!(
                d,
                "CQUAD4,{e},1,{},{},{},{}",
                id(i, j),
                id(i + 1, j),
                id(i + 1, j + 1),
                id(i, j + 1)
            )
            .unwrap();
            e += 1;
        }
    }
    for j in 0..=n {
        writeln!(d, "SPC1,1,123456,{}", id(0, j)).unwrap();
    }
    writeln!(d, "FORCE,2,{},,1.,0.,0.,1.\nENDDATA", id(n, n)).unwrap();
    d
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str, default: usize| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .and_then(|v| v.parse().ok())
            .unwrap_or(default)
    };
    let runs = arg("--runs", 3);
    let n = arg("--grid", 182);

    if let Some(dir) = std::env::var_os("FEM2BEAM_CORPUS") {
        let path = PathBuf::from(dir).join("wingbox_stitched/wingbox_stitched_together-000.bdf");
        let mut t = Vec::new();
        for _ in 0..runs.max(5) {
            let t0 = Instant::now();
            let r = read_deck(&path, &ReadOptions::default());
            let a = assemble(&r.deck, 1).unwrap();
            let s = statics::solve(&r.deck, &a, &[1]).unwrap();
            assert_eq!(s.len(), 1);
            t.push(t0.elapsed().as_secs_f64());
        }
        let m = median(t);
        println!("wingbox_stitched SOL 101 end to end (read, assemble, factor, solve): {m:.3} s; goal 0.25 s: {:.2} x the goal", m / 0.25);
    } else {
        println!("wingbox_stitched: skipped, FEM2BEAM_CORPUS is not set");
    }

    let text = plate_deck(n);
    let r = read_deck_text(
        &text,
        "plate.bdf",
        std::path::Path::new("."),
        &ReadOptions::default(),
    );
    assert!(r.is_usable());
    let (mut ta, mut ts, mut tm) = (Vec::new(), Vec::new(), Vec::new());
    let mut tsturm = 0.0;
    let mut nf = 0;
    for k in 0..runs {
        let t0 = Instant::now();
        let a = assemble(&r.deck, 1).unwrap();
        ta.push(t0.elapsed().as_secs_f64());
        nf = a.reduction.n_f();
        let t1 = Instant::now();
        statics::solve(&r.deck, &a, &[1]).unwrap();
        ts.push(t1.elapsed().as_secs_f64());
        if k == 0 {
            let t2 = Instant::now();
            let m = modes(&a, 20).unwrap();
            tm.push(t2.elapsed().as_secs_f64());
            assert_eq!(m.modes.len(), 20);
            assert!(m.sturm.as_ref().is_ok_and(|c| c.complete()));
            // The Sturm check's own share: one more LDL^T of K - sigma M.
            let sym =
                |t: &[(usize, usize, f64)]| fem2beam::fem::modal::SymSparse::from_triplets(nf, t);
            let (k, mm) = (
                sym(&a.reduction.reduce(&a.k)),
                sym(&a.reduction.reduce(&a.m)),
            );
            let t3 = Instant::now();
            let shift = m.sturm.as_ref().unwrap().shift;
            fem2beam::fem::sturm::sparse_below(&k, &mm, shift).unwrap();
            tsturm = t3.elapsed().as_secs_f64();
        }
    }
    let (a, s) = (median(ta), median(ts));
    println!("plate {n}x{n} CQUAD4, {nf} free DOFs: assembly {a:.2} s, factorisation + static solve {s:.2} s; static total {:.2} s, goal 5 s: {:.2} x the goal", a + s, (a + s) / 5.0);
    let m = tm[0];
    println!(
        "20 modes (after assembly): {m:.2} s, of which the Sturm check's LDL^T about {tsturm:.2} s; \
         with assembly {:.2} s, goal 30 s: {:.2} x the goal",
        m + a,
        (m + a) / 30.0
    );
}
