//! Cross-referencing: tables sorted by id, duplicate ids found within each id space, every
//! reference checked (element to grid and property, property to material, frames, rigid
//! elements, loads and constraints, case-control selections), frames resolved to basic.

use std::collections::{BTreeMap, HashMap, HashSet};

use nalgebra::Vector3;

use super::cards::line::BarOrientation;
use super::cards::load::Pload4Target;
use super::cards::Card;
use super::deck::Deck;
use super::diagnostics::{Diagnostic, Location};
use super::frames::{Frame, Frames};
use super::options::ReadOptions;

/// A set of ids: a bitmap when the ids are dense, else a sorted list.
struct IdSet {
    dense: Vec<bool>,
    sorted: Vec<u32>,
}

impl IdSet {
    fn new(mut ids: Vec<u32>) -> IdSet {
        let max = ids.iter().copied().max().unwrap_or(0) as usize;
        if max <= 4 * ids.len() + 1024 {
            let mut dense = vec![false; max + 1];
            for id in ids {
                dense[id as usize] = true;
            }
            IdSet {
                dense,
                sorted: Vec::new(),
            }
        } else {
            ids.sort_unstable();
            IdSet {
                dense: Vec::new(),
                sorted: ids,
            }
        }
    }
    fn contains(&self, id: u32) -> bool {
        if !self.dense.is_empty() || self.sorted.is_empty() {
            return self.dense.get(id as usize).copied().unwrap_or(false);
        }
        self.sorted.binary_search(&id).is_ok()
    }
}

/// What kind of property a property id names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum PropKind {
    Shell,  // PSHELL, PCOMP
    Shear,  // PSHEAR
    Bar,    // PBAR, PBARL
    Beam,   // PBEAM, PBEAML
    Rod,    // PROD
    Spring, // PELAS
    Bush,   // PBUSH
}

/// One table's ids, sorted (the tables are sorted before the checks), with its locations.
struct IdColumn<'a> {
    card: &'static str,
    ids: Vec<u32>,
    locs: &'a [Location],
}

/// Reports ids that stand twice in one id space, naming both cards. The columns are merged
/// k-way, so the check needs memory for the tables' count, not their length.
fn duplicates(cols: Vec<IdColumn>, space: &str, diags: &mut Vec<Diagnostic>) {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let mut heap: BinaryHeap<Reverse<(u32, usize, usize)>> = BinaryHeap::new();
    for (c, col) in cols.iter().enumerate() {
        if let Some(&id) = col.ids.first() {
            heap.push(Reverse((id, c, 0)));
        }
    }
    let mut group: Vec<(Location, usize)> = Vec::new();
    let mut current: Option<u32> = None;
    let mut flush = |id: Option<u32>, group: &mut Vec<(Location, usize)>| {
        if let (Some(id), true) = (id, group.len() > 1) {
            group.sort();
            let (first, c0) = group[0];
            for &(loc, c) in &group[1..] {
                diags.push(
                    Diagnostic::error(
                        Some(loc),
                        cols[c].card,
                        format!(
                            "duplicate {space} id {id}: {} {id} has it already",
                            cols[c0].card
                        ),
                    )
                    .with_id(id)
                    .with_related(first),
                );
            }
        }
        group.clear();
    };
    while let Some(Reverse((id, c, i))) = heap.pop() {
        if current != Some(id) {
            flush(current, &mut group);
            current = Some(id);
        }
        group.push((cols[c].locs[i], c));
        if let Some(&next) = cols[c].ids.get(i + 1) {
            heap.push(Reverse((next, c, i + 1)));
        }
    }
    flush(current, &mut group);
}

/// Dangling references, gathered so that ten thousand elements naming one missing property
/// give one message with a count, at the first of them.
struct Refs<'a> {
    diags: &'a mut Vec<Diagnostic>,
    missing: BTreeMap<(&'static str, &'static str, u32), (Location, u32, usize)>,
}

impl Refs<'_> {
    fn missing(
        &mut self,
        card: &'static str,
        id: u32,
        loc: Location,
        what: &'static str,
        target: u32,
    ) {
        let e = self
            .missing
            .entry((card, what, target))
            .or_insert((loc, id, 0));
        if loc < e.0 {
            (e.0, e.1) = (loc, id);
        }
        e.2 += 1;
    }

    /// Missing grids, frames, elements and sets are errors: the model cannot be built.
    /// Missing properties and materials leave a mesh without its properties (a geometry
    /// file meant to be completed by another): a warning here, an error when solving.
    fn finish(self) {
        for ((card, what, target), (loc, id, n)) in self.missing {
            let more = if n > 1 {
                format!(" (and {} more {card} cards do too)", n - 1)
            } else {
                String::new()
            };
            let incomplete = matches!(what, "property" | "material");
            let msg = if incomplete {
                format!("references {what} {target}, which is not in the deck{more}; the model cannot be solved without it")
            } else {
                format!("references {what} {target}, which is not in the deck{more}")
            };
            let d = if incomplete {
                Diagnostic::warning(Some(loc), card, msg)
            } else {
                Diagnostic::error(Some(loc), card, msg)
            };
            self.diags.push(d.with_id(id));
        }
    }
}

macro_rules! ids {
    ($($table:expr, $name:literal, $key:expr);* $(;)?) => {
        vec![ $( IdColumn { card: $name, ids: $table.items.iter().map($key).collect(), locs: &$table.locs } ),* ]
    };
}

