//! Airfoil polars (issue 6; dissertation Section 2.5.1): XFOIL save files (6.9x, with one
//! or two Ncrit values, `Top_Xtr` or `Top Xtr`, extra columns, Re written as `0.200 e 6`),
//! XFLR5 / flow5 exports (the same layout, more columns) and plain CSV or TSV tables with a
//! header row (the dissertation's Tables D.1-D.6). What they give: coefficients against the
//! angle of attack, linear interpolation in it, and the derived lift slope, zero-lift angle,
//! moment at zero lift, minimum drag and stall.

use std::path::Path;

/// One polar at one Reynolds number.
#[derive(Clone, Debug, PartialEq)]
pub struct Polar {
    /// The airfoil's name as the file gives it (`Calculated polar for: NACA 0012`).
    pub airfoil: String,
    pub reynolds: Option<f64>,
    pub mach: Option<f64>,
    /// Ncrit, top and bottom (equal when the file gives one).
    pub ncrit: Option<[f64; 2]>,
    /// Angle of attack, degrees, increasing.
    pub alpha_deg: Vec<f64>,
    pub cl: Vec<f64>,
    pub cd: Vec<f64>,
    pub cm: Vec<f64>,
    /// Every column as the file names it, the four above included.
    pub columns: Vec<(String, Vec<f64>)>,
}

/// Reads a polar file; errors name the file and line.
pub fn read_polar(path: &Path) -> Result<Polar, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse_polar(&text).map_err(|e| format!("{}:{e}", path.display()))
}

/// A number as XFOIL writes its header values: `1.000 e 6`, `0.2e6`, `200000`.
fn header_number(s: &str) -> Option<f64> {
    let t: Vec<&str> = s.split_whitespace().collect();
    match t.as_slice() {
        [m, "e", e, ..] | [m, "E", e, ..] => {
            Some(m.parse::<f64>().ok()? * 10f64.powi(e.parse::<i32>().ok()?))
        }
        [v, ..] => v.parse().ok(),
        [] => None,
    }
}

/// The value after `key =` on a header line, up to the next key.
fn after<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let i = line.find(key)?;
    let rest = line[i + key.len()..].trim_start().strip_prefix('=')?;
    // The next `Name =` ends the value.
    let end = ["Re", "Ncrit", "Mach"]
        .iter()
        .filter_map(|k| {
            rest.find(&format!("{k} "))
                .or_else(|| rest.find(&format!("{k}=")))
        })
        .min()
        .unwrap_or(rest.len());
    Some(&rest[..end])
}

/// Column names from a whitespace header, XFLR5's two-word names (`Top Xtr`) joined.
fn column_names(line: &str) -> Vec<String> {
    let words: Vec<&str> = line.split_whitespace().collect();
    let mut out = Vec::new();
    let mut k = 0;
    while k < words.len() {
        let w = words[k];
        if (w == "Top" || w == "Bot") && k + 1 < words.len() && words[k + 1].ends_with("tr") {
            out.push(format!("{w}_{}", words[k + 1]));
            k += 2;
        } else {
            out.push(w.to_string());
            k += 1;
        }
    }
    out
}

/// A column name as the coefficient it holds: case, TeX markup (`$C_{l}$`) and spaces
/// dropped, and the dissertation's `Angle of Attack (deg)` read as alpha.
fn canonical(name: &str) -> String {
    let n: String = name
        .chars()
        .filter(|c| !"${}_\\ ".contains(*c))
        .collect::<String>()
        .to_ascii_lowercase();
    if n.starts_with("angleofattack") {
        "alpha".into()
    } else {
        n
    }
}

