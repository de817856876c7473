//! The vortex lattice against AVL on the same lattices (issue 22): spaced chordwise and
//! spanwise as AVL spaces them, swept, with dihedral, cambered and twisted.
//!
//! The AVL numbers are AVL's own, run on the input files each case quotes: the AVL 3.40
//! code as PyPI's optvl 2.5.0 builds it (a Python interface to AVL's Fortran; run here on
//! 2026-12-16, `OVLSolver(geo_file=...)`, `set_variable("alpha", a)`, `execute_run()`,
//! `get_total_forces()`), which gives this project's earlier AVL 3.35 reference (the
//! trapezoid of tests/vlm.rs: CL 0.24324, CDff 0.00245, Cm -0.02252) to the digits AVL
//! prints. CL and Cm are AVL's CLtot and Cmtot, CDff its Trefftz-plane drag and CDi its
//! near-field induced drag (CDind), e its span efficiency.

use fem2beam::aero::airfoil::{naca4_mean_line, CamberLine};
use fem2beam::aero::vlm::{solve, Flight, Lattice, Reference, Section, Spacing, Surface};

/// AVL's answer at one angle of attack.
struct Avl {
    alpha: f64,
    cl: f64,
    cdff: f64,
    cdi: f64,
    cm: f64,
}

/// One mirrored surface (AVL's YDUPLICATE 0) from AVL's SURFACE line: Nchord Cspace Nspan
/// Sspace, with the sections and their mean lines.
fn wing(
    sections: Vec<Section>,
    (nc, cspace, ns, sspace): (usize, f64, usize, f64),
    camber: Vec<CamberLine>,
) -> Surface {
    Surface {
        name: "wing".into(),
        sections,
        span_panels: ns,
        span_spacing: Spacing::from_avl(sspace).unwrap(),
        chord_panels: nc,
        chord_spacing: Spacing::from_avl(cspace).unwrap(),
        mirror: true,
        camber,
    }
}

fn section(x: f64, y: f64, z: f64, chord: f64, incidence_deg: f64) -> Section {
    Section {
        leading_edge: [x, y, z],
        chord,
        incidence_deg,
    }
}

/// Solves and holds CL, CDff and Cm within `tol` of AVL's, and our near-field drag within
/// `tol` of AVL's CDind; returns ours (CL, CDff, CDnear) for further checks. Measured: every
/// flat case agrees to the digits compared (under 1e-7 relative), so they are held to 1e-4,
/// tighter than issue 22's 0.5%; the cambered one to 2e-3 (measured CL +0.043%, CDff
/// +0.085%, Cm -0.010%: AVL takes the NACA mean line's slope by a spline, ours by the
/// chords of a 400-point line).
fn against(
    what: &str,
    surface: Surface,
    r: Reference,
    cases: &[Avl],
    tol: f64,
) -> Vec<(f64, f64, f64)> {
    let lattice = Lattice::new(&[surface]).unwrap();
    cases
        .iter()
        .map(|c| {
            let s = solve(
                &lattice,
                &r,
                &Flight {
                    alpha_deg: c.alpha,
                    beta_deg: 0.0,
                },
            )
            .unwrap();
            eprintln!(
                "{what}, alpha {}: CL {:+.3}%, CDff {:+.3}%, CDnear {:+.3}%, Cm {:+.3}%",
                c.alpha,
                100.0 * (s.cl / c.cl - 1.0),
                100.0 * (s.cdi / c.cdff - 1.0),
                100.0 * (s.cdi_near / c.cdi - 1.0),
                100.0 * (s.cm / c.cm - 1.0)
            );
            for (got, want, name) in [
                (s.cl, c.cl, "CL"),
                (s.cdi, c.cdff, "CDff"),
                (s.cdi_near, c.cdi, "CDind"),
                (s.cm, c.cm, "Cm"),
            ] {
                assert!(
                    (got / want - 1.0).abs() < tol,
                    "{what}, alpha {}: {name} {got} against AVL's {want}",
                    c.alpha
                );
            }
            (s.cl, s.cdi, s.cdi_near)
        })
        .collect()
}

