//! Lumped mass of every element and concentrated mass, as 6x6 blocks at the grids in the
//! basic frame, in the deck's input units (PARAM WTMASS not applied).
//!
//! Shells lump by rows of the consistent mass matrix (m_i = integral of N_i mu dA), which
//! keeps each element's first moment exact; line elements put half their mass at each end
//! (at the offset points). With PARAM COUPMASS > 0 shells and line elements take their
//! coupled (consistent) mass instead (`add_shell`, `add_line_coupled`). CONM1, CONM2
//! and CMASS2 enter as given, with offsets and frames.

use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3};

use crate::numerics::skew;

use super::assembly::{cbeam_axes, scatter, Triplets};
use super::beam_mass::{self, BeamMass};
use super::dofs::GridFrames;
use super::elements::ElementMatrix;
use super::section;
use super::FemError;
use crate::bdf::cards::shell::{Corners, Pcomp, Pshell};
use crate::bdf::Deck;

/// The mass of a model: a symmetric 6x6 block per grid (about the grid, basic components)
/// and off-diagonal blocks between grids (from CMASS2).
#[derive(Clone, Debug)]
pub struct LumpedMass {
    pub blocks: Vec<Matrix6<f64>>,
    /// (grid a, grid b, block): the a-b block (the b-a block is its transpose).
    pub couplings: Vec<(usize, usize, Matrix6<f64>)>,
    /// Scalar masses on scalar points (CMASS2 with a component-0 end), as g-set triplets in
    /// input units. The grid point weight generator, like NASTRAN's, leaves them out.
    pub scalar: Vec<(usize, usize, f64)>,
}

/// An a-b block of the mass between two grids.
type Coupling = (usize, usize, Matrix6<f64>);

/// The grid blocks and couplings an element adds to.
type MassParts<'a> = (&'a mut [Matrix6<f64>], &'a mut Vec<Coupling>);

/// A point mass `m` with inertia `j` (about itself, basic) at offset `e` from a grid, as the
/// grid's 6x6 block: the rigid link u_p = u_g + theta x e, so T = [I, -skew(e)] and the
/// block is T^T diag(m I, j) T.
pub fn offset_mass(m: f64, e: &Vector3<f64>, j: &Matrix3<f64>) -> Matrix6<f64> {
    let s = skew(e);
    let mut b = Matrix6::zeros();
    b.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * m));
    b.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s * m));
    b.fixed_view_mut::<3, 3>(3, 0).copy_from(&(s * m));
    b.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-s * s * m + j));
    b
}

struct Ctx<'a> {
    deck: &'a Deck,
}

impl Ctx<'_> {
    fn grid(&self, id: u32, card: &'static str, eid: u32) -> Result<usize, FemError> {
        super::grid_of(self.deck, id, card, eid)
    }
    fn pos(&self, g: usize) -> Vector3<f64> {
        self.deck.frames.grid_basic[g]
    }
    /// The displacement (CD) frame axes at grid `g`, columns in basic.
    fn cd_axes(&self, g: usize) -> Matrix3<f64> {
        let grid = &self.deck.grids.items[g];
        let cd = match grid.cd {
            Some(cd) if cd > 0 => cd as u32,
            Some(_) => 0,
            None => self.deck.grdset.as_ref().map_or(0, |s| s.cd),
        };
        match self.deck.frames.get(cd) {
            Some(f) => f.axes_at(&self.pos(g)),
            None => Matrix3::identity(),
        }
    }
    fn axes_of(
        &self,
        cid: u32,
        at: &Vector3<f64>,
        card: &'static str,
        eid: u32,
    ) -> Result<Matrix3<f64>, FemError> {
        self.deck
            .frames
            .get(cid)
            .map(|f| f.axes_at(at))
            .ok_or_else(|| {
                FemError::card(
                    card,
                    eid,
                    format!("coordinate system {cid} is not resolved"),
                )
            })
    }
    fn rho(&self, mid: u32, card: &'static str, id: u32) -> Result<f64, FemError> {
        let d = self.deck;
        if let Some(i) = d.mat1.find(mid, |m| m.mid) {
            return Ok(d.mat1.items[i].rho);
        }
        if let Some(i) = d.mat2.find(mid, |m| m.mid) {
            return Ok(d.mat2.items[i].rho);
        }
        if let Some(i) = d.mat8.find(mid, |m| m.mid) {
            return Ok(d.mat8.items[i].rho);
        }
        Err(FemError::card(
            card,
            id,
            format!("material {mid} is not in the deck"),
        ))
    }
}

