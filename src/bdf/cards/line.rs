//! Line elements and their properties: CBAR, CBEAM, CROD, CONROD, BAROR, BEAMOR, PBAR,
//! PBARL, PBEAM, PBEAML, PROD.

use super::fields::field_number;
use super::{pad_to, Card, CardResult, Components, FieldError, Fields, IntOrReal, Out};

/// The orientation of a bar's or beam's v axis: a vector (in GA's displacement frame, per
/// OFFT) or a third grid G0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BarOrientation {
    Vector([f64; 3]),
    G0(u32),
}

fn bar_orientation(f: &Fields, i: usize) -> CardResult<Option<BarOrientation>> {
    match f.int_or_real_opt(i, "X1/G0")? {
        None if f.is_blank(i + 1) && f.is_blank(i + 2) => Ok(None),
        None | Some(IntOrReal::Real(_)) => Ok(Some(BarOrientation::Vector([
            f.real_or(i, "X1", 0.0)?,
            f.real_or(i + 1, "X2", 0.0)?,
            f.real_or(i + 2, "X3", 0.0)?,
        ]))),
        Some(IntOrReal::Int(_)) => Ok(Some(BarOrientation::G0(f.id(i, "G0")?))),
    }
}

fn orientation_out(o: &Option<BarOrientation>) -> [Out; 3] {
    match o {
        None => [Out::Blank, Out::Blank, Out::Blank],
        Some(BarOrientation::G0(g)) => [Out::id(*g), Out::Blank, Out::Blank],
        Some(BarOrientation::Vector(v)) => [Out::Real(v[0]), Out::Real(v[1]), Out::Real(v[2])],
    }
}

fn reals(f: &Fields, start: usize, names: &[&str]) -> CardResult<Vec<f64>> {
    names
        .iter()
        .enumerate()
        .map(|(k, n)| f.real_or(start + k, n, 0.0))
        .collect()
}

fn offsets(f: &Fields, start: usize) -> CardResult<([f64; 3], [f64; 3])> {
    let w = reals(f, start, &["W1A", "W2A", "W3A", "W1B", "W2B", "W3B"])?;
    Ok(([w[0], w[1], w[2]], [w[3], w[4], w[5]]))
}

/// CBAR: a simple beam (no warping, constant section).
///
/// | 1    | 2   | 3   | 4   | 5   | 6     | 7   | 8   | 9    |
/// |------|-----|-----|-----|-----|-------|-----|-----|------|
/// | CBAR | EID | PID | GA  | GB  | X1/G0 | X2  | X3  | OFFT |
/// |      | PA  | PB  | W1A | W2A | W3A   | W1B | W2B | W3B  |
///
/// PID and the orientation default to the BAROR entry; PID then to EID; OFFT to GGG.
/// PA/PB are pin flags (components released at each end).
#[derive(Clone, Debug, PartialEq)]
pub struct Cbar {
    pub eid: u32,
    pub pid: Option<u32>,
    pub ga: u32,
    pub gb: u32,
    pub orientation: Option<BarOrientation>,
    pub offt: Option<String>,
    pub pa: Components,
    pub pb: Components,
    pub wa: [f64; 3],
    pub wb: [f64; 3],
}

impl Card for Cbar {
    fn parse(f: &Fields) -> CardResult<Self> {
        let (wa, wb) = offsets(f, 11)?;
        Ok(Cbar {
            eid: f.id(1, "EID")?,
            pid: f.id_opt(2, "PID")?,
            ga: f.id(3, "GA")?,
            gb: f.id(4, "GB")?,
            orientation: bar_orientation(f, 5)?,
            offt: if f.is_blank(8) {
                None
            } else {
                Some(f.text(8, "OFFT")?)
            },
            pa: f.components_or_zero(9, "PA")?,
            pb: f.components_or_zero(10, "PB")?,
            wa,
            wb,
        })
    }
    fn card_name(&self) -> &'static str {
        "CBAR"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![
            Out::id(self.eid),
            Out::opt_int(self.pid),
            Out::id(self.ga),
            Out::id(self.gb),
        ];
        o.extend(orientation_out(&self.orientation));
        o.push(self.offt.as_deref().map_or(Out::Blank, Out::text));
        if !self.pa.is_empty() || !self.pb.is_empty() || self.wa != [0.0; 3] || self.wb != [0.0; 3]
        {
            o.push(Out::components(self.pa));
            o.push(Out::components(self.pb));
            o.extend(self.wa.iter().chain(&self.wb).map(|&w| Out::Real(w)));
        }
        o
    }
}

