//! `fem2beam trim MODEL --aero AERO.toml --speed V --density RHO --gravity G
//! [--control NAME]... [--roll-control [-]NAME]... [--yaw-control [-]NAME]...
//! [--thrust-node N] [--alpha DEG] [--delta DEG] [--thrust T] [--flight-path DEG|free]
//! [--nonlinear] [--wtmass W] [--json FILE] [--out DIR]`: trims a beam-model file in steady
//! flight, level unless --flight-path says otherwise ([`fem2beam::aeroelastic::trim`]): body
//! angle of attack against the vertical balance, thrust against the horizontal one (or,
//! with the thrust fixed and `--flight-path free`, the glide angle), the linked controls'
//! deflection against the pitching moment. The weight acts along the earth's vertical,
//! turned into the body axes by the body pitch theta = alpha + gamma. A value given fixes
//! that unknown and drops its balance (pseudo-trim). Units are the model's; angles in
//! degrees.
//!
//! JSON schema (version 2):
//! ```text
//! { "schema": "fem2beam-trim/2", "units": "...", "speed": v, "density": rho,
//!   "alpha_deg": a, "flight_path_deg": g, "pitch_attitude_deg": a + g,
//!   "delta_deg": d, "thrust": t, "weight": w, "weight_body": [forward, up],
//!   "roll_delta_deg": r, "yaw_delta_deg": y,
//!   "residual": [vertical, horizontal, pitch, roll, yaw],
//!   "enforced": [true, true, false, false, false],
//!   "aero": { "up": l, "forward": f, "pitch": m, "lift": L, "drag": D },
//!   "strips": [ { "node": 3, "station": s, "width": w, "alpha": a (rad), "cl": c, "cd": c,
//!                 "cm": c, "lift": l, "drag": d, "moment": m, "force": [fx, fy, fz] } ],
//!   "displacements": [ { "node": 3, "t": [..], "r": [..] } ] }
//! ```
//! DIR receives trim.md and the spanwise lift plot lift.svg.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::json;

use fem2beam::aeroelastic::trim::{trim, Flight, FlightPath, TrimSetup, Trimmed};
use fem2beam::report::atomic::write_atomic;
use fem2beam::report::svg::{line_plot, Series};

