//! Geometrically nonlinear statics of a beam model, for the large deflections of very
//! flexible wings (the X-HALE's reach 30% of the semispan). Co-rotational elements
//! (Crisfield, Non-linear Finite Element Analysis of Solids and Structures, vol. 2, ch. 17;
//! Battini and Pacoste, CMAME 191, 2002): each element's rigid motion is taken out by a
//! frame that follows its chord, and what is left, small, goes through the same element as
//! the linear solver (the exact element of the coupled section, Timoshenko with shear). Nodes carry positions and rotation matrices;
//! increments are translations and spatial spins (R <- exp(dtheta) R). Newton iterations
//! with load stepping, the constraints of the linear solver with rigid links' levers turned
//! ([`super::rigid_link`]), its spring supports carried to large rotations
//! ([`super::spring_support`]), fixed or follower loads.
//!
//! The internal force is exact, f = B^T K_l d_l with d_l the element's local deformations;
//! B, their derivative, and the tangent are taken by central differences of exact functions
//! (12 directions per element), which keeps the element short and costs only speed.

use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, SMatrix, SVector, Vector3};

use super::element::{local_flexibility_stiffness, Section};
use super::rigid_link::{allowed_motions, place_on_links, rigid_links};
use super::rotation::log_rotation;
use super::spring_support::SpringSupport;
use super::statics::assemble;
use fem2beam_converters::beam_model::BeamModel;

/// A nodal load, basic components. A follower load turns with its node.
#[derive(Clone, Debug)]
pub struct NodalLoad {
    pub node: u32,
    pub force: [f64; 3],
    pub moment: [f64; 3],
    pub follower: bool,
}

/// How the load is stepped and when an iteration has converged.
#[derive(Clone, Debug)]
pub struct Options {
    /// Equal load increments to full load (halved on a failed increment).
    pub steps: usize,
    /// Converged when the constrained residual is below this fraction of the load.
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Start from this deformed state (of the same model) and take the load in one
    /// increment, cut if it fails: for a sequence of nearby load cases (a trim iteration).
    pub start: Option<Deformed>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            steps: 10,
            tolerance: 1e-8,
            max_iterations: 30,
            start: None,
        }
    }
}

/// The deformed model at full load.
#[derive(Clone, Debug)]
pub struct Deformed {
    pub ids: Vec<u32>,
    /// Positions, basic.
    pub positions: Vec<[f64; 3]>,
    /// Displacements from the undeformed positions, basic.
    pub displacements: Vec<[f64; 3]>,
    /// Rotation of each node from its undeformed orientation (rows, basic).
    pub rotations: Vec<[[f64; 3]; 3]>,
    /// Newton iterations over all increments.
    pub iterations: usize,
}

impl Deformed {
    /// The displacement of one node.
    pub fn displacement(&self, id: u32) -> Option<[f64; 3]> {
        self.ids
            .iter()
            .position(|&x| x == id)
            .map(|i| self.displacements[i])
    }
}

/// One co-rotational element.
struct CoRotational {
    a: usize,
    b: usize,
    /// Initial chord and length.
    c0: Vector3<f64>,
    l0: f64,
    /// Initial local axes as columns (e1 along the chord).
    e0: Matrix3<f64>,
    /// The linear element's stiffness over the deformational freedoms (u_b, theta_a, theta_b)
    /// in its own frame.
    kl: SMatrix<f64, 7, 7>,
}

/// The local deformational freedoms among the linear element's twelve (local frame).
const DEFORMATIONAL: [usize; 7] = [6, 3, 4, 5, 9, 10, 11];

impl CoRotational {
    fn new(
        (a, b): (usize, usize),
        (xa, xb): (Vector3<f64>, Vector3<f64>),
        frame: Matrix3<f64>,
        section: &Section,
    ) -> Result<Self, String> {
        let chord = xb - xa;
        let l0 = chord.norm();
        if l0 <= 0.0 {
            return Err("an element has zero length".into());
        }
        // The node's frame, made exactly orthonormal about the chord (Gram-Schmidt).
        let e1 = chord / l0;
        let e2 = frame.row(1).transpose();
        let e2 = (e2 - e1 * e1.dot(&e2)).normalize();
        let e3 = e1.cross(&e2);
        let e0 = Matrix3::from_columns(&[e1, e2, e3]);
        let full = local_flexibility_stiffness(section, l0)
            .ok_or("the section stiffness is singular or a shear stiffness is not positive")?;
        let kl = SMatrix::<f64, 7, 7>::from_fn(|i, j| full[(DEFORMATIONAL[i], DEFORMATIONAL[j])]);
        Ok(CoRotational {
            a,
            b,
            c0: chord,
            l0,
            e0,
            kl,
        })
    }

