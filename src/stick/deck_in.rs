//! A NASTRAN stick deck read as a beam model (docs/method.md, "The stick deck"): CBAR and
//! CBEAM chains are members, each element carries the flexibility the built-up solver gives
//! it between its grids (offsets, neutral axes, shear and tapering included), the masses
//! hung on the nodes by rigid elements are lumped there with their offsets, and the SPCs
//! hold the nodes they name.
//!
//! Members: the line elements' grids form a graph; a member is a chain of elements between
//! ends and branch points, run from the end nearer the SPC'd grids (by element count; the
//! first element's first grid where nothing is held). Node frames: e1 along the element
//! that leaves the node (the last node's, along the one that arrives), e3 the basic Z
//! normal to it (basic -X where the element stands along Z), e2 = e3 x e1.

use std::collections::{BTreeMap, HashMap, VecDeque};

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::bdf::Deck;
use crate::beam::element::{local_flexibility_stiffness, Section};
use crate::fem::assembly::{line_elements, LineStiffness};
use crate::fem::dofs::GridFrames;
use crate::numerics::skew;
use crate::reduce::whole_section::{section_of_flexibility, WholeSection};
use fem2beam_converters::beam_model::{
    BeamModel, Constraint, Element, LumpedInertia, Member, Node,
};
use fem2beam_converters::{Header, Provenance};

/// The beam model and what a reader of it must know.
pub struct StickModel {
    pub model: BeamModel,
    pub notes: Vec<String>,
}

/// Grids of no line element that carry nothing are left out; a structural element of
/// another kind is refused, as is anything the beam model cannot hold. The node frames'
/// e2 is basic Z x e1 ([`beam_model_facing`] takes the leading edge's direction).
pub fn beam_model_of(deck: &Deck, source: &str, units: &str) -> Result<StickModel, String> {
    beam_model_facing(deck, source, units, None)
}

