//! The recipe: a TOML file beside the deck that says what to reduce. Example
//! (nastran_samples/box_beam/fem2beam.toml):
//!
//! ```toml
//! deck = "box_beam.bdf"      # relative to the recipe
//! units = "N, mm, t, s"      # stated, never converted
//! subcase = 1                # whose SPC/MPC hold the root (default 1)
//!
//! [[member]]
//! name = "beam"
//! start = [0.0, 0.0, 0.0]    # root of the reference axis, basic
//! end = [2000.0, 0.0, 0.0]   # tip
//! nodes = [11, 21]           # node counts: the k-th of every member makes node set k
//! # stations = [[0.0, 200.0, 400.0, 2000.0]]  # or explicit stations, one list per set
//! pids = [1, 2]              # optional: only grids of these properties feed the nodes
//! eids = [101, 102]          # optional: or of these elements
//! band = [-150.0, 150.0]     # optional: only grids this far along e2 from the axis
//! chord_fraction = 0.4       # optional: the axis at 40% chord, edges from the structure
//! tip_force = 1.0            # optional: stiffness-case magnitudes (tip_moment likewise)
//! shear = true               # optional: measure shear stiffness (Timoshenko; default)
//! mass = "lumped"            # optional: or "distributed" over the elements (consistent)
//! up = [0.0, 0.0, 1.0]       # optional: the member's e3 before it is made normal to the axis
//! cut = [0.0, 1.0, 0.0]      # optional: the section planes' normal (default the axis)
//! tip = "auto"               # optional: "auto", "rigid", "rbe3", "plane" or "region"
//! # tip_grid = 9999          # optional: load the tip at this grid, all six components
//! root = "spc"               # optional: "spc" (the subcase's), "clamp", or { rbe3 = N }
//! # attach = "wing"          # optional: root tied rigidly to that member's nearest node
//!
//! [[element_set]]            # optional: a part treated specially
//! name = "aileron"
//! pids = [4, 7]              # and/or eids
//! as = "mounted"             # "keep", "exclude", "rigid" or "mounted" (on its own spring)
//! # host = "wing"            # optional, mounted only: the member it hangs on
//! ```

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::node_grid::NodeGrids;
use super::{Layout, ReferenceAxis};

/// The most reference nodes a member may have (a node count, or a list of stations).
pub const MAX_NODES: usize = 5000;

/// The most inflow states per strip a `[flutter]` may ask for.
pub const MAX_INFLOW: usize = 64;

fn default_subcase() -> u32 {
    1
}