/// OFFT or BIT in field 9 of CBEAM.
#[derive(Clone, Debug, PartialEq)]
pub enum OfftOrBit {
    Offt(String),
    Bit(f64),
}

/// CBEAM: a beam with tapering, warping and shear-centre offsets.
///
/// | 1     | 2   | 3   | 4   | 5   | 6     | 7   | 8   | 9        |
/// |-------|-----|-----|-----|-----|-------|-----|-----|----------|
/// | CBEAM | EID | PID | GA  | GB  | X1/G0 | X2  | X3  | OFFT/BIT |
/// |       | PA  | PB  | W1A | W2A | W3A   | W1B | W2B | W3B      |
/// |       | SA  | SB  |     |     |       |     |     |          |
///
/// PID and orientation default to BEAMOR, then PID to EID. SA/SB are scalar points for warping.
#[derive(Clone, Debug, PartialEq)]
pub struct Cbeam {
    pub eid: u32,
    pub pid: Option<u32>,
    pub ga: u32,
    pub gb: u32,
    pub orientation: Option<BarOrientation>,
    pub offt_bit: Option<OfftOrBit>,
    pub pa: Components,
    pub pb: Components,
    pub wa: [f64; 3],
    pub wb: [f64; 3],
    pub sa: Option<u32>,
    pub sb: Option<u32>,
}

impl Card for Cbeam {
    fn parse(f: &Fields) -> CardResult<Self> {
        let (wa, wb) = offsets(f, 11)?;
        let offt_bit = match f.int_or_real_opt(8, "OFFT/BIT") {
            Ok(Some(IntOrReal::Real(b))) => Some(OfftOrBit::Bit(b)),
            Ok(None) => None,
            _ => Some(OfftOrBit::Offt(f.text(8, "OFFT")?)),
        };
        Ok(Cbeam {
            eid: f.id(1, "EID")?,
            pid: f.id_opt(2, "PID")?,
            ga: f.id(3, "GA")?,
            gb: f.id(4, "GB")?,
            orientation: bar_orientation(f, 5)?,
            offt_bit,
            pa: f.components_or_zero(9, "PA")?,
            pb: f.components_or_zero(10, "PB")?,
            wa,
            wb,
            sa: f.id_opt(17, "SA")?,
            sb: f.id_opt(18, "SB")?,
        })
    }
    fn card_name(&self) -> &'static str {
        "CBEAM"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![
            Out::id(self.eid),
            Out::opt_int(self.pid),
            Out::id(self.ga),
            Out::id(self.gb),
        ];
        o.extend(orientation_out(&self.orientation));
        o.push(match &self.offt_bit {
            None => Out::Blank,
            Some(OfftOrBit::Offt(s)) => Out::text(s),
            Some(OfftOrBit::Bit(b)) => Out::Real(*b),
        });
        o.push(Out::components(self.pa));
        o.push(Out::components(self.pb));
        o.extend(self.wa.iter().chain(&self.wb).map(|&w| Out::Real(w)));
        if self.sa.is_some() || self.sb.is_some() {
            o.push(Out::opt_int(self.sa));
            o.push(Out::opt_int(self.sb));
        }
        o
    }
}

