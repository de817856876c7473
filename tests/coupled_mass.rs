//! PARAM COUPMASS (issue 3): the coupled (consistent) mass of line elements against
//! Euler-Bernoulli beam theory. A uniform cantilever of 10 CBARs: with the coupled mass its
//! first three bending frequencies lie above the exact ones (a Rayleigh-Ritz bound: the
//! Hermite cubics are the element's own stiffness shapes) and within 0.01%, 0.05% and 0.2%;
//! the lumped mass, with no rotary inertia, lies below and further off. The mass properties
//! do not change: a rigid motion sees the same mass either way.

mod common;

use fem2beam::bdf::{read_deck_text, ReadOptions};
use fem2beam::fem::mass::lumped_mass;
use fem2beam::fem::mass_properties::grid_point_weight;
use fem2beam::fem::solve::{assemble, modes};

/// A cantilever along x: L = 10, A = 0.1, I = 1e-3 (both planes), E = 1e7, rho = 0.1,
/// offsets none; clamped at x = 0.
fn cantilever(n: usize, coupmass: bool) -> String {
    let mut d = String::from("SOL 103\nCEND\nSPC = 1\nMETHOD = 1\nBEGIN BULK\n");
    if coupmass {
        d.push_str("PARAM,COUPMASS,1\n");
    }
    d.push_str("MAT1,1,1.e7,,0.3,0.1\nPBAR,1,1,0.1,1.e-3,1.e-3,2.e-3\nEIGRL,1,,,6\n");
    for i in 0..=n {
        d.push_str(&format!(
            "GRID,{},,{:e},0.,0.\n",
            i + 1,
            10.0 * i as f64 / n as f64
        ));
    }
    for i in 0..n {
        d.push_str(&format!("CBAR,{},1,{},{},0.,1.,0.\n", i + 1, i + 1, i + 2));
    }
    d.push_str("SPC1,1,123456,1\nENDDATA\n");
    d
}

fn frequencies(deck: &str) -> Vec<f64> {
    let r = read_deck_text(
        deck,
        "beam.bdf",
        std::path::Path::new("."),
        &ReadOptions::default(),
    );
    assert!(r.is_usable());
    let a = assemble(&r.deck, 1).unwrap();
    // Bending in the two planes comes in equal pairs; take one of each pair.
    let m = modes(&a, 8).unwrap();
    assert!(m.sturm.as_ref().is_ok_and(|c| c.complete()));
    let mut f: Vec<f64> = m.modes.iter().map(|x| x.frequency_hz).collect();
    f.dedup_by(|a, b| (*a - *b).abs() < 1e-6 * b.abs());
    f
}

