//! Springs and bushings: CELAS1, CELAS2, CBUSH, PELAS, PBUSH.

use super::line::BarOrientation;
use super::{Card, CardResult, FieldError, Fields, IntOrReal, Out};

/// One end of a scalar element: a grid and a component (0 or blank for a scalar point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScalarEnd {
    pub grid: u32,
    pub component: u8,
}

pub(super) fn scalar_end(f: &Fields, g: usize, c: usize) -> CardResult<Option<ScalarEnd>> {
    let Some(grid) = f.id_opt(g, "Gi")? else {
        return Ok(None);
    };
    let comp = f.components_or_zero(c, "Ci")?;
    if comp.iter().count() > 1 {
        return Err(FieldError {
            index: c,
            message: format!(
                "field {} (Ci): one component only, found '{}'",
                super::fields::field_number(c),
                f.raw(c)
            ),
        });
    }
    Ok(Some(ScalarEnd {
        grid,
        component: comp.iter().next().unwrap_or(0),
    }))
}

fn end_out(e: &Option<ScalarEnd>) -> [Out; 2] {
    match e {
        None => [Out::Blank, Out::Blank],
        Some(e) => [Out::id(e.grid), Out::Int(e.component as i64)],
    }
}

/// CELAS1: a scalar spring with a PELAS property.
///
/// | 1      | 2   | 3   | 4  | 5  | 6  | 7  |
/// |--------|-----|-----|----|----|----|----|
/// | CELAS1 | EID | PID | G1 | C1 | G2 | C2 |
///
/// PID defaults to EID. A blank G2 grounds the spring.
#[derive(Clone, Debug, PartialEq)]
pub struct Celas1 {
    pub eid: u32,
    pub pid: u32,
    pub ends: [Option<ScalarEnd>; 2],
}

impl Card for Celas1 {
    fn parse(f: &Fields) -> CardResult<Self> {
        let eid = f.id(1, "EID")?;
        Ok(Celas1 {
            eid,
            pid: f.id_opt(2, "PID")?.unwrap_or(eid),
            ends: [scalar_end(f, 3, 4)?, scalar_end(f, 5, 6)?],
        })
    }
    fn card_name(&self) -> &'static str {
        "CELAS1"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::id(self.eid), Out::id(self.pid)];
        o.extend(end_out(&self.ends[0]));
        o.extend(end_out(&self.ends[1]));
        o
    }
}

/// CELAS2: a scalar spring with its properties on the element.
///
/// | 1      | 2   | 3 | 4  | 5  | 6  | 7  | 8  | 9 |
/// |--------|-----|---|----|----|----|----|----|---|
/// | CELAS2 | EID | K | G1 | C1 | G2 | C2 | GE | S |
#[derive(Clone, Debug, PartialEq)]
pub struct Celas2 {
    pub eid: u32,
    pub k: f64,
    pub ends: [Option<ScalarEnd>; 2],
    pub ge: f64,
    pub s: f64,
}

impl Card for Celas2 {
    fn parse(f: &Fields) -> CardResult<Self> {
        Ok(Celas2 {
            eid: f.id(1, "EID")?,
            k: f.real(2, "K")?,
            ends: [scalar_end(f, 3, 4)?, scalar_end(f, 5, 6)?],
            ge: f.real_or(7, "GE", 0.0)?,
            s: f.real_or(8, "S", 0.0)?,
        })
    }
    fn card_name(&self) -> &'static str {
        "CELAS2"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::id(self.eid), Out::Real(self.k)];
        o.extend(end_out(&self.ends[0]));
        o.extend(end_out(&self.ends[1]));
        o.extend([Out::Real(self.ge), Out::Real(self.s)]);
        o
    }
}

/// PELAS: scalar spring properties, one or two per card.
///
/// | 1     | 2    | 3  | 4   | 5  | 6    | 7  | 8   | 9  |
/// |-------|------|----|-----|----|------|----|-----|----|
/// | PELAS | PID1 | K1 | GE1 | S1 | PID2 | K2 | GE2 | S2 |
#[derive(Clone, Debug, PartialEq)]
pub struct Pelas {
    pub pid: u32,
    pub k: f64,
    pub ge: f64,
    pub s: f64,
}

impl Pelas {
    pub fn parse_all(f: &Fields) -> CardResult<Vec<Pelas>> {
        let one = |b: usize| -> CardResult<Pelas> {
            Ok(Pelas {
                pid: f.id(b, "PID")?,
                k: f.real(b + 1, "K")?,
                ge: f.real_or(b + 2, "GE", 0.0)?,
                s: f.real_or(b + 3, "S", 0.0)?,
            })
        };
        let mut v = vec![one(1)?];
        if !f.is_blank(5) {
            v.push(one(5)?);
        }
        Ok(v)
    }
}

impl Card for Pelas {
    fn parse(f: &Fields) -> CardResult<Self> {
        Ok(Pelas::parse_all(f)?.remove(0))
    }
    fn card_name(&self) -> &'static str {
        "PELAS"
    }
    fn to_fields(&self) -> Vec<Out> {
        vec![
            Out::id(self.pid),
            Out::Real(self.k),
            Out::Real(self.ge),
            Out::Real(self.s),
        ]
    }
}

