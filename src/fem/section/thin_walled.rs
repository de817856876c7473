//! The shear centre of a thin-walled section from the shear flow on its walls' mid-lines:
//! any network of straight walls, open (a channel, a T, a hat) or closed in cells (a box,
//! two boxes side by side, a hat on a plate). A shear force (Vy, Vz) makes the axial
//! stress vary as b' y + c' z along the beam, with [I1 I12; I12 I2] (b', c') = (Vy, Vz),
//! so along a wall dq/ds = -t (b' y + c' z). The flows at the walls' starts are what balance
//! every junction (zero at a free end) and leave no cell twisted: the integral of q / t
//! along each wall is the difference of a warping function between its ends (Megson,
//! Aircraft Structures, chapters 16 and 17). The shear centre is where the flow's resultant
//! acts. y and z are linear along a straight wall, so every integral here is exact.

use nalgebra::{DMatrix, DVector};

/// One wall: from `a` to `b` (mid-line corners (z, y)), thickness `t`. Walls meet only
/// where their corners are equal, so a wall that another joins in its middle is given as
/// two.
#[derive(Clone, Copy, Debug)]
pub struct Wall {
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub t: f64,
}

/// The walls through `points` in turn, wall k of thickness `t[k]`.
fn chain(points: &[[f64; 2]], t: &[f64]) -> Vec<Wall> {
    points
        .windows(2)
        .zip(t)
        .map(|(p, &t)| Wall {
            a: p[0],
            b: p[1],
            t,
        })
        .collect()
}

/// The shear centre (z, y) of the walls through `points` in turn, thicknesses `t`: an open
/// chain, or a cell when the last point is the first.
pub fn path_shear_centre(points: &[[f64; 2]], t: &[f64]) -> Option<[f64; 2]> {
    walls_shear_centre(&chain(points, t))
}

