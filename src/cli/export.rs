//! `fem2beam export MODEL --to nastran|vtk|avl|sharpy [--out FILE] ...`: a beam-model file
//! as a NASTRAN stick deck for SOL 103 (see `fem2beam::stick::deck_out`), a VTK grid with
//! its modes, an AVL geometry file of the lifting members (`fem2beam::aero::avl_out`) or
//! SHARPy's case inputs (`fem2beam::stick::sharpy_fem`, `fem2beam::aero::sharpy_aero`).
//! Prints what it wrote and what the file does not hold.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, ValueEnum};

use fem2beam::stick::deck_out::{as_written, stick_deck, ElementForm, StickOptions};
use fem2beam_converters::BeamModel;

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Format {
    /// A NASTRAN bulk-data stick deck (SOL 103).
    Nastran,
    /// A VTK XML unstructured grid (.vtu) for ParaView: the beam and its modes.
    Vtk,
    /// An AVL geometry file of the lifting members an aero file names (needs --aero).
    Avl,
    /// SHARPy's case inputs as one JSON (the FEM file's datasets, and the aerodynamics
    /// file's with --aero), with the Python script that writes them as CASE.fem.h5 and
    /// CASE.aero.h5.
    Sharpy,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Elements {
    /// CBEAM/PBEAM; what PBEAM cannot hold is dropped and listed.
    Beam,
    /// GENEL: the beam solver's element exactly.
    General,
}

#[derive(Args, Debug)]
pub struct ExportArgs {
    /// The beam-model file (JSON).
    pub model: PathBuf,
    /// The format to write.
    #[arg(long = "to", value_enum)]
    pub to: Format,
    /// The file to write (default: the model's name with .bdf, .vtu, .avl or .sharpy.json).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// How the beam elements are written.
    #[arg(long, value_enum, default_value = "beam")]
    pub elements: Elements,
    /// Modes: EIGRL's number (nastran), the mode shapes written (vtk).
    #[arg(long, default_value_t = 10, value_parser = super::options::at_least_one)]
    pub modes: usize,
    /// PARAM WTMASS for the deck, where the model's masses are weights (as the deck it came
    /// from had them); sharpy: the masses are multiplied by it.
    #[arg(long, value_parser = super::options::mass_factor)]
    pub wtmass: Option<f64>,
    /// avl, sharpy: the aero file whose surfaces are written.
    #[arg(long)]
    pub aero: Option<PathBuf>,
    /// avl: the model is a half model, mirrored about y = 0 (YDUPLICATE 0).
    #[arg(long)]
    pub mirror: bool,
    /// avl: chordwise panels per surface (cosine spaced); sharpy: surface_m (uniform).
    #[arg(long, default_value_t = 8, value_parser = super::options::at_least_one)]
    pub chord_panels: usize,
    /// avl: spanwise panels between two nodes.
    #[arg(long, default_value_t = 4, value_parser = super::options::at_least_one)]
    pub span_panels: usize,
}

pub fn run(a: ExportArgs) -> Result<ExitCode, String> {
    let text = std::fs::read_to_string(&a.model)
        .map_err(|e| format!("cannot read {}: {e}", a.model.display()))?;
    let model = match BeamModel::from_json(&text).map_err(|e| e.to_string()) {
        Ok(m) => m,
        Err(e) => {
            say!("error: {}: {e}", a.model.display());
            return Ok(ExitCode::from(1));
        }
    };
    match a.to {
        Format::Vtk => return vtk(&a, &model),
        Format::Avl => return avl(&a, &model),
        Format::Sharpy => return sharpy(&a, &model),
        Format::Nastran => {}
    }
    let options = StickOptions {
        elements: match a.elements {
            Elements::Beam => ElementForm::Beam,
            Elements::General => ElementForm::General,
        },
        modes: a.modes,
        wtmass: a.wtmass,
    };
    let deck = match stick_deck(&model, &options) {
        Ok(d) => d,
        Err(e) => {
            say!("error: {}: {e}", a.model.display());
            return Ok(ExitCode::from(1));
        }
    };
    let out = a.out.unwrap_or_else(|| a.model.with_extension("bdf"));
    fem2beam::report::atomic::write_atomic(&out, deck.text.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    let counts: Vec<String> = deck
        .counts
        .iter()
        .map(|(card, n)| format!("{n} {card}"))
        .collect();
    say!("wrote {} ({})", out.display(), counts.join(", "));
    for n in &deck.notes {
        say!("note: {n}");
    }
    let written = as_written(&model, options.elements);
    if written != model {
        say!(
            "{}",
            what_it_costs(&model, &written, "deck", options.wtmass, options.modes)
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// Where a written file drops, lumps or spreads something: how far the model it holds
/// (`written`) moves the beam model's frequencies (both by the beam solver), as a line to
/// print.
fn what_it_costs(
    model: &BeamModel,
    written: &BeamModel,
    what: &str,
    wtmass: Option<f64>,
    modes: usize,
) -> String {
    let hz = |m: &BeamModel| {
        fem2beam::beam::modal::modes(m, wtmass.unwrap_or(1.0), modes)
            .map(|(_, modes)| modes.iter().map(|m| m.frequency_hz).collect::<Vec<f64>>())
    };
    let (want, got) = match (hz(model), hz(written)) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => {
            return format!(
                "note: the frequencies the {what} gives could not be compared with the model's: {e}"
            )
        }
    };
    let top = want.iter().cloned().fold(0.0, f64::max);
    let (k, worst) = want
        .iter()
        .zip(&got)
        .enumerate()
        // Rigid-body modes (0 Hz) have no relative error.
        .filter(|(_, (w, _))| **w > 1e-6 * top)
        .map(|(k, (w, g))| (k + 1, (g - w) / w))
        .fold(
            (0, 0.0f64),
            |a, b| if b.1.abs() > a.1.abs() { b } else { a },
        );
    if worst.abs() < 1e-5 {
        return format!(
            "the {what}'s first {} frequencies (of the model as written, by the beam solver) are the beam model's within 0.001%",
            want.len()
        );
    }
    format!(
        "the {what}'s first {} frequencies (of the model as written, by the beam solver) differ from the beam model's by up to {:+.3}% (mode {k})",
        want.len(),
        100.0 * worst
    )
}

/// The beam and its first modes (by the beam solver, masses times `--wtmass`) as a `.vtu`.
fn vtk(a: &ExportArgs, model: &BeamModel) -> Result<ExitCode, String> {
    use fem2beam_converters::vtk::{beam_vtu, node_order, NodeField};
    if let Err(e) = fem2beam::beam::check::check_model(model) {
        say!("error: {}: {e}", a.model.display());
        return Ok(ExitCode::from(1));
    }
    let (ids, modes) = match fem2beam::beam::modal::modes(model, a.wtmass.unwrap_or(1.0), a.modes) {
        Ok(m) => m,
        Err(e) => {
            say!("error: {}: the modes: {e}", a.model.display());
            return Ok(ExitCode::from(1));
        }
    };
    // Each point's place in the modes' shapes (the solver's node order).
    let slots: Option<Vec<usize>> = node_order(model)
        .iter()
        .map(|id| ids.iter().position(|x| x == id))
        .collect();
    let Some(slots) = slots else {
        say!(
            "error: {}: a node is not among the modes' nodes",
            a.model.display()
        );
        return Ok(ExitCode::from(1));
    };
    let fields: Vec<NodeField> = modes
        .iter()
        .enumerate()
        .map(|(k, m)| NodeField {
            name: format!("mode {} ({:.4} Hz)", k + 1, m.frequency_hz),
            values: slots
                .iter()
                .map(|&i| std::array::from_fn(|c| m.shape[6 * i + c]))
                .collect(),
        })
        .collect();
    let text = beam_vtu(model, &fields).map_err(|e| format!("{}: {e}", a.model.display()))?;
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| a.model.with_extension("vtu"));
    fem2beam::report::atomic::write_atomic(&out, text.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    say!(
        "wrote {} ({} points, {} mode shapes as point vectors: Warp By Vector on 'mode k translation' shows each)",
        out.display(),
        slots.len(),
        fields.len()
    );
    Ok(ExitCode::SUCCESS)
}

/// The lifting members as an AVL file: the lattice fem2beam solves for them.
fn avl(a: &ExportArgs, model: &BeamModel) -> Result<ExitCode, String> {
    use fem2beam::aero::avl_out::{avl_file, AvlOptions};
    let Some(aero) = &a.aero else {
        say!("error: --to avl needs --aero FILE, the aero file whose surfaces to write");
        return Ok(ExitCode::from(2));
    };
    let mut controls = 0;
    let written = fem2beam::beam::check::check_model(model)
        .and_then(|_| fem2beam::aero::aero_file::AeroFile::read(aero))
        .and_then(|file| {
            controls = file.control.len();
            let o = AvlOptions {
                chord_panels: a.chord_panels,
                span_panels: a.span_panels,
                mirror: a.mirror,
            };
            avl_file(model, &file, &o)
        });
    let file = match written {
        Ok(f) => f,
        Err(e) => {
            say!("error: {}: {e}", a.model.display());
            return Ok(ExitCode::from(1));
        }
    };
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| a.model.with_extension("avl"));
    fem2beam::report::atomic::write_atomic(&out, file.text.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    say!(
        "wrote {} ({} surfaces; Sref {:.6e}, Cref {:.6e}, Bref {:.6e}; flat sections: the aero file's lift slopes, zero-lift angles, moments and cd0 stay with its strips{})",
        out.display(),
        file.surfaces.len(),
        file.reference.area,
        file.reference.chord,
        file.reference.span,
        if controls > 0 {
            format!(", and its {controls} control surface(s) are not written (no CONTROL)")
        } else {
            String::new()
        }
    );
    Ok(ExitCode::SUCCESS)
}

/// SHARPy's case as one JSON, the script that makes its HDF5 files beside it, and what the
/// case costs: the frequencies of the model read back from it against the model's.
fn sharpy(a: &ExportArgs, model: &BeamModel) -> Result<ExitCode, String> {
    use fem2beam::stick::sharpy_fem::{model_of_case, sharpy_structure};
    use fem2beam_converters::sharpy::{SharpyCase, FORMAT, H5_SCRIPT};
    let fail = |e: String| {
        say!("error: {}: {e}", a.model.display());
        Ok(ExitCode::from(1))
    };
    let structure = match sharpy_structure(model) {
        Ok(s) => s,
        Err(e) => return fail(e.to_string()),
    };
    let mut notes = structure.notes.clone();
    let aero = match &a.aero {
        None => None,
        Some(path) => {
            let made = fem2beam::aero::aero_file::AeroFile::read(path).and_then(|file| {
                fem2beam::aero::sharpy_aero::sharpy_aero(model, &file, &structure, a.chord_panels)
            });
            match made {
                Ok((aero, more)) => {
                    notes.extend(more);
                    Some(aero)
                }
                Err(e) => return fail(e),
            }
        }
    };
    let out = a.out.clone().unwrap_or_else(|| {
        let stem = a.model.file_stem().unwrap_or_default().to_string_lossy();
        a.model.with_file_name(format!("{stem}.sharpy.json"))
    });
    let name = out.file_name().unwrap_or_default().to_string_lossy();
    let case_name = name
        .strip_suffix(".json")
        .unwrap_or(&name)
        .trim_end_matches(".sharpy")
        .to_string();
    let case = SharpyCase {
        format: FORMAT.into(),
        case: case_name.clone(),
        fem2beam: structure.origin.clone(),
        fem: structure.fem.clone(),
        aero,
    };
    let back = match model_of_case(&case) {
        Ok(m) => m,
        Err(e) => return fail(format!("the case does not read back: {e}")),
    };
    // SHARPy has no WTMASS: masses in weight units are written as masses.
    let mut case = case;
    if let Some(w) = a.wtmass {
        case.fem.scale_mass(w);
        notes.push(format!(
            "masses and inertias multiplied by WTMASS {w} (SHARPy takes masses)"
        ));
    }
    let script = out.with_file_name("fem2beam_sharpy_h5.py");
    fem2beam::report::atomic::write_atomic(&out, case.to_json().as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    fem2beam::report::atomic::write_atomic(&script, H5_SCRIPT.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", script.display()))?;
    say!(
        "wrote {} ({} elements of three nodes, {} nodes, {} lumped masses{}) and {}",
        out.display(),
        case.fem.num_elem,
        case.fem.num_node,
        case.fem.lumped_mass.len(),
        case.aero.as_ref().map_or(String::new(), |a| format!(
            ", {} lifting surfaces",
            a.surface_m.len()
        )),
        script.display()
    );
    say!(
        "python3 {} {} writes {case_name}.fem.h5{} beside it (needs numpy and h5py)",
        script.display(),
        out.display(),
        if case.aero.is_some() {
            format!(" and {case_name}.aero.h5")
        } else {
            String::new()
        }
    );
    for n in &notes {
        say!("note: {n}");
    }
    say!("{}", what_it_costs(model, &back, "case", a.wtmass, a.modes));
    Ok(ExitCode::SUCCESS)
}
