//! Typed bulk-data cards, one struct per card, grouped by family. Each struct's doc comment
//! gives the card's field table as the NASTRAN Quick Reference Guide lays it out, and its
//! defaults are the QRG's.

pub mod constraint;
pub mod coord;
pub mod dynamic;
pub mod fields;
pub mod general;
pub mod grid;
pub mod line;
pub mod load;
pub mod mass;
pub mod material;
pub mod param;
pub mod rigid;
pub mod shell;
pub mod spring;

pub use fields::{CardResult, Components, FieldError, Fields, IntOrReal};

/// One field as a writer emits it.
#[derive(Clone, Debug, PartialEq)]
pub enum Out {
    Blank,
    Int(i64),
    Real(f64),
    Text(String),
}

impl Out {
    pub fn opt_real(v: Option<f64>) -> Out {
        v.map_or(Out::Blank, Out::Real)
    }
    pub fn opt_int(v: Option<impl Into<i64>>) -> Out {
        v.map_or(Out::Blank, |v| Out::Int(v.into()))
    }
    pub fn id(v: u32) -> Out {
        Out::Int(v as i64)
    }
    /// An id where 0 means "none" and is written blank.
    pub fn id0(v: u32) -> Out {
        if v == 0 {
            Out::Blank
        } else {
            Out::Int(v as i64)
        }
    }
    pub fn text(s: &str) -> Out {
        if s.is_empty() {
            Out::Blank
        } else {
            Out::Text(s.to_string())
        }
    }
    pub fn components(c: Components) -> Out {
        if c.is_empty() {
            Out::Blank
        } else {
            Out::Int(c.code())
        }
    }
    pub fn int_or_real(v: Option<IntOrReal>) -> Out {
        match v {
            None => Out::Blank,
            Some(IntOrReal::Int(i)) => Out::Int(i),
            Some(IntOrReal::Real(r)) => Out::Real(r),
        }
    }
}

/// A typed card: parsed from fields, written back to fields.
pub trait Card: Sized {
    /// Parses the card; `name` is the upper-case card name (some structs serve several).
    fn parse(f: &Fields) -> CardResult<Self>;
    /// The card name to write.
    fn card_name(&self) -> &'static str;
    /// Fields from index 1 on, in the order of the field table.
    fn to_fields(&self) -> Vec<Out>;
}

/// Pads `out` with blanks up to index `i` (index 1 = `out[0]`), for continuation layouts.
pub fn pad_to(out: &mut Vec<Out>, i: usize) {
    while out.len() + 1 < i {
        out.push(Out::Blank);
    }
}