/// BAROR (and BEAMOR): defaults for CBAR (CBEAM) PID, orientation and OFFT.
///
/// | 1     | 2 | 3   | 4 | 5 | 6     | 7  | 8  | 9    |
/// |-------|---|-----|---|---|-------|----|----|------|
/// | BAROR |   | PID |   |   | X1/G0 | X2 | X3 | OFFT |
#[derive(Clone, Debug, PartialEq, Default)]
pub struct BarOr {
    pub beam: bool,
    pub pid: Option<u32>,
    pub orientation: Option<BarOrientation>,
    pub offt: Option<String>,
}

impl Card for BarOr {
    fn parse(f: &Fields) -> CardResult<Self> {
        Ok(BarOr {
            beam: f.raw(0) == "BEAMOR",
            pid: f.id_opt(2, "PID")?,
            orientation: bar_orientation(f, 5)?,
            offt: if f.is_blank(8) {
                None
            } else {
                Some(f.text(8, "OFFT")?)
            },
        })
    }
    fn card_name(&self) -> &'static str {
        if self.beam {
            "BEAMOR"
        } else {
            "BAROR"
        }
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::Blank, Out::opt_int(self.pid), Out::Blank, Out::Blank];
        o.extend(orientation_out(&self.orientation));
        o.push(self.offt.as_deref().map_or(Out::Blank, Out::text));
        o
    }
}

/// CROD: a tension-compression-torsion rod.
///
/// | 1    | 2   | 3   | 4  | 5  |
/// |------|-----|-----|----|----|
/// | CROD | EID | PID | G1 | G2 |
#[derive(Clone, Debug, PartialEq)]
pub struct Crod {
    pub eid: u32,
    pub pid: u32,
    pub nodes: [u32; 2],
}

impl Card for Crod {
    fn parse(f: &Fields) -> CardResult<Self> {
        let eid = f.id(1, "EID")?;
        Ok(Crod {
            eid,
            pid: f.id_opt(2, "PID")?.unwrap_or(eid),
            nodes: [f.id(3, "G1")?, f.id(4, "G2")?],
        })
    }
    fn card_name(&self) -> &'static str {
        "CROD"
    }
    fn to_fields(&self) -> Vec<Out> {
        vec![
            Out::id(self.eid),
            Out::id(self.pid),
            Out::id(self.nodes[0]),
            Out::id(self.nodes[1]),
        ]
    }
}

/// CONROD: a rod with its properties on the element.
///
/// | 1      | 2   | 3  | 4  | 5   | 6 | 7 | 8 | 9   |
/// |--------|-----|----|----|-----|---|---|---|-----|
/// | CONROD | EID | G1 | G2 | MID | A | J | C | NSM |
#[derive(Clone, Debug, PartialEq)]
pub struct Conrod {
    pub eid: u32,
    pub nodes: [u32; 2],
    pub mid: u32,
    pub a: f64,
    pub j: f64,
    pub c: f64,
    pub nsm: f64,
}

impl Card for Conrod {
    fn parse(f: &Fields) -> CardResult<Self> {
        Ok(Conrod {
            eid: f.id(1, "EID")?,
            nodes: [f.id(2, "G1")?, f.id(3, "G2")?],
            mid: f.id(4, "MID")?,
            a: f.real_or(5, "A", 0.0)?,
            j: f.real_or(6, "J", 0.0)?,
            c: f.real_or(7, "C", 0.0)?,
            nsm: f.real_or(8, "NSM", 0.0)?,
        })
    }
    fn card_name(&self) -> &'static str {
        "CONROD"
    }
    fn to_fields(&self) -> Vec<Out> {
        vec![
            Out::id(self.eid),
            Out::id(self.nodes[0]),
            Out::id(self.nodes[1]),
            Out::id(self.mid),
            Out::Real(self.a),
            Out::Real(self.j),
            Out::Real(self.c),
            Out::Real(self.nsm),
        ]
    }
}

