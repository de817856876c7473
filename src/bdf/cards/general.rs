//! GENEL: the general element, a stiffness or flexibility matrix over listed degrees of
//! freedom (QRG GENEL). fem2beam writes its stick decks' coupled beam elements and 6x6
//! springs as GENELs (docs/method.md, "The stick deck") and reads them back.

use super::spring::{scalar_end, ScalarEnd};
use super::{Card, CardResult, FieldError, Fields, Out};

/// Which matrix a GENEL gives over its UI list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GenelForm {
    /// K: forces at UI from displacements at UI with UD held.
    Stiffness,
    /// Z: displacements at UI (relative to the UD's rigid motion) from forces at UI.
    Flexibility,
}

/// GENEL: the general element.
///
/// | 1     | 2    | 3    | 4    | 5    | 6    | 7    | 8    | 9    |
/// |-------|------|------|------|------|------|------|------|------|
/// | GENEL | EID  |      | UI1  | CI1  | UI2  | CI2  | UI3  | CI3  |
/// |       | UI4  | CI4  | ...  |      |      |      |      |      |
/// |       | "UD" |      | UD1  | CD1  | UD2  | CD2  | ...  |      |
/// |       | "K" or "Z" | KZ11 | KZ21 | KZ31 | ... | KZ22 | ... |
/// |       | "S"  | S11  | S12  | ...  | S21  | ...  |      |      |
///
/// KZ is the lower triangle of the m x m matrix over the UI list, by columns from the
/// diagonal; S the m x n rigid-body matrix (u_i = S u_d), by rows. With UD, S is required
/// here (NASTRAN computes it for six UD components; fem2beam does not). Blank fields
/// between entries are skipped; the counts are checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Genel {
    pub eid: u32,
    pub ui: Vec<ScalarEnd>,
    pub ud: Vec<ScalarEnd>,
    pub form: GenelForm,
    /// The lower triangle by columns, m (m + 1) / 2 values.
    pub kz: Vec<f64>,
    /// m x n by rows; empty without UD.
    pub s: Vec<f64>,
}

impl Genel {
    /// The full symmetric m x m K or Z, row-major.
    pub fn square(&self) -> Vec<f64> {
        let m = self.ui.len();
        let mut out = vec![0.0; m * m];
        let mut k = 0;
        for j in 0..m {
            for i in j..m {
                out[i * m + j] = self.kz[k];
                out[j * m + i] = self.kz[k];
                k += 1;
            }
        }
        out
    }
}

fn marker(f: &Fields, i: usize) -> Option<&'static str> {
    match f.upper(i).as_str() {
        "UD" => Some("UD"),
        "K" => Some("K"),
        "Z" => Some("Z"),
        "S" => Some("S"),
        _ => None,
    }
}

/// Grid-component pairs from `i` up to the next marker, blanks skipped.
fn pairs(f: &Fields, i: &mut usize) -> CardResult<Vec<ScalarEnd>> {
    let mut out = Vec::new();
    while *i < f.len() && marker(f, *i).is_none() {
        if f.is_blank(*i) {
            *i += 1;
            continue;
        }
        out.extend(scalar_end(f, *i, *i + 1)?);
        *i += 2;
    }
    Ok(out)
}

/// Reals from `i` up to the next marker, blanks skipped.
fn reals(f: &Fields, i: &mut usize, name: &str) -> CardResult<Vec<f64>> {
    let mut out = Vec::new();
    while *i < f.len() && marker(f, *i).is_none() {
        if !f.is_blank(*i) {
            out.push(f.real(*i, name)?);
        }
        *i += 1;
    }
    Ok(out)
}

impl Card for Genel {
    fn parse(f: &Fields) -> CardResult<Self> {
        let eid = f.id(1, "EID")?;
        let mut i = 3;
        let ui = pairs(f, &mut i)?;
        let mut ud = Vec::new();
        let mut form = None;
        let mut kz = Vec::new();
        let mut s = Vec::new();
        let (start, mut k_at, mut s_at) = (i, i, i);
        while i < f.len() {
            let at = i;
            i += 1;
            match marker(f, at) {
                Some("UD") if ud.is_empty() && form.is_none() => ud = pairs(f, &mut i)?,
                Some("K") | Some("Z") if form.is_none() => {
                    k_at = at;
                    form = Some(if f.upper(at) == "K" {
                        GenelForm::Stiffness
                    } else {
                        GenelForm::Flexibility
                    });
                    kz = reals(f, &mut i, "KZij")?;
                }
                Some("S") if form.is_some() && s.is_empty() => {
                    s_at = at;
                    s = reals(f, &mut i, "Sij")?
                }
                _ => {
                    return Err(FieldError {
                        index: at,
                        message: format!(
                            "field {}: '{}' out of place: a GENEL runs UI pairs, then UD and its pairs, then K or Z and its values, then S and its values",
                            super::fields::field_number(at),
                            f.raw(at)
                        ),
                    })
                }
            }
        }
        let fail_at = |index: usize, message: String| FieldError {
            index: index.min(f.len().saturating_sub(1)),
            message,
        };
        let fail = |message: String| fail_at(start, message);
        let Some(form) = form else {
            return Err(fail("no K or Z matrix".into()));
        };
        let (m, n) = (ui.len(), ud.len());
        if m == 0 {
            return Err(fail("no UI degrees of freedom".into()));
        }
        if kz.len() != m * (m + 1) / 2 {
            return Err(fail_at(
                k_at,
                format!(
                    "{} values in K or Z; {m} UI degrees of freedom need {} (the lower triangle)",
                    kz.len(),
                    m * (m + 1) / 2
                ),
            ));
        }
        if s.len() != m * n {
            return Err(fail_at(
                s_at.max(k_at),
                if n > 0 && s.is_empty() {
                    "UD without S: give the rigid-body matrix S (fem2beam does not compute it)"
                        .to_string()
                } else {
                    format!(
                        "{} values in S; {m} UI by {n} UD degrees of freedom need {}",
                        s.len(),
                        m * n
                    )
                },
            ));
        }
        Ok(Genel {
            eid,
            ui,
            ud,
            form,
            kz,
            s,
        })
    }
    fn card_name(&self) -> &'static str {
        "GENEL"
    }
    fn to_fields(&self) -> Vec<Out> {
        // Each list starts a new line (index 9, 17, ...: field 2 of a continuation), so that
        // a reader lines the markers up as NASTRAN's examples do.
        let new_line = |o: &mut Vec<Out>| {
            while !o.len().is_multiple_of(8) {
                o.push(Out::Blank);
            }
        };
        let end = |e: &ScalarEnd| [Out::id(e.grid), Out::Int(e.component as i64)];
        let mut o = vec![Out::id(self.eid), Out::Blank];
        o.extend(self.ui.iter().flat_map(end));
        if !self.ud.is_empty() {
            new_line(&mut o);
            o.extend([Out::text("UD"), Out::Blank]);
            o.extend(self.ud.iter().flat_map(end));
        }
        new_line(&mut o);
        o.push(Out::text(match self.form {
            GenelForm::Stiffness => "K",
            GenelForm::Flexibility => "Z",
        }));
        o.extend(self.kz.iter().map(|&v| Out::Real(v)));
        if !self.s.is_empty() {
            new_line(&mut o);
            o.push(Out::text("S"));
            o.extend(self.s.iter().map(|&v| Out::Real(v)));
        }
        o
    }
}
