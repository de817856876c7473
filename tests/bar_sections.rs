//! PBARL and PBEAML sections in the solver (issue 3): a cantilever of CBARs on PBARL BOX
//! (the QRG's PBARL example, 10 wide, 6 high, walls 0.5) and the same of CBEAMs on PBEAML
//! BOX, under tip forces along the element y and z axes and a tip torque, against
//! Euler-Bernoulli bending with I1 = (10 x 6^3 - 9 x 5^3) / 12 = 86.25 (the height, along
//! y_elem, as the QRG figures draw it), I2 = (6 x 10^3 - 5 x 9^3) / 12 = 196.25, and Bredt's
//! thin-walled torsion constant. The beam is exact for these loads, so to 1e-9.

mod common;

use fem2beam::bdf::{read_deck_text, ReadOptions};
use fem2beam::fem::solve::assemble;
use fem2beam::fem::statics::solve;

/// The tip displacements (grid 5's six) of the 100-long cantilever of four `card`s on
/// `prop`, clamped at grid 1, under each load of `loads`: bulk data whose set ids run 1, 2,
/// ... in order, one subcase each.
fn tip_displacements(card: &str, prop: &str, loads: &[&str]) -> Vec<[f64; 6]> {
    let mut d = String::from("SOL 101\nCEND\nSPC = 1\n");
    for k in 1..=loads.len() {
        d.push_str(&format!("SUBCASE {k}\nLOAD = {k}\n"));
    }
    d.push_str("BEGIN BULK\nMAT1,1,1.e7,,0.3\n");
    d.push_str(prop);
    d.push_str(&common::beam_line(card, 4, 100.0));
    d.push_str("SPC1,1,123456,1\n");
    for l in loads {
        d.push_str(l);
        d.push('\n');
    }
    d.push_str("ENDDATA\n");
    let r = common::read_usable(&d, "beam.bdf");
    let a = assemble(&r.deck, 1).unwrap();
    let cases: Vec<u32> = (1..=loads.len() as u32).collect();
    let g = r.deck.grid_index(5).unwrap();
    solve(&r.deck, &a, &cases)
        .unwrap()
        .iter()
        .map(|s| std::array::from_fn(|k| s.u[6 * g + k]))
        .collect()
}

/// Tip translations along the element y and z axes and the tip twist under a unit force
/// along each and a unit torque.
fn tip(card: &str, prop: &str) -> [f64; 3] {
    let loads = [
        "FORCE,1,5,,1.,0.,1.,0.",
        "FORCE,2,5,,1.,0.,0.,1.",
        "MOMENT,3,5,,1.,1.,0.,0.",
    ];
    let t = tip_displacements(card, prop, &loads);
    [t[0][1], t[1][2], t[2][3]]
}

#[test]
fn box_sections_bend_and_twist_as_beam_theory() {
    let (e, g, l) = (1e7f64, 1e7 / 2.6, 100.0f64);
    let (i1, i2) = (86.25, 196.25);
    // Bredt: 2 t1 t2 (b - t2)^2 (h - t1)^2 / (b t2 + h t1 - t1^2 - t2^2).
    let j = 2.0 * 0.25 * 9.5f64.powi(2) * 5.5f64.powi(2) / (5.0 + 3.0 - 0.5);
    let want = [
        l.powi(3) / (3.0 * e * i1),
        l.powi(3) / (3.0 * e * i2),
        l / (g * j),
    ];
    for (card, prop) in [
        ("CBAR", "PBARL,1,1,,BOX\n,10.,6.,.5,.5\n"),
        ("CBEAM", "PBEAML,1,1,,BOX\n,10.,6.,.5,.5\n"),
    ] {
        let got = tip(card, prop);
        eprintln!("{card}: {got:?} against {want:?}");
        for k in 0..3 {
            assert!(
                (got[k] / want[k] - 1.0).abs() < 1e-9,
                "{card} case {}: {} against {}",
                k + 1,
                got[k],
                want[k]
            );
        }
    }
}

