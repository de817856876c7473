//! The structure in bodies: the pieces that elements and rigid elements hold together, and
//! that only springs join to one another (skins stitched to a box by CBUSH bolts, a fin or a
//! control surface on spring hinges). A body that hangs on springs off the structure the root
//! holds does not move with the sections it stands in (its springs let it slide), so the
//! nodes do not read it unless the recipe chooses it (docs/method.md, "Bodies on springs").
//! Its mass and stiffness stay in the model: only the reading leaves it out.

use super::elements::for_each_element;
use crate::bdf::Deck;
use std::collections::{BTreeSet, HashMap, VecDeque};

/// Grids in bodies, and how many springs part each body from the ground.
pub struct Bodies {
    /// Per grid index: its body (the root of its union-find class).
    body: Vec<usize>,
    /// Per grid index: whether an element other than a spring touches it.
    structural: Vec<bool>,
    /// Per body root: the fewest springs between it and a constraint to ground; `None` when
    /// nothing grounds it (a free model, or one held only by the recipe's clamp).
    hops: Vec<Option<usize>>,
    /// The two-ended springs: their grids' indices and their card.
    springs: Vec<(usize, usize, &'static str)>,
    /// Per body root: the bodies one spring away.
    next: HashMap<usize, Vec<usize>>,
}

/// Breadth first over the springs from the bodies in `queue` (in order of their hops): each
/// spring counts 1, and a body is scanned again whenever a shorter way reaches it.
fn spread(hops: &mut [Option<usize>], queue: VecDeque<usize>, next: &HashMap<usize, Vec<usize>>) {
    let mut queue = queue;
    while let Some(b) = queue.pop_front() {
        let h = hops[b].unwrap_or(0) + 1;
        for &to in next.get(&b).map_or(&[][..], Vec::as_slice) {
            if hops[to].is_none_or(|t| t > h) {
                hops[to] = Some(h);
                queue.push_back(to);
            }
        }
    }
}

fn find(parent: &mut [usize], mut g: usize) -> usize {
    while parent[g] != g {
        parent[g] = parent[parent[g]];
        g = parent[g];
    }
    g
}

fn join(parent: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        parent[ra.max(rb)] = ra.min(rb);
    }
}

impl Bodies {
    /// Joins the grids of every element but springs, of every RBE2, RBE3, RBAR and MPC; ground
    /// is a grid's PS, GRDSET's PS, any SPC or SPC1, and a spring with one end.
    pub fn of(deck: &Deck) -> Bodies {
        let n = deck.grids.len();
        let index = |id: u32| deck.grid_index(id);
        let mut parent: Vec<usize> = (0..n).collect();
        let mut structural = vec![false; n];
        let bushes: std::collections::HashSet<u32> =
            deck.cbush.items.iter().map(|e| e.eid).collect();
        for_each_element(deck, |eid, _, nodes| {
            if bushes.contains(&eid) {
                return;
            }
            let g: Vec<usize> = nodes.iter().filter_map(|&id| index(id)).collect();
            for &k in &g {
                structural[k] = true;
            }
            for w in g.windows(2) {
                join(&mut parent, w[0], w[1]);
            }
        });
        let mut tie = |ids: &mut dyn Iterator<Item = u32>| {
            let g: Vec<usize> = ids.filter_map(index).collect();
            for w in g.windows(2) {
                join(&mut parent, w[0], w[1]);
            }
        };
        for r in &deck.rbe2.items {
            tie(&mut std::iter::once(r.gn).chain(r.gm.iter().copied()));
        }
        for r in &deck.rbe3.items {
            let grids = r.groups.iter().flat_map(|g| g.grids.iter().copied());
            tie(&mut std::iter::once(r.refgrid).chain(grids));
        }
        for r in &deck.rbar.items {
            tie(&mut [r.ga, r.gb].into_iter());
        }
        for m in &deck.mpc.items {
            tie(&mut m.terms.iter().map(|t| t.grid));
        }
        let body: Vec<usize> = (0..n).map(|g| find(&mut parent, g)).collect();

        // Springs: two-ended ones join bodies, one-ended ones ground theirs.
        let mut springs = Vec::new();
        let mut grounded_by_spring = BTreeSet::new();
        let two = |a: u32, b: Option<u32>| (index(a), b.and_then(index));
        for e in &deck.cbush.items {
            match two(e.ga, e.gb) {
                (Some(a), Some(b)) => springs.push((a, b, "CBUSH")),
                (Some(a), None) if e.gb.is_none() => {
                    grounded_by_spring.insert(body[a]);
                }
                _ => {}
            }
        }
        let scalar = deck
            .celas1
            .items
            .iter()
            .map(|e| (&e.ends, "CELAS1"))
            .chain(deck.celas2.items.iter().map(|e| (&e.ends, "CELAS2")));
        for (ends, card) in scalar {
            let g: Vec<Option<usize>> = ends
                .iter()
                .map(|e| e.as_ref().and_then(|e| index(e.grid)))
                .collect();
            match (g[0], g[1], ends[0].is_some() && ends[1].is_some()) {
                (Some(a), Some(b), _) => springs.push((a, b, card)),
                (Some(a), None, false) | (None, Some(a), false) => {
                    grounded_by_spring.insert(body[a]);
                }
                _ => {}
            }
        }

        // Breadth first from the ground: SPC'd bodies at 0 springs, spring-grounded at 1.
        let mut hops = vec![None; n];
        let mut queue = VecDeque::new();
        let grdset_ps = deck.grdset.as_ref().is_some_and(|g| !g.ps.is_empty());
        let mut ground = |g: usize, h: usize, hops: &mut Vec<Option<usize>>| {
            if hops[body[g]].is_none_or(|x| x > h) {
                hops[body[g]] = Some(h);
                queue.push_back(body[g]);
            }
        };
        for (g, grid) in deck.grids.items.iter().enumerate() {
            if grid.ps.map_or(grdset_ps, |p| !p.is_empty()) {
                ground(g, 0, &mut hops);
            }
        }
        let spc_grids = deck
            .spc
            .items
            .iter()
            .flat_map(|s| s.entries.iter().map(|e| e.0))
            .chain(deck.spc1.items.iter().flat_map(|s| s.grids.iter().copied()));
        for g in spc_grids.filter_map(index).collect::<Vec<_>>() {
            ground(g, 0, &mut hops);
        }
        for &b in &grounded_by_spring {
            ground(b, 1, &mut hops);
        }
        let mut next: HashMap<usize, Vec<usize>> = HashMap::new();
        for &(x, y, _) in &springs {
            next.entry(body[x]).or_default().push(body[y]);
            next.entry(body[y]).or_default().push(body[x]);
        }
        let mut order: Vec<usize> = queue.drain(..).collect();
        order.sort_by_key(|&b| hops[b]);
        spread(&mut hops, order.into(), &next);
        Bodies {
            body,
            structural,
            hops,
            springs,
            next,
        }
    }

