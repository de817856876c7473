//! The vortex-lattice method against published lattice results (issue 6).

#[path = "common/avl_wing.rs"]
mod avl_wing;

use fem2beam::aero::vlm::{solve, Flight, Lattice, Reference, Section, Spacing, Surface};

fn surface(sections: Vec<Section>, span: usize, spacing: Spacing, mirror: bool) -> Surface {
    Surface {
        name: "wing".into(),
        sections,
        span_panels: span,
        span_spacing: spacing,
        chord_panels: 1,
        chord_spacing: Spacing::Uniform,
        mirror,
        camber: vec![],
    }
}

/// AVL 3.35 on a trapezoidal wing (issue 6): root chord 2.2 at the origin, tip chord 1.8
/// at (0.4, 7.5, 0), 2 deg incidence, alpha 1 deg, Sref 30, cref 2, bref 15, Xref 0.5,
/// mirrored, 12 spanwise x 1 chordwise uniform: CL 0.24324, CDi (Trefftz) 0.00245,
/// Cm -0.02252. Within 0.5%.
#[test]
fn avl_trapezoidal_wing() {
    let wing = surface(avl_wing::sections(), 12, Spacing::Uniform, true);
    let lattice = Lattice::new(&[wing]).unwrap();
    let r = avl_wing::reference();
    let s = solve(
        &lattice,
        &r,
        &Flight {
            alpha_deg: 1.0,
            beta_deg: 0.0,
        },
    )
    .unwrap();
    eprintln!(
        "CL {:.7} CDi {:.7} Cm {:.7} CY {:.1e}",
        s.cl, s.cdi, s.cm, s.cy
    );
    for (got, want, name) in [
        (s.cl, 0.24324, "CL"),
        (s.cdi, 0.00245, "CDi"),
        (s.cm, -0.02252, "Cm"),
    ] {
        assert!(
            (got / want - 1.0).abs() < 0.005,
            "{name} {got} against AVL's {want}"
        );
    }
    assert!(s.cy.abs() < 1e-12);
}

/// Bertin & Smith, Aerodynamics for Engineers, example 7.2: a 45-degree swept, untapered
/// wing of aspect ratio 5, four horseshoes per semispan on the quarter chord: CL_alpha =
/// 3.443 per radian.
#[test]
fn bertin_smith_swept_wing() {
    let (b, c) = (1.0, 0.2);
    let tip = b / 2.0;
    let wing = surface(
        vec![
            Section {
                leading_edge: [0.0, 0.0, 0.0],
                chord: c,
                incidence_deg: 0.0,
            },
            Section {
                leading_edge: [tip, tip, 0.0],
                chord: c,
                incidence_deg: 0.0,
            },
        ],
        4,
        Spacing::Uniform,
        true,
    );
    let lattice = Lattice::new(&[wing]).unwrap();
    let r = Reference {
        area: b * c,
        chord: c,
        span: b,
        point: [0.0; 3],
    };
    let alpha = 1.0f64;
    let s = solve(
        &lattice,
        &r,
        &Flight {
            alpha_deg: alpha,
            beta_deg: 0.0,
        },
    )
    .unwrap();
    let cla = s.cl / alpha.to_radians();
    eprintln!("CL_alpha {cla:.4}");
    assert!((cla / 3.443 - 1.0).abs() < 0.005, "CL_alpha {cla}");
}

