//! GRID and GRDSET.

use super::{Card, CardResult, Components, Fields, Out};

/// GRID: a structural grid point.
///
/// | 1    | 2  | 3  | 4  | 5  | 6  | 7  | 8  | 9    |
/// |------|----|----|----|----|----|----|----|------|
/// | GRID | ID | CP | X1 | X2 | X3 | CD | PS | SEID |
///
/// CP, CD, PS and SEID default to the GRDSET entry (else 0). X1-X3 default to 0.0.
/// CD = -1 marks a fluid grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    pub id: u32,
    /// `None` when blank: GRDSET (or 0) applies.
    pub cp: Option<u32>,
    pub x: [f64; 3],
    pub cd: Option<i32>,
    pub ps: Option<Components>,
    pub seid: Option<u32>,
}

impl Card for Grid {
    fn parse(f: &Fields) -> CardResult<Self> {
        let cd = match f.int_opt(6, "CD")? {
            None => None,
            Some(v) if (-1..=super::fields::MAX_ID).contains(&v) => Some(v as i32),
            Some(_) => f.id(6, "CD").map(|_| None)?,
        };
        Ok(Grid {
            id: f.id(1, "ID")?,
            cp: if f.is_blank(2) {
                None
            } else {
                Some(f.id0_or(2, "CP", 0)?)
            },
            x: [
                f.real_or(3, "X1", 0.0)?,
                f.real_or(4, "X2", 0.0)?,
                f.real_or(5, "X3", 0.0)?,
            ],
            cd,
            ps: if f.is_blank(7) {
                None
            } else {
                Some(f.components_or_zero(7, "PS")?)
            },
            seid: if f.is_blank(8) {
                None
            } else {
                Some(f.id0_or(8, "SEID", 0)?)
            },
        })
    }
    fn card_name(&self) -> &'static str {
        "GRID"
    }
    fn to_fields(&self) -> Vec<Out> {
        vec![
            Out::id(self.id),
            Out::opt_int(self.cp),
            Out::Real(self.x[0]),
            Out::Real(self.x[1]),
            Out::Real(self.x[2]),
            Out::opt_int(self.cd),
            self.ps.map_or(Out::Blank, |c| Out::Int(c.code())),
            Out::opt_int(self.seid),
        ]
    }
}

/// GRDSET: defaults for the GRID fields CP, CD, PS and SEID.
///
/// | 1      | 2 | 3  | 4 | 5 | 6 | 7  | 8  | 9    |
/// |--------|---|----|---|---|---|----|----|------|
/// | GRDSET |   | CP |   |   |   | CD | PS | SEID |
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Grdset {
    pub cp: u32,
    pub cd: u32,
    pub ps: Components,
    pub seid: u32,
}

impl Card for Grdset {
    fn parse(f: &Fields) -> CardResult<Self> {
        Ok(Grdset {
            cp: f.id0_or(2, "CP", 0)?,
            cd: f.id0_or(6, "CD", 0)?,
            ps: f.components_or_zero(7, "PS")?,
            seid: f.id0_or(8, "SEID", 0)?,
        })
    }
    fn card_name(&self) -> &'static str {
        "GRDSET"
    }
    fn to_fields(&self) -> Vec<Out> {
        vec![
            Out::Blank,
            Out::id0(self.cp),
            Out::Blank,
            Out::Blank,
            Out::Blank,
            Out::id0(self.cd),
            Out::components(self.ps),
            Out::id0(self.seid),
        ]
    }
}

/// SPOINT: scalar points, one degree of freedom each (component 0 or blank where a card
/// names them). Their ids share the grids' id space.
///
/// | 1      | 2   | 3    | 4   | 5   | 6   | 7   | 8   | 9   |
/// |--------|-----|------|-----|-----|-----|-----|-----|-----|
/// | SPOINT | ID1 | ID2  | ID3 | ID4 | ID5 | ID6 | ID7 | ID8 |
/// | SPOINT | ID1 | THRU | ID2 |     |     |     |     |     |
#[derive(Clone, Debug, PartialEq)]
pub struct Spoint {
    pub ids: Vec<u32>,
}

impl Card for Spoint {
    fn parse(f: &Fields) -> CardResult<Self> {
        let ids = f.id_list(1, "IDi")?;
        if ids.is_empty() {
            return Err(super::FieldError {
                index: 1,
                message: "field 2 (ID1): SPOINT names no point".into(),
            });
        }
        Ok(Spoint { ids })
    }
    fn card_name(&self) -> &'static str {
        "SPOINT"
    }
    fn to_fields(&self) -> Vec<Out> {
        self.ids.iter().map(|&i| Out::id(i)).collect()
    }
}
