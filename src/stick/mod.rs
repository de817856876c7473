//! Stick models for other tools. The NASTRAN stick deck, both ways (docs/method.md, "The stick deck"): a beam model written
//! as CBEAM/PBEAM or GENEL elements with CONM2, SPC1 and RBE2 for SOL 103 ([`deck_out`]), and
//! a deck of CBAR and CBEAM chains read as a beam model ([`deck_in`]). Writing takes the beam
//! solver's element and the bulk-data writer, reading the built-up solver's element and the
//! reduction's whole section, so both live here rather than in the `converters` crate.

pub mod deck_in;
pub mod deck_out;
pub mod sharpy_fem;
