//! A member reduced to beam form for one node count: the stiffness of its elements, the
//! inertia of its slices, and the checks the dissertation's Section 2.3 asks of them.

use nalgebra::{Matrix6, Vector3};

use super::inertia::{element_slices, inertia_of};
use super::interpolation::{NodeFit, ILL_CONDITIONED};
use super::node_grid::NodeGrid;
use super::reading::{
    closest_spacing, crowded, element_width, node_grids, planes_fell_back, NodeReading,
};
use super::recipe::RootChoice;
use super::recipe::{Interpolation, MassForm, MemberRecipe, SectionForm};
use super::ribs::{lean_advice, rib_lean};
use super::root::{root_spring, HostNode, RootSpring};
use super::selection::interpolated_grids;
use super::slices::grid_slices;
use super::stiffness::{
    node_fits, readings_agree, section_stiffness, solve_tip_cases, ElementStiffness, NodeFits,
    TipCases,
};
use super::tip::{find_tip, Tip, TipRequest};
use super::whole_section::{RigidShear, Summary, WholeSection, RIGID_SHEAR};
use super::{Layout, ReferenceAxis};
use crate::bdf::Deck;
use crate::beam::element::element_flexibility;
use crate::fem::mass::LumpedMass;
use crate::fem::solve::Assembled;
use crate::fem::FemError;
use crate::numerics::positive_definite_scaled;
use fem2beam_converters::beam_model::{
    BeamModel, Constraint, Element, LumpedInertia, Member, Node,
};
use fem2beam_converters::Header;

/// A reduced member with its warnings.
pub struct ReducedMember {
    pub member: Member,
    /// How its nodes read the structure (`Sections`, `Slice` or `Rbe3`).
    pub interpolation: Interpolation,
    pub stiffness: Vec<ElementStiffness>,
    /// What each node read, for the report.
    pub readings: Vec<NodeRead>,
    /// The root's spring where the built-up root is not rigid (see [`super::root`]).
    pub root: Option<RootSpring>,
    /// The member the recipe attaches its root to (`attach`).
    pub attach: Option<String>,
    /// Each node's grids and fit.
    pub fits: NodeFits,
    pub warnings: Vec<String>,
    /// A mounted part's body (see [`super::mount`]): one node on its host, not a beam.
    pub mounted: bool,
}

/// What one reference node read: how many grids (the planes either side, its slice or its
/// RBE3), the stations they span, and the scaled condition of its fit.
#[derive(Clone, Debug, serde::Serialize)]
pub struct NodeRead {
    pub node: u32,
    pub station: f64,
    pub grids: usize,
    pub from: f64,
    pub to: f64,
    pub condition: f64,
}

/// How far from the member's median a measured shear stiffness may lie before it is taken
/// for noise.
const SHEAR_SPREAD: f64 = 3.0;

/// Sets aside each direction's measured shear stiffnesses that lie beyond [`SHEAR_SPREAD`]
/// times the member's median of that direction, as noise of the small difference they are
/// (a section's shear stiffness varies smoothly: the webs' area, G A, follows the depth).
/// Returns (element, direction, value, median) for each one set aside.
fn reject_shear_outliers(stiffness: &mut [ElementStiffness]) -> Vec<(usize, usize, f64, f64)> {
    let mut out = Vec::new();
    for d in 0..2 {
        let mut measured: Vec<f64> = stiffness.iter().filter_map(|e| e.shear[d]).collect();
        if measured.len() < 3 {
            continue;
        }
        measured.sort_by(f64::total_cmp);
        let median = measured[measured.len() / 2];
        for (k, e) in stiffness.iter_mut().enumerate() {
            if let Some(ga) = e.shear[d] {
                if ga > SHEAR_SPREAD * median || ga < median / SHEAR_SPREAD {
                    e.shear[d] = None;
                    out.push((k, d, ga, median));
                }
            }
        }
    }
    out
}

/// The shear stiffness along direction `d` (0: e2, 1: e3) for element `k`, which measured none
/// there: linear in station between the
/// nearest elements either side that did (the nearest one beyond the last). Where bending
/// dominates, the shear strain is a fraction of a percent of the chord slope and the section
/// rotation it is the difference of (swept_wing, inboard: 0.8%), and comes out of either sign;
/// the section's shear stiffness varies smoothly along the span, so its neighbours' is the
/// better estimate than a shear-rigid element, which stiffens the in-plane bending modes.
fn filled_shear(stiffness: &[ElementStiffness], k: usize, d: usize) -> Option<f64> {
    let before = stiffness[..k].iter().rev().find(|e| e.shear[d].is_some());
    let after = stiffness[k + 1..].iter().find(|e| e.shear[d].is_some());
    let at = stiffness[k].station;
    match (before, after) {
        (Some(a), Some(b)) => {
            let (ga, gb) = (a.shear[d]?, b.shear[d]?);
            let t = (at - a.station) / (b.station - a.station);
            Some(ga + t * (gb - ga))
        }
        (Some(e), None) | (None, Some(e)) => e.shear[d],
        (None, None) => None,
    }
}