/// Parses a polar's text. Errors start with the line number (`12: ...`).
pub fn parse_polar(text: &str) -> Result<Polar, String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut airfoil = String::new();
    let (mut reynolds, mut mach, mut ncrit) = (None, None, None);
    // The header row: the first line naming alpha and CL.
    let mut header = None;
    for (i, l) in lines.iter().enumerate() {
        let lower = l.to_ascii_lowercase();
        if let Some(rest) = l.split_once("polar for:") {
            airfoil = rest.1.trim().to_string();
        }
        if lower.contains("re =") || lower.contains("re=") {
            if let Some(v) = after(l, "Re") {
                reynolds = Some(header_number(v).ok_or(format!(
                    "{}: cannot read Re in '{}'",
                    i + 1,
                    l.trim()
                ))?);
            }
            if let Some(v) = after(l, "Mach") {
                mach = header_number(v);
            }
            if let Some(v) = after(l, "Ncrit") {
                let n: Vec<f64> = v
                    .split_whitespace()
                    .filter_map(|t| t.parse().ok())
                    .collect();
                ncrit = match n.as_slice() {
                    [a] => Some([*a, *a]),
                    [a, b, ..] => Some([*a, *b]),
                    [] => None,
                };
            }
        }
        let names: Vec<String> = split_row(l).iter().map(|s| canonical(s)).collect();
        let has = |n: &str| names.iter().any(|c| c == n);
        if (has("alpha") || has("aoa")) && has("cl") {
            header = Some(i);
            break;
        }
    }
    let h = header.ok_or("1: no header row naming alpha and CL")?;
    let delimited = lines[h].contains(',') || lines[h].contains('\t');
    let names: Vec<String> = if delimited {
        split_row(lines[h])
            .iter()
            .map(|s| s.trim().to_string())
            .collect()
    } else {
        column_names(lines[h])
    };
    let find = |want: &[&str]| {
        names
            .iter()
            .position(|n| want.iter().any(|w| canonical(n) == canonical(w)))
    };
    let col = |want: &[&str], what: &str| {
        find(want).ok_or(format!("{}: the header names no {what} column", h + 1))
    };
    let (ia, il, id, im) = (
        col(&["alpha", "aoa"], "alpha")?,
        col(&["CL"], "CL")?,
        col(&["CD"], "CD")?,
        col(&["CM", "Cm"], "CM")?,
    );
    let data = data_rows(&lines, h, &names, delimited)?;
    if data[ia].len() < 2 {
        return Err(format!("{}: fewer than two rows of data", h + 1));
    }
    if let Some(w) = data[ia].windows(2).position(|w| w[1] <= w[0]) {
        return Err(format!(
            "the angles of attack must increase: {} is followed by {} (data row {})",
            data[ia][w],
            data[ia][w + 1],
            w + 2
        ));
    }
    Ok(Polar {
        airfoil,
        reynolds,
        mach,
        ncrit,
        alpha_deg: data[ia].clone(),
        cl: data[il].clone(),
        cd: data[id].clone(),
        cm: data[im].clone(),
        columns: names.into_iter().zip(data).collect(),
    })
}

/// The numbers below the header row `h`, by column: every row as many values as the header
/// names, each a finite number; dashed rule lines and blank lines skipped.
fn data_rows(
    lines: &[&str],
    h: usize,
    names: &[String],
    delimited: bool,
) -> Result<Vec<Vec<f64>>, String> {
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for (i, l) in lines.iter().enumerate().skip(h + 1) {
        let t = l.trim();
        if t.is_empty() || t.starts_with('-') && t.chars().all(|c| c == '-' || c.is_whitespace()) {
            continue;
        }
        let fields = if delimited {
            split_row(l)
        } else {
            l.split_whitespace().map(str::to_string).collect()
        };
        if fields.len() != names.len() {
            return Err(format!(
                "{}: {} values where the header names {} columns: '{}'",
                i + 1,
                fields.len(),
                names.len(),
                t
            ));
        }
        for (c, f) in fields.iter().enumerate() {
            let v: f64 = f.trim().parse().map_err(|_| {
                format!(
                    "{}: column {} ({}): '{}' is not a number",
                    i + 1,
                    c + 1,
                    names[c],
                    f.trim()
                )
            })?;
            if !v.is_finite() {
                return Err(format!(
                    "{}: column {} ({}) is not finite",
                    i + 1,
                    c + 1,
                    names[c]
                ));
            }
            data[c].push(v);
        }
    }
    Ok(data)
}

/// A CSV or TSV row's fields, or a whitespace-separated one's.
fn split_row(l: &str) -> Vec<String> {
    if l.contains(',') {
        l.split(',').map(|s| s.trim().to_string()).collect()
    } else if l.contains('\t') {
        l.split('\t').map(|s| s.trim().to_string()).collect()
    } else {
        l.split_whitespace().map(str::to_string).collect()
    }
}

impl Polar {
    /// `values` at `alpha` (degrees), linear between the rows; None outside them.
    fn at(&self, values: &[f64], alpha: f64) -> Option<f64> {
        let a = &self.alpha_deg;
        if alpha < a[0] || alpha > a[a.len() - 1] {
            return None;
        }
        let k = a.partition_point(|&x| x < alpha).max(1).min(a.len() - 1);
        let t = (alpha - a[k - 1]) / (a[k] - a[k - 1]);
        Some(values[k - 1] + t * (values[k] - values[k - 1]))
    }
    pub fn cl_at(&self, alpha: f64) -> Option<f64> {
        self.at(&self.cl, alpha)
    }
    pub fn cd_at(&self, alpha: f64) -> Option<f64> {
        self.at(&self.cd, alpha)
    }
    pub fn cm_at(&self, alpha: f64) -> Option<f64> {
        self.at(&self.cm, alpha)
    }

    /// The stall angle: where CL is largest (degrees), and that CL.
    pub fn stall(&self) -> (f64, f64) {
        let k = (0..self.cl.len())
            .max_by(|&i, &j| self.cl[i].total_cmp(&self.cl[j]))
            .expect("two rows at least");
        (self.alpha_deg[k], self.cl[k])
    }

