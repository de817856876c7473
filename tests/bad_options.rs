//! Issue 17, classes 6-8: numbers that are not finite, sizes that would abort, and options
//! that make no sense are refused where they are read, each named, before any work. The
//! inputs are the issue's own.

mod common;

/// Asserts a refusal (exit 1, or clap's 2 for an option) whose message holds `says`.
fn refused(args: &[&str], says: &str) {
    let (code, text) = common::fem2beam_says(args);
    assert!(
        matches!(code, Some(1) | Some(2)),
        "{args:?}: {code:?} {text}"
    );
    assert!(text.contains(says), "{args:?}: {text}");
    assert!(!text.contains("panicked"), "{text}");
}

/// A flutter command whose one extra option is `option value` (the files need not exist).
fn flutter_with<'a>(option: &'a str, value: &'a str) -> [&'a str; 10] {
    [
        "flutter",
        "m.json",
        "--aero",
        "a.toml",
        "--speeds",
        "1:2:3",
        "--density",
        "1",
        option,
        value,
    ]
}

#[test]
fn numbers_that_are_not_finite_are_refused_where_they_are_read() {
    // (The files need not exist: the options are read first.)
    let base = ["trim", "m.json", "--aero", "a.toml", "--speed", "30"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        base.iter().chain(extra).copied().collect()
    };
    refused(
        &with(&["--density", "nan", "--gravity", "9.81"]),
        "the number must be finite",
    );
    refused(
        &with(&["--density", "1.2", "--gravity", "9.81", "--delta", "nan"]),
        "the number must be finite",
    );
    refused(
        &with(&["--density", "-1.2", "--gravity", "9.81"]),
        "the number must be above zero",
    );
    refused(
        &with(&["--density", "1.2", "--gravity", "inf"]),
        "the number must be finite",
    );
    // A negative angle is still an angle.
    let (_, text) = common::fem2beam_says(&with(&[
        "--density",
        "1.2",
        "--gravity",
        "9.81",
        "--alpha",
        "-2",
    ]));
    assert!(!text.contains("invalid value"), "{text}");
    refused(
        &["beam", "m.json", "--load", "11:0,0,nan,0,0,0"],
        "--load 11:0,0,nan,0,0,0: component 3 is not finite",
    );
    refused(
        &["vlm", "w.avl", "--alpha", "nan"],
        "the number must be finite",
    );
}