/// Where nodes stand between sections and the sections are too close for their
/// interpolation to leave the shear strain readable, replaces each direction's shear
/// stiffness by the one measured from section to section, interpolated in station. A node's
/// translation between two sections is exact for a constant curvature and errs by about
/// kappa' h^3 under a linearly varying moment (h the sections' spacing), so the chord slope
/// errs by about kappa' h^2 = V h^2 / EI, against the shear strain V / GA: the interpolation
/// swamps the shear where h^2 GA / EI > 1 (measured on the bays). On the plate-spar sample
/// (h = 50 mm, h^2 GA3 / EI = 60) nodes 37 mm apart measured GA3 of 2.5e3 to 1.6e4 where the
/// rib bays measure 1.2e5; on swept_wing's box (h = 100 mm, under 1) the elements' own
/// measurement is the better one. GA is a property of the section: where the elements
/// cannot read it, the bays can. Leaves the stiffness as it is when the sections cannot be
/// read as nodes.
fn shear_from_sections(
    deck: &Deck,
    a: &Assembled,
    m: &MemberRecipe,
    axis: &ReferenceAxis,
    reading: &NodeReading,
    tips: &TipCases,
    stiffness: &mut [ElementStiffness],
) -> Vec<usize> {
    let l = axis.length();
    let Some(mut at) = super::reading::section_stations(deck, axis, &reading.grids) else {
        return Vec::new();
    };
    // A section within a thousandth of the length of an end makes a bay of no length (a
    // tip plane a rounding away from the axis end), whose strains are noise.
    at.retain(|&s| s > 1e-3 * l && s < l * (1.0 - 1e-3));
    at.insert(0, 0.0);
    at.push(l);
    let measured = (|| {
        let bays = m.axis(&Layout::Stations(at)).ok()?;
        let (grids, _) = node_grids(deck, &bays, reading).ok()?;
        let fits = node_fits(deck, &bays, &grids).ok()?;
        section_stiffness(a, &bays, &fits, tips).ok()
    })();
    let Some(mut bays) = measured else {
        return Vec::new();
    };
    reject_shear_outliers(&mut bays);
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied()
    };
    let mut replaced = Vec::new();
    // GA along e2 goes with in-plane bending (k44), along e3 with out-of-plane (k33).
    for (d, bending) in [(0, 3), (1, 2)] {
        let known: Vec<(f64, f64)> = bays
            .iter()
            .filter_map(|b| b.shear[d].map(|g| (b.station, g)))
            .collect();
        let ratio = (|| {
            let ga = median(known.iter().map(|k| k.1).collect())?;
            // The bending stiffness with the other loads held, 1 / (K^-1)_bb: the section's
            // own, whatever the axis's offset from its tension centre.
            let ei = median(
                bays.iter()
                    .filter_map(|b| b.k.try_inverse().map(|c| 1.0 / c[(bending, bending)]))
                    .filter(|ei| ei.is_finite() && *ei > 0.0)
                    .collect(),
            )?;
            let h = median(bays.iter().map(|b| b.length).collect())?;
            Some(h * h * ga / ei)
        })();
        if ratio.is_some_and(|r| r > 1.0) {
            for el in stiffness.iter_mut() {
                el.shear[d] = interpolate(&known, el.station);
            }
            replaced.push(d);
        }
    }
    replaced
}

/// The piecewise-linear interpolant of `points` (increasing stations) at `s`, held constant
/// beyond the ends; none without points.
fn interpolate(points: &[(f64, f64)], s: f64) -> Option<f64> {
    let (first, last) = (points.first()?, points.last()?);
    if s <= first.0 {
        return Some(first.1);
    }
    if s >= last.0 {
        return Some(last.1);
    }
    let k = points.partition_point(|p| p.0 <= s);
    let ((sa, ga), (sb, gb)) = (points[k - 1], points[k]);
    Some(ga + (s - sa) / (sb - sa) * (gb - ga))
}

/// What a member's nodes read: its selected grids (see [`interpolated_grids`]) and the
/// recipe's interpolation. The validation reads the built-up motion through the same.
pub fn member_reading(
    deck: &Deck,
    m: &MemberRecipe,
    axis: &ReferenceAxis,
    owned: &[bool],
) -> NodeReading {
    NodeReading {
        grids: interpolated_grids(deck, m, axis, owned),
        interpolation: m.interpolation,
        rbe3: m.deck_axis.clone(),
        ribs: (m.nodes == super::recipe::Nodes::Ribs)
            .then(|| m.stations.first().cloned())
            .flatten(),
        tip: (!m.joint_at_tip)
            .then(|| member_tip(deck, m, owned).ok().and_then(|t| t.reading()))
            .flatten(),
    }
}

/// The member's tip (see [`super::tip`]) as its recipe asks, over the grids it `owned`.
pub fn member_tip(deck: &Deck, m: &MemberRecipe, owned: &[bool]) -> Result<Tip, FemError> {
    let named = |e: String| FemError::Model(format!("member {}: tip: {e}", m.name));
    let axis = m.axis(&Layout::Even(2)).map_err(named)?;
    let selected = interpolated_grids(deck, m, &axis, owned);
    find_tip(
        deck,
        &TipRequest {
            axis: &axis,
            owned,
            selected: &selected,
            choice: m.tip,
            grid: m.tip_grid,
        },
    )
    .map_err(named)
}

/// The member's six tip cases solved on the built-up model, once for all its node counts.
pub fn member_tip_cases(
    deck: &Deck,
    a: &Assembled,
    m: &MemberRecipe,
    owned: &[bool],
) -> Result<TipCases, FemError> {
    let axis = m
        .axis(&Layout::Even(2))
        .map_err(|e| FemError::Model(format!("member {}: {e}", m.name)))?;
    let tip = member_tip(deck, m, owned)?;
    solve_tip_cases(deck, a, &axis, tip, (m.tip_force, m.tip_moment)).map_err(|e| {
        let e = e.to_string();
        // A model flying free (a half model on symmetry SPCs and SUPORT, say) has nothing to
        // hold it against the tip loads: SUPORT marks the rigid-body reference for NASTRAN's
        // free-body solutions and constrains nothing.
        let hint = if e.contains("mechanism") && m.root == RootChoice::Spc {
            let why = if deck.suport.items.is_empty() {
                String::new()
            } else {
                format!(
                    " (the deck's SUPORT/SUPORT1 on grid {} is not a constraint)",
                    deck.suport.items[0].entries.first().map_or(0, |e| e.0)
                )
            };
            format!(
                "; the tip cases are solved with the SPCs of the recipe's subcase{why}: hold the member's root with `root = \"clamp\"` (its root plane's grids clamped) or `root = {{ rbe3 = N }}` (through the deck's RBE3 there)"
            )
        } else {
            String::new()
        };
        FemError::Model(format!("member {}: {e}{hint}", m.name))
    })
}