/// Bertin and Smith's 45-degree swept wing (aspect ratio 5, taper 1, flat), in AVL:
/// ```text
/// swept
/// 0.0
/// 0 0 0.0
/// 0.2 0.2 1.0
/// 0.0 0.0 0.0
/// SURFACE
/// Wing
/// 1 0.0 4 0.0        (and 8 0.0 32 0.0)
/// YDUPLICATE
/// 0.0
/// SECTION
/// 0.0 0.0 0.0 0.2 0.0
/// SECTION
/// 0.5 0.5 0.0 0.2 0.0
/// ```
/// The Trefftz drag was sqrt(2) times AVL's here while the wake's segments were measured
/// along the swept bound legs; projected on the Trefftz plane it is AVL's. The span
/// efficiency e = CL^2 / (pi AR CDff) follows: AVL's 1.04019 at 1 x 4 within 0.5% (measured
/// 1.04007, -0.012%: AVL squares its Trefftz-plane lift CLff where this takes CLtot).
#[test]
fn the_45_degree_swept_wing_is_avls_in_lift_drag_and_moment() {
    let sections = vec![
        section(0.0, 0.0, 0.0, 0.2, 0.0),
        section(0.5, 0.5, 0.0, 0.2, 0.0),
    ];
    let r = Reference {
        area: 0.2,
        chord: 0.2,
        span: 1.0,
        point: [0.0; 3],
    };
    let coarse = against(
        "swept 1 x 4",
        wing(sections.clone(), (1, 0.0, 4, 0.0), vec![]),
        r,
        &[
            Avl {
                alpha: 1.0,
                cl: 0.06010652968757147,
                cdff: 0.00022113756399052455,
                cdi: 0.00019881647935519534,
                cm: -0.08893199985309504,
            },
            Avl {
                alpha: 5.0,
                cl: 0.2997517044556809,
                cdff: 0.005514979481584465,
                cdi: 0.004940195492222446,
                cm: -0.44249577128311424,
            },
        ],
        1e-4,
    );
    against(
        "swept 8 x 32",
        wing(sections, (8, 0.0, 32, 0.0), vec![]),
        r,
        &[
            Avl {
                alpha: 1.0,
                cl: 0.056151083517489125,
                cdff: 0.00021831570977815225,
                cdi: 0.0002147829130982221,
                cm: -0.08047268027245638,
            },
            Avl {
                alpha: 5.0,
                cl: 0.27996524527357847,
                cdff: 0.005444604879457063,
                cdi: 0.0053369297280362275,
                cm: -0.4004050373678938,
            },
        ],
        1e-4,
    );
    // Bertin and Smith's CL_alpha 3.443 per radian at 1 x 4, and AVL's e.
    let (cl, cdff, _) = coarse[0];
    let cla = cl / 1f64.to_radians();
    assert!((cla / 3.443 - 1.0).abs() < 0.005, "CL_alpha {cla}");
    let e = cl * cl / (std::f64::consts::PI * 5.0 * cdff);
    assert!((e / 1.0401861295444812 - 1.0).abs() < 0.005, "e {e}");
}

