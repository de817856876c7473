//! The spanwise coefficients at a beam model's nodes (the dissertation's Section 2.5), angle
//! by angle: the 2-D coefficients of each node's airfoil (polars interpolated between the
//! airfoil stations and to the node's Reynolds number), the vortex lattice's lift
//! distribution, the lift scaled to the reference (eqs. 2.9-2.11), and the drag and moment
//! corrected region by region (eqs. 2.5-2.8); then each node's linear lift law, fitted over
//! the angles, with its drag and moment at the design angle: the aero file's coefficients.
//!
//! Each strip sees the free stream as trim's strips do (both through
//! [`super::strips::strip_flow`]): the air's velocity v = -forward cos alpha + up sin alpha, the local angle
//! atan2(v . e3, -v . e2) plus the twist, the dynamic pressure of v's part normal to e1 (a
//! share r of the free stream's), lift normal to that part and to e1, drag along it. So
//! the loads per unit span are l = q r^2 c cl, d = q r^2 c cd, m = q r^2 c^2 cm about the
//! reference axis, with cm_axis = cm_ac + (axis - 1/4) cl (eq. 3.18). The aircraft's lift,
//! drag and pitching moment (about the reference point, nose up) are sums over the strips'
//! widths, which are the trapezoidal rule over each member's nodes (eqs. 2.8 and 2.10).
//! Coefficients are on q S and q S c; a half model's totals are doubled.

use nalgebra::Vector3;

use super::aero_file::{AeroFile, Spanwise, Surface};
use super::beam_lattice::{self, LatticeAxes, MemberSections};
use super::correction::{regional_correction, trapezoid};
use super::polar::Polar;
use super::recipe::{LiftSource, Loaded};
use super::strips::{node_strips, strip_flow, NodeStrip};
use super::vlm::{self, Flight, Reference};
use fem2beam_converters::BeamModel;

/// Dynamic pressure of the unit stream (rho = V = 1), as the lattice's forces have it.
const Q: f64 = 0.5;

/// The largest lattice solved: its dense influence matrix is 3.2 GB.
const MAX_PANELS: usize = 20_000;

/// A node's fixed data.
#[derive(Clone, Debug, serde::Serialize)]
pub struct NodeSection {
    pub node: u32,
    pub member: String,
    pub station: f64,
    pub width: f64,
    pub chord: f64,
    /// The reference axis, fraction of the chord from the leading edge.
    pub axis: f64,
    pub twist_deg: f64,
    pub reynolds: Option<f64>,
}

/// The coefficients of every node at one angle (cm about the quarter chord).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct Coefficients {
    pub cl: Vec<f64>,
    pub cd: Vec<f64>,
    pub cm: Vec<f64>,
}

impl Coefficients {
    /// The lift `cl` alone, no drag or moment.
    fn lift_only(cl: &[f64]) -> Coefficients {
        Coefficients {
            cl: cl.to_vec(),
            cd: vec![0.0; cl.len()],
            cm: vec![0.0; cl.len()],
        }
    }
}

/// Whole-aircraft coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Totals {
    pub cl: f64,
    pub cd: f64,
    pub cm: f64,
}

/// Everything at one body angle of attack.
#[derive(Clone, Debug, serde::Serialize)]
pub struct AngleLoads {
    pub alpha_deg: f64,
    pub local_alpha_deg: Vec<f64>,
    /// Each strip's share r of the free stream (its part normal to the span): the loads
    /// per unit span are q r^2 c cl, q r^2 c cd, q r^2 c^2 cm.
    pub speed_ratio: Vec<f64>,
    /// The airfoils' own (2-D) coefficients.
    pub polar: Coefficients,
    pub polar_totals: Totals,
    /// The lattice's section lift coefficients and totals (lift = "vlm").
    pub vlm_cl: Option<Vec<f64>>,
    pub vlm_totals: Option<Totals>,
    /// The lattice's induced drag coefficient, from the Trefftz plane and from the bound
    /// legs' forces (the near field), on the reference area.
    pub vlm_cdi: Option<[f64; 2]>,
    /// Before correction: the chosen lift with the polars' drag and moment.
    pub before: Coefficients,
    pub before_totals: Totals,
    /// The lift scale factor of eq. 2.9, where the lattice's lift is scaled.
    pub eta: Option<f64>,
    pub after: Coefficients,
    pub after_totals: Totals,
    /// The reference table at this angle, where it covers it.
    pub reference: Option<Totals>,
    /// What could not be corrected, and why.
    pub warnings: Vec<String>,
}

