//! Cross-sectional stiffness from unit tip loads (dissertation eqs. 2.1-2.3, extended with
//! extension as docs/method.md states it): an axial tip force and three tip moments about basic
//! X, Y, Z, spread over the tip section as an RBE3 spider; the reference nodes' motion by
//! RBE3-style interpolation; per element, strains by central differences and internal loads
//! by statics of the outboard part; K = P E^-1 over (extension, torsion, out-of-plane
//! bending, in-plane bending). Two transverse tip forces more, on the same factorisation,
//! give the transverse shear stiffness (Timoshenko).

use nalgebra::{Matrix4, Vector3, Vector6};

use super::interpolation::NodeFit;
use super::reading::{NodeGrid, NodeGrids};
use super::tip::Tip;
use super::ReferenceAxis;
use crate::bdf::Deck;
use crate::fem::solve::Assembled;
use crate::fem::statics::solve_loads;
use crate::fem::FemError;

/// The stiffness of one beam element between two reference nodes.
#[derive(Clone, Debug)]
pub struct ElementStiffness {
    /// Station of the element's midpoint along the axis.
    pub station: f64,
    pub length: f64,
    /// k11..k44, symmetrised.
    pub k: Matrix4<f64>,
    /// |K - K^T| / |K| of the matrix as solved: a quality figure of the section.
    pub asymmetry: f64,
    /// Transverse shear stiffness (GA along e2, GA along e3), each where its tip shear case
    /// measures a positive shear strain.
    pub shear: [Option<f64>; 2],
}

fn to_err(m: String) -> FemError {
    FemError::Model(format!("reduction: {m}"))
}

/// Each node's interpolation: the grids its motion is fitted to and the fit itself.
pub type NodeFits = (NodeGrids, Vec<NodeFit>);

/// The interpolation at every node of `axis` over the grids and weights it reads (see
/// [`super::reading`]); shared by the stiffness extraction and the validation of modes.
pub fn node_fits(
    deck: &Deck,
    axis: &ReferenceAxis,
    slices: &[NodeGrid],
) -> Result<NodeFits, FemError> {
    let x = &deck.frames.grid_basic;
    let fit_grids = slices.to_vec();
    let fits: Vec<NodeFit> = fit_grids
        .iter()
        .zip(&axis.nodes)
        .enumerate()
        .map(|(k, (gs, xr))| {
            NodeFit::new(
                *xr,
                gs.iter().map(|&(g, _)| x[g]).collect(),
                gs.iter().map(|&(_, w)| w).collect(),
                gs.split,
                axis.e(0),
            )
            .map_err(|m| to_err(format!("node {}: {m}", k + 1)))
        })
        .collect::<Result<_, _>>()?;
    Ok((fit_grids, fits))
}

/// Each node's (u, theta) in basic, fitted to its grids' translations in `u_g` (six
/// components per grid in their CD frames, as a solve returns them): the one reading of the
/// built-up motion at the reference nodes, for the stiffness and for the validation.
pub fn fitted_motion(
    a: &Assembled,
    fit_grids: &[NodeGrid],
    fits: &[NodeFit],
    u_g: &[f64],
) -> Vec<Vector6<f64>> {
    fit_grids
        .iter()
        .zip(fits)
        .map(|(gs, fit)| {
            let u: Vec<Vector3<f64>> = gs
                .iter()
                .map(|&(g, _)| {
                    a.frames.axes(g) * Vector3::new(u_g[6 * g], u_g[6 * g + 1], u_g[6 * g + 2])
                })
                .collect();
            fit.motion(&u)
        })
        .collect()
}

/// The tip cases of a member solved on the built-up model: what every node count's
/// stiffness extraction reads, so that reducing at several node counts factorises once.
pub struct TipCases {
    /// The tip: where the loads act (the axis end) and how they enter the structure.
    pub tip: Tip,
    /// An axial force and moments about basic X, Y, Z (eq. 2.1), then transverse forces
    /// along the member's e2 and e3, which measure the shear stiffness.
    pub cases: [Vector6<f64>; 6],
    /// The g-set displacements (CD components) of each case.
    pub displacements: Vec<Vec<f64>>,
}

/// Applies the six tip cases through `tip` (see [`super::tip`]) and solves them with one
/// factorisation. Depends on the member's axis only through its ends and frame, not its
/// node count.
pub fn solve_tip_cases(
    deck: &Deck,
    a: &Assembled,
    axis: &ReferenceAxis,
    tip: Tip,
    (force, moment): (Option<f64>, Option<f64>),
) -> Result<TipCases, FemError> {
    // Magnitudes: the solve is linear, so they only scale the answers; by default a unit
    // force and a moment of one force times the member's length, which keeps the strains of
    // the cases of one order.
    let f0 = force.unwrap_or(1.0);
    let m0 = moment.unwrap_or(f0 * axis.length());
    let (e1, e2, e3) = (axis.e(0), axis.e(1), axis.e(2));
    let force = |e: Vector3<f64>| Vector6::new(f0 * e.x, f0 * e.y, f0 * e.z, 0.0, 0.0, 0.0);
    let cases: [Vector6<f64>; 6] = [
        force(e1),
        Vector6::new(0.0, 0.0, 0.0, m0, 0.0, 0.0),
        Vector6::new(0.0, 0.0, 0.0, 0.0, m0, 0.0),
        Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, m0),
        force(e2),
        force(e3),
    ];
    let loads = cases.iter().map(|p| tip.load_vector(deck, a, p)).collect();
    let displacements = solve_loads(deck, a, loads)?
        .into_iter()
        .map(|s| s.u)
        .collect();
    Ok(TipCases {
        tip,
        cases,
        displacements,
    })
}

