//! `fem2beam solve DECK [--subcase N] [--modes N] [--json FILE] [--csv DIR]`: statics for every
//! subcase with a LOAD, modes for subcases with a METHOD (or when --modes asks), and the mass
//! properties of the grid point weight generator.
//!
//! JSON schema (version 1), units as in the deck:
//! ```text
//! { "schema": "fem2beam-solve/1", "units": "as in the deck",
//!   "mass": { "total": m, "cg": [x, y, z], "inertia_cg": [[...] x3], "reference_point": [...],
//!             "inertia_reference": [[...] x3], "wtmass": w },       input units, as GPWG
//!   "subcases": [ { "id": 1, "load_set": 1,
//!                   "displacements": [ { "grid": 401, "t": [t1, t2, t3], "r": [r1, r2, r3] } ],
//!                   "scalar_points": [ { "point": 7, "u": u } ],   with SPOINTs only
//!                   "applied_load": [fx, fy, fz, mx, my, mz],       about the basic origin
//!                   "spc_force": [fx, fy, fz, mx, my, mz],          resultant of reactions
//!                   "residual": r,        |K u - P| / |P| on the free set (refused over
//!                                         1e-3, noted as round-off over 1e-6)
//!                   "epsilon": e,         NASTRAN's EPSILON: u^T (P - K u) / u^T P
//!                   "max_ratio": q,       largest K_ii / D_i of the factor (refused over
//!                   "max_ratio_at": "GRID 12 component 3",   PARAM MAXRATIO, default 1e7)
//!                   "grounded": ["translation z", ...],   rigid motions elements to ground resist
//!                   "load_balance": b } ],   |applied + reactions| / (|applied| + |reactions|)
//!                                            with moments over the model's size,
//!                                            refused over 1e-3 when "grounded" is empty
//!   "autospc": ["GRID 12 component 6", ...],
//!   "modes": [ { "mode": 1, "eigenvalue": l, "frequency_hz": f, "generalized_mass": 1.0 } ],
//!   "sturm": { "shift": s, "below": n, "found": n, "complete": true } }
//! ```
//! Displacements are in each grid's CD frame, as NASTRAN prints them.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::json;

use fem2beam::bdf::{read_deck, Deck, ReadOptions};
use fem2beam::fem::mass::lumped_mass;
use fem2beam::fem::mass_properties::grid_point_weight;
use fem2beam::fem::solve::{assemble, dof_name, modes};
use fem2beam::fem::statics;
use fem2beam::report::atomic::write_atomic;

#[derive(Args, Debug)]
pub struct SolveArgs {
    /// The deck.
    pub deck: PathBuf,
    /// Solve only this subcase.
    #[arg(long)]
    pub subcase: Option<u32>,
    /// Compute this many modes (overrides EIGRL/EIGR; at most the free degrees of freedom).
    #[arg(long, value_parser = super::options::at_least_one)]
    pub modes: Option<usize>,
    /// Write every number as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write displacement and mode tables as CSV files into this folder.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write the mesh and its modes (--modes, the deck's METHOD, or 10) as a VTK XML
    /// unstructured grid (.vtu) for ParaView.
    #[arg(long)]
    pub vtk: Option<PathBuf>,
}

/// At most this many modes are extracted for a band with no ND (EIGRL V1, V2 alone).
const BAND_MODES: usize = 100;

/// The number of modes and the band (Hz) an eigenvalue method asks for.
fn method(deck: &Deck, sid: u32) -> (usize, Option<f64>, Option<f64>) {
    if let Some(e) = deck.eigrl.items.iter().find(|e| e.sid == sid) {
        return (
            e.nd.map_or(if e.v2.is_some() { BAND_MODES } else { 10 }, |n| n as usize),
            e.v1,
            e.v2,
        );
    }
    if let Some(e) = deck.eigr.items.iter().find(|e| e.sid == sid) {
        return (e.nd.or(e.ne).map_or(10, |n| n.max(1) as usize), e.f1, e.f2);
    }
    (10, None, None)
}