/// A node's linear law for the aero file.
#[derive(Clone, Debug, serde::Serialize)]
pub struct NodeLaw {
    /// Per radian.
    pub lift_slope: f64,
    pub alpha0_deg: f64,
    /// About the quarter chord, at the design angle.
    pub cm0: f64,
    pub cd0: f64,
    /// The largest misfit of the law against the corrected cl over the fitted angles.
    pub misfit: f64,
}

/// The result of the recipe.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Distribution {
    pub nodes: Vec<NodeSection>,
    pub angles: Vec<AngleLoads>,
    pub laws: Vec<NodeLaw>,
    pub design_alpha_deg: f64,
    pub fit_deg: [f64; 2],
    pub lattice_panels: usize,
    /// Nodes whose Reynolds number lies outside their polars' (the nearest polar is used).
    pub warnings: Vec<String>,
}

/// A node's place among its surface's airfoil stations, with the polars there already at
/// its Reynolds number: (weight, polar) pairs.
struct NodeAirfoil {
    parts: Vec<(f64, Polar, String)>,
}

impl NodeAirfoil {
    fn coefficients(&self, alpha_deg: f64, node: u32) -> Result<[f64; 3], String> {
        let mut c = [0.0; 3];
        for (w, p, source) in &self.parts {
            let (Some(cl), Some(cd), Some(cm)) =
                (p.cl_at(alpha_deg), p.cd_at(alpha_deg), p.cm_at(alpha_deg))
            else {
                return Err(format!(
                    "node {node}: the local angle {alpha_deg:.3} deg lies outside the polar {source} \
                     ({} to {} deg)",
                    p.alpha_deg[0],
                    p.alpha_deg[p.alpha_deg.len() - 1]
                ));
            };
            c[0] += w * cl;
            c[1] += w * cd;
            c[2] += w * cm;
        }
        Ok(c)
    }
}

/// The strip geometry the totals need, per node.
struct StripFrame {
    position: Vector3<f64>,
    axes: nalgebra::Matrix3<f64>,
}

/// What the flow does at a strip (see [`strip_flow`]): local angle (rad, without twist),
/// speed ratio r, lift and drag directions, all in basic.
fn flow(frame: &StripFrame, v: &Vector3<f64>) -> (f64, f64, Vector3<f64>, Vector3<f64>) {
    let f = strip_flow(&frame.axes, v);
    (f.alpha, f.normal_speed, f.lift_dir, f.drag_dir)
}

/// The whole aircraft's body directions and reference.
struct Aircraft {
    forward: Vector3<f64>,
    up: Vector3<f64>,
    point: Vector3<f64>,
    area: f64,
    chord: f64,
    /// 2 for a half model.
    factor: f64,
}

impl Aircraft {
    fn stream(&self, alpha: f64) -> Vector3<f64> {
        self.up * alpha.sin() - self.forward * alpha.cos()
    }
    fn lift_dir(&self, alpha: f64) -> Vector3<f64> {
        self.up * alpha.cos() + self.forward * alpha.sin()
    }
    fn pitch(&self) -> Vector3<f64> {
        self.forward.cross(&self.up)
    }
}

/// The span as the totals and the corrections see it: the nodes, their strips' frames,
/// the aircraft, and each member's run of nodes and correction regions.
struct Span<'a> {
    nodes: &'a [NodeSection],
    frames: &'a [StripFrame],
    ac: &'a Aircraft,
    runs: &'a [(usize, usize)],
    regions: &'a [Vec<[usize; 2]>],
}

