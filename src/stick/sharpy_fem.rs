//! A beam model as SHARPy's FEM file, and back (docs/method.md, "The SHARPy case").
//!
//! Each beam element becomes one of SHARPy's three-node elements, its middle node at the
//! midpoint; members tied whole (a clamped relative constraint between collocated nodes)
//! share their node, as SHARPy joins beams. The section is the beam solver's, its 6x6 over
//! (N, T, M2, M3, V2, V3) reordered to SHARPy's (F1, F2, F3, M1, M2, M3); a shear-rigid
//! section is given a shear compliance of [`RIGID_SHEAR_SHARE`] of its element's bending one,
//! since SHARPy inverts every section. Element inertia is spread evenly along the element
//! (SHARPy's `mass_db` is per unit length), its total mass, centre of gravity and inertia
//! kept; lumped inertia is one mass per node (SHARPy keeps only the last it is given at a
//! node), in the material frame of the node's first element.
//!
//! SHARPy's fem file holds no grounded spring, pin, partial hold or rigid link (those are
//! its multibody constraints, set in the .sharpy settings), and one clamp: a model with any
//! of them is refused, by name.

use std::collections::HashMap;

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::beam::element::Section;
use crate::numerics::skew;
use crate::reduce::whole_section::WholeSection;
use fem2beam_converters::beam_model::{
    BeamModel, Constraint, Element, ElementSlice, LumpedInertia, Member, Node,
};
use fem2beam_converters::sharpy::{CaseMember, CaseOrigin, SharpyCase, SharpyFem};
use fem2beam_converters::{Header, Provenance};

/// A shear-rigid element's shear compliance in SHARPy, over L^2 times its largest bending
/// compliance: the shear then adds this share (times 3) to a cantilevered element's tip
/// deflection, below what a frequency shows.
pub const RIGID_SHEAR_SHARE: f64 = 1e-6;

/// Our section order (N, T, M2, M3, V2, V3) at SHARPy's (F1, F2, F3, M1, M2, M3).
const SHARPY_ORDER: [usize; 6] = [0, 4, 5, 1, 2, 3];

/// Why a beam model cannot be written as SHARPy's FEM file, or a case read back.
#[derive(Debug, thiserror::Error)]
pub enum SharpyError {
    #[error("the beam model does not pass the beam solver's checks: {0}")]
    Model(String),
    #[error("{0}: SHARPy's FEM file holds only a clamp and members sharing a node; set it as a multibody constraint in the .sharpy settings, or export to NASTRAN")]
    Constraint(String),
    #[error("the model has {0} clamped nodes; SHARPy's FEM file has one (boundary condition 1)")]
    Clamps(usize),
    #[error("{0}")]
    Geometry(String),
    #[error("{member} element {a}-{b}: {why}")]
    Section {
        member: String,
        a: u32,
        b: u32,
        why: &'static str,
    },
    #[error("the case: {0}")]
    Case(String),
}

/// The FEM file and what the aerodynamics file needs of the mapping.
#[derive(Clone, Debug)]
pub struct SharpyStructure {
    pub fem: SharpyFem,
    pub origin: CaseOrigin,
    /// Per SHARPy element: its member's index and the stations along the member of its
    /// (first, last, middle) nodes.
    pub element_stations: Vec<(usize, [f64; 3])>,
    /// Per SHARPy element: the material frame B (rows x, y, z in basic).
    pub frames: Vec<Matrix3<f64>>,
    pub notes: Vec<String>,
}

