//! A steady vortex-lattice method (the lifting-surface model of Katz & Plotkin, ch. 12, as
//! AVL lays it out; docs/method.md, "Vortex lattice"): each panel a horseshoe vortex, its
//! bound leg near the panel's quarter chord and its trailing legs running aft along +x to
//! infinity, the flow tangency imposed near the panel's three-quarter-chord point with the
//! normal tilted by the section's incidence and camber. Vortices and control points are
//! placed by AVL's spacing laws, chordwise and spanwise, so that an AVL lattice and this one
//! are the same lattice. Forces by Kutta-Joukowski on the bound legs with the total local
//! velocity; induced drag both there (near field) and in the Trefftz plane.
//!
//! Axes as AVL's geometry axes: x aft, y toward the right tip, z up; the freestream
//! (cos a cos b, -sin b, sin a cos b), unit speed and density, so coefficients come
//! straight from the forces. Lengths in any consistent unit.

use nalgebra::Vector3;

use super::airfoil::CamberLine;

/// How panels are spaced along a span (first section to last) or a chord (leading edge to
/// trailing edge): AVL's Sspace and Cspace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spacing {
    /// AVL's 0 (or 3).
    Uniform,
    /// Finer at both ends: AVL's 1.
    Cosine,
    /// Finer at the start (the root, or the leading edge): AVL's 2.
    Sine,
    /// Finer at the end (the tip, or the trailing edge): AVL's -2.
    NegativeSine,
    /// AVL's parameter in [-3, 3]: between the integers a blend of the laws either side.
    Avl(f64),
}

impl Spacing {
    /// AVL's spacing parameter.
    pub fn parameter(self) -> f64 {
        match self {
            Spacing::Uniform => 0.0,
            Spacing::Cosine => 1.0,
            Spacing::Sine => 2.0,
            Spacing::NegativeSine => -2.0,
            Spacing::Avl(p) => p,
        }
    }

    /// From AVL's parameter, refused outside [-3, 3].
    pub fn from_avl(p: f64) -> Result<Spacing, String> {
        if p.is_finite() && p.abs() <= 3.0 {
            Ok(Spacing::Avl(p))
        } else {
            Err(format!("spacing {p}: AVL's spacing runs from -3 to 3"))
        }
    }

    /// The weights of the uniform, cosine and sine laws in AVL's blend for |p|.
    fn weights(self) -> [f64; 3] {
        let a = self.parameter().abs();
        if a < 1.0 {
            [1.0 - a, a, 0.0]
        } else if a < 2.0 {
            [0.0, 2.0 - a, a - 1.0]
        } else {
            [a - 2.0, 0.0, 3.0 - a]
        }
    }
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
    /// The bound leg's point at the strip's centre, where the velocity is taken and the
    /// force acts (its middle on a uniform lattice; AVL's vortex point on a spaced one).
    pub centre: Vector3<f64>,
    pub control: Vector3<f64>,
    pub normal: Vector3<f64>,
    pub strip: usize,
    /// Its mirror image about y = 0, on a mirrored surface.
    pub twin: Option<usize>,
    /// On the half at positive y (or on a surface that is not mirrored).
    pub primary: bool,
}

/// A spanwise strip of panels: its centre on the leading edge (where its chord and control
/// points are taken: the middle of its edges on a uniform lattice, AVL's interior point on
/// a spaced one), chord, width and the chord plane's unit normal (upward on a wing,
/// nose-up incidence included), and where it lies: between sections `section` and
/// `section + 1` of its surface, its centre a fraction `u` of the way.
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
    /// Each surface's component (AVL's COMPONENT; by default each surface its own, a
    /// mirrored surface's halves one).
    pub components: Vec<usize>,
    /// AVL's vortex core between panels of different components: radius
    /// `max(core[0] x chord, core[1] x width)` of the inducing strip (width in the y-z
    /// plane), which keeps a tail in a wing's wake off its singular legs. AVL 3.40's is
    /// (0, 2) (VRCOREC, VRCOREW); [0, 0], the default: no core.
    pub core: [f64; 2],
}