fn displacement_rows(deck: &Deck, u: &[f64]) -> Vec<serde_json::Value> {
    deck.grids
        .items
        .iter()
        .enumerate()
        .map(|(g, grid)| json!({ "grid": grid.id, "t": &u[6 * g..6 * g + 3], "r": &u[6 * g + 3..6 * g + 6] }))
        .collect()
}

/// The scalar points' displacements, after the grids' in the g-set.
fn scalar_rows(deck: &Deck, u: &[f64]) -> Vec<serde_json::Value> {
    let base = 6 * deck.grids.len();
    deck.scalar_points
        .iter()
        .enumerate()
        .map(|(s, id)| json!({ "point": id, "u": u[base + s] }))
        .collect()
}

fn csv_table(deck: &Deck, u: &[f64]) -> String {
    let mut s = String::from("grid,t1,t2,t3,r1,r2,r3\n");
    for (g, grid) in deck.grids.items.iter().enumerate() {
        let v = &u[6 * g..6 * g + 6];
        let _ = writeln!(
            s,
            "{},{:e},{:e},{:e},{:e},{:e},{:e}",
            grid.id, v[0], v[1], v[2], v[3], v[4], v[5]
        );
    }
    s
}

/// How a step stops the command: an error it has said (exit status 1), or one to report.
enum Halt {
    Said,
    Error(String),
}

impl From<String> for Halt {
    fn from(e: String) -> Self {
        Halt::Error(e)
    }
}

/// Says a solver's error and stops with status 1.
fn said(e: impl std::fmt::Display) -> Halt {
    say!("error: {e}");
    Halt::Said
}

pub fn run(a: SolveArgs) -> Result<ExitCode, String> {
    let r = read_deck(&a.deck, &ReadOptions::default());
    for d in r.diagnostics.items.iter() {
        say!("{}", d.render(&r.files));
    }
    if !r.is_usable() {
        return Ok(ExitCode::from(1));
    }
    match solve(&r.deck, &a) {
        Ok(()) => Ok(ExitCode::SUCCESS),
        Err(Halt::Said) => Ok(ExitCode::from(1)),
        Err(Halt::Error(e)) => Err(e),
    }
}

