//! Assembly of the g-set stiffness and mass (global CD-frame components, six per grid) as
//! triplets, from element matrices in the basic frame.

use nalgebra::{DMatrix, Matrix3, Vector3};
use rayon::prelude::*;

use super::dofs::GridFrames;
use super::elements::bar::{bar_axes, bar_stiffness, BarSection};
use super::elements::rod::rod_stiffness;
use super::elements::shear_panel::shear_panel_stiffness;
use super::elements::shell;
use super::elements::spring::{bush, scalar_element, scalar_spring};
use super::elements::ElementMatrix;
use super::{section, FemError};
use crate::bdf::cards::line::BarOrientation;
use crate::bdf::Deck;
use crate::numerics::skew;

/// (row, column, value) of a g-set matrix; duplicates add up.
pub type Triplets = Vec<(usize, usize, f64)>;

/// Scatters an element matrix (basic) into global CD-frame triplets.
pub(crate) fn scatter(e: &ElementMatrix, frames: &GridFrames, out: &mut Triplets) {
    let n = e.grids.len();
    // K_cd = T^T K T, T = diag over grids of diag(R, R).
    let rotated;
    let k = if e.grids.iter().any(|&g| frames.cd[g].is_some()) {
        let mut t = DMatrix::identity(6 * n, 6 * n);
        for (b, &g) in e.grids.iter().enumerate() {
            if let Some(t6) = frames.t6(g) {
                t.view_mut((6 * b, 6 * b), (6, 6)).copy_from(&t6);
            }
        }
        rotated = t.transpose() * &e.k * &t;
        &rotated
    } else {
        &e.k
    };
    for (a, &ga) in e.grids.iter().enumerate() {
        for (b, &gb) in e.grids.iter().enumerate() {
            for i in 0..6 {
                for j in 0..6 {
                    let v = k[(6 * a + i, 6 * b + j)];
                    if v != 0.0 {
                        out.push((6 * ga + i, 6 * gb + j, v));
                    }
                }
            }
        }
    }
}

struct Lookup<'a> {
    deck: &'a Deck,
}

impl Lookup<'_> {
    fn grid(&self, id: u32, card: &'static str, eid: u32) -> Result<usize, FemError> {
        super::grid_of(self.deck, id, card, eid)
    }
    fn pos(&self, g: usize) -> Vector3<f64> {
        self.deck.frames.grid_basic[g]
    }
    /// (E, G, NU) of an isotropic material.
    fn mat1(&self, mid: u32, card: &'static str, id: u32) -> Result<(f64, f64, f64), FemError> {
        let i =
            self.deck.mat1.find(mid, |m| m.mid).ok_or_else(|| {
                FemError::card(card, id, format!("MAT1 {mid} is not in the deck"))
            })?;
        Ok(self.deck.mat1.items[i].constants())
    }
}

/// A constant section of a PBARL or PBEAML shape: its constants ([`section::constants`]),
/// shear-rigid.
fn shape_section(
    l: &Lookup,
    card: &'static str,
    pid: u32,
    mid: u32,
    kind: &str,
    dims: &[f64],
) -> Result<BarSection, FemError> {
    let (e, g, _) = l.mat1(mid, card, pid)?;
    let c = section::constants(kind, dims).map_err(|m| FemError::card(card, pid, m))?;
    Ok(BarSection {
        e,
        g,
        a: c.a,
        i1: c.i1,
        i2: c.i2,
        i12: c.i12,
        j: c.j,
        k1: None,
        k2: None,
        taper: vec![],
        neutral_axis: [[0.0; 2]; 2],
    })
}