impl Span<'_> {
    /// The totals of coefficients `c` at body angle `alpha` (rad): lift, drag, moment, in
    /// coefficients, and the lever part of the moment (the forces' about the point).
    fn totals(&self, alpha: f64, c: &Coefficients) -> (Totals, f64) {
        let ac = self.ac;
        let v = ac.stream(alpha);
        let (lift_dir, pitch) = (ac.lift_dir(alpha), ac.pitch());
        let (mut l, mut d, mut m, mut lever) = (0.0, 0.0, 0.0, 0.0);
        for (i, (n, f)) in self.nodes.iter().zip(self.frames).enumerate() {
            let (_, r, ld, dd) = flow(f, &v);
            let q = Q * r * r;
            let cm_axis = c.cm[i] + (n.axis - 0.25) * c.cl[i];
            let force = (ld * c.cl[i] + dd * c.cd[i]) * (q * n.chord * n.width);
            let e1 = f.axes.column(0).into_owned();
            let arm = (f.position - ac.point).cross(&force).dot(&pitch);
            l += force.dot(&lift_dir);
            d += force.dot(&v);
            lever += arm;
            m += q * n.chord * n.chord * n.width * cm_axis * e1.dot(&pitch) + arm;
        }
        let (qs, k) = (Q * ac.area, ac.factor);
        (
            Totals {
                cl: k * l / qs,
                cd: k * d / qs,
                cm: k * m / (qs * ac.chord),
            },
            k * lever / (qs * ac.chord),
        )
    }

    /// Per node, `of(node, frame, r)` at body angle `alpha`, with r the strip's share of
    /// the stream.
    fn per_node(&self, alpha: f64, of: impl Fn(&NodeSection, &StripFrame, f64) -> f64) -> Vec<f64> {
        let v = self.ac.stream(alpha);
        self.nodes
            .iter()
            .zip(self.frames)
            .map(|(n, f)| of(n, f, flow(f, &v).1))
            .collect()
    }

    /// The drag corrected to the reference (eqs. 2.5-2.8): each member's share of the
    /// delta in proportion to its drag (eq. 2.6), then region by region within it. Drag per
    /// unit span along the stream is q r^2 c cd times r (the strip's drag lies along the
    /// stream's normal part); lift has none.
    fn correct_drag(&self, alpha: f64, target: f64, c: &mut Coefficients) -> Result<(), String> {
        let ac = self.ac;
        let weight = self.per_node(alpha, |n, _, r| {
            ac.factor * Q * r * r * r * n.chord / (Q * ac.area)
        });
        self.share(&weight, 0.0, target, &mut c.cd)
    }

    /// The moment corrected to the reference: the sections' moments about the reference
    /// axis take the delta (the lift's and drag's lever about the point is left as it is).
    fn correct_moment(&self, alpha: f64, target: f64, c: &mut Coefficients) -> Result<(), String> {
        let ac = self.ac;
        let (_, lever) = self.totals(alpha, c);
        let pitch = ac.pitch();
        let weight = self.per_node(alpha, |n, f, r| {
            let e1 = f.axes.column(0).into_owned();
            ac.factor * Q * r * r * n.chord * n.chord * e1.dot(&pitch) / (Q * ac.area * ac.chord)
        });
        let nodes = self.nodes;
        let mut axis: Vec<f64> = (0..nodes.len())
            .map(|i| c.cm[i] + (nodes[i].axis - 0.25) * c.cl[i])
            .collect();
        self.share(&weight, lever, target, &mut axis)?;
        for (i, m) in c.cm.iter_mut().enumerate() {
            *m = axis[i] - (nodes[i].axis - 0.25) * c.cl[i];
        }
        Ok(())
    }

    /// Scales `coefficient` so that `fixed` + sum over members of trapezoid(weight x
    /// coefficient) = `target`: the delta shared among members as their loads are (eq.
    /// 2.6), then within each by [`regional_correction`] (eqs. 2.6-2.8).
    fn share(
        &self,
        weight: &[f64],
        fixed: f64,
        target: f64,
        coefficient: &mut [f64],
    ) -> Result<(), String> {
        let nodes = self.nodes;
        let stations =
            |a: usize, b: usize| nodes[a..b].iter().map(|n| n.station).collect::<Vec<_>>();
        let load = |a: usize, b: usize, c: &[f64]| {
            trapezoid(
                &stations(a, b),
                &(a..b).map(|i| weight[i] * c[i]).collect::<Vec<_>>(),
            )
        };
        let member_loads: Vec<f64> = self
            .runs
            .iter()
            .map(|&(a, b)| load(a, b, coefficient))
            .collect();
        let model: f64 = member_loads.iter().sum();
        if model.abs() < 1e-12 * (target - fixed).abs().max(1e-12) || !model.is_finite() {
            return Err(format!(
                "the sections carry none ({model:.3e}) to scale to the reference"
            ));
        }
        let scale = (target - fixed) / model; // eqs. 2.5-2.6: D_ref / D_model per member
        for (k, &(a, b)) in self.runs.iter().enumerate() {
            if member_loads[k] == 0.0 {
                continue;
            }
            let corrected = regional_correction(
                &stations(a, b),
                &weight[a..b],
                &coefficient[a..b],
                &self.regions[k],
                member_loads[k] * scale,
            )?;
            coefficient[a..b].copy_from_slice(&corrected);
        }
        Ok(())
    }
}