/// Reduces one member with its nodes where `layout` puts them (`n` evenly spaced, or
/// explicit stations), over the grids it `owned` (see [`super::ownership`]), from its solved
/// tip cases (see [`member_tip_cases`]).
#[allow(clippy::too_many_arguments)] // the model, the member, and what was solved for it
pub fn reduce_member(
    deck: &Deck,
    a: &Assembled,
    mass: &LumpedMass,
    m: &MemberRecipe,
    owned: &[bool],
    tips: &TipCases,
    layout: impl Into<Layout>,
) -> Result<ReducedMember, FemError> {
    let layout = layout.into();
    let n = layout.count();
    let axis = m
        .axis(&layout)
        .map_err(|e| FemError::Model(format!("member {}: {e}", m.name)))?;
    // Every mass belongs to its slice; the interpolation reads the selected structure as the
    // recipe says (see super::reading).
    let all = grid_slices(deck, &axis, owned);
    let reading = member_reading(deck, m, &axis, owned);
    let (slices, interpolation) = node_grids(deck, &axis, &reading)
        .map_err(|e| FemError::Model(format!("member {}: {e}", m.name)))?;
    let spacing = closest_spacing(&axis);
    let crowding = crowding(deck, m, &axis, interpolation);
    let mut warnings: Vec<String> = crowding.iter().cloned().collect();
    warnings.extend(reading_warnings(
        deck,
        m,
        &axis,
        &reading,
        interpolation,
        owned,
    ));
    let with_crowding = |msg: String| match &crowding {
        Some(w) => FemError::Model(format!("{msg}; {w}")),
        None => FemError::Model(msg),
    };
    if let Some(k) = slices.iter().position(|s| s.is_empty()) {
        return Err(with_crowding(format!(
            "member {}: node {} at {n} nodes has no grids in its slice ({spacing:.4} between nodes{}): use fewer nodes",
            m.name,
            k + 1,
            element_width(deck, &axis).map_or(String::new(), |w| format!(", elements {w:.4} wide along the axis"))
        )));
    }
    // Fits that read a rotation from grids nearly on a line amplify noise into the strains.
    let fits = node_fits(deck, &axis, &slices)
        .map_err(|e| with_crowding(format!("member {}: {e}", m.name)))?;
    for (k, f) in fits.1.iter().enumerate() {
        if f.condition() > ILL_CONDITIONED {
            warnings.push(format!(
                "member {}: node {}: the interpolation is ill-conditioned (condition {:.1e}): its grids lie nearly on a line, and a rotation about it is read from little",
                m.name,
                k + 1,
                f.condition()
            ));
        }
    }
    let mut stiffness = section_stiffness(a, &axis, &fits, tips)
        .map_err(|e| with_crowding(format!("member {}: {e}", m.name)))?;
    let mut elements = match whole_elements(&m.name, m.section, &mut stiffness, &mut warnings) {
        Some(elements) => elements,
        None => {
            let read = (&axis, &reading, slices.as_slice());
            four_by_four_elements(deck, a, m, read, tips, &mut stiffness, &mut warnings)
        }
    };
    let whole = elements.iter().any(|e| e.stiffness_6x6.is_some());
    let unhealthy = health(&m.name, &stiffness, &fits.1, whole);
    if !unhealthy.is_empty() {
        warnings.extend(short_member_advice(&m.name, &stiffness));
    }
    warnings.extend(unhealthy);
    // An attached member's root is measured against its host's node once both are
    // reduced (see [`attachment_spring`]).
    let root = match m.attach {
        Some(_) => None,
        None => root_spring(deck, a, &axis, &fits, tips, None),
    };
    let readings = node_reads(deck, &axis, &fits);
    warnings.extend(
        tips.notes
            .iter()
            .map(|w| format!("member {}: the tip cases: {w}", m.name)),
    );
    let inertia = place_inertia(deck, mass, m.mass, &axis, &all, owned, &mut elements);
    Ok(ReducedMember {
        interpolation,
        member: Member {
            name: m.name.clone(),
            nodes: member_nodes(&axis),
            elements,
            inertia,
        },
        stiffness,
        readings,
        root,
        attach: m.attach.clone(),
        fits,
        warnings,
        mounted: false,
    })
}

/// The warning that a node set is crowded: its closest nodes nearer than the elements' width
/// (a deck's own RBE3s read what its analysts chose: no slices to crowd).
fn crowding(
    deck: &Deck,
    m: &MemberRecipe,
    axis: &ReferenceAxis,
    interpolation: Interpolation,
) -> Option<String> {
    let w = crowded(deck, axis).filter(|_| interpolation != Interpolation::Rbe3)?;
    let how = match interpolation {
        Interpolation::Sections => "each node reads the two sections either side of it",
        _ => "slices may hold no grid or the same grids as a neighbour",
    };
    Some(format!(
        "member {}: {} nodes put {:.4} between the closest two, less than the elements' width {w:.4} along the axis: slices hold less than one full column of elements, and {how} (expect spikes, as the dissertation's 40-node set)",
        m.name,
        axis.nodes.len(),
        closest_spacing(axis)
    ))
}

/// What the nodes' reading warns of: nodes at the ribs that found no rib and read their
/// slices, bodies on springs left unread, ribs that lean from the cutting planes.
fn reading_warnings(
    deck: &Deck,
    m: &MemberRecipe,
    axis: &ReferenceAxis,
    reading: &NodeReading,
    interpolation: Interpolation,
    owned: &[bool],
) -> Vec<String> {
    let mut warnings = Vec::new();
    if interpolation == Interpolation::Planes {
        let fell_back = planes_fell_back(deck, axis, reading);
        if !fell_back.is_empty() {
            let listed: Vec<String> = fell_back.iter().map(|k| (k + 1).to_string()).collect();
            warnings.push(format!(
                "member {}: node(s) {} at {} nodes stand where no section fixes a rigid motion well in their plane (no rib there): they read their slices",
                m.name,
                listed.join(", "),
                axis.nodes.len()
            ));
        }
    }
    if interpolation != Interpolation::Rbe3 {
        if let Some(note) = super::selection::hung_note(deck, m, owned) {
            warnings.push(format!("member {}: {note}", m.name));
        }
        if let Some((lean, n)) = rib_lean(deck, axis, owned) {
            warnings.push(format!(
                "member {}: {}",
                m.name,
                lean_advice(lean, &n, axis)
            ));
        }
    }
    warnings
}