#[test]
fn coupled_mass_bounds_the_cantilever_frequencies_from_above() {
    // omega_i = (beta_i L)^2 sqrt(E I / (rho A L^4)), beta_i L = 1.875104, 4.694091, 7.854757.
    let (e, i, rho, a, l) = (1e7f64, 1e-3f64, 0.1f64, 0.1f64, 10.0f64);
    let exact: Vec<f64> = [1.875104068711961f64, 4.694091132974175, 7.854757438237613]
        .iter()
        .map(|bl| bl * bl * (e * i / (rho * a * l.powi(4))).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    let coupled = frequencies(&cantilever(10, true));
    let lumped = frequencies(&cantilever(10, false));
    for (k, (tol, f)) in [1e-4, 5e-4, 2e-3].iter().zip(&exact).enumerate() {
        let (c, m) = (coupled[k] / f - 1.0, lumped[k] / f - 1.0);
        eprintln!(
            "mode {}: exact {f:.6} Hz; coupled {c:+.2e}, lumped {m:+.2e}",
            k + 1
        );
        assert!(c > 0.0 && c < *tol, "coupled mode {}: {c:e}", k + 1);
        assert!(m < 0.0 && m.abs() > c.abs(), "lumped mode {}: {m:e}", k + 1);
    }
}

#[test]
fn coupled_mass_keeps_the_mass_properties() {
    let props = |coup: bool| {
        let r = read_deck_text(
            &cantilever(10, coup),
            "beam.bdf",
            std::path::Path::new("."),
            &ReadOptions::default(),
        );
        let m = lumped_mass(&r.deck).unwrap();
        assert_eq!(m.couplings.is_empty(), !coup);
        grid_point_weight(&r.deck, &m)
    };
    let (a, b) = (props(false), props(true));
    // rho A L = 0.1 x 0.1 x 10 = 0.1, centred at x = 5.
    assert!((a.total() - 0.1).abs() < 1e-15 && (b.total() - 0.1).abs() < 1e-14);
    for k in 0..3 {
        assert!((b.cg[k] - a.cg[k]).abs() < 1e-12);
    }
    assert!((b.cg[0] - 5.0).abs() < 1e-12);
}

/// Shells with COUPMASS: a cantilevered plate strip (L = 10, w = 1, t = 0.05, E = 1e7,
/// nu = 0, rho = 0.1; 40 x 2 CQUAD4, and the same cut into CTRIA3) bends at the
/// Euler-Bernoulli frequency within 0.05% with the coupled mass as with the lumped, the
/// coupled one higher (the consistent mass keeps the inertia at the element's interior
/// points, which move less than the corners that lumping puts it at); the grid point
/// weight is the same.
#[test]
fn coupled_shell_mass_bends_the_strip_at_beam_theory() {
    let strip = |coup: bool, tria: bool| {
        let mut d = String::from("SOL 103\nCEND\nSPC = 1\nMETHOD = 1\nBEGIN BULK\n");
        if coup {
            d.push_str("PARAM,COUPMASS,1\n");
        }
        d.push_str("MAT1,1,1.e7,,0.,0.1\nPSHELL,1,1,0.05,1,,1\nEIGRL,1,,,3\n");
        let (nx, ny) = (40, 2);
        for i in 0..=nx {
            for j in 0..=ny {
                d.push_str(&format!(
                    "GRID,{},,{:e},{:e},0.\n",
                    1 + i * (ny + 1) + j,
                    10.0 * i as f64 / nx as f64,
                    j as f64 / ny as f64
                ));
            }
        }
        let id = |i: usize, j: usize| 1 + i * (ny + 1) + j;
        let mut eid = 1;
        for i in 0..nx {
            for j in 0..ny {
                if tria {
                    d.push_str(&format!(
                        "CTRIA3,{eid},1,{},{},{}\n",
                        id(i, j),
                        id(i + 1, j),
                        id(i + 1, j + 1)
                    ));
                    d.push_str(&format!(
                        "CTRIA3,{},1,{},{},{}\n",
                        eid + 1,
                        id(i, j),
                        id(i + 1, j + 1),
                        id(i, j + 1)
                    ));
                    eid += 2;
                } else {
                    d.push_str(&format!(
                        "CQUAD4,{eid},1,{},{},{},{}\n",
                        id(i, j),
                        id(i + 1, j),
                        id(i + 1, j + 1),
                        id(i, j + 1)
                    ));
                    eid += 1;
                }
            }
        }
        for j in 0..=ny {
            d.push_str(&format!("SPC1,1,123456,{}\n", id(0, j)));
        }
        d.push_str("ENDDATA\n");
        let r = read_deck_text(
            &d,
            "strip.bdf",
            std::path::Path::new("."),
            &ReadOptions::default(),
        );
        let a = assemble(&r.deck, 1).unwrap();
        let f1 = modes(&a, 1).unwrap().modes[0].frequency_hz;
        let w = grid_point_weight(&r.deck, &lumped_mass(&r.deck).unwrap());
        (f1, w.total(), w.cg)
    };
    let omega =
        1.875104068711961f64.powi(2) * (1e7 * 0.05f64.powi(3) / 12.0 / (0.1 * 0.05 * 1e4)).sqrt();
    let exact = omega / (2.0 * std::f64::consts::PI);
    for tria in [false, true] {
        let (lumped, m0, c0) = strip(false, tria);
        let (coupled, m1, c1) = strip(true, tria);
        eprintln!(
            "{}: exact {exact:.5} Hz, lumped {:+.3e}, coupled {:+.3e}",
            if tria { "CTRIA3" } else { "CQUAD4" },
            lumped / exact - 1.0,
            coupled / exact - 1.0
        );
        assert!((lumped / exact - 1.0).abs() < 5e-4 && (coupled / exact - 1.0).abs() < 5e-4);
        assert!(coupled > lumped);
        assert!((m1 / m0 - 1.0).abs() < 1e-12);
        assert!((0..3).all(|k| (c1[k] - c0[k]).abs() < 1e-12));
    }
}

/// A CBEAM's mass where PBEAM puts it: the structural mass (rho A = 0.2 per length) on the
/// neutral axis N1 = 0.5, the non-structural mass (0.3 per length) at M2 = -0.4, NSI = 0.05
/// per length about the element axis through it. Along basic x with the orientation vector
/// along basic y, so the element axes are basic. Rigid-body properties by hand, the same
/// lumped and coupled: mass 50; CG y = 20 x 0.5 / 50, z = 30 x -0.4 / 50; Ixx about the CG
/// = 20 (0.3^2 + 0.24^2) + 30 (0.2^2 + 0.16^2) + 5 = 9.92.
#[test]
fn beam_mass_lies_at_its_neutral_axis_and_nsm_centre() {
    for coupmass in [false, true] {
        let mut d = String::from("SOL 103\nCEND\nBEGIN BULK\n");
        if coupmass {
            d.push_str("PARAM,COUPMASS,1\n");
        }
        d.push_str("MAT1,1,1.e7,,0.3,0.1\n");
        d.push_str("PBEAM,1,1,2.,3.,5.,,4.,.3\n,,,,,,,,\n,,,,,.05\n,,-.4,,,.5\n");
        d.push_str(&common::beam_line("CBEAM", 4, 100.0));
        d.push_str("ENDDATA\n");
        let r = common::read_usable(&d, "beam.bdf");
        let mp = grid_point_weight(&r.deck, &lumped_mass(&r.deck).unwrap());
        let near = |a: f64, b: f64| (a - b).abs() < 1e-12 * b.abs().max(1.0);
        assert!(near(mp.total(), 50.0), "{}", mp.total());
        assert!(
            near(mp.cg[1], 0.2) && near(mp.cg[2], -0.24),
            "{coupmass}: {:?}",
            mp.cg
        );
        assert!(
            near(mp.inertia_cg[0][0], 9.92),
            "{coupmass}: {:?}",
            mp.inertia_cg
        );
    }
}
