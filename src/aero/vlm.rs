//! A steady vortex-lattice method (the lifting-surface model of Katz & Plotkin, ch. 12, as
//! AVL lays it out): each panel a horseshoe vortex, its bound leg on the panel's quarter
//! chord and its trailing legs running aft along +x to infinity, the flow tangency imposed
//! at the panel's three-quarter-chord point with the normal tilted by the section's
//! incidence. Forces by Kutta-Joukowski on the bound legs with the total local velocity;
//! induced drag in the Trefftz plane.
//!
//! Axes as AVL's geometry axes: x aft, y toward the right tip, z up; the freestream
//! (cos a cos b, -sin b, sin a cos b), unit speed and density, so coefficients come
//! straight from the forces. Lengths in any consistent unit.

use nalgebra::Vector3;

use super::airfoil::CamberLine;

/// How panels are spaced along a span or a chord.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spacing {
    Uniform,
    /// Finer at both ends.
    Cosine,
    /// Finer at the far end (the tip), as AVL's sine spacing.
    Sine,
}

/// A section of a lifting surface: its leading edge, chord and incidence: a right-hand
/// rotation of the chord about the surface's spanwise direction (root to tip), nose up for
/// a surface running toward +y (AVL's AINC; a surface running toward -y needs it negative).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    pub leading_edge: [f64; 3],
    pub chord: f64,
    pub incidence_deg: f64,
}

/// A lifting surface from its root section to its tip, flat between sections (leading edge,
/// chord and incidence linear), with `span_panels` strips between each pair of sections.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    pub name: String,
    pub sections: Vec<Section>,
    pub span_panels: usize,
    pub span_spacing: Spacing,
    pub chord_panels: usize,
    pub chord_spacing: Spacing,
    /// Mirrored about y = 0, as AVL's YDUPLICATE 0.
    pub mirror: bool,
    /// Each section's mean line, or none for flat sections. As in AVL, the panels stay on
    /// the chord plane and the camber tilts each control point's normal by the mean line's
    /// slope there (interpolated linearly between sections): thin-airfoil theory's boundary
    /// condition.
    pub camber: Vec<CamberLine>,
}

/// Reference area, chord, span and moment point of the coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    pub area: f64,
    pub chord: f64,
    pub span: f64,
    pub point: [f64; 3],
}

/// A flight condition: angle of attack and sideslip.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Flight {
    pub alpha_deg: f64,
    pub beta_deg: f64,
}

/// One horseshoe vortex: bound leg from `a` to `b`, control point and its normal, and the
/// strip it belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub a: Vector3<f64>,
    pub b: Vector3<f64>,
    pub control: Vector3<f64>,
    pub normal: Vector3<f64>,
    pub strip: usize,
    /// Its mirror image about y = 0, on a mirrored surface.
    pub twin: Option<usize>,
    /// On the half at positive y (or on a surface that is not mirrored).
    pub primary: bool,
}

/// A spanwise strip of panels: its midpoint on the leading edge, chord, width and the
/// chord plane's unit normal (upward on a wing, nose-up incidence included), and where it
/// lies: between sections `section` and `section + 1` of its surface, its middle a
/// fraction `u` of the way.
#[derive(Clone, Debug, PartialEq)]
pub struct Strip {
    pub surface: usize,
    pub section: usize,
    pub u: f64,
    /// On the half at positive y (or on a surface that is not mirrored).
    pub primary: bool,
    pub leading_edge: Vector3<f64>,
    pub chord: f64,
    pub width: f64,
    pub normal: Vector3<f64>,
}

/// The lattice of every surface (mirrored halves included).
#[derive(Clone, Debug, PartialEq)]
pub struct Lattice {
    pub panels: Vec<Panel>,
    pub strips: Vec<Strip>,
}

/// What a solve gives: total coefficients (stability axes for lift and drag, the moments
/// about the reference point in geometry axes with Cm positive nose up), each panel's
/// circulation, and each strip's lift coefficient on its own chord.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub cl: f64,
    /// Induced drag from the Trefftz plane.
    pub cdi: f64,
    pub cy: f64,
    pub cm: f64,
    pub gamma: Vec<f64>,
    pub strip_cl: Vec<f64>,
    /// Each strip's force (Kutta-Joukowski on its bound legs), at unit speed and density:
    /// over (chord x width / 2) it is a coefficient.
    pub strip_force: Vec<Vector3<f64>>,
}