/// Where card `card` with id `id` is in the deck: grids, elements, masses, rigid elements,
/// properties and materials, the cards whose ids the solver's errors name.
pub fn locate(d: &Deck, card: &str, id: u32) -> Option<Location> {
    let mut columns = ids!(d.grids, "GRID", |g: &super::cards::grid::Grid| g.id);
    columns.extend(element_ids(d));
    columns.extend(mass_ids(d));
    columns.extend(rigid_ids(d));
    columns.extend(property_columns(d));
    columns.extend(ids!(
        d.mat1, "MAT1", |m: &super::cards::material::Mat1| m.mid;
        d.mat2, "MAT2", |m: &super::cards::material::Mat2| m.mid;
        d.mat8, "MAT8", |m: &super::cards::material::Mat8| m.mid;
    ));
    let c = columns.iter().find(|c| c.card == card)?;
    let i = c.ids.iter().position(|&x| x == id)?;
    c.locs.get(i).copied()
}

/// Sorts, checks and resolves the deck; problems go to `diags`.
pub fn cross_reference(deck: &mut Deck, options: &ReadOptions, diags: &mut Vec<Diagnostic>) {
    sort_tables(deck);
    check_duplicates(deck, diags);
    check_references(deck, diags);
    check_plausibility(deck, diags);
    check_sets(deck, diags);
    resolve_frames(deck, diags);
    check_elements(deck, diags);
    if options.strict {
        let mut first: BTreeMap<&str, (Location, usize)> = BTreeMap::new();
        for (c, loc) in deck.unsupported.iter() {
            first.entry(c.name.as_str()).or_insert((loc, 0)).1 += 1;
        }
        for (name, (loc, n)) in first {
            diags.push(Diagnostic::error(
                Some(loc),
                name.to_string(),
                format!("{n} card(s) that fem2beam does not model (--strict); the first is here"),
            ));
        }
    }
}

fn sort_tables(d: &mut Deck) {
    d.grids.sort_by_key(|g| g.id);
    let mut points: Vec<u32> = d
        .spoint
        .items
        .iter()
        .flat_map(|s| s.ids.iter().copied())
        .collect();
    points.sort_unstable();
    points.dedup();
    d.scalar_points = points;
    d.cord1.sort_by_key(|c| c.cid);
    d.cord2.sort_by_key(|c| c.cid);
    d.cquad4.sort_by_key(|e| e.eid);
    d.ctria3.sort_by_key(|e| e.eid);
    d.cshear.sort_by_key(|e| e.eid);
    d.cbar.sort_by_key(|e| e.eid);
    d.cbeam.sort_by_key(|e| e.eid);
    d.crod.sort_by_key(|e| e.eid);
    d.conrod.sort_by_key(|e| e.eid);
    d.celas1.sort_by_key(|e| e.eid);
    d.celas2.sort_by_key(|e| e.eid);
    d.cbush.sort_by_key(|e| e.eid);
    d.genel.sort_by_key(|e| e.eid);
    d.conm1.sort_by_key(|e| e.eid);
    d.conm2.sort_by_key(|e| e.eid);
    d.cmass2.sort_by_key(|e| e.eid);
    d.pshell.sort_by_key(|p| p.pid);
    d.pcomp.sort_by_key(|p| p.pid);
    d.pshear.sort_by_key(|p| p.pid);
    d.pbar.sort_by_key(|p| p.pid);
    d.pbarl.sort_by_key(|p| p.pid);
    d.pbeam.sort_by_key(|p| p.pid);
    d.pbeaml.sort_by_key(|p| p.pid);
    d.prod.sort_by_key(|p| p.pid);
    d.pelas.sort_by_key(|p| p.pid);
    d.pbush.sort_by_key(|p| p.pid);
    d.mat1.sort_by_key(|m| m.mid);
    d.mat2.sort_by_key(|m| m.mid);
    d.mat8.sort_by_key(|m| m.mid);
    d.rbe2.sort_by_key(|e| e.eid);
    d.rbe3.sort_by_key(|e| e.eid);
    d.rbar.sort_by_key(|e| e.eid);
    d.eigrl.sort_by_key(|e| e.sid);
    d.eigr.sort_by_key(|e| e.sid);
}

fn check_duplicates(d: &Deck, diags: &mut Vec<Diagnostic>) {
    duplicates(
        ids!(d.grids, "GRID", |g: &super::cards::grid::Grid| g.id),
        "grid",
        diags,
    );
    // Scalar points share the grids' id space (QRG SPOINT, remark 1).
    for (sp, loc) in d.spoint.iter() {
        for &id in sp.ids.iter().filter(|&&id| d.grid_index(id).is_some()) {
            let grid = d.grid_index(id).map(|i| d.grids.locs[i]);
            let mut diag = Diagnostic::error(
                Some(loc),
                "SPOINT",
                format!("scalar point {id} has the id of a GRID"),
            );
            diag.related = grid;
            diags.push(diag);
        }
    }
    duplicates(
        ids!(d.cord1, "CORD1", |c: &super::cards::coord::Cord1| c.cid; d.cord2, "CORD2", |c: &super::cards::coord::Cord2| c.cid),
        "coordinate system",
        diags,
    );
    duplicates(element_ids(d), "element", diags);
    duplicates(mass_ids(d), "mass element", diags);
    duplicates(rigid_ids(d), "rigid element", diags);
    duplicates(property_columns(d), "property", diags);
    duplicates(
        ids!(
            d.mat1, "MAT1", |m: &super::cards::material::Mat1| m.mid;
            d.mat2, "MAT2", |m: &super::cards::material::Mat2| m.mid;
            d.mat8, "MAT8", |m: &super::cards::material::Mat8| m.mid;
        ),
        "material",
        diags,
    );
    duplicates(
        ids!(
            d.eigrl, "EIGRL", |m: &super::cards::dynamic::Eigrl| m.sid;
            d.eigr, "EIGR", |m: &super::cards::dynamic::Eigr| m.sid;
        ),
        "eigenvalue method",
        diags,
    );
}

