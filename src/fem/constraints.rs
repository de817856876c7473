//! From the g-set to the f-set: dependent degrees of freedom (rigid elements, MPCs) are
//! replaced by their independent combinations, chains resolved by substitution; SPC'd and
//! AUTOSPC'd degrees of freedom are removed, enforced displacements kept apart. The result is
//! the map u_g = T u_f + u_e, applied to triplets as T^T K T.

use std::collections::HashMap;

use super::assembly::Triplets;
use super::rigid::Equation;
use super::FemError;

/// The g-to-f map and the sets.
#[derive(Clone, Debug)]
pub struct Reduction {
    pub n_g: usize,
    /// For g-DOF i: its terms over f-DOFs are `terms[ptr[i]..ptr[i + 1]]`.
    ptr: Vec<usize>,
    terms: Vec<(u32, f64)>,
    /// g index of each f-DOF.
    pub f_dofs: Vec<usize>,
    /// Constrained (SPC) g-DOFs with their enforced values.
    pub spc: Vec<(usize, f64)>,
    /// g-DOFs constrained because nothing stiffens them (AUTOSPC).
    pub autospc: Vec<usize>,
    /// Dependent g-DOFs.
    pub dependent: Vec<usize>,
    /// u_e: the g-set displacement of the enforced values alone (empty when none).
    pub enforced: Vec<f64>,
    /// (dependent g-DOF, constrained g-DOF, coefficient): how dependent DOFs hang on SPC'd
    /// ones, so that forces of constraint carried by rigid elements reach the supports.
    pub spc_terms: Vec<(usize, usize, f64)>,
}

impl Reduction {
    pub fn n_f(&self) -> usize {
        self.f_dofs.len()
    }
    pub fn terms(&self, g: usize) -> &[(u32, f64)] {
        &self.terms[self.ptr[g]..self.ptr[g + 1]]
    }
    /// T^T A T over triplets of a g-set matrix.
    pub fn reduce(&self, a: &[(usize, usize, f64)]) -> Vec<(usize, usize, f64)> {
        let mut out = Vec::with_capacity(a.len());
        self.reduce_each(a, |i, j, v| out.push((i, j, v)));
        out
    }
    /// T^T A T's entries one by one (f-set rows and columns; repeats to be added).
    pub fn reduce_each(&self, a: &[(usize, usize, f64)], mut f: impl FnMut(usize, usize, f64)) {
        for &(i, j, v) in a {
            for &(fa, ca) in self.terms(i) {
                for &(fb, cb) in self.terms(j) {
                    f(fa as usize, fb as usize, ca * v * cb);
                }
            }
        }
    }
    /// T^T p for a g-set vector.
    pub fn reduce_vector(&self, p: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.n_f()];
        for (g, &v) in p.iter().enumerate() {
            if v != 0.0 {
                for &(f, c) in self.terms(g) {
                    out[f as usize] += c * v;
                }
            }
        }
        out
    }
    /// u_g = T u_f + u_e.
    pub fn expand(&self, u_f: &[f64]) -> Vec<f64> {
        let mut u = self.apply_t(u_f);
        for (v, e) in u.iter_mut().zip(&self.enforced) {
            *v += e;
        }
        u
    }
    /// T u_f alone: the g-set motion that the f-set motion u_f makes, no enforced values.
    pub fn apply_t(&self, u_f: &[f64]) -> Vec<f64> {
        (0..self.n_g)
            .map(|g| {
                self.terms(g)
                    .iter()
                    .map(|&(f, c)| c * u_f[f as usize])
                    .sum::<f64>()
            })
            .collect()
    }
}

/// Expands dependent DOF `d` over independent ones, substituting chains.
fn expand(
    d: usize,
    eqs: &[Equation],
    by_dof: &HashMap<usize, usize>,
    memo: &mut HashMap<usize, Vec<(usize, f64)>>,
    visiting: &mut Vec<usize>,
) -> Result<Vec<(usize, f64)>, FemError> {
    if let Some(v) = memo.get(&d) {
        return Ok(v.clone());
    }
    let e = &eqs[by_dof[&d]];
    if visiting.contains(&d) {
        return Err(FemError::card(e.card, e.id, "its dependent degrees of freedom depend on themselves through other rigid elements (a loop)"));
    }
    visiting.push(d);
    let mut acc: HashMap<usize, f64> = HashMap::new();
    for &(k, c) in &e.terms {
        if by_dof.contains_key(&k) {
            for (kk, cc) in expand(k, eqs, by_dof, memo, visiting)? {
                *acc.entry(kk).or_default() += c * cc;
            }
        } else {
            *acc.entry(k).or_default() += c;
        }
    }
    visiting.pop();
    let mut v: Vec<(usize, f64)> = acc.into_iter().filter(|&(_, c)| c != 0.0).collect();
    v.sort_by_key(|t| t.0);
    memo.insert(d, v.clone());
    Ok(v)
}