/// PROD: a rod property.
///
/// | 1    | 2   | 3   | 4 | 5 | 6 | 7   |
/// |------|-----|-----|---|---|---|-----|
/// | PROD | PID | MID | A | J | C | NSM |
#[derive(Clone, Debug, PartialEq)]
pub struct Prod {
    pub pid: u32,
    pub mid: u32,
    pub a: f64,
    pub j: f64,
    pub c: f64,
    pub nsm: f64,
}

impl Card for Prod {
    fn parse(f: &Fields) -> CardResult<Self> {
        Ok(Prod {
            pid: f.id(1, "PID")?,
            mid: f.id(2, "MID")?,
            a: f.real(3, "A")?,
            j: f.real_or(4, "J", 0.0)?,
            c: f.real_or(5, "C", 0.0)?,
            nsm: f.real_or(6, "NSM", 0.0)?,
        })
    }
    fn card_name(&self) -> &'static str {
        "PROD"
    }
    fn to_fields(&self) -> Vec<Out> {
        vec![
            Out::id(self.pid),
            Out::id(self.mid),
            Out::Real(self.a),
            Out::Real(self.j),
            Out::Real(self.c),
            Out::Real(self.nsm),
        ]
    }
}

/// PBAR: a bar property by section constants.
///
/// | 1    | 2   | 3   | 4  | 5  | 6  | 7  | 8   | 9  |
/// |------|-----|-----|----|----|----|----|-----|----|
/// | PBAR | PID | MID | A  | I1 | I2 | J  | NSM |    |
/// |      | C1  | C2  | D1 | D2 | E1 | E2 | F1  | F2 |
/// |      | K1  | K2  | I12|    |    |    |     |    |
///
/// K1, K2 blank: shear flexibility ignored (infinite shear stiffness).
#[derive(Clone, Debug, PartialEq)]
pub struct Pbar {
    pub pid: u32,
    pub mid: u32,
    pub a: f64,
    pub i1: f64,
    pub i2: f64,
    pub j: f64,
    pub nsm: f64,
    /// Stress recovery points C, D, E, F as (y, z) pairs.
    pub recovery: [f64; 8],
    pub k1: Option<f64>,
    pub k2: Option<f64>,
    pub i12: f64,
}

impl Card for Pbar {
    fn parse(f: &Fields) -> CardResult<Self> {
        let r = reals(f, 9, &["C1", "C2", "D1", "D2", "E1", "E2", "F1", "F2"])?;
        let mut recovery = [0.0; 8];
        recovery.copy_from_slice(&r);
        Ok(Pbar {
            pid: f.id(1, "PID")?,
            mid: f.id(2, "MID")?,
            a: f.real_or(3, "A", 0.0)?,
            i1: f.real_or(4, "I1", 0.0)?,
            i2: f.real_or(5, "I2", 0.0)?,
            j: f.real_or(6, "J", 0.0)?,
            nsm: f.real_or(7, "NSM", 0.0)?,
            recovery,
            k1: f.real_opt(17, "K1")?,
            k2: f.real_opt(18, "K2")?,
            i12: f.real_or(19, "I12", 0.0)?,
        })
    }
    fn card_name(&self) -> &'static str {
        "PBAR"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![
            Out::id(self.pid),
            Out::id(self.mid),
            Out::Real(self.a),
            Out::Real(self.i1),
            Out::Real(self.i2),
            Out::Real(self.j),
            Out::Real(self.nsm),
            Out::Blank,
        ];
        o.extend(self.recovery.iter().map(|&v| Out::Real(v)));
        o.extend([
            Out::opt_real(self.k1),
            Out::opt_real(self.k2),
            Out::Real(self.i12),
        ]);
        o
    }
}

