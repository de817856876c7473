//! A picture of a reduction's set-up (issue 16): the structure as a wireframe in plan and in
//! front view, with each member's reference axis, its nodes, the grids the nodes read and the
//! grids that carry the tip loads, so that a user sees at once why a recipe reads what it
//! reads. The views are in the first member's frame: plan over (e1, e2), front over (e1, e3).

use std::fmt::Write;

use nalgebra::{Matrix3, Vector3};

use super::svg::escape;

/// One member as the picture shows it.
pub struct SetupMember {
    pub name: String,
    pub nodes: Vec<Vector3<f64>>,
    /// The grids its nodes read.
    pub read: Vec<Vector3<f64>>,
    /// The grids that carry its tip loads (none when the tip could not be found).
    pub tip: Vec<Vector3<f64>>,
    /// The grids of bodies that hang on springs off its structure, which its nodes do not
    /// read (docs/method.md, "Bodies on springs").
    pub hung: Vec<Vector3<f64>>,
    /// An attached member's lever: its root and the host's node it is tied to (recipe
    /// `attach`; docs/method.md, "Members off the axis").
    pub link: Option<(Vector3<f64>, Vector3<f64>)>,
}

/// The colour of grids on springs that no node reads.
const HUNG: &str = "#ff7f0e";

const COLOURS: [&str; 6] = [
    "#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#17becf", "#bcbd22",
];

/// The SVG: `edges` are the structure's element edges (basic), `frame` the view's rows e1,
/// e2, e3 (basic), `title` its heading.
pub fn setup_svg(
    title: &str,
    edges: &[(Vector3<f64>, Vector3<f64>)],
    members: &[SetupMember],
    frame: &Matrix3<f64>,
) -> String {
    let (w, panel_h, pad) = (900.0, 330.0, 30.0);
    let legend = legend_rows(members, w, pad);
    let legend_top = 2.0 * panel_h + 60.0;
    let h = legend_top + 20.0 * legend.len() as f64;
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{pad}\" y=\"20\" font-size=\"14\">{}</text>\n",
        escape(title)
    );
    let all = edges
        .iter()
        .flat_map(|(a, b)| [*a, *b])
        .chain(members.iter().flat_map(|m| m.nodes.iter().copied()));
    let local: Vec<Vector3<f64>> = all.map(|p| frame * p).collect();
    for (k, (row, name)) in [
        (1usize, "plan: e1 across, e2 up"),
        (2, "front: e1 across, e3 up"),
    ]
    .iter()
    .enumerate()
    {
        let top = 30.0 + k as f64 * (panel_h + 15.0);
        let (x0, x1) = range(local.iter().map(|p| p.x));
        let (y0, y1) = range(local.iter().map(|p| p[*row]));
        // One scale for both directions, so that shapes are true.
        let scale = ((w - 2.0 * pad) / (x1 - x0).max(1e-300))
            .min((panel_h - 2.0 * pad) / (y1 - y0).max(1e-300));
        let cx = pad + 0.5 * (w - 2.0 * pad - scale * (x1 - x0));
        let cy = top + panel_h - pad - 0.5 * (panel_h - 2.0 * pad - scale * (y1 - y0));
        let at = |p: &Vector3<f64>| {
            let q = frame * p;
            (cx + scale * (q.x - x0), cy - scale * (q[*row] - y0))
        };
        let _ = writeln!(
            svg,
            "<rect x=\"{pad}\" y=\"{top}\" width=\"{}\" height=\"{panel_h}\" fill=\"none\" stroke=\"#ccc\"/>\n<text x=\"{}\" y=\"{}\" fill=\"#555\">{name}</text>",
            w - 2.0 * pad,
            pad + 6.0,
            top + 16.0
        );
        let mut path = String::new();
        for (a, b) in edges {
            let ((ax, ay), (bx, by)) = (at(a), at(b));
            let _ = write!(path, "M{ax:.1} {ay:.1}L{bx:.1} {by:.1}");
        }
        let _ = writeln!(
            svg,
            "<path d=\"{path}\" stroke=\"#bbb\" stroke-width=\"0.5\" fill=\"none\"/>"
        );
        for m in members {
            for p in &m.hung {
                let (x, y) = at(p);
                let _ = writeln!(svg, "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"1.2\" fill=\"{HUNG}\" fill-opacity=\"0.6\"/>");
            }
        }
        for (mi, m) in members.iter().enumerate() {
            let colour = COLOURS[mi % COLOURS.len()];
            for p in &m.read {
                let (x, y) = at(p);
                let _ = writeln!(svg, "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"1.5\" fill=\"{colour}\" fill-opacity=\"0.5\"/>");
            }
            let pts: Vec<String> = m
                .nodes
                .iter()
                .map(|p| {
                    let (x, y) = at(p);
                    format!("{x:.1},{y:.1}")
                })
                .collect();
            let _ = writeln!(
                svg,
                "<polyline points=\"{}\" stroke=\"{colour}\" stroke-width=\"2\" fill=\"none\"/>",
                pts.join(" ")
            );
            if let Some((root, host)) = &m.link {
                let ((ax, ay), (bx, by)) = (at(root), at(host));
                let _ = writeln!(svg, "<path d=\"M{ax:.1} {ay:.1}L{bx:.1} {by:.1}\" stroke=\"{colour}\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\" fill=\"none\"/>");
            }
            for p in &m.nodes {
                let (x, y) = at(p);
                let _ = writeln!(svg, "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"4\" fill=\"white\" stroke=\"{colour}\" stroke-width=\"2\"/>");
            }
            for p in &m.tip {
                let (x, y) = at(p);
                let _ = writeln!(
                    svg,
                    "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"5\" height=\"5\" fill=\"#d62728\"/>",
                    x - 2.5,
                    y - 2.5
                );
            }
        }
    }
    for (r, row) in legend.iter().enumerate() {
        let y = legend_top + 20.0 * r as f64 + 8.0;
        for (x, marker, text) in row {
            let _ = writeln!(
                svg,
                "{}<text x=\"{}\" y=\"{y}\">{}</text>",
                marker.draw(*x, y),
                x + 10.0,
                escape(text)
            );
        }
    }
    svg.push_str("</svg>\n");
    svg
}