/// A tapered CBEAM (PBEAM with end A and end B, I1 falling to half): a one-element
/// cantilever of length 100 deflects under a tip force along y as the closed-form integral
/// of the linearly varying I1, P L^3 / (E I0) x [(2a - a^2)/2 + 2 (a - 1) a - (a - 1)^2
/// ln(1 - a)] / a^3 with a = 1/2, to 1e-8; along z (I2 constant) as the uniform beam. Both
/// add PBEAM's shear flexibility P L / (K A G), K1 = K2 = 1 by default (QRG PBEAM).
#[test]
fn a_tapered_pbeam_cantilever_deflects_as_its_integral() {
    let d = "SOL 101\nCEND\nSPC = 1\nSUBCASE 1\nLOAD = 1\nSUBCASE 2\nLOAD = 2\nBEGIN BULK\n\
             MAT1,1,1.e7,,0.3\n\
             PBEAM,1,1,10.,100.,50.,,30.\n,,,,,,,,\n,YES,1.,10.,50.,50.,,30.\n\
             GRID,1,,0.,0.,0.\nGRID,2,,100.,0.,0.\nCBEAM,1,1,1,2,0.,1.,0.\n\
             SPC1,1,123456,1\nFORCE,1,2,,1.,0.,1.,0.\nFORCE,2,2,,1.,0.,0.,1.\nENDDATA\n";
    let r = common::read_usable(d, "taper.bdf");
    let p = &r.deck.pbeam.items[0];
    assert_eq!(p.stations.len(), 2);
    assert_eq!((p.stations[1].x_xb, p.stations[1].i1), (1.0, 50.0));
    let a_ = assemble(&r.deck, 1).unwrap();
    let s = solve(&r.deck, &a_, &[1, 2]).unwrap();
    let g = r.deck.grid_index(2).unwrap();
    let a = 0.5f64;
    let integral = ((2.0 * a - a * a) / 2.0 + 2.0 * (a - 1.0) * a
        - (a - 1.0).powi(2) * (1.0 - a).ln())
        / a.powi(3);
    let (e, gm, l) = (1e7f64, 1e7 / 2.6, 100.0f64);
    let shear = l / (10.0 * gm);
    let v = l.powi(3) / (e * 100.0) * integral + shear;
    let w = l.powi(3) / (3.0 * e * 50.0) + shear;
    let (got_v, got_w) = (s[0].u[6 * g + 1], s[1].u[6 * g + 2]);
    eprintln!("tapered: v {got_v:e} against {v:e}; w {got_w:e} against {w:e}");
    assert!((got_v / v - 1.0).abs() < 1e-8);
    assert!((got_w / w - 1.0).abs() < 1e-9);
}

/// An unsymmetric section (PBAR I12): a tip force along y bends the bar along z too. Beam
/// theory of unsymmetric bending, the curvatures (v'', w'') = [I1 I12; I12 I2]^-1 (M1, M2)
/// / E with M1 = P (L - x): v = P L^3 I2 / (3 E D), w = -P L^3 I12 / (3 E D), D = I1 I2 -
/// I12^2. K1 and K2 are given but ignored, as the QRG says of PBAR with I12 (remark 4).
#[test]
fn an_unsymmetric_bar_bends_out_of_the_load_plane() {
    let (e, l, p) = (1e7f64, 100.0f64, 1.0f64);
    let (i1, i2, i12) = (80.0f64, 30.0f64, 25.0f64);
    let d = i1 * i2 - i12 * i12;
    let prop = format!("PBAR,1,1,2.,{i1:?},{i2:?},50.\n,,,,,,,,\n,.8,.8,{i12:?}\n");
    let t = tip_displacements("CBAR", &prop, &["FORCE,1,5,,1.,0.,1.,0."]);
    let (v, w) = (t[0][1], t[0][2]);
    let (v0, w0) = (
        p * l.powi(3) * i2 / (3.0 * e * d),
        -p * l.powi(3) * i12 / (3.0 * e * d),
    );
    assert!((v - v0).abs() < 1e-9 * v0.abs(), "v {v} against {v0}");
    assert!((w - w0).abs() < 1e-9 * w0.abs(), "w {w} against {w0}");

    // I1 I2 <= I12^2 is no section: refused by name.
    let bad = format!(
        "SOL 101\nCEND\nBEGIN BULK\nMAT1,1,1.e7,,0.3\nPBAR,1,1,2.,{i1:?},{i2:?},50.\n,,,,,,,,\n,.8,.8,60.\n{}ENDDATA\n",
        common::beam_line("CBAR", 4, 100.0)
    );
    let r = read_deck_text(
        &bad,
        "bar.bdf",
        std::path::Path::new("."),
        &ReadOptions::default(),
    );
    let err = assemble(&r.deck, 1).err().expect("refused").to_string();
    assert!(err.contains("PBAR 1") && err.contains("I12"), "{err}");
}

/// The tip (v, w) of the cantilever under a unit force along the element y axis.
fn tip_under_y_force(card: &str, prop: &str) -> (f64, f64) {
    let t = tip_displacements(card, prop, &["FORCE,1,5,,1.,0.,1.,0."]);
    (t[0][1], t[0][2])
}

