//! The beam model's inertia as the solver takes it: masses lumped at the nodes, and an
//! element's own span slices (format 0.6), each a rigid slice at a station along the element
//! moved with the element's interpolated motion, M_e = sum_k N_k^T M_k N_k (a consistent
//! mass; docs/method.md, "Distributed inertia"). N is the element's own deflected shape under
//! end loads, from its section compliance: Hermite bending for a shear-rigid section, the
//! Timoshenko shape with shear, the coupled shape of a coupled section. Taking a Timoshenko
//! element's end rotations for slopes instead (Hermite for every element) moves its masses
//! with rotations its stiffness hardly resists, and gives spurious low modes. N reproduces
//! every rigid motion of the element, so the slices' total mass, centre of gravity and
//! inertia are exact.

use nalgebra::{DMatrix, Matrix3, Matrix6, SMatrix, Vector3};

use super::element::{element_flexibility, flexibility_to, relative_motion, Section};
use super::statics::BeamAssembly;
use crate::fem::mass::offset_mass;
use fem2beam_converters::beam_model::{BeamModel, Element, ElementSlice, Member, Node};

/// The section motion (u1, u2, u3, phi1, phi2, phi3, local axes) at distance `at` from the
/// first node of an element of length `l` and section compliance `s`, from its end motions
/// (both ends, local axes): end a's rigid motion carried to `at`, plus the deformation there
/// under the end loads that give end b's motion (docs/method.md, "Distributed inertia").
/// It is the element's own deflected shape: cubic Hermite bending with linear extension and
/// twist for a shear-rigid uncoupled section, the Timoshenko element's shape with shear, and
/// the coupled shape of a coupled section. None when the element's flexibility is singular.
pub fn section_motion(at: f64, l: f64, s: &Matrix6<f64>) -> Option<SMatrix<f64, 6, 12>> {
    let f = element_flexibility(s, l).try_inverse()?;
    let mut n = flexibility_to(s, l, at) * f * relative_motion(l);
    for i in 0..6 {
        n[(i, i)] += 1.0;
    }
    n[(1, 5)] += at; // v = v_a + phi3 x
    n[(2, 4)] -= at; // w = w_a - phi2 x
    Some(n)
}

/// The 6x6 rigid-body mass of one slice about the axis point at its station, local axes.
fn slice_block(i: &ElementSlice) -> nalgebra::Matrix6<f64> {
    offset_mass(
        i.mass,
        &Vector3::from(i.cg_offset),
        &Matrix3::from_fn(|r, c| i.inertia[r][c]),
    )
}

/// An element's consistent mass over both ends' (u, phi), basic components, masses times
/// `wtmass`; `to_local` maps basic components to the element's local axes (its first node's
/// frame, turned with that node in a deformed state).
pub fn element_mass(
    e: &Element,
    to_local: &Matrix3<f64>,
    wtmass: f64,
) -> Result<SMatrix<f64, 12, 12>, String> {
    let singular = || {
        format!(
            "element {}-{}: its section's flexibility is singular, so its inertia cannot move with it",
            e.nodes[0], e.nodes[1]
        )
    };
    let s = Section::of(e).compliance().ok_or_else(singular)?;
    let mut local = SMatrix::<f64, 12, 12>::zeros();
    for i in &e.inertia {
        let n = section_motion(i.at, e.length, &s).ok_or_else(singular)?;
        local += n.transpose() * slice_block(i) * n * wtmass;
    }
    let mut g = SMatrix::<f64, 12, 12>::zeros();
    for b in 0..4 {
        g.fixed_view_mut::<3, 3>(3 * b, 3 * b).copy_from(to_local);
    }
    Ok(g.transpose() * local * g)
}

/// A mass as the solver's static loads and the mass summaries take it: at a node (its index
/// as the caller numbers them, `index`), `mass` at `offset` from it (basic), its inertia about its CG (basic).
#[derive(Clone, Debug)]
pub struct PointMass {
    pub node: usize,
    pub mass: f64,
    pub offset: Vector3<f64>,
    pub inertia: Matrix3<f64>,
}

