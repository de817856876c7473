//! `fem2beam beam MODEL [--load NODE:FX,FY,FZ,MX,MY,MZ]... [--nonlinear] [--follower]
//! [--steps N] [--modes N] [--wtmass W] [--json FILE]`: solves a beam-model file (what
//! `reduce` writes, or one written by hand) with fem2beam's beam solver: statics under nodal
//! loads, linear or geometrically nonlinear, with the model's constraints; and its modes.
//!
//! JSON schema (version 1), units as in the model:
//! ```text
//! { "schema": "fem2beam-beam/1", "units": "...",
//!   "statics": { "nonlinear": false, "follower": false,
//!                "nodes": [ { "node": 1, "t": [t1, t2, t3], "r": [r1, r2, r3] } ],
//!                "reactions": [ { "constraint": "clamped node 1", "node": 1, "to": null,
//!                                 "load": [fx, fy, fz, mx, my, mz] } ] },     linear only
//!   "modes": [ { "mode": 1, "frequency_hz": f } ] }
//! ```
//! Basic components. Nonlinear rotations are rotation vectors (axis times angle) of each
//! node's rotation from its undeformed orientation.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::json;

use fem2beam::beam::nonlinear::{self, NodalLoad, Options};
use fem2beam::beam::{modal, statics};
use fem2beam_converters::BeamModel;

#[derive(Args, Debug)]
pub struct BeamArgs {
    /// The beam-model file (JSON, the converters crate's format).
    pub model: PathBuf,
    /// A nodal load, basic components: NODE:FX,FY,FZ,MX,MY,MZ (repeat for more).
    #[arg(long = "load", value_name = "NODE:FX,FY,FZ,MX,MY,MZ")]
    pub loads: Vec<String>,
    /// Geometrically nonlinear statics (co-rotational, Newton with load stepping).
    #[arg(long)]
    pub nonlinear: bool,
    /// With --nonlinear: the loads turn with their nodes.
    #[arg(long, requires = "nonlinear")]
    pub follower: bool,
    /// With --nonlinear: load increments to full load.
    #[arg(long, default_value_t = 10, requires = "nonlinear", value_parser = super::options::load_steps)]
    pub steps: usize,
    /// Compute this many modes.
    #[arg(long, value_parser = super::options::at_least_one)]
    pub modes: Option<usize>,
    /// Multiply masses by this (PARAM WTMASS of the deck the model came from).
    #[arg(long, default_value_t = 1.0, value_parser = super::options::mass_factor, allow_hyphen_values = true)]
    pub wtmass: f64,
    /// Write every number as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
}

/// `NODE:FX,FY,FZ,MX,MY,MZ`, missing trailing components zero.
fn parse_load(s: &str) -> Result<(u32, [f64; 6]), String> {
    let bad = || format!("--load {s}: expected NODE:FX,FY,FZ,MX,MY,MZ");
    let (node, rest) = s.split_once(':').ok_or_else(bad)?;
    let node: u32 = node.trim().parse().map_err(|_| bad())?;
    let parts: Vec<&str> = rest.split(',').collect();
    if parts.is_empty() || parts.len() > 6 {
        return Err(bad());
    }
    let mut v = [0.0f64; 6];
    for (k, p) in parts.iter().enumerate() {
        v[k] = p.trim().parse().map_err(|_| bad())?;
        if !v[k].is_finite() {
            return Err(format!("--load {s}: component {} is not finite", k + 1));
        }
    }
    Ok((node, v))
}

