//! The beam solver against closed-form beam theory (issue 5's verification set): cantilever
//! tip response under each load, the first five bending, torsion and extension frequencies
//! of a uniform cantilever, and the coupled bending-torsion frequencies of a cantilever whose
//! mass centre is off its elastic axis.

mod common;

use std::f64::consts::PI;

use common::beams::{distributed, model, uniform_member, Uniform};
use fem2beam::beam::modal::modes;
use fem2beam::beam::statics::solve;
use fem2beam_converters::beam_model::Constraint::Clamped;
use nalgebra::{DMatrix, Matrix3, Vector3};

/// EA, GJ, EI out of plane, EI in plane (N, m).
const K: [f64; 4] = [2.0e8, 3.0e4, 5.0e4, 8.0e5];

#[test]
fn a_skewed_cantilever_deflects_as_beam_theory_says() {
    // A 3 m cantilever along a skew direction, 30 elements, loaded at the tip in its local
    // frame. Closed forms: axial P L/EA; force along e3: P L^3/3EI2 and slope P L^2/2EI2;
    // along e2: P L^3/3EI3; torque T L/GJ; moment about e2: M L^2/2EI2 and M L/EI2.
    let dir = Vector3::new(1.0, 0.6, 0.2).normalize();
    let l = 3.0;
    let end: [f64; 3] = (dir * l).into();
    let m = uniform_member("skew", 1, [0.0; 3], end, 30, Uniform::stiffness(K));
    let e = m.nodes[0].frame;
    let frame = Matrix3::from_fn(|i, j| e[i][j]);
    let b = model(vec![m], vec![Clamped { node: 1 }]);
    let tip = 31;
    let local = |g: [f64; 6]| {
        let t = frame * Vector3::new(g[0], g[1], g[2]);
        let r = frame * Vector3::new(g[3], g[4], g[5]);
        [t[0], t[1], t[2], r[0], r[1], r[2]]
    };
    let load = |force: Vector3<f64>, moment: Vector3<f64>| {
        let (f, mm) = (frame.transpose() * force, frame.transpose() * moment);
        vec![(tip, [f[0], f[1], f[2], mm[0], mm[1], mm[2]])]
    };
    let check = |got: f64, want: f64, what: &str| {
        assert!(
            (got - want).abs() < 1e-9 * want.abs(),
            "{what}: {got} against {want}"
        );
    };
    let (p, z) = (1.0e3, Vector3::zeros());
    let u = local(
        solve(&b, &load(Vector3::x() * p, z))
            .unwrap()
            .at(tip)
            .unwrap(),
    );
    check(u[0], p * l / K[0], "axial");
    let u = local(
        solve(&b, &load(Vector3::z() * p, z))
            .unwrap()
            .at(tip)
            .unwrap(),
    );
    check(u[2], p * l.powi(3) / (3.0 * K[2]), "out of plane");
    check(-u[4], p * l * l / (2.0 * K[2]), "out-of-plane slope");
    let u = local(
        solve(&b, &load(Vector3::y() * p, z))
            .unwrap()
            .at(tip)
            .unwrap(),
    );
    check(u[1], p * l.powi(3) / (3.0 * K[3]), "in plane");
    check(u[5], p * l * l / (2.0 * K[3]), "in-plane slope");
    let u = local(
        solve(&b, &load(z, Vector3::x() * p))
            .unwrap()
            .at(tip)
            .unwrap(),
    );
    check(u[3], p * l / K[1], "twist");
    let u = local(
        solve(&b, &load(z, Vector3::y() * p))
            .unwrap()
            .at(tip)
            .unwrap(),
    );
    check(
        -u[2],
        p * l * l / (2.0 * K[2]),
        "out of plane under a moment",
    );
    check(u[4], p * l / K[2], "rotation under a moment");
    let u = local(
        solve(&b, &load(z, Vector3::z() * p))
            .unwrap()
            .at(tip)
            .unwrap(),
    );
    check(u[1], p * l * l / (2.0 * K[3]), "in plane under a moment");
    check(u[5], p * l / K[3], "in-plane rotation under a moment");
}