/// Points 0..=1 at n intervals.
fn spaced(n: usize, s: Spacing) -> Vec<f64> {
    (0..=n)
        .map(|k| {
            let t = k as f64 / n as f64;
            match s {
                Spacing::Uniform => t,
                Spacing::Cosine => 0.5 * (1.0 - (std::f64::consts::PI * t).cos()),
                Spacing::Sine => (0.5 * std::f64::consts::PI * t).sin(),
            }
        })
        .collect()
}

impl Lattice {
    /// Panels every surface between its sections.
    pub fn new(surfaces: &[Surface]) -> Result<Lattice, String> {
        let mut panels = Vec::new();
        let mut strips = Vec::new();
        for (si, s) in surfaces.iter().enumerate() {
            if s.sections.len() < 2 || s.span_panels == 0 || s.chord_panels == 0 {
                return Err(format!(
                    "surface {}: two sections or more and at least one panel each way are needed",
                    s.name
                ));
            }
            if !s.camber.is_empty() && s.camber.len() != s.sections.len() {
                return Err(format!(
                    "surface {}: {} mean lines for {} sections",
                    s.name,
                    s.camber.len(),
                    s.sections.len()
                ));
            }
            let first = panels.len();
            let sides: &[f64] = if s.mirror { &[1.0, -1.0] } else { &[1.0] };
            for &side in sides {
                for k in 0..s.sections.len() - 1 {
                    add_region(&mut panels, &mut strips, si, s, k, side)?;
                }
            }
            if s.mirror {
                // The two halves are laid out in the same order.
                let half = (panels.len() - first) / 2;
                for k in first..first + half {
                    panels[k].twin = Some(k + half);
                    panels[k + half].twin = Some(k);
                    panels[k + half].primary = false;
                }
            }
        }
        Ok(Lattice { panels, strips })
    }
}

/// The panels between sections `k` and `k + 1`; `side` -1 mirrors them to negative y.
/// Bound legs run toward +y on both halves, so that a positive circulation lifts.
fn add_region(
    panels: &mut Vec<Panel>,
    strips: &mut Vec<Strip>,
    si: usize,
    s: &Surface,
    k: usize,
    side: f64,
) -> Result<(), String> {
    let (r, t) = (&s.sections[k], &s.sections[k + 1]);
    // The mean line's slope at chord fraction v, fraction u of the way from r to t.
    let slope = |u: f64, v: f64| match s.camber.as_slice() {
        [] => 0.0,
        c => (1.0 - u) * c[k].slope(v) + u * c[k + 1].slope(v),
    };
    let mirror = |p: Vector3<f64>| Vector3::new(p.x, side * p.y, p.z);
    let (le0, le1) = (Vector3::from(r.leading_edge), Vector3::from(t.leading_edge));
    // The section at fraction u of the way from r to t: leading edge, chord direction
    // (pitched nose up by the incidence about the local spanwise direction) and chord.
    let span_dir = (le1 - le0)
        .try_normalize(1e-300)
        .ok_or_else(|| format!("surface {}: two sections share a leading edge", s.name))?;
    let at = |u: f64| {
        let le = le0 + (le1 - le0) * u;
        let c = r.chord + (t.chord - r.chord) * u;
        (le, c)
    };
    // The normal to the plane through the span and x, tilted nose up by the incidence and
    // by a mean line descending at `slope` (dz/dx).
    let normal_at = |u: f64, slope: f64| {
        let inc =
            (r.incidence_deg + (t.incidence_deg - r.incidence_deg) * u).to_radians() - slope.atan();
        let x = Vector3::x();
        // +z for a surface along +y; nose up puts the trailing edge lower.
        let up = x.cross(&span_dir).normalize();
        let chord_dir = x * inc.cos() - up * inc.sin();
        chord_dir.cross(&span_dir).normalize()
    };
    let us = spaced(s.span_panels, s.span_spacing);
    let vs = spaced(s.chord_panels, s.chord_spacing);
    for j in 0..s.span_panels {
        let (u0, u1) = if side > 0.0 {
            (us[j], us[j + 1])
        } else {
            (us[j + 1], us[j])
        };
        let um = 0.5 * (u0 + u1);
        let ((la, ca), (lb, cb), (lm, cm)) = (at(u0), at(u1), at(um));
        let strip = strips.len();
        strips.push(Strip {
            surface: si,
            section: k,
            u: um,
            primary: side > 0.0,
            leading_edge: mirror(lm),
            chord: cm,
            width: (mirror(lb) - mirror(la)).norm(),
            normal: mirror(normal_at(um, 0.0)),
        });
        for i in 0..s.chord_panels {
            let (v0, v1) = (vs[i], vs[i + 1]);
            let quarter = v0 + 0.25 * (v1 - v0);
            let three = v0 + 0.75 * (v1 - v0);
            let pt = |le: Vector3<f64>, c: f64, v: f64| le + Vector3::x() * (c * v);
            panels.push(Panel {
                a: mirror(pt(la, ca, quarter)),
                b: mirror(pt(lb, cb, quarter)),
                control: mirror(pt(lm, cm, three)),
                normal: mirror(normal_at(um, slope(um, three))),
                strip,
                twin: None,
                primary: true,
            });
        }
    }
    Ok(())
}

