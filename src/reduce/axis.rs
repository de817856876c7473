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
}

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
        })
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
    /// Distance along the axis from the root of a point's projection.
    pub fn station(&self, x: &Vector3<f64>) -> f64 {
        (x - self.start).dot(&self.e(0))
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
