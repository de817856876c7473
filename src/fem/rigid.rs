//! Rigid elements and multipoint constraints as linear equations u_m = sum c_k u_k over
//! global (CD-frame) degrees of freedom: RBE2, RBAR (independent end fully given), RBE3
//! (NASTRAN's weighted least-squares interpolation) and MPC.

use nalgebra::{DMatrix, Matrix6, Vector3};

use super::dofs::{dof, point_dof, GridFrames};
use super::FemError;
use crate::bdf::cards::Components;
use crate::bdf::Deck;
use crate::numerics::skew;

/// A dependent degree of freedom as a combination of others.
#[derive(Clone, Debug, PartialEq)]
pub struct Equation {
    pub dependent: usize,
    pub terms: Vec<(usize, f64)>,
    /// The card that made it, for messages.
    pub card: &'static str,
    pub id: u32,
}

/// Rigid motion of grid `m` driven by grid `n`, basic components: u_m = G u_n.
fn rigid_link(xm: &Vector3<f64>, xn: &Vector3<f64>) -> Matrix6<f64> {
    let mut g = Matrix6::identity();
    g.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-skew(&(xm - xn))));
    g
}

#[allow(clippy::too_many_arguments)]
/// The rows `cm` of the dependent grid's CD-frame motion as combinations of the
/// independent grid's CD-frame components: Tm^T G Tn.
fn rigid_equations(
    frames: &GridFrames,
    deck: &Deck,
    m: usize,
    n: usize,
    cm: Components,
    card: &'static str,
    id: u32,
    out: &mut Vec<Equation>,
) {
    let x = &deck.frames.grid_basic;
    let mut g = rigid_link(&x[m], &x[n]);
    if let Some(tm) = frames.t6(m) {
        g = tm.transpose() * g;
    }
    if let Some(tn) = frames.t6(n) {
        g *= tn;
    }
    for c in cm.iter() {
        let row = (c - 1) as usize;
        let terms = (0..6)
            .filter(|&k| g[(row, k)] != 0.0)
            .map(|k| (dof(n, k as u8 + 1), g[(row, k)]))
            .collect();
        out.push(Equation {
            dependent: dof(m, c),
            terms,
            card,
            id,
        });
    }
}

use super::grid_of as grid;

/// RBE3's reference motion from its independent grids (the QRG's definition): the weighted
/// least-squares rigid motion, rotational weights scaled by the square of the mean distance
/// of the grids from the reference point. Returns the rows of the reference grid's CD-frame
/// motion over the independent grids' CD-frame components.
fn rbe3_rows(
    deck: &Deck,
    frames: &GridFrames,
    e: &crate::bdf::cards::rigid::Rbe3,
) -> Result<(usize, Vec<usize>, DMatrix<f64>), FemError> {
    let x = &deck.frames.grid_basic;
    let r = grid(deck, e.refgrid, "RBE3", e.eid)?;
    let mut indep: Vec<(usize, f64, Components)> = Vec::new();
    for grp in &e.groups {
        for &gid in &grp.grids {
            indep.push((grid(deck, gid, "RBE3", e.eid)?, grp.weight, grp.components));
        }
    }
    let lc = indep
        .iter()
        .map(|(g, _, _)| (x[*g] - x[r]).norm())
        .sum::<f64>()
        / indep.len() as f64;
    let lc2 = if lc > 0.0 { lc * lc } else { 1.0 };
    // Normal equations A u_ref = sum S_i^T W_i u_i, with S_i the CD-frame rigid map.
    let mut a = Matrix6::zeros();
    let mut rhs: Vec<(usize, Matrix6<f64>)> = Vec::new();
    for &(g, w, comps) in &indep {
        let mut s = rigid_link(&x[g], &x[r]);
        if let Some(t) = frames.t6(g) {
            s = t.transpose() * s;
        }
        let mut wd = Matrix6::zeros();
        for c in comps.iter() {
            let k = (c - 1) as usize;
            wd[(k, k)] = if k < 3 { w } else { w * lc2 };
        }
        a += s.transpose() * wd * s;
        rhs.push((g, s.transpose() * wd));
    }
    let inv = a.try_inverse().filter(|i| i.iter().all(|v| v.is_finite())).ok_or_else(|| {
        FemError::card("RBE3", e.eid, "its independent grids do not fix the reference motion (collinear, or too few components)")
    })?;
    let scale = a.norm();
    if (inv.norm() * scale) > 1e12 {
        return Err(FemError::card(
            "RBE3",
            e.eid,
            "the interpolation is ill-conditioned (grids nearly collinear)",
        ));
    }
    let mut gids: Vec<usize> = rhs.iter().map(|(g, _)| *g).collect();
    gids.sort_unstable();
    gids.dedup();
    let mut rows = DMatrix::zeros(6, 6 * gids.len());
    for (g, b) in &rhs {
        let k = gids.binary_search(g).expect("listed");
        let block = inv * b;
        let mut view = rows.view_mut((0, 6 * k), (6, 6));
        view += block;
    }
    if let Some(t) = frames.t6(r) {
        let td = DMatrix::from_fn(6, 6, |i, j| t[(j, i)]);
        rows = td * rows;
    }
    Ok((r, gids, rows))
}

