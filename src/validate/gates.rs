//! Pass/fail gates for scripted use (`--require tip=1%,freq=2%,mac=0.9,mass=0.1%`): each
//! node set's validation is held to them, and every check it misses is named.

use super::{MassComparison, ModeComparison, TipComparison};

/// The bounds asked for; a bound not given is not checked.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Requirements {
    /// Largest |error| of any member's tip response (Table 2.1), as a fraction.
    pub tip: Option<f64>,
    /// Largest |error| of any paired frequency (Table 2.3), as a fraction; a built-up mode
    /// with no matching beam mode misses it.
    pub freq: Option<f64>,
    /// Lowest MAC of any pair.
    pub mac: Option<f64>,
    /// Largest |error| of the total mass (Table 2.2), as a fraction.
    pub mass: Option<f64>,
}

impl Requirements {
    /// Reads `key=value` items joined by commas: `tip`, `freq` and `mass` as percentages
    /// (`1%`, `0.5%`), `mac` as a number in (0, 1].
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut r = Requirements::default();
        for item in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let (key, value) = item
                .split_once('=')
                .ok_or_else(|| format!("--require {item:?}: expected key=value, as tip=1%"))?;
            let (key, value) = (key.trim(), value.trim());
            let percent = || -> Result<f64, String> {
                let number = value.strip_suffix('%').ok_or_else(|| {
                    format!("--require {key}={value}: give a percentage, as {key}={value}%")
                })?;
                match number.trim().parse::<f64>() {
                    Ok(p) if p.is_finite() && p >= 0.0 => Ok(p / 100.0),
                    _ => Err(format!(
                        "--require {key}={value}: not a percentage of zero or more"
                    )),
                }
            };
            let slot = match key {
                "tip" => &mut r.tip,
                "freq" => &mut r.freq,
                "mass" => &mut r.mass,
                "mac" => &mut r.mac,
                _ => {
                    return Err(format!(
                        "--require {key}: unknown check; the checks are tip, freq, mac and mass"
                    ))
                }
            };
            if slot.is_some() {
                return Err(format!("--require {key} is given twice"));
            }
            *slot = Some(if key == "mac" {
                match value.parse::<f64>() {
                    Ok(m) if m > 0.0 && m <= 1.0 => m,
                    _ => {
                        return Err(format!(
                            "--require mac={value}: a MAC is a number in (0, 1], as mac=0.9"
                        ))
                    }
                }
            } else {
                percent()?
            });
        }
        if r == Requirements::default() {
            return Err("--require names no check; as tip=1%,freq=2%,mac=0.9".into());
        }
        Ok(r)
    }

    /// The checks one node set misses, each named with the number that missed it. `tips`
    /// holds each member's name beside its tip comparisons.
    pub fn check(
        &self,
        tips: &[(&str, &[TipComparison])],
        mass: &MassComparison,
        modes: &ModeComparison,
    ) -> Vec<String> {
        let mut failed = Vec::new();
        let pct = |x: f64| 100.0 * x;
        if let Some(bound) = self.tip {
            for (member, cases) in tips {
                for t in cases.iter() {
                    if !within(t.error, bound) {
                        failed.push(format!(
                            "tip: member {member}, {}: {:+.2}% (bound {}%)",
                            t.case,
                            pct(t.error),
                            pct(bound)
                        ));
                    }
                }
            }
        }
        if let Some(bound) = self.mass {
            let e = (mass.beam_mass - mass.deck_mass) / mass.deck_mass;
            if !within(e, bound) {
                failed.push(format!("mass: {:+.3}% (bound {}%)", pct(e), pct(bound)));
            }
        }
        if let Some(bound) = self.freq {
            for p in &modes.modes {
                match p.error {
                    Some(e) if e.abs() <= bound => {}
                    Some(e) => failed.push(format!(
                        "freq: built-up mode {} ({:.4} Hz) against beam mode {}: {:+.2}% (bound {}%)",
                        p.mode,
                        p.built_up_hz,
                        p.beam_mode.unwrap_or(0),
                        pct(e),
                        pct(bound)
                    )),
                    None => failed.push(format!(
                        "freq: built-up mode {} ({:.4} Hz) has no matching beam mode (best MAC {:.3})",
                        p.mode,
                        p.built_up_hz,
                        p.candidates.first().map_or(0.0, |c| c.mac)
                    )),
                }
            }
        }
        if let Some(bound) = self.mac {
            for p in &modes.modes {
                if !at_least(p.mac, bound) {
                    failed.push(format!(
                        "mac: built-up mode {} paired with beam mode {}: MAC {:.4} (bound {bound})",
                        p.mode,
                        p.beam_mode.map_or("none".into(), |j| j.to_string()),
                        p.mac
                    ));
                }
            }
        }
        failed
    }
}

/// |x| <= bound, false for a NaN: a number that is not one misses every bound.
fn within(x: f64, bound: f64) -> bool {
    x.abs() <= bound
}

/// x >= bound, false for a NaN.
fn at_least(x: f64, bound: f64) -> bool {
    x >= bound
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_percentages_and_a_mac() {
        let r = Requirements::parse("tip=1%, freq=2.5%,mac=0.9").unwrap();
        assert_eq!(r.tip, Some(0.01));
        assert_eq!(r.freq, Some(0.025));
        assert_eq!(r.mac, Some(0.9));
        assert_eq!(r.mass, None);
    }

    #[test]
    fn refuses_what_it_cannot_read() {
        for (bad, says) in [
            ("tip=1", "give a percentage"),
            ("tip=-1%", "zero or more"),
            ("mac=90%", "(0, 1]"),
            ("mac=1.5", "(0, 1]"),
            ("frequency=2%", "unknown check"),
            ("tip=1%,tip=2%", "twice"),
            ("tip", "key=value"),
            ("", "names no check"),
            ("tip=nan%", "zero or more"),
        ] {
            let e = Requirements::parse(bad).unwrap_err();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }
}