/// Every mass of the model as point masses at nodes, unscaled: the lumped ones as they
/// stand, and each element slice split between the element's two nodes in proportion to
/// where it stands (1 - at/l and at/l), both parts at the slice's own centre of gravity.
/// The total mass, centre of gravity and inertia are the model's exactly, and so are the
/// weight's resultant and its moment (a static load, which needs no interpolation).
/// `rotations` (per node, assembly order) turn each with its node in a deformed state.
pub fn point_masses(
    model: &BeamModel,
    index: &dyn Fn(u32) -> Result<usize, String>,
    rotations: Option<&[Matrix3<f64>]>,
) -> Result<Vec<PointMass>, String> {
    let turn = |k: usize| rotations.map_or(Matrix3::identity(), |r| r[k]);
    let mut out = lumped(model, index, rotations)?;
    for mem in &model.members {
        for e in mem.elements.iter().filter(|e| !e.inertia.is_empty()) {
            let (a, b) = (node_of(mem, e.nodes[0])?, node_of(mem, e.nodes[1])?);
            let (ka, kb) = (index(a.id)?, index(b.id)?);
            let to_basic = turn(ka) * Matrix3::from_fn(|r, c| a.frame[r][c]).transpose();
            let e1 = to_basic.column(0).into_owned();
            // Node b's place relative to node a, as the element runs (turned with node a).
            let ab = e1 * e.length;
            for s in &e.inertia {
                let cg = e1 * s.at + to_basic * Vector3::from(s.cg_offset);
                let j = to_basic * Matrix3::from_fn(|r, c| s.inertia[r][c]) * to_basic.transpose();
                let share = (s.at / e.length).clamp(0.0, 1.0);
                for (k, w, from) in [(ka, 1.0 - share, Vector3::zeros()), (kb, share, ab)] {
                    if w > 0.0 {
                        out.push(PointMass {
                            node: k,
                            mass: s.mass * w,
                            offset: cg - from,
                            inertia: j * w,
                        });
                    }
                }
            }
        }
    }
    Ok(out)
}

/// The node `id` of member `mem`, which an inertia names.
fn node_of(mem: &Member, id: u32) -> Result<&Node, String> {
    mem.nodes.iter().find(|x| x.id == id).ok_or(format!(
        "member {}: an inertia names node {id}, which is not among its nodes",
        mem.name
    ))
}

/// The inertia lumped at the nodes, as point masses in basic (turned with their nodes).
fn lumped(
    model: &BeamModel,
    index: &dyn Fn(u32) -> Result<usize, String>,
    rotations: Option<&[Matrix3<f64>]>,
) -> Result<Vec<PointMass>, String> {
    let mut out = Vec::new();
    for mem in &model.members {
        for i in &mem.inertia {
            let k = index(i.node)?;
            let n = node_of(mem, i.node)?;
            let frame = Matrix3::from_fn(|r, c| n.frame[r][c]);
            let to_basic = rotations.map_or(Matrix3::identity(), |r| r[k]) * frame.transpose();
            out.push(PointMass {
                node: k,
                mass: i.mass,
                offset: to_basic * Vector3::from(i.cg_offset),
                inertia: to_basic * Matrix3::from_fn(|r, c| i.inertia[r][c]) * to_basic.transpose(),
            });
        }
    }
    Ok(out)
}