/// Mass per unit area and nominal thickness of a shell property.
fn shell_areal(
    ctx: &Ctx,
    pid: u32,
    card: &'static str,
    eid: u32,
) -> Result<(f64, f64, f64), FemError> {
    let d = ctx.deck;
    if let Some(i) = d.pshell.find(pid, |p| p.pid) {
        let p: &Pshell = &d.pshell.items[i];
        let t = p.t.unwrap_or(0.0);
        let rho = match p.mid1.or(p.mid2.filter(|&m| m > 0).map(|m| m as u32)) {
            Some(m) => ctx.rho(m, "PSHELL", pid)?,
            None => 0.0,
        };
        return Ok((rho, t, p.nsm));
    }
    if let Some(i) = d.pcomp.find(pid, |p| p.pid) {
        let p: &Pcomp = &d.pcomp.items[i];
        let mut rt = 0.0;
        for ply in &p.plies {
            rt += ctx.rho(ply.mid, "PCOMP", pid)? * ply.t;
        }
        let t = p.thickness();
        if p.lam.as_deref() == Some("SYM") {
            rt *= 2.0;
        }
        // Returned as an equivalent density over the laminate thickness.
        return Ok((if t > 0.0 { rt / t } else { 0.0 }, t, p.nsm));
    }
    Err(FemError::card(
        card,
        eid,
        format!("property {pid} is not a PSHELL or PCOMP in the deck"),
    ))
}

/// Corner thicknesses of a shell from its TFLAG/Ti and the property's T.
fn corner_t<const N: usize>(t: f64, corners: &Option<Box<Corners<N>>>) -> [f64; N] {
    match corners {
        None => [t; N],
        Some(c) => std::array::from_fn(|k| match (c.t[k], c.tflag) {
            (None, _) => t,
            (Some(v), 1) => v * t,
            (Some(v), _) => v,
        }),
    }
}

/// The consistent mass of a bilinear quad, M_ij = integral of N_i N_j mu dA with mu =
/// rho t + NSM (2 x 2 Gauss), and its unit normal.
fn quad_consistent(
    x: &[Vector3<f64>; 4],
    rho: f64,
    t: &[f64; 4],
    nsm: f64,
) -> ([[f64; 4]; 4], Vector3<f64>) {
    let g = 1.0 / 3f64.sqrt();
    let mut m = [[0.0; 4]; 4];
    let mut normal = Vector3::zeros();
    for (xi, eta) in [(-g, -g), (g, -g), (g, g), (-g, g)] {
        let n = [
            0.25 * (1.0 - xi) * (1.0 - eta),
            0.25 * (1.0 + xi) * (1.0 - eta),
            0.25 * (1.0 + xi) * (1.0 + eta),
            0.25 * (1.0 - xi) * (1.0 + eta),
        ];
        let dxi = (-(1.0 - eta) * x[0] + (1.0 - eta) * x[1] + (1.0 + eta) * x[2]
            - (1.0 + eta) * x[3])
            * 0.25;
        let deta =
            (-(1.0 - xi) * x[0] - (1.0 + xi) * x[1] + (1.0 + xi) * x[2] + (1.0 - xi) * x[3]) * 0.25;
        let c = dxi.cross(&deta);
        let da = c.norm(); // Gauss weight 1
        normal += c;
        let th: f64 = (0..4).map(|k| n[k] * t[k]).sum();
        let mu = rho * th + nsm;
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] += n[i] * n[j] * mu * da;
            }
        }
    }
    (m, normal.normalize())
}

/// The consistent mass of a linear triangle with linear thickness, exactly: integral of
/// N_i N_j N_k dA = A/10, A/30, A/60 for three, two, no equal indices, and of N_i N_j =
/// A (1 + delta_ij) / 12.
fn tria_consistent(
    x: &[Vector3<f64>; 3],
    rho: f64,
    t: &[f64; 3],
    nsm: f64,
) -> ([[f64; 3]; 3], Vector3<f64>) {
    let c = (x[1] - x[0]).cross(&(x[2] - x[0]));
    let area = 0.5 * c.norm();
    let triple = |i: usize, j: usize, k: usize| {
        area * match (i == j, j == k, i == k) {
            (true, true, _) => 1.0 / 10.0,
            (false, false, false) => 1.0 / 60.0,
            _ => 1.0 / 30.0,
        }
    };
    let m = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let thick: f64 = (0..3).map(|k| t[k] * triple(i, j, k)).sum();
            rho * thick + nsm * area * if i == j { 2.0 } else { 1.0 } / 12.0
        })
    });
    (m, c.normalize())
}

