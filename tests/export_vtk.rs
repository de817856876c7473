//! Issue 20: `fem2beam export MODEL --to vtk` against VTK's XML format ("XML File Formats",
//! UnstructuredGrid), read back by an independent reader (the vtkio crate): box_beam's beam
//! and its modes, point by point and mode by mode.

mod common;

use fem2beam_converters::BeamModel;
use vtkio::model::UnstructuredGridPiece;
use vtkio::model::{Attribute, CellType, DataSet, Piece, VertexNumbers};
use vtkio::Vtk;

/// The one inline piece of a `.vtu`, as vtkio reads it.
fn read_back(vtu: &std::path::Path) -> UnstructuredGridPiece {
    let vtk = Vtk::import(vtu).expect("vtkio reads the file");
    let DataSet::UnstructuredGrid { mut pieces, .. } = vtk.data else {
        panic!("not an unstructured grid");
    };
    match pieces.remove(0) {
        Piece::Inline(p) => *p,
        _ => panic!("not an inline piece"),
    }
}

#[test]
fn the_vtu_reads_back_with_its_points_cells_and_modes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let recipe = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/nastran_samples/box_beam/fem2beam.toml"
    );
    let (code, said) = common::fem2beam_says(&["reduce", recipe, "--out", out.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{said}");
    let json = out.join("beam_11.json");
    let vtu = dir.path().join("beam_11.vtu");
    let (code, said) = common::fem2beam_says(&[
        "export",
        json.to_str().unwrap(),
        "--to",
        "vtk",
        "--modes",
        "4",
        "--out",
        vtu.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{said}");
    assert!(said.contains("(11 points, 4 mode shapes"), "{said}");
    let model = BeamModel::from_json(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let (ids, modes) = fem2beam::beam::modal::modes(&model, 1.0, 4).unwrap();

    let piece = read_back(&vtu);
    let points: Vec<f64> = piece.points.clone().cast_into().unwrap();
    let nodes = &model.members[0].nodes;
    assert_eq!(points.len(), 3 * nodes.len());
    for (k, n) in nodes.iter().enumerate() {
        for c in 0..3 {
            assert_eq!(points[3 * k + c], n.position[c]);
        }
    }
    assert_eq!(piece.cells.types, vec![CellType::Line; 10]);
    let VertexNumbers::XML {
        connectivity,
        offsets,
    } = &piece.cells.cell_verts
    else {
        panic!("not XML cells");
    };
    assert_eq!(offsets, &(1..=10).map(|k| 2 * k).collect::<Vec<u64>>());
    assert_eq!(connectivity[..4], [0, 1, 1, 2]);
    let array = |name: &str| -> (usize, Vec<f64>) {
        piece
            .data
            .point
            .iter()
            .find_map(|a| match a {
                Attribute::DataArray(d) if d.name == name => Some((
                    d.elem.num_comp() as usize,
                    d.data.clone().cast_into().unwrap(),
                )),
                _ => None,
            })
            .unwrap_or_else(|| panic!("no point array {name}"))
    };
    for (k, m) in modes.iter().enumerate() {
        let (comps, t) = array(&format!(
            "mode {} ({:.4} Hz) translation",
            k + 1,
            m.frequency_hz
        ));
        assert_eq!(comps, 3);
        let (_, r) = array(&format!(
            "mode {} ({:.4} Hz) rotation",
            k + 1,
            m.frequency_hz
        ));
        for (p, n) in nodes.iter().enumerate() {
            let i = ids.iter().position(|&x| x == n.id).unwrap();
            for c in 0..3 {
                let (want_t, want_r) = (m.shape[6 * i + c], m.shape[6 * i + 3 + c]);
                assert!((t[3 * p + c] - want_t).abs() <= 1e-12 * want_t.abs().max(1e-300));
                assert!((r[3 * p + c] - want_r).abs() <= 1e-12 * want_r.abs().max(1e-300));
            }
        }
    }
    let (_, mass) = array("lumped mass");
    let total: f64 = mass.iter().sum();
    assert!((total - model.total_mass()).abs() < 1e-12 * total);
}

/// `fem2beam solve DECK --vtk FILE`: swept_wing's built-up mesh read back by vtkio: a point
/// per GRID, a quad per CQUAD4, a line per bar, a vertex per CONM2 and a line per rigid
/// element's dependent grid, with the modes' translations as point vectors (their largest
/// component the solver's own, grid for grid).
#[test]
fn the_built_up_mesh_reads_back_with_its_modes() {
    use fem2beam::bdf::{read_deck, ReadOptions};
    let dir = tempfile::tempdir().unwrap();
    let deck = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/nastran_samples/swept_wing/swept_wing.bdf"
    );
    let vtu = dir.path().join("mesh.vtu");
    let (code, said) = common::fem2beam_says(&[
        "solve",
        deck,
        "--modes",
        "3",
        "--vtk",
        vtu.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{said}");
    let r = read_deck(std::path::Path::new(deck), &ReadOptions::default());
    let d = &r.deck;
    let piece = read_back(&vtu);
    let points: Vec<f64> = piece.points.clone().cast_into().unwrap();
    assert_eq!(points.len(), 3 * d.grids.len());
    let count = |t: CellType| piece.cells.types.iter().filter(|&&x| x == t).count();
    assert_eq!(count(CellType::Quad), d.cquad4.len() + d.cshear.len());
    assert_eq!(count(CellType::Triangle), d.ctria3.len());
    assert_eq!(
        count(CellType::Vertex),
        d.conm2.len() + d.cbush.items.iter().filter(|e| e.gb.is_none()).count()
    );
    let rigid: usize = d.rbe2.items.iter().map(|e| e.gm.len()).sum::<usize>()
        + d.rbar.len()
        + d.rbe3
            .items
            .iter()
            .flat_map(|e| &e.groups)
            .map(|g| g.grids.len())
            .sum::<usize>();
    let lines = d.cbar.len()
        + d.cbeam.len()
        + d.crod.len()
        + d.conrod.len()
        + d.cbush.items.iter().filter(|e| e.gb.is_some()).count();
    assert_eq!(count(CellType::Line), lines + rigid);
    let a = fem2beam::fem::solve::assemble(d, 1).unwrap();
    let modes = fem2beam::fem::solve::modes(&a, 3).unwrap();
    for (k, m) in modes.modes.iter().enumerate() {
        let name = format!("mode {} ({:.4} Hz) translation", k + 1, m.frequency_hz);
        let t: Vec<f64> = piece
            .data
            .point
            .iter()
            .find_map(|x| match x {
                Attribute::DataArray(a) if a.name == name => {
                    Some(a.data.clone().cast_into().unwrap())
                }
                _ => None,
            })
            .unwrap_or_else(|| panic!("no {name}"));
        let shape = &modes.shapes_g[k];
        let g = (0..d.grids.len())
            .max_by(|&i, &j| shape[6 * i + 2].abs().total_cmp(&shape[6 * j + 2].abs()))
            .unwrap();
        assert!(a.frames.cd[g].is_none(), "grid {g} in basic");
        assert!((t[3 * g + 2] - shape[6 * g + 2]).abs() <= 1e-12 * shape[6 * g + 2].abs());
    }
}
