//! Static loads: FORCE, MOMENT, SLOAD, LOAD, PLOAD4, GRAV.

use super::{Card, CardResult, FieldError, Fields, Out};

/// FORCE and MOMENT: a concentrated force (moment) F N at grid G, N given in system CID.
///
/// | 1     | 2   | 3 | 4   | 5 | 6  | 7  | 8  |
/// |-------|-----|---|-----|---|----|----|----|
/// | FORCE | SID | G | CID | F | N1 | N2 | N3 |
#[derive(Clone, Debug, PartialEq)]
pub struct PointLoad {
    pub moment: bool,
    pub sid: u32,
    pub grid: u32,
    pub cid: u32,
    pub scale: f64,
    pub n: [f64; 3],
}

impl Card for PointLoad {
    fn parse(f: &Fields) -> CardResult<Self> {
        Ok(PointLoad {
            moment: f.raw(0) == "MOMENT",
            sid: f.id(1, "SID")?,
            grid: f.id(2, "G")?,
            cid: f.id0_or(3, "CID", 0)?,
            scale: f.real(4, "F")?,
            n: [
                f.real_or(5, "N1", 0.0)?,
                f.real_or(6, "N2", 0.0)?,
                f.real_or(7, "N3", 0.0)?,
            ],
        })
    }
    fn card_name(&self) -> &'static str {
        if self.moment {
            "MOMENT"
        } else {
            "FORCE"
        }
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![
            Out::id(self.sid),
            Out::id(self.grid),
            Out::id0(self.cid),
            Out::Real(self.scale),
        ];
        o.extend(self.n.iter().map(|&v| Out::Real(v)));
        o
    }
}

/// SLOAD: loads on scalar points (or on a grid's component 1, as NASTRAN allows).
///
/// | 1     | 2   | 3  | 4  | 5  | 6  | 7  | 8  |
/// |-------|-----|----|----|----|----|----|----|
/// | SLOAD | SID | S1 | F1 | S2 | F2 | S3 | F3 |
#[derive(Clone, Debug, PartialEq)]
pub struct Sload {
    pub sid: u32,
    pub loads: Vec<(u32, f64)>,
}

impl Card for Sload {
    fn parse(f: &Fields) -> CardResult<Self> {
        let mut loads = Vec::new();
        for k in 0..3 {
            let i = 2 + 2 * k;
            if let Some(point) = f.id_opt(i, "Si")? {
                loads.push((point, f.real(i + 1, "Fi")?));
            }
        }
        if loads.is_empty() {
            return Err(FieldError {
                index: 2,
                message: "field 3 (S1): SLOAD loads no point".into(),
            });
        }
        Ok(Sload {
            sid: f.id(1, "SID")?,
            loads,
        })
    }
    fn card_name(&self) -> &'static str {
        "SLOAD"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::id(self.sid)];
        for &(s, v) in &self.loads {
            o.extend([Out::id(s), Out::Real(v)]);
        }
        o
    }
}

/// LOAD: a combination of load sets, S * sum(Si * Li).
///
/// | 1    | 2   | 3 | 4  | 5  | 6  | 7  | 8  | 9  |
/// |------|-----|---|----|----|----|----|----|----|
/// | LOAD | SID | S | S1 | L1 | S2 | L2 | S3 | L3 |
/// |      | S4  | L4| ...|    |    |    |    |    |
#[derive(Clone, Debug, PartialEq)]
pub struct LoadCombination {
    pub sid: u32,
    pub scale: f64,
    pub terms: Vec<(f64, u32)>,
}

impl Card for LoadCombination {
    fn parse(f: &Fields) -> CardResult<Self> {
        let mut terms = Vec::new();
        let mut i = 3;
        while i < f.len() {
            if f.is_blank(i) && f.is_blank(i + 1) {
                i += 2;
                continue;
            }
            terms.push((f.real(i, "Si")?, f.id(i + 1, "Li")?));
            i += 2;
        }
        if terms.is_empty() {
            return Err(FieldError {
                index: 3,
                message: "field 4 (S1): LOAD combines no load set".into(),
            });
        }
        Ok(LoadCombination {
            sid: f.id(1, "SID")?,
            scale: f.real(2, "S")?,
            terms,
        })
    }
    fn card_name(&self) -> &'static str {
        "LOAD"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::id(self.sid), Out::Real(self.scale)];
        for (s, l) in &self.terms {
            o.extend([Out::Real(*s), Out::id(*l)]);
        }
        o
    }
}

/// Which elements a PLOAD4 loads, and which face.
#[derive(Clone, Debug, PartialEq)]
pub enum Pload4Target {
    /// One element; for solids G1 and G3/G4 pick the face (blank for shells).
    Element {
        eid: u32,
        g1: Option<u32>,
        g34: Option<u32>,
    },
    /// Shell elements EID THRU EID2.
    Range { eid1: u32, eid2: u32 },
}