/// The number of dimensions of each PBARL/PBEAML section type (QRG, PBARL remarks).
pub fn section_dimensions(kind: &str) -> Option<usize> {
    Some(match kind {
        "ROD" => 1,
        "TUBE" | "TUBE2" | "BAR" => 2,
        "HEXA" => 3,
        "CHAN" | "T" | "BOX" | "CROSS" | "H" | "T1" | "I1" | "CHAN1" | "Z" | "CHAN2" | "T2"
        | "HAT" | "L" => 4,
        "HAT1" => 5,
        "I" | "BOX1" => 6,
        "DBOX" => 10,
        _ => return None,
    })
}

fn section_type(f: &Fields, i: usize) -> CardResult<(String, usize)> {
    let kind = f.text(i, "TYPE")?;
    match section_dimensions(&kind) {
        Some(n) => Ok((kind, n)),
        None => Err(FieldError {
            index: i,
            message: format!(
                "field {} (TYPE): unknown cross-section type '{kind}'",
                field_number(i)
            ),
        }),
    }
}

/// A cross-section dimension: "Real > 0.0" (QRG PBARL, PBEAML).
fn dimension(f: &Fields, i: usize, name: &str, default: Option<f64>) -> CardResult<f64> {
    let v = match default {
        Some(d) => f.real_or(i, name, d)?,
        None => f.real(i, name)?,
    };
    if v > 0.0 {
        Ok(v)
    } else {
        Err(FieldError {
            index: i,
            message: format!(
                "field {} ({name}): dimension {v} must be positive",
                field_number(i)
            ),
        })
    }
}

/// PBARL: a bar property by cross-section shape and dimensions.
///
/// | 1     | 2    | 3    | 4     | 5    | 6    | 7    | 8    | 9    |
/// |-------|------|------|-------|------|------|------|------|------|
/// | PBARL | PID  | MID  | GROUP | TYPE |      |      |      |      |
/// |       | DIM1 | DIM2 | ...   | DIMn | NSM  |      |      |      |
///
/// GROUP defaults to MSCBML0; the number of dimensions follows from TYPE.
#[derive(Clone, Debug, PartialEq)]
pub struct Pbarl {
    pub pid: u32,
    pub mid: u32,
    pub group: String,
    pub kind: String,
    pub dims: Vec<f64>,
    pub nsm: f64,
}

impl Card for Pbarl {
    fn parse(f: &Fields) -> CardResult<Self> {
        let (kind, n) = section_type(f, 4)?;
        let dims = (0..n)
            .map(|k| dimension(f, 9 + k, "DIMi", None))
            .collect::<CardResult<Vec<_>>>()?;
        Ok(Pbarl {
            pid: f.id(1, "PID")?,
            mid: f.id(2, "MID")?,
            group: f.text_or(3, "GROUP", "MSCBML0")?,
            kind,
            dims,
            nsm: f.real_or(9 + n, "NSM", 0.0)?,
        })
    }
    fn card_name(&self) -> &'static str {
        "PBARL"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![
            Out::id(self.pid),
            Out::id(self.mid),
            Out::text(&self.group),
            Out::text(&self.kind),
        ];
        pad_to(&mut o, 9);
        o.extend(self.dims.iter().map(|&d| Out::Real(d)));
        o.push(Out::Real(self.nsm));
        o
    }
}

/// One station of a PBEAM: section constants and stress-recovery points at X/XB.
#[derive(Clone, Debug, PartialEq)]
pub struct BeamStation {
    /// Stress output request: YES, YESA or NO (end A has none).
    pub so: String,
    pub x_xb: f64,
    pub a: f64,
    pub i1: f64,
    pub i2: f64,
    pub i12: f64,
    pub j: f64,
    pub nsm: f64,
    pub recovery: [f64; 8],
}

