//! A part carried as one rigid body on a measured spring (the recipe's `as = "mounted"`;
//! docs/method.md, "Mounted parts"). A control surface turns on its hinges against its
//! actuators, a store sways on its pylon: the beam cannot read such a part into its
//! sections, and lumping its mass rigidly into its slice makes the modes that move it too
//! stiff (swept_wing's aileron mode, +2%). Instead the part keeps its place in the
//! built-up model, and the beam model carries it as one node at its centre of gravity,
//! with its mass and inertia, tied to its host member's nearest node by the spring its own
//! inertial loads measure:
//!
//! - six loads at the centre of gravity (forces along basic X, Y, Z; moments about them
//!   times the part's radius), each spread over the part's grids in proportion to their
//!   mass, f_i = m_i S_i A^-1 P (the RBE3 spread of [`RigidFit::spread`] weighted by mass):
//!   a rigid acceleration's inertial load, which is what a mode below the part's own
//!   frequencies puts on it;
//! - the part's motion read through the same weights (the work-conjugate of those loads),
//!   less the host node's rigid motion carried to the centre of gravity: q = q_part -
//!   (u_h + theta_h x (x_cg - x_h), theta_h);
//! - C = Q P^-1 and the spring K = C^-1, as a root spring is made (see
//!   [`super::root::spring_from`]).
//!
//! Where the part moves with its host node to within [`RIGID_ROOT`] of its own motion, the
//! rigid link stays.

use nalgebra::{Matrix6, Vector3, Vector6};

use super::elements::for_each_element;
use super::inertia::basic_inertia;
use super::interpolation::{NodeFit, RigidFit};
use super::model::{nearest_host, NodeRead, ReducedMember};
use super::node_grid::NodeGrid;
use super::ownership::segment_distance;
use super::reading::NodeReading;
use super::recipe::{ElementSet, Interpolation, MemberRecipe, Treatment};
use super::root::{carried, spring_from, HostNode, RootSpring, RIGID_ROOT};
use super::stiffness::translations;
use super::tip::add_grid_forces;
use super::ReferenceAxis;
use crate::bdf::Deck;
use crate::fem::mass::LumpedMass;
use crate::fem::solve::Assembled;
use crate::fem::statics::solve_loads;
use crate::fem::FemError;
use fem2beam_converters::beam_model::{LumpedInertia, Member, Node};

/// A mounted part before its loads are solved: its grids and the member it hangs on.
#[derive(Clone, Debug)]
pub struct MountedPart {
    pub name: String,
    /// The host member's name as the set gives it (a polyline's name stands for all its
    /// segments), or the nearest member's.
    pub host: String,
    /// Deck grid indices: the grids of the set's elements that no other element shares,
    /// and the grids of no element that rigid elements hang on them.
    pub grids: Vec<usize>,
}

/// A mounted part with its inertia and its six load cases solved on the built-up model.
#[derive(Clone, Debug)]
pub struct MountedBody {
    pub part: MountedPart,
    pub mass: f64,
    /// Centre of gravity and inertia about it, basic.
    pub cg: Vector3<f64>,
    pub inertia: nalgebra::Matrix3<f64>,
    /// The mass-weighted fit at the centre of gravity over `part.grids`.
    pub fit: RigidFit,
    /// The loads at the centre of gravity, (F, M), and the g-set displacements under each.
    pub cases: [Vector6<f64>; 6],
    pub displacements: Vec<Vec<f64>>,
    /// What the static solve noted (digits lost to round-off, say).
    pub notes: Vec<String>,
}

/// The recipe's mounted sets as parts: each one's own grids and its host (the member it
/// names, else the member whose axis passes nearest its grids' centroid). Errors name the
/// set: one that owns no grid of its own, or names no member of the recipe.
pub fn mounted_parts(
    deck: &Deck,
    sets: &[ElementSet],
    members: &[MemberRecipe],
    axes: &[ReferenceAxis],
) -> Result<Vec<MountedPart>, String> {
    let mut out = Vec::new();
    for set in sets.iter().filter(|s| s.treatment == Treatment::Mounted) {
        let named = |e: String| format!("element set {}: {e}", set.name);
        let (pids, eids) = (
            set.pids.as_deref().unwrap_or(&[]),
            set.eids.as_deref().unwrap_or(&[]),
        );
        let mut mine = vec![false; deck.grids.len()];
        let mut shared = vec![false; deck.grids.len()];
        for_each_element(deck, |eid, pid, nodes| {
            let flag = if pids.contains(&pid) || eids.contains(&eid) {
                &mut mine
            } else {
                &mut shared
            };
            for g in nodes.iter().filter_map(|&id| deck.grid_index(id)) {
                flag[g] = true;
            }
        });
        let mut own: Vec<bool> = (0..mine.len()).map(|g| mine[g] && !shared[g]).collect();
        take_hung_grids(deck, &mut own);
        let grids: Vec<usize> = (0..own.len()).filter(|&g| own[g]).collect();
        if grids.is_empty() {
            return Err(named(
                "every grid of its elements is shared with other elements: it has no grid of its own to carry as a body"
                    .into(),
            ));
        }
        let host = match &set.host {
            Some(h) if members.iter().any(|m| m.is_part_of(h)) => h.clone(),
            Some(h) => {
                return Err(named(format!(
                    "`host` names {h}, which is no member of the recipe"
                )))
            }
            None => {
                let x = &deck.frames.grid_basic;
                let c = grids.iter().map(|&g| x[g]).sum::<Vector3<f64>>() / grids.len() as f64;
                let d = |a: &ReferenceAxis| segment_distance(&c, &a.start, &a.end);
                let k = (0..axes.len())
                    .min_by(|&i, &j| d(&axes[i]).total_cmp(&d(&axes[j])))
                    .ok_or_else(|| named("the recipe has no member to mount it on".into()))?;
                members[k].name.clone()
            }
        };
        out.push(MountedPart {
            name: set.name.clone(),
            host,
            grids,
        });
    }
    Ok(out)
}