/// [`beam_model_of`] with each node's e2 along `forward` (basic) normal to e1, toward the
/// leading edge as an aero file reads it, and e3 = e1 x e2. Without it e3 is basic Z normal
/// to e1 (basic -X where e1 runs along Z) and e2 = e3 x e1, and a note says so.
pub fn beam_model_facing(
    deck: &Deck,
    source: &str,
    units: &str,
    forward: Option<Vector3<f64>>,
) -> Result<StickModel, String> {
    let others = [
        ("CQUAD4", deck.cquad4.len()),
        ("CTRIA3", deck.ctria3.len()),
        ("CSHEAR", deck.cshear.len()),
        ("CROD", deck.crod.len()),
        ("CONROD", deck.conrod.len()),
        ("CELAS1", deck.celas1.len()),
        ("CELAS2", deck.celas2.len()),
        ("CBUSH", deck.cbush.len()),
        ("RBE3", deck.rbe3.len()),
        ("MPC", deck.mpc.len()),
    ];
    let found: Vec<String> = others
        .iter()
        .filter(|(_, n)| *n > 0)
        .map(|(c, n)| format!("{n} {c}"))
        .collect();
    if !found.is_empty() {
        return Err(format!(
            "a stick deck is read from its CBAR and CBEAM elements, rigid elements and masses; this deck also has {}, which the beam model would lose: reduce it with a recipe instead",
            found.join(", ")
        ));
    }
    let frames = GridFrames::new(deck);
    let mut lines = line_elements(deck, &frames).map_err(|e| e.located(deck).to_string())?;
    let (general, springs) = general_elements(deck)?;
    lines.extend(general);
    if lines.is_empty() {
        return Err("the deck has no CBAR, CBEAM or GENEL element".into());
    }
    let pos = |g: usize| deck.frames.grid_basic[g];
    let id = |g: usize| deck.grids.items[g].id;
    let held = held_components(deck)?;
    let ties: Vec<(usize, usize)> = rigid_ties(deck)?
        .iter()
        .filter_map(|&(a, b)| Some((deck.grid_index(a)?, deck.grid_index(b)?)))
        .collect();
    let members = chains(&lines, &ties, &held, &id)?;
    let mut notes = Vec::new();
    let mut out = Vec::new();
    let mut exact = 0usize;
    for (k, chain) in members.iter().enumerate() {
        let grids: Vec<usize> = std::iter::once(chain.start)
            .chain(chain.steps.iter().map(|s| s.1))
            .collect();
        let dirs: Vec<Vector3<f64>> = grids
            .windows(2)
            .map(|w| (pos(w[1]) - pos(w[0])).normalize())
            .collect();
        let mut nodes = Vec::new();
        let mut station = 0.0;
        for (i, &g) in grids.iter().enumerate() {
            if i > 0 {
                station += (pos(g) - pos(grids[i - 1])).norm();
            }
            let e1 = dirs[i.min(dirs.len() - 1)];
            nodes.push(Node {
                id: id(g),
                position: pos(g).into(),
                frame: frame_along(&e1, forward.as_ref()).ok_or(format!(
                    "the forward direction runs along the elements at grid {}: give one across the span",
                    id(g)
                ))?,
                station,
            });
        }
        let mut elements = Vec::new();
        for (i, &(li, to)) in chain.steps.iter().enumerate() {
            let ga_first = lines[li].gb == to;
            let (e, flexible) = element(&lines[li], ga_first, &nodes[i], &nodes[i + 1])?;
            exact += usize::from(flexible);
            elements.push(e);
        }
        out.push(Member {
            name: format!("stick{}", k + 1),
            nodes,
            elements,
            inertia: Vec::new(),
        });
    }
    if forward.is_none() {
        notes.push(
            "node frames: e1 along the elements, e3 basic Z normal to them (basic -X for an element along Z) and e2 = e3 x e1, which need not point to the leading edge: an aero file reads e2 as toward it, so give the forward direction (`--forward X,Y,Z`) before flying the model".into(),
        );
    }
    if exact > 0 {
        notes.push(format!(
            "{exact} element(s) carry the flexibility the deck gives them between their grids (`flexibility_6x6`: offsets, a neutral axis or a taper no uniform section along the grid line has), beside their nearest uniform section"
        ));
    }
    let mut constraints = constraints(deck, &out, &held, &id)?;
    constraints.extend(springs);
    lump_masses(deck, &mut out, &id, &mut notes)?;
    let model = BeamModel {
        header: Header::new(Provenance {
            deck: source.into(),
            recipe: None,
            fem2beam_version: env!("CARGO_PKG_VERSION").into(),
            units: units.into(),
        }),
        members: out,
        constraints,
    };
    crate::beam::check::check_model(&model)?;
    Ok(StickModel { model, notes })
}

/// The GENELs as fem2beam's stick decks write them: over one grid's six basic components
/// with no UD, a grounded spring; over grid b's six with grid a's six as UD and S their
/// rigid map, an element between them (a spring across a lever is one too: the same
/// stiffness). Anything else is refused.
fn general_elements(deck: &Deck) -> Result<(Vec<LineStiffness>, Vec<Constraint>), String> {
    use crate::fem::elements::general::genel_stiffness;
    let (mut lines, mut springs) = (Vec::new(), Vec::new());
    for e in &deck.genel.items {
        let name = format!("GENEL {}", e.eid);
        let six = |ends: &[crate::bdf::cards::spring::ScalarEnd]| -> Option<u32> {
            let g = ends.first()?.grid;
            let all = ends.len() == 6
                && ends
                    .iter()
                    .enumerate()
                    .all(|(k, x)| x.grid == g && x.component as usize == k + 1);
            all.then_some(g)
        };
        let basic = |g: u32| {
            deck.grid_index(g)
                .filter(|&i| deck.grids.items[i].cd.is_none_or(|cd| cd == 0))
                .ok_or(format!(
                    "{name}: grid {g} is not in basic (CD): a beam model's components are"
                ))
        };
        let k = genel_stiffness(e).map_err(|m| format!("{name}: {m}"))?;
        match (six(&e.ui), six(&e.ud), e.ud.is_empty()) {
            (Some(g), _, true) => {
                basic(g)?;
                springs.push(Constraint::Spring {
                    node: g,
                    to: None,
                    stiffness: Box::new(std::array::from_fn(|r| std::array::from_fn(|c| k[(r, c)]))),
                });
            }
            (Some(b), Some(a), false) => {
                let (ia, ib) = (basic(a)?, basic(b)?);
                if (deck.frames.grid_basic[ia] - deck.frames.grid_basic[ib]).norm() == 0.0 {
                    return Err(format!(
                        "{name}: its grids {a} and {b} stand at one place; a spring between two nodes at one place is not read yet"
                    ));
                }
                // Over (a, b), as a line element's stiffness is.
                let order = |i: usize| if i < 6 { 6 + i } else { i - 6 };
                let k12 = nalgebra::DMatrix::from_fn(12, 12, |r, c| k[(order(r), order(c))]);
                lines.push(LineStiffness::of(
                    "GENEL",
                    e.eid,
                    crate::fem::elements::ElementMatrix { grids: vec![ia, ib], k: k12 },
                ));
            }
            _ => {
                return Err(format!(
                    "{name}: a stick deck's GENEL is over one grid's six components (a grounded spring) or, with UD, over another's six (an element): this one is neither"
                ))
            }
        }
    }
    Ok((lines, springs))
}

