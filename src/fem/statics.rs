//! Linear statics: K_ff u_f = P_f by a sparse Cholesky factorisation (faer, fill-reducing
//! ordering) shared by every subcase; displacements back in the g-set (CD components), SPC
//! forces, and the balance of applied load against reaction.
//!
//! Every solution is checked before it is used (docs/method.md, "Checks on a static
//! solution"): the factor's diagonal ratios K_ii / D_i must stay under PARAM MAXRATIO
//! (NASTRAN's, default 1e7); its residual |T^T (K u - P)| / |T^T P| must stay under
//! [`RESIDUAL_LIMIT`], else the model is a near-mechanism whose factorisation succeeded on
//! round-off (a plate pinned along a line, a hinge); and a model that nothing holds to
//! ground must balance its loads with its reactions. Each refusal names the degrees of
//! freedom concerned; PARAM BAILOUT -1 (NASTRAN's: go on past singularities) keeps the
//! answer with a warning. Where elements to ground resist a rigid motion, the balance is
//! reported with the motions they resist. A residual or imbalance over [`ROUND_OFF_NOTE`]
//! but under its limit is round-off, not a mechanism: computing K u - P cancels terms as
//! large as sum_j |K_ij u_j|, which in a slender, thin-skinned model is 1e10 times the load;
//! the answer is kept with a note of the digits it has.

use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};
use nalgebra::Vector3;

use super::assembly::Triplets;
use super::factor::{self, Factor, NotFactored};
use super::free_motion::{free_motions, MOTIONS};
use super::loads::{load_vector, resultant, rigid_motions};
use super::round_off::{largest, times_stiffness, GROUNDING_LIMIT};
use super::solve::{dof_name, Assembled};
use super::FemError;
use crate::bdf::Deck;

/// One subcase's answer.
#[derive(Clone, Debug)]
pub struct StaticSolution {
    pub subcase: u32,
    pub load_set: u32,
    /// g-set displacements, CD components.
    pub u: Vec<f64>,
    /// Resultant of the applied loads about the basic origin (Fx, Fy, Fz, Mx, My, Mz).
    pub applied: [f64; 6],
    /// Forces of constraint at the SPC'd degrees of freedom (g-set, zero elsewhere).
    pub spc_force: Vec<f64>,
    /// Their resultant about the basic origin.
    pub spc_resultant: [f64; 6],
    /// |T^T (K u - P)|_inf / |T^T P|_inf: 0 for an exact solution, round-off for a sound
    /// model.
    pub residual: f64,
    /// The largest ratio of K_ff's diagonal to the factor's (NASTRAN's MAXRATIO statistic)
    /// and the g-set degree of freedom where it stands; None for an empty f-set.
    pub max_ratio: Option<(f64, usize)>,
    /// |applied + reactions| over |applied| + |reactions|, moments divided by the model's
    /// size to weigh as forces: 0 when the constraints carry the whole load (elements to
    /// ground carry the rest).
    pub imbalance: f64,
    /// The rigid motions the stiffness itself resists (elements to ground: grounded springs
    /// and bushes, scalar points), which carry what the reactions do not; empty for a free
    /// body, whose loads and reactions must balance.
    pub grounded: Vec<&'static str>,
    /// NASTRAN's EPSILON (its UIM 5293): u^T (P - K u) / u^T P on the free set, the work of
    /// the residual over the work of the load.
    pub epsilon: f64,
    /// A warning where a check (ratio, residual, balance) failed under PARAM BAILOUT -1, or
    /// where the residual or the balance is over [`ROUND_OFF_NOTE`] (digits lost).
    pub warning: Option<String>,
}

/// The largest residual a solution may have: equilibrium missed by 0.1% of the load. A
/// sound model's residual is round-off, machine epsilon times the amplification
/// sum_j |K_ij u_j| / |P|: 1e-12 and below on this project's decks, 2.5e-6 on a quarter
/// ring of 192 x 32 shells 0.01 thick (amplification 1e10). The pinned plate's hinge
/// gives 2.66.
pub const RESIDUAL_LIMIT: f64 = 1e-3;

