//! Fuzzing the reader with proptest. Generated card text mixes small, large and free fields,
//! every continuation style, NASTRAN real forms, garbage fields and raw bytes. The reader
//! must never panic, and a well-formed GRID must read back to the values it was written from.
//!
//! Longer runs: `PROPTEST_CASES=200000 cargo test --release --test fuzz_reader`.
//! For a time: `FEM2BEAM_FUZZ_SECONDS=600 cargo test --release --test fuzz_reader -- --nocapture`
//! (README, "Fuzzing").

use std::path::Path;

use fem2beam::bdf::{read_deck_text, ReadOptions};
use proptest::prelude::*;

#[path = "common/fuzz.rs"]
mod fuzz;
use fuzz::property;

const NAMES: &[&str] = &[
    "GRID", "CQUAD4", "CTRIA3", "CBAR", "CBEAM", "CROD", "CONROD", "CELAS1", "CELAS2", "CBUSH",
    "CONM1", "CONM2", "CMASS2", "PSHELL", "PCOMP", "PBAR", "PBARL", "PBEAM", "PBEAML", "PROD",
    "PELAS", "PBUSH", "PSHEAR", "MAT1", "MAT2", "MAT8", "RBE2", "RBE3", "RBAR", "MPC", "SPC",
    "SPC1", "SPCADD", "FORCE", "MOMENT", "LOAD", "PLOAD4", "GRAV", "EIGRL", "EIGR", "PARAM",
    "SUPORT", "SUPORT1", "CORD2R", "CORD2C", "CORD1R", "GRDSET", "BAROR", "CSHEAR", "INCLUDE",
    "ENDDATA", "CAERO1", "SPOINT", "SLOAD", "GENEL",
];

fn field_value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just(String::new()),
        (-1000i64..100_000_000).prop_map(|i| i.to_string()),
        (-1e6f64..1e6).prop_map(|r| format!("{r:.3}")),
        (-9i32..10, 1u32..99999, -30i32..30).prop_map(|(a, b, e)| format!("{a}.{b}{e:+}")),
        (1u32..9, -30i32..30).prop_map(|(a, e)| format!("{a}.D{e}")),
        Just("THRU".to_string()),
        Just("YES".to_string()),
        Just("UM".to_string()),
        Just("UD".to_string()),
        Just("K".to_string()),
        Just("Z".to_string()),
        Just("S".to_string()),
        Just("+".to_string()),
        "[A-Z0-9.+*-]{1,8}",
        "[ -~]{0,10}",
    ]
}

fn card_lines() -> impl Strategy<Value = Vec<String>> {
    (
        prop::sample::select(NAMES),
        prop::collection::vec(field_value(), 0..30),
        0u8..4,
        any::<bool>(),
    )
        .prop_map(|(name, fields, style, star)| {
            let mut lines = Vec::new();
            match style {
                0 => {
                    // free field, continuation lines start with a comma
                    for (k, chunk) in fields.chunks(8).enumerate() {
                        let head = if k == 0 {
                            name.to_string()
                        } else {
                            String::new()
                        };
                        lines.push(format!("{head},{}", chunk.join(",")));
                    }
                    if fields.is_empty() {
                        lines.push(format!("{name},"));
                    }
                }
                1 | 2 => {
                    // small fixed field, continuation by '+' or a blank column 1
                    for (k, chunk) in fields.chunks(8).enumerate() {
                        let head = if k == 0 {
                            name.to_string()
                        } else if style == 1 {
                            "+".into()
                        } else {
                            String::new()
                        };
                        let mut l = format!("{head:<8}");
                        for f in chunk {
                            l.push_str(&format!("{:>8}", f.chars().take(8).collect::<String>()));
                        }
                        lines.push(l);
                    }
                }
                _ => {
                    // large field, '*' continuations
                    for (k, chunk) in fields.chunks(4).enumerate() {
                        let head = if k == 0 {
                            format!("{name}*")
                        } else {
                            "*".into()
                        };
                        let mut l = format!("{head:<8}");
                        for f in chunk {
                            l.push_str(&format!("{:>16}", f.chars().take(16).collect::<String>()));
                        }
                        if star {
                            l.push('*');
                        }
                        lines.push(l);
                    }
                }
            }
            if lines.is_empty() {
                lines.push(name.to_string());
            }
            lines
        })
}

