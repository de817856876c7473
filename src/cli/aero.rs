//! `fem2beam aero RECIPE [--json FILE] [--out DIR]`: the spanwise coefficients of a beam
//! model from airfoil polars, the vortex lattice and whole-aircraft reference data
//! ([`fem2beam::aero::recipe`] describes the recipe, [`fem2beam::aero::distribution`] the
//! method). DIR (default: aero/ beside the recipe) receives
//! - aero.toml: the aero file for `flutter` and `trim`;
//! - aero.md: the totals against the reference before and after correction at every angle,
//!   and every node's coefficients at the design angle;
//! - lift.svg, drag.svg, moment.svg: the corrected loads along the span (per unit span, on
//!   unit dynamic pressure; the moment about the quarter chord) at every angle, members one
//!   after another;
//! - cl.svg, cd.svg, cm.svg: the totals against the angle of attack.
//!
//! JSON schema (version 1): `{ "schema": "fem2beam-aero/1", "recipe": "...",
//! "model": "...", "nodes": [...], "angles": [...], "laws": [...], "design_alpha_deg": a,
//! "fit_deg": [lo, hi], "lattice_panels": n, "warnings": [...] }`, the fields of
//! `Distribution` as named there.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::json;

use fem2beam::aero::distribution::{distribute, AngleLoads, Distribution, Totals};
use fem2beam::aero::fitted_file::aero_file;
use fem2beam::aero::recipe;
use fem2beam::report::atomic::write_atomic;
use fem2beam::report::svg::{line_plot, Series};

