//! Aeroelastic trim of a beam model in steady flight along a straight path (the
//! dissertation's Section 2.6, Tables 2.5 and 2.8; docs/method.md, "Trim in steady
//! flight"). The model is held at one clamped node, the body; trimmed, the air loads, the
//! weight and the thrust balance there, so that the clamp carries nothing in the trimmed
//! directions.
//!
//! The flight path climbs at gamma (0: level flight) and the body is pitched nose up by
//! theta = alpha + gamma, so in the body axes (forward, up, pitch = forward x up) the earth's
//! vertical is z = up cos theta + forward sin theta and the horizontal along the path's
//! plane is h = forward cos theta - up sin theta. The weight acts along -z, the thrust along
//! forward. The balances:
//!
//!   sum F . z = 0 (lift and thrust's vertical part = weight),
//!   sum F . h = 0 (level flight: T cos alpha = D; gliding with T = 0: tan gamma = -D / L),
//!   sum M . pitch = 0, sum M . forward = 0 (roll), sum M . up = 0 (yaw)
//!
//! (moments about the clamp). The unknowns answering them are the body's angle of attack,
//! the thrust (or, with the thrust fixed, the flight-path angle: a glide), a control
//! deflection (several surfaces may be linked to it), and the deflections of a roll group
//! and a yaw group (differential: a surface may be named to deflect the other way). Any may
//! be fixed or left out, and its equation is then left out too: a pseudo-trim with fixed
//! parameters (Table 2.8).
//!
//! Each strip sees the free stream v = V (-forward cos alpha + up sin alpha) in its deformed
//! section plane (e2 toward the leading edge, e3 up): the angle of attack is
//! atan2(v . e3, -v . e2) plus the section's twist, the dynamic pressure is that of v's part
//! normal to e1 (sweep independence), lift acts normal to it and to e1, drag along it
//! ([`crate::aero::strips::strip_flow`], as the aero recipe's strips see it). The
//! steady strip loads are eq. 2.4's steady part moved to the reference axis (eq. 3.18, in
//! [`crate::aero::strip`]). At each trial of the unknowns the static aeroelastic equations
//! are solved by iterating structure and loads; the unknowns then by a damped Newton's
//! method with a finite-difference Jacobian.

use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, Vector3};

use crate::aero::aero_file::AeroFile;
use crate::aero::strip::{steady_loads, StripSection};
use crate::aero::strips::{node_strips, strip_flow, NodeStrip};
use crate::beam::inertia::point_masses;
use crate::beam::nonlinear::{self, NodalLoad, Options};
use crate::beam::statics::Factored;
use fem2beam_converters::beam_model::Constraint;
use fem2beam_converters::BeamModel;

/// The flight condition, in the model's units.
#[derive(Clone, Debug)]
pub struct Flight {
    pub speed: f64,
    pub density: f64,
    /// Gravity's acceleration, acting along the earth's downward vertical (see the module).
    pub gravity: f64,
    /// Multiplies the model's masses (PARAM WTMASS of its deck).
    pub wtmass: f64,
}

/// The flight path's climb angle gamma (radians, positive climbing): held, or solved for
/// against the forward balance with the thrust fixed (a glide at T = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FlightPath {
    Fixed(f64),
    Free,
}

impl Default for FlightPath {
    /// Level flight.
    fn default() -> Self {
        FlightPath::Fixed(0.0)
    }
}

/// What trim solves for, and what it holds.
#[derive(Clone, Debug, Default)]
pub struct TrimSetup {
    /// The controls deflected together by the trim's deflection (names in the aero file).
    pub controls: Vec<String>,
    /// The node the thrust acts at, along forward. None: no thrust.
    pub thrust_node: Option<u32>,
    /// Controls deflected differentially against the rolling moment (about forward) and
    /// the yawing moment (about up): a name led by '-' deflects the other way (an
    /// aileron pair: "aileron_r", "-aileron_l"). Empty: no such unknown.
    pub roll_controls: Vec<String>,
    pub yaw_controls: Vec<String>,
    /// Fixed values (radians; force): Some holds the unknown and drops its equation.
    pub alpha: Option<f64>,
    pub delta: Option<f64>,
    pub thrust: Option<f64>,
    /// The flight path: level (the default), a fixed climb or glide angle, or free.
    pub flight_path: FlightPath,
    /// Geometrically nonlinear structure (co-rotational, [`crate::beam::nonlinear`]).
    pub nonlinear: bool,
}