/// PBEAM: a beam property by section constants at up to eleven stations.
///
/// | 1     | 2     | 3     | 4     | 5     | 6      | 7     | 8      | 9      |
/// |-------|-------|-------|-------|-------|--------|-------|--------|--------|
/// | PBEAM | PID   | MID   | A(A)  | I1(A) | I2(A)  | I12(A)| J(A)   | NSM(A) |
/// |       | C1(A) | C2(A) | D1(A) | D2(A) | E1(A)  | E2(A) | F1(A)  | F2(A)  |
/// |       | SO    | X/XB  | A     | I1    | I2     | I12   | J      | NSM    |
/// |       | C1    | C2    | D1    | D2    | E1     | E2    | F1     | F2     |
/// |       | K1    | K2    | S1    | S2    | NSI(A) | NSI(B)| CW(A)  | CW(B)  |
/// |       | M1(A) | M2(A) | M1(B) | M2(B) | N1(A)  | N2(A) | N1(B)  | N2(B)  |
///
/// The SO/X/XB pair of lines repeats per station; the last is end B. With none, end B is
/// end A. K1, K2 default to 1.0.
#[derive(Clone, Debug, PartialEq)]
pub struct Pbeam {
    pub pid: u32,
    pub mid: u32,
    pub stations: Vec<BeamStation>,
    /// K1 K2 S1 S2 NSI(A) NSI(B) CW(A) CW(B) M1(A) M2(A) M1(B) M2(B) N1(A) N2(A) N1(B) N2(B).
    pub tail: [f64; 16],
}

fn is_so(s: &str) -> bool {
    matches!(s.to_ascii_uppercase().as_str(), "YES" | "YESA" | "NO")
}

impl Card for Pbeam {
    fn parse(f: &Fields) -> CardResult<Self> {
        let station = |base: usize,
                       so: String,
                       x_xb: f64,
                       prev: Option<&BeamStation>|
         -> CardResult<BeamStation> {
            // At an intermediate station a blank A, I1, I2, J takes end A's value (QRG remark).
            let d = |k: usize, n: &str, p: Option<f64>| f.real_or(base + k, n, p.unwrap_or(0.0));
            let r = reals(
                f,
                base + 8,
                &["C1", "C2", "D1", "D2", "E1", "E2", "F1", "F2"],
            )?;
            let mut recovery = [0.0; 8];
            recovery.copy_from_slice(&r);
            Ok(BeamStation {
                so,
                x_xb,
                a: d(2, "A", prev.map(|p| p.a))?,
                i1: d(3, "I1", prev.map(|p| p.i1))?,
                i2: d(4, "I2", prev.map(|p| p.i2))?,
                i12: d(5, "I12", prev.map(|p| p.i12))?,
                j: d(6, "J", prev.map(|p| p.j))?,
                nsm: d(7, "NSM", None)?,
                recovery,
            })
        };
        // End A's constants begin at index 3, two before a station block's, hence base 1.
        let mut stations = vec![station(1, String::new(), 0.0, None)?];
        let mut i = 17;
        while is_so(f.raw(i)) {
            let so = f.text(i, "SO")?;
            let x = f.real(i + 1, "X/XB")?;
            let s = station(i, so, x, stations.first())?;
            stations.push(s);
            i += 16;
        }
        let mut tail = [0.0; 16];
        let names = [
            "K1", "K2", "S1", "S2", "NSI(A)", "NSI(B)", "CW(A)", "CW(B)", "M1(A)", "M2(A)",
            "M1(B)", "M2(B)", "N1(A)", "N2(A)", "N1(B)", "N2(B)",
        ];
        // End B's NSI, CW, M1, M2, N1 and N2 default to end A's (QRG PBEAM); K1 and K2 to
        // 1.0, the rest to 0.
        let end_a_of = |k: usize| match k {
            5 | 7 => Some(k - 1),
            10 | 11 => Some(k - 2),
            14 | 15 => Some(k - 2),
            _ => None,
        };
        for k in 0..16 {
            let default = match end_a_of(k) {
                Some(a) => tail[a],
                None if k < 2 => 1.0,
                None => 0.0,
            };
            tail[k] = f.real_or(i + k, names[k], default)?;
        }
        Ok(Pbeam {
            pid: f.id(1, "PID")?,
            mid: f.id(2, "MID")?,
            stations,
            tail,
        })
    }
    fn card_name(&self) -> &'static str {
        "PBEAM"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::id(self.pid), Out::id(self.mid)];
        for (k, s) in self.stations.iter().enumerate() {
            if k > 0 {
                o.push(Out::text(&s.so));
                o.push(Out::Real(s.x_xb));
            }
            o.extend(
                [s.a, s.i1, s.i2, s.i12, s.j, s.nsm]
                    .iter()
                    .map(|&v| Out::Real(v)),
            );
            o.extend(s.recovery.iter().map(|&v| Out::Real(v)));
        }
        o.extend(self.tail.iter().map(|&v| Out::Real(v)));
        o
    }
}

