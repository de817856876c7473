//! Validation of a beam model against the built-up model it came from (the dissertation's
//! Tables 2.1 and 2.2): the same tip loads on both, and the mass and centre of gravity.

use nalgebra::{Matrix3, Vector3, Vector6};

pub mod flutter;
pub mod gates;
pub mod pairing;
pub mod span;
pub mod unread;

use span::to_local;

use crate::bdf::Deck;
use crate::beam::inertia::point_masses;
use crate::beam::statics::solve as beam_solve;
use crate::fem::mass::LumpedMass;
use crate::fem::mass_properties::grid_point_weight;
use crate::fem::solve::Assembled;
use crate::fem::statics::solve_loads;
use crate::fem::FemError;
use crate::reduce::tip::Tip;
use fem2beam_converters::beam_model::{BeamModel, Member};

/// One tip-load comparison.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TipComparison {
    pub case: &'static str,
    /// Which component of the tip node's motion (1-6, local frame) is compared.
    pub component: usize,
    pub beam: f64,
    pub built_up: f64,
    pub error: f64,
}

/// The tip error (relative) beyond which a member reduced with the 4x4 section is pointed
/// to the whole one: issue 16's bound on the corpus decks.
pub const TIP_HINT: f64 = 0.03;

/// Where a member reduced with the 4x4 section (`whole` false) misses its built-up tip
/// response by more than [`TIP_HINT`], what to try: the whole 6x6 section, which gives each
/// tip case's reading back by construction.
pub fn section_hint(member: &str, tips: &[TipComparison], whole: bool) -> Option<String> {
    if whole {
        return None;
    }
    let worst = tips
        .iter()
        .filter(|t| t.error.abs() > TIP_HINT)
        .max_by(|a, b| a.error.abs().total_cmp(&b.error.abs()))?;
    Some(format!(
        "member {member}: the beam's tip response is {:+.2}% off the built-up model's under the {} with the 4x4 section, whose parts are measured apart (the shear with the twist held, outliers set aside, couplings beyond it left out): `section = \"6x6\"` carries the whole section the six tip cases measure and gives their readings back (docs/method.md, \"The whole section\")",
        100.0 * worst.error,
        worst.case
    ))
}