#[test]
fn sizes_that_would_abort_are_refused_with_their_limit() {
    refused(
        &["reduce", "r.toml", "--nodes", "18446744073709551615"],
        "a member's node count is 3 to 5000",
    );
    refused(
        &flutter_with("--inflow", "1000"),
        "inflow states per strip are 0 (quasi-steady) to 64",
    );
    // Found by tests/fuzz_options.rs: 18446744073709551615 load increments ran on for
    // ever, and a mass factor of 1e-308 hung the eigensolver (the shift K / M overflowed).
    refused(
        &[
            "beam",
            "m.json",
            "--nonlinear",
            "--steps",
            "18446744073709551615",
        ],
        "load increments are 1 to 10000",
    );
    refused(
        &["beam", "m.json", "--modes", "4", "--wtmass", "1e-308"],
        "a mass factor is 1e-12 to 1e12",
    );
    refused(
        &flutter_with("--wtmass", "1e300"),
        "a mass factor is 1e-12 to 1e12",
    );
    // --modes beyond the free degrees of freedom: capped, with a note (plate_wing: 55 mesh
    // grids and a tip grid, 5 of them clamped).
    let deck = common::sample("plate_wing/plate_wing.bdf");
    let (code, text) =
        common::fem2beam_says(&["solve", deck.to_str().unwrap(), "--modes", "100000"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(
        text.contains("100000 modes asked for, but the model has"),
        "{text}"
    );
}

#[test]
fn options_without_sense_are_refused() {
    refused(&flutter_with("--track", "0"), "give 1 or more");
    // --gravity only matters about a trim.
    refused(&flutter_with("--gravity", "9.81"), "--about-trim");
    refused(
        &[
            "trim",
            "m.json",
            "--aero",
            "a.toml",
            "--speed",
            "30",
            "--density",
            "1.2",
            "--gravity",
            "9.81",
            "--control",
            "elevator",
            "--control",
            "elevator",
        ],
        "--control elevator is given twice",
    );
}

#[test]
fn recipe_numbers_and_sizes_are_checked_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let deck = common::sample("box_beam/box_beam.bdf");
    let case = |name: &str, member: &str, more: &str| -> String {
        let p = dir.path().join(format!("{name}.toml"));
        std::fs::write(
            &p,
            format!("deck = {deck:?}\nunits = \"N, mm, t, s\"\n{more}[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\n{member}\n"),
        )
        .unwrap();
        p.to_str().unwrap().to_string()
    };
    let out = dir.path().join("out");
    let o = out.to_str().unwrap();
    refused(
        &["reduce", &case("big", "nodes = [10000000]", ""), "--out", o],
        "member beam: a member has at most 5000 nodes",
    );
    refused(
        &[
            "reduce",
            &case("nan", "nodes = [11]\ntip_force = nan", ""),
            "--out",
            o,
        ],
        "member beam: `tip_force` = NaN is not finite",
    );
    refused(
        &[
            "reduce",
            &case("six", "nodes = [11]\nsection = \"6x6\"\nshear = false", ""),
            "--out",
            o,
        ],
        "member beam: `section = \"6x6\"` measures the shear with the rest: give no `shear = false` with it",
    );
    refused(
        &[
            "reduce",
            &case("five", "nodes = [11]\nsection = \"5x5\"", ""),
            "--out",
            o,
        ],
        "unknown variant `5x5`, expected `4x4` or `6x6`",
    );
    refused(
        &[
            "reduce",
            &case("spread", "nodes = [11]\nmass = \"spread\"", ""),
            "--out",
            o,
        ],
        "unknown variant `spread`, expected one of `lumped`, `distributed`, `mixed`",
    );
    refused(
        &[
            "reduce",
            &case("zero", "nodes = [11]\ntip_force = 0.0", ""),
            "--out",
            o,
        ],
        "`tip_force` = 0 loads nothing",
    );
    refused(
        &[
            "reduce",
            &case("band", "nodes = [11]\nband = [-inf, 10.0]", ""),
            "--out",
            o,
        ],
        "`band` holds a number that is not finite",
    );
    refused(
        &[
            "run",
            &case(
                "track",
                "nodes = [11]",
                "[flutter]\naero = \"a.toml\"\nspeeds = \"1:2:3\"\ndensity = 1.0\ntrack = 0\n",
            ),
            "--out",
            o,
        ],
        "[flutter]: track = 0 follows no mode",
    );
    // A [flutter] whose aero file is missing stops before the reduction writes a file.
    refused(
        &[
            "run",
            &case(
                "aero",
                "nodes = [11]",
                "[flutter]\naero = \"missing.toml\"\nspeeds = \"1:2:3\"\ndensity = 1.0\n",
            ),
            "--out",
            o,
        ],
        "[flutter]: ",
    );
    // A selection that picks nothing (issue 17, class 9), named by its cause; before, each
    // said "tip section: the slice's grids are collinear or too few".
    let selections = [
        (
            "pid",
            "nodes = [11]\npids = [1, 999]",
            "",
            "member beam: `pids` names property 999, which no element of the deck uses (its elements' properties are 1, 2, 3)",
        ),
        (
            "eid",
            "nodes = [11]\neids = [999999]",
            "",
            "member beam: `eids` names element 999999, which is not a structural element of the deck",
        ),
        (
            "reversed",
            "nodes = [11]\nband = [150.0, -150.0]",
            "",
            "`band` [150, -150] runs from high to low, so it holds no grid: give [low, high]",
        ),
        (
            "missed",
            "nodes = [11]\nband = [5000.0, 6000.0]",
            "",
            "member beam: `band` [5000, 6000] holds none of the 1215 grids its selection picks: along its e2 (0.0000, 1.0000, 0.0000) they lie -100.000000 to 100.000000 from the axis",
        ),
        (
            "excluded",
            "nodes = [11]",
            "[[element_set]]\nname = \"all\"\npids = [1, 2, 3]\nas = \"exclude\"\n",
            "no structural element is left in the deck after the element sets' treatments",
        ),
    ];
    for (name, member, more, says) in selections {
        refused(&["reduce", &case(name, member, more), "--out", o], says);
    }
    // None of them wrote anything.
    assert!(!out.exists());
}

/// A FORCE of 1.+300 times a direction of 1.+300 overflows: refused by card, SID and grid
/// (before: "peak translation 0" with exit 0).
#[test]
fn an_overflowing_load_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    let src = common::sample("plate_wing/plate_wing.bdf");
    for f in std::fs::read_dir(src.parent().unwrap()).unwrap() {
        let f = f.unwrap().path();
        if f.extension().is_some_and(|e| e == "inc") {
            std::fs::copy(&f, dir.path().join(f.file_name().unwrap())).unwrap();
        }
    }
    let text = std::fs::read_to_string(&src).unwrap().replace(
        "FORCE   10      900     0       1.      0.      0.      1.",
        "FORCE   10      900     0       1.+300  0.      0.      1.+300",
    );
    assert!(text.contains("1.+300  0."));
    let deck = dir.path().join("big.bdf");
    std::fs::write(&deck, text).unwrap();
    refused(
        &["solve", deck.to_str().unwrap()],
        "FORCE 10: on grid 900: F x N = 1e300 x (0e0, 0e0, 1e300) overflows: the load is not finite",
    );
}