/// UM for an RBE3 that has none, so that its reference grid may be held: for each of its
/// REFC components, one of its independent grids' degrees of freedom to solve the relation
/// u_ref,c = sum_j a_cj u_j for instead. Chosen by Gaussian elimination with complete
/// pivoting over the rows a_c, translations first (the rotations' coefficients carry a
/// length and do not compare with them), so that the block `rbe3_um` inverts is as far
/// from singular as the grids allow. `avoid` lists degrees of freedom that may not become
/// dependent (dependent elsewhere, or held). Returns (grid id, components) pairs.
pub fn rbe3_automatic_um(
    deck: &Deck,
    frames: &GridFrames,
    e: &crate::bdf::cards::rigid::Rbe3,
    avoid: &std::collections::HashSet<usize>,
) -> Result<Vec<(u32, Components)>, FemError> {
    let (_, gids, rows) = rbe3_rows(deck, frames, e)?;
    let refc: Vec<usize> = e.refc.iter().map(|c| (c - 1) as usize).collect();
    let mut a = DMatrix::from_fn(refc.len(), rows.ncols(), |i, j| rows[(refc[i], j)]);
    let column_dof = |j: usize| dof(gids[j / 6], (j % 6) as u8 + 1);
    let scale = a.amax();
    let mut chosen: Vec<usize> = Vec::new();
    let mut pivoted = vec![false; refc.len()];
    for _ in 0..refc.len() {
        let mut best: Option<(usize, usize, f64)> = None;
        for rotations in [false, true] {
            for i in (0..a.nrows()).filter(|&i| !pivoted[i]) {
                for j in 0..a.ncols() {
                    let usable = (j % 6 >= 3) == rotations
                        && !chosen.contains(&j)
                        && !avoid.contains(&column_dof(j));
                    if usable && best.is_none_or(|b| a[(i, j)].abs() > b.2) {
                        best = Some((i, j, a[(i, j)].abs()));
                    }
                }
            }
            if best.is_some_and(|b| b.2 > 1e-8 * scale) {
                break;
            }
        }
        let Some((p, q, _)) = best.filter(|b| b.2 > 1e-8 * scale) else {
            return Err(FemError::card(
                "RBE3",
                e.eid,
                "its independent grids' free components cannot stand for its reference motion (UM): name them on the card",
            ));
        };
        for i in (0..a.nrows()).filter(|&i| !pivoted[i] && i != p) {
            let f = a[(i, q)] / a[(p, q)];
            if f != 0.0 {
                let row_p = a.row(p).clone_owned();
                let mut row_i = a.row_mut(i);
                row_i -= row_p * f;
            }
        }
        pivoted[p] = true;
        chosen.push(q);
    }
    let mut by_grid: std::collections::BTreeMap<u32, u8> = std::collections::BTreeMap::new();
    for j in chosen {
        let id = deck.grids.items[gids[j / 6]].id;
        *by_grid.entry(id).or_default() |= 1 << (j % 6);
    }
    Ok(by_grid
        .into_iter()
        .map(|(g, bits)| (g, Components(bits)))
        .collect())
}