/// A tapered beam's stations must run from X/XB = 0 to 1 in increasing order, with positive
/// A, I1, I2 and J at each.
fn check_stations(card: &'static str, pid: u32, taper: &[[f64; 6]]) -> Result<(), FemError> {
    let ends_ok = taper[0][0] == 0.0 && taper[taper.len() - 1][0] == 1.0;
    if !ends_ok || taper.windows(2).any(|w| w[1][0] <= w[0][0]) {
        return Err(FemError::card(
            card,
            pid,
            "the stations must run from X/XB = 0 to 1 in increasing order",
        ));
    }
    if taper.iter().any(|t| t[1..5].iter().any(|v| *v <= 0.0)) {
        return Err(FemError::card(
            card,
            pid,
            "a tapered beam needs positive A, I1, I2 and J at every station",
        ));
    }
    Ok(())
}

/// Section constants of a PBAR, a PBEAM, or a PBARL or constant PBEAML of the shapes whose
/// constants are known ([`section::constants`]).
fn bar_section(l: &Lookup, pid: u32, eid: u32, card: &'static str) -> Result<BarSection, FemError> {
    let d = l.deck;
    if let Some(i) = d.pbar.find(pid, |p| p.pid) {
        let p = &d.pbar.items[i];
        if p.i1 * p.i2 - p.i12 * p.i12 <= 0.0 && p.i12 != 0.0 {
            return Err(FemError::card(
                "PBAR",
                pid,
                format!(
                    "I1 I2 - I12^2 must be positive (I1 {}, I2 {}, I12 {})",
                    p.i1, p.i2, p.i12
                ),
            ));
        }
        let (e, g, _) = l.mat1(p.mid, "PBAR", pid)?;
        // "K1 and K2 are ignored if I12 > 0.0" (QRG PBAR, remark 4): no shear flexibility
        // for an unsymmetric section.
        let shear = |k: Option<f64>| if p.i12 != 0.0 { None } else { k };
        return Ok(BarSection {
            e,
            g,
            a: p.a,
            i1: p.i1,
            i2: p.i2,
            i12: p.i12,
            j: p.j,
            k1: shear(p.k1),
            k2: shear(p.k2),
            taper: vec![],
            neutral_axis: [[0.0; 2]; 2],
        });
    }
    if let Some(i) = d.pbarl.find(pid, |p| p.pid) {
        let p = &d.pbarl.items[i];
        return shape_section(l, "PBARL", pid, p.mid, &p.kind, &p.dims);
    }
    if let Some(i) = d.pbeaml.find(pid, |p| p.pid) {
        let p = &d.pbeaml.items[i];
        // PBEAML places the element axis at the section's shear centre and offsets the
        // neutral axis to the centroid (QRG PBEAML, remark 5): from the end stations.
        let na = |s: &crate::bdf::cards::line::BeamlStation| {
            section::neutral_axis(&p.kind, &s.dims).map_err(|m| FemError::card("PBEAML", pid, m))
        };
        let neutral_axis = [na(&p.stations[0])?, na(&p.stations[p.stations.len() - 1])?];
        let first = &p.stations[0].dims;
        let mut sec = shape_section(l, "PBEAML", pid, p.mid, &p.kind, first)?;
        sec.neutral_axis = neutral_axis;
        // A tapered PBEAML is the PBEAM of its stations' constants, as NASTRAN converts it
        // (QRG PBEAML: an equivalent PBEAM is derived).
        if p.stations.iter().any(|s| &s.dims != first) {
            for s in &p.stations {
                let c = section::constants(&p.kind, &s.dims)
                    .map_err(|m| FemError::card("PBEAML", pid, m))?;
                sec.taper.push([s.x_xb, c.a, c.i1, c.i2, c.j, c.i12]);
            }
            check_stations("PBEAML", pid, &sec.taper)?;
        }
        return Ok(sec);
    }
    if let Some(i) = d.pbeam.find(pid, |p| p.pid) {
        return pbeam_section(l, &d.pbeam.items[i], pid);
    }
    Err(FemError::card(
        card,
        eid,
        format!("property {pid} is not a PBAR, PBARL or PBEAM in the deck"),
    ))
}