/// Issue 17, class 9: a recipe whose deck is missing names the recipe and its key (before:
/// "INCLUDE: cannot read"), and a UTF-8 byte-order mark at the start of a recipe, a
/// beam-model file or a deck is not taken for content (before: "line 1 column 1").
#[test]
fn a_missing_deck_and_a_byte_order_mark() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("r.toml");
    std::fs::write(&p, "deck = \"nowhere.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [11]\n").unwrap();
    refused(&["reduce", p.to_str().unwrap()], "r.toml: `deck` names");
    refused(
        &["reduce", p.to_str().unwrap()],
        "nowhere.bdf, which is not a file (no such file: paths are relative to the recipe)",
    );
    // A deck given straight that is not there is the file's error, not an INCLUDE's.
    let missing = dir.path().join("nowhere.bdf");
    refused(&["check", missing.to_str().unwrap()], "FILE: cannot read");
    refused(&["solve", missing.to_str().unwrap()], "FILE: cannot read");
    // The box-beam recipe, its deck and one of its beam models, each led by a BOM.
    let bom = |text: &str| format!("\u{feff}{text}");
    let deck = std::fs::read_to_string(common::sample("box_beam/box_beam.bdf")).unwrap();
    std::fs::write(dir.path().join("box.bdf"), bom(&deck)).unwrap();
    let recipe = dir.path().join("box.toml");
    std::fs::write(&recipe, bom("deck = \"box.bdf\"\nunits = \"N, mm, t, s\"\n[[member]]\nname = \"beam\"\nstart = [0.0, 0.0, 0.0]\nend = [2000.0, 0.0, 0.0]\nnodes = [11]\n")).unwrap();
    let out = dir.path().join("out");
    let (code, text) = common::fem2beam_says(&[
        "reduce",
        recipe.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{text}");
    let model = std::fs::read_to_string(out.join("beam_11.json")).unwrap();
    let with_bom = dir.path().join("bom.json");
    std::fs::write(&with_bom, bom(&model)).unwrap();
    let (code, text) = common::fem2beam_says(&["beam", with_bom.to_str().unwrap(), "--modes", "2"]);
    assert_eq!(code, Some(0), "{text}");
}
