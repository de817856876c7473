//! Benchmark of the reduction (release): a generated box beam of about 200k degrees of
//! freedom reduced at 30 reference nodes: assembly, the one factorisation with its six tip
//! cases, interpolation and stiffness. Median of a few runs; compare runs of one session.
//!
//! `cargo bench --bench reduce [-- --sections 350 --runs 3]`

use std::fmt::Write;
use std::time::Instant;

use fem2beam::bdf::{read_deck_text, ReadOptions};
use fem2beam::fem::mass::lumped_mass;
use fem2beam::fem::solve::assemble;
use fem2beam::reduce::model::{member_tip_cases, reduce_member};
use fem2beam::reduce::recipe::MemberRecipe;

/// A box of b x h = 200 x 100, skins 2, webs 3, `nx` elements along 2000, `ny` x `nz`
/// across, clamped at x = 0 (no ribs: the section is held by its own corners).
fn box_deck(nx: usize, ny: usize, nz: usize) -> String {
    let (l, b, h) = (2000.0, 200.0, 100.0);
    let mut perim = Vec::new();
    for j in 0..=ny {
        perim.push((-b / 2.0 + b * j as f64 / ny as f64, -h / 2.0));
    }
    for k in 1..=nz {
        perim.push((b / 2.0, -h / 2.0 + h * k as f64 / nz as f64));
    }
    for j in 1..=ny {
        perim.push((b / 2.0 - b * j as f64 / ny as f64, h / 2.0));
    }
    for k in 1..nz {
        perim.push((-b / 2.0, h / 2.0 - h * k as f64 / nz as f64));
    }
    let np = perim.len();
    let gid = |i: usize, p: usize| 1 + i * np + (p % np);
    let mut d = String::from("SOL 101\nCEND\nSPC = 1\nBEGIN BULK\nMAT1,1,7.e4,,.3,2.7e-9\nPSHELL,1,1,2.,1,,1\nPSHELL,2,1,3.,1,,1\n");
    for i in 0..=nx {
        for (p, (y, z)) in perim.iter().enumerate() {
            writeln!(
                d,
                "GRID,{},,{:e},{:e},{:e}",
                gid(i, p),
                l * i as f64 / nx as f64,
                y,
                z
            )
            .unwrap();
        }
    }
    let mut e = 1;
    for i in 0..nx {
        for p in 0..np {
            let pid = if (perim[p].1 - perim[(p + 1) % np].1).abs() < 1e-9 {
                1
            } else {
                2
            };
            writeln!(
                d,
                "CQUAD4,{e},{pid},{},{},{},{}",
                gid(i, p),
                gid(i + 1, p),
                gid(i + 1, p + 1),
                gid(i, p + 1)
            )
            .unwrap();
            e += 1;
        }
    }
    for p in 0..np {
        writeln!(d, "SPC1,1,123456,{}", gid(0, p)).unwrap();
    }
    d.push_str("ENDDATA\n");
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
    let nx = arg("--sections", 348);
    let runs = arg("--runs", 3);
    let text = box_deck(nx, 32, 16);
    let r = read_deck_text(
        &text,
        "box.bdf",
        std::path::Path::new("."),
        &ReadOptions::default(),
    );
    assert!(r.is_usable());
    let member = MemberRecipe {
        name: "box".into(),
        start: [0.0; 3],
        end: [2000.0, 0.0, 0.0],
        nodes: vec![30].into(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let mut times = Vec::new();
    let mut dofs = 0;
    for _ in 0..runs {
        let t0 = Instant::now();
        let a = assemble(&r.deck, 1).unwrap();
        let m = lumped_mass(&r.deck).unwrap();
        let ta = t0.elapsed().as_secs_f64();
        dofs = a.reduction.n_f();
        let owned = vec![true; r.deck.grids.len()];
        let tips = member_tip_cases(&r.deck, &a, &member, &owned).unwrap();
        let red = reduce_member(&r.deck, &a, &m, &member, &owned, &tips, 30).unwrap();
        assert_eq!(red.stiffness.len(), 29);
        let total = t0.elapsed().as_secs_f64();
        times.push((total, ta));
    }
    times.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    let (total, ta) = times[times.len() / 2];
    println!("box beam, {dofs} free DOFs, reduced at 30 nodes: {total:.2} s (assembly {ta:.2} s, factorisation + 6 cases + stiffness {:.2} s); goal 10 s: {:.2} x the goal", total - ta, total / 10.0);
}