fn rows(f: &[[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| f[i][j])
}

fn array3(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

/// SHARPy's material frame of a straight element from `a` to `b` with delta vector `delta`:
/// x along the element, z = x cross delta, y = z cross x.
pub fn material_frame(
    a: &Vector3<f64>,
    b: &Vector3<f64>,
    delta: &Vector3<f64>,
) -> Option<Matrix3<f64>> {
    let x = (b - a).try_normalize(0.0)?;
    let z = x.cross(delta).try_normalize(1e-9 * delta.norm())?;
    let y = z.cross(&x);
    Some(Matrix3::from_rows(&[
        x.transpose(),
        y.transpose(),
        z.transpose(),
    ]))
}

/// Node ids tied whole to one another (clamped relative constraints), each to the id that
/// stands for its group.
fn merged_nodes(model: &BeamModel) -> Result<HashMap<u32, u32>, SharpyError> {
    let mut parent: HashMap<u32, u32> = HashMap::new();
    fn root(p: &HashMap<u32, u32>, mut x: u32) -> u32 {
        while let Some(&q) = p.get(&x) {
            x = q;
        }
        x
    }
    let scale = model
        .members
        .iter()
        .flat_map(|m| &m.nodes)
        .map(|n| Vector3::from(n.position).norm())
        .fold(1.0, f64::max);
    for c in &model.constraints {
        match *c {
            Constraint::Clamped { .. } => {}
            Constraint::ClampedRelative { node, to } => {
                let at = |id| model.node(id).map(|n| Vector3::from(n.position));
                let (Some(p), Some(q)) = (at(node), at(to)) else {
                    return Err(SharpyError::Geometry(format!(
                        "a constraint ties node {node} to {to}, which is not in the model"
                    )));
                };
                if (p - q).norm() > 1e-9 * scale {
                    return Err(SharpyError::Constraint(format!(
                        "node {node} is clamped to node {to} {:.4e} away",
                        (p - q).norm()
                    )));
                }
                let (a, b) = (root(&parent, node), root(&parent, to));
                if a != b {
                    parent.insert(a, b);
                }
            }
            ref other => {
                let (node, to, _) = other.parts();
                let kind = match other {
                    Constraint::Pinned { .. } => "pinned",
                    Constraint::Held { .. } => "held in some components",
                    Constraint::PinnedRelative { .. } => "pinned to another node",
                    Constraint::Rigid { .. } => "tied rigidly to another node",
                    _ => "on a spring",
                };
                let to = to.map_or(String::new(), |t| format!(" (node {t})"));
                return Err(SharpyError::Constraint(format!(
                    "node {node} is {kind}{to}"
                )));
            }
        }
    }
    let ids: Vec<u32> = model
        .members
        .iter()
        .flat_map(|m| m.nodes.iter().map(|n| n.id))
        .collect();
    Ok(ids.into_iter().map(|id| (id, root(&parent, id))).collect())
}

/// The section as SHARPy's 6x6 stiffness, and whether its shear was made finite.
fn sharpy_stiffness(e: &Element, member: &str) -> Result<([[f64; 6]; 6], bool), SharpyError> {
    let bad = |why| SharpyError::Section {
        member: member.into(),
        a: e.nodes[0],
        b: e.nodes[1],
        why,
    };
    let mut s = Section::of(e)
        .compliance()
        .ok_or(bad("its section has no compliance (a singular 4x4)"))?;
    let rigid = e.shear.is_none() && e.stiffness_6x6.is_none();
    if rigid {
        let c = RIGID_SHEAR_SHARE * e.length * e.length * s[(2, 2)].max(s[(3, 3)]);
        s[(4, 4)] += c;
        s[(5, 5)] += c;
    }
    let k = s
        .try_inverse()
        .ok_or(bad("its 6x6 section compliance is singular"))?;
    let k = (k + k.transpose()) * 0.5;
    Ok((
        std::array::from_fn(|i| std::array::from_fn(|j| k[(SHARPY_ORDER[i], SHARPY_ORDER[j])])),
        rigid,
    ))
}

/// The element's slices as SHARPy's mass per unit length, spread evenly along the line from
/// `xa` to `xb` in the material frame `b` (rows), keeping the element's mass, centre of
/// gravity and inertia: with m_e, c_e and J_e the slices' (basic; `f` the element's frame),
/// m = m_e / L, xi = B (c_e - x_mid) (along the element too, where the slices' mass is not
/// centred), and the section inertia J_s = B (J_e - m_e L^2 / 12 (I - t t^T)) B^T / L, the
/// even spread's own part taken out; SHARPy's J is about the axis, J_s + m (|xi|^2 I - xi
/// xi^T). Where the slices' inertia is below that spread (mass bunched at a station), J_s
/// would not be positive: the slices' own inertia is spread instead, and the flag says so.
fn sharpy_mass(
    e: &Element,
    f: &Matrix3<f64>,
    (xa, xb): (&Vector3<f64>, &Vector3<f64>),
    b: &Matrix3<f64>,
) -> ([[f64; 6]; 6], bool) {
    let mut lump = Lump::default();
    let mut own = Matrix3::zeros();
    for s in &e.inertia {
        let p = xa + f.transpose() * (Vector3::x() * s.at + Vector3::from(s.cg_offset));
        let j = f.transpose() * rows(&s.inertia) * f;
        lump.add(s.mass, p, j);
        own += j;
    }
    let mut out = Matrix6::zeros();
    if lump.mass <= 0.0 {
        return (std::array::from_fn(|_| [0.0; 6]), false);
    }
    let l = (xb - xa).norm();
    let t = (xb - xa) / l;
    let (c, j_e) = lump.at_cg();
    let m = lump.mass / l;
    let xi = b * (c - (xa + xb) * 0.5);
    let spread = (Matrix3::identity() - t * t.transpose()) * (lump.mass * l * l / 12.0);
    let mut j_s = b * (j_e - spread) * b.transpose() / l;
    j_s = (j_s + j_s.transpose()) * 0.5;
    let bunched = j_s.symmetric_eigenvalues().min() < -1e-9 * j_e.norm() / l;
    if bunched {
        j_s = b * own * b.transpose() / l;
    }
    out.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * m));
    out.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-skew(&xi) * m));
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(skew(&xi) * m));
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(j_s + (Matrix3::identity() * xi.norm_squared() - xi * xi.transpose()) * m));
    (
        std::array::from_fn(|r| std::array::from_fn(|c| out[(r, c)])),
        bunched,
    )
}