/// The three tip loads of Table 2.1 in a member's local frame: a vertical force (e3), an
/// in-plane force (e2) and a torsion moment (e1); magnitudes 1 and the member's length.
pub fn tip_cases(member: &Member) -> [(&'static str, Vector6<f64>, usize); 3] {
    let n = &member.nodes;
    let f = |r: usize| Vector3::new(n[0].frame[r][0], n[0].frame[r][1], n[0].frame[r][2]);
    let l = n.last().map_or(1.0, |t| t.station);
    let with = |v: Vector3<f64>, moment: bool| {
        if moment {
            Vector6::new(0.0, 0.0, 0.0, v.x, v.y, v.z)
        } else {
            Vector6::new(v.x, v.y, v.z, 0.0, 0.0, 0.0)
        }
    };
    [
        ("vertical force", with(f(2), false), 3),
        ("in-plane force", with(f(1), false), 2),
        ("torsion moment", with(f(0) * l, true), 4),
    ]
}

/// The built-up model's tip motion under the Table 2.1 loads: the load entering through the
/// member's `tip` (the reduction's, see [`crate::reduce::tip`]), the motion read back through
/// it, in the tip's local frame. It depends on the member's ends, not its node count: solve it once.
pub struct BuiltUpTip {
    pub cases: [(&'static str, Vector6<f64>, usize); 3],
    /// Per case: the tip's (u, theta) in its local frame.
    pub motion: Vec<[f64; 6]>,
    /// Per case: the whole built-up solution (six components per grid, CD frames), for the
    /// displacement along the span.
    pub solutions: Vec<Vec<f64>>,
    /// What the static solve noted of each case (see [`crate::fem::statics`]).
    pub notes: Vec<String>,
}

pub fn built_up_tip(
    deck: &Deck,
    a: &Assembled,
    member: &Member,
    tip: &Tip,
) -> Result<BuiltUpTip, FemError> {
    let (_, frame) = tip_node(member)?;
    let cases = tip_cases(member);
    let loads: Vec<Vec<f64>> = cases
        .iter()
        .map(|(_, p, _)| tip.load_vector(deck, a, p))
        .collect();
    let solved = solve_loads(deck, a, loads)?;
    let motion = solved
        .iter()
        .map(|s| {
            let m = tip.motion(deck, a, &s.u);
            to_local(&frame, std::array::from_fn(|k| m[k]))
        })
        .collect();
    Ok(BuiltUpTip {
        cases,
        motion,
        notes: solved.iter().filter_map(|s| s.warning.clone()).collect(),
        solutions: solved.into_iter().map(|s| s.u).collect(),
    })
}

/// [`tip_response`] for a member whose tip is a joint (see
/// [`crate::reduce::recipe::MemberRecipe::joint_at_tip`]): its tip node reads its end plane,
/// as the joined root reads its own, so the built-up tip motion of each case is read through
/// that node's fit (`reading`) rather than through the tip's loaded grids.
pub fn joint_tip_response(
    deck: &Deck,
    a: &Assembled,
    model: &BeamModel,
    member: usize,
    reading: &crate::reduce::reading::NodeReading,
    built: &BuiltUpTip,
) -> Result<Vec<TipComparison>, FemError> {
    let m = &model.members[member];
    let (_, frame) = tip_node(m)?;
    let vectors: Vec<&[f64]> = built.solutions.iter().map(|v| v.as_slice()).collect();
    let read = span::at_nodes(deck, a, m, reading, &vectors)?;
    let at_node = BuiltUpTip {
        motion: read
            .iter()
            .map(|nodes| to_local(&frame, *nodes.last().expect("a member has nodes")))
            .collect(),
        solutions: Vec::new(),
        notes: Vec::new(),
        ..*built
    };
    tip_response(model, member, &at_node)
}

/// A member's tip node and its local axes (rows e1, e2, e3 in basic).
fn tip_node(
    m: &Member,
) -> Result<(&fem2beam_converters::beam_model::Node, Matrix3<f64>), FemError> {
    let node = m
        .nodes
        .last()
        .ok_or_else(|| FemError::Model("the member has no nodes".into()))?;
    Ok((node, Matrix3::from_fn(|i, j| node.frame[i][j])))
}

/// The beam's tip response under the same loads, against the built-up model's (Table 2.1).
pub fn tip_response(
    model: &BeamModel,
    member: usize,
    built: &BuiltUpTip,
) -> Result<Vec<TipComparison>, FemError> {
    let m = &model.members[member];
    let (tip_node, frame) = tip_node(m)?;
    let mut out = Vec::new();
    for ((name, p, comp), fem) in built.cases.iter().zip(&built.motion) {
        let beam = beam_solve(model, &[(tip_node.id, std::array::from_fn(|k| p[k]))])
            .map_err(FemError::Model)?;
        let ub = beam.at(tip_node.id).unwrap_or([0.0; 6]);
        let (b, f) = (to_local(&frame, ub)[comp - 1], fem[comp - 1]);
        out.push(TipComparison {
            case: name,
            component: *comp,
            beam: b,
            built_up: f,
            error: (b - f) / f,
        });
    }
    Ok(out)
}

/// Total mass and CG of the beam model against the grid point weight generator (Table 2.2).
#[derive(Clone, Debug, serde::Serialize)]
pub struct MassComparison {
    pub beam_mass: f64,
    pub deck_mass: f64,
    pub beam_cg: [f64; 3],
    pub deck_cg: [f64; 3],
}

pub fn mass(
    deck: &Deck,
    lumped: &LumpedMass,
    model: &BeamModel,
) -> Result<MassComparison, FemError> {
    let gp = grid_point_weight(deck, lumped);
    // Every node's position by its id (the beam solver refuses an inertia at a node of no
    // member's), and every mass as a point mass there: lumped and element inertia alike.
    let nodes: Vec<&fem2beam_converters::beam_model::Node> =
        model.members.iter().flat_map(|m| &m.nodes).collect();
    let index = |id: u32| {
        nodes
            .iter()
            .position(|n| n.id == id)
            .ok_or(format!("node {id} is not in the model"))
    };
    let mut m = 0.0;
    let mut first = Vector3::zeros();
    for pm in point_masses(model, &index, None).map_err(FemError::Model)? {
        let cg = Vector3::from(nodes[pm.node].position) + pm.offset;
        m += pm.mass;
        first += cg * pm.mass;
    }
    let cg = if m > 0.0 { first / m } else { Vector3::zeros() };
    Ok(MassComparison {
        beam_mass: m,
        deck_mass: gp.total(),
        beam_cg: cg.into(),
        deck_cg: gp.cg,
    })
}

/// One built-up mode and the beam mode assigned to it (Table 2.3).
#[derive(Clone, Debug, serde::Serialize)]
pub struct ModePair {
    pub mode: usize,
    pub built_up_hz: f64,
    /// The beam mode the one-to-one assignment gave it (1-based; none when the beam has
    /// fewer modes than the built-up modes asked for).
    pub beam_mode: Option<usize>,
    pub beam_hz: Option<f64>,
    /// The assigned pair's MAC (0 without a beam mode).
    pub mac: f64,
    /// Whether the pair is the same mode: its MAC at least the threshold. A pair that is
    /// not has no frequency error.
    pub matched: bool,
    /// (beam - built-up) / built-up, for a matched pair only.
    pub error: Option<f64>,
    /// The beam modes of highest MAC with this one, best first (what a "no match" names).
    pub candidates: Vec<Candidate>,
    /// Both shapes per member at its nodes, (u, theta) in the member's local frame, each
    /// scaled to a largest translation (or twist times the member's length) of 1, the
    /// beam's sign matched to the built-up's (empty without a beam mode).
    pub built_up_shape: Vec<Vec<[f64; 6]>>,
    pub beam_shape: Vec<Vec<[f64; 6]>>,
    /// The share of the built-up mode's motion, on the grids the nodes read, that their
    /// sections' rigid motions do not carry (sums of squares over every member): what no
    /// beam can carry. Above [`DISTORTED`], the mode is not a beam's.
    pub section_distortion: f64,
    /// The share of the built-up mode's kinetic energy in grids no node reads moving
    /// relative to the beam's section nearest them (see [`unread`]): motion the beam holds
    /// rigid as lumped mass. Above [`UNREAD`], the beam cannot carry the mode.
    pub unread_motion: f64,
    /// The properties whose grids carry most of it (up to three, each over 1% of the mode's
    /// energy), with their shares; none names the grids of no element.
    pub unread_properties: Vec<(Option<u32>, f64)>,
    /// The mounted parts whose grids move apart from their rigid motion by over
    /// [`BODY_DISTORTED`] of the mode's motion on the grids read, with that share: a part
    /// that bends in the mode, which one body on a spring does not carry.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub body_distortion: Vec<(String, f64)>,
}

/// The section distortion (see [`ModePair::section_distortion`]) above which a built-up mode
/// is not a beam's: its sections change shape as it moves. The samples' and the corpus'
/// beam modes read under 0.03; box_beam's sixth mode 0.63 to 0.98 (a section mode),
/// wingbox_stitched's first four 0.30 to 0.51 (a box without ribs).
pub const DISTORTED: f64 = 0.1;

/// The fewest free components of the beam's nodes per mode compared: below it, different
/// modes look alike at the nodes and the MAC cannot tell them apart.
pub const FEW_COMPONENTS: usize = 2;

/// Said when the beam's nodes have fewer free components (six per node, less what the
/// constraints hold or tie) than [`FEW_COMPONENTS`] per mode compared: a member of one
/// element has one moving node, whose six numbers give any mode a MAC near 1 with another.
pub fn few_components(model: &BeamModel, modes: usize) -> Option<String> {
    let ids: std::collections::BTreeSet<u32> = model
        .members
        .iter()
        .flat_map(|m| m.nodes.iter().map(|n| n.id))
        .collect();
    let held: usize = model.constraints.iter().map(|c| c.parts().2).sum();
    let free = (6 * ids.len()).saturating_sub(held);
    (free < FEW_COMPONENTS * modes).then(|| {
        format!(
            "the beam's nodes have {free} free components for the {modes} modes compared: at so few, different modes look alike there, so the MACs and the pairing cannot tell them apart and a frequency error may compare different modes (give the members more nodes, or compare fewer modes with --modes)"
        )
    })
}

/// The unread motion (see [`ModePair::unread_motion`]) above which the beam cannot carry a
/// built-up mode: parts it holds rigid as lumped mass move on their own there.
pub const UNREAD: f64 = 0.05;

/// The built-up modes that move parts no node reads (see [`UNREAD`]), said as a sentence;
/// none when every mode carries them rigidly.
pub fn unread_modes(pairs: &[ModePair]) -> Option<String> {
    let listed: Vec<String> = pairs
        .iter()
        .filter(|p| p.unread_motion > UNREAD)
        .map(|p| {
            let by: Vec<String> = p
                .unread_properties
                .iter()
                .map(|(pid, e)| match pid {
                    Some(pid) => format!("property {pid} {:.0}%", 100.0 * e),
                    None => format!("grids of no element {:.0}%", 100.0 * e),
                })
                .collect();
            format!(
                "{} ({:.4} Hz, {:.0}%{}{})",
                p.mode,
                p.built_up_hz,
                100.0 * p.unread_motion,
                if by.is_empty() { "" } else { ": " },
                by.join(", ")
            )
        })
        .collect();
    (!listed.is_empty()).then(|| {
        format!(
            "built-up mode(s) {}: that share of their kinetic energy is in grids no node reads, moving relative to the section beside them (a control surface on its hinges, a fin, a part on springs or left out by `pids`, `eids` or `band`); the beam holds those as rigid lumped mass, so it cannot carry these modes: give such a part a member of its own (`attach` it to its host where it stands off the axis), or read it with the structure",
            listed.join(", ")
        )
    })
}

/// The built-up modes whose sections distort (see [`DISTORTED`]), said as a sentence; none
/// when every mode moves its sections as rigid bodies.
pub fn distorted_modes(pairs: &[ModePair]) -> Option<String> {
    let listed: Vec<String> = pairs
        .iter()
        .filter(|p| p.section_distortion > DISTORTED)
        .map(|p| {
            format!(
                "{} ({:.4} Hz, {:.0}%)",
                p.mode,
                p.built_up_hz,
                100.0 * p.section_distortion
            )
        })
        .collect();
    (!listed.is_empty()).then(|| {
        format!(
            "built-up mode(s) {}: that share of their motion on the grids the nodes read is not their sections' rigid motion, so their sections change shape as they move (a box without ribs, a skin on springs, a panel or a local mode); no beam carries that, and the beam's frequency against them measures the model's limit rather than the reduction",
            listed.join(", ")
        )
    })
}

/// The share of a mode's motion (as [`ModePair::section_distortion`]) above which a
/// mounted part is said to bend in it: swept_wing's aileron stays under it in its first
/// four modes, bwb's fin reads 2.7 and 2.9% in modes 3 and 4, where it bends as a cantilever.
pub const BODY_DISTORTED: f64 = 0.01;

/// A warning naming the modes in which a mounted part bends, or none.
pub fn bending_bodies(pairs: &[ModePair]) -> Option<String> {
    let listed: Vec<String> = pairs
        .iter()
        .flat_map(|p| {
            p.body_distortion.iter().map(move |(name, share)| {
                format!(
                    "{} ({:.4} Hz) bends {name} ({:.1}% of the mode's motion)",
                    p.mode,
                    p.built_up_hz,
                    100.0 * share
                )
            })
        })
        .collect();
    (!listed.is_empty()).then(|| {
        format!(
            "built-up mode(s) {}: a mounted part moves as one body on its spring in the beam, and there it changes shape; a part that bends in the modes compared is better a member of its own (`[[member]]` along it, with `attach` naming its host)",
            listed.join(", ")
        )
    })
}

/// A beam mode near a built-up one.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Candidate {
    pub beam_mode: usize,
    pub beam_hz: f64,
    pub mac: f64,
}

/// A beam mode among the first N that no matched pair uses: a mode the built-up model may
/// not have (or has beyond the modes compared), which a reviewer should see.
#[derive(Clone, Debug, serde::Serialize)]
pub struct UnpairedBeamMode {
    pub beam_mode: usize,
    pub beam_hz: f64,
    /// Its highest MAC with any built-up mode compared.
    pub best_mac: f64,
}

/// Table 2.3: the built-up modes paired one to one with the beam's, and the cross-MAC
/// matrices the pairing was made from.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ModeComparison {
    pub modes: Vec<ModePair>,
    /// The MAC below which a pair is "no match".
    pub match_mac: f64,
    pub unpaired_beam_modes: Vec<UnpairedBeamMode>,
    /// The beam modes' frequencies, the columns of the cross-MAC matrices.
    pub beam_hz: Vec<f64>,
    /// MAC[built-up mode][beam mode] over every member's nodes (what the pairing uses), for
    /// the N built-up modes and the N + 4 lowest beam modes.
    pub cross_mac: Vec<Vec<f64>>,
    /// The same per member, over that member's nodes only: where a mismatch lives.
    pub member_cross_mac: Vec<Vec<Vec<f64>>>,
}

impl ModeComparison {
    /// The matched pair of largest frequency error.
    pub fn worst_matched(&self) -> Option<&ModePair> {
        self.modes
            .iter()
            .filter(|p| p.error.is_some())
            .max_by(|a, b| {
                a.error
                    .unwrap_or(0.0)
                    .abs()
                    .total_cmp(&b.error.unwrap_or(0.0).abs())
            })
    }

    pub fn unmatched(&self) -> usize {
        self.modes.iter().filter(|p| !p.matched).count()
    }

    /// The lowest MAC over the assigned pairs.
    pub fn lowest_mac(&self) -> Option<f64> {
        self.modes.iter().map(|p| p.mac).reduce(f64::min)
    }
}

/// MAC(a, b) = (a . b)^2 / ((a . a)(b . b)) (docs/method.md).
pub fn mac(a: &[f64], b: &[f64]) -> f64 {
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    if aa == 0.0 || bb == 0.0 || !(ab.is_finite() && aa.is_finite() && bb.is_finite()) {
        0.0
    } else {
        ab * ab / (aa * bb)
    }
}

/// The cross-MAC matrix of `built` (rows) against `beam` (columns).
pub fn cross_mac(built: &[Vec<f64>], beam: &[Vec<f64>]) -> Vec<Vec<f64>> {
    built
        .iter()
        .map(|a| beam.iter().map(|b| mac(a, b)).collect())
        .collect()
}

/// The one-to-one pairs from a cross-MAC matrix and both models' frequencies: the
/// assignment of greatest total MAC ([`pairing::assign`]), each pair matched when its MAC
/// is at least `match_mac`, and the beam modes among the first N that no matched pair uses.
/// The shapes are left empty for the caller.
pub fn pair_modes(
    cross: &[Vec<f64>],
    built_up_hz: &[f64],
    beam_hz: &[f64],
    match_mac: f64,
) -> (Vec<ModePair>, Vec<UnpairedBeamMode>) {
    let assigned = pairing::assign(&pairing::matched_scores(cross, match_mac));
    let pairs: Vec<ModePair> = assigned
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let mac = j.map_or(0.0, |j| cross[i][j]);
            let matched = j.is_some() && mac >= match_mac;
            ModePair {
                mode: i + 1,
                built_up_hz: built_up_hz[i],
                beam_mode: j.map(|j| j + 1),
                beam_hz: j.map(|j| beam_hz[j]),
                mac,
                matched,
                error: j
                    .filter(|_| matched)
                    .map(|j| (beam_hz[j] - built_up_hz[i]) / built_up_hz[i]),
                candidates: pairing::best_candidates(&cross[i], 3)
                    .into_iter()
                    .map(|j| Candidate {
                        beam_mode: j + 1,
                        beam_hz: beam_hz[j],
                        mac: cross[i][j],
                    })
                    .collect(),
                built_up_shape: Vec::new(),
                beam_shape: Vec::new(),
                section_distortion: 0.0,
                unread_motion: 0.0,
                unread_properties: Vec::new(),
                body_distortion: Vec::new(),
            }
        })
        .collect();
    let n = built_up_hz.len().min(beam_hz.len());
    let unpaired = (0..n)
        .filter(|&j| {
            !pairs
                .iter()
                .any(|p| p.matched && p.beam_mode == Some(j + 1))
        })
        .map(|j| UnpairedBeamMode {
            beam_mode: j + 1,
            beam_hz: beam_hz[j],
            best_mac: cross.iter().map(|r| r[j]).fold(0.0, f64::max),
        })
        .collect();
    (pairs, unpaired)
}

