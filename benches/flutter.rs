//! Benchmark of a flutter sweep (release): the Goland wing of tests/flutter.rs as a 30-node
//! beam model, its lowest 10 modes, Peters' inflow with 6 states on each of the 30 strips
//! (a 200-state system), 100 speeds; on every core and on one. Issue 7's goal: under 2 s in
//! parallel, with the speed-up over one thread reported.
//!
//! `cargo bench --bench flutter`

use std::time::Instant;

#[path = "../tests/common/goland.rs"]
mod goland;

use fem2beam::aeroelastic::flutter::sweep;
use fem2beam::aeroelastic::modal_system::modal_system;
use fem2beam::aeroelastic::system::{AeroelasticSystem, Wake};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let model = goland::goland(29);
    let ms = modal_system(&model, &goland::goland_aero(), 10, 1.0, false).unwrap();
    let sys = AeroelasticSystem::new(ms.structure, &ms.strips, 1.225).unwrap();
    let speeds: Vec<f64> = (0..100).map(|i| 50.0 + 1.5 * i as f64).collect();
    let once = || {
        let t = Instant::now();
        let s = sweep(&sys, &speeds, 6, Wake::Peters(6)).unwrap();
        let f = s.flutter.expect("the Goland wing flutters in the sweep");
        assert!(
            (f.speed / 137.0 - 1.0).abs() < 0.03,
            "flutter at {}",
            f.speed
        );
        t.elapsed().as_secs_f64()
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    // Interleaved, so that both see the same machine load.
    let (mut all, mut single) = (Vec::new(), Vec::new());
    faer::set_global_parallelism(faer::Par::Seq);
    for _ in 0..5 {
        all.push(once());
        single.push(one.install(once));
    }
    let (a, s) = (median(all), median(single));
    println!(
        "flutter sweep, 100 speeds, 200 states: {a:.3} s on {} threads, {s:.3} s on one ({:.2}x); goal 2 s ({:.2}x of it)",
        rayon::current_num_threads(),
        s / a,
        a / 2.0
    );
}