    /// The local deformations (extension, rotations of both ends relative to the element's
    /// rigid frame, in that frame) for end displacements and nodal rotations.
    fn deformation(&self, s: &[Vector3<f64>; 2], r: &[Matrix3<f64>; 2]) -> SVector<f64, 7> {
        let delta = s[1] - s[0];
        let chord = self.c0 + delta;
        let l = chord.norm();
        // l - l0 without cancellation: (l^2 - l0^2) / (l + l0) from the displacements.
        let extension = (2.0 * self.c0.dot(&delta) + delta.dot(&delta)) / (l + self.l0);
        let e1 = chord / l;
        let (ta, tb) = (r[0] * self.e0, r[1] * self.e0);
        // The rigid frame: e1 on the chord, e2 from the mean of the end triads' e2.
        let q = (ta.column(1) + tb.column(1)) * 0.5;
        let e3 = e1.cross(&q).normalize();
        let e2 = e3.cross(&e1);
        let rr = Matrix3::from_columns(&[e1, e2, e3]);
        let theta = |t: Matrix3<f64>| log_rotation(&(rr.transpose() * t));
        let (th_a, th_b) = (theta(ta), theta(tb));
        SVector::<f64, 7>::from_column_slice(&[
            extension, th_a[0], th_a[1], th_a[2], th_b[0], th_b[1], th_b[2],
        ])
    }

    /// B = d(deformation)/d(dx_a, dtheta_a, dx_b, dtheta_b), by central differences.
    fn b_matrix(&self, s: &[Vector3<f64>; 2], r: &[Matrix3<f64>; 2]) -> SMatrix<f64, 7, 12> {
        let mut b = SMatrix::<f64, 7, 12>::zeros();
        for k in 0..12 {
            let h = if k % 6 < 3 { 1e-6 * self.l0 } else { 1e-6 };
            let plus = self.deformation(&perturb(s, k, h), &spin(r, k, h));
            let minus = self.deformation(&perturb(s, k, -h), &spin(r, k, -h));
            b.set_column(k, &((plus - minus) / (2.0 * h)));
        }
        b
    }

    /// The internal force at the element's twelve freedoms, basic: B^T K_l d_l.
    fn internal_force(&self, s: &[Vector3<f64>; 2], r: &[Matrix3<f64>; 2]) -> SVector<f64, 12> {
        self.b_matrix(s, r).transpose() * (self.kl * self.deformation(s, r))
    }

    /// The tangent, B^T K_l B + d(B^T)/dq f_l: the material part exact in B, the geometric
    /// part by central differences with the local forces f_l held. Differencing the whole
    /// internal force instead would spread round-off of the large axial stiffness over the
    /// bending terms of a skewed element and stall Newton's iterations.
    fn tangent(&self, s: &[Vector3<f64>; 2], r: &[Matrix3<f64>; 2]) -> SMatrix<f64, 12, 12> {
        let b = self.b_matrix(s, r);
        let fl = self.kl * self.deformation(s, r);
        let mut k = b.transpose() * self.kl * b;
        for j in 0..12 {
            let h = if j % 6 < 3 { 1e-5 * self.l0 } else { 1e-5 };
            let plus = self.b_matrix(&perturb(s, j, h), &spin(r, j, h)).transpose() * fl;
            let minus = self
                .b_matrix(&perturb(s, j, -h), &spin(r, j, -h))
                .transpose()
                * fl;
            let col = k.column(j) + (plus - minus) / (2.0 * h);
            k.set_column(j, &col);
        }
        k
    }
}

/// The end displacements with freedom k (0..12: node a's translations and spins, then b's) moved.
fn perturb(s: &[Vector3<f64>; 2], k: usize, h: f64) -> [Vector3<f64>; 2] {
    let mut out = *s;
    if k % 6 < 3 {
        out[k / 6][k % 6] += h;
    }
    out
}

/// The end rotations with a spatial spin h about axis k % 6 - 3 at node k / 6.
fn spin(r: &[Matrix3<f64>; 2], k: usize, h: f64) -> [Matrix3<f64>; 2] {
    let mut out = *r;
    if k % 6 >= 3 {
        let mut w = Vector3::zeros();
        w[k % 6 - 3] = h;
        out[k / 6] = rotation(&w) * out[k / 6];
    }
    out
}