/// Adds to the part's grids `own` every grid of no element that a rigid element ties to
/// them (an RBE2 hub carrying a CONM2, an RBE3's reference grid), through chains of them:
/// such a grid's mass moves with the part. A grid of an element (the host's grid at a
/// hinge's RBE2) stays out.
fn take_hung_grids(deck: &Deck, own: &mut [bool]) {
    let index = |id: u32| deck.grid_index(id);
    let mut links: Vec<Vec<usize>> = Vec::new();
    for e in &deck.rbe2.items {
        links.push(
            std::iter::once(e.gn)
                .chain(e.gm.iter().copied())
                .filter_map(index)
                .collect(),
        );
    }
    for e in &deck.rbar.items {
        links.push([e.ga, e.gb].into_iter().filter_map(index).collect());
    }
    for e in &deck.rbe3.items {
        let grids = e.groups.iter().flat_map(|g| g.grids.iter().copied());
        links.push(
            std::iter::once(e.refgrid)
                .chain(grids)
                .filter_map(index)
                .collect(),
        );
    }
    let mut element = vec![false; own.len()];
    for_each_element(deck, |_, _, nodes| {
        for g in nodes.iter().filter_map(|&id| index(id)) {
            element[g] = true;
        }
    });
    loop {
        let mut grew = false;
        for link in &links {
            if link.iter().any(|&g| own[g]) {
                for &g in link {
                    if !own[g] && !element[g] {
                        own[g] = true;
                        grew = true;
                    }
                }
            }
        }
        if !grew {
            break;
        }
    }
}

/// The part's inertia and its six inertial load cases solved on the built-up model `a`.
pub fn solve_body(
    deck: &Deck,
    a: &Assembled,
    mass: &LumpedMass,
    part: MountedPart,
) -> Result<MountedBody, FemError> {
    let named = |e: String| FemError::Model(format!("element set {}: {e}", part.name));
    let weighted: Vec<(usize, f64)> = part.grids.iter().map(|&g| (g, 1.0)).collect();
    let (total, cg, inertia) = basic_inertia(deck, mass, &weighted);
    if total.is_nan() || total <= 0.0 {
        return Err(named(
            "its grids carry no mass, so there is nothing to mount: keep it (`as = \"keep\"`)"
                .into(),
        ));
    }
    let x = &deck.frames.grid_basic;
    let w: Vec<f64> = part.grids.iter().map(|&g| mass.blocks[g][(0, 0)]).collect();
    let fit =
        RigidFit::weighted(cg, part.grids.iter().map(|&g| x[g]).collect(), w).map_err(|e| {
            named(format!(
                "its grids with mass do not fix a rigid motion ({e}): a part whose masses lie on a line (a store modelled as a stick of beams) cannot be read as one body from their translations; keep it (`as = \"keep\"`), or reduce it as a member of its own with `attach`"
            ))
        })?;
    let l = fit.radius().max(f64::MIN_POSITIVE);
    let cases: [Vector6<f64>; 6] = std::array::from_fn(|k| {
        let mut p = Vector6::zeros();
        p[k] = if k < 3 { 1.0 } else { l };
        p
    });
    let loads = cases
        .iter()
        .map(|p| {
            let mut v = vec![0.0; crate::fem::dofs::n_dofs(deck)];
            add_grid_forces(&mut v, a, &part.grids, &fit.spread(p));
            v
        })
        .collect();
    let solved = solve_loads(deck, a, loads).map_err(|e| {
        let e = e.to_string();
        // A model flying free has nothing to hold the part's loads against.
        let hint = if e.contains("mechanism") {
            "; its loads are solved with the recipe's subcase and the members' held roots: hold the model where its members' roots are (`root = \"clamp\"` or `root = { rbe3 = N }` on the first member)"
        } else {
            ""
        };
        named(format!("{e}{hint}"))
    })?;
    Ok(MountedBody {
        mass: total,
        cg,
        inertia,
        fit,
        cases,
        notes: solved.iter().filter_map(|s| s.warning.clone()).collect(),
        displacements: solved.into_iter().map(|s| s.u).collect(),
        part,
    })
}

