//! Geometrically nonlinear beam statics against closed forms and published benchmarks.

mod common;

use std::f64::consts::PI;

use common::beams::{frame_along, model, uniform_member, Uniform};
use fem2beam::beam::nonlinear::{solve, NodalLoad, Options};
use fem2beam_converters::beam_model::{Constraint::Clamped, Element, Member, Node};
use nalgebra::Vector3;

#[test]
fn a_small_load_gives_the_linear_answer() {
    // A skewed cantilever with a coupled section, loaded by a force and a moment small
    // enough that rotations are 1e-5: the nonlinear solution equals the linear one to 1e-4
    // relative (the geometric terms are of the order of the rotations).
    let k = [2.0e8, 3.0e4, 5.0e4, 8.0e5];
    let m = uniform_member(
        "skew",
        1,
        [0.0; 3],
        [1.0, 0.6, 0.2],
        10,
        Uniform::stiffness(k),
    );
    let mut b = model(vec![m], vec![Clamped { node: 1 }]);
    // A bending-torsion coupling term, as a reduced wing has.
    for e in &mut b.members[0].elements {
        e.stiffness[1][2] = 0.3 * (k[1] * k[2]).sqrt();
        e.stiffness[2][1] = e.stiffness[1][2];
    }
    let (f, mm) = ([0.0, 0.0, 0.4], [0.3, 0.0, 0.0]);
    let lin = fem2beam::beam::statics::solve(&b, &[(11, [f[0], f[1], f[2], mm[0], mm[1], mm[2]])])
        .unwrap()
        .at(11)
        .unwrap();
    let load = NodalLoad {
        node: 11,
        force: f,
        moment: mm,
        follower: false,
    };
    let opts = Options {
        steps: 1,
        ..Options::default()
    };
    let non = solve(&b, &[load], &opts).unwrap().displacement(11).unwrap();
    let scale = lin[..3].iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for c in 0..3 {
        assert!(
            (non[c] - lin[c]).abs() < 1e-4 * scale,
            "component {c}: nonlinear {} linear {}",
            non[c],
            lin[c]
        );
    }
}

/// A whole 6x6 section (beam-model format 0.5) with couplings a 4x4 cannot hold (shear with
/// bending, shear with extension) is the section both solvers use: ten elements of it along
/// a straight cantilever give, under a tip load, end b's motion F(S, L) p of one uniform
/// element of the whole length (the flexibility element is exact for a uniform beam, and
/// composes exactly), and the nonlinear solver gives the same at a small load.
#[test]
fn a_whole_section_is_the_section_of_both_solvers() {
    let k = [2.0e8, 3.0e4, 5.0e4, 8.0e5];
    let length = 2.0;
    let m = uniform_member(
        "whole",
        1,
        [0.0; 3],
        [length, 0.0, 0.0],
        10,
        Uniform::stiffness(k),
    );
    let mut b = model(vec![m], vec![Clamped { node: 1 }]);
    let mut k6 = nalgebra::Matrix6::from_diagonal(&nalgebra::Vector6::new(
        k[0], k[1], k[2], k[3], 4.0e6, 3.0e6,
    ));
    for (i, j, c) in [(2, 5, 0.2), (3, 4, -0.15), (0, 4, 0.1), (1, 2, 0.3)] {
        k6[(i, j)] = c * (k6[(i, i)] * k6[(j, j)]).sqrt();
        k6[(j, i)] = k6[(i, j)];
    }
    for e in &mut b.members[0].elements {
        e.stiffness_6x6 = Some(std::array::from_fn(|i| std::array::from_fn(|j| k6[(i, j)])));
    }
    let s = k6.try_inverse().unwrap();
    let f = fem2beam::beam::element::element_flexibility(&s, length);
    let p = nalgebra::Vector6::new(30.0, 0.2, -0.4, 0.05, 0.1, -0.2) * 1e-3;
    let want = f * p;
    let lin = fem2beam::beam::statics::solve(&b, &[(11, p.into())])
        .unwrap()
        .at(11)
        .unwrap();
    for c in 0..6 {
        assert!(
            (lin[c] - want[c]).abs() < 1e-9 * want.amax(),
            "component {c}: beam {} against F p {}",
            lin[c],
            want[c]
        );
    }
    let load = NodalLoad {
        node: 11,
        force: [p[0], p[1], p[2]],
        moment: [p[3], p[4], p[5]],
        follower: false,
    };
    let opts = Options {
        steps: 1,
        ..Options::default()
    };
    let non = solve(&b, &[load], &opts).unwrap().displacement(11).unwrap();
    let scale = want.fixed_rows::<3>(0).amax();
    for c in 0..3 {
        assert!(
            (non[c] - want[c]).abs() < 1e-4 * scale,
            "component {c}: nonlinear {} against {}",
            non[c],
            want[c]
        );
    }
}

