//! A beam model's aeroelastic system: its lowest modes as generalised coordinates and the
//! strips of its lifting members ([`crate::aero::strips`]) moving with them, each mode's
//! bending and torsion share and its symmetry.

use nalgebra::{DMatrix, Matrix2xX, Matrix3, Vector3};

use super::system::{Strip, Structure};
use crate::aero::aero_file::AeroFile;
use crate::aero::strips::node_strips;
use crate::beam::modal;
use crate::beam::nonlinear::Deformed;
use fem2beam_converters::BeamModel;

/// What an in-vacuo mode does where the air sees it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ModeCharacter {
    pub frequency_hz: f64,
    /// Shares of the strips' motion in plunge and in pitch (pitch times semichord), by
    /// strip width: sum w h^2 and sum w (b theta)^2 over their total.
    pub bending: f64,
    pub torsion: f64,
    /// "symmetric" or "antisymmetric" about the body's plane of symmetry (through the
    /// origin, normal to forward x up) where strips stand in mirrored pairs (a whole
    /// aircraft); "" otherwise.
    pub symmetry: &'static str,
}

/// A beam model ready for flutter: the modal structure (mass-normalised: M = I,
/// K = diag omega^2), the strips, and each mode's character.
pub struct ModalSystem {
    pub structure: Structure,
    pub strips: Vec<Strip>,
    pub modes: Vec<ModeCharacter>,
    /// The mode shapes as columns, six basic components per node.
    pub shapes: DMatrix<f64>,
}

/// Each mode's bending and torsion shares, and its symmetry where strips pair up.
fn characters(
    strips: &[(Vector3<f64>, Strip)],
    freqs: &[f64],
    span: &Vector3<f64>,
) -> Vec<ModeCharacter> {
    // Mirrored pairs across the body's plane of symmetry (through the origin, normal to
    // `span` = forward x up): p and p - 2 (p . span) span, p on the positive side.
    let scale = strips
        .iter()
        .map(|(p, _)| p.norm())
        .fold(0.0, f64::max)
        .max(1e-300);
    let mut pairs = Vec::new();
    for (i, (p, _)) in strips.iter().enumerate() {
        let side = p.dot(span);
        if side > 1e-6 * scale {
            let mirror = p - span * (2.0 * side);
            if let Some(j) = strips
                .iter()
                .position(|(q, _)| (q - mirror).norm() < 1e-6 * scale)
            {
                pairs.push((i, j));
            }
        }
    }
    freqs
        .iter()
        .enumerate()
        .map(|(j, &f)| {
            let (mut h2, mut t2) = (0.0, 0.0);
            for (_, s) in strips {
                let b = s.section.semichord;
                h2 += s.width * s.motion[(0, j)].powi(2);
                t2 += s.width * (b * s.motion[(1, j)]).powi(2);
            }
            let total = (h2 + t2).max(f64::MIN_POSITIVE);
            let symmetry = if pairs.is_empty() {
                ""
            } else {
                let dot: f64 = pairs
                    .iter()
                    .map(|&(a, b)| {
                        strips[a].1.motion[(0, j)] * strips[b].1.motion[(0, j)]
                            + strips[a].1.motion[(1, j)] * strips[b].1.motion[(1, j)]
                    })
                    .sum();
                if dot >= 0.0 {
                    "symmetric"
                } else {
                    "antisymmetric"
                }
            };
            ModeCharacter {
                frequency_hz: f,
                bending: h2 / total,
                torsion: t2 / total,
                symmetry,
            }
        })
        .collect()
}

/// The modal structure (lowest `modes` modes) and the strips moving with them. `free`
/// drops the model's constraints to the ground (its ties between members stay), so that
/// the six rigid-body modes are among the coordinates.
pub fn modal_system(
    model: &BeamModel,
    aero: &AeroFile,
    modes: usize,
    wtmass: f64,
    free: bool,
) -> Result<ModalSystem, String> {
    modal_system_about(model, aero, modes, wtmass, free, None)
}

