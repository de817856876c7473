//! Torsion constants J of the PBARL/PBEAML shapes. The QRG does not publish NASTRAN's own
//! formulas; these are the textbook ones NASTRAN's element library documents for the shapes
//! it shows: open thin-walled sections as the sum of l t^3 / 3 over their strips, each
//! strip running to the mid-plane of the one it joins; closed cells by Bredt and Batho;
//! the solid rectangle by Roark; the hexagon, solid and without a closed form, by Prandtl's
//! stress function solved on a mesh.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};

use super::outline::Polygon;

/// The open thin-walled section of strips (length l, thickness t): sum of l t^3 / 3
/// (Timoshenko and Goodier, Theory of Elasticity, 3rd ed., section 112).
pub fn open(strips: &[(f64, f64)]) -> f64 {
    strips.iter().map(|(l, t)| l * t.powi(3) / 3.0).sum()
}

/// A solid rectangle: Roark's formula (Formulas for Stress and Strain, 7th ed., table 10.7
/// case 4), within 0.5% of the exact series at every aspect ratio.
pub fn rectangle(b: f64, h: f64) -> f64 {
    let (long, short) = if b >= h { (b, h) } else { (h, b) };
    long * short.powi(3)
        * (1.0 / 3.0 - 0.21 * short / long * (1.0 - short.powi(4) / (12.0 * long.powi(4))))
}

/// One closed rectangular cell of midline width b and height h, walls (top, bottom,
/// left, right): Bredt's J = 4 A_m^2 / (sum of s / t) (Timoshenko and Goodier, section
/// 115). For equal opposite walls it is Roark's table 10.7 case 16.
pub fn cell(b: f64, h: f64, walls: [f64; 4]) -> f64 {
    let [top, bottom, left, right] = walls;
    let loop_integral = b / top + b / bottom + h / left + h / right;
    4.0 * (b * h).powi(2) / loop_integral
}

/// Two rectangular cells sharing a wall (Bredt-Batho): the shear flows q1, q2 that give
/// both cells the same twist rate solve [d11 -d12; -d12 d22] q = 2 [A1; A2] (per unit
/// G theta'), and J = 2 (A1 q1 + A2 q2). Each cell is (b, h, [top, bottom, outer wall]);
/// the shared wall, of thickness `shared`, takes the cells' mean height.
pub fn two_cells(left: (f64, f64, [f64; 3]), right: (f64, f64, [f64; 3]), shared: f64) -> f64 {
    let hs = 0.5 * (left.1 + right.1);
    let d12 = hs / shared;
    let own = |(b, h, [t, u, o]): (f64, f64, [f64; 3])| b / t + b / u + h / o + d12;
    let (d11, d22) = (own(left), own(right));
    let (a1, a2) = (left.0 * left.1, right.0 * right.1);
    let det = d11 * d22 - d12 * d12;
    let q1 = 2.0 * (a1 * d22 + a2 * d12) / det;
    let q2 = 2.0 * (a2 * d11 + a1 * d12) / det;
    2.0 * (a1 * q1 + a2 * q2)
}

/// Subdivisions of each fan triangle on the coarser of the two meshes.
const PRANDTL_DIVISIONS: usize = 16;

/// A solid convex polygon: Prandtl's stress function, -lap(phi) = 2 inside, phi = 0 on the
/// boundary, J = 2 int(phi) dA (Timoshenko and Goodier, section 104), by linear triangles
/// on two meshes, the second twice as fine, extrapolated (J_h converges as h^2 from below).
/// Solved once per shape: a deck's beams share a handful of sections, and each solve
/// takes milliseconds.
pub fn prandtl(p: &Polygon) -> f64 {
    static SOLVED: OnceLock<Mutex<HashMap<Vec<u64>, f64>>> = OnceLock::new();
    let key: Vec<u64> = p.0.iter().flatten().map(|v| v.to_bits()).collect();
    let solved = SOLVED.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(j) = solved.lock().ok().and_then(|m| m.get(&key).copied()) {
        return j;
    }
    let coarse = prandtl_on_mesh(p, PRANDTL_DIVISIONS);
    let fine = prandtl_on_mesh(p, 2 * PRANDTL_DIVISIONS);
    let j = (4.0 * fine - coarse) / 3.0;
    if let Ok(mut m) = solved.lock() {
        if m.len() > 4096 {
            m.clear();
        }
        m.insert(key, j);
    }
    j
}

