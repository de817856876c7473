//! The tip of a member: what carries the unit tip loads into the built-up structure and reads
//! the tip's motion back (docs/method.md, "The tip"). The reduction's stiffness cases and the
//! validation's tip loads both go through one [`Tip`], so that a reduction that passes is
//! validated under the same loading.
//!
//! Unless the recipe chooses (`tip = ...`, `tip_grid = N`), the first of these that the deck
//! has:
//! 1. its rigid tip: RBE2s (or RBARs) with all six components, grouped by independent grid,
//!    tying three or more of the member's structural grids at its end; loaded at the
//!    independent grid;
//! 2. its RBE3 whose reference grid stands at the axis end: a spider over the RBE3's grids
//!    with its weights (what loading its reference grid does in NASTRAN);
//! 3. the end plane: the member's load-carrying grids at the structure's end, within a tenth
//!    of the local element width, when they fix a rigid motion well;
//! 4. the tip region: the load-carrying grids within one local element width of the end,
//!    RBE3-weighted, then every structural grid there if those are still degenerate.
//!
//! A single end plane can hold only a plate's edge (collinear grids) or only a rib; load
//! introduction disturbs the elements nearest the tip either way (St Venant: about one
//! section depth), so the reduction flags its end elements.

use std::collections::BTreeMap;

use nalgebra::{Vector3, Vector6};
use serde::Serialize;

use super::elements::for_each_element;
use super::interpolation::{RigidFit, ILL_CONDITIONED};
use super::recipe::TipChoice;
use super::ReferenceAxis;
use crate::bdf::Deck;
use crate::fem::solve::Assembled;

/// Adds the forces `f` (basic) on `grids` to the g-set load vector `v` (CD components).
pub fn add_grid_forces(v: &mut [f64], a: &Assembled, grids: &[usize], f: &[Vector3<f64>]) {
    for (fi, &g) in f.iter().zip(grids) {
        let local = a.frames.axes(g).transpose() * fi;
        for c in 0..3 {
            v[6 * g + c] += local[c];
        }
    }
}

/// What a tip is, for the report.
#[derive(Clone, Debug, Serialize, PartialEq)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum TipKind {
    /// The grid the recipe names, loaded directly.
    Grid { grid: u32 },
    /// The deck's rigid tip, loaded at its independent grid.
    Rigid {
        card: &'static str,
        eid: u32,
        grid: u32,
    },
    /// The deck's RBE3 at the axis end, as a spider over its grids.
    Rbe3 { eid: u32 },
    /// The end plane at this station.
    Plane { station: f64 },
    /// The region between these stations.
    Region { from: f64, to: f64 },
}

/// How the loads reach the grids.
#[derive(Clone, Debug)]
enum Loading {
    /// All six components of one grid, the load moved to it by statics.
    Grid(usize),
    /// Translations of several grids, spread as an RBE3 spider (see [`RigidFit::spread`]).
    Spider(Vec<usize>, Box<RigidFit>),
}

/// A member's tip: where its tip loads act and how they enter the structure.
#[derive(Clone, Debug)]
pub struct Tip {
    /// The tip node, at the axis end: the loads act here and the motion is read here.
    pub point: Vector3<f64>,
    pub kind: TipKind,
    /// How many of the member's structural grids the tip ties or spreads over.
    pub grids: usize,
    /// Why the tip is not the first choice (a degenerate end plane, say), for the report.
    pub note: Option<String>,
    loading: Loading,
}

impl Tip {
    /// The g-set load vector (CD components) of the load `p` = (F, M) at the tip node.
    pub fn load_vector(&self, deck: &Deck, a: &Assembled, p: &Vector6<f64>) -> Vec<f64> {
        let mut v = vec![0.0; crate::fem::dofs::n_dofs(deck)];
        let x = &deck.frames.grid_basic;
        match &self.loading {
            Loading::Grid(g) => {
                let f: Vector3<f64> = p.fixed_rows::<3>(0).into_owned();
                let m = p.fixed_rows::<3>(3) + (self.point - x[*g]).cross(&f);
                let axes = a.frames.axes(*g).transpose();
                let (fl, ml) = (axes * f, axes * m);
                for c in 0..3 {
                    v[6 * g + c] += fl[c];
                    v[6 * g + 3 + c] += ml[c];
                }
            }
            Loading::Spider(grids, fit) => add_grid_forces(&mut v, a, grids, &fit.spread(p)),
        }
        v
    }

