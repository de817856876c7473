//! Aeroelastic trim against closed forms, in steady flight along a straight path with the
//! weight along the earth's vertical (the body pitched by theta = alpha + gamma): a rigid
//! wing in level flight and gliding, a wing twisting under its own lift (the torsional
//! closed form of Hodges and Pierce, eq. 4.52), and the swept_wing sample's balance of
//! lift, weight, thrust, drag and pitching moment.

mod common;
#[path = "common/goland.rs"]
mod goland;

use fem2beam::aero::aero_file::AeroFile;
use fem2beam::aeroelastic::modal_system::modal_system;
use fem2beam::aeroelastic::system::AeroelasticSystem;
use fem2beam::aeroelastic::trim::{trim, Flight, FlightPath, TrimSetup};
use fem2beam_converters::BeamModel;

/// The root of f on [a, b] by bisection (f(a), f(b) of opposite signs).
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    assert!(fa * f(b) < 0.0, "no sign change on [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

const CLA: f64 = 2.0 * std::f64::consts::PI;

fn flight(speed: f64) -> Flight {
    Flight {
        speed,
        density: 1.225,
        gravity: 9.81,
        wtmass: 1.0,
    }
}

/// Span 10 m, chord 1 m, 20 kg/m, rigid, the axis at the quarter chord (lift makes no
/// moment there), alpha0 -2 deg, cd0 0.012: lift L = q S cla (alpha - alpha0) normal to the
/// flight path, drag D = q S cd0 along it.
fn rigid_wing() -> (BeamModel, AeroFile) {
    let wing = goland::uniform_wing(20, 10.0, 20.0, 2.0, 0.0, 1e13, 1e13);
    let aero = AeroFile::parse(
        "[[surface]]\nmember = \"wing\"\nchord = 1.0\naxis = 0.25\nalpha0 = -2.0\ncd0 = 0.012\n",
        "rigid.toml",
    )
    .unwrap();
    (wing, aero)
}

#[test]
fn a_rigid_wing_in_level_flight_trims_at_the_closed_form_angle_and_thrust() {
    let (wing, aero) = rigid_wing();
    let v = 40.0;
    let setup = TrimSetup {
        thrust_node: Some(1),
        ..TrimSetup::default()
    };
    let t = trim(&wing, &aero, &flight(v), &setup).unwrap();
    // Level flight: the path horizontal, the body pitched nose up by alpha. Along the path
    // T cos alpha = D; normal to it L + T sin alpha = W; so L(alpha) + D tan alpha = W, and
    // in the body's forward axis T = D cos alpha + (W - L) sin alpha.
    let (q, s, w) = (0.5 * 1.225 * v * v, 10.0, wing.total_mass() * 9.81);
    let a0 = (-2.0f64).to_radians();
    let lift = |a: f64| q * s * CLA * (a - a0);
    let drag = q * s * 0.012;
    let alpha = bisect(|a| lift(a) + drag * a.tan() - w, -0.2, 0.3);
    let thrust = drag * alpha.cos() + (w - lift(alpha)) * alpha.sin();
    assert!((t.alpha - alpha).abs() < 1e-9, "{} vs {alpha}", t.alpha);
    assert!(
        (t.thrust / thrust - 1.0).abs() < 1e-8,
        "{} vs {thrust}",
        t.thrust
    );
    assert!(t.thrust > 0.0 && (t.thrust / drag - 1.0).abs() < 1e-3);
    // Lift plus the thrust's vertical part is the weight; the air loads are the closed
    // form's lift and drag.
    assert!(((t.lift + t.thrust * t.alpha.sin()) / w - 1.0).abs() < 1e-8);
    assert!((t.lift / lift(alpha) - 1.0).abs() < 1e-8);
    assert!((t.drag / drag - 1.0).abs() < 1e-8);
    assert_eq!((t.flight_path, t.pitch_attitude), (0.0, t.alpha));
    // The weight in the body axes, -W (sin theta, cos theta).
    assert!((t.weight_body[0] + w * alpha.sin()).abs() < 1e-8 * w);
    // The pitching moment is left to itself without a control: not enforced, reported.
    assert_eq!(t.enforced, [true, true, false, false, false]);
    // Geometric nonlinearity changes nothing on a rigid wing.
    let nl = trim(
        &wing,
        &aero,
        &flight(v),
        &TrimSetup {
            nonlinear: true,
            ..setup.clone()
        },
    )
    .unwrap();
    assert!(
        (nl.alpha - t.alpha).abs() < 1e-8,
        "{} vs {}",
        nl.alpha,
        t.alpha
    );
    assert!((nl.thrust / thrust - 1.0).abs() < 1e-7, "{}", nl.thrust);
    // A steady climb at 3 deg: along the path T cos alpha = D + W sin gamma, normal to it
    // L + T sin alpha = W cos gamma.
    let gamma = 3f64.to_radians();
    let climb = trim(
        &wing,
        &aero,
        &flight(v),
        &TrimSetup {
            flight_path: FlightPath::Fixed(gamma),
            ..setup
        },
    )
    .unwrap();
    let thrust_of = |a: f64| (drag + w * gamma.sin()) / a.cos();
    let alpha = bisect(
        |a| lift(a) + thrust_of(a) * a.sin() - w * gamma.cos(),
        -0.2,
        0.3,
    );
    assert!(
        (climb.alpha - alpha).abs() < 1e-9,
        "{} vs {alpha}",
        climb.alpha
    );
    assert!((climb.thrust / thrust_of(alpha) - 1.0).abs() < 1e-8);
    assert!((climb.pitch_attitude - climb.alpha - gamma).abs() < 1e-15);
}

#[test]
fn a_rigid_wing_glides_at_the_closed_form_angle() {
    // Thrust fixed at zero, the flight path free: along the path D = -W sin gamma, normal
    // to it L = W cos gamma, so tan gamma = -D / L and L = sqrt(W^2 - D^2).
    let (wing, aero) = rigid_wing();
    let v = 40.0;
    let (q, s, w) = (0.5 * 1.225 * v * v, 10.0, wing.total_mass() * 9.81);
    let drag = q * s * 0.012;
    let lift = (w * w - drag * drag).sqrt();
    let alpha = (-2.0f64).to_radians() + lift / (q * s * CLA);
    let gamma = (-drag / lift).atan();
    for setup in [
        TrimSetup {
            thrust_node: Some(1),
            thrust: Some(0.0),
            flight_path: FlightPath::Free,
            ..TrimSetup::default()
        },
        TrimSetup {
            flight_path: FlightPath::Free,
            ..TrimSetup::default()
        },
    ] {
        let t = trim(&wing, &aero, &flight(v), &setup).unwrap();
        assert!(
            (t.flight_path.tan() / (-t.drag / t.lift) - 1.0).abs() < 1e-8,
            "{} vs {}",
            t.flight_path.tan(),
            -t.drag / t.lift
        );
        assert!(
            (t.flight_path - gamma).abs() < 1e-9,
            "{} vs {gamma}",
            t.flight_path
        );
        assert!((t.alpha - alpha).abs() < 1e-9, "{} vs {alpha}", t.alpha);
        assert_eq!(t.thrust, 0.0);
        assert!(
            t.residual[..2].iter().all(|r| r.abs() < 1e-10),
            "{:?}",
            t.residual
        );
    }
    // A free flight path and a free thrust answer the same balance: refused.
    let both = TrimSetup {
        thrust_node: Some(1),
        flight_path: FlightPath::Free,
        ..TrimSetup::default()
    };
    let e = trim(&wing, &aero, &flight(v), &both).unwrap_err();
    assert!(e.contains("same forward balance"), "{e}");
}

/// Span 6 m, chord 1 m, 30 kg/m, GJ 2e5 N m^2, the axis 10% of chord behind the
/// aerodynamic centre, CG on the axis; bending stiff.
fn twisting_wing(elements: usize) -> (BeamModel, AeroFile) {
    let wing = goland::uniform_wing(elements, 6.0, 30.0, 3.0, 0.0, 1e12, 2e5);
    let aero = AeroFile::parse(
        "[[surface]]\nmember = \"wing\"\nchord = 1.0\naxis = 0.35\n",
        "twist.toml",
    )
    .unwrap();
    (wing, aero)
}

#[test]
fn a_flexible_wing_trims_where_the_torsional_closed_form_says() {
    // Hodges and Pierce, eq. 4.52: a uniform wing twisting under strip lift, with
    // lambda^2 = q c cla e / GJ, twists by theta(y) = (alpha - alpha0)(tan(lambda L)
    // sin(lambda y) + cos(lambda y) - 1); its lift is q c cla (alpha - alpha0) tan(lambda L)
    // / lambda, more than the rigid wing's q c cla L (alpha - alpha0).
    let (span, c, gj, e) = (6.0, 1.0, 2e5, 0.1);
    let v = 100.0;
    let q = 0.5 * 1.225 * v * v;
    let lambda = (q * c * CLA * e / gj).sqrt();
    assert!(
        lambda * span > 0.6 && lambda * span < 1.2,
        "a strongly twisting case: {}",
        lambda * span
    );
    let gain = (lambda * span).tan() / (lambda * span);
    let mut errors = Vec::new();
    for n in [20, 40, 80] {
        let (wing, aero) = twisting_wing(n);
        let w = wing.total_mass() * 9.81;
        let t = trim(&wing, &aero, &flight(v), &TrimSetup::default()).unwrap();
        // Level flight, no drag, no thrust: the lift, normal to the horizontal path, is the
        // weight.
        let alpha = w / (q * c * CLA * span * gain);
        errors.push((t.alpha / alpha - 1.0).abs());
        // The tip twist the closed form gives.
        let tip = t
            .displacements
            .iter()
            .find(|d| d.0 == n as u32 + 1)
            .unwrap()
            .1[3];
        let theta =
            alpha * ((lambda * span).tan() * (lambda * span).sin() + (lambda * span).cos() - 1.0);
        errors.push((tip / theta - 1.0).abs());
    }
    // Strip loads lumped at nodes converge at second order.
    // Measured: 6e-6 in alpha and 2e-5 in tip twist at 80 elements.
    assert!(errors[4] < 2e-5 && errors[5] < 5e-5, "{errors:?}");
    assert!(errors[4] < errors[0] / 3.0, "{errors:?}");
}

#[test]
fn the_flexible_wing_diverges_at_the_closed_form_speed() {
    // Divergence where lambda L = pi / 2: q_D = (pi / 2L)^2 GJ / (c cla e).
    let (span, c, gj, e) = (6.0, 1.0, 2e5, 0.1);
    let qd = (std::f64::consts::PI / (2.0 * span)).powi(2) * gj / (c * CLA * e);
    let ud = (2.0 * qd / 1.225).sqrt();
    let (wing, aero) = twisting_wing(80);
    let ms = modal_system(&wing, &aero, 20, 1.0, false).unwrap();
    let sys = AeroelasticSystem::new(ms.structure, &ms.strips, 1.225).unwrap();
    let got = sys.divergence_speed().unwrap();
    assert!((got / ud - 1.0).abs() < 2e-3, "{got} vs {ud}");
    // And trim refuses to converge above it.
    assert!(trim(&wing, &aero, &flight(1.05 * ud), &TrimSetup::default()).is_err());
}

#[test]
fn the_swept_wing_sample_trims_lift_weight_thrust_and_pitching_moment_to_1e8() {
    let dir = tempfile::tempdir().unwrap();
    let recipe = common::sample("swept_wing/fem2beam.toml");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(["reduce", recipe.to_str().unwrap(), "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stdout)
    );
    let model =
        BeamModel::from_json(&std::fs::read_to_string(dir.path().join("beam_30-6.json")).unwrap())
            .unwrap();
    let aero = AeroFile::read(&common::sample("swept_wing/aero.toml")).unwrap();
    // N, mm, t, s: 40 m/s, sea-level air, g.
    let fl = Flight {
        speed: 4e4,
        density: 1.225e-12,
        gravity: 9810.0,
        wtmass: 1.0,
    };
    let setup = TrimSetup {
        controls: vec!["aileron".into()],
        thrust_node: Some(1),
        ..TrimSetup::default()
    };
    let t = trim(&model, &aero, &fl, &setup).unwrap();
    assert_eq!(t.enforced, [true, true, true, false, false]);
    // The weight from the model's masses, the air loads from the strips' forces. Basic x is
    // aft and z up (the aero file's body), so forward is -x. Level flight: the weight along
    // the earth's vertical, z cos alpha - x sin alpha in the body axes; the air loads' up
    // part balances the weight's, W cos alpha; lift (normal to the path) and drag (along
    // it) give the thrust T = D cos alpha + (W - L) sin alpha.
    let w = model.total_mass() * 9810.0;
    let (sa, ca) = t.alpha.sin_cos();
    let up: f64 = t.strips.iter().map(|s| s.force[2]).sum();
    let aft: f64 = t.strips.iter().map(|s| s.force[0]).sum();
    assert!(
        (up / (w * ca) - 1.0).abs() < 1e-8,
        "up {up} vs weight's {}",
        w * ca
    );
    let (lift, drag) = (up * ca - aft * sa, up * sa + aft * ca);
    assert!((lift / t.lift - 1.0).abs() < 1e-12 && (drag / t.drag - 1.0).abs() < 1e-12);
    let thrust = drag * ca + (w - lift) * sa;
    assert!(
        (t.thrust / thrust - 1.0).abs() < 1e-8,
        "{} vs {thrust}",
        t.thrust
    );
    // Issue 23: the thrust pulls forward and is the drag, within 5% (T cos alpha = D:
    // measured 14.748 N against 14.747 N at alpha 0.71 deg).
    assert!(
        t.thrust > 0.0 && (t.thrust / drag - 1.0).abs() < 0.05,
        "{} vs {drag}",
        t.thrust
    );
    // The pitching moment about the root (basic y is the pitch axis for x aft, z up):
    // strips' forces and moments, weights at their CGs, the thrust on the root node.
    let mut pitch = 0.0;
    let node = |id: u32| {
        model
            .members
            .iter()
            .flat_map(|m| &m.nodes)
            .find(|n| n.id == id)
            .unwrap()
    };
    let root = node(1).position;
    let disp = |id: u32| t.displacements.iter().find(|d| d.0 == id).unwrap().1;
    for s in &t.strips {
        let n = node(s.node);
        let r = [n.position[0] - root[0], n.position[2] - root[2]];
        // M_y = z F_x - x F_z; the strip moment acts about the node's deformed e1.
        pitch += r[1] * s.force[0] - r[0] * s.force[2];
        let e1 = n.frame[0];
        let th = disp(s.node);
        let e1y = e1[1] + th[5] * e1[0] - th[3] * e1[2];
        pitch += s.moment * s.width * e1y;
    }
    for m in &model.members {
        for i in &m.inertia {
            let n = node(i.node);
            let f = n.frame;
            let cg: Vec<f64> = (0..3)
                .map(|k| n.position[k] + (0..3).map(|j| f[j][k] * i.cg_offset[j]).sum::<f64>())
                .collect();
            // The weight -m g (cos alpha e_z - sin alpha e_x): M_y = z F_x - x F_z.
            let (fx, fz) = (i.mass * 9810.0 * sa, -i.mass * 9810.0 * ca);
            pitch += (cg[2] - root[2]) * fx - (cg[0] - root[0]) * fz;
        }
    }
    // Small rotations taken linearly here limit this check, not the trim.
    let chord = 750.0;
    assert!(pitch.abs() / (w * chord) < 1e-4, "pitch {pitch}");
    // (A half wing's rolling and yawing moments go to the other half: not trimmed here.)
    assert!(
        t.residual[..3].iter().all(|r| r.abs() < 1e-8),
        "{:?}",
        t.residual
    );
    assert!(t.alpha > 0.0 && t.alpha < 0.2, "alpha {}", t.alpha);
    // With the co-rotational structure (the wing bends less than 1% of its span here) the
    // trim moves by under 0.1%, balanced to 1e-8 as well.
    let nl = trim(
        &model,
        &aero,
        &fl,
        &TrimSetup {
            nonlinear: true,
            ..setup
        },
    )
    .unwrap();
    assert!(nl.thrust > 0.0 && (nl.thrust / nl.drag - 1.0).abs() < 0.05);
    assert!(
        nl.residual[..3].iter().all(|r| r.abs() < 1e-8),
        "{:?}",
        nl.residual
    );
    assert!(
        (nl.alpha / t.alpha - 1.0).abs() < 1e-3,
        "{} vs {}",
        nl.alpha,
        t.alpha
    );
    assert!(
        (nl.delta / t.delta - 1.0).abs() < 1e-3,
        "{} vs {}",
        nl.delta,
        t.delta
    );
}

#[test]
fn a_heavy_wingtip_is_held_level_by_differential_ailerons() {
    // A rigid whole wing (10 m each side, chord 1 m, axis at the quarter chord), clamped at
    // the root, with 5 kg more at its right tip; ailerons from 6 to 10 m on both sides,
    // linked as a pair (right down, left up). The lift trims the weight; the rolling moment
    // of the ailerons' lift, q c cl_delta delta cos(alpha) sum(x w) on each side (the
    // strips' own sum: nodes at 6..10 m, 0.5 m apart, the tip's half as wide), balances
    // the tip mass's 5 g 10 m cos(alpha).
    let half = goland::uniform_wing(20, 10.0, 20.0, 2.0, 0.0, 1e13, 1e13);
    let mut wing = goland::full_span(half, 0.0, 0.0);
    wing.constraints = vec![fem2beam_converters::beam_model::Constraint::Clamped { node: 1 }];
    let tip = wing.members[0]
        .inertia
        .iter_mut()
        .find(|i| i.node == 21)
        .unwrap();
    tip.mass += 5.0;
    let surface = |m: &str| {
        format!("[[surface]]\nmember = \"{m}\"\nchord = 1.0\naxis = 0.25\nalpha0 = -2.0\n")
    };
    let control = |n: &str, m: &str| {
        format!("[[control]]\nname = \"{n}\"\nmember = \"{m}\"\nfrom = 6.0\nto = 10.0\ncl_delta = 3.5\ncm_delta = 0.0\n")
    };
    let text = format!(
        "{}{}{}{}",
        surface("right"),
        surface("left"),
        control("aileron_r", "right"),
        control("aileron_l", "left")
    );
    let aero = AeroFile::parse(&text, "roll.toml").unwrap();
    let setup = TrimSetup {
        roll_controls: vec!["aileron_r".into(), "-aileron_l".into()],
        ..TrimSetup::default()
    };
    let v = 30.0;
    let t = trim(&wing, &aero, &flight(v), &setup).unwrap();
    assert_eq!(t.enforced, [true, false, false, true, false]);
    let q = 0.5 * 1.225 * v * v;
    let w = wing.total_mass() * 9.81;
    let a0 = (-2.0f64).to_radians();
    // Level flight without drag or thrust: the lift, normal to the horizontal path, is the
    // weight.
    let alpha = a0 + w / (q * 20.0 * CLA);
    let sum_xw: f64 = (12..=20)
        .map(|i| 0.5 * i as f64 * if i == 20 { 0.25 } else { 0.5 })
        .sum();
    // About the body's forward axis the ailerons' lift and the tip mass's weight both act
    // through cos alpha (the lift normal to the path, the weight along the vertical).
    let delta = 5.0 * 9.81 * 10.0 / (2.0 * q * 3.5 * sum_xw);
    assert!((t.alpha - alpha).abs() < 1e-9, "{} vs {alpha}", t.alpha);
    assert!(
        (t.roll_delta / delta - 1.0).abs() < 1e-7,
        "{} vs {delta}",
        t.roll_delta
    );
    assert!(t.residual[3].abs() < 1e-10);
}