/// One member of the beam model.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MemberRecipe {
    pub name: String,
    /// The axis's root and tip, basic (taken from the RBE3s with `rbe3`).
    #[serde(default = "unset")]
    pub start: [f64; 3],
    #[serde(default = "unset")]
    pub end: [f64; 3],
    /// Or the deck's own reference axis: the RBE3s with ids in [first, last] (in the deck
    /// or in the recipe's `bulk` files); their reference grids are the nodes.
    #[serde(default)]
    pub rbe3: Option<[u32; 2]>,
    /// Or a polyline through these points, root first: read as one straight member per
    /// segment (named `<name>.1`, `<name>.2`, ...), each tied to the one before at their
    /// common vertex (see [`polyline_members`]).
    #[serde(default)]
    pub points: Option<Vec<[f64; 3]>>,
    /// Evenly spaced node counts, one per node set; or `"ribs"`: one node set with a node at
    /// each rib (see [`super::ribs`]), the stations found once the deck is read.
    #[serde(default)]
    pub nodes: Nodes,
    /// Or explicit stations (distances from the root along the axis, root and tip
    /// included), one list per node set.
    #[serde(default)]
    pub stations: Vec<Vec<f64>>,
    /// Property ids whose elements' grids feed the interpolation (all when absent).
    #[serde(default)]
    pub pids: Option<Vec<u32>>,
    /// Element ids whose grids feed the interpolation (with `pids`: either selects).
    #[serde(default)]
    pub eids: Option<Vec<u32>>,
    /// Only grids whose offset along the member's e2 (toward the leading edge) from the axis
    /// lies in [lo, hi] feed the interpolation: a chordwise band, deck length units.
    #[serde(default)]
    pub band: Option<[f64; 2]>,
    /// Place the axis at this fraction of the local chord from the leading edge, the edges
    /// found from the structure's end sections at the start and at the end (`start` and
    /// `end` then give the stations and the height, and only need to be near the axis). An
    /// end at a joint with another member (a wing's tip under its winglet) must be given on
    /// the intended axis: there the other member's structure lies within an element and the
    /// edges may be read from it.
    #[serde(default)]
    pub chord_fraction: Option<f64>,
    /// The tip force of the stiffness cases (default 1) and their tip moment (default the
    /// force times the member's length). The solve is linear: they only scale the answers.
    #[serde(default)]
    pub tip_force: Option<f64>,
    #[serde(default)]
    pub tip_moment: Option<f64>,
    /// Measure transverse shear stiffness and write Timoshenko elements (default); false
    /// writes shear-rigid (Euler-Bernoulli) elements, as a solver without shear wants.
    #[serde(default = "yes")]
    pub shear: bool,
    /// What each element's section is: "4x4" (default: the coupled 4x4 from the shear-free
    /// cases, with shear and the shear centre from the transverse forces) or "6x6" (the
    /// whole section the six cases measure together; see [`super::whole_section`]).
    #[serde(default)]
    pub section: SectionForm,
    /// Where the member's inertia goes: "lumped" (default: each node's span slice at the
    /// node, as the dissertation's beams carry it) or "distributed" (each element's own
    /// slices, moved with its interpolated motion; see [`crate::beam::inertia`]).
    #[serde(default)]
    pub mass: MassForm,
    /// How the nodes read the structure: "auto" (default), "sections" or "slice".
    #[serde(default)]
    pub interpolation: Interpolation,
    /// The member's up: its e3 before it is made normal to the axis (default basic Z; basic
    /// -X for an axis along Z).
    #[serde(default)]
    pub up: Option<[f64; 3]>,
    /// The normal of the planes that cut the member into sections and slices (default: the
    /// axis). A swept wing whose ribs run streamwise is cut along them, `[0, 1, 0]`.
    #[serde(default)]
    pub cut: Option<[f64; 3]>,
    /// How the tip loads enter the structure (see [`super::tip`]).
    #[serde(default)]
    pub tip: TipChoice,
    /// Load the tip at this grid instead, all six components (a tip node of the deck's own).
    #[serde(default)]
    pub tip_grid: Option<u32>,
    /// What holds the root in the built-up model (see [`super::hold`]): "spc" (the
    /// subcase's, default), "clamp", or `{ rbe3 = N }`.
    #[serde(default)]
    pub root: RootChoice,
    /// The member whose nearest node this member's root is tied to by a rigid link: a fin, a
    /// tail or a pylon standing off its host's axis (see [`super::model::join_members`]).
    /// Listed after its host. With `pids` or `eids`, the member owns only the grids of its
    /// selection, so that its axis takes none of the host's structure near its root.
    #[serde(default)]
    pub attach: Option<String>,
    /// With `rbe3`: what each node reads, from its RBE3 (set when the recipe is prepared).
    #[serde(skip)]
    pub deck_axis: Option<NodeGrids>,
    /// Whether another member's root stands at this member's axis end, a joint (set when the
    /// recipe is prepared): its tip node then reads its end plane, as the joined root reads
    /// its own, rather than the grids its tip loads are spread over (see
    /// [`super::reading::NodeReading::tip`]).
    #[serde(skip)]
    pub joint_at_tip: bool,
}

fn unset() -> [f64; 3] {
    [f64::NAN; 3]
}