/// The reference row at `alpha` (deg), linear in the table; none outside it.
fn reference_at(rows: &[[f64; 4]], alpha: f64) -> Option<Totals> {
    if alpha < rows[0][0] || alpha > rows[rows.len() - 1][0] {
        return None;
    }
    let k = rows
        .partition_point(|r| r[0] < alpha)
        .clamp(1, rows.len() - 1);
    let (a, b) = (rows[k - 1], rows[k]);
    let t = (alpha - a[0]) / (b[0] - a[0]);
    let at = |j: usize| a[j] + t * (b[j] - a[j]);
    Some(Totals {
        cl: at(1),
        cd: at(2),
        cm: at(3),
    })
}

/// Runs a loaded recipe on its beam model.
pub fn distribute(loaded: &Loaded, model: &BeamModel) -> Result<Distribution, String> {
    let r = &loaded.recipe;
    // The node strips, through the aero file's own reader of chord and axis.
    let aero = AeroFile {
        surface: r
            .surface
            .iter()
            .map(|s| Surface {
                member: s.member.clone(),
                chord: s.chord.clone(),
                axis: s.axis.clone(),
                lift_slope: Spanwise::Constant(2.0 * std::f64::consts::PI),
                alpha0: Spanwise::Constant(0.0),
                cm0: Spanwise::Constant(0.0),
                cd0: Spanwise::Constant(0.0),
                twist: s.twist.clone(),
            })
            .collect(),
        control: vec![],
        body: r.body.clone(),
    };
    let strips = node_strips(model, &aero)?;
    let (nodes, frames, airfoils, warnings) = node_sections(loaded, model, &strips)?;
    let reference = r.reference.as_ref();
    // Without reference data, the coefficients are on the strips' own area and mean chord.
    let planform: f64 = nodes.iter().map(|n| n.chord * n.width).sum();
    let width: f64 = nodes.iter().map(|n| n.width).sum();
    let factor = if r.symmetric { 2.0 } else { 1.0 };
    let ac = Aircraft {
        forward: Vector3::from(r.body.forward).normalize(),
        up: Vector3::from(r.body.up).normalize(),
        point: reference.map_or(Vector3::zeros(), |x| Vector3::from(x.point)),
        area: reference.map_or(factor * planform, |x| x.area),
        chord: reference.map_or(planform / width, |x| x.chord),
        factor,
    };
    // Members: the runs of node strips of one surface.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for (i, s) in strips.iter().enumerate() {
        match runs.last_mut() {
            Some(run) if strips[run.0].surface == s.surface => run.1 = i + 1,
            _ => runs.push((i, i + 1)),
        }
    }
    let regions = member_regions(loaded, &nodes, &runs)?;
    // The lattice, built once.
    let axes = LatticeAxes::new(&ac.forward, &ac.up);
    let lattice = if r.lift == LiftSource::Vlm {
        let members = member_sections(loaded, &strips, &nodes, &frames, &runs);
        let panels: usize = members
            .iter()
            .map(|m| m.span_panels * (m.strips.len() - 1) * r.vlm.chord_panels)
            .sum::<usize>()
            * if r.symmetric { 2 } else { 1 };
        if panels > MAX_PANELS {
            return Err(format!(
                "the lattice would have {panels} panels, more than the {MAX_PANELS} a dense \
                 solve here takes: fewer span_panels or chord_panels"
            ));
        }
        let l = beam_lattice::lattice(
            &members,
            &axes,
            r.vlm.chord_panels,
            r.vlm.spacing()?,
            r.symmetric,
        )?;
        Some((members, l))
    } else {
        None
    };
    let span = Span {
        nodes: &nodes,
        frames: &frames,
        ac: &ac,
        runs: &runs,
        regions: &regions,
    };
    let mut angles = Vec::new();
    for &alpha_deg in &r.alpha {
        angles.push(angle_loads(
            &span,
            &airfoils,
            lattice.as_ref(),
            &axes,
            loaded,
            alpha_deg,
        )?);
    }
    let fit = r.fit.unwrap_or([r.alpha[0], r.alpha[r.alpha.len() - 1]]);
    let laws = fit_laws(&nodes, &angles, fit, r.design_alpha)?;
    Ok(Distribution {
        nodes,
        angles,
        laws,
        design_alpha_deg: r.design_alpha,
        fit_deg: fit,
        lattice_panels: lattice.as_ref().map_or(0, |(_, l)| l.panels.len()),
        warnings,
    })
}