/// Rows e1, e2, e3: e2 along `forward` normal to e1 where given (None where it runs along
/// e1), else e3 the basic Z normal to e1 (basic -X where e1 runs along Z).
fn frame_along(e1: &Vector3<f64>, forward: Option<&Vector3<f64>>) -> Option<[[f64; 3]; 3]> {
    let rows = |e2: Vector3<f64>, e3: Vector3<f64>| {
        [e1.as_slice(), e2.as_slice(), e3.as_slice()].map(|v| [v[0], v[1], v[2]])
    };
    if let Some(f) = forward {
        let e2 = f - e1 * f.dot(e1);
        if e2.norm() <= 1e-6 * f.norm() {
            return None;
        }
        let e2 = e2.normalize();
        return Some(rows(e2, e1.cross(&e2)));
    }
    let up = if e1.z.abs() > 0.99 {
        -Vector3::x()
    } else {
        Vector3::z()
    };
    let e3 = (up - e1 * up.dot(e1)).normalize();
    Some(rows(e3.cross(e1), e3))
}

/// A member's elements in order: from `start`, each (line element, the grid it reaches).
struct Chain {
    start: usize,
    steps: Vec<(usize, usize)>,
}

/// The line elements cut into chains at ends and branch points, each run away from the
/// nearest held grid.
fn chains(
    lines: &[LineStiffness],
    ties: &[(usize, usize)],
    held: &BTreeMap<usize, [bool; 6]>,
    id: &dyn Fn(usize) -> u32,
) -> Result<Vec<Chain>, String> {
    let mut at: HashMap<usize, Vec<usize>> = HashMap::new();
    for (i, l) in lines.iter().enumerate() {
        at.entry(l.ga).or_default().push(i);
        at.entry(l.gb).or_default().push(i);
    }
    let other = |l: usize, g: usize| {
        if lines[l].ga == g {
            lines[l].gb
        } else {
            lines[l].ga
        }
    };
    // Depth from the held grids (or the first element's first grid) along the elements and
    // the rigid elements (a winglet tied to its wing's tip by an RBE2).
    let mut tied: HashMap<usize, Vec<usize>> = HashMap::new();
    for &(a, b) in ties {
        tied.entry(a).or_default().push(b);
        tied.entry(b).or_default().push(a);
    }
    let mut depth: HashMap<usize, usize> = HashMap::new();
    let mut queue: VecDeque<usize> = held
        .keys()
        .copied()
        .filter(|g| at.contains_key(g))
        .collect();
    if queue.is_empty() {
        queue.push_back(lines[0].ga);
    }
    for &g in &queue {
        depth.insert(g, 0);
    }
    while let Some(g) = queue.pop_front() {
        let along = at.get(&g).into_iter().flatten().map(|&l| other(l, g));
        for o in along.chain(tied.get(&g).into_iter().flatten().copied()) {
            if !depth.contains_key(&o) {
                depth.insert(o, depth[&g] + 1);
                queue.push_back(o);
            }
        }
    }
    if let Some(l) = lines.iter().find(|l| !depth.contains_key(&l.ga)) {
        return Err(format!(
            "the stick falls apart: grid {} is not connected to grid {} through line or rigid elements; each piece needs its own hold, which a stick deck read here does not have yet",
            id(l.ga),
            id(lines[0].ga)
        ));
    }
    let mut used = vec![false; lines.len()];
    let mut out = Vec::new();
    // Start chains at grids that are not plain links (ends, branches, held grids), nearest
    // first; a chain walks on through grids where two elements meet.
    let mut starts: Vec<usize> = at
        .iter()
        .filter(|(g, ls)| ls.len() != 2 || held.contains_key(g))
        .map(|(g, _)| *g)
        .collect();
    starts.sort_by_key(|g| (depth[g], id(*g)));
    for &s in &starts {
        for &first in &at[&s] {
            if used[first] || depth[&other(first, s)] < depth[&s] {
                continue;
            }
            let mut steps = Vec::new();
            let (mut g, mut l) = (s, first);
            loop {
                used[l] = true;
                let next = other(l, g);
                steps.push((l, next));
                let on = &at[&next];
                if on.len() != 2 || held.contains_key(&next) {
                    break;
                }
                match on.iter().find(|&&x| !used[x]) {
                    Some(&x) => (g, l) = (next, x),
                    None => break,
                }
            }
            out.push(Chain { start: s, steps });
        }
    }
    if let Some(l) = used.iter().position(|u| !u) {
        return Err(format!(
            "the line elements close a loop (through grid {}): a beam model holds trees of members only",
            id(lines[l].ga)
        ));
    }
    Ok(out)
}