#[test]
fn a_tip_moment_rolls_the_cantilever_into_a_circle() {
    // Closed form: under a tip moment M an inextensible cantilever bends to a circle of
    // radius EI/M; the tip is at (rho sin(L/rho), rho (1 - cos(L/rho))). M = 2 pi EI / L
    // closes one full turn and brings the tip back to the root. Goal: tip within 0.5% of L.
    let (l, ei) = (2.0, 8.0e5);
    let k = [2.0e9, 3.0e5, 5.0e5, ei];
    let b = model(
        vec![uniform_member(
            "beam",
            1,
            [0.0; 3],
            [l, 0.0, 0.0],
            40,
            Uniform::stiffness(k),
        )],
        vec![Clamped { node: 1 }],
    );
    for turn in [0.25, 0.5, 0.75, 1.0] {
        let m = turn * 2.0 * PI * ei / l;
        let load = NodalLoad {
            node: 41,
            force: [0.0; 3],
            moment: [0.0, 0.0, m],
            follower: false,
        };
        let opts = Options {
            steps: (40.0 * turn) as usize,
            ..Options::default()
        };
        let d = solve(&b, &[load], &opts).unwrap();
        let u = d.displacement(41).unwrap();
        let tip = Vector3::new(l + u[0], u[1], u[2]);
        let rho = ei / m;
        let want = Vector3::new(rho * (l / rho).sin(), rho * (1.0 - (l / rho).cos()), 0.0);
        let err = (tip - want).norm() / l;
        eprintln!(
            "{turn} turn: tip ({:.5}, {:.5}, {:.1e}), closed form ({:.5}, {:.5}), error {:.4}% of L, {} iterations",
            tip.x, tip.y, tip.z, want.x, want.y, 100.0 * err, d.iterations
        );
        assert!(err < 0.005, "{turn} turn: error {err}");
    }
}

#[test]
fn a_tip_force_bends_the_cantilever_as_the_elastica() {
    // The inextensible elastica under a fixed tip force P: for P L^2 / EI = 1, 2, 4 the tip
    // deflects v/L = 0.30172, 0.49346, 0.66996 across and shortens u/L = 0.05643, 0.16064,
    // 0.32894 (Mattiasson, IJNME 17 (1981) 145-153, Table I, from elliptic integrals). The
    // tip angle theta0 solves P L^2/EI = (1/2) [int_0^theta0 dtheta / sqrt(sin theta0 -
    // sin theta)]^2 (the same solution's first integral), here by quadrature: 0.46135,
    // 0.78175, 1.12124 rad. 40 elements; goal 0.5% of L and of the angle.
    let (l, ei) = (1.0, 1.0e4);
    let k = [1.0e10, 1.0e4, ei, 1.0e6];
    let b = model(
        vec![uniform_member(
            "beam",
            1,
            [0.0; 3],
            [l, 0.0, 0.0],
            40,
            Uniform::stiffness(k),
        )],
        vec![Clamped { node: 1 }],
    );
    for (alpha, v, u, angle) in [
        (1.0, 0.30172, 0.05643, 0.46135),
        (2.0, 0.49346, 0.16064, 0.78175),
        (4.0, 0.66996, 0.32894, 1.12124),
    ] {
        let load = NodalLoad {
            node: 41,
            force: [0.0, 0.0, alpha * ei / (l * l)],
            moment: [0.0; 3],
            follower: false,
        };
        let d = solve(&b, &[load], &Options::default()).unwrap();
        let t = d.displacement(41).unwrap();
        let r = d.rotations[40];
        let turned = (r[2][0]).atan2(r[0][0]);
        eprintln!(
            "P L^2/EI = {alpha}: v/L {:.5} ({v}), u/L {:.5} ({u}), angle {:.5} ({angle}), {} iterations",
            t[2] / l,
            -t[0] / l,
            turned,
            d.iterations
        );
        assert!((t[2] / l - v).abs() < 0.005, "v");
        assert!((-t[0] / l - u).abs() < 0.005, "u");
        assert!((turned - angle).abs() < 0.005 * angle, "angle");
    }
}