/// One strip at the trimmed state.
#[derive(Clone, Debug, serde::Serialize)]
pub struct StripState {
    pub node: u32,
    pub station: f64,
    pub width: f64,
    /// Local angle of attack (radians), including twist, before alpha0.
    pub alpha: f64,
    pub cl: f64,
    pub cd: f64,
    pub cm: f64,
    /// Per unit span at the reference axis: lift, drag, moment (nose up).
    pub lift: f64,
    pub drag: f64,
    pub moment: f64,
    /// The strip's force on its node, basic.
    pub force: [f64; 3],
}

/// The trimmed state.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Trimmed {
    pub alpha: f64,
    /// The flight path's climb angle gamma and the body's pitch attitude theta = alpha +
    /// gamma (radians).
    pub flight_path: f64,
    pub pitch_attitude: f64,
    pub delta: f64,
    pub thrust: f64,
    /// The roll and yaw groups' deflections (radians).
    pub roll_delta: f64,
    pub yaw_delta: f64,
    /// The three balances (vertical force, horizontal force, pitch moment), each over its
    /// scale (weight, weight, weight times mean chord); zero where trimmed.
    /// Then the rolling and yawing moments over weight times mean chord.
    pub residual: [f64; 5],
    /// Which of the five the trim enforced.
    pub enforced: [bool; 5],
    pub weight: f64,
    /// The weight's components along the body's forward and up axes:
    /// -W (sin theta, cos theta).
    pub weight_body: [f64; 2],
    /// The air loads' resultant along up and along forward, and their pitching moment
    /// about the clamp.
    pub aero_up: f64,
    pub aero_forward: f64,
    pub aero_pitch: f64,
    /// The air loads' resultant in the wind axes: lift normal to the flight path (in the
    /// pitch plane), drag along it (the strips' drag polars).
    pub lift: f64,
    pub drag: f64,
    pub strips: Vec<StripState>,
    /// Node displacements and rotation vectors, basic.
    pub displacements: Vec<(u32, [f64; 6])>,
    pub newton_iterations: usize,
    /// The nonlinear solver's state at trim (nonlinear trims only): what flutter about the
    /// trim linearises about.
    #[serde(skip)]
    pub state: Option<nonlinear::Deformed>,
}

/// A strip as trim uses it: its node's index, the strip, its steady coefficients (alpha0,
/// cm0, cd0, twist) and what each control group's deflection adds to cl and cm.
type TrimStrip = (usize, NodeStrip, [f64; 4], [f64; 3], [f64; 3]);

/// A static aeroelastic equilibrium: the state, the loads on it and the strips'.
type Equilibrium = (State, Vec<[f64; 6]>, Vec<StripState>);

/// A deformed state: displacement and rotation of every node (order of the ids).
#[derive(Clone)]
struct State {
    u: Vec<Vector3<f64>>,
    r: Vec<Matrix3<f64>>,
    /// The nonlinear solver's own state, to start the next solve from.
    deformed: Option<nonlinear::Deformed>,
}

/// The model's data trim needs, gathered once.
struct Plant<'a> {
    model: &'a BeamModel,
    ids: Vec<u32>,
    x0: Vec<Vector3<f64>>,
    strips: Vec<TrimStrip>,
    /// Lumped masses: node index, mass, CG offset in basic.
    masses: Vec<(usize, f64, Vector3<f64>)>,
    clamp: usize,
    forward: Vector3<f64>,
    up: Vector3<f64>,
    pitch: Vector3<f64>,
    linear: Option<Factored>,
    /// The last nonlinear equilibrium, to start the next from.
    warm: std::cell::RefCell<Option<State>>,
    weight: f64,
    chord: f64,
}