/// What a solve gives: total coefficients (stability axes for lift and drag, the moments
/// about the reference point in geometry axes with Cm positive nose up), each panel's
/// circulation, and each strip's lift coefficient on its own chord.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub cl: f64,
    /// Induced drag from the Trefftz plane.
    pub cdi: f64,
    /// Induced drag from the forces on the bound legs (the near field), along the stream.
    pub cdi_near: f64,
    pub cy: f64,
    pub cm: f64,
    pub gamma: Vec<f64>,
    pub strip_cl: Vec<f64>,
    /// Each strip's force (Kutta-Joukowski on its bound legs), at unit speed and density:
    /// over (chord x width / 2) it is a coefficient.
    pub strip_force: Vec<Vector3<f64>>,
}

/// Chordwise, per panel of `n`: the chord fractions of its bound vortex and its control
/// point, as AVL places them (docs/method.md, "Vortex lattice"). The chord is cut into 4n
/// sub-intervals in each law's own variable: uniform in x, the cosine law's angle
/// pi / (4n + 2) apart, the sine laws' (pi / 2) / (4n + 1) apart; panel i's vortex is the
/// point after its leading edge and its control point two further on (the quarter and
/// three-quarter points of a uniform panel).
fn chordwise(n: usize, s: Spacing) -> Vec<(f64, f64)> {
    use std::f64::consts::PI;
    let p = s.parameter();
    let w = s.weights();
    let d_cos = PI / (4 * n + 2) as f64;
    let d_sin = 0.5 * PI / (4 * n + 1) as f64;
    // Sub-point j of 0..=4n (panel i's leading edge is j = 4i).
    let at = |j: usize| {
        let uniform = j as f64 / (4 * n) as f64;
        let cosine = 0.5 * (1.0 - ((j + 1) as f64 * d_cos).cos());
        let sine = if p > 0.0 {
            1.0 - ((j + 1) as f64 * d_sin).cos()
        } else {
            (j as f64 * d_sin).sin()
        };
        w[0] * uniform + w[1] * cosine + w[2] * sine
    };
    (0..n).map(|i| (at(4 * i + 1), at(4 * i + 3))).collect()
}

/// Spanwise, per strip of `n`: its edges and its centre as fractions of the way from one
/// section to the next, as AVL places them: its law at 2n + 1 points, uniform in
/// frac = k / 2n, the cosine law (1 - cos(pi frac)) / 2, the sine law 1 - cos(pi frac / 2)
/// (or sin(pi frac / 2) negative); strip j's edges at k = 2j and 2j + 2, its centre at
/// 2j + 1.
fn spanwise(n: usize, s: Spacing) -> Vec<(f64, f64, f64)> {
    use std::f64::consts::PI;
    let p = s.parameter();
    let w = s.weights();
    let at = |k: usize| {
        let frac = k as f64 / (2 * n) as f64;
        let theta = PI * frac;
        let sine = if p >= 0.0 {
            1.0 - (0.5 * theta).cos()
        } else {
            (0.5 * theta).sin()
        };
        w[0] * frac + w[1] * 0.5 * (1.0 - theta.cos()) + w[2] * sine
    };
    (0..n)
        .map(|j| (at(2 * j), at(2 * j + 1), at(2 * j + 2)))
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
        Ok(Lattice {
            panels,
            strips,
            components: (0..surfaces.len()).collect(),
            core: [0.0; 2],
        })
    }
}

