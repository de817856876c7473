//! VTK XML unstructured grids (`.vtu`, the format ParaView reads; VTK's "XML File Formats"):
//! points, cells of any VTK type, and named arrays over the points and the cells, written
//! as ASCII (Float64 and Int64). [`beam_vtu`] lays a beam model out so: the nodes as points,
//! each element a line cell (VTK_LINE, 3) and each one-node member (a body carried on a
//! spring) a vertex cell (VTK_VERTEX, 1); per point its lumped mass and its frame's axes,
//! per cell its member and its section's diagonal terms, and any fields given over the nodes
//! (mode shapes: translations and rotations, basic) as point vectors, ready for ParaView's
//! Warp By Vector. fem2beam's built-up mesh is written through [`UnstructuredGrid`] too.

use crate::beam_model::BeamModel;

/// VTK's cell types that fem2beam writes.
pub const VERTEX: u8 = 1;
pub const LINE: u8 = 3;
pub const TRIANGLE: u8 = 5;
pub const QUAD: u8 = 9;

/// An array's numbers.
#[derive(Clone, Debug, PartialEq)]
pub enum Values {
    Real(Vec<f64>),
    Int(Vec<i64>),
}

/// A named array over the points or the cells, `components` numbers per point or cell.
#[derive(Clone, Debug, PartialEq)]
pub struct DataArray {
    pub name: String,
    pub components: usize,
    pub values: Values,
}

impl DataArray {
    pub fn real(name: impl Into<String>, components: usize, values: Vec<f64>) -> Self {
        DataArray {
            name: name.into(),
            components,
            values: Values::Real(values),
        }
    }
    pub fn int(name: impl Into<String>, values: Vec<i64>) -> Self {
        DataArray {
            name: name.into(),
            components: 1,
            values: Values::Int(values),
        }
    }
    fn len(&self) -> usize {
        match &self.values {
            Values::Real(v) => v.len(),
            Values::Int(v) => v.len(),
        }
    }
}

/// One piece of an unstructured grid.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UnstructuredGrid {
    /// Written as an XML comment at the top.
    pub comment: String,
    pub points: Vec<[f64; 3]>,
    /// Each cell's VTK type and its points (indices into `points`).
    pub cells: Vec<(u8, Vec<usize>)>,
    pub point_data: Vec<DataArray>,
    pub cell_data: Vec<DataArray>,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn array(out: &mut String, kind: &str, name: &str, components: usize, values: &[String]) {
    out.push_str(&format!(
        "        <DataArray type=\"{kind}\" Name=\"{}\" NumberOfComponents=\"{components}\" format=\"ascii\">\n",
        escape(name)
    ));
    for chunk in values.chunks(6 * components.max(1)) {
        out.push_str("          ");
        out.push_str(&chunk.join(" "));
        out.push('\n');
    }
    out.push_str("        </DataArray>\n");
}

fn write(out: &mut String, a: &DataArray) {
    match &a.values {
        Values::Real(v) => {
            let t: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
            array(out, "Float64", &a.name, a.components, &t);
        }
        Values::Int(v) => {
            let t: Vec<String> = v.iter().map(|x| x.to_string()).collect();
            array(out, "Int64", &a.name, a.components, &t);
        }
    }
}