/// PLOAD4: a pressure on a face of a shell or solid element.
///
/// | 1      | 2   | 3   | 4  | 5  | 6  | 7  | 8       | 9          |
/// |--------|-----|-----|----|----|----|----|---------|------------|
/// | PLOAD4 | SID | EID | P1 | P2 | P3 | P4 | G1/THRU | G3/G4/EID2 |
/// |        | CID | N1  | N2 | N3 | SORL | LDIR |     |            |
///
/// P2-P4 default to P1. With N blank the pressure acts along the face normal.
#[derive(Clone, Debug, PartialEq)]
pub struct Pload4 {
    pub sid: u32,
    pub target: Pload4Target,
    pub p: [f64; 4],
    pub cid: u32,
    pub n: Option<[f64; 3]>,
    pub sorl: String,
    pub ldir: String,
}

impl Card for Pload4 {
    fn parse(f: &Fields) -> CardResult<Self> {
        let eid = f.id(2, "EID")?;
        let target = if f.upper(7) == "THRU" {
            let eid2 = f.id(8, "EID2")?;
            if eid2 < eid {
                return Err(FieldError {
                    index: 8,
                    message: format!("field 9 (EID2): THRU range {eid} to {eid2} runs backwards"),
                });
            }
            Pload4Target::Range { eid1: eid, eid2 }
        } else {
            Pload4Target::Element {
                eid,
                g1: f.id_opt(7, "G1")?,
                g34: f.id_opt(8, "G3/G4")?,
            }
        };
        let p1 = f.real(3, "P1")?;
        let n = if (10..13).all(|i| f.is_blank(i)) {
            None
        } else {
            Some([
                f.real_or(10, "N1", 0.0)?,
                f.real_or(11, "N2", 0.0)?,
                f.real_or(12, "N3", 0.0)?,
            ])
        };
        Ok(Pload4 {
            sid: f.id(1, "SID")?,
            target,
            p: [
                p1,
                f.real_or(4, "P2", p1)?,
                f.real_or(5, "P3", p1)?,
                f.real_or(6, "P4", p1)?,
            ],
            cid: f.id0_or(9, "CID", 0)?,
            n,
            sorl: f.text_or(13, "SORL", "SURF")?,
            ldir: f.text_or(14, "LDIR", "NORM")?,
        })
    }
    fn card_name(&self) -> &'static str {
        "PLOAD4"
    }
    fn to_fields(&self) -> Vec<Out> {
        let (eid, a, b) = match &self.target {
            Pload4Target::Element { eid, g1, g34 } => (*eid, Out::opt_int(*g1), Out::opt_int(*g34)),
            Pload4Target::Range { eid1, eid2 } => (*eid1, Out::text("THRU"), Out::id(*eid2)),
        };
        let mut o = vec![Out::id(self.sid), Out::id(eid)];
        o.extend(self.p.iter().map(|&v| Out::Real(v)));
        o.extend([a, b]);
        let defaults =
            self.cid == 0 && self.n.is_none() && self.sorl == "SURF" && self.ldir == "NORM";
        if !defaults {
            o.push(Out::id0(self.cid));
            match self.n {
                None => o.extend([Out::Blank, Out::Blank, Out::Blank]),
                Some(n) => o.extend(n.iter().map(|&v| Out::Real(v))),
            }
            o.extend([Out::text(&self.sorl), Out::text(&self.ldir)]);
        }
        o
    }
}

/// GRAV: an acceleration A N, N in system CID (MB = -1: in the main bulk data only).
///
/// | 1    | 2   | 3   | 4 | 5  | 6  | 7  | 8  |
/// |------|-----|-----|---|----|----|----|----|
/// | GRAV | SID | CID | A | N1 | N2 | N3 | MB |
#[derive(Clone, Debug, PartialEq)]
pub struct Grav {
    pub sid: u32,
    pub cid: u32,
    pub a: f64,
    pub n: [f64; 3],
    pub mb: i64,
}

impl Card for Grav {
    fn parse(f: &Fields) -> CardResult<Self> {
        let n = [
            f.real_or(4, "N1", 0.0)?,
            f.real_or(5, "N2", 0.0)?,
            f.real_or(6, "N3", 0.0)?,
        ];
        if n == [0.0; 3] {
            return Err(FieldError {
                index: 4,
                message: "fields 5-7 (N1-N3): the direction is zero".into(),
            });
        }
        Ok(Grav {
            sid: f.id(1, "SID")?,
            cid: f.id0_or(2, "CID", 0)?,
            a: f.real(3, "A")?,
            n,
            mb: f.int_or(7, "MB", 0)?,
        })
    }
    fn card_name(&self) -> &'static str {
        "GRAV"
    }
    fn to_fields(&self) -> Vec<Out> {
        let mut o = vec![Out::id(self.sid), Out::id0(self.cid), Out::Real(self.a)];
        o.extend(self.n.iter().map(|&v| Out::Real(v)));
        o.push(Out::Int(self.mb));
        o
    }
}
