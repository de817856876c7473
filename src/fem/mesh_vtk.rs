//! The built-up mesh as a VTK unstructured grid (for ParaView; the `converters` crate
//! writes it): each GRID a point; CQUAD4 and CSHEAR quads, CTRIA3 triangles, CBAR, CBEAM,
//! CROD, CONROD and CBUSH lines, CONM2 vertices, and each rigid element (RBE2, RBAR, RBE3) a
//! line from its independent grid to every dependent one. Per cell its card (the legend is
//! in the file's comment), element id and property id; per point its grid id and each mode's
//! translations and rotations in basic (the solver's are in each grid's displacement frame).

use fem2beam_converters::vtk::{
    DataArray, NodeField, UnstructuredGrid, LINE, QUAD, TRIANGLE, VERTEX,
};

use super::dofs::GridFrames;
use super::solve::ModalSolution;
use crate::bdf::Deck;

/// The cards drawn, in the order of the "card" code (1, 2, ...).
const CARDS: [&str; 11] = [
    "CQUAD4",
    "CTRIA3",
    "CSHEAR",
    "CBAR",
    "CBEAM",
    "CROD",
    "CONROD",
    "CBUSH",
    "CONM2",
    "RBE2",
    "RBAR/RBE3",
];

/// The mesh with the modes of `modes` (none drawn where it is None).
pub fn mesh_grid(
    deck: &Deck,
    frames: &GridFrames,
    modes: Option<&ModalSolution>,
) -> UnstructuredGrid {
    let mut cells: Vec<(u8, Vec<usize>)> = Vec::new();
    let (mut card, mut eid, mut pid) = (Vec::new(), Vec::new(), Vec::new());
    let mut add = |kind: usize, vtk: u8, grids: &[u32], e: u32, p: u32| {
        let points: Option<Vec<usize>> = grids.iter().map(|&g| deck.grid_index(g)).collect();
        if let Some(points) = points {
            cells.push((vtk, points));
            card.push(kind as i64 + 1);
            eid.push(e as i64);
            pid.push(p as i64);
        }
    };
    for e in &deck.cquad4.items {
        add(0, QUAD, &e.nodes, e.eid, e.pid);
    }
    for e in &deck.ctria3.items {
        add(1, TRIANGLE, &e.nodes, e.eid, e.pid);
    }
    for e in &deck.cshear.items {
        add(2, QUAD, &e.nodes, e.eid, e.pid);
    }
    for e in &deck.cbar.items {
        add(3, LINE, &[e.ga, e.gb], e.eid, e.pid.unwrap_or(e.eid));
    }
    for e in &deck.cbeam.items {
        add(4, LINE, &[e.ga, e.gb], e.eid, e.pid.unwrap_or(e.eid));
    }
    for e in &deck.crod.items {
        add(5, LINE, &e.nodes, e.eid, e.pid);
    }
    for e in &deck.conrod.items {
        add(6, LINE, &e.nodes, e.eid, 0);
    }
    for e in &deck.cbush.items {
        match e.gb {
            Some(gb) => add(7, LINE, &[e.ga, gb], e.eid, e.pid),
            None => add(7, VERTEX, &[e.ga], e.eid, e.pid),
        }
    }
    for e in &deck.conm2.items {
        add(8, VERTEX, &[e.g], e.eid, 0);
    }
    for e in &deck.rbe2.items {
        for &d in &e.gm {
            add(9, LINE, &[e.gn, d], e.eid, 0);
        }
    }
    for e in &deck.rbar.items {
        add(10, LINE, &[e.ga, e.gb], e.eid, 0);
    }
    for e in &deck.rbe3.items {
        for g in e.groups.iter().flat_map(|g| &g.grids) {
            add(10, LINE, &[e.refgrid, *g], e.eid, 0);
        }
    }
    let legend: Vec<String> = CARDS
        .iter()
        .enumerate()
        .map(|(k, c)| format!("{} {c}", k + 1))
        .collect();
    let mut grid = UnstructuredGrid {
        comment: format!("fem2beam built-up mesh; card codes: {}", legend.join(", ")),
        points: deck
            .frames
            .grid_basic
            .iter()
            .map(|x| [x.x, x.y, x.z])
            .collect(),
        cells,
        ..Default::default()
    };
    let ids = deck.grids.items.iter().map(|g| g.id as i64).collect();
    grid.point_data.push(DataArray::int("grid id", ids));
    for (k, (m, shape)) in modes
        .into_iter()
        .flat_map(|s| s.modes.iter().zip(&s.shapes_g))
        .enumerate()
    {
        let values = (0..deck.grids.len())
            .map(|g| {
                let r = frames.axes(g);
                let cd = |c: usize| nalgebra::Vector3::from_fn(|i, _| shape[6 * g + c + i]);
                let (t, q) = (r * cd(0), r * cd(3));
                [t.x, t.y, t.z, q.x, q.y, q.z]
            })
            .collect();
        let field = NodeField {
            name: format!("mode {} ({:.4} Hz)", k + 1, m.frequency_hz),
            values,
        };
        grid.point_data.extend(field.arrays());
    }
    grid.cell_data.push(DataArray::int("card", card));
    grid.cell_data.push(DataArray::int("element id", eid));
    grid.cell_data.push(DataArray::int("property id", pid));
    grid
}