/// Cosine chordwise spacing (AVL's Cspace 1) on a rectangular wing of aspect ratio 10,
/// alpha 5 deg, Xref at the quarter chord, and on the trapezoid of tests/vlm.rs:
/// ```text
/// rect                       trap
/// 0.0                        0.0
/// 0 0 0.0                    0 0 0.0
/// 10.0 1.0 10.0              30.0 2.0 15.0
/// 0.25 0.0 0.0               0.5 0.0 0.0
/// SURFACE                    SURFACE
/// Wing                       Wing
/// 4 1.0 10 0.0 (and 20)      12 1.0 6 0.0
/// YDUPLICATE                 YDUPLICATE
/// 0.0                        0.0
/// SECTION                    SECTION
/// 0.0 0.0 0.0 1.0 0.0        0.0 0.0 0.0 2.2 2.0
/// SECTION                    SECTION
/// 0.0 5.0 0.0 1.0 0.0        0.4 7.5 0.0 1.8 2.0
/// ```
/// With each panel's vortex and control point at its own quarter and three-quarter points
/// the lift was 1.5-3% above AVL's and Cm 4-18% off; placed by AVL's cosine law they agree.
/// On these planar wings the near-field drag is within 1% of the Trefftz plane's.
#[test]
fn cosine_chordwise_spacing_is_avls() {
    let rect = |ns| {
        wing(
            vec![
                section(0.0, 0.0, 0.0, 1.0, 0.0),
                section(0.0, 5.0, 0.0, 1.0, 0.0),
            ],
            (4, 1.0, ns, 0.0),
            vec![],
        )
    };
    let r = Reference {
        area: 10.0,
        chord: 1.0,
        span: 10.0,
        point: [0.25, 0.0, 0.0],
    };
    let mut ours = against(
        "rectangle 4 x 10 cosine",
        rect(10),
        r,
        &[Avl {
            alpha: 5.0,
            cl: 0.4329103294319275,
            cdff: 0.0059313886525158566,
            cdi: 0.0059088179616723115,
            cm: 0.002389946525837938,
        }],
        1e-4,
    );
    ours.extend(against(
        "rectangle 4 x 20 cosine",
        rect(20),
        r,
        &[Avl {
            alpha: 5.0,
            cl: 0.4273245201471832,
            cdff: 0.0059249897917999185,
            cdi: 0.005902443450516904,
            cm: 0.0025397950433382463,
        }],
        1e-4,
    ));
    ours.extend(against(
        "trapezoid 12 x 6 cosine",
        wing(
            vec![
                section(0.0, 0.0, 0.0, 2.2, 2.0),
                section(0.4, 7.5, 0.0, 1.8, 2.0),
            ],
            (12, 1.0, 6, 0.0),
            vec![],
        ),
        Reference {
            area: 30.0,
            chord: 2.0,
            span: 15.0,
            point: [0.5, 0.0, 0.0],
        },
        &[Avl {
            alpha: 1.0,
            cl: 0.24953110020862002,
            cdff: 0.0024779741792525663,
            cdi: 0.0024686042328378524,
            cm: -0.021764622598516477,
        }],
        1e-4,
    ));
    for (_, far, near) in ours {
        assert!(
            (near / far - 1.0).abs() < 0.01,
            "near {near} against Trefftz {far}"
        );
    }
}

/// The chordwise sine laws and blends (Cspace 2: finer at the leading edge; -2: at the
/// trailing edge; 1.5 and -0.5 between), 6 x 10 on the rectangle of aspect ratio 10 at
/// alpha 5 deg: `6 <Cspace> 10 0.0` on the SURFACE line of the rectangle above. Cm moves
/// by a factor of two between the laws; each is AVL's.
#[test]
fn sine_and_blended_chordwise_spacings_are_avls() {
    let r = Reference {
        area: 10.0,
        chord: 1.0,
        span: 10.0,
        point: [0.25, 0.0, 0.0],
    };
    for (cspace, cl, cdff, cdi, cm) in [
        (
            2.0,
            0.4328763867227702,
            0.00593018053200929,
            0.005907614438422148,
            0.0031986056864148856,
        ),
        (
            -2.0,
            0.43287638314351495,
            0.005930221599356861,
            0.0059076553494962925,
            0.001436582558797674,
        ),
        (
            1.5,
            0.4329017539268035,
            0.005931087662981622,
            0.005908518117492418,
            0.002639385241838485,
        ),
        (
            -0.5,
            0.4329022906428427,
            0.005931112849673138,
            0.005908543208341107,
            0.0023686938537544854,
        ),
    ] {
        against(
            &format!("rectangle 6 x 10, Cspace {cspace}"),
            wing(
                vec![
                    section(0.0, 0.0, 0.0, 1.0, 0.0),
                    section(0.0, 5.0, 0.0, 1.0, 0.0),
                ],
                (6, cspace, 10, 0.0),
                vec![],
            ),
            r,
            &[Avl {
                alpha: 5.0,
                cl,
                cdff,
                cdi,
                cm,
            }],
            1e-4,
        );
    }
}