/// The beam element of a line element between nodes `a` and `b` (a's frame): its
/// flexibility from the deck's stiffness, its section the uniform one of that flexibility;
/// true where that section does not reproduce it and the flexibility is carried.
fn element(
    l: &LineStiffness,
    ga_first: bool,
    a: &Node,
    b: &Node,
) -> Result<(Element, bool), String> {
    let name = format!("{} {}", l.card, l.eid);
    let r = Matrix3::from_fn(|i, j| a.frame[i][j]);
    // The far end's block of the deck's stiffness (grids GA, GB), in a's local components.
    let ib = if ga_first { 6 } else { 0 };
    let block = |p: usize, q: usize| {
        let mut m = Matrix6::zeros();
        for s in 0..2 {
            for t in 0..2 {
                let basic = Matrix3::from_fn(|i, j| l.k.k[(p + 3 * s + i, q + 3 * t + j)]);
                m.fixed_view_mut::<3, 3>(3 * s, 3 * t)
                    .copy_from(&(r * basic * r.transpose()));
            }
        }
        m
    };
    let kbb = block(ib, ib);
    let f = kbb.try_inverse().ok_or(format!(
        "{name}: its end stiffness is singular (a pinned end, PA or PB): not read"
    ))?;
    let f = (f + f.transpose()) * 0.5;
    let length = (Vector3::from(b.position) - Vector3::from(a.position)).norm();
    let s = section_of_flexibility(&f, length)
        .ok_or(format!("{name}: no section has its flexibility"))?;
    let sum = WholeSection {
        compliance: s,
        asymmetry: 0.0,
    }
    .summary()
    .ok_or(format!("{name}: its section is singular"))?;
    // Shear flexible where the shear compliance is more than round-off against bending's.
    let bend = s[(2, 2)].abs().max(s[(3, 3)].abs()) * length * length;
    let flexible = s[(4, 4)].abs().max(s[(5, 5)].abs()) > 1e-9 * bend;
    let k4 = sum.k;
    let mut e = Element {
        nodes: [a.id, b.id],
        length,
        stiffness: std::array::from_fn(|i| std::array::from_fn(|j| k4[(i, j)])),
        asymmetry: 0.0,
        shear: flexible.then_some(sum.shear),
        // A shear centre within round-off of the line is on it.
        shear_centre: Some(sum.shear_centre).filter(|c| c[0].hypot(c[1]) > 1e-12 * length),
        stiffness_6x6: None,
        flexibility_6x6: None,
        inertia: vec![],
    };
    if flexible {
        let k6 = s
            .try_inverse()
            .ok_or(format!("{name}: its section is singular"))?;
        e.stiffness_6x6 = Some(std::array::from_fn(|i| std::array::from_fn(|j| k6[(i, j)])));
    }
    // Does the section give back the element's flexibility?
    let back = local_flexibility_stiffness(&Section::of(&e), length)
        .map(|k| Matrix6::from_fn(|i, j| k[(6 + i, 6 + j)]))
        .and_then(|k| k.try_inverse());
    let off = back.map_or(f64::INFINITY, |g| (g - f).norm() / f.norm());
    let carried = off > 1e-9;
    if carried {
        e.flexibility_6x6 = Some(std::array::from_fn(|i| std::array::from_fn(|j| f[(i, j)])));
    }
    Ok((e, carried))
}