/// The largest imbalance of applied loads against reactions in a model that nothing holds
/// to ground: the reactions are the residual at the supports, so the same limit.
pub const IMBALANCE_LIMIT: f64 = RESIDUAL_LIMIT;

/// Over this, a residual or imbalance under its limit is printed as a note of the digits
/// the answer keeps.
pub const ROUND_OFF_NOTE: f64 = 1e-6;

/// K_ff as a faer matrix (lower triangle) from g-set triplets.
fn reduced_matrix(a: &Assembled, k: &Triplets) -> Result<SparseColMat<usize, f64>, FemError> {
    let r = &a.reduction;
    Ok(super::sparse::compress(r.n_f(), |f| {
        r.reduce_each(k, |i, j, v| {
            if i >= j {
                f(i, j, v)
            }
        })
    })
    .into_faer())
}

/// The degrees of freedom that dominate the null space of a singular stiffness: a few steps
/// of inverse iteration on K + eps I, whose factorisation succeeds where K's fails.
fn mechanism(deck: &Deck, a: &Assembled, k: &SparseColMat<usize, f64>) -> String {
    let n = k.nrows();
    let diag_max = (0..n)
        .map(|j| k.as_ref().get(j, j).copied().unwrap_or(0.0).abs())
        .fold(0.0, f64::max);
    let mut t: Vec<Triplet<usize, usize, f64>> = Vec::new();
    for j in 0..n {
        for (i, v) in k.as_ref().row_idx_of_col(j).zip(k.as_ref().val_of_col(j)) {
            t.push(Triplet::new(i, j, *v));
        }
        t.push(Triplet::new(j, j, 1e-8 * diag_max.max(1e-300)));
    }
    let Ok(kr) = SparseColMat::try_new_from_triplets(n, n, &t) else {
        return String::new();
    };
    let Ok(llt) = kr.sp_cholesky(Side::Lower) else {
        return "the stiffness is indefinite (a negative stiffness)".into();
    };
    let mut x = Mat::<f64>::from_fn(n, 1, |i, _| 1.0 + ((i * 7919) % 13) as f64 / 13.0);
    for _ in 0..4 {
        llt.solve_in_place(x.as_mut());
        let norm = (0..n).map(|i| x[(i, 0)] * x[(i, 0)]).sum::<f64>().sqrt();
        for i in 0..n {
            x[(i, 0)] /= norm;
        }
    }
    let mut big: Vec<(f64, usize)> = (0..n).map(|i| (x[(i, 0)].abs(), i)).collect();
    big.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(std::cmp::Ordering::Equal));
    let top = big[0].0;
    let names: Vec<String> = big
        .iter()
        .take_while(|b| b.0 > 0.2 * top)
        .take(8)
        .map(|b| dof_name(deck, a.reduction.f_dofs[b.1]))
        .collect();
    let rigid = free_motions(deck, a, model_size(deck));
    format!(
        "the model is a mechanism (singular stiffness); it moves freely at {}{}",
        names.join(", "),
        if rigid.is_empty() {
            String::new()
        } else {
            format!(
                "; nothing holds it in {} (rigid motions about the basic origin, or the line they turn about{})",
                rigid.join(", "),
                if deck.suport.is_empty() {
                    ""
                } else {
                    "; the deck's SUPORT holds nothing: it names NASTRAN's free-body reference"
                }
            )
        }
    )
}

