//! The reduction on the box_beam sample against thin-walled beam theory, and the slices'
//! inertia against the grid point weight generator's totals.
//!
//! Thin-walled theory for the midline section b x h = 200 x 100, skins t1 = 2, webs t2 = 3,
//! E = 7e4, nu = 0.3 (G = E / 2.6):
//!   EA = E (2 b t1 + 2 h t2)
//!   GJ = G 4 (b h)^2 / (2 b / t1 + 2 h / t2)               (Bredt-Batho)
//!   EI out of plane (about e2) = E (2 b t1 (h/2)^2 + 2 t2 h^3 / 12)
//!   EI in plane (about e3)     = E (2 t1 b^3 / 12 + 2 h t2 (b/2)^2)

mod common;

use fem2beam::bdf::{read_deck, ReadOptions};
use fem2beam::fem::mass::lumped_mass;
use fem2beam::fem::mass_properties::grid_point_weight;
use fem2beam::fem::solve::assemble;
use fem2beam::reduce::inertia::inertia_of;
use fem2beam::reduce::reading::{node_grids, NodeReading};
use fem2beam::reduce::recipe::Interpolation;
use fem2beam::reduce::recipe::TipChoice;
use fem2beam::reduce::slices::grid_slices;
use fem2beam::reduce::stiffness::{node_fits, section_stiffness, solve_tip_cases};
use fem2beam::reduce::tip::{find_tip, TipRequest};
use fem2beam::reduce::{Layout, ReferenceAxis};
use nalgebra::{Matrix3, Vector3};

fn deck() -> fem2beam::bdf::Deck {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("nastran_samples/box_beam/box_beam.bdf");
    let r = read_deck(&path, &ReadOptions::default());
    assert!(r.is_usable());
    r.deck
}

#[test]
fn box_beam_stiffness_matches_thin_walled_theory() {
    // Read over slices (the dissertation's RBE3 regions) and over the sections either side
    // of each node (the default on a mesh built of sections).
    assert_eq!(
        thin_walled_check(Layout::Even(21), Interpolation::Slice),
        16
    );
    assert_eq!(
        thin_walled_check(Layout::Even(21), Interpolation::Sections),
        16
    );
}

/// Explicit, uneven stations (fine near the ends, every rib in between, one mid-bay node):
/// the same theory holds element by element, whatever the element's length.
#[test]
fn box_beam_stiffness_at_explicit_stations_matches_thin_walled_theory() {
    let stations = vec![
        0.0, 50.0, 150.0, 200.0, 400.0, 600.0, 700.0, 800.0, 1000.0, 1200.0, 1400.0, 1600.0,
        1800.0, 1900.0, 1950.0, 2000.0,
    ];
    for how in [Interpolation::Slice, Interpolation::Sections] {
        assert_eq!(
            thin_walled_check(Layout::Stations(stations.clone()), how),
            10
        );
    }
}

/// Checks every element wholly beyond one box depth from the root and the tip against
/// thin-walled theory; returns how many it checked.
fn thin_walled_check(layout: Layout, interpolation: Interpolation) -> usize {
    let d = deck();
    let a = assemble(&d, 1).unwrap();
    let axis =
        ReferenceAxis::new(Vector3::zeros(), Vector3::new(2000.0, 0.0, 0.0), &layout).unwrap();
    let reading = NodeReading {
        interpolation,
        ..NodeReading::all(d.grids.len())
    };
    let (slices, used) = node_grids(&d, &axis, &reading).unwrap();
    assert_eq!(used, interpolation);
    let owned = vec![true; d.grids.len()];
    let tip = find_tip(
        &d,
        &TipRequest {
            axis: &axis,
            owned: &owned,
            selected: &owned,
            choice: TipChoice::Auto,
            grid: None,
        },
    )
    .unwrap();
    let tips = solve_tip_cases(&d, &a, &axis, tip, (None, None)).unwrap();
    let fits = node_fits(&d, &axis, &slices).unwrap();
    let k = section_stiffness(&a, &axis, &fits, &tips).unwrap();
    let theory = common::thin_walled_box(200.0, 100.0, 2.0, 3.0, 7.0e4);
    let names = ["EA", "GJ", "EI out of plane", "EI in plane"];
    let mut checked = 0;
    for el in &k {
        eprintln!(
            "station {:6.0}: EA {:.4} GJ {:.4} EI out {:.4} EI in {:.4} asymmetry {:.1e}",
            el.station,
            el.k[(0, 0)] / theory[0],
            el.k[(1, 1)] / theory[1],
            el.k[(2, 2)] / theory[2],
            el.k[(3, 3)] / theory[3],
            el.asymmetry
        );
    }
    for el in &k {
        // Elements lying wholly more than one box depth (h) from the root and the tip
        // (issue 4). The element [100, 200], whose root end sits at one depth, is 2.4% stiff
        // in out-of-plane bending: the clamped root restrains warping and Poisson
        // contraction, which thin-walled theory leaves free.
        let h = 100.0;
        if el.station - el.length / 2.0 <= h || el.station + el.length / 2.0 >= 2000.0 - h {
            continue;
        }
        checked += 1;
        for i in 0..4 {
            let r = el.k[(i, i)] / theory[i];
            assert!(
                (r - 1.0).abs() < 0.02,
                "station {}: {} ratio {r}",
                el.station,
                names[i]
            );
            for j in 0..4 {
                if i != j {
                    let c = el.k[(i, j)].abs() / (el.k[(i, i)] * el.k[(j, j)]).sqrt();
                    assert!(
                        c < 0.01,
                        "station {}: coupling k{}{} = {c} of the diagonal",
                        el.station,
                        i + 1,
                        j + 1
                    );
                }
            }
        }
        assert!(
            el.asymmetry < 0.01,
            "station {}: asymmetry {}",
            el.station,
            el.asymmetry
        );
    }
    checked
}

