//! Line plots as standalone SVG: axes with ticks, one polyline per series, a legend. Written
//! by hand because plotting crates need system fonts to lay out text; SVG text needs none.

use std::fmt::Write;

/// One curve: a name for the legend and its points.
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
}

/// "Nice" tick values covering [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).abs().max(f64::MIN_POSITIVE);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() * step;
    (0..20)
        .map(|k| first + k as f64 * step)
        .take_while(|v| *v <= hi + 1e-9 * span)
        .collect()
}

fn label(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e4 || v.abs() < 1e-2) {
        format!("{v:.2e}")
    } else {
        format!("{v:.4}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    }
}

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// An SVG line plot of `series`.
pub fn line_plot(title: &str, x_label: &str, y_label: &str, series: &[Series]) -> String {
    let (w, h) = (720.0, 440.0);
    let (l, r, t, b) = (90.0, 170.0, 40.0, 60.0);
    let pts = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if y1 - y0 <= 1e-12 * y1.abs().max(1e-300) {
        y0 -= 0.5 * y0.abs().max(1.0);
        y1 += 0.5 * y1.abs().max(1.0);
    }
    let pad = 0.05 * (y1 - y0);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let px = |x: f64| l + (x - x0) / (x1 - x0).max(f64::MIN_POSITIVE) * (w - l - r);
    let py = |y: f64| h - b - (y - y0) / (y1 - y0) * (h - t - b);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="22" text-anchor="middle" font-size="15">{}</text>"#,
        (l + w - r) / 2.0,
        escape(title)
    );
    let _ = writeln!(
        s,
        r#"<rect x="{l}" y="{t}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        w - l - r,
        h - t - b
    );
    for v in ticks(x0, x1) {
        let x = px(v);
        let _ = writeln!(
            s,
            r##"<line x1="{x}" y1="{t}" x2="{x}" y2="{}" stroke="#ddd"/><text x="{x}" y="{}" text-anchor="middle">{}</text>"##,
            h - b,
            h - b + 16.0,
            label(v)
        );
    }
    for v in ticks(y0, y1) {
        let y = py(v);
        let _ = writeln!(
            s,
            r##"<line x1="{l}" y1="{y}" x2="{}" y2="{y}" stroke="#ddd"/><text x="{}" y="{}" text-anchor="end">{}</text>"##,
            w - r,
            l - 6.0,
            y + 4.0,
            label(v)
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        (l + w - r) / 2.0,
        h - 18.0,
        escape(x_label)
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{}" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>"#,
        (t + h - b) / 2.0,
        (t + h - b) / 2.0,
        escape(y_label)
    );
    let colours = [
        "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
    ];
    for (k, ser) in series.iter().enumerate() {
        let c = colours[k % colours.len()];
        let path: Vec<String> = ser
            .points
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|&(x, y)| format!("{:.2},{:.2}", px(x), py(y)))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline fill="none" stroke="{c}" stroke-width="1.6" points="{}"/>"#,
            path.join(" ")
        );
        let ly = t + 14.0 + 18.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<line x1="{}" y1="{ly}" x2="{}" y2="{ly}" stroke="{c}" stroke-width="2"/><text x="{}" y="{}">{}</text>"#,
            w - r + 10.0,
            w - r + 34.0,
            w - r + 40.0,
            ly + 4.0,
            escape(&ser.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// A colour of the viridis map (perceptually uniform, readable in grey) at `t` in [0, 1],
/// interpolated between nine of its samples.
fn viridis(t: f64) -> (u8, u8, u8, bool) {
    const STOPS: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 44, 122),
        (59, 81, 139),
        (44, 113, 142),
        (33, 144, 141),
        (39, 173, 129),
        (92, 200, 99),
        (170, 220, 50),
        (253, 231, 37),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (STOPS.len() - 1) as f64;
    let k = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    // Dark text on the light end of the map, light text on the dark end.
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2), t > 0.6)
}

