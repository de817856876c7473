//! Fuzzing the SHARPy case reader: a valid case's JSON (a clamped member with a second tied
//! whole to its tip, inertia lumped and distributed) with one number replaced, one line
//! dropped, truncated, or raw bytes. Reading it back as a beam model and taking its modes
//! must return a value or an error, never panic.
//!
//! Longer runs: `PROPTEST_CASES=100000 cargo test --release --test fuzz_sharpy_case`, or
//! `FEM2BEAM_FUZZ_SECONDS=600 ... -- --nocapture` (README, "Fuzzing").

mod common;

use common::beams::{distributed, model, uniform_member, Uniform};
use fem2beam::stick::sharpy_fem::{model_of_case, sharpy_structure};
use fem2beam_converters::beam_model::Constraint;
use fem2beam_converters::sharpy::{SharpyCase, FORMAT};
use proptest::prelude::*;

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::{property, with_line_dropped, with_number_replaced};

fn valid() -> String {
    let s = Uniform {
        k: [1e7, 1e4, 2e4, 4e5],
        mass: 2.0,
        polar: 0.01,
        cg: [0.02, 0.0],
    };
    let mut a = uniform_member("a", 1, [0.0; 3], [1.0, 0.0, 0.0], 3, s);
    a.elements[1].shear = Some([1e6, 1e6]);
    let b = distributed(
        uniform_member("b", 11, [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], 2, s),
        s,
        3,
    );
    let m = model(
        vec![a, b],
        vec![
            Constraint::Clamped { node: 1 },
            Constraint::ClampedRelative { node: 11, to: 4 },
        ],
    );
    let st = sharpy_structure(&m).expect("the valid model writes");
    SharpyCase {
        format: FORMAT.into(),
        case: "fuzz".into(),
        fem2beam: st.origin,
        fem: st.fem,
        aero: None,
    }
    .to_json()
}

fn exercise(text: &str) {
    let Ok(case) = SharpyCase::from_json(text) else {
        return;
    };
    if let Ok(m) = model_of_case(&case) {
        let _ = fem2beam::beam::modal::modes(&m, 1.0, 3);
    }
}

#[test]
fn one_number_changed_or_line_dropped_never_panics() {
    let text = valid();
    property(
        file!(),
        "sharpy case: one number changed or a line dropped",
        300,
        (0usize..100_000, fuzz::json_replacement(40)),
        |(which, with)| {
            exercise(&with_number_replaced(&text, which, &with));
            exercise(&with_line_dropped(&text, which));
            Ok(())
        },
    );
}

#[test]
fn truncated_or_garbage_never_panics() {
    let text = valid();
    property(
        file!(),
        "sharpy case: truncated or garbage",
        200,
        (
            0usize..200_000,
            proptest::collection::vec(any::<u8>(), 0..200),
        ),
        |(cut, junk)| {
            let mut cut = cut.min(text.len());
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            exercise(&text[..cut]);
            exercise(&String::from_utf8_lossy(&junk));
            Ok(())
        },
    );
}

/// The unmutated case reads back and solves.
#[test]
fn the_unmutated_case_reads_back() {
    let case = SharpyCase::from_json(&valid()).unwrap();
    let m = model_of_case(&case).unwrap();
    assert!(fem2beam::beam::modal::modes(&m, 1.0, 3).is_ok());
}
