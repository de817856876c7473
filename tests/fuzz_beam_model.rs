//! Fuzzing the beam-model reader and the beam solver: a valid model's JSON with one number
//! replaced by something else (NaN-like huge values, zero, negative, a string), or truncated,
//! or raw bytes. Reading, linear statics, modes and nonlinear statics must return a value or
//! an error, never panic.
//!
//! Longer runs: `PROPTEST_CASES=100000 cargo test --release --test fuzz_beam_model`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_beam_model -- --nocapture`
//! (README, "Fuzzing").

mod common;

use common::beams::{distributed, model, uniform_member, Uniform};
use fem2beam::beam::{modal, nonlinear, statics};
use fem2beam_converters::beam_model::Constraint;
use fem2beam_converters::BeamModel;
use proptest::prelude::*;

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::property;

fn valid() -> String {
    let s = Uniform {
        k: [1e7, 1e4, 2e4, 4e5],
        mass: 2.0,
        polar: 0.01,
        cg: [0.02, 0.0],
    };
    let mut a = uniform_member("a", 1, [0.0; 3], [1.0, 0.0, 0.0], 3, s);
    a.elements[1].shear = Some([1e6, 1e6]);
    // A whole 6x6 section (format 0.5), coupled, so that its numbers are mutated too.
    let mut k6 = [[0.0; 6]; 6];
    for (i, d) in [1e7, 1e4, 2e4, 4e5, 1e6, 1e6].iter().enumerate() {
        k6[i][i] = *d;
    }
    k6[2][5] = 0.2 * (2e4f64 * 1e6).sqrt();
    k6[5][2] = k6[2][5];
    a.elements[2].stiffness_6x6 = Some(k6);
    // An element's measured flexibility (format 0.8), so that its numbers are mutated too.
    let mut f6 = [[0.0; 6]; 6];
    for (i, d) in [1e-7, 1e-4, 1e-4, 1e-4, 1e-4, 1e-5].iter().enumerate() {
        f6[i][i] = *d;
    }
    f6[2][4] = -0.5 * 1e-4;
    f6[4][2] = f6[2][4];
    a.elements[0].flexibility_6x6 = Some(f6);
    // Member b's inertia distributed over its elements (format 0.6), so that the slices'
    // numbers are mutated too.
    let b = distributed(
        uniform_member("b", 11, [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], 2, s),
        s,
        3,
    );
    // A fin on a rigid link off node 2 and another on a spring to node 3 (format 0.7), so
    // that the levers' positions and the spring's numbers are mutated too.
    let c = uniform_member("c", 21, [0.5, 0.0, 0.3], [0.5, 0.0, 1.0], 2, s);
    let d = uniform_member("d", 31, [0.7, 0.2, 0.1], [0.7, 0.2, 0.8], 2, s);
    let mut spring = [[0.0; 6]; 6];
    for (i, row) in spring.iter_mut().enumerate() {
        row[i] = if i < 3 { 1e6 } else { 1e4 };
    }
    model(
        vec![a, b, c, d],
        vec![
            Constraint::Clamped { node: 1 },
            Constraint::ClampedRelative { node: 11, to: 4 },
            Constraint::Rigid { node: 21, to: 2 },
            Constraint::Spring {
                node: 31,
                to: Some(3),
                stiffness: Box::new(spring),
            },
        ],
    )
    .to_json()
}

fn exercise(text: &str) {
    let Ok(m) = BeamModel::from_json(text) else {
        return;
    };
    let _ = statics::solve(&m, &[(4, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0])]);
    let _ = modal::modes(&m, 1.0, 3);
    let load = nonlinear::NodalLoad {
        node: 13,
        force: [0.0, 0.0, 10.0],
        moment: [0.0; 3],
        follower: false,
    };
    let opts = nonlinear::Options {
        steps: 2,
        max_iterations: 8,
        ..nonlinear::Options::default()
    };
    let _ = nonlinear::solve(&m, &[load], &opts);
    // The SHARPy writer refuses the rigid link and the spring; without them it writes.
    let _ = fem2beam::stick::sharpy_fem::sharpy_structure(&m);
    let mut free = m;
    free.constraints.retain(|c| {
        matches!(
            c,
            Constraint::Clamped { .. } | Constraint::ClampedRelative { .. }
        )
    });
    let _ = fem2beam::stick::sharpy_fem::sharpy_structure(&free);
}