/// A shell's mass at its grids, `m` its consistent (coupled) matrix of translational mass
/// at the points offset by `off` from them: lumped by rows, or with COUPMASS as it is. The
/// corners share the offset, so each i-j block is [`offset_mass`] of m_ij.
fn add_shell<const N: usize>(
    mass: MassParts,
    g: &[usize; N],
    m: &[[f64; N]; N],
    off: &Vector3<f64>,
    coupled: bool,
) {
    let (blocks, couplings) = mass;
    for i in 0..N {
        if !coupled {
            add_point(blocks, g[i], m[i].iter().sum(), off);
            continue;
        }
        blocks[g[i]] += offset_mass(m[i][i], off, &Matrix3::zeros());
        for j in i + 1..N {
            couplings.push((g[i], g[j], offset_mass(m[i][j], off, &Matrix3::zeros())));
        }
    }
}

fn add_point(blocks: &mut [Matrix6<f64>], g: usize, m: f64, e: &Vector3<f64>) {
    if m != 0.0 {
        blocks[g] += offset_mass(m, e, &Matrix3::zeros());
    }
}

/// A line element's coupled mass (PARAM COUPMASS > 0), the consistent mass of its
/// interpolation: `m` over the segment from the offset point a = xa + wa to b = xb + wb;
/// axially linear, m/6 [2 1; 1 2]; laterally, for a bar or a beam (`bending`), the cubic
/// Hermite shapes of Euler-Bernoulli bending, m/420 [156 22L 54 -13L; 22L 4L^2 13L -3L^2;
/// 54 13L 156 -22L; -13L -3L^2 -22L 4L^2] over (v_a, rz_a, v_b, rz_b) and likewise in the
/// other plane (w' = -ry), for a rod linear as axially (Przemieniecki, Theory of Matrix
/// Structural Analysis, sections 11.3-11.4). No torsional inertia, as the lumped mass has
/// none. Each end's rigid offset moves it to its grid.
#[allow(clippy::too_many_arguments)]
fn add_line_coupled(
    mass: MassParts,
    ga: usize,
    gb: usize,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    wa: &Vector3<f64>,
    wb: &Vector3<f64>,
    m: f64,
    bending: bool,
) {
    let (blocks, couplings) = mass;
    let d = b - a;
    let l = d.norm();
    if m == 0.0 || l == 0.0 {
        return;
    }
    let e1 = d / l;
    let seed = if e1.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let e2 = (seed - e1 * seed.dot(&e1)).normalize();
    let e3 = e1.cross(&e2);
    // Local order per end: translations along e1, e2, e3, then rotations about them.
    let mut local = nalgebra::SMatrix::<f64, 12, 12>::zeros();
    let linear = |local: &mut nalgebra::SMatrix<f64, 12, 12>, i: usize| {
        local[(i, i)] += m / 3.0;
        local[(i + 6, i + 6)] += m / 3.0;
        local[(i, i + 6)] += m / 6.0;
        local[(i + 6, i)] += m / 6.0;
    };
    linear(&mut local, 0);
    if bending {
        let c = m / 420.0;
        let h = [
            [156.0, 22.0 * l, 54.0, -13.0 * l],
            [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
            [54.0, 13.0 * l, 156.0, -22.0 * l],
            [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
        ];
        // (translation, rotation, sign of the rotation): v with rz, w with -ry.
        for (t, r, sign) in [(1usize, 5usize, 1.0), (2, 4, -1.0)] {
            let dof = [t, r, t + 6, r + 6];
            let sg = [1.0, sign, 1.0, sign];
            for i in 0..4 {
                for j in 0..4 {
                    local[(dof[i], dof[j])] += c * h[i][j] * sg[i] * sg[j];
                }
            }
        }
    } else {
        linear(&mut local, 1);
        linear(&mut local, 2);
    }
    let q = Matrix3::from_columns(&[e1, e2, e3]);
    let mut t = nalgebra::SMatrix::<f64, 12, 12>::zeros();
    for k in 0..4 {
        t.fixed_view_mut::<3, 3>(3 * k, 3 * k)
            .copy_from(&q.transpose());
    }
    // Local from grid motions: rotate to local, after moving each end by its offset.
    t.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-q.transpose() * skew(wa)));
    t.fixed_view_mut::<3, 3>(6, 9)
        .copy_from(&(-q.transpose() * skew(wb)));
    let g = t.transpose() * local * t;
    blocks[ga] += g.fixed_view::<6, 6>(0, 0).into_owned();
    blocks[gb] += g.fixed_view::<6, 6>(6, 6).into_owned();
    couplings.push((ga, gb, g.fixed_view::<6, 6>(0, 6).into_owned()));
}

