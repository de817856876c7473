//! Cross-section properties of PBARL/PBEAML shapes, from the dimension conventions of the
//! NASTRAN QRG (PBARL, "cross-section types"): every shape of MSC's beam library MSCBML0.
//! The straight-sided ones are drawn as outlines ([`shapes`]) and integrated exactly
//! ([`outline`]); the round ones have closed forms. Torsion constants are in [`torsion`].

pub mod outline;
pub mod shapes;
pub mod thin_walled;
pub mod torsion;

use std::f64::consts::PI;

use outline::moments;

/// Section constants for bending and torsion, about the centroid in the element axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionConstants {
    pub a: f64,
    /// Bending in plane 1 (x-y), about the element z axis.
    pub i1: f64,
    /// Bending in plane 2 (x-z), about the element y axis.
    pub i2: f64,
    /// The product of inertia, integral of y z over the section.
    pub i12: f64,
    pub j: f64,
}

/// Outer and inner radius of the round shapes.
fn round(kind: &str, d: &[f64]) -> Option<Result<(f64, f64), String>> {
    let radii = match kind {
        // DIM1 = radius.
        "ROD" => (d.first()?, &0.0),
        // DIM1 = outer radius, DIM2 = inner radius.
        "TUBE" => (d.first()?, d.get(1)?),
        _ => {
            if kind != "TUBE2" {
                return None;
            }
            // DIM1 = outer radius, DIM2 = wall thickness.
            let (ro, t) = (*d.first()?, *d.get(1)?);
            return Some(if ro > 0.0 && t > 0.0 && t <= ro {
                Ok((ro, ro - t))
            } else {
                Err(format!(
                    "section TUBE2 {d:?}: the wall must be positive and no thicker than the radius"
                ))
            });
        }
    };
    let (ro, ri) = (*radii.0, *radii.1);
    Some(if ro > 0.0 && ri >= 0.0 && ri < ro {
        Ok((ro, ri))
    } else {
        Err(format!(
            "section {kind} {d:?}: the radii must satisfy 0 <= inner < outer"
        ))
    })
}

/// Area of a PBARL/PBEAML section of type `kind` with dimensions `d`.
pub fn area(kind: &str, d: &[f64]) -> Result<f64, String> {
    if let Some(r) = round(kind, d) {
        let (ro, ri) = r?;
        return Ok(PI * (ro * ro - ri * ri));
    }
    if d.is_empty() && crate::bdf::cards::line::section_dimensions(kind).is_some() {
        return Err(format!("section {kind} has no dimensions"));
    }
    Ok(moments(&shapes::outline(kind, d)?).a)
}

/// Stiffness constants of the standard shapes about their centroid, in the element axes as
/// the QRG's figures draw them (y_elem up, z_elem to the right), so that I1 (plane 1, about
/// z) takes the height and is an I-beam's strong axis, and the angle L with its legs along
/// +y and +z has a negative I12. PBARL puts the element axis at the shear centre and does
/// not account for the offset of the neutral axis from it (QRG PBARL, remark 4), so these
/// centroidal constants are what it uses. J: [`torsion`], strip lengths to the mid-planes
/// of the walls they join.
pub fn constants(kind: &str, d: &[f64]) -> Result<SectionConstants, String> {
    if let Some(r) = round(kind, d) {
        let (ro, ri) = r?;
        let i = PI * (ro.powi(4) - ri.powi(4)) / 4.0;
        return Ok(SectionConstants {
            a: PI * (ro * ro - ri * ri),
            i1: i,
            i2: i,
            i12: 0.0,
            j: 2.0 * i,
        });
    }
    let m = moments(&shapes::outline(kind, d)?);
    let j = torsion_constant(kind, d);
    // Round-off leaves a few ulps of product in the symmetric shapes.
    let i12 = if m.i12.abs() <= 1e-12 * (m.i1 * m.i2).sqrt() {
        0.0
    } else {
        m.i12
    };
    Ok(SectionConstants {
        a: m.a,
        i1: m.i1,
        i2: m.i2,
        i12,
        j,
    })
}

/// Whether the shape's shear centre is its centroid: two axes of symmetry, or the Z's
/// symmetry about a point. PBEAML puts the element axis at the shear centre and offsets the
/// neutral axis to the centroid; for these shapes there is nothing to offset.
pub fn centred(kind: &str, d: &[f64]) -> bool {
    let eq = |i: usize, j: usize| d.get(i).is_some() && d.get(i) == d.get(j);
    match kind {
        "BAR" | "ROD" | "TUBE" | "TUBE2" | "BOX" | "CROSS" | "H" | "I1" | "HEXA" | "Z" => true,
        "I" => eq(1, 2) && eq(4, 5),
        "BOX1" => eq(2, 3) && eq(4, 5),
        "DBOX" => {
            d.len() >= 10 && d[2] == 0.5 * d[0] && eq(3, 5) && eq(6, 7) && eq(6, 8) && eq(6, 9)
        }
        _ => false,
    }
}