/// Solves every subcase of the deck that uses the assembled model's constraints.
pub fn solve(
    deck: &Deck,
    a: &Assembled,
    subcases: &[u32],
) -> Result<Vec<StaticSolution>, FemError> {
    let mut loads = Vec::new();
    let mut ids = Vec::new();
    for &sc in subcases {
        let sid = deck
            .case
            .selection(sc, "LOAD")
            .ok_or_else(|| FemError::Model(format!("subcase {sc} selects no LOAD")))?;
        loads.push(load_vector(deck, &a.frames, sid, &a.m).map_err(|e| e.located(deck))?);
        ids.push((sc, sid));
    }
    let mut out = solve_loads(deck, a, loads)?;
    for (s, (sc, sid)) in out.iter_mut().zip(ids) {
        s.subcase = sc;
        s.load_set = sid;
    }
    Ok(out)
}

/// Solves for g-set load vectors (CD components) with one factorisation; the subcase and
/// load-set ids of the answers are left 0.
pub fn solve_loads(
    deck: &Deck,
    a: &Assembled,
    loads: Vec<Vec<f64>>,
) -> Result<Vec<StaticSolution>, FemError> {
    super::with_factor_parallelism(a.reduction.n_f(), || solve_loads_with(deck, a, loads))
}

fn solve_loads_with(
    deck: &Deck,
    a: &Assembled,
    loads: Vec<Vec<f64>>,
) -> Result<Vec<StaticSolution>, FemError> {
    let n = a.reduction.n_f();
    let k = reduced_matrix(a, &a.k)?;
    let llt = match Factor::new(&k) {
        Ok(l) => l,
        Err(NotFactored::NotPositive) => return Err(FemError::Model(mechanism(deck, a, &k))),
        Err(NotFactored::Failed(why)) => {
            return Err(FemError::Model(format!(
                "the stiffness could not be factored: {why}"
            )))
        }
    };
    let ratios = PivotRatios::of(deck, a, &k, &llt)?;
    let grounded = grounded_motions(deck, a);
    let size = model_size(deck);
    // Enforced displacements: P_f = T^T (P - K u_e).
    let ke: Option<Vec<f64>> = (!a.reduction.enforced.is_empty()).then(|| {
        let mut v = vec![0.0; a.reduction.n_g];
        for &(i, j, kv) in &a.k {
            v[i] += kv * a.reduction.enforced[j];
        }
        v
    });
    let mut rhs = Mat::<f64>::zeros(n, loads.len());
    for (c, p) in loads.iter().enumerate() {
        let pe: Vec<f64> = match &ke {
            Some(ke) => p.iter().zip(ke).map(|(a, b)| a - b).collect(),
            None => p.clone(),
        };
        for (i, v) in a.reduction.reduce_vector(&pe).into_iter().enumerate() {
            rhs[(i, c)] = v;
        }
    }
    let rhs_load = rhs.clone();
    llt.solve_in_place(rhs.as_mut());
    let mut out = Vec::new();
    for (c, p) in loads.into_iter().enumerate() {
        let uf: Vec<f64> = (0..n).map(|i| rhs[(i, c)]).collect();
        let u = a.reduction.expand(&uf);
        // Constraint forces: K u - P at the constrained degrees of freedom.
        let (ku, scale) = times_stiffness(&a.k, &u);
        let r: Vec<f64> = ku.iter().zip(&p).map(|(a, b)| a - b).collect();
        let mut q = vec![0.0; u.len()];
        for &(d, _) in &a.reduction.spc {
            q[d] = r[d];
        }
        for &d in &a.reduction.autospc {
            q[d] = r[d];
        }
        // What rigid elements carry from their dependent grids into the supports.
        for &(m, s, c) in &a.reduction.spc_terms {
            q[s] += c * r[m];
        }
        let applied = resultant(deck, &a.frames, &p);
        let spc_resultant = resultant(deck, &a.frames, &q);
        // The free residual, against the load that was solved.
        let solved = largest(&(0..n).map(|i| rhs_load[(i, c)]).collect::<Vec<_>>());
        let rf = a.reduction.reduce_vector(&r);
        let residual = if solved > 0.0 {
            largest(&rf) / solved
        } else {
            0.0
        };
        let work: f64 = (0..n).map(|i| uf[i] * rhs_load[(i, c)]).sum();
        let epsilon = if work != 0.0 {
            -uf.iter().zip(&rf).map(|(u, r)| u * r).sum::<f64>() / work
        } else {
            0.0
        };
        let imbalance = imbalance(&applied, &spc_resultant, size);
        let free_body = grounded.is_empty();
        let amplification = if solved > 0.0 { scale / solved } else { 0.0 };
        let notes = round_off_notes(amplification, residual, free_body.then_some(imbalance));
        // Each check that fails says why; a NaN residual fails too.
        let mut why: Vec<String> = ratios.excessive.iter().cloned().collect();
        if residual.is_nan() || residual > RESIDUAL_LIMIT {
            why.push(format!(
                "the static solution's residual |K u - P| / |P| is {residual:.2e}, over {RESIDUAL_LIMIT:.0e}: {}",
                near_mechanism(deck, a, &k)
            ));
        }
        // A free body's applied loads and reactions balance to round-off: if not, the
        // reactions recovered are wrong, whatever the displacements.
        if free_body && (imbalance.is_nan() || imbalance > IMBALANCE_LIMIT) {
            why.push(format!(
                "the applied loads and the reactions do not balance (|sum| / (|applied| + |reactions|) is {imbalance:.2e}, over {IMBALANCE_LIMIT:.0e}) though no element holds the model to ground"
            ));
        }
        let mut warning = notes;
        if !why.is_empty() {
            let why = why.join("; ");
            if deck.param("BAILOUT").and_then(|p| p.int()).unwrap_or(0) < 0 {
                warning = Some(format!("{why} (kept: PARAM BAILOUT -1)"));
            } else {
                return Err(FemError::Model(format!(
                    "{why}; hold the structure there, or set PARAM,BAILOUT,-1 to keep the answer"
                )));
            }
        }
        out.push(StaticSolution {
            subcase: 0,
            load_set: 0,
            u,
            applied,
            spc_force: q,
            spc_resultant,
            residual,
            epsilon,
            max_ratio: ratios.max,
            imbalance,
            grounded: grounded.clone(),
            warning,
        });
    }
    Ok(out)
}

