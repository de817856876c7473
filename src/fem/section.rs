//! Cross-section properties of PBARL/PBEAML shapes, from the dimension conventions of the
//! NASTRAN QRG (PBARL, "cross-section types"). Only the shapes implemented here are accepted;
//! the others are reported, never guessed.

/// Area of a PBARL/PBEAML section of type `kind` with dimensions `d`.
pub fn area(kind: &str, d: &[f64]) -> Result<f64, String> {
    use std::f64::consts::PI;
    let need = |n: usize| -> Result<(), String> {
        if d.len() < n {
            Err(format!(
                "section {kind} needs {n} dimensions, has {}",
                d.len()
            ))
        } else {
            Ok(())
        }
    };
    let a = match kind {
        // DIM1 = radius.
        "ROD" => {
            need(1)?;
            PI * d[0] * d[0]
        }
        // DIM1 = outer radius, DIM2 = inner radius.
        "TUBE" => {
            need(2)?;
            PI * (d[0] * d[0] - d[1] * d[1])
        }
        // DIM1 = outer radius, DIM2 = wall thickness.
        "TUBE2" => {
            need(2)?;
            let ri = d[0] - d[1];
            PI * (d[0] * d[0] - ri * ri)
        }
        // DIM1, DIM2 = the two sides.
        "BAR" => {
            need(2)?;
            d[0] * d[1]
        }
        // DIM1 = flange width, DIM2 = total depth, DIM3 = flange thickness, DIM4 = web
        // thickness: the flange plus the web below it.
        "T2" | "T" => {
            need(4)?;
            d[0] * d[2] + (d[1] - d[2]) * d[3]
        }
        // DIM1 = depth, DIM2, DIM3 = flange widths, DIM4 = web thickness, DIM5, DIM6 =
        // flange thicknesses.
        "I" => {
            need(6)?;
            d[1] * d[4] + d[2] * d[5] + (d[0] - d[4] - d[5]) * d[3]
        }
        // DIM1 = flange width, DIM2 = total depth, DIM3 = web thickness, DIM4 = flange
        // thickness: two flanges and the web between them.
        "CHAN" => {
            need(4)?;
            2.0 * d[0] * d[3] + (d[1] - 2.0 * d[3]) * d[2]
        }
        // DIM1 wide, DIM2 high, walls DIM3 (top, bottom) and DIM4 (sides).
        "BOX" => {
            need(4)?;
            d[0] * d[1] - (d[0] - 2.0 * d[3]) * (d[1] - 2.0 * d[2])
        }
        _ => {
            return Err(format!(
                "section type {kind}: its area is not implemented yet"
            ))
        }
    };
    if a > 0.0 {
        Ok(a)
    } else {
        Err(format!(
            "section {kind} with dimensions {d:?} has no area ({a})"
        ))
    }
}

/// Section constants for bending and torsion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionConstants {
    pub a: f64,
    /// Bending in plane 1 (x-y), about the element z axis.
    pub i1: f64,
    /// Bending in plane 2 (x-z), about the element y axis.
    pub i2: f64,
    pub j: f64,
}

/// One rectangle of a section: width along z, height along y, centre height y.
struct Rect {
    b: f64,
    h: f64,
    y: f64,
}

/// A, I1 (about z, through the centroid) and I2 (about y) of rectangles centred on z = 0.
fn rectangles(r: &[Rect]) -> (f64, f64, f64) {
    let a: f64 = r.iter().map(|k| k.b * k.h).sum();
    let yc = r.iter().map(|k| k.b * k.h * k.y).sum::<f64>() / a;
    let i1 = r
        .iter()
        .map(|k| k.b * k.h.powi(3) / 12.0 + k.b * k.h * (k.y - yc).powi(2))
        .sum();
    let i2 = r.iter().map(|k| k.h * k.b.powi(3) / 12.0).sum();
    (a, i1, i2)
}