/// Spanwise spacings (Sspace 1 cosine, 2 sine: finer at the root, -2: at the tip, and the
/// blends 1.5 and -2.5) on one chordwise panel, 12 strips a side, the rectangle of aspect
/// ratio 10 at alpha 5 deg with Xref 0: `1 0.0 12 <Sspace>`. Each strip's chord and
/// control point sit at AVL's interior point of the strip, not the middle of its edges.
#[test]
fn spanwise_spacings_are_avls() {
    let r = Reference {
        area: 10.0,
        chord: 1.0,
        span: 10.0,
        point: [0.0; 3],
    };
    for (sspace, cl, cdff, cdi, cm) in [
        (
            1.0,
            0.4192745086268125,
            0.0058282087310999745,
            0.0058060306704218285,
            -0.10454626786363716,
        ),
        (
            2.0,
            0.43465253494262307,
            0.005874638764819513,
            0.005852284024109374,
            -0.10837715274571744,
        ),
        (
            -2.0,
            0.4192764257075886,
            0.005829560102555585,
            0.005807376899508717,
            -0.10454677464296241,
        ),
        (
            1.5,
            0.42738270545408286,
            0.005866430119751166,
            0.005844106615367104,
            -0.10656643317055557,
        ),
        (
            -2.5,
            0.4245031827929388,
            0.005855763918182571,
            0.005833481001855041,
            -0.10584906034772945,
        ),
    ] {
        against(
            &format!("rectangle 1 x 12, Sspace {sspace}"),
            wing(
                vec![
                    section(0.0, 0.0, 0.0, 1.0, 0.0),
                    section(0.0, 5.0, 0.0, 1.0, 0.0),
                ],
                (1, 0.0, 12, sspace),
                vec![],
            ),
            r,
            &[Avl {
                alpha: 5.0,
                cl,
                cdff,
                cdi,
                cm,
            }],
            1e-4,
        );
    }
}

/// Dihedral, and camber with twist, on the trapezoid (Sref 30, cref 2, bref 15, Xref 0.5):
/// ```text
/// SURFACE                         SURFACE
/// Wing                            Wing
/// 6 1.0 12 1.0                    6 1.0 12 -2.0
/// YDUPLICATE                      YDUPLICATE
/// 0.0                             0.0
/// SECTION                         SECTION
/// 0.0 0.0 0.0 2.2 2.0             0.0 0.0 0.0 2.2 2.0
/// SECTION                         NACA
/// 0.4 7.5 1.322443 1.8 2.0        2412
///                                 SECTION
///                                 1.5 7.5 0.0 1.8 -1.0
///                                 NACA
///                                 2412
/// ```
/// (10 deg of dihedral, alpha 3 deg; a NACA 2412 mean line washed out from 2 deg at the
/// root to -1 deg at the tip, the leading edge swept 11.3 deg, alpha 2 deg.) Between the
/// sections the incidence is AVL's: atan2 of the chord-weighted sines and cosines.
#[test]
fn dihedral_camber_and_twist_are_avls() {
    let zt = 7.5 * 10f64.to_radians().tan();
    let r = Reference {
        area: 30.0,
        chord: 2.0,
        span: 15.0,
        point: [0.5, 0.0, 0.0],
    };
    against(
        "trapezoid, 10 deg dihedral, 6 x 12 cosine",
        wing(
            vec![
                section(0.0, 0.0, 0.0, 2.2, 2.0),
                section(0.4, 7.5, zt, 1.8, 2.0),
            ],
            (6, 1.0, 12, 1.0),
            vec![],
        ),
        r,
        &[Avl {
            alpha: 3.0,
            cl: 0.3983832445864272,
            cdff: 0.006777114190157357,
            cdi: 0.0069239077498363215,
            cm: -0.03712425393246446,
        }],
        1e-4,
    );
    let mean = naca4_mean_line("2412", 400).unwrap();
    against(
        "trapezoid, NACA 2412, washed out 2 to -1 deg, 6 x 12",
        wing(
            vec![
                section(0.0, 0.0, 0.0, 2.2, 2.0),
                section(1.5, 7.5, 0.0, 1.8, -1.0),
            ],
            (6, 1.0, 12, -2.0),
            vec![mean.clone(), mean],
        ),
        r,
        &[Avl {
            alpha: 2.0,
            cl: 0.38993474471737505,
            cdff: 0.006480468571081259,
            cdi: 0.006303375279216724,
            cm: -0.1734915733405751,
        }],
        2e-3,
    );
}

