//! Each node set's beam model against the built-up model, as the dissertation's Tables
//! 2.1-2.3 compare them: tip deflection and twist under each member's tip loads and the
//! displacement along the span, the total mass and CG, the modes paired one to one by MAC,
//! and the recipe's `[flutter]` on both.

use crate::fem::solve::ModalSolution;
use crate::reduce::model::member_reading;
use crate::reduce::reading::NodeReading;
use crate::reduce::recipe::SectionForm;
use crate::validate::flutter::FlutterComparison;
use crate::validate::span::{span_response, SpanCurve};
use crate::validate::{
    built_up_tip, joint_tip_response, mass, tip_response, BuiltUpTip, MassComparison,
    ModeComparison, TipComparison,
};

use super::{per_set, unless_every_set_failed, FailedSet, Job, JobError, SetReduction};

/// One member's tip loads in a node set, beam against built-up.
#[derive(serde::Serialize)]
pub struct MemberValidation {
    pub member: String,
    pub nodes: usize,
    pub tip: Vec<TipComparison>,
    pub span: Vec<SpanCurve>,
}

/// One node set: every member reduced, joined into one beam model, against the built-up
/// model.
#[derive(serde::Serialize)]
pub struct SetValidation {
    /// The set's name (its node counts joined by '-').
    pub set: String,
    pub members: Vec<MemberValidation>,
    pub mass: MassComparison,
    /// The mode pairs (`modes`), the cross-MAC matrices and the unpaired beam modes.
    #[serde(flatten)]
    pub modal: ModeComparison,
    /// The checks of `--require` this set missed (empty when none was asked or all passed).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub missed: Vec<String>,
    /// The recipe's `[flutter]`, beam and built-up side by side.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flutter: Option<FlutterComparison>,
}

/// The validations, the sets that could not be validated, and what the built-up tip cases
/// warned of (once per member: they do not depend on the node set).
pub struct Validated {
    pub sets: Vec<SetValidation>,
    pub failed: Vec<FailedSet>,
    pub warnings: Vec<String>,
}

impl Job {
    /// Validates every reduced set against the built-up model and its `modes` (see
    /// [`Job::built_up_modes`]). A set that cannot be validated is named in the failed list
    /// and the others go on; every set failing is an error.
    pub fn validate_sets(
        &mut self,
        sets: &[SetReduction],
        modes: &ModalSolution,
    ) -> Result<Validated, JobError> {
        // Each member's built-up tip response depends on its ends, not the node count.
        let mut built: Vec<Option<BuiltUpTip>> = self.tips.iter().map(|_| None).collect();
        // The grids that feed each member's interpolation, as the reduction chose them: the
        // built-up motion is read at the nodes through the same fits.
        let p = &self.prep;
        let fitted: Vec<NodeReading> = p
            .recipe
            .members
            .iter()
            .enumerate()
            .map(|(mi, m)| member_reading(&p.reading.deck, m, &p.axes[mi], &p.owners[mi]))
            .chain(
                p.mounted
                    .iter()
                    .map(|b| b.reading(p.reading.deck.grids.len())),
            )
            .collect();
        let mut done = Vec::new();
        let mut failed = Vec::new();
        let mut warnings = Vec::new();
        for s in sets {
            let work = |_: &mut Vec<String>| {
                self.validate_set(s, modes, &fitted, &mut built, &mut warnings)
            };
            done.extend(per_set(&s.set, &mut failed, work)?);
        }
        let (sets, failed) = unless_every_set_failed(done, failed)?;
        Ok(Validated {
            sets,
            failed,
            warnings,
        })
    }

    fn validate_set(
        &mut self,
        s: &SetReduction,
        fem_modes: &ModalSolution,
        fitted: &[NodeReading],
        built: &mut [Option<BuiltUpTip>],
        warnings: &mut Vec<String>,
    ) -> Result<SetValidation, JobError> {
        let model = &s.model;
        let mut per_member = Vec::new();
        for (mi, reduced) in s.members.iter().enumerate() {
            if built[mi].is_none() {
                let tip = self.tip_cases(mi)?.tip.clone();
                let p = &self.prep;
                let b = built_up_tip(&p.reading.deck, &p.assembled, &model.members[mi], &tip)?;
                for w in &b.notes {
                    warnings.push(format!(
                        "member {}: the built-up tip cases: {w}",
                        reduced.name
                    ));
                }
                built[mi] = Some(b);
            }
            let b = built[mi].as_ref().expect("solved above");
            let p = &self.prep;
            let tip = if p.recipe.members[mi].joint_at_tip {
                let (deck, a) = (&p.reading.deck, &p.assembled);
                joint_tip_response(deck, a, model, mi, &fitted[mi], b)?
            } else {
                tip_response(model, mi, b)?
            };
            // A member that asked for the whole section and fell back to the 4x4 was told
            // why by the reduction: no hint to ask for it again.
            let whole = self.prep.recipe.members[mi].section == SectionForm::SixBySix
                || model.members[mi]
                    .elements
                    .iter()
                    .any(|e| e.stiffness_6x6.is_some());
            if let Some(w) = crate::validate::section_hint(&reduced.name, &tip, whole) {
                warnings.push(format!("node set {}: {w}", s.set));
            }
            per_member.push(MemberValidation {
                member: reduced.name.clone(),
                nodes: reduced.nodes,
                tip,
                span: span_response(&p.reading.deck, &p.assembled, model, mi, &fitted[mi], b)?,
            });
        }
        let (p, o) = (&self.prep, &self.options);
        let (deck, asm) = (&p.reading.deck, &p.assembled);
        let mass = mass(deck, &p.mass, model)?;
        let modal = crate::validate::modes(deck, asm, model, fitted, fem_modes, o.match_mac)?;
        if let Some(w) = crate::validate::distorted_modes(&modal.modes) {
            warnings.push(format!("node set {}: {w}", s.set));
        }
        if let Some(w) = crate::validate::few_components(model, modal.modes.len()) {
            warnings.push(format!("node set {}: {w}", s.set));
        }
        if let Some(w) = crate::validate::bending_bodies(&modal.modes) {
            warnings.push(format!("node set {}: {w}", s.set));
        }
        if let Some(w) = crate::validate::unread_modes(&modal.modes) {
            warnings.push(format!("node set {}: {w}", s.set));
        }
        let missed = o.require.as_ref().map_or(Vec::new(), |r| {
            let tips: Vec<(&str, &[TipComparison])> = per_member
                .iter()
                .map(|m| (m.member.as_str(), m.tip.as_slice()))
                .collect();
            r.check(&tips, &mass, &modal)
        });
        let flutter = match &self.flutter {
            Some(f) => Some(crate::validate::flutter::flutter(
                deck, asm, model, fitted, fem_modes, &f.aero, &f.case,
            )?),
            None => None,
        };
        let v = SetValidation {
            set: s.set.clone(),
            members: per_member,
            mass,
            modal,
            missed,
            flutter,
        };
        // serde_json would write a NaN as null: the set fails by name instead.
        match crate::finite::first_non_finite(&v) {
            Some(path) => Err(JobError::Input(format!(
                "validation: {path} is not a finite number: nothing is written"
            ))),
            None => Ok(v),
        }
    }
}