    /// The springs between each body and the ground; where nothing among `candidates` is
    /// grounded (a free model, held only by the recipe's clamp), between each body and the
    /// candidates' largest body, which is then taken for the structure.
    fn hops_for(&self, candidates: &[bool]) -> Vec<Option<usize>> {
        let structural = |g: usize| candidates[g] && self.structural[g];
        if (0..candidates.len()).any(|g| structural(g) && self.hops[self.body[g]].is_some()) {
            return self.hops.clone();
        }
        let mut size: HashMap<usize, usize> = HashMap::new();
        for g in (0..candidates.len()).filter(|&g| structural(g)) {
            *size.entry(self.body[g]).or_default() += 1;
        }
        let mut hops = vec![None; self.hops.len()];
        // The largest, the lowest body root among equals: the same answer every run.
        if let Some((&largest, _)) = size
            .iter()
            .max_by_key(|&(&b, &n)| (n, std::cmp::Reverse(b)))
        {
            hops[largest] = Some(0);
            spread(&mut hops, VecDeque::from([largest]), &self.next);
        }
        hops
    }

    /// Of the structural grids in `candidates`, those whose body hangs on more springs than
    /// the nearest-grounded body among them (in a free model, than their largest body);
    /// none when every candidate body is as near.
    pub fn hung_on_springs(&self, candidates: &[bool]) -> Option<Vec<bool>> {
        let hops = self.hops_for(candidates);
        let hops_of = |g: usize| hops[self.body[g]];
        let structural = |g: usize| candidates[g] && self.structural[g];
        let nearest = (0..candidates.len())
            .filter(|&g| structural(g))
            .filter_map(hops_of)
            .min()?;
        let hung: Vec<bool> = (0..candidates.len())
            .map(|g| structural(g) && hops_of(g).is_none_or(|h| h > nearest))
            .collect();
        hung.iter().any(|&h| h).then_some(hung)
    }