fn yes() -> bool {
    true
}

impl Default for MemberRecipe {
    /// A member with no selection, measured shear, default tip loads; name, axis and node
    /// counts still to set.
    fn default() -> Self {
        MemberRecipe {
            name: String::new(),
            start: [0.0; 3],
            end: [0.0; 3],
            rbe3: None,
            points: None,
            nodes: Nodes::default(),
            stations: Vec::new(),
            pids: None,
            eids: None,
            band: None,
            chord_fraction: None,
            tip_force: None,
            tip_moment: None,
            shear: true,
            section: SectionForm::FourByFour,
            mass: MassForm::Lumped,
            interpolation: Interpolation::Auto,
            up: None,
            cut: None,
            tip: TipChoice::Auto,
            tip_grid: None,
            root: RootChoice::Spc,
            attach: None,
            deck_axis: None,
            joint_at_tip: false,
        }
    }
}

/// The recipe's `nodes`: evenly spaced node counts (`[11, 21]`), or `"ribs"`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Nodes {
    /// Evenly spaced nodes, one count per node set.
    Counts(Vec<usize>),
    /// Not given (stations or the deck's RBE3s place the nodes).
    #[default]
    Unset,
    /// A node at each rib.
    Ribs,
}

impl Nodes {
    /// The node counts (none for `"ribs"`, whose one set is known once the deck is read).
    pub fn counts(&self) -> &[usize] {
        match self {
            Nodes::Counts(c) => c,
            _ => &[],
        }
    }
    /// Whether the recipe gave `nodes` at all.
    pub fn is_given(&self) -> bool {
        !matches!(self, Nodes::Unset) && !matches!(self, Nodes::Counts(c) if c.is_empty())
    }
}

impl From<Vec<usize>> for Nodes {
    fn from(c: Vec<usize>) -> Self {
        Nodes::Counts(c)
    }
}

impl<'de> Deserialize<'de> for Nodes {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> serde::de::Visitor<'de> for Visit {
            type Value = Nodes;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a list of node counts, or \"ribs\"")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Nodes, E> {
                match v {
                    "ribs" => Ok(Nodes::Ribs),
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(v), &self)),
                }
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut a: A) -> Result<Nodes, A::Error> {
                let mut c = Vec::new();
                while let Some(n) = a.next_element::<usize>()? {
                    c.push(n);
                }
                Ok(Nodes::Counts(c))
            }
        }
        d.deserialize_any(Visit)
    }
}

/// The recipe's `root`: what holds a member's root in the built-up model.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum RootChoice {
    /// The SPCs of the recipe's subcase.
    #[default]
    Spc,
    /// Every structural grid of the root plane clamped.
    Clamp,
    /// The deck's RBE3 with this id, held at its reference grid.
    Rbe3(u32),
}

/// The recipe's `tip`: how the tip loads enter the structure.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum TipChoice {
    /// The first that the deck has of rigid, rbe3, plane, region.
    #[default]
    Auto,
    /// The deck's rigid tip element (RBE2 or RBARs with all six components).
    Rigid,
    /// The deck's RBE3 whose reference grid stands at the axis end.
    Rbe3,
    /// The load-carrying grids in the end plane.
    Plane,
    /// The load-carrying grids within one element width of the end.
    Region,
}

/// What a member's element sections are made of.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq, serde::Serialize)]
pub enum SectionForm {
    /// The coupled 4x4 with shear stiffness and shear-centre offsets (the dissertation's
    /// eqs. 2.1-2.3 with shear).
    #[default]
    #[serde(rename = "4x4")]
    FourByFour,
    /// The whole 6x6 the six tip cases measure (see [`super::whole_section`]).
    #[serde(rename = "6x6")]
    SixBySix,
}