/// A PBEAM's section: end A's constants, the stations where it tapers (linear between
/// them), K1 and K2 where positive, and the neutral axis at both ends.
fn pbeam_section(
    l: &Lookup,
    p: &crate::bdf::cards::line::Pbeam,
    pid: u32,
) -> Result<BarSection, FemError> {
    let a = &p.stations[0];
    let same = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
    let uniform = p.stations.iter().all(|s| {
        same(s.a, a.a)
            && same(s.i1, a.i1)
            && same(s.i2, a.i2)
            && same(s.j, a.j)
            && same(s.i12, a.i12)
    });
    // A tapered beam: its stations from end A (x/XB = 0) to end B (1), constants linear
    // between them.
    let mut taper = Vec::new();
    if !uniform {
        taper = p
            .stations
            .iter()
            .map(|s| [s.x_xb, s.a, s.i1, s.i2, s.j, s.i12])
            .collect();
        check_stations("PBEAM", pid, &taper)?;
        if p.tail[2] != 0.0 || p.tail[3] != 0.0 {
            return Err(FemError::card(
                "PBEAM",
                pid,
                "the shear relief of a tapered beam (S1, S2) is not supported yet",
            ));
        }
    }
    if p.stations
        .iter()
        .any(|s| s.i12 != 0.0 && s.i1 * s.i2 - s.i12 * s.i12 <= 0.0)
    {
        return Err(FemError::card(
            "PBEAM",
            pid,
            "I1 I2 - I12^2 must be positive at every station",
        ));
    }
    let (e, g, _) = l.mat1(p.mid, "PBEAM", pid)?;
    let k = |v: f64| if v > 0.0 { Some(v) } else { None };
    Ok(BarSection {
        e,
        g,
        a: a.a,
        i1: a.i1,
        i2: a.i2,
        i12: a.i12,
        j: a.j,
        k1: k(p.tail[0]),
        k2: k(p.tail[1]),
        taper,
        // N1(A), N2(A), N1(B), N2(B).
        neutral_axis: [[p.tail[12], p.tail[13]], [p.tail[14], p.tail[15]]],
    })
}

/// The orientation vector of a bar in basic: X in GA's CD frame (OFFT 'G', the default) or
/// basic ('B'), or toward G0.
fn orientation(
    l: &Lookup,
    frames: &GridFrames,
    ga: usize,
    o: Option<BarOrientation>,
    offt: Option<&str>,
    card: &'static str,
    eid: u32,
) -> Result<Vector3<f64>, FemError> {
    match o {
        Some(BarOrientation::G0(g0)) => Ok(l.pos(l.grid(g0, card, eid)?) - l.pos(ga)),
        Some(BarOrientation::Vector(v)) => {
            let v = Vector3::from(v);
            match offt.and_then(|s| s.chars().next()).unwrap_or('G') {
                'B' => Ok(v),
                _ => Ok(frames.axes(ga) * v),
            }
        }
        None => Err(FemError::card(card, eid, "has no orientation vector")),
    }
}

fn end_offset(
    frames: &GridFrames,
    g: usize,
    w: &[f64; 3],
    c: char,
    card: &'static str,
    eid: u32,
) -> Result<Vector3<f64>, FemError> {
    let w = Vector3::from(*w);
    match c {
        _ if w == Vector3::zeros() => Ok(w),
        'G' => Ok(frames.axes(g) * w),
        'B' => Ok(w),
        other => Err(FemError::card(
            card,
            eid,
            format!("offsets in frame '{other}' are not supported yet"),
        )),
    }
}

/// What CBAR and CBEAM share: the ends, orientation, offsets and pins.
struct LineEnds<'a> {
    eid: u32,
    ga: u32,
    gb: u32,
    orientation: Option<BarOrientation>,
    offt: Option<&'a str>,
    pins: (crate::bdf::cards::Components, crate::bdf::cards::Components),
    wa: [f64; 3],
    wb: [f64; 3],
}

/// The grid indices, orientation vector and end offsets (basic) of a CBAR or CBEAM.
struct LineGeometry {
    ga: usize,
    gb: usize,
    v: Vector3<f64>,
    wa: Vector3<f64>,
    wb: Vector3<f64>,
}