/// An RBE3 whose dependent degrees of freedom UM lists instead of the reference grid's: the
/// same relations R u = 0, R's rows u_ref,c - sum_j a_cj u_j, solved for the UM ones. With
/// u = (u_m, u_o), R = [B C]: u_m = -B^-1 C u_o. The reference components become
/// independent (so they may be SPC'd or loaded, what UM is for).
fn rbe3_um(
    deck: &Deck,
    e: &crate::bdf::cards::rigid::Rbe3,
    interpolation: &[(usize, Vec<(usize, f64)>)],
) -> Result<Vec<Equation>, FemError> {
    let mut um: Vec<usize> = Vec::new();
    for &(g, comps) in &e.um {
        let gi = grid(deck, g, "RBE3", e.eid)?;
        um.extend(comps.iter().map(|c| dof(gi, c)));
    }
    let m = interpolation.len();
    if um.len() != m {
        return Err(FemError::card(
            "RBE3",
            e.eid,
            format!(
                "UM lists {} components where REFC has {m}: they must be as many",
                um.len()
            ),
        ));
    }
    // The other degrees of freedom the relations touch, in a fixed order.
    let mut others: Vec<usize> = interpolation
        .iter()
        .flat_map(|(d, t)| std::iter::once(*d).chain(t.iter().map(|x| x.0)))
        .filter(|d| !um.contains(d))
        .collect();
    others.sort_unstable();
    others.dedup();
    let mut b = DMatrix::<f64>::zeros(m, m);
    let mut c = DMatrix::<f64>::zeros(m, others.len());
    for (row, (reference, terms)) in interpolation.iter().enumerate() {
        let mut put = |d: usize, v: f64| match um.iter().position(|&x| x == d) {
            Some(k) => b[(row, k)] += v,
            None => c[(row, others.binary_search(&d).expect("listed"))] += v,
        };
        put(*reference, 1.0);
        for &(d, v) in terms {
            put(d, -v);
        }
    }
    let scale = b.amax();
    let lu = b.lu();
    let solvable = scale > 0.0 && lu.u().diagonal().iter().all(|v| v.abs() > 1e-10 * scale);
    let x = lu.solve(&(-c)).filter(|_| solvable).ok_or_else(|| {
        FemError::card(
            "RBE3",
            e.eid,
            "its UM components do not determine the reference motion (each must carry weight in the interpolation, and no two alike)",
        )
    })?;
    Ok(um
        .iter()
        .enumerate()
        .map(|(k, &dependent)| Equation {
            dependent,
            terms: others
                .iter()
                .enumerate()
                .map(|(o, &d)| (d, x[(k, o)]))
                .filter(|t| t.1.abs() > 1e-14)
                .collect(),
            card: "RBE3",
            id: e.eid,
        })
        .collect())
}

/// Every rigid-element and selected-MPC equation of the deck.
pub fn equations(
    deck: &Deck,
    frames: &GridFrames,
    mpc_set: Option<u32>,
) -> Result<Vec<Equation>, FemError> {
    let mut out = Vec::new();
    for e in &deck.rbe2.items {
        let n = grid(deck, e.gn, "RBE2", e.eid)?;
        for &gm in &e.gm {
            let m = grid(deck, gm, "RBE2", e.eid)?;
            rigid_equations(frames, deck, m, n, e.cm, "RBE2", e.eid, &mut out);
        }
    }
    for e in &deck.rbar.items {
        let (a, b) = (
            grid(deck, e.ga, "RBAR", e.eid)?,
            grid(deck, e.gb, "RBAR", e.eid)?,
        );
        let complement = |c: Components| Components(Components::ALL.0 & !c.0);
        if e.cna == Components::ALL && e.cnb.is_empty() {
            let cmb = if e.cmb.is_empty() {
                complement(e.cnb)
            } else {
                e.cmb
            };
            rigid_equations(frames, deck, b, a, cmb, "RBAR", e.eid, &mut out);
        } else if e.cnb == Components::ALL && e.cna.is_empty() {
            let cma = if e.cma.is_empty() {
                complement(e.cna)
            } else {
                e.cma
            };
            rigid_equations(frames, deck, a, b, cma, "RBAR", e.eid, &mut out);
        } else {
            return Err(FemError::card(
                "RBAR",
                e.eid,
                "only CNA = 123456 or CNB = 123456 is supported so far",
            ));
        }
    }
    for e in &deck.rbe3.items {
        let (r, gids, rows) = rbe3_rows(deck, frames, e)?;
        // Each REFC component c: u_ref,c = sum_j a_cj u_j, as (dof, coefficient) terms.
        let interpolation: Vec<(usize, Vec<(usize, f64)>)> = e
            .refc
            .iter()
            .map(|c| {
                let row = (c - 1) as usize;
                let mut terms = Vec::new();
                for (k, &g) in gids.iter().enumerate() {
                    for j in 0..6 {
                        let v = rows[(row, 6 * k + j)];
                        if v.abs() > 1e-14 {
                            terms.push((dof(g, j as u8 + 1), v));
                        }
                    }
                }
                (dof(r, c), terms)
            })
            .collect();
        if e.um.is_empty() {
            for (dependent, terms) in interpolation {
                out.push(Equation {
                    dependent,
                    terms,
                    card: "RBE3",
                    id: e.eid,
                });
            }
        } else {
            out.extend(rbe3_um(deck, e, &interpolation)?);
        }
    }
    if let Some(sid) = mpc_set {
        let mut sets = vec![sid];
        for a in deck.set_add.items.iter().filter(|a| a.mpc && a.sid == sid) {
            sets.extend(&a.sets);
        }
        for m in deck.mpc.items.iter().filter(|m| sets.contains(&m.sid)) {
            let dep = &m.terms[0];
            let dependent = point_dof(deck, dep.grid, dep.component, "MPC", m.sid)?;
            let mut terms = Vec::new();
            for t in &m.terms[1..] {
                let k = point_dof(deck, t.grid, t.component, "MPC", m.sid)?;
                terms.push((k, -t.coefficient / dep.coefficient));
            }
            out.push(Equation {
                dependent,
                terms,
                card: "MPC",
                id: m.sid,
            });
        }
    }
    Ok(out)
}