/// One node's lumped inertia, summed in basic: mass, first moment, inertia about the origin.
#[derive(Clone, Copy, Default)]
struct Lump {
    mass: f64,
    first: Vector3<f64>,
    about_origin: Matrix3<f64>,
}

impl Lump {
    fn add(&mut self, mass: f64, cg: Vector3<f64>, j_cg: Matrix3<f64>) {
        self.mass += mass;
        self.first += cg * mass;
        self.about_origin +=
            j_cg + (Matrix3::identity() * cg.norm_squared() - cg * cg.transpose()) * mass;
    }
    /// Centre of gravity and the inertia about it.
    fn at_cg(&self) -> (Vector3<f64>, Matrix3<f64>) {
        let c = self.first / self.mass;
        let j = self.about_origin
            - (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * self.mass;
        (c, j)
    }
}

/// What the writing met that a reader of the case must know.
#[derive(Default)]
struct Tally {
    rigid_shear: usize,
    flexibility: usize,
    bunched: usize,
    /// The element whose e1 is furthest off the line between its nodes, and the angle.
    worst_axis: (f64, String),
}

impl Tally {
    fn notes(&self, fem: &SharpyFem, notes: &mut Vec<String>) {
        if self.rigid_shear > 0 {
            notes.push(format!(
                "{} shear-rigid elements written with a shear compliance of {RIGID_SHEAR_SHARE:e} of L^2 times their bending one (SHARPy inverts every section)",
                self.rigid_shear
            ));
        }
        if self.flexibility > 0 {
            notes.push(format!(
                "{} elements carry a measured flexibility no uniform section has; SHARPy takes their nearest elastic section",
                self.flexibility
            ));
        }
        let with_mass = fem.mass_db.iter().filter(|m| m[0][0] > 0.0).count();
        if with_mass > self.bunched {
            notes.push(format!(
                "{} elements' inertia slices spread evenly along their element (SHARPy's mass_db is per unit length), their mass, centre of gravity and inertia kept",
                with_mass - self.bunched
            ));
        }
        let massless = fem.num_elem - with_mass;
        if massless > 0 {
            notes.push(format!(
                "{massless} elements carry no inertia (the model's mass is at its nodes), so their middle nodes are massless: SHARPy's Modal solver, which solves with the mass matrix, stops on a singular one; reduce with mass = \"distributed\" for a case it can take modes of"
            ));
        }
        if self.bunched > 0 {
            notes.push(format!(
                "{} elements' inertia is bunched at stations, below what an even spread has: their slices' own inertia is spread, and the even spread's adds to it",
                self.bunched
            ));
        }
        if self.worst_axis.0 > 1e-6 {
            notes.push(format!(
                "{}: its e1 is {:.3} deg off the line between its nodes, along which SHARPy's element runs",
                self.worst_axis.1,
                self.worst_axis.0.to_degrees()
            ));
        }
    }
}

/// The case as it is laid: SHARPy's node of each group of merged beam-model nodes, and the
/// elements' arrays.
struct Layout<'a> {
    model: &'a BeamModel,
    merged: HashMap<u32, u32>,
    index: HashMap<u32, usize>,
    fem: SharpyFem,
    element_stations: Vec<(usize, [f64; 3])>,
    frames: Vec<Matrix3<f64>>,
    tally: Tally,
}