/// The panels between sections `k` and `k + 1`; `side` -1 mirrors them to negative y.
/// Bound legs run toward +y on both halves, so that a positive circulation lifts. As AVL
/// lays out a strip: leading edge and chord linear between the sections; the bound leg from
/// edge to edge at the vortex's chord fraction; the control point at the strip's centre;
/// the incidence there atan2 of the chord-weighted sines and cosines of the sections', and
/// the mean line's slope chord-weighted too.
fn add_region(
    panels: &mut Vec<Panel>,
    strips: &mut Vec<Strip>,
    si: usize,
    s: &Surface,
    k: usize,
    side: f64,
) -> Result<(), String> {
    let (r, t) = (&s.sections[k], &s.sections[k + 1]);
    let mirror = |p: Vector3<f64>| Vector3::new(p.x, side * p.y, p.z);
    let (le0, le1) = (Vector3::from(r.leading_edge), Vector3::from(t.leading_edge));
    if (le1 - le0).norm() == 0.0 {
        return Err(format!(
            "surface {}: two sections share a leading edge",
            s.name
        ));
    }
    let at = |u: f64| {
        let le = le0 + (le1 - le0) * u;
        let c = r.chord + (t.chord - r.chord) * u;
        (le, c)
    };
    let (ir, it) = (r.incidence_deg.to_radians(), t.incidence_deg.to_radians());
    let incidence = |u: f64| {
        let sin = (1.0 - u) * r.chord * ir.sin() + u * t.chord * it.sin();
        let cos = (1.0 - u) * r.chord * ir.cos() + u * t.chord * it.cos();
        sin.atan2(cos)
    };
    // The mean line's slope at chord fraction v, at fraction u between the sections.
    let slope = |u: f64, v: f64, c: f64| match s.camber.as_slice() {
        [] => 0.0,
        m => ((1.0 - u) * r.chord * m[k].slope(v) + u * t.chord * m[k + 1].slope(v)) / c,
    };
    // The normal to the bound leg and to the mean line's chord direction: x turned nose
    // down (trailing edge lower) by `angle` in the plane of x and the leg's normal in y-z.
    let normal = |leg: Vector3<f64>, angle: f64| -> Result<Vector3<f64>, String> {
        let across = Vector3::new(0.0, -leg.z, leg.y)
            .try_normalize(1e-300)
            .ok_or_else(|| format!("surface {}: a strip runs along x", s.name))?;
        let chord_dir = Vector3::x() * angle.cos() - across * angle.sin();
        chord_dir
            .cross(&leg)
            .try_normalize(1e-300)
            .ok_or_else(|| format!("surface {}: a strip runs along x", s.name))
    };
    let chord_points = chordwise(s.chord_panels, s.chord_spacing);
    for (f1, fc, f2) in spanwise(s.span_panels, s.span_spacing) {
        let (u1, u2) = if side > 0.0 { (f1, f2) } else { (f2, f1) };
        let ((l1, c1), (l2, c2), (lc, cc)) = (at(u1), at(u2), at(fc));
        let inc = incidence(fc);
        let strip = strips.len();
        let (e1, e2) = (mirror(l1), mirror(l2));
        strips.push(Strip {
            surface: si,
            section: k,
            u: fc,
            primary: side > 0.0,
            leading_edge: mirror(lc),
            chord: cc,
            width: (e2 - e1).norm(),
            normal: normal(e2 - e1, inc)?,
        });
        for &(vortex, control) in &chord_points {
            let pt = |le: Vector3<f64>, c: f64, v: f64| mirror(le + Vector3::x() * (c * v));
            let (a, b) = (pt(l1, c1, vortex), pt(l2, c2, vortex));
            panels.push(Panel {
                a,
                b,
                centre: pt(lc, cc, vortex),
                control: pt(lc, cc, control),
                normal: normal(b - a, inc - slope(fc, control, cc).atan())?,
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

/// As [`horseshoe`], with a vortex core of radius `rc` (AVL 3.40's, Leishman's r^4 form of
/// the Scully core: a line vortex's tangential speed Gamma / 2 pi r / sqrt(r^4 + rc^4)
/// times r^2; docs/method.md "Vortex lattice"), so the velocity stays finite on the line.
fn horseshoe_cored(p: &Vector3<f64>, k: &Panel, bound: bool, rc: f64) -> Vector3<f64> {
    let (a, b) = (k.a - p, k.b - p);
    let (asq, bsq) = (a.norm_squared(), b.norm_squared());
    let (am, bm) = (asq.sqrt(), bsq.sqrt());
    let rc4 = rc.powi(4);
    let mut v = Vector3::zeros();
    if bound && am * bm != 0.0 {
        let axb = a.cross(&b);
        let axbsq = axb.norm_squared();
        if axbsq != 0.0 {
            let adb = a.dot(&b);
            let along = asq + bsq - 2.0 * adb;
            let t = ((bsq - adb) / (bsq * bsq + rc4).sqrt().sqrt()
                + (asq - adb) / (asq * asq + rc4).sqrt().sqrt())
                / (axbsq * axbsq + along * along * rc4).sqrt();
            v += axb * t;
        }
    }
    // The legs: in from +x to a, out from b to +x.
    for (r, m, sign) in [(a, am, -1.0), (b, bm, 1.0)] {
        if m != 0.0 {
            let rsq = r.y * r.y + r.z * r.z;
            let t = sign * (1.0 - r.x / m) / (rsq * rsq + rc4).sqrt();
            v.y += r.z * t;
            v.z -= r.y * t;
        }
    }
    v / (4.0 * std::f64::consts::PI)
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

/// What a panel's horseshoe induces where, in a flight: the lattice, and whether the flight
/// is symmetric (then each unknown is a panel of the primary half with its image).
struct Influence<'a> {
    lattice: &'a Lattice,
    symmetric: bool,
}

impl Influence<'_> {
    /// The core of panel j's vortices seen from a point of panel i (AVL's): none within a
    /// component.
    fn core(&self, i: usize, j: usize) -> f64 {
        let l = self.lattice;
        let component = |k: usize| l.components[l.strips[l.panels[k].strip].surface];
        if l.core == [0.0; 2] || component(i) == component(j) {
            return 0.0;
        }
        let (pj, st) = (&l.panels[j], &l.strips[l.panels[j].strip]);
        let width = ((pj.b.y - pj.a.y).powi(2) + (pj.b.z - pj.a.z).powi(2)).sqrt();
        (l.core[0] * st.chord).max(l.core[1] * width)
    }

    /// Panel j's unit horseshoe at `p` (a point of panel i), its bound leg or not.
    fn induced(&self, p: &Vector3<f64>, i: usize, j: usize, bound: bool) -> Vector3<f64> {
        match self.core(i, j) {
            0.0 => horseshoe(p, &self.lattice.panels[j], bound),
            rc => horseshoe_cored(p, &self.lattice.panels[j], bound, rc),
        }
    }

    /// Unknown k's column at `p`: its horseshoe, and in symmetric flight its image's.
    fn column(&self, p: &Vector3<f64>, i: usize, k: usize) -> Vector3<f64> {
        let own = self.induced(p, i, k, true);
        match (self.symmetric, self.lattice.panels[k].twin) {
            (true, Some(t)) => own + self.induced(p, i, t, true),
            _ => own,
        }
    }

    /// Every panel's circulation: the normal wash cancelled at each unknown's control point
    /// (the image half's equal to the primary half's in symmetric flight).
    fn circulations(&self, unknowns: &[usize], v_inf: &Vector3<f64>) -> Result<Vec<f64>, String> {
        use faer::linalg::solvers::Solve;
        use rayon::prelude::*;
        let panels = &self.lattice.panels;
        let n = unknowns.len();
        let rows: Vec<Vec<f64>> = unknowns
            .par_iter()
            .map(|&i| {
                let pi = &panels[i];
                unknowns
                    .iter()
                    .map(|&k| self.column(&pi.control, i, k).dot(&pi.normal))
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
            if let (true, Some(t)) = (self.symmetric, panels[k].twin) {
                gamma[t] = x[(i, 0)];
            }
        }
        if gamma.iter().any(|g| !g.is_finite()) {
            return Err(
                "the lattice's influence matrix is singular (panels on top of each other?)".into(),
            );
        }
        Ok(gamma)
    }

    /// The induced drag in the Trefftz plane (Katz & Plotkin eq. 12.23): far downstream each
    /// strip's wake is the segment its rearmost bound leg (panel `rearmost[s]`) projects to on
    /// the y-z plane, carrying the strip's circulation; D = 1/2 sum gamma (-w . n) l over the
    /// segments, w the trailing legs' velocity where the strip's control point projects (the
    /// segment's middle on a uniform lattice, as AVL takes it), l the segment's length in the
    /// plane and n its normal there (x cross its direction). In symmetric flight the image
    /// half's share equals the primary half's.
    fn trefftz_drag(
        &self,
        gamma: &[f64],
        rearmost: &[usize],
        strip_gamma: &[f64],
        far: f64,
    ) -> f64 {
        use rayon::prelude::*;
        let panels = &self.lattice.panels;
        self.lattice
            .strips
            .par_iter()
            .enumerate()
            .filter(|&(si, _)| !self.symmetric || panels[rearmost[si]].primary)
            .map(|(si, _)| {
                let pk = &panels[rearmost[si]];
                let p = Vector3::new(pk.control.x + far, pk.control.y, pk.control.z);
                let mut w = Vector3::zeros();
                // The trailing legs of other components seen through their core, as AVL
                // 3.40 takes them here too.
                for (j, g) in gamma.iter().enumerate() {
                    w += self.induced(&p, rearmost[si], j, false) * *g;
                }
                let seg = Vector3::new(0.0, pk.b.y - pk.a.y, pk.b.z - pk.a.z);
                let length = seg.norm();
                if length == 0.0 {
                    return 0.0;
                }
                let n = Vector3::x().cross(&seg) / length;
                let share = 0.5 * strip_gamma[si] * (-w.dot(&n)) * length;
                if self.symmetric {
                    2.0 * share
                } else {
                    share
                }
            })
            .sum()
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
    use rayon::prelude::*;
    let (a, b) = (flight.alpha_deg.to_radians(), flight.beta_deg.to_radians());
    let v_inf = Vector3::new(a.cos() * b.cos(), -b.sin(), a.sin() * b.cos());
    let panels = &lattice.panels;
    let symmetric = b == 0.0 && panels.iter().all(|p| p.twin.is_some());
    let inf = Influence { lattice, symmetric };
    // The unknowns: every panel, or the primary half; each column the unit horseshoe with,
    // in symmetric flight, its image.
    let unknowns: Vec<usize> = (0..panels.len())
        .filter(|&k| !symmetric || panels[k].primary)
        .collect();
    let gamma = inf.circulations(&unknowns, &v_inf)?;
    // Kutta-Joukowski on each bound leg, with the total velocity at its midpoint; in
    // symmetric flight the image half's forces are the mirror of the primary half's.
    let velocity_at = |p: &Vector3<f64>, skip: usize| {
        let mut v = v_inf;
        for (j, g) in gamma.iter().enumerate() {
            v += inf.induced(p, skip, j, j != skip) * *g;
        }
        v
    };
    let leg_forces: Vec<(usize, Vector3<f64>)> = unknowns
        .par_iter()
        .map(|&k| {
            let pk = &panels[k];
            (
                k,
                velocity_at(&pk.centre, k).cross(&(pk.b - pk.a)) * gamma[k],
            )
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
        force += f;
        moment += (pk.centre - r0).cross(&f);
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
    let cdi_near = force.dot(&v_inf) / q_s;
    let far = 1e6 * reference.span.max(reference.chord);
    let drag = inf.trefftz_drag(&gamma, &strip_panel, &strip_gamma, far);
    let strip_cl = lattice
        .strips
        .iter()
        .zip(&strip_force)
        .map(|(s, f)| f.dot(&lift_dir) / (0.5 * s.chord * s.width))
        .collect();
    let cdi = drag / q_s;
    if ![cl, cdi, cdi_near, cy, cm].iter().all(|v| v.is_finite()) {
        return Err("the lattice gives no finite answer: panels on top of each other (a mirrored surface lying in its own symmetry plane?) or a reference area of zero".into());
    }
    Ok(Solution {
        cl,
        cdi,
        cdi_near,
        cy,
        cm,
        gamma,
        strip_cl,
        strip_force,
    })
}
