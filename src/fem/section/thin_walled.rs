//! The shear centre of a thin-walled section whose walls form one chain (a channel, a Z, a
//! hat) or one closed loop (a box with unequal walls), from the shear flow on the walls'
//! mid-lines. A shear force (Vy, Vz) makes
//! the axial stress vary as b' y + c' z along the beam, with [I1 I12; I12 I2] (b', c') =
//! (Vy, Vz); the flow from a free end is q(s) = -integral of t (b' y + c' z) ds, and the
//! shear centre is where the resultant of that flow acts (Timoshenko and Gere, Theory of
//! Elastic Stability, 1961, section 5.2; Megson, Aircraft Structures, chapter 16). On a
//! straight wall y and z are linear in s, so q is quadratic and Simpson's rule is exact.

/// One wall of the chain: from `a` to `b` (corners (z, y)), thickness `t`.
struct Wall {
    a: [f64; 2],
    b: [f64; 2],
    t: f64,
}

/// Integral over a wall of f, quadratic along it, from its values at the ends and middle.
fn simpson(l: f64, f0: f64, fm: f64, f1: f64) -> f64 {
    l / 6.0 * (f0 + 4.0 * fm + f1)
}

/// The shear centre (z, y) of the chain through `points` (mid-line corners, (z, y)) with
/// wall thicknesses `t` (one per wall), or `None` if the chain has no bending stiffness.
pub fn chain_shear_centre(points: &[[f64; 2]], t: &[f64]) -> Option<[f64; 2]> {
    shear_centre(points, t, false)
}

/// The same for a single closed cell, `points` running round it and back to the first.
/// The flow cut open at the first corner gains the constant q0 that leaves the cell
/// untwisted, the integral of q / t round it being zero (Megson, section 17.2).
pub fn cell_shear_centre(points: &[[f64; 2]], t: &[f64]) -> Option<[f64; 2]> {
    shear_centre(points, t, true)
}

