//! A beam model as a VTK XML unstructured grid (`.vtu`, the format ParaView reads; VTK's
//! "XML File Formats"): the nodes as points, each element a line cell (VTK_LINE, 3) and each
//! one-node member (a body carried on a spring) a vertex cell (VTK_VERTEX, 1); per point its
//! lumped mass and its frame's axes, per cell its member and its section's diagonal terms,
//! and any fields given over the nodes (mode shapes: translations and rotations, basic) as
//! point vectors, ready for ParaView's Warp By Vector. ASCII, Float64 and Int64.

use crate::beam_model::BeamModel;

/// A field over the model's nodes in [`node_order`]: six components per node, the
/// translations then the rotations, basic.
pub struct NodeField {
    pub name: String,
    pub values: Vec<[f64; 6]>,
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

fn reals(v: impl IntoIterator<Item = f64>) -> Vec<String> {
    v.into_iter().map(|x| format!("{x:e}")).collect()
}

/// A cell: its member's index, its points, its VTK type and its section's diagonal.
type Cell = (usize, Vec<usize>, u8, [f64; 4]);

/// Each element a line, each one-node member a vertex.
fn cells(model: &BeamModel, ids: &[u32]) -> Result<Vec<Cell>, String> {
    let at = |id: u32| ids.iter().position(|&x| x == id);
    let mut out = Vec::new();
    for (mi, m) in model.members.iter().enumerate() {
        for e in &m.elements {
            let (Some(a), Some(b)) = (at(e.nodes[0]), at(e.nodes[1])) else {
                return Err(format!(
                    "member {}: an element names a node it does not have",
                    m.name
                ));
            };
            let k = &e.stiffness;
            out.push((mi, vec![a, b], 3, [k[0][0], k[1][1], k[2][2], k[3][3]]));
        }
        if m.elements.is_empty() {
            out.extend(
                m.nodes
                    .iter()
                    .filter_map(|n| at(n.id))
                    .map(|p| (mi, vec![p], 1, [0.0; 4])),
            );
        }
    }
    Ok(out)
}

/// The `.vtu` text; `fields` must each hold one value per node of [`node_order`].
pub fn beam_vtu(model: &BeamModel, fields: &[NodeField]) -> Result<String, String> {
    let ids = node_order(model);
    for f in fields {
        if f.values.len() != ids.len() {
            return Err(format!(
                "field {}: {} values for {} nodes",
                f.name,
                f.values.len(),
                ids.len()
            ));
        }
    }
    let cells = cells(model, &ids)?;
    let mut out = String::from("<?xml version=\"1.0\"?>\n");
    out.push_str(&format!(
        "<!-- fem2beam beam model of {} ({}); members: {} -->\n",
        escape(&model.header.provenance.deck),
        escape(&model.header.provenance.units),
        model
            .members
            .iter()
            .enumerate()
            .map(|(i, m)| format!("{i} {}", escape(&m.name)))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    out.push_str("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
    out.push_str(&format!(
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n      <Points>\n",
        ids.len(),
        cells.len()
    ));
    let node = |id: u32| model.node(id).expect("a listed node");
    let points: Vec<f64> = ids.iter().flat_map(|&id| node(id).position).collect();
    array(&mut out, "Float64", "position", 3, &reals(points));
    out.push_str("      </Points>\n      <Cells>\n");
    let conn: Vec<String> = cells
        .iter()
        .flat_map(|c| c.1.iter().map(|p| p.to_string()))
        .collect();
    array(&mut out, "Int64", "connectivity", 1, &conn);
    let mut end = 0;
    let offsets: Vec<String> = cells
        .iter()
        .map(|c| {
            end += c.1.len();
            end.to_string()
        })
        .collect();
    array(&mut out, "Int64", "offsets", 1, &offsets);
    let types: Vec<String> = cells.iter().map(|c| c.2.to_string()).collect();
    array(&mut out, "UInt8", "types", 1, &types);
    out.push_str("      </Cells>\n      <PointData>\n");
    point_data(&mut out, model, &ids, fields);
    out.push_str("      </PointData>\n      <CellData>\n");
    let member: Vec<String> = cells.iter().map(|c| c.0.to_string()).collect();
    array(&mut out, "Int64", "member", 1, &member);
    let names = [
        "EA (k11)",
        "GJ (k22)",
        "EI out of plane (k33)",
        "EI in plane (k44)",
    ];
    for (k, name) in names.iter().enumerate() {
        array(
            &mut out,
            "Float64",
            name,
            1,
            &reals(cells.iter().map(|c| c.3[k])),
        );
    }
    out.push_str("      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    Ok(out)
}

/// Per point: the lumped mass, the node id, the frame's axes and each field's translations
/// and rotations.
fn point_data(out: &mut String, model: &BeamModel, ids: &[u32], fields: &[NodeField]) {
    let node = |id: u32| model.node(id).expect("a listed node");
    let mut mass = vec![0.0; ids.len()];
    for i in model.members.iter().flat_map(|m| &m.inertia) {
        if let Some(k) = ids.iter().position(|&x| x == i.node) {
            mass[k] += i.mass;
        }
    }
    array(out, "Float64", "lumped mass", 1, &reals(mass));
    let id_text: Vec<String> = ids.iter().map(|i| i.to_string()).collect();
    array(out, "Int64", "node id", 1, &id_text);
    for (k, axis) in ["e1", "e2", "e3"].iter().enumerate() {
        let v: Vec<f64> = ids.iter().flat_map(|&id| node(id).frame[k]).collect();
        array(out, "Float64", axis, 3, &reals(v));
    }
    for f in fields {
        let t: Vec<f64> = f.values.iter().flat_map(|v| v[..3].to_vec()).collect();
        let r: Vec<f64> = f.values.iter().flat_map(|v| v[3..].to_vec()).collect();
        array(
            out,
            "Float64",
            &format!("{} translation", f.name),
            3,
            &reals(t),
        );
        array(
            out,
            "Float64",
            &format!("{} rotation", f.name),
            3,
            &reals(r),
        );
    }
}