impl Layout<'_> {
    fn node(&self, id: u32) -> &Node {
        self.model
            .node(id)
            .expect("checked: every element's node is a node")
    }

    /// SHARPy's index of beam-model node `id` (its group's), placed at first sight.
    fn place(&mut self, id: u32) -> usize {
        let root = self.merged[&id];
        if let Some(&i) = self.index.get(&root) {
            return i;
        }
        self.fem.coordinates.push(self.node(root).position);
        let i = self.fem.coordinates.len() - 1;
        self.index.insert(root, i);
        i
    }

    /// Element `e` of member `mi` as SHARPy's: its middle node, section, mass and frame.
    fn element(&mut self, mi: usize, e: &Element) -> Result<(), SharpyError> {
        let name = &self.model.members[mi].name;
        let (na, nb) = (self.node(e.nodes[0]).clone(), self.node(e.nodes[1]).clone());
        let (xa, xb) = (Vector3::from(na.position), Vector3::from(nb.position));
        let a = self.place(e.nodes[0]);
        self.fem.coordinates.push(((xa + xb) * 0.5).into());
        let mid = self.fem.coordinates.len() - 1;
        let b = self.place(e.nodes[1]);
        let f = rows(&na.frame);
        let delta = f.row(1).transpose();
        let label = || format!("{name} element {}-{}", e.nodes[0], e.nodes[1]);
        let b_frame = material_frame(&xa, &xb, &delta).ok_or_else(|| {
            SharpyError::Geometry(format!(
                "{}: its e2 runs along it, so SHARPy's frame has no y",
                label()
            ))
        })?;
        let off = b_frame.row(0).dot(&f.row(0)).clamp(-1.0, 1.0).acos();
        if off > self.tally.worst_axis.0 {
            self.tally.worst_axis = (off, label());
        }
        let (k, rigid) = sharpy_stiffness(e, name)?;
        let (mass, bunched) = sharpy_mass(e, &f, (&xa, &xb), &b_frame);
        self.tally.rigid_shear += rigid as usize;
        self.tally.flexibility += e.flexibility_6x6.is_some() as usize;
        self.tally.bunched += bunched as usize;
        let fem = &mut self.fem;
        fem.connectivities.push([a, b, mid]);
        fem.elem_stiffness.push(fem.stiffness_db.len());
        fem.stiffness_db.push(k);
        fem.elem_mass.push(fem.mass_db.len());
        fem.mass_db.push(mass);
        fem.frame_of_reference_delta.push([delta.into(); 3]);
        fem.structural_twist.push([0.0; 3]);
        fem.beam_number.push(mi);
        self.element_stations.push((
            mi,
            [na.station, nb.station, 0.5 * (na.station + nb.station)],
        ));
        self.frames.push(b_frame);
        Ok(())
    }

    /// Boundary conditions: 1 at `reference`, -1 at a node only one element ends on (a
    /// middle node is never a free end), 0 elsewhere. Refuses a node on no element.
    fn boundary_conditions(
        &mut self,
        reference: usize,
        members: &[CaseMember],
    ) -> Result<(), SharpyError> {
        let nn = self.fem.coordinates.len();
        let (mut elements_at, mut ends_at) = (vec![0usize; nn], vec![0usize; nn]);
        for c in &self.fem.connectivities {
            for &i in c {
                elements_at[i] += 1;
            }
            ends_at[c[0]] += 1;
            ends_at[c[1]] += 1;
        }
        if let Some(i) = elements_at.iter().position(|&k| k == 0) {
            let id = members
                .iter()
                .flat_map(|m| &m.nodes)
                .find(|(s, _)| *s == i)
                .map_or(0, |(_, id)| *id);
            return Err(SharpyError::Geometry(format!(
                "node {id} is on no element (a body carried whole on a tie); SHARPy's FEM file has no such node"
            )));
        }
        self.fem.boundary_conditions = (0..nn)
            .map(|i| match (i == reference, ends_at[i]) {
                (true, _) => 1,
                (false, 1) => -1,
                _ => 0,
            })
            .collect();
        Ok(())
    }
}

