//! Unsteady strip aerodynamics and flutter against published results: Theodorsen's
//! function, a textbook typical section, and the Goland wing.

#[path = "common/goland.rs"]
mod goland;

use fem2beam::aero::aero_file::AeroFile;
use fem2beam::aero::section::Section;
use fem2beam::aeroelastic::flutter::sweep;
use fem2beam::aeroelastic::modal_system::modal_system;
use fem2beam::aeroelastic::peters::FiniteState;
use fem2beam::aeroelastic::system::{AeroelasticSystem, Strip, Structure, Wake};
use fem2beam::aeroelastic::theodorsen::theodorsen;
use goland::{goland, goland_aero};
use nalgebra::{DMatrix, Matrix2, Matrix2xX};

#[test]
fn theodorsen_function_matches_the_published_table() {
    // Theodorsen's F and G (NACA Report 496, 1935) to the four figures they are tabulated
    // to; scipy.special.hankel2, an independent implementation, gives the same digits.
    let table = [
        (0.05, 0.9090, -0.1306),
        (0.1, 0.8319, -0.1723),
        (0.2, 0.7276, -0.1886),
        (0.5, 0.5979, -0.1507),
        (1.0, 0.5394, -0.1003),
    ];
    for (k, f, g) in table {
        let c = theodorsen(k);
        assert!(
            (c.re - f).abs() < 6e-5 && (c.im - g).abs() < 6e-5,
            "k = {k}: {c}"
        );
    }
    assert_eq!(theodorsen(0.0).re, 1.0);
    // C tends to 1/2 at high frequency (the asymptotic expansion of the Hankel functions).
    assert!((theodorsen(1e3).re - 0.5).abs() < 1e-3);
}

#[test]
fn peters_inflow_tends_to_theodorsen() {
    // Peters, Karunamoorthy and Cao 1995: the states approximate the wake's lag.
    // Steady flow gives C = 1 for every N; the apparent-mass limit C = 1/2 is reached as N
    // grows (b^T A^-1 c tends to 1: exactly at N = 2, within 0.2% at N = 6).
    for (n, tol) in [(1, 0.11), (2, 1e-9), (4, 0.02), (6, 2e-3), (8, 2e-4)] {
        let fs = FiniteState::new(n);
        assert!((fs.lift_deficiency(0.0).re - 1.0).abs() < 1e-12);
        let high = fs.lift_deficiency(1e6);
        assert!(
            (high.re - 0.5).abs() < tol && high.im.abs() < 1e-3,
            "N = {n}: {high}"
        );
    }
    // Over the reduced frequencies of flutter, more states approach C(k).
    let worst = |n: usize| {
        let fs = FiniteState::new(n);
        (1..=200)
            .map(|i| {
                let k = 0.01 * i as f64;
                (fs.lift_deficiency(k) - theodorsen(k)).norm()
            })
            .fold(0.0, f64::max)
    };
    let (w2, w6, w8) = (worst(2), worst(6), worst(8));
    assert!(w6 < w2 && w8 < w6, "{w2} {w6} {w8}");
    assert!(w8 < 0.01, "N = 8 within 0.01 of C(k) for k <= 2: {w8}");
}

/// The typical section of Hodges and Pierce (Introduction to Structural Dynamics and
/// Aeroelasticity, 2nd ed., problems 5.5 and 5.7): a = -1/5, e = -1/10, mu = 20,
/// r^2 = 6/25, sigma = 2/5; b = 1, omega_theta = 1, rho = 1, so speeds are U / (b omega_theta).
fn typical_section() -> AeroelasticSystem {
    let (a, e, mu, r2, sigma) = (-0.2, -0.1, 20.0, 0.24, 0.4);
    let (b, rho) = (1.0, 1.0);
    let m = mu * std::f64::consts::PI * rho * b * b;
    let x_theta = e - a;
    let i_theta = m * r2 * b * b;
    // Plunge up, pitch nose up: the CG, x_theta b aft of the axis, drops as the nose rises.
    let mass = Matrix2::new(m, -m * x_theta * b, -m * x_theta * b, i_theta);
    let stiffness = Matrix2::new(m * sigma * sigma, 0.0, 0.0, i_theta);
    let structure = Structure {
        mass: DMatrix::from_column_slice(2, 2, mass.as_slice()),
        damping: DMatrix::zeros(2, 2),
        stiffness: DMatrix::from_column_slice(2, 2, stiffness.as_slice()),
    };
    let strip = Strip {
        section: Section {
            semichord: b,
            a,
            lift_slope: 2.0 * std::f64::consts::PI,
        },
        width: 1.0,
        motion: Matrix2xX::from_column_slice(&[1.0, 0.0, 0.0, 1.0]),
        speed_ratio: 1.0,
    };
    AeroelasticSystem::new(structure, &[strip], rho).unwrap()
}