/// Velocity at `p` induced by a unit vortex segment from `a` to `b` (Biot-Savart); zero on
/// the segment's line.
fn segment(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    let (r1, r2) = (p - a, p - b);
    let c = r1.cross(&r2);
    let c2 = c.norm_squared();
    let (n1, n2) = (r1.norm(), r2.norm());
    let scale = (b - a).norm_squared();
    if c2 <= 1e-20 * scale * scale || n1 == 0.0 || n2 == 0.0 {
        return Vector3::zeros();
    }
    c * ((b - a).dot(&(r1 / n1 - r2 / n2)) / (4.0 * std::f64::consts::PI * c2))
}

/// Velocity at `p` of a unit vortex from `a` to infinity along the unit vector `d`.
fn semi_infinite(p: &Vector3<f64>, a: &Vector3<f64>, d: &Vector3<f64>) -> Vector3<f64> {
    let r = p - a;
    let c = d.cross(&r);
    let c2 = c.norm_squared();
    let n = r.norm();
    if c2 <= 1e-20 * n * n || n == 0.0 {
        return Vector3::zeros();
    }
    c * ((1.0 + d.dot(&r) / n) / (4.0 * std::f64::consts::PI * c2))
}

/// The velocity at `p` of panel `k`'s horseshoe with unit circulation: in from infinity to
/// `a`, bound from `a` to `b`, out from `b` to infinity, the legs along +x.
fn horseshoe(p: &Vector3<f64>, k: &Panel, bound: bool) -> Vector3<f64> {
    let x = Vector3::x();
    let legs = semi_infinite(p, &k.b, &x) - semi_infinite(p, &k.a, &x);
    if bound {
        legs + segment(p, &k.a, &k.b)
    } else {
        legs
    }
}