/// The shear centre (z, y) of a shape, in the outline's coordinates
/// ([`shapes::outline`]), by thin-walled theory on the walls' mid-planes: where the walls
/// of a T or an angle meet; a channel's at e = 3 b^2 t_f / (h t_w + 6 b t_f) behind its web,
/// b the flange from the web's mid-plane and h between the flanges' (Gere, Mechanics of
/// Materials, section 6.9); an I's on its web, dividing the flanges' distance h as
/// h I_top / (I_top + I_bottom) from the bottom one, I each flange's own about the web; a
/// hat's, a hat on a plate's and an unsymmetric box's or double box's from the shear flow
/// along their walls ([`thin_walled`]). `None` only if that flow cannot be found.
pub fn shear_centre(kind: &str, d: &[f64]) -> Option<[f64; 2]> {
    // Only a shape with an outline has one (and its dimensions are all there).
    shapes::outline(kind, d).ok()?;
    let behind = |b: f64, h: f64, tf: f64, tw: f64| 3.0 * b * b * tf / (h * tw + 6.0 * b * tf);
    Some(match kind {
        "T" => [0.5 * d[0], d[1] - 0.5 * d[2]],
        "T2" => [0.5 * d[0], 0.5 * d[2]],
        "T1" => [d[1] + 0.5 * d[2], 0.5 * d[0]],
        "L" => [0.5 * d[3], 0.5 * d[2]],
        "CHAN" => {
            let e = behind(d[0] - 0.5 * d[2], d[1] - d[3], d[3], d[2]);
            [0.5 * d[2] - e, 0.5 * d[1]]
        }
        "CHAN1" => {
            let tf = 0.5 * (d[3] - d[2]);
            let e = behind(d[0] + 0.5 * d[1], d[3] - tf, tf, d[1]);
            [0.5 * d[1] - e, 0.5 * d[3]]
        }
        // Open upwards: the shear centre lies below the base.
        "CHAN2" => {
            let e = behind(d[2] - 0.5 * d[1], d[3] - d[0], d[0], d[1]);
            [0.5 * d[3], 0.5 * d[1] - e]
        }
        // BOX1's walls (top DIM3, bottom DIM4, right DIM5, left DIM6) close one cell.
        "BOX1" if !centred(kind, d) => {
            let (zl, zr) = (0.5 * d[5], d[0] - 0.5 * d[4]);
            let (yb, yt) = (0.5 * d[3], d[1] - 0.5 * d[2]);
            let p = [[zl, yb], [zr, yb], [zr, yt], [zl, yt], [zl, yb]];
            thin_walled::path_shear_centre(&p, &[d[3], d[4], d[2], d[5]])?
        }
        // A hat on a plate: the plate's mid-line (its outboard parts as thick as plate and
        // feet together), the webs up from it and the crown between them.
        "HAT1" => {
            let (w, h, c, t, tp) = (d[0], d[1], d[2], d[3], d[4]);
            let (zl, zr) = (0.5 * (w - c) + 0.5 * t, 0.5 * (w + c) - 0.5 * t);
            let (yp, yc) = (0.5 * tp, h - 0.5 * t);
            let wall = |a, b, t| thin_walled::Wall { a, b, t };
            thin_walled::walls_shear_centre(&[
                wall([0.0, yp], [zl, yp], tp + t),
                wall([zl, yp], [zr, yp], tp),
                wall([zr, yp], [w, yp], tp + t),
                wall([zl, yp], [zl, yc], t),
                wall([zl, yc], [zr, yc], t),
                wall([zr, yc], [zr, yp], t),
            ])?
        }
        // Two cells: the middle wall runs between the mean of the cells' top and bottom
        // mid-lines, and each cell's top and bottom run straight to its ends.
        "DBOX" if !centred(kind, d) => {
            let (w, h, zm) = (d[0], d[1], d[2]);
            let (zl, zr) = (0.5 * d[3], w - 0.5 * d[5]);
            let (tl, bl) = (h - 0.5 * d[6], 0.5 * d[7]);
            let (tr, br) = (h - 0.5 * d[8], 0.5 * d[9]);
            let (tm, bm) = (0.5 * (tl + tr), 0.5 * (bl + br));
            let wall = |a, b, t| thin_walled::Wall { a, b, t };
            thin_walled::walls_shear_centre(&[
                wall([zl, bl], [zm, bm], d[7]),
                wall([zm, bm], [zr, br], d[9]),
                wall([zr, br], [zr, tr], d[5]),
                wall([zr, tr], [zm, tm], d[8]),
                wall([zm, tm], [zl, tl], d[6]),
                wall([zl, tl], [zl, bl], d[3]),
                wall([zm, bm], [zm, tm], d[4]),
            ])?
        }
        // The hat's walls form one chain, foot to foot.
        "HAT" => {
            let (t, z1, z2) = (d[1], d[3] + 0.5 * d[1], d[3] + d[2] - 0.5 * d[1]);
            let (y0, y1) = (0.5 * t, d[0] - 0.5 * t);
            let p = [
                [0.0, y0],
                [z1, y0],
                [z1, y1],
                [z2, y1],
                [z2, y0],
                [2.0 * d[3] + d[2], y0],
            ];
            thin_walled::path_shear_centre(&p, &[t; 5])?
        }
        "I" => {
            let (bottom, top) = (d[4] * d[1].powi(3), d[5] * d[2].powi(3));
            let h = d[0] - 0.5 * (d[4] + d[5]);
            [0.0, 0.5 * d[4] + h * top / (top + bottom)]
        }
        _ if centred(kind, d) => {
            let m = moments(&shapes::outline(kind, d).ok()?);
            [m.zc, m.yc]
        }
        _ => return None,
    })
}