/// Stiffness constants of the standard shapes, in the element axes as the QRG's PBARL
/// figures draw them: y_elem up, z_elem to the right, so that I1 (plane 1, about z) takes
/// the height and is an I-beam's strong axis. BAR: DIM1 the width (along z), DIM2 the
/// height (along y); J by Roark's rectangle formula (Formulas for Stress and Strain, table
/// 10.7 case 4). ROD, TUBE, TUBE2: exact. T, T2 (flange DIM1 x DIM3, total height DIM2,
/// web DIM4), I (depth DIM1, flanges DIM2 x DIM5 below and DIM3 x DIM6 above, web DIM4):
/// I1 about the centroid, I2 about the web; J of the thin-walled open section, sum of
/// b t^3 / 3 with the web running to the flanges' mid-planes. BOX (DIM1 wide, DIM2 high,
/// walls DIM3 top and bottom, DIM4 at the sides): J of the thin-walled closed section,
/// 2 t1 t2 (b - t2)^2 (h - t1)^2 / (b t2 + h t1 - t1^2 - t2^2) (Roark, table 10.7 case 16).
/// CHAN (flanges DIM1 x DIM4, depth DIM2, web DIM3): centroidal I1 and I2, open-section J.
/// NASTRAN's own J formulas are not published in the QRG; these are the textbook ones.
pub fn constants(kind: &str, d: &[f64]) -> Result<SectionConstants, String> {
    use std::f64::consts::PI;
    let a = area(kind, d)?;
    let open = |r: &[Rect], j: f64| {
        let (a, i1, i2) = rectangles(r);
        SectionConstants { a, i1, i2, j }
    };
    match kind {
        "BAR" => {
            let (b, h) = (d[0], d[1]);
            let (long, short) = if b >= h { (b, h) } else { (h, b) };
            let j = long
                * short.powi(3)
                * (1.0 / 3.0 - 0.21 * short / long * (1.0 - short.powi(4) / (12.0 * long.powi(4))));
            Ok(SectionConstants {
                a,
                i1: b * h.powi(3) / 12.0,
                i2: h * b.powi(3) / 12.0,
                j,
            })
        }
        "ROD" => {
            let i = PI * d[0].powi(4) / 4.0;
            Ok(SectionConstants {
                a,
                i1: i,
                i2: i,
                j: 2.0 * i,
            })
        }
        "TUBE" | "TUBE2" => {
            let (ro, ri) = if kind == "TUBE" {
                (d[0], d[1])
            } else {
                (d[0], d[0] - d[1])
            };
            let i = PI * (ro.powi(4) - ri.powi(4)) / 4.0;
            Ok(SectionConstants {
                a,
                i1: i,
                i2: i,
                j: 2.0 * i,
            })
        }
        "T" | "T2" => {
            let (bf, h, tf, tw) = (d[0], d[1], d[2], d[3]);
            if tf >= h || tw >= bf {
                return Err(format!(
                    "section {kind} {d:?}: the flange is thicker than the section is high, or the web wider than the flange"
                ));
            }
            let hw = h - tf;
            let r = [
                Rect {
                    b: bf,
                    h: tf,
                    y: 0.5 * tf,
                },
                Rect {
                    b: tw,
                    h: hw,
                    y: tf + 0.5 * hw,
                },
            ];
            let j = (bf * tf.powi(3) + (h - 0.5 * tf) * tw.powi(3)) / 3.0;
            Ok(open(&r, j))
        }
        "I" => {
            let (h, b1, b2, tw, t1, t2) = (d[0], d[1], d[2], d[3], d[4], d[5]);
            if t1 + t2 >= h || tw >= b1.max(b2) {
                return Err(format!(
                    "section I {d:?}: the flanges fill the depth, or the web is wider than a flange"
                ));
            }
            let hw = h - t1 - t2;
            let r = [
                Rect {
                    b: b1,
                    h: t1,
                    y: 0.5 * t1,
                },
                Rect {
                    b: tw,
                    h: hw,
                    y: t1 + 0.5 * hw,
                },
                Rect {
                    b: b2,
                    h: t2,
                    y: h - 0.5 * t2,
                },
            ];
            let j = (b1 * t1.powi(3) + b2 * t2.powi(3) + (h - 0.5 * (t1 + t2)) * tw.powi(3)) / 3.0;
            Ok(open(&r, j))
        }
        "CHAN" => {
            // The web upright (along y), the flanges reaching along z from it: symmetric
            // about z, so I1 needs no centroid; I2 about the centroid along z. PBARL puts
            // the element axis at the shear centre without the offset to the centroid
            // (QRG remark), so, like NASTRAN's, these are the centroidal constants.
            let (bf, h, tw, tf) = (d[0], d[1], d[2], d[3]);
            if 2.0 * tf >= h || tw >= bf {
                return Err(format!(
                    "section CHAN {d:?}: the flanges fill the depth, or the web is wider than a flange"
                ));
            }
            let hw = h - 2.0 * tf;
            let a = 2.0 * bf * tf + hw * tw;
            let zc = (2.0 * bf * tf * 0.5 * bf + hw * tw * 0.5 * tw) / a;
            let i1 = (bf * h.powi(3) - (bf - tw) * hw.powi(3)) / 12.0;
            let i2 = 2.0 * (tf * bf.powi(3) / 12.0 + bf * tf * (0.5 * bf - zc).powi(2))
                + hw * tw.powi(3) / 12.0
                + hw * tw * (0.5 * tw - zc).powi(2);
            let j = (2.0 * (bf - 0.5 * tw) * tf.powi(3) + (h - tf) * tw.powi(3)) / 3.0;
            Ok(SectionConstants { a, i1, i2, j })
        }
        "BOX" => {
            let (b, h, t1, t2) = (d[0], d[1], d[2], d[3]);
            if 2.0 * t2 >= b || 2.0 * t1 >= h {
                return Err(format!("section BOX {d:?}: the walls meet inside it"));
            }
            let (bi, hi) = (b - 2.0 * t2, h - 2.0 * t1);
            let j = 2.0 * t1 * t2 * (b - t2).powi(2) * (h - t1).powi(2)
                / (b * t2 + h * t1 - t1 * t1 - t2 * t2);
            Ok(SectionConstants {
                a,
                i1: (b * h.powi(3) - bi * hi.powi(3)) / 12.0,
                i2: (h * b.powi(3) - hi * bi.powi(3)) / 12.0,
                j,
            })
        }
        _ => Err(format!(
            "section type {kind}: its bending and torsion constants are not implemented yet"
        )),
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
        assert!(area("HAT", &[1.0; 4]).is_err());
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
}