fn line_geometry(
    l: &Lookup,
    frames: &GridFrames,
    card: &'static str,
    e: &LineEnds,
) -> Result<LineGeometry, FemError> {
    let (ga, gb) = (l.grid(e.ga, card, e.eid)?, l.grid(e.gb, card, e.eid)?);
    let v = orientation(l, frames, ga, e.orientation, e.offt, card, e.eid)?;
    // OFFT: orientation, end A and end B frames, 'G' (the grid's CD) by default.
    let chars: Vec<char> = e.offt.unwrap_or("GGG").chars().collect();
    let frame = |k: usize| chars.get(k).copied().unwrap_or('G');
    let wa = end_offset(frames, ga, &e.wa, frame(1), card, e.eid)?;
    let wb = end_offset(frames, gb, &e.wb, frame(2), card, e.eid)?;
    Ok(LineGeometry { ga, gb, v, wa, wb })
}

/// The stiffness of a CBAR or a constant-section CBEAM with property `pid`.
fn line_element(
    l: &Lookup,
    frames: &GridFrames,
    card: &'static str,
    pid: u32,
    e: &LineEnds,
) -> Result<ElementMatrix, FemError> {
    let s = bar_section(l, pid, e.eid, card)?;
    let LineGeometry { ga, gb, v, wa, wb } = line_geometry(l, frames, card, e)?;
    bar_stiffness([ga, gb], &l.pos(ga), &l.pos(gb), &wa, &wb, &v, &s, e.pins)
        .map_err(|m| FemError::card(card, e.eid, m))
}

/// A CBEAM's ends, with BEAMOR's defaults, and its property id.
fn cbeam_ends<'a>(deck: &Deck, e: &'a crate::bdf::cards::line::Cbeam) -> (u32, LineEnds<'a>) {
    let pid = e
        .pid
        .or(deck.beamor.as_ref().and_then(|b| b.pid))
        .unwrap_or(e.eid);
    let offt = match &e.offt_bit {
        Some(crate::bdf::cards::line::OfftOrBit::Offt(s)) => Some(s.as_str()),
        _ => None,
    };
    let ends = LineEnds {
        eid: e.eid,
        ga: e.ga,
        gb: e.gb,
        orientation: e
            .orientation
            .or(deck.beamor.as_ref().and_then(|b| b.orientation)),
        offt,
        pins: (e.pa, e.pb),
        wa: e.wa,
        wb: e.wb,
    };
    (pid, ends)
}

/// A CBEAM's element axes (rows x, y, z in basic), as its stiffness takes them; for the
/// mass, whose centres of gravity PBEAM and PBEAML give in these axes.
pub fn cbeam_axes(
    deck: &Deck,
    frames: &GridFrames,
    e: &crate::bdf::cards::line::Cbeam,
) -> Result<Matrix3<f64>, FemError> {
    let l = Lookup { deck };
    let (_, ends) = cbeam_ends(deck, e);
    let LineGeometry { ga, gb, v, wa, wb } = line_geometry(&l, frames, "CBEAM", &ends)?;
    bar_axes(&(l.pos(ga) + wa), &(l.pos(gb) + wb), &v).ok_or_else(|| {
        FemError::card(
            "CBEAM",
            e.eid,
            "the orientation vector is parallel to the beam",
        )
    })
}

/// A CBAR's or CBEAM's stiffness at its grids (basic), with its card and id.
pub struct LineStiffness {
    pub card: &'static str,
    pub eid: u32,
    /// GA's and GB's indices in the deck's grid table.
    pub ga: usize,
    pub gb: usize,
    /// 12 x 12 over GA's and GB's six components.
    pub k: ElementMatrix,
}

impl LineStiffness {
    /// The element `eid` of `card` whose stiffness over its two grids is `k`.
    pub fn of(card: &'static str, eid: u32, k: ElementMatrix) -> Self {
        LineStiffness {
            card,
            eid,
            ga: k.grids[0],
            gb: k.grids[1],
            k,
        }
    }
}