/// The mass matrix over the assembly's degrees of freedom, masses times `wtmass`: each
/// lumped inertia at its node (mass at its CG offset, inertia about the CG) and each
/// element's consistent mass; `rotations` (per node, assembly order) turn them with the
/// nodes in a deformed state.
pub fn mass_matrix(
    model: &BeamModel,
    asm: &BeamAssembly,
    wtmass: f64,
    rotations: Option<&[Matrix3<f64>]>,
) -> Result<DMatrix<f64>, String> {
    let size = asm.k.nrows();
    let mut m = DMatrix::zeros(size, size);
    for p in lumped(model, &|id| asm.index(id), rotations)? {
        let mut v = m.view_mut((6 * p.node, 6 * p.node), (6, 6));
        v += offset_mass(p.mass * wtmass, &p.offset, &(p.inertia * wtmass));
    }
    let turn = |k: usize| rotations.map_or(Matrix3::identity(), |r| r[k]);
    for mem in &model.members {
        for e in mem.elements.iter().filter(|e| !e.inertia.is_empty()) {
            let a = node_of(mem, e.nodes[0])?;
            let (ka, kb) = (asm.index(a.id)?, asm.index(e.nodes[1])?);
            let to_local = Matrix3::from_fn(|r, c| a.frame[r][c]) * turn(ka).transpose();
            let me = element_mass(e, &to_local, wtmass)
                .map_err(|w| format!("member {}: {w}", mem.name))?;
            for (p, gp) in [(0, ka), (1, kb)] {
                for (q, gq) in [(0, ka), (1, kb)] {
                    let mut v = m.view_mut((6 * gp, 6 * gq), (6, 6));
                    v += me.fixed_view::<6, 6>(6 * p, 6 * q);
                }
            }
        }
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slice(at: f64, mass: f64, cg: [f64; 3], j: [f64; 3]) -> ElementSlice {
        ElementSlice {
            at,
            mass,
            cg_offset: cg,
            inertia: [[j[0], 0.0, 0.0], [0.0, j[1], 0.0], [0.0, 0.0, j[2]]],
        }
    }

    /// A coupled section with shear and its shear centre off the axis.
    fn coupled_section() -> Matrix6<f64> {
        let mut k = nalgebra::Matrix4::from_diagonal(&nalgebra::Vector4::new(5e6, 2e3, 3e3, 8e4));
        k[(1, 2)] = 400.0;
        k[(2, 1)] = 400.0;
        Section {
            k,
            shear: Some([2e5, 9e4]),
            shear_centre: [0.05, -0.02],
            whole: None,
            flexibility: None,
        }
        .compliance()
        .unwrap()
    }

    /// A shear-rigid, uncoupled element (EA, GJ, EI2, EI3) = (1e6, 2, 3, 5).
    fn element(l: f64, inertia: Vec<ElementSlice>) -> Element {
        Element {
            nodes: [1, 2],
            length: l,
            stiffness: [
                [1e6, 0.0, 0.0, 0.0],
                [0.0, 2.0, 0.0, 0.0],
                [0.0, 0.0, 3.0, 0.0],
                [0.0, 0.0, 0.0, 5.0],
            ],
            asymmetry: 0.0,
            shear: None,
            shear_centre: None,
            stiffness_6x6: None,
            flexibility_6x6: None,
            inertia,
        }
    }

    /// The end motions of a rigid motion (translation t, small rotation r about node a),
    /// basic = local here.
    fn rigid(t: Vector3<f64>, r: Vector3<f64>, l: f64) -> SMatrix<f64, 12, 1> {
        let ub = t + r.cross(&Vector3::new(l, 0.0, 0.0));
        SMatrix::<f64, 12, 1>::from_iterator(
            t.iter()
                .chain(r.iter())
                .chain(ub.iter())
                .chain(r.iter())
                .copied(),
        )
    }

    /// The interpolation moves every station rigidly under a rigid motion of the element:
    /// u(x) = t + r x (x e1), phi(x) = r.
    #[test]
    fn the_interpolation_reproduces_rigid_motions() {
        let l = 2.5;
        let (t, r) = (Vector3::new(0.3, -0.7, 1.1), Vector3::new(0.2, -0.5, 0.9));
        let q = rigid(t, r, l);
        let s = coupled_section();
        for at in [0.0, 0.4, 1.25, 2.5] {
            let got = section_motion(at, l, &s).unwrap() * q;
            let u = t + r.cross(&Vector3::new(at, 0.0, 0.0));
            for c in 0..3 {
                assert!((got[c] - u[c]).abs() < 1e-12, "{at} {c}: {got}");
                assert!((got[3 + c] - r[c]).abs() < 1e-12, "{at} {c}: {got}");
            }
        }
    }

    /// The interpolation is the element's own deflected shape: a Timoshenko cantilever
    /// (end a held) under a tip force P along e3 bends as
    /// w(x) = P x^2 (3L - x) / (6 EI2) + P x / GA3, its sections turning by
    /// phi2 = -P x (2L - x) / (2 EI2) (shear does not turn them).
    #[test]
    fn the_interpolation_is_the_timoshenko_cantilevers_shape() {
        let (ei2, ga3, l, p) = (3e3, 4e3, 2.0, 1.5);
        let k = nalgebra::Matrix4::from_diagonal(&nalgebra::Vector4::new(1e6, 2e3, ei2, 5e3));
        let s = Section::new(k, Some([7e3, ga3])).compliance().unwrap();
        let w = |x: f64| p * x * x * (3.0 * l - x) / (6.0 * ei2) + p * x / ga3;
        let phi2 = |x: f64| -p * x * (2.0 * l - x) / (2.0 * ei2);
        let mut q = SMatrix::<f64, 12, 1>::zeros();
        q[8] = w(l);
        q[10] = phi2(l);
        for x in [0.3, 1.0, 1.7] {
            let m = section_motion(x, l, &s).unwrap() * q;
            assert!(
                (m[2] - w(x)).abs() < 1e-12 * w(l),
                "w({x}): {} {}",
                m[2],
                w(x)
            );
            assert!(
                (m[4] - phi2(x)).abs() < 1e-12 * phi2(l).abs(),
                "phi2({x}): {}",
                m[4]
            );
            assert!(m[1].abs() < 1e-15 && m[0].abs() < 1e-15, "{m}");
        }
    }

    /// The kinetic energy of a rigid motion is that of the slices as rigid bodies:
    /// 2T = sum m |v + w x (x e1 + c)|^2 + w J w, whatever the slices' stations.
    #[test]
    fn the_mass_of_rigid_motions_is_the_slices_own() {
        let l = 3.0;
        let slices = vec![
            slice(0.2, 2.0, [0.1, 0.4, -0.2], [0.5, 0.2, 0.3]),
            slice(1.7, 1.0, [0.0, -0.3, 0.1], [0.1, 0.4, 0.2]),
            slice(2.9, 0.5, [0.3, 0.2, 0.5], [0.2, 0.1, 0.1]),
        ];
        let e = element(l, slices.clone());
        let me = element_mass(&e, &Matrix3::identity(), 1.0).unwrap();
        let (v, w) = (Vector3::new(0.4, 0.1, -0.6), Vector3::new(-0.3, 0.8, 0.2));
        let q = rigid(v, w, l);
        let got = (q.transpose() * me * q)[(0, 0)];
        let want: f64 = slices
            .iter()
            .map(|s| {
                let x = Vector3::new(s.at, 0.0, 0.0) + Vector3::from(s.cg_offset);
                let vel = v + w.cross(&x);
                let j = Matrix3::from_fn(|r, c| s.inertia[r][c]);
                s.mass * vel.norm_squared() + (w.transpose() * j * w)[(0, 0)]
            })
            .sum();
        assert!((got - want).abs() < 1e-12 * want, "{got} {want}");
    }

    /// A uniform line mass sampled by many slices gives the textbook consistent mass of an
    /// Euler-Bernoulli element in bending (Przemieniecki): m l / 420 [156, 22 l; 22 l, 4 l^2]
    /// at end a.
    #[test]
    fn a_uniform_line_mass_gives_the_consistent_bending_mass() {
        let (l, mu, n) = (2.0, 3.0, 4000);
        let slices = (0..n)
            .map(|k| {
                slice(
                    (k as f64 + 0.5) * l / n as f64,
                    mu * l / n as f64,
                    [0.0; 3],
                    [0.0; 3],
                )
            })
            .collect();
        let me = element_mass(&element(l, slices), &Matrix3::identity(), 1.0).unwrap();
        let c = mu * l / 420.0;
        // w at a (dof 2) and phi2 at a (dof 4, = -w'), w at b (dof 8).
        for (i, j, want) in [
            (2, 2, 156.0 * c),
            (2, 4, -22.0 * l * c),
            (4, 4, 4.0 * l * l * c),
            (2, 8, 54.0 * c),
            (0, 0, mu * l / 3.0),
            (0, 6, mu * l / 6.0),
        ] {
            assert!(
                (me[(i, j)] - want).abs() < 1e-5 * want.abs(),
                "{i},{j}: {} {want}",
                me[(i, j)]
            );
        }
    }
}