/// Where a member's inertia goes in its beam model.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MassForm {
    /// Each node's span slice lumped at the node (the dissertation's Section 2.4).
    #[default]
    Lumped,
    /// Each element's span in slices that move with the element (a consistent mass).
    Distributed,
    /// Half of each: lumped at the nodes and distributed over the elements (an averaged
    /// mass, docs/method.md "Mixed inertia").
    Mixed,
}

/// How a member's nodes read the built-up motion (see [`super::reading`]).
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    /// The sections either side of each node when the mesh has them, else its slice.
    #[default]
    Auto,
    /// The sections normal to the axis either side of each node, linearly weighted.
    Sections,
    /// Every selected grid of the node's slice, centred on it (the dissertation's RBE3s).
    Slice,
    /// The section standing in each node's own plane (a rib's), where it fixes a rigid
    /// motion well; the node's slice where it does not (see [`super::slices::fit_planes`]).
    Planes,
    /// The deck's own RBE3s (what a member with `rbe3` reads; not chosen).
    Rbe3,
}

/// How an element set enters the built-up model the reduction solves.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Treatment {
    /// As the deck has it.
    Keep,
    /// Removed, with its element mass and the pressures on it (the dissertation's
    /// "without control surfaces").
    Exclude,
    /// One rigid body (an RBE2 over its grids), its mass kept.
    Rigid,
    /// Kept as the deck has it in the built-up model; in the beam model, one rigid body at
    /// its centre of gravity with its mass and inertia, on the spring to its host's nearest
    /// node that its own inertial loads measure (a control surface on its hinges and
    /// actuators, a store on its pylon; see [`super::mount`]).
    Mounted,
}

/// Elements to treat specially, e.g. a control surface: `[[element_set]]` with a name,
/// `pids` and/or `eids` (either selects) and `as = "keep" | "exclude" | "rigid" |
/// "mounted"`; a mounted set may name its `host` member (by default the member whose axis
/// passes nearest its centre of gravity).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementSet {
    pub name: String,
    #[serde(default)]
    pub pids: Option<Vec<u32>>,
    #[serde(default)]
    pub eids: Option<Vec<u32>>,
    #[serde(rename = "as")]
    pub treatment: Treatment,
    #[serde(default)]
    pub host: Option<String>,
}

/// A whole recipe.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Recipe {
    pub deck: PathBuf,
    pub units: String,
    #[serde(default = "default_subcase")]
    pub subcase: u32,
    /// Bulk-data files read after the deck's (relative to the recipe), e.g. an RBE3 axis.
    #[serde(default)]
    pub bulk: Vec<PathBuf>,
    #[serde(rename = "member")]
    pub members: Vec<MemberRecipe>,
    /// Element sets treated specially, applied in order before anything is solved.
    #[serde(default, rename = "element_set")]
    pub element_sets: Vec<ElementSet>,
    /// Flutter of each node set's beam model beside the built-up model's, by `validate`
    /// and `run` (optional).
    #[serde(default)]
    pub flutter: Option<FlutterRecipe>,
}

/// The recipe's `[flutter]`: the aero file (relative to the recipe), the speeds as
/// `A:B:N`, the air density, in the deck's units; Peters' states per strip (0:
/// quasi-steady) and the modes followed.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlutterRecipe {
    pub aero: PathBuf,
    pub speeds: String,
    pub density: f64,
    #[serde(default = "six")]
    pub inflow: usize,
    #[serde(default = "six")]
    pub track: usize,
}

fn six() -> usize {
    6
}