/// The model's FEM file.
pub fn sharpy_structure(model: &BeamModel) -> Result<SharpyStructure, SharpyError> {
    crate::beam::check::check_model(model).map_err(SharpyError::Model)?;
    let merged = merged_nodes(model)?;
    let clamps = model
        .constraints
        .iter()
        .filter_map(|c| match *c {
            Constraint::Clamped { node } => Some(merged.get(&node).copied().ok_or_else(|| {
                SharpyError::Geometry(format!(
                    "a clamp names node {node}, which is not in the model"
                ))
            })),
            _ => None,
        })
        .collect::<Result<Vec<u32>, _>>()?;
    if clamps.len() > 1 {
        return Err(SharpyError::Clamps(clamps.len()));
    }
    let mut lay = Layout {
        model,
        merged,
        index: HashMap::new(),
        fem: SharpyFem {
            num_node_elem: 3,
            ..SharpyFem::default()
        },
        element_stations: Vec::new(),
        frames: Vec::new(),
        tally: Tally::default(),
    };
    let mut members = Vec::new();
    for (mi, m) in model.members.iter().enumerate() {
        for e in &m.elements {
            lay.element(mi, e)?;
        }
        members.push(CaseMember {
            name: m.name.clone(),
            nodes: m.nodes.iter().map(|n| (lay.place(n.id), n.id)).collect(),
        });
    }
    let mut notes = Vec::new();
    let reference = match clamps.first() {
        Some(id) => lay.index[id],
        None => {
            notes.push(format!(
                "the model is free: node {} is SHARPy's reference node (boundary condition 1), which its structural solvers clamp; fly it with a free-flight solver",
                members[0].nodes[0].1
            ));
            members[0].nodes[0].0
        }
    };
    lay.boundary_conditions(reference, &members)?;
    let nn = lay.fem.coordinates.len();
    lay.fem.num_elem = lay.fem.connectivities.len();
    lay.fem.num_node = nn;
    lay.fem.app_forces = vec![[0.0; 6]; nn];
    lump(model, &lay.merged, &lay.index, &lay.frames, &mut lay.fem);
    lay.tally.notes(&lay.fem, &mut notes);
    Ok(SharpyStructure {
        fem: lay.fem,
        origin: CaseOrigin {
            deck: model.header.provenance.deck.clone(),
            units: model.header.provenance.units.clone(),
            members,
            clamped: !clamps.is_empty(),
        },
        element_stations: lay.element_stations,
        frames: lay.frames,
        notes,
    })
}

/// Every lumped inertia, one per SHARPy node, at its centre of gravity off the node in the
/// material frame of the node's first element.
fn lump(
    model: &BeamModel,
    merged: &HashMap<u32, u32>,
    index: &HashMap<u32, usize>,
    frames: &[Matrix3<f64>],
    fem: &mut SharpyFem,
) {
    let mut lumps: Vec<(usize, Lump)> = Vec::new();
    for m in &model.members {
        for i in &m.inertia {
            let Some(n) = model.node(i.node) else {
                continue;
            };
            let f = rows(&n.frame);
            let cg = Vector3::from(n.position) + f.transpose() * Vector3::from(i.cg_offset);
            let j = f.transpose() * rows(&i.inertia) * f;
            let Some(&at) = merged.get(&i.node).and_then(|r| index.get(r)) else {
                continue;
            };
            match lumps.iter_mut().find(|(k, _)| *k == at) {
                Some((_, l)) => l.add(i.mass, cg, j),
                None => {
                    let mut l = Lump::default();
                    l.add(i.mass, cg, j);
                    lumps.push((at, l));
                }
            }
        }
    }
    lumps.sort_by_key(|(k, _)| *k);
    for (at, l) in lumps {
        if l.mass <= 0.0 {
            continue;
        }
        let first = fem
            .connectivities
            .iter()
            .position(|c| c.contains(&at))
            .expect("every node is on an element");
        let b = frames[first];
        let (cg, j) = l.at_cg();
        let x = Vector3::from(fem.coordinates[at]);
        fem.lumped_mass.push(l.mass);
        fem.lumped_mass_nodes.push(at);
        fem.lumped_mass_position.push((b * (cg - x)).into());
        fem.lumped_mass_inertia
            .push(array3(&(b * j * b.transpose())));
    }
}

