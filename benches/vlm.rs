//! Benchmark of the vortex-lattice method (release): the AVL trapezoidal wing of
//! tests/vlm.rs at 10,000 panels (500 strips per half, 10 chordwise), influence matrix,
//! dense solve, forces and Trefftz drag, on every core and on one. Issue 6's goal: under 5 s.
//!
//! `cargo bench --bench vlm`; `VLM_STRIPS=100 cargo bench --bench vlm` for another strip
//! count per half (aerosandbox's lattice, which the note compares, runs out of memory on
//! this 24 GB machine at 10,000 panels).

use std::time::Instant;

#[path = "../tests/common/avl_wing.rs"]
mod avl_wing;

use fem2beam::aero::vlm::{solve, Flight, Lattice, Spacing, Surface};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let wing = Surface {
        name: "wing".into(),
        sections: avl_wing::sections(),
        span_panels: std::env::var("VLM_STRIPS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(500),
        span_spacing: Spacing::Cosine,
        chord_panels: 10,
        chord_spacing: Spacing::Cosine,
        mirror: true,
        camber: vec![],
    };
    let lattice = Lattice::new(&[wing]).unwrap();
    let r = avl_wing::reference();
    let f = Flight {
        alpha_deg: 1.0,
        beta_deg: 0.0,
    };
    let time = |runs: usize| {
        median(
            (0..runs)
                .map(|_| {
                    let t = Instant::now();
                    let s = solve(&lattice, &r, &f).unwrap();
                    assert!(s.cl > 0.2 && s.cl < 0.3, "CL {}", s.cl);
                    t.elapsed().as_secs_f64()
                })
                .collect(),
        )
    };
    let all = time(3);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| {
            faer::set_global_parallelism(faer::Par::Seq);
            time(3)
        });
    println!(
        "VLM, {} panels: {all:.2} s on {} threads ({:.2} x the 5 s goal), {one:.2} s on one: speed-up {:.2}",
        lattice.panels.len(),
        rayon::current_num_threads(),
        all / 5.0,
        one / all
    );
}