#[test]
fn a_timoshenko_cantilever_adds_its_shear_deflection() {
    // Timoshenko beam theory: a tip force P on a cantilever deflects P L^3/3EI + P L/GA and
    // turns the tip by P L^2/2EI (the shear strain adds no rotation); 12 elements, exact.
    let (l, p) = (1.5, 800.0);
    let (ga2, ga3) = (3.0e5, 2.0e5);
    let mut m = uniform_member(
        "beam",
        1,
        [0.0; 3],
        [l, 0.0, 0.0],
        12,
        Uniform::stiffness(K),
    );
    for e in &mut m.elements {
        e.shear = Some([ga2, ga3]);
    }
    let b = model(vec![m], vec![Clamped { node: 1 }]);
    let check = |got: f64, want: f64, what: &str| {
        assert!(
            (got - want).abs() < 1e-9 * want.abs(),
            "{what}: {got} against {want}"
        );
    };
    let u = solve(&b, &[(13, [0.0, 0.0, p, 0.0, 0.0, 0.0])])
        .unwrap()
        .at(13)
        .unwrap();
    check(
        u[2],
        p * l.powi(3) / (3.0 * K[2]) + p * l / ga3,
        "out of plane",
    );
    check(-u[4], p * l * l / (2.0 * K[2]), "out-of-plane slope");
    let u = solve(&b, &[(13, [0.0, p, 0.0, 0.0, 0.0, 0.0])])
        .unwrap()
        .at(13)
        .unwrap();
    check(u[1], p * l.powi(3) / (3.0 * K[3]) + p * l / ga2, "in plane");
}

/// An element may carry its measured flexibility instead of a section (beam-model format
/// 0.8, `flexibility_6x6`): the reduction writes it where no uniform section has the
/// flexibility the tip cases measure, a tapered element's (docs/method.md, "Shear below
/// resolution"). A cantilever whose bending compliance grows linearly from w0 at the root to
/// r w0 at the tip, 1/EI(s) = w0 (1 + (r - 1) s / l), as two elements each carrying its
/// segment's flexibility (the unit-load integrals, exact by Simpson's rule for these cubic
/// integrands), deflects as beam theory says: under a tip force P,
/// w(l) = P w0 l^3 (1/3 + (r - 1)/12), the tip slope P w0 l^2 (1/2 + (r - 1)/6), and at
/// mid-span P times the integral of (l/2 - s)(l - s) / EI over the inner half. Each element's
/// section fields hold its uniform mean, which the solver must not use: it would give the tip
/// 10.7% more (the outer element's mean compliance held over its inner half too).
#[test]
fn a_tapered_cantilever_carried_as_its_flexibility_deflects_as_beam_theory_says() {
    let (l, p, r) = (1.5, 800.0, 4.0);
    let w0 = 1.0 / K[2];
    let w = |s: f64| w0 * (1.0 + (r - 1.0) * s / l);
    let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| {
        (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b))
    };
    let mut m = uniform_member(
        "tapered",
        1,
        [0.0; 3],
        [l, 0.0, 0.0],
        2,
        Uniform::stiffness(K),
    );
    let h = l / 2.0;
    for (k, e) in m.elements.iter_mut().enumerate() {
        let a = k as f64 * h;
        // End b's motion over end a's rigid motion under loads at b, in the element's frame
        // (u1, u2, u3, phi1, phi2, phi3 against F1, F2, F3, M1, M2, M3): phi2 = -w'.
        let mut f = [[0.0; 6]; 6];
        f[0][0] = h / K[0];
        f[3][3] = h / K[1];
        f[1][1] = h.powi(3) / (3.0 * K[3]);
        f[1][5] = h * h / (2.0 * K[3]);
        f[5][1] = f[1][5];
        f[5][5] = h / K[3];
        f[2][2] = simpson(&|s| (a + h - s).powi(2) * w(s), a, a + h);
        f[2][4] = -simpson(&|s| (a + h - s) * w(s), a, a + h);
        f[4][2] = f[2][4];
        f[4][4] = simpson(&w, a, a + h);
        e.flexibility_6x6 = Some(f);
        e.stiffness[2][2] = h / f[4][4];
    }
    let b = model(vec![m], vec![Clamped { node: 1 }]);
    let check = |got: f64, want: f64, what: &str| {
        assert!(
            (got - want).abs() < 1e-9 * want.abs(),
            "{what}: {got} against {want}"
        );
    };
    let solved = solve(&b, &[(3, [0.0, 0.0, p, 0.0, 0.0, 0.0])]).unwrap();
    let tip = solved.at(3).unwrap();
    check(
        tip[2],
        p * w0 * l.powi(3) * (1.0 / 3.0 + (r - 1.0) / 12.0),
        "tip deflection",
    );
    check(
        -tip[4],
        p * w0 * l * l * (0.5 + (r - 1.0) / 6.0),
        "tip slope",
    );
    let mid = solved.at(2).unwrap();
    check(
        mid[2],
        p * simpson(&|s| (h - s) * (l - s) * w(s), 0.0, h),
        "mid-span deflection",
    );
    // The section fields alone (each element's uniform mean) are another beam.
    let mut sections = b.clone();
    for e in &mut sections.members[0].elements {
        e.flexibility_6x6 = None;
    }
    let mean = solve(&sections, &[(3, [0.0, 0.0, p, 0.0, 0.0, 0.0])])
        .unwrap()
        .at(3)
        .unwrap();
    assert!(
        (mean[2] / tip[2] - 1.107).abs() < 0.001,
        "{} against {}",
        mean[2],
        tip[2]
    );
}

