//! What each reference node reads of the structure: grids with their weights, split where
//! a node between two sections reads both (see reduce::reading).

/// What one node reads: grids (deck indices) with their weights. For a node between two
/// sections, `split` is where the second section's grids begin: the node's motion is then
/// the two sections' fits interpolated (see [`super::interpolation::NodeFit`]), not one fit
/// over both, which would read the slope between the sections as a rotation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NodeGrid {
    pub grids: Vec<(usize, f64)>,
    pub split: Option<usize>,
}

impl From<Vec<(usize, f64)>> for NodeGrid {
    fn from(grids: Vec<(usize, f64)>) -> NodeGrid {
        NodeGrid { grids, split: None }
    }
}

impl std::ops::Deref for NodeGrid {
    type Target = Vec<(usize, f64)>;
    fn deref(&self) -> &Self::Target {
        &self.grids
    }
}

/// Per node, what it reads.
pub type NodeGrids = Vec<NodeGrid>;
