//! The aero file `fem2beam aero` writes: the recipe's surfaces (chord, axis, twist) with the
//! fitted lift slope and zero-lift angle and the corrected drag and moment at the design
//! angle as tables over each member's nodes, and the recipe's controls and body axes, in
//! the format [`crate::aeroelastic::beam_strips::AeroFile`] reads (flutter, trim).

use std::fmt::Write;

use super::distribution::Distribution;
use super::recipe::AeroRecipe;
use crate::aeroelastic::beam_strips::Spanwise;

/// A float as TOML takes it (Rust's shortest round-trip form); errors on a non-number.
fn number(v: f64, what: &str) -> Result<String, String> {
    if !v.is_finite() {
        return Err(format!("{what} is {v}: the aero file cannot hold it"));
    }
    let s = format!("{v:?}");
    Ok(if s.contains(['.', 'e', 'E']) {
        s
    } else {
        format!("{s}.0")
    })
}

fn spanwise(v: &Spanwise, what: &str) -> Result<String, String> {
    match v {
        Spanwise::Constant(c) => number(*c, what),
        Spanwise::Table(t) => table(t.iter().map(|p| (p[0], p[1])), what),
    }
}

fn table(rows: impl Iterator<Item = (f64, f64)>, what: &str) -> Result<String, String> {
    let mut parts = Vec::new();
    for (s, v) in rows {
        parts.push(format!("[{}, {}]", number(s, what)?, number(v, what)?));
    }
    Ok(format!("[{}]", parts.join(", ")))
}

/// The aero file's text. `origin` names the recipe and model in its header comment.
pub fn aero_file(recipe: &AeroRecipe, d: &Distribution, origin: &str) -> Result<String, String> {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# fem2beam aero file, written by `fem2beam aero` from {origin}.\n\
         # lift_slope (per radian) and alpha0 (deg): each node's line fitted to its corrected\n\
         # cl over body angles {} to {} deg; cd0 and cm0 (quarter chord): corrected, at the\n\
         # design angle {} deg. Stations along each member, as in the beam model.",
        d.fit_deg[0], d.fit_deg[1], d.design_alpha_deg
    );
    for s in &recipe.surface {
        let idx: Vec<usize> = (0..d.nodes.len())
            .filter(|&i| d.nodes[i].member == s.member)
            .collect();
        let of = |f: &dyn Fn(usize) -> f64, what: &str| {
            table(idx.iter().map(|&i| (d.nodes[i].station, f(i))), what)
        };
        let m = &s.member;
        let _ = writeln!(out, "\n[[surface]]\nmember = \"{m}\"");
        let _ = writeln!(out, "chord = {}", spanwise(&s.chord, "chord")?);
        let _ = writeln!(out, "axis = {}", spanwise(&s.axis, "axis")?);
        let _ = writeln!(out, "twist = {}", spanwise(&s.twist, "twist")?);
        let _ = writeln!(
            out,
            "lift_slope = {}",
            of(&|i| d.laws[i].lift_slope, &format!("{m}: lift_slope"))?
        );
        let _ = writeln!(
            out,
            "alpha0 = {}",
            of(&|i| d.laws[i].alpha0_deg, &format!("{m}: alpha0"))?
        );
        let _ = writeln!(
            out,
            "cm0 = {}",
            of(&|i| d.laws[i].cm0, &format!("{m}: cm0"))?
        );
        let _ = writeln!(
            out,
            "cd0 = {}",
            of(&|i| d.laws[i].cd0, &format!("{m}: cd0"))?
        );
    }
    for c in &recipe.control {
        let _ = writeln!(
            out,
            "\n[[control]]\nname = \"{}\"\nmember = \"{}\"\nfrom = {}\nto = {}\ncl_delta = {}\ncm_delta = {}",
            c.name,
            c.member,
            number(c.from, "from")?,
            number(c.to, "to")?,
            number(c.cl_delta, "cl_delta")?,
            number(c.cm_delta, "cm_delta")?
        );
    }
    let v = |x: [f64; 3]| -> Result<String, String> {
        Ok(format!(
            "[{}, {}, {}]",
            number(x[0], "body")?,
            number(x[1], "body")?,
            number(x[2], "body")?
        ))
    };
    let _ = writeln!(
        out,
        "\n[body]\nforward = {}\nup = {}",
        v(recipe.body.forward)?,
        v(recipe.body.up)?
    );
    Ok(out)
}