/// Solves the lattice in the flight condition. The influence matrix and the forces are
/// formed in parallel (rayon), the dense system by faer's partial-pivoting LU. In symmetric
/// flight (no sideslip) over surfaces all mirrored, only the positive-y half is solved, each
/// of its horseshoes paired with its image, as AVL's symmetry plane does: a quarter of the
/// influence matrix, an eighth of the factorisation.
pub fn solve(
    lattice: &Lattice,
    reference: &Reference,
    flight: &Flight,
) -> Result<Solution, String> {
    use faer::linalg::solvers::Solve;
    use rayon::prelude::*;
    let (a, b) = (flight.alpha_deg.to_radians(), flight.beta_deg.to_radians());
    let v_inf = Vector3::new(a.cos() * b.cos(), -b.sin(), a.sin() * b.cos());
    let panels = &lattice.panels;
    let symmetric = b == 0.0 && panels.iter().all(|p| p.twin.is_some());
    // The unknowns: every panel, or the primary half; each column the unit horseshoe with,
    // in symmetric flight, its image.
    let unknowns: Vec<usize> = (0..panels.len())
        .filter(|&k| !symmetric || panels[k].primary)
        .collect();
    let column = |p: &Vector3<f64>, k: usize, bound: bool| {
        let own = horseshoe(p, &panels[k], bound);
        match (symmetric, panels[k].twin) {
            (true, Some(t)) => own + horseshoe(p, &panels[t], true),
            _ => own,
        }
    };
    let n = unknowns.len();
    let rows: Vec<Vec<f64>> = unknowns
        .par_iter()
        .map(|&i| {
            let pi = &panels[i];
            unknowns
                .iter()
                .map(|&k| column(&pi.control, k, true).dot(&pi.normal))
                .collect()
        })
        .collect();
    let aic = faer::Mat::<f64>::from_fn(n, n, |i, k| rows[i][k]);
    let rhs = faer::Mat::<f64>::from_fn(n, 1, |i, _| -v_inf.dot(&panels[unknowns[i]].normal));
    let par = if n < 500 {
        faer::Par::Seq
    } else {
        faer::Par::rayon(0)
    };
    let before = faer::get_global_parallelism();
    faer::set_global_parallelism(par);
    let x = aic.partial_piv_lu().solve(&rhs);
    faer::set_global_parallelism(before);
    let mut gamma = vec![0.0; panels.len()];
    for (i, &k) in unknowns.iter().enumerate() {
        gamma[k] = x[(i, 0)];
        if let (true, Some(t)) = (symmetric, panels[k].twin) {
            gamma[t] = x[(i, 0)];
        }
    }
    if gamma.iter().any(|g| !g.is_finite()) {
        return Err(
            "the lattice's influence matrix is singular (panels on top of each other?)".into(),
        );
    }
    // Kutta-Joukowski on each bound leg, with the total velocity at its midpoint; in
    // symmetric flight the image half's forces are the mirror of the primary half's.
    let velocity_at = |p: &Vector3<f64>, skip: usize| {
        let mut v = v_inf;
        for (j, pj) in panels.iter().enumerate() {
            v += horseshoe(p, pj, j != skip) * gamma[j];
        }
        v
    };
    let solved: Vec<usize> = unknowns.clone();
    let leg_forces: Vec<(usize, Vector3<f64>)> = solved
        .par_iter()
        .map(|&k| {
            let pk = &panels[k];
            let mid = (pk.a + pk.b) * 0.5;
            (k, velocity_at(&mid, k).cross(&(pk.b - pk.a)) * gamma[k])
        })
        .collect();
    let mirror = |v: &Vector3<f64>| Vector3::new(v.x, -v.y, v.z);
    let mut force = Vector3::zeros();
    let mut moment = Vector3::zeros();
    let mut strip_force = vec![Vector3::zeros(); lattice.strips.len()];
    let mut strip_gamma = vec![0.0; lattice.strips.len()];
    let mut strip_panel = vec![0usize; lattice.strips.len()];
    let r0 = Vector3::from(reference.point);
    let mut add = |k: usize, f: Vector3<f64>| {
        let pk = &panels[k];
        let mid = (pk.a + pk.b) * 0.5;
        force += f;
        moment += (mid - r0).cross(&f);
        strip_force[pk.strip] += f;
        strip_gamma[pk.strip] += gamma[k];
        strip_panel[pk.strip] = k;
    };
    for &(k, f) in &leg_forces {
        add(k, f);
        if let (true, Some(t)) = (symmetric, panels[k].twin) {
            add(t, mirror(&f));
        }
    }
    let q_s = 0.5 * reference.area;
    // Stability axes: lift normal to the freestream in the x-z plane.
    let lift_dir = Vector3::new(-a.sin(), 0.0, a.cos());
    let cl = force.dot(&lift_dir) / q_s;
    let cy = force.y / q_s;
    let cm = moment.y / (q_s * reference.chord);
    // Trefftz plane: the trailing legs alone, seen from far downstream, at each strip's
    // middle: D = 1/2 sum gamma_strip (-w . n) width (Katz & Plotkin eq. 12.23); in
    // symmetric flight the image half's share equals the primary half's.
    let far = 1e6 * reference.span.max(reference.chord);
    let drag: f64 = lattice
        .strips
        .par_iter()
        .enumerate()
        .filter(|&(si, _)| !symmetric || panels[strip_panel[si]].primary)
        .map(|(si, s)| {
            let pk = &panels[strip_panel[si]];
            let p = (pk.a + pk.b) * 0.5 + Vector3::new(far, 0.0, 0.0);
            let mut w = Vector3::zeros();
            for (j, pj) in panels.iter().enumerate() {
                w += horseshoe(&p, pj, false) * gamma[j];
            }
            let share = 0.5 * strip_gamma[si] * (-w.dot(&s.normal)) * s.width;
            if symmetric {
                2.0 * share
            } else {
                share
            }
        })
        .sum();
    let strip_cl = lattice
        .strips
        .iter()
        .zip(&strip_force)
        .map(|(s, f)| f.dot(&lift_dir) / (0.5 * s.chord * s.width))
        .collect();
    Ok(Solution {
        cl,
        cdi: drag / q_s,
        cy,
        cm,
        gamma,
        strip_cl,
        strip_force,
    })
}