/// The deck's mass properties, its subcases' statics and its modes, said and written.
fn solve(deck: &Deck, a: &SolveArgs) -> Result<(), Halt> {
    let mut out = json!({ "schema": "fem2beam-solve/1", "units": "as in the deck" });
    if let Some(mass) = mass_properties(deck)? {
        out["mass"] = mass;
    }
    let cases: Vec<u32> = deck
        .case
        .cases()
        .into_iter()
        .filter(|c| a.subcase.is_none_or(|s| s == *c))
        .collect();
    if cases.is_empty() {
        return Err(format!("no subcase {} in the deck", a.subcase.unwrap_or(0)).into());
    }
    let mut subcases = Vec::new();
    let mut autospc: Vec<String> = Vec::new();
    let mut all_modes = Vec::new();
    let mut sturm = None;
    let bar = fem2beam::report::progress::Progress::new(2 * cases.len() as u64);
    for &sc in &cases {
        bar.step(&format!("subcase {sc}: assemble"));
        let wants_static = deck.case.selection(sc, "LOAD").is_some();
        let method_sid = deck.case.selection(sc, "METHOD");
        let wants_modes = a.modes.is_some() || method_sid.is_some() || a.vtk.is_some();
        if !wants_static && !wants_modes {
            continue;
        }
        let asm = assemble(deck, sc).map_err(said)?;
        for &d in &asm.reduction.autospc {
            let n = dof_name(deck, d);
            if !autospc.contains(&n) {
                autospc.push(n);
            }
        }
        bar.step(&format!("subcase {sc}: solve"));
        if wants_static {
            subcases.push(static_case(deck, &asm, sc, a)?);
        }
        if wants_modes && all_modes.is_empty() {
            sturm = modal_case(deck, &asm, sc, method_sid, a, &mut all_modes)?;
        }
    }
    if !autospc.is_empty() {
        say!(
            "AUTOSPC constrained {} degree(s) of freedom that nothing stiffens: {}",
            autospc.len(),
            autospc
                .iter()
                .take(10)
                .cloned()
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    out["subcases"] = json!(subcases);
    out["autospc"] = json!(autospc);
    bar.finish();
    out["modes"] = json!(all_modes);
    if let Some(c) = sturm {
        out["sturm"] = json!({ "shift": c.shift, "below": c.below, "found": c.found,
            "complete": c.complete() });
    }
    if let Some(path) = &a.json {
        let text = serde_json::to_string(&out).map_err(|e| e.to_string())?;
        write_atomic(path, text.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    Ok(())
}

/// The grids' mass, centre of gravity and inertia (GPWG), said, as the JSON's `mass`
/// (none where the mass cannot be formed; the error is said).
fn mass_properties(deck: &Deck) -> Result<Option<serde_json::Value>, Halt> {
    match lumped_mass(deck) {
        Ok(m) if grid_point_weight(deck, &m).total() == 0.0 => {
            say!("mass 0 at the grids: no centre of gravity");
            Ok(Some(
                json!({ "total": 0.0, "cg": null, "wtmass": deck.wtmass() }),
            ))
        }
        Ok(m) => {
            let mp = grid_point_weight(deck, &m);
            if let Some(why) = super::non_finite("mass properties", &mp) {
                return Err(said(why));
            }
            say!(
                "mass {:.6e} (input units; x WTMASS {} for mass units), CG ({:.6}, {:.6}, {:.6})",
                mp.total(),
                mp.wtmass,
                mp.cg[0],
                mp.cg[1],
                mp.cg[2]
            );
            Ok(Some(
                json!({ "total": mp.total(), "cg": mp.cg, "inertia_cg": mp.inertia_cg,
                "reference_point": mp.reference_point, "inertia_reference": mp.inertia_reference, "wtmass": mp.wtmass }),
            ))
        }
        Err(e) => {
            say!("mass properties: {e}");
            Ok(None)
        }
    }
}

/// Subcase `sc`'s statics: said, its displacements written as CSV where asked, and its JSON.
fn static_case(
    deck: &Deck,
    asm: &fem2beam::fem::solve::Assembled,
    sc: u32,
    a: &SolveArgs,
) -> Result<serde_json::Value, Halt> {
    let s = statics::solve(deck, asm, &[sc]).map_err(said)?.remove(0);
    // Over the grids' translations (scalar points follow them in the g-set).
    let peak = s.u[..6 * deck.grids.len()]
        .chunks(6)
        .map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
        .fold(0.0, f64::max);
    let ratio = s.max_ratio.map_or(String::new(), |(r, d)| {
        format!("; max ratio {r:.2e} at {}", dof_name(deck, d))
    });
    say!(
        "subcase {sc}: LOAD {}, peak translation {peak:.6e}; applied {:?}; reactions {:?}; residual {:.2e}; epsilon {:.2e}{ratio}; load balance {:.2e}{}",
        s.load_set,
        s.applied.map(|v| format!("{v:.6e}")),
        s.spc_resultant.map(|v| format!("{v:.6e}")),
        s.residual,
        s.epsilon,
        s.imbalance,
        if s.grounded.is_empty() {
            String::new()
        } else {
            format!(
                " (elements to ground resist {}: they carry what the reactions do not)",
                s.grounded.join(", ")
            )
        }
    );
    if let Some(w) = &s.warning {
        say!("warning: subcase {sc}: {w}");
    }
    if let Some(dir) = &a.csv {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let path = dir.join(format!("subcase_{sc}_displacements.csv"));
        write_atomic(&path, csv_table(deck, &s.u).as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    let mut case = json!({ "id": sc, "load_set": s.load_set, "displacements": displacement_rows(deck, &s.u),
        "applied_load": s.applied, "spc_force": s.spc_resultant,
        "residual": s.residual, "epsilon": s.epsilon, "load_balance": s.imbalance,
        "max_ratio": s.max_ratio.map(|(r, _)| r),
        "max_ratio_at": s.max_ratio.map(|(_, d)| dof_name(deck, d)),
        "grounded": s.grounded });
    if !deck.scalar_points.is_empty() {
        case["scalar_points"] = json!(scalar_rows(deck, &s.u));
    }
    Ok(case)
}

/// Subcase `sc`'s modes (EIGRL's band and count, or --modes): said with the Sturm check,
/// the mesh with its shapes written as VTK and the table as CSV where asked, each mode in
/// the band pushed to `all_modes`. Returns the Sturm count.
fn modal_case(
    deck: &Deck,
    asm: &fem2beam::fem::solve::Assembled,
    sc: u32,
    method_sid: Option<u32>,
    a: &SolveArgs,
    all_modes: &mut Vec<serde_json::Value>,
) -> Result<Option<fem2beam::fem::sturm::SturmCheck>, Halt> {
    let (n, v1, v2) = method_sid.map_or((10, None, None), |m| method(deck, m));
    let n = a.modes.unwrap_or(n);
    let free = asm.reduction.n_f();
    if n > free {
        say!("note: subcase {sc}: {n} modes asked for, but the model has {free} free degrees of freedom: {free} modes");
    }
    let sol = modes(asm, n.min(free)).map_err(said)?;
    if let (Some(v2), Some(last)) = (v2, sol.modes.last()) {
        if sol.modes.len() == n && last.frequency_hz < v2 {
            say!("warning: {n} modes found, all below V2 = {v2} Hz: the band may hold more (use --modes)");
        }
    }
    match &sol.sturm {
        Ok(c) if c.complete() => say!(
            "Sturm check: {} eigenvalue(s) below {:.6e}, as many modes found",
            c.below,
            c.shift
        ),
        Ok(c) => say!(
            "warning: Sturm check: {} eigenvalue(s) below {:.6e} but {} mode(s) found: a mode was missed",
            c.below,
            c.shift,
            c.found
        ),
        Err(e) => say!("warning: no Sturm check: {e}"),
    }
    if let Some(path) = &a.vtk {
        write_vtk(deck, asm, Some(&sol), path)?;
    }
    let values: Vec<[f64; 2]> = sol
        .modes
        .iter()
        .map(|m| [m.eigenvalue, m.frequency_hz])
        .collect();
    if let Some(why) = super::non_finite("modes", &values) {
        return Err(said(why));
    }
    let mut csv = String::from("mode,eigenvalue,frequency_hz,generalized_mass\n");
    for (k, m) in sol.modes.iter().enumerate() {
        if v1.is_some_and(|f| m.frequency_hz < f) || v2.is_some_and(|f| m.frequency_hz > f) {
            continue;
        }
        say!(
            "mode {:3}: eigenvalue {:.6e}, {:.6} Hz",
            k + 1,
            m.eigenvalue,
            m.frequency_hz
        );
        let _ = writeln!(csv, "{},{:e},{:e},1.0", k + 1, m.eigenvalue, m.frequency_hz);
        all_modes.push(json!({ "mode": k + 1, "eigenvalue": m.eigenvalue, "frequency_hz": m.frequency_hz, "generalized_mass": 1.0 }));
    }
    if let Some(dir) = &a.csv {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        write_atomic(&dir.join("modes.csv"), csv.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(sol.sturm.ok())
}

/// The mesh (with the modes where given) as a `.vtu`.
fn write_vtk(
    deck: &Deck,
    asm: &fem2beam::fem::solve::Assembled,
    modes: Option<&fem2beam::fem::solve::ModalSolution>,
    path: &std::path::Path,
) -> Result<(), String> {
    let grid = fem2beam::fem::mesh_vtk::mesh_grid(deck, &asm.frames, modes);
    let text = grid.to_vtu()?;
    write_atomic(path, text.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    say!(
        "wrote {} ({} points, {} cells{})",
        path.display(),
        grid.points.len(),
        grid.cells.len(),
        modes.map_or(String::new(), |m| format!(
            ", {} mode shapes",
            m.modes.len()
        ))
    );
    Ok(())
}