    /// The tip node's (u, theta) in basic from a g-set solution (CD components), read
    /// through the same grids that carry the load.
    pub fn motion(&self, deck: &Deck, a: &Assembled, u_g: &[f64]) -> Vector6<f64> {
        let at = |g: usize, c: usize| {
            a.frames.axes(g) * Vector3::new(u_g[6 * g + c], u_g[6 * g + c + 1], u_g[6 * g + c + 2])
        };
        match &self.loading {
            Loading::Grid(g) => {
                let (u, th) = (at(*g, 0), at(*g, 3));
                let ut = u + th.cross(&(self.point - deck.frames.grid_basic[*g]));
                Vector6::new(ut.x, ut.y, ut.z, th.x, th.y, th.z)
            }
            Loading::Spider(grids, fit) => {
                let u: Vec<Vector3<f64>> = grids.iter().map(|&g| at(g, 0)).collect();
                fit.motion(&u)
            }
        }
    }

    /// The grids the tip's motion is read from with their weights, where the tip spreads its
    /// loads over grids (an end plane, a region, an RBE3); none where one grid carries them.
    pub fn reading(&self) -> Option<Vec<(usize, f64)>> {
        match &self.loading {
            Loading::Grid(_) => None,
            Loading::Spider(grids, fit) => Some(
                grids
                    .iter()
                    .copied()
                    .zip(fit.weights().iter().copied())
                    .collect(),
            ),
        }
    }

    /// The grids the tip loads act on (deck indices).
    pub fn loaded_grids(&self) -> Vec<usize> {
        match &self.loading {
            Loading::Grid(g) => vec![*g],
            Loading::Spider(grids, _) => grids.clone(),
        }
    }

    /// One line for the report: what carries the tip loads.
    pub fn describe(&self) -> String {
        let what = match &self.kind {
            TipKind::Grid { grid } => format!("grid {grid}, as the recipe names it"),
            TipKind::Rigid { card, eid, grid } => {
                format!("the deck's rigid tip, {card} {eid}, loaded at its independent grid {grid}")
            }
            TipKind::Rbe3 { eid } => format!("the deck's RBE3 {eid} at the axis end"),
            TipKind::Plane { station } => {
                format!("the end plane at station {station:.6}")
            }
            TipKind::Region { from, to } => {
                format!("the tip region from station {from:.6} to {to:.6}")
            }
        };
        let note = self
            .note
            .as_ref()
            .map_or(String::new(), |n| format!(" ({n})"));
        format!("{what}, {} structural grids{note}", self.grids)
    }
}

/// Which grids stand in a member's structure: `structural` for a grid of any element, and
/// `carries` for one that carries load along `axis` (of a shell not normal to it, or of a
/// bar, beam, rod or spring). A rib's or bulkhead's interior grids carry nothing along the
/// axis: loading them bends the rib plate out of its plane and spoils the stiffness far
/// along the span (box_beam: EA off by a factor 3 at 250 mm from the tip with them, within
/// 1% without).
pub struct GridRoles {
    pub structural: Vec<bool>,
    pub carries: Vec<bool>,
}

impl GridRoles {
    pub fn of(deck: &Deck, axis: &ReferenceAxis) -> GridRoles {
        let x = &deck.frames.grid_basic;
        // A rib stands in a cutting plane, whichever way the planes are cut.
        let e1 = axis.cut;
        let mut structural = vec![false; x.len()];
        let mut carries = vec![false; x.len()];
        for_each_element(deck, |_, _, nodes| {
            let g: Vec<usize> = nodes.iter().filter_map(|&n| deck.grid_index(n)).collect();
            let along = if g.len() >= 3 {
                let n = (x[g[1]] - x[g[0]]).cross(&(x[g[g.len() - 1]] - x[g[0]]));
                n.norm() > 0.0 && n.normalize().dot(&e1).abs() < 0.9
            } else {
                true
            };
            for k in g {
                structural[k] = true;
                carries[k] |= along;
            }
        });
        GridRoles {
            structural,
            carries,
        }
    }
}