/// The SPC'd components of each grid in the first subcase's SPC set (and GRID PS), in
/// basic: a grid with a displacement frame of its own is refused.
fn held_components(deck: &Deck) -> Result<BTreeMap<usize, [bool; 6]>, String> {
    let sid = deck.case.selection(1, "SPC");
    let dofs = crate::fem::solve::spc_dofs(deck, sid).map_err(|e| e.located(deck).to_string())?;
    let mut out: BTreeMap<usize, [bool; 6]> = BTreeMap::new();
    for (d, v) in dofs {
        if v != 0.0 {
            return Err(format!(
                "grid {}: an enforced displacement ({v}), which a beam model does not hold",
                deck.grids.items[d / 6].id
            ));
        }
        out.entry(d / 6).or_default()[d % 6] = true;
    }
    Ok(out)
}

/// The SPCs on the stick's nodes, and the rigid elements between two of its nodes.
fn constraints(
    deck: &Deck,
    members: &[Member],
    held: &BTreeMap<usize, [bool; 6]>,
    id: &dyn Fn(usize) -> u32,
) -> Result<Vec<Constraint>, String> {
    let on_stick = |g: u32| members.iter().flat_map(|m| &m.nodes).any(|n| n.id == g);
    let mut out = Vec::new();
    for (&g, mask) in held {
        let node = id(g);
        if !on_stick(node) {
            return Err(format!(
                "grid {node} is held by an SPC but is not a node of the stick (a grid of no CBAR or CBEAM): hold the node it hangs on instead"
            ));
        }
        if deck.grids.items[g].cd.is_some_and(|cd| cd != 0) {
            return Err(format!(
                "grid {node}: its SPC is in its own displacement frame (CD); a beam model holds basic components"
            ));
        }
        out.push(match *mask {
            [true, true, true, true, true, true] => Constraint::Clamped { node },
            [true, true, true, false, false, false] => Constraint::Pinned { node },
            m => Constraint::Held {
                node,
                components: (1..=6).filter(|&c| m[c as usize - 1]).collect(),
            },
        });
    }
    for (ind, dep) in rigid_ties(deck)? {
        if on_stick(ind) && on_stick(dep) {
            out.push(Constraint::Rigid { node: dep, to: ind });
        }
    }
    Ok(out)
}

/// Every rigid element's (independent grid id, dependent grid id), all six components.
fn rigid_ties(deck: &Deck) -> Result<Vec<(u32, u32)>, String> {
    let all = crate::bdf::cards::Components::ALL;
    let mut out = Vec::new();
    for e in &deck.rbe2.items {
        if e.cm != all {
            return Err(format!(
                "RBE2 {}: it ties components {} only; a stick deck is read with rigid elements on all six",
                e.eid,
                e.cm.code()
            ));
        }
        out.extend(e.gm.iter().map(|&d| (e.gn, d)));
    }
    for e in &deck.rbar.items {
        let pair = if e.cna == all && e.cnb.is_empty() {
            (e.ga, e.gb)
        } else if e.cnb == all && e.cna.is_empty() {
            (e.gb, e.ga)
        } else {
            return Err(format!(
                "RBAR {}: a stick deck is read with one end's six components independent (CNA or CNB 123456)",
                e.eid
            ));
        };
        out.push(pair);
    }
    Ok(out)
}

