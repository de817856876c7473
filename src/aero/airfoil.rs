//! Airfoil coordinates (issue 6): Selig and Lednicer `.dat` files, NACA 4-digit sections,
//! normalisation to unit chord, the leading and trailing edges, and the thickness and camber
//! lines.

use std::path::Path;

/// An airfoil as one loop of points, Selig order: from the trailing edge over the upper
/// surface to the leading edge and back under the lower surface.
#[derive(Clone, Debug, PartialEq)]
pub struct Airfoil {
    pub name: String,
    pub points: Vec<[f64; 2]>,
}

/// Reads a Selig or a Lednicer file; errors name the file and line.
pub fn read_dat(path: &Path) -> Result<Airfoil, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse_dat(&text).map_err(|e| format!("{}:{e}", path.display()))
}

/// Parses a `.dat` airfoil: a name line, then either coordinate pairs in Selig order, or
/// Lednicer's two point counts followed by the upper surface and the lower surface, each
/// from the leading edge to the trailing edge.
pub fn parse_dat(text: &str) -> Result<Airfoil, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, name) = lines.next().ok_or("1: the file is empty")?;
    let mut rows: Vec<(usize, [f64; 2])> = Vec::new();
    for (i, l) in lines {
        let v: Vec<&str> = l.split_whitespace().collect();
        let pair = match v.as_slice() {
            [x, y] => (x.parse::<f64>(), y.parse::<f64>()),
            _ => {
                return Err(format!(
                    "{}: expected two numbers, found '{}'",
                    i + 1,
                    l.trim()
                ))
            }
        };
        match pair {
            (Ok(x), Ok(y)) if x.is_finite() && y.is_finite() => rows.push((i + 1, [x, y])),
            _ => {
                return Err(format!(
                    "{}: '{}' is not a pair of numbers",
                    i + 1,
                    l.trim()
                ))
            }
        }
    }
    if rows.is_empty() {
        return Err("2: no coordinates".into());
    }
    // Lednicer: the first pair counts the points of each surface (both > 1, whole numbers).
    let [nu, nl] = rows[0].1;
    let lednicer = nu > 1.5 && nl > 1.5 && nu.fract() == 0.0 && nl.fract() == 0.0;
    let points = if lednicer {
        let (nu, nl) = (nu as usize, nl as usize);
        if rows.len() - 1 != nu + nl {
            return Err(format!(
                "{}: Lednicer counts {nu} + {nl} points, the file holds {}",
                rows[0].0,
                rows.len() - 1
            ));
        }
        let upper: Vec<[f64; 2]> = rows[1..=nu].iter().map(|r| r.1).collect();
        let lower: Vec<[f64; 2]> = rows[nu + 1..].iter().map(|r| r.1).collect();
        // To Selig order: the upper surface reversed, then the lower without the shared
        // leading edge.
        let mut p: Vec<[f64; 2]> = upper.into_iter().rev().collect();
        let skip = usize::from(lower.first() == p.last());
        p.extend(lower.into_iter().skip(skip));
        p
    } else {
        rows.into_iter().map(|r| r.1).collect()
    };
    if points.len() < 5 {
        return Err(format!(
            "{} points are too few for an airfoil",
            points.len()
        ));
    }
    Ok(Airfoil {
        name: name.trim().to_string(),
        points,
    })
}

/// A NACA 4-digit section (`"2412"`) with `n` points per surface, cosine spaced, in Selig
/// order, with the closed trailing edge (the -0.1036 coefficient). Abbott & von Doenhoff,
/// Theory of Wing Sections, section 6.4: thickness
/// y_t = 5 t (0.2969 sqrt x - 0.1260 x - 0.3516 x^2 + 0.2843 x^3 - 0.1036 x^4), camber
/// y_c = m/p^2 (2 p x - x^2) ahead of p and m/(1-p)^2 (1 - 2p + 2 p x - x^2) behind, the
/// thickness laid off normal to the camber line.
pub fn naca4(digits: &str, n: usize) -> Result<Airfoil, String> {
    let section = Naca4::parse(digits, n)?;
    let (t, camber) = (section.t, |x| section.camber(x));
    let half_t = |x: f64| {
        5.0 * t
            * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x.powi(3)
                - 0.1036 * x.powi(4))
    };
    let xs: Vec<f64> = (0..=n)
        .map(|k| 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos()))
        .collect();
    let surface = |sign: f64, x: f64| {
        let (yc, slope) = camber(x);
        let th = slope.atan();
        let yt = half_t(x);
        [x - sign * yt * th.sin(), yc + sign * yt * th.cos()]
    };
    let mut points: Vec<[f64; 2]> = xs.iter().rev().map(|&x| surface(1.0, x)).collect();
    points.extend(xs.iter().skip(1).map(|&x| surface(-1.0, x)));
    Ok(Airfoil {
        name: format!("NACA {digits}"),
        points,
    })
}