/// An elliptic wing (straight quarter-chord line) of growing aspect ratio: its lift slope
/// approaches lifting-line theory's 2 pi AR / (AR + 2) (Anderson, Fundamentals of
/// Aerodynamics, eq. 5.69), which holds as the span grows against the chord: measured
/// -6.7%, -2.5%, -0.8% and -0.3% at AR 6, 12, 24 and 48 (lifting-surface theory lies below
/// lifting-line theory at low aspect ratio); checked to shrink and to be under 1% from AR 24.
#[test]
fn elliptic_wing_lift_slope_approaches_lifting_line_theory() {
    let mut gaps = Vec::new();
    for ar in [6.0f64, 12.0, 24.0, 48.0] {
        let b = 1.0;
        let area = b * b / ar;
        let c0 = 4.0 * area / (std::f64::consts::PI * b);
        let n = 60;
        let sections: Vec<Section> = (0..=n)
            .map(|k| {
                let y = 0.5 * b * (0.5 * std::f64::consts::PI * k as f64 / n as f64).sin();
                let c = c0 * (1.0 - (2.0 * y / b).powi(2)).max(0.0).sqrt();
                Section {
                    leading_edge: [-0.25 * c, y, 0.0],
                    chord: c,
                    incidence_deg: 0.0,
                }
            })
            .collect();
        let lattice = Lattice::new(&[surface(sections, 1, Spacing::Uniform, true)]).unwrap();
        let r = Reference {
            area,
            chord: c0,
            span: b,
            point: [0.0; 3],
        };
        let s = solve(
            &lattice,
            &r,
            &Flight {
                alpha_deg: 1.0,
                beta_deg: 0.0,
            },
        )
        .unwrap();
        let cla = s.cl / 1f64.to_radians();
        let theory = 2.0 * std::f64::consts::PI * ar / (ar + 2.0);
        eprintln!(
            "AR {ar}: CL_alpha {cla:.4} against {theory:.4} ({:+.2}%)",
            100.0 * (cla / theory - 1.0)
        );
        gaps.push((cla / theory - 1.0).abs());
    }
    assert!(gaps.windows(2).all(|w| w[1] < w[0]), "{gaps:?}");
    assert!(gaps[2] < 0.01 && gaps[3] < 0.01, "{gaps:?}");
}

/// The symmetry plane changes nothing but the work: the AVL wing solved as a mirrored
/// surface (half the unknowns, each with its image) and as two separate halves (every
/// panel its own unknown) agree to round-off; in sideslip the mirrored wing is solved whole
/// and gives a side force.
#[test]
fn the_symmetry_plane_gives_the_whole_wing_answer() {
    // Nose up is a right-hand turn about the spanwise direction: -2 deg on a half running
    // toward -y.
    let sec = |y: f64, x: f64, c: f64, inc: f64| Section {
        leading_edge: [x, y, 0.0],
        chord: c,
        incidence_deg: inc,
    };
    let r = Reference {
        area: 30.0,
        chord: 2.0,
        span: 15.0,
        point: [0.5, 0.0, 0.0],
    };
    let f = Flight {
        alpha_deg: 1.0,
        beta_deg: 0.0,
    };
    let right = vec![sec(0.0, 0.0, 2.2, 2.0), sec(7.5, 0.4, 1.8, 2.0)];
    let left = vec![sec(0.0, 0.0, 2.2, -2.0), sec(-7.5, 0.4, 1.8, -2.0)];
    let mirrored = Lattice::new(&[surface(right.clone(), 12, Spacing::Cosine, true)]).unwrap();
    let halves = Lattice::new(&[
        surface(right, 12, Spacing::Cosine, false),
        surface(left, 12, Spacing::Cosine, false),
    ])
    .unwrap();
    let (s, w) = (
        solve(&mirrored, &r, &f).unwrap(),
        solve(&halves, &r, &f).unwrap(),
    );
    for (a, b) in [(s.cl, w.cl), (s.cdi, w.cdi), (s.cm, w.cm)] {
        assert!((a - b).abs() < 1e-10 * b.abs(), "{a} against {b}");
    }
    let side = solve(
        &mirrored,
        &r,
        &Flight {
            alpha_deg: 1.0,
            beta_deg: 5.0,
        },
    )
    .unwrap();
    assert!((side.cl / s.cl - 1.0).abs() < 0.01 && side.cy.abs() > 0.0);
}

