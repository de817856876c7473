//! A straight reference axis with evenly spaced nodes and the local beam frame: e1 along the
//! axis toward the tip, e3 up (basic Z made normal to e1), e2 = e3 x e1 toward the leading
//! edge for a wing along basic Y (docs/architecture.md, the dissertation's B frame).

use nalgebra::{Matrix3, Vector3};

/// A reference axis from `start` (root) to `end` (tip) with `n` nodes, root and tip included.
#[derive(Clone, Debug)]
pub struct ReferenceAxis {
    pub start: Vector3<f64>,
    pub end: Vector3<f64>,
    /// Node positions in basic.
    pub nodes: Vec<Vector3<f64>>,
    /// The local frame: rows e1, e2, e3 in basic.
    pub frame: Matrix3<f64>,
    /// The unit normal of the planes that cut the member into sections and slices: e1 by
    /// default, or the recipe's `cut` (a swept wing's streamwise ribs; docs/method.md,
    /// "Oblique sections"). A point's station is where its plane meets the axis.
    pub cut: Vector3<f64>,
    /// n . e1: exactly 1 for planes normal to the axis, so that stations are then the
    /// projections to the last bit.
    pub cut_along: f64,
}

/// The most a cut may lean from the axis: 60 degrees (|n . e1| >= 0.5). Beyond it a plane
/// through one node reaches far along the span at the section's edges.
const MOST_OBLIQUE: f64 = 0.5;

/// Where a member's reference nodes stand for one node set: `n` evenly spaced, root and tip
/// included, or at explicit stations (distances from the root along the axis, at ribs say).
#[derive(Clone, Debug, PartialEq)]
pub enum Layout {
    Even(usize),
    Stations(Vec<f64>),
}

impl Layout {
    /// How many nodes the layout places.
    pub fn count(&self) -> usize {
        match self {
            Layout::Even(n) => *n,
            Layout::Stations(s) => s.len(),
        }
    }
}

impl From<usize> for Layout {
    fn from(n: usize) -> Layout {
        Layout::Even(n)
    }
}

impl ReferenceAxis {
    pub fn straight(
        start: Vector3<f64>,
        end: Vector3<f64>,
        n: usize,
    ) -> Result<ReferenceAxis, String> {
        ReferenceAxis::new(start, end, &Layout::Even(n))
    }

    /// The axis from `start` to `end` with nodes where `layout` puts them, e3 toward basic Z
    /// (see [`ReferenceAxis::oriented`]).
    pub fn new(
        start: Vector3<f64>,
        end: Vector3<f64>,
        layout: &Layout,
    ) -> Result<ReferenceAxis, String> {
        ReferenceAxis::oriented(start, end, layout, None)
    }

    /// The axis from `start` to `end` with nodes where `layout` puts them. Explicit stations
    /// must increase from the root (0) to the tip (the axis length); the ends are taken as
    /// exact when listed within 1e-3 of the length, which a `chord_fraction` may move. e3 is
    /// `up` made normal to e1: by default basic Z, or basic -X for an axis within 8 degrees
    /// of Z (a fin); a wing spanning along Z names its up (the recipe's `up`), since no
    /// default can know which way it flies.
    pub fn oriented(
        start: Vector3<f64>,
        end: Vector3<f64>,
        layout: &Layout,
        up: Option<Vector3<f64>>,
    ) -> Result<ReferenceAxis, String> {
        let e1 = (end - start)
            .try_normalize(1e-300)
            .ok_or("the axis has no length")?;
        let length = (end - start).norm();
        let stations: Vec<f64> = match layout {
            Layout::Even(n) => {
                if *n < 2 {
                    return Err("a reference axis needs at least two nodes".into());
                }
                (0..*n)
                    .map(|k| length * (k as f64 / (*n - 1) as f64))
                    .collect()
            }
            Layout::Stations(listed) => checked_stations(listed, length)?,
        };
        let up = match up {
            Some(u) => {
                let n = u
                    .try_normalize(1e-300)
                    .filter(|n| n.iter().all(|v| v.is_finite()))
                    .ok_or("`up` must be a finite, non-zero vector")?;
                if n.dot(&e1).abs() > 0.99 {
                    return Err(format!(
                        "`up` [{}, {}, {}] runs within 8 degrees of the axis: it cannot say which way is up",
                        u.x, u.y, u.z
                    ));
                }
                n
            }
            None if e1.z.abs() > 0.99 => Vector3::new(-1.0, 0.0, 0.0),
            None => Vector3::z(),
        };
        let e3 = (up - e1 * up.dot(&e1)).normalize();
        let e2 = e3.cross(&e1);
        let nodes = stations.iter().map(|&s| start + e1 * s).collect();
        Ok(ReferenceAxis {
            start,
            end,
            nodes,
            frame: Matrix3::from_rows(&[e1.transpose(), e2.transpose(), e3.transpose()]),
            cut: e1,
            cut_along: 1.0,
        })
    }

