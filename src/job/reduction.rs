//! Every node set of the recipe reduced to a beam model (the dissertation's Section 2.3,
//! docs/method.md): each member from its tip-load cases, the members joined into one model
//! and checked as the beam solver would take it.

use crate::beam::check::check_model;
use crate::reduce::model::{attachment_spring, join_reduced, reduce_member, NodeRead};
use crate::reduce::recipe::{Interpolation, NodeSet};
use crate::reduce::stiffness::ElementStiffness;
use crate::reduce::tip::Tip;
use fem2beam_converters::BeamModel;

use super::{per_set, unless_every_set_failed, FailedSet, Job, JobError};

/// One member of a node set as reduced: how its nodes read the structure, what each read,
/// the stiffness of every element as measured, the tip it was loaded through and what the
/// reduction warns of. Its beam (nodes, elements, inertia) is `model.members[k]` of the set.
#[derive(Clone, Debug)]
pub struct MemberReduction {
    pub name: String,
    /// The member's node count in this set.
    pub nodes: usize,
    pub interpolation: Interpolation,
    /// The normal of the planes that cut the member (unit, toward the tip) where the recipe
    /// gives a `cut`; None for planes normal to the axis.
    pub cut: Option<[f64; 3]>,
    pub readings: Vec<NodeRead>,
    pub stiffness: Vec<ElementStiffness>,
    pub tip: Tip,
    pub warnings: Vec<String>,
}

/// One node set reduced: its name (the node counts joined by '-'), its members, the beam
/// model they make, and what joining them warns of (a root held by its measured spring).
#[derive(Clone, Debug)]
pub struct SetReduction {
    pub set: String,
    pub members: Vec<MemberReduction>,
    pub model: BeamModel,
    pub warnings: Vec<String>,
}

impl Job {
    /// Reduces every node set. A set that cannot be reduced is named in the failed list and
    /// the others go on; every set failing is an error.
    pub fn reduce_sets(&mut self) -> Result<(Vec<SetReduction>, Vec<FailedSet>), JobError> {
        let mut done = Vec::new();
        let mut failed = Vec::new();
        for set in self.prep.recipe.node_sets(self.options.nodes) {
            let name = set.name();
            done.extend(per_set(&name, &mut failed, |w| self.reduce_set(&set, w))?);
        }
        unless_every_set_failed(done, failed)
    }

    /// One node set: each member reduced, the members joined, the model checked (what the
    /// beam solver would refuse fails the set by name, and is not returned). Every warning
    /// is also added to `said`, so that a set that fails keeps what led to it.
    pub fn reduce_set(
        &mut self,
        set: &NodeSet,
        said: &mut Vec<String>,
    ) -> Result<SetReduction, JobError> {
        let name = set.name();
        let mut members = Vec::new();
        let mut reduced = Vec::new();
        for mi in 0..self.prep.recipe.members.len() {
            self.tip_cases(mi)?;
            let p = &self.prep;
            let cases = self.tips[mi].as_ref().expect("solved above");
            let m = &p.recipe.members[mi];
            let layout = set.layouts[mi].clone();
            let mut red = reduce_member(
                &p.reading.deck,
                &p.assembled,
                &p.mass,
                m,
                &p.owners[mi],
                cases,
                layout.clone(),
            )?;
            if let Ok(axis) = m.axis(&layout) {
                let (deck, a) = (&p.reading.deck, &p.assembled);
                if let Some(spring) = attachment_spring(deck, a, &axis, &red, cases, &reduced) {
                    red.root = Some(spring);
                }
            }
            said.extend(red.warnings.iter().cloned());
            members.push(MemberReduction {
                name: m.name.clone(),
                nodes: layout.count(),
                interpolation: red.interpolation,
                cut: m
                    .cut
                    .and_then(|_| m.axis(&layout).ok())
                    .map(|a| a.cut.into()),
                readings: red.readings.clone(),
                stiffness: red.stiffness.clone(),
                tip: cases.tip.clone(),
                warnings: red.warnings.clone(),
            });
            reduced.push(red);
        }
        // Mounted parts after every member: each hangs on a member reduced above. What
        // they say is the set's to report, as the joining's is (they have no member entry).
        let mut part_warnings = Vec::new();
        for body in &self.prep.mounted {
            let red = body.reduced(&self.prep.assembled, &reduced)?;
            part_warnings.extend(red.warnings.iter().cloned());
            reduced.push(red);
        }
        let (model, mut warnings) = join_reduced(self.header(), reduced);
        warnings.splice(0..0, part_warnings);
        said.extend(warnings.iter().cloned());
        check_model(&model).map_err(|why| {
            JobError::Input(format!(
                "the reduced beam model is not one the beam solver takes: {why}"
            ))
        })?;
        Ok(SetReduction {
            set: name,
            members,
            model,
            warnings,
        })
    }
}