/// The beam nodes of `axis`, ids from 1, each in the member's frame.
fn member_nodes(axis: &ReferenceAxis) -> Vec<Node> {
    axis.nodes
        .iter()
        .enumerate()
        .map(|(k, x)| Node {
            id: k as u32 + 1,
            position: (*x).into(),
            frame: std::array::from_fn(|i| std::array::from_fn(|j| axis.frame[(i, j)])),
            station: axis.station(x),
        })
        .collect()
}

/// What each node read, for the report: its grids, the stations they span, its condition.
fn node_reads(deck: &Deck, axis: &ReferenceAxis, fits: &NodeFits) -> Vec<NodeRead> {
    fits.0
        .iter()
        .zip(&fits.1)
        .zip(axis.stations())
        .enumerate()
        .map(|(k, ((gs, fit), station))| {
            let at = |g: &(usize, f64)| axis.station(&deck.frames.grid_basic[g.0]);
            NodeRead {
                node: k as u32 + 1,
                station,
                grids: gs.len(),
                from: gs.iter().map(at).fold(f64::INFINITY, f64::min),
                to: gs.iter().map(at).fold(f64::NEG_INFINITY, f64::max),
                condition: fit.condition(),
            }
        })
        .collect()
}

/// The member's inertia as its `form` says: the nodes' slices lumped at them (returned),
/// the elements' own slices (set on `elements`), or half of each (docs/method.md, "Mixed
/// inertia"). `all` is each node's span slice, `owned` the member's grids.
fn place_inertia(
    deck: &Deck,
    mass: &LumpedMass,
    form: MassForm,
    axis: &ReferenceAxis,
    all: &[Vec<(usize, f64)>],
    owned: &[bool],
    elements: &mut [Element],
) -> Vec<LumpedInertia> {
    // The share of the mass lumped at the nodes; the rest rides on the elements.
    let at_nodes = match form {
        MassForm::Lumped => 1.0,
        MassForm::Distributed => 0.0,
        MassForm::Mixed => 0.5,
    };
    let scaled = |i: [[f64; 3]; 3], f: f64| i.map(|r| r.map(|v| v * f));
    let mut inertia = Vec::new();
    if at_nodes > 0.0 {
        inertia = lumped_inertia(deck, mass, axis, all);
        for i in inertia.iter_mut() {
            i.mass *= at_nodes;
            i.inertia = scaled(i.inertia, at_nodes);
        }
    }
    if at_nodes < 1.0 {
        let lengths: Vec<f64> = elements.iter().map(|e| e.length).collect();
        let slices = element_slices(deck, mass, axis, owned, &lengths);
        for (e, s) in elements.iter_mut().zip(slices) {
            e.inertia = s
                .into_iter()
                .map(|mut sl| {
                    sl.mass *= 1.0 - at_nodes;
                    sl.inertia = scaled(sl.inertia, 1.0 - at_nodes);
                    sl
                })
                .collect();
        }
    }
    inertia
}

/// Each node's span slice (see [`grid_slices`]) lumped at the node: its mass, CG offset and
/// inertia about the CG in the member's frame (the dissertation's Section 2.4).
fn lumped_inertia(
    deck: &Deck,
    mass: &LumpedMass,
    axis: &ReferenceAxis,
    all: &[Vec<(usize, f64)>],
) -> Vec<LumpedInertia> {
    all.iter()
        .zip(&axis.nodes)
        .enumerate()
        .map(|(k, (s, x))| {
            let si = inertia_of(deck, mass, s, axis);
            let off = if si.mass > 0.0 {
                axis.frame * (si.cg - x)
            } else {
                Vector3::zeros()
            };
            LumpedInertia {
                node: k as u32 + 1,
                mass: si.mass,
                cg_offset: off.into(),
                inertia: std::array::from_fn(|i| std::array::from_fn(|j| si.inertia_local[(i, j)])),
            }
        })
        .collect()
}

/// The elements of the 4x4 route: each element's coupled 4x4, its shear stiffness (read
/// between sections where nodes stand between them, outliers set aside and filled from
/// neighbours, a direction too few elements read made shear-rigid) and its shear-centre
/// offsets, each step that changes a measured value with its warning.
fn four_by_four_elements(
    deck: &Deck,
    a: &Assembled,
    m: &MemberRecipe,
    (axis, reading, slices): (&ReferenceAxis, &NodeReading, &[NodeGrid]),
    tips: &TipCases,
    stiffness: &mut [ElementStiffness],
    warnings: &mut Vec<String>,
) -> Vec<Element> {
    if slices.iter().any(|s| s.split.is_some()) {
        for d in shear_from_sections(deck, a, m, axis, reading, tips, stiffness) {
            warnings.push(format!(
                "member {}: nodes stand between sections too close for the shear strain along {} to be read between them; each element takes the shear stiffness measured from section to section there",
                m.name,
                ["e2", "e3"][d]
            ));
        }
    }
    for (k, d, ga, median) in reject_shear_outliers(stiffness) {
        warnings.push(format!(
            "member {}: element {} (station {:.4}): the shear stiffness measured along {} ({ga:.4e}) lies beyond {SHEAR_SPREAD} times the member's median ({median:.4e}); it is set aside and filled from its neighbours",
            m.name,
            k + 1,
            stiffness[k].station,
            ["e2", "e3"][d]
        ));
    }
    // A direction that nearly no element can read is not filled from the few that did: those
    // are as likely the noise (wingbox_stitched: one element of 16 along e3; swept_wing at 10
    // nodes reads 4 of 9 along e3, and filling from them is right, as its tips show).
    let n_el = stiffness.len();
    for (d, name) in ["e2", "e3"].iter().enumerate() {
        let measured = stiffness.iter().filter(|e| e.shear[d].is_some()).count();
        if m.shear && measured > 0 && 4 * measured < n_el {
            warnings.push(format!(
                "member {}: only {measured} of {n_el} elements measure a positive shear strain along {name}, too few to fill the others from; the member is shear-rigid",
                m.name
            ));
            for e in stiffness.iter_mut() {
                e.shear[d] = None;
            }
        }
    }
    let (centres, centre_warnings) = shear_centres(&m.name, stiffness);
    warnings.extend(centre_warnings);
    let mut elements = Vec::new();
    for (k, el) in stiffness.iter().enumerate() {
        let shear = if m.shear {
            let mut ga = [0.0; 2];
            let mut rigid = false;
            for (d, name) in ["e2", "e3"].iter().enumerate() {
                match (el.shear[d], filled_shear(stiffness, k, d)) {
                    (Some(g), _) => ga[d] = g,
                    (None, Some(g)) => {
                        warnings.push(format!(
                            "member {}: element {} (station {:.4}): no positive shear strain measured along {name}; its shear stiffness there is interpolated from the nearest elements that measured one",
                            m.name,
                            k + 1,
                            el.station
                        ));
                        ga[d] = g;
                    }
                    (None, None) => {
                        warnings.push(format!(
                            "member {}: element {} (station {:.4}): no positive shear strain measured along {name} on any element; the member is shear-rigid",
                            m.name,
                            k + 1,
                            el.station
                        ));
                        rigid = true;
                    }
                }
            }
            (!rigid).then_some(ga)
        } else {
            None
        };
        elements.push(Element {
            nodes: [k as u32 + 1, k as u32 + 2],
            length: el.length,
            stiffness: std::array::from_fn(|i| std::array::from_fn(|j| el.k[(i, j)])),
            asymmetry: el.asymmetry,
            shear,
            shear_centre: centres[k],
            stiffness_6x6: None,
            flexibility_6x6: None,
            inertia: Vec::new(),
        });
    }
    elements
}

