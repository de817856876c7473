//! The beam model against the built-up model it came from (the dissertation's Tables 2.1
//! to 2.3): box_beam reduced at 20 and 30 nodes; a vertical tip force, an in-plane tip force
//! and a tip torque on both, tip deflection and twist compared; total mass and CG; modes.

mod common;

use fem2beam::bdf::{read_deck, ReadOptions};
use fem2beam::fem::mass::lumped_mass;
use fem2beam::fem::solve::assemble;
use fem2beam::reduce::model::member_tip;
use fem2beam::reduce::model::{member_tip_cases, reduce_member};
use fem2beam::reduce::recipe::MemberRecipe;
use fem2beam::reduce::tip::TipKind;
use fem2beam::validate::{built_up_tip, mass, tip_response};
use fem2beam_converters::beam_model::{BeamModel, Constraint};
use fem2beam_converters::{Header, Provenance};

#[test]
fn box_beam_tip_response_and_mass_match_the_built_up_model() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("nastran_samples/box_beam/box_beam.bdf");
    let r = read_deck(&path, &ReadOptions::default());
    let d = &r.deck;
    let a = assemble(d, 1).unwrap();
    let m = lumped_mass(d).unwrap();
    let all = vec![true; d.grids.len()];
    let member = MemberRecipe {
        name: "beam".into(),
        start: [0.0; 3],
        end: [2000.0, 0.0, 0.0],
        nodes: Default::default(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let tip = member_tip(d, &member, &all).unwrap();
    assert_eq!(tip.kind, TipKind::Plane { station: 2000.0 });
    assert_eq!(
        tip.grids, 24,
        "the tip section's skins and webs, not the rib's interior"
    );
    // Issue 5's goal: tip errors under 1% for the 20- and 30-node sets. The reduction
    // measures transverse shear stiffness and the beam is Timoshenko; without shear (an
    // Euler-Bernoulli beam) the force cases were 0.9-2.2% short on this stubby box (10
    // widths long). Measured: -0.13%, -0.14%, +0.13% at 20 nodes, the same at 30.
    let bounds = [
        ("vertical force", 0.01),
        ("in-plane force", 0.01),
        ("torsion moment", 0.01),
    ];
    let cases = member_tip_cases(d, &a, &member, &all).unwrap();
    for n in [20, 30] {
        let red = reduce_member(d, &a, &m, &member, &all, &cases, n).unwrap();
        let model = BeamModel {
            header: Header::new(Provenance {
                deck: "box_beam.bdf".into(),
                recipe: None,
                fem2beam_version: "test".into(),
                units: "N, mm, t, s".into(),
            }),
            members: vec![red.member],
            constraints: vec![Constraint::Clamped { node: 1 }],
        };
        let built = built_up_tip(d, &a, &model.members[0], &tip).unwrap();
        let cmp = tip_response(&model, 0, &built).unwrap();
        for (c, (name, bound)) in cmp.iter().zip(bounds) {
            assert_eq!(c.case, name);
            eprintln!(
                "{n} nodes, {}: beam {:.6e}, built-up {:.6e}, error {:+.3}%",
                c.case,
                c.beam,
                c.built_up,
                100.0 * c.error
            );
            assert!(
                c.error.abs() < bound,
                "{n} nodes, {}: error {}",
                c.case,
                c.error
            );
        }
        // Table 2.2: the slices carry every mass of the deck, at its place.
        let mc = mass(d, &m, &model).unwrap();
        assert!(
            (mc.beam_mass - mc.deck_mass).abs() < 1e-9 * mc.deck_mass,
            "{mc:?}"
        );
        for k in 0..3 {
            assert!(
                (mc.beam_cg[k] - mc.deck_cg[k]).abs() < 1e-9 * 2000.0,
                "{mc:?}"
            );
        }
    }
}

#[test]
fn box_beam_modes_pair_with_the_built_up_modes() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("nastran_samples/box_beam/box_beam.bdf");
    let r = read_deck(&path, &ReadOptions::default());
    let d = &r.deck;
    let a = assemble(d, 1).unwrap();
    let m = lumped_mass(d).unwrap();
    let all = vec![true; d.grids.len()];
    let member = MemberRecipe {
        name: "beam".into(),
        start: [0.0; 3],
        end: [2000.0, 0.0, 0.0],
        nodes: Default::default(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let cases = member_tip_cases(d, &a, &member, &all).unwrap();
    let red = reduce_member(d, &a, &m, &member, &all, &cases, 20).unwrap();
    let model = BeamModel {
        header: Header::new(Provenance {
            deck: "box_beam.bdf".into(),
            recipe: None,
            fem2beam_version: "test".into(),
            units: "N, mm, t, s".into(),
        }),
        members: vec![red.member],
        constraints: vec![Constraint::Clamped { node: 1 }],
    };
    let fem = fem2beam::fem::solve::modes(&a, 4).unwrap();
    let reading = fem2beam::reduce::reading::NodeReading::all(d.grids.len());
    let modal = fem2beam::validate::modes(
        d,
        &a,
        &model,
        std::slice::from_ref(&reading),
        &fem,
        fem2beam::validate::pairing::MATCH_MAC,
    )
    .unwrap();
    let pairs = &modal.modes;
    for p in pairs {
        eprintln!(
            "mode {}: built-up {:.4} Hz, beam mode {:?} {:?} Hz, error {:?}, MAC {:.4}",
            p.mode, p.built_up_hz, p.beam_mode, p.beam_hz, p.error, p.mac
        );
    }
    // Issue 5: the first four frequency errors under 2% with MAC above 0.95. All four pair
    // one to one with MAC above 0.99, with the measured shear stiffness (Timoshenko): +0.15%,
    // +0.12%, +1.52% and +0.57% (+1.06% and +0.48% before the QUAD4's residual bending
    // flexibility softened the built-up skins locally: the beam has no panel bending).
    // Mode 3, the second out-of-plane bending, was +2.12% (and
    // +5.8% without shear) while the shear stiffness took every element's measurement as
    // it came: measured per element it alternated with the rib positions, and the outliers
    // the reduction now sets aside (beyond three times the member's median) stiffened it.
    for p in pairs {
        assert_eq!(p.beam_mode, Some(p.mode), "{p:?}");
        assert!(p.mac > 0.99 && p.matched, "{p:?}");
        assert!(p.error.unwrap().abs() < 0.02, "{p:?}");
    }
    // Their sections move as rigid bodies: under 1% of each mode's motion on the grids the
    // nodes read is left by their rigid fits (docs/method.md, "Modes the sections do not
    // carry"; wingbox_stitched's, a box without ribs, leave 30% to 51%).
    for p in pairs {
        assert!(p.section_distortion < 0.01, "{p:?}");
    }
    // Every beam mode among the first four is matched, and the cross-MAC matrix is the
    // pairs' own.
    assert!(modal.unpaired_beam_modes.is_empty(), "{modal:?}");
    for p in pairs {
        assert_eq!(modal.cross_mac[p.mode - 1][p.mode - 1], p.mac);
    }
}

/// Issue 24: two built-up modes at close frequencies whose shapes are both nearest the
/// same beam mode. Best-MAC-per-mode pairing gives beam mode 1 to both; the one-to-one
/// pairing (greatest total MAC) gives the second its own beam mode and its own frequency
/// error. The shapes are built so that the MACs are, by hand, (a.b)^2/(|a|^2|b|^2):
/// MAC(f1, b1) = 0.9^2/(0.9^2+0.2^2) = 0.9529, MAC(f2, b1) = 0.85, MAC(f2, b2) =
/// cos^2(24.21 deg) = 0.8319, with b2 not orthogonal to b1 (beam modes are orthogonal in the mass, not in the plain dot
/// product over the nodes).
#[test]
fn two_built_up_modes_nearest_one_beam_mode_are_paired_one_to_one() {
    use fem2beam::validate::{cross_mac, mac, pair_modes};
    let b1 = vec![1.0, 0.0, 0.0];
    // b2 at 47 degrees to b1 in the same plane.
    let b2 = vec![47f64.to_radians().cos(), 47f64.to_radians().sin(), 0.0];
    let b3 = vec![0.0, 0.0, 1.0];
    let f1 = vec![0.9, -0.2, 0.0];
    // |f2| = 1 and f2 . b1 = x with x^2 = 0.85: f2 at 22.79 degrees to b1, 24.21 to b2.
    let x = 0.85f64.sqrt();
    let y = (1.0 - x * x).sqrt();
    let f2 = vec![x, y, 0.0];
    assert!((mac(&f1, &b1) - 0.81 / 0.85).abs() < 1e-12);
    assert!((mac(&f2, &b1) - 0.85).abs() < 1e-12);
    let m22 = (24.21f64.to_radians().cos()).powi(2);
    assert!((mac(&f2, &b2) - m22).abs() < 1e-4, "{}", mac(&f2, &b2));
    let cross = cross_mac(&[f1, f2], &[b1, b2, b3]);
    // Greedy would give beam mode 1 to both.
    assert!(cross[0][0] > cross[0][1] && cross[1][0] > cross[1][1]);
    let (pairs, unpaired) = pair_modes(&cross, &[10.0, 10.4], &[10.1, 10.6, 30.0], 0.8);
    assert_eq!(pairs[0].beam_mode, Some(1));
    assert_eq!(pairs[1].beam_mode, Some(2));
    assert!(pairs.iter().all(|p| p.matched));
    assert!((pairs[0].error.unwrap() - 0.01).abs() < 1e-12);
    assert!((pairs[1].error.unwrap() - 0.2 / 10.4).abs() < 1e-12);
    assert!(unpaired.is_empty());
    // With a stricter match MAC the second pair is no match: no frequency error, its best
    // candidates named, and its beam mode listed as unpaired.
    let (pairs, unpaired) = pair_modes(&cross, &[10.0, 10.4], &[10.1, 10.6, 30.0], 0.845);
    assert!(!pairs[1].matched && pairs[1].error.is_none());
    assert_eq!(pairs[1].candidates[0].beam_mode, 1);
    assert_eq!(pairs[1].candidates[1].beam_mode, 2);
    assert_eq!(unpaired.len(), 1);
    assert_eq!(unpaired[0].beam_mode, 2);
}

/// box_beam read as one element (`stations = [[0.0, 2000.0]]`): one moving node, six numbers
/// for four modes, and the validation says that its MACs cannot tell modes apart (measured
/// here: every MAC 1.00 while the third mode is 35% off). The sample's own 11 nodes (60 free
/// components) are not warned about.
#[test]
fn too_few_nodes_for_the_modes_is_said() {
    let dir = tempfile::tempdir().unwrap();
    let sample = common::sample("box_beam");
    let recipe = std::fs::read_to_string(sample.join("fem2beam.toml"))
        .unwrap()
        .replace(
            "deck = \"box_beam.bdf\"",
            &format!("deck = {:?}", sample.join("box_beam.bdf").to_str().unwrap()),
        );
    assert!(recipe.contains("nodes = [11, 21, 41]"), "{recipe}");
    let run = |text: &str, name: &str| -> String {
        let path = dir.path().join(format!("{name}.toml"));
        std::fs::write(&path, text).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"))
            .args(["validate", path.to_str().unwrap(), "--out"])
            .arg(dir.path().join(name))
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0));
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let one = run(
        &recipe.replace("nodes = [11, 21, 41]", "stations = [[0.0, 2000.0]]"),
        "one",
    );
    assert!(
        one.contains(
            "node set 2: the beam's nodes have 6 free components for the 4 modes compared"
        ),
        "{one}"
    );
    let eleven = run(
        &recipe.replace("nodes = [11, 21, 41]", "nodes = [11]"),
        "eleven",
    );
    assert!(!eleven.contains("free components"), "{eleven}");
}