/// Structural element ids. Mass and rigid elements keep their own id spaces: real decks
/// that NASTRAN runs (the corpus's bwb and plate_wing_2mode) reuse shell ids for RBE2s and
/// CONM2s.
fn element_ids(d: &Deck) -> Vec<IdColumn<'_>> {
    use super::cards::{general::*, line::*, shell::*, spring::*};
    ids!(
        d.cquad4, "CQUAD4", |e: &Cquad4| e.eid;
        d.ctria3, "CTRIA3", |e: &Ctria3| e.eid;
        d.cshear, "CSHEAR", |e: &Cshear| e.eid;
        d.cbar, "CBAR", |e: &Cbar| e.eid;
        d.cbeam, "CBEAM", |e: &Cbeam| e.eid;
        d.crod, "CROD", |e: &Crod| e.eid;
        d.conrod, "CONROD", |e: &Conrod| e.eid;
        d.celas1, "CELAS1", |e: &Celas1| e.eid;
        d.celas2, "CELAS2", |e: &Celas2| e.eid;
        d.cbush, "CBUSH", |e: &Cbush| e.eid;
        d.genel, "GENEL", |e: &Genel| e.eid;
    )
}

fn mass_ids(d: &Deck) -> Vec<IdColumn<'_>> {
    use super::cards::mass::*;
    ids!(
        d.conm1, "CONM1", |e: &Conm1| e.eid;
        d.conm2, "CONM2", |e: &Conm2| e.eid;
        d.cmass2, "CMASS2", |e: &Cmass2| e.eid;
    )
}

fn rigid_ids(d: &Deck) -> Vec<IdColumn<'_>> {
    use super::cards::rigid::*;
    ids!(
        d.rbe2, "RBE2", |e: &Rbe2| e.eid;
        d.rbe3, "RBE3", |e: &Rbe3| e.eid;
        d.rbar, "RBAR", |e: &Rbar| e.eid;
    )
}

fn property_columns(d: &Deck) -> Vec<IdColumn<'_>> {
    use super::cards::{line::*, shell::*, spring::*};
    ids!(
        d.pshell, "PSHELL", |p: &Pshell| p.pid;
        d.pcomp, "PCOMP", |p: &Pcomp| p.pid;
        d.pshear, "PSHEAR", |p: &Pshear| p.pid;
        d.pbar, "PBAR", |p: &Pbar| p.pid;
        d.pbarl, "PBARL", |p: &Pbarl| p.pid;
        d.pbeam, "PBEAM", |p: &Pbeam| p.pid;
        d.pbeaml, "PBEAML", |p: &Pbeaml| p.pid;
        d.prod, "PROD", |p: &Prod| p.pid;
        d.pelas, "PELAS", |p: &Pelas| p.pid;
        d.pbush, "PBUSH", |p: &Pbush| p.pid;
    )
}

fn property_ids(d: &Deck) -> Vec<(u32, PropKind, &'static str, Location)> {
    let mut v = Vec::new();
    let mut add = |it: Vec<(u32, Location)>, k: PropKind, n: &'static str| {
        v.extend(it.into_iter().map(|(id, l)| (id, k, n, l)));
    };
    add(
        d.pshell.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Shell,
        "PSHELL",
    );
    add(
        d.pcomp.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Shell,
        "PCOMP",
    );
    add(
        d.pshear.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Shear,
        "PSHEAR",
    );
    add(
        d.pbar.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Bar,
        "PBAR",
    );
    add(
        d.pbarl.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Bar,
        "PBARL",
    );
    add(
        d.pbeam.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Beam,
        "PBEAM",
    );
    add(
        d.pbeaml.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Beam,
        "PBEAML",
    );
    add(
        d.prod.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Rod,
        "PROD",
    );
    add(
        d.pelas.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Spring,
        "PELAS",
    );
    add(
        d.pbush.iter().map(|(p, l)| (p.pid, l)).collect(),
        PropKind::Bush,
        "PBUSH",
    );
    v
}