/// The built-up model's modes `fem` (from [`crate::fem::solve::modes`], solved once),
/// interpolated at every member's nodes with the reduction's own fits (`readings`: what each
/// member's nodes read), paired one to one with the beam's by MAC over all the nodes' six
/// components ([`pair_modes`]).
pub fn modes(
    deck: &Deck,
    a: &Assembled,
    model: &BeamModel,
    readings: &[crate::reduce::reading::NodeReading],
    fem: &crate::fem::solve::ModalSolution,
    match_mac: f64,
) -> Result<ModeComparison, FemError> {
    let vectors: Vec<&[f64]> = fem.shapes_g.iter().map(|v| v.as_slice()).collect();
    let fits: Vec<_> = model
        .members
        .iter()
        .zip(readings)
        .map(|(m, r)| span::member_fits(deck, m, r))
        .collect::<Result<_, _>>()?;
    // [member][mode][node]: (u, theta) in basic.
    let built: Vec<Vec<Vec<[f64; 6]>>> =
        fits.iter().map(|f| span::read_at(a, f, &vectors)).collect();
    let (ids, beam) = crate::beam::modal::modes(model, deck.wtmass(), fem.modes.len() + 4)
        .map_err(FemError::Model)?;
    let slot: std::collections::HashMap<u32, usize> =
        ids.iter().enumerate().map(|(k, &id)| (id, k)).collect();
    // [mode][member][node] of the beam.
    let beam_at: Vec<Vec<Vec<[f64; 6]>>> = beam
        .iter()
        .map(|b| {
            model
                .members
                .iter()
                .map(|m| {
                    m.nodes
                        .iter()
                        .map(|n| {
                            let k = slot.get(&n.id).copied().unwrap_or(0);
                            std::array::from_fn(|c| b.shape[6 * k + c])
                        })
                        .collect()
                })
                .collect()
        })
        .collect();
    let flat = |nodes: &[[f64; 6]]| -> Vec<f64> { nodes.iter().flatten().copied().collect() };
    let whole = |per_member: &[Vec<[f64; 6]>]| -> Vec<f64> {
        per_member.iter().flat_map(|v| flat(v)).collect()
    };
    let built_flat: Vec<Vec<f64>> = (0..fem.modes.len())
        .map(|i| built.iter().flat_map(|m| flat(&m[i])).collect())
        .collect();
    let beam_flat: Vec<Vec<f64>> = beam_at.iter().map(|b| whole(b)).collect();
    let cross = cross_mac(&built_flat, &beam_flat);
    let member_cross_mac = (0..model.members.len())
        .map(|mi| {
            let rows: Vec<Vec<f64>> = (0..fem.modes.len()).map(|i| flat(&built[mi][i])).collect();
            let cols: Vec<Vec<f64>> = beam_at.iter().map(|b| flat(&b[mi])).collect();
            cross_mac(&rows, &cols)
        })
        .collect();
    let built_hz: Vec<f64> = fem.modes.iter().map(|m| m.frequency_hz).collect();
    let beam_hz: Vec<f64> = beam.iter().map(|b| b.frequency_hz).collect();
    let (mut pairs, unpaired_beam_modes) = pair_modes(&cross, &built_hz, &beam_hz, match_mac);
    // [member][mode]: (what the sections' rigid motions miss, the whole).
    let distortion: Vec<Vec<(f64, f64)>> = fits
        .iter()
        .map(|f| span::distortions(a, f, &vectors))
        .collect();
    let unread = unread::Unread::of(deck, model, readings).shares(a, &built, &vectors);
    for (i, p) in pairs.iter_mut().enumerate() {
        p.unread_motion = unread[i].share;
        p.unread_properties = unread[i]
            .properties
            .iter()
            .filter(|(_, e)| *e > 0.01)
            .take(3)
            .copied()
            .collect();
        let (off, all) = distortion
            .iter()
            .fold((0.0, 0.0), |(o, t), m| (o + m[i].0, t + m[i].1));
        p.section_distortion = if all > 0.0 { off / all } else { 0.0 };
        // A mounted part is one node with no element (see crate::reduce::mount).
        p.body_distortion = model
            .members
            .iter()
            .zip(&distortion)
            .filter(|(m, _)| m.elements.is_empty() && m.nodes.len() == 1)
            .map(|(m, d)| (m.name.clone(), if all > 0.0 { d[i].0 / all } else { 0.0 }))
            .filter(|(_, share)| *share > BODY_DISTORTED)
            .collect();
        let fem_i: Vec<Vec<[f64; 6]>> = built.iter().map(|m| m[i].clone()).collect();
        p.built_up_shape = local_shapes(model, &fem_i, 1.0);
        if let Some(j) = p.beam_mode.map(|j| j - 1) {
            let dot: f64 = built_flat[i]
                .iter()
                .zip(&beam_flat[j])
                .map(|(a, b)| a * b)
                .sum();
            let sign = if dot < 0.0 { -1.0 } else { 1.0 };
            p.beam_shape = local_shapes(model, &beam_at[j], sign);
        }
    }
    Ok(ModeComparison {
        modes: pairs,
        match_mac,
        unpaired_beam_modes,
        beam_hz,
        cross_mac: cross,
        member_cross_mac,
    })
}

/// A mode's shape per member (six basic components per node) in each member's local frame,
/// scaled so that its largest translation, or twist times its member's length, is `sign`.
fn local_shapes(model: &BeamModel, shape: &[Vec<[f64; 6]>], sign: f64) -> Vec<Vec<[f64; 6]>> {
    let local: Vec<(Vec<[f64; 6]>, f64)> = model
        .members
        .iter()
        .zip(shape)
        .map(|(m, nodes)| {
            let frame =
                nalgebra::Matrix3::from_fn(|i, j| m.nodes.first().map_or(0.0, |n| n.frame[i][j]));
            let l = m.nodes.last().map_or(1.0, |n| n.station);
            (nodes.iter().map(|v| to_local(&frame, *v)).collect(), l)
        })
        .collect();
    let top = local
        .iter()
        .flat_map(|(nodes, l)| {
            nodes
                .iter()
                .flat_map(move |v| [v[0].abs(), v[1].abs(), v[2].abs(), v[3].abs() * l])
        })
        .fold(0.0f64, f64::max);
    let s = if top > 0.0 { sign / top } else { sign };
    local
        .into_iter()
        .map(|(nodes, _)| nodes.iter().map(|v| v.map(|x| x * s)).collect())
        .collect()
}
