//! The fem2beam beam-model file format, and writers/readers of other tools' formats.
//!
//! This crate depends on no solver, so that the format can be read and written by tools that
//! only need the data. The format is versioned: readers refuse files from a newer major
//! version instead of misreading them.

use serde::{Deserialize, Serialize};

pub mod beam_model;
pub mod sharpy;
pub mod vtk;

pub use beam_model::BeamModel;

/// The format version this crate writes: (major, minor). A change a reader of an older minor
/// version can ignore bumps the minor; anything else bumps the major.
pub const FORMAT_VERSION: (u32, u32) = (0, 9);

/// Where a beam model came from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// The deck it was reduced from.
    pub deck: String,
    /// The recipe that drove the reduction.
    pub recipe: Option<String>,
    /// The fem2beam version that wrote it.
    pub fem2beam_version: String,
    /// The deck's units, as the user states them (fem2beam converts none).
    pub units: String,
}

/// The header every beam-model file starts with.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Header {
    pub format: String,
    pub version: (u32, u32),
    pub provenance: Provenance,
}

/// Why a beam-model file could not be read.
#[derive(Debug)]
pub enum FormatError {
    Json(serde_json::Error),
    /// Valid JSON that is not a valid beam model: a key it does not know, a value of the
    /// wrong kind, one missing.
    Invalid(serde_json::Error),
    NotABeamModel(String),
    TooNew {
        found: (u32, u32),
        supported: (u32, u32),
    },
}

impl std::fmt::Display for FormatError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FormatError::Json(e) => write!(f, "not valid JSON: {e}"),
            FormatError::Invalid(e) => write!(f, "not a valid beam model: {e}"),
            FormatError::NotABeamModel(s) => {
                write!(f, "format is '{s}', not 'fem2beam-beam-model'")
            }
            FormatError::TooNew { found, supported } => write!(
                f,
                "format version {}.{} is newer than this reader's {}.{}",
                found.0, found.1, supported.0, supported.1
            ),
        }
    }
}

impl std::error::Error for FormatError {}

impl Header {
    pub const FORMAT: &'static str = "fem2beam-beam-model";

    pub fn new(provenance: Provenance) -> Header {
        Header {
            format: Self::FORMAT.to_string(),
            version: FORMAT_VERSION,
            provenance,
        }
    }

    /// Reads a header from JSON and checks that this reader understands it.
    pub fn from_json(text: &str) -> Result<Header, FormatError> {
        let h: Header = serde_json::from_str(text).map_err(FormatError::Json)?;
        if h.format != Self::FORMAT {
            return Err(FormatError::NotABeamModel(h.format));
        }
        if h.version.0 > FORMAT_VERSION.0 {
            return Err(FormatError::TooNew {
                found: h.version,
                supported: FORMAT_VERSION,
            });
        }
        Ok(h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> Header {
        Header::new(Provenance {
            deck: "wing.bdf".into(),
            recipe: None,
            fem2beam_version: "0.1.0".into(),
            units: "N, mm, t".into(),
        })
    }

    #[test]
    fn round_trip() {
        let h = header();
        let text = serde_json::to_string(&h).unwrap();
        assert_eq!(Header::from_json(&text).unwrap(), h);
    }

    #[test]
    fn refuses_newer_major_and_other_formats() {
        let mut h = header();
        h.version = (FORMAT_VERSION.0 + 1, 0);
        let text = serde_json::to_string(&h).unwrap();
        assert!(matches!(
            Header::from_json(&text),
            Err(FormatError::TooNew { .. })
        ));
        h.format = "something-else".into();
        let text = serde_json::to_string(&h).unwrap();
        assert!(matches!(
            Header::from_json(&text),
            Err(FormatError::NotABeamModel(_))
        ));
    }
}