/// [`modal_system`] about a deformed state `about` (a nonlinear trim): the modes of small
/// motions about it ([`modal::modes_about`]), and the strips in their turned sections at
/// their displaced nodes.
pub fn modal_system_about(
    model: &BeamModel,
    aero: &AeroFile,
    modes: usize,
    wtmass: f64,
    free: bool,
    about: Option<&Deformed>,
) -> Result<ModalSystem, String> {
    let mut m = model.clone();
    if free {
        // Free flight lets go of the ground, not of the joints: ties between members (a
        // winglet on its wing, a fin on its attachment) stay.
        m.constraints.retain(|c| c.parts().1.is_some());
    }
    let (ids, found) = match about {
        Some(d) => modal::modes_about(&m, wtmass, modes, d)?,
        None => modal::modes(&m, wtmass, modes)?,
    };
    if found.is_empty() {
        return Err("the beam model has no modes".into());
    }
    let freqs: Vec<f64> = found.iter().map(|m| m.frequency_hz).collect();
    let slot: std::collections::HashMap<u32, usize> =
        ids.iter().enumerate().map(|(k, &id)| (id, k)).collect();
    let mut ms = shapes_system(
        model,
        aero,
        &freqs,
        about.map(|d| (d, &slot)),
        &|j, node| {
            let k = *slot.get(&node)?;
            Some(std::array::from_fn(|c| found[j].shape[6 * k + c]))
        },
    )?;
    ms.shapes = DMatrix::from_fn(6 * ids.len(), found.len(), |i, j| found[j].shape[i]);
    Ok(ms)
}

/// The modal system of any mass-normalised modes given at the beam's nodes: frequencies
/// (Hz) and `shape_at(mode, node)`, six basic components (the beam's own modes, or the
/// built-up model's read at the reference nodes). `about`: a deformed state and where its
/// nodes stand in it, turning and moving the strips with their nodes.
pub fn shapes_system(
    model: &BeamModel,
    aero: &AeroFile,
    freqs_hz: &[f64],
    about: Option<(&Deformed, &std::collections::HashMap<u32, usize>)>,
    shape_at: &dyn Fn(usize, u32) -> Option<[f64; 6]>,
) -> Result<ModalSystem, String> {
    let n = freqs_hz.len();
    if n == 0 {
        return Err("the beam model has no modes".into());
    }
    let omega2: Vec<f64> = freqs_hz
        .iter()
        .map(|f| (2.0 * std::f64::consts::PI * f).powi(2))
        .collect();
    let structure = Structure {
        mass: DMatrix::identity(n, n),
        damping: DMatrix::zeros(n, n),
        stiffness: DMatrix::from_diagonal(&nalgebra::DVector::from_vec(omega2)),
    };
    let positions: std::collections::HashMap<u32, [f64; 3]> = model
        .members
        .iter()
        .flat_map(|m| m.nodes.iter().map(|n| (n.id, n.position)))
        .collect();
    let mut strips = Vec::new();
    for mut ns in node_strips(model, aero)? {
        let mut p = Vector3::from(positions[&ns.node]);
        if let Some((d, slot)) = about {
            let k = *slot
                .get(&ns.node)
                .ok_or_else(|| format!("node {} is not in the deformed state", ns.node))?;
            let r = Matrix3::from_fn(|a, b| d.rotations[k][a][b]);
            ns.axes = r * ns.axes;
            ns.up = ns.axes.column(2).into_owned();
            ns.pitch_axis = ns.axes.column(0).into_owned();
            p += Vector3::from(d.displacements[k]);
        }
        let mut shapes = Vec::with_capacity(n);
        for j in 0..n {
            shapes.push(
                shape_at(j, ns.node).ok_or_else(|| format!("no mode shape at node {}", ns.node))?,
            );
        }
        let motion = Matrix2xX::from_fn(n, |r, j| {
            let sh = &shapes[j];
            if r == 0 {
                ns.up.dot(&Vector3::new(sh[0], sh[1], sh[2]))
            } else {
                ns.pitch_axis.dot(&Vector3::new(sh[3], sh[4], sh[5]))
            }
        });
        if ns.width > 0.0 {
            // The free stream (along -forward) less its part along the span.
            let v = -Vector3::from(aero.body.forward).normalize();
            let e1 = ns.axes.column(0);
            let speed_ratio = (v - e1 * v.dot(&e1)).norm().min(1.0);
            if speed_ratio < 1e-6 {
                return Err(format!(
                    "node {}: its strip's span runs along the free stream (check [body] forward)",
                    ns.node
                ));
            }
            strips.push((
                p,
                Strip {
                    section: ns.section,
                    width: ns.width,
                    motion,
                    speed_ratio,
                },
            ));
        }
    }
    let span = Vector3::from(aero.body.forward)
        .cross(&Vector3::from(aero.body.up))
        .normalize();
    let modes = characters(&strips, freqs_hz, &span);
    Ok(ModalSystem {
        structure,
        strips: strips.into_iter().map(|(_, s)| s).collect(),
        modes,
        shapes: DMatrix::zeros(0, n),
    })
}