/// A rod's mass (`mu` per length between grids `ga` and `gb`): half at each end, or with
/// COUPMASS its coupled mass.
fn add_rod(ctx: &Ctx, mass: MassParts, ga: usize, gb: usize, mu: f64, coupled: bool) {
    let (blocks, couplings) = mass;
    let (a, b, z) = (ctx.pos(ga), ctx.pos(gb), Vector3::zeros());
    let m = mu * (b - a).norm();
    if coupled {
        add_line_coupled((blocks, couplings), ga, gb, &a, &b, &z, &z, m, false);
    } else {
        add_point(blocks, ga, 0.5 * m, &z);
        add_point(blocks, gb, 0.5 * m, &z);
    }
}

/// The offset of a bar end in basic components, per OFFT (G: the grid's CD frame, B: basic).
fn bar_offset(
    ctx: &Ctx,
    g: usize,
    w: &[f64; 3],
    frame: char,
    eid: u32,
    card: &'static str,
) -> Result<Vector3<f64>, FemError> {
    let w = Vector3::from(*w);
    if w == Vector3::zeros() {
        return Ok(w);
    }
    match frame {
        'G' => Ok(ctx.cd_axes(g) * w),
        'B' => Ok(w),
        other => Err(FemError::card(
            card,
            eid,
            format!("offsets in frame '{other}' (OFFT) are not supported yet"),
        )),
    }
}

fn offt_chars(offt: Option<&str>) -> (char, char) {
    let s: Vec<char> = offt.unwrap_or("GGG").chars().collect();
    (
        s.get(1).copied().unwrap_or('G'),
        s.get(2).copied().unwrap_or('G'),
    )
}

/// End masses (a, b) of a line element whose mass per length varies linearly between
/// stations: the integrals of (1 - s) mu and s mu over the length (exact per segment).
fn line_end_masses(stations: &[(f64, f64)], length: f64) -> (f64, f64) {
    let (mut ma, mut mb) = (0.0, 0.0);
    for w in stations.windows(2) {
        let ((s0, m0), (s1, m1)) = (w[0], w[1]);
        let h = s1 - s0;
        // integral over [s0, s1] of mu(s) (1 - s) and mu(s) s, mu linear: Simpson is exact.
        let sm = 0.5 * (s0 + s1);
        let mm = 0.5 * (m0 + m1);
        let f = |s: f64, m: f64| (m * (1.0 - s), m * s);
        let (a0, b0) = f(s0, m0);
        let (a1, b1) = f(sm, mm);
        let (a2, b2) = f(s1, m1);
        ma += h / 6.0 * (a0 + 4.0 * a1 + a2);
        mb += h / 6.0 * (b0 + 4.0 * b1 + b2);
    }
    (ma * length, mb * length)
}

/// The mass of every element and concentrated mass of `deck`: lumped, or coupled where
/// PARAM COUPMASS > 0 asks, as NASTRAN forms it.
pub fn lumped_mass(deck: &Deck) -> Result<LumpedMass, FemError> {
    let coupled = deck
        .param("COUPMASS")
        .and_then(crate::bdf::cards::param::Param::real)
        .is_some_and(|v| v > 0.0);
    element_mass(deck, coupled).map_err(|e| e.located(deck))
}

/// The mass of `deck`, lumped whatever PARAM COUPMASS says: every element's mass at its
/// grids, as the reduction's span slices need it (a coupled block would tie grids of two
/// slices).
pub fn lumped_only(deck: &Deck) -> Result<LumpedMass, FemError> {
    element_mass(deck, false).map_err(|e| e.located(deck))
}

fn element_mass(deck: &Deck, coupled: bool) -> Result<LumpedMass, FemError> {
    let ctx = Ctx { deck };
    let n = deck.grids.len();
    let mut blocks = vec![Matrix6::zeros(); n];
    let mut couplings = Vec::new();

    shell_masses(&ctx, &mut blocks, &mut couplings, coupled)?;
    bar_masses(&ctx, &mut blocks, &mut couplings, coupled)?;
    beam_masses(&ctx, &mut blocks, &mut couplings, coupled)?;
    rod_masses(&ctx, &mut blocks, &mut couplings, coupled)?;
    let mut scalar = Vec::new();
    point_masses(&ctx, &mut blocks, &mut couplings, &mut scalar)?;
    Ok(LumpedMass {
        blocks,
        couplings,
        scalar,
    })
}