impl<'a> Plant<'a> {
    fn new(
        model: &'a BeamModel,
        aero: &AeroFile,
        setup: &TrimSetup,
        flight: &Flight,
    ) -> Result<Plant<'a>, String> {
        let clamps: Vec<u32> = model
            .constraints
            .iter()
            .filter_map(|c| match c {
                Constraint::Clamped { node } => Some(*node),
                _ => None,
            })
            .collect();
        let absolute = model
            .constraints
            .iter()
            .filter(|c| c.parts().1.is_none())
            .count();
        if clamps.len() != 1 || absolute != 1 {
            return Err("trim needs the model held at exactly one clamped node (the body) and no other absolute constraint".into());
        }
        let mut ids = Vec::new();
        let mut x0 = Vec::new();
        let mut frames = Vec::new();
        for m in &model.members {
            for n in &m.nodes {
                if !ids.contains(&n.id) {
                    ids.push(n.id);
                    x0.push(Vector3::from(n.position));
                    frames.push(Matrix3::from_fn(|i, j| n.frame[j][i]));
                }
            }
        }
        let index = |id: u32| {
            ids.iter()
                .position(|&i| i == id)
                .ok_or(format!("node {id} is not in the model"))
        };
        let clamp = index(clamps[0])?;
        let groups = [&setup.controls, &setup.roll_controls, &setup.yaw_controls];
        for c in groups.iter().flat_map(|g| g.iter()) {
            let name = c.strip_prefix('-').unwrap_or(c);
            if !aero.control.iter().any(|k| k.name == name) {
                return Err(format!("control {name} is not in the aero file"));
            }
        }
        if let Some(t) = setup.thrust_node {
            index(t)?;
        }
        let mut strips = Vec::new();
        let (mut sw, mut swc) = (0.0, 0.0);
        for ns in node_strips(model, aero)? {
            let s = &aero.surface[ns.surface];
            let st = ns.station;
            let member = &s.member;
            // Per group (pitch, roll, yaw): what its deflection adds here.
            let (mut cl_d, mut cm_d) = ([0.0; 3], [0.0; 3]);
            for (g, names) in groups.iter().enumerate() {
                for name in names.iter() {
                    let (sign, name) = match name.strip_prefix('-') {
                        Some(n) => (-1.0, n),
                        None => (1.0, name.as_str()),
                    };
                    for k in aero
                        .control
                        .iter()
                        .filter(|k| &k.member == member && k.name == name)
                    {
                        if st >= k.from - 1e-9 * k.to.abs().max(1.0)
                            && st <= k.to + 1e-9 * k.to.abs().max(1.0)
                        {
                            cl_d[g] += sign * k.cl_delta;
                            cm_d[g] += sign * k.cm_delta;
                        }
                    }
                }
            }
            let coeffs = [
                s.alpha0.at(st).to_radians(),
                s.cm0.at(st),
                s.cd0.at(st),
                s.twist.at(st).to_radians(),
            ];
            sw += ns.width;
            swc += ns.width * 2.0 * ns.section.semichord;
            strips.push((index(ns.node)?, ns, coeffs, cl_d, cm_d));
        }
        // Lumped and element inertia alike: the weight is a static load (see
        // crate::beam::inertia::point_masses).
        let mut masses = Vec::new();
        let mut weight = 0.0;
        for pm in point_masses(model, &index, None)? {
            masses.push((pm.node, pm.mass * flight.wtmass, pm.offset));
            weight += pm.mass * flight.wtmass * flight.gravity;
        }
        let forward = Vector3::from(aero.body.forward).normalize();
        let up = Vector3::from(aero.body.up).normalize();
        let linear = if setup.nonlinear {
            None
        } else {
            Some(Factored::new(model)?)
        };
        Ok(Plant {
            model,
            ids,
            x0,
            strips,
            masses,
            clamp,
            forward,
            up,
            pitch: forward.cross(&up),
            linear,
            warm: std::cell::RefCell::new(None),
            weight,
            chord: if sw > 0.0 { swc / sw } else { 1.0 },
        })
    }

    /// The external loads (six basic components per node) in a state, and the strips'.
    fn loads(
        &self,
        s: &State,
        flight: &Flight,
        setup: &TrimSetup,
        x: [f64; 6],
    ) -> (Vec<[f64; 6]>, Vec<StripState>) {
        // x: alpha, the pitch group's deflection, thrust, the roll and yaw groups', gamma.
        let (alpha, thrust) = (x[0], x[2]);
        let delta = [x[1], x[3], x[4]];
        let mut p = vec![[0.0; 6]; self.ids.len()];
        let v = (self.up * alpha.sin() - self.forward * alpha.cos()) * flight.speed;
        let mut out = Vec::with_capacity(self.strips.len());
        for (k, ns, c, cl_d, cm_d) in &self.strips {
            let f = s.r[*k] * ns.axes;
            let e1 = f.column(0).into_owned();
            let flow = strip_flow(&f, &v);
            let (speed_n, a_local) = (flow.normal_speed, flow.alpha + c[3]);
            let sec = &ns.section;
            let cl =
                sec.lift_slope * (a_local - c[0]) + (0..3).map(|g| cl_d[g] * delta[g]).sum::<f64>();
            let cm = c[1] + (0..3).map(|g| cm_d[g] * delta[g]).sum::<f64>();
            let q = 0.5 * flight.density * speed_n * speed_n;
            let l = steady_loads(
                &[StripSection {
                    chord: 2.0 * sec.semichord,
                    axis_aft_of_midchord: sec.a * sec.semichord,
                    cl,
                    cd: c[2],
                    cm_ac: cm,
                }],
                q,
            )[0];
            let force = (flow.lift_dir * l.lift + flow.drag_dir * l.drag) * ns.width;
            let moment = e1 * (l.moment * ns.width);
            for i in 0..3 {
                p[*k][i] += force[i];
                p[*k][3 + i] += moment[i];
            }
            out.push(StripState {
                node: ns.node,
                station: ns.station,
                width: ns.width,
                alpha: a_local,
                cl,
                cd: c[2],
                cm,
                lift: l.lift,
                drag: l.drag,
                moment: l.moment,
                force: force.into(),
            });
        }
        let vertical = self.earth(x).0;
        for (k, m, e) in &self.masses {
            let w = -vertical * (m * flight.gravity);
            let arm = s.r[*k] * e;
            let mw = arm.cross(&w);
            for i in 0..3 {
                p[*k][i] += w[i];
                p[*k][3 + i] += mw[i];
            }
        }
        if let Some(t) = setup.thrust_node {
            let k = self
                .ids
                .iter()
                .position(|&i| i == t)
                .expect("checked in new");
            for (pi, fi) in p[k].iter_mut().zip(self.forward.iter()) {
                *pi += thrust * fi;
            }
        }
        (p, out)
    }

    /// The earth's vertical z and the horizontal h in the pitch plane, in the body axes, at
    /// the body pitch theta = alpha + gamma (the module's equations).
    fn earth(&self, x: [f64; 6]) -> (Vector3<f64>, Vector3<f64>) {
        let theta = x[0] + x[5];
        (
            self.up * theta.cos() + self.forward * theta.sin(),
            self.forward * theta.cos() - self.up * theta.sin(),
        )
    }

    /// The structure's answer to loads, from the state `from` (nonlinear).
    fn respond(&self, p: &[[f64; 6]], from: Option<nonlinear::Deformed>) -> Result<State, String> {
        let n = self.ids.len();
        if let Some(f) = &self.linear {
            let mut pv = DVector::zeros(6 * n);
            for (k, id) in self.ids.iter().enumerate() {
                let i = f.asm.index(*id)?;
                for c in 0..6 {
                    pv[6 * i + c] = p[k][c];
                }
            }
            let u = f.displacements(&pv);
            let mut st = State {
                u: Vec::with_capacity(n),
                r: Vec::with_capacity(n),
                deformed: None,
            };
            for id in &self.ids {
                let i = f.asm.index(*id)?;
                st.u.push(Vector3::new(u[6 * i], u[6 * i + 1], u[6 * i + 2]));
                let th = Vector3::new(u[6 * i + 3], u[6 * i + 4], u[6 * i + 5]);
                st.r.push(Rotation3::new(th).into_inner());
            }
            Ok(st)
        } else {
            let loads: Vec<NodalLoad> = self
                .ids
                .iter()
                .zip(p)
                .map(|(id, l)| NodalLoad {
                    node: *id,
                    force: [l[0], l[1], l[2]],
                    moment: [l[3], l[4], l[5]],
                    follower: false,
                })
                .collect();
            // Tight: the trim's fixed point sees the solver's convergence as load noise.
            let warm = from.is_some();
            let opts = Options {
                tolerance: 1e-12,
                start: from,
                ..Options::default()
            };
            // A warm start takes the load in one step; where that fails, from the
            // undeformed shape with the usual load stepping.
            let d = match nonlinear::solve(self.model, &loads, &opts) {
                Err(_) if warm => nonlinear::solve(
                    self.model,
                    &loads,
                    &Options {
                        start: None,
                        ..opts
                    },
                )?,
                other => other?,
            };
            let mut st = State {
                u: Vec::with_capacity(n),
                r: Vec::with_capacity(n),
                deformed: None,
            };
            for id in &self.ids {
                let i = d
                    .ids
                    .iter()
                    .position(|x| x == id)
                    .ok_or(format!("node {id} lost"))?;
                st.u.push(Vector3::from(d.displacements[i]));
                st.r.push(Matrix3::from_fn(|a, b| d.rotations[i][a][b]));
            }
            st.deformed = Some(d);
            Ok(st)
        }
    }

    /// The static aeroelastic equilibrium at the unknowns x: structure and loads iterated
    /// to a fixed point.
    fn equilibrium(
        &self,
        flight: &Flight,
        setup: &TrimSetup,
        x: [f64; 6],
    ) -> Result<Equilibrium, String> {
        let n = self.ids.len();
        // Nonlinear: start from the last equilibrium found (the trim's unknowns move little
        // between calls), which spares the solver its load stepping.
        let mut s = self.warm.borrow().clone().unwrap_or(State {
            u: vec![Vector3::zeros(); n],
            r: vec![Matrix3::identity(); n],
            deformed: None,
        });
        let mut last: Option<Vec<[f64; 6]>> = None;
        // The nonlinear solver's round-off floor shows in the loads; the linear one's not.
        let (tol, most) = if self.linear.is_some() {
            (1e-13, 500)
        } else {
            (1e-10, 60)
        };
        for _ in 0..most {
            let (p, strips) = self.loads(&s, flight, setup, x);
            let scale = p
                .iter()
                .flatten()
                .map(|v| v.abs())
                .fold(0.0, f64::max)
                .max(f64::MIN_POSITIVE);
            if let Some(q) = &last {
                let change = p
                    .iter()
                    .flatten()
                    .zip(q.iter().flatten())
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                if change <= tol * scale {
                    if self.linear.is_none() {
                        *self.warm.borrow_mut() = Some(s.clone());
                    }
                    return Ok((s, p, strips));
                }
            }
            s = self.respond(&p, s.deformed.take())?;
            last = Some(p);
        }
        Err("the static aeroelastic iteration does not converge: is the speed near or above divergence?".into())
    }

    /// The five balances over their scales (vertical and horizontal force over the weight;
    /// pitch, roll and yaw moments over weight times mean chord), and the air loads' own
    /// resultants: along up, along forward, their pitching moment, and lift and drag in
    /// the wind axes.
    fn balances(
        &self,
        s: &State,
        p: &[[f64; 6]],
        strips: &[StripState],
        nonlinear: bool,
        x: [f64; 6],
    ) -> ([f64; 5], [f64; 5]) {
        let at = |k: usize| {
            if nonlinear {
                self.x0[k] + s.u[k]
            } else {
                self.x0[k]
            }
        };
        let origin = at(self.clamp);
        let (mut f, mut m) = (Vector3::zeros(), Vector3::zeros());
        for (k, l) in p.iter().enumerate() {
            let fk = Vector3::new(l[0], l[1], l[2]);
            f += fk;
            m += (at(k) - origin).cross(&fk) + Vector3::new(l[3], l[4], l[5]);
        }
        let (mut fa, mut ma) = (Vector3::zeros(), Vector3::zeros());
        for (st, (k, ns, ..)) in strips.iter().zip(&self.strips) {
            let fk = Vector3::from(st.force);
            fa += fk;
            let f = s.r[*k] * ns.axes;
            ma += (at(*k) - origin).cross(&fk) + f.column(0) * (st.moment * ns.width);
        }
        let w = self.weight.max(f64::MIN_POSITIVE);
        let (vertical, horizontal) = self.earth(x);
        // The wind axes: drag along the stream v / |v| = up sin alpha - forward cos alpha,
        // lift normal to it in the pitch plane.
        let (sa, ca) = x[0].sin_cos();
        let along = self.up * sa - self.forward * ca;
        let normal = self.up * ca + self.forward * sa;
        (
            [
                f.dot(&vertical) / w,
                f.dot(&horizontal) / w,
                m.dot(&self.pitch) / (w * self.chord),
                m.dot(&self.forward) / (w * self.chord),
                m.dot(&self.up) / (w * self.chord),
            ],
            [
                fa.dot(&self.up),
                fa.dot(&self.forward),
                ma.dot(&self.pitch),
                fa.dot(&normal),
                fa.dot(&along),
            ],
        )
    }
}

