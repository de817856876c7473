//! The PBARL/PBEAML shapes as outlines, dimension by dimension as the QRG's figures draw
//! them (PBARL, figure 1; PBEAML uses the same figures): y_elem up, z_elem to the right.
//! The layout of each was checked against the QRG's own area formulas, which the tests
//! repeat. The round shapes (ROD, TUBE, TUBE2) are not polygons and are done in the parent.

use super::outline::{rect, Polygon};

/// Refuses a shape whose walls meet or overlap.
fn require(ok: bool, kind: &str, d: &[f64], what: &str) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(format!("section {kind} {d:?}: {what}"))
    }
}

/// The outline of shape `kind` with dimensions `d` (DIM1 = `d[0]`), or why it cannot be.
pub fn outline(kind: &str, d: &[f64]) -> Result<Vec<Polygon>, String> {
    let n = crate::bdf::cards::line::section_dimensions(kind)
        .ok_or_else(|| format!("unknown cross-section type '{kind}'"))?;
    if d.len() < n {
        return Err(format!(
            "section {kind} needs {n} dimensions, has {}",
            d.len()
        ));
    }
    if let Some(v) = d[..n].iter().find(|v| !v.is_finite() || **v <= 0.0) {
        return Err(format!(
            "section {kind} {d:?}: every dimension must be positive, one is {v}"
        ));
    }
    Ok(match kind {
        // DIM1 wide, DIM2 high.
        "BAR" => vec![rect(0.0, d[0], 0.0, d[1])],
        // DIM1 wide, DIM2 high, walls DIM3 (top and bottom) and DIM4 (sides).
        "BOX" => {
            require(
                2.0 * d[3] < d[0] && 2.0 * d[2] < d[1],
                kind,
                d,
                "the walls meet inside it",
            )?;
            frame(d[0], d[1], d[2], d[2], d[3], d[3])
        }
        // DIM1 wide, DIM2 high; walls DIM3 at the top, DIM4 at the bottom, DIM5 on the
        // right, DIM6 on the left.
        "BOX1" => {
            require(
                d[4] + d[5] < d[0] && d[2] + d[3] < d[1],
                kind,
                d,
                "the walls meet inside it",
            )?;
            frame(d[0], d[1], d[2], d[3], d[5], d[4])
        }
        // The web (DIM3 thick) on the left, full depth DIM2; flanges DIM4 thick reaching to
        // the width DIM1.
        "CHAN" => {
            require(
                2.0 * d[3] < d[1] && d[2] < d[0],
                kind,
                d,
                "the flanges fill the depth, or the web is wider than a flange",
            )?;
            vec![
                rect(0.0, d[2], 0.0, d[1]),
                rect(d[2], d[0], 0.0, d[3]),
                rect(d[2], d[0], d[1] - d[3], d[1]),
            ]
        }
        // Web DIM2 thick on the left, full depth DIM4; flanges DIM1 beyond the web, the clear
        // distance between them DIM3.
        "CHAN1" => {
            clear_web(kind, d)?;
            let tf = 0.5 * (d[3] - d[2]);
            vec![
                rect(0.0, d[1], 0.0, d[3]),
                rect(d[1], d[1] + d[0], 0.0, tf),
                rect(d[1], d[1] + d[0], d[3] - tf, d[3]),
            ]
        }
        // A base DIM2 thick across the width DIM4, legs DIM1 thick rising to the depth DIM3
        // at both ends.
        "CHAN2" => {
            require(
                d[2] > d[1] && d[3] > 2.0 * d[0],
                kind,
                d,
                "the base fills the depth, or the legs meet",
            )?;
            vec![
                rect(0.0, d[3], 0.0, d[1]),
                rect(0.0, d[0], d[1], d[2]),
                rect(d[3] - d[0], d[3], d[1], d[2]),
            ]
        }
        // An upright DIM2 thick and DIM3 deep, crossed at mid-depth by arms DIM4 thick of
        // DIM1 / 2 each.
        "CROSS" => {
            require(
                d[3] < d[2],
                kind,
                d,
                "the arms are thicker than the upright is deep",
            )?;
            let (h, y0) = (0.5 * d[0], 0.5 * (d[2] - d[3]));
            vec![
                rect(h, h + d[1], 0.0, d[2]),
                rect(0.0, h, y0, y0 + d[3]),
                rect(h + d[1], d[0] + d[1], y0, y0 + d[3]),
            ]
        }
        // Two uprights DIM2 / 2 thick and DIM3 deep, DIM1 apart, joined at mid-depth by a
        // web DIM4 thick.
        "H" => {
            require(
                d[3] < d[2],
                kind,
                d,
                "the web is thicker than the section is deep",
            )?;
            let (t, y0) = (0.5 * d[1], 0.5 * (d[2] - d[3]));
            vec![
                rect(0.0, t, 0.0, d[2]),
                rect(t, t + d[0], y0, y0 + d[3]),
                rect(t + d[0], d[0] + d[1], 0.0, d[2]),
            ]
        }
        // A hat DIM2 thick and DIM1 deep: crown DIM3 wide, feet DIM4 beyond the webs.
        "HAT" => {
            require(
                d[0] > 2.0 * d[1] && d[2] > 2.0 * d[1],
                kind,
                d,
                "the walls meet inside it",
            )?;
            hat(0.0, d[0], d[1], d[2], d[3])
        }
        // A hat DIM4 thick with crown DIM3 wide on a plate DIM1 wide and DIM5 thick, DIM2 deep
        // over all; its feet run to the plate's edges.
        "HAT1" => {
            require(
                d[1] > 2.0 * d[3] + d[4] && d[2] > 2.0 * d[3] && d[0] > d[2],
                kind,
                d,
                "the walls meet inside it, or the crown is wider than the plate",
            )?;
            let mut p = vec![rect(0.0, d[0], 0.0, d[4])];
            p.extend(hat(d[4], d[1] - d[4], d[3], d[2], 0.5 * (d[0] - d[2])));
            p
        }
        // A hexagon DIM2 wide and DIM3 high, its side corners DIM1 beyond the flat top and
        // bottom.
        "HEXA" => {
            require(
                d[1] > 2.0 * d[0],
                kind,
                d,
                "the flats vanish (DIM2 must exceed 2 DIM1)",
            )?;
            let (a, w, h) = (d[0], d[1], d[2]);
            vec![Polygon(vec![
                [a, 0.0],
                [w - a, 0.0],
                [w, 0.5 * h],
                [w - a, h],
                [a, h],
                [0.0, 0.5 * h],
            ])]
        }
        // Depth DIM1; flanges DIM2 x DIM5 at the bottom and DIM3 x DIM6 at the top; web DIM4.
        "I" => {
            require(
                d[4] + d[5] < d[0] && d[3] < d[1].min(d[2]),
                kind,
                d,
                "the flanges fill the depth, or the web is wider than a flange",
            )?;
            vec![
                rect(-0.5 * d[1], 0.5 * d[1], 0.0, d[4]),
                rect(-0.5 * d[3], 0.5 * d[3], d[4], d[0] - d[5]),
                rect(-0.5 * d[2], 0.5 * d[2], d[0] - d[5], d[0]),
            ]
        }
        // Flanges DIM1 + DIM2 wide, the web DIM2 thick with DIM3 clear between them, DIM4
        // deep over all.
        "I1" => {
            clear_web(kind, d)?;
            let (t, w) = (0.5 * (d[3] - d[2]), d[0] + d[1]);
            vec![
                rect(0.0, w, 0.0, t),
                rect(0.5 * d[0], 0.5 * d[0] + d[1], t, d[3] - t),
                rect(0.0, w, d[3] - t, d[3]),
            ]
        }
        // An angle: the leg along the bottom DIM1 long and DIM3 thick, the leg up the left
        // side DIM2 long and DIM4 thick.
        "L" => {
            require(
                d[3] < d[0] && d[2] < d[1],
                kind,
                d,
                "a leg is thicker than the other is long",
            )?;
            vec![rect(0.0, d[0], 0.0, d[2]), rect(0.0, d[3], d[2], d[1])]
        }
        // Flange DIM1 x DIM3 at the top, web DIM4 thick below it, DIM2 deep over all.
        "T" => {
            require(
                d[2] < d[1] && d[3] < d[0],
                kind,
                d,
                "the flange is as deep as the section, or the web wider than the flange",
            )?;
            let z = 0.5 * (d[0] - d[3]);
            vec![
                rect(0.0, d[0], d[1] - d[2], d[1]),
                rect(z, z + d[3], 0.0, d[1] - d[2]),
            ]
        }
        // An upright flange DIM1 deep and DIM3 thick on the right, a web DIM2 long and DIM4
        // thick reaching left from its middle.
        "T1" => {
            require(
                d[3] < d[0],
                kind,
                d,
                "the web is thicker than the flange is deep",
            )?;
            let y0 = 0.5 * (d[0] - d[3]);
            vec![
                rect(d[1], d[1] + d[2], 0.0, d[0]),
                rect(0.0, d[1], y0, y0 + d[3]),
            ]
        }
        // Flange DIM1 x DIM3 at the bottom, web DIM4 thick above it, DIM2 high over all.
        "T2" => {
            require(
                d[2] < d[1] && d[3] < d[0],
                kind,
                d,
                "the flange is as deep as the section, or the web wider than the flange",
            )?;
            let z = 0.5 * (d[0] - d[3]);
            vec![rect(0.0, d[0], 0.0, d[2]), rect(z, z + d[3], d[2], d[1])]
        }
        // A web DIM2 thick with DIM3 clear between its flanges, DIM4 deep over all; the top
        // flange reaches DIM1 to the left, the bottom one DIM1 to the right.
        "Z" => {
            clear_web(kind, d)?;
            let t = 0.5 * (d[3] - d[2]);
            let (a, w) = (d[0], d[1]);
            vec![
                rect(a, 2.0 * a + w, 0.0, t),
                rect(a, a + w, t, d[3] - t),
                rect(0.0, a + w, d[3] - t, d[3]),
            ]
        }
        // Two cells side by side, DIM1 wide and DIM2 high over all. The middle wall DIM5
        // thick is centred DIM3 from the left edge; outer walls DIM4 (left) and DIM6
        // (right); top and bottom DIM7 and DIM8 over the left cell, DIM9 and DIM10 over
        // the right one.
        "DBOX" => {
            let (w, h, zm, tm) = (d[0], d[1], d[2], 0.5 * d[4]);
            require(
                d[3] < zm - tm && zm + tm < w - d[5] && d[6] + d[7] < h && d[8] + d[9] < h,
                kind,
                d,
                "the walls meet inside a cell",
            )?;
            vec![
                rect(0.0, d[3], 0.0, h),
                rect(zm - tm, zm + tm, 0.0, h),
                rect(w - d[5], w, 0.0, h),
                rect(d[3], zm - tm, h - d[6], h),
                rect(d[3], zm - tm, 0.0, d[7]),
                rect(zm + tm, w - d[5], h - d[8], h),
                rect(zm + tm, w - d[5], 0.0, d[9]),
            ]
        }
        _ => return Err(format!("section {kind} is not drawn with straight sides")),
    })
}

