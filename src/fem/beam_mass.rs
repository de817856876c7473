//! Where a CBEAM's mass lies in its section. PBEAM puts the structural mass on the neutral
//! axis (N1, N2) and the non-structural mass at its own centre of gravity (M1, M2), with a
//! mass moment of inertia NSI per length about it; PBEAML puts the structural mass at the
//! shape's centroid, off the shear centre that the element axis runs through. All offsets
//! are (y, z) in element axes at ends A and B (QRG PBEAM and PBEAML).

use super::section;
use crate::bdf::cards::line::{Pbeam, Pbeaml};

/// A CBEAM property's mass per length, split by where it lies.
#[derive(Clone, Debug, PartialEq)]
pub struct BeamMass {
    /// (x/XB, rho A) and (x/XB, NSM) at the stations.
    pub structural: Vec<(f64, f64)>,
    pub nonstructural: Vec<(f64, f64)>,
    /// Centres of gravity (y, z) of each at ends A and B.
    pub structural_at: [[f64; 2]; 2],
    pub nonstructural_at: [[f64; 2]; 2],
    /// NSI at ends A and B: mass moment of inertia per length about the element x axis
    /// through the non-structural mass's centre.
    pub nsi: [f64; 2],
}

impl BeamMass {
    /// Whether any mass lies off the element axis or turns with it.
    pub fn off_axis(&self) -> bool {
        let zero = |p: &[[f64; 2]; 2]| p.iter().flatten().all(|v| *v == 0.0);
        !zero(&self.structural_at) || !zero(&self.nonstructural_at) || self.nsi != [0.0; 2]
    }
}

/// Closes a one-station list at end B.
fn to_end_b(mut st: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if st.len() == 1 {
        st.push((1.0, st[0].1));
    }
    st
}

/// A PBEAM of density `rho`.
pub fn of_pbeam(rho: f64, p: &Pbeam) -> BeamMass {
    let t = &p.tail;
    BeamMass {
        structural: to_end_b(p.stations.iter().map(|s| (s.x_xb, rho * s.a)).collect()),
        nonstructural: to_end_b(p.stations.iter().map(|s| (s.x_xb, s.nsm)).collect()),
        // N1(A) N2(A) N1(B) N2(B), M1(A) M2(A) M1(B) M2(B), NSI(A) NSI(B).
        structural_at: [[t[12], t[13]], [t[14], t[15]]],
        nonstructural_at: [[t[8], t[9]], [t[10], t[11]]],
        nsi: [t[4], t[5]],
    }
}

/// A PBEAML of density `rho`: its non-structural mass on the element axis, the card having
/// no place for another.
pub fn of_pbeaml(rho: f64, p: &Pbeaml) -> Result<BeamMass, String> {
    let mut structural = Vec::new();
    for s in &p.stations {
        structural.push((s.x_xb, rho * section::area(&p.kind, &s.dims)?));
    }
    let ends = [&p.stations[0], &p.stations[p.stations.len() - 1]];
    let at = |k: usize| section::neutral_axis(&p.kind, &ends[k].dims);
    Ok(BeamMass {
        structural: to_end_b(structural),
        nonstructural: to_end_b(p.stations.iter().map(|s| (s.x_xb, s.nsm)).collect()),
        structural_at: [at(0)?, at(1)?],
        nonstructural_at: [[0.0; 2]; 2],
        nsi: [0.0; 2],
    })
}
