//! The corrections that make the spanwise loads add up to whole-aircraft reference data
//! (dissertation Section 2.5; docs/method.md, "Slips in the dissertation's equations", states eq. 2.8):
//! - drag and moment, region by region (eqs. 2.5-2.8): the load delta against the reference,
//!   Delta D = D_ref - D_model (2.5), is shared among the regions as their loads are,
//!   Delta d_i = Delta D d_i / D_model (2.6), and within a region over its nodes in the shape
//!   of the chord-weighted coefficients g_n = c_n c_d,n / (c_1 c_d,1) (2.7), scaled so that
//!   the trapezoidal integral over the region is Delta d_i (2.8);
//! - lift, by an incidence-dependent scale factor eta = L_ref / L_VLM on the vortex-lattice
//!   distribution (eqs. 2.9-2.11).
//!
//! Loads per unit span are `weight_n x coefficient_n`: q c_n for lift and drag, q c_n^2 for
//! a section moment. The totals are trapezoidal integrals over the nodes' stations.
//!
//! As eq. 2.6 shares the delta in proportion to the regions' own loads, and eq. 2.7 within a
//! region in proportion to the nodes', every coefficient ends up scaled by the one factor
//! D_ref / D_model at each angle of attack: the regions matter once their increments are
//! weighted otherwise. The equations are implemented as written, region by region.

/// The trapezoidal integral of `per_span` over `stations`.
pub fn trapezoid(stations: &[f64], per_span: &[f64]) -> f64 {
    stations
        .windows(2)
        .zip(per_span.windows(2))
        .map(|(s, f)| 0.5 * (s[1] - s[0]) * (f[0] + f[1]))
        .sum()
}

/// The nodes' coefficients corrected so that the total load matches `reference` (eqs.
/// 2.5-2.8). `regions` are node ranges `[first, last]` covering the span in order, each
/// sharing its last node with the next one's first. Errors when the model's total load is
/// zero, or a region's first node carries none (eq. 2.7 divides by it).
pub fn regional_correction(
    stations: &[f64],
    weight: &[f64],
    coefficient: &[f64],
    regions: &[[usize; 2]],
    reference: f64,
) -> Result<Vec<f64>, String> {
    let n = stations.len();
    if weight.len() != n || coefficient.len() != n {
        return Err("stations, weights and coefficients differ in length".into());
    }
    if regions.is_empty()
        || regions[0][0] != 0
        || regions[regions.len() - 1][1] != n - 1
        || regions.windows(2).any(|w| w[1][0] != w[0][1])
        || regions.iter().any(|r| r[1] <= r[0])
    {
        return Err(
            "regions must cover the nodes in order, each starting where the last ends".into(),
        );
    }
    let load: Vec<f64> = weight.iter().zip(coefficient).map(|(w, c)| w * c).collect();
    let model = trapezoid(stations, &load);
    if model == 0.0 || !model.is_finite() {
        return Err(format!(
            "the model's total load is {model}: nothing to scale"
        ));
    }
    let delta = reference - model; // eq. 2.5
    let mut out = coefficient.to_vec();
    for &[a, b] in regions {
        let (s, l) = (&stations[a..=b], &load[a..=b]);
        let regional = trapezoid(s, l);
        let increment = delta * regional / model; // eq. 2.6
        if regional == 0.0 {
            continue;
        }
        if load[a] == 0.0 {
            return Err(format!(
                "region of nodes {}-{}: its first node carries no load, which eq. 2.7 divides by",
                a + 1,
                b + 1
            ));
        }
        let g: Vec<f64> = l.iter().map(|x| x / load[a]).collect(); // eq. 2.7
                                                                   // Eq. 2.8: the increment per unit span at node n is k g_n, its integral the increment.
        let k = increment / trapezoid(s, &g);
        for (j, node) in (a..=b).enumerate() {
            out[node] = coefficient[node] + k * g[j] / weight[node];
        }
    }
    Ok(out)
}

/// The vortex-lattice lift per unit span `lift` scaled to the reference total (eqs.
/// 2.9-2.11): the factor eta and the scaled distribution.
pub fn lift_scale(
    stations: &[f64],
    lift: &[f64],
    reference: f64,
) -> Result<(f64, Vec<f64>), String> {
    let total = trapezoid(stations, lift); // eq. 2.10
    if total == 0.0 || !total.is_finite() {
        return Err(format!(
            "the lattice's total lift is {total}: no scale factor"
        ));
    }
    let eta = reference / total; // eq. 2.9
    Ok((eta, lift.iter().map(|l| eta * l).collect())) // eq. 2.11
}
