//! `fem2beam vlm FILE.avl [--alpha DEG]... [--beta DEG] [--json FILE]`: reads an AVL
//! geometry file ([`fem2beam::aero::avl_file`]) and solves it with fem2beam's vortex lattice,
//! laid out as AVL lays it out, printing what AVL's total forces (ST) print: CLtot, CDind
//! (near field), the Trefftz plane's CDff and e, CYtot, Cmtot, and CL_alpha per radian.
//! What the file holds that the lattice does not model is named, as a note where the
//! answer is still AVL's, as a warning where it is not.
//!
//! JSON schema (version 1):
//! ```text
//! { "schema": "fem2beam-vlm/1", "file": "...", "title": "...", "mach": m,
//!   "reference": { "area": s, "chord": c, "span": b, "point": [x, y, z] },
//!   "notes": ["..."], "warnings": ["..."], "panels": n,
//!   "cases": [ { "alpha_deg": a, "beta_deg": b, "CLtot": .., "CDind": .., "CDff": ..,
//!                "CYtot": .., "Cmtot": .., "e": .., "CLa": .. } ] }
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::json;

use fem2beam::aero::avl_file;
use fem2beam::aero::vlm::{solve, Flight};

#[derive(Args, Debug)]
pub struct VlmArgs {
    /// The AVL geometry file.
    pub file: PathBuf,
    /// Angles of attack in degrees (repeat for several; default 0).
    #[arg(long = "alpha", allow_hyphen_values = true, value_parser = super::options::finite)]
    pub alphas: Vec<f64>,
    /// Sideslip in degrees.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::options::finite)]
    pub beta: f64,
    /// Write every number as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

pub fn run(a: VlmArgs) -> Result<ExitCode, String> {
    let fail = |e: String| {
        say!("error: {e}");
        Ok(ExitCode::from(1))
    };
    let geometry = match avl_file::read(&a.file) {
        Ok(g) => g,
        Err(e) => return fail(e),
    };
    let alphas = if a.alphas.is_empty() {
        vec![0.0]
    } else {
        a.alphas.clone()
    };
    if let Some(bad) = alphas
        .iter()
        .chain([&a.beta])
        .find(|x| !x.is_finite() || x.abs() >= 90.0)
    {
        return fail(format!("angle {bad}: angles are finite and under 90 deg"));
    }
    let lattice = match geometry.lattice() {
        Ok(l) => l,
        Err(e) => return fail(format!("{}: {e}", a.file.display())),
    };
    for n in &geometry.notes {
        say!("note: {n}");
    }
    for w in &geometry.warnings {
        say!("warning: {w}");
    }
    let r = &geometry.reference;
    say!(
        "{}: {} surfaces, {} panels; Sref {}, Cref {}, Bref {}, Xref ({}, {}, {})",
        geometry.title,
        geometry.surfaces.len(),
        lattice.panels.len(),
        r.area,
        r.chord,
        r.span,
        r.point[0],
        r.point[1],
        r.point[2]
    );
    say!("| alpha (deg) | CLtot | CDind (near field) | CDff (Trefftz) | CYtot | Cmtot | e | CLa (/rad) |");
    say!("|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut cases = Vec::new();
    for &alpha in &alphas {
        match alpha_case(&lattice, r, alpha, a.beta, &a.file) {
            Ok(c) => cases.push(c),
            Err(e) => return fail(e),
        }
    }
    if let Some(path) = &a.json {
        let out = json!({
            "schema": "fem2beam-vlm/1",
            "file": a.file.display().to_string(),
            "title": geometry.title,
            "mach": geometry.mach,
            "reference": { "area": r.area, "chord": r.chord, "span": r.span, "point": r.point },
            "notes": geometry.notes,
            "warnings": geometry.warnings,
            "panels": lattice.panels.len(),
            "cases": cases,
        });
        super::write_json(path, &out)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The lattice at `alpha` (and `beta`), degrees: its totals said as a row of AVL's table
/// and as the JSON's case; CL_alpha by a central difference.
fn alpha_case(
    lattice: &fem2beam::aero::vlm::Lattice,
    r: &fem2beam::aero::vlm::Reference,
    alpha: f64,
    beta: f64,
    file: &std::path::Path,
) -> Result<serde_json::Value, String> {
    let aspect = r.span * r.span / r.area;
    let at = |alpha_deg: f64| {
        solve(
            lattice,
            r,
            &Flight {
                alpha_deg,
                beta_deg: beta,
            },
        )
    };
    let s = match at(alpha) {
        Ok(s) => s,
        Err(e) => return Err(format!("{}: alpha {alpha}: {e}", file.display())),
    };
    // CL_alpha by a central difference of half a degree: the lattice is linear in the
    // stream, so this is its slope to the difference's truncation (1e-5 relative).
    let (lo, hi) = match (at(alpha - 0.25), at(alpha + 0.25)) {
        (Ok(lo), Ok(hi)) => (lo, hi),
        (Err(e), _) | (_, Err(e)) => return Err(e),
    };
    let cla = (hi.cl - lo.cl) / 0.5f64.to_radians();
    let e = if s.cdi != 0.0 {
        (s.cl * s.cl + s.cy * s.cy) / (std::f64::consts::PI * aspect * s.cdi)
    } else {
        0.0
    };
    let totals = [
        ("CLtot", s.cl),
        ("CDind", s.cdi_near),
        ("CDff", s.cdi),
        ("CYtot", s.cy),
        ("Cmtot", s.cm),
        ("e", e),
        ("CLa", cla),
    ];
    if let Some((name, _)) = totals.iter().find(|(_, v)| !v.is_finite()) {
        return Err(format!(
            "alpha {alpha}: {name} is not a finite number: nothing is written"
        ));
    }
    say!(
        "| {alpha} | {:.5} | {:.6} | {:.6} | {:.5} | {:.5} | {:.4} | {:.4} |",
        s.cl,
        s.cdi_near,
        s.cdi,
        s.cy,
        s.cm,
        e,
        cla
    );
    Ok(json!({ "alpha_deg": alpha, "beta_deg": beta, "CLtot": s.cl,
        "CDind": s.cdi_near, "CDff": s.cdi, "CYtot": s.cy, "Cmtot": s.cm, "e": e,
        "CLa": cla }))
}
