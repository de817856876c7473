//! Degrees of freedom: six per grid, numbered grid by grid in the deck's (sorted) grid
//! order, expressed in each grid's displacement (CD) frame as NASTRAN's g-set is; then one
//! per scalar point (SPOINT), in id order.

use nalgebra::{Matrix3, Matrix6};

use crate::bdf::Deck;

/// Global degree of freedom of component `c` (1-6) of grid index `g`.
pub fn dof(g: usize, c: u8) -> usize {
    6 * g + (c as usize - 1)
}

/// The size of the g-set: six per grid and one per scalar point.
pub fn n_dofs(deck: &Deck) -> usize {
    6 * deck.grids.len() + deck.scalar_points.len()
}

/// Global degree of freedom of scalar point index `s`.
pub fn scalar_dof(deck: &Deck, s: usize) -> usize {
    6 * deck.grids.len() + s
}

/// The degree of freedom a card names as (point, component): a grid's component 1-6, or a
/// scalar point where the component is 0 (blank).
pub fn point_dof(
    deck: &Deck,
    id: u32,
    component: u8,
    card: &'static str,
    eid: u32,
) -> Result<usize, crate::fem::FemError> {
    if component == 0 {
        let s = deck.scalar_index(id).ok_or_else(|| {
            crate::fem::FemError::card(card, eid, format!("SPOINT {id} is not in the deck"))
        })?;
        return Ok(scalar_dof(deck, s));
    }
    Ok(dof(crate::fem::grid_of(deck, id, card, eid)?, component))
}

/// The CD frame of every grid: u_basic = T u_cd with T = diag(R, R), R's columns the CD
/// axes at the grid. `None` where CD is basic (T = I).
#[derive(Clone, Debug)]
pub struct GridFrames {
    pub cd: Vec<Option<Matrix3<f64>>>,
}

impl GridFrames {
    pub fn new(deck: &Deck) -> GridFrames {
        let default_cd = deck.grdset.as_ref().map_or(0, |g| g.cd);
        let cd = deck
            .grids
            .items
            .iter()
            .enumerate()
            .map(|(i, g)| {
                let cd = match g.cd {
                    Some(c) if c > 0 => c as u32,
                    Some(_) => 0,
                    None => default_cd,
                };
                if cd == 0 {
                    return None;
                }
                deck.frames
                    .get(cd)
                    .map(|f| f.axes_at(&deck.frames.grid_basic[i]))
            })
            .collect();
        GridFrames { cd }
    }

    /// R of grid `g` (identity for basic).
    pub fn axes(&self, g: usize) -> Matrix3<f64> {
        self.cd[g].unwrap_or_else(Matrix3::identity)
    }

    /// T of grid `g` (6x6).
    pub fn t6(&self, g: usize) -> Option<Matrix6<f64>> {
        self.cd[g].map(|r| {
            let mut t = Matrix6::zeros();
            t.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
            t.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
            t
        })
    }
}