#[test]
fn slice_inertias_add_up_to_the_whole() {
    let d = deck();
    let axis =
        ReferenceAxis::straight(Vector3::zeros(), Vector3::new(2000.0, 0.0, 0.0), 21).unwrap();
    slices_add_up(&d, &axis);
}

/// Issue 4: on every corpus deck that has mass, the slices of an axis along the deck's
/// longest extent (20 nodes through the middle of its bounding box) reproduce the grid point
/// weight generator's mass, CG and inertia, which tests/mass_properties.rs checks against
/// each deck's published GPWG output.
#[test]
fn slice_inertias_add_up_on_the_corpus_decks() {
    for rel in [
        "wingbox_stitched/wingbox_stitched_together-000.bdf",
        "bwb/bwb_saero_trim.bdf",
        "freedlm/freedlm.bdf",
        "wing_b1_nx/wing_b1.bdf",
        "bah_stick/bah_plane.bdf",
    ] {
        let Some(dir) = common::corpus(rel) else {
            return;
        };
        let r = read_deck(&dir.join(rel), &ReadOptions::default());
        assert!(r.is_usable(), "{rel}");
        let x = &r.deck.frames.grid_basic;
        let lo = x.iter().fold(Vector3::repeat(f64::MAX), |a, p| a.inf(p));
        let hi = x.iter().fold(Vector3::repeat(f64::MIN), |a, p| a.sup(p));
        let c = (lo + hi) / 2.0;
        let k = (hi - lo).imax();
        let mut start = c;
        let mut end = c;
        start[k] = lo[k];
        end[k] = hi[k];
        let axis = ReferenceAxis::straight(start, end, 20).unwrap();
        eprintln!(
            "{rel}: axis along basic {} over {:.4}",
            k + 1,
            hi[k] - lo[k]
        );
        slices_add_up(&r.deck, &axis);
    }
}

/// The slices of `axis` hold every grid once, and their masses, CGs and inertias (moved by the
/// parallel-axis theorem) give the whole deck's to 1e-9. The slices take the lumped mass
/// (as the reduction does, [`fem2beam::fem::mass::lumped_only`]) also where the deck asks
/// for coupled mass (bwb's PARAM COUPMASS).
fn slices_add_up(d: &fem2beam::bdf::Deck, axis: &ReferenceAxis) {
    let m = fem2beam::fem::mass::lumped_only(d).unwrap();
    let total = grid_point_weight(d, &m);
    let slices = grid_slices(d, axis, &vec![true; d.grids.len()]);
    let weight: f64 = slices.iter().flatten().map(|&(_, w)| w).sum();
    assert!(
        (weight - d.grids.len() as f64).abs() < 1e-9,
        "every grid counted once in all"
    );
    let parts: Vec<_> = slices.iter().map(|s| inertia_of(d, &m, s, axis)).collect();
    let mass: f64 = parts.iter().map(|p| p.mass).sum();
    assert!(
        (mass - total.total()).abs() < 1e-9 * total.total(),
        "{mass} vs {}",
        total.total()
    );
    let cg: Vector3<f64> = parts.iter().map(|p| p.cg * p.mass).sum::<Vector3<f64>>() / mass;
    let want_cg = Vector3::from(total.cg);
    // CG to 1e-9 of the deck's extent (a CG near the origin has no relative scale).
    let extent = axis.length();
    assert!((cg - want_cg).norm() < 1e-9 * extent, "{cg} vs {want_cg}");
    // Parallel axis: the slices' inertias moved to the overall CG give the whole.
    let mut i = Matrix3::zeros();
    for p in &parts {
        let c = p.cg - cg;
        i +=
            p.inertia_basic + p.mass * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
    }
    let want = Matrix3::from_fn(|r, c| total.inertia_cg[r][c]);
    assert!((i - want).norm() < 1e-9 * want.norm(), "{i} vs {want}");
}