fn check_references(d: &Deck, diags: &mut Vec<Diagnostic>) {
    let grids = IdSet::new(d.grids.items.iter().map(|g| g.id).collect());
    let points = IdSet::new(d.scalar_points.clone());
    let props: HashMap<u32, PropKind> = property_ids(d)
        .into_iter()
        .map(|(id, k, _, _)| (id, k))
        .collect();
    let mats = IdSet::new(
        d.mat1
            .items
            .iter()
            .map(|m| m.mid)
            .chain(d.mat2.items.iter().map(|m| m.mid))
            .chain(d.mat8.items.iter().map(|m| m.mid))
            .collect(),
    );
    let coords: HashSet<u32> = d
        .cord1
        .items
        .iter()
        .map(|c| c.cid)
        .chain(d.cord2.items.iter().map(|c| c.cid))
        .chain([0])
        .collect();
    let elements = IdSet::new(element_ids(d).into_iter().flat_map(|c| c.ids).collect());
    let mut r = Refs {
        diags,
        missing: BTreeMap::new(),
    };

    macro_rules! grid {
        ($card:expr, $id:expr, $loc:expr, $g:expr) => {
            if !grids.contains($g) {
                r.missing($card, $id, $loc, "GRID", $g);
            }
        };
    }
    // A grid, or a scalar point where the component is 0 (blank).
    macro_rules! point {
        ($card:expr, $id:expr, $loc:expr, $g:expr, $c:expr) => {
            if $c == 0 {
                if !points.contains($g) {
                    r.missing($card, $id, $loc, "SPOINT", $g);
                }
            } else {
                grid!($card, $id, $loc, $g);
            }
        };
    }
    // A grid or a scalar point, whichever the id is.
    macro_rules! grid_or_point {
        ($card:expr, $id:expr, $loc:expr, $g:expr) => {
            if !grids.contains($g) && !points.contains($g) {
                r.missing($card, $id, $loc, "GRID or SPOINT", $g);
            }
        };
    }
    macro_rules! prop {
        ($card:expr, $id:expr, $loc:expr, $pid:expr, $kinds:expr, $names:expr) => {
            match props.get(&$pid) {
                None => r.missing($card, $id, $loc, "property", $pid),
                Some(k) if !$kinds.contains(k) => r.diags.push(
                    Diagnostic::error(
                        Some($loc),
                        $card,
                        format!("property {} is not a {}", $pid, $names),
                    )
                    .with_id($id),
                ),
                _ => {}
            }
        };
    }
    macro_rules! coord {
        ($card:expr, $id:expr, $loc:expr, $cid:expr) => {
            if !coords.contains(&$cid) {
                r.missing($card, $id, $loc, "coordinate system", $cid);
            }
        };
    }
    macro_rules! mat {
        ($card:expr, $id:expr, $loc:expr, $mid:expr) => {
            if !mats.contains($mid) {
                r.missing($card, $id, $loc, "material", $mid);
            }
        };
    }

    let grdset_cp = d.grdset.as_ref().map_or(0, |g| g.cp);
    let grdset_cd = d.grdset.as_ref().map_or(0, |g| g.cd);
    for (g, loc) in d.grids.iter() {
        coord!("GRID", g.id, loc, g.cp.unwrap_or(grdset_cp));
        match g.cd {
            Some(-1) => {}
            Some(cd) => coord!("GRID", g.id, loc, cd as u32),
            None => coord!("GRID", g.id, loc, grdset_cd),
        }
    }
    for (c, loc) in d.cord1.iter() {
        for g in c.g {
            grid!(c.card_name(), c.cid, loc, g);
        }
    }
    for (e, loc) in d.cquad4.iter() {
        for &g in &e.nodes {
            grid!("CQUAD4", e.eid, loc, g);
        }
        prop!(
            "CQUAD4",
            e.eid,
            loc,
            e.pid,
            [PropKind::Shell],
            "PSHELL or PCOMP"
        );
        if let super::cards::shell::ShellOrientation::Mcid(m) = e.orientation {
            coord!("CQUAD4", e.eid, loc, m);
        }
    }
    for (e, loc) in d.ctria3.iter() {
        for &g in &e.nodes {
            grid!("CTRIA3", e.eid, loc, g);
        }
        prop!(
            "CTRIA3",
            e.eid,
            loc,
            e.pid,
            [PropKind::Shell],
            "PSHELL or PCOMP"
        );
        if let super::cards::shell::ShellOrientation::Mcid(m) = e.orientation {
            coord!("CTRIA3", e.eid, loc, m);
        }
    }
    for (e, loc) in d.cshear.iter() {
        for &g in &e.nodes {
            grid!("CSHEAR", e.eid, loc, g);
        }
        prop!("CSHEAR", e.eid, loc, e.pid, [PropKind::Shear], "PSHEAR");
    }
    let bar_pid = d.baror.as_ref().and_then(|b| b.pid);
    let bar_or = d.baror.as_ref().and_then(|b| b.orientation);
    for (e, loc) in d.cbar.iter() {
        grid!("CBAR", e.eid, loc, e.ga);
        grid!("CBAR", e.eid, loc, e.gb);
        prop!(
            "CBAR",
            e.eid,
            loc,
            e.pid.or(bar_pid).unwrap_or(e.eid),
            [PropKind::Bar],
            "PBAR or PBARL"
        );
        match e.orientation.or(bar_or) {
            Some(BarOrientation::G0(g0)) => grid!("CBAR", e.eid, loc, g0),
            Some(BarOrientation::Vector(_)) => {}
            None => r.diags.push(
                Diagnostic::error(
                    Some(loc),
                    "CBAR",
                    "has no orientation: X1-X3 or G0 blank and no BAROR",
                )
                .with_id(e.eid),
            ),
        }
    }
    let beam_pid = d.beamor.as_ref().and_then(|b| b.pid);
    let beam_or = d.beamor.as_ref().and_then(|b| b.orientation);
    for (e, loc) in d.cbeam.iter() {
        grid!("CBEAM", e.eid, loc, e.ga);
        grid!("CBEAM", e.eid, loc, e.gb);
        prop!(
            "CBEAM",
            e.eid,
            loc,
            e.pid.or(beam_pid).unwrap_or(e.eid),
            [PropKind::Beam, PropKind::Bar],
            "PBEAM or PBEAML"
        );
        match e.orientation.or(beam_or) {
            Some(BarOrientation::G0(g0)) => grid!("CBEAM", e.eid, loc, g0),
            Some(BarOrientation::Vector(_)) => {}
            None => r.diags.push(
                Diagnostic::error(
                    Some(loc),
                    "CBEAM",
                    "has no orientation: X1-X3 or G0 blank and no BEAMOR",
                )
                .with_id(e.eid),
            ),
        }
    }
    for (e, loc) in d.crod.iter() {
        for &g in &e.nodes {
            grid!("CROD", e.eid, loc, g);
        }
        prop!("CROD", e.eid, loc, e.pid, [PropKind::Rod], "PROD");
    }
    for (e, loc) in d.conrod.iter() {
        for &g in &e.nodes {
            grid!("CONROD", e.eid, loc, g);
        }
        mat!("CONROD", e.eid, loc, e.mid);
    }
    for (e, loc) in d.celas1.iter() {
        for end in e.ends.iter().flatten() {
            point!("CELAS1", e.eid, loc, end.grid, end.component);
        }
        prop!("CELAS1", e.eid, loc, e.pid, [PropKind::Spring], "PELAS");
    }
    for (e, loc) in d.celas2.iter() {
        for end in e.ends.iter().flatten() {
            point!("CELAS2", e.eid, loc, end.grid, end.component);
        }
    }
    for (e, loc) in d.cbush.iter() {
        grid!("CBUSH", e.eid, loc, e.ga);
        if let Some(gb) = e.gb {
            grid!("CBUSH", e.eid, loc, gb);
        }
        prop!("CBUSH", e.eid, loc, e.pid, [PropKind::Bush], "PBUSH");
        if let Some(BarOrientation::G0(g0)) = e.orientation {
            grid!("CBUSH", e.eid, loc, g0);
        }
        if let Some(cid) = e.cid {
            coord!("CBUSH", e.eid, loc, cid);
        }
    }
    for (e, loc) in d.genel.iter() {
        for end in e.ui.iter().chain(&e.ud) {
            point!("GENEL", e.eid, loc, end.grid, end.component);
        }
    }
    for (e, loc) in d.conm1.iter() {
        grid!("CONM1", e.eid, loc, e.g);
        coord!("CONM1", e.eid, loc, e.cid);
    }
    for (e, loc) in d.conm2.iter() {
        grid!("CONM2", e.eid, loc, e.g);
        if e.cid > 0 {
            coord!("CONM2", e.eid, loc, e.cid as u32);
        }
    }
    for (e, loc) in d.cmass2.iter() {
        for end in e.ends.iter().flatten() {
            point!("CMASS2", e.eid, loc, end.grid, end.component);
        }
    }
    for (p, loc) in d.pshell.iter() {
        for m in [p.mid1, p.mid3, p.mid4].into_iter().flatten() {
            mat!("PSHELL", p.pid, loc, m);
        }
        if let Some(m) = p.mid2.filter(|&m| m > 0) {
            mat!("PSHELL", p.pid, loc, m as u32);
        }
    }
    for (p, loc) in d.pcomp.iter() {
        for ply in &p.plies {
            mat!("PCOMP", p.pid, loc, ply.mid);
        }
    }
    for (p, loc) in d.pshear.iter() {
        mat!("PSHEAR", p.pid, loc, p.mid);
    }
    for (p, loc) in d.pbar.iter() {
        mat!("PBAR", p.pid, loc, p.mid);
    }
    for (p, loc) in d.pbarl.iter() {
        mat!("PBARL", p.pid, loc, p.mid);
    }
    for (p, loc) in d.pbeam.iter() {
        mat!("PBEAM", p.pid, loc, p.mid);
    }
    for (p, loc) in d.pbeaml.iter() {
        mat!("PBEAML", p.pid, loc, p.mid);
    }
    for (p, loc) in d.prod.iter() {
        mat!("PROD", p.pid, loc, p.mid);
    }
    for (e, loc) in d.rbe2.iter() {
        grid!("RBE2", e.eid, loc, e.gn);
        for &g in &e.gm {
            grid!("RBE2", e.eid, loc, g);
        }
    }
    for (e, loc) in d.rbe3.iter() {
        grid!("RBE3", e.eid, loc, e.refgrid);
        for grp in &e.groups {
            for &g in &grp.grids {
                grid!("RBE3", e.eid, loc, g);
            }
        }
        for (g, _) in &e.um {
            grid!("RBE3", e.eid, loc, *g);
        }
    }
    for (e, loc) in d.rbar.iter() {
        grid!("RBAR", e.eid, loc, e.ga);
        grid!("RBAR", e.eid, loc, e.gb);
    }
    for (m, loc) in d.mpc.iter() {
        for t in &m.terms {
            point!("MPC", m.sid, loc, t.grid, t.component);
        }
    }
    for (s, loc) in d.spc.iter() {
        for (g, _, _) in &s.entries {
            grid_or_point!("SPC", s.sid, loc, *g);
        }
    }
    for (s, loc) in d.spc1.iter() {
        for &g in &s.grids {
            grid_or_point!("SPC1", s.sid, loc, g);
        }
    }
    for (s, loc) in d.suport.iter() {
        for (g, _) in &s.entries {
            grid!(
                if s.sid.is_some() { "SUPORT1" } else { "SUPORT" },
                s.sid.unwrap_or(0),
                loc,
                *g
            );
        }
    }
    for (p, loc) in d.point_loads.iter() {
        grid!(
            if p.moment { "MOMENT" } else { "FORCE" },
            p.sid,
            loc,
            p.grid
        );
        coord!(if p.moment { "MOMENT" } else { "FORCE" }, p.sid, loc, p.cid);
    }
    for (l, loc) in d.sload.iter() {
        for &(p, _) in &l.loads {
            grid_or_point!("SLOAD", l.sid, loc, p);
        }
    }
    for (p, loc) in d.pload4.iter() {
        let eids: Vec<u32> = match p.target {
            Pload4Target::Element { eid, .. } => vec![eid],
            Pload4Target::Range { eid1, eid2 } => vec![eid1, eid2],
        };
        for eid in eids {
            if !elements.contains(eid) {
                r.missing("PLOAD4", p.sid, loc, "element", eid);
            }
        }
        coord!("PLOAD4", p.sid, loc, p.cid);
    }
    for (g, loc) in d.grav.iter() {
        coord!("GRAV", g.sid, loc, g.cid);
    }
    r.finish();
}

