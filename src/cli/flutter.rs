//! `fem2beam flutter MODEL --aero AERO.toml --speeds A:B:N --density RHO [--modes N]
//! [--track N] [--inflow N | --theodorsen | --quasi-steady] [--free] [--wtmass W]
//! [--about-trim --gravity G [--control NAME]... [--thrust-node N] [--alpha DEG]
//! [--delta DEG] [--thrust T] [--flight-path DEG|free]] [--json FILE] [--out DIR]`: the flutter and divergence
//! boundaries of a beam-model file with unsteady strip aerodynamics at its nodes
//! ([`fem2beam::aeroelastic`]), linearised about the undeformed state or, with
//! `--about-trim`, about the nonlinear trim at each speed (the trim options as
//! `fem2beam trim` takes them). Speeds and density are in the model's units (for N, mm, t,
//! s: mm/s and t/mm^3).
//!
//! JSON schema (version 1):
//! ```text
//! { "schema": "fem2beam-flutter/1", "units": "...", "density": rho, "wake": "peters-6",
//!   "free": false, "about_trim": false,
//!   "modes": [ { "frequency_hz": f, "bending": b, "torsion": t, "symmetry": "" } ],
//!   "branches": [ { "mode": 1, "vacuum_frequency_hz": f,
//!                   "roots": [ { "speed": u, "re": s, "im": w, "frequency_hz": f,
//!                                "damping_g": g, "damping_ratio": z } ] } ],
//!   "crossings": [ { "mode": 2, "speed": u, "frequency_hz": f, "onset": true,
//!                    "participation": [ ... ] } ],
//!   "flutter": { ... the lowest onset, or null }, "divergence": u or null }
//! ```
//! The Markdown table (flutter.md) and the V-g and V-f plots (vg.svg, vf.svg) go to DIR.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::json;

use fem2beam::aeroelastic::about_trim::AboutTrim;
use fem2beam::aeroelastic::flutter::{parse_speeds, sweep_with, Sweep, LEAD};
use fem2beam::aeroelastic::modal_system::{modal_system, ModeCharacter};
use fem2beam::aeroelastic::system::{AeroelasticSystem, Wake};
use fem2beam::aeroelastic::trim::{Flight, TrimSetup};
use fem2beam::report::atomic::write_atomic;
use fem2beam::report::progress::Progress;
use fem2beam::report::svg::{line_plot, Series};

#[derive(Args, Debug)]
pub struct FlutterArgs {
    /// The beam-model file (JSON, the converters crate's format).
    pub model: PathBuf,
    /// The lifting surfaces: chord, reference-axis position and lift slope along members.
    #[arg(long)]
    pub aero: PathBuf,
    /// Speeds to sweep, A:B:N (N speeds from A to B), in the model's units.
    #[arg(long, value_name = "A:B:N")]
    pub speeds: String,
    /// Air density, in the model's units.
    #[arg(long, value_parser = super::options::positive, allow_hyphen_values = true)]
    pub density: f64,
    /// In-vacuo modes kept as generalised coordinates.
    #[arg(long, default_value_t = 10, value_parser = super::options::at_least_one)]
    pub modes: usize,
    /// The lowest modes followed across the sweep.
    #[arg(long, default_value_t = 6, value_parser = super::options::at_least_one)]
    pub track: usize,
    /// Peters' inflow states per strip.
    #[arg(long, default_value_t = 6, value_parser = super::options::inflow_states)]
    pub inflow: usize,
    /// Theodorsen's exact C(k) by p-k iteration, instead of inflow states.
    #[arg(long, conflicts_with = "quasi_steady")]
    pub theodorsen: bool,
    /// Quasi-steady aerodynamics (C(k) = 1).
    #[arg(long)]
    pub quasi_steady: bool,
    /// Free flight: drop the model's constraints to the ground (its ties between members
    /// stay), so the rigid-body modes take part.
    #[arg(long)]
    pub free: bool,
    /// Multiply masses by this (PARAM WTMASS of the deck the model came from).
    #[arg(long, default_value_t = 1.0, value_parser = super::options::mass_factor, allow_hyphen_values = true)]
    pub wtmass: f64,
    /// Linearise about the geometrically nonlinear trim at each speed.
    #[arg(long, requires = "gravity")]
    pub about_trim: bool,
    /// With --about-trim: gravity's acceleration, along the earth's vertical (the aero
    /// file's -up turned by the body pitch, as `fem2beam trim` takes it).
    #[arg(long, requires = "about_trim", value_parser = super::options::non_negative, allow_hyphen_values = true)]
    pub gravity: Option<f64>,
    /// With --about-trim: a control the trim deflects (repeat to link several).
    #[arg(long = "control", requires = "about_trim")]
    pub controls: Vec<String>,
    /// With --about-trim: the node the thrust acts at.
    #[arg(long, requires = "about_trim")]
    pub thrust_node: Option<u32>,
    /// With --about-trim: fix the angle of attack (degrees) instead of trimming lift.
    #[arg(long, requires = "about_trim", value_parser = super::options::finite, allow_hyphen_values = true)]
    pub alpha: Option<f64>,
    /// With --about-trim: fix the control deflection (degrees).
    #[arg(long, requires = "about_trim", value_parser = super::options::finite, allow_hyphen_values = true)]
    pub delta: Option<f64>,
    /// With --about-trim: fix the thrust.
    #[arg(long, requires = "about_trim", value_parser = super::options::finite, allow_hyphen_values = true)]
    pub thrust: Option<f64>,
    /// With --about-trim: the flight path's climb angle (degrees; 0, level flight, by
    /// default) or `free` (a glide, the thrust fixed).
    #[arg(long, requires = "about_trim", value_parser = super::trim::flight_path, allow_hyphen_values = true)]
    pub flight_path: Option<fem2beam::aeroelastic::trim::FlightPath>,
    /// Write every number as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write flutter.md, vg.svg and vf.svg here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn wake_name(w: Wake) -> String {
    match w {
        Wake::QuasiSteady => "quasi-steady".into(),
        Wake::Peters(n) => format!("peters-{n}"),
        Wake::Theodorsen => "theodorsen".into(),
    }
}