/// The neutral axis (y, z) in element axes measured from the shear centre, the offset a
/// PBEAML of this shape carries (QRG PBEAML remark 5: the element axis is at the shear
/// centre). Zero for the round shapes; an error for a shape whose shear centre is not
/// known here.
pub fn neutral_axis(kind: &str, d: &[f64]) -> Result<[f64; 2], String> {
    if round(kind, d).is_some() {
        return Ok([0.0, 0.0]);
    }
    let m = moments(&shapes::outline(kind, d)?);
    let sc = shear_centre(kind, d).ok_or_else(|| {
        format!("section {kind} {d:?}: its shear centre is not known here, so its neutral axis offset is not supported yet")
    })?;
    let offset = [m.yc - sc[1], m.zc - sc[0]];
    // Round-off in a centred shape.
    let scale = m.a.sqrt();
    Ok(offset.map(|v| if v.abs() <= 1e-12 * scale { 0.0 } else { v }))
}

/// J of a straight-sided shape whose outline [`shapes::outline`] has accepted.
fn torsion_constant(kind: &str, d: &[f64]) -> f64 {
    use torsion::{cell, open, two_cells};
    match kind {
        "BAR" => torsion::rectangle(d[0], d[1]),
        // Midline widths and heights of the cell.
        "BOX" => cell(d[0] - d[3], d[1] - d[2], [d[2], d[2], d[3], d[3]]),
        "BOX1" => cell(
            d[0] - 0.5 * (d[4] + d[5]),
            d[1] - 0.5 * (d[2] + d[3]),
            [d[2], d[3], d[5], d[4]],
        ),
        "DBOX" => {
            let h = d[1];
            let left = (
                d[2] - 0.5 * d[3],
                h - 0.5 * (d[6] + d[7]),
                [d[6], d[7], d[3]],
            );
            let right = (
                d[0] - 0.5 * d[5] - d[2],
                h - 0.5 * (d[8] + d[9]),
                [d[8], d[9], d[5]],
            );
            two_cells(left, right, d[4])
        }
        // The hat's crown, webs and the plate close a cell; the plate and feet outboard of
        // the webs are open strips of their joint thickness.
        "HAT1" => {
            let (b, h) = (d[2] - d[3], d[1] - 0.5 * (d[3] + d[4]));
            let strip = 0.5 * (d[0] - b);
            cell(b, h, [d[3], d[4], d[3], d[3]]) + open(&[(strip, d[3] + d[4]); 2])
        }
        "HEXA" => match shapes::outline(kind, d) {
            Ok(p) => torsion::prandtl(&p[0]),
            Err(_) => f64::NAN,
        },
        _ => open(&open_strips(kind, d)),
    }
}

