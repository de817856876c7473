//! Airfoil polars (issue 6): XFOIL and XFLR5 save files written to their published layouts
//! (XFOIL 6.99's `PACC` polar save file; XFLR5 v6's polar export; the coefficients in them
//! are illustrative), plain CSV, and what is derived from them; and the reader fuzzed.

use fem2beam::aero::polar::parse_polar;

/// XFOIL 6.99's polar save file, as its PACC command writes it.
const XFOIL_699: &str = "
       XFOIL         Version 6.99

 Calculated polar for: NACA 0012

 1 1 Reynolds number fixed          Mach number fixed

 xtrf =   1.000 (top)        1.000 (bottom)
 Mach =   0.000     Re =     0.200 e 6     Ncrit =   9.000

  alpha    CL        CD       CDp       CM     Top_Xtr  Bot_Xtr
 ------ -------- --------- --------- -------- -------- --------
 -2.000  -0.2133   0.00951   0.00285   0.0035   0.8420   0.5237
  0.000   0.0000   0.00900   0.00250   0.0000   0.6875   0.6875
  2.000   0.2133   0.00951   0.00285  -0.0035   0.5237   0.8420
  4.000   0.4327   0.01089   0.00378  -0.0062   0.3650   0.9618
";

/// An older XFOIL with two Ncrit values and spaced column names.
const XFOIL_TWO_NCRIT: &str = "
 Calculated polar for: EMX-07

 Mach =   0.000     Re =     0.150 e 6     Ncrit =   9.000   7.000

  alpha    CL        CD       CDp       CM    Top Xtr  Bot Xtr
 ------ -------- --------- --------- -------- -------- --------
 -1.000   0.1021   0.01210   0.00510  -0.0512   0.7012   0.4100
  1.000   0.3375   0.01175   0.00488  -0.0530   0.6320   0.5010
";

/// XFLR5 v6's polar export: the same header, more columns.
const XFLR5: &str = "xflr5 v6.47

 Calculated polar for: NACA 0010

 1 1 Reynolds number fixed          Mach number fixed

 xtrf =   1.000 (top)        1.000 (bottom)
 Mach =   0.000     Re =     1.000 e 6     Ncrit =   9.000

  alpha     CL        CD       CDp       Cm    Top Xtr Bot Xtr   Cpmin    Chinge    XCp    
 ------- -------- --------- --------- -------- ------- ------- -------- --------- ---------
  -1.000  -0.1102   0.00542   0.00102   0.0008  0.7810  0.8650  -0.4120   0.0000   0.2430
   0.000   0.0000   0.00530   0.00095   0.0000  0.8230  0.8230  -0.3050   0.0000   0.2500
   1.000   0.1102   0.00542   0.00102  -0.0008  0.8650  0.7810  -0.4120   0.0000   0.2570
";

#[test]
fn xfoil_and_xflr5_files_read_to_the_last_digit() {
    let p = parse_polar(XFOIL_699).unwrap();
    assert_eq!(p.airfoil, "NACA 0012");
    assert_eq!(
        (p.reynolds, p.mach, p.ncrit),
        (Some(0.2e6), Some(0.0), Some([9.0, 9.0]))
    );
    assert_eq!(p.alpha_deg, [-2.0, 0.0, 2.0, 4.0]);
    assert_eq!(p.cl, [-0.2133, 0.0, 0.2133, 0.4327]);
    assert_eq!(p.cd, [0.00951, 0.009, 0.00951, 0.01089]);
    assert_eq!(p.cm, [0.0035, 0.0, -0.0035, -0.0062]);
    assert_eq!(p.columns[5].0, "Top_Xtr");
    assert_eq!(p.columns[6].1, [0.5237, 0.6875, 0.842, 0.9618]);

    let p = parse_polar(XFOIL_TWO_NCRIT).unwrap();
    assert_eq!(
        (p.airfoil.as_str(), p.reynolds, p.ncrit),
        ("EMX-07", Some(0.15e6), Some([9.0, 7.0]))
    );
    assert_eq!(p.columns[5].0, "Top_Xtr");
    assert_eq!(p.cm, [-0.0512, -0.053]);

    let p = parse_polar(XFLR5).unwrap();
    assert_eq!((p.reynolds, p.columns.len()), (Some(1.0e6), 10));
    assert_eq!(p.columns[9], ("XCp".to_string(), vec![0.243, 0.25, 0.257]));
    assert_eq!(p.cl, [-0.1102, 0.0, 0.1102]);
}