#[test]
fn typical_section_flutters_at_the_textbook_speed() {
    // The p method with Peters' six-state inflow of Hodges and Pierce's problem 5.7, as
    // AeroBeams.jl stores its reference curves (test/referenceData/
    // typicalSectionFlutterAndDivergence, b = 0.5 m, omega_theta = 50 rad/s): the pitch
    // mode's damping crosses zero between 53.75 and 55 m/s, at U / (b omega_theta) = 2.165
    // by linear interpolation, omega / omega_theta = 0.654.
    let sys = typical_section();
    let speeds: Vec<f64> = (1..=300).map(|i| 0.01 * i as f64).collect();
    for wake in [Wake::Peters(6), Wake::Theodorsen] {
        let s = sweep(&sys, &speeds, 2, wake).unwrap();
        let f = s.flutter.expect("the section flutters below U = 3");
        let omega = 2.0 * std::f64::consts::PI * f.frequency_hz;
        assert!(
            (f.speed / 2.165 - 1.0).abs() < 0.01,
            "{wake:?}: flutter at {}",
            f.speed
        );
        assert!(
            (omega / 0.654 - 1.0).abs() < 0.01,
            "{wake:?}: frequency {omega}"
        );
    }
    // Quasi-steady aerodynamics is conservative here (Hodges and Pierce discuss it as
    // such): it must flutter lower.
    let q = sweep(&sys, &speeds, 2, Wake::QuasiSteady).unwrap();
    assert!(q.flutter.unwrap().speed < 2.165);
}

#[test]
fn typical_section_diverges_where_the_pitch_spring_balances_the_lift_moment() {
    // Closed form: k_theta = q (2b) cla (b (a + 1/2)) at divergence, so
    // U_D^2 = k_theta / (rho b^2 cla (a + 1/2)), the moment balance of the section itself.
    let sys = typical_section();
    let k_theta = 20.0 * std::f64::consts::PI * 0.24;
    let ud = (k_theta / (2.0 * std::f64::consts::PI * 0.3)).sqrt();
    let got = sys.divergence_speed().expect("the section diverges");
    assert!((got / ud - 1.0).abs() < 1e-9, "{got} vs {ud}");
}

#[test]
fn goland_wing_frequencies_and_flutter_match_the_published_values() {
    let model = goland(40);
    let ms = modal_system(&model, &goland_aero(), 8, 1.0, false).unwrap();
    let freqs: Vec<f64> = ms.modes.iter().map(|m| m.frequency_hz).collect();
    // Coupled bending-torsion frequencies of the Goland wing: 7.66 Hz and 15.24 Hz
    // (issue 7's statement of the case).
    let out_of_plane: Vec<f64> = freqs.iter().copied().filter(|f| *f < 40.0).collect();
    assert!((out_of_plane[0] / 7.66 - 1.0).abs() < 5e-3, "{freqs:?}");
    assert!((out_of_plane[1] / 15.24 - 1.0).abs() < 5e-3, "{freqs:?}");
    // Goland's flutter speed and frequency with exact strip theory, 137 m/s and 70.7 rad/s
    // (450 ft/s; Bisplinghoff, Ashley and Halfman's solution of the case), are for sea-level
    // air, 0.002378 slug/ft^3 = 1.225 kg/m^3, the density a public strip-theory solution of
    // the case built on Bisplinghoff, Ashley and Halfman uses. (At the 1.02 kg/m^3
    // strip theory gives about 146 m/s.)
    // The first mode is mostly bending, the second mostly torsion.
    assert!(ms.modes[0].bending > 0.5 && ms.modes[1].torsion > 0.5);
    let sys = AeroelasticSystem::new(ms.structure, &ms.strips, 1.225).unwrap();
    let speeds: Vec<f64> = (0..=100).map(|i| 100.0 + 0.6 * i as f64).collect();
    for wake in [Wake::Peters(6), Wake::Theodorsen] {
        let s = sweep(&sys, &speeds, 6, wake).unwrap();
        let f = s.flutter.expect("the Goland wing flutters below 160 m/s");
        let omega = 2.0 * std::f64::consts::PI * f.frequency_hz;
        // The torsion mode (the second) is the one that goes unstable.
        assert_eq!(f.mode, 2);
        assert!(
            (f.speed / 137.0 - 1.0).abs() < 0.03,
            "{wake:?}: {}",
            f.speed
        );
        assert!((omega / 70.7 - 1.0).abs() < 0.03, "{wake:?}: {omega}");
    }
}

