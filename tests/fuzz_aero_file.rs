//! Fuzzing the aero file and what reads it: the swept_wing sample's aero file with one
//! number replaced (huge, zero, negative, NaN-like text), a line dropped, or raw bytes,
//! read and then used for strips, a short flutter sweep and a trim of a small wing. Each must
//! return a value or an error, never panic.
//!
//! Longer runs: `PROPTEST_CASES=10000 cargo test --release --test fuzz_aero_file`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_aero_file -- --nocapture`
//! (README, "Fuzzing").

#[path = "common/goland.rs"]
mod goland;

use fem2beam::aero::aero_file::AeroFile;
use fem2beam::aeroelastic::flutter::sweep;
use fem2beam::aeroelastic::modal_system::modal_system;
use fem2beam::aeroelastic::system::{AeroelasticSystem, Wake};
use fem2beam::aeroelastic::trim::{trim, Flight, TrimSetup};

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::{property, replacement, with_line_dropped, with_number_replaced};

const SAMPLE: &str = include_str!("../nastran_samples/swept_wing/aero.toml");

/// The sample retargeted at the Goland model's one member.
fn valid() -> String {
    SAMPLE
        .replace("member = \"winglet\"", "member = \"wing\"")
        .replace(
            "[body]\nforward = [-1.0, 0.0, 0.0]",
            "[body]\nforward = [0.0, 1.0, 0.0]",
        )
}

fn exercise(text: &str) {
    let Ok(aero) = AeroFile::parse(text, "fuzz.toml") else {
        return;
    };
    let model = goland::goland(6);
    if let Ok(ms) = modal_system(&model, &aero, 4, 1.0, false) {
        if let Ok(sys) = AeroelasticSystem::new(ms.structure, &ms.strips, 1.2) {
            let _ = sys.divergence_speed();
            let _ = sweep(&sys, &[50.0, 100.0], 2, Wake::Peters(2));
        }
    }
    let setup = TrimSetup {
        controls: vec!["aileron".into()],
        thrust_node: Some(1),
        ..TrimSetup::default()
    };
    let fl = Flight {
        speed: 60.0,
        density: 1.2,
        gravity: 9.81,
        wtmass: 1.0,
    };
    let _ = trim(&model, &aero, &fl, &setup);
}

#[test]
fn the_sample_is_valid_as_retargeted() {
    let aero = AeroFile::parse(&valid(), "valid.toml").unwrap();
    assert_eq!(aero.surface.len(), 2);
    assert!(modal_system(&goland::goland(6), &aero, 4, 1.0, false).is_ok());
}

#[test]
fn a_number_replaced_never_panics() {
    property(
        file!(),
        "aero file: a number replaced",
        256,
        (0usize..64, replacement("\"x\"", &[])),
        |(k, v)| {
            exercise(&with_number_replaced(&valid(), k, &v));
            Ok(())
        },
    );
}

#[test]
fn a_line_dropped_never_panics() {
    property(file!(), "aero file: a line dropped", 256, 0usize..80, |k| {
        exercise(&with_line_dropped(&valid(), k));
        Ok(())
    });
}

#[test]
fn raw_text_never_panics() {
    property(
        file!(),
        "aero file: raw text",
        256,
        "\\PC{0,200}",
        |s: String| {
            exercise(&s);
            Ok(())
        },
    );
}