/// 4-point Gauss-Legendre on [0, 1]: a uniform mass along an element, moved with the beam
/// solver's cubic interpolation, has a kinetic energy of degree six in the station, which
/// these integrate exactly.
const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_87, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// A case read back as a beam model: each SHARPy element an element between its end nodes
/// with its 6x6 section, its mass per unit length as four slices at Gauss stations, the
/// lumped masses at their nodes, the clamp and the shared nodes as clamped relative ties.
pub fn model_of_case(case: &SharpyCase) -> Result<BeamModel, SharpyError> {
    case.check().map_err(SharpyError::Case)?;
    let f = &case.fem;
    let x = |i: usize| Vector3::from(f.coordinates[i]);
    let mut frames = Vec::new();
    for (k, c) in f.connectivities.iter().enumerate() {
        let delta = Vector3::from(f.frame_of_reference_delta[k][0]);
        frames.push(material_frame(&x(c[0]), &x(c[1]), &delta).ok_or_else(|| {
            SharpyError::Case(format!("element {k}: its delta vector runs along it"))
        })?);
    }
    let mut members = Vec::new();
    let mut first_id: HashMap<usize, u32> = HashMap::new();
    let mut constraints = Vec::new();
    for (mi, cm) in case.fem2beam.members.iter().enumerate() {
        let id_at: HashMap<usize, u32> = cm.nodes.iter().cloned().collect();
        let mine: Vec<usize> = (0..f.num_elem)
            .filter(|&k| f.beam_number[k] == mi)
            .collect();
        let frame_at = |s: usize| -> Option<Matrix3<f64>> {
            mine.iter()
                .find(|&&k| f.connectivities[k][0] == s)
                .or_else(|| mine.iter().find(|&&k| f.connectivities[k][1] == s))
                .map(|&k| frames[k])
        };
        let mut nodes = Vec::new();
        let mut station = 0.0;
        for (j, &(s, id)) in cm.nodes.iter().enumerate() {
            if j > 0 {
                station += (x(s) - x(cm.nodes[j - 1].0)).norm();
            }
            let frame = frame_at(s)
                .or_else(|| {
                    let k = f.connectivities.iter().position(|c| c.contains(&s))?;
                    Some(frames[k])
                })
                .ok_or_else(|| SharpyError::Case(format!("node {id} is on no element")))?;
            nodes.push(Node {
                id,
                position: f.coordinates[s],
                frame: array3(&frame),
                station,
            });
            match first_id.get(&s) {
                Some(&to) => constraints.push(Constraint::ClampedRelative { node: id, to }),
                None => {
                    first_id.insert(s, id);
                }
            }
        }
        let mut elements = Vec::new();
        for &k in &mine {
            let c = f.connectivities[k];
            let (Some(&a), Some(&b)) = (id_at.get(&c[0]), id_at.get(&c[1])) else {
                return Err(SharpyError::Case(format!(
                    "element {k}'s end nodes are not among member {}'s",
                    cm.name
                )));
            };
            elements.push(element_of(f, k, a, b, (x(c[1]) - x(c[0])).norm())?);
        }
        members.push(Member {
            name: cm.name.clone(),
            nodes,
            elements,
            inertia: Vec::new(),
        });
    }
    for (i, &s) in f.lumped_mass_nodes.iter().enumerate() {
        let id = *first_id.get(&s).ok_or_else(|| {
            SharpyError::Case(format!("a lumped mass is on node {s}, in no member"))
        })?;
        let master = f
            .connectivities
            .iter()
            .position(|c| c.contains(&s))
            .ok_or_else(|| {
                SharpyError::Case(format!("a lumped mass is on node {s}, on no element"))
            })?;
        let b = frames[master];
        let member = members
            .iter_mut()
            .find(|m| m.nodes.iter().any(|n| n.id == id))
            .expect("every listed node is in its member");
        let fnode = rows(&member.nodes.iter().find(|n| n.id == id).unwrap().frame);
        let turn = fnode * b.transpose();
        let r = turn * Vector3::from(f.lumped_mass_position[i]);
        let j = turn * rows(&f.lumped_mass_inertia[i]) * turn.transpose();
        member.inertia.push(LumpedInertia {
            node: id,
            mass: f.lumped_mass[i],
            cg_offset: r.into(),
            inertia: array3(&j),
        });
    }
    let reference = f.boundary_conditions.iter().position(|&b| b == 1);
    if let (true, Some(s)) = (case.fem2beam.clamped, reference) {
        let node = *first_id
            .get(&s)
            .ok_or_else(|| SharpyError::Case(format!("the clamped node {s} is in no member")))?;
        constraints.insert(0, Constraint::Clamped { node });
    }
    let model = BeamModel {
        header: Header::new(Provenance {
            deck: case.fem2beam.deck.clone(),
            recipe: None,
            fem2beam_version: env!("CARGO_PKG_VERSION").into(),
            units: case.fem2beam.units.clone(),
        }),
        members,
        constraints,
    };
    crate::beam::check::check_model(&model).map_err(SharpyError::Model)?;
    Ok(model)
}