/// The Markdown summary.
pub fn table(s: &Sweep, modes: &[ModeCharacter], wake: Wake, units: &str) -> String {
    let mut t = format!(
        "# Flutter\n\nStrip aerodynamics ({}), units {units}.\n\n| mode | in vacuo (Hz) | bending | torsion | symmetry |\n|---:|---:|---:|---:|---|\n",
        wake_name(wake)
    );
    for (k, m) in modes.iter().enumerate() {
        t.push_str(&format!(
            "| {} | {:.4} | {:.2} | {:.2} | {} |\n",
            k + 1,
            m.frequency_hz,
            m.bending,
            m.torsion,
            m.symmetry
        ));
    }
    t.push_str("\n| mode | speed | frequency (Hz) | crossing |\n|---:|---:|---:|---|\n");
    for c in &s.crossings {
        t.push_str(&format!(
            "| {} | {:.6e} | {:.4} | {} |\n",
            c.mode,
            c.speed,
            c.frequency_hz,
            if c.onset { "onset" } else { "recovery" }
        ));
    }
    match &s.flutter {
        Some(f) => t.push_str(&format!(
            "\nFlutter: mode {} at {:.6e}, {:.4} Hz.\n",
            f.mode, f.speed, f.frequency_hz
        )),
        None => t.push_str("\nNo flutter in the speed range.\n"),
    }
    match s.divergence {
        Some(u) => t.push_str(&format!("Static divergence at {u:.6e}.\n")),
        None => t.push_str("No static divergence (or the model is free).\n"),
    }
    t
}

