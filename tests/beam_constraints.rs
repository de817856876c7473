//! The beam solver's constraints (the dissertation's Section 3.1, Figures 3.1-3.7) against
//! closed-form solutions of the statically indeterminate beams. A 1 m beam, 150 N loads, as
//! in the figures. Cubic Hermite elements are exact for point loads at nodes, so the
//! solver must agree with the closed forms to round-off (tolerance 1e-9 relative).

mod common;

use common::beams::{model, uniform_member, Uniform};
use fem2beam::beam::modal::modes;
use fem2beam::beam::statics::solve;
use fem2beam_converters::beam_model::Constraint::{self, *};
use nalgebra::{Matrix3, Vector3};

const F: f64 = 150.0;
/// EA, GJ, EI out of plane, EI in plane: distinct, so that a mixed-up term shows.
const K: [f64; 4] = [1.0e7, 1.2e4, 2.0e4, 4.0e5];
const EI: f64 = K[2];

/// The 1 m beam along X in eight elements: node 1 at the root, 3 at the quarter span, 5 at
/// the midpoint, 7 at three quarters, 9 at the tip.
fn one_metre(constraints: Vec<Constraint>) -> fem2beam_converters::BeamModel {
    let m = uniform_member(
        "beam",
        1,
        [0.0; 3],
        [1.0, 0.0, 0.0],
        8,
        Uniform::stiffness(K),
    );
    model(vec![m], constraints)
}

/// A vertical force of 150 N (along Z) at each node.
fn down(nodes: &[u32]) -> Vec<(u32, [f64; 6])> {
    nodes
        .iter()
        .map(|&n| (n, [0.0, 0.0, F, 0.0, 0.0, 0.0]))
        .collect()
}

fn close(got: f64, want: f64, what: &str) {
    eprintln!("{what}: {got:.9e} (closed form {want:.9e})");
    assert!(
        (got - want).abs() <= 1e-9 * want.abs(),
        "{what}: {got} against {want}"
    );
}

/// Sum of forces and of moments about the origin of the applied loads and the reactions:
/// both must vanish.
fn balance(
    loads: &[(u32, [f64; 6])],
    s: &fem2beam::beam::statics::BeamStatics,
    position: impl Fn(u32) -> [f64; 3],
) {
    let mut f = Vector3::zeros();
    let mut m = Vector3::zeros();
    let mut scale: f64 = 0.0;
    let reactions = s.reactions.iter().flat_map(|r| {
        let back = r.to.map(|t| (t, r.load.map(|v| -v)));
        std::iter::once((r.node, r.load)).chain(back)
    });
    for (node, l) in loads.iter().copied().chain(reactions) {
        let fv = Vector3::new(l[0], l[1], l[2]);
        f += fv;
        m += Vector3::new(l[3], l[4], l[5]) + Vector3::from(position(node)).cross(&fv);
        scale = scale.max(fv.norm());
    }
    assert!(f.norm() < 1e-9 * scale, "forces do not balance: {f}");
    assert!(m.norm() < 1e-9 * scale, "moments do not balance: {m}");
}

fn on_one_metre(n: u32) -> [f64; 3] {
    [(n - 1) as f64 / 8.0, 0.0, 0.0]
}

#[test]
fn figure_3_1_clamped_root_and_midpoint() {
    let b = one_metre(vec![Clamped { node: 1 }, Clamped { node: 5 }]);
    // Tip load: the outboard half is a cantilever from the midpoint, w = F a^3 / 3 EI.
    let loads = down(&[9]);
    let s = solve(&b, &loads).unwrap();
    close(s.at(9).unwrap()[2], F * 0.5f64.powi(3) / (3.0 * EI), "tip");
    balance(&loads, &s, on_one_metre);
    // The inboard half carries nothing: the root's reaction vanishes.
    let root = &s.reactions[0];
    assert!(root.load.iter().all(|v| v.abs() < 1e-9 * F), "{root:?}");
    // The midpoint takes the load and its moment F a.
    close(-s.reactions[1].load[2], F, "midpoint reaction");
    close(s.reactions[1].load[4], F * 0.5, "midpoint reaction moment");
    // Quarter-span load: a clamped-clamped span of 0.5 m, w = F a^3 / 192 EI.
    let s = solve(&b, &down(&[3])).unwrap();
    close(
        s.at(3).unwrap()[2],
        F * 0.5f64.powi(3) / (192.0 * EI),
        "quarter span",
    );
}