/// CQUAD4, CTRIA3 and CSHEAR: each shell's consistent mass (its offset along the normal),
/// lumped or coupled.
fn shell_masses(
    ctx: &Ctx,
    blocks: &mut Vec<Matrix6<f64>>,
    couplings: &mut Vec<Coupling>,
    coupled: bool,
) -> Result<(), FemError> {
    let deck = ctx.deck;
    for e in &deck.cquad4.items {
        let (rho, t, nsm) = shell_areal(ctx, e.pid, "CQUAD4", e.eid)?;
        let g: [usize; 4] = [
            ctx.grid(e.nodes[0], "CQUAD4", e.eid)?,
            ctx.grid(e.nodes[1], "CQUAD4", e.eid)?,
            ctx.grid(e.nodes[2], "CQUAD4", e.eid)?,
            ctx.grid(e.nodes[3], "CQUAD4", e.eid)?,
        ];
        let x = g.map(|k| ctx.pos(k));
        let (m, normal) = quad_consistent(&x, rho, &corner_t(t, &e.corners), nsm);
        let off = normal * e.zoffs;
        add_shell((&mut *blocks, &mut *couplings), &g, &m, &off, coupled);
    }
    for e in &deck.ctria3.items {
        let (rho, t, nsm) = shell_areal(ctx, e.pid, "CTRIA3", e.eid)?;
        let g: [usize; 3] = [
            ctx.grid(e.nodes[0], "CTRIA3", e.eid)?,
            ctx.grid(e.nodes[1], "CTRIA3", e.eid)?,
            ctx.grid(e.nodes[2], "CTRIA3", e.eid)?,
        ];
        let x = g.map(|k| ctx.pos(k));
        let (m, normal) = tria_consistent(&x, rho, &corner_t(t, &e.corners), nsm);
        let off = normal * e.zoffs;
        add_shell((&mut *blocks, &mut *couplings), &g, &m, &off, coupled);
    }
    for e in &deck.cshear.items {
        let i = deck.pshear.find(e.pid, |p| p.pid).ok_or_else(|| {
            FemError::card(
                "CSHEAR",
                e.eid,
                format!("PSHEAR {} is not in the deck", e.pid),
            )
        })?;
        let p = &deck.pshear.items[i];
        let rho = ctx.rho(p.mid, "PSHEAR", p.pid)?;
        let g: [usize; 4] = [
            ctx.grid(e.nodes[0], "CSHEAR", e.eid)?,
            ctx.grid(e.nodes[1], "CSHEAR", e.eid)?,
            ctx.grid(e.nodes[2], "CSHEAR", e.eid)?,
            ctx.grid(e.nodes[3], "CSHEAR", e.eid)?,
        ];
        let (m, _) = quad_consistent(&g.map(|k| ctx.pos(k)), rho, &[p.t; 4], p.nsm);
        add_shell(
            (&mut *blocks, &mut *couplings),
            &g,
            &m,
            &Vector3::zeros(),
            coupled,
        );
    }
    Ok(())
}

/// CBAR: the section's mass per length (PBAR or PBARL) and its NSM, at the offset ends,
/// lumped half and half or coupled.
fn bar_masses(
    ctx: &Ctx,
    blocks: &mut Vec<Matrix6<f64>>,
    couplings: &mut Vec<Coupling>,
    coupled: bool,
) -> Result<(), FemError> {
    let deck = ctx.deck;
    let bar_pid = deck.baror.as_ref().and_then(|b| b.pid);
    let bar_offt = deck.baror.as_ref().and_then(|b| b.offt.clone());
    for e in &deck.cbar.items {
        let pid = e.pid.or(bar_pid).unwrap_or(e.eid);
        let mu = if let Some(i) = deck.pbar.find(pid, |p| p.pid) {
            let p = &deck.pbar.items[i];
            ctx.rho(p.mid, "PBAR", pid)? * p.a + p.nsm
        } else if let Some(i) = deck.pbarl.find(pid, |p| p.pid) {
            let p = &deck.pbarl.items[i];
            let a = section::area(&p.kind, &p.dims).map_err(|m| FemError::card("PBARL", pid, m))?;
            ctx.rho(p.mid, "PBARL", pid)? * a + p.nsm
        } else {
            return Err(FemError::card(
                "CBAR",
                e.eid,
                format!("property {pid} is not a PBAR or PBARL in the deck"),
            ));
        };
        let (ga, gb) = (
            ctx.grid(e.ga, "CBAR", e.eid)?,
            ctx.grid(e.gb, "CBAR", e.eid)?,
        );
        let (fa, fb) = offt_chars(e.offt.as_deref().or(bar_offt.as_deref()));
        let wa = bar_offset(ctx, ga, &e.wa, fa, e.eid, "CBAR")?;
        let wb = bar_offset(ctx, gb, &e.wb, fb, e.eid, "CBAR")?;
        let length = ((ctx.pos(gb) + wb) - (ctx.pos(ga) + wa)).norm();
        if coupled {
            let (a, b) = (ctx.pos(ga) + wa, ctx.pos(gb) + wb);
            let mass = (blocks.as_mut_slice(), &mut *couplings);
            add_line_coupled(mass, ga, gb, &a, &b, &wa, &wb, mu * length, true);
        } else {
            add_point(blocks, ga, 0.5 * mu * length, &wa);
            add_point(blocks, gb, 0.5 * mu * length, &wb);
        }
    }
    Ok(())
}