/// The (length, thickness) strips of the open thin-walled shapes.
fn open_strips(kind: &str, d: &[f64]) -> Vec<(f64, f64)> {
    match kind {
        // Flange, then the web to the flange's mid-plane.
        "T" | "T2" => vec![(d[0], d[2]), (d[1] - 0.5 * d[2], d[3])],
        "T1" => vec![(d[0], d[2]), (d[1] + 0.5 * d[2], d[3])],
        "I" => vec![
            (d[1], d[4]),
            (d[2], d[5]),
            (d[0] - 0.5 * (d[4] + d[5]), d[3]),
        ],
        "I1" => {
            let t = 0.5 * (d[3] - d[2]);
            vec![(d[0] + d[1], t), (d[0] + d[1], t), (d[2] + t, d[1])]
        }
        // Flanges from the web's mid-plane, the web between the flanges' mid-planes.
        "CHAN" => vec![(d[0] - 0.5 * d[2], d[3]); 2]
            .into_iter()
            .chain([(d[1] - d[3], d[2])])
            .collect(),
        "CHAN1" | "Z" => {
            let t = 0.5 * (d[3] - d[2]);
            vec![
                (d[0] + 0.5 * d[1], t),
                (d[0] + 0.5 * d[1], t),
                (d[3] - t, d[1]),
            ]
        }
        "CHAN2" => vec![
            (d[3] - d[0], d[1]),
            (d[2] - 0.5 * d[1], d[0]),
            (d[2] - 0.5 * d[1], d[0]),
        ],
        "CROSS" => vec![(d[2], d[1]), (d[0] + d[1], d[3])],
        "H" => vec![
            (d[2], 0.5 * d[1]),
            (d[2], 0.5 * d[1]),
            (d[0] + 0.5 * d[1], d[3]),
        ],
        // Crown between the webs' mid-planes, webs between the crown's and the feet's,
        // feet from the webs' mid-planes: all of thickness DIM2.
        "HAT" => vec![(d[2] + 2.0 * d[0] + 2.0 * d[3] - 2.0 * d[1], d[1])],
        "L" => vec![(d[0] - 0.5 * d[3], d[2]), (d[1] - 0.5 * d[2], d[3])],
        _ => vec![],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn areas_by_hand() {
        let pi = std::f64::consts::PI;
        assert_eq!(area("BAR", &[2.0, 3.0]), Ok(6.0));
        assert_eq!(area("ROD", &[2.0]), Ok(4.0 * pi));
        assert_eq!(area("TUBE", &[2.0, 1.0]), Ok(3.0 * pi));
        assert_eq!(area("TUBE2", &[2.0, 1.0]), Ok(3.0 * pi));
        // T2: 4 x 1 flange on a 5-deep section with a 0.5 web: 4 + 4 x 0.5.
        assert_eq!(area("T2", &[4.0, 5.0, 1.0, 0.5]), Ok(6.0));
        // I: depth 10, flanges 4 x 1 and 3 x 1, web 0.5: 4 + 3 + 8 x 0.5.
        assert_eq!(area("I", &[10.0, 4.0, 3.0, 0.5, 1.0, 1.0]), Ok(11.0));
        // A hat as thick as it is deep has no inside.
        assert!(area("HAT", &[1.0; 4]).is_err());
        assert!(area("BAR", &[1.0, -1.0]).is_err());
    }

    #[test]
    fn constants_by_hand() {
        // A bar 2 wide (DIM1, along z) and 1 high (DIM2, along y): I1 about z = 2 x 1 / 12,
        // I2 = 1 x 8 / 12; J by Roark: 2 x 1 x (1/3 - 0.21 x 0.5 x (1 - 1/192)) = 0.45776...
        let c = constants("BAR", &[2.0, 1.0]).unwrap();
        assert!((c.i1 - 2.0 / 12.0).abs() < 1e-15 && (c.i2 - 8.0 / 12.0).abs() < 1e-15);
        assert!((c.j - 2.0 * (1.0 / 3.0 - 0.105 * (1.0 - 1.0 / 192.0))).abs() < 1e-12);
        let pi = std::f64::consts::PI;
        let r = constants("ROD", &[1.0]).unwrap();
        assert!((r.j - pi / 2.0).abs() < 1e-15);
    }

    #[test]
    fn open_and_closed_sections_by_hand() {
        // T2: flange 4 x 1, height 5, web 0.5 (so 4 x 0.5 above the flange). Centroid
        // y = (4 x 0.5 + 2 x 3) / 6 = 4/3; I1 = 4/12 + 4 (5/6)^2 + 0.5 x 64/12 + 2 (5/3)^2
        // = 1/3 + 25/9 + 8/3 + 50/9 = 102/9; I2 = (1 x 64 + 4 x 0.125) / 12 = 64.5/12;
        // J = (4 x 1 + 4.5 x 0.125) / 3 = 4.5625/3.
        let t = constants("T2", &[4.0, 5.0, 1.0, 0.5]).unwrap();
        assert!((t.a - 6.0).abs() < 1e-14);
        assert!((t.i1 - 102.0 / 9.0).abs() < 1e-12, "{}", t.i1);
        assert!((t.i2 - 64.5 / 12.0).abs() < 1e-12);
        assert!((t.j - 4.5625 / 3.0).abs() < 1e-12);
        // A symmetric I (depth 10, flanges 4 x 1, web 0.5): I1 = (4 x 1000 - 3.5 x 512) / 12
        // (the box minus the two voids beside the web); I2 = (2 x 64 + 8 x 0.125) / 12.
        let i = constants("I", &[10.0, 4.0, 4.0, 0.5, 1.0, 1.0]).unwrap();
        assert!(
            (i.i1 - (4000.0 - 3.5 * 512.0) / 12.0).abs() < 1e-10,
            "{}",
            i.i1
        );
        assert!((i.i2 - 129.0 / 12.0).abs() < 1e-12);
        assert!((i.j - (8.0 + 9.0 * 0.125) / 3.0).abs() < 1e-12);
        // A square tube 10 x 10, walls 1: I = (10^4 - 8^4) / 12; J by Bredt, 2 t^2 (b - t)^4 /
        // (2 b t - 2 t^2) = 2 x 6561 / 18 = 729, which is 4 A_m^2 t / perimeter = 4 x 81^2 / 36.
        let b = constants("BOX", &[10.0, 10.0, 1.0, 1.0]).unwrap();
        assert!((b.a - 36.0).abs() < 1e-12);
        assert!((b.i1 - (1e4 - 4096.0) / 12.0).abs() < 1e-10 && (b.i1 - b.i2).abs() < 1e-10);
        assert!((b.j - 729.0).abs() < 1e-10, "{}", b.j);
        assert!(constants("BOX", &[2.0, 2.0, 1.0, 0.5]).is_err());
        // CHAN: flanges 4 x 1, depth 10, web 0.5. A = 8 + 4 = 12; I1 = (4 x 1000 - 3.5 x
        // 512) / 12, as the I; the centroid z = (8 x 2 + 4 x 0.25) / 12 = 17/12, and I2 =
        // 2 (64/12 + 4 (2 - 17/12)^2) + 8 x 0.125/12 + 4 (0.25 - 17/12)^2.
        let c = constants("CHAN", &[4.0, 10.0, 0.5, 1.0]).unwrap();
        let zc = 17.0 / 12.0;
        let i2 = 2.0 * (64.0 / 12.0 + 4.0 * (2.0f64 - zc).powi(2))
            + 1.0 / 12.0
            + 4.0 * (0.25f64 - zc).powi(2);
        assert!((c.a - 12.0).abs() < 1e-12);
        assert!((c.i1 - (4000.0 - 3.5 * 512.0) / 12.0).abs() < 1e-10);
        assert!((c.i2 - i2).abs() < 1e-10, "{} {i2}", c.i2);
        assert!((c.j - (2.0 * 3.75 + 9.0 * 0.125) / 3.0).abs() < 1e-12);
    }

    /// MSC's own area expressions for its beam library (as pyNastran's bars.py lists them),
    /// which fix how the dimensions lie in each figure.
    fn msc_area(kind: &str, d: &[f64]) -> f64 {
        let d = |i: usize| d[i - 1];
        match kind {
            "I1" => d(2) * d(3) + (d(4) - d(3)) * (d(1) + d(2)),
            "CHAN" => 2.0 * d(1) * d(4) + (d(2) - 2.0 * d(4)) * d(3),
            "CHAN1" => d(2) * d(3) + (d(4) - d(3)) * (d(1) + d(2)),
            "CHAN2" => 2.0 * d(1) * d(3) + (d(4) - 2.0 * d(1)) * d(2),
            "T" | "T2" => d(1) * d(3) + (d(2) - d(3)) * d(4),
            "T1" => d(1) * d(3) + d(2) * d(4),
            "BOX" => 2.0 * d(1) * d(3) + 2.0 * (d(2) - 2.0 * d(3)) * d(4),
            "BOX1" => d(2) * d(6) + d(2) * d(5) + (d(1) - d(5) - d(6)) * (d(3) + d(4)),
            "CROSS" => d(2) * d(3) + 2.0 * (0.5 * d(1)) * d(4),
            "H" => 2.0 * (0.5 * d(2)) * d(3) + d(1) * d(4),
            "Z" => d(2) * d(3) + (d(4) - d(3)) * (d(1) + d(2)),
            "HEXA" => (d(2) - 2.0 * d(1)) * d(3) + d(3) * d(1),
            "HAT" => d(2) * d(3) + 2.0 * (d(1) - d(2)) * d(2) + 2.0 * d(2) * d(4),
            "HAT1" => {
                d(1) * d(5) + d(3) * d(4) + (d(1) - d(3)) * d(4) + 2.0 * (d(2) - d(5) - d(4)) * d(4)
            }
            "DBOX" => {
                (d(2) * d(3) - (d(2) - d(7) - d(8)) * (d(3) - (0.5 * d(5) + d(4))))
                    + ((d(1) - d(3)) * d(2)
                        - (d(2) - (d(9) + d(10))) * (d(1) - d(3) - 0.5 * d(5) - d(6)))
            }
            // The I's expression, and the angle's from its two legs.
            "I" => d(3) * d(6) + d(2) * d(5) + (d(1) - (d(5) + d(6))) * d(4),
            "L" => d(1) * d(3) + (d(2) - d(3)) * d(4),
            _ => panic!("{kind}"),
        }
    }

    /// Every straight-sided shape, with dimensions that give each wall its own size.
    const SHAPES: [(&str, &[f64]); 18] = [
        ("BOX", &[4.0, 3.0, 0.375, 0.5]),
        ("BOX1", &[4.0, 3.0, 0.375, 0.5, 0.25, 0.75]),
        ("CHAN", &[2.0, 4.0, 0.25, 0.5]),
        ("CHAN1", &[0.75, 1.0, 3.5, 4.0]),
        ("CHAN2", &[0.375, 0.5, 2.0, 4.0]),
        ("CROSS", &[1.5, 0.375, 3.0, 0.25]),
        (
            "DBOX",
            &[8.0, 3.0, 3.0, 0.5, 0.625, 0.75, 0.375, 0.25, 0.5, 0.375],
        ),
        ("H", &[2.0, 0.75, 3.5, 0.2]),
        ("HAT", &[1.25, 0.25, 1.5, 0.5]),
        ("HAT1", &[4.0, 2.0, 1.5, 0.1875, 0.375]),
        ("HEXA", &[0.5, 2.0, 1.5]),
        ("I", &[5.0, 2.0, 3.0, 0.25, 0.375, 0.5]),
        ("I1", &[1.0, 0.75, 4.0, 5.0]),
        ("L", &[3.0, 6.0, 0.375, 0.625]),
        ("T", &[3.0, 4.0, 0.375, 0.25]),
        ("T1", &[3.0, 3.5, 0.375, 0.25]),
        ("T2", &[3.0, 4.0, 0.375, 0.5]),
        ("Z", &[1.125, 0.5, 3.5, 4.0]),
    ];

    #[test]
    fn every_outline_has_mscs_area() {
        for (kind, d) in SHAPES {
            let a = area(kind, d).unwrap();
            let msc = msc_area(kind, d);
            assert!((a / msc - 1.0).abs() < 1e-13, "{kind}: {a} against {msc}");
            let c = constants(kind, d).unwrap();
            assert!(c.i1 > 0.0 && c.i2 > 0.0 && c.j > 0.0, "{kind}: {c:?}");
            assert!(c.i1 * c.i2 > c.i12 * c.i12, "{kind}: {c:?}");
        }
    }

    #[test]
    fn symmetric_shapes_by_hand() {
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
        // CROSS [D1, D2, D3, D4]: the upright D2 x D3 and the arms D1 x D4 through it.
        let [a1, a2, a3, a4] = [1.5, 0.375, 3.0, 0.25];
        let c = constants("CROSS", &[a1, a2, a3, a4]).unwrap();
        assert!(close(c.i1, (a2 * a3.powi(3) + a1 * a4.powi(3)) / 12.0));
        assert!(close(
            c.i2,
            (a3 * a2.powi(3) + a4 * ((a1 + a2).powi(3) - a2.powi(3))) / 12.0
        ));
        assert!(c.i12 == 0.0);
        // H [D1, D2, D3, D4]: two uprights D2/2 x D3, D1 apart, and the web D1 x D4.
        let [h1, h2, h3, h4] = [2.0, 0.75, 3.5, 0.2];
        let c = constants("H", &[h1, h2, h3, h4]).unwrap();
        assert!(close(c.i1, (h2 * h3.powi(3) + h1 * h4.powi(3)) / 12.0));
        assert!(close(
            c.i2,
            (h3 * ((h1 + h2).powi(3) - h1.powi(3)) + h4 * h1.powi(3)) / 12.0
        ));
        // I1 [D1, D2, D3, D4]: the box (D1 + D2) x D4 less the two slots D1/2 x D3.
        let [b1, b2, b3, b4] = [1.0, 0.75, 4.0, 5.0];
        let c = constants("I1", &[b1, b2, b3, b4]).unwrap();
        let t = 0.5 * (b4 - b3);
        assert!(close(
            c.i1,
            ((b1 + b2) * b4.powi(3) - b1 * b3.powi(3)) / 12.0
        ));
        assert!(close(
            c.i2,
            (2.0 * t * (b1 + b2).powi(3) + b3 * b2.powi(3)) / 12.0
        ));
        // CHAN1 has the I1's depth-wise layout, CHAN2 is the box D4 x D3 less the slot.
        let c = constants("CHAN1", &[b1, b2, b3, b4]).unwrap();
        assert!(close(
            c.i1,
            ((b1 + b2) * b4.powi(3) - b1 * b3.powi(3)) / 12.0
        ));
        let [c1, c2, c3, c4] = [0.375, 0.5, 2.0, 4.0];
        let c = constants("CHAN2", &[c1, c2, c3, c4]).unwrap();
        assert!(close(
            c.i2,
            (c3 * c4.powi(3) - (c3 - c2) * (c4 - 2.0 * c1).powi(3)) / 12.0
        ));
        // A regular hexagon of side s (DIM1 = s/2, DIM2 = 2s, DIM3 = sqrt(3) s): I = 5
        // sqrt(3) s^4 / 16 about every centroidal axis.
        let s = 1.3;
        let c = constants("HEXA", &[0.5 * s, 2.0 * s, 3f64.sqrt() * s]).unwrap();
        let i = 5.0 * 3f64.sqrt() * s.powi(4) / 16.0;
        assert!(close(c.i1, i) && close(c.i2, i), "{c:?} {i}");
        // Its J lies between the inscribed and circumscribed circles' (Saint-Venant: the
        // stiffness grows with the section), and near A^4 / (4 pi^2 Ip), Saint-Venant's
        // estimate for compact sections.
        let pi = std::f64::consts::PI;
        let r_in = 0.5 * 3f64.sqrt() * s;
        assert!(
            c.j > pi * r_in.powi(4) / 2.0 && c.j < pi * s.powi(4) / 2.0,
            "{}",
            c.j
        );
        let estimate = c.a.powi(4) / (4.0 * pi * pi * 2.0 * i);
        assert!((c.j / estimate - 1.0).abs() < 0.05, "{} {estimate}", c.j);
    }

    #[test]
    fn unsymmetric_shapes_by_hand() {
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
        // The angle L [D1, D2, D3, D4]: NX Nastran's element library gives its product of
        // inertia (as pyNastran transcribes it) with yc, zc measured from the legs'
        // mid-planes, b1 = D1 - D4 and h2 = D2 - D3 the legs' free lengths:
        // I12 = zc yc t1 t2 - b1 t1 yc ((b1 + t2)/2 - zc) - h2 t2 zc ((h2 + t1)/2 - yc).
        let [w, h, t1, t2] = [3.0, 6.0, 0.375, 0.625];
        let (b1, h2) = (w - t2, h - t1);
        let a = w * t1 + h2 * t2;
        let yc = t2 * h2 * (h2 + t1) / (2.0 * a);
        let zc = t1 * b1 * (b1 + t2) / (2.0 * a);
        let i12 = zc * yc * t1 * t2
            - b1 * t1 * yc * (0.5 * (b1 + t2) - zc)
            - h2 * t2 * zc * (0.5 * (h2 + t1) - yc);
        let c = constants("L", &[w, h, t1, t2]).unwrap();
        assert!(i12 < 0.0 && close(c.i12, i12), "{} against {i12}", c.i12);
        // The Z [D1, D2, D3, D4]: point-symmetric about the web's centre; the top flange
        // (D1 + D2) x t reaches left, the bottom one right, so I12 = -2 (D1 + D2) t (D1 / 2)
        // ((D4 - t) / 2), t = (D4 - D3) / 2.
        let [f, tw, hw, d] = [1.125, 0.5, 3.5, 4.0];
        let t = 0.5 * (d - hw);
        let c = constants("Z", &[f, tw, hw, d]).unwrap();
        assert!(close(c.i12, -(f + tw) * t * f * (d - t) / 2.0), "{}", c.i12);
        // BOX1 with every wall different: top and bottom span the width and the sides sit
        // between them at mid-height y_m, so I12 = -A (D1/2 - zc)(y_m - yc).
        let d = [4.0, 3.0, 0.375, 0.5, 0.25, 0.75];
        let m = outline::moments(&shapes::outline("BOX1", &d).unwrap());
        let ym = 0.5 * (d[3] + d[1] - d[2]);
        let c = constants("BOX1", &d).unwrap();
        assert!(
            close(c.i12, -m.a * (0.5 * d[0] - m.zc) * (ym - m.yc)),
            "{}",
            c.i12
        );
        // With its walls in equal pairs BOX1 is the BOX.
        let b = constants("BOX", &[4.0, 3.0, 0.375, 0.5]).unwrap();
        let b1 = constants("BOX1", &[4.0, 3.0, 0.375, 0.375, 0.5, 0.5]).unwrap();
        assert!(close(b.i1, b1.i1) && close(b.i2, b1.i2) && close(b.j, b1.j) && b1.i12 == 0.0);
    }

    #[test]
    fn torsion_of_the_new_shapes_by_hand() {
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
        // The angle's legs to each other's mid-planes (NX's J = (t1^3 b + t2^3 h) / 3 with
        // b = D1 - D4/2, h = D2 - D3/2).
        let c = constants("L", &[3.0, 6.0, 0.375, 0.625]).unwrap();
        let j = (0.375f64.powi(3) * (3.0 - 0.3125) + 0.625f64.powi(3) * (6.0 - 0.1875)) / 3.0;
        assert!(close(c.j, j));
        // A HAT of uniform wall t: its midline is crown (D3 - t) + webs 2 (D1 - t) + feet
        // 2 (D4 + t/2) long.
        let (d1, t, d3, d4) = (1.25, 0.25, 1.5, 0.5);
        let c = constants("HAT", &[d1, t, d3, d4]).unwrap();
        let l = (d3 - t) + 2.0 * (d1 - t) + 2.0 * (d4 + 0.5 * t);
        assert!(close(c.j, l * t.powi(3) / 3.0));
        // DBOX with two equal cells and equal walls: the middle wall carries nothing and
        // J is the outer loop's, as BOX would give for the whole.
        let dbox = constants("DBOX", &[8.0, 3.0, 4.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]).unwrap();
        let bx = constants("BOX", &[8.0, 3.0, 0.5, 0.5]).unwrap();
        assert!(close(dbox.j, bx.j), "{} {}", dbox.j, bx.j);
    }

    #[test]
    fn shear_centres_agree_with_the_shear_flow() {
        // The closed forms against the flow along the mid-lines (thin_walled), for a CHAN
        // and a CHAN2. The I's walls branch, so its closed form is checked by hand.
        let d = [4.0, 10.0, 0.5, 1.0];
        let b = d[0] - 0.5 * d[2];
        let (z, y0, y1) = (0.5 * d[2], 0.5 * d[3], d[1] - 0.5 * d[3]);
        let p = [[z + b, y1], [z, y1], [z, y0], [z + b, y0]];
        let flow = thin_walled::path_shear_centre(&p, &[d[3], d[2], d[3]]).unwrap();
        let closed = shear_centre("CHAN", &d).unwrap();
        assert!((flow[0] - closed[0]).abs() < 1e-12 && (flow[1] - closed[1]).abs() < 1e-12);
        let d = [0.375, 0.5, 2.0, 4.0];
        let (zl, zr, yb, yt) = (0.5 * d[0], d[3] - 0.5 * d[0], 0.5 * d[1], d[2]);
        let p = [[zl, yt], [zl, yb], [zr, yb], [zr, yt]];
        let flow = thin_walled::path_shear_centre(&p, &[d[0], d[1], d[0]]).unwrap();
        let closed = shear_centre("CHAN2", &d).unwrap();
        assert!(
            (flow[0] - closed[0]).abs() < 1e-12 && (flow[1] - closed[1]).abs() < 1e-12,
            "{flow:?} {closed:?}"
        );
        // The I: a horizontal force splits between the flanges as their I about the web,
        // so its line divides h in the ratio I_top : I_bottom from the bottom flange.
        let d = [5.0, 2.0, 3.0, 0.25, 0.375, 0.5];
        let sc = shear_centre("I", &d).unwrap();
        let (ib, it) = (d[4] * 8.0 / 12.0, d[5] * 27.0 / 12.0);
        let h = 5.0 - 0.5 * (0.375 + 0.5);
        assert!((sc[1] - (0.1875 + h * it / (it + ib))).abs() < 1e-12 && sc[0] == 0.0);
        // A hat is symmetric about its middle, and its shear centre lies on that line,
        // beyond the crown, away from the opening, as a channel's lies behind its web.
        let d = [1.25, 0.25, 1.5, 0.5];
        let sc = shear_centre("HAT", &d).unwrap();
        assert!((sc[0] - (d[3] + 0.5 * d[2])).abs() < 1e-12, "{sc:?}");
        assert!(
            sc[1] > d[0],
            "a hat's shear centre lies above its crown: {sc:?}"
        );
    }

    #[test]
    fn an_unsymmetric_box_shear_centre_leans_to_its_heavier_walls() {
        // BOX1 with a thick right wall (DIM5) and a thick bottom (DIM4): the shear centre
        // moves right of the middle and below it, and back to the middle when the walls
        // pair up again.
        let d = [4.0, 3.0, 0.2, 0.4, 0.5, 0.2];
        let sc = shear_centre("BOX1", &d).unwrap();
        assert!(sc[0] > 2.0 && sc[1] < 1.5, "{sc:?}");
        let sym = shear_centre("BOX1", &[4.0, 3.0, 0.2, 0.2, 0.5, 0.5]).unwrap();
        assert!(
            (sym[0] - 2.0).abs() < 1e-12 && (sym[1] - 1.5).abs() < 1e-12,
            "{sym:?}"
        );
        assert!(neutral_axis("BOX1", &d).is_ok());
        // A hat on a plate, symmetric about its middle: the shear centre on that line,
        // between the plate and the crown (the closed cell keeps it inside).
        let d = [4.0, 2.0, 1.5, 0.1875, 0.375];
        let sc = shear_centre("HAT1", &d).unwrap();
        assert!(
            (sc[0] - 2.0).abs() < 1e-12 && sc[1] > 0.0 && sc[1] < 2.0,
            "{sc:?}"
        );
        // A double box with a thicker right cell: right of the middle wall's symmetric
        // place, and back to the middle when every wall is equal.
        let d = [8.0, 3.0, 4.0, 0.5, 0.5, 0.9, 0.5, 0.5, 0.9, 0.9];
        let sc = shear_centre("DBOX", &d).unwrap();
        assert!(sc[0] > 4.0 && sc[1] > 0.0 && sc[1] < 3.0, "{sc:?}");
        let even = [8.0, 3.0, 4.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5];
        let sc = shear_centre("DBOX", &even).unwrap();
        assert!(
            (sc[0] - 4.0).abs() < 1e-12 && (sc[1] - 1.5).abs() < 1e-12,
            "{sc:?}"
        );
    }
}
