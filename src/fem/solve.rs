//! Solving a deck: the subcase's constraint and MPC sets, the reduction to the f-set, and
//! modal solutions with shapes back in the g-set.

use nalgebra::DMatrix;

use super::assembly::{self, Triplets};
use super::constraints::{self, Reduction};
use super::dofs::{dof, n_dofs, scalar_dof, GridFrames};
use super::mass::lumped_mass;
use super::modal::{dense_modes, sparse_modes, Mode, SymSparse};
use super::sturm::{self, SturmCheck};
use super::{rigid, FemError};
use crate::bdf::cards::Components;
use crate::bdf::Deck;

/// The f-set size up to which modes are solved dense.
pub const DENSE_LIMIT: usize = 3000;

/// The assembled g-set model of a deck for one subcase.
pub struct Assembled {
    pub frames: GridFrames,
    pub k: Triplets,
    pub m: Triplets,
    pub reduction: Reduction,
}

/// `GRID 12 component 3` (or `SPOINT 7`), for messages.
pub fn dof_name(deck: &Deck, g_dof: usize) -> String {
    if let Some(s) = g_dof.checked_sub(6 * deck.grids.len()) {
        return format!("SPOINT {}", deck.scalar_points.get(s).copied().unwrap_or(0));
    }
    let g = g_dof / 6;
    let id = deck.grids.items.get(g).map_or(0, |x| x.id);
    format!("GRID {id} component {}", g_dof % 6 + 1)
}

/// SPC'd g-DOFs of set `sid` (SPC, SPC1, SPCADD) and the permanent ones (GRID/GRDSET PS).
pub fn spc_dofs(deck: &Deck, sid: Option<u32>) -> Result<Vec<(usize, f64)>, FemError> {
    let mut out = Vec::new();
    let default_ps = deck.grdset.as_ref().map_or(Components(0), |g| g.ps);
    for (i, g) in deck.grids.items.iter().enumerate() {
        for c in g.ps.unwrap_or(default_ps).iter() {
            out.push((dof(i, c), 0.0));
        }
    }
    if let Some(sid) = sid {
        let mut sets = vec![sid];
        for a in deck.set_add.items.iter().filter(|a| !a.mpc && a.sid == sid) {
            sets.extend(&a.sets);
        }
        // The constrained degrees of freedom of a grid's components, or of a scalar point
        // (whose component is 0 or blank).
        let dofs = |id: u32, comps: Components, card: &'static str, s: u32| {
            if let Some(p) = deck.scalar_index(id) {
                return if comps.iter().count() == 0 {
                    Ok(vec![scalar_dof(deck, p)])
                } else {
                    Err(FemError::card(
                        card,
                        s,
                        format!(
                            "SPOINT {id} has no component {}; give 0 or blank",
                            comps.code()
                        ),
                    ))
                };
            }
            let g = super::grid_of(deck, id, card, s)?;
            Ok(comps.iter().map(|c| dof(g, c)).collect())
        };
        for s in deck.spc.items.iter().filter(|s| sets.contains(&s.sid)) {
            for &(gid, comps, d) in &s.entries {
                for k in dofs(gid, comps, "SPC", s.sid)? {
                    out.push((k, d));
                }
            }
        }
        for s in deck.spc1.items.iter().filter(|s| sets.contains(&s.sid)) {
            for &gid in &s.grids {
                for k in dofs(gid, s.components, "SPC1", s.sid)? {
                    out.push((k, 0.0));
                }
            }
        }
    }
    out.sort_by_key(|s| s.0);
    out.dedup_by_key(|s| s.0);
    Ok(out)
}

/// Assembles the deck for subcase `subcase` (its SPC and MPC selections). An error names
/// the card, its file and its line.
pub fn assemble(deck: &Deck, subcase: u32) -> Result<Assembled, FemError> {
    assemble_held(deck, subcase, &[])
}