/// Every element's 4x4 stiffness from the solved tip cases, the nodes' motion read through
/// their fits (see [`node_fits`]).
pub fn section_stiffness(
    a: &Assembled,
    axis: &ReferenceAxis,
    (fit_grids, fits): &NodeFits,
    tips: &TipCases,
) -> Result<Vec<ElementStiffness>, FemError> {
    let (xt, cases) = (tips.tip.point, tips.cases);
    // Node motions per case, from the grids' basic translations.
    let motion: Vec<Vec<Vector6<f64>>> = tips
        .displacements
        .iter()
        .map(|u_g| fitted_motion(a, fit_grids, fits, u_g))
        .collect();
    let (e1, e2, e3) = (axis.e(0), axis.e(1), axis.e(2));
    let mut out = Vec::new();
    for k in 0..axis.nodes.len() - 1 {
        let (xa, xb) = (axis.nodes[k], axis.nodes[k + 1]);
        let l = (xb - xa).norm();
        let xm = (xa + xb) * 0.5;
        let mut strain = Matrix4::zeros();
        let mut load = Matrix4::zeros();
        for (c, p) in cases.iter().enumerate().take(4) {
            let (ma, mb) = (motion[c][k], motion[c][k + 1]);
            let du: Vector3<f64> = (mb - ma).fixed_rows::<3>(0).into_owned();
            let dth: Vector3<f64> = (mb - ma).fixed_rows::<3>(3).into_owned();
            strain[(0, c)] = du.dot(&e1) / l;
            strain[(1, c)] = dth.dot(&e1) / l;
            strain[(2, c)] = dth.dot(&e2) / l;
            strain[(3, c)] = dth.dot(&e3) / l;
            // Statics of the part outboard of the midpoint.
            let f: Vector3<f64> = p.fixed_rows::<3>(0).into_owned();
            let m: Vector3<f64> = p.fixed_rows::<3>(3).into_owned() + (xt - xm).cross(&f);
            load[(0, c)] = f.dot(&e1);
            load[(1, c)] = m.dot(&e1);
            load[(2, c)] = m.dot(&e2);
            load[(3, c)] = m.dot(&e3);
        }
        let inv = strain.try_inverse().ok_or_else(|| {
            to_err(format!(
                "element {}: the four stiffness cases give dependent strains (nodes {} and {} see the same structure)",
                k + 1,
                k + 1,
                k + 2
            ))
        })?;
        let kk = load * inv;
        let asymmetry = (kk - kk.transpose()).norm() / kk.norm();
        let k4 = (kk + kk.transpose()) * 0.5;
        let shear = shear_stiffness(
            &k4,
            (xa, xb),
            (motion[4][k], motion[4][k + 1]),
            (motion[5][k], motion[5][k + 1]),
            (&cases[4], &cases[5]),
            xt,
            (e1, e2, e3),
        );
        out.push(ElementStiffness {
            station: axis.station(&xm),
            length: l,
            k: k4,
            asymmetry,
            shear,
        });
    }
    Ok(out)
}

/// Shear stiffness of one element from the two transverse tip-force cases. The shear strain
/// is the chord slope less the mean section rotation, less what pure bending under the
/// linearly varying moment gives to the same difference: for a quadratic rotation phi,
/// mean(phi) = (phi_a + phi_b)/2 - (l/12)(k_b - k_a), so
/// g2 = v_chord' - mean(phi3) + (l/12)(k3b - k3a), g3 = w_chord' + mean(phi2) - (l/12)(k2b - k2a),
/// with the curvatures at the ends from the section's own K and the statics there.
/// GA = V / g in each direction; none in a direction whose g is not positive and finite.
#[allow(clippy::type_complexity)]
fn shear_stiffness(
    k4: &Matrix4<f64>,
    (xa, xb): (Vector3<f64>, Vector3<f64>),
    m2: (Vector6<f64>, Vector6<f64>),
    m3: (Vector6<f64>, Vector6<f64>),
    (p2, p3): (&Vector6<f64>, &Vector6<f64>),
    xt: Vector3<f64>,
    (e1, e2, e3): (Vector3<f64>, Vector3<f64>, Vector3<f64>),
) -> [Option<f64>; 2] {
    let Some(compliance) = k4.try_inverse() else {
        return [None, None];
    };
    let l = (xb - xa).norm();
    let curvature = |p: &Vector6<f64>, at: Vector3<f64>| {
        let f: Vector3<f64> = p.fixed_rows::<3>(0).into_owned();
        let m: Vector3<f64> = p.fixed_rows::<3>(3).into_owned() + (xt - at).cross(&f);
        compliance * nalgebra::Vector4::new(f.dot(&e1), m.dot(&e1), m.dot(&e2), m.dot(&e3))
    };
    let strain = |(ma, mb): (Vector6<f64>, Vector6<f64>), p: &Vector6<f64>| {
        let du: Vector3<f64> = (mb - ma).fixed_rows::<3>(0).into_owned();
        let th: Vector3<f64> = ((ma + mb) * 0.5).fixed_rows::<3>(3).into_owned();
        let (ka, kb) = (curvature(p, xa), curvature(p, xb));
        let g2 = du.dot(&e2) / l - th.dot(&e3) + l / 12.0 * (kb[3] - ka[3]);
        let g3 = du.dot(&e3) / l + th.dot(&e2) - l / 12.0 * (kb[2] - ka[2]);
        (g2, g3)
    };
    let v2 = p2.fixed_rows::<3>(0).dot(&e2);
    let v3 = p3.fixed_rows::<3>(0).dot(&e3);
    let (g2, _) = strain(m2, p2);
    let (_, g3) = strain(m3, p3);
    [v2 / g2, v3 / g3].map(|ga| (ga.is_finite() && ga > 0.0).then_some(ga))
}
