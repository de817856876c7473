//! Issue 20: `fem2beam export MODEL --to avl --aero AERO`: the lifting members as an AVL
//! geometry file (avl_doc.txt's header and SURFACE/SECTION blocks), read back by fem2beam's
//! AVL reader (checked against AVL's own output in tests/vlm_avl.rs): the same lattice,
//! section by section, and the same CL, CDi and Cm.

mod common;

use fem2beam::aero::avl_file;
use fem2beam::aero::vlm::{self, Flight, Lattice};

#[test]
fn the_avl_file_is_the_lattice_fem2beam_solves() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let sample = concat!(env!("CARGO_MANIFEST_DIR"), "/nastran_samples/swept_wing");
    let recipe = format!("{sample}/fem2beam.toml");
    let (code, said) = common::fem2beam_says(&["reduce", &recipe, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{said}");
    let model_path = out.join("beam_20-5.json");
    let avl = dir.path().join("wing.avl");
    let aero = format!("{sample}/aero.toml");
    let (code, said) = common::fem2beam_says(&[
        "export",
        model_path.to_str().unwrap(),
        "--to",
        "avl",
        "--aero",
        &aero,
        "--mirror",
        "--out",
        avl.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{said}");
    assert!(said.contains("(2 surfaces;"), "{said}");
    // The header as avl_doc.txt lays it out: title, Mach, iYsym iZsym Zsym, Sref Cref
    // Bref, Xref Yref Zref (comment lines apart).
    let text = std::fs::read_to_string(&avl).unwrap();
    let data: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(data[1], "0.0");
    assert_eq!(data[2], "0 0 0.0");
    let refs: Vec<f64> = data[3].split(' ').map(|v| v.parse().unwrap()).collect();
    assert!(
        (refs[0] / (refs[1] * refs[2]) - 1.0).abs() < 1e-12,
        "Sref = Cref Bref"
    );
    // Bref: both halves' span across the stream, to the outermost section (the winglet's
    // tip leading edge); the sections' y below are the file's own.
    let sections: Vec<f64> = data
        .windows(2)
        .filter(|w| w[0] == "SECTION")
        .map(|w| w[1].split(' ').nth(1).unwrap().parse().unwrap())
        .collect();
    let widest = sections.iter().fold(0.0f64, |a, y| a.max(y.abs()));
    assert!(
        (refs[2] - 2.0 * widest).abs() < 1e-9 * widest,
        "Bref {} against {}",
        refs[2],
        2.0 * widest
    );
    assert_eq!(text.matches("\nSURFACE\n").count(), 2);
    assert_eq!(text.matches("\nYDUPLICATE\n0.0\n").count(), 2);

    // fem2beam's own lattice of the same model and aero file.
    let text_model = std::fs::read_to_string(&model_path).unwrap();
    let model = fem2beam_converters::BeamModel::from_json(&text_model).unwrap();
    let file = fem2beam::aero::aero_file::AeroFile::read(std::path::Path::new(&aero)).unwrap();
    let o = fem2beam::aero::avl_out::AvlOptions {
        chord_panels: 8,
        span_panels: 4,
        mirror: true,
    };
    let own = fem2beam::aero::avl_out::avl_file(&model, &file, &o).unwrap();
    let read = avl_file::read(&avl).unwrap();
    assert!(read.warnings.is_empty(), "{:?}", read.warnings);
    assert_eq!(read.surfaces.len(), own.surfaces.len());
    for (a, b) in read.surfaces.iter().zip(&own.surfaces) {
        assert_eq!(a.name, b.name);
        assert_eq!((a.chord_panels, a.mirror), (b.chord_panels, b.mirror));
        assert_eq!(a.sections.len(), b.sections.len());
        for (x, y) in a.sections.iter().zip(&b.sections) {
            for k in 0..3 {
                assert!((x.leading_edge[k] - y.leading_edge[k]).abs() < 1e-9 * y.chord);
            }
            assert!((x.chord - y.chord).abs() < 1e-12 * y.chord);
            assert!((x.incidence_deg - y.incidence_deg).abs() < 1e-12);
        }
    }
    let flight = Flight {
        alpha_deg: 5.0,
        beta_deg: 0.0,
    };
    let theirs = vlm::solve(&read.lattice().unwrap(), &read.reference, &flight).unwrap();
    let ours = vlm::solve(
        &Lattice::new(&own.surfaces).unwrap(),
        &own.reference,
        &flight,
    )
    .unwrap();
    for (a, b) in [
        (theirs.cl, ours.cl),
        (theirs.cdi, ours.cdi),
        (theirs.cm, ours.cm),
    ] {
        assert!((a - b).abs() < 1e-9 * b.abs().max(1e-3), "{a} {b}");
    }
    assert!(ours.cl > 0.1, "{}", ours.cl);
}
