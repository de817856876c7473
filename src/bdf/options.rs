//! What a read of bulk data is asked to do, for the reader and the cross-reference.

/// How to read.
#[derive(Clone, Debug, Default)]
pub struct ReadOptions {
    /// Cards fem2beam does not model are errors rather than kept as text.
    pub strict: bool,
}