/// [`assemble`] with the g-DOFs `held` constrained to zero besides the subcase's SPCs (a
/// reduction's clamped root); a DOF the deck already constrains keeps the deck's value.
pub fn assemble_held(deck: &Deck, subcase: u32, held: &[usize]) -> Result<Assembled, FemError> {
    assemble_unlocated(deck, subcase, held).map_err(|e| e.located(deck))
}

fn assemble_unlocated(deck: &Deck, subcase: u32, held: &[usize]) -> Result<Assembled, FemError> {
    let frames = GridFrames::new(deck);
    let k = assembly::stiffness(deck, &frames)?;
    let lumped = lumped_mass(deck)?;
    let m = super::mass::mass_triplets(&lumped, &frames, deck.wtmass());
    let eqs = rigid::equations(deck, &frames, deck.case.selection(subcase, "MPC"))?;
    let mut spc = spc_dofs(deck, deck.case.selection(subcase, "SPC"))?;
    spc.extend(held.iter().map(|&d| (d, 0.0)));
    spc.sort_by_key(|s| s.0);
    spc.dedup_by_key(|s| s.0);
    let name = |d: usize| dof_name(deck, d);
    let autospc = deck.param("AUTOSPC").and_then(|p| p.text()) != Some("NO");
    let reduction = constraints::build(n_dofs(deck), &eqs, &spc, &k, autospc, &name)?;
    Ok(Assembled {
        frames,
        k,
        m,
        reduction,
    })
}

fn dense(n: usize, t: &[(usize, usize, f64)]) -> DMatrix<f64> {
    let mut a = DMatrix::zeros(n, n);
    for &(i, j, v) in t {
        a[(i, j)] += v;
    }
    a
}

/// A modal solution: modes with g-set shapes.
pub struct ModalSolution {
    pub modes: Vec<Mode>,
    /// Mass-normalised shapes over the g-set (CD components), one per mode.
    pub shapes_g: Vec<Vec<f64>>,
    /// The Sturm count just above the highest mode ([`super::sturm`]), or why it failed.
    pub sturm: Result<SturmCheck, String>,
}

/// The lowest `n` modes of the assembled model.
pub fn modes(a: &Assembled, n: usize) -> Result<ModalSolution, FemError> {
    let nf = a.reduction.n_f();
    let highest = |modes: &[Mode]| modes.last().map_or(0.0, |m| m.eigenvalue);
    let (modes, sturm) = if nf > DENSE_LIMIT {
        let k = SymSparse::reduced(&a.reduction, &a.k);
        let m = SymSparse::reduced(&a.reduction, &a.m);
        super::with_factor_parallelism(nf, || {
            let modes = sparse_modes(&k, &m, n)?;
            let shift = sturm::shift_above(highest(&modes));
            let below = sturm::sparse_below(&k, &m, shift).map_err(|e| e.to_string());
            Ok::<_, FemError>((modes, below.map(|b| (shift, b))))
        })?
    } else {
        let k = dense(nf, &a.reduction.reduce(&a.k));
        let m = dense(nf, &a.reduction.reduce(&a.m));
        let modes = dense_modes(&k, &m, n)?;
        let shift = sturm::shift_above(highest(&modes));
        let below = sturm::dense_below(&k, &m, shift);
        (modes, Ok((shift, below)))
    };
    let sturm = sturm.map(|(shift, below)| SturmCheck {
        shift,
        below,
        found: modes.len(),
    });
    let shapes_g = modes
        .iter()
        .map(|md| {
            // Enforced displacements do not enter modes.
            let u: Vec<f64> = md.shape.iter().copied().collect();
            (0..a.reduction.n_g)
                .map(|g| {
                    a.reduction
                        .terms(g)
                        .iter()
                        .map(|&(f, c)| c * u[f as usize])
                        .sum()
                })
                .collect()
        })
        .collect();
    Ok(ModalSolution {
        modes,
        shapes_g,
        sturm,
    })
}