/// The typical extent along the axis of the member's elements near station `at` (the median
/// of those whose grids reach within a fifth of the length of it), or of all its elements;
/// extents under 1e-4 of the length (ribs, scattered by the deck's printed digits) do not
/// count.
pub(crate) fn local_width(deck: &Deck, axis: &ReferenceAxis, owned: &[bool], at: f64) -> f64 {
    let l = axis.length();
    let x = &deck.frames.grid_basic;
    let mut near = Vec::new();
    let mut all = Vec::new();
    for_each_element(deck, |_, _, nodes| {
        let s: Vec<f64> = nodes
            .iter()
            .filter_map(|&n| deck.grid_index(n))
            .filter(|&g| owned[g])
            .map(|g| axis.station(&x[g]))
            .collect();
        if s.len() < 2 {
            return;
        }
        let (lo, hi) = s
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        if hi - lo > 1e-4 * l {
            all.push(hi - lo);
            if hi >= at - 0.2 * l && lo <= at + 0.2 * l {
                near.push(hi - lo);
            }
        }
    });
    let pick = if near.is_empty() { &mut all } else { &mut near };
    if pick.is_empty() {
        return 0.02 * l;
    }
    pick.sort_by(f64::total_cmp);
    pick[pick.len() / 2]
}

/// Rigid elements with all six components, grouped by independent grid: (card, first eid,
/// independent grid index, every grid of the group).
fn rigid_groups(deck: &Deck) -> Vec<(&'static str, u32, usize, Vec<usize>)> {
    let full = |c: crate::bdf::cards::Components| (1..=6).all(|k| c.contains(k));
    let mut groups: BTreeMap<usize, (&'static str, u32, Vec<usize>)> = BTreeMap::new();
    let mut add = |card: &'static str, eid: u32, indep: u32, dep: &[u32]| {
        let Some(gi) = deck.grid_index(indep) else {
            return;
        };
        let e = groups.entry(gi).or_insert((card, eid, vec![gi]));
        e.2.extend(dep.iter().filter_map(|&n| deck.grid_index(n)));
    };
    for e in deck.rbe2.items.iter().filter(|e| full(e.cm)) {
        add("RBE2", e.eid, e.gn, &e.gm);
    }
    for e in &deck.rbar.items {
        if full(e.cna) && full(e.cmb) {
            add("RBAR", e.eid, e.ga, &[e.gb]);
        } else if full(e.cnb) && full(e.cma) {
            add("RBAR", e.eid, e.gb, &[e.ga]);
        }
    }
    groups
        .into_iter()
        .map(|(g, (card, eid, mut grids))| {
            grids.sort_unstable();
            grids.dedup();
            (card, eid, g, grids)
        })
        .collect()
}

/// What the tip finder needs of the member.
pub struct TipRequest<'a> {
    pub axis: &'a ReferenceAxis,
    /// The grids the member owns (a rigid tip or RBE3 is judged by these).
    pub owned: &'a [bool],
    /// The grids that feed its interpolation (the plane and the region are made of these).
    pub selected: &'a [bool],
    pub choice: TipChoice,
    pub grid: Option<u32>,
}

/// The member's tip, as `req.choice` asks (see the module's doc for `Auto`). The error says
/// what was looked for, where, what was found and what to do.
pub fn find_tip(deck: &Deck, req: &TipRequest) -> Result<Tip, String> {
    let axis = req.axis;
    let x = &deck.frames.grid_basic;
    let l = axis.length();
    if let Some(id) = req.grid {
        let g = deck
            .grid_index(id)
            .ok_or_else(|| format!("tip_grid {id} is not a grid of the deck"))?;
        return Ok(Tip {
            point: axis.end,
            kind: TipKind::Grid { grid: id },
            grids: 1,
            note: None,
            loading: Loading::Grid(g),
        });
    }
    let roles = GridRoles::of(deck, axis);
    let s: Vec<f64> = x.iter().map(|p| axis.station(p)).collect();
    // The structure's end: its last load-carrying grid at or before the axis end (within
    // a tenth of an element), so that a rod reaching past the end does not move the plane.
    let provisional = local_width(deck, axis, req.owned, l);
    let reach = l + 0.1 * provisional;
    let end = (0..x.len())
        .filter(|&g| req.selected[g] && roles.carries[g] && s[g] <= reach)
        .map(|g| s[g])
        .fold(f64::NAN, f64::max);
    if end.is_nan() {
        let any = req.selected.iter().filter(|&&k| k).count();
        return Err(if any == 0 {
            "the member's selection (pids, eids, band) picks no grid: check the ids and the band against the deck".to_string()
        } else {
            format!("none of the {any} selected grids belongs to an element that carries load along the axis at or before its end (station {l:.6}): check the axis's direction and its ends")
        });
    }
    let w = local_width(deck, axis, req.owned, end);
    let search = Search {
        deck,
        req,
        roles,
        s,
        end,
        w,
        tol: 0.1 * w,
    };
    let wants = |c: TipChoice| req.choice == c || req.choice == TipChoice::Auto;
    let mut notes: Vec<String> = Vec::new();
    if wants(TipChoice::Rigid) {
        if let Some(tip) = search.rigid()? {
            return Ok(tip);
        }
    }
    if wants(TipChoice::Rbe3) {
        if let Some(tip) = search.rbe3(&mut notes)? {
            return Ok(tip);
        }
    }
    let plane = search.plane_grids();
    if wants(TipChoice::Plane) {
        if let Some(tip) = search.plane(&plane, &mut notes)? {
            return Ok(tip);
        }
    }
    search.region(&plane, notes)
}