/// Names a g-DOF as `grid id, component`.
pub type DofNamer<'a> = &'a dyn Fn(usize) -> String;

/// The stiffness each independent degree of freedom sees once the dependent ones are
/// eliminated: the diagonal of T^T K T, each dependent one expanded over its independents.
fn eliminated_diagonal(
    n_g: usize,
    k: &Triplets,
    is_dependent: &[bool],
    expansions: &HashMap<usize, Vec<(usize, f64)>>,
) -> Vec<f64> {
    let mut diag = vec![0.0; n_g];
    let single = |g: usize| -> Vec<(usize, f64)> {
        expansions
            .get(&g)
            .cloned()
            .unwrap_or_else(|| vec![(g, 1.0)])
    };
    for &(i, j, v) in k {
        if is_dependent[i] || is_dependent[j] {
            let (a, b) = (single(i), single(j));
            for &(ia, ca) in &a {
                for &(ib, cb) in &b {
                    if ia == ib {
                        diag[ia] += ca * v * cb;
                    }
                }
            }
        } else if i == j {
            diag[i] += v;
        }
    }
    diag
}

/// Builds the reduction. `spc` lists SPC'd g-DOFs with enforced values; `k` is the g-set
/// stiffness, used to find degrees of freedom nothing stiffens, which are constrained when
/// `autospc_on` (NASTRAN's PARAM AUTOSPC, YES by default) and left to fail loudly otherwise.
pub fn build(
    n_g: usize,
    eqs: &[Equation],
    spc: &[(usize, f64)],
    k: &Triplets,
    autospc_on: bool,
    name: DofNamer,
) -> Result<Reduction, FemError> {
    let mut by_dof: HashMap<usize, usize> = HashMap::new();
    for (i, e) in eqs.iter().enumerate() {
        if let Some(&j) = by_dof.get(&e.dependent) {
            let o = &eqs[j];
            return Err(FemError::card(
                e.card,
                e.id,
                format!("{} is already dependent in {} {}: a degree of freedom can be dependent only once", name(e.dependent), o.card, o.id),
            ));
        }
        by_dof.insert(e.dependent, i);
    }
    let mut memo = HashMap::new();
    let mut expansions: HashMap<usize, Vec<(usize, f64)>> = HashMap::new();
    for e in eqs {
        let v = expand(e.dependent, eqs, &by_dof, &mut memo, &mut Vec::new())?;
        expansions.insert(e.dependent, v);
    }
    let mut spc_value: HashMap<usize, f64> = HashMap::new();
    for &(d, v) in spc {
        if let Some(&i) = by_dof.get(&d) {
            let e = &eqs[i];
            return Err(FemError::Model(format!(
                "{} is constrained by SPC but is dependent in {} {}",
                name(d),
                e.card,
                e.id
            )));
        }
        spc_value.insert(d, v);
    }
    let mut is_dependent = vec![false; n_g];
    for &d in by_dof.keys() {
        is_dependent[d] = true;
    }
    let diag = eliminated_diagonal(n_g, k, &is_dependent, &expansions);
    let max_diag = diag.iter().cloned().fold(0.0, f64::max);
    let mut autospc = Vec::new();
    let mut f_index = vec![u32::MAX; n_g];
    let mut f_dofs = Vec::new();
    for g in 0..n_g {
        if is_dependent[g] || spc_value.contains_key(&g) {
            continue;
        }
        if autospc_on && diag[g].abs() <= 1e-14 * max_diag {
            autospc.push(g);
            continue;
        }
        f_index[g] = f_dofs.len() as u32;
        f_dofs.push(g);
    }
    let mut ptr = Vec::with_capacity(n_g + 1);
    let mut terms = Vec::new();
    let has_enforced = spc_value.values().any(|&v| v != 0.0);
    let mut enforced = if has_enforced {
        vec![0.0; n_g]
    } else {
        Vec::new()
    };
    let mut spc_terms = Vec::new();
    ptr.push(0);
    for g in 0..n_g {
        if let Some(x) = expansions.get(&g) {
            for &(k, c) in x {
                if f_index[k] != u32::MAX {
                    terms.push((f_index[k], c));
                } else {
                    spc_terms.push((g, k, c));
                    if has_enforced {
                        enforced[g] += c * spc_value.get(&k).copied().unwrap_or(0.0);
                    }
                }
            }
        } else if f_index[g] != u32::MAX {
            terms.push((f_index[g], 1.0));
        } else if has_enforced {
            enforced[g] = spc_value.get(&g).copied().unwrap_or(0.0);
        }
        ptr.push(terms.len());
    }
    let mut spc: Vec<(usize, f64)> = spc_value.into_iter().collect();
    spc.sort_by_key(|s| s.0);
    let mut dependent: Vec<usize> = by_dof.keys().copied().collect();
    dependent.sort_unstable();
    Ok(Reduction {
        n_g,
        ptr,
        terms,
        f_dofs,
        spc,
        autospc,
        dependent,
        enforced,
        spc_terms,
    })
}