/// Every CBAR's and CBEAM's stiffness, in that order.
pub fn line_elements(deck: &Deck, frames: &GridFrames) -> Result<Vec<LineStiffness>, FemError> {
    let l = Lookup { deck };
    let mut out = Vec::new();
    let bar_or = deck.baror.as_ref().and_then(|b| b.orientation);
    let bar_offt = deck.baror.as_ref().and_then(|b| b.offt.clone());
    for e in &deck.cbar.items {
        let pid = e
            .pid
            .or(deck.baror.as_ref().and_then(|b| b.pid))
            .unwrap_or(e.eid);
        let ends = LineEnds {
            eid: e.eid,
            ga: e.ga,
            gb: e.gb,
            orientation: e.orientation.or(bar_or),
            offt: e.offt.as_deref().or(bar_offt.as_deref()),
            pins: (e.pa, e.pb),
            wa: e.wa,
            wb: e.wb,
        };
        out.push(LineStiffness::of(
            "CBAR",
            e.eid,
            line_element(&l, frames, "CBAR", pid, &ends)?,
        ));
    }
    for e in &deck.cbeam.items {
        if e.sa.is_some() || e.sb.is_some() {
            return Err(FemError::card(
                "CBEAM",
                e.eid,
                "warping (the scalar points SA, SB and PBEAM's CW) is not supported yet",
            ));
        }
        let (pid, ends) = cbeam_ends(deck, e);
        out.push(LineStiffness::of(
            "CBEAM",
            e.eid,
            line_element(&l, frames, "CBEAM", pid, &ends)?,
        ));
    }
    Ok(out)
}

/// Every element's stiffness matrix (basic frame).
pub fn element_matrices(deck: &Deck, frames: &GridFrames) -> Result<Vec<ElementMatrix>, FemError> {
    let l = Lookup { deck };
    let mut out = Vec::new();
    out.extend(shell::shell_matrices(deck)?);
    out.extend(line_elements(deck, frames)?.into_iter().map(|l| l.k));
    for e in &deck.crod.items {
        let i = deck.prod.find(e.pid, |p| p.pid).ok_or_else(|| {
            FemError::card("CROD", e.eid, format!("PROD {} is not in the deck", e.pid))
        })?;
        let p = &deck.prod.items[i];
        let (em, g, _) = l.mat1(p.mid, "PROD", p.pid)?;
        let (ga, gb) = (
            l.grid(e.nodes[0], "CROD", e.eid)?,
            l.grid(e.nodes[1], "CROD", e.eid)?,
        );
        out.push(
            rod_stiffness([ga, gb], &l.pos(ga), &l.pos(gb), em * p.a, g * p.j)
                .map_err(|m| FemError::card("CROD", e.eid, m))?,
        );
    }
    for e in &deck.conrod.items {
        let (em, g, _) = l.mat1(e.mid, "CONROD", e.eid)?;
        let (ga, gb) = (
            l.grid(e.nodes[0], "CONROD", e.eid)?,
            l.grid(e.nodes[1], "CONROD", e.eid)?,
        );
        out.push(
            rod_stiffness([ga, gb], &l.pos(ga), &l.pos(gb), em * e.a, g * e.j)
                .map_err(|m| FemError::card("CONROD", e.eid, m))?,
        );
    }
    let scalar_ends = |ends: &[Option<crate::bdf::cards::spring::ScalarEnd>; 2],
                       card: &'static str,
                       eid: u32|
     -> Result<Vec<(usize, Vector3<f64>, bool)>, FemError> {
        let mut v = Vec::new();
        for end in ends.iter().flatten() {
            let g = l.grid(end.grid, card, eid)?;
            let k = (end.component - 1) as usize;
            v.push((g, frames.axes(g).column(k % 3).into_owned(), k >= 3));
        }
        Ok(v)
    };
    for e in &deck.celas1.items {
        if touches_scalar_point(&e.ends) {
            continue; // in scalar_springs
        }
        let ends = scalar_ends(&e.ends, "CELAS1", e.eid)?;
        out.push(scalar_spring(&ends, pelas_k(deck, e)?));
    }
    for e in deck
        .celas2
        .items
        .iter()
        .filter(|e| !touches_scalar_point(&e.ends))
    {
        let ends = scalar_ends(&e.ends, "CELAS2", e.eid)?;
        out.push(scalar_spring(&ends, e.k));
    }
    out.extend(bush_matrices(&l, frames)?);
    out.extend(shear_panel_matrices(&l)?);
    Ok(out)
}