/// The most a Newton step turns the angle of attack or the deflection (radians).
const MAX_ANGLE_STEP: f64 = 0.05;

/// Damped Newton on the enforced balances over the free unknowns, from `x`: a
/// finite-difference Jacobian (steps `step`), angles moving at most MAX_ANGLE_STEP a step,
/// a step that makes the balances worse (or takes the equilibrium where it cannot be found)
/// halved. Returns the trim, its equilibrium and the iterations taken.
fn damped_newton(
    mut x: [f64; 6],
    unknowns: &[usize],
    residual: &dyn Fn([f64; 6]) -> Result<(DVector<f64>, Equilibrium), String>,
    step: &[f64; 6],
    nonlinear: bool,
) -> Result<([f64; 6], Equilibrium, usize), String> {
    let mut iterations = 0;
    let (mut r, mut found) = residual(x)?;
    if unknowns.is_empty() {
        return Ok((x, found, 0));
    }
    // The nonlinear solver's residual floor (round-off in its rotations) shows in the
    // balances as about 1e-11 of the loads; the linear one's does not.
    let goal = if nonlinear { 1e-9 } else { 1e-11 };
    // (1e-9 of the weight: within the 1e-8 the balances are held to.)
    while r.amax() > goal {
        iterations += 1;
        if iterations > 30 {
            return Err(format!(
                "trim does not converge (residual {:.3e}): the controls may not reach a balance",
                r.amax()
            ));
        }
        let mut j = DMatrix::zeros(unknowns.len(), unknowns.len());
        for (c, &i) in unknowns.iter().enumerate() {
            let mut xp = x;
            xp[i] += step[i];
            let rp = residual(xp)?.0;
            j.set_column(c, &((rp - &r) / step[i]));
        }
        let dx = j
            .lu()
            .solve(&(-&r))
            .ok_or("the trim Jacobian is singular: an unknown has no effect on its balance")?;
        // Damped Newton: angles move at most 3 degrees a step, and a step that makes the
        // balances worse, or takes the equilibrium where it cannot be found, is halved.
        let largest_angle = unknowns
            .iter()
            .enumerate()
            .filter(|(_, &i)| i != 2)
            .map(|(c, _)| dx[c].abs())
            .fold(0.0, f64::max);
        let mut t = (MAX_ANGLE_STEP / largest_angle.max(f64::MIN_POSITIVE)).min(1.0);
        let mut taken = None;
        for _ in 0..8 {
            let mut xt = x;
            for (c, &i) in unknowns.iter().enumerate() {
                xt[i] += t * dx[c];
            }
            match residual(xt) {
                Ok((rt, et)) if rt.amax() < r.amax() => {
                    taken = Some((xt, rt, et));
                    break;
                }
                _ => t *= 0.5,
            }
        }
        let Some((xt, rt, et)) = taken else {
            // The balances' floor: the nonlinear equilibrium's own convergence (its
            // residual floor, and the warm start's path), relative to air loads that
            // can be many times the weight. Below 1e-5 of the weight that is a trim,
            // its residual reported as reached.
            if nonlinear && r.amax() < 1e-5 {
                break;
            }
            return Err(format!(
                "trim does not converge (residual {:.3e}): no step along Newton's direction improves the balances",
                r.amax()
            ));
        };
        x = xt;
        r = rt;
        found = et;
    }
    Ok((x, found, iterations))
}