pub fn run(a: BeamArgs) -> Result<ExitCode, String> {
    // The options before the file: a bad load is named before any work.
    let loads: Vec<(u32, [f64; 6])> = a
        .loads
        .iter()
        .map(|s| parse_load(s))
        .collect::<Result<_, _>>()?;
    let text = std::fs::read_to_string(&a.model)
        .map_err(|e| format!("cannot read {}: {e}", a.model.display()))?;
    // Read and checked against itself before any work (issue 17: a file whose lengths or
    // node order contradict its nodes is another beam).
    let model = match BeamModel::from_json(&text)
        .map_err(|e| e.to_string())
        .and_then(|m| fem2beam::beam::check::check_model(&m).map(|_| m))
    {
        Ok(m) => m,
        Err(e) => {
            say!("error: {}: {e}", a.model.display());
            return Ok(ExitCode::from(1));
        }
    };
    let mut out = json!({ "schema": "fem2beam-beam/1", "units": model.header.provenance.units });
    let fail = |e: String| {
        say!("error: {}: {e}", a.model.display());
        Ok(ExitCode::from(1))
    };
    if !loads.is_empty() {
        let statics = if a.nonlinear {
            nonlinear_statics(&model, &loads, &a)
        } else {
            linear_statics(&model, &loads)
        };
        match statics {
            Ok(v) => out["statics"] = v,
            Err(e) => return fail(e),
        }
    }
    if let Some(n) = a.modes {
        let (_, found) = match modal::modes(&model, a.wtmass, n) {
            Ok(x) => x,
            Err(e) => return fail(e),
        };
        let hz: Vec<f64> = found.iter().map(|m| m.frequency_hz).collect();
        if let Some(m) = super::non_finite("modes: frequencies", &hz) {
            return fail(m);
        }
        let list: Vec<serde_json::Value> = found
            .iter()
            .enumerate()
            .map(|(k, m)| {
                say!("mode {:>3}: {:.6} Hz", k + 1, m.frequency_hz);
                json!({ "mode": k + 1, "frequency_hz": m.frequency_hz })
            })
            .collect();
        out["modes"] = json!(list);
    }
    if let Some(path) = &a.json {
        super::write_json(path, &out)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Nonlinear statics under the loads (followers where asked): said, and as the JSON's
/// `statics`.
fn nonlinear_statics(
    model: &BeamModel,
    loads: &[(u32, [f64; 6])],
    a: &BeamArgs,
) -> Result<serde_json::Value, String> {
    let nodal: Vec<NodalLoad> = loads
        .iter()
        .map(|(n, v)| NodalLoad {
            node: *n,
            force: [v[0], v[1], v[2]],
            moment: [v[3], v[4], v[5]],
            follower: a.follower,
        })
        .collect();
    let opts = Options {
        steps: a.steps,
        ..Options::default()
    };
    let d = nonlinear::solve(model, &nodal, &opts)?;
    if let Some(m) = super::non_finite("nonlinear statics: displacements", &d.displacements)
        .or_else(|| super::non_finite("nonlinear statics: rotations", &d.rotations))
    {
        return Err(m);
    }
    say!("nonlinear statics: {} Newton iterations", d.iterations);
    let nodes: Vec<serde_json::Value> = d
        .ids
        .iter()
        .enumerate()
        .map(|(i, id)| {
            let r = nalgebra::Matrix3::from_fn(|p, q| d.rotations[i][p][q]);
            let rv = nalgebra::Rotation3::from_matrix_unchecked(r).scaled_axis();
            say!(
                "  node {id:>6}: t ({:+.6e}, {:+.6e}, {:+.6e})  r ({:+.6e}, {:+.6e}, {:+.6e})",
                d.displacements[i][0],
                d.displacements[i][1],
                d.displacements[i][2],
                rv.x,
                rv.y,
                rv.z
            );
            json!({ "node": id, "t": d.displacements[i], "r": [rv.x, rv.y, rv.z] })
        })
        .collect();
    Ok(json!({ "nonlinear": true, "follower": a.follower, "nodes": nodes }))
}

/// Linear statics under the loads with the reactions: said, and as the JSON's `statics`.
fn linear_statics(
    model: &BeamModel,
    loads: &[(u32, [f64; 6])],
) -> Result<serde_json::Value, String> {
    let s = statics::solve(model, loads)?;
    if let Some(m) = super::non_finite("linear statics: displacements", &s.displacements)
        .or_else(|| super::non_finite("linear statics: reactions", &s.reactions))
    {
        return Err(m);
    }
    say!("linear statics:");
    let nodes: Vec<serde_json::Value> = s
        .displacements
        .iter()
        .map(|(id, u)| {
            say!(
                "  node {id:>6}: t ({:+.6e}, {:+.6e}, {:+.6e})  r ({:+.6e}, {:+.6e}, {:+.6e})",
                u[0],
                u[1],
                u[2],
                u[3],
                u[4],
                u[5]
            );
            json!({ "node": id, "t": [u[0], u[1], u[2]], "r": [u[3], u[4], u[5]] })
        })
        .collect();
    for r in &s.reactions {
        let l = r.load;
        say!(
            "  reaction, {}: ({:+.6e}, {:+.6e}, {:+.6e}, {:+.6e}, {:+.6e}, {:+.6e})",
            r.constraint,
            l[0],
            l[1],
            l[2],
            l[3],
            l[4],
            l[5]
        );
    }
    Ok(json!({ "nonlinear": false, "follower": false, "nodes": nodes, "reactions": s.reactions }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loads_parse_and_bad_ones_say_why() {
        assert_eq!(
            parse_load("21:0,0,1000").unwrap(),
            (21, [0.0, 0.0, 1000.0, 0.0, 0.0, 0.0])
        );
        assert_eq!(
            parse_load("3:1,2,3,4,5,6").unwrap().1,
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
        );
        for bad in ["21", "x:1", "2:1,2,3,4,5,6,7", "2:a"] {
            assert!(parse_load(bad).unwrap_err().contains("NODE:FX"), "{bad}");
        }
    }
}