#[derive(Args, Debug)]
pub struct TrimArgs {
    /// The beam-model file, held at one clamped node (the body).
    pub model: PathBuf,
    /// The lifting surfaces, their steady coefficients, the controls and the body axes.
    #[arg(long)]
    pub aero: PathBuf,
    #[arg(long, value_parser = super::options::positive, allow_hyphen_values = true)]
    pub speed: f64,
    #[arg(long, value_parser = super::options::positive, allow_hyphen_values = true)]
    pub density: f64,
    /// Gravity's acceleration (9.81 in m/s^2, 9810 in mm/s^2), along the earth's vertical.
    #[arg(long, value_parser = super::options::non_negative, allow_hyphen_values = true)]
    pub gravity: f64,
    /// A control deflected by the trim (repeat to link several to one deflection).
    #[arg(long = "control")]
    pub controls: Vec<String>,
    /// A control deflected differentially against the rolling moment; a name led by '-'
    /// deflects the other way (repeat: --roll-control aileron_r --roll-control -aileron_l).
    #[arg(long = "roll-control", allow_hyphen_values = true)]
    pub roll_controls: Vec<String>,
    /// A control deflected against the yawing moment (a rudder); '-' as for roll.
    #[arg(long = "yaw-control", allow_hyphen_values = true)]
    pub yaw_controls: Vec<String>,
    /// The node the thrust acts at, along the body's forward axis.
    #[arg(long)]
    pub thrust_node: Option<u32>,
    /// Fix the body angle of attack (degrees) instead of trimming lift.
    #[arg(long, value_parser = super::options::finite, allow_hyphen_values = true)]
    pub alpha: Option<f64>,
    /// Fix the control deflection (degrees) instead of trimming the pitching moment.
    #[arg(long, value_parser = super::options::finite, allow_hyphen_values = true)]
    pub delta: Option<f64>,
    /// Fix the thrust instead of trimming the forward force.
    #[arg(long, value_parser = super::options::finite, allow_hyphen_values = true)]
    pub thrust: Option<f64>,
    /// The flight path's climb angle in degrees (0: level flight, negative: descending), or
    /// `free` to solve it against the forward balance with the thrust fixed (`--thrust 0`,
    /// or no thrust node: a glide).
    #[arg(long, default_value = "0", value_parser = flight_path, allow_hyphen_values = true)]
    pub flight_path: FlightPath,
    /// Geometrically nonlinear structure.
    #[arg(long)]
    pub nonlinear: bool,
    #[arg(long, default_value_t = 1.0, value_parser = super::options::mass_factor, allow_hyphen_values = true)]
    pub wtmass: f64,
    #[arg(long)]
    pub json: Option<PathBuf>,
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `--flight-path`: degrees, or `free`.
pub fn flight_path(text: &str) -> Result<FlightPath, String> {
    if text.trim().eq_ignore_ascii_case("free") {
        return Ok(FlightPath::Free);
    }
    match text.trim().parse::<f64>() {
        Ok(g) if g.is_finite() && g.abs() < 90.0 => Ok(FlightPath::Fixed(g.to_radians())),
        _ => Err(format!(
            "{text:?}: a climb angle in degrees between -90 and 90, or free"
        )),
    }
}

/// The Markdown summary: the unknowns, the convention they are in, the balances, and the
/// strips.
pub fn table(t: &Trimmed, units: &str) -> String {
    let mark = |i: usize| if t.enforced[i] { "trimmed" } else { "free" };
    let mut s = format!(
        "# Trim\n\nUnits {units}. The flight path climbs at gamma (0: level flight); the body is pitched nose up by theta = alpha + gamma, so the weight W acts in the body axes as -W (sin theta, cos theta) along (forward, up), and the thrust along forward. Lift is normal to the flight path, drag along it.\n\n| unknown | value |\n|---|---:|\n| angle of attack alpha (deg) | {:.6} |\n| flight-path angle gamma (deg) | {:.6} |\n| body pitch theta (deg) | {:.6} |\n| control deflection (deg) | {:.6} |\n| thrust | {:.6e} |\n| roll control deflection (deg) | {:.6} |\n| yaw control deflection (deg) | {:.6} |\n\n| force | value |\n|---|---:|\n| weight W | {:.6e} |\n| weight along forward, up | {:.6e}, {:.6e} |\n| lift L (air loads, normal to the path) | {:.6e} |\n| drag D (air loads along the path: the strips' drag polars) | {:.6e} |\n| L / D | {} |\n\n| balance | residual / scale | |\n|---|---:|---|\n| vertical force / weight | {:+.3e} | {} |\n| horizontal force / weight | {:+.3e} | {} |\n| pitch moment / (weight x mean chord) | {:+.3e} | {} |\n| roll moment / (weight x mean chord) | {:+.3e} | {} |\n| yaw moment / (weight x mean chord) | {:+.3e} | {} |\n\nAir loads in the body axes: up {:.6e}, forward {:.6e}, pitch {:.6e}.\n\n| node | station | alpha (deg) | cl | lift per span |\n|---:|---:|---:|---:|---:|\n",
        t.alpha.to_degrees(),
        t.flight_path.to_degrees(),
        t.pitch_attitude.to_degrees(),
        t.delta.to_degrees(),
        t.thrust,
        t.roll_delta.to_degrees(),
        t.yaw_delta.to_degrees(),
        t.weight,
        t.weight_body[0],
        t.weight_body[1],
        t.lift,
        t.drag,
        if t.drag != 0.0 {
            format!("{:.3}", t.lift / t.drag)
        } else {
            "-".into()
        },
        t.residual[0],
        mark(0),
        t.residual[1],
        mark(1),
        t.residual[2],
        mark(2),
        t.residual[3],
        mark(3),
        t.residual[4],
        mark(4),
        t.aero_up,
        t.aero_forward,
        t.aero_pitch
    );
    for st in &t.strips {
        s.push_str(&format!(
            "| {} | {:.4} | {:.4} | {:.4} | {:.6e} |\n",
            st.node,
            st.station,
            st.alpha.to_degrees(),
            st.cl,
            st.lift
        ));
    }
    s
}

pub fn run(a: TrimArgs) -> Result<ExitCode, String> {
    super::options::once_each("--control", &a.controls)?;
    super::options::once_each("--roll-control", &a.roll_controls)?;
    super::options::once_each("--yaw-control", &a.yaw_controls)?;
    let fail = |e: String| {
        say!("error: {e}");
        Ok(ExitCode::from(1))
    };
    let (model, aero) = match super::beam_and_aero(&a.model, &a.aero) {
        Ok(x) => x,
        Err(super::FlightInput::Unreadable(e)) => return Err(e),
        Err(super::FlightInput::Invalid(e)) => return fail(e),
    };
    let flight = Flight {
        speed: a.speed,
        density: a.density,
        gravity: a.gravity,
        wtmass: a.wtmass,
    };
    let setup = TrimSetup {
        controls: a.controls.clone(),
        roll_controls: a.roll_controls.clone(),
        yaw_controls: a.yaw_controls.clone(),
        thrust_node: a.thrust_node,
        alpha: a.alpha.map(f64::to_radians),
        delta: a.delta.map(f64::to_radians),
        thrust: a.thrust,
        flight_path: a.flight_path,
        nonlinear: a.nonlinear,
    };
    let t = match trim(&model, &aero, &flight, &setup) {
        Ok(t) => t,
        Err(e) => return fail(format!("{}: {e}", a.model.display())),
    };
    if let Some(m) = super::non_finite("the trim", &t) {
        return fail(m);
    }
    let units = &model.header.provenance.units;
    let md = table(&t, units);
    say_inline!("{md}");
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let lift = line_plot(
            "Spanwise lift at trim",
            "station",
            "lift per span",
            &[Series {
                name: "lift".into(),
                points: t.strips.iter().map(|s| (s.station, s.lift)).collect(),
            }],
        );
        for (name, body) in [("trim.md", md.as_str()), ("lift.svg", &lift)] {
            let p = dir.join(name);
            write_atomic(&p, body.as_bytes())
                .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        }
    }
    if let Some(path) = &a.json {
        let disp: Vec<serde_json::Value> = t
            .displacements
            .iter()
            .map(|(id, d)| json!({ "node": id, "t": [d[0], d[1], d[2]], "r": [d[3], d[4], d[5]] }))
            .collect();
        let out = json!({
            "schema": "fem2beam-trim/2",
            "units": units,
            "speed": a.speed,
            "density": a.density,
            "alpha_deg": t.alpha.to_degrees(),
            "flight_path_deg": t.flight_path.to_degrees(),
            "pitch_attitude_deg": t.pitch_attitude.to_degrees(),
            "delta_deg": t.delta.to_degrees(),
            "thrust": t.thrust,
            "roll_delta_deg": t.roll_delta.to_degrees(),
            "yaw_delta_deg": t.yaw_delta.to_degrees(),
            "weight": t.weight,
            "weight_body": t.weight_body,
            "residual": t.residual,
            "enforced": t.enforced,
            "aero": { "up": t.aero_up, "forward": t.aero_forward, "pitch": t.aero_pitch, "lift": t.lift, "drag": t.drag },
            "strips": t.strips,
            "displacements": disp,
        });
        super::write_json(path, &out)?;
    }
    Ok(ExitCode::SUCCESS)
}