#[test]
fn the_45_degree_bend_of_bathe_and_bolourchi() {
    // Bathe and Bolourchi, IJNME 14 (1979) 961-986: a cantilever bent on a 45-degree arc of
    // radius 100 in the XY plane, 1 x 1 section, E = 1e7, G = E/2 (EA = 1e7, EI = 8.333e5,
    // GJ = 8.333e5 with J = 1/6), a fixed tip force of 600 along Z. Published tip
    // displacement: 53.4 out of plane, -23.5 along the root tangent, -13.4 toward the
    // centre of the arc (BeamDyn, Wang et al. 2015: 53.4, -23.7, -13.5). Goal: each
    // component within 1% of the tip's total displacement (about 0.6).
    let (radius, n) = (100.0, 16);
    let k = [1.0e7, 1.0e7 / 12.0, 1.0e7 / 12.0, 1.0e7 / 12.0];
    let point = |k: usize| {
        let phi = PI / 4.0 * k as f64 / n as f64;
        Vector3::new(radius * phi.sin(), radius * (1.0 - phi.cos()), 0.0)
    };
    let nodes: Vec<Node> = (0..=n)
        .map(|i| {
            let chord = if i < n {
                point(i + 1) - point(i)
            } else {
                point(n) - point(n - 1)
            };
            Node {
                id: i as u32 + 1,
                position: point(i).into(),
                frame: frame_along(chord),
                station: 0.0,
            }
        })
        .collect();
    let elements = (0..n)
        .map(|i| Element {
            nodes: [i as u32 + 1, i as u32 + 2],
            length: (point(i + 1) - point(i)).norm(),
            stiffness: std::array::from_fn(|r| {
                std::array::from_fn(|c| if r == c { k[r] } else { 0.0 })
            }),
            asymmetry: 0.0,
            shear: None,
            shear_centre: None,
            stiffness_6x6: None,
            flexibility_6x6: None,
            inertia: Vec::new(),
        })
        .collect();
    let bend = model(
        vec![Member {
            name: "bend".into(),
            nodes,
            elements,
            inertia: vec![],
        }],
        vec![Clamped { node: 1 }],
    );
    let load = NodalLoad {
        node: n as u32 + 1,
        force: [0.0, 0.0, 600.0],
        moment: [0.0; 3],
        follower: false,
    };
    let d = solve(&bend, &[load], &Options::default()).unwrap();
    let u = d.displacement(n as u32 + 1).unwrap();
    let published = [-23.5, -13.4, 53.4];
    let size = Vector3::from(published).norm();
    eprintln!(
        "45-degree bend: tip displacement ({:.3}, {:.3}, {:.3}), published ({}, {}, {}), {} iterations",
        u[0], u[1], u[2], published[0], published[1], published[2], d.iterations
    );
    for c in 0..3 {
        assert!(
            (u[c] - published[c]).abs() < 0.01 * size,
            "component {c}: {} against {}",
            u[c],
            published[c]
        );
    }
}