/// CBUSH: a generalised spring-damper between two grids (or one grid and ground).
///
/// | 1     | 2   | 3    | 4  | 5  | 6     | 7  | 8  | 9   |
/// |-------|-----|------|----|----|-------|----|----|-----|
/// | CBUSH | EID | PID  | GA | GB | X1/G0 | X2 | X3 | CID |
/// |       | S   | OCID | S1 | S2 | S3    |    |    |     |
///
/// PID defaults to EID. S defaults to 0.5, OCID to -1 (offset along the element axis).
#[derive(Clone, Debug, PartialEq)]
pub struct Cbush {
    pub eid: u32,
    pub pid: u32,
    pub ga: u32,
    pub gb: Option<u32>,
    pub orientation: Option<BarOrientation>,
    pub cid: Option<u32>,
    pub s: f64,
    pub ocid: i64,
    pub s_offset: [f64; 3],
}

impl Card for Cbush {
    fn parse(f: &Fields) -> CardResult<Self> {
        let eid = f.id(1, "EID")?;
        let orientation = match f.int_or_real_opt(5, "X1/G0")? {
            None if f.is_blank(6) && f.is_blank(7) => None,
            Some(IntOrReal::Int(_)) => Some(BarOrientation::G0(f.id(5, "G0")?)),
            _ => Some(BarOrientation::Vector([
                f.real_or(5, "X1", 0.0)?,
                f.real_or(6, "X2", 0.0)?,
                f.real_or(7, "X3", 0.0)?,
            ])),
        };
        Ok(Cbush {
            eid,
            pid: f.id_opt(2, "PID")?.unwrap_or(eid),
            ga: f.id(3, "GA")?,
            gb: f.id_opt(4, "GB")?,
            orientation,
            cid: match f.int_opt(8, "CID")? {
                None => None,
                Some(_) => Some(f.id0_or(8, "CID", 0)?),
            },
            s: f.real_or(9, "S", 0.5)?,
            ocid: f.int_or(10, "OCID", -1)?,
            s_offset: [
                f.real_or(11, "S1", 0.0)?,
                f.real_or(12, "S2", 0.0)?,
                f.real_or(13, "S3", 0.0)?,
            ],
        })
    }
    fn card_name(&self) -> &'static str {
        "CBUSH"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![
            Out::id(self.eid),
            Out::id(self.pid),
            Out::id(self.ga),
            Out::opt_int(self.gb),
        ];
        match self.orientation {
            None => o.extend([Out::Blank, Out::Blank, Out::Blank]),
            Some(BarOrientation::G0(g)) => o.extend([Out::id(g), Out::Blank, Out::Blank]),
            Some(BarOrientation::Vector(v)) => o.extend(v.iter().map(|&x| Out::Real(x))),
        }
        o.push(Out::opt_int(self.cid));
        o.extend([Out::Real(self.s), Out::Int(self.ocid)]);
        o.extend(self.s_offset.iter().map(|&x| Out::Real(x)));
        o
    }
}

/// PBUSH: nominal bush properties, one keyword-led line each (K, B, GE, RCV).
///
/// | 1     | 2   | 3   | 4   | 5   | 6   | 7   | 8   | 9   |
/// |-------|-----|-----|-----|-----|-----|-----|-----|-----|
/// | PBUSH | PID | "K" | K1  | K2  | K3  | K4  | K5  | K6  |
/// |       |     | "B" | B1  | B2  | B3  | B4  | B5  | B6  |
/// |       |     | "GE"| GE1 | GE2 | ... |     |     |     |
/// |       |     |"RCV"| SA  | ST  | EA  | ET  |     |     |
///
/// A blank stiffness is zero (that direction is free).
#[derive(Clone, Debug, PartialEq)]
pub struct Pbush {
    pub pid: u32,
    pub k: [f64; 6],
    pub b: [f64; 6],
    pub ge: [f64; 6],
    pub rcv: [f64; 4],
    /// Keyword lines this reader keeps as given but does not interpret (M, ...).
    pub other: Vec<(String, [f64; 6])>,
}

impl Card for Pbush {
    fn parse(f: &Fields) -> CardResult<Self> {
        let mut p = Pbush {
            pid: f.id(1, "PID")?,
            k: [0.0; 6],
            b: [0.0; 6],
            ge: [0.0; 6],
            rcv: [1.0; 4],
            other: Vec::new(),
        };
        let mut i = 2;
        while i < f.len() {
            if f.is_blank(i) {
                i += 8;
                continue;
            }
            let key = f.text(i, "keyword")?;
            let mut v = [0.0; 6];
            for (k, vk) in v.iter_mut().enumerate() {
                *vk = f.real_or(i + 1 + k, &key, 0.0)?;
            }
            match key.as_str() {
                "K" => p.k = v,
                "B" => p.b = v,
                "GE" => p.ge = v,
                "RCV" => {
                    for (k, r) in p.rcv.iter_mut().enumerate() {
                        *r = f.real_or(i + 1 + k, "RCV", 1.0)?;
                    }
                }
                _ => p.other.push((key, v)),
            }
            i += 8;
        }
        Ok(p)
    }
    fn card_name(&self) -> &'static str {
        "PBUSH"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::id(self.pid)];
        let line = |key: &str, v: &[f64], o: &mut Vec<Out>| {
            super::pad_to(o, 2 + 8 * ((o.len().saturating_sub(1)).div_ceil(8)));
            o.push(Out::text(key));
            o.extend(v.iter().map(|&x| Out::Real(x)));
        };
        line("K", &self.k, &mut o);
        if self.b != [0.0; 6] {
            line("B", &self.b, &mut o);
        }
        if self.ge != [0.0; 6] {
            line("GE", &self.ge, &mut o);
        }
        if self.rcv != [1.0; 4] {
            line("RCV", &self.rcv, &mut o);
        }
        for (key, v) in &self.other {
            line(key, v, &mut o);
        }
        o
    }
}