/// Values NASTRAN accepts but an engineer should look at (NASTRAN warns on them too).
fn check_plausibility(d: &Deck, diags: &mut Vec<Diagnostic>) {
    for (m, loc) in d.mat1.iter() {
        if let Some(nu) = m.nu.filter(|nu| !(-1.0..=0.5).contains(nu)) {
            diags.push(
                Diagnostic::warning(
                    Some(loc),
                    "MAT1",
                    format!("Poisson's ratio {nu} is outside -1.0 to 0.5"),
                )
                .with_id(m.mid),
            );
        }
        if let (Some(e), Some(g), Some(nu)) = (m.e, m.g, m.nu) {
            if g > 0.0 && (1.0 - e / (2.0 * (1.0 + nu) * g)).abs() > 0.01 {
                diags.push(
                    Diagnostic::warning(
                        Some(loc),
                        "MAT1",
                        format!(
                            "E, G and NU are inconsistent: E / 2(1 + NU) = {:.6e}, G = {g:.6e}",
                            e / (2.0 * (1.0 + nu))
                        ),
                    )
                    .with_id(m.mid),
                );
            }
        }
    }
}

/// CQUAD4 that are narrow against their thickness and long against their width (the
/// shorter mean side under 3 t, the longer at least 4 times it): where such strips twist,
/// the residual bending flexibility takes the edge shear for bending and softens them, and
/// a strip one element wide cannot carry the edge shear at all and is too stiff
/// (docs/method.md, "The shell element's limit"). One warning for them all, at the first.
#[derive(Default)]
struct NarrowShells {
    count: usize,
    worst: f64,
    first: Option<(u32, Location, f64)>,
}