/// A matrix in [0, 1] as coloured cells with their values written in them (a cross-MAC
/// matrix): rows top to bottom, columns left to right, the cells of `marked` (a column per
/// row, or none) outlined.
pub fn matrix_plot(
    title: &str,
    row_label: &str,
    col_label: &str,
    rows: &[String],
    cols: &[String],
    values: &[Vec<f64>],
    marked: &[Option<usize>],
) -> String {
    let cell = 46.0;
    let (l, t, r, b) = (130.0, 50.0, 90.0, 80.0);
    let (w, h) = (
        l + r + cell * cols.len().max(1) as f64,
        t + b + cell * rows.len().max(1) as f64,
    );
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="24" text-anchor="middle" font-size="15">{}</text>"#,
        w / 2.0,
        escape(title)
    );
    for (i, row) in values.iter().enumerate() {
        let y = t + cell * i as f64;
        for (j, v) in row.iter().enumerate() {
            let x = l + cell * j as f64;
            let (cr, cg, cb, dark_text) = viridis(*v);
            let ink = if dark_text { "black" } else { "white" };
            let _ = writeln!(
                s,
                r#"<rect x="{x}" y="{y}" width="{cell}" height="{cell}" fill="rgb({cr},{cg},{cb})"/><text x="{}" y="{}" text-anchor="middle" fill="{ink}">{:.2}</text>"#,
                x + cell / 2.0,
                y + cell / 2.0 + 4.0,
                v
            );
        }
        if let Some(Some(j)) = marked.get(i) {
            let _ = writeln!(
                s,
                r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#d62728" stroke-width="3"/>"##,
                l + cell * *j as f64 + 1.5,
                y + 1.5,
                cell - 3.0,
                cell - 3.0
            );
        }
    }
    for (i, name) in rows.iter().enumerate() {
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{}</text>"#,
            l - 6.0,
            t + cell * (i as f64 + 0.5) + 4.0,
            escape(name)
        );
    }
    // A column's name may take two lines ("3\n25.3 Hz").
    for (j, name) in cols.iter().enumerate() {
        for (k, line) in name.lines().enumerate() {
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{}" text-anchor="middle" font-size="{}">{}</text>"#,
                l + cell * (j as f64 + 0.5),
                h - b + 16.0 + 14.0 * k as f64,
                if k == 0 { 12 } else { 10 },
                escape(line)
            );
        }
    }
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        l + cell * cols.len() as f64 / 2.0,
        h - b + 50.0,
        escape(col_label)
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{}" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>"#,
        t + cell * rows.len() as f64 / 2.0,
        t + cell * rows.len() as f64 / 2.0,
        escape(row_label)
    );
    // The colour scale.
    let (sx, sh) = (w - r + 20.0, cell * rows.len().max(1) as f64);
    for k in 0..20 {
        let f = k as f64 / 19.0;
        let (cr, cg, cb, _) = viridis(1.0 - f);
        let _ = writeln!(
            s,
            r#"<rect x="{sx}" y="{}" width="14" height="{}" fill="rgb({cr},{cg},{cb})"/>"#,
            t + f * sh * 19.0 / 20.0,
            sh / 20.0 + 0.5
        );
    }
    for (v, y) in [(1.0, t), (0.0, t + sh)] {
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}">{v:.0}</text>"#,
            sx + 20.0,
            y + 4.0
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_cover_the_range_with_round_steps() {
        assert_eq!(
            ticks(0.0, 1.0),
            vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]
        );
        let t = ticks(1.2e11, 2.1e11);
        assert!(t.len() >= 3 && t[0] >= 1.2e11 && *t.last().unwrap() <= 2.1e11);
    }

    #[test]
    fn a_plot_is_well_formed_svg_with_one_polyline_per_series() {
        let s = line_plot(
            "k11 <EA>",
            "station",
            "N",
            &[
                Series {
                    name: "11 nodes".into(),
                    points: vec![(0.0, 1.0), (1.0, 2.0)],
                },
                Series {
                    name: "21 nodes".into(),
                    points: vec![(0.0, 1.5), (1.0, 2.5)],
                },
            ],
        );
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        assert_eq!(s.matches("<polyline").count(), 2);
        assert!(s.contains("k11 &lt;EA&gt;"));
    }

    #[test]
    fn a_matrix_plot_has_a_cell_per_value_and_outlines_the_marked_ones() {
        let s = matrix_plot(
            "MAC",
            "built-up",
            "beam",
            &["1".into(), "2".into()],
            &["1".into(), "2".into(), "3".into()],
            &[vec![0.99, 0.1, 0.0], vec![0.2, 0.85, 0.3]],
            &[Some(0), None],
        );
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        assert!(s.contains(">0.99<") && s.contains(">0.85<"));
        assert_eq!(s.matches("stroke=\"#d62728\"").count(), 1);
        // The ends of the map are viridis's own.
        assert_eq!(viridis(0.0), (68, 1, 84, false));
        assert_eq!(viridis(1.0), (253, 231, 37, true));
    }
}