/// CBEAM: the structural and non-structural mass per length (PBEAM, PBEAML or PBAR), each
/// on its own line of centres off the axis, and NSI about x.
fn beam_masses(
    ctx: &Ctx,
    blocks: &mut Vec<Matrix6<f64>>,
    couplings: &mut Vec<Coupling>,
    coupled: bool,
) -> Result<(), FemError> {
    let deck = ctx.deck;
    let beam_pid = deck.beamor.as_ref().and_then(|b| b.pid);
    let mut frames = None;
    for e in &deck.cbeam.items {
        let pid = e.pid.or(beam_pid).unwrap_or(e.eid);
        let layout = if let Some(i) = deck.pbeam.find(pid, |p| p.pid) {
            let p = &deck.pbeam.items[i];
            beam_mass::of_pbeam(ctx.rho(p.mid, "PBEAM", pid)?, p)
        } else if let Some(i) = deck.pbeaml.find(pid, |p| p.pid) {
            let p = &deck.pbeaml.items[i];
            beam_mass::of_pbeaml(ctx.rho(p.mid, "PBEAML", pid)?, p)
                .map_err(|m| FemError::card("PBEAML", pid, m))?
        } else if let Some(i) = deck.pbar.find(pid, |p| p.pid) {
            let p = &deck.pbar.items[i];
            let mu = ctx.rho(p.mid, "PBAR", pid)? * p.a;
            BeamMass {
                structural: vec![(0.0, mu), (1.0, mu)],
                nonstructural: vec![(0.0, p.nsm), (1.0, p.nsm)],
                structural_at: [[0.0; 2]; 2],
                nonstructural_at: [[0.0; 2]; 2],
                nsi: [0.0; 2],
            }
        } else {
            return Err(FemError::card(
                "CBEAM",
                e.eid,
                format!("property {pid} is not a PBEAM or PBEAML in the deck"),
            ));
        };
        let (ga, gb) = (
            ctx.grid(e.ga, "CBEAM", e.eid)?,
            ctx.grid(e.gb, "CBEAM", e.eid)?,
        );
        let offt = match &e.offt_bit {
            Some(crate::bdf::cards::line::OfftOrBit::Offt(s)) => Some(s.as_str()),
            _ => None,
        };
        let (fa, fb) = offt_chars(offt);
        let wa = bar_offset(ctx, ga, &e.wa, fa, e.eid, "CBEAM")?;
        let wb = bar_offset(ctx, gb, &e.wb, fb, e.eid, "CBEAM")?;
        let (a, b) = (ctx.pos(ga) + wa, ctx.pos(gb) + wb);
        let length = (b - a).norm();
        let (sa, sb) = line_end_masses(&layout.structural, length);
        let (na, nb) = line_end_masses(&layout.nonstructural, length);
        // Each part on its own line of centres, rigidly offset from the grids (a tapered
        // beam's coupled mass taken as a uniform one of the same total).
        let axes = if layout.off_axis() {
            cbeam_axes(deck, frames.get_or_insert_with(|| GridFrames::new(deck)), e)?
        } else {
            Matrix3::identity() // no offsets to turn
        };
        let (x, y, z) = (
            axes.row(0).transpose(),
            axes.row(1).transpose(),
            axes.row(2).transpose(),
        );
        let basic = |p: [f64; 2]| y * p[0] + z * p[1];
        let parts = [
            (sa, sb, layout.structural_at),
            (na, nb, layout.nonstructural_at),
        ];
        for (ma, mb, at) in parts {
            let (ra, rb) = (basic(at[0]), basic(at[1]));
            if coupled {
                let mass = (blocks.as_mut_slice(), &mut *couplings);
                let (oa, ob) = (wa + ra, wb + rb);
                add_line_coupled(mass, ga, gb, &(a + ra), &(b + rb), &oa, &ob, ma + mb, true);
            } else {
                add_point(blocks, ga, ma, &(wa + ra));
                add_point(blocks, gb, mb, &(wb + rb));
            }
        }
        // NSI turns with the section, about x: lumped by its moments like the mass.
        let (ja, jb) = line_end_masses(&[(0.0, layout.nsi[0]), (1.0, layout.nsi[1])], length);
        let xx = x * x.transpose();
        for (g, j) in [(ga, ja), (gb, jb)] {
            let mut r = blocks[g].fixed_view_mut::<3, 3>(3, 3);
            r += xx * j;
        }
    }
    Ok(())
}