/// CHAN1, I1 and Z give their web's clear length DIM3 inside the depth DIM4.
fn clear_web(kind: &str, d: &[f64]) -> Result<(), String> {
    require(
        d[2] < d[3],
        kind,
        d,
        "the web's clear length DIM3 must be less than the depth DIM4",
    )
}

/// A rectangular frame w x h: top and bottom walls (full width), left and right walls
/// between them.
fn frame(w: f64, h: f64, top: f64, bottom: f64, left: f64, right: f64) -> Vec<Polygon> {
    vec![
        rect(0.0, w, h - top, h),
        rect(0.0, w, 0.0, bottom),
        rect(0.0, left, bottom, h - top),
        rect(w - right, w, bottom, h - top),
    ]
}

/// A hat of wall t standing on y = y0, its crown (c wide over the webs' outer faces) at
/// y0 + depth, its feet reaching `foot` beyond the webs; the left foot starts at z = 0.
fn hat(y0: f64, depth: f64, t: f64, c: f64, foot: f64) -> Vec<Polygon> {
    let (zl, zr) = (foot, foot + c);
    vec![
        rect(0.0, zl + t, y0, y0 + t),
        rect(zr - t, zr + foot, y0, y0 + t),
        rect(zl, zl + t, y0 + t, y0 + depth - t),
        rect(zr - t, zr, y0 + t, y0 + depth - t),
        rect(zl, zr, y0 + depth - t, y0 + depth),
    ]
}
