//! Scalar points (SPOINT, issue 3): one degree of freedom each, joined by CELAS springs and
//! CMASS masses with component 0, constrained by SPC/SPC1 and loaded by SLOAD. Checked on a
//! two-mass chain whose answers are by hand: k1 = 1000 to ground at point 1, k2 = 500
//! between points 1 and 2, masses 2 and 1. K = [1500 -500; -500 500], M = diag(2, 1), so
//! det(K - lambda M) = 2 (lambda^2 - 1250 lambda + 250000) = 0: lambda = 250 and 1000.

use fem2beam::bdf::{read_deck_text, ReadOptions, Reading};
use fem2beam::fem::mass::lumped_mass;
use fem2beam::fem::mass_properties::grid_point_weight;
use fem2beam::fem::solve::{assemble, modes};
use fem2beam::fem::statics::solve;

fn read(text: &str) -> Reading {
    read_deck_text(
        text,
        "spoint.bdf",
        std::path::Path::new("."),
        &ReadOptions::default(),
    )
}

const CHAIN: &str = "SPOINT,1,THRU,2\nCELAS2,1,1000.,1,0\nCELAS2,2,500.,1,0,2,0\n\
                     CMASS2,3,2.,1,0\nCMASS2,4,1.,2,0\n";

#[test]
fn a_two_mass_chain_of_scalar_points_has_its_two_frequencies() {
    let d = format!("SOL 103\nCEND\nMETHOD = 1\nBEGIN BULK\nEIGRL,1,,,2\n{CHAIN}ENDDATA\n");
    let r = read(&d);
    assert!(r.is_usable(), "{:?}", r.diagnostics);
    assert_eq!(r.deck.scalar_points, [1, 2]);
    let a = assemble(&r.deck, 1).unwrap();
    let m = modes(&a, 2).unwrap();
    let two_pi = 2.0 * std::f64::consts::PI;
    for (mode, lambda) in m.modes.iter().zip([250.0f64, 1000.0]) {
        let f = lambda.sqrt() / two_pi;
        assert!(
            (mode.frequency_hz / f - 1.0).abs() < 1e-10,
            "{} against {f}",
            mode.frequency_hz
        );
    }
    // The grid point weight generator leaves scalar masses out, as NASTRAN's does.
    let mp = grid_point_weight(&r.deck, &lumped_mass(&r.deck).unwrap());
    assert_eq!(mp.total(), 0.0);
}

/// SLOAD 10 on point 2: u1 = 10 / k1 = 0.01, u2 = u1 + 10 / k2 = 0.03. With point 1 held by
/// SPC1 (component 0), u2 = 10 / k2 = 0.02 and the reaction at point 1 is -10. A grid joined
/// to point 1 by k3 = 2000 and pulled along x by 10: u1 = 0.01, the grid 0.015.
#[test]
fn scalar_points_take_loads_constraints_and_grids() {
    let d = format!(
        "SOL 101\nCEND\nSUBCASE 1\nLOAD = 1\nSUBCASE 2\nLOAD = 1\nSPC = 2\nSUBCASE 3\nLOAD = 3\nBEGIN BULK\n\
         {CHAIN}SLOAD,1,2,10.\nSPC1,2,0,1\n\
         GRID,10,,0.,0.,0.,,23456\nCELAS2,5,2000.,10,1,1,0\nFORCE,3,10,,10.,1.,0.,0.\nENDDATA\n"
    );
    let r = read(&d);
    assert!(r.is_usable(), "{:?}", r.diagnostics);
    let base = 6 * r.deck.grids.items.len();
    let near = |a: f64, b: f64| (a - b).abs() < 1e-12;
    let a = assemble(&r.deck, 1).unwrap();
    let s = &solve(&r.deck, &a, &[1]).unwrap()[0];
    assert!(
        near(s.u[base], 0.01) && near(s.u[base + 1], 0.03),
        "{:?}",
        &s.u[base..]
    );
    let a = assemble(&r.deck, 2).unwrap();
    let s = &solve(&r.deck, &a, &[2]).unwrap()[0];
    assert!(
        near(s.u[base], 0.0) && near(s.u[base + 1], 0.02),
        "{:?}",
        &s.u[base..]
    );
    assert!(near(s.spc_force[base], -10.0), "{}", s.spc_force[base]);
    let a = assemble(&r.deck, 3).unwrap();
    let s = &solve(&r.deck, &a, &[3]).unwrap()[0];
    assert!(
        near(s.u[base], 0.01) && near(s.u[0], 0.015),
        "{} {}",
        s.u[base],
        s.u[0]
    );
}

/// The deck is refused, and a diagnostic holds both `a` and `b`.
fn refused_with(text: &str, a: &str, b: &str) {
    let r = read(text);
    let said: Vec<String> = r
        .diagnostics
        .items
        .iter()
        .map(|d| d.render(&r.files))
        .collect();
    assert!(!r.is_usable(), "{said:?}");
    assert!(
        said.iter().any(|t| t.contains(a) && t.contains(b)),
        "{said:?}"
    );
}

#[test]
fn scalar_point_mistakes_are_named() {
    // A scalar point may not take a grid's id (QRG SPOINT).
    refused_with(
        "BEGIN BULK\nGRID,1,,0.,0.,0.\nSPOINT,1\nENDDATA\n",
        "SPOINT",
        "id of a GRID",
    );
    // Component 0 names a scalar point, which must exist.
    refused_with(
        "BEGIN BULK\nSPOINT,1\nCELAS2,1,10.,9,0\nENDDATA\n",
        "CELAS2 1",
        "SPOINT 9",
    );
}