/// What the tip finder has found of the member's end: every grid's role and station, the
/// structure's end station, the element width there and the tolerance it gives.
struct Search<'a> {
    deck: &'a Deck,
    req: &'a TipRequest<'a>,
    roles: GridRoles,
    s: Vec<f64>,
    end: f64,
    w: f64,
    tol: f64,
}

impl Search<'_> {
    fn count(&self, gs: &[usize]) -> usize {
        gs.iter().filter(|&&g| self.roles.structural[g]).count()
    }

    /// A spider at the axis end over `grids` with `weights`, refused where they lie nearly
    /// on a line.
    fn spider(
        &self,
        grids: Vec<usize>,
        weights: Vec<f64>,
    ) -> Result<(Vec<usize>, Box<RigidFit>), String> {
        let x = &self.deck.frames.grid_basic;
        let fit = RigidFit::weighted(
            self.req.axis.end,
            grids.iter().map(|&g| x[g]).collect(),
            weights,
        )?;
        if fit.condition() > ILL_CONDITIONED {
            return Err(format!(
                "its {} grids lie nearly on a line (condition {:.1e})",
                grids.len(),
                fit.condition()
            ));
        }
        Ok((grids, Box::new(fit)))
    }

    fn spider_tip(&self, kind: TipKind, notes: &[String], spider: SpiderFit) -> Tip {
        let (grids, fit) = spider;
        Tip {
            point: self.req.axis.end,
            kind,
            grids: self.count(&grids),
            note: (!notes.is_empty()).then(|| notes.join("; ")),
            loading: Loading::Spider(grids, fit),
        }
    }

    /// The deck's rigid element (RBE2, RBAR on all six) that ties the most of the member's
    /// structural grids at its end, loaded at its independent grid.
    fn rigid(&self) -> Result<Option<Tip>, String> {
        let (s, end, w) = (&self.s, self.end, self.w);
        let best = rigid_groups(self.deck)
            .into_iter()
            .filter_map(|(card, eid, gi, grids)| {
                let mine: Vec<usize> = grids
                    .iter()
                    .copied()
                    .filter(|&g| self.req.owned[g] && self.roles.structural[g])
                    .collect();
                let at_end = mine.len() >= 3
                    && mine.iter().all(|&g| s[g] >= end - 2.0 * w)
                    && mine.iter().any(|&g| (s[g] - end).abs() <= self.tol);
                at_end.then_some((card, eid, gi, mine.len()))
            })
            .max_by_key(|c| c.3);
        if let Some((card, eid, gi, n)) = best {
            return Ok(Some(Tip {
                point: self.req.axis.end,
                kind: TipKind::Rigid {
                    card,
                    eid,
                    grid: self.deck.grids.items[gi].id,
                },
                grids: n,
                note: None,
                loading: Loading::Grid(gi),
            }));
        }
        if self.req.choice == TipChoice::Rigid {
            return Err(format!("tip = \"rigid\": no RBE2 or RBAR with all six components ties three or more of the member's structural grids at its end (station {end:.6}, within {:.4})", 2.0 * w));
        }
        Ok(None)
    }

    /// The deck's RBE3 whose reference grid stands at the axis end, as a spider over its
    /// translation groups with their weights.
    fn rbe3(&self, notes: &mut Vec<String>) -> Result<Option<Tip>, String> {
        let (deck, xt) = (self.deck, self.req.axis.end);
        let x = &deck.frames.grid_basic;
        let l = self.req.axis.length();
        let near = deck.rbe3.items.iter().find(|e| {
            deck.grid_index(e.refgrid)
                .is_some_and(|g| (x[g] - xt).norm() <= self.tol + 1e-6 * l)
        });
        let Some(e) = near else {
            if self.req.choice == TipChoice::Rbe3 {
                return Err(format!("tip = \"rbe3\": no RBE3 of the deck has its reference grid at the axis end ({:.6}, {:.6}, {:.6})", xt.x, xt.y, xt.z));
            }
            return Ok(None);
        };
        let mut grids = Vec::new();
        let mut weights = Vec::new();
        for grp in e
            .groups
            .iter()
            .filter(|g| (1..=3).any(|c| g.components.contains(c)))
        {
            for g in grp.grids.iter().filter_map(|&n| deck.grid_index(n)) {
                grids.push(g);
                weights.push(grp.weight);
            }
        }
        match self.spider(grids, weights) {
            Ok(fit) => Ok(Some(self.spider_tip(
                TipKind::Rbe3 { eid: e.eid },
                &[],
                fit,
            ))),
            Err(m) if self.req.choice == TipChoice::Rbe3 => {
                Err(format!("tip = \"rbe3\": RBE3 {}: {m}", e.eid))
            }
            Err(m) => {
                notes.push(format!("RBE3 {} at the axis end: {m}", e.eid));
                Ok(None)
            }
        }
    }

    /// The load-carrying selected grids in the end plane.
    fn plane_grids(&self) -> Vec<usize> {
        (0..self.s.len())
            .filter(|&g| {
                self.req.selected[g]
                    && self.roles.carries[g]
                    && (self.s[g] - self.end).abs() <= self.tol
            })
            .collect()
    }

    /// The end plane's load-carrying grids as a spider.
    fn plane(&self, plane: &[usize], notes: &mut Vec<String>) -> Result<Option<Tip>, String> {
        let (end, n) = (self.end, plane.len());
        match self.spider(plane.to_vec(), vec![1.0; n]) {
            Ok(fit) => Ok(Some(self.spider_tip(
                TipKind::Plane { station: end },
                notes,
                fit,
            ))),
            Err(m) if self.req.choice == TipChoice::Plane => Err(format!(
                "tip = \"plane\": the end plane at station {end:.6} holds {n} load-carrying grids ({}), and {m}: use tip = \"region\", name a tip_grid, or add a rigid tip to the deck",
                grid_list(self.deck, plane)
            )),
            Err(m) => {
                notes.push(format!("the end plane at station {end:.6}: {m}"));
                Ok(None)
            }
        }
    }

    /// The region one element width deep, everything outboard of it included: its
    /// load-carrying grids, or every structural grid where those alone are degenerate.
    fn region(&self, plane: &[usize], mut notes: Vec<String>) -> Result<Tip, String> {
        let (s, end, tol) = (&self.s, self.end, self.tol);
        let from = end - self.w;
        let zone = |g: usize| self.req.selected[g] && s[g] >= from - tol;
        let carrying: Vec<usize> = (0..s.len())
            .filter(|&g| zone(g) && self.roles.carries[g])
            .collect();
        let any: Vec<usize> = (0..s.len())
            .filter(|&g| zone(g) && self.roles.structural[g])
            .collect();
        let to = any.iter().map(|&g| s[g]).fold(end, f64::max);
        let mut last = String::new();
        for (grids, which) in [(carrying, "load-carrying"), (any, "structural")] {
            let n = grids.len();
            match self.spider(grids.clone(), vec![1.0; n]) {
                Ok(fit) => {
                    if which == "structural" {
                        notes.push("the load-carrying grids alone are degenerate: every structural grid of the region".into());
                    }
                    return Ok(self.spider_tip(TipKind::Region { from, to }, &notes, fit));
                }
                Err(m) => {
                    last = format!(
                        "its {n} {which} grids ({}): {m}",
                        grid_list(self.deck, &grids)
                    )
                }
            }
        }
        Err(format!(
            "no tip can carry the tip loads: the end plane at station {end:.6} holds {} load-carrying grids, and the region from station {from:.6} to the end, {last}{}; name a tip_grid, add a rigid tip (RBE2) to the deck, or widen the selection",
            plane.len(),
            if notes.is_empty() { String::new() } else { format!(" ({})", notes.join("; ")) }
        ))
    }
}

/// A spider's grids and its fit.
type SpiderFit = (Vec<usize>, Box<RigidFit>);

/// Up to eight grid ids, for messages.
fn grid_list(deck: &Deck, grids: &[usize]) -> String {
    let ids: Vec<String> = grids
        .iter()
        .take(8)
        .map(|&g| deck.grids.items[g].id.to_string())
        .collect();
    if grids.is_empty() {
        "none".into()
    } else if grids.len() > 8 {
        format!("grids {}, ...", ids.join(", "))
    } else {
        format!("grids {}", ids.join(", "))
    }
}
