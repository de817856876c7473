//! Read, write, read: the writer gives back the same model, in small and in large field.
//! The test deck (tests/data/all_cards.bdf) holds every card family the reader types, with
//! values written to 8 significant columns so that small-field output can be exact.

use std::path::PathBuf;

use fem2beam::bdf::writer::{write_bulk, FieldFormat};
use fem2beam::bdf::{read_deck, read_deck_text, Deck, ReadOptions};

fn original() -> Deck {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/all_cards.bdf");
    let r = read_deck(&path, &ReadOptions::default());
    let errors: Vec<String> = r.diagnostics.errors().map(|d| d.render(&r.files)).collect();
    assert!(errors.is_empty(), "{errors:#?}");
    r.deck
}

fn reread(text: &str) -> Deck {
    let r = read_deck_text(
        text,
        "written.bdf",
        std::path::Path::new("."),
        &ReadOptions::default(),
    );
    let errors: Vec<String> = r.diagnostics.errors().map(|d| format!("{d:?}")).collect();
    assert!(errors.is_empty(), "{errors:#?}\n{text}");
    r.deck
}

/// Compares every card table (the case and executive control are not written back).
fn assert_same_cards(a: &Deck, b: &Deck) {
    macro_rules! same {
        ($($t:ident),*) => { $( assert_eq!(a.$t.items, b.$t.items, concat!("table ", stringify!($t))); )* };
    }
    fem2beam::for_each_card_table!(same);
    assert_eq!(a.grdset, b.grdset);
    assert_eq!(a.baror, b.baror);
    assert_eq!(a.beamor, b.beamor);
    assert_eq!(a.frames.grid_basic, b.frames.grid_basic);
}

#[test]
fn every_family_is_read() {
    let d = original();
    let sizes = [
        ("grids", d.grids.len(), 9),
        ("cord2", d.cord2.len(), 3),
        ("cord1", d.cord1.len(), 1),
        ("cquad4", d.cquad4.len(), 2),
        ("ctria3", d.ctria3.len(), 2),
        ("cbar", d.cbar.len(), 3),
        ("cbeam", d.cbeam.len(), 3),
        ("conm2", d.conm2.len(), 2),
        ("pcomp plies", d.pcomp.items[0].plies.len(), 3),
        ("pbeam stations", d.pbeam.items[0].stations.len(), 2),
        ("pbeaml stations", d.pbeaml.items[0].stations.len(), 3),
        ("pelas", d.pelas.len(), 2),
        ("rbe3 groups", d.rbe3.items[0].groups.len(), 2),
        ("mpc terms", d.mpc.items[0].terms.len(), 3),
        ("spc1 grids", d.spc1.items[0].grids.len(), 3),
        ("pload4", d.pload4.len(), 3),
        ("unsupported (EPOINT)", d.unsupported.len(), 1),
        ("scalar points", d.scalar_points.len(), 4),
        ("sload loads", d.sload.items[0].loads.len(), 2),
    ];
    for (what, got, want) in sizes {
        assert_eq!(got, want, "{what}");
    }
}

#[test]
fn small_field_round_trip() {
    let a = original();
    let text = write_bulk(&a, FieldFormat::Small);
    let b = reread(&text);
    assert_same_cards(&a, &b);
}

#[test]
fn large_field_round_trip() {
    let a = original();
    let text = write_bulk(&a, FieldFormat::Large);
    assert!(text.lines().any(|l| l.starts_with("GRID*")));
    let b = reread(&text);
    assert_same_cards(&a, &b);
}

#[test]
fn defaults_follow_the_qrg() {
    let d = original();
    // PSHELL 2: 12I/T**3 blank -> 1.0, TS/T blank -> 0.833333 (QRG PSHELL).
    let p = &d.pshell.items[1];
    assert_eq!((p.bending_ratio, p.ts_t), (1.0, 0.833333));
    // CROD 27: PID blank -> EID.
    assert_eq!(d.crod.items[1].pid, 27);
    // CBAR 20: PID and orientation from BAROR (checked at xref: no error was raised).
    assert_eq!(d.cbar.items[0].pid, None);
    // PCOMP: a blank MID repeats the previous ply's (ply 2 of PCOMP 2).
    assert_eq!(d.pcomp.items[0].plies[1].mid, 1);
    // MAT1 4: E blank, from G and NU: E = 2 (1 + NU) G.
    let (e, g, nu) = d.mat1.items[1].constants();
    assert!((e - 2.0 * 1.33 * 2.7e4).abs() < 1e-9 && g == 2.7e4 && nu == 0.33);
    // PLOAD4 102 on element 10: P2-P4 default to P1.
    assert_eq!(d.pload4.items[0].p, [1.0; 4]);
    // CBUSH 32: S defaults to 0.5 only when blank; here S = .3, OCID = -1.
    assert_eq!((d.cbush.items[0].s, d.cbush.items[0].ocid), (0.3, -1));
    assert_eq!(d.cbush.items[1].s, 0.5);
}