/// The shear centre (z, y) of a network of walls, or `None` if it has no bending stiffness
/// or its walls do not hang together.
pub fn walls_shear_centre(walls: &[Wall]) -> Option<[f64; 2]> {
    let len = |w: &Wall| ((w.b[0] - w.a[0]).powi(2) + (w.b[1] - w.a[1]).powi(2)).sqrt();
    let area: f64 = walls.iter().map(|w| w.t * len(w)).sum();
    let mid = |w: &Wall, k: usize| 0.5 * (w.a[k] + w.b[k]);
    let zc = walls.iter().map(|w| w.t * len(w) * mid(w, 0)).sum::<f64>() / area;
    let yc = walls.iter().map(|w| w.t * len(w) * mid(w, 1)).sum::<f64>() / area;
    let rel = |p: [f64; 2]| [p[0] - zc, p[1] - yc];
    // Second moments of the mid-lines: the integral of a linear function's square is
    // L / 3 (f0^2 + f0 f1 + f1^2), and of a product L / 6 (2 f0 g0 + f0 g1 + f1 g0 + 2 f1 g1).
    let (mut i1, mut i2, mut i12) = (0.0, 0.0, 0.0);
    for w in walls {
        let (a, b, l) = (rel(w.a), rel(w.b), len(w));
        i1 += w.t * l / 3.0 * (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]);
        i2 += w.t * l / 3.0 * (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]);
        i12 += w.t * l / 6.0 * (2.0 * a[0] * a[1] + a[0] * b[1] + b[0] * a[1] + 2.0 * b[0] * b[1]);
    }
    let det = i1 * i2 - i12 * i12;
    if det.is_nan() || det <= 0.0 {
        return None;
    }
    // Junctions: the distinct corners.
    let mut nodes: Vec<[f64; 2]> = Vec::new();
    let mut node = |p: [f64; 2]| match nodes.iter().position(|q| *q == p) {
        Some(i) => i,
        None => {
            nodes.push(p);
            nodes.len() - 1
        }
    };
    let ends: Vec<(usize, usize)> = walls.iter().map(|w| (node(w.a), node(w.b))).collect();
    let (m, n) = (walls.len(), nodes.len());
    // The twisting moment about the centroid of the flow for a unit force (Vy, Vz).
    let moment = |vy: f64, vz: f64| -> Option<f64> {
        let bp = (vy * i2 - vz * i12) / det;
        let cp = (vz * i1 - vy * i12) / det;
        // f = t (b' y + c' z) at each wall's ends; along the wall q = q0 - integral of f.
        let f: Vec<[f64; 2]> = walls
            .iter()
            .map(|w| [rel(w.a), rel(w.b)].map(|p| w.t * (bp * p[1] + cp * p[0])))
            .collect();
        // Unknowns: q0 of each wall, then the warping function at nodes 1..n (0 at node 0).
        let size = m + n - 1;
        let mut a = DMatrix::<f64>::zeros(size, size);
        let mut r = DVector::<f64>::zeros(size);
        // Each junction but the first: the flows leaving it balance those arriving.
        for (k, &(s, e)) in ends.iter().enumerate() {
            let drop = 0.5 * len(&walls[k]) * (f[k][0] + f[k][1]);
            if s > 0 {
                a[(s - 1, k)] += 1.0;
            }
            if e > 0 {
                a[(e - 1, k)] -= 1.0;
                r[e - 1] -= drop;
            }
        }
        // Each wall: integral of q / t = warping at its end less at its start.
        for (k, &(s, e)) in ends.iter().enumerate() {
            let (w, l) = (&walls[k], len(&walls[k]));
            let row = n - 1 + k;
            a[(row, k)] = l / w.t;
            r[row] = l * l * (f[k][0] / 3.0 + f[k][1] / 6.0) / w.t;
            if e > 0 {
                a[(row, m + e - 1)] -= 1.0;
            }
            if s > 0 {
                a[(row, m + s - 1)] += 1.0;
            }
        }
        let q0 = a.lu().solve(&r)?;
        let mut mx = 0.0;
        for (k, w) in walls.iter().enumerate() {
            let (pa, pb, l) = (rel(w.a), rel(w.b), len(w));
            // The arm y dz/ds - z dy/ds is constant along a straight wall.
            let arm = (pa[1] * (pb[0] - pa[0]) - pa[0] * (pb[1] - pa[1])) / l;
            let flow = l * q0[k] - l * l * (f[k][0] / 3.0 + f[k][1] / 6.0);
            mx += arm * flow;
        }
        Some(mx)
    };
    // A force V at (z_s, y_s) about the centroid: Mx = y_s Vz - z_s Vy.
    let z_s = -moment(1.0, 0.0)?;
    let y_s = moment(0.0, 1.0)?;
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
        let sc = path_shear_centre(&p, &[tf, tw, tf]).unwrap();
        let e = 3.0 * b * b * tf / (h * tw + 6.0 * b * tf);
        assert!(
            (sc[0] + e).abs() < 1e-12 && sc[1].abs() < 1e-12,
            "{sc:?} against {e}"
        );
    }

    #[test]
    fn an_angle_and_a_z_by_their_geometry() {
        // Two walls meeting at a point: the flow's resultant passes through the corner.
        let sc = path_shear_centre(&[[3.0, 0.0], [0.0, 0.0], [0.0, 5.0]], &[0.2, 0.3]).unwrap();
        assert!(sc[0].abs() < 1e-12 && sc[1].abs() < 1e-12, "{sc:?}");
        // A Z is symmetric about its centre, and so is its shear centre.
        let z = [[-1.0, 2.0], [0.0, 2.0], [0.0, -2.0], [1.0, -2.0]];
        let sc = path_shear_centre(&z, &[0.1, 0.2, 0.1]).unwrap();
        assert!(sc[0].abs() < 1e-12 && sc[1].abs() < 1e-12, "{sc:?}");
    }

    #[test]
    fn a_cell_with_a_vanishing_wall_is_the_open_channel() {
        // A symmetric box has its shear centre at its middle, whichever way round.
        let bx = [[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0], [0.0, 0.0]];
        let sc = path_shear_centre(&bx, &[0.2, 0.3, 0.2, 0.3]).unwrap();
        assert!(
            (sc[0] - 2.0).abs() < 1e-12 && (sc[1] - 1.5).abs() < 1e-12,
            "{sc:?}"
        );
        let rev: Vec<[f64; 2]> = bx.iter().rev().copied().collect();
        let sc = path_shear_centre(&rev, &[0.3, 0.2, 0.3, 0.2]).unwrap();
        assert!(
            (sc[0] - 2.0).abs() < 1e-12 && (sc[1] - 1.5).abs() < 1e-12,
            "{sc:?}"
        );
        // Thin the right web away: the cell no longer carries a flow of its own, and the
        // shear centre goes to the channel's of the other three walls, e = 3 b^2 t_f /
        // (h t_w + 6 b t_f) behind the left web (Gere, section 6.9).
        let (b, h, tf, tw) = (4.0, 3.0, 0.2, 0.3);
        let cell = [[b, 0.0], [b, h], [0.0, h], [0.0, 0.0], [b, 0.0]];
        let sc = path_shear_centre(&cell, &[1e-9, tf, tw, tf]).unwrap();
        let e = 3.0 * b * b * tf / (h * tw + 6.0 * b * tf);
        assert!(
            (sc[0] + e).abs() < 1e-6 && (sc[1] - 0.5 * h).abs() < 1e-9,
            "{sc:?} against {e}"
        );
        // A thicker right web draws the shear centre to the right of the middle.
        let sc = path_shear_centre(&bx, &[0.2, 0.6, 0.2, 0.3]).unwrap();
        assert!(sc[0] > 2.0, "{sc:?}");
    }

    fn wall(a: [f64; 2], b: [f64; 2], t: f64) -> Wall {
        Wall { a, b, t }
    }

    #[test]
    fn branched_and_two_celled_sections() {
        // A T: the flange's halves and the web meet at one point, the shear centre.
        let t = [
            wall([-2.0, 5.0], [0.0, 5.0], 0.5),
            wall([0.0, 5.0], [2.0, 5.0], 0.5),
            wall([0.0, 5.0], [0.0, 0.0], 0.3),
        ];
        let sc = walls_shear_centre(&t).unwrap();
        assert!(sc[0].abs() < 1e-12 && (sc[1] - 5.0).abs() < 1e-12, "{sc:?}");
        // An I with unequal flanges (b = 2, t = 0.4 below; b = 3, t = 0.5 above; h = 4
        // between them): the shear centre divides h as I_top / (I_top + I_bottom) from the
        // bottom, I = t b^3 / 12 each.
        let i = [
            wall([-1.0, 0.0], [0.0, 0.0], 0.4),
            wall([0.0, 0.0], [1.0, 0.0], 0.4),
            wall([0.0, 0.0], [0.0, 4.0], 0.25),
            wall([-1.5, 4.0], [0.0, 4.0], 0.5),
            wall([0.0, 4.0], [1.5, 4.0], 0.5),
        ];
        let (ib, it) = (0.4 * 8.0 / 12.0, 0.5 * 27.0 / 12.0);
        let sc = walls_shear_centre(&i).unwrap();
        assert!(
            sc[0].abs() < 1e-12 && (sc[1] - 4.0 * it / (it + ib)).abs() < 1e-12,
            "{sc:?}"
        );
        // Two equal cells side by side: the middle.
        let c = |z: f64, y: f64| [z, y];
        let two = [
            wall(c(0.0, 0.0), c(3.0, 0.0), 0.2),
            wall(c(3.0, 0.0), c(6.0, 0.0), 0.2),
            wall(c(6.0, 0.0), c(6.0, 2.0), 0.3),
            wall(c(6.0, 2.0), c(3.0, 2.0), 0.2),
            wall(c(3.0, 2.0), c(0.0, 2.0), 0.2),
            wall(c(0.0, 2.0), c(0.0, 0.0), 0.3),
            wall(c(3.0, 0.0), c(3.0, 2.0), 0.4),
        ];
        let sc = walls_shear_centre(&two).unwrap();
        assert!(
            (sc[0] - 3.0).abs() < 1e-12 && (sc[1] - 1.0).abs() < 1e-12,
            "{sc:?}"
        );
        // Walls that do not meet have no single shear flow: refused.
        let apart = [
            wall(c(0.0, 0.0), c(1.0, 0.0), 0.1),
            wall(c(0.0, 1.0), c(1.0, 2.0), 0.1),
        ];
        assert!(walls_shear_centre(&apart).is_none());
    }
}