fn rotation(w: &Vector3<f64>) -> Matrix3<f64> {
    Rotation3::from_scaled_axis(*w).into_inner()
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// The model's spring supports (see [`SpringSupport`]) among its nodes at `x0`.
fn spring_supports(
    model: &BeamModel,
    asm: &super::statics::BeamAssembly,
    x0: &[Vector3<f64>],
) -> Result<Vec<SpringSupport>, String> {
    let size = model
        .members
        .iter()
        .flat_map(|m| &m.elements)
        .map(|e| e.length)
        .fold(0.0, f64::max);
    let mut out = Vec::new();
    for c in &model.constraints {
        if let Some(s) = SpringSupport::of(c, |id| asm.index(id), x0, size)? {
            out.push(s);
        }
    }
    Ok(out)
}

/// Adds each spring support's internal force and tangent at the displacements `x` and
/// rotations `r` into the assembled `f` and `k` (six freedoms per node).
fn add_springs(
    springs: &[SpringSupport],
    (x, r): (&[Vector3<f64>], &[Matrix3<f64>]),
    f: Option<&mut DVector<f64>>,
    k: &mut DMatrix<f64>,
) {
    let mut f = f;
    for s in springs {
        let nodes = s.nodes();
        if let Some(f) = f.as_deref_mut() {
            let fs = s.internal_force(x, r);
            for (p, &g) in nodes.iter().enumerate() {
                for c in 0..6 {
                    f[6 * g + c] += fs[6 * p + c];
                }
            }
        }
        let ks = s.tangent(x, r);
        for (p, &gp) in nodes.iter().enumerate() {
            for (q, &gq) in nodes.iter().enumerate() {
                let mut v = k.view_mut((6 * gp, 6 * gq), (6, 6));
                v += ks.view((6 * p, 6 * q), (6, 6));
            }
        }
    }
}

/// The undeformed node positions and the co-rotational elements of a model.
fn corotational(
    model: &BeamModel,
    asm: &super::statics::BeamAssembly,
) -> Result<(Vec<Vector3<f64>>, Vec<CoRotational>), String> {
    let n = asm.ids.len();
    let mut x0 = vec![Vector3::zeros(); n];
    for m in &model.members {
        for nd in &m.nodes {
            x0[asm.index(nd.id)?] = Vector3::from(nd.position);
        }
    }
    let mut elements = Vec::new();
    for m in &model.members {
        for e in &m.elements {
            let node = m.nodes.iter().find(|x| x.id == e.nodes[0]).ok_or(format!(
                "member {}: element node {} is not among its nodes",
                m.name, e.nodes[0]
            ))?;
            let (a, b) = (asm.index(e.nodes[0])?, asm.index(e.nodes[1])?);
            let frame = Matrix3::from_fn(|i, j| node.frame[i][j]);
            elements.push(
                CoRotational::new((a, b), (x0[a], x0[b]), frame, &Section::of(e))
                    .map_err(|err| format!("member {}: {err}", m.name))?,
            );
        }
    }
    Ok((x0, elements))
}

/// The tangent stiffness of the elements at a deformed state (six basic components per
/// node in the order of `d.ids`, increments as translations and spatial spins): what a
/// linearisation about that state (flutter about a trim) takes as its stiffness. Loads are
/// not in it. `asm` is the model's assembly (for its node numbering).
pub fn tangent_stiffness(
    model: &BeamModel,
    asm: &super::statics::BeamAssembly,
    d: &Deformed,
) -> Result<DMatrix<f64>, String> {
    refuse_rigid_links(model)?;
    if d.ids != asm.ids {
        return Err("the deformed state is not of this model".into());
    }
    let (x0, elements) = corotational(model, asm)?;
    let springs = spring_supports(model, asm, &x0)?;
    let n = asm.ids.len();
    let x: Vec<Vector3<f64>> = d.displacements.iter().map(|u| Vector3::from(*u)).collect();
    let r: Vec<Matrix3<f64>> = d
        .rotations
        .iter()
        .map(|m| Matrix3::from_fn(|a, b| m[a][b]))
        .collect();
    let mut kt = DMatrix::zeros(6 * n, 6 * n);
    for e in &elements {
        let k = e.tangent(&[x[e.a], x[e.b]], &[r[e.a], r[e.b]]);
        for (p, gp) in [(0, e.a), (1, e.b)] {
            for (q, gq) in [(0, e.a), (1, e.b)] {
                let mut v = kt.view_mut((6 * gp, 6 * gq), (6, 6));
                v += k.fixed_view::<6, 6>(6 * p, 6 * q);
            }
        }
    }
    add_springs(&springs, (&x, &r), None, &mut kt);
    // The differenced tangent is symmetric only to its differencing error.
    Ok((&kt + kt.transpose()) * 0.5)
}

/// The tangent about a deformed state is taken with the assembly's constraint basis, whose
/// rigid-link rows hold the undeformed lever: a linearisation about a state where a lever
/// has turned would be first-order wrong there, so it is refused (the static solution itself
/// turns the levers, see [`super::rigid_link`]).
fn refuse_rigid_links(model: &BeamModel) -> Result<(), String> {
    use fem2beam_converters::beam_model::Constraint;
    for c in &model.constraints {
        if let Constraint::Rigid { .. } = c {
            return Err(format!(
                "a linearisation about a deformed state does not take rigid links yet ({}): give the part its root on its host's axis, or tie it by a spring",
                super::constraints::describe(c)
            ));
        }
    }
    Ok(())
}

/// Solves for the deformed shape under `loads` at full magnitude.
pub fn solve(model: &BeamModel, loads: &[NodalLoad], opts: &Options) -> Result<Deformed, String> {
    let asm = assemble(model)?;
    let n = asm.ids.len();
    let (x0, elements) = corotational(model, &asm)?;
    let springs = spring_supports(model, &asm, &x0)?;
    let links = rigid_links(model, &asm, &x0)?;
    let mut placed = Vec::new();
    for l in loads {
        placed.push((asm.index(l.node)?, l));
    }
    let mut x = vec![Vector3::zeros(); n];
    let mut r = vec![Matrix3::identity(); n];
    if let Some(d) = &opts.start {
        if d.ids != asm.ids {
            return Err("the start state is not of this model".into());
        }
        for i in 0..n {
            x[i] = Vector3::from(d.displacements[i]);
            r[i] = Matrix3::from_fn(|a, b| d.rotations[i][a][b]);
        }
        place_on_links(&links, &mut x, &mut r);
    }
    let size = 6 * n;
    let external = |lambda: f64, r: &[Matrix3<f64>]| external_loads(&placed, lambda, r, size);
    let reference = (allowed_motions(&asm, &links, &r).transpose() * external(1.0, &r).0).norm();
    if reference == 0.0 {
        return Ok(deformed(&asm.ids, &x0, &x, &r, 0));
    }
    let mut iterations = 0;
    let steps = if opts.start.is_some() {
        1
    } else {
        opts.steps.max(1)
    };
    let (mut lambda, mut step) = (0.0, 1.0 / steps as f64);
    let min_step = step / 1024.0;
    while lambda < 1.0 - 1e-12 {
        let target = (lambda + step).min(1.0);
        let (xs, rs) = (x.clone(), r.clone());
        let mut converged = false;
        for _ in 0..opts.max_iterations {
            iterations += 1;
            let (mut fint, mut kt, internal) = internal_forces(&elements, &x, &r, size);
            add_springs(&springs, (&x, &r), Some(&mut fint), &mut kt);
            let (fext, kext) = external(target, &r);
            let z = allowed_motions(&asm, &links, &r);
            let rz = z.transpose() * (&fint - &fext);
            if !rz.iter().all(|v| v.is_finite()) {
                break;
            }
            // The residual has a floor it cannot go below: rotation matrices carry angles to
            // round-off (about 1e-16 rad), which the stiffest terms multiply, and the
            // differenced B (relative error about 1e-10) multiplies the elements' internal
            // forces, large when the deflection is. Below that floor the solution cannot
            // improve, so it counts as converged.
            let stiffest = (0..size).map(|d| kt[(d, d)].abs()).fold(0.0, f64::max);
            let floor = (100.0 * f64::EPSILON * stiffest).max(1e-10 * internal);
            if rz.norm() <= (opts.tolerance * reference).max(floor) {
                converged = true;
                break;
            }
            let kz = z.transpose() * (kt - kext) * &z;
            let Some(dp) = kz.lu().solve(&(-rz)) else {
                break;
            };
            let dq = &z * dp;
            for i in 0..n {
                for c in 0..3 {
                    x[i][c] += dq[6 * i + c];
                }
                let w = Vector3::new(dq[6 * i + 3], dq[6 * i + 4], dq[6 * i + 5]);
                r[i] = rotation(&w) * r[i];
            }
            place_on_links(&links, &mut x, &mut r);
        }
        if converged {
            lambda = target;
            step = (step * 1.5).min(2.0 / steps as f64);
        } else {
            (x, r) = (xs, rs);
            step *= 0.5;
            if step < min_step {
                return Err(format!(
                    "the nonlinear static solution did not converge beyond load factor {lambda:.4} (increments cut to {min_step:.2e}); the model may buckle or snap there"
                ));
            }
        }
    }
    Ok(deformed(&asm.ids, &x0, &x, &r, iterations))
}

/// The loads at load factor `lambda` on the nodes' rotations `r` (a follower turns with its
/// node), and their load stiffness: d(R F)/d(theta) = -skew(R F) for a follower.
fn external_loads(
    placed: &[(usize, &NodalLoad)],
    lambda: f64,
    r: &[Matrix3<f64>],
    size: usize,
) -> (DVector<f64>, DMatrix<f64>) {
    let mut f = DVector::zeros(size);
    let mut k = DMatrix::zeros(size, size);
    for &(i, l) in placed {
        let (mut force, mut moment) = (Vector3::from(l.force), Vector3::from(l.moment));
        if l.follower {
            force = r[i] * force;
            moment = r[i] * moment;
            let mut kf = k.view_mut((6 * i, 6 * i + 3), (3, 3));
            kf -= skew(&force) * lambda;
            let mut km = k.view_mut((6 * i + 3, 6 * i + 3), (3, 3));
            km -= skew(&moment) * lambda;
        }
        for c in 0..3 {
            f[6 * i + c] += lambda * force[c];
            f[6 * i + 3 + c] += lambda * moment[c];
        }
    }
    (f, k)
}

/// The elements' internal forces and tangent stiffness at positions `x` and rotations `r`,
/// gathered at the nodes, and the size of the element forces before they cancel there.
fn internal_forces(
    elements: &[CoRotational],
    x: &[Vector3<f64>],
    r: &[Matrix3<f64>],
    size: usize,
) -> (DVector<f64>, DMatrix<f64>, f64) {
    let mut fint = DVector::zeros(size);
    let mut kt = DMatrix::zeros(size, size);
    let mut internal = 0.0;
    for e in elements {
        let s = [x[e.a], x[e.b]];
        let rot = [r[e.a], r[e.b]];
        let f = e.internal_force(&s, &rot);
        internal += f.norm();
        let k = e.tangent(&s, &rot);
        for (p, gp) in [(0, e.a), (1, e.b)] {
            for c in 0..6 {
                fint[6 * gp + c] += f[6 * p + c];
            }
            for (q, gq) in [(0, e.a), (1, e.b)] {
                let mut v = kt.view_mut((6 * gp, 6 * gq), (6, 6));
                v += k.fixed_view::<6, 6>(6 * p, 6 * q);
            }
        }
    }
    (fint, kt, internal)
}

fn deformed(
    ids: &[u32],
    x0: &[Vector3<f64>],
    x: &[Vector3<f64>],
    r: &[Matrix3<f64>],
    iterations: usize,
) -> Deformed {
    // `x` holds displacements.
    Deformed {
        ids: ids.to_vec(),
        positions: x.iter().zip(x0).map(|(u, p)| (p + u).into()).collect(),
        displacements: x.iter().map(|u| (*u).into()).collect(),
        rotations: r
            .iter()
            .map(|m| std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)])))
            .collect(),
        iterations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undeformed_the_tangent_is_the_linear_stiffness() {
        let k = nalgebra::Matrix4::from_diagonal(&nalgebra::Vector4::new(2e8, 3e4, 5e4, 8e5));
        let (xa, xb) = (Vector3::zeros(), Vector3::new(0.3, 0.2, 0.1));
        let e1 = (xb - xa).normalize();
        let e2 = Vector3::z().cross(&e1).normalize();
        let e3 = e1.cross(&e2);
        let frame = Matrix3::from_rows(&[e1.transpose(), e2.transpose(), e3.transpose()]);
        let e = CoRotational::new((0, 1), (xa, xb), frame, &Section::new(k, None)).unwrap();
        let s = [Vector3::zeros(); 2];
        let r = [Matrix3::identity(); 2];
        assert!(e.deformation(&s, &r).norm() < 1e-14);
        let kt = e.tangent(&s, &r);
        let lin = super::super::element::beam_stiffness(&k, (xb - xa).norm(), &frame);
        let scale = lin.amax();
        for i in 0..12 {
            for j in 0..12 {
                assert!(
                    (kt[(i, j)] - lin[(i, j)]).abs() < 1e-6 * scale,
                    "({i}, {j}): {} against {}",
                    kt[(i, j)],
                    lin[(i, j)]
                );
            }
        }
    }
}