/// The elements of the whole-section route (`section = "6x6"`, see
/// [`super::whole_section`]): none unless it was asked for and every element's whole
/// section was measured positive definite; where some were not, a warning names them and the
/// member falls back to the 4x4 route. Each element's 4x4 fields become its whole section's
/// summary, so that tables and plots show the section the beam carries.
fn whole_elements(
    member: &str,
    form: SectionForm,
    stiffness: &mut [ElementStiffness],
    warnings: &mut Vec<String>,
) -> Option<Vec<Element>> {
    if form != SectionForm::SixBySix {
        return None;
    }
    let WholeSections {
        sections,
        rigid,
        too_far,
        not_elastic,
    } = whole_sections(stiffness);
    let bad: Vec<String> = (0..stiffness.len())
        .filter(|&k| sections[k].is_none())
        .map(|k| (k + 1).to_string())
        .collect();
    if !bad.is_empty() {
        let mut why = String::new();
        if not_elastic.len() == bad.len() {
            why += "; nor is the flexibility the tip cases measure between each one's two nodes";
        } else if !not_elastic.is_empty() {
            why += &format!(
                "; on {} nor is the flexibility the tip cases measure between its two nodes",
                not_elastic.join(", ")
            );
        }
        if !too_far.is_empty() {
            why += &format!(
                "; taking the shear the tip cases do not resolve as rigid would make it so, but would move an element's own response to an end load by more than {:.0}% on {} (docs/method.md, \"Shear below resolution\")",
                100.0 * REPAIR_LIMIT,
                too_far.join(", ")
            );
        }
        warnings.push(format!(
            "member {member}: element(s) {}: the whole section the six tip cases measure is not positive definite (the nodes' readings are not an elastic beam's there: sections that are not rigid in their plane, skins on springs){why}; the member is reduced with the 4x4 section instead",
            bad.join(", ")
        ));
        return None;
    }
    if !rigid.is_empty() {
        warnings.push(format!(
            "member {member}: element(s) {}: no uniform elastic section has the flexibility measured there, whose uniform section leaves a shear compliance past the couplings with twist and bending that is not positive (an element deep against its length, or tapered along it; and a shear force at an axis off the shear centre twists the section, a coupling that carries nearly all of the shear compliance); the element carries its measured flexibility (`flexibility_6x6`, elastic), which the beam solver uses, and its section is the nearest elastic one, rigid in shear there ({:.0e} of the coupled compliance) with bending, torsion and shear centre as measured, which would move the element's own responses to end loads by the share given: tools that read only the section get that (docs/method.md, \"Shear below resolution\")",
            rigid.join(", "),
            RIGID_SHEAR
        ));
    }
    let skew: Vec<String> = stiffness
        .iter()
        .zip(&sections)
        .enumerate()
        .filter_map(|(k, (_, s))| {
            let a = s.as_ref()?.0.asymmetry;
            (a > ASYMMETRIC).then(|| format!("{} ({:.0}%)", k + 1, 100.0 * a))
        })
        .collect();
    if !skew.is_empty() {
        warnings.push(format!(
            "member {member}: the whole section's measured flexibility is more than {:.0}% asymmetric (|C - C^T| / |C|, moments scaled by the element's length) on element(s) {}: an elastic body's is symmetric, so the rotations the transverse forces make and the displacements the moments make disagree there (shear lag, warping restraint near a root, a tip or a joint); its symmetric part is used, which keeps each load's own response and takes the mean of the cross responses",
            100.0 * ASYMMETRIC,
            skew.join(", ")
        ));
    }
    let mut elements = Vec::new();
    for (k, (el, section)) in stiffness.iter_mut().zip(sections).enumerate() {
        let (whole, summary, k6, measured) = section?;
        el.k = summary.k;
        el.asymmetry = whole.asymmetry;
        el.shear = summary.shear.map(Some);
        el.shear_centre = summary.shear_centre.map(Some);
        elements.push(Element {
            nodes: [k as u32 + 1, k as u32 + 2],
            length: el.length,
            stiffness: std::array::from_fn(|i| std::array::from_fn(|j| summary.k[(i, j)])),
            asymmetry: whole.asymmetry,
            shear: Some(summary.shear),
            shear_centre: Some(summary.shear_centre),
            stiffness_6x6: Some(symmetric(&k6)),
            flexibility_6x6: measured.as_ref().map(symmetric),
            inertia: Vec::new(),
        });
    }
    Some(elements)
}