#[test]
fn a_csv_table_reads_and_derived_quantities_are_those_of_its_line() {
    // CL = 0.11 (alpha + 2) per degree up to 10 deg, then the stall; CM = -0.05 + 0.001 alpha.
    let mut csv = String::from("alpha,CL,CD,CM\n");
    for a in -4..=14 {
        let a = a as f64;
        let cl = if a <= 10.0 {
            0.11 * (a + 2.0)
        } else {
            1.32 - 0.08 * (a - 10.0)
        };
        csv += &format!("{a},{cl},{},{}\n", 0.01 + 0.0002 * a * a, -0.05 + 0.001 * a);
    }
    let p = parse_polar(&csv).unwrap();
    let (slope, alpha0) = p.lift_line(4.0).unwrap();
    assert!((slope - 0.11f64.to_degrees()).abs() < 1e-9, "{slope}");
    assert!((alpha0 + 2.0).abs() < 1e-9, "{alpha0}");
    assert_eq!(p.stall(), (10.0, 0.11 * 12.0));
    let (cm0, cd0) = p.cm0_cd0(4.0).unwrap();
    assert!((cm0 - (-0.052)).abs() < 1e-12 && (cd0 - 0.01).abs() < 1e-15);
    assert!((p.cl_at(0.5).unwrap() - 0.275).abs() < 1e-12);
    assert_eq!(p.cl_at(20.0), None);
    assert_eq!(p.alpha_over_stall()[14], 1.0);
}

#[test]
fn a_malformed_polar_names_its_line() {
    let bad = XFOIL_699.replace("  2.000   0.2133", "  2.000   0.2x33");
    let e = parse_polar(&bad).unwrap_err();
    assert!(e.starts_with("15: column 2 (CL): '0.2x33'"), "{e}");
    let short = XFOIL_699.replace("-0.0062   0.3650   0.9618", "-0.0062   0.3650");
    let e = parse_polar(&short).unwrap_err();
    assert!(
        e.starts_with("16: 6 values where the header names 7"),
        "{e}"
    );
    let e = parse_polar("just some text\n1 2 3\n").unwrap_err();
    assert!(e.contains("no header row"), "{e}");
    let backwards = XFOIL_699.replace("  4.000   0.4327", "  1.000   0.4327");
    assert!(parse_polar(&backwards)
        .unwrap_err()
        .contains("must increase"));
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
    /// Truncated or corrupted polar files give an answer or an error, never a panic.
    #[test]
    fn the_polar_reader_never_panics(cut in 0usize..900, at in 0usize..900, byte in 0u8..128) {
        let mut text: Vec<u8> = XFLR5.as_bytes().to_vec();
        let at = at.min(text.len().saturating_sub(1));
        text[at] = byte;
        text.truncate(cut.max(1).min(text.len()));
        let s = String::from_utf8_lossy(&text);
        let _ = parse_polar(&s);
    }
}

/// Interpolation across Reynolds numbers: the blended polar is each end's at its own Re,
/// linear in ln Re between them (at Re = sqrt(Re1 Re2) the mean, to round-off), covers the
/// angles both polars do, and outside the set's range gives the nearest polar and says so.
#[test]
fn polars_interpolate_in_the_logarithm_of_reynolds_number() {
    use fem2beam::aero::polar::PolarSet;
    let low = parse_polar(&XFOIL_699.replace("0.200 e 6", "0.100 e 6")).unwrap();
    let mut high = parse_polar(&XFOIL_699.replace("0.200 e 6", "0.400 e 6")).unwrap();
    for c in &mut high.cl {
        *c *= 1.1;
    }
    high.cd = high.cd.iter().map(|d| d * 0.8).collect();
    let set = PolarSet::new(vec![high.clone(), low.clone()]).unwrap();
    assert_eq!(set.polars[0].reynolds, Some(1e5));
    let (mid, outside) = set.at_reynolds(2e5);
    assert!(!outside);
    assert_eq!(mid.alpha_deg, low.alpha_deg);
    for k in 0..mid.alpha_deg.len() {
        let want = 0.5 * (low.cl[k] + high.cl[k]);
        assert!((mid.cl[k] - want).abs() < 1e-15, "{} {want}", mid.cl[k]);
        let want = 0.5 * (low.cd[k] + high.cd[k]);
        assert!((mid.cd[k] - want).abs() < 1e-15);
    }
    let (end, _) = set.at_reynolds(1e5);
    assert_eq!(end.cl, low.cl);
    let (beyond, outside) = set.at_reynolds(1e6);
    assert!(outside && beyond.cl == high.cl);
    // A polar with no Re among several is refused; so are two at one Re.
    let mut bare = low.clone();
    bare.reynolds = None;
    assert!(PolarSet::new(vec![bare, high]).is_err());
    assert!(PolarSet::new(vec![low.clone(), low]).is_err());
}