impl MemberRecipe {
    /// The first of the member's numbers that is not finite (an axis end left unset is NaN
    /// and checked where it is needed), or a tip load of zero, named as the recipe names it.
    fn non_finite(&self) -> Option<String> {
        let bad = |v: f64| v.is_infinite() || v.is_nan();
        let ends = [("start", &self.start), ("end", &self.end)];
        for (key, p) in ends {
            if p.iter().any(|v| v.is_infinite())
                || (p.iter().any(|v| v.is_nan()) && !p.iter().all(|v| v.is_nan()))
            {
                return Some(format!("`{key}` {p:?} must be three finite numbers"));
            }
        }
        let lists: [(&str, Vec<f64>); 5] = [
            (
                "stations",
                self.stations.iter().flatten().copied().collect(),
            ),
            ("band", self.band.map_or(Vec::new(), |b| b.to_vec())),
            ("up", self.up.map_or(Vec::new(), |u| u.to_vec())),
            ("cut", self.cut.map_or(Vec::new(), |u| u.to_vec())),
            (
                "points",
                self.points.iter().flatten().flatten().copied().collect(),
            ),
        ];
        for (key, v) in lists {
            if v.iter().any(|&x| bad(x)) {
                return Some(format!("`{key}` holds a number that is not finite"));
            }
        }
        let scalars = [
            ("chord_fraction", self.chord_fraction),
            ("tip_force", self.tip_force),
            ("tip_moment", self.tip_moment),
        ];
        for (key, v) in scalars {
            match v {
                Some(x) if bad(x) => return Some(format!("`{key}` = {x} is not finite")),
                Some(x) if x == 0.0 && key != "chord_fraction" => {
                    return Some(format!(
                        "`{key}` = 0 loads nothing: the stiffness cases need a load (any size: the solve is linear)"
                    ))
                }
                _ => {}
            }
        }
        match self.band {
            Some([lo, hi]) if lo > hi => Some(format!(
                "`band` [{lo}, {hi}] runs from high to low, so it holds no grid: give [low, high]"
            )),
            _ => None,
        }
    }

    /// Whether this member is `name` or one of the polyline `name`'s segments.
    pub fn is_part_of(&self, name: &str) -> bool {
        is_part_of(&self.name, name)
    }

    /// The member's axis from `start` to `end` with nodes where `layout` puts them, in the
    /// member's own frame (its `up`), cut as its `cut` says.
    pub fn axis(&self, layout: &Layout) -> Result<ReferenceAxis, String> {
        ReferenceAxis::oriented(
            self.start.into(),
            self.end.into(),
            layout,
            self.up.map(Into::into),
        )?
        .with_cut(self.cut.map(Into::into))
    }

    /// The member's node layouts, one per node set: its counts or its station lists.
    pub fn layouts(&self) -> Vec<Layout> {
        if self.stations.is_empty() {
            self.nodes
                .counts()
                .iter()
                .map(|&n| Layout::Even(n))
                .collect()
        } else {
            self.stations
                .iter()
                .cloned()
                .map(Layout::Stations)
                .collect()
        }
    }
}

/// One node set: where each member's nodes stand, in the recipe's order.
#[derive(Clone, Debug, PartialEq)]
pub struct NodeSet {
    pub layouts: Vec<Layout>,
}

impl NodeSet {
    /// Each member's node count.
    pub fn counts(&self) -> Vec<usize> {
        self.layouts.iter().map(Layout::count).collect()
    }
    /// The set's name in file names: its counts joined by '-' (`21`, `20-5`).
    pub fn name(&self) -> String {
        self.counts()
            .iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join("-")
    }
}

impl Recipe {
    /// The node sets to reduce: the k-th set takes each member's k-th node count, a member
    /// with fewer counts keeping its last; with `every`, one set of that count for all.
    pub fn node_sets(&self, every: Option<usize>) -> Vec<NodeSet> {
        if let Some(n) = every {
            return vec![NodeSet {
                layouts: vec![Layout::Even(n); self.members.len()],
            }];
        }
        let layouts: Vec<Vec<Layout>> = self.members.iter().map(|m| m.layouts()).collect();
        let sets = layouts.iter().map(Vec::len).max().unwrap_or(0);
        (0..sets)
            .map(|k| NodeSet {
                layouts: layouts
                    .iter()
                    .map(|l| l[k.min(l.len() - 1)].clone())
                    .collect(),
            })
            .collect()
    }

