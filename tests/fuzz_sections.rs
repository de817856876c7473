//! Fuzzing the cross-section library with proptest: every PBARL/PBEAML shape with
//! dimensions from tiny to huge, zero, negative and NaN. The section functions must never
//! panic, and whatever they accept must be a section: positive area, I1, I2 and J, and
//! I1 I2 > I12^2 (the QRG's condition on PBAR).
//!
//! Longer runs: `PROPTEST_CASES=20000 cargo test --release --test fuzz_sections`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_sections -- --nocapture`
//! (README, "Fuzzing").

use fem2beam::bdf::cards::line::section_dimensions;
use fem2beam::fem::section::{area, constants, neutral_axis};
use proptest::prelude::*;

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::property;

const SHAPES: &[&str] = &[
    "ROD", "TUBE", "TUBE2", "BAR", "BOX", "BOX1", "CHAN", "CHAN1", "CHAN2", "CROSS", "DBOX", "H",
    "HAT", "HAT1", "HEXA", "I", "I1", "L", "T", "T1", "T2", "Z",
];

fn dimension() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => 0.01f64..10.0,
        1 => 1e-9f64..1e-6,
        1 => 1e3f64..1e6,
        1 => Just(0.0),
        1 => -10.0f64..0.0,
        1 => Just(f64::NAN),
    ]
}

#[test]
fn sections_never_panic_and_accept_only_sections() {
    let strategy = (
        prop::sample::select(SHAPES),
        prop::collection::vec(dimension(), 0..12),
    );
    property(file!(), "sections", 256, strategy, |(kind, dims)| {
        let n = section_dimensions(kind).expect("a known shape");
        let _ = area(kind, &dims);
        let _ = neutral_axis(kind, &dims);
        if let Ok(c) = constants(kind, &dims) {
            prop_assert!(dims.len() >= n);
            prop_assert!(
                c.a > 0.0 && c.i1 > 0.0 && c.i2 > 0.0 && c.j > 0.0,
                "{kind} {dims:?}: {c:?}"
            );
            prop_assert!(c.i1 * c.i2 > c.i12 * c.i12, "{kind} {dims:?}: {c:?}");
            let a = area(kind, &dims).expect("an accepted section has an area");
            prop_assert!((a / c.a - 1.0).abs() < 1e-12);
        }
        Ok(())
    });
}