/// The note for a residual (and, for a free body, an imbalance) over [`ROUND_OFF_NOTE`]
/// but under its limit: round-off, with the amplification that makes it and the digits
/// the answer keeps; None below the note.
fn round_off_notes(amplification: f64, residual: f64, imbalance: Option<f64>) -> Option<String> {
    let mut parts = Vec::new();
    if residual > ROUND_OFF_NOTE && residual <= RESIDUAL_LIMIT {
        parts.push(format!("the residual |K u - P| / |P| is {residual:.2e}"));
    }
    if let Some(b) = imbalance.filter(|&b| b > ROUND_OFF_NOTE && b <= IMBALANCE_LIMIT) {
        parts.push(format!("the loads and reactions balance to {b:.2e}"));
    }
    if parts.is_empty() {
        return None;
    }
    let worst = residual.max(imbalance.unwrap_or(0.0));
    Some(format!(
        "{}: round-off, not a mechanism (the solve cancels stiffness terms {:.1e} times the load: a slender or thin-skinned model); the answer keeps about {:.0} significant digits",
        parts.join(" and "),
        amplification,
        (-worst.log10()).floor()
    ))
}

/// What moves in a near-mechanism: the degrees of freedom the inverse iteration of
/// [`mechanism`] finds, in its words for a factorisation that succeeded.
fn near_mechanism(deck: &Deck, a: &Assembled, k: &SparseColMat<usize, f64>) -> String {
    mechanism(deck, a, k).replace(
        "the model is a mechanism (singular stiffness)",
        "the model is a mechanism (its stiffness is singular but for round-off)",
    )
}

/// The factor's diagonal ratios (docs/method.md, "Checks on a static solution"): the
/// largest, and the refusal where any passes PARAM MAXRATIO.
struct PivotRatios {
    max: Option<(f64, usize)>,
    excessive: Option<String>,
}