    /// Reads a recipe; errors name the file and, for TOML errors, the line.
    pub fn read(path: &Path) -> Result<Recipe, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        // (A byte-order mark is not TOML.)
        let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
        let mut r: Recipe = toml::from_str(text).map_err(|e| format!("{}: {e}", path.display()))?;
        if r.members.is_empty() {
            return Err(format!(
                "{}: the recipe names no [[member]]",
                path.display()
            ));
        }
        let mut members = Vec::new();
        for m in std::mem::take(&mut r.members) {
            if m.points.is_some() {
                members.extend(
                    polyline_members(&m)
                        .map_err(|e| format!("{}: member {}: {e}", path.display(), m.name))?,
                );
            } else {
                members.push(m);
            }
        }
        r.members = members;
        if let Some(f) = &r.flutter {
            f.is_sound()
                .map_err(|e| format!("{}: [flutter]: {e}", path.display()))?;
        }
        for (k, m) in r.members.iter().enumerate() {
            member_is_sound(m, &r.members[..k])
                .map_err(|e| format!("{}: member {}: {e}", path.display(), m.name))?;
        }
        // (An RBE3 member's one node set, and a member's at its ribs, are known once the
        // deck is read.)
        let names: Vec<String> = if r
            .members
            .iter()
            .all(|m| m.rbe3.is_none() && m.nodes != Nodes::Ribs)
        {
            r.node_sets(None).iter().map(NodeSet::name).collect()
        } else {
            Vec::new()
        };
        if let Some((k, n)) = names
            .iter()
            .enumerate()
            .find(|(k, n)| names[..*k].contains(n))
        {
            return Err(format!(
                "{}: node sets {} and {} both have the counts {n}: their files would overwrite each other",
                path.display(),
                names.iter().position(|m| m == n).unwrap_or(0) + 1,
                k + 1
            ));
        }
        let dir = path.parent().unwrap_or(Path::new("."));
        if r.deck.is_relative() {
            r.deck = dir.join(&r.deck);
        }
        for b in &mut r.bulk {
            if b.is_relative() {
                *b = dir.join(&*b);
            }
        }
        if let Some(f) = &mut r.flutter {
            if f.aero.is_relative() {
                f.aero = dir.join(&f.aero);
            }
        }
        Ok(r)
    }
}

impl FlutterRecipe {
    /// The air density above zero, at least one mode tracked, inflow states within
    /// [`MAX_INFLOW`].
    fn is_sound(&self) -> Result<(), String> {
        if !(self.density.is_finite() && self.density > 0.0) {
            return Err(format!(
                "density {} must be a number above zero",
                self.density
            ));
        }
        if self.track == 0 {
            return Err("track = 0 follows no mode: give 1 or more".into());
        }
        if self.inflow > MAX_INFLOW {
            return Err(format!(
                "inflow = {}: inflow states per strip are 0 (quasi-steady) to {MAX_INFLOW}",
                self.inflow
            ));
        }
        Ok(())
    }
}