fn shear_centre(points: &[[f64; 2]], t: &[f64], closed: bool) -> Option<[f64; 2]> {
    let walls: Vec<Wall> = points
        .windows(2)
        .zip(t)
        .map(|(p, &t)| Wall {
            a: p[0],
            b: p[1],
            t,
        })
        .collect();
    let len = |w: &Wall| ((w.b[0] - w.a[0]).powi(2) + (w.b[1] - w.a[1]).powi(2)).sqrt();
    let area: f64 = walls.iter().map(|w| w.t * len(w)).sum();
    let mid = |w: &Wall, k: usize| 0.5 * (w.a[k] + w.b[k]);
    let zc = walls.iter().map(|w| w.t * len(w) * mid(w, 0)).sum::<f64>() / area;
    let yc = walls.iter().map(|w| w.t * len(w) * mid(w, 1)).sum::<f64>() / area;
    // Corners relative to the centroid.
    let rel = |p: [f64; 2]| [p[0] - zc, p[1] - yc];
    let (mut i1, mut i2, mut i12) = (0.0, 0.0, 0.0);
    for w in &walls {
        let (a, b, l) = (rel(w.a), rel(w.b), len(w));
        let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
        i1 += w.t * simpson(l, a[1] * a[1], m[1] * m[1], b[1] * b[1]);
        i2 += w.t * simpson(l, a[0] * a[0], m[0] * m[0], b[0] * b[0]);
        i12 += w.t * simpson(l, a[0] * a[1], m[0] * m[1], b[0] * b[1]);
    }
    let det = i1 * i2 - i12 * i12;
    if det.is_nan() || det <= 0.0 {
        return None;
    }
    // The twisting moment about the centroid of the flow for a unit force along y, then z.
    let moment = |vy: f64, vz: f64| {
        let bp = (vy * i2 - vz * i12) / det;
        let cp = (vz * i1 - vy * i12) / det;
        let mut q0 = 0.0;
        let mut mx = 0.0;
        // For the cell: the integrals of q / t and of the arm, and of ds / t, round it.
        let (mut q_over_t, mut twice_area, mut flexibility) = (0.0, 0.0, 0.0);
        for w in &walls {
            let (a, b, l) = (rel(w.a), rel(w.b), len(w));
            let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            let f = |p: [f64; 2]| w.t * (bp * p[1] + cp * p[0]);
            // q at the wall's middle and end: the integrand is linear, so the trapezoid
            // rule is exact for each half.
            let qm = q0 - 0.25 * l * (f(a) + f(m));
            let q1 = q0 - 0.5 * l * (f(a) + f(b));
            // The arm y dz/ds - z dy/ds is constant along a straight wall.
            let arm = (a[1] * (b[0] - a[0]) - a[0] * (b[1] - a[1])) / l;
            let flow = simpson(l, q0, qm, q1);
            mx += arm * flow;
            q_over_t += flow / w.t;
            twice_area += arm * l;
            flexibility += l / w.t;
            q0 = q1;
        }
        if closed {
            mx -= q_over_t / flexibility * twice_area;
        }
        mx
    };
    // A force V at (z_s, y_s) about the centroid: Mx = y_s Vz - z_s Vy.
    let z_s = -moment(1.0, 0.0);
    let y_s = moment(0.0, 1.0);
    Some([zc + z_s, yc + y_s])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_channel_has_gere_s_shear_centre() {
        // Web of height h (mid-lines) along y at z = 0, flanges of length b toward +z:
        // e = 3 b^2 t_f / (h t_w + 6 b t_f) behind the web (Gere, section 6.9).
        let (b, h, tf, tw) = (3.75, 9.0, 1.0, 0.5);
        let p = [[b, h / 2.0], [0.0, h / 2.0], [0.0, -h / 2.0], [b, -h / 2.0]];
        let sc = chain_shear_centre(&p, &[tf, tw, tf]).unwrap();
        let e = 3.0 * b * b * tf / (h * tw + 6.0 * b * tf);
        assert!(
            (sc[0] + e).abs() < 1e-12 && sc[1].abs() < 1e-12,
            "{sc:?} against {e}"
        );
    }

    #[test]
    fn an_angle_and_a_z_by_their_geometry() {
        // Two walls meeting at a point: the flow's resultant passes through the corner.
        let sc = chain_shear_centre(&[[3.0, 0.0], [0.0, 0.0], [0.0, 5.0]], &[0.2, 0.3]).unwrap();
        assert!(sc[0].abs() < 1e-12 && sc[1].abs() < 1e-12, "{sc:?}");
        // A Z is symmetric about its centre, and so is its shear centre.
        let z = [[-1.0, 2.0], [0.0, 2.0], [0.0, -2.0], [1.0, -2.0]];
        let sc = chain_shear_centre(&z, &[0.1, 0.2, 0.1]).unwrap();
        assert!(sc[0].abs() < 1e-12 && sc[1].abs() < 1e-12, "{sc:?}");
    }

    #[test]
    fn a_cell_with_a_vanishing_wall_is_the_open_channel() {
        // A symmetric box has its shear centre at its middle, whichever way round.
        let bx = [[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0], [0.0, 0.0]];
        let sc = cell_shear_centre(&bx, &[0.2, 0.3, 0.2, 0.3]).unwrap();
        assert!(
            (sc[0] - 2.0).abs() < 1e-12 && (sc[1] - 1.5).abs() < 1e-12,
            "{sc:?}"
        );
        let rev: Vec<[f64; 2]> = bx.iter().rev().copied().collect();
        let sc = cell_shear_centre(&rev, &[0.3, 0.2, 0.3, 0.2]).unwrap();
        assert!(
            (sc[0] - 2.0).abs() < 1e-12 && (sc[1] - 1.5).abs() < 1e-12,
            "{sc:?}"
        );
        // Thin the right web away: the cell no longer carries a flow of its own, and the
        // shear centre goes to the channel's of the other three walls, e = 3 b^2 t_f /
        // (h t_w + 6 b t_f) behind the left web (Gere, section 6.9).
        let (b, h, tf, tw) = (4.0, 3.0, 0.2, 0.3);
        let cell = [[b, 0.0], [b, h], [0.0, h], [0.0, 0.0], [b, 0.0]];
        let sc = cell_shear_centre(&cell, &[1e-9, tf, tw, tf]).unwrap();
        let e = 3.0 * b * b * tf / (h * tw + 6.0 * b * tf);
        assert!(
            (sc[0] + e).abs() < 1e-6 && (sc[1] - 0.5 * h).abs() < 1e-9,
            "{sc:?} against {e}"
        );
        // A thicker right web draws the shear centre to the right of the middle.
        let sc = cell_shear_centre(&bx, &[0.2, 0.6, 0.2, 0.3]).unwrap();
        assert!(sc[0] > 2.0, "{sc:?}");
    }
}