/// `fem2beam vlm FILE.avl --json`: the numbers of one case.
fn vlm_file(text: &str, alphas: &[&str]) -> (Option<i32>, String, Option<serde_json::Value>) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("case.avl");
    std::fs::write(&file, text).unwrap();
    let json = dir.path().join("out.json");
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_fem2beam"));
    cmd.arg("vlm").arg(&file).arg("--json").arg(&json);
    for a in alphas {
        cmd.args(["--alpha", a]);
    }
    let out = cmd.output().unwrap();
    let v = std::fs::read_to_string(&json)
        .ok()
        .map(|t| serde_json::from_str(&t).unwrap());
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).to_string(),
        v,
    )
}

fn held(case: &serde_json::Value, avl: [f64; 4], tol: f64, what: &str) {
    for (key, want) in ["CLtot", "CDind", "CDff", "Cmtot"].iter().zip(avl) {
        let got = case[key].as_f64().unwrap();
        assert!(
            (got / want - 1.0).abs() < tol,
            "{what}: {key} {got} against AVL's {want}"
        );
    }
}

/// A flat wing and a tail 4 chords behind it and 0.3 above, two components, in AVL's
/// file format. AVL 3.40 sees another component's vortices through a core (Leishman's
/// r^4 form, radius twice the inducing strip's width), in the influence matrix, the
/// forces and the Trefftz plane alike; without it the tail, in the wing's wake, gave Cm
/// -0.04363 against AVL's -0.04678. With it, AVL's numbers (optvl 2.5.0, alpha 2 deg):
/// CL 0.40301814, CDind 0.00591306, CDff 0.00592055, Cm -0.04677777.
const WING_AND_TAIL: &str = "wing and tail\n0.0\n0 0 0.0\n12.0 1.2 10.0\n0.3 0.0 0.0\n0.020\n\
SURFACE\nWing\n4 0.0 8 0.0\nYDUPLICATE\n0.0\nSECTION\n0.0 0.0 0.0 1.5 2.0\nSECTION\n0.0 5.0 0.0 1.5 2.0\n\
SURFACE\nStab\n4 0.0 6 0.0\nYDUPLICATE\n0.0\nTRANSLATE\n4.0 0.0 0.3\nSECTION\n0.0 0.0 0.0 0.8 0.0\n\
SECTION\n0.0 1.6 0.0 0.8 0.0\n";

#[test]
fn an_avl_file_of_a_wing_and_its_tail_is_avls() {
    let (code, stdout, v) = vlm_file(WING_AND_TAIL, &["2"]);
    assert_eq!(code, Some(0), "{stdout}");
    let v = v.unwrap();
    assert_eq!(v["schema"], "fem2beam-vlm/1");
    held(
        &v["cases"][0],
        [
            0.40301814104784994,
            0.005913057155275788,
            0.005920546909475984,
            -0.04677776878748188,
        ],
        1e-4,
        "wing and tail",
    );
    assert!(
        stdout.contains("CDp (profile drag) is not in the induced drag"),
        "{stdout}"
    );
}