#[test]
fn a_follower_force_ends_where_its_final_fixed_force_would() {
    // A follower tip force turns with the tip. Its equilibrium must then be the equilibrium
    // of a fixed force equal to the follower's final direction and size (statics does not
    // care how the load got there). P L^2 / EI = 3 bends the tip by about a radian.
    let (l, ei) = (1.0, 1.0e4);
    let k = [1.0e9, 1.0e4, ei, 1.0e6];
    let b = model(
        vec![uniform_member(
            "beam",
            1,
            [0.0; 3],
            [l, 0.0, 0.0],
            20,
            Uniform::stiffness(k),
        )],
        vec![Clamped { node: 1 }],
    );
    let p = [0.0, 0.0, 3.0 * ei / (l * l)];
    let run = |force: [f64; 3], follower: bool| {
        let load = NodalLoad {
            node: 21,
            force,
            moment: [0.0; 3],
            follower,
        };
        solve(&b, &[load], &Options::default()).unwrap()
    };
    let follow = run(p, true);
    let r = follow.rotations[20];
    let turned: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| r[i][j] * p[j]).sum());
    let fixed = run(turned, false);
    let (a, b2) = (
        follow.displacement(21).unwrap(),
        fixed.displacement(21).unwrap(),
    );
    let angle = (-r[2][0]).atan2(r[0][0]);
    eprintln!("follower: tip {a:?}, tip angle {angle:.4} rad; its final force fixed: tip {b2:?}");
    assert!(angle.abs() > 0.5, "the tip turns by a large angle");
    for c in 0..3 {
        assert!(
            (a[c] - b2[c]).abs() < 1e-6 * l,
            "component {c}: {} against {}",
            a[c],
            b2[c]
        );
    }
    // And the follower force stays normal to the tip: the rotated Z stays the tip's e3.
    let e1_tip = Vector3::new(r[0][0], r[1][0], r[2][0]);
    assert!(e1_tip.dot(&Vector3::from(turned)).abs() < 1e-9 * p[2]);
}

/// A spring support in basic components: translations held stiffly, rotation about Z by
/// `k_rot`, the other rotations stiffly.
fn rotation_spring(
    node: u32,
    to: Option<u32>,
    k_rot: f64,
) -> fem2beam_converters::beam_model::Constraint {
    let mut k = [[0.0; 6]; 6];
    for (i, d) in [1e12, 1e12, 1e12, 1e10, 1e10, k_rot].iter().enumerate() {
        k[i][i] = *d;
    }
    fem2beam_converters::beam_model::Constraint::Spring {
        node,
        to,
        stiffness: Box::new(k),
    }
}

/// The nonlinear solution under a fixed moment `m` about Z at `node`, in `steps` increments.
fn under_moment_about_z(
    b: &fem2beam_converters::BeamModel,
    node: u32,
    m: f64,
    steps: usize,
) -> fem2beam::beam::nonlinear::Deformed {
    let load = NodalLoad {
        node,
        force: [0.0; 3],
        moment: [0.0, 0.0, m],
        follower: false,
    };
    let opts = Options {
        steps,
        ..Options::default()
    };
    solve(b, &[load], &opts).unwrap()
}

/// The angle about Z of a node's rotation (rows, basic), for a rotation about Z.
fn angle_about_z(r: &[[f64; 3]; 3]) -> f64 {
    r[1][0].atan2(r[0][0])
}

