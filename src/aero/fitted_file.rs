//! The aero file `fem2beam aero` writes: the recipe's surfaces (chord, axis, twist) with
//! the fitted lift slope and zero-lift angle and the corrected drag and moment at the design
//! angle as tables over each member's nodes, and the recipe's controls and body axes.

use std::fmt::Write;

use super::aero_file::{AeroFile, Spanwise, Surface};
use super::distribution::Distribution;
use super::recipe::AeroRecipe;

/// The aero file of a recipe's surfaces, controls and body, and of each node's fitted law
/// (`Distribution`), as tables over each member's nodes; written by serde, so that it reads
/// back as [`AeroFile::parse`] reads any aero file. `origin` names the recipe and model in
/// its header comment. A number that is not finite is refused by its key: TOML would write
/// it as `nan`, which the aero file's check refuses on reading.
pub fn aero_file(recipe: &AeroRecipe, d: &Distribution, origin: &str) -> Result<String, String> {
    let surface = recipe
        .surface
        .iter()
        .map(|s| {
            let idx: Vec<usize> = (0..d.nodes.len())
                .filter(|&i| d.nodes[i].member == s.member)
                .collect();
            let of = |f: &dyn Fn(usize) -> f64| {
                Spanwise::Table(idx.iter().map(|&i| [d.nodes[i].station, f(i)]).collect())
            };
            Surface {
                member: s.member.clone(),
                chord: s.chord.clone(),
                axis: s.axis.clone(),
                lift_slope: of(&|i| d.laws[i].lift_slope),
                alpha0: of(&|i| d.laws[i].alpha0_deg),
                cm0: of(&|i| d.laws[i].cm0),
                cd0: of(&|i| d.laws[i].cd0),
                twist: s.twist.clone(),
            }
        })
        .collect();
    let file = AeroFile {
        surface,
        control: recipe.control.clone(),
        body: recipe.body.clone(),
    };
    if let Some(path) = crate::finite::first_non_finite(&file) {
        return Err(format!(
            "{path} is not a finite number: the aero file cannot hold it"
        ));
    }
    let body = toml::to_string(&file).map_err(|e| format!("the aero file: {e}"))?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# fem2beam aero file, written by `fem2beam aero` from {origin}.\n\
         # lift_slope (per radian) and alpha0 (deg): each node's line fitted to its corrected\n\
         # cl over body angles {} to {} deg; cd0 and cm0 (quarter chord): corrected, at the\n\
         # design angle {} deg. Stations along each member, as in the beam model.\n",
        d.fit_deg[0], d.fit_deg[1], d.design_alpha_deg
    );
    out += &body;
    Ok(out)
}