/// CBUSH springs: the PBUSH stiffness in the element's axes (CID, or x along GA-GB and y
/// from the orientation vector), at S along GA-GB, rigidly tied to both grids.
fn bush_matrices(l: &Lookup, frames: &GridFrames) -> Result<Vec<ElementMatrix>, FemError> {
    let mut out = Vec::new();
    for e in &l.deck.cbush.items {
        let i = l.deck.pbush.find(e.pid, |p| p.pid).ok_or_else(|| {
            FemError::card(
                "CBUSH",
                e.eid,
                format!("PBUSH {} is not in the deck", e.pid),
            )
        })?;
        let k = l.deck.pbush.items[i].k;
        let ga = l.grid(e.ga, "CBUSH", e.eid)?;
        let gb = match e.gb {
            Some(g) => Some(l.grid(g, "CBUSH", e.eid)?),
            None => None,
        };
        let xa = l.pos(ga);
        let xb = gb.map(|g| l.pos(g));
        // Element axes: CID when given; else x along GA-GB and y from the orientation vector
        // (QRG CBUSH); a zero-length bush without CID uses the basic axes.
        let axes: Matrix3<f64> = if let Some(cid) = e.cid {
            let f = l.deck.frames.get(cid).ok_or_else(|| {
                FemError::card("CBUSH", e.eid, format!("CID {cid} is not resolved"))
            })?;
            f.axes_at(&xa).transpose()
        } else {
            match (xb, e.orientation) {
                (Some(xb), Some(o)) if (xb - xa).norm() > 1e-4 => {
                    let v = orientation(l, frames, ga, Some(o), None, "CBUSH", e.eid)?;
                    super::elements::bar::bar_axes(&xa, &xb, &v).ok_or_else(|| {
                        FemError::card(
                            "CBUSH",
                            e.eid,
                            "the orientation vector is parallel to GA-GB",
                        )
                    })?
                }
                _ => Matrix3::identity(),
            }
        };
        let grids: Vec<usize> = std::iter::once(ga).chain(gb).collect();
        let mut m = bush(&grids, &axes, &k);
        // The spring sits at S along GA-GB (OCID = -1), rigidly tied to both grids.
        if let Some(xb) = xb {
            let p = xa + (xb - xa) * e.s;
            if (xb - xa).norm() > 0.0 {
                let mut o = DMatrix::identity(12, 12);
                o.view_mut((0, 3), (3, 3)).copy_from(&(-skew(&(p - xa))));
                o.view_mut((6, 9), (3, 3)).copy_from(&(-skew(&(p - xb))));
                m.k = o.transpose() * &m.k * o;
            }
        }
        out.push(m);
    }
    Ok(out)
}