/// beta_n L of a clamped-free Euler-Bernoulli beam: the roots of cos x cosh x = -1
/// (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1).
const BETA_L: [f64; 5] = [
    1.875_104_068_711_961,
    4.694_091_132_974_175,
    7.854_757_438_237_613,
    10.995_540_734_875_467,
    14.137_168_391_046_47,
];

#[test]
fn a_uniform_cantilever_has_the_classical_frequencies() {
    // 2 m, 2.5 kg/m, polar inertia 0.02 kg m; 200 elements. Closed forms:
    // bending f = (beta L)^2 / (2 pi L^2) sqrt(EI/m), torsion and extension
    // f = (2n - 1) / 4L sqrt(GJ/I_p), sqrt(EA/m). Goal: every one within 0.1%.
    let (l, mu, ip) = (2.0, 2.5, 0.02);
    let s = Uniform {
        k: K,
        mass: mu,
        polar: ip,
        cg: [0.0; 2],
    };
    let b = model(
        vec![uniform_member("beam", 1, [0.0; 3], [l, 0.0, 0.0], 200, s)],
        vec![Clamped { node: 1 }],
    );
    let mut want: Vec<(String, f64)> = Vec::new();
    for (n, bl) in BETA_L.iter().enumerate() {
        let f = |ei: f64| bl * bl / (2.0 * PI * l * l) * (ei / mu).sqrt();
        want.push((format!("bending out of plane {}", n + 1), f(K[2])));
        want.push((format!("bending in plane {}", n + 1), f(K[3])));
        let odd = (2 * n + 1) as f64 / (4.0 * l);
        want.push((format!("torsion {}", n + 1), odd * (K[1] / ip).sqrt()));
        want.push((format!("extension {}", n + 1), odd * (K[0] / mu).sqrt()));
    }
    let top = want.iter().map(|w| w.1).fold(0.0, f64::max);
    let (_, found) = modes(&b, 1.0, 80).unwrap();
    let got: Vec<f64> = found.iter().map(|m| m.frequency_hz).collect();
    assert!(got.last().unwrap() > &top, "not enough modes solved");
    for (name, f) in &want {
        let nearest = got
            .iter()
            .copied()
            .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs()))
            .unwrap();
        let err = nearest / f - 1.0;
        eprintln!(
            "{name}: {nearest:.6} Hz against {f:.6} Hz ({:+.4}%)",
            100.0 * err
        );
        assert!(err.abs() < 1e-3, "{name}: {nearest} against {f}");
    }
}

