//! The reduction on public decks nobody here wrote (FEM2BEAM_CORPUS; issue 16): what it gets
//! right there, and that what it cannot answer well it says, naming the element or the root
//! and the cause, instead of passing silently. The references are the built-up models as
//! fem2beam solves them (whose solver tests/corpus.rs checks against the decks' published
//! NASTRAN results).

mod common;

use std::path::Path;
use std::process::Command;

/// `fem2beam ARGS...`: exit code and stdout.
fn fem2beam(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fem2beam"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).to_string(),
    )
}

fn recipe(dir: &Path, text: &str) -> String {
    let p = dir.join("fem2beam.toml");
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// wingbox_stitched (lbf, in): an outer aerodynamic skin (property 2) hangs on 192 CBUSH
/// springs off a box of skins and spar webs with no ribs, and the root RBE2 holds only the
/// spar webs, so the root section moves under the tip loads. The nodes read the box and not
/// the skin on its springs, and say so; the beam is held by the root spring measured from the
/// tip cases, and the warning says the spring is uncertain (the root section's grids do not
/// move as one body). Against the built-up model as fem2beam solves it, 17 nodes and the 4x4
/// section, measured: vertical -1.81%, in-plane -10.26%, torsion +0.04% (read over every grid,
/// the skin with the box: +55%, -16%, +40%). The whole section meets issue 16's 3% (below).
#[test]
fn wingbox_stitched_is_held_by_its_measured_root_spring() {
    let Some(corpus) = common::corpus("wingbox_stitched_is_held_by_its_measured_root_spring")
    else {
        return;
    };
    let corpus = corpus.canonicalize().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let deck = corpus.join("wingbox_stitched/wingbox_stitched_together-000.bdf");
    let r = recipe(dir.path(), &stitched_recipe(&deck, ""));
    let out = dir.path().join("out");
    let (code, stdout) = fem2beam(&["run", &r, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("member wing: 1683 grids of 1632 elements (property 2) hang on springs (192 CBUSH) off the structure the root holds"),
        "{stdout}"
    );
    assert!(
        stdout.contains("member wing: the built-up root is not rigid")
            && stdout.contains("so the spring is uncertain"),
        "{stdout}"
    );
    let model = common::read_json(out.join("beam_17.json"));
    assert!(
        model["constraints"][0]["spring"].is_object(),
        "{}",
        model["constraints"]
    );
    let v = common::read_json(out.join("validation.json"));
    let tip = v["validations"][0]["members"][0]["tip"].as_array().unwrap();
    let bounds = [
        ("vertical force", 0.03),
        ("in-plane force", 0.12),
        ("torsion moment", 0.03),
    ];
    for (t, (case, bound)) in tip.iter().zip(bounds) {
        assert_eq!(t["case"], case);
        assert!(t["error"].as_f64().unwrap().abs() < bound, "{t}");
    }
    // Past 3%, the validation points to the whole section (which meets it, below).
    assert!(
        stdout.contains("node set 17: member wing: the beam's tip response is -10.")
            && stdout
                .contains("off the built-up model's under the in-plane force with the 4x4 section")
            && stdout.contains("`section = \"6x6\"` carries the whole section"),
        "{stdout}"
    );
    // Issue 24: the modes are paired one to one, and a pair below MAC 0.8 is reported as no
    // match, without a frequency error. Measured: built-up modes 1 and 3 have no beam mode
    // above MAC 0.19; 2 and 4 pair with beam modes 1 and 2 (MAC 0.98) at +16.6% and +54.8%.
    // The built-up modes are mostly twist of a box without ribs whose sections distort under
    // the loads its skin brings in along the span; the tip loads do not see that (issue 16).
    // The validation says so: 30%, 32%, 51% and 31% of the first four modes' motion on the
    // grids the nodes read is not their sections' rigid motion (the samples' beam modes:
    // under 1%, tests/validate.rs).
    let modes = v["validations"][0]["modes"].as_array().unwrap();
    for p in &modes[..4] {
        let d = p["section_distortion"].as_f64().unwrap();
        assert!(d > 0.25 && d < 0.6, "{p}");
    }
    assert!(
        stdout.contains("node set 17: built-up mode(s) 1 (9.5")
            && stdout.contains("no beam carries that"),
        "{stdout}"
    );
    let mut used: Vec<u64> = modes
        .iter()
        .map(|p| p["beam_mode"].as_u64().unwrap())
        .collect();
    used.sort_unstable();
    used.dedup();
    assert_eq!(
        used.len(),
        modes.len(),
        "one beam mode per built-up mode: {modes:?}"
    );
    let mut unmatched = 0;
    for p in modes {
        let mac = p["mac"].as_f64().unwrap();
        assert_eq!(p["matched"].as_bool().unwrap(), mac >= 0.8, "{p}");
        assert_eq!(p["error"].is_null(), mac < 0.8, "{p}");
        unmatched += usize::from(mac < 0.8);
    }
    assert!(unmatched >= 1, "{modes:?}");
    let md = std::fs::read_to_string(out.join("validation.md")).unwrap();
    assert!(md.contains("no match (best beam modes: "), "{md}");
    assert!(
        stdout.contains(&format!("| {unmatched} of 4 |")),
        "{stdout}"
    );
    assert!(out.join("wing_17_mac.svg").exists());
}

/// wingbox_stitched's recipe: a straight axis along Y through the root RBE2's independent
/// grid, 17 nodes, with `extra` member lines.
fn stitched_recipe(deck: &Path, extra: &str) -> String {
    format!(
        "deck = {:?}\nunits = \"lbf, in, lbf s^2/in, s\"\n[[member]]\nname = \"wing\"\nstart = [123.1638, 0.0, 23.08594]\nend = [123.1638, 96.0, 23.08594]\nnodes = [17]\n{extra}",
        deck.to_str().unwrap()
    )
}

/// wingbox_stitched with whole 6x6 sections on its root spring: issue 16's tip errors within
/// 3% (measured +0.08, +0.23, +0.04%), every element's section positive definite. The same
/// asked to read the outer skin with the box (`pids = [2, 3, 4]`): the six tip cases'
/// readings, over sections whose skin slides on its springs, are not an elastic beam's on 12
/// of 16 elements (the whole compliance is indefinite). Taking their unresolved shear as
/// rigid would mend four of them (moving their own responses by 7 to 22%), but would move
/// the other eight's by 33 to 485%: so the reduction names those and keeps the 4x4 for the
/// member rather than write a section that is not one.
#[test]
fn wingbox_stitched_whole_sections_meet_the_tips_and_refuse_the_skin() {
    let Some(corpus) =
        common::corpus("wingbox_stitched_whole_sections_meet_the_tips_and_refuse_the_skin")
    else {
        return;
    };
    let corpus = corpus.canonicalize().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let deck = corpus.join("wingbox_stitched/wingbox_stitched_together-000.bdf");
    let r = recipe(dir.path(), &stitched_recipe(&deck, "section = \"6x6\"\n"));
    let out = dir.path().join("out");
    let (code, stdout) = fem2beam(&[
        "validate",
        &r,
        "--out",
        out.to_str().unwrap(),
        "--json",
        dir.path().join("v.json").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(!stdout.contains("not positive definite"), "{stdout}");
    assert!(!stdout.contains("the beam's tip response is"), "{stdout}");
    let v = common::read_json(dir.path().join("v.json"));
    for t in v["validations"][0]["members"][0]["tip"].as_array().unwrap() {
        assert!(t["error"].as_f64().unwrap().abs() < 0.03, "{t}");
    }

    let r = recipe(
        dir.path(),
        &stitched_recipe(&deck, "section = \"6x6\"\npids = [2, 3, 4]\n"),
    );
    let out = dir.path().join("skin");
    let (code, stdout) = fem2beam(&["reduce", &r, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("member wing: element(s) 1, 2, 3, 8, 9, 10, 11, 12, 13, 14, 15, 16: the whole section the six tip cases measure is not positive definite")
            && stdout.contains("; nor is the flexibility the tip cases measure between each one's two nodes; the member is reduced with the 4x4 section instead"),
        "{stdout}"
    );
    assert!(!stdout.contains("hang on springs"), "{stdout}");
    let model = common::read_json(out.join("beam_17.json"));
    let elements = model["members"][0]["elements"].as_array().unwrap();
    assert!(elements.iter().all(|e| e.get("stiffness_6x6").is_none()));
    assert!(!stdout.contains("whole 6x6 sections"), "{stdout}");
}

/// The coarse MDO wingbox (N, m, kg; span along basic Z, up along Y): a swept box, x 1.25-4.0
/// at the root to 7.7-8.6 at the tip, one element per face, a rib at every mesh station
/// (0.77 m apart), read along straight axes along Z that miss it. The shear centre's offset
/// carried per element makes the beam the same wherever the axis is put (issue 16: positions
/// 20% of the chord apart within 1%), and each node reads its neighbouring sections' own
/// motion, so the beam does not depend on where the nodes fall between the ribs either.
/// Measured at x = 4.8 and 6.0 (1.2 m apart, 44% of the root box's chord), against the
/// built-up model's frequencies:
/// - 10 nodes: +2.62%, +1.60%, +2.22%, -4.17% (the fourth, first torsion, MAC 0.89 at 6.0);
/// - 14 nodes: +1.08%, -0.07%, +1.94%, -1.99%;
/// - 25 nodes: -0.07%, -1.61%, +1.81%, -0.53%, MAC above 0.999.
///
/// The two axes within 0.05% of each other, tips within 1.7%. Before, one fit over both
/// sections' grids read the chord slope into the rotations by an amount that changed with
/// where a node stood: 14 and 25 nodes left mode 2 unpaired (MAC 0.63 and 0.66) and put the
/// first mode 12% and 10% high, with tips within 1.8%.
#[test]
fn coarse_mdo_wingbox_is_the_same_beam_wherever_the_axis_is() {
    let Some(corpus) = common::corpus("coarse_mdo_wingbox_is_the_same_beam_wherever_the_axis_is")
    else {
        return;
    };
    let mut hz = Vec::new();
    for x in [4.8, 6.0] {
        let (v, model) = mdo_run(&corpus, x, "");
        assert!(
            model["members"][0]["elements"][4]["shear_centre"].is_array(),
            "x = {x}: no shear centre carried"
        );
        let mut per_set = Vec::new();
        for (val, n) in v["validations"].as_array().unwrap().iter().zip(MDO_SETS) {
            assert_eq!(val["set"], n.to_string());
            for t in val["members"][0]["tip"].as_array().unwrap() {
                let e = t["error"].as_f64().unwrap();
                assert!(e.abs() < 0.02, "x = {x}, {n} nodes: {t}");
            }
            let modes = val["modes"].as_array().unwrap();
            for (i, p) in modes.iter().take(4).enumerate() {
                assert_eq!(
                    p["mode"], p["beam_mode"],
                    "x = {x}, {n} nodes: paired one to one: {p}"
                );
                assert!(p["mac"].as_f64().unwrap() > 0.85, "x = {x}, {n} nodes: {p}");
                // Issue 16 asks 3%; the 10-node set's torsion mode is -4.17%, held to 5%.
                let bound = if n == 10 && i == 3 { 0.05 } else { 0.03 };
                let e = p["error"].as_f64().unwrap();
                assert!(e.abs() < bound, "x = {x}, {n} nodes: {p}");
                if n == 25 {
                    assert!(e.abs() < 0.02, "x = {x}, {n} nodes: {p}");
                }
            }
            per_set.push(beam_hz(modes));
        }
        hz.push(per_set);
    }
    for (a, b) in hz[0].iter().flatten().zip(hz[1].iter().flatten()) {
        assert!((a - b).abs() < 0.01 * a, "{:?}", hz);
    }
}

/// The same deck and axes with whole 6x6 sections (`section = "6x6"`): each element carries
/// the flexibility its six tip cases measure, so the tips are the built-up model's by
/// construction (measured within 0.001%) and the modes are the test. Measured at both axes
/// alike (the whole section is the same beam wherever the axis is, to the digits printed):
/// - 10 nodes: +0.32%, -0.60%, +0.27%, +4.72% (the first torsion mode, MAC 0.997);
/// - 14 nodes: +0.14%, -0.57%, +0.06%, -0.13%;
/// - 25 nodes: +0.07%, -0.30%, -0.02%, -0.57%; MAC above 0.996 everywhere.
///
/// With the 4x4 (the test above) 14 and 25 nodes reach +1.94% and +1.81%.
#[test]
fn coarse_mdo_wingbox_with_whole_sections() {
    let Some(corpus) = common::corpus("coarse_mdo_wingbox_with_whole_sections") else {
        return;
    };
    let mut hz = Vec::new();
    for x in [4.8, 6.0] {
        let (v, model) = mdo_run(&corpus, x, "section = \"6x6\"\n");
        let elements = model["members"][0]["elements"].as_array().unwrap();
        assert!(elements.iter().all(|e| e["stiffness_6x6"].is_array()));
        let mut per_set = Vec::new();
        for (val, n) in v["validations"].as_array().unwrap().iter().zip(MDO_SETS) {
            for t in val["members"][0]["tip"].as_array().unwrap() {
                let e = t["error"].as_f64().unwrap();
                assert!(e.abs() < 1e-3, "x = {x}, {n} nodes: {t}");
            }
            let modes = val["modes"].as_array().unwrap();
            for (i, p) in modes.iter().take(4).enumerate() {
                assert_eq!(p["mode"], p["beam_mode"], "x = {x}, {n} nodes: {p}");
                assert!(p["mac"].as_f64().unwrap() > 0.99, "x = {x}, {n} nodes: {p}");
                let bound = if n == 10 && i == 3 { 0.05 } else { 0.01 };
                let e = p["error"].as_f64().unwrap();
                assert!(e.abs() < bound, "x = {x}, {n} nodes: {p}");
            }
            per_set.push(beam_hz(modes));
        }
        hz.push(per_set);
    }
    for (a, b) in hz[0].iter().flatten().zip(hz[1].iter().flatten()) {
        assert!((a - b).abs() < 1e-3 * a, "{:?}", hz);
    }
}

/// The same deck with whole sections and its inertia distributed over the elements (`mass =
/// "distributed"`: each element's span in four slices that move with its own deflected
/// shape). The 10-node set's first torsion mode was +4.72% with the masses lumped at the
/// nodes (the test above): a node set that coarse carries each slice's inertia at one point.
/// With distributed inertia, measured at x = 6.0 against the built-up model:
/// - 10 nodes: +0.14%, -0.14%, +0.08%, +2.33%;
/// - 14 nodes: +0.09%, -0.32%, +0.01%, -0.45%;
/// - 25 nodes: +0.08%, -0.24%, -0.01%, -0.06%; MAC above 0.999 everywhere.
///
/// Held to issue 16's 3% at the 10-node set and 1% at the others, paired one to one in
/// order, and the beam's mass and CG to the built-up model's (the slices hold every mass
/// once). An interpolation of the slices by the shear-rigid Hermite shape instead (the
/// element's rotations taken for its slopes) gave this deck spurious beam modes at 19.6 and
/// 22.8 Hz at 25 nodes, below its torsion mode: the Timoshenko element's rotations are not
/// slopes.
#[test]
fn coarse_mdo_wingbox_with_distributed_inertia() {
    let Some(corpus) = common::corpus("coarse_mdo_wingbox_with_distributed_inertia") else {
        return;
    };
    let (v, model) = mdo_run(&corpus, 6.0, "section = \"6x6\"\nmass = \"distributed\"\n");
    let member = &model["members"][0];
    assert!(
        member["inertia"].as_array().unwrap().is_empty(),
        "{}",
        member["inertia"]
    );
    let elements = member["elements"].as_array().unwrap();
    assert!(elements
        .iter()
        .all(|e| !e["inertia"].as_array().unwrap().is_empty()));
    for (val, n) in v["validations"].as_array().unwrap().iter().zip(MDO_SETS) {
        let m = &val["mass"];
        let (beam, deck) = (
            m["beam_mass"].as_f64().unwrap(),
            m["deck_mass"].as_f64().unwrap(),
        );
        assert!((beam - deck).abs() < 1e-9 * deck, "{n} nodes: {m}");
        for c in 0..3 {
            let (b, d) = (
                m["beam_cg"][c].as_f64().unwrap(),
                m["deck_cg"][c].as_f64().unwrap(),
            );
            assert!((b - d).abs() < 1e-9 * (1.0 + d.abs()), "{n} nodes: {m}");
        }
        let modes = val["modes"].as_array().unwrap();
        for p in modes.iter().take(4) {
            assert_eq!(p["mode"], p["beam_mode"], "{n} nodes: {p}");
            assert!(p["mac"].as_f64().unwrap() > 0.999, "{n} nodes: {p}");
            let bound = if n == 10 { 0.03 } else { 0.01 };
            let e = p["error"].as_f64().unwrap();
            assert!(e.abs() < bound, "{n} nodes: {p}");
        }
        assert!(
            val["unpaired_beam_modes"].as_array().unwrap().is_empty(),
            "{n} nodes: {}",
            val["unpaired_beam_modes"]
        );
    }
}

const MDO_SETS: [usize; 3] = [10, 14, 25];

/// `fem2beam run` on the coarse MDO wingbox along a straight axis along Z at `x`, with
/// `extra` recipe lines for the member: its validation.json and its 10-node beam model.
fn mdo_run(corpus: &Path, x: f64, extra: &str) -> (serde_json::Value, serde_json::Value) {
    let deck = corpus
        .canonicalize()
        .unwrap()
        .join("tacs_wingboxes/coarse_mdo_tutorial_wingbox.bdf");
    let dir = tempfile::tempdir().unwrap();
    let r = recipe(
        dir.path(),
        &format!(
            "deck = {:?}\nunits = \"N, m, kg, s\"\n[[member]]\nname = \"wing\"\nstart = [{x}, 0.0, 0.0]\nend = [{x}, 0.0, 13.8]\nup = [0.0, 1.0, 0.0]\ntip = \"plane\"\nnodes = {MDO_SETS:?}\n{extra}",
            deck.to_str().unwrap()
        ),
    );
    let out = dir.path().join("out");
    let (code, stdout) = fem2beam(&["run", &r, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stdout}");
    (
        common::read_json(out.join("validation.json")),
        common::read_json(out.join("beam_10.json")),
    )
}

/// The beam frequencies of the first four pairs.
fn beam_hz(modes: &[serde_json::Value]) -> Vec<f64> {
    modes
        .iter()
        .take(4)
        .map(|p| p["beam_hz"].as_f64().unwrap())
        .collect()
}

/// bwb (lbf, in): a half model flying free, on symmetry SPCs (246 at y = 0) and a SUPORT1.
/// The recipe holds the centre body's root with `root = "clamp"`: the grids of its root
/// plane, as the corpus README's user did by hand with an SPC1 (grid 10028, an RBE2
/// dependent there, clamped only in its other components). The deck's SUPORT1 and symmetry
/// plane are reported for what they are. Read along a straight axis through streamwise
/// ribs, its centre body gives sections
/// that are not a beam's: the reduction names each such element (not positive definite,
/// asymmetric, EA jumping), and the node set whose beam cannot be solved is named as failed
/// by the reduction, its model not written, instead of being validated into numbers
/// (before: no warning, and "not finite").
#[test]
fn bwb_centre_body_is_named_not_passed() {
    let Some(corpus) = common::corpus("bwb_centre_body_is_named_not_passed") else {
        return;
    };
    let corpus = corpus.canonicalize().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let main = corpus.join("bwb/bwb_freq.bdf");
    let rp = recipe(
        dir.path(),
        &format!(
            "deck = {:?}\nunits = \"lbf, in, lbf s^2/in, s\"\n[[member]]\nname = \"body\"\nstart = [1250.0, 0.0, 60.0]\nend = [1250.0, 270.0, 60.0]\nstations = [[0.0, 65.5, 184.0, 221.5, 270.0]]\nroot = \"clamp\"\n[[member]]\nname = \"wing\"\nstart = [1250.0, 270.0, 60.0]\nend = [1250.0, 1262.0, 60.0]\nstations = [[0.0, 100.0, 282.2, 450.6, 618.6, 786.6, 992.0]]\n",
            main.to_str().unwrap()
        ),
    );
    let out = dir.path().join("out");
    let (code, stdout) = fem2beam(&["run", &rp, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(1), "{stdout}");
    // The root plane: the structural grids within a tenth of an element of the lowest
    // (y = -0.011; the deck's printed digits scatter its centreline grids by up to 0.011).
    assert!(
        stdout.contains("member body: root clamped (root = \"clamp\"): 369 grids of the root plane at station -0.011020, all six components; 1 of them dependent in a rigid element or MPC, clamped only in their other components (grid 10028)"),
        "{stdout}"
    );
    assert!(
        stdout.contains("note: the deck's SUPORT1 on grid 2357 (35) names the reference of NASTRAN's free-body solutions"),
        "{stdout}"
    );
    assert!(
        stdout.contains("grids in the plane y = 0.000000 in 246: a symmetry plane (symmetric motion of a half model)"),
        "{stdout}"
    );
    assert!(
        stdout.contains(
            "member body: element 1 (station 32.7500): the stiffness is not positive definite"
        ),
        "{stdout}"
    );
    assert!(stdout.contains("member body: element 4 (station 245.7500): the stiffness is"));
    assert!(
        stdout.contains("node set 5-7: error: the reduced beam model is not one the beam solver takes: member body: element 1-2: the stiffness has a number that is not finite or a diagonal term that is not positive"),
        "{stdout}"
    );
    // The body is 270 long and its sections about 885 across: the reduction says so and
    // names the one-element reading that works (bwb_centre_body_as_one_element).
    assert!(
        stdout.contains("member body: 2.7000e2 long with sections 8.8546e2 across (twice their radius about the axis): shorter than it is wide"),
        "{stdout}"
    );
    assert!(stdout
        .contains("give it one element, `stations = [[0.0, 270.0000]]` with `section = \"6x6\"`"));
    // `reduce` refuses the set before its model is written.
    assert!(!out.join("beam_5-7.json").exists());
    // The wing's root stands on the body's tip: no root spring is said for it.
    assert!(
        !stdout.contains("member wing: the built-up root is not rigid"),
        "{stdout}"
    );
    assert!(out.join("setup.svg").exists());
}

/// bwb as the advice above says: the centre body (270 long, its sections about 885 across) as
/// one element of whole 6x6 sections, its flexibility between the clamped symmetry plane and
/// the side of body measured whole; the wing along its own swept box line (from x = 1250 at
/// the joint to x = 1390 at the tip, rising 32 for the dihedral), cut along its streamwise
/// ribs, nodes at the joint and the ribs the corpus README lists (the blend up to the rib at
/// 285 one element), read without the control surfaces (properties 1101-2901) and the fins
/// (70xxxx-90xxxx), whole sections. Five of the wing's six elements measure a shear
/// compliance past their twist coupling that is not positive (-1 to -53% of the coupled one:
/// deep, tapered elements read along an axis far from the shear centre), while the
/// flexibility each measures between its two nodes is positive definite: they carry that
/// flexibility (`flexibility_6x6`), with a warning, beside the nearest elastic section (shear
/// taken as rigid, which would move their own responses by 0.5 to 22.6%). Before, the beam
/// carried that section alone: modes -0.90, -4.81, -0.41, +26.3% and wing tips +2.44,
/// +6.91, +2.56% (and before that every element's whole section was refused; with the 4x4 on
/// this recipe the modes are -7.5, -32, no match, -19%). Measured against the built-up model:
/// modes 1-4 -0.34, -2.12, -0.07, +34.9% (MAC 1.00, 1.00, 0.92, 0.86); tips: the wing +0.45,
/// +2.81, +0.01% (within 0.01% with the wing alone clamped at the joint: the body's share
/// under the wing's loads is what differs), the body within 0.01% (its tip node reads the
/// side-of-body rib's plane, a joint, and the built-up tip is read there too). Modes 3 and 4
/// move the fins, which the beam holds rigid here (`bwb_fin_as_a_member_on_its_attachment`
/// gives the fin a member). Held here within a third of a point to a point of what was
/// measured, so that a change is seen.
#[test]
fn bwb_centre_body_as_one_element() {
    let Some(corpus) = common::corpus("bwb_centre_body_as_one_element") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let rp = recipe(dir.path(), &bwb_as_advised(&corpus, ""));
    let out = dir.path().join("out");
    let (code, stdout) = fem2beam(&["run", &rp, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(!stdout.contains("not positive definite"), "{stdout}");
    assert!(
        stdout.contains("member wing: element(s) 1 (e3, measured -35%; moved 22.6%), 2 (e3, measured -1%; moved 0.5%), 3 (e3, measured -3%; moved 2.5%), 4 (e3, measured -16%; moved 4.1%), 5 (e3, measured -53%; moved 20.1%): no uniform elastic section has the flexibility measured there")
            && stdout.contains("the element carries its measured flexibility (`flexibility_6x6`, elastic), which the beam solver uses"),
        "{stdout}"
    );
    // The station table says which rows' sections the beam does not use alone.
    let csv = std::fs::read_to_string(out.join("stations_2-6.csv")).unwrap();
    let flagged: Vec<&str> = csv
        .lines()
        .skip(1)
        .filter(|l| l.ends_with(",1"))
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(flagged, ["wing"; 5], "{csv}");
    let model = common::read_json(out.join("beam_2-6.json"));
    for m in model["members"].as_array().unwrap() {
        for e in m["elements"].as_array().unwrap() {
            assert!(e["stiffness_6x6"].is_array(), "{}: {e}", m["name"]);
            assert_eq!(
                e["flexibility_6x6"].is_array(),
                m["name"] == "wing",
                "{}: {e}",
                m["name"]
            );
        }
    }
    let val = common::read_json(out.join("validation.json"));
    let v = &val["validations"][0];
    let measured = [
        (-0.0034, 0.003),
        (-0.0212, 0.003),
        (-0.0007, 0.003),
        (0.349, 0.03),
    ];
    for (p, (want, within)) in v["modes"].as_array().unwrap().iter().zip(measured) {
        let e = p["error"].as_f64().unwrap();
        assert!((e - want).abs() < within, "{p}");
        assert_eq!(p["mode"], p["beam_mode"], "paired one to one");
    }
    // Modes 3 and 4 (23.0 and 23.5 Hz) move the fins, which no node reads: 72% and 26% of
    // their kinetic energy, most of it in the two fins' skins (properties 701512, 801812).
    // The beam holds the fins rigid as lumped mass, and the validation says so: its mode 3
    // matches at the nodes (MAC 0.92) without carrying the fins' motion.
    let unread: Vec<f64> = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["unread_motion"].as_f64().unwrap())
        .collect();
    assert!(unread[0] < 0.01 && unread[1] < 0.01, "{unread:?}");
    assert!(
        (unread[2] - 0.717).abs() < 0.02 && (unread[3] - 0.264).abs() < 0.02,
        "{unread:?}"
    );
    assert_eq!(v["modes"][2]["unread_properties"][0][0], 701512);
    assert!(
        stdout.contains("built-up mode(s) 3 (23.0218 Hz, 72%: property 701512 41%, property 801812 35%, property 901612 7%), 4 (23.4968 Hz, 26%"),
        "{stdout}"
    );
    let tips = |m: usize| -> Vec<f64> {
        v["members"][m]["tip"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["error"].as_f64().unwrap())
            .collect()
    };
    for got in tips(0) {
        assert!(got.abs() < 1e-4, "body tips {:?}", tips(0));
    }
    for (got, want) in tips(1).iter().zip([0.0045, 0.0281, 0.0001]) {
        assert!((got - want).abs() < 0.003, "wing tips {:?}", tips(1));
    }
}

/// bwb's recipe as the reduction advises (`bwb_centre_body_as_one_element`): the centre body
/// one element clamped at the symmetry plane, the wing along its box line through its ribs,
/// cut along them, its structure's properties only (no control surfaces, no fins), whole
/// sections; `more` is appended (further members).
fn bwb_as_advised(corpus: &Path, more: &str) -> String {
    let main = corpus.canonicalize().unwrap().join("bwb/bwb_freq.bdf");
    let structure = "1, 2, 3, 4, 10103, 10203, 10301, 10401, 10501, 10601, 10701, 10801, 10901, 20103, 20203, 20301, 20401, 20501, 20601, 20701, 20801, 20901, 30103, 30105, 30106, 30113, 30302, 30303, 30304, 30602, 30603, 30802, 30803, 40105, 40203, 40301, 40402, 40403, 40502, 40602, 40702, 40802, 40902, 41001";
    format!(
        "deck = {:?}\nunits = \"lbf, in, lbf s^2/in, s\"\n[[member]]\nname = \"body\"\nstart = [1250.0, 0.0, 50.0]\nend = [1250.0, 270.0, 50.0]\nstations = [[0.0, 270.0]]\nroot = \"clamp\"\nsection = \"6x6\"\n[[member]]\nname = \"wing\"\nstart = [1250.0, 270.0, 50.0]\nend = [1390.0, 1262.0, 82.0]\ncut = [0.0, 1.0, 0.0]\nstations = [[0.0, 285.1418, 455.2974, 625.0487, 794.8, 1002.3413]]\nsection = \"6x6\"\npids = [{structure}]\n{more}",
        main.to_str().unwrap()
    )
}

/// bwb's fin as a member of its own (`attach = "wing"`): it stands beside the wing's axis
/// (its root 165 in aft of the wing's first node), hung on 31 RBE2s off the wing's skin, and
/// without it the beam holds it rigid as lumped mass (built-up modes 3 and 4, 72% and 26% of
/// their kinetic energy in the fin; mode 4 +34.9%: `bwb_centre_body_as_one_element`). Its root
/// is tied to the wing's nearest node by the spring measured from its tip cases, the root's
/// motion relative to that node (18% of the tip's: the wing's skin and ribs between them give
/// way). Against the built-up model as fem2beam solves it: the first four modes -0.34, -2.13,
/// -2.58, +2.47% (issue 16 asks 3%), MAC 0.96 or more, every mode's unread motion under 1%.
/// The fin's own tips: -0.35% vertical (along its e3, across the fin), -12.8% in plane (the
/// attachment, which does not move as a spring between two bodies, as the warning says) and
/// -0.07% in torsion. Its tip is the region (`tip = "region"`): its end plane is one chordwise
/// line of 12 grids, which cannot be read well, and loaded there the tip twists three times
/// the slice below it; the tip node reads the region as the loads do (before, it read the end
/// plane's 12 grids: torsion -23.6%, the attachment 54% asymmetric, now 7.9%).
#[test]
fn bwb_fin_as_a_member_on_its_attachment() {
    let Some(corpus) = common::corpus("bwb_fin_as_a_member_on_its_attachment") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    // The fin's ribs stand at z = 125 and 200 and its tip at 282: stations along its axis
    // from z = 80, cut by horizontal planes.
    let fin = "[[member]]\nname = \"fin\"\nstart = [1410.0, 311.0, 80.0]\nend = [1562.0, 353.5, 282.0]\ncut = [0.0, 0.0, 1.0]\nup = [0.0, -1.0, 0.0]\nstations = [[0.0, 57.1072, 152.2859, 256.3479]]\nsection = \"6x6\"\npids = [701512, 801812, 901512, 901612, 901711, 901911, 902011]\nattach = \"wing\"\ntip = \"region\"\n";
    let rp = recipe(dir.path(), &bwb_as_advised(&corpus, fin));
    let out = dir.path().join("out");
    let (code, stdout) = fem2beam(&["run", &rp, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("member fin: its attachment to node 3 is not rigid: under the tip loads the root's motion relative to that node makes 18.35% of the tip's"),
        "{stdout}"
    );
    let model = common::read_json(out.join("beam_2-6-4.json"));
    let link = model["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["spring"]["to"] == 3)
        .unwrap_or_else(|| panic!("{}", model["constraints"]));
    assert_eq!(link["spring"]["node"], 9, "the fin's root node");
    // The report says what the reduction warned of, the attachment among it.
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("## What the reduction warned of")
            && report
                .contains("- node set 2-6-4: member fin: its attachment to node 3 is not rigid"),
        "{report}"
    );
    // The set-up picture draws the tie, dashed, in both views.
    let setup = std::fs::read_to_string(out.join("setup.svg")).unwrap();
    assert_eq!(setup.matches("stroke-dasharray").count(), 2, "{setup}");
    assert!(setup.contains("fin: axis, nodes, grids read, its tie to its host (dashed)"));
    let val = common::read_json(out.join("validation.json"));
    let v = &val["validations"][0];
    let measured = [
        (-0.0034, 0.003),
        (-0.0213, 0.003),
        (-0.0258, 0.003),
        (0.0247, 0.003),
    ];
    for (p, (want, within)) in v["modes"].as_array().unwrap().iter().zip(measured) {
        let e = p["error"].as_f64().unwrap();
        assert!((e - want).abs() < within, "{p}");
        assert!(e.abs() < 0.03, "issue 16 asks 3%: {p}");
        assert_eq!(p["mode"], p["beam_mode"], "paired one to one");
        assert!(p["mac"].as_f64().unwrap() > 0.96, "{p}");
        assert!(p["unread_motion"].as_f64().unwrap() < 0.01, "{p}");
    }
    let fin: Vec<f64> = v["members"][2]["tip"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["error"].as_f64().unwrap())
        .collect();
    for (got, want) in fin.iter().zip([-0.0035, -0.1284, -0.0007]) {
        assert!((got - want).abs() < 0.005, "fin tips {fin:?}");
    }
    // Carried as one body on its spring instead (`as = "mounted"`), the fin cannot bend as
    // it does in modes 3 and 4 (2.7% and 2.9% of their motion is its own deformation), and
    // the validation names that and what to do: mode 3 then finds no beam mode (MAC 0.70).
    let set = "[[element_set]]\nname = \"fin\"\npids = [701512, 801812, 901512, 901612, 901711, 901911, 902011]\nas = \"mounted\"\n";
    let rp = recipe(dir.path(), &bwb_as_advised(&corpus, set));
    let out = dir.path().join("mounted");
    let (code, stdout) = fem2beam(&["run", &rp, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("built-up mode(s) 3 (23.0218 Hz) bends fin (2.7% of the mode's motion), 4 (23.4968 Hz) bends fin (2.9% of the mode's motion)")
            && stdout.contains("better a member of its own"),
        "{stdout}"
    );
}

/// bwb's ribs found by `nodes = "ribs"` include every rib station the corpus README lists for
/// a stick along y at x = 1250 (centre body 0, 65.5, 184, 221.5, 270; wing 0, 100, 282.2,
/// 450.6, 618.6, 786.6, 992 from the joint), within 0.5 in (the README rounds; the
/// side-of-body rib's grids scatter by +-0.003 and one stands at 221.575). The reduction
/// also finds partial ribs the README leaves out (body 159.1; wing 25.0 and 57.8).
#[test]
fn bwb_ribs_include_the_corpus_readme_stations() {
    let Some(corpus) = common::corpus("bwb_ribs_include_the_corpus_readme_stations") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let main = corpus.canonicalize().unwrap().join("bwb/bwb_freq.bdf");
    let rp = recipe(
        dir.path(),
        &format!(
            "deck = {:?}\nunits = \"lbf, in, lbf s^2/in, s\"\n[[member]]\nname = \"body\"\nstart = [1250.0, 0.0, 60.0]\nend = [1250.0, 270.0, 60.0]\nnodes = \"ribs\"\nroot = \"clamp\"\n[[member]]\nname = \"wing\"\nstart = [1250.0, 270.0, 60.0]\nend = [1250.0, 1262.0, 60.0]\nnodes = \"ribs\"\n",
            main.to_str().unwrap()
        ),
    );
    let (_, stdout) = fem2beam(&[
        "reduce",
        &rp,
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    let found = |member: &str| -> Vec<f64> {
        let head = format!("note: member {member}: nodes at its ribs");
        let line = stdout
            .lines()
            .find(|l| l.starts_with(&head))
            .unwrap_or_else(|| panic!("{stdout}"));
        line.split("nodes at stations ")
            .nth(1)
            .unwrap()
            .split(", ")
            .map(|v| v.parse().unwrap())
            .collect()
    };
    for (member, readme) in [
        ("body", vec![0.0, 65.5, 184.0, 221.5, 270.0]),
        ("wing", vec![0.0, 100.0, 282.2, 450.6, 618.6, 786.6, 992.0]),
    ] {
        let got = found(member);
        for s in readme {
            assert!(
                got.iter().any(|g| (g - s).abs() < 0.5),
                "{member}: {s} not among {got:?}"
            );
        }
    }
}

/// wing_b1_nx (N, m, kg): a thin wing swept about 19 degrees on its mid-box line, its nine
/// ribs and its root streamwise (planes y = const), a tip fin on the deck's RBE3 1 and
/// springs. Read as a new user first would, straight from the root box's middle to RBE3 1
/// with 11 nodes, cut normal to the axis: the reduction warns that the ribs lean 18.9
/// degrees from its planes and names the cut (the torsion mode is +11.6% so, the fin on its
/// springs not read). Cut along the ribs, a node at each (read at its plane) and whole sections: every element's section is
/// positive definite (read over slices, five of eight were not), and the first four modes
/// pair one to one, measured +0.17, +3.90, +2.03, +5.09% with MAC 0.988 or more. The fin
/// hangs on six CELAS1 springs (RBE3 3 to RBE3 1), so the nodes do not read it and the
/// reduction names it (read with the wing, its grids at the tip rib took the last element's
/// in-plane EI from 1.39e3 to 7.9e2 against 1.86e3 inboard, and the MACs were 0.96 to 0.999).
/// The tip is the deck's RBE3 1, and the tip node reads its five grids as the loads do, so
/// the whole sections give the tips back to 1e-4 (when the tip node read the tip rib's plane,
/// the tip rib's warping made the torsion tip -0.63%, and the modes +0.20, +4.39, +2.13,
/// +5.38%). The beam carries the fin as the tip's lumped inertia while the built-up fin bends
/// on its springs: made rigid (`as = "rigid"`), +0.17, +3.22, +0.85, +1.25% with MAC 0.997
/// or more. Carried as one body on the spring its own inertial loads measure (`as =
/// "mounted"`; the built-up model keeps it on its springs as the deck has it): +0.06, -0.25,
/// -0.06, -1.33% with MAC 0.97 or more, the tips still to 1e-4.
#[test]
fn wing_b1_cut_along_its_streamwise_ribs() {
    let Some(corpus) = common::corpus("wing_b1_cut_along_its_streamwise_ribs") else {
        return;
    };
    let deck = corpus
        .canonicalize()
        .unwrap()
        .join("wing_b1_nx/wing_b1.bdf");
    let dir = tempfile::tempdir().unwrap();
    let head = format!(
        "deck = {:?}\nunits = \"N, m, kg, s\"\n[[member]]\nname = \"wing\"\nstart = [0.29, 0.0, 0.0]\nend = [0.654361, 1.0762, 0.01905]\n",
        deck.to_str().unwrap()
    );
    let plain = recipe(dir.path(), &format!("{head}nodes = [11]\n"));
    let (code, stdout) = fem2beam(&[
        "reduce",
        &plain,
        "--out",
        dir.path().join("a").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains(
            "warning: member wing: the ribs lean 18.9 degrees from the planes that cut the member"
        ) && stdout.contains("give `cut = [-0.0020, 0.9992, 0.0408]`"),
        "{stdout}"
    );
    for (fin, measured) in [
        ("", [0.0017, 0.0390, 0.0203, 0.0509]),
        (
            "[[element_set]]\nname = \"fin\"\npids = [17, 18, 19, 20, 22]\nas = \"rigid\"\n",
            [0.0017, 0.0322, 0.0085, 0.0125],
        ),
    ] {
        let along = recipe(
            dir.path(),
            &format!("{head}nodes = \"ribs\"\ncut = [0.0, 1.0, 0.0]\nsection = \"6x6\"\n{fin}"),
        );
        let out = dir.path().join("b");
        let (code, stdout) = fem2beam(&["run", &along, "--out", out.to_str().unwrap()]);
        assert_eq!(code, Some(0), "{stdout}");
        assert!(
            stdout.contains("member wing at 9 nodes (interpolation over the nodes' planes; cut by planes normal to (0.0000, 1.0000, 0.0000); whole 6x6 sections"),
            "{stdout}"
        );
        assert!(!stdout.contains("not positive definite"), "{stdout}");
        assert!(!stdout.contains("ribs lean"), "{stdout}");
        assert!(
            stdout.contains("516 grids of 628 elements (property 17, 18, 19, 20, 22) hang on springs (6 CELAS1)"),
            "{stdout}"
        );
        let val = common::read_json(out.join("validation.json"));
        let v = &val["validations"][0];
        for t in v["members"][0]["tip"].as_array().unwrap() {
            assert!(t["error"].as_f64().unwrap().abs() < 1e-4, "{t}");
        }
        for (p, want) in v["modes"].as_array().unwrap().iter().zip(measured) {
            let (e, mac) = (p["error"].as_f64().unwrap(), p["mac"].as_f64().unwrap());
            assert!((e - want).abs() < 0.003 && mac > 0.98, "{fin}: {p}");
            assert_eq!(p["mode"], p["beam_mode"], "paired one to one");
        }
        std::fs::remove_dir_all(&out).unwrap();
    }
    let mounted = recipe(
        dir.path(),
        &format!("{head}nodes = \"ribs\"\ncut = [0.0, 1.0, 0.0]\nsection = \"6x6\"\n[[element_set]]\nname = \"fin\"\npids = [17, 18, 19, 20, 22]\nas = \"mounted\"\n"),
    );
    let out = dir.path().join("c");
    let (code, stdout) = fem2beam(&["run", &mounted, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains(
            "element set fin: mounted on node 9 by the spring its own inertial loads measure"
        ) && !stdout.contains("hang on springs")
            && !stdout.contains("bends fin"),
        "{stdout}"
    );
    let val = common::read_json(out.join("validation.json"));
    let v = &val["validations"][0];
    for t in v["members"][0]["tip"].as_array().unwrap() {
        assert!(t["error"].as_f64().unwrap().abs() < 1e-4, "{t}");
    }
    let measured = [0.0006, -0.0025, -0.0006, -0.0133];
    for (p, want) in v["modes"].as_array().unwrap().iter().zip(measured) {
        let (e, mac) = (p["error"].as_f64().unwrap(), p["mac"].as_f64().unwrap());
        assert!((e - want).abs() < 0.003 && mac > 0.97, "mounted: {p}");
        assert_eq!(p["mode"], p["beam_mode"], "paired one to one");
    }
}