/// A NACA 4-digit section's own mean line (the formula, not the mean of its surfaces), at
/// `n` + 1 cosine-spaced stations: what thin-airfoil theory takes.
pub fn naca4_mean_line(digits: &str, n: usize) -> Result<CamberLine, String> {
    let c = Naca4::parse(digits, n)?;
    let x: Vec<f64> = (0..=n)
        .map(|k| 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos()))
        .collect();
    let z = x.iter().map(|&x| c.camber(x).0).collect();
    Ok(CamberLine { x, z })
}

/// A NACA 4-digit designation: maximum camber m and its position p, thickness t, all as
/// fractions of the chord.
struct Naca4 {
    m: f64,
    p: f64,
    t: f64,
}

impl Naca4 {
    fn parse(digits: &str, n: usize) -> Result<Naca4, String> {
        let d: Vec<u32> = digits.chars().filter_map(|c| c.to_digit(10)).collect();
        if d.len() != 4 || digits.trim().len() != 4 || n < 3 {
            return Err(format!("'{digits}' is not a NACA 4-digit designation"));
        }
        let (m, p, t) = (
            d[0] as f64 / 100.0,
            d[1] as f64 / 10.0,
            (d[2] * 10 + d[3]) as f64 / 100.0,
        );
        if t == 0.0 || (m > 0.0 && p == 0.0) {
            return Err(format!(
                "NACA {digits}: no thickness, or camber without its position"
            ));
        }
        Ok(Naca4 { m, p, t })
    }

    /// The mean line's height and slope at x.
    fn camber(&self, x: f64) -> (f64, f64) {
        let (m, p) = (self.m, self.p);
        if m == 0.0 {
            (0.0, 0.0)
        } else if x < p {
            (
                m / (p * p) * (2.0 * p * x - x * x),
                2.0 * m / (p * p) * (p - x),
            )
        } else {
            (
                m / ((1.0 - p) * (1.0 - p)) * (1.0 - 2.0 * p + 2.0 * p * x - x * x),
                2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x),
            )
        }
    }
}

impl Airfoil {
    /// The leading edge: the point furthest from the trailing edge (the mean of the loop's
    /// first and last points), the geometric definition XFOIL uses.
    pub fn leading_edge(&self) -> [f64; 2] {
        let te = self.trailing_edge();
        *self
            .points
            .iter()
            .max_by(|a, b| dist(a, &te).total_cmp(&dist(b, &te)))
            .expect("five points at least")
    }
    pub fn trailing_edge(&self) -> [f64; 2] {
        let (a, b) = (self.points[0], self.points[self.points.len() - 1]);
        [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
    }
    pub fn chord(&self) -> f64 {
        dist(&self.leading_edge(), &self.trailing_edge())
    }

    /// The airfoil moved, turned and scaled so that its leading edge is at (0, 0) and its
    /// trailing edge at (1, 0); and the angle it was turned by (radians, nose up positive:
    /// its twist as given).
    pub fn normalised(&self) -> (Airfoil, f64) {
        let (le, te) = (self.leading_edge(), self.trailing_edge());
        let (dx, dy) = (te[0] - le[0], te[1] - le[1]);
        let c = (dx * dx + dy * dy).sqrt();
        let (cos, sin) = (dx / c, dy / c);
        let points = self
            .points
            .iter()
            .map(|p| {
                let (x, y) = (p[0] - le[0], p[1] - le[1]);
                [(x * cos + y * sin) / c, (-x * sin + y * cos) / c]
            })
            .collect();
        (
            Airfoil {
                name: self.name.clone(),
                points,
            },
            // The chord pointed down toward the trailing edge is a nose-up twist.
            -dy.atan2(dx),
        )
    }

    /// The upper and lower surfaces of the normalised airfoil, each from the leading edge,
    /// as (x, y) in increasing x.
    fn surfaces(&self) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
        let k = (0..self.points.len())
            .min_by(|&i, &j| self.points[i][0].total_cmp(&self.points[j][0]))
            .expect("points");
        let upper: Vec<[f64; 2]> = self.points[..=k].iter().rev().copied().collect();
        let lower: Vec<[f64; 2]> = self.points[k..].to_vec();
        (upper, lower)
    }