#[test]
fn one_number_changed_never_panics() {
    property(
        file!(),
        "beam model: one number changed",
        300,
        (0usize..900, fuzz::json_replacement(30)),
        |(which, with)| {
            let text = valid();
            // The `which`-th number in the text (digits after a ':' , '[' or ',').
            let bytes = text.as_bytes();
            let mut starts = Vec::new();
            for i in 1..bytes.len() {
                let prev = bytes[i - 1];
                if (bytes[i].is_ascii_digit() || bytes[i] == b'-')
                    && matches!(prev, b' ' | b'[' | b',' | b'\n')
                {
                    starts.push(i);
                }
            }
            let i = starts[which % starts.len()];
            let end = i + text[i..]
                .find([',', ']', '\n', '}'])
                .unwrap_or(text.len() - i);
            let mutated = format!("{}{}{}", &text[..i], with, &text[end..]);
            exercise(&mutated);
            Ok(())
        },
    );
}

#[test]
fn truncated_or_garbage_never_panics() {
    let strategy = (
        0usize..20_000,
        proptest::collection::vec(any::<u8>(), 0..200),
    );
    property(
        file!(),
        "beam model: truncated or garbage",
        300,
        strategy,
        |(cut, junk)| {
            let text = valid();
            exercise(&text[..cut.min(text.len())]);
            exercise(&String::from_utf8_lossy(&junk));
            Ok(())
        },
    );
}

#[test]
fn the_unmutated_model_solves_and_bad_numbers_are_named() {
    let text = valid();
    let m = BeamModel::from_json(&text).unwrap();
    assert!(statics::solve(&m, &[(4, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0])]).is_ok());
    let mut bad = m.clone();
    bad.members[0].elements[0].length = 0.0;
    let e = statics::solve(&bad, &[]).unwrap_err();
    assert!(e.contains("member a") && e.contains("element 1-2"), "{e}");
    // A constraint on a node the model does not have: named before any writer uses it.
    let mut bad = m.clone();
    bad.constraints.push(Constraint::Clamped { node: 5555 });
    let e = fem2beam::beam::check::check_model(&bad).unwrap_err();
    assert!(e.contains("node 5555 is not in the model"), "{e}");
    let mut bad = m.clone();
    bad.members[1].nodes[0].frame[0][0] = 2.0;
    assert!(statics::solve(&bad, &[]).unwrap_err().contains("node 11"));
    assert!(modal::modes(&m, 1.0, 3).is_ok());
    // Nonlinear statics takes the rigid link and the spring tie; a linearisation about the
    // deformed state names the tie it does not take.
    let load = nonlinear::NodalLoad {
        node: 13,
        force: [0.0, 0.0, 10.0],
        moment: [0.0; 3],
        follower: false,
    };
    let d = nonlinear::solve(&m, &[load], &nonlinear::Options::default()).unwrap();
    let e = modal::modes_about(&m, 1.0, 2, &d).unwrap_err();
    assert!(
        e.contains("rigid links") && e.contains("rigid link from node 2 to node 21"),
        "{e}"
    );
    // An element slice outside its element, or of negative mass, is named (format 0.6).
    let mut bad = m.clone();
    bad.members[1].elements[1].inertia[2].at = 0.6;
    let e = modal::modes(&bad, 1.0, 2).unwrap_err();
    assert!(
        e.contains("member b") && e.contains("element 12-13") && e.contains("inertia slice 3"),
        "{e}"
    );
    let mut bad = m.clone();
    bad.members[1].elements[0].inertia[0].mass = -1.0;
    let e = modal::modes(&bad, 1.0, 2).unwrap_err();
    assert!(e.contains("element 11-12: inertia slice 1"), "{e}");
    let mut bad = m;
    bad.members[0].inertia[0].mass = f64::NAN;
    assert!(modal::modes(&bad, 1.0, 2).unwrap_err().contains("node 1"));
}