/// Each node strip's section (chord, axis, twist, Reynolds number), frame and airfoil: the
/// polars of the stations either side of it, weighted by where it stands between them, each
/// at the node's Reynolds number (a warning where that lies outside the polars).
#[allow(clippy::type_complexity)]
fn node_sections(
    loaded: &Loaded,
    model: &BeamModel,
    strips: &[NodeStrip],
) -> Result<
    (
        Vec<NodeSection>,
        Vec<StripFrame>,
        Vec<NodeAirfoil>,
        Vec<String>,
    ),
    String,
> {
    let r = &loaded.recipe;
    let position = |id: u32| {
        model
            .node(id)
            .map(|n| Vector3::from(n.position))
            .expect("a node strip's node is in the model")
    };
    let mut nodes = Vec::new();
    let mut frames = Vec::new();
    let mut airfoils = Vec::new();
    let mut warnings = Vec::new();
    for s in strips {
        let rs = &r.surface[s.surface];
        let stations = &loaded.stations[s.surface];
        let reynolds = rs.reynolds.as_ref().map(|re| re.at(s.station));
        let k = stations.partition_point(|a| a.at <= s.station);
        let picks: Vec<(f64, usize)> = if k == 0 {
            vec![(1.0, 0)]
        } else if k == stations.len() {
            vec![(1.0, k - 1)]
        } else {
            let (a, b) = (&stations[k - 1], &stations[k]);
            let t = (s.station - a.at) / (b.at - a.at);
            vec![(1.0 - t, k - 1), (t, k)]
        };
        let mut parts = Vec::new();
        for (w, j) in picks {
            let set = &stations[j].polars;
            let polar = match reynolds {
                Some(re) => {
                    let (p, outside) = set.at_reynolds(re);
                    if outside {
                        warnings.push(format!(
                            "node {}: Re {re:.4e} lies outside the polars {} (the nearest is used)",
                            s.node, stations[j].source
                        ));
                    }
                    p
                }
                None if set.polars.len() == 1 => set.polars[0].clone(),
                None => {
                    return Err(format!(
                        "surface {} station {}: polars at several Reynolds numbers; give the \
                         surface's reynolds",
                        rs.member, stations[j].at
                    ))
                }
            };
            parts.push((w, polar, stations[j].source.clone()));
        }
        airfoils.push(NodeAirfoil { parts });
        nodes.push(NodeSection {
            node: s.node,
            member: rs.member.clone(),
            station: s.station,
            width: s.width,
            chord: 2.0 * s.section.semichord,
            axis: rs.axis.at(s.station),
            twist_deg: rs.twist.at(s.station),
            reynolds,
        });
        frames.push(StripFrame {
            position: position(s.node),
            axes: s.axes,
        });
    }
    Ok((nodes, frames, airfoils, warnings))
}