/// CROD and CONROD: the mass per length (and NSM) lumped or coupled.
fn rod_masses(
    ctx: &Ctx,
    blocks: &mut Vec<Matrix6<f64>>,
    couplings: &mut Vec<Coupling>,
    coupled: bool,
) -> Result<(), FemError> {
    let deck = ctx.deck;
    for e in &deck.crod.items {
        let i = deck.prod.find(e.pid, |p| p.pid).ok_or_else(|| {
            FemError::card("CROD", e.eid, format!("PROD {} is not in the deck", e.pid))
        })?;
        let p = &deck.prod.items[i];
        let mu = ctx.rho(p.mid, "PROD", p.pid)? * p.a + p.nsm;
        let (ga, gb) = (
            ctx.grid(e.nodes[0], "CROD", e.eid)?,
            ctx.grid(e.nodes[1], "CROD", e.eid)?,
        );
        add_rod(ctx, (&mut *blocks, &mut *couplings), ga, gb, mu, coupled);
    }
    for e in &deck.conrod.items {
        let mu = ctx.rho(e.mid, "CONROD", e.eid)? * e.a + e.nsm;
        let (ga, gb) = (
            ctx.grid(e.nodes[0], "CONROD", e.eid)?,
            ctx.grid(e.nodes[1], "CONROD", e.eid)?,
        );
        add_rod(ctx, (&mut *blocks, &mut *couplings), ga, gb, mu, coupled);
    }
    Ok(())
}

/// CONM2, CONM1 and CMASS2: point masses at their offsets, and scalar masses (those on
/// scalar points into `scalar`).
fn point_masses(
    ctx: &Ctx,
    blocks: &mut [Matrix6<f64>],
    couplings: &mut Vec<Coupling>,
    scalar: &mut Vec<(usize, usize, f64)>,
) -> Result<(), FemError> {
    let deck = ctx.deck;
    for c in &deck.conm2.items {
        let g = ctx.grid(c.g, "CONM2", c.eid)?;
        let x = Vector3::from(c.x);
        // CID = -1: X is the mass centre in basic and the inertia is in basic.
        let (offset, axes) = if c.cid == -1 {
            (x - ctx.pos(g), Matrix3::identity())
        } else {
            let axes = ctx.axes_of(c.cid as u32, &ctx.pos(g), "CONM2", c.eid)?;
            (axes * x, axes)
        };
        let [i11, i21, i22, i31, i32, i33] = c.inertia;
        // QRG CONM2: the products enter the mass matrix with a minus sign.
        let j = Matrix3::new(i11, -i21, -i31, -i21, i22, -i32, -i31, -i32, i33);
        blocks[g] += offset_mass(c.mass, &offset, &(axes * j * axes.transpose()));
    }
    for c in &deck.conm1.items {
        let g = ctx.grid(c.g, "CONM1", c.eid)?;
        let axes = ctx.axes_of(c.cid, &ctx.pos(g), "CONM1", c.eid)?;
        let m = c.matrix();
        let local = Matrix6::from_fn(|i, j| m[i][j]);
        let mut t = Matrix6::zeros();
        t.fixed_view_mut::<3, 3>(0, 0).copy_from(&axes);
        t.fixed_view_mut::<3, 3>(3, 3).copy_from(&axes);
        blocks[g] += t * local * t.transpose();
    }
    for c in &deck.cmass2.items {
        if c.ends.iter().flatten().any(|e| e.component == 0) {
            // On a scalar point: straight into the g-set.
            let ends = &c.ends;
            super::elements::spring::scalar_element(deck, ends, c.mass, "CMASS2", c.eid, scalar)?;
            continue;
        }
        // A scalar mass on component C of a grid's CD frame: m v v^T, coupled when two ends.
        let mut ends = Vec::new();
        for end in c.ends.iter().flatten() {
            let g = ctx.grid(end.grid, "CMASS2", c.eid)?;
            let axes = ctx.cd_axes(g);
            let k = (end.component - 1) as usize;
            let mut v = nalgebra::Vector6::zeros();
            let dir = axes.column(k % 3).into_owned();
            v.fixed_rows_mut::<3>(if k < 3 { 0 } else { 3 })
                .copy_from(&dir);
            ends.push((g, v));
        }
        for (g, v) in &ends {
            blocks[*g] += v * v.transpose() * c.mass;
        }
        if let [(ga, va), (gb, vb)] = ends.as_slice() {
            couplings.push((*ga, *gb, -(va * vb.transpose()) * c.mass));
        }
    }
    Ok(())
}