/// A cantilever on a root spring (beam-model format 0.3) under a tip moment M about Z: the
/// spring turns the root by M / k (the whole moment reaches it) and the beam rolls into a
/// circle of radius EI / M from there, so the tip turns by M / k + M L / EI, exactly at any
/// rotation, and stands on the arc that starts at the root's angle phi0:
/// (rho (sin(phi0 + L / rho) - sin phi0), rho (cos phi0 - cos(phi0 + L / rho))). Goal: the
/// tip's angle to 1e-6 and its place within 0.1% of L (40 elements, as the circle above), at
/// three quarters of a turn.
#[test]
fn a_root_spring_turns_the_root_at_any_rotation() {
    let (l, ei, k_rot) = (2.0, 8.0e5, 2.0e6);
    let k = [2.0e9, 3.0e5, 5.0e5, ei];
    let b = model(
        vec![uniform_member(
            "beam",
            1,
            [0.0; 3],
            [l, 0.0, 0.0],
            40,
            Uniform::stiffness(k),
        )],
        vec![rotation_spring(1, None, k_rot)],
    );
    let m = 0.75 * 2.0 * PI / (l / ei + 1.0 / k_rot);
    let d = under_moment_about_z(&b, 41, m, 30);
    let tip = d.ids.iter().position(|&id| id == 41).unwrap();
    let root = d.ids.iter().position(|&id| id == 1).unwrap();
    let phi0 = m / k_rot;
    let turned = angle_about_z(&d.rotations[tip]).rem_euclid(2.0 * PI);
    let want = (phi0 + m * l / ei).rem_euclid(2.0 * PI);
    assert!((turned - want).abs() < 1e-6, "tip {turned} against {want}");
    assert!((angle_about_z(&d.rotations[root]) - phi0).abs() < 1e-6);
    let rho = ei / m;
    let arc = Vector3::new(
        rho * ((phi0 + l / rho).sin() - phi0.sin()),
        rho * (phi0.cos() - (phi0 + l / rho).cos()),
        0.0,
    );
    let err = (Vector3::from(d.positions[tip]) - arc).norm() / l;
    assert!(
        err < 1e-3,
        "tip {:?} against {arc}: {err}",
        d.positions[tip]
    );
}

/// Two cantilevers of 20 elements along X, of length `l` and in-plane EI `ei`: the host
/// from the origin (nodes 1-21), the part from (l, 0.3, 0) (nodes 31-51), beside the host's
/// tip by a lever of 0.3 along Y.
fn host_and_part(l: f64, ei: f64) -> Vec<Member> {
    let k = Uniform::stiffness([2.0e9, 3.0e5, 5.0e5, ei]);
    vec![
        uniform_member("host", 1, [0.0; 3], [l, 0.0, 0.0], 20, k),
        uniform_member("part", 31, [l, 0.3, 0.0], [2.0 * l, 0.3, 0.0], 20, k),
    ]
}

/// A beam tied to another's tip through a lever by a spring (beam-model format 0.7): under
/// a tip moment M about Z the host's tip turns by M L / EI, the lever turns with it and keeps
/// its length (a tie held only to first order would stretch it by the angle's square), the
/// spring adds M / k, and the part's tip turns by M (2 L / EI + 1 / k) in all, at any
/// rotation. Goal: the angle to 1e-6 and the lever's length to 1e-6 of it at 1.4 rad.
#[test]
fn a_spring_tie_turns_with_its_host() {
    let (l, ei, k_rot) = (1.0, 8.0e5, 2.0e6);
    let b = model(
        host_and_part(l, ei),
        vec![Clamped { node: 1 }, rotation_spring(31, Some(21), k_rot)],
    );
    let m = 1.4 / (2.0 * l / ei + 1.0 / k_rot);
    let d = under_moment_about_z(&b, 51, m, 20);
    let at = |id: u32| d.ids.iter().position(|&x| x == id).unwrap();
    let turned = angle_about_z(&d.rotations[at(51)]);
    let want = m * (2.0 * l / ei + 1.0 / k_rot);
    assert!((turned - want).abs() < 1e-6, "tip {turned} against {want}");
    let host_tip = angle_about_z(&d.rotations[at(21)]);
    assert!((host_tip - m * l / ei).abs() < 1e-6, "host tip {host_tip}");
    let lever = Vector3::from(d.positions[at(31)]) - Vector3::from(d.positions[at(21)]);
    assert!((lever.norm() - 0.3).abs() < 3e-7, "lever {lever}");
    // It turned with the host's tip: the undeformed lever (0, 0.3, 0) rotated by its angle.
    let turned_lever = Vector3::new(-0.3 * host_tip.sin(), 0.3 * host_tip.cos(), 0.0);
    assert!(
        (lever - turned_lever).norm() < 1e-6,
        "{lever} against {turned_lever}"
    );
}