#[test]
fn figure_3_2_clamped_root_midpoint_and_tip() {
    let b = one_metre(vec![
        Clamped { node: 1 },
        Clamped { node: 5 },
        Clamped { node: 9 },
    ]);
    let loads = down(&[3, 7]);
    let s = solve(&b, &loads).unwrap();
    let want = F * 0.5f64.powi(3) / (192.0 * EI);
    close(s.at(3).unwrap()[2], want, "quarter span");
    close(s.at(7).unwrap()[2], want, "three-quarter span");
    balance(&loads, &s, on_one_metre);
    // Each span's ends take half its load; the midpoint takes half of each.
    close(-s.reactions[1].load[2], F, "midpoint reaction");
}

#[test]
fn figure_3_3_clamped_root_pinned_midpoint() {
    let b = one_metre(vec![Clamped { node: 1 }, Pinned { node: 5 }]);
    // The overhang b = 0.5 bends as a cantilever on a support that turns by the propped
    // span's rotation under the moment F b: theta = (F b) a / 4 EI (fixed-pinned span a).
    let (a, bb): (f64, f64) = (0.5, 0.5);
    let loads = down(&[9]);
    let s = solve(&b, &loads).unwrap();
    let want = F * bb.powi(3) / (3.0 * EI) + F * bb * bb * a / (4.0 * EI);
    close(s.at(9).unwrap()[2], want, "tip");
    close(
        -s.at(5).unwrap()[4],
        F * bb * a / (4.0 * EI),
        "rotation at the pin",
    );
    balance(&loads, &s, on_one_metre);
    // The pin carries no moment.
    assert!(s.reactions[1].load[3..].iter().all(|&m| m == 0.0));
}

#[test]
fn figure_3_4_clamped_root_and_tip_pinned_midpoint() {
    let b = one_metre(vec![
        Clamped { node: 1 },
        Pinned { node: 5 },
        Clamped { node: 9 },
    ]);
    // Two spans a = 0.5, fixed-pinned-fixed, load at the middle of the first. Slope-deflection:
    // the joint turns by F a^2 / 64 EI, which adds F a^3 / 512 EI to the fixed-fixed
    // F a^3 / 192 EI: w = 11 F a^3 / 1536 EI.
    let a: f64 = 0.5;
    let loads = down(&[3]);
    let s = solve(&b, &loads).unwrap();
    close(
        s.at(3).unwrap()[2],
        11.0 * F * a.powi(3) / (1536.0 * EI),
        "quarter span",
    );
    close(
        s.at(5).unwrap()[4].abs(),
        F * a * a / (64.0 * EI),
        "rotation at the pin",
    );
    balance(&loads, &s, on_one_metre);
}