/// One station of a PBEAML.
#[derive(Clone, Debug, PartialEq)]
pub struct BeamlStation {
    pub so: String,
    pub x_xb: f64,
    pub dims: Vec<f64>,
    pub nsm: f64,
}

/// PBEAML: a beam property by cross-section shape, at end A and further stations.
///
/// | 1      | 2       | 3       | 4     | 5       | 6      | 7      | 8       | 9      |
/// |--------|---------|---------|-------|---------|--------|--------|---------|--------|
/// | PBEAML | PID     | MID     | GROUP | TYPE    |        |        |         |        |
/// |        | DIM1(A) | DIM2(A) | ...   | DIMn(A) | NSM(A) | SO(1)  | X(1)/XB | DIM1(1)|
/// |        | ...     | NSM(m)  | SO(B) | 1.0     | DIM1(B)| ...    | NSM(B)  |        |
///
/// The dimensions run on from line to line. A blank dimension at a later station takes end
/// A's value.
#[derive(Clone, Debug, PartialEq)]
pub struct Pbeaml {
    pub pid: u32,
    pub mid: u32,
    pub group: String,
    pub kind: String,
    pub stations: Vec<BeamlStation>,
}

impl Card for Pbeaml {
    fn parse(f: &Fields) -> CardResult<Self> {
        let (kind, n) = section_type(f, 4)?;
        let mut i = 9;
        let dims_a = (0..n)
            .map(|k| dimension(f, i + k, "DIMi(A)", None))
            .collect::<CardResult<Vec<_>>>()?;
        i += n;
        let mut stations = vec![BeamlStation {
            so: String::new(),
            x_xb: 0.0,
            nsm: f.real_or(i, "NSM(A)", 0.0)?,
            dims: dims_a,
        }];
        i += 1;
        while i < f.len() {
            let so = f.text(i, "SO")?;
            let x_xb = f.real(i + 1, "X/XB")?;
            let dims = (0..n)
                .map(|k| dimension(f, i + 2 + k, "DIMi", Some(stations[0].dims[k])))
                .collect::<CardResult<Vec<_>>>()?;
            let nsm = f.real_or(i + 2 + n, "NSM", 0.0)?;
            stations.push(BeamlStation {
                so,
                x_xb,
                dims,
                nsm,
            });
            i += 3 + n;
        }
        Ok(Pbeaml {
            pid: f.id(1, "PID")?,
            mid: f.id(2, "MID")?,
            group: f.text_or(3, "GROUP", "MSCBML0")?,
            kind,
            stations,
        })
    }
    fn card_name(&self) -> &'static str {
        "PBEAML"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![
            Out::id(self.pid),
            Out::id(self.mid),
            Out::text(&self.group),
            Out::text(&self.kind),
        ];
        pad_to(&mut o, 9);
        for (k, s) in self.stations.iter().enumerate() {
            if k > 0 {
                o.push(Out::text(&s.so));
                o.push(Out::Real(s.x_xb));
            }
            o.extend(s.dims.iter().map(|&d| Out::Real(d)));
            o.push(Out::Real(s.nsm));
        }
        o
    }
}