impl NarrowShells {
    /// One CQUAD4 of property `pid` with sound corners `p`.
    fn consider(&mut self, d: &Deck, pid: u32, eid: u32, loc: Location, p: &[Vector3<f64>; 4]) {
        // A PSHELL that bends (MID2 given) and its thickness.
        let Some(t) = d
            .pshell
            .find(pid, |p| p.pid)
            .and_then(|i| d.pshell.items[i].mid2.and(d.pshell.items[i].t))
            .filter(|t| *t > 0.0)
        else {
            return;
        };
        let a = 0.5 * ((p[1] - p[0]).norm() + (p[2] - p[3]).norm());
        let b = 0.5 * ((p[2] - p[1]).norm() + (p[3] - p[0]).norm());
        let (short, long) = (a.min(b), a.max(b));
        if short > 0.0 && short < 3.0 * t && long >= 4.0 * short {
            self.count += 1;
            self.worst = self.worst.max(long / short);
            self.first.get_or_insert((eid, loc, short / t));
        }
    }

    fn warning(&self) -> Option<Diagnostic> {
        let (eid, loc, ratio) = self.first?;
        Some(
            Diagnostic::warning(
                Some(loc),
                "CQUAD4",
                format!(
                    "{} CQUAD4 (this one {ratio:.2} thicknesses wide) are narrower than 3 times their thickness and at least 4 times as long as wide (up to {:.1} to 1): where such strips twist, the QUAD4 misses their stiffness (0.90 to 2.4 times Saint-Venant's twist in tests/macneal_harder.rs, its residual bending flexibility taking the edge shear for bending); mesh them nearer square (docs/method.md, \"The shell element's limit\")",
                    self.count, self.worst
                ),
            )
            .with_id(eid),
        )
    }
}