/// CSHEAR panels: the shear panel and, where PSHEAR's F1 or F2 make its edges effective in
/// extension, rods on them.
fn shear_panel_matrices(l: &Lookup) -> Result<Vec<ElementMatrix>, FemError> {
    let mut out = Vec::new();
    for e in &l.deck.cshear.items {
        let i = l.deck.pshear.find(e.pid, |p| p.pid).ok_or_else(|| {
            FemError::card(
                "CSHEAR",
                e.eid,
                format!("PSHEAR {} is not in the deck", e.pid),
            )
        })?;
        let p = &l.deck.pshear.items[i];
        let (em, g, _) = l.mat1(p.mid, "PSHEAR", p.pid)?;
        let mut grids = [0usize; 4];
        for (k, &n) in e.nodes.iter().enumerate() {
            grids[k] = l.grid(n, "CSHEAR", e.eid)?;
        }
        let x = grids.map(|g| l.pos(g));
        out.push(
            shear_panel_stiffness(grids, &x, g * p.t)
                .map_err(|m| FemError::card("CSHEAR", e.eid, m))?,
        );
        // Extensional effectiveness (QRG PSHEAR): rods on the edges, 1-2 and 3-4 for F1,
        // 2-3 and 1-4 for F2, each of area F T PA / (L_a + L_b) for F <= 1.01 (PA the panel
        // area, half the cross product of the diagonals; F = 1 makes the panel fully
        // effective that way), else 0.5 F T^2 (an effective width of F T / 2 of skin).
        let pa = 0.5 * (x[2] - x[0]).cross(&(x[3] - x[1])).norm();
        let edge = |a: usize, b: usize| (x[b] - x[a]).norm();
        for (f, pair) in [(p.f1, [(0, 1), (2, 3)]), (p.f2, [(1, 2), (3, 0)])] {
            if f == 0.0 {
                continue;
            }
            let area = if f <= 1.01 {
                f * p.t * pa / (edge(pair[0].0, pair[0].1) + edge(pair[1].0, pair[1].1))
            } else {
                0.5 * f * p.t * p.t
            };
            for (a, b) in pair {
                out.push(
                    rod_stiffness([grids[a], grids[b]], &x[a], &x[b], em * area, 0.0)
                        .map_err(|m| FemError::card("CSHEAR", e.eid, m))?,
                );
            }
        }
    }
    Ok(out)
}

/// The g-set stiffness triplets.
/// The stiffness of a CELAS1, from its PELAS.
fn pelas_k(deck: &Deck, e: &crate::bdf::cards::spring::Celas1) -> Result<f64, FemError> {
    let i = deck.pelas.find(e.pid, |p| p.pid).ok_or_else(|| {
        FemError::card(
            "CELAS1",
            e.eid,
            format!("PELAS {} is not in the deck", e.pid),
        )
    })?;
    Ok(deck.pelas.items[i].k)
}

/// Whether a scalar element's ends include a scalar point (component 0).
fn touches_scalar_point(ends: &[Option<crate::bdf::cards::spring::ScalarEnd>; 2]) -> bool {
    ends.iter().flatten().any(|e| e.component == 0)
}

/// The springs (CELAS1, CELAS2) with a scalar point at an end, straight into g-set
/// triplets: k between the two degrees of freedom, or to ground when one end is blank. A
/// grid's end is a component of its CD frame, as the g-set's is, so nothing turns.
fn scalar_springs(deck: &Deck) -> Result<Triplets, FemError> {
    let mut out = Vec::new();
    for e in deck
        .celas1
        .items
        .iter()
        .filter(|e| touches_scalar_point(&e.ends))
    {
        scalar_element(deck, &e.ends, pelas_k(deck, e)?, "CELAS1", e.eid, &mut out)?;
    }
    for e in deck
        .celas2
        .items
        .iter()
        .filter(|e| touches_scalar_point(&e.ends))
    {
        scalar_element(deck, &e.ends, e.k, "CELAS2", e.eid, &mut out)?;
    }
    Ok(out)
}

pub fn stiffness(deck: &Deck, frames: &GridFrames) -> Result<Triplets, FemError> {
    let scalar = scalar_springs(deck)?;
    let elements = element_matrices(deck, frames)?;
    let parts: Vec<Triplets> = elements
        .par_chunks(256)
        .map(|chunk| {
            let mut t = Vec::with_capacity(chunk.iter().map(|e| e.k.len()).sum());
            for e in chunk {
                scatter(e, frames, &mut t);
            }
            t
        })
        .collect();
    let mut t = parts.concat();
    t.extend(scalar);
    super::elements::general::general_elements(deck, &mut t)?;
    Ok(t)
}
