//! The aero file's lifting members as SHARPy's aerodynamics file (docs/method.md, "The
//! SHARPy case"), on the element nodes of [`crate::stick::sharpy_fem`]: each element node's
//! chord, twist and the beam's place along the chord from the aero file at its station.
//!
//! SHARPy builds each strip along the material y axis, from -a c to (1 - a) c with a the
//! `elastic_axis`, turns it about x by `twist`, and then about z so that its first point
//! faces the stream (aerogrid's generate_strip: the twist before the turn). The delta vector
//! written is the node's e2, toward the leading edge, so that turn is a half turn, and it
//! reverses the twist's sense: on a member whose material z is the body's up, SHARPy's twist
//! pitches the section nose down. The twist written is therefore minus the aero file's
//! incidence there, and plus it where the material z points down (a left wing whose e1 runs
//! to its tip). Sections are flat (SHARPy's UVLM makes its own lift; the aero file's lift
//! slope, zero-lift angle, moment and drag are not its inputs) and control surfaces are not
//! written.

use super::aero_file::AeroFile;
use crate::stick::sharpy_fem::SharpyStructure;
use fem2beam_converters::sharpy::SharpyAero;
use nalgebra::Vector3;

/// A flat camber line, on enough points for SHARPy's quadratic interpolation of it.
fn flat_airfoil() -> Vec<[f64; 2]> {
    (0..=10).map(|i| [i as f64 / 10.0, 0.0]).collect()
}

/// The aerodynamics file of the members `aero` names, with `chord_panels` panels along each
/// chord, and notes on what it does not hold.
pub fn sharpy_aero(
    model: &fem2beam_converters::BeamModel,
    aero: &AeroFile,
    s: &SharpyStructure,
    chord_panels: usize,
) -> Result<(SharpyAero, Vec<String>), String> {
    for surf in &aero.surface {
        if !model.members.iter().any(|m| m.name == surf.member) {
            return Err(format!(
                "surface {}: the beam model has no member of that name",
                surf.member
            ));
        }
    }
    let ne = s.fem.num_elem;
    let up = Vector3::from(aero.body.up);
    let mut out = SharpyAero {
        airfoils: vec![flat_airfoil()],
        chord: vec![[0.0; 3]; ne],
        twist: vec![[0.0; 3]; ne],
        sweep: vec![[0.0; 3]; ne],
        airfoil_distribution: vec![[0; 3]; ne],
        surface_distribution: vec![-1; ne],
        surface_m: Vec::new(),
        m_distribution: "uniform".into(),
        aero_node: vec![false; s.fem.num_node],
        elastic_axis: vec![[0.0; 3]; ne],
        control_surface: vec![[-1; 3]; ne],
        control_surface_type: Vec::new(),
        control_surface_chord: Vec::new(),
        control_surface_hinge_coord: Vec::new(),
    };
    // SHARPy's surfaces, in the order their members' elements come.
    let mut surfaces: Vec<usize> = Vec::new();
    for (k, &(mi, stations)) in s.element_stations.iter().enumerate() {
        let name = &model.members[mi].name;
        let Some(si) = aero.surface.iter().position(|a| &a.member == name) else {
            continue;
        };
        let index = match surfaces.iter().position(|&x| x == si) {
            Some(i) => i,
            None => {
                surfaces.push(si);
                out.surface_m.push(chord_panels);
                surfaces.len() - 1
            }
        };
        let a = &aero.surface[si];
        let sense = if s.frames[k].row(2).transpose().dot(&up) < 0.0 {
            1.0
        } else {
            -1.0
        };
        for (j, &st) in stations.iter().enumerate() {
            let (chord, axis, twist) = (a.chord.at(st), a.axis.at(st), a.twist.at(st));
            if chord.is_nan() || chord <= 0.0 || !axis.is_finite() || !twist.is_finite() {
                return Err(format!(
                    "surface {name}: at station {st} the chord is not positive or the axis or twist is not a finite number"
                ));
            }
            out.chord[k][j] = chord;
            out.elastic_axis[k][j] = axis;
            out.twist[k][j] = sense * twist.to_radians();
        }
        out.surface_distribution[k] = index as i64;
        for &n in &s.fem.connectivities[k] {
            out.aero_node[n] = true;
        }
    }
    let mut notes = vec![
        "flat sections: the aero file's lift slope, zero-lift angle, moment and drag are not SHARPy's inputs (its UVLM makes its own lift)".to_string(),
        "SHARPy's aligned_grid turns each section's chord into the stream; on a swept member that chord is the normal section's, where fem2beam's lattice cuts the planform streamwise".to_string(),
    ];
    if !aero.control.is_empty() {
        let names: Vec<&str> = aero.control.iter().map(|c| c.name.as_str()).collect();
        notes.push(format!(
            "control surfaces not written: {}",
            names.join(", ")
        ));
    }
    if surfaces.is_empty() {
        return Err("no member the aero file names has an element".into());
    }
    Ok((out, notes))
}