/// A small aircraft as public AVL files are written: a kinked, dihedral wing with NACA 2412
/// and 0012 sections, per-section Nspan and Sspace, an ANGLE, a COMPONENT index and a
/// CONTROL line; a tail pitched by ANGLE and moved by TRANSLATE; a fin; comments with '!'
/// and '#'. AVL (optvl 2.5.0) at alpha 2 and 6 deg: CL 0.450844 / 0.812522, CDind
/// 0.008827 / 0.026085, CDff 0.008748 / 0.026310, Cm -0.048252 / -0.233581; ours within
/// 0.2% (measured at most 0.19%, Cm at 2 deg; the mean lines' slopes are the difference).
#[test]
fn an_avl_file_of_a_small_aircraft_is_within_half_a_percent_of_avl() {
    let text = "# A small aircraft in AVL's format: wing with a kink, tail, fin\nTest plane\n\
0.0                  ! Mach\n0  0  0.0            ! iYsym iZsym Zsym\n12.0  1.2  10.0      ! Sref Cref Bref\n\
0.3  0.0  0.0        ! Xref Yref Zref\n0.020                ! CDp\n#====\nSURFACE\nWing\n8  1.0               ! Nchord Cspace\n\
COMPONENT\n1\nYDUPLICATE\n0.0\nANGLE\n1.0\nSECTION\n0.0  0.0  0.0  1.5  2.0   6  -2.0\nNACA\n2412\n\
SECTION\n0.2  2.5  0.15  1.2  1.0  6  -2.0\nNACA\n2412\nCONTROL\nflap  1.0  0.7  0. 0. 0.  1.0\n\
SECTION\n0.6  5.0  0.45  0.8  -1.0\nNACA\n0012\n#----\nSURFACE\nStab\n6  1.0  8  1.0\nYDUPLICATE\n0.0\n\
TRANSLATE\n4.0  0.0  0.3\nANGLE\n-2.0\nSECTION\n0.0 0.0 0.0 0.8 0.0\nSECTION\n0.3 1.6 0.0 0.5 0.0\n#----\n\
SURFACE\nFin\n6  1.0  6  1.0\nTRANSLATE\n4.0  0.0  0.3\nSECTION\n0.0 0.0 0.0 0.9 0.0\nSECTION\n0.5 0.0 1.2 0.5 0.0\n";
    let (code, stdout, v) = vlm_file(text, &["2", "6"]);
    assert_eq!(code, Some(0), "{stdout}");
    let v = v.unwrap();
    held(
        &v["cases"][0],
        [
            0.450843503960446,
            0.008827250413019905,
            0.008748215974058657,
            -0.04825186516262209,
        ],
        0.005,
        "small aircraft, alpha 2",
    );
    held(
        &v["cases"][1],
        [
            0.812521633891025,
            0.026084653830307405,
            0.02631027364483576,
            -0.23358074028313855,
        ],
        0.005,
        "small aircraft, alpha 6",
    );
    assert!(stdout.contains("CONT not modelled"), "{stdout}");
}

/// What the lattice cannot model is refused by name, or warned of where the answer is no
/// longer AVL's; nothing is written for a refused file.
#[test]
fn avl_files_the_lattice_cannot_answer_are_named() {
    for (from, to, says) in [
        ("0 0 0.0\n", "0 1 0.0\n", "iZsym"),
        (
            "Wing\n4 0.0 8 0.0\n",
            "Wing\n4 0.0 8 0.0\nNOWAKE\n",
            "NOWAKE",
        ),
        (
            "0.0 5.0 0.0 1.5 2.0",
            "0.0 5.0 0.0 -1.5 2.0",
            "chord -1.5 must be positive",
        ),
        ("4 0.0 8 0.0", "4 0.0 8 5.0", "spacing 5"),
        ("12.0 1.2 10.0", "12.0 x 10.0", "'x' is not a finite number"),
        (
            "YDUPLICATE\n0.0\nSECTION\n0.0 0.0 0.0 1.5",
            "YDUPLICATE\n1.0\nSECTION\n0.0 0.0 0.0 1.5",
            "only the plane y = 0",
        ),
    ] {
        assert!(WING_AND_TAIL.contains(from), "{from}");
        let (code, stdout, v) = vlm_file(&WING_AND_TAIL.replacen(from, to, 1), &["2"]);
        assert_eq!(code, Some(1), "{to}: {stdout}");
        assert!(
            stdout.contains(says) && stdout.contains("case.avl"),
            "{to}: {stdout}"
        );
        assert!(v.is_none());
    }
    let body = format!("{WING_AND_TAIL}BODY\nFuse\n12 1.0\n");
    let (code, stdout, v) = vlm_file(&body, &["2"]);
    assert_eq!(code, Some(0), "{stdout}");
    assert!(
        stdout.contains("warning:") && stdout.contains("BODY not modelled"),
        "{stdout}"
    );
    assert_eq!(v.unwrap()["warnings"].as_array().unwrap().len(), 1);
}
