//! Cross-sectional stiffness from unit tip loads (dissertation eqs. 2.1-2.3, extended with
//! extension as docs/method.md states it): an axial tip force and three tip moments about basic
//! X, Y, Z, spread over the tip section as an RBE3 spider; the reference nodes' motion by
//! RBE3-style interpolation; per element, strains by central differences and internal loads
//! by statics of the outboard part; K = P E^-1 over (extension, torsion, out-of-plane
//! bending, in-plane bending). Two transverse tip forces more, on the same factorisation,
//! give the transverse shear stiffness (Timoshenko) and, from the twist they make, where the
//! shear centre lies off the axis.

use nalgebra::{Matrix2, Matrix4, SMatrix, Vector2, Vector3, Vector4, Vector6};

use super::interpolation::NodeFit;
use super::node_grid::{NodeGrid, NodeGrids};
use super::tip::Tip;
use super::whole_section::WholeSection;
use super::ReferenceAxis;
use crate::bdf::Deck;
use crate::beam::element::Section;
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
    /// Where the shear centre lies off the axis (along e2, e3), as the twist of the transverse
    /// tip force reads it, where the shear of a pure torque reads the same (see
    /// [`readings_agree`]); none where they do not, or either cannot be read.
    pub shear_centre: [Option<f64>; 2],
    /// The two readings of each offset, (from the twist, from the shear), where both exist.
    pub shear_centre_readings: [Option<(f64, f64)>; 2],
    /// The RMS radius of the grids its two nodes read: the size its readings are judged by.
    pub section_size: f64,
    /// The whole 6x6 section the six cases measure together (see [`super::whole_section`]).
    pub whole: Option<WholeSection>,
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
                axis,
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
        .map(|(gs, fit)| fit.motion(&translations(a, gs, u_g)))
        .collect()
}

/// The translations in basic of a node's grids in `u_g` (six CD components per grid).
pub(super) fn translations(a: &Assembled, gs: &NodeGrid, u_g: &[f64]) -> Vec<Vector3<f64>> {
    gs.iter()
        .map(|&(g, _)| a.frames.axes(g) * Vector3::new(u_g[6 * g], u_g[6 * g + 1], u_g[6 * g + 2]))
        .collect()
}