    /// The axis with its sections and slices cut by planes normal to `cut` (None keeps the
    /// planes normal to the axis). The normal is taken pointing toward the tip; one that
    /// leans more than 60 degrees from the axis, or is not a finite, non-zero vector, is
    /// refused.
    pub fn with_cut(mut self, cut: Option<Vector3<f64>>) -> Result<ReferenceAxis, String> {
        let Some(c) = cut else {
            return Ok(self);
        };
        let n = c
            .try_normalize(1e-300)
            .filter(|n| n.iter().all(|v| v.is_finite()))
            .ok_or("`cut` must be a finite, non-zero vector")?;
        let along = n.dot(&self.e(0));
        if along.abs() < MOST_OBLIQUE {
            return Err(format!(
                "`cut` [{}, {}, {}] leans {:.1} degrees from the axis: a section plane may lean at most 60 degrees from normal to it",
                c.x,
                c.y,
                c.z,
                along.abs().min(1.0).acos().to_degrees()
            ));
        }
        self.cut = n * along.signum();
        self.cut_along = along.abs();
        Ok(self)
    }

    /// How far the cut leans from normal to the axis, in degrees (0 for planes normal to it).
    pub fn cut_angle(&self) -> f64 {
        self.cut_along.min(1.0).acos().to_degrees()
    }
    /// Each node's station: its distance from the root along the axis.
    pub fn stations(&self) -> Vec<f64> {
        self.nodes.iter().map(|x| self.station(x)).collect()
    }
    pub fn e(&self, k: usize) -> Vector3<f64> {
        self.frame.row(k).transpose()
    }
    pub fn length(&self) -> f64 {
        (self.end - self.start).norm()
    }
    /// A point's station: the distance from the root along the axis to where the point's
    /// cutting plane meets it, (x - start) . n / (n . e1); with planes normal to the axis,
    /// its projection's.
    pub fn station(&self, x: &Vector3<f64>) -> f64 {
        self.along(&(x - self.start))
    }

    /// How far along the axis `d` carries a point's plane: d . n / (n . e1).
    pub fn along(&self, d: &Vector3<f64>) -> f64 {
        d.dot(&self.cut) / self.cut_along
    }
}

/// Explicit stations checked against an axis of `length`: increasing, at least two, from
/// the root to the tip (each end within 1e-3 of the length, then made exact).
fn checked_stations(listed: &[f64], length: f64) -> Result<Vec<f64>, String> {
    if listed.len() < 2 {
        return Err("explicit stations need at least the root and the tip".into());
    }
    if let Some(w) = listed
        .windows(2)
        .find(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(format!(
            "stations must increase: {} is followed by {}",
            w[0], w[1]
        ));
    }
    let tol = 1e-3 * length;
    let (first, last) = (listed[0], listed[listed.len() - 1]);
    if first.abs() > tol || (last - length).abs() > tol {
        return Err(format!(
            "stations must run from the root (0) to the tip ({length:.6} from the root), not from {first} to {last}"
        ));
    }
    let mut s = listed.to_vec();
    let n = s.len();
    (s[0], s[n - 1]) = (0.0, length);
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cut along basic Y on an axis swept 30 degrees: every point of the plane y = y0 has
    /// the station where that plane meets the axis, y0 / cos 30 (and planes normal to the
    /// axis give a point its projection's).
    #[test]
    fn a_point_stands_where_its_plane_meets_the_axis() {
        let (s, c) = 30f64.to_radians().sin_cos();
        let end = Vector3::new(2000.0 * s, 2000.0 * c, 0.0);
        let normal = ReferenceAxis::straight(Vector3::zeros(), end, 5).unwrap();
        let cut = normal.clone().with_cut(Some(Vector3::y() * 3.0)).unwrap();
        assert!((cut.cut_angle() - 30.0).abs() < 1e-9);
        for p in [
            Vector3::new(-115.0, 500.0, 40.0),
            Vector3::new(300.0, 500.0, -50.0),
        ] {
            assert!((cut.station(&p) - 500.0 / c).abs() < 1e-9);
            assert!((normal.station(&p) - p.dot(&normal.e(0))).abs() < 1e-9);
        }
        // The nodes keep their stations, and a cut given toward the root is turned.
        let back = normal.clone().with_cut(Some(-Vector3::y())).unwrap();
        for (a, b) in back.stations().iter().zip(normal.stations()) {
            assert!((a - b).abs() < 1e-9);
        }
        assert!(back.cut.dot(&back.e(0)) > 0.0);
    }

    #[test]
    fn a_cut_leaning_past_60_degrees_or_of_no_direction_is_refused() {
        let axis = ReferenceAxis::straight(Vector3::zeros(), Vector3::x() * 10.0, 3).unwrap();
        let e = axis
            .clone()
            .with_cut(Some(Vector3::new(1.0, 2.0, 0.0)))
            .unwrap_err();
        assert!(e.contains("leans 63.4 degrees"), "{e}");
        for bad in [Vector3::zeros(), Vector3::new(f64::NAN, 1.0, 0.0)] {
            let e = axis.clone().with_cut(Some(bad)).unwrap_err();
            assert!(e.contains("finite, non-zero"), "{e}");
        }
        assert!(axis.with_cut(Some(Vector3::new(1.0, 1.0, 0.0))).is_ok());
    }
}