/// Free flight lets go of the ground only: the Goland wing with a second Goland wing tied on
/// at its tip (a relative constraint, as a winglet is) has six rigid-body modes, not twelve,
/// and the two are one free-free beam of twice the length. Its first bending mode stands to
/// the 20-ft cantilever's 7.66 Hz as (4.730 / 1.875)^2 / 2^2 (the first roots of the
/// free-free and the clamped-free uniform beam, frequency as 1 / length^2): 12.19 Hz, within
/// 2% (the Goland section's bending-torsion coupling).
#[test]
fn free_flight_keeps_the_ties_between_members() {
    use fem2beam_converters::beam_model::Constraint;
    let mut model = goland(20);
    let mut outer = model.members[0].clone();
    let tip = model.members[0].nodes.last().unwrap().clone();
    outer.name = "outer".into();
    let id = |i: u32| i + 100;
    for n in &mut outer.nodes {
        n.id = id(n.id);
        n.position[0] += tip.position[0];
        n.station += tip.station;
    }
    for e in &mut outer.elements {
        e.nodes = [id(e.nodes[0]), id(e.nodes[1])];
    }
    for i in &mut outer.inertia {
        i.node = id(i.node);
    }
    let outer_root = outer.nodes[0].id;
    model.members.push(outer);
    model.constraints.push(Constraint::ClampedRelative {
        node: outer_root,
        to: tip.id,
    });
    let aero = goland_aero();
    let ms = modal_system(&model, &aero, 8, 1.0, true).unwrap();
    let rigid = ms.modes.iter().filter(|m| m.frequency_hz < 1e-3).count();
    assert_eq!(rigid, 6, "{:?}", ms.modes);
    let first = ms.modes[6].frequency_hz;
    let want = (4.730f64 / 1.875).powi(2) * 7.66 / 4.0;
    assert!(
        (first / want - 1.0).abs() < 0.02,
        "{first} Hz against {want}"
    );
}

#[test]
fn a_free_flying_wing_on_a_heavy_body_flutters_like_the_cantilever() {
    // As the centre body's mass and inertia grow, the free-free wing's elastic modes and
    // flutter tend to the cantilever's (the body becomes the clamp): a limit of the
    // free-flight formulation, rigid-body modes and mirrored left wing included.
    let model = goland::goland_full_span(20, 1e6, 1e8);
    let aero = AeroFile::parse(
        "[[surface]]\nmember = \"right\"\nchord = 1.8288\naxis = 0.33\n\n[[surface]]\nmember = \"left\"\nchord = 1.8288\naxis = 0.33\n",
        "full.toml",
    )
    .unwrap();
    let ms = modal_system(&model, &aero, 14, 1.0, true).unwrap();
    // Six rigid-body modes, then the elastic ones in symmetric and antisymmetric pairs.
    for m in &ms.modes[..6] {
        assert!(m.frequency_hz < 1e-3, "{:?}", m);
    }
    let bending: Vec<_> = ms.modes[6..].iter().filter(|m| m.bending > 0.5).collect();
    assert!(
        (bending[0].frequency_hz / 7.66 - 1.0).abs() < 5e-3,
        "{bending:?}"
    );
    let kinds: Vec<&str> = bending[..2].iter().map(|m| m.symmetry).collect();
    assert!(
        kinds.contains(&"symmetric") && kinds.contains(&"antisymmetric"),
        "{kinds:?}"
    );
    let sys = AeroelasticSystem::new(ms.structure, &ms.strips, 1.225).unwrap();
    let speeds: Vec<f64> = (0..=60).map(|i| 120.0 + 0.5 * i as f64).collect();
    let free = sweep(&sys, &speeds, 14, Wake::Peters(6)).unwrap();
    let f = free.flutter.expect("the free wing flutters");
    let cant = {
        let ms = modal_system(&goland(20), &goland_aero(), 8, 1.0, false).unwrap();
        let sys = AeroelasticSystem::new(ms.structure, &ms.strips, 1.225).unwrap();
        sweep(&sys, &speeds, 6, Wake::Peters(6))
            .unwrap()
            .flutter
            .unwrap()
    };
    assert!(
        (f.speed / cant.speed - 1.0).abs() < 5e-3,
        "{} vs {}",
        f.speed,
        cant.speed
    );
    assert!((f.frequency_hz / cant.frequency_hz - 1.0).abs() < 5e-3);
    // Rigid-body roots the air does not touch read as zero, not as slow oscillations: a
    // crossing is a real root's (frequency 0) or an elastic mode's.
    assert!(
        free.crossings
            .iter()
            .all(|c| c.frequency_hz == 0.0 || c.frequency_hz > 1.0),
        "{:?}",
        free.crossings
    );
    // The CG (33% to 43% of chord) behind the aerodynamic centre (25%): a tailless wing so
    // balanced is statically unstable in pitch, a real root with Re > 0 at every speed.
    // (Among all the roots: the branches follow one root each, and the pitch mode's pair
    // of real roots splits into a stable and an unstable one.)
    let x = sys.state_matrix(130.0, Some(&FiniteState::new(6))).unwrap();
    let roots = fem2beam::aeroelastic::system::eigenvalues(&x).unwrap();
    let pitch_up = roots.iter().any(|p| p.im.abs() < 1e-9 && p.re > 1e-3);
    assert!(pitch_up);
}

