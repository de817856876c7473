//! Fuzzing the AVL geometry reader and the lattice it feeds: a wing-and-tail AVL file with
//! one number replaced (huge, zero, negative, NaN, a non-number), a line dropped, or raw
//! text, read and, where it reads, solved. Each must give a value or an error, never a
//! panic, and a solution's coefficients are finite or refused.
//!
//! Longer runs: `PROPTEST_CASES=10000 cargo test --release --test fuzz_avl_file`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_avl_file -- --nocapture`
//! (README, "Fuzzing").

use fem2beam::aero::avl_file::parse;
use fem2beam::aero::vlm::{solve, Flight};

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::{property, replacement, with_line_dropped, with_number_replaced};

const VALID: &str = "wing and tail\n0.0\n0 0 0.0\n12.0 1.2 10.0\n0.3 0.0 0.0\n\
SURFACE\nWing\n4 1.0 6 -2.0\nYDUPLICATE\n0.0\nANGLE\n1.0\nSECTION\n0.0 0.0 0.0 1.5 2.0\nNACA\n2412\n\
SECTION\n0.2 5.0 0.3 1.0 0.0\nSURFACE\nStab\n3 0.0 4 0.0\nYDUPLICATE\n0.0\nTRANSLATE\n4.0 0.0 0.3\n\
SECTION\n0.0 0.0 0.0 0.8 0.0\nSECTION\n0.0 1.6 0.0 0.8 0.0\n";

fn exercise(text: &str) {
    let Ok(g) = parse(text, "fuzz.avl", std::path::Path::new(".")) else {
        return;
    };
    // Large lattices are refused by size elsewhere; keep the run short here.
    let panels: usize = g
        .surfaces
        .iter()
        .map(|s| s.span_panels * s.chord_panels * (s.sections.len() - 1))
        .sum();
    if panels > 2000 {
        return;
    }
    let Ok(l) = g.lattice() else {
        return;
    };
    if let Ok(s) = solve(
        &l,
        &g.reference,
        &Flight {
            alpha_deg: 3.0,
            beta_deg: 0.0,
        },
    ) {
        assert!(
            [s.cl, s.cdi, s.cdi_near, s.cm]
                .iter()
                .all(|v| v.is_finite()),
            "{text}"
        );
    }
}

#[test]
fn the_file_is_valid_as_written() {
    let g = parse(VALID, "valid.avl", std::path::Path::new(".")).unwrap();
    assert_eq!(g.surfaces.len(), 2);
    assert_eq!(g.components, vec![0, 1]);
}

#[test]
fn a_number_replaced_never_panics() {
    property(
        file!(),
        "AVL file: a number replaced",
        256,
        (0usize..60, replacement("x", &["100000"])),
        |(k, v)| {
            exercise(&with_number_replaced(VALID, k, &v));
            Ok(())
        },
    );
}

#[test]
fn a_line_dropped_never_panics() {
    property(file!(), "AVL file: a line dropped", 256, 0usize..40, |k| {
        exercise(&with_line_dropped(VALID, k));
        Ok(())
    });
}

#[test]
fn raw_text_never_panics() {
    property(
        file!(),
        "AVL file: raw text",
        256,
        "\\PC{0,200}",
        |s: String| {
            exercise(&s);
            Ok(())
        },
    );
}