/// Camber: a NACA 2412 mean line on an untwisted rectangular wing. Thin-airfoil theory
/// gives its zero-lift angle as -2.077 deg (the integral -1/pi int dz/dx (cos t - 1) dt
/// over the 2412 mean line, as Anderson's Fundamentals of Aerodynamics works it in ch. 4;
/// evaluated again by quadrature for this change: -2.0772), which a wing of large aspect
/// ratio takes (at that angle no strip carries load): within 0.5% at aspect ratio 100 with 20 uniform chordwise panels. At aspect ratio 10 the
/// lattice gives 2% more (the chordwise horseshoes' trailing legs no longer cancel near the
/// wing), and the mean of the generated section's surfaces, which the thickness laid off
/// normal to the mean line moves, 2% more again; both are checked to lie within 5%. The
/// lift slope is the flat wing's within 0.5% (the tilted normals make lift a sine of the
/// angle).
#[test]
fn camber_sets_the_zero_lift_angle_of_thin_airfoil_theory() {
    use fem2beam::aero::airfoil::{naca4, naca4_mean_line, CamberLine};
    let wing = |semispan: f64, camber: Vec<CamberLine>| Surface {
        name: "wing".into(),
        sections: vec![
            Section {
                leading_edge: [0.0, 0.0, 0.0],
                chord: 1.0,
                incidence_deg: 0.0,
            },
            Section {
                leading_edge: [0.0, semispan, 0.0],
                chord: 1.0,
                incidence_deg: 0.0,
            },
        ],
        span_panels: 20,
        span_spacing: Spacing::NegativeSine,
        chord_panels: 20,
        chord_spacing: Spacing::Uniform,
        mirror: true,
        camber,
    };
    let line = |semispan: f64, camber: Vec<CamberLine>| {
        let r = Reference {
            area: 2.0 * semispan,
            chord: 1.0,
            span: 2.0 * semispan,
            point: [0.25, 0.0, 0.0],
        };
        let l = Lattice::new(&[wing(semispan, camber)]).unwrap();
        let cl = |a: f64| {
            solve(
                &l,
                &r,
                &Flight {
                    alpha_deg: a,
                    beta_deg: 0.0,
                },
            )
            .unwrap()
            .cl
        };
        let (c0, c4) = (cl(0.0), cl(4.0));
        ((c4 - c0) / 4.0, -c0 / ((c4 - c0) / 4.0))
    };
    let mean = naca4_mean_line("2412", 400).unwrap();
    let surfaces = naca4("2412", 200).unwrap().camber_line(400);
    let (_, slender) = line(50.0, vec![mean.clone(), mean.clone()]);
    let (slope, short) = line(5.0, vec![mean.clone(), mean]);
    let (_, generated) = line(5.0, vec![surfaces.clone(), surfaces]);
    let (flat_slope, flat_zero) = line(5.0, vec![]);
    eprintln!(
        "alpha_L0: AR 100 {slender:.4}, AR 10 {short:.4}, AR 10 from the surfaces \
         {generated:.4} deg; slope {slope:.6} against the flat {flat_slope:.6}"
    );
    assert!((slender / -2.077 - 1.0).abs() < 0.005, "{slender}");
    for a in [short, generated] {
        assert!(a < slender && (a / -2.077 - 1.0).abs() < 0.05, "{a}");
    }
    assert!((slope / flat_slope - 1.0).abs() < 0.005);
    assert!(flat_zero.abs() < 1e-12);
}

/// Cant and dihedral are geometry, not a special case: a whole wing (one surface from tip
/// to tip, 5 deg of dihedral on each side) rolled by 60 deg about the x axis, flown with
/// the free stream rolled with it, carries the same forces rolled by 60 deg, and the same
/// induced drag, to round-off (the trailing legs run along x, which the roll keeps).
#[test]
fn a_rolled_wing_in_a_rolled_stream_carries_rolled_forces() {
    let (phi, gamma) = (60f64.to_radians(), 5f64.to_radians());
    let roll = |p: [f64; 3], by: f64| {
        [
            p[0],
            p[1] * by.cos() - p[2] * by.sin(),
            p[1] * by.sin() + p[2] * by.cos(),
        ]
    };
    let wing = |by: f64| {
        let sec = |y: f64| Section {
            leading_edge: roll([0.1 * y.abs(), y, y.abs() * gamma.tan()], by),
            chord: 1.0 - 0.05 * y.abs(),
            incidence_deg: 0.0,
        };
        surface(
            vec![sec(-5.0), sec(0.0), sec(5.0)],
            10,
            Spacing::Cosine,
            false,
        )
    };
    let r = Reference {
        area: 8.75,
        chord: 0.875,
        span: 10.0,
        point: [0.0; 3],
    };
    let (alpha, beta) = (4f64.to_radians(), 0.0f64);
    let level = solve(
        &Lattice::new(&[wing(0.0)]).unwrap(),
        &r,
        &Flight {
            alpha_deg: alpha.to_degrees(),
            beta_deg: beta,
        },
    )
    .unwrap();
    // The stream (cos a, 0, sin a) rolled by phi, as a sideslip and an angle of attack.
    let v = roll([alpha.cos(), 0.0, alpha.sin()], phi);
    let (b, a) = ((-v[1]).asin(), v[2].atan2(v[0]));
    let rolled = solve(
        &Lattice::new(&[wing(phi)]).unwrap(),
        &r,
        &Flight {
            alpha_deg: a.to_degrees(),
            beta_deg: b.to_degrees(),
        },
    )
    .unwrap();
    let total = |s: &fem2beam::aero::vlm::Solution| {
        s.strip_force
            .iter()
            .fold(nalgebra::Vector3::zeros(), |acc, f| acc + f)
    };
    let (f0, f1) = (total(&level), total(&rolled));
    let want = nalgebra::Vector3::from(roll([f0.x, f0.y, f0.z], phi));
    eprintln!(
        "level {f0:?}; rolled {f1:?}; CDi {} {}",
        level.cdi, rolled.cdi
    );
    assert!(
        (f1 - want).norm() < 1e-9 * f0.norm(),
        "{f1:?} against {want:?}"
    );
    assert!((rolled.cdi / level.cdi - 1.0).abs() < 1e-9);
}

