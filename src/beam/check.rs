//! What the beam solver requires of a beam-model file before it assembles it, so that a
//! hand-written or damaged file is an error naming the member and the node or element, not a
//! NaN or a panic deep in an eigen-solver.

use fem2beam_converters::beam_model::{BeamModel, Element, Member};

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Checks every number the solver uses: finite positions, orthonormal frames (rows e1, e2,
/// e3, right-handed, to 1e-6), positive finite element lengths, finite stiffness with a
/// positive diagonal, positive shear stiffness where given, finite non-negative masses at
/// nodes of their own member and on elements within them, a node id once per member and,
/// shared by two members, at one place, and constraints on nodes of the model.
pub fn check_model(model: &BeamModel) -> Result<(), String> {
    node_ids(model)?;
    for m in &model.members {
        let at = |what: String| format!("member {}: {what}", m.name);
        nodes_are_sound(m).map_err(at)?;
        for e in &m.elements {
            element_is_sound(m, e).map_err(at)?;
        }
        inertia_is_sound(m).map_err(at)?;
    }
    constraints_name_nodes(model)?;
    springs_are_sound(model)
}

/// Every constraint's node, and the node it ties to, is a node of the model: a writer must
/// not put a hold on a grid no deck has.
fn constraints_name_nodes(model: &BeamModel) -> Result<(), String> {
    for c in &model.constraints {
        let (node, to, _) = c.parts();
        if let Some(id) = std::iter::once(node)
            .chain(to)
            .find(|&id| model.node(id).is_none())
        {
            return Err(format!(
                "{}: node {id} is not in the model",
                super::constraints::describe(c)
            ));
        }
    }
    Ok(())
}

/// A node id names one node of the model: in two members it joins them there, so it must
/// stand at one place; in one member twice, it is a mistake.
fn node_ids(model: &BeamModel) -> Result<(), String> {
    let mut seen: std::collections::HashMap<u32, (&str, [f64; 3])> =
        std::collections::HashMap::new();
    for m in &model.members {
        for n in &m.nodes {
            let Some(&(first, p)) = seen.get(&n.id) else {
                seen.insert(n.id, (&m.name, n.position));
                continue;
            };
            if first == m.name {
                return Err(format!("member {}: node {} is given twice", m.name, n.id));
            }
            if (0..3).any(|k| (p[k] - n.position[k]).abs() > 1e-9 * (1.0 + p[k].abs())) {
                return Err(format!(
                    "node {} is in member {first} at {p:?} and in member {} at {:?}: a node in two members joins them there and must stand at one place (give the second its own id, and a clamped_relative constraint if they are joined)",
                    n.id, m.name, n.position
                ));
            }
        }
    }
    Ok(())
}

/// Finite positions and orthonormal, right-handed frames.
fn nodes_are_sound(m: &Member) -> Result<(), String> {
    for n in &m.nodes {
        if !finite(&n.position) {
            return Err(format!("node {}: a position is not a finite number", n.id));
        }
        let f = nalgebra::Matrix3::from_fn(|i, j| n.frame[i][j]);
        let off = (f * f.transpose() - nalgebra::Matrix3::identity()).amax();
        if !off.is_finite() || off > 1e-6 || f.determinant() < 0.0 {
            return Err(format!(
                "node {}: the frame is not orthonormal and right-handed (rows e1, e2, e3)",
                n.id
            ));
        }
    }
    Ok(())
}

/// An element's length, stiffness, shear, whole section, flexibility, inertia slices and
/// geometry against its nodes'.
fn element_is_sound(m: &Member, e: &Element) -> Result<(), String> {
    let name = format!("element {}-{}", e.nodes[0], e.nodes[1]);
    if !(e.length.is_finite() && e.length > 0.0) {
        return Err(format!("{name}: the length {} is not positive", e.length));
    }
    let k: Vec<f64> = e.stiffness.iter().flatten().copied().collect();
    if !finite(&k) || (0..4).any(|i| e.stiffness[i][i] <= 0.0) {
        return Err(format!(
            "{name}: the stiffness has a number that is not finite or a diagonal term that is not positive"
        ));
    }
    if let Some(s) = e.shear {
        if !(finite(&s) && s[0] > 0.0 && s[1] > 0.0) {
            return Err(format!("{name}: a shear stiffness is not positive"));
        }
    }
    if e.shear_centre.is_some_and(|c| !finite(&c)) {
        return Err(format!("{name}: the shear centre is not finite"));
    }
    if let Some(k6) = &e.stiffness_6x6 {
        if let Err(why) = whole_section_is_elastic(k6) {
            return Err(format!("{name}: stiffness_6x6 {why}"));
        }
    }
    if let Some(f6) = &e.flexibility_6x6 {
        if let Err(why) = whole_section_is_elastic(f6) {
            return Err(format!("{name}: flexibility_6x6 {why}"));
        }
    }
    if e.nodes[0] == e.nodes[1] {
        return Err(format!("{name}: both ends are the same node"));
    }
    for (k, i) in e.inertia.iter().enumerate() {
        if !mass_is_sound(i.mass, &i.cg_offset, &i.inertia) {
            return Err(format!(
                "{name}: inertia slice {}: the mass, CG offset or inertia is not a finite number (or the mass is negative)",
                k + 1
            ));
        }
        // A slice moves with the element's interpolation, which holds between its
        // nodes only.
        if !(i.at >= 0.0 && i.at <= e.length) {
            return Err(format!(
                "{name}: inertia slice {}: `at` {} is not within the element (0 to its length {})",
                k + 1,
                i.at,
                e.length
            ));
        }
    }
    // The element's geometry against its nodes': the solver takes its length from
    // `length` and its frame from the first node, so a length or an order that is
    // not the nodes' is a different beam.
    let node = |id: u32| m.nodes.iter().find(|n| n.id == id);
    let (Some(a), Some(b)) = (node(e.nodes[0]), node(e.nodes[1])) else {
        return Err(format!("{name}: a node is not one of the member's"));
    };
    let span = (0..3)
        .map(|k| (b.position[k] - a.position[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    if span == 0.0 {
        return Err(format!("{name}: its two nodes are at the same point"));
    }
    if (span - e.length).abs() > 1e-3 * span {
        return Err(format!(
            "{name}: the length {} is not the distance between its nodes, {span}",
            e.length
        ));
    }
    // The element runs along its first node's e1 (from the root toward the tip).
    let along: f64 = (0..3)
        .map(|k| (b.position[k] - a.position[k]) * a.frame[0][k])
        .sum();
    if along <= 0.0 {
        return Err(format!(
            "{name}: its nodes run from the tip toward the root (against node {}'s e1); an element's first node is the one nearer the root",
            a.id
        ));
    }
    Ok(())
}

/// Lumped inertia at the member's own nodes, finite and of no negative mass.
fn inertia_is_sound(m: &Member) -> Result<(), String> {
    for i in &m.inertia {
        if !m.nodes.iter().any(|n| n.id == i.node) {
            return Err(format!(
                "a lumped inertia names node {}, which is not among its nodes",
                i.node
            ));
        }
        if !mass_is_sound(i.mass, &i.cg_offset, &i.inertia) {
            return Err(format!(
                "node {}: the lumped mass, CG offset or inertia is not a finite number (or the mass is negative)",
                i.node
            ));
        }
    }
    Ok(())
}

/// A mass that is finite and not negative, with a finite CG offset and inertia.
fn mass_is_sound(mass: f64, cg_offset: &[f64; 3], inertia: &[[f64; 3]; 3]) -> bool {
    mass.is_finite() && mass >= 0.0 && finite(cg_offset) && finite(inertia.as_flattened())
}

/// Springs finite and symmetric, with no negative diagonal term; a `held` constraint's
/// components 1 to 6, each once, at least one.
fn springs_are_sound(model: &BeamModel) -> Result<(), String> {
    for c in &model.constraints {
        if let fem2beam_converters::beam_model::Constraint::Held { node, components } = c {
            let mut seen = [false; 6];
            let sound = !components.is_empty()
                && components.iter().all(|&k| {
                    (1..=6).contains(&k) && !std::mem::replace(&mut seen[k as usize - 1], true)
                });
            if !sound {
                return Err(format!(
                    "held node {node}: the components {components:?} must be 1 to 6 (translations, then rotations), each once"
                ));
            }
        }
        if let fem2beam_converters::beam_model::Constraint::Spring {
            node, stiffness, ..
        } = c
        {
            let k = nalgebra::Matrix6::from_fn(|r, c| stiffness[r][c]);
            let scale = k.amax();
            if !finite(&stiffness.concat())
                || (0..6).any(|i| k[(i, i)] < 0.0)
                || (k - k.transpose()).amax() > 1e-9 * scale
            {
                return Err(format!(
                    "spring at node {node}: the stiffness must be finite and symmetric with no negative diagonal term"
                ));
            }
        }
    }
    Ok(())
}

/// A whole 6x6 section, or an element's flexibility, must be finite, symmetric (to
/// round-off: it is written symmetric) and positive definite, as an elastic body's is.
fn whole_section_is_elastic(k: &[[f64; 6]; 6]) -> Result<(), String> {
    let m = nalgebra::Matrix6::from_fn(|i, j| k[i][j]);
    if m.iter().any(|v| !v.is_finite()) {
        return Err("has a number that is not finite".into());
    }
    if (0..6).any(|i| m[(i, i)] <= 0.0) {
        return Err("has a diagonal term that is not positive".into());
    }
    let unit = nalgebra::Matrix6::from_fn(|i, j| m[(i, j)] / (m[(i, i)] * m[(j, j)]).sqrt());
    if (unit - unit.transpose()).amax() > 1e-9 {
        return Err("is not symmetric".into());
    }
    if !crate::numerics::positive_definite_scaled(&m) {
        return Err("is not positive definite".into());
    }
    Ok(())
}