/// How much of the grids' motion in `u_g` their sections' rigid motions do not carry, over
/// every node's grids (see [`NodeFit::residual`]): (what they do not carry, the whole), as
/// sums of squares, so that members add up. Their ratio is 0 when each section moves as a
/// rigid body, near 1 when the grids move on their own.
pub fn distortion(
    a: &Assembled,
    fit_grids: &[NodeGrid],
    fits: &[NodeFit],
    u_g: &[f64],
) -> (f64, f64) {
    fit_grids
        .iter()
        .zip(fits)
        .map(|(gs, fit)| fit.residual(&translations(a, gs, u_g)))
        .fold((0.0, 0.0), |(r, t), (dr, dt)| (r + dr, t + dt))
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
    /// What the static solve noted of each case (digits lost to round-off, or a check
    /// passed over under PARAM BAILOUT -1), to be reported with the reduction.
    pub notes: Vec<String>,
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
    let solved = solve_loads(deck, a, loads)?;
    let notes = solved.iter().filter_map(|s| s.warning.clone()).collect();
    Ok(TipCases {
        tip,
        cases,
        displacements: solved.into_iter().map(|s| s.u).collect(),
        notes,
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
        let ends: [(Vector6<f64>, Vector6<f64>); 6] =
            std::array::from_fn(|c| (motion[c][k], motion[c][k + 1]));
        let (strain, load) = strains_and_loads(axis, &ends, &cases, (l, xm, xt));
        let inv = strain
            .fixed_columns::<4>(0)
            .into_owned()
            .try_inverse()
            .ok_or_else(|| {
                to_err(format!(
                    "element {}: the four stiffness cases give dependent strains (nodes {} and {} see the same structure)",
                    k + 1,
                    k + 1,
                    k + 2
                ))
            })?;
        let kk: Matrix4<f64> = load.fixed_columns::<4>(0) * inv;
        let asymmetry = (kk - kk.transpose()).norm() / kk.norm();
        let k4 = (kk + kk.transpose()) * 0.5;
        let shear_forces = |c: usize| {
            let f: Vector3<f64> = cases[c].fixed_rows::<3>(0).into_owned();
            Vector2::new(f.dot(&e2), f.dot(&e3))
        };
        let centre = shear_centre(
            &k4,
            [4, 5].map(|c| (strain.column(c).into_owned(), load[(1, c)], shear_forces(c))),
        );
        let section = Section {
            k: k4,
            shear: None,
            shear_centre: centre.unwrap_or([0.0; 2]),
            whole: None,
            flexibility: None,
        };
        // A pure unit torque: the combination of the four shear-free cases whose section
        // loads at the midpoint are (0, 1, 0, 0); constant along the element.
        let torque = load
            .fixed_columns::<4>(0)
            .into_owned()
            .try_inverse()
            .map(|inv| inv * Vector4::new(0.0, 1.0, 0.0, 0.0));
        let (shear, by_shear) = torque.map_or(([None, None], None), |c| {
            let combine = |v: &dyn Fn(usize) -> Vector6<f64>| {
                (0..4).fold(Vector6::zeros(), |acc, i| acc + v(i) * c[i])
            };
            let pure_torque = (
                combine(&|i| motion[i][k]),
                combine(&|i| motion[i][k + 1]),
                combine(&|i| cases[i]),
            );
            shear_stiffness(
                &section,
                (xa, xb),
                [
                    (motion[4][k], motion[4][k + 1], cases[4]),
                    (motion[5][k], motion[5][k + 1], cases[5]),
                    pure_torque,
                ],
                xt,
                (e1, e2, e3),
            )
        });
        // The two readings of each offset are the two off-diagonal terms of a compliance that
        // is symmetric for an elastic body (Maxwell): a shear centre read from the twist is a
        // beam's only where a torque shears the axis line by as much (docs/method.md, "Shear
        // centre"). The mean of two that disagree coupled the plate-spar sample's close
        // second and third modes into one.
        let shear_centre_readings = [0, 1].map(|d| Some((centre?[d], by_shear?[d])));
        let section_size = 0.5 * (fits[k].radius() + fits[k + 1].radius());
        let shear_centre = shear_centre_readings.map(|r| {
            let (by_twist, by_shear) = r?;
            readings_agree(by_twist, by_shear, section_size).then_some(by_twist)
        });
        let whole = WholeSection::measured(
            &std::array::from_fn(|c| (motion[c][k], motion[c][k + 1], cases[c])),
            (xa, xb),
            xt,
            &axis.frame,
        );
        out.push(ElementStiffness {
            whole,
            station: axis.station(&xm),
            length: l,
            k: k4,
            asymmetry,
            shear,
            shear_centre,
            shear_centre_readings,
            section_size,
        });
    }
    Ok(out)
}

/// One element's strains and section loads in the six cases (columns): rows (extension,
/// twist rate, k2, k3) from its end motions `ends` over its length `l`, and (N, T, M2, M3)
/// at its midpoint `xm` from the statics of the part outboard of it, the case loads `cases`
/// acting at the tip `xt` (eq. 2.1).
fn strains_and_loads(
    axis: &ReferenceAxis,
    ends: &[(Vector6<f64>, Vector6<f64>); 6],
    cases: &[Vector6<f64>; 6],
    (l, xm, xt): (f64, Vector3<f64>, Vector3<f64>),
) -> (SMatrix<f64, 4, 6>, SMatrix<f64, 4, 6>) {
    let (e1, e2, e3) = (axis.e(0), axis.e(1), axis.e(2));
    let mut strain = SMatrix::<f64, 4, 6>::zeros();
    let mut load = SMatrix::<f64, 4, 6>::zeros();
    for (c, p) in cases.iter().enumerate() {
        let (ma, mb) = ends[c];
        let du: Vector3<f64> = (mb - ma).fixed_rows::<3>(0).into_owned();
        let dth: Vector3<f64> = (mb - ma).fixed_rows::<3>(3).into_owned();
        strain[(0, c)] = du.dot(&e1) / l;
        strain[(1, c)] = dth.dot(&e1) / l;
        strain[(2, c)] = dth.dot(&e2) / l;
        strain[(3, c)] = dth.dot(&e3) / l;
        let f: Vector3<f64> = p.fixed_rows::<3>(0).into_owned();
        let m: Vector3<f64> = p.fixed_rows::<3>(3).into_owned() + (xt - xm).cross(&f);
        load[(0, c)] = f.dot(&e1);
        load[(1, c)] = m.dot(&e1);
        load[(2, c)] = m.dot(&e2);
        load[(3, c)] = m.dot(&e3);
    }
    (strain, load)
}

/// Shear stiffness of one element from the two transverse tip-force cases. The shear strain
/// is the chord slope less the mean section rotation, less what pure bending under the
/// linearly varying moment gives to the same difference: for a quadratic rotation phi,
/// mean(phi) = (phi_a + phi_b)/2 - (l/12)(k_b - k_a), so
/// g2 = v_chord' - mean(phi3) + (l/12)(k3b - k3a), g3 = w_chord' + mean(phi2) - (l/12)(k2b - k2a),
/// with the curvatures at the ends from the section's own K and the statics there, torque
/// taken about the shear centre.
///
/// Where the shear centre lies off the axis, a transverse force through the axis also twists
/// the section, and the axis line moves sideways with the twist: that is the shear centre's
/// coupling, not shear. The shear compliance is the one with the twist held, the transverse
/// case less as much of a pure torque (the third of `cases`) as undoes its twist rate:
/// 1/GA = (g_V - g_T k1_V / k1_T) / V (docs/method.md, "Shear centre"). It does not depend
/// on where the axis is put, as the shear compliance alone would.
/// GA = V / g in each direction; none in a direction whose g is not positive and finite.
/// `cases`: (motion at a, motion at b, tip load) of the force along e2, along e3, and the
/// unit torque. Also returns the shear centre as the torque's shear reads it: a torque twists
/// the section about the shear centre, so the axis line shears by -y_s k1 along e3 and
/// z_s k1 along e2.
fn shear_stiffness(
    section: &Section,
    (xa, xb): (Vector3<f64>, Vector3<f64>),
    cases: [(Vector6<f64>, Vector6<f64>, Vector6<f64>); 3],
    xt: Vector3<f64>,
    (e1, e2, e3): (Vector3<f64>, Vector3<f64>, Vector3<f64>),
) -> ([Option<f64>; 2], Option<[f64; 2]>) {
    let Some(compliance) = section.k.try_inverse() else {
        return ([None, None], None);
    };
    let to_sc = section.torque_about_shear_centre();
    let l = (xb - xa).norm();
    let curvature = |p: &Vector6<f64>, at: Vector3<f64>| {
        let f: Vector3<f64> = p.fixed_rows::<3>(0).into_owned();
        let m: Vector3<f64> = p.fixed_rows::<3>(3).into_owned() + (xt - at).cross(&f);
        let forces = Vector6::new(
            f.dot(&e1),
            m.dot(&e1),
            m.dot(&e2),
            m.dot(&e3),
            f.dot(&e2),
            f.dot(&e3),
        );
        compliance * (to_sc * forces)
    };
    // (g2, g3, twist rate) of one case.
    let strain = |(ma, mb, p): (Vector6<f64>, Vector6<f64>, Vector6<f64>)| {
        let du: Vector3<f64> = (mb - ma).fixed_rows::<3>(0).into_owned();
        let th: Vector3<f64> = ((ma + mb) * 0.5).fixed_rows::<3>(3).into_owned();
        let twist = (mb - ma).fixed_rows::<3>(3).dot(&e1) / l;
        let (ka, kb) = (curvature(&p, xa), curvature(&p, xb));
        let g2 = du.dot(&e2) / l - th.dot(&e3) + l / 12.0 * (kb[3] - ka[3]);
        let g3 = du.dot(&e3) / l + th.dot(&e2) - l / 12.0 * (kb[2] - ka[2]);
        (g2, g3, twist)
    };
    let (g2, _, k1_2) = strain(cases[0]);
    let (_, g3, k1_3) = strain(cases[1]);
    let (g2_t, g3_t, k1_t) = strain(cases[2]);
    let v2 = cases[0].2.fixed_rows::<3>(0).dot(&e2);
    let v3 = cases[1].2.fixed_rows::<3>(0).dot(&e3);
    let held2 = g2 - g2_t * k1_2 / k1_t;
    let held3 = g3 - g3_t * k1_3 / k1_t;
    let by_shear = [-g3_t / k1_t, g2_t / k1_t];
    (
        [v2 / held2, v3 / held3].map(|ga| (ga.is_finite() && ga > 0.0).then_some(ga)),
        by_shear.iter().all(|c| c.is_finite()).then_some(by_shear),
    )
}

/// How far apart the two readings of a shear-centre offset may lie, as a fraction of the
/// section's size (its grids' RMS radius about their centroid), and still be one. A fraction
/// of the size, not of the offset, so that the judgement does not depend on where the axis is
/// put. Measured: the coarse MDO wingbox's elements away from its root agree within 0.04 of
/// their size, its two root elements differ by 0.42 and 0.46; the plate-spar sample's read
/// 1 mm and 6 mm (0.16) on a section 32 mm in size.
const SHEAR_CENTRE_AGREEMENT: f64 = 0.1;

/// Whether the shear centre read from the twist under a transverse force (`a`) and from the
/// shear under a torque (`b`) agree on a section of `size`: an elastic body's compliance is
/// symmetric (Maxwell), so where the section is a beam's they are one number; where they are
/// not, the coupling is the load introduction's or the readings', not a shear centre's.
pub fn readings_agree(a: f64, b: f64, size: f64) -> bool {
    (a - b).abs() <= SHEAR_CENTRE_AGREEMENT * size
}

/// Where the shear centre lies off the axis, (y_s, z_s) along e2 and e3, from the two
/// transverse-force cases, each given as (its strains over (extension, twist rate, k2, k3), its
/// torque about the axis T, its shear forces (V2, V3)). The 4x4 K, measured about the axis
/// under loads that make no shear, takes the torque about the shear centre, so
/// K eps = (N, T - y_s V3 + z_s V2, M2, M3): the twist a transverse force makes beyond
/// its torque about the axis is that force's moment about the shear centre. Two equations,
/// one per case, in (y_s, z_s); none when they are singular or the answer is not finite.
fn shear_centre(
    k4: &Matrix4<f64>,
    cases: [(Vector4<f64>, f64, Vector2<f64>); 2],
) -> Option<[f64; 2]> {
    let mut a = Matrix2::zeros();
    let mut r = Vector2::zeros();
    for (i, (eps, torque, v)) in cases.iter().enumerate() {
        r[i] = (k4 * eps)[1] - torque;
        a[(i, 0)] = -v[1];
        a[(i, 1)] = v[0];
    }
    let c = a.try_inverse()? * r;
    (c.x.is_finite() && c.y.is_finite()).then_some([c.x, c.y])
}