#[test]
fn figure_3_5_two_beams_clamped_together_at_their_tips() {
    // Collinear: beams from x = 0 and x = 2 meet at x = 1; tied, they are one clamped-clamped
    // beam of 2 m with a central load, w = F (2L)^3 / 192 EI.
    let a = uniform_member("a", 1, [0.0; 3], [1.0, 0.0, 0.0], 8, Uniform::stiffness(K));
    let b = uniform_member(
        "b",
        101,
        [2.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        8,
        Uniform::stiffness(K),
    );
    let joined = model(
        vec![a, b],
        vec![
            Clamped { node: 1 },
            Clamped { node: 101 },
            ClampedRelative { node: 109, to: 9 },
        ],
    );
    let loads = down(&[9]);
    let s = solve(&joined, &loads).unwrap();
    close(s.at(9).unwrap()[2], F * 8.0 / (192.0 * EI), "joint");
    close(s.at(109).unwrap()[2], s.at(9).unwrap()[2], "the tied node");
    let pos = |n: u32| {
        if n > 100 {
            [2.0 - (n - 101) as f64 / 8.0, 0.0, 0.0]
        } else {
            on_one_metre(n)
        }
    };
    balance(&loads, &s, pos);

    // At a right angle: beam b runs from (1, 1, 0) along -Y. Beam a's bending rotation at the
    // joint is beam b's twist and the other way round. Closed form: the sum of the two
    // cantilevers' tip stiffness over (w, theta_x, theta_y), each
    // EI/L^3 [12 ww - 6L (w s + s w) + 4 L^2 s s] + GJ/L t t, with the slope s = theta . (d x Z)
    // and the twist t = theta . d for a cantilever along d.
    let b = uniform_member(
        "b",
        101,
        [1.0, 1.0, 0.0],
        [1.0, 0.0, 0.0],
        8,
        Uniform::stiffness(K),
    );
    let a = uniform_member("a", 1, [0.0; 3], [1.0, 0.0, 0.0], 8, Uniform::stiffness(K));
    let corner = model(
        vec![a, b],
        vec![
            Clamped { node: 1 },
            Clamped { node: 101 },
            ClampedRelative { node: 109, to: 9 },
        ],
    );
    let tip = |d: Vector3<f64>| {
        let w = Vector3::new(1.0, 0.0, 0.0);
        let c = d.cross(&Vector3::z());
        let s = Vector3::new(0.0, c.x, c.y);
        let t = Vector3::new(0.0, d.x, d.y);
        let l = 1.0;
        (w * w.transpose() * 12.0 - (w * s.transpose() + s * w.transpose()) * 6.0 * l
            + s * s.transpose() * 4.0 * l * l)
            * (EI / l.powi(3))
            + t * t.transpose() * (K[1] / l)
    };
    let kk: Matrix3<f64> = tip(Vector3::x()) + tip(-Vector3::y());
    let q = kk.lu().solve(&Vector3::new(F, 0.0, 0.0)).unwrap();
    let s = solve(&corner, &down(&[9])).unwrap();
    let u = s.at(9).unwrap();
    close(u[2], q[0], "corner joint, w");
    close(u[3], q[1], "corner joint, theta_x");
    close(u[4], q[2], "corner joint, theta_y");
}

/// A fin on a rigid link: beam b stands along Z from 0.3 above beam a's midpoint (node 5),
/// its root tied to node 5 by a lever of 0.3. A side force F (along Y) at b's tip reaches a as
/// F and a torque -1.3 F about X at the midpoint; closed form at b's tip, by superposition:
/// a's in-plane cantilever deflection F a^3 / 3 EI_in at a = 0.5, its twist there carried up
/// the lever and the fin (1.3 x 1.3 F a / GJ), and b's own cantilever bending along its e3
/// (basic Y for a member along Z), F / 3 EI_out.
#[test]
fn a_fin_off_the_axis_on_a_rigid_link() {
    let a = uniform_member("a", 1, [0.0; 3], [1.0, 0.0, 0.0], 8, Uniform::stiffness(K));
    let b = uniform_member(
        "fin",
        101,
        [0.5, 0.0, 0.3],
        [0.5, 0.0, 1.3],
        4,
        Uniform::stiffness(K),
    );
    let m = model(
        vec![a, b],
        vec![Clamped { node: 1 }, Rigid { node: 101, to: 5 }],
    );
    let loads = vec![(105, [0.0, F, 0.0, 0.0, 0.0, 0.0])];
    let s = solve(&m, &loads).unwrap();
    let half: f64 = 0.5;
    let want = F * half.powi(3) / (3.0 * K[3]) + 1.3 * 1.3 * F * half / K[1] + F / (3.0 * EI);
    close(s.at(105).unwrap()[1], want, "fin tip, side deflection");
    // The link's root moves as node 5's lever: u_101 = u_5 + theta_5 x (0, 0, 0.3).
    let (u5, u101) = (s.at(5).unwrap(), s.at(101).unwrap());
    close(u101[1], u5[1] - 0.3 * u5[3], "fin root, side");
    close(u101[3], u5[3], "fin root, twist");
    // The same fin on a spring to node 5 (translations k_t, rotations k_r) instead: the
    // spring carries the fin's root load, (0, F, 0) and (0, 0, 1) x (0, F, 0) = (-F, 0, 0),
    // so the root gives way F / k_t sideways and -F / k_r about X, which the fin's 1.0 of
    // length turns into F / k_r more at the tip.
    let (kt, kr) = (2.0e6, 5.0e3);
    let mut diagonal = [[0.0; 6]; 6];
    for (i, row) in diagonal.iter_mut().enumerate() {
        row[i] = if i < 3 { kt } else { kr };
    }
    let sprung = model(
        m.members.clone(),
        vec![
            Clamped { node: 1 },
            Spring {
                node: 101,
                to: Some(5),
                stiffness: Box::new(diagonal),
            },
        ],
    );
    let s = solve(&sprung, &loads).unwrap();
    close(
        s.at(105).unwrap()[1],
        want + F / kt + F / kr,
        "fin tip on a spring, side deflection",
    );
    // A clamped relative constraint ties collocated nodes only: between these it is refused.
    let e = solve(
        &model(
            vec![
                uniform_member("a", 1, [0.0; 3], [1.0, 0.0, 0.0], 8, Uniform::stiffness(K)),
                uniform_member(
                    "fin",
                    101,
                    [0.5, 0.0, 0.3],
                    [0.5, 0.0, 1.3],
                    4,
                    Uniform::stiffness(K),
                ),
            ],
            vec![Clamped { node: 1 }, ClampedRelative { node: 101, to: 5 }],
        ),
        &loads,
    )
    .unwrap_err();
    assert!(e.contains("apart") && e.contains("rigid"), "{e}");
}

/// Translational flexibility of a cantilever along X from the origin: the displacement at
/// x under a unit force at a, for force directions X, Y, Z.
fn cantilever_flexibility(x: f64, a: f64, k: [f64; 4]) -> Matrix3<f64> {
    let (lo, hi) = (x.min(a), x.max(a));
    let bend = lo * lo * (3.0 * hi - lo) / 6.0;
    Matrix3::from_diagonal(&Vector3::new(lo / k[0], bend / k[3], bend / k[2]))
}

#[test]
fn figure_3_6_braced_beam() {
    // A 2 m beam clamped at the origin; a brace of the same section clamped at (0, 0, -1) and
    // pinned to the beam's midpoint. Closed form: the brace is a translational spring at the
    // midpoint, K_b = inverse of its tip flexibility L/EA d d + L^3/3EI3 e2 e2 + L^3/3EI2 e3 e3
    // (its tip turns freely), and the beam's flexibility gives
    // (I + F_mm K_b) u_m = F_mt P and u_t = F_tt P - F_tm K_b u_m.
    let main = uniform_member(
        "main",
        1,
        [0.0; 3],
        [2.0, 0.0, 0.0],
        8,
        Uniform::stiffness(K),
    );
    let brace = uniform_member(
        "brace",
        101,
        [0.0, 0.0, -1.0],
        [1.0, 0.0, 0.0],
        8,
        Uniform::stiffness(K),
    );
    let e = brace.nodes[0].frame;
    let braced = model(
        vec![main, brace],
        vec![
            Clamped { node: 1 },
            Clamped { node: 101 },
            PinnedRelative { node: 109, to: 5 },
        ],
    );
    let loads = vec![(9, [0.0, 0.0, -F, 0.0, 0.0, 0.0])];
    let s = solve(&braced, &loads).unwrap();

    let lb = 2f64.sqrt();
    let (d, e2, e3) = (
        Vector3::from(e[0]),
        Vector3::from(e[1]),
        Vector3::from(e[2]),
    );
    let fb = d * d.transpose() * (lb / K[0])
        + e2 * e2.transpose() * (lb.powi(3) / (3.0 * K[3]))
        + e3 * e3.transpose() * (lb.powi(3) / (3.0 * K[2]));
    let kb = fb.try_inverse().unwrap();
    let p = Vector3::new(0.0, 0.0, -F);
    let (fmm, fmt, ftt) = (
        cantilever_flexibility(1.0, 1.0, K),
        cantilever_flexibility(1.0, 2.0, K),
        cantilever_flexibility(2.0, 2.0, K),
    );
    let um = (Matrix3::identity() + fmm * kb)
        .lu()
        .solve(&(fmt * p))
        .unwrap();
    let ut = ftt * p - fmt.transpose() * kb * um;
    let (gm, gt) = (s.at(5).unwrap(), s.at(9).unwrap());
    close(gt[2], ut[2], "tip, w");
    close(gt[0], ut[0], "tip, u");
    close(gm[2], um[2], "midpoint, w");
    close(gm[0], um[0], "midpoint, u");
    // The brace stiffens the beam: the tip moves less than the free cantilever's F L^3/3EI.
    assert!(gt[2].abs() < F * 8.0 / (3.0 * EI));
    // The pin carries force only; the brace's reaction balances the loads with the root's.
    assert!(s.reactions[2].load[3..].iter().all(|&m| m == 0.0));
}

#[test]
fn figure_3_7_suspended_beam() {
    // The 2 m beam hangs at its tip from a vertical rod 0.5 m long, stiff in bending and
    // torsion but soft in extension, pinned to the tip: a spring k = EA_rod / h in series
    // with nothing, parallel to the cantilever, w = F / (3 EI / L^3 + k).
    let rod = Uniform::stiffness([2.0e4, 1.0e9, 1.0e9, 1.0e9]);
    let main = uniform_member(
        "main",
        1,
        [0.0; 3],
        [2.0, 0.0, 0.0],
        8,
        Uniform::stiffness(K),
    );
    let hanger = uniform_member("rod", 101, [2.0, 0.0, 0.5], [2.0, 0.0, 0.0], 4, rod);
    let hung = model(
        vec![main, hanger],
        vec![
            Clamped { node: 1 },
            Clamped { node: 101 },
            PinnedRelative { node: 105, to: 9 },
        ],
    );
    let s = solve(&hung, &down(&[9])).unwrap();
    let k = 2.0e4 / 0.5;
    close(s.at(9).unwrap()[2], F / (3.0 * EI / 8.0 + k), "tip");

    // A ground vibration test: a stiff free beam of 4 kg on two such rods at its ends. Its
    // bounce and pitch on the springs are sqrt(2k/M) and sqrt(2k (L/2)^2 / I_pitch), with
    // I_pitch = sum m_i (x_i - L/2)^2 of the lumped masses; it rolls freely about the pins'
    // line (a zero frequency, reported, not dropped).
    let stiff = Uniform {
        k: [1.0e9, 1.0e7, 1.0e9, 1.0e9],
        mass: 2.0,
        polar: 0.01,
        cg: [0.0; 2],
    };
    let n = 8;
    let beam = uniform_member("beam", 1, [0.0; 3], [2.0, 0.0, 0.0], n, stiff);
    let pitch: f64 = beam
        .inertia
        .iter()
        .zip(&beam.nodes)
        .map(|(i, nd)| i.mass * (nd.position[0] - 1.0).powi(2))
        .sum();
    let left = uniform_member("left", 101, [0.0, 0.0, 0.5], [0.0; 3], 4, rod);
    let right = uniform_member("right", 201, [2.0, 0.0, 0.5], [2.0, 0.0, 0.0], 4, rod);
    let gvt = model(
        vec![beam, left, right],
        vec![
            Clamped { node: 101 },
            Clamped { node: 201 },
            PinnedRelative { node: 105, to: 1 },
            PinnedRelative { node: 205, to: 9 },
        ],
    );
    let (_, found) = modes(&gvt, 1.0, 3).unwrap();
    let hz = |w2: f64| w2.sqrt() / (2.0 * std::f64::consts::PI);
    let f: Vec<f64> = found.iter().map(|m| m.frequency_hz).collect();
    eprintln!("suspended beam: {f:?} Hz");
    assert!(f[0].abs() < 1e-4 * f[1], "roll about the pins: {}", f[0]);
    let (bounce, pitching) = (hz(2.0 * k / 4.0), hz(2.0 * k / pitch));
    let near = |a: f64, b: f64| (a - b).abs() < 1e-4 * b;
    assert!(near(f[1], bounce), "bounce {} against {bounce}", f[1]);
    assert!(near(f[2], pitching), "pitch {} against {pitching}", f[2]);
}

#[test]
fn bad_constraints_are_named() {
    // Pinned at one node only: the beam spins about the pin.
    let e = solve(&one_metre(vec![Pinned { node: 1 }]), &down(&[9])).unwrap_err();
    assert!(e.contains("mechanism") && e.contains("node"), "{e}");
    // The same node clamped twice.
    let e = solve(
        &one_metre(vec![Clamped { node: 1 }, Pinned { node: 1 }]),
        &down(&[9]),
    )
    .unwrap_err();
    assert!(
        e.contains("pinned node 1, T1") && e.contains("already held"),
        "{e}"
    );
    // A relative constraint between nodes that are apart.
    let e = solve(
        &one_metre(vec![Clamped { node: 1 }, PinnedRelative { node: 9, to: 5 }]),
        &down(&[9]),
    )
    .unwrap_err();
    assert!(e.contains("apart"), "{e}");
    // An unknown node.
    let e = solve(&one_metre(vec![Clamped { node: 99 }]), &down(&[9])).unwrap_err();
    assert!(e.contains("node 99"), "{e}");
}