/// A legend entry's mark.
enum Marker {
    /// A member's node, in its colour.
    Node(&'static str),
    Tip,
    Hung,
}

impl Marker {
    /// The mark at the start of an entry whose text stands on the baseline `y`.
    fn draw(&self, x: f64, y: f64) -> String {
        match self {
            Marker::Node(colour) => format!("<circle cx=\"{x}\" cy=\"{}\" r=\"4\" fill=\"white\" stroke=\"{colour}\" stroke-width=\"2\"/>", y - 4.0),
            Marker::Tip => format!("<rect x=\"{x}\" y=\"{}\" width=\"5\" height=\"5\" fill=\"#d62728\"/>", y - 7.0),
            Marker::Hung => format!("<circle cx=\"{x}\" cy=\"{}\" r=\"3\" fill=\"{HUNG}\"/>", y - 4.0),
        }
    }
}

/// The legend's entries, (x, mark, text), in rows that fit the width `w` (about 7 px a
/// character at this size).
fn legend_rows(members: &[SetupMember], w: f64, pad: f64) -> Vec<Vec<(f64, Marker, String)>> {
    let mut items: Vec<(Marker, String)> = members
        .iter()
        .enumerate()
        .map(|(mi, m)| {
            let text = match m.link {
                Some(_) => format!(
                    "{}: axis, nodes, grids read, its tie to its host (dashed)",
                    m.name
                ),
                None => format!("{}: axis, nodes, grids read", m.name),
            };
            (Marker::Node(COLOURS[mi % COLOURS.len()]), text)
        })
        .collect();
    items.push((Marker::Tip, "grids that carry the tip loads".into()));
    if members.iter().any(|m| !m.hung.is_empty()) {
        items.push((Marker::Hung, "grids on springs, not read".into()));
    }
    let mut rows: Vec<Vec<(f64, Marker, String)>> = vec![Vec::new()];
    let mut x = pad;
    for (marker, text) in items {
        let width = 30.0 + 7.0 * text.chars().count() as f64;
        if x + width > w && x > pad {
            rows.push(Vec::new());
            x = pad;
        }
        rows.last_mut().expect("a row").push((x, marker, text));
        x += width;
    }
    rows
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
    if lo > hi {
        (0.0, 1.0)
    } else {
        (lo, hi)
    }
}

/// Writes `setup.svg` for the recipe's first node set (see [`setup_svg`]): the structure,
/// each member's axis and nodes, the grids they read and the tip's grids. Returns the path,
/// and the first member's tip error, if any, for the caller to stop on after the picture is
/// written.
pub fn write_setup(
    job: &mut crate::job::Job,
    out: &std::path::Path,
) -> Result<(std::path::PathBuf, Option<crate::job::JobError>), crate::job::JobError> {
    use crate::reduce::model::member_reading;
    use crate::reduce::reading::node_grids;
    let path = out.join("setup.svg");
    let Some(set) = job
        .prep
        .recipe
        .node_sets(job.options.nodes)
        .into_iter()
        .next()
    else {
        return Ok((path, None));
    };
    let mut members = Vec::new();
    let mut failure = None;
    for mi in 0..job.prep.recipe.members.len() {
        let tip = job
            .tip_cases(mi)
            .map(|t| t.tip.loaded_grids())
            .unwrap_or_else(|e| {
                failure.get_or_insert(e);
                Vec::new()
            });
        let (p, m) = (&job.prep, &job.prep.recipe.members[mi]);
        let (deck, x) = (&p.reading.deck, &p.reading.deck.frames.grid_basic);
        let axis = m.axis(&set.layouts[mi]).ok();
        let read = axis
            .as_ref()
            .and_then(|ax| node_grids(deck, ax, &member_reading(deck, m, ax, &p.owners[mi])).ok())
            .map_or(Vec::new(), |(grids, _)| {
                let mut g: Vec<usize> = grids.iter().flat_map(|n| n.iter().map(|r| r.0)).collect();
                g.sort_unstable();
                g.dedup();
                g.into_iter().map(|g| x[g]).collect()
            });
        let owned = &p.owners[mi];
        let held = crate::reduce::selection::held_structure(deck, m, owned);
        // The host's node nearest the root, as the beam model ties them.
        let link = m.attach.as_ref().and_then(|host| {
            let root = axis.as_ref()?.nodes[0];
            let hosts = p.recipe.members[..mi]
                .iter()
                .zip(&set.layouts)
                .filter(|(o, _)| o.is_part_of(host))
                .filter_map(|(o, layout)| o.axis(layout).ok());
            let nearest = hosts
                .flat_map(|ax| ax.nodes)
                .min_by(|a, b| (a - root).norm().total_cmp(&(b - root).norm()))?;
            Some((root, nearest))
        });
        members.push(SetupMember {
            name: m.name.clone(),
            link,
            nodes: axis.map_or(Vec::new(), |ax| ax.nodes),
            read,
            tip: tip.into_iter().map(|g| x[g]).collect(),
            hung: (0..owned.len())
                .filter(|&g| owned[g] && !held[g])
                .map(|g| x[g])
                .collect(),
        });
    }
    let (p, x) = (&job.prep, &job.prep.reading.deck.frames.grid_basic);
    let edges: Vec<_> = crate::reduce::elements::element_edges(&p.reading.deck)
        .into_iter()
        .map(|(i, j)| (x[i], x[j]))
        .collect();
    let frame = p.axes.first().map_or(Matrix3::identity(), |ax| ax.frame);
    let title = format!(
        "set-up of {} at node set {}",
        job.options.recipe.display(),
        set.name()
    );
    let svg = setup_svg(&title, &edges, &members, &frame);
    super::atomic::write_atomic(&path, svg.as_bytes())
        .map_err(|e| crate::job::JobError::write(&path, e))?;
    Ok((path, failure))
}