#[test]
fn flutter_about_the_trim_reduces_to_the_undeformed_one_without_load() {
    use fem2beam::aeroelastic::about_trim::AboutTrim;
    use fem2beam::aeroelastic::flutter::sweep_with;
    use fem2beam::aeroelastic::trim::{Flight, TrimSetup};
    let model = goland(20);
    let aero = goland_aero();
    let speeds: Vec<f64> = (0..=20).map(|i| 130.0 + 0.5 * i as f64).collect();
    let plain = {
        let ms = modal_system(&model, &aero, 8, 1.0, false).unwrap();
        let sys = AeroelasticSystem::new(ms.structure, &ms.strips, 1.225).unwrap();
        sweep(&sys, &speeds, 6, Wake::Peters(6))
            .unwrap()
            .flutter
            .unwrap()
    };
    let about = |alpha_deg: f64| AboutTrim {
        model: &model,
        aero: &aero,
        flight: Flight {
            speed: 0.0,
            density: 1.225,
            gravity: 0.0,
            wtmass: 1.0,
        },
        setup: TrimSetup {
            alpha: Some(alpha_deg.to_radians()),
            ..TrimSetup::default()
        },
        modes: 8,
        free: false,
    };
    // No weight, no incidence: the trimmed state is the undeformed one, and the modes about
    // it (co-rotational tangent, inertia turned by nothing) are the linear ones.
    let still = about(0.0);
    let f = sweep_with(&speeds, 6, Wake::Peters(6), |u| still.system(u), &|| {})
        .unwrap()
        .flutter
        .unwrap();
    assert!(
        (f.speed / plain.speed - 1.0).abs() < 1e-6,
        "{} vs {}",
        f.speed,
        plain.speed
    );
    // At 2 deg the wing bends up about 3% of its span at these speeds and twists: the
    // flutter speed moves, but little for so stiff a wing.
    let bent = about(2.0);
    let (_, t, _) = bent.at(137.0).unwrap();
    let tip = t.displacements.iter().find(|d| d.0 == 21).unwrap().1[2];
    assert!(tip > 0.05 && tip < 0.5, "tip {tip} m");
    let g = sweep_with(&speeds, 6, Wake::Peters(6), |u| bent.system(u), &|| {})
        .unwrap()
        .flutter
        .unwrap();
    let change = g.speed / plain.speed - 1.0;
    assert!(change.abs() > 1e-5 && change.abs() < 0.05, "{change}");
}

#[test]
fn a_swept_strip_sees_the_normal_speed_only() {
    // Turning the free stream 30 deg off the Goland wing's chord (the wing swept against it)
    // leaves the strips U cos 30 normal to their span (sweep independence): every speed of
    // the unswept wing's flutter and divergence grows by 1 / cos 30.
    let model = goland(20);
    // 130 to 150 m/s, all times `scale`.
    let speeds = |scale: f64| {
        (0..=40)
            .map(|i| scale * (130.0 + 0.5 * i as f64))
            .collect::<Vec<f64>>()
    };
    let run = |forward: &str, scale: f64| {
        let aero = AeroFile::parse(
            &format!(
                "{}\n[body]\nforward = {forward}\nup = [0.0, 0.0, 1.0]\n",
                goland::GOLAND_AERO
            ),
            "swept.toml",
        )
        .unwrap();
        let ms = modal_system(&model, &aero, 8, 1.0, false).unwrap();
        let sys = AeroelasticSystem::new(ms.structure, &ms.strips, 1.225).unwrap();
        let s = sweep(&sys, &speeds(scale), 6, Wake::Peters(6)).unwrap();
        (s.flutter.unwrap().speed, s.divergence.unwrap())
    };
    let c = (30f64).to_radians().cos();
    let (f0, d0) = run("[0.0, 1.0, 0.0]", 1.0);
    let (f1, d1) = run(
        &format!("[{}, {c}, 0.0]", -(30f64).to_radians().sin()),
        1.0 / c,
    );
    // The sweeps' speeds are the same multiples of U / cos 30, so the interpolated crossing is.
    assert!((f1 * c / f0 - 1.0).abs() < 1e-9, "{f1} vs {f0} / cos 30");
    assert!((d1 * c / d0 - 1.0).abs() < 1e-9, "{d1} vs {d0} / cos 30");
}
