//! Steady strip loads at the beam's nodes (issue 6): the steady part of the dissertation's
//! eq. 2.4 / 3.17 (no motion, no inflow) with each node's coefficients, and the loads moved
//! from the aerodynamic centre (the quarter chord) to the reference axis (eq. 3.18, with
//! the correction of docs/method.md, "Slips in the dissertation's equations": the
//! moment's first term is m_ac).
//!
//! With b the semichord and q = rho V^2 / 2: l_ac = rho b V^2 c_l = q c c_l,
//! m_ac = 2 rho b^2 V^2 c_m0 = q c^2 c_m0, d_ac = rho b V^2 c_d = q c c_d; at the reference
//! axis, d aft of the mid-chord, l_ra = l_ac, d_ra = d_ac, m_ra = m_ac + (b/2 + d) l_ac
//! (nose up positive).

use super::correction::trapezoid;

/// One node's section: chord, where the reference axis is (aft of the mid-chord), and its
/// coefficients at the flight condition (lift at the local angle of attack, drag, and the
/// moment about the quarter chord).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripSection {
    pub chord: f64,
    pub axis_aft_of_midchord: f64,
    pub cl: f64,
    pub cd: f64,
    pub cm_ac: f64,
}

/// Loads per unit span at the reference axis, in the section's aerodynamic frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripLoad {
    pub lift: f64,
    pub drag: f64,
    pub moment: f64,
}

/// The steady strip loads at dynamic pressure `q` (eqs. 3.17-3.18, steady part).
pub fn steady_loads(sections: &[StripSection], q: f64) -> Vec<StripLoad> {
    sections
        .iter()
        .map(|s| {
            let b = 0.5 * s.chord;
            let l_ac = q * s.chord * s.cl;
            let m_ac = q * s.chord * s.chord * s.cm_ac;
            StripLoad {
                lift: l_ac,
                drag: q * s.chord * s.cd,
                moment: m_ac + (0.5 * b + s.axis_aft_of_midchord) * l_ac,
            }
        })
        .collect()
}

/// Totals over the span: lift, drag and the moment about the reference axis, by the
/// trapezoidal rule over the nodes' `stations`.
pub fn totals(stations: &[f64], loads: &[StripLoad]) -> StripLoad {
    let of =
        |f: fn(&StripLoad) -> f64| trapezoid(stations, &loads.iter().map(f).collect::<Vec<_>>());
    StripLoad {
        lift: of(|l| l.lift),
        drag: of(|l| l.drag),
        moment: of(|l| l.moment),
    }
}