/// One member's keys against each other and against the members listed before it
/// (`earlier`, which an `attach` must name): finite numbers, node counts and stations that
/// make elements, an axis given one way.
fn member_is_sound(m: &MemberRecipe, earlier: &[MemberRecipe]) -> Result<(), String> {
    if let Some(e) = m.non_finite() {
        return Err(e);
    }
    if let Some(host) = &m.attach {
        if !earlier.iter().any(|o| o.is_part_of(host)) {
            return Err(format!(
                "attach = {host:?}: no member of that name is listed before this one (a member is attached to one listed above it)"
            ));
        }
        if m.root != RootChoice::Spc {
            return Err(
                "an attached member is held by its host: give no `root` with `attach`".into(),
            );
        }
    }
    if m.nodes.counts().iter().any(|&n| n > MAX_NODES)
        || m.stations.iter().any(|s| s.len() > MAX_NODES)
    {
        return Err(format!("a member has at most {MAX_NODES} nodes"));
    }
    let given = |p: &[f64; 3]| p.iter().all(|v| !v.is_nan());
    if m.section == SectionForm::SixBySix && !m.shear {
        return Err(
            "`section = \"6x6\"` measures the shear with the rest: give no `shear = false` with it"
                .into(),
        );
    }
    if m.tip_grid.is_some() && m.tip != TipChoice::Auto {
        return Err("`tip_grid` names the tip itself: give no `tip` with it".into());
    }
    if m.rbe3.is_some() {
        if m.nodes.is_given() || !m.stations.is_empty() {
            return Err("with `rbe3` the RBE3s' reference grids are the nodes: give no `nodes` or `stations`".into());
        }
        if given(&m.start) || given(&m.end) || m.chord_fraction.is_some() {
            return Err("with `rbe3` the axis runs through the RBE3s' reference grids: give no `start`, `end` or `chord_fraction`".into());
        }
        if !matches!(m.interpolation, Interpolation::Auto | Interpolation::Rbe3) {
            return Err(
                "with `rbe3` the nodes read their RBE3s: `interpolation` does not apply".into(),
            );
        }
        return Ok(());
    }
    if m.interpolation == Interpolation::Rbe3 {
        return Err("`interpolation = \"rbe3\"` needs `rbe3 = [first, last]`".into());
    }
    if !given(&m.start) || !given(&m.end) {
        return Err("give `start` and `end` (or `rbe3`)".into());
    }
    if m.nodes.is_given() != m.stations.is_empty() {
        return Err("give either `nodes` (node counts) or `stations` (lists of stations)".into());
    }
    // Two stations make one element: the whole member's flexibility between its root and
    // its tip, for a member shorter than its section is wide (a blended wing's centre
    // body), where no section between can be read as a beam's.
    for s in &m.stations {
        if s.len() < 2
            || s.windows(2)
                .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(format!(
                "stations {s:?}: a list needs 2 or more increasing stations, the root (0) and the tip included"
            ));
        }
        // An element a millionth of the member long has no strain to read.
        let span = s[s.len() - 1] - s[0];
        if let Some(w) = s.windows(2).find(|w| w[1] - w[0] < 1e-6 * span) {
            return Err(format!(
                "stations {:?} and {:?} are closer than a millionth of the member's length: an element that short has no stiffness to measure",
                w[0], w[1]
            ));
        }
    }
    if m.nodes.counts().iter().any(|&n| n < 3) {
        return Err("every node count must be 3 or more".into());
    }
    Ok(())
}

/// Whether the member named `member` is `name` or one of the polyline `name`'s segments
/// (`name.1`, `name.2`, ...).
pub fn is_part_of(member: &str, name: &str) -> bool {
    member == name
        || member
            .strip_prefix(name)
            .and_then(|r| r.strip_prefix('.'))
            .is_some_and(|r| !r.is_empty() && r.bytes().all(|b| b.is_ascii_digit()))
}