fn deck_text() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(card_lines(), 0..12),
        any::<bool>(),
        prop::collection::vec(any::<u8>(), 0..64),
    )
        .prop_map(|(cards, header, noise)| {
            let mut s = String::new();
            if header {
                s.push_str("SOL 101\nCEND\nSUBCASE 1\nLOAD = 1\nSET 3 = 1 THRU 5\nBEGIN BULK\n");
            }
            for c in cards {
                for l in c {
                    s.push_str(&l);
                    s.push('\n');
                }
            }
            s.push_str(&String::from_utf8_lossy(&noise));
            s
        })
}

#[test]
fn generated_decks_never_panic() {
    property(
        file!(),
        "deck reader: generated decks",
        2000,
        deck_text(),
        |text| {
            let dir = tempfile::tempdir().unwrap();
            let r = read_deck_text(&text, "fuzz.bdf", dir.path(), &ReadOptions::default());
            // Every diagnostic renders (quoting a line of a file that is not on disk is allowed to
            // find nothing, but must not panic).
            for d in &r.diagnostics.items {
                let _ = d.render(&r.files);
            }
            // A deck that reads is read as a stick (`import`) without a panic: an error or a
            // model that passes the beam check.
            if r.is_usable() {
                let _ = fem2beam::stick::deck_in::beam_model_of(&r.deck, "fuzz.bdf", "");
            }
            Ok(())
        },
    );
}

#[test]
fn raw_bytes_never_panic() {
    let strategy = prop::collection::vec(any::<u8>(), 0..2048);
    property(file!(), "deck reader: raw bytes", 2000, strategy, |bytes| {
        let text = String::from_utf8_lossy(&bytes);
        let _ = read_deck_text(
            &text,
            "bytes.bdf",
            Path::new("/nonexistent"),
            &ReadOptions { strict: true },
        );
        Ok(())
    });
}

#[test]
fn a_grid_reads_back_to_its_values() {
    let strategy = (
        1u32..99_999_999,
        prop::array::uniform3(-1e5f64..1e5),
        any::<bool>(),
    );
    property(
        file!(),
        "deck reader: a grid reads back",
        2000,
        strategy,
        |(id, x, large)| {
            // Written with Rust's shortest round-trip form in a large field, or the NASTRAN
            // writer's 8-column form; the reader must give back exactly what the text says.
            let texts: Vec<String> = x
                .iter()
                .map(|v| {
                    if large {
                        fem2beam::bdf::writer::format_real(*v, 16)
                    } else {
                        fem2beam::bdf::writer::format_real(*v, 8)
                    }
                })
                .collect();
            let deck = if large {
                format!(
                    "GRID*   {id:>16}{:16}{:>16}{:>16}\n*       {:>16}\n",
                    "", texts[0], texts[1], texts[2]
                )
            } else {
                format!(
                    "GRID    {id:>8}{:8}{:>8}{:>8}{:>8}\n",
                    "", texts[0], texts[1], texts[2]
                )
            };
            let r = read_deck_text(&deck, "g.bdf", Path::new("."), &ReadOptions::default());
            prop_assert!(r.is_usable(), "{deck}: {:?}", r.diagnostics.items);
            let g = &r.deck.grids.items[0];
            prop_assert_eq!(g.id, id);
            for k in 0..3 {
                let want = fem2beam::bdf::field::parse_real(&texts[k]).unwrap();
                prop_assert_eq!(g.x[k], want);
                // Eight columns hold five significant digits of these numbers, but only four of a
                // negative one between -0.01 and -0.001 ("-.002536" or "-2.536-3"): a 20-minute
                // run found -0.002536351679 written so after 9.4 million cases (kept in
                // tests/fuzz_reader.proptest-regressions, replayed first).
                let tol = if large {
                    1e-9
                } else if x[k] < 0.0 {
                    5e-4
                } else {
                    5e-5
                };
                prop_assert!(
                    (g.x[k] - x[k]).abs() <= tol * x[k].abs().max(1e-3),
                    "{} -> {}",
                    x[k],
                    texts[k]
                );
            }
            Ok(())
        },
    );
}