#[test]
fn a_free_free_beam_has_six_rigid_modes_and_the_classical_frequencies() {
    // The beam above with no constraint at all (a free-flying member). Closed forms for a
    // free-free uniform beam: bending beta L = 4.730041, 7.853205, 10.995608 (the roots of
    // cos(beta L) cosh(beta L) = 1); torsion and extension f = n / 2L sqrt(GJ/I_p),
    // sqrt(EA/m). Six rigid-body modes come first, at zero.
    let (l, mu, ip) = (2.0, 2.5, 0.02);
    let s = Uniform {
        k: K,
        mass: mu,
        polar: ip,
        cg: [0.0; 2],
    };
    let b = model(
        vec![uniform_member("beam", 1, [0.0; 3], [l, 0.0, 0.0], 200, s)],
        vec![],
    );
    let (_, found) = modes(&b, 1.0, 30).unwrap();
    let got: Vec<f64> = found.iter().map(|m| m.frequency_hz).collect();
    // Zero to round-off: the eigenvalue's floor is about 1e-14 of the highest (EA's
    // element mode here), which leaves the rigid modes under 1e-3 of the first elastic.
    for f in &got[..6] {
        assert!(f.abs() < 1e-3 * got[6], "rigid-body mode at {f} Hz");
    }
    let mut want = Vec::new();
    for (n, bl) in [4.730041f64, 7.853205, 10.995608].iter().enumerate() {
        let f = |ei: f64| bl * bl / (2.0 * PI * l * l) * (ei / mu).sqrt();
        want.push(f(K[2]));
        want.push(f(K[3]));
        let k = (n + 1) as f64 / (2.0 * l);
        want.push(k * (K[1] / ip).sqrt());
        want.push(k * (K[0] / mu).sqrt());
    }
    for f in want.iter().filter(|f| **f < got[29]) {
        let nearest = got[6..]
            .iter()
            .copied()
            .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs()))
            .unwrap();
        assert!((nearest / f - 1.0).abs() < 1e-3, "{nearest} against {f}");
    }
}

/// The exact frequencies of a uniform cantilever with its mass centre at c along e2 from the
/// elastic axis (bending out of plane w coupled with twist phi): per unit length
/// EI w'''' = w^2 m (w + c phi) and -GJ phi'' = w^2 (m c w + I_ea phi), with
/// I_ea = I_cg + m c^2: the classical coupled bending-torsion equations of a uniform beam
/// whose mass axis lies off its elastic axis (from the kinetic energy of the section,
/// (1/2) m (w' + c phi')^2 + (1/2) I_cg phi'^2 in time derivatives). The
/// state y = (w, w', w'', w''', phi, phi') obeys y' = A y; clamped at 0 and free at L, the
/// frequencies are the roots of the 3x3 determinant of exp(A L) between the free-end
/// conditions (w'', w''', phi') and the root's unknowns (w'', w''', phi').
fn coupled_determinant(omega: f64, l: f64, ei: f64, gj: f64, m: f64, c: f64, icg: f64) -> f64 {
    let w2 = omega * omega;
    let iea = icg + m * c * c;
    let mut a = DMatrix::zeros(6, 6);
    a[(0, 1)] = 1.0;
    a[(1, 2)] = 1.0;
    a[(2, 3)] = 1.0;
    a[(3, 0)] = w2 * m / ei;
    a[(3, 4)] = w2 * m * c / ei;
    a[(4, 5)] = 1.0;
    a[(5, 0)] = -w2 * m * c / gj;
    a[(5, 4)] = -w2 * iea / gj;
    let t = (a * l).exp();
    let rows = [2, 3, 5];
    let cols = [2, 3, 5];
    Matrix3::from_fn(|i, j| t[(rows[i], cols[j])]).determinant()
}