#[derive(Args, Debug)]
pub struct AeroArgs {
    /// The aero recipe (TOML).
    pub recipe: PathBuf,
    #[arg(long)]
    pub json: Option<PathBuf>,
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn totals_row(t: &Totals) -> String {
    format!("{:.5} | {:.5} | {:.5}", t.cl, t.cd, t.cm)
}

/// The Markdown report.
pub fn report(d: &Distribution, origin: &str) -> String {
    let mut s = format!(
        "# Spanwise aerodynamics\n\nFrom {origin}: {} nodes, {} lattice panels. Coefficients on \
         the reference area and chord; CM nose up about the reference point.\n\n\
         ## Totals\n\nThe lattice's induced drag from the Trefftz plane and from the forces on \
         its bound legs (near field): on a planar wing the two agree.\n\n| alpha (deg) | \
         reference CL | CD | CM | polars CL | CD | CM | lattice CL | CDi Trefftz | CDi near \
         | eta | before CL | CD | CM | after CL | CD | CM |\n|---:|---:|---:|---:|---:|---:|---:\
         |---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        d.nodes.len(),
        d.lattice_panels
    );
    for a in &d.angles {
        let reference = a
            .reference
            .as_ref()
            .map_or("- | - | -".to_string(), totals_row);
        s.push_str(&format!(
            "| {} | {reference} | {} | {} | {} | {} | {} | {} | {} |\n",
            a.alpha_deg,
            totals_row(&a.polar_totals),
            a.vlm_totals.map_or("-".into(), |t| format!("{:.5}", t.cl)),
            a.vlm_cdi.map_or("-".into(), |c| format!("{:.6}", c[0])),
            a.vlm_cdi.map_or("-".into(), |c| format!("{:.6}", c[1])),
            a.eta.map_or("-".into(), |e| format!("{e:.4}")),
            totals_row(&a.before_totals),
            totals_row(&a.after_totals)
        ));
    }
    s.push_str(&format!(
        "\n## Nodes\n\nThe aero file's laws: lift slope and zero-lift angle fitted over {} to {} \
         deg (misfit: the largest gap to the corrected cl there), cd0 and cm0 (quarter chord) \
         at the design angle {} deg.\n\n| node | member | station | chord | twist (deg) | \
         lift slope (/rad) | alpha0 (deg) | misfit | cd0 | cm0 |\n|---:|---|---:|---:|---:|\
         ---:|---:|---:|---:|---:|\n",
        d.fit_deg[0], d.fit_deg[1], d.design_alpha_deg
    ));
    for (n, l) in d.nodes.iter().zip(&d.laws) {
        s.push_str(&format!(
            "| {} | {} | {:.4} | {:.4} | {:.3} | {:.4} | {:.4} | {:.2e} | {:.5} | {:.5} |\n",
            n.node,
            n.member,
            n.station,
            n.chord,
            n.twist_deg,
            l.lift_slope,
            l.alpha0_deg,
            l.misfit,
            l.cd0,
            l.cm0
        ));
    }
    let warnings: Vec<&String> = d
        .warnings
        .iter()
        .chain(d.angles.iter().flat_map(|a| &a.warnings))
        .collect();
    if !warnings.is_empty() {
        s.push_str("\n## Warnings\n\n");
        for w in warnings {
            s.push_str(&format!("- {w}\n"));
        }
    }
    s
}

/// The nodes' positions along the span, members one after another.
fn path(d: &Distribution) -> Vec<f64> {
    let mut out = Vec::new();
    let (mut offset, mut last_member, mut last_end, mut first) = (0.0, "", 0.0, 0.0);
    for n in &d.nodes {
        if n.member != last_member {
            offset = last_end;
            first = n.station;
            last_member = &n.member;
        }
        let x = offset + n.station - first;
        last_end = x;
        out.push(x);
    }
    out
}

/// Per unit span on unit dynamic pressure: r^2 c cl, r^2 c cd, r^2 c^2 cm (quarter chord),
/// r the strip's share of the free stream.
fn spanwise_plot(d: &Distribution, what: &str, of: fn(&AngleLoads, usize, f64) -> f64) -> String {
    let x = path(d);
    let series: Vec<Series> = d
        .angles
        .iter()
        .map(|a| Series {
            name: format!("alpha {}", a.alpha_deg),
            points: (0..d.nodes.len())
                .map(|i| (x[i], a.speed_ratio[i].powi(2) * of(a, i, d.nodes[i].chord)))
                .collect(),
        })
        .collect();
    line_plot(
        &format!("Corrected {what} along the span"),
        "distance along the members",
        &format!("{what} per unit span / q"),
        &series,
    )
}

fn totals_plot(d: &Distribution, what: &str, of: fn(&Totals) -> f64) -> String {
    let mut series = Vec::new();
    let reference: Vec<(f64, f64)> = d
        .angles
        .iter()
        .filter_map(|a| a.reference.as_ref().map(|t| (a.alpha_deg, of(t))))
        .collect();
    if !reference.is_empty() {
        series.push(Series {
            name: "reference".into(),
            points: reference,
        });
    }
    let curve = |name: &str, f: &dyn Fn(&AngleLoads) -> Totals| Series {
        name: name.into(),
        points: d.angles.iter().map(|a| (a.alpha_deg, of(&f(a)))).collect(),
    };
    series.push(curve("2-D polars", &|a| a.polar_totals));
    series.push(curve("before correction", &|a| a.before_totals));
    series.push(curve("after correction", &|a| a.after_totals));
    line_plot(
        &format!("{what} of the aircraft"),
        "angle of attack (deg)",
        what,
        &series,
    )
}

pub fn run(a: AeroArgs) -> Result<ExitCode, String> {
    let fail = |e: String| {
        say!("error: {e}");
        Ok(ExitCode::from(1))
    };
    let loaded = match recipe::load(&a.recipe) {
        Ok(l) => l,
        Err(e) => return fail(e),
    };
    let text = std::fs::read_to_string(&loaded.model_path)
        .map_err(|e| format!("cannot read {}: {e}", loaded.model_path.display()))?;
    let model = match fem2beam_converters::BeamModel::from_json(&text) {
        Ok(m) => m,
        Err(e) => return fail(format!("{}: {e}", loaded.model_path.display())),
    };
    let d = match distribute(&loaded, &model) {
        Ok(d) => d,
        Err(e) => return fail(format!("{}: {e}", a.recipe.display())),
    };
    let origin = format!("{} on {}", a.recipe.display(), loaded.model_path.display());
    let file = match aero_file(&loaded.recipe, &d, &origin) {
        Ok(f) => f,
        Err(e) => return fail(e),
    };
    let out = a.out.clone().unwrap_or_else(|| {
        a.recipe
            .parent()
            .unwrap_or(std::path::Path::new("."))
            .join("aero")
    });
    if let Some(m) = super::non_finite("the aerodynamic distribution", &d) {
        return fail(m);
    }
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let write = |name: &str, text: &str| {
        let p = out.join(name);
        write_atomic(&p, text.as_bytes()).map_err(|e| format!("cannot write {}: {e}", p.display()))
    };
    write("aero.toml", &file)?;
    write("aero.md", &report(&d, &origin))?;
    write(
        "lift.svg",
        &spanwise_plot(&d, "lift", |a, i, c| c * a.after.cl[i]),
    )?;
    write(
        "drag.svg",
        &spanwise_plot(&d, "drag", |a, i, c| c * a.after.cd[i]),
    )?;
    write(
        "moment.svg",
        &spanwise_plot(&d, "moment (quarter chord)", |a, i, c| {
            c * c * a.after.cm[i]
        }),
    )?;
    write("cl.svg", &totals_plot(&d, "CL", |t| t.cl))?;
    write("cd.svg", &totals_plot(&d, "CD", |t| t.cd))?;
    write("cm.svg", &totals_plot(&d, "CM", |t| t.cm))?;
    if let Some(j) = &a.json {
        let mut v = serde_json::to_value(&d).map_err(|e| e.to_string())?;
        v["schema"] = json!("fem2beam-aero/1");
        v["recipe"] = json!(a.recipe.display().to_string());
        v["model"] = json!(loaded.model_path.display().to_string());
        super::write_json(j, &v)?;
    }
    let last = d.angles.iter().find(|x| x.alpha_deg == d.design_alpha_deg);
    say!(
        "{} nodes, {} lattice panels, {} angles; wrote {}{}",
        d.nodes.len(),
        d.lattice_panels,
        d.angles.len(),
        out.join("aero.toml").display(),
        last.map_or(String::new(), |x| format!(
            "; at alpha {}: CL {:.5} CD {:.5} CM {:.5}",
            x.alpha_deg, x.after_totals.cl, x.after_totals.cd, x.after_totals.cm
        ))
    );
    Ok(ExitCode::SUCCESS)
}