/// The most a repair of unresolved shear may move an element's own response to an end load
/// (its flexibility's diagonal) and still be taken: beyond it the repaired section is not
/// the one the tip cases measured but another.
const REPAIR_LIMIT: f64 = 0.25;

/// One element's whole section with its summary and stiffness, and the element's measured
/// flexibility where the section is not the measured one (see [`whole_sections`]).
type Whole = (WholeSection, Summary, Matrix6<f64>, Option<Matrix6<f64>>);

/// A 6x6 as the beam model writes it, symmetric.
fn symmetric(m: &Matrix6<f64>) -> [[f64; 6]; 6] {
    std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (m[(i, j)] + m[(j, i)])))
}

/// The whole sections of a member's elements (see [`whole_sections`]), and the elements,
/// as a warning lists them, whose unresolved shear was taken as rigid in their section, whose
/// repair would move them too far, and whose measured flexibility is not elastic.
struct WholeSections {
    sections: Vec<Option<Whole>>,
    rigid: Vec<String>,
    too_far: Vec<String>,
    not_elastic: Vec<String>,
}

/// Each element's whole section as the beam would carry it: as measured where positive
/// definite; else, where the element's measured flexibility is elastic and taking its
/// unresolved shear as rigid gives a section that moves its own responses by at most
/// [`REPAIR_LIMIT`], that section with the measured flexibility beside it (docs/method.md,
/// "Shear below resolution"); else none.
fn whole_sections(stiffness: &[ElementStiffness]) -> WholeSections {
    let (mut rigid, mut too_far, mut not_elastic) = (Vec::new(), Vec::new(), Vec::new());
    let mut sections = Vec::new();
    for (k, e) in stiffness.iter().enumerate() {
        let whole = e.whole.and_then(|w| {
            if w.positive_definite() {
                return Some((w, None));
            }
            let measured = element_flexibility(&w.compliance, e.length);
            if !positive_definite_scaled(&measured) {
                not_elastic.push((k + 1).to_string());
                return None;
            }
            let (resolved, set, moved) = w.shear_resolved(e.length)?;
            let said = format!(
                "{} ({}; moved {:.1}%)",
                k + 1,
                describe_rigid_shear(&set),
                100.0 * moved
            );
            if moved > REPAIR_LIMIT {
                too_far.push(said);
                return None;
            }
            rigid.push(said);
            Some((resolved, Some(measured)))
        });
        sections.push(whole.and_then(|(w, measured)| {
            Some((w, w.summary()?, w.compliance.try_inverse()?, measured))
        }));
    }
    WholeSections {
        sections,
        rigid,
        too_far,
        not_elastic,
    }
}