    /// Lift slope (per radian) and zero-lift angle (degrees): the least-squares line through
    /// the rows within `half_width` degrees of the angle where CL is nearest zero (the linear
    /// range of an attached flow).
    pub fn lift_line(&self, half_width: f64) -> Option<(f64, f64)> {
        let k0 =
            (0..self.cl.len()).min_by(|&i, &j| self.cl[i].abs().total_cmp(&self.cl[j].abs()))?;
        let a0 = self.alpha_deg[k0];
        let pts: Vec<(f64, f64)> = self
            .alpha_deg
            .iter()
            .zip(&self.cl)
            .filter(|(a, _)| (*a - a0).abs() <= half_width)
            .map(|(a, c)| (*a, *c))
            .collect();
        if pts.len() < 2 {
            return None;
        }
        let n = pts.len() as f64;
        let (sx, sy) = pts.iter().fold((0.0, 0.0), |(x, y), p| (x + p.0, y + p.1));
        let (mx, my) = (sx / n, sy / n);
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let slope_deg = sxy / sxx;
        let alpha_zero = mx - my / slope_deg;
        Some((slope_deg.to_degrees(), alpha_zero))
    }

    /// The moment coefficient at zero lift and the smallest drag coefficient.
    pub fn cm0_cd0(&self, half_width: f64) -> Option<(f64, f64)> {
        let (_, a0) = self.lift_line(half_width)?;
        let cd0 = self.cd.iter().cloned().fold(f64::INFINITY, f64::min);
        Some((self.cm_at(a0)?, cd0))
    }

    /// The angle of attack over the stall angle, as the dissertation plots its polars.
    pub fn alpha_over_stall(&self) -> Vec<f64> {
        let (s, _) = self.stall();
        self.alpha_deg.iter().map(|a| a / s).collect()
    }
}

/// One airfoil's polars at several Reynolds numbers, in increasing order.
#[derive(Clone, Debug, PartialEq)]
pub struct PolarSet {
    pub polars: Vec<Polar>,
}

impl PolarSet {
    /// Orders the polars by Reynolds number; with more than one, each must state a
    /// distinct one.
    pub fn new(mut polars: Vec<Polar>) -> Result<PolarSet, String> {
        if polars.is_empty() {
            return Err("no polar".into());
        }
        if polars.len() > 1 {
            if let Some(p) = polars.iter().find(|p| p.reynolds.is_none()) {
                return Err(format!(
                    "the polar of {} states no Reynolds number, and there are several to choose from",
                    p.airfoil
                ));
            }
            polars.sort_by(|a, b| a.reynolds.unwrap().total_cmp(&b.reynolds.unwrap()));
            if let Some(w) = polars.windows(2).find(|w| w[0].reynolds == w[1].reynolds) {
                return Err(format!(
                    "two polars at Re = {}",
                    w[0].reynolds.unwrap_or_default()
                ));
            }
        }
        Ok(PolarSet { polars })
    }

    /// The polar at Reynolds number `re`: between the two polars that bracket it, each
    /// coefficient linear in ln Re at every angle both cover (the union of their angles);
    /// outside the set's range, the nearest polar. The second value says whether `re` lay
    /// outside.
    pub fn at_reynolds(&self, re: f64) -> (Polar, bool) {
        let p = &self.polars;
        let res: Vec<f64> = p.iter().map(|q| q.reynolds.unwrap_or(re)).collect();
        if p.len() == 1 || re <= res[0] || re >= res[p.len() - 1] {
            let k = if p.len() == 1 || re <= res[0] {
                0
            } else {
                p.len() - 1
            };
            let outside = p.len() > 1 && (re < res[0] || re > res[p.len() - 1]);
            return (p[k].clone(), outside);
        }
        let k = res.partition_point(|&r| r <= re);
        let (a, b) = (&p[k - 1], &p[k]);
        let t = (re.ln() - res[k - 1].ln()) / (res[k].ln() - res[k - 1].ln());
        let lo = a.alpha_deg[0].max(b.alpha_deg[0]);
        let hi = a.alpha_deg[a.alpha_deg.len() - 1].min(b.alpha_deg[b.alpha_deg.len() - 1]);
        let mut alpha: Vec<f64> = a
            .alpha_deg
            .iter()
            .chain(&b.alpha_deg)
            .copied()
            .filter(|x| (lo..=hi).contains(x))
            .collect();
        alpha.sort_by(f64::total_cmp);
        alpha.dedup();
        let blend = |f: fn(&Polar, f64) -> Option<f64>| -> Vec<f64> {
            alpha
                .iter()
                .map(|&x| {
                    let (u, v) = (f(a, x).unwrap_or(0.0), f(b, x).unwrap_or(0.0));
                    u + t * (v - u)
                })
                .collect()
        };
        let (cl, cd, cm) = (
            blend(Polar::cl_at),
            blend(Polar::cd_at),
            blend(Polar::cm_at),
        );
        let columns = vec![
            ("alpha".to_string(), alpha.clone()),
            ("CL".to_string(), cl.clone()),
            ("CD".to_string(), cd.clone()),
            ("CM".to_string(), cm.clone()),
        ];
        let polar = Polar {
            airfoil: a.airfoil.clone(),
            reynolds: Some(re),
            mach: a.mach,
            ncrit: a.ncrit,
            alpha_deg: alpha,
            cl,
            cd,
            cm,
            columns,
        };
        (polar, false)
    }
}