/// What `solve` would refuse, found by `check` too (issue 17, class 4): shells with a grid
/// repeated or of no area, a PSHELL of zero thickness, a negative density or CONM2 mass.
fn check_elements(d: &Deck, diags: &mut Vec<Diagnostic>) {
    let x = &d.frames.grid_basic;
    let at = |id: u32| d.grid_index(id).and_then(|g| x.get(g)).copied();
    // Checks one shell; its corners when they are sound.
    let mut shell = |card: &'static str, eid: u32, nodes: &[u32], loc: Location| {
        if let Some((k, g)) = nodes
            .iter()
            .enumerate()
            .find(|(k, g)| nodes[..*k].contains(g))
        {
            diags.push(
                Diagnostic::error(
                    Some(loc),
                    card,
                    format!(
                        "grid {g} stands twice among its grids (G{}): a {card} needs {} distinct grids{}",
                        k + 1,
                        nodes.len(),
                        if nodes.len() == 4 { " (a triangle is a CTRIA3)" } else { "" }
                    ),
                )
                .with_id(eid),
            );
            return None;
        }
        // Three or four corners, on the stack: a large deck has a million of these.
        let n = nodes.len().min(4);
        let mut p = [Vector3::zeros(); 4];
        for (k, &g) in nodes[..n].iter().enumerate() {
            p[k] = at(g)?;
        }
        let area = if n == 4 {
            (p[2] - p[0]).cross(&(p[3] - p[1])).norm() / 2.0
        } else {
            (p[1] - p[0]).cross(&(p[2] - p[0])).norm() / 2.0
        };
        let mut edges = [0.0; 4];
        for (k, e) in edges[..n].iter_mut().enumerate() {
            *e = (p[(k + 1) % n] - p[k]).norm();
        }
        let edges = &edges[..n];
        let edge = edges.iter().copied().fold(0.0, f64::max);
        if let Some(k) = edges.iter().position(|&s| s.is_nan() || s <= 1e-9 * edge) {
            diags.push(
                Diagnostic::error(
                    Some(loc),
                    card,
                    format!(
                        "its grids {} and {} coincide: a side of no length",
                        nodes[k],
                        nodes[(k + 1) % n]
                    ),
                )
                .with_id(eid),
            );
            return None;
        }
        if area.is_nan() || area <= 1e-10 * edge * edge {
            diags.push(
                Diagnostic::error(
                    Some(loc),
                    card,
                    format!("its grids enclose no area (area {area:.3e}, longest side {edge:.3e}): coincident or collinear grids"),
                )
                .with_id(eid),
            );
            return None;
        }
        Some(p)
    };
    let mut narrow = NarrowShells::default();
    for (e, loc) in d.cquad4.iter() {
        if let Some(p) = shell("CQUAD4", e.eid, &e.nodes, loc) {
            narrow.consider(d, e.pid, e.eid, loc, &p);
        }
    }
    for (e, loc) in d.ctria3.iter() {
        shell("CTRIA3", e.eid, &e.nodes, loc);
    }
    for (e, loc) in d.cshear.iter() {
        shell("CSHEAR", e.eid, &e.nodes, loc);
    }
    diags.extend(narrow.warning());
    check_signs(d, diags);
}

/// A shell with a membrane material and no thickness, a negative density, a negative mass.
fn check_signs(d: &Deck, diags: &mut Vec<Diagnostic>) {
    for (p, loc) in d.pshell.iter() {
        if p.t == Some(0.0) && p.mid1.is_some() {
            diags.push(
                Diagnostic::error(
                    Some(loc),
                    "PSHELL",
                    "T = 0: a shell with a membrane material needs a thickness above zero",
                )
                .with_id(p.pid),
            );
        }
    }
    let densities = d
        .mat1
        .iter()
        .map(|(m, loc)| ("MAT1", m.mid, m.rho, loc))
        .chain(d.mat8.iter().map(|(m, loc)| ("MAT8", m.mid, m.rho, loc)));
    for (card, mid, rho, loc) in densities {
        if rho < 0.0 {
            diags.push(
                Diagnostic::error(
                    Some(loc),
                    card,
                    format!("RHO {rho:e} is negative: a density is zero or more"),
                )
                .with_id(mid),
            );
        }
    }
    for (m, loc) in d.conm2.iter() {
        if m.mass < 0.0 {
            diags.push(
                Diagnostic::error(
                    Some(loc),
                    "CONM2",
                    format!("M {:e} is negative: a mass is zero or more", m.mass),
                )
                .with_id(m.eid),
            );
        }
    }
}

/// Set ids: LOAD combinations, SPCADD/MPCADD and the case-control selections.
fn check_sets(d: &Deck, diags: &mut Vec<Diagnostic>) {
    let load_sets: HashSet<u32> = d
        .point_loads
        .items
        .iter()
        .map(|p| p.sid)
        .chain(d.pload4.items.iter().map(|p| p.sid))
        .chain(d.grav.items.iter().map(|p| p.sid))
        .chain(d.sload.items.iter().map(|p| p.sid))
        .collect();
    let combos: HashSet<u32> = d.load_combinations.items.iter().map(|l| l.sid).collect();
    let spc_sets: HashSet<u32> = d
        .spc
        .items
        .iter()
        .map(|s| s.sid)
        .chain(d.spc1.items.iter().map(|s| s.sid))
        .collect();
    let mpc_sets: HashSet<u32> = d.mpc.items.iter().map(|s| s.sid).collect();
    let spcadd: HashSet<u32> = d
        .set_add
        .items
        .iter()
        .filter(|s| !s.mpc)
        .map(|s| s.sid)
        .collect();
    let mpcadd: HashSet<u32> = d
        .set_add
        .items
        .iter()
        .filter(|s| s.mpc)
        .map(|s| s.sid)
        .collect();
    let methods: HashSet<u32> = d
        .eigrl
        .items
        .iter()
        .map(|e| e.sid)
        .chain(d.eigr.items.iter().map(|e| e.sid))
        .collect();

    for (l, loc) in d.load_combinations.iter() {
        for (_, s) in &l.terms {
            if !load_sets.contains(s) {
                diags.push(
                    Diagnostic::error(
                        Some(loc),
                        "LOAD",
                        format!(
                            "combines load set {s}, which no FORCE, MOMENT, PLOAD4 or GRAV defines"
                        ),
                    )
                    .with_id(l.sid),
                );
            }
        }
    }
    for (a, loc) in d.set_add.iter() {
        let known = if a.mpc { &mpc_sets } else { &spc_sets };
        for s in &a.sets {
            if !known.contains(s) {
                diags.push(
                    Diagnostic::error(
                        Some(loc),
                        a.card_name(),
                        format!("adds set {s}, which is not in the deck"),
                    )
                    .with_id(a.sid),
                );
            }
        }
    }
    for (key, sid, loc) in d.case.selections() {
        let found = match key {
            "LOAD" => load_sets.contains(&sid) || combos.contains(&sid),
            "SPC" => spc_sets.contains(&sid) || spcadd.contains(&sid),
            "MPC" => mpc_sets.contains(&sid) || mpcadd.contains(&sid),
            _ => methods.contains(&sid),
        };
        if !found {
            diags.push(Diagnostic::error(
                Some(loc),
                "CASE CONTROL",
                format!("{key} = {sid} selects a set the bulk data does not define"),
            ));
        }
    }
}