#[test]
fn crowded_slices_are_warned_about() {
    use fem2beam::reduce::model::{member_tip_cases, reduce_member};
    use fem2beam::reduce::recipe::MemberRecipe;
    let d = deck();
    let a = assemble(&d, 1).unwrap();
    let m = lumped_mass(&d).unwrap();
    let member = MemberRecipe {
        name: "beam".into(),
        start: [0.0; 3],
        end: [2000.0, 0.0, 0.0],
        nodes: Default::default(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let owned = vec![true; d.grids.len()];
    let tips = member_tip_cases(&d, &a, &member, &owned).unwrap();
    // Elements are 50 long: 41 nodes (spacing 50) hold a full column per slice: no warning.
    assert!(reduce_member(&d, &a, &m, &member, &owned, &tips, 41)
        .unwrap()
        .warnings
        .is_empty());
    // Crowded sets: each node reads the two sections either side of it, and the reduction
    // runs and warns (the dissertation's 40-node X-56A set, Section 2.3.2). The elements'
    // stiffness then spikes (box_beam: EI out of plane 0.83 to 1.15 of the uncrowded 41-node
    // set's), but the flexibility still adds up: sum(l / EI) over the span within 0.5% of the
    // 41-node set's, which thin-walled theory checks above.
    let compliance = |r: &fem2beam::reduce::model::ReducedMember| -> f64 {
        r.stiffness.iter().map(|e| e.length / e.k[(2, 2)]).sum()
    };
    let base = reduce_member(&d, &a, &m, &member, &owned, &tips, 41).unwrap();
    for n in [43, 44, 61, 81] {
        let r = reduce_member(&d, &a, &m, &member, &owned, &tips, n).expect("crowded runs");
        let w = r.warnings.join("\n");
        assert!(w.contains("less than one full column"), "{n}: {w}");
        assert!(w.contains("two sections either side"), "{n}: {w}");
        let ratio = compliance(&r) / compliance(&base);
        assert!(
            (ratio - 1.0).abs() < 0.005,
            "{n} nodes: compliance ratio {ratio}"
        );
    }
    // Read over slices (the dissertation's RBE3 regions), a spacing below the element width
    // on this regular mesh leaves some pair of neighbouring nodes with the same grids, or a
    // node with none: the reduction refuses, and says that the slices are crowded.
    let sliced = MemberRecipe {
        interpolation: fem2beam::reduce::recipe::Interpolation::Slice,
        ..member.clone()
    };
    for n in [43, 44, 61, 81] {
        let e = reduce_member(&d, &a, &m, &sliced, &owned, &tips, n)
            .err()
            .expect("crowded");
        let msg = e.to_string();
        assert!(msg.contains("less than one full column"), "{n}: {msg}");
        assert!(
            msg.contains("see the same structure") || msg.contains("has no grids in its slice"),
            "{n}: {msg}"
        );
    }
}

#[test]
fn two_members_split_the_structure_and_its_mass() {
    use fem2beam::reduce::model::{member_tip_cases, reduce_member};
    use fem2beam::reduce::ownership::owned_grids;
    use fem2beam::reduce::recipe::MemberRecipe;
    // The box cut at x = 1000 into two collinear members: each owns the grids nearest its
    // axis (the section at 1000 goes to the first), carries its own tip cases, and its
    // interior matches thin-walled theory as the whole beam does.
    let d = deck();
    let a = assemble(&d, 1).unwrap();
    let m = lumped_mass(&d).unwrap();
    let inner = MemberRecipe {
        name: "inner".into(),
        start: [0.0; 3],
        end: [1000.0, 0.0, 0.0],
        nodes: Default::default(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let outer = MemberRecipe {
        name: "outer".into(),
        start: [1000.0, 0.0, 0.0],
        end: [2000.0, 0.0, 0.0],
        nodes: Default::default(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let axes: Vec<ReferenceAxis> = [&inner, &outer]
        .iter()
        .map(|r| ReferenceAxis::straight(Vector3::from(r.start), Vector3::from(r.end), 2).unwrap())
        .collect();
    let owners = owned_grids(&d, &axes, &[]);
    assert_eq!(
        owners[0]
            .iter()
            .zip(&owners[1])
            .filter(|(a, b)| **a == **b)
            .count(),
        0,
        "each grid has one owner"
    );
    let total = grid_point_weight(&d, &m).total();
    let mut mass = 0.0;
    let ea = 7.0e4 * (2.0 * 200.0 * 2.0 + 2.0 * 100.0 * 3.0);
    let mut members = Vec::new();
    for (member, owned) in [(&inner, &owners[0]), (&outer, &owners[1])] {
        let tips = member_tip_cases(&d, &a, member, owned).unwrap();
        let r = reduce_member(&d, &a, &m, member, owned, &tips, 11).unwrap();
        mass += r.member.inertia.iter().map(|i| i.mass).sum::<f64>();
        members.push(r.member.clone());
        // Interior elements (more than one box depth from either end of the member).
        for el in r
            .stiffness
            .iter()
            .filter(|e| e.station - e.length / 2.0 > 100.0 && e.station + e.length / 2.0 < 900.0)
        {
            assert!(
                (el.k[(0, 0)] / ea - 1.0).abs() < 0.015,
                "{}: station {} EA ratio {}",
                member.name,
                el.station,
                el.k[(0, 0)] / ea
            );
        }
    }
    assert!((mass - total).abs() < 1e-9 * total, "{mass} vs {total}");

    // Joined, the outer member's root is tied to the inner member's tip, and the two carry a
    // tip load as the whole box reduced as one member does, within 2%: the split adds a pair
    // of end elements at x = 1000, fitted to their end plane, which run stiff in bending as
    // the root's does (0.8-2.4%, box_beam_stiffness_matches_thin_walled_theory). Measured
    // 1.0% stiffer.
    let header = || {
        fem2beam_converters::Header::new(fem2beam_converters::Provenance {
            deck: "box_beam.bdf".into(),
            recipe: None,
            fem2beam_version: "test".into(),
            units: "N, mm, t, s".into(),
        })
    };
    // Attached to the inner member (`attach`), the outer one is tied to its nearest node by a
    // rigid link, a lever of zero here, which a measured attachment spring would replace.
    let attached = fem2beam::reduce::model::join_members(
        header(),
        members.clone(),
        &[None, Some("inner".into())],
    );
    let joined = fem2beam::reduce::model::join_members(header(), members.clone(), &[]);
    use fem2beam_converters::beam_model::Constraint;
    assert_eq!(
        joined.constraints,
        vec![
            Constraint::Clamped { node: 1 },
            Constraint::ClampedRelative { node: 12, to: 11 }
        ]
    );
    assert_eq!(
        attached.constraints[1],
        Constraint::Rigid { node: 12, to: 11 }
    );
    assert!(
        fem2beam::reduce::model::lever_warnings(&attached, &[None, Some("inner".into())])
            .is_empty()
    );
    // Moved 3000 mm away from the inner member's tip, farther than it is long: said.
    let mut far = members.clone();
    for n in &mut far[1].nodes {
        n.position[1] += 3000.0;
    }
    let hosts = [None, Some("inner".into())];
    let far = fem2beam::reduce::model::join_members(header(), far, &hosts);
    let said = fem2beam::reduce::model::lever_warnings(&far, &hosts);
    assert!(
        said.len() == 1 && said[0].contains("member outer: its root is tied to node 11 of inner, 3.0000e3 away, farther than the member is long (1.0000e3)"),
        "{said:?}"
    );
    let whole = MemberRecipe {
        name: "whole".into(),
        start: [0.0; 3],
        end: [2000.0, 0.0, 0.0],
        nodes: Default::default(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let all = vec![true; d.grids.len()];
    let tips = member_tip_cases(&d, &a, &whole, &all).unwrap();
    let one = reduce_member(&d, &a, &m, &whole, &all, &tips, 21).unwrap();
    let one = fem2beam::reduce::model::join_members(header(), vec![one.member], &[]);
    let load = [0.0, 0.0, 1000.0, 0.0, 0.0, 0.0];
    let w_joined = fem2beam::beam::statics::solve(&joined, &[(22, load)])
        .unwrap()
        .at(22)
        .unwrap()[2];
    let w_one = fem2beam::beam::statics::solve(&one, &[(21, load)])
        .unwrap()
        .at(21)
        .unwrap()[2];
    eprintln!("tip deflection: joined {w_joined:.6e}, one member {w_one:.6e}");
    assert!(
        (w_joined / w_one - 1.0).abs() < 0.02,
        "{w_joined} vs {w_one}"
    );
}

#[test]
fn shear_stiffness_is_measured_unless_the_recipe_says_no() {
    use fem2beam::reduce::model::{member_tip_cases, reduce_member};
    use fem2beam::reduce::recipe::MemberRecipe;
    let d = deck();
    let a = assemble(&d, 1).unwrap();
    let m = lumped_mass(&d).unwrap();
    let all = vec![true; d.grids.len()];
    let mut member = MemberRecipe {
        name: "beam".into(),
        start: [0.0; 3],
        end: [2000.0, 0.0, 0.0],
        nodes: Default::default(),
        pids: None,
        shear: true,
        ..Default::default()
    };
    let tips = member_tip_cases(&d, &a, &member, &all).unwrap();
    let r = reduce_member(&d, &a, &m, &member, &all, &tips, 21).unwrap();
    // Every element has a positive shear stiffness. Its harmonic mean along the span
    // (measured 1.44e7 N for vertical shear) lies between the thin-walled value with free
    // warping (the energy of the shear flow, 9.8e6 N by hand) and the webs alone at full
    // G A (1.6e7 N); the ribs every 200 mm hold the section's shape. Neither is a bound, so
    // this checks sign and order of magnitude only; what the value is worth shows in the tip
    // deflections against the built-up model (tests/validate.rs).
    let ga3: Vec<f64> = r
        .member
        .elements
        .iter()
        .map(|e| e.shear.unwrap()[1])
        .collect();
    let harmonic = ga3.len() as f64 / ga3.iter().map(|g| 1.0 / g).sum::<f64>();
    eprintln!("GA3 harmonic mean {harmonic:.4e}");
    assert!(harmonic > 5e6 && harmonic < 5e7, "{harmonic}");
    member.shear = false;
    let r = reduce_member(&d, &a, &m, &member, &all, &tips, 21).unwrap();
    assert!(r.member.elements.iter().all(|e| e.shear.is_none()));
}

#[test]
fn selections_narrow_the_interpolation_and_chord_fraction_finds_the_box() {
    use fem2beam::reduce::recipe::MemberRecipe;
    use fem2beam::reduce::selection::interpolated_grids;
    let d = deck();
    let axis =
        ReferenceAxis::straight(Vector3::zeros(), Vector3::new(2000.0, 0.0, 0.0), 2).unwrap();
    let all = vec![true; d.grids.len()];
    let x = &d.frames.grid_basic;
    // A chordwise band: e2 is basic Y for this axis.
    let m = MemberRecipe {
        band: Some([-50.0, 50.0]),
        ..Default::default()
    };
    let keep = interpolated_grids(&d, &m, &axis, &all);
    assert!(keep.iter().any(|&k| k));
    for (g, &k) in keep.iter().enumerate() {
        assert_eq!(k, x[g].y.abs() <= 50.0, "grid {}", d.grids.items[g].id);
    }
    // Elements by id: CQUAD4 1 alone gives its four grids.
    let m = MemberRecipe {
        eids: Some(vec![1]),
        ..Default::default()
    };
    assert_eq!(
        interpolated_grids(&d, &m, &axis, &all)
            .iter()
            .filter(|&&k| k)
            .count(),
        4
    );

    // The swept wing's axis given on its 28% chord line (12% of the chord ahead of the box
    // centre), placed at mid-box (half-way between the spars, which are the structure's
    // edges at the root: 40% of the chord) by chord_fraction: its root lands on the box
    // centre line the generator wrote, at (400, 0, 0) (tools/make_swept_wing.py). Its tip
    // does not: there the winglet's root section lies within an element of the wing's, and
    // the wing, its axis not yet in place, owns some of it; the recipe documents that an end
    // at a joint must be given on the intended axis.
    let dir = tempfile::tempdir().unwrap();
    let deck_path = common::sample("swept_wing/swept_wing.bdf");
    let (c, s) = (27f64.to_radians().cos(), 27f64.to_radians().sin());
    let root_le = [400.0 - 120.0 * c, 120.0 * s, 0.0];
    let tip_le = [
        1761.9714992186402 - 60.0 * c,
        2673.0195725651038 + 60.0 * s,
        0.0,
    ];
    // With the winglet as its own member, as in the sample's recipe: otherwise the wing
    // would own the winglet and its end section would be the winglet's tip.
    let text = format!(
        "deck = {:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"wing\"\nstart = {:?}\nend = {:?}\nnodes = [10]\nchord_fraction = 0.5\n[[member]]\nname = \"winglet\"\nstart = [1761.9714992186402, 2673.0195725651038, 0.0]\nend = [1904.9785066365976, 2953.68662768444, 545.5960043841964]\nnodes = [4]\n",
        deck_path.display().to_string(),
        root_le,
        tip_le
    );
    let recipe = dir.path().join("r.toml");
    std::fs::write(&recipe, text).unwrap();
    let p = fem2beam::reduce::prepare::prepare(&recipe).ok().unwrap();
    let m = &p.recipe.members[0];
    for (k, want) in [400.0, 0.0, 0.0].iter().enumerate() {
        assert!((m.start[k] - want).abs() < 1e-6, "{:?}", m.start);
    }

    // box_beam with both ends given 30 mm toward the leading edge (+Y): chord_fraction 0.5
    // puts them back on the centre line, between the webs at y = -100 and 100.
    let text = format!(
        "deck = {:?}\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 30.0, 0.0]\nend = [2000.0, 30.0, 0.0]\nnodes = [11]\nchord_fraction = 0.5\n",
        common::sample("box_beam/box_beam.bdf").display().to_string()
    );
    std::fs::write(&recipe, text).unwrap();
    let p = fem2beam::reduce::prepare::prepare(&recipe).ok().unwrap();
    let m = &p.recipe.members[0];
    assert!(
        m.start[1].abs() < 1e-9 && m.end[1].abs() < 1e-9,
        "{:?} {:?}",
        m.start,
        m.end
    );
    assert!((m.end[0] - 2000.0).abs() < 1e-9 && m.start[2].abs() < 1e-9);
}

/// Explicit stations in a recipe: either counts or stations, increasing, from the root to
/// the tip; two node sets may not share a name.
#[test]
fn recipe_stations_are_checked() {
    use fem2beam::reduce::recipe::Recipe;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.toml");
    let read = |member: &str| {
        let text = format!(
            "deck = \"d.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"wing\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\n{member}\n"
        );
        std::fs::write(&path, text).unwrap();
        Recipe::read(&path)
    };
    let r = read("stations = [[0.0, 500.0, 2000.0], [0.0, 100.0, 900.0, 2000.0]]").unwrap();
    let sets = r.node_sets(None);
    assert_eq!(
        sets.iter().map(|s| s.name()).collect::<Vec<_>>(),
        ["3", "4"]
    );
    assert_eq!(
        sets[1].layouts[0],
        Layout::Stations(vec![0.0, 100.0, 900.0, 2000.0])
    );
    let e = read("nodes = [5]\nstations = [[0.0, 500.0, 2000.0]]").unwrap_err();
    assert!(e.contains("either `nodes`"), "{e}");
    let e = read("stations = [[0.0, 900.0, 500.0, 2000.0]]").unwrap_err();
    assert!(e.contains("increasing"), "{e}");
    let e = read("stations = [[0.0, 500.0, 2000.0], [0.0, 700.0, 2000.0]]").unwrap_err();
    assert!(
        e.contains("node sets 1 and 2 both have the counts 3"),
        "{e}"
    );
    // A polyline: stations split at its vertices, which they must list; counts shared out.
    let read_poly = |rest: &str| {
        let text = format!(
            "deck = \"d.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"wing\"\npoints = [[0.0, 0.0, 0.0], [1000.0, 0.0, 0.0], [1000.0, 500.0, 0.0]]\n{rest}\n"
        );
        std::fs::write(&path, text).unwrap();
        Recipe::read(&path)
    };
    let r = read_poly("stations = [[0.0, 400.0, 1000.0, 1200.0, 1500.0]]").unwrap();
    let names: Vec<&str> = r.members.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["wing.1", "wing.2"]);
    assert_eq!(r.members[1].stations, [vec![0.0, 200.0, 500.0]]);
    assert_eq!(r.members[1].start, [1000.0, 0.0, 0.0]);
    let r = read_poly("nodes = [16]").unwrap();
    assert_eq!(
        (
            r.members[0].nodes.counts()[0],
            r.members[1].nodes.counts()[0]
        ),
        (11, 6)
    );
    let e = read_poly("stations = [[0.0, 400.0, 1200.0, 1500.0]]").unwrap_err();
    assert!(e.contains("must list every vertex"), "{e}");
    let e = read_poly("nodes = [4]").unwrap_err();
    assert!(e.contains("two elements"), "{e}");
    // An attached member names a member listed above it (a polyline's name stands for its
    // segments) and takes no root of its own.
    let fin = |rest: &str| {
        read_poly(&format!(
            "nodes = [16]\n[[member]]\nname = \"fin\"\nstart = [500.0, 0.0, 50.0]\nend = [600.0, 0.0, 450.0]\nnodes = [5]\n{rest}"
        ))
    };
    let r = fin("attach = \"wing\"").unwrap();
    assert_eq!(r.members[2].attach.as_deref(), Some("wing"));
    assert!(r.members[2].is_part_of("fin") && r.members[0].is_part_of("wing"));
    assert!(!r.members[0].is_part_of("win") && !r.members[0].is_part_of("wing.1.1"));
    let e = fin("attach = \"tail\"").unwrap_err();
    assert!(
        e.contains(
            "member fin: attach = \"tail\": no member of that name is listed before this one"
        ),
        "{e}"
    );
    let e = fin("attach = \"fin\"").unwrap_err();
    assert!(e.contains("no member of that name is listed before"), "{e}");
    let e = fin("attach = \"wing\"\nroot = \"clamp\"").unwrap_err();
    assert!(e.contains("give no `root` with `attach`"), "{e}");
    // The ends must be the axis's own (within 1e-3 of the length).
    let axis = |s: Vec<f64>| {
        ReferenceAxis::new(
            Vector3::zeros(),
            Vector3::new(2000.0, 0.0, 0.0),
            &Layout::Stations(s),
        )
    };
    let e = axis(vec![0.0, 500.0, 1900.0]).unwrap_err();
    assert!(e.contains("to the tip (2000"), "{e}");
    let a = axis(vec![0.0, 500.0, 1999.5]).unwrap();
    assert_eq!(a.nodes[2], Vector3::new(2000.0, 0.0, 0.0));
}

/// The deck's own reference axis: RBE3s in a bulk-data file beside the deck, one per 100 mm
/// station of box_beam, each over the grids of its section. Their reference grids become the
/// nodes and their independent grids what each node reads: the same reading as 21 explicit
/// stations over sections, so the same stiffness to round-off, and thin-walled theory's.
#[test]
fn a_deck_rbe3_axis_gives_the_nodes_and_their_reading() {
    use fem2beam::reduce::model::{member_reading, member_tip_cases, reduce_member};
    use fem2beam::reduce::prepare::{prepare, PrepareError};
    let d = deck();
    let dir = tempfile::tempdir().unwrap();
    let mut axis = String::from("$ RBE3 reference axis of box_beam, every 100 mm\n");
    for k in 0..21 {
        let s = 100.0 * k as f64;
        let section: Vec<String> = d
            .grids
            .items
            .iter()
            .zip(&d.frames.grid_basic)
            .filter(|(_, x)| (x.x - s).abs() < 1e-6)
            .map(|(g, _)| g.id.to_string())
            .collect();
        axis += &format!("GRID,{},,{s:.1},0.,0.\n", 99001 + k);
        axis += &format!(
            "RBE3,{},,{},123456,1.0,123,{}\n",
            9001 + k,
            99001 + k,
            section.join(",")
        );
    }
    std::fs::write(dir.path().join("axis.bdf"), axis).unwrap();
    let deck_path = common::sample("box_beam/box_beam.bdf")
        .display()
        .to_string();
    let recipe = |member: &str| {
        let path = dir.path().join("r.toml");
        let text = format!(
            "deck = {deck_path:?}\nunits = \"N, mm, t, s\"\nbulk = [\"axis.bdf\"]\n[[member]]\nname = \"beam\"\n{member}\n"
        );
        std::fs::write(&path, text).unwrap();
        prepare(&path)
    };
    let reduced = |member: &str| {
        let p = match recipe(member) {
            Ok(p) => p,
            Err(PrepareError::Recipe(m)) => panic!("{m}"),
            Err(_) => panic!("deck or model"),
        };
        let (deck, a, mass) = (&p.reading.deck, &p.assembled, &p.mass);
        let m = &p.recipe.members[0];
        let tips = member_tip_cases(deck, a, m, &p.owners[0]).unwrap();
        let layout = p.recipe.node_sets(None)[0].layouts[0].clone();
        let reading = member_reading(deck, m, &p.axes[0], &p.owners[0]);
        (
            reduce_member(deck, a, mass, m, &p.owners[0], &tips, layout).unwrap(),
            reading,
        )
    };
    let (own, reading) = reduced("rbe3 = [9001, 9021]");
    assert_eq!(own.interpolation, Interpolation::Rbe3);
    assert_eq!(reading.rbe3.as_ref().map(Vec::len), Some(21));
    let stations: Vec<String> = (0..21).map(|k| format!("{}.0", 100 * k)).collect();
    let (sections, _) = reduced(&format!(
        "start = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nstations = [[{}]]\ninterpolation = \"sections\"",
        stations.join(", ")
    ));
    assert_eq!(own.member.nodes.len(), 21);
    let e = 7.0e4f64;
    let ei_out = e * (2.0 * 200.0 * 2.0 * 50.0f64.powi(2) + 2.0 * 3.0 * 100.0f64.powi(3) / 12.0);
    for (a, b) in own.stiffness.iter().zip(&sections.stiffness) {
        assert!(
            (a.k - b.k).norm() < 1e-9 * b.k.norm(),
            "station {}",
            a.station
        );
        if a.station > 150.0 && a.station < 1850.0 {
            assert!(
                (a.k[(2, 2)] / ei_out - 1.0).abs() < 0.02,
                "station {}",
                a.station
            );
        }
    }
    // An RBE3 off the line, and ids that hold no RBE3: errors naming them.
    let text = std::fs::read_to_string(dir.path().join("axis.bdf")).unwrap();
    std::fs::write(
        dir.path().join("axis.bdf"),
        text.replace("GRID,99011,,1000.0,0.,0.", "GRID,99011,,1000.0,40.,0."),
    )
    .unwrap();
    let err = |member: &str| match recipe(member) {
        Err(PrepareError::Recipe(m)) => m,
        _ => panic!("accepted {member}"),
    };
    let m = err("rbe3 = [9001, 9021]");
    assert!(m.contains("RBE3 9011") && m.contains("off the line"), "{m}");
    let m = err("rbe3 = [5, 7]");
    assert!(m.contains("hold 0 RBE3s"), "{m}");
}

/// A polyline member is one straight member per segment, tied at the vertices: on
/// swept_wing, a polyline from the wing root through the wing tip to the winglet tip with 14
/// nodes gives the beam model of the two-member recipe with 12 and 3 nodes (13 elements
/// shared out by length, 3000 and 630 mm), to round-off. On box_beam a polyline through
/// x = 1000 keeps every element beyond one box depth from the root, the vertex and the tip
/// within 2% of thin-walled bending theory.
#[test]
fn a_polyline_member_reduces_as_its_segments() {
    use fem2beam::reduce::model::{join_members, member_tip_cases, reduce_member};
    use fem2beam::reduce::prepare::{prepare, PrepareError};
    let dir = tempfile::tempdir().unwrap();
    let reduce = |deck: &str, members: &str| {
        let path = dir.path().join("r.toml");
        std::fs::write(
            &path,
            format!("deck = {deck:?}\nunits = \"N, mm, t, s\"\n{members}"),
        )
        .unwrap();
        let p = match prepare(&path) {
            Ok(p) => p,
            Err(PrepareError::Recipe(m)) => panic!("{m}"),
            Err(_) => panic!("deck or model"),
        };
        let (deck, a, mass) = (&p.reading.deck, &p.assembled, &p.mass);
        let set = &p.recipe.node_sets(None)[0];
        let mut out = Vec::new();
        for (mi, m) in p.recipe.members.iter().enumerate() {
            let tips = member_tip_cases(deck, a, m, &p.owners[mi]).unwrap();
            let layout = set.layouts[mi].clone();
            out.push(reduce_member(deck, a, mass, m, &p.owners[mi], &tips, layout).unwrap());
        }
        let names: Vec<String> = p.recipe.members.iter().map(|m| m.name.clone()).collect();
        (names, out)
    };
    let sw = common::sample("swept_wing/swept_wing.bdf")
        .display()
        .to_string();
    let (root, tip, winglet) = (
        "[400.0, 0.0, 0.0]",
        "[1761.9714992186402, 2673.0195725651038, 0.0]",
        "[1904.9785066365976, 2953.68662768444, 545.5960043841964]",
    );
    let (names, poly) = reduce(
        &sw,
        &format!("[[member]]\nname = \"wing\"\npoints = [{root}, {tip}, {winglet}]\nnodes = [14]\npids = [1, 2, 3, 5, 6]\n"),
    );
    assert_eq!(names, ["wing.1", "wing.2"]);
    let (_, two) = reduce(
        &sw,
        &format!("[[member]]\nname = \"wing\"\nstart = {root}\nend = {tip}\nnodes = [12]\npids = [1, 2, 3, 5, 6]\n[[member]]\nname = \"winglet\"\nstart = {tip}\nend = {winglet}\nnodes = [3]\npids = [1, 2, 3, 5, 6]\n"),
    );
    for (p, t) in poly.iter().zip(&two) {
        assert_eq!(p.stiffness.len(), t.stiffness.len());
        for (a, b) in p.stiffness.iter().zip(&t.stiffness) {
            assert!((a.k - b.k).norm() < 1e-9 * b.k.norm());
        }
    }
    let header = fem2beam_converters::Header::new(fem2beam_converters::Provenance {
        deck: sw.clone(),
        recipe: None,
        fem2beam_version: "test".into(),
        units: "N, mm, t, s".into(),
    });
    let model = join_members(header, poly.into_iter().map(|r| r.member).collect(), &[]);
    assert_eq!(
        model.constraints.len(),
        2,
        "the root clamped, the vertex tied"
    );

    let bb = common::sample("box_beam/box_beam.bdf")
        .display()
        .to_string();
    let (_, segs) = reduce(
        &bb,
        "[[member]]\nname = \"beam\"\npoints = [[0.0, 0.0, 0.0], [1000.0, 0.0, 0.0], [2000.0, 0.0, 0.0]]\nnodes = [21]\n",
    );
    let e = 7.0e4f64;
    let ei_out = e * (2.0 * 200.0 * 2.0 * 50.0f64.powi(2) + 2.0 * 3.0 * 100.0f64.powi(3) / 12.0);
    let mut checked = 0;
    for (k, seg) in segs.iter().enumerate() {
        assert_eq!(seg.member.nodes.len(), 11);
        for el in &seg.stiffness {
            let x = 1000.0 * k as f64 + el.station;
            let near = [0.0, 1000.0, 2000.0]
                .iter()
                .any(|v| (x - v).abs() < 100.0 + el.length / 2.0);
            if !near {
                checked += 1;
                let r = el.k[(2, 2)] / ei_out;
                assert!((r - 1.0).abs() < 0.02, "x {x}: EI ratio {r}");
            }
        }
    }
    assert_eq!(checked, 16);
}

/// A member's `up` sets its e3 (made normal to the axis): a wing spanning along basic Z with
/// its thickness roughly along Y gets e3 near +Y; an `up` along the axis cannot say which way
/// is up and is refused, and so is one that is not finite.
#[test]
fn up_sets_the_member_frame() {
    let (start, end) = (Vector3::zeros(), Vector3::new(0.0, 0.0, 13.8));
    let layout = Layout::Even(3);
    let axis =
        ReferenceAxis::oriented(start, end, &layout, Some(Vector3::new(0.3, 2.0, 0.5))).unwrap();
    // e3 is up less its part along e1, normalised; e2 = e3 x e1.
    let e3 = Vector3::new(0.3, 2.0, 0.0).normalize();
    let expected = [Vector3::z(), e3.cross(&Vector3::z()), e3];
    for (k, want) in expected.iter().enumerate() {
        assert!(
            (axis.e(k) - want).norm() < 1e-12,
            "e{}: {:?}",
            k + 1,
            axis.e(k)
        );
    }
    // Without up, an axis along Z takes e3 = -X (the fin's default).
    let fin = ReferenceAxis::new(start, end, &layout).unwrap();
    assert!((fin.e(2) + Vector3::x()).norm() < 1e-12);
    let err = ReferenceAxis::oriented(start, end, &layout, Some(Vector3::new(0.0, 0.0, -1.0)))
        .unwrap_err();
    assert!(err.contains("runs within 8 degrees of the axis"), "{err}");
    let err = ReferenceAxis::oriented(start, end, &layout, Some(Vector3::new(f64::NAN, 0.0, 1.0)))
        .unwrap_err();
    assert!(err.contains("finite"), "{err}");
}
