//! NASTRAN bulk data: the lexer (small, large and free fields, continuations, INCLUDE), one
//! typed struct per card, the cross-referenced deck, diagnostics, and a writer.

pub mod bulk;
pub mod cards;
pub mod case_control;
pub mod deck;
pub mod diagnostics;
pub mod exec;
pub mod field;
pub mod frames;
pub mod lexer;
pub mod options;
pub mod reader;
pub mod table;
pub mod writer;
pub mod xref;

pub use deck::Deck;
pub use diagnostics::{Diagnostic, Diagnostics, Location, Severity, SourceFiles};
pub use options::ReadOptions;
pub use reader::{read_deck, read_deck_text, Reading};