/// A beam hung from another's tip by a rigid link (beam-model format 0.7): under a tip moment
/// M about Z the host's tip turns by M L / EI, the lever turns with it at its length, and the
/// part's tip turns by 2 M L / EI in all, exactly at any rotation. Goal: to 1e-6 at 1.4 rad.
/// Under a tip force at large rotation, the same two beams tied by a spring a million times
/// stiffer than the beams (`a_spring_tie_turns_with_its_host`'s kind, an energy of its own)
/// agree with the link: the tip within 1e-5 of the length.
#[test]
fn a_rigid_link_turns_with_its_host() {
    let (l, ei) = (1.0, 8.0e5);
    let k = [2.0e9, 3.0e5, 5.0e5, ei];
    let beams = || host_and_part(l, ei);
    let linked = model(
        beams(),
        vec![
            Clamped { node: 1 },
            fem2beam_converters::beam_model::Constraint::Rigid { node: 31, to: 21 },
        ],
    );
    let m = 1.4 / (2.0 * l / ei);
    let d = under_moment_about_z(&linked, 51, m, 20);
    let at = |d: &fem2beam::beam::nonlinear::Deformed, id: u32| {
        d.ids.iter().position(|&x| x == id).unwrap()
    };
    let turned = angle_about_z(&d.rotations[at(&d, 51)]);
    assert!((turned - 1.4).abs() < 1e-6, "tip {turned}");
    let host_tip = angle_about_z(&d.rotations[at(&d, 21)]);
    assert!((host_tip - 0.7).abs() < 1e-6, "host tip {host_tip}");
    let lever = Vector3::from(d.positions[at(&d, 31)]) - Vector3::from(d.positions[at(&d, 21)]);
    let turned_lever = Vector3::new(-0.3 * host_tip.sin(), 0.3 * host_tip.cos(), 0.0);
    assert!(
        (lever - turned_lever).norm() < 1e-9,
        "{lever} against {turned_lever}"
    );
    // A tip force out of plane and across, large enough to turn the tips by about 0.5 rad.
    let force = NodalLoad {
        node: 51,
        force: [0.0, 3.0e5, 2.0e5],
        moment: [0.0; 3],
        follower: false,
    };
    let mut stiff = [[0.0; 6]; 6];
    for (i, row) in stiff.iter_mut().enumerate() {
        row[i] = if i < 3 { 1e6 * k[0] } else { 1e6 * k[3] };
    }
    let sprung = model(
        beams(),
        vec![
            Clamped { node: 1 },
            fem2beam_converters::beam_model::Constraint::Spring {
                node: 31,
                to: Some(21),
                stiffness: Box::new(stiff),
            },
        ],
    );
    let opts = Options {
        steps: 20,
        ..Options::default()
    };
    let a = solve(&linked, std::slice::from_ref(&force), &opts).unwrap();
    let b = solve(&sprung, &[force], &opts).unwrap();
    let (ta, tb) = (
        Vector3::from(a.positions[at(&a, 51)]),
        Vector3::from(b.positions[at(&b, 51)]),
    );
    let moved = (ta - Vector3::new(2.0 * l, 0.3, 0.0)).norm();
    assert!(moved > 0.3 * l, "the tip moved only {moved}");
    assert!((ta - tb).norm() < 1e-5 * l, "link {ta} against spring {tb}");
}