/// Each grid's mass (fem2beam's lumped mass, about the grid) carried rigidly to the node it
/// hangs on through the rigid elements, and lumped there: its mass at its CG offset with
/// its inertia about the CG, in the node's frame.
fn lump_masses(
    deck: &Deck,
    members: &mut [Member],
    id: &dyn Fn(usize) -> u32,
    notes: &mut Vec<String>,
) -> Result<(), String> {
    // Lumped whatever PARAM COUPMASS says: a beam model's inertia sits at its nodes.
    let lumped = crate::fem::mass::lumped_only(deck).map_err(|e| e.located(deck).to_string())?;
    if !lumped.couplings.is_empty() || !lumped.scalar.is_empty() {
        return Err(
            "the deck's mass couples grids (CMASS2 between grids, or on scalar points), which a beam model's lumped inertia does not hold"
                .into(),
        );
    }
    let coupled = deck
        .param("COUPMASS")
        .and_then(crate::bdf::cards::param::Param::real)
        .is_some_and(|v| v > 0.0);
    if coupled {
        notes.push(
            "the deck asks for coupled mass (PARAM COUPMASS); the beam model lumps every mass at its grid, so its modes differ from the deck's by that".into(),
        );
    }
    if let Some(w) = deck
        .param("WTMASS")
        .and_then(crate::bdf::cards::param::Param::real)
        .filter(|&w| w != 1.0)
    {
        notes.push(format!(
            "the deck's PARAM WTMASS is {w}: the masses are written as the deck gives them, so give `--wtmass {w}` to `beam`, `flutter`, `trim` and `export` (as for a reduced model)"
        ));
    }
    let up: HashMap<u32, u32> = rigid_ties(deck)?.into_iter().map(|(i, d)| (d, i)).collect();
    let node_at = |g: u32| -> Option<(usize, usize)> {
        members
            .iter()
            .enumerate()
            .find_map(|(mi, m)| m.nodes.iter().position(|n| n.id == g).map(|k| (mi, k)))
    };
    let mut at: BTreeMap<(usize, usize), Matrix6<f64>> = BTreeMap::new();
    let mut hung = 0usize;
    for (g, block) in lumped.blocks.iter().enumerate() {
        if block.iter().all(|v| *v == 0.0) {
            continue;
        }
        let mut target = id(g);
        let mut hops = 0;
        let node = loop {
            if let Some(n) = node_at(target) {
                break n;
            }
            match up.get(&target) {
                Some(&t) if hops < up.len() => {
                    target = t;
                    hops += 1;
                }
                _ => {
                    return Err(format!(
                    "grid {} carries mass but hangs on no node of the stick (through RBE2 or RBAR)",
                    id(g)
                ))
                }
            }
        };
        hung += usize::from(hops > 0);
        let x = Vector3::from(members[node.0].nodes[node.1].position);
        let mut t = Matrix6::identity();
        t.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-skew(&(deck.frames.grid_basic[g] - x))));
        *at.entry(node).or_insert_with(Matrix6::zeros) += t.transpose() * block * t;
    }
    for ((mi, k), m6) in at {
        let n = &members[mi].nodes[k];
        let m = m6[(0, 0)];
        let translational = m6.fixed_view::<3, 3>(0, 0) - Matrix3::identity() * m;
        if m <= 0.0 || translational.norm() > 1e-9 * m {
            return Err(format!(
                "node {}: its mass is not a rigid body's (a mass acting in some directions only)",
                n.id
            ));
        }
        // M = [m I, -m [c]x; m [c]x, J]: the CG from the coupling block, J about the node.
        let mc = m6.fixed_view::<3, 3>(3, 0).into_owned();
        let c = Vector3::new(mc[(2, 1)], mc[(0, 2)], mc[(1, 0)]) / m;
        let j = m6.fixed_view::<3, 3>(3, 3).into_owned()
            - (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
        let r = Matrix3::from_fn(|i, j| n.frame[i][j]);
        let (cl, jl) = (r * c, r * j * r.transpose());
        let node = n.id;
        members[mi].inertia.push(LumpedInertia {
            node,
            mass: m,
            cg_offset: [cl.x, cl.y, cl.z],
            inertia: std::array::from_fn(|a| {
                std::array::from_fn(|b| 0.5 * (jl[(a, b)] + jl[(b, a)]))
            }),
        });
    }
    if hung > 0 {
        notes.push(format!(
            "{hung} grid(s) of mass hang on the stick's nodes through rigid elements and are lumped there with their offsets"
        ));
    }
    Ok(())
}