/// Trims the model (see the module's equations).
pub fn trim(
    model: &BeamModel,
    aero: &AeroFile,
    flight: &Flight,
    setup: &TrimSetup,
) -> Result<Trimmed, String> {
    if !(flight.speed > 0.0 && flight.density > 0.0 && flight.gravity >= 0.0) {
        return Err("trim needs a positive speed and density and a non-negative gravity".into());
    }
    let plant = Plant::new(model, aero, setup, flight)?;
    // Unknowns: alpha <-> vertical force, delta <-> pitch moment, thrust <-> horizontal
    // force, the roll group's deflection <-> rolling moment, the yaw group's <-> yawing
    // moment, and a free flight path <-> the horizontal force (the thrust then fixed).
    let gamma_free = setup.flight_path == FlightPath::Free;
    let thrust_free = setup.thrust.is_none() && setup.thrust_node.is_some();
    if gamma_free && thrust_free {
        return Err("a free flight path and a free thrust answer the same forward balance: fix the thrust (0 for a glide) or the flight path".into());
    }
    let gamma = match setup.flight_path {
        FlightPath::Fixed(g) if !g.is_finite() || g.abs() >= std::f64::consts::FRAC_PI_2 => {
            return Err(format!(
                "the flight-path angle {:.3} deg is not between -90 and 90 deg",
                g.to_degrees()
            ))
        }
        FlightPath::Fixed(g) => g,
        FlightPath::Free => 0.0,
    };
    let x = [
        setup.alpha.unwrap_or(0.0),
        setup.delta.unwrap_or(0.0),
        setup.thrust.unwrap_or(0.0),
        0.0,
        0.0,
        gamma,
    ];
    let free = [
        setup.alpha.is_none(),
        setup.delta.is_none() && !setup.controls.is_empty(),
        thrust_free,
        !setup.roll_controls.is_empty(),
        !setup.yaw_controls.is_empty(),
        gamma_free,
    ];
    let equation = [0usize, 2, 1, 3, 4, 1];
    let unknowns: Vec<usize> = (0..6).filter(|&i| free[i]).collect();
    // The enforced balances at x, and the equilibrium they were taken from.
    let residual = |x: [f64; 6]| -> Result<(DVector<f64>, Equilibrium), String> {
        let e = plant.equilibrium(flight, setup, x)?;
        let (b, _) = plant.balances(&e.0, &e.1, &e.2, setup.nonlinear, x);
        let r = DVector::from_iterator(unknowns.len(), unknowns.iter().map(|&i| b[equation[i]]));
        Ok((r, e))
    };
    let step = [
        1e-6,
        1e-6,
        1e-6 * plant.weight.max(1e-300),
        1e-6,
        1e-6,
        1e-6,
    ];
    let (x, found, iterations) = damped_newton(x, &unknowns, &residual, &step, setup.nonlinear)?;
    let (s, p, strips) = found;
    let (b, aero_b) = plant.balances(&s, &p, &strips, setup.nonlinear, x);
    let mut enforced = [false; 5];
    for &i in &unknowns {
        enforced[equation[i]] = true;
    }
    let displacements = plant
        .ids
        .iter()
        .enumerate()
        .map(|(k, id)| {
            let rv = Rotation3::from_matrix_unchecked(s.r[k]).scaled_axis();
            (*id, [s.u[k].x, s.u[k].y, s.u[k].z, rv.x, rv.y, rv.z])
        })
        .collect();
    let theta = x[0] + x[5];
    Ok(Trimmed {
        alpha: x[0],
        flight_path: x[5],
        pitch_attitude: theta,
        delta: x[1],
        thrust: x[2],
        roll_delta: x[3],
        yaw_delta: x[4],
        residual: b,
        enforced,
        weight: plant.weight,
        weight_body: [-plant.weight * theta.sin(), -plant.weight * theta.cos()],
        aero_up: aero_b[0],
        aero_forward: aero_b[1],
        aero_pitch: aero_b[2],
        lift: aero_b[3],
        drag: aero_b[4],
        strips,
        displacements,
        newton_iterations: iterations,
        state: s.deformed,
    })
}
