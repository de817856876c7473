//! Area properties of a cross-section drawn as polygons, by Green's theorem over each
//! outline (e.g. Pilkey, "Analysis and Design of Elastic Beams", 2002, section 1.3): exact
//! for straight-sided shapes, so every PBARL shape but the round ones is done this way.

/// A closed polygon in the section plane: corners (z, y) counter-clockwise, the QRG
/// figures' axes (y_elem up, z_elem to the right).
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon(pub Vec<[f64; 2]>);

/// The rectangle z0..z1 by y0..y1.
pub fn rect(z0: f64, z1: f64, y0: f64, y1: f64) -> Polygon {
    Polygon(vec![[z0, y0], [z1, y0], [z1, y1], [z0, y1]])
}

/// Area, centroid and second moments about the centroid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaMoments {
    pub a: f64,
    /// Centroid (z, y).
    pub zc: f64,
    pub yc: f64,
    /// Integral of (y - yc)^2: plane 1 bending, about z.
    pub i1: f64,
    /// Integral of (z - zc)^2: plane 2 bending, about y.
    pub i2: f64,
    /// Integral of (y - yc)(z - zc).
    pub i12: f64,
}

/// Raw integrals of 1, z, y, z^2, y^2 and z y over the polygons, with the corners moved
/// by -(z0, y0): Green's theorem edge by edge, c = z_i y_j - z_j y_i.
fn integrals(parts: &[Polygon], z0: f64, y0: f64) -> [f64; 6] {
    let mut s = [0.0; 6];
    for p in parts {
        let n = p.0.len();
        for i in 0..n {
            let (zi, yi) = (p.0[i][0] - z0, p.0[i][1] - y0);
            let (zj, yj) = (p.0[(i + 1) % n][0] - z0, p.0[(i + 1) % n][1] - y0);
            let c = zi * yj - zj * yi;
            s[0] += c / 2.0;
            s[1] += (zi + zj) * c / 6.0;
            s[2] += (yi + yj) * c / 6.0;
            s[3] += (zi * zi + zi * zj + zj * zj) * c / 12.0;
            s[4] += (yi * yi + yi * yj + yj * yj) * c / 12.0;
            s[5] += (zi * yj + 2.0 * zi * yi + 2.0 * zj * yj + zj * yi) * c / 24.0;
        }
    }
    s
}

/// The moments of a section made of non-overlapping polygons. The second pass works about
/// the centroid so that no large parallel-axis terms cancel.
pub fn moments(parts: &[Polygon]) -> AreaMoments {
    let s = integrals(parts, 0.0, 0.0);
    let (zc, yc) = (s[1] / s[0], s[2] / s[0]);
    let c = integrals(parts, zc, yc);
    AreaMoments {
        a: c[0],
        zc,
        yc,
        i1: c[4] - c[2] * c[2] / c[0],
        i2: c[3] - c[1] * c[1] / c[0],
        i12: c[5] - c[1] * c[2] / c[0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rectangle_and_a_triangle_by_hand() {
        // b h^3 / 12 about the centroid, no product.
        let m = moments(&[rect(1.0, 3.0, -1.0, 2.0)]);
        assert!((m.a - 6.0).abs() < 1e-14 && (m.zc - 2.0).abs() < 1e-14);
        assert!((m.yc - 0.5).abs() < 1e-14);
        assert!((m.i1 - 2.0 * 27.0 / 12.0).abs() < 1e-13);
        assert!((m.i2 - 3.0 * 8.0 / 12.0).abs() < 1e-13);
        assert!(m.i12.abs() < 1e-13);
        // The right triangle with legs b (along z) and h (along y) at the origin: about its
        // centroid I = b h^3 / 36, b^3 h / 36, product -b^2 h^2 / 72 (Pilkey, table 1.1).
        let (b, h) = (3.0, 2.0);
        let t = moments(&[Polygon(vec![[0.0, 0.0], [b, 0.0], [0.0, h]])]);
        assert!((t.i1 - b * h.powi(3) / 36.0).abs() < 1e-13);
        assert!((t.i2 - b.powi(3) * h / 36.0).abs() < 1e-13);
        assert!((t.i12 + b * b * h * h / 72.0).abs() < 1e-13, "{}", t.i12);
    }
}