/// The loads at one angle of attack: the polars' at each node's local angle, the lattice's
/// lift where it is the source, and the regional corrections to the reference data
/// (eqs. 2.9-2.11) where there are any.
fn angle_loads(
    span: &Span,
    airfoils: &[NodeAirfoil],
    lattice: Option<&(Vec<MemberSections>, vlm::Lattice)>,
    axes: &LatticeAxes,
    loaded: &Loaded,
    alpha_deg: f64,
) -> Result<AngleLoads, String> {
    let alpha = alpha_deg.to_radians();
    let v = span.ac.stream(alpha);
    let mut local = Vec::new();
    let mut speed_ratio = Vec::new();
    let mut polar = Coefficients::default();
    for (i, n) in span.nodes.iter().enumerate() {
        let (a, r, ..) = flow(&span.frames[i], &v);
        speed_ratio.push(r);
        let a_local = a.to_degrees() + n.twist_deg;
        let c = airfoils[i].coefficients(a_local, n.node)?;
        local.push(a_local);
        polar.cl.push(c[0]);
        polar.cd.push(c[1]);
        polar.cm.push(c[2]);
    }
    let (polar_totals, _) = span.totals(alpha, &polar);
    let mut before = polar.clone();
    let (mut vlm_cl, mut vlm_totals, mut vlm_cdi) = (None, None, None);
    if let Some((members, l)) = lattice {
        let reference = Reference {
            area: span.ac.area,
            chord: span.ac.chord,
            span: 1.0,
            point: axes.to_lattice(&span.ac.point).into(),
        };
        let sol = vlm::solve(
            l,
            &reference,
            &Flight {
                alpha_deg,
                beta_deg: 0.0,
            },
        )?;
        vlm_cdi = Some([sol.cdi, sol.cdi_near]);
        let forces = beam_lattice::node_forces(members, l, &sol, axes);
        let cl: Vec<f64> = forces
            .iter()
            .flatten()
            .zip(span.nodes.iter().zip(span.frames))
            .map(|(f, (n, fr))| {
                let (_, r, ld, _) = flow(fr, &v);
                let q = Q * r * r;
                if q > 0.0 {
                    f.dot(&ld) / (q * n.chord)
                } else {
                    0.0
                }
            })
            .collect();
        before.cl = cl.clone();
        vlm_totals = Some(span.totals(alpha, &Coefficients::lift_only(&cl)).0);
        vlm_cl = Some(cl);
    }
    let (before_totals, _) = span.totals(alpha, &before);
    let reference = loaded
        .reference
        .as_ref()
        .and_then(|rows| reference_at(rows, alpha_deg));
    let mut after = before.clone();
    let mut warnings = Vec::new();
    let mut eta = None;
    if let Some(target) = reference {
        if loaded.recipe.lift == LiftSource::Vlm {
            // Eq. 2.9: eta on the lift the sections carry; the drag's share of the
            // aircraft's lift (a swept strip's drag is not along the stream) stays.
            let lift_only = span
                .totals(alpha, &Coefficients::lift_only(&before.cl))
                .0
                .cl;
            let from_drag = before_totals.cl - lift_only;
            if lift_only.abs() > 1e-12 {
                let e = (target.cl - from_drag) / lift_only;
                after.cl.iter_mut().for_each(|c| *c *= e); // eq. 2.11
                eta = Some(e);
            } else {
                warnings.push(format!(
                    "alpha {alpha_deg}: the lattice carries no lift; eta (eq. 2.9) is undefined"
                ));
            }
        }
        span.correct_drag(alpha, target.cd, &mut after)
            .unwrap_or_else(|e| warnings.push(format!("alpha {alpha_deg}: drag: {e}")));
        span.correct_moment(alpha, target.cm, &mut after)
            .unwrap_or_else(|e| warnings.push(format!("alpha {alpha_deg}: moment: {e}")));
    }
    let (after_totals, _) = span.totals(alpha, &after);
    Ok(AngleLoads {
        alpha_deg,
        local_alpha_deg: local,
        speed_ratio,
        polar,
        polar_totals,
        vlm_cl,
        vlm_totals,
        vlm_cdi,
        before,
        before_totals,
        eta,
        after,
        after_totals,
        reference,
        warnings,
    })
}