impl PivotRatios {
    fn of(
        deck: &Deck,
        a: &Assembled,
        k: &SparseColMat<usize, f64>,
        f: &Factor,
    ) -> Result<Self, FemError> {
        let diagonal: Vec<f64> = (0..k.nrows())
            .map(|j| k.as_ref().get(j, j).copied().unwrap_or(0.0))
            .collect();
        let pivots = f.pivots();
        let f_dof = |i: usize| a.reduction.f_dofs[i];
        let max = factor::max_ratio(&diagonal, &pivots).map(|(i, r)| (r, f_dof(i)));
        let limit = match deck.param("MAXRATIO") {
            None => factor::MAXRATIO,
            Some(p) => match p.real() {
                Some(l) if l > 0.0 && l.is_finite() => l,
                given => {
                    return Err(FemError::Model(format!(
                        "PARAM MAXRATIO {} must be a positive number (NASTRAN's default is {:.0e})",
                        given.map_or_else(|| "(not a number)".to_string(), |v| v.to_string()),
                        factor::MAXRATIO
                    )))
                }
            },
        };
        let over = factor::excessive_ratios(&diagonal, &pivots, limit);
        let excessive = (!over.is_empty()).then(|| {
            let named: Vec<String> = over
                .iter()
                .take(8)
                .map(|&(i, r)| format!("{} ({r:.2e})", dof_name(deck, f_dof(i))))
                .collect();
            format!(
                "the ratio of the stiffness's diagonal to its factor's passes PARAM MAXRATIO {limit:.1e} at {} degree{} of freedom, so the model is nearly a mechanism there: {}{}",
                over.len(),
                if over.len() == 1 { "" } else { "s" },
                named.join(", "),
                if over.len() > 8 { ", ..." } else { "" }
            )
        });
        Ok(Self { max, excessive })
    }
}

/// The rigid motions that the g-set stiffness resists: K R_c, against the magnitudes that
/// cancel in it row by row (sum_j |K_ij R_cj|), is more than round-off.
fn grounded_motions(deck: &Deck, a: &Assembled) -> Vec<&'static str> {
    let n_g = a.reduction.n_g;
    let motions = rigid_motions(deck, &a.frames, n_g);
    let mut out = Vec::new();
    for (name, r) in MOTIONS.iter().zip(&motions) {
        let (kr, scale) = times_stiffness(&a.k, r);
        let kr = largest(&kr);
        if scale > 0.0 && (kr.is_nan() || kr > GROUNDING_LIMIT * scale) {
            out.push(*name);
        }
    }
    out
}

/// The size of the model: its grids' bounding-box diagonal (1 for a single point), by which
/// moments are divided to weigh against forces.
fn model_size(deck: &Deck) -> f64 {
    let p = &deck.frames.grid_basic;
    let (mut lo, mut hi) = (
        Vector3::repeat(f64::INFINITY),
        Vector3::repeat(f64::NEG_INFINITY),
    );
    for x in p {
        lo = lo.inf(x);
        hi = hi.sup(x);
    }
    let d = (hi - lo).norm();
    if d.is_finite() && d > 0.0 {
        d
    } else {
        1.0
    }
}

/// |applied + reactions| / (|applied| + |reactions|), each resultant's moment over `size`
/// added to its force in length (a pure moment load has no force to compare).
fn imbalance(applied: &[f64; 6], reactions: &[f64; 6], size: f64) -> f64 {
    let norm = |v: [f64; 6]| {
        let f = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let m = (v[3] * v[3] + v[4] * v[4] + v[5] * v[5]).sqrt();
        f + m / size
    };
    let total: [f64; 6] = std::array::from_fn(|c| applied[c] + reactions[c]);
    let scale = norm(*applied) + norm(*reactions);
    if scale > 0.0 {
        norm(total) / scale
    } else {
        0.0
    }
}