impl UnstructuredGrid {
    /// The `.vtu` text. Every array must hold `components` numbers per point (or cell),
    /// and every cell name points that exist.
    pub fn to_vtu(&self) -> Result<String, String> {
        let (np, nc) = (self.points.len(), self.cells.len());
        for (what, arrays, n) in [
            ("point", &self.point_data, np),
            ("cell", &self.cell_data, nc),
        ] {
            for a in arrays {
                if a.len() != a.components * n {
                    return Err(format!(
                        "{what} array {}: {} numbers for {n} {what}s of {} components",
                        a.name,
                        a.len(),
                        a.components
                    ));
                }
            }
        }
        if let Some(c) = self.cells.iter().find(|c| c.1.iter().any(|&p| p >= np)) {
            return Err(format!(
                "a cell names point {:?}, beyond the {np} points",
                c.1
            ));
        }
        let mut out = String::from("<?xml version=\"1.0\"?>\n");
        out.push_str(&format!(
            "<!-- {} -->\n",
            escape(&self.comment).replace("--", "- -")
        ));
        out.push_str("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
        out.push_str(&format!(
            "    <Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{nc}\">\n      <Points>\n"
        ));
        let xyz: Vec<f64> = self.points.iter().flatten().copied().collect();
        write(&mut out, &DataArray::real("position", 3, xyz));
        out.push_str("      </Points>\n      <Cells>\n");
        let conn: Vec<i64> = self
            .cells
            .iter()
            .flat_map(|c| c.1.iter().map(|&p| p as i64))
            .collect();
        write(&mut out, &DataArray::int("connectivity", conn));
        let mut end = 0;
        let offsets: Vec<i64> = self
            .cells
            .iter()
            .map(|c| {
                end += c.1.len() as i64;
                end
            })
            .collect();
        write(&mut out, &DataArray::int("offsets", offsets));
        let types: Vec<String> = self.cells.iter().map(|c| c.0.to_string()).collect();
        array(&mut out, "UInt8", "types", 1, &types);
        out.push_str("      </Cells>\n      <PointData>\n");
        for a in &self.point_data {
            write(&mut out, a);
        }
        out.push_str("      </PointData>\n      <CellData>\n");
        for a in &self.cell_data {
            write(&mut out, a);
        }
        out.push_str("      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
        Ok(out)
    }
}

/// A field over points: six components per point, the translations then the rotations,
/// basic (a mode shape).
pub struct NodeField {
    pub name: String,
    pub values: Vec<[f64; 6]>,
}

impl NodeField {
    /// The field as two point vectors, "`name` translation" and "`name` rotation".
    pub fn arrays(&self) -> [DataArray; 2] {
        let part = |r: std::ops::Range<usize>| {
            self.values
                .iter()
                .flat_map(|v| v[r.clone()].to_vec())
                .collect()
        };
        [
            DataArray::real(format!("{} translation", self.name), 3, part(0..3)),
            DataArray::real(format!("{} rotation", self.name), 3, part(3..6)),
        ]
    }
}

/// The model's node ids, each once, in the order its members list them (a node two members
/// share is one point).
pub fn node_order(model: &BeamModel) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::new();
    for n in model.members.iter().flat_map(|m| &m.nodes) {
        if !out.contains(&n.id) {
            out.push(n.id);
        }
    }
    out
}

/// The beam model as a `.vtu`; `fields` must each hold one value per node of
/// [`node_order`].
pub fn beam_vtu(model: &BeamModel, fields: &[NodeField]) -> Result<String, String> {
    let ids = node_order(model);
    let at = |id: u32| ids.iter().position(|&x| x == id);
    let node = |id: u32| model.node(id).expect("a listed node");
    let mut grid = UnstructuredGrid {
        comment: format!(
            "fem2beam beam model of {} ({}); members: {}",
            model.header.provenance.deck,
            model.header.provenance.units,
            model
                .members
                .iter()
                .enumerate()
                .map(|(i, m)| format!("{i} {}", m.name))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        points: ids.iter().map(|&id| node(id).position).collect(),
        ..Default::default()
    };
    let (mut member, mut diagonal) = (Vec::new(), Vec::new());
    for (mi, m) in model.members.iter().enumerate() {
        for e in &m.elements {
            let (Some(a), Some(b)) = (at(e.nodes[0]), at(e.nodes[1])) else {
                return Err(format!(
                    "member {}: an element names a node it does not have",
                    m.name
                ));
            };
            grid.cells.push((LINE, vec![a, b]));
            member.push(mi as i64);
            diagonal.push((0..4).map(|k| e.stiffness[k][k]).collect::<Vec<_>>());
        }
        if m.elements.is_empty() {
            for p in m.nodes.iter().filter_map(|n| at(n.id)) {
                grid.cells.push((VERTEX, vec![p]));
                member.push(mi as i64);
                diagonal.push(vec![0.0; 4]);
            }
        }
    }
    let mut mass = vec![0.0; ids.len()];
    for i in model.members.iter().flat_map(|m| &m.inertia) {
        if let Some(k) = at(i.node) {
            mass[k] += i.mass;
        }
    }
    grid.point_data
        .push(DataArray::real("lumped mass", 1, mass));
    grid.point_data.push(DataArray::int(
        "node id",
        ids.iter().map(|&i| i as i64).collect(),
    ));
    for (k, axis) in ["e1", "e2", "e3"].iter().enumerate() {
        let v: Vec<f64> = ids.iter().flat_map(|&id| node(id).frame[k]).collect();
        grid.point_data.push(DataArray::real(*axis, 3, v));
    }
    for f in fields {
        grid.point_data.extend(f.arrays());
    }
    grid.cell_data.push(DataArray::int("member", member));
    let names = [
        "EA (k11)",
        "GJ (k22)",
        "EI out of plane (k33)",
        "EI in plane (k44)",
    ];
    for (k, name) in names.iter().enumerate() {
        let v = diagonal.iter().map(|d| d[k]).collect();
        grid.cell_data.push(DataArray::real(*name, 1, v));
    }
    grid.to_vtu()
}