    /// Thickness and camber at stations `x` of an airfoil given on a unit chord along x
    /// (normalise it first if it is not: [`Airfoil::normalised`] takes the geometric leading
    /// edge, as XFOIL does, which on a cambered NACA section lies slightly off its mean line's
    /// nose), from its upper and lower surfaces at the same x (y_u - y_l and their mean).
    pub fn thickness_camber(&self, x: &[f64]) -> Vec<(f64, f64)> {
        let (upper, lower) = self.surfaces();
        x.iter()
            .map(|&xi| {
                let (yu, yl) = (interp(&upper, xi), interp(&lower, xi));
                (yu - yl, 0.5 * (yu + yl))
            })
            .collect()
    }

    /// The mean line sampled at `n` + 1 cosine-spaced stations (finer at both edges), for a
    /// lattice's camber.
    pub fn camber_line(&self, n: usize) -> CamberLine {
        let x: Vec<f64> = (0..=n)
            .map(|k| 0.5 * (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos()))
            .collect();
        let z = self.thickness_camber(&x).iter().map(|tc| tc.1).collect();
        CamberLine { x, z }
    }

    /// The largest thickness (fraction of the chord) and where it is, over 1000 stations.
    pub fn max_thickness(&self) -> (f64, f64) {
        let xs: Vec<f64> = (1..1000).map(|k| k as f64 / 1000.0).collect();
        let tc = self.thickness_camber(&xs);
        let k = (0..xs.len())
            .max_by(|&i, &j| tc[i].0.total_cmp(&tc[j].0))
            .expect("stations");
        (tc[k].0, xs[k])
    }

    /// The airfoil as a Selig file: its name, then the loop.
    pub fn to_selig(&self) -> String {
        let mut s = format!("{}\n", self.name);
        for p in &self.points {
            s += &format!("{:.8} {:.8}\n", p[0], p[1]);
        }
        s
    }
}

/// A mean line on a unit chord: z at stations x from the leading edge (0) to the trailing
/// edge (1), both as fractions of the chord.
#[derive(Clone, Debug, PartialEq)]
pub struct CamberLine {
    pub x: Vec<f64>,
    pub z: Vec<f64>,
}

impl CamberLine {
    /// The flat mean line of a symmetric section.
    pub fn flat() -> CamberLine {
        CamberLine {
            x: vec![0.0, 1.0],
            z: vec![0.0, 0.0],
        }
    }

    /// dz/dx at x: the slope of the sampled segment that holds x.
    pub fn slope(&self, x: f64) -> f64 {
        let n = self.x.len();
        let k = self.x.partition_point(|&xi| xi < x).clamp(1, n - 1);
        (self.z[k] - self.z[k - 1]) / (self.x[k] - self.x[k - 1])
    }
}

fn dist(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// y at x along a surface given by points of increasing x (linear; the end values beyond).
fn interp(s: &[[f64; 2]], x: f64) -> f64 {
    let k = s.partition_point(|p| p[0] < x);
    if k == 0 {
        return s[0][1];
    }
    if k >= s.len() {
        return s[s.len() - 1][1];
    }
    let (a, b) = (s[k - 1], s[k]);
    if b[0] == a[0] {
        return b[1];
    }
    a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1])
}