    /// How many springs of each card join the `hung` grids to the rest.
    pub fn springs_from(&self, hung: &[bool]) -> Vec<(&'static str, usize)> {
        // By body: a spring may end on a grid no element touches (an RBE3's reference).
        let hung_bodies: BTreeSet<usize> = (0..hung.len())
            .filter(|&g| hung[g])
            .map(|g| self.body[g])
            .collect();
        let hangs = |g: usize| hung_bodies.contains(&self.body[g]);
        let mut count: Vec<(&'static str, usize)> = Vec::new();
        for &(a, b, card) in &self.springs {
            if hangs(a) != hangs(b) {
                match count.iter_mut().find(|c| c.0 == card) {
                    Some(c) => c.1 += 1,
                    None => count.push((card, 1)),
                }
            }
        }
        count
    }
}

/// What a member's reading leaves out: the grids of bodies that hang on springs, as a
/// sentence naming their properties and springs.
pub fn describe_hung(deck: &Deck, hung: &[bool], bodies: &Bodies) -> String {
    let mut pids = BTreeSet::new();
    let mut elements = 0;
    for_each_element(deck, |_, pid, nodes| {
        let g: Vec<usize> = nodes.iter().filter_map(|&n| deck.grid_index(n)).collect();
        if !g.is_empty() && g.iter().all(|&k| hung[k]) {
            elements += 1;
            pids.insert(pid);
        }
    });
    let grids = hung.iter().filter(|&&h| h).count();
    let springs: Vec<String> = bodies
        .springs_from(hung)
        .iter()
        .map(|(card, n)| format!("{n} {card}"))
        .collect();
    let pids: Vec<String> = pids.iter().map(u32::to_string).collect();
    format!(
        "{grids} grids of {elements} elements (property {}) hang on springs ({}) off the structure the root holds; the nodes do not read them (their mass and stiffness stay in the model): give `pids` or `eids` to choose the structure the nodes read; a part among them that moves as one body on its springs (a fin, a store) is carried as one by an `[[element_set]]` of its properties with `as = \"mounted\"`",
        pids.join(", "),
        if springs.is_empty() {
            "through other bodies".to_string()
        } else {
            springs.join(", ")
        }
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bdf::{read_deck_text, ReadOptions};

    /// Two strips of two CQUAD4 each, side by side along x (grids 1-6 at z = 0, 11-16 at
    /// z = 1), with the cards `extra` adds (what grounds and joins them).
    fn deck(extra: &str) -> Deck {
        let mut text =
            String::from("BEGIN BULK\nMAT1,1,7.0+4,,.3,2.7-9\nPSHELL,1,1,1.0\nPSHELL,2,1,1.0\n");
        for (base, z) in [(0, 0.0), (10, 1.0)] {
            for (k, (x, y)) in [
                (0.0, 0.0),
                (1.0, 0.0),
                (2.0, 0.0),
                (0.0, 1.0),
                (1.0, 1.0),
                (2.0, 1.0),
            ]
            .iter()
            .enumerate()
            {
                text += &format!("GRID,{},,{x:.1},{y:.1},{z:.1}\n", base + k + 1);
            }
            let pid = 1 + base / 10;
            text += &format!(
                "CQUAD4,{},{pid},{},{},{},{}\n",
                base + 1,
                base + 1,
                base + 2,
                base + 5,
                base + 4
            );
            text += &format!(
                "CQUAD4,{},{pid},{},{},{},{}\n",
                base + 2,
                base + 2,
                base + 3,
                base + 6,
                base + 5
            );
        }
        text += extra;
        text += "ENDDATA\n";
        let r = read_deck_text(
            &text,
            "bodies.bdf",
            std::path::Path::new("."),
            &ReadOptions::default(),
        );
        assert!(r.is_usable(), "{:?}", r.diagnostics);
        r.deck
    }

    fn hung_ids(d: &Deck) -> Vec<u32> {
        let all = vec![true; d.grids.len()];
        let Some(hung) = Bodies::of(d).hung_on_springs(&all) else {
            return Vec::new();
        };
        (0..hung.len())
            .filter(|&g| hung[g])
            .map(|g| d.grids.items[g].id)
            .collect()
    }

    #[test]
    fn a_strip_on_scalar_springs_off_a_clamped_one_hangs() {
        let d = deck("SPC1,1,123456,1,4\nCELAS2,101,1.0+3,1,3,11,3\nCELAS2,102,1.0+3,6,3,16,3\n");
        assert_eq!(hung_ids(&d), vec![11, 12, 13, 14, 15, 16]);
        let b = Bodies::of(&d);
        let hung: Vec<bool> = (0..d.grids.len())
            .map(|g| d.grids.items[g].id > 10)
            .collect();
        assert_eq!(b.springs_from(&hung), vec![("CELAS2", 2)]);
    }

    #[test]
    fn a_strip_grounded_on_a_spring_still_holds_the_one_hung_off_it() {
        // The first strip on a one-ended CBUSH (1 spring from the ground), the second on a
        // CBUSH off the first (2): the second hangs.
        let d = deck(
            "PBUSH,9,K,1.+6,1.+6,1.+6,1.+6,1.+6,1.+6\nCBUSH,201,9,1,,,,,0\nCBUSH,202,9,3,13,,,,0\n",
        );
        assert_eq!(hung_ids(&d), vec![11, 12, 13, 14, 15, 16]);
    }

    #[test]
    fn strips_tied_by_a_rigid_element_are_one_body() {
        let d = deck("SPC1,1,123456,1,4\nRBE2,301,3,123456,13\nCELAS2,101,1.0+3,6,3,16,3\n");
        assert!(hung_ids(&d).is_empty());
    }

    #[test]
    fn in_a_free_model_the_largest_body_is_the_structure() {
        // No ground: the second strip, widened to three elements, is the larger body.
        let d = deck("GRID,17,,3.0,0.0,1.0\nGRID,18,,3.0,1.0,1.0\nCQUAD4,13,2,13,17,18,16\nCELAS2,101,1.0+3,1,3,11,3\n");
        assert_eq!(hung_ids(&d), vec![1, 2, 3, 4, 5, 6]);
    }
}