/// Each member's lattice sections.
fn member_sections<'a>(
    loaded: &Loaded,
    strips: &'a [NodeStrip],
    nodes: &[NodeSection],
    frames: &[StripFrame],
    runs: &[(usize, usize)],
) -> Vec<MemberSections<'a>> {
    let r = &loaded.recipe;
    runs.iter()
        .map(|&(a, b)| {
            let si = strips[a].surface;
            let stations = &loaded.stations[si];
            let any_camber = stations.iter().any(|s| s.camber.is_some());
            let camber = if any_camber {
                (a..b)
                    .map(|i| camber_at(stations, nodes[i].station))
                    .collect()
            } else {
                vec![]
            };
            MemberSections {
                name: r.surface[si].member.clone(),
                strips: &strips[a..b],
                positions: frames[a..b].iter().map(|f| f.position).collect(),
                axis: nodes[a..b].iter().map(|n| n.axis).collect(),
                twist_deg: nodes[a..b].iter().map(|n| n.twist_deg).collect(),
                camber,
                span_panels: r.surface[si].span_panels.unwrap_or(r.vlm.span_panels),
            }
        })
        .collect()
}

/// The mean line at a station: linear between the airfoil stations' (flat where one has
/// none), the end ones beyond.
fn camber_at(stations: &[super::recipe::LoadedStation], s: f64) -> super::airfoil::CamberLine {
    use super::airfoil::CamberLine;
    let line = |j: usize| stations[j].camber.clone().unwrap_or_else(CamberLine::flat);
    let k = stations.partition_point(|a| a.at <= s);
    if k == 0 {
        return line(0);
    }
    if k == stations.len() {
        return line(k - 1);
    }
    let (a, b) = (line(k - 1), line(k));
    let t = (s - stations[k - 1].at) / (stations[k].at - stations[k - 1].at);
    let z_b = |x: f64| {
        let j = b.x.partition_point(|&xi| xi < x).clamp(1, b.x.len() - 1);
        let u = (x - b.x[j - 1]) / (b.x[j] - b.x[j - 1]);
        b.z[j - 1] + u * (b.z[j] - b.z[j - 1])
    };
    CamberLine {
        z: a.x
            .iter()
            .zip(&a.z)
            .map(|(&x, &z)| (1.0 - t) * z + t * z_b(x))
            .collect(),
        x: a.x,
    }
}