/// An equal angle, PBARL L with legs 4 long and 0.5 thick along +y and +z as the QRG draws
/// it: the flexible principal direction is the bisector y = z, so a force along y moves
/// the tip along +z as well. Unsymmetric bending (as above) with the angle's constants by
/// hand: A = 3.75, the centroid c = (4 x 0.5 x 0.25 + 3.5 x 0.5 x 2.25) / 3.75 = 1.1833
/// from the outer faces along both axes, I1 = I2 = sum of b h^3 / 12 + A d^2 over the two
/// legs, I12 = sum of A dy dz (each leg's own product is zero).
#[test]
fn an_angle_bends_toward_its_weak_bisector() {
    let (e, l) = (1e7f64, 100.0f64);
    let c = (4.0 * 0.5 * 0.25 + 3.5 * 0.5 * 2.25) / 3.75;
    // The leg along z (4 x 0.5, centre (z, y) = (2, 0.25)) and the leg along y above it
    // (0.5 x 3.5, centre (0.25, 2.25)).
    let i1 = 4.0 * 0.125 / 12.0
        + 2.0 * (0.25f64 - c).powi(2)
        + 0.5 * 3.5f64.powi(3) / 12.0
        + 1.75 * (2.25f64 - c).powi(2);
    let i12 = 2.0 * (0.25 - c) * (2.0 - c) + 1.75 * (2.25 - c) * (0.25 - c);
    let det = i1 * i1 - i12 * i12;
    let (v0, w0) = (
        l.powi(3) * i1 / (3.0 * e * det),
        -l.powi(3) * i12 / (3.0 * e * det),
    );
    let (v, w) = tip_under_y_force("CBAR", "PBARL,1,1,,L\n,4.,4.,.5,.5\n");
    assert!(i12 < 0.0 && w > 0.0, "w {w}, I12 {i12}");
    assert!((v / v0 - 1.0).abs() < 1e-9, "v {v} against {v0}");
    assert!((w / w0 - 1.0).abs() < 1e-9, "w {w} against {w0}");
}

/// A PBEAML Z (point-symmetric, so its shear centre is its centroid and PBEAML takes it):
/// 1 x 0.25 flanges reaching left at the top and right at the bottom of a 4-deep web 0.25
/// thick. I12 = -2 x (1.25 x 0.25) x 0.5 x 1.875 by hand (flange centres at z = -/+0.5,
/// y = +/-1.875), so a force along y moves the tip along +z; unsymmetric bending as above.
#[test]
fn a_z_section_beam_couples_its_planes() {
    let (e, l) = (1e7f64, 100.0f64);
    let (tf, hw, d) = (0.25f64, 3.5f64, 4.0f64);
    let i1 = (0.25 * hw.powi(3)) / 12.0
        + 2.0 * (1.25 * tf.powi(3) / 12.0 + 1.25 * tf * 1.875f64.powi(2));
    let i2 = hw * 0.25f64.powi(3) / 12.0
        + 2.0 * (tf * 1.25f64.powi(3) / 12.0 + 1.25 * tf * 0.5f64.powi(2));
    let i12 = -2.0 * (1.25 * tf) * 0.5 * 1.875;
    let det = i1 * i2 - i12 * i12;
    let (v0, w0) = (
        l.powi(3) * i2 / (3.0 * e * det),
        -l.powi(3) * i12 / (3.0 * e * det),
    );
    let (v, w) = tip_under_y_force("CBEAM", &format!("PBEAML,1,1,,Z\n,1.,.25,{hw:?},{d:?}\n"));
    assert!(w > 0.0);
    assert!((v / v0 - 1.0).abs() < 1e-9, "v {v} against {v0}");
    assert!((w / w0 - 1.0).abs() < 1e-9, "w {w} against {w0}");
}

