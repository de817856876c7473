//! The rigid motions that nothing holds, named as an engineer would look for them: a
//! translation along a direction, or a rotation about a line in space (a hinge), wherever the
//! line runs (docs/method.md, "Checks on a static solution").
//!
//! Every rigid motion is a combination of the six about the basic origin, v(x) = t + w x x.
//! The free ones are those the stiffness does not resist: the null space of the 6x6
//! G = R_f^T K_ff R_f over the six (R_f each one's share of the f-set unknowns). A motion with
//! w = 0 is a translation along t; else it is a rotation about the line along w through
//! p = w x t / |w|^2, the point of the line nearest the origin (with a slide t . w / |w| along
//! it, which a hinge does not have).

use nalgebra::{Matrix6, Vector3, Vector6};

use super::loads::rigid_motions;
use super::round_off::{largest, times_stiffness, GROUNDING_LIMIT};
use super::solve::Assembled;
use crate::bdf::Deck;

/// The six rigid motions about the basic origin, as [`rigid_motions`] orders them.
pub const MOTIONS: [&str; 6] = [
    "translation x",
    "translation y",
    "translation z",
    "rotation about x",
    "rotation about y",
    "rotation about z",
];

/// The rigid motions nothing holds: each of the six about the basic origin that is free by
/// itself, by name; then, where the free motions are more than those, each further one as a
/// line or a direction. An SPC that a motion moves makes the stiffness resist it; a degree
/// of freedom with no stiffness (AUTOSPC) does not.
pub fn free_motions(deck: &Deck, a: &Assembled, size: f64) -> Vec<String> {
    let r = &a.reduction;
    let motions = rigid_motions(deck, &a.frames, r.n_g);
    // Each motion's f-set share, rotations scaled by the model's size so that the six are of
    // one magnitude, and the f-set forces the stiffness answers it with.
    let shares: Vec<Vec<f64>> = motions
        .iter()
        .enumerate()
        .map(|(c, m)| {
            let s = if c < 3 { 1.0 } else { 1.0 / size };
            r.f_dofs.iter().map(|&g| m[g] * s).collect()
        })
        .collect();
    let forces: Vec<Vec<f64>> = shares
        .iter()
        .map(|rf| r.reduce_vector(&times_stiffness(&a.k, &r.apply_t(rf)).0))
        .collect();
    let free = |c: &Vector6<f64>| {
        let rf: Vec<f64> = (0..r.f_dofs.len())
            .map(|i| (0..6).map(|k| c[k] * shares[k][i]).sum())
            .collect();
        if largest(&rf) == 0.0 {
            return false;
        }
        let (ku, scale) = times_stiffness(&a.k, &r.apply_t(&rf));
        scale > 0.0 && largest(&r.reduce_vector(&ku)) <= GROUNDING_LIMIT * scale
    };
    let mut out = Vec::new();
    let mut named = Vec::new();
    for (k, name) in MOTIONS.iter().enumerate() {
        let unit = Vector6::from_fn(|i, _| if i == k { 1.0 } else { 0.0 });
        if free(&unit) {
            out.push(name.to_string());
            named.push(k);
        }
    }
    let g = Matrix6::from_fn(|i, j| dot(&forces[i], &shares[j]));
    let g = (g + g.transpose()) * 0.5;
    let top = g.diagonal().amax();
    if !(top > 0.0 && top.is_finite()) {
        return out;
    }
    let eig = g.symmetric_eigen();
    let null: Vec<Vector6<f64>> = (0..6)
        .filter(|&k| eig.eigenvalues[k] <= 1e-10 * top)
        .map(|k| eig.eigenvectors.column(k).into_owned())
        .filter(|c| free(c))
        .collect();
    if null.len() <= named.len() {
        return out;
    }
    // The free motions the named ones do not span: the null space less its part along them,
    // orthonormalised.
    let mut basis: Vec<Vector6<f64>> = Vec::new();
    for c in &null {
        let mut c = *c;
        for &k in &named {
            c[k] = 0.0;
        }
        for b in &basis {
            c -= *b * b.dot(&c);
        }
        if c.norm() > 1e-6 {
            basis.push(c.normalize());
        }
    }
    match basis.as_slice() {
        [] => {}
        [one] => out.push(describe(one, size)),
        more => out.push(format!("{} further combinations of them", more.len())),
    }
    out
}

/// A rigid motion (t, w L) as a translation or a line, in words.
fn describe(c: &Vector6<f64>, size: f64) -> String {
    let t = Vector3::new(c[0], c[1], c[2]);
    let w = Vector3::new(c[3], c[4], c[5]) / size;
    // A direction with its largest component positive, to four decimals.
    let v = |x: Vector3<f64>| {
        let x = if x[x.iamax()] < 0.0 { -x } else { x };
        format!("({}, {}, {})", tidy(x.x, 4), tidy(x.y, 4), tidy(x.z, 4))
    };
    if w.norm() * size <= 1e-6 * t.norm() {
        return format!("translation along {}", v(t.normalize()));
    }
    let p = w.cross(&t) / w.norm_squared();
    // A point to a millionth of the model's size.
    let d = (6 - size.log10().ceil() as i32).max(0) as usize;
    format!(
        "rotation about the line through ({}, {}, {}) along {}",
        tidy(p.x, d),
        tidy(p.y, d),
        tidy(p.z, d),
        v(w.normalize())
    )
}

/// `x` to `decimals` places, without trailing zeros or a negative zero.
fn tidy(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