/// Resolves every coordinate system and grid position to basic.
fn resolve_frames(d: &mut Deck, diags: &mut Vec<Diagnostic>) {
    let grdset_cp = d.grdset.as_ref().map_or(0, |g| g.cp);
    let mut frames = Frames {
        systems: HashMap::new(),
        grid_basic: vec![Vector3::zeros(); d.grids.len()],
    };
    let mut pending2: Vec<usize> = (0..d.cord2.len()).collect();
    let mut pending1: Vec<usize> = (0..d.cord1.len()).collect();
    let mut pending_grids: Vec<usize> = (0..d.grids.len()).collect();
    let mut known_grid = vec![false; d.grids.len()];
    loop {
        let mut progress = false;
        pending2.retain(|&i| {
            let c = &d.cord2.items[i];
            let Some(rf) = frames.get(c.rid).copied() else {
                return true;
            };
            progress = true;
            let (a, b, p) = (rf.to_basic(c.a), rf.to_basic(c.b), rf.to_basic(c.c));
            match Frame::from_points(c.kind, a, b, p) {
                Some(f) => {
                    frames.systems.insert(c.cid, f);
                }
                None => diags.push(
                    Diagnostic::error(
                        Some(d.cord2.locs[i]),
                        c.card_name(),
                        "points A, B and C do not define a system (they coincide or are collinear)",
                    )
                    .with_id(c.cid),
                ),
            }
            false
        });
        pending_grids.retain(|&i| {
            let g = &d.grids.items[i];
            let cp = g.cp.unwrap_or(grdset_cp);
            let Some(f) = frames.get(cp) else { return true };
            frames.grid_basic[i] = f.to_basic(g.x);
            known_grid[i] = true;
            progress = true;
            false
        });
        pending1.retain(|&i| {
            let c = &d.cord1.items[i];
            let idx: Option<Vec<usize>> = c.g.iter().map(|&g| d.grids.find(g, |x| x.id)).collect();
            let Some(idx) = idx else { return false }; // a missing grid is reported by check_references
            if !idx.iter().all(|&k| known_grid[k]) {
                return true;
            }
            progress = true;
            let p = |k: usize| frames.grid_basic[idx[k]];
            match Frame::from_points(c.kind, p(0), p(1), p(2)) {
                Some(f) => {
                    frames.systems.insert(c.cid, f);
                }
                None => diags.push(
                    Diagnostic::error(
                        Some(d.cord1.locs[i]),
                        c.card_name(),
                        "grids G1, G2 and G3 are collinear or coincide",
                    )
                    .with_id(c.cid),
                ),
            }
            false
        });
        if !progress {
            break;
        }
    }
    report_unresolved(d, (&pending2, &pending1, &pending_grids), grdset_cp, diags);
    d.frames = frames;
}

/// The systems and grids left unresolved: a reference to a system not in the deck, or a
/// cycle (CORD2 through their RIDs, CORD1 through their grids, grids through their CP).
fn report_unresolved(
    d: &Deck,
    (pending2, pending1, pending_grids): (&[usize], &[usize], &[usize]),
    grdset_cp: u32,
    diags: &mut Vec<Diagnostic>,
) {
    let defined: HashSet<u32> = d
        .cord1
        .items
        .iter()
        .map(|c| c.cid)
        .chain(d.cord2.items.iter().map(|c| c.cid))
        .collect();
    for &i in pending2 {
        let c = &d.cord2.items[i];
        // A RID not in the deck at all is reported by check_references' logic here, else a cycle.
        let msg = if defined.contains(&c.rid) {
            format!("reference system {} cannot be resolved (the systems reference each other in a cycle)", c.rid)
        } else {
            format!(
                "references coordinate system {}, which is not in the deck",
                c.rid
            )
        };
        diags.push(Diagnostic::error(Some(d.cord2.locs[i]), c.card_name(), msg).with_id(c.cid));
    }
    for &i in pending1 {
        let c = &d.cord1.items[i];
        diags.push(
            Diagnostic::error(
                Some(d.cord1.locs[i]),
                c.card_name(),
                "its grids' positions depend on this system itself (a cycle)",
            )
            .with_id(c.cid),
        );
    }
    // Grids on an undefined CP were reported by check_references; a CP caught in a cycle here.
    let mut by_cp: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
    for &i in pending_grids {
        let cp = d.grids.items[i].cp.unwrap_or(grdset_cp);
        if defined.contains(&cp) {
            by_cp.entry(cp).or_default().push(i);
        }
    }
    for (cp, gs) in by_cp {
        let g = gs[0];
        diags.push(
            Diagnostic::error(
                Some(d.grids.locs[g]),
                "GRID",
                format!("coordinate system {cp} could not be resolved, so the position of this grid and {} more is unknown", gs.len() - 1),
            )
            .with_id(d.grids.items[g].id),
        );
    }
}