/// Element `k` of the case between nodes `a` and `b`: its section back in our order, with
/// the 4x4 route's summary, and its mass per unit length as Gauss slices.
fn element_of(f: &SharpyFem, k: usize, a: u32, b: u32, l: f64) -> Result<Element, SharpyError> {
    let ks = &f.stiffness_db[f.elem_stiffness[k]];
    let mut ours = Matrix6::zeros();
    for i in 0..6 {
        for j in 0..6 {
            ours[(SHARPY_ORDER[i], SHARPY_ORDER[j])] = ks[i][j];
        }
    }
    let bad = |why: &str| SharpyError::Case(format!("element {k}: {why}"));
    let compliance = ours
        .try_inverse()
        .ok_or_else(|| bad("its stiffness is singular"))?;
    let summary = WholeSection {
        compliance,
        asymmetry: 0.0,
    }
    .summary()
    .ok_or_else(|| bad("its section's 4x4 is singular"))?;
    let mm = Matrix6::from_fn(|r, c| f.mass_db[f.elem_mass[k]][r][c]);
    let m = mm[(0, 0)];
    if m.is_nan() || m < 0.0 || (m == 0.0 && mm.iter().any(|v| *v != 0.0)) {
        return Err(bad(
            "its mass per length is negative or not a number, or it has inertia without mass",
        ));
    }
    let mut inertia = Vec::new();
    if m > 0.0 {
        let s = mm.fixed_view::<3, 3>(3, 0);
        let xi = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]) / m;
        let j_axis = mm.fixed_view::<3, 3>(3, 3).into_owned();
        let j_cg = j_axis - (Matrix3::identity() * xi.norm_squared() - xi * xi.transpose()) * m;
        for (t, w) in GAUSS4 {
            inertia.push(ElementSlice {
                at: t * l,
                mass: m * l * w,
                cg_offset: xi.into(),
                inertia: array3(&(j_cg * (l * w))),
            });
        }
    }
    Ok(Element {
        nodes: [a, b],
        length: l,
        stiffness: std::array::from_fn(|i| std::array::from_fn(|j| summary.k[(i, j)])),
        asymmetry: 0.0,
        shear: Some(summary.shear),
        shear_centre: Some(summary.shear_centre),
        stiffness_6x6: Some(std::array::from_fn(|i| {
            std::array::from_fn(|j| ours[(i, j)])
        })),
        flexibility_6x6: None,
        inertia,
    })
}