/// Per member (a run of nodes), its correction regions as node ranges within the run.
fn member_regions(
    loaded: &Loaded,
    nodes: &[NodeSection],
    runs: &[(usize, usize)],
) -> Result<Vec<Vec<[usize; 2]>>, String> {
    let mut out = Vec::new();
    for &(a, b) in runs {
        let member = &nodes[a].member;
        let mut named: Vec<_> = loaded
            .recipe
            .region
            .iter()
            .filter(|g| &g.member == member)
            .collect();
        named.sort_by(|x, y| x.from.total_cmp(&y.from));
        if named.is_empty() {
            out.push(vec![[0, b - a - 1]]);
            continue;
        }
        let span = (nodes[b - 1].station - nodes[a].station).abs().max(1e-300);
        let mut ranges = Vec::new();
        for g in named {
            let inside: Vec<usize> = (a..b)
                .filter(|&i| {
                    let s = nodes[i].station;
                    s >= g.from - 1e-9 * span && s <= g.to + 1e-9 * span
                })
                .map(|i| i - a)
                .collect();
            match (inside.first(), inside.last()) {
                (Some(&f), Some(&l)) if l > f => ranges.push([f, l]),
                _ => {
                    return Err(format!(
                        "region {}: fewer than two nodes of member {member} between stations {} \
                         and {}",
                        g.name, g.from, g.to
                    ))
                }
            }
        }
        if ranges[0][0] != 0
            || ranges[ranges.len() - 1][1] != b - a - 1
            || ranges.windows(2).any(|w| w[1][0] != w[0][1])
        {
            return Err(format!(
                "member {member}: the regions must cover its nodes in order, each starting at \
                 the node where the last ends (nodes by region: {ranges:?})"
            ));
        }
        out.push(ranges);
    }
    Ok(out)
}

/// Each node's lift law fitted (least squares) over the angles in `fit`, and its drag and
/// moment at the design angle, where the moment is put about the quarter chord with the
/// law's lift, so that the aero file gives the corrected moment there.
fn fit_laws(
    nodes: &[NodeSection],
    angles: &[AngleLoads],
    fit: [f64; 2],
    design: f64,
) -> Result<Vec<NodeLaw>, String> {
    let used: Vec<&AngleLoads> = angles
        .iter()
        .filter(|a| a.alpha_deg >= fit[0] - 1e-9 && a.alpha_deg <= fit[1] + 1e-9)
        .collect();
    if used.len() < 2 {
        return Err(format!(
            "the lift law needs two angles or more in the fit range {} to {} deg",
            fit[0], fit[1]
        ));
    }
    // The design angle between two computed ones (the recipe keeps it within them).
    let (lo, hi) = if angles.len() == 1 {
        (&angles[0], &angles[0])
    } else {
        let k = angles
            .partition_point(|a| a.alpha_deg < design)
            .clamp(1, angles.len() - 1);
        (&angles[k - 1], &angles[k])
    };
    let t = if hi.alpha_deg > lo.alpha_deg {
        (design - lo.alpha_deg) / (hi.alpha_deg - lo.alpha_deg)
    } else {
        0.0
    };
    let at = |f: fn(&AngleLoads) -> &Vec<f64>, i: usize| f(lo)[i] + t * (f(hi)[i] - f(lo)[i]);
    let mut out = Vec::new();
    for (i, n) in nodes.iter().enumerate() {
        let pts: Vec<(f64, f64)> = used
            .iter()
            .map(|a| (a.local_alpha_deg[i].to_radians(), a.after.cl[i]))
            .collect();
        let m = pts.len() as f64;
        let (mx, my) = (
            pts.iter().map(|p| p.0).sum::<f64>() / m,
            pts.iter().map(|p| p.1).sum::<f64>() / m,
        );
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        if sxx <= 0.0 {
            return Err(format!(
                "node {}: its local angle does not change over the fitted angles",
                n.node
            ));
        }
        let slope = sxy / sxx;
        let alpha0 = if slope != 0.0 { mx - my / slope } else { 0.0 };
        let misfit = pts
            .iter()
            .map(|p| (slope * (p.0 - alpha0) - p.1).abs())
            .fold(0.0, f64::max);
        let a_design = at(|a| &a.local_alpha_deg, i).to_radians();
        let cl_law = slope * (a_design - alpha0);
        let cm_axis = at(|a| &a.after.cm, i) + (n.axis - 0.25) * at(|a| &a.after.cl, i);
        out.push(NodeLaw {
            lift_slope: slope,
            alpha0_deg: alpha0.to_degrees(),
            cm0: cm_axis - (n.axis - 0.25) * cl_law,
            cd0: at(|a| &a.after.cd, i),
            misfit,
        });
    }
    Ok(out)
}