/// A tapered PBEAML (a BAR 2 wide whose height falls so that I1 halves from end A to end
/// B) is the PBEAM of its stations' constants: I1 and I2 = h b^3 / 12 each linear between
/// the ends, so the one-element cantilever's tip deflections are the closed-form integral
/// of the tapered PBEAM test above, P L^3 / (E I0) F(a) with F(a) = [(2a - a^2)/2 + 2 (a - 1)
/// a - (a - 1)^2 ln(1 - a)] / a^3 and a = 1 - I_B / I_A, in both planes; PBEAML's shape
/// sections carry no shear flexibility here.
#[test]
fn a_tapered_pbeaml_is_the_pbeam_of_its_stations() {
    let (ha, hb) = (3.0f64, 3.0 * 0.5f64.powf(1.0 / 3.0));
    let d = format!(
        "SOL 101\nCEND\nSPC = 1\nSUBCASE 1\nLOAD = 1\nSUBCASE 2\nLOAD = 2\nBEGIN BULK\n\
         MAT1,1,1.e7,,0.3\nPBEAML,1,1,,BAR\n,2.,{ha:?},0.,YES,1.,2.,{hb:?}\n\
         GRID,1,,0.,0.,0.\nGRID,2,,100.,0.,0.\nCBEAM,1,1,1,2,0.,1.,0.\n\
         SPC1,1,123456,1\nFORCE,1,2,,1.,0.,1.,0.\nFORCE,2,2,,1.,0.,0.,1.\nENDDATA\n"
    );
    let r = common::read_usable(&d, "taper.bdf");
    let a_ = assemble(&r.deck, 1).unwrap();
    let s = solve(&r.deck, &a_, &[1, 2]).unwrap();
    let g = r.deck.grid_index(2).unwrap();
    let f = |a: f64| {
        ((2.0 * a - a * a) / 2.0 + 2.0 * (a - 1.0) * a - (a - 1.0).powi(2) * (1.0 - a).ln())
            / a.powi(3)
    };
    let (e, l) = (1e7f64, 100.0f64);
    let (i1, i2) = (2.0 * ha.powi(3) / 12.0, ha * 8.0 / 12.0);
    let v = l.powi(3) / (e * i1) * f(0.5);
    let w = l.powi(3) / (e * i2) * f(1.0 - hb / ha);
    let (got_v, got_w) = (s[0].u[6 * g + 1], s[1].u[6 * g + 2]);
    assert!((got_v / v - 1.0).abs() < 1e-8, "v {got_v} against {v}");
    assert!((got_w / w - 1.0).abs() < 1e-8, "w {got_w} against {w}");
}

/// The tip (u, v, w) of the cantilever of CBEAMs under a unit axial force at the element
/// axis (the shear centre).
fn tip_under_axial_force(prop: &str) -> [f64; 3] {
    let t = tip_displacements("CBEAM", prop, &["FORCE,1,5,,1.,1.,0.,0."]);
    [t[0][0], t[0][1], t[0][2]]
}

/// PBEAM's neutral axis offset (N1, N2 at end A; end B takes end A's, QRG PBEAM): an axial
/// force P at the shear centre acts on the neutral axis at (y_n, z_n) with the moments
/// M_z = y_n P and M_y = -z_n P, so the tip rises by P y_n L^2 / (2 E I1) and moves along z
/// by P z_n L^2 / (2 E I2); the shear centre's axial displacement adds the section's turn,
/// u = P L / (E A) + P L (y_n^2 / (E I1) + z_n^2 / (E I2)). The beam is exact for this.
#[test]
fn a_pbeam_neutral_axis_offset_bends_under_an_axial_force() {
    let (e, l, a, i1, i2) = (1e7f64, 100.0f64, 2.0f64, 3.0f64, 5.0f64);
    let (yn, zn) = (0.5f64, -0.2f64);
    let prop =
        format!("PBEAM,1,1,{a:?},{i1:?},{i2:?},,4.\n,,,,,,,,\n,,,,,,,,\n,,,,,{yn:?},{zn:?}\n");
    let [u, v, w] = tip_under_axial_force(&prop);
    let u0 = l / (e * a) + l * (yn * yn / (e * i1) + zn * zn / (e * i2));
    let (v0, w0) = (yn * l * l / (2.0 * e * i1), zn * l * l / (2.0 * e * i2));
    assert!((u / u0 - 1.0).abs() < 1e-9, "u {u} against {u0}");
    assert!((v / v0 - 1.0).abs() < 1e-9, "v {v} against {v0}");
    assert!((w / w0 - 1.0).abs() < 1e-9, "w {w} against {w0}");
}