/// The frequencies of the beam's w-phi modes among its lowest `n`: those with no in-plane
/// or axial motion.
fn bending_torsion_modes(b: &fem2beam_converters::BeamModel, n: usize) -> Vec<f64> {
    let (_, found) = modes(b, 1.0, n).unwrap();
    found
        .iter()
        .filter(|m| {
            let (mut bend, mut other) = (0.0f64, 0.0f64);
            for n in m.shape.chunks(6) {
                bend = bend.max(n[2].abs());
                other = other.max(n[0].abs().max(n[1].abs()));
            }
            other < 1e-6 * bend
        })
        .map(|m| m.frequency_hz)
        .collect()
}

/// The roots of `f` in (lo, hi), by a scan and bisection.
fn roots(f: impl Fn(f64) -> f64, lo: f64, hi: f64, steps: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let h = (hi - lo) / steps as f64;
    let (mut x0, mut f0) = (lo, f(lo));
    for k in 1..=steps {
        let x1 = lo + h * k as f64;
        let f1 = f(x1);
        if f0 * f1 < 0.0 {
            let (mut a, mut b, mut fa) = (x0, x1, f0);
            for _ in 0..100 {
                let mid = 0.5 * (a + b);
                let fm = f(mid);
                if fa * fm <= 0.0 {
                    b = mid;
                } else {
                    (a, fa) = (mid, fm);
                }
            }
            out.push(0.5 * (a + b));
        }
        (x0, f0) = (x1, f1);
    }
    out
}