/// The shear directions taken as rigid, for a warning: "e3, measured -16%".
fn describe_rigid_shear(set: &[RigidShear]) -> String {
    set.iter()
        .map(|r| {
            let [c2, c3] = r.direction;
            let along = if c2.abs() > 0.95 {
                "e2".to_string()
            } else if c3.abs() > 0.95 {
                "e3".to_string()
            } else {
                format!("({c2:.2} e2 {:+.2} e3)", c3 * c2.signum())
            };
            format!("{along}, measured {:+.0}%", 100.0 * r.measured)
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// Each element's shear-centre offsets as the beam model carries them: its reading where its
/// two readings agree (see [`readings_agree`]), else the offset interpolated in station from
/// the elements that agree (held beyond the first and last); zero along a direction where
/// none agree. One warning per direction names the elements whose readings disagree.
fn shear_centres(
    member: &str,
    stiffness: &[ElementStiffness],
) -> (Vec<Option<[f64; 2]>>, Vec<String>) {
    let mut offsets = vec![[0.0; 2]; stiffness.len()];
    let mut warnings = Vec::new();
    for (d, name) in ["e2", "e3"].iter().enumerate() {
        let known: Vec<(f64, f64)> = stiffness
            .iter()
            .filter_map(|e| e.shear_centre[d].map(|c| (e.station, c)))
            .collect();
        for (k, e) in stiffness.iter().enumerate() {
            offsets[k][d] = e.shear_centre[d]
                .or_else(|| interpolate(&known, e.station))
                .unwrap_or(0.0);
        }
        let disagree: Vec<(usize, (f64, f64), f64)> = stiffness
            .iter()
            .enumerate()
            .filter_map(|(k, e)| e.shear_centre_readings[d].map(|r| (k, r, e.section_size)))
            .filter(|&(_, (a, b), size)| !readings_agree(a, b, size))
            .collect();
        if let Some(&(k, (twist, shear), size)) = disagree.first() {
            let list: Vec<String> = disagree.iter().map(|(k, ..)| (k + 1).to_string()).collect();
            warnings.push(format!(
                "member {member}: element(s) {} read the shear centre's offset along {name} differently from the twist under a transverse force and from the shear under a torque (element {}: {twist:.4e} and {shear:.4e} on a section {size:.4e} in size; a beam's compliance is symmetric, so a section that reads two is not a beam's there: load introduction, warping restraint, or a section that is not rigid in its plane); {}",
                list.join(", "),
                k + 1,
                if known.is_empty() {
                    "no offset is carried along it"
                } else {
                    "they take the offset of the elements that agree, interpolated in station"
                }
            ));
        }
    }
    let carried = offsets
        .into_iter()
        .map(|c| (c != [0.0; 2]).then_some(c))
        .collect();
    (carried, warnings)
}

/// The asymmetry |K - K^T| / |K| above which a section's stiffness is not a beam's.
const ASYMMETRIC: f64 = 0.05;
/// The ratio between neighbouring elements' EA or GJ above which the reduction warns.
const JUMP: f64 = 3.0;

/// The checks that stop a bad section from passing silently: a stiffness that is not positive
/// definite, asymmetric beyond [`ASYMMETRIC`], or whose EA or GJ jumps by more than [`JUMP`]
/// between neighbours. Each warning names the element and the likely cause: the worse
/// conditioned of its two nodes' readings when it is ill-conditioned, else what else moves a
/// section's strains away from a beam's.
fn health(
    member: &str,
    stiffness: &[ElementStiffness],
    fits: &[NodeFit],
    whole: bool,
) -> Vec<String> {
    let mut out = Vec::new();
    let cause = |k: usize| {
        let (a, b) = (fits[k].condition(), fits[k + 1].condition());
        let (node, c) = if a >= b { (k + 1, a) } else { (k + 2, b) };
        if c > ILL_CONDITIONED {
            format!("node {node} reads its rotations from grids nearly on a line (condition {c:.1e}): put the nodes where ribs stand, or use interpolation = \"slice\"")
        } else {
            "likely load introduction or warping restraint (an element within a section depth of the root or the tip, or of a joint), or a shear centre far off the axis".into()
        }
    };
    for (k, el) in stiffness.iter().enumerate() {
        let at = format!(
            "member {member}: element {} (station {:.4})",
            k + 1,
            el.station
        );
        let eig = el.k.symmetric_eigen();
        if eig.eigenvalues.iter().any(|&v| v <= 0.0) {
            let low = eig
                .eigenvalues
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            out.push(format!(
                "{at}: the stiffness is not positive definite (smallest eigenvalue {low:.3e}; EA {:.3e}, GJ {:.3e}): {}",
                el.k[(0, 0)],
                el.k[(1, 1)],
                cause(k)
            ));
        }
        if el.asymmetry > ASYMMETRIC && !whole {
            out.push(format!(
                "{at}: the stiffness is {:.0}% asymmetric (|K - K^T| / |K|; a beam section's is symmetric): {}",
                100.0 * el.asymmetry,
                cause(k)
            ));
        }
        if let Some(prev) = k.checked_sub(1).map(|j| &stiffness[j]) {
            for (i, name) in [(0, "EA"), (1, "GJ")] {
                let (a, b) = (prev.k[(i, i)], el.k[(i, i)]);
                let ratio = a.max(b) / a.min(b);
                if a > 0.0 && b > 0.0 && ratio > JUMP {
                    out.push(format!(
                        "{at}: {name} {b:.3e} against {a:.3e} on element {} before it ({ratio:.1}x; a built-up wing's section changes smoothly): {}",
                        k,
                        cause(k)
                    ));
                }
            }
        }
    }
    out
}

/// Where a member of two or more elements is shorter than its sections are wide (twice their
/// largest radius about the axis), the whole member lies within reach of its root's and
/// tip's load introduction (Saint-Venant: a section's own loads spread over about its
/// width), so no section between them is a beam's: the advice to read it as one element,
/// whose flexibility between root and tip the tip cases measure whole.
fn short_member_advice(member: &str, stiffness: &[ElementStiffness]) -> Option<String> {
    let length: f64 = stiffness.iter().map(|e| e.length).sum();
    let across = 2.0 * stiffness.iter().map(|e| e.section_size).fold(0.0, f64::max);
    (stiffness.len() > 1 && length < across).then(|| {
        format!(
            "member {member}: {length:.4e} long with sections {across:.4e} across (twice their radius about the axis): shorter than it is wide, it lies within reach of its root's and tip's load introduction, and no section between them is a beam's; give it one element, `stations = [[0.0, {length:.4}]]` with `section = \"6x6\"`, whose whole flexibility the tip cases measure (docs/method.md, \"Members shorter than they are wide\")"
        )
    })
}

/// The node of the member `host` (or of its polyline segments) nearest `root`, among
/// `members`: its member's index there and its own.
pub(super) fn nearest_host<'a>(
    members: impl IntoIterator<Item = &'a Member>,
    host: &str,
    root: &Vector3<f64>,
) -> Option<(usize, usize)> {
    members
        .into_iter()
        .enumerate()
        .filter(|(_, m)| super::recipe::is_part_of(&m.name, host))
        .flat_map(|(i, m)| {
            m.nodes
                .iter()
                .enumerate()
                .map(move |(k, n)| ((i, k), (Vector3::from(n.position) - root).norm()))
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(at, _)| at)
}

/// The spring of an attached member's root against its host (the recipe's `attach`): the
/// host's node nearest the root (the one [`join_members`] ties it to), its fit read in the
/// member's own tip cases, and the root's motion relative to it (see [`super::root`]). None
/// where the member is not attached, its host is not among `earlier`, or the attachment
/// moves less than [`super::root::RIGID_ROOT`] of the tip: the rigid link holds it then.
pub fn attachment_spring(
    deck: &Deck,
    a: &Assembled,
    axis: &ReferenceAxis,
    red: &ReducedMember,
    tips: &TipCases,
    earlier: &[ReducedMember],
) -> Option<RootSpring> {
    let name = red.attach.as_ref()?;
    let (h, k) = nearest_host(earlier.iter().map(|r| &r.member), name, &axis.nodes[0])?;
    let host = &earlier[h];
    let node = HostNode {
        grids: &host.fits.0[k],
        fit: &host.fits.1[k],
        at: Vector3::from(host.member.nodes[k].position),
    };
    root_spring(deck, a, axis, &red.fits, tips, Some(&node))
}

/// A warning for each attached member whose lever to its host's nearest node is longer
/// than the member itself: likely the wrong host, or a host with no node near the root.
pub fn lever_warnings(model: &BeamModel, hosts: &[Option<String>]) -> Vec<String> {
    let at = |id: u32| model.node(id).map(|n| Vector3::from(n.position));
    let mut out = Vec::new();
    for (m, host) in model.members.iter().zip(hosts) {
        // A mounted part (one node, no elements) hangs off its host by design.
        let (Some(host), Some(first), false) = (host, m.nodes.first(), m.elements.is_empty())
        else {
            continue;
        };
        let length: f64 = m.elements.iter().map(|e| e.length).sum();
        let tied = model.constraints.iter().find_map(|c| match c.parts() {
            (n, Some(t), _) if n == first.id => Some(t),
            _ => None,
        });
        if let Some(t) = tied {
            let lever = at(t).map_or(0.0, |x| (x - Vector3::from(first.position)).norm());
            if lever > length {
                out.push(format!(
                    "member {}: its root is tied to node {t} of {host}, {lever:.4e} away, farther than the member is long ({length:.4e}): check that `attach` names the part it stands on, and that the host has a node near its root",
                    m.name
                ));
            }
        }
    }
    out
}

/// Joins reduced members into one beam model (see [`join_members`]); a member clamped at its
/// root whose built-up root is not rigid is held by its measured root spring instead, with a
/// warning, returned beside the model. A member whose root stands on another member's node
/// stays tied to it: what its root's motion measures there is the other member's
/// flexibility, not a support's.
pub fn join_reduced(header: Header, reduced: Vec<ReducedMember>) -> (BeamModel, Vec<String>) {
    let roots: Vec<Option<RootSpring>> = reduced.iter().map(|r| r.root.clone()).collect();
    let mounted: Vec<bool> = reduced.iter().map(|r| r.mounted).collect();
    let hosts: Vec<Option<String>> = reduced.iter().map(|r| r.attach.clone()).collect();
    let mut model = join_members(
        header,
        reduced.into_iter().map(|r| r.member).collect(),
        &hosts,
    );
    let mut warnings = lever_warnings(&model, &hosts);
    for ((m, root), mounted) in model.members.iter().zip(roots).zip(mounted) {
        let (Some(first), Some(r)) = (m.nodes.first(), root) else {
            continue;
        };
        for c in model.constraints.iter_mut() {
            // A clamp (to the ground) or an attachment's rigid link (to its host's node).
            let to = match *c {
                Constraint::Clamped { node } if node == first.id => None,
                Constraint::Rigid { node, to } if node == first.id => Some(to),
                _ => continue,
            };
            *c = Constraint::Spring {
                node: first.id,
                to,
                stiffness: Box::new(r.stiffness),
            };
            let uncertain = r.asymmetry > ASYMMETRIC;
            if mounted {
                warnings.push(format!(
                    "element set {}: mounted on node {} by the spring its own inertial loads measure (its motion relative to that node makes {:.2}% of its motion; flexibility {:.1}% asymmetric{}), its mass and inertia at its centre of gravity, instead of lumped into its slices",
                    m.name,
                    to.unwrap_or(0),
                    100.0 * r.share,
                    100.0 * r.asymmetry,
                    if uncertain {
                        "; the part does not move as one body against its host under those loads, so the spring is uncertain: check the modes that move it"
                    } else {
                        ""
                    }
                ));
                continue;
            }
            let (what, instead, doubt) = match to {
                None => (
                    "the built-up root is not rigid: under the tip loads the root section's motion makes".to_string(),
                    "holds the root by the spring measured there",
                    "; the root section does not move as one body (its grids deform apart, as skins on springs beside a root fitting do), so the spring is uncertain: hold the root's structure in the deck, or move the axis's root to where the structure is held",
                ),
                Some(t) => (
                    format!("its attachment to node {t} is not rigid: under the tip loads the root's motion relative to that node makes"),
                    "ties the root to it by the spring measured there",
                    "; the structure between the root and that node does not move as a spring between two bodies (it deforms apart under the loads), so the spring is uncertain: check the member's tips in the validation",
                ),
            };
            warnings.push(format!(
                "member {}: {what} {:.2}% of the tip's; the beam model {instead} (flexibility {:.1}% asymmetric) instead of {}{}",
                m.name,
                100.0 * r.share,
                100.0 * r.asymmetry,
                if to.is_some() { "a rigid link" } else { "clamping it" },
                if uncertain { doubt } else { "" }
            ));
        }
    }
    (model, warnings)
}

/// Joins reduced members into one beam model. Node ids run on through the members (each
/// member is reduced with ids from 1). The first member is clamped at its root. A later
/// member whose root node sits on a node of an earlier member is clamped to that node by a
/// relative constraint (a winglet on its wing's tip, the dissertation's Section 3.1.2); a
/// member attached to a host (`hosts[k]`, the recipe's `attach`) is tied by a rigid link to
/// the host's node nearest its root (a fin beside a wing's axis; docs/method.md, "Members
/// off the axis"); any other member is clamped at its own root, as the deck holds its
/// built-up root.
pub fn join_members(
    header: Header,
    mut members: Vec<Member>,
    hosts: &[Option<String>],
) -> BeamModel {
    let mut constraints = Vec::new();
    let mut next = 0u32;
    let extent = members
        .iter()
        .flat_map(|m| &m.elements)
        .map(|e| e.length)
        .sum::<f64>();
    for mi in 0..members.len() {
        let offset = next;
        let m = &mut members[mi];
        for n in &mut m.nodes {
            n.id += offset;
        }
        for e in &mut m.elements {
            e.nodes = e.nodes.map(|id| id + offset);
        }
        for i in &mut m.inertia {
            i.node += offset;
        }
        next = m.nodes.iter().map(|n| n.id).max().unwrap_or(offset);
        let Some(root) = members[mi].nodes.first() else {
            continue;
        };
        let apart = |o: &Node| (Vector3::from(o.position) - Vector3::from(root.position)).norm();
        if let Some(name) = hosts.get(mi).and_then(Option::as_ref) {
            let at = Vector3::from(root.position);
            let nearest =
                nearest_host(&members[..mi], name, &at).map(|(h, k)| &members[h].nodes[k]);
            // A rigid link even where the nodes stand together (its lever is then zero), so
            // that the attachment's measured spring replaces it (see [`join_reduced`]).
            if let Some(h) = nearest {
                constraints.push(Constraint::Rigid {
                    node: root.id,
                    to: h.id,
                });
                continue;
            }
        }
        let host = members[..mi]
            .iter()
            .flat_map(|o| &o.nodes)
            .find(|o| apart(o) <= 1e-6 * extent);
        constraints.push(match host {
            Some(h) => Constraint::ClampedRelative {
                node: root.id,
                to: h.id,
            },
            None => Constraint::Clamped { node: root.id },
        });
    }
    BeamModel {
        header,
        members,
        constraints,
    }
}