/// PBEAML T and CHAN carry their neutral axis offset from the shear centre, the element
/// axis. The T (flange 4 x 1 at the top, web 0.5, 5 deep): the shear centre is where the
/// flange's and the web's mid-planes meet, y = 4.5, the centroid at y = (4 x 4.5 + 2 x 2) /
/// 6, I1 = 102 / 9 (as the T2 by hand); so v = P y_n L^2 / (2 E I1) with y_n < 0. The CHAN
/// (flanges 4 x 1 on a 10-deep web 0.5 thick): the shear centre e = 3 b^2 tf / (h tw + 6 b
/// tf) = 3 x 3.75^2 / (9 x 0.5 + 6 x 3.75) = 1.5625 behind the web's mid-plane (Gere,
/// section 6.9), the centroid 17/12 from the web's back, so z_n = 17/12 - (0.25 - 1.5625)
/// and w = P z_n L^2 / (2 E I2), I2 as the CHAN by hand in section.rs.
#[test]
fn pbeaml_t_and_channel_offset_their_neutral_axis() {
    let (e, l) = (1e7f64, 100.0f64);
    let yn = (4.0 * 4.5 + 2.0 * 2.0) / 6.0 - 4.5;
    let [_, v, w] = tip_under_axial_force("PBEAML,1,1,,T\n,4.,5.,1.,.5\n");
    let v0 = yn * l * l / (2.0 * e * (102.0 / 9.0));
    assert!(
        (v / v0 - 1.0).abs() < 1e-9 && w.abs() < 1e-12 * v.abs(),
        "T: v {v} against {v0}, w {w}"
    );
    let zc = 17.0 / 12.0;
    let zn = zc - (0.25 - 1.5625);
    let i2 = 2.0 * (64.0 / 12.0 + 4.0 * (2.0f64 - zc).powi(2))
        + 1.0 / 12.0
        + 4.0 * (0.25f64 - zc).powi(2);
    let [_, v, w] = tip_under_axial_force("PBEAML,1,1,,CHAN\n,4.,10.,.5,1.\n");
    let w0 = zn * l * l / (2.0 * e * i2);
    assert!(
        (w / w0 - 1.0).abs() < 1e-9 && v.abs() < 1e-12 * w.abs(),
        "CHAN: w {w} against {w0}, v {v}"
    );
}

/// PBEAML HAT and HAT1 (shear centres from the shear flow on their walls, open and with a
/// cell): the element axis at the shear centre, the neutral axis at the centroid, so an
/// axial force at the element axis bends the beam by P y_n L^2 / (2 E I1), with yc and I1
/// of the outline; and nothing along z, both being symmetric. The open hat's shear centre
/// lies beyond its crown, so its neutral axis is below it.
#[test]
fn pbeaml_hats_offset_their_neutral_axis_from_the_shear_centre() {
    for (kind, d, card) in [
        (
            "HAT",
            &[1.25, 0.25, 1.5, 0.5][..],
            "PBEAML,1,1,,HAT\n,1.25,.25,1.5,.5\n",
        ),
        (
            "HAT1",
            &[4.0, 2.0, 1.5, 0.1875, 0.375][..],
            "PBEAML,1,1,,HAT1\n,4.,2.,1.5,.1875,.375\n",
        ),
    ] {
        let c = fem2beam::fem::section::constants(kind, d).unwrap();
        let na = fem2beam::fem::section::neutral_axis(kind, d).unwrap();
        assert!(na[0] != 0.0 && na[1] == 0.0, "{kind}: {na:?}");
        assert!(kind != "HAT" || na[0] < 0.0);
        let (e, l) = (1e7f64, 100.0f64);
        let [_, v, w] = tip_under_axial_force(card);
        let v0 = na[0] * l * l / (2.0 * e * c.i1);
        assert!(
            (v / v0 - 1.0).abs() < 1e-9 && w.abs() < 1e-12 * v.abs(),
            "{kind}: v {v} against {v0}, w {w}"
        );
    }
}

/// What CBEAM and PBEAM give that the beam does not model is refused by name, not dropped:
/// warping scalar points, and a tapered beam's shear relief S1, S2.
#[test]
fn beam_warping_and_shear_relief_are_refused_by_name() {
    let base = "SOL 101\nCEND\nBEGIN BULK\nMAT1,1,1.e7,,0.3\nSPOINT,5,6\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n";
    let warped =
        format!("{base}PBEAM,1,1,2.,3.,5.,,4.\nCBEAM,1,1,1,2,0.,1.,0.\n,,,,,,,,\n,5,6\nENDDATA\n");
    let r = common::read_usable(&warped, "w.bdf");
    let e = assemble(&r.deck, 1).err().expect("refused").to_string();
    assert!(e.contains("CBEAM 1") && e.contains("warping"), "{e}");
    let relief = format!(
        "{base}PBEAM,1,1,2.,3.,5.,,4.\n,,,,,,,,\n,YES,1.,1.,3.,5.,,4.\n,,,,,,,,\n,,,.5\nCBEAM,1,1,1,2,0.,1.,0.\nENDDATA\n"
    );
    let r = common::read_usable(&relief, "s.bdf");
    let e = assemble(&r.deck, 1).err().expect("refused").to_string();
    assert!(e.contains("PBEAM 1") && e.contains("S1, S2"), "{e}");
}