#[test]
fn bending_and_torsion_couple_through_the_cg_offset() {
    // A 2 m cantilever, 2 kg/m, CG 0.05 m ahead of the elastic axis, polar inertia about the
    // CG 0.01 kg m; GJ set so that the uncoupled first torsion lies between the first and
    // second bending frequencies, where coupling matters.
    let (l, mu, c, icg) = (2.0, 2.0, 0.05, 0.01);
    let (ei, gj) = (5.0e3, 4.0e2);
    let k = [1.0e9, gj, ei, 1.0e7];
    let s = Uniform {
        k,
        mass: mu,
        polar: icg,
        cg: [c, 0.0],
    };
    let b = model(
        vec![uniform_member("beam", 1, [0.0; 3], [l, 0.0, 0.0], 200, s)],
        vec![Clamped { node: 1 }],
    );
    let coupled = bending_torsion_modes(&b, 6);
    let exact: Vec<f64> = roots(
        |w| coupled_determinant(w, l, ei, gj, mu, c, icg),
        1.0,
        2.0 * PI * 1.2 * coupled[2],
        4000,
    )
    .iter()
    .map(|w| w / (2.0 * PI))
    .collect();
    assert!(exact.len() >= 3, "{exact:?}");
    for k in 0..3 {
        let err = coupled[k] / exact[k] - 1.0;
        eprintln!(
            "coupled mode {}: beam {:.6} Hz, exact {:.6} Hz ({:+.4}%)",
            k + 1,
            coupled[k],
            exact[k],
            100.0 * err
        );
        assert!(
            err.abs() < 1e-3,
            "mode {}: {} against {}",
            k + 1,
            coupled[k],
            exact[k]
        );
    }
    // The classical two-mode (Rayleigh-Ritz) estimate from the uncoupled first bending mode
    // phi and first torsion mode psi = sin(pi x / 2L):
    // det [[m Int phi^2 (wb^2 - w^2), -w^2 m c Int phi psi],
    //      [-w^2 m c Int phi psi, I_ea Int psi^2 (wt^2 - w^2)]] = 0.
    // It bounds the exact first two frequencies from above.
    let iea = icg + mu * c * c;
    let bl = BETA_L[0];
    let sigma = (bl.cosh() + bl.cos()) / (bl.sinh() + bl.sin());
    let phi = |x: f64| {
        let z = bl * x / l;
        z.cosh() - z.cos() - sigma * (z.sinh() - z.sin())
    };
    let psi = |x: f64| (PI * x / (2.0 * l)).sin();
    let n = 4000;
    let h = l / n as f64;
    let simpson = |f: &dyn Fn(f64) -> f64| {
        (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * f(i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0
    };
    let (pp, ss, ps) = (
        simpson(&|x| phi(x) * phi(x)),
        simpson(&|x| psi(x) * psi(x)),
        simpson(&|x| phi(x) * psi(x)),
    );
    let wb2 = (bl * bl / (l * l)).powi(2) * ei / mu;
    let wt2 = (PI / (2.0 * l)).powi(2) * gj / iea;
    // (a - w^2 a')(b - w^2 b') - w^4 s^2 = 0, a quadratic in w^2.
    let (m1, k1, m2, k2, s12) = (
        mu * pp,
        mu * pp * wb2,
        iea * ss,
        iea * ss * wt2,
        mu * c * ps,
    );
    let qa = m1 * m2 - s12 * s12;
    let qb = -(k1 * m2 + k2 * m1);
    let qc = k1 * k2;
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let two_mode =
        [(-qb - disc) / (2.0 * qa), (-qb + disc) / (2.0 * qa)].map(|w2| w2.sqrt() / (2.0 * PI));
    for k in 0..2 {
        eprintln!("two-mode estimate {}: {:.6} Hz", k + 1, two_mode[k]);
        assert!(
            two_mode[k] >= exact[k] * (1.0 - 1e-9),
            "Rayleigh-Ritz is an upper bound"
        );
        assert!(
            (coupled[k] / two_mode[k] - 1.0).abs() < 0.02,
            "mode {}: beam {} against the two-mode {}",
            k + 1,
            coupled[k],
            two_mode[k]
        );
    }
}

/// The coupled cantilever above on a coarse beam: 10 elements, its inertia lumped at the
/// nodes or distributed over the elements (four slices each, moved with the element's
/// interpolation: a consistent mass; docs/method.md, "Distributed inertia"). Against the
/// exact coupled roots, the distributed inertia converges from above and much faster than
/// the lumped, which falls below: measured, modes 1-3 lumped -0.44%, -0.25%, -1.19%;
/// distributed +0.01%, +0.10%, +0.21%. Held to 0.3% distributed (the lumped's first and
/// third are outside it, so the test tells the two apart).
#[test]
fn distributed_inertia_converges_on_a_coarse_coupled_cantilever() {
    let (l, mu, c, icg) = (2.0, 2.0, 0.05, 0.01);
    let (ei, gj) = (5.0e3, 4.0e2);
    let s = Uniform {
        k: [1.0e9, gj, ei, 1.0e7],
        mass: mu,
        polar: icg,
        cg: [c, 0.0],
    };
    let exact: Vec<f64> = roots(
        |w| coupled_determinant(w, l, ei, gj, mu, c, icg),
        1.0,
        2.0 * PI * 60.0,
        4000,
    )
    .iter()
    .map(|w| w / (2.0 * PI))
    .collect();
    assert!(exact.len() >= 3, "{exact:?}");
    let lumped = uniform_member("beam", 1, [0.0; 3], [l, 0.0, 0.0], 10, s);
    let spread = distributed(lumped.clone(), s, 4);
    let (lumped, spread) = (
        bending_torsion_modes(&model(vec![lumped], vec![Clamped { node: 1 }]), 8),
        bending_torsion_modes(&model(vec![spread], vec![Clamped { node: 1 }]), 8),
    );
    let mut lumped_worst = 0.0f64;
    for k in 0..3 {
        let (el, ed) = (lumped[k] / exact[k] - 1.0, spread[k] / exact[k] - 1.0);
        eprintln!(
            "coupled mode {}: exact {:.6} Hz, lumped {:+.4}%, distributed {:+.4}%",
            k + 1,
            exact[k],
            100.0 * el,
            100.0 * ed
        );
        assert!(ed.abs() < 3e-3, "mode {}: distributed {ed}", k + 1);
        lumped_worst = lumped_worst.max(el.abs());
    }
    assert!(
        lumped_worst > 3e-3,
        "the lumped beam is as close: {lumped_worst}"
    );
}