/// Dihedral and a canted winglet against another open lattice: aerosandbox 4.2.10's
/// VortexLatticeMethod (PyPI; run here on 2026-12-12: uniform spacing, 12 x 1 panels on
/// each surface, flat NACA 0012 sections, alpha 3 deg) on the AVL wing of
/// `avl_trapezoidal_wing` without its incidence, flat, bent to 10 deg of dihedral, and then
/// carrying a winglet from its tip (leading edge +(0.6, 0.3, 1.5), chord 1.8 to 0.9):
/// CL 0.243009, 0.237070, 0.259213; Cm -0.022475, -0.024772, -0.029102. Ours agree to
/// the six digits printed (checked within 5e-5). With the 2 deg incidence the two codes
/// part by 0.04% on the flat wing (ours is AVL's 0.24324, aerosandbox 0.243342) and by 0.6%
/// on the bent one: aerosandbox turns a section's geometry about its own axis where AVL and
/// we tilt the normal, so the incidence is left out of this comparison. Its induced drag is
/// a near-field sum, ours the Trefftz plane's, and is not compared.
#[test]
fn dihedral_and_winglet_against_aerosandbox() {
    let r = avl_wing::reference();
    let f = Flight {
        alpha_deg: 3.0,
        beta_deg: 0.0,
    };
    for (dihedral, winglet, cl, cm) in [
        (0.0f64, false, 0.243009, -0.022475),
        (10.0, false, 0.237070, -0.024772),
        (10.0, true, 0.259213, -0.029102),
    ] {
        let g = dihedral.to_radians();
        let tip = [0.4, 7.5 * g.cos(), 7.5 * g.sin()];
        let mut sections = avl_wing::sections();
        sections[1].leading_edge = tip;
        for s in &mut sections {
            s.incidence_deg = 0.0;
        }
        let mut surfaces = vec![surface(sections, 12, Spacing::Uniform, true)];
        if winglet {
            let top = [tip[0] + 0.6, tip[1] + 0.3, tip[2] + 1.5];
            let sec = |le: [f64; 3], chord: f64| Section {
                leading_edge: le,
                chord,
                incidence_deg: 0.0,
            };
            surfaces.push(surface(
                vec![sec(tip, 1.8), sec(top, 0.9)],
                12,
                Spacing::Uniform,
                true,
            ));
        }
        let s = solve(&Lattice::new(&surfaces).unwrap(), &r, &f).unwrap();
        eprintln!(
            "dihedral {dihedral}, winglet {winglet}: CL {:.6} Cm {:.6}",
            s.cl, s.cm
        );
        for (got, want, what) in [(s.cl, cl, "CL"), (s.cm, cm, "Cm")] {
            assert!(
                (got / want - 1.0).abs() < 5e-5,
                "{what} (dihedral {dihedral}, winglet {winglet}): {got} against aerosandbox's {want}"
            );
        }
    }
}