/// J on the mesh that fans the polygon from its corners' mean and divides each fan
/// triangle into n^2.
fn prandtl_on_mesh(p: &Polygon, n: usize) -> f64 {
    let m = p.0.len();
    let c =
        p.0.iter()
            .fold([0.0, 0.0], |s, q| [s[0] + q[0], s[1] + q[1]]);
    let c = [c[0] / m as f64, c[1] / m as f64];
    // Nodes by a key that the fan triangles sharing them agree on: the centre, a level on
    // a ray from the centre to a corner, or a point inside fan triangle k.
    let mut index: HashMap<(usize, usize, usize), usize> = HashMap::new();
    let mut xy: Vec<[f64; 2]> = Vec::new();
    let mut boundary: Vec<bool> = Vec::new();
    let mut node = |k: usize, i: usize, j: usize| -> usize {
        let key = match (i, j) {
            (0, 0) => (0, 0, 0),
            (_, 0) => (1, k, i),
            (0, _) => (1, (k + 1) % m, j),
            _ => (2 + k, i, j),
        };
        *index.entry(key).or_insert_with(|| {
            let (a, b) = (p.0[k], p.0[(k + 1) % m]);
            let (s, t) = (i as f64 / n as f64, j as f64 / n as f64);
            xy.push([
                c[0] + s * (a[0] - c[0]) + t * (b[0] - c[0]),
                c[1] + s * (a[1] - c[1]) + t * (b[1] - c[1]),
            ]);
            boundary.push(i + j == n);
            xy.len() - 1
        })
    };
    let mut triangles = Vec::new();
    for k in 0..m {
        for i in 0..n {
            for j in 0..n - i {
                triangles.push([node(k, i, j), node(k, i + 1, j), node(k, i, j + 1)]);
                if i + j + 1 < n {
                    triangles.push([node(k, i + 1, j), node(k, i + 1, j + 1), node(k, i, j + 1)]);
                }
            }
        }
    }
    // Unknowns at the inner nodes only (phi = 0 on the boundary).
    let mut free = vec![usize::MAX; xy.len()];
    let mut nf = 0;
    for (v, b) in boundary.iter().enumerate() {
        if !b {
            free[v] = nf;
            nf += 1;
        }
    }
    let mut k = Vec::new();
    let mut f = vec![0.0; nf];
    for t in &triangles {
        let [p0, p1, p2] = t.map(|v| xy[v]);
        let area = 0.5 * ((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]));
        let area = area.abs();
        // Gradients of the linear shape functions: (y_j - y_k, x_k - x_j) / 2A.
        let g = [
            [p1[1] - p2[1], p2[0] - p1[0]],
            [p2[1] - p0[1], p0[0] - p2[0]],
            [p0[1] - p1[1], p1[0] - p0[0]],
        ];
        for a in 0..3 {
            let fa = free[t[a]];
            if fa == usize::MAX {
                continue;
            }
            f[fa] += 2.0 * area / 3.0;
            for b in 0..3 {
                let fb = free[t[b]];
                if fb != usize::MAX && fb <= fa {
                    let kab = (g[a][0] * g[b][0] + g[a][1] * g[b][1]) / (4.0 * area);
                    k.push(Triplet::new(fa, fb, kab));
                }
            }
        }
    }
    let Ok(kf) = SparseColMat::try_new_from_triplets(nf, nf, &k) else {
        return f64::NAN;
    };
    let Ok(llt) = kf.sp_cholesky(Side::Lower) else {
        return f64::NAN;
    };
    let mut phi = Mat::<f64>::from_fn(nf, 1, |i, _| f[i]);
    llt.solve_in_place(phi.as_mut());
    // J = 2 int(phi) = f . phi, since f holds the element integrals of 2 N_a.
    (0..nf).map(|i| f[i] * phi[(i, 0)]).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The exact series for the rectangle a x b, a <= b (Timoshenko and Goodier, section
    /// 109): J = a^3 b / 3 (1 - 192 a / (pi^5 b) sum over odd n of tanh(n pi b / 2a) / n^5).
    fn rectangle_series(a: f64, b: f64) -> f64 {
        let pi = std::f64::consts::PI;
        let s: f64 = (0..50)
            .map(|k| {
                let n = (2 * k + 1) as f64;
                (n * pi * b / (2.0 * a)).tanh() / n.powi(5)
            })
            .sum();
        a.powi(3) * b / 3.0 * (1.0 - 192.0 * a / (pi.powi(5) * b) * s)
    }

    #[test]
    fn prandtl_matches_saint_venants_exact_solutions() {
        // Equilateral triangle of side a: J = sqrt(3) a^4 / 80 (Timoshenko and Goodier,
        // section 109), exact.
        let a = 2.0;
        let tri = Polygon(vec![[0.0, 0.0], [a, 0.0], [0.5 * a, 0.5 * 3f64.sqrt() * a]]);
        let exact = 3f64.sqrt() * a.powi(4) / 80.0;
        let j = prandtl(&tri);
        assert!(
            (j / exact - 1.0).abs() < 2e-4,
            "triangle {j} against {exact}"
        );
        // A 1 x 2 rectangle against the series.
        let r = Polygon(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]);
        let exact = rectangle_series(1.0, 2.0);
        let j = prandtl(&r);
        assert!(
            (j / exact - 1.0).abs() < 2e-4,
            "rectangle {j} against {exact}"
        );
    }

    #[test]
    fn roarks_rectangle_is_within_half_a_percent_of_the_series() {
        for ratio in [1.0, 1.5, 2.0, 4.0, 10.0] {
            let exact = rectangle_series(1.0, ratio);
            let j = rectangle(ratio, 1.0);
            assert!(
                (j / exact - 1.0).abs() < 5e-3,
                "b/a = {ratio}: {j} against {exact}"
            );
        }
    }

    #[test]
    fn cells_by_hand() {
        // A square cell of side 9 with walls 1: 4 x 81^2 / 36 = 729 (the BOX test's value).
        assert!((cell(9.0, 9.0, [1.0; 4]) - 729.0).abs() < 1e-9);
        // Two equal cells: the shared wall carries no flow by symmetry, so J is that of the
        // outer loop, 4 (2 b h)^2 / (4 b / t + 2 h / t).
        let (b, h, t) = (3.0, 2.0, 0.1);
        let j = two_cells((b, h, [t; 3]), (b, h, [t; 3]), t);
        let outer = 4.0 * (2.0 * b * h).powi(2) / (4.0 * b / t + 2.0 * h / t);
        assert!((j / outer - 1.0).abs() < 1e-12, "{j} {outer}");
        // A vanishing right cell puts its outer wall beside the shared one: the left cell
        // alone, with that wall twice as thick.
        let single = cell(b, h, [t, t, t, 2.0 * t]);
        let j = two_cells((b, h, [t; 3]), (1e-9, h, [t; 3]), t);
        assert!((j / single - 1.0).abs() < 1e-6, "{j} {single}");
    }
}