impl MountedBody {
    /// What the body's node reads in the validation: its grids with their mass weights, as
    /// a member on its own RBE3.
    pub fn reading(&self, n_grids: usize) -> NodeReading {
        let mut grids = vec![false; n_grids];
        for &g in &self.part.grids {
            grids[g] = true;
        }
        NodeReading {
            grids,
            interpolation: Interpolation::Rbe3,
            rbe3: Some(vec![self.node_grid()]),
            ribs: None,
            tip: None,
        }
    }

    fn node_grid(&self) -> NodeGrid {
        NodeGrid::from(
            self.part
                .grids
                .iter()
                .copied()
                .zip(self.fit.weights().iter().copied())
                .collect::<Vec<_>>(),
        )
    }

    /// The body's spring against `host`'s node nearest its centre of gravity (see the
    /// module's comment), or none where it moves with that node.
    fn spring(&self, a: &Assembled, host: &HostNode) -> Option<RootSpring> {
        let l = self.fit.radius().max(f64::MIN_POSITIVE);
        let scaled = |q: &Vector6<f64>| {
            (q.fixed_rows::<3>(0).norm_squared() + (q.fixed_rows::<3>(3) * l).norm_squared()).sqrt()
        };
        let mut q = Matrix6::zeros();
        let mut r = Matrix6::zeros();
        let mut share: f64 = 0.0;
        let reading = self.node_grid();
        for (c, (p, u_g)) in self.cases.iter().zip(&self.displacements).enumerate() {
            let own = self.fit.motion(&translations(a, &reading, u_g));
            let relative = own - carried(&host.motion(a, u_g), &host.at, &self.cg);
            q.set_column(c, &relative);
            r.set_column(c, p);
            if scaled(&own) > 0.0 {
                share = share.max(scaled(&relative) / scaled(&own));
            }
        }
        if share.is_nan() || share < RIGID_ROOT {
            return None;
        }
        spring_from(&q, &r, l, share)
    }

    /// Whether the part does not move at all under its own loads: the deck holds it (its
    /// SPCs, a support), not its host.
    fn held_by_the_deck(&self, a: &Assembled) -> bool {
        let reading = self.node_grid();
        self.displacements.iter().all(|u_g| {
            let own = self.fit.motion(&translations(a, &reading, u_g));
            own.iter().all(|v| *v == 0.0)
        })
    }

    /// The body as a reduced member of one node, attached to its host (reduced among
    /// `earlier`) by its measured spring, or by a rigid link where it moves with the host;
    /// clamped where the deck holds it.
    pub fn reduced(
        &self,
        a: &Assembled,
        earlier: &[ReducedMember],
    ) -> Result<ReducedMember, FemError> {
        let (h, k) = nearest_host(earlier.iter().map(|r| &r.member), &self.part.host, &self.cg)
            .ok_or_else(|| {
                FemError::Model(format!(
                    "element set {}: its host {} has no node",
                    self.part.name, self.part.host
                ))
            })?;
        let host = &earlier[h];
        let node = &host.member.nodes[k];
        let spring = self.spring(
            a,
            &HostNode {
                grids: &host.fits.0[k],
                fit: &host.fits.1[k],
                at: Vector3::from(node.position),
            },
        );
        let frame = nalgebra::Matrix3::from_fn(|i, j| node.frame[i][j]);
        let local = frame * self.inertia * frame.transpose();
        let member = Member {
            name: self.part.name.clone(),
            nodes: vec![Node {
                id: 1,
                position: self.cg.into(),
                frame: node.frame,
                station: 0.0,
            }],
            elements: Vec::new(),
            inertia: vec![LumpedInertia {
                node: 1,
                mass: self.mass,
                cg_offset: [0.0; 3],
                inertia: std::array::from_fn(|i| std::array::from_fn(|j| local[(i, j)])),
            }],
        };
        let mut warnings: Vec<String> = self
            .notes
            .iter()
            .map(|n| format!("element set {}: its load cases: {n}", self.part.name))
            .collect();
        let held = self.held_by_the_deck(a);
        if held {
            warnings.push(format!(
                "element set {}: it does not move under its own inertial loads, so the deck holds it (its SPCs or a support), not {}: the beam model clamps it at its centre of gravity",
                self.part.name, host.member.name
            ));
        } else if spring.is_none() {
            warnings.push(format!(
                "element set {}: it moves with node {} of {} under its own inertial loads (within {:.1}% of its motion): the beam model ties it there by a rigid link",
                self.part.name, node.id, host.member.name, 100.0 * RIGID_ROOT
            ));
        }
        Ok(ReducedMember {
            member,
            interpolation: Interpolation::Rbe3,
            stiffness: Vec::new(),
            readings: vec![NodeRead {
                node: 1,
                station: 0.0,
                grids: self.part.grids.len(),
                from: 0.0,
                to: 0.0,
                condition: self.fit.condition(),
            }],
            root: spring,
            // Unattached, the joining clamps it (see super::model::join_members).
            attach: (!held).then(|| host.member.name.clone()),
            fits: (vec![self.node_grid()], vec![NodeFit::One(self.fit.clone())]),
            warnings,
            mounted: true,
        })
    }
}