/// The g-set mass triplets in mass units (PARAM WTMASS applied).
pub fn mass_triplets(lumped: &LumpedMass, frames: &GridFrames, wtmass: f64) -> Triplets {
    let mut out = Vec::new();
    for (g, b) in lumped.blocks.iter().enumerate() {
        if b.iter().all(|&v| v == 0.0) {
            continue;
        }
        let e = ElementMatrix {
            grids: vec![g],
            k: DMatrix::from_fn(6, 6, |i, j| b[(i, j)] * wtmass),
        };
        scatter(&e, frames, &mut out);
    }
    out.extend(lumped.scalar.iter().map(|&(i, j, v)| (i, j, v * wtmass)));
    for (a, b, c) in &lumped.couplings {
        let mut k = DMatrix::zeros(12, 12);
        k.view_mut((0, 6), (6, 6)).copy_from(&(c * wtmass));
        k.view_mut((6, 0), (6, 6))
            .copy_from(&(c.transpose() * wtmass));
        scatter(
            &ElementMatrix {
                grids: vec![*a, *b],
                k,
            },
            frames,
            &mut out,
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_sum_lumping_keeps_the_first_moment() {
        // A trapezoid: the lumped masses' centroid is the area centroid, not the corners' mean.
        let x = [
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(4.0, 0.0, 0.0),
            Vector3::new(3.0, 2.0, 0.0),
            Vector3::new(1.0, 2.0, 0.0),
        ];
        let (c, _) = quad_consistent(&x, 1.0, &[1.0; 4], 0.0);
        let m: [f64; 4] = std::array::from_fn(|i| c[i].iter().sum());
        let total: f64 = m.iter().sum();
        assert!((total - 6.0).abs() < 1e-12); // area (4 + 2) / 2 x 2
        let cy: f64 = (0..4).map(|k| m[k] * x[k].y).sum::<f64>() / total;
        // trapezoid centroid height: h (b1 + 2 b2) / 3 (b1 + b2) = 2 (4 + 4) / 18 = 8/9
        assert!((cy - 8.0 / 9.0).abs() < 1e-12, "{cy}");
    }

    #[test]
    fn the_triangle_consistent_mass_sums_to_the_lumped_rows() {
        // Thickness 1, 2, 3 at the corners of a unit right triangle (area 1/2), NSM 0.3:
        // row i of the lumped mass is rho (A/12) sum_j t_j (1 + delta_ij) + NSM A / 3.
        let x = [Vector3::zeros(), Vector3::x(), Vector3::y()];
        let t = [1.0, 2.0, 3.0];
        let (c, _) = tria_consistent(&x, 2.0, &t, 0.3);
        for i in 0..3 {
            let row: f64 = c[i].iter().sum();
            let want = 2.0 * 0.5 / 12.0 * (6.0 + t[i]) + 0.3 * 0.5 / 3.0;
            assert!((row - want).abs() < 1e-14, "{row} {want}");
            for (j, row) in c.iter().enumerate() {
                assert_eq!(c[i][j], row[i]);
            }
        }
    }

    #[test]
    fn offset_mass_is_a_rigid_body_mass() {
        // A point mass 2 at (1, 2, 3) from the grid: rotation about z at the grid moves it
        // with velocity (-2, 1, 0) per unit rate; the kinetic energy gives I_zz = m (1 + 4).
        let b = offset_mass(2.0, &Vector3::new(1.0, 2.0, 3.0), &Matrix3::zeros());
        assert!((b[(5, 5)] - 10.0).abs() < 1e-12);
        assert!((b[(3, 4)] + 2.0 * 1.0 * 2.0).abs() < 1e-12); // -m x y
        assert!((b - b.transpose()).norm() < 1e-12);
    }

    #[test]
    fn a_tapered_line_lumps_by_its_moments() {
        // mu from 1 to 3 over unit length: total 2, first moment about a = 7/6.
        let (ma, mb) = line_end_masses(&[(0.0, 1.0), (1.0, 3.0)], 1.0);
        assert!((ma + mb - 2.0).abs() < 1e-12);
        assert!((mb - 7.0 / 6.0).abs() < 1e-12);
    }
}