/// A polyline member as straight members, one per segment, in order: `<name>.1` from the
/// root, each later one starting on the one before's tip (which ties them there, see
/// `reduce::model::join_members`). A node count n places n - 1 elements over the polyline,
/// shared out by segment length (largest remainders), at least two per segment, every vertex
/// a node; explicit stations (along the polyline from the root) must list every vertex. Each
/// segment's end sections must be normal to it, as a mesh built segment by segment has them:
/// the tip loads of a segment are spread over its end plane.
pub fn polyline_members(m: &MemberRecipe) -> Result<Vec<MemberRecipe>, String> {
    let points = m.points.as_deref().unwrap_or(&[]);
    if points.len() < 2 {
        return Err("`points` needs two points or more".into());
    }
    let given = |p: &[f64; 3]| p.iter().all(|v| !v.is_nan());
    if given(&m.start) || given(&m.end) || m.rbe3.is_some() || m.chord_fraction.is_some() {
        return Err("with `points` give no `start`, `end`, `rbe3` or `chord_fraction`".into());
    }
    let lengths: Vec<f64> = points
        .windows(2)
        .map(|w| {
            (0..3)
                .map(|k| (w[1][k] - w[0][k]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    if let Some(k) = lengths.iter().position(|&l| l.is_nan() || l <= 0.0) {
        return Err(format!("points {} and {} coincide", k + 1, k + 2));
    }
    let total: f64 = lengths.iter().sum();
    let segments = lengths.len();
    // Each segment's node layout, one per node set.
    let mut per_segment: Vec<(Vec<usize>, Vec<Vec<f64>>)> =
        vec![(Vec::new(), Vec::new()); segments];
    if m.nodes == Nodes::Ribs {
        return Err("`nodes = \"ribs\"` reads one straight member's ribs: give a polyline `nodes` counts or `stations`".into());
    }
    for &n in m.nodes.counts() {
        let elements = n.saturating_sub(1);
        if elements < 2 * segments {
            return Err(format!(
                "{n} nodes cannot give each of the {segments} segments two elements"
            ));
        }
        for (k, e) in share_out(elements, &lengths).into_iter().enumerate() {
            per_segment[k].0.push(e + 1);
        }
    }
    for list in &m.stations {
        let tol = 1e-6 * total;
        let mut from = 0.0;
        for (k, &l) in lengths.iter().enumerate() {
            let to = from + l;
            if !list.iter().any(|&s| (s - to).abs() <= tol)
                || !list.iter().any(|&s| (s - from).abs() <= tol)
            {
                return Err(format!(
                    "stations {list:?} must list every vertex of the polyline ({from:.6} and {to:.6} from the root)"
                ));
            }
            let local: Vec<f64> = list
                .iter()
                .filter(|&&s| s >= from - tol && s <= to + tol)
                .map(|&s| (s - from).clamp(0.0, l))
                .collect();
            per_segment[k].1.push(local);
            from = to;
        }
    }
    Ok(per_segment
        .into_iter()
        .enumerate()
        .map(|(k, (nodes, stations))| MemberRecipe {
            name: format!("{}.{}", m.name, k + 1),
            start: points[k],
            end: points[k + 1],
            points: None,
            nodes: Nodes::Counts(nodes),
            stations,
            // Only the first segment stands on the root (or on its host); the others on the
            // one before.
            root: if k == 0 { m.root } else { RootChoice::Spc },
            attach: if k == 0 { m.attach.clone() } else { None },
            ..m.clone()
        })
        .collect())
}

/// `n` whole elements shared out in proportion to `lengths`, at least two each, by largest
/// remainders.
fn share_out(n: usize, lengths: &[f64]) -> Vec<usize> {
    let total: f64 = lengths.iter().sum();
    let spare = n - 2 * lengths.len();
    let ideal: Vec<f64> = lengths
        .iter()
        .map(|l| (n as f64 * l / total - 2.0).max(0.0))
        .collect();
    let scale = if ideal.iter().sum::<f64>() > 0.0 {
        spare as f64 / ideal.iter().sum::<f64>()
    } else {
        0.0
    };
    let exact: Vec<f64> = ideal.iter().map(|v| v * scale).collect();
    let mut out: Vec<usize> = exact.iter().map(|v| 2 + v.floor() as usize).collect();
    let mut left = n - out.iter().sum::<usize>();
    let mut order: Vec<usize> = (0..lengths.len()).collect();
    order.sort_by(|&a, &b| (exact[b] - exact[b].floor()).total_cmp(&(exact[a] - exact[a].floor())));
    for &k in order.iter().cycle() {
        if left == 0 {
            break;
        }
        out[k] += 1;
        left -= 1;
    }
    out
}