pub fn run(a: FlutterArgs) -> Result<ExitCode, String> {
    super::options::once_each("--control", &a.controls)?;
    let speeds = parse_speeds(&a.speeds)?;
    let fail = |e: String| {
        say!("error: {e}");
        Ok(ExitCode::from(1))
    };
    let (model, aero) = match super::beam_and_aero(&a.model, &a.aero) {
        Ok(x) => x,
        Err(super::FlightInput::Unreadable(e)) => return Err(e),
        Err(super::FlightInput::Invalid(e)) => return fail(e),
    };
    let wake = wake_of(&a);
    let about = AboutTrim {
        model: &model,
        aero: &aero,
        flight: Flight {
            speed: speeds[0],
            density: a.density,
            gravity: a.gravity.unwrap_or(0.0),
            wtmass: a.wtmass,
        },
        setup: TrimSetup {
            controls: a.controls.clone(),
            thrust_node: a.thrust_node,
            alpha: a.alpha.map(f64::to_radians),
            delta: a.delta.map(f64::to_radians),
            thrust: a.thrust,
            flight_path: a.flight_path.unwrap_or_default(),
            nonlinear: true,
            ..TrimSetup::default()
        },
        modes: a.modes,
        free: a.free,
    };
    // The first speed's system (the only one, unless about the trim) and the in-vacuo
    // modes' characters: of the undeformed model, or about the first trim.
    let first = if a.about_trim {
        about.at(speeds[0]).map(|(lin, _, ch)| (lin, ch))
    } else {
        modal_system(&model, &aero, a.modes, a.wtmass, a.free).and_then(|ms| {
            let sys = AeroelasticSystem::new(ms.structure, &ms.strips, a.density)?;
            Ok(((sys, None), ms.modes))
        })
    };
    let (first, characters) = match first {
        Ok(x) => x,
        Err(e) => return fail(format!("{}: {e}", a.model.display())),
    };
    // One step per speed solved, the lead-in's too.
    let progress = Progress::new((speeds.len() + LEAD - 1) as u64);
    progress.step(if a.about_trim {
        "speeds (trim, modes, roots)"
    } else {
        "speeds"
    });
    let system_at = |u: f64| {
        if a.about_trim && u != speeds[0] {
            about.system(u)
        } else {
            Ok(first.clone())
        }
    };
    let swept = sweep_with(&speeds, a.track, wake, system_at, &|| progress.tick());
    progress.finish();
    let s = match swept {
        Ok(s) => s,
        Err(e) => return fail(e),
    };
    let found = super::non_finite("flutter: modes", &characters)
        .or_else(|| super::non_finite("flutter: branches", &s.branches))
        .or_else(|| super::non_finite("flutter: crossings", &s.crossings))
        .or_else(|| super::non_finite("flutter: flutter", &s.flutter))
        .or_else(|| super::non_finite("flutter: divergence", &s.divergence));
    if let Some(m) = found {
        return fail(m);
    }
    let units = &model.header.provenance.units;
    let md = table(&s, &characters, wake, units);
    say_inline!("{md}");
    if let Some(dir) = &a.out {
        write_plots(dir, &md, &s)?;
    }
    if let Some(path) = &a.json {
        let out = json!({
            "schema": "fem2beam-flutter/1",
            "units": units,
            "density": a.density,
            "wake": wake_name(wake),
            "free": a.free,
            "about_trim": a.about_trim,
            "modes": characters,
            "branches": s.branches,
            "crossings": s.crossings,
            "flutter": s.flutter,
            "divergence": s.divergence,
        });
        super::write_json(path, &out)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The wake the options ask for.
fn wake_of(a: &FlutterArgs) -> Wake {
    if a.theodorsen {
        Wake::Theodorsen
    } else if a.quasi_steady || a.inflow == 0 {
        Wake::QuasiSteady
    } else {
        Wake::Peters(a.inflow)
    }
}

/// The table and the V-g and V-f plots into `dir`.
fn write_plots(
    dir: &std::path::Path,
    md: &str,
    s: &fem2beam::aeroelastic::flutter::Sweep,
) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let series = |f: &dyn Fn(&fem2beam::aeroelastic::flutter::Root) -> f64| -> Vec<Series> {
        s.branches
            .iter()
            .map(|b| Series {
                name: format!("mode {} ({:.2} Hz)", b.mode, b.vacuum_frequency_hz),
                points: b.roots.iter().map(|r| (r.speed, f(r))).collect(),
            })
            .collect()
    };
    // g of a real root is +-1e9; the plot shows the damping ratio's range instead.
    let vg = line_plot(
        "V-g",
        "speed",
        "damping g",
        &series(&|r| r.damping_g.clamp(-2.0, 2.0)),
    );
    let vf = line_plot(
        "V-f",
        "speed",
        "frequency (Hz)",
        &series(&|r| r.frequency_hz),
    );
    for (name, body) in [("flutter.md", md), ("vg.svg", &vg), ("vf.svg", &vf)] {
        let p = dir.join(name);
        write_atomic(&p, body.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_parse_and_bad_ones_say_why() {
        assert_eq!(parse_speeds("10:20:3").unwrap(), vec![10.0, 15.0, 20.0]);
        for bad in ["10:20", "0:20:5", "20:10:5", "10:20:1", "a:b:c"] {
            assert!(parse_speeds(bad).unwrap_err().contains("A:B:N"), "{bad}");
        }
    }
}
