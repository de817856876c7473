//! AVL's geometry file (`.avl`, AVL's user guide, "Geometry input file") read into the
//! lattice's surfaces, so that a user's AVL model and fem2beam's lattice are the same
//! lattice (docs/method.md, "Vortex lattice").
//!
//! Read: the header (title, Mach, iYsym iZsym Zsym, Sref Cref Bref, Xref Yref Zref, an
//! optional CDp), SURFACE (Nchord Cspace [Nspan Sspace]), SECTION (Xle Yle Zle Chord Ainc
//! [Nspan Sspace]), YDUPLICATE 0, SCALE, TRANSLATE, ANGLE, NACA (4 digits), AIRFOIL and
//! AFILE (the mean line of the coordinates), COMPONENT/INDEX. Kept out with a note, as
//! they do not change a solution at zero deflection and no viscous polar: CONTROL, DESIGN,
//! CDCL. Kept out with a warning, as they change AVL's answer: BODY and BFILE (fem2beam has
//! no slender bodies), CLAF, a Mach number above zero (no Prandtl-Glauert here), a
//! surface-wide Nspan over more than two sections (shared out by the sections' spans where
//! AVL moves its nodes onto them). Refused: iYsym -1, iZsym (ground effect), YDUPLICATE
//! off y = 0, NOWAKE, NOALBE, NOLOAD, anything else unknown. Sections with their own Nspan
//! and Sspace are AVL's exactly: each pair of sections becomes a surface of its own.

use std::path::{Path, PathBuf};

use super::airfoil::{naca4_mean_line, parse_dat, CamberLine};
use super::vlm::{Lattice, Reference, Section, Spacing, Surface};

/// AVL 3.40's default vortex core between components (VRCOREC, VRCOREW): the radius over
/// the inducing strip's chord and over its width.
pub const VRCORE: [f64; 2] = [0.0, 2.0];

/// An AVL geometry, as far as the lattice goes.
#[derive(Clone, Debug)]
pub struct AvlGeometry {
    pub title: String,
    pub mach: f64,
    pub reference: Reference,
    pub surfaces: Vec<Surface>,
    /// Each surface's component: AVL's COMPONENT index where given, else one per SURFACE
    /// (the pieces of a SURFACE split by its sections, and its mirror image, share it).
    pub components: Vec<usize>,
    /// What was read but not modelled, each naming its line.
    pub notes: Vec<String>,
    /// What was read and changes AVL's answer: the numbers are not AVL's there.
    pub warnings: Vec<String>,
}

impl AvlGeometry {
    /// The lattice as AVL solves it: its components, and the vortex core between them.
    pub fn lattice(&self) -> Result<Lattice, String> {
        let mut l = Lattice::new(&self.surfaces)?;
        l.components = self.components.clone();
        l.core = VRCORE;
        Ok(l)
    }
}

/// Reads an AVL file; AFILE names are taken beside it.
pub fn read(path: &Path) -> Result<AvlGeometry, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse(
        text.strip_prefix('\u{feff}').unwrap_or(&text),
        &path.display().to_string(),
        &base,
    )
}

/// One significant line: its number (1-based) and its text less any comment.
struct Line<'a> {
    number: usize,
    text: &'a str,
}

/// The line's text up to a comment ('!' or '#'), trimmed.
fn strip(s: &str) -> &str {
    let end = s.find(['!', '#']).unwrap_or(s.len());
    s[..end].trim()
}

fn numbers(line: &Line, name: &str, file: &str) -> Result<Vec<f64>, String> {
    line.text
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| {
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{file}:{}: {name}: '{t}' is not a finite number",
                        line.number
                    )
                })
        })
        .collect()
}

/// The keyword a line starts with (AVL reads the first four letters), if it is one.
fn keyword(text: &str) -> Option<String> {
    let word = text.split_whitespace().next()?;
    if !word.chars().next()?.is_ascii_alphabetic() {
        return None;
    }
    let up = word.to_ascii_uppercase();
    Some(up.chars().take(4).collect())
}

type Lines<'a> = std::iter::Peekable<std::vec::IntoIter<Line<'a>>>;

/// The data line after a keyword's, less its comment.
fn data_line<'a>(
    it: &mut Lines<'a>,
    what: &str,
    file: &str,
    at: usize,
) -> Result<Line<'a>, String> {
    it.next()
        .map(|d| Line {
            number: d.number,
            text: strip(d.text),
        })
        .ok_or_else(|| format!("{file}:{at}: {what}: the file ends"))
}

/// A section as read: itself, its own Nspan and Sspace where given, its mean line.
type SectionRead = (Section, Option<(usize, Spacing)>, CamberLine);

/// A surface being read.
struct Building {
    name: String,
    line: usize,
    chord_panels: usize,
    chord_spacing: Spacing,
    /// The surface-wide Nspan and Sspace, where given.
    span: Option<(usize, Spacing)>,
    mirror: bool,
    /// COMPONENT's index, where given.
    component: Option<i64>,
    scale: [f64; 3],
    translate: [f64; 3],
    angle: f64,
    /// Per section: the section, its own Nspan and Sspace, its mean line.
    sections: Vec<SectionRead>,
}

fn spacing(p: f64, file: &str, line: usize) -> Result<Spacing, String> {
    Spacing::from_avl(p).map_err(|e| format!("{file}:{line}: {e}"))
}

fn count(v: f64, what: &str, file: &str, line: usize) -> Result<usize, String> {
    if v >= 1.0 && v.fract() == 0.0 && v <= 10_000.0 {
        Ok(v as usize)
    } else {
        Err(format!(
            "{file}:{line}: {what} {v}: a whole number from 1 to 10000"
        ))
    }
}

/// Parses AVL geometry text; `file` names it in messages, `base` is where AFILE looks.
pub fn parse(text: &str, file: &str, base: &Path) -> Result<AvlGeometry, String> {
    let mut it = data_lines(text).into_iter().peekable();
    let Header {
        title,
        mach,
        reference,
        iysym,
        mut notes,
        mut warnings,
    } = read_header(&mut it, file)?;
    let mut surfaces = Vec::new();
    // Each surface's component key: COMPONENT's index, or the SURFACE's own count.
    let mut keys: Vec<(bool, i64)> = Vec::new();
    let mut current: Option<Building> = None;
    let mut counted = 0i64;
    let mut finish = |b: Building, out: &mut Vec<Surface>, warnings: &mut Vec<String>| {
        counted += 1;
        let key = b.component.map_or((false, counted), |c| (true, c));
        surface_of(b, iysym == 1, file, warnings).map(|s| {
            keys.extend(std::iter::repeat_n(key, s.len()));
            out.extend(s)
        })
    };
    let mut skipping = false;
    while let Some(l) = it.next() {
        let text = strip(l.text);
        if text.is_empty() {
            continue;
        }
        let Some(key) = keyword(text) else {
            if skipping {
                continue;
            }
            return Err(format!(
                "{file}:{}: '{text}': a keyword was expected here",
                l.number
            ));
        };
        let at = l.number;
        let in_surface = |c: &Option<Building>| {
            c.is_some()
                .then_some(())
                .ok_or_else(|| format!("{file}:{}: {key} outside a SURFACE", l.number))
        };
        skipping = false;
        match key.as_str() {
            "SURF" => {
                if let Some(b) = current.take() {
                    finish(b, &mut surfaces, &mut warnings)?;
                }
                current = Some(surface_start(&mut it, file, l.number)?);
            }
            "SECT" => {
                in_surface(&current)?;
                let b = current.as_mut().expect("checked");
                b.sections.push(section_line(&mut it, file, at)?);
            }
            "NACA" | "AIRF" | "AFIL" => {
                in_surface(&current)?;
                let mean = camber_of(&key, &mut it, file, base, at)?;
                set_camber(&mut current, mean, file, l.number)?;
            }
            "YDUP" | "SCAL" | "TRAN" | "ANGL" | "COMP" | "INDE" => {
                in_surface(&current)?;
                let b = current.as_mut().expect("checked");
                surface_attribute(&key, b, &mut it, file, at)?;
            }
            "CONT" | "DESI" | "CDCL" | "CLAF" => {
                let d = data_line(&mut it, &key, file, at)?;
                if key == "CLAF" {
                    warnings.push(format!("{file}:{}: CLAF not modelled: the control points stay at CLAF 1, so this section's lift differs from AVL's", d.number));
                } else {
                    notes.push(format!("{file}:{}: {key} not modelled (no deflection, no viscous polar: the induced answer is the same)", d.number));
                }
            }
            "BODY" | "BFIL" => {
                warnings.push(format!(
                    "{file}:{}: {key} not modelled (fem2beam has no slender bodies): the body's effect on AVL's answer is missing",
                    l.number
                ));
                if let Some(b) = current.take() {
                    finish(b, &mut surfaces, &mut warnings)?;
                }
                if key == "BODY" {
                    it.next();
                }
                skipping = true;
            }
            "NOWA" | "NOAL" | "NOLO" => {
                return Err(format!(
                    "{file}:{}: {text}: not modelled; without it every surface sheds a wake, follows alpha and beta and carries load",
                    l.number
                ));
            }
            _ => {
                return Err(format!(
                    "{file}:{}: '{text}': not an AVL keyword fem2beam reads",
                    l.number
                ));
            }
        }
    }
    if let Some(b) = current.take() {
        finish(b, &mut surfaces, &mut warnings)?;
    }
    if surfaces.is_empty() {
        return Err(format!("{file}: no SURFACE"));
    }
    let components = component_indices(&keys);
    Ok(AvlGeometry {
        title,
        mach,
        reference,
        surfaces,
        components,
        notes,
        warnings,
    })
}

/// Each surface's component, numbered in the order the keys first appear (COMPONENT's
/// index, or the SURFACE's own count where it names none).
fn component_indices(keys: &[(bool, i64)]) -> Vec<usize> {
    let mut distinct: Vec<(bool, i64)> = Vec::new();
    keys.iter()
        .map(|k| {
            distinct.iter().position(|d| d == k).unwrap_or_else(|| {
                distinct.push(*k);
                distinct.len() - 1
            })
        })
        .collect()
}

/// The file's lines that hold data (not blank, not comments), numbered as in the file.
fn data_lines(text: &str) -> Vec<Line<'_>> {
    text.lines()
        .enumerate()
        .map(|(i, raw)| Line {
            number: i + 1,
            text: raw,
        })
        .filter(|l| {
            let t = l.text.trim_start();
            !t.is_empty() && !t.starts_with('#') && !t.starts_with('!')
        })
        .collect()
}

/// What the lines before the first SURFACE say.
struct Header {
    title: String,
    mach: f64,
    reference: Reference,
    /// 1 where the geometry is mirrored about y = 0 (iYsym).
    iysym: i64,
    notes: Vec<String>,
    warnings: Vec<String>,
}

/// The title, Mach, symmetry, reference and moment-point lines, and an optional CDp line.
fn read_header(it: &mut Lines, file: &str) -> Result<Header, String> {
    let mut next = |what: &str| {
        it.next()
            .ok_or_else(|| format!("{file}: the file ends before its {what}"))
    };
    let title = next("title")?.text.trim().to_string();
    let line = next("Mach number")?;
    let mach = *numbers(
        &Line {
            number: line.number,
            text: strip(line.text),
        },
        "Mach",
        file,
    )?
    .first()
    .ok_or_else(|| format!("{file}:{}: the Mach number is missing", line.number))?;
    let header = |what: &str, n: usize, l: Line| -> Result<Vec<f64>, String> {
        let v = numbers(
            &Line {
                number: l.number,
                text: strip(l.text),
            },
            what,
            file,
        )?;
        if v.len() < n {
            return Err(format!("{file}:{}: {what}: {n} numbers expected", l.number));
        }
        Ok(v)
    };
    let sym = header("iYsym iZsym Zsym", 3, next("symmetry line")?)?;
    let refs = header("Sref Cref Bref", 3, next("reference area, chord and span")?)?;
    let point = header("Xref Yref Zref", 3, next("moment reference point")?)?;
    let mut notes = Vec::new();
    let mut warnings = Vec::new();
    if mach != 0.0 {
        warnings.push(format!(
            "{file}: Mach {mach}: the lattice is incompressible here (AVL applies Prandtl-Glauert)"
        ));
    }
    let iysym = sym[0].round() as i64;
    if iysym < 0 {
        return Err(format!(
            "{file}: iYsym -1 (an antisymmetric image) is not modelled; give the whole geometry or iYsym 1"
        ));
    }
    if sym[1].round() as i64 != 0 {
        return Err(format!(
            "{file}: iZsym {} (a ground or ceiling plane) is not modelled",
            sym[1]
        ));
    }
    if !(refs[0] > 0.0 && refs[1] > 0.0 && refs[2] > 0.0) {
        return Err(format!(
            "{file}: Sref, Cref and Bref must be positive ({}, {}, {})",
            refs[0], refs[1], refs[2]
        ));
    }
    let reference = Reference {
        area: refs[0],
        chord: refs[1],
        span: refs[2],
        point: [point[0], point[1], point[2]],
    };
    // An optional CDp line: a line of one number before the first keyword.
    if let Some(l) = it.peek() {
        if keyword(strip(l.text)).is_none() {
            let l = it.next().expect("peeked");
            numbers(
                &Line {
                    number: l.number,
                    text: strip(l.text),
                },
                "CDp",
                file,
            )?;
            notes.push(format!(
                "{file}:{}: CDp (profile drag) is not in the induced drag",
                l.number
            ));
        }
    }
    Ok(Header {
        title,
        mach,
        reference,
        iysym,
        notes,
        warnings,
    })
}

/// A SURFACE's name and its Nchord Cspace [Nspan Sspace] line, at line `at`.
fn surface_start(it: &mut Lines, file: &str, at: usize) -> Result<Building, String> {
    let name = it
        .next()
        .map(|n| n.text.trim().to_string())
        .ok_or_else(|| format!("{file}:{at}: SURFACE: the file ends"))?;
    let d = data_line(it, "Nchord Cspace", file, at)?;
    let v = numbers(&d, "Nchord Cspace [Nspan Sspace]", file)?;
    if v.len() < 2 {
        return Err(format!(
            "{file}:{}: SURFACE {name}: Nchord and Cspace expected",
            d.number
        ));
    }
    let span = if v.len() >= 4 {
        Some((
            count(v[2], "Nspan", file, d.number)?,
            spacing(v[3], file, d.number)?,
        ))
    } else {
        None
    };
    Ok(Building {
        name,
        line: at,
        chord_panels: count(v[0], "Nchord", file, d.number)?,
        chord_spacing: spacing(v[1], file, d.number)?,
        span,
        mirror: false,
        component: None,
        scale: [1.0; 3],
        translate: [0.0; 3],
        angle: 0.0,
        sections: Vec::new(),
    })
}

/// A SECTION's Xle Yle Zle Chord Ainc [Nspan Sspace] line, flat until a camber is given.
fn section_line(it: &mut Lines, file: &str, at: usize) -> Result<SectionRead, String> {
    let d = data_line(it, "Xle Yle Zle Chord Ainc", file, at)?;
    let v = numbers(&d, "Xle Yle Zle Chord Ainc [Nspan Sspace]", file)?;
    if v.len() < 5 {
        return Err(format!(
            "{file}:{}: SECTION: Xle Yle Zle Chord Ainc expected",
            d.number
        ));
    }
    if v[3].is_nan() || v[3] <= 0.0 {
        return Err(format!(
            "{file}:{}: SECTION: the chord {} must be positive",
            d.number, v[3]
        ));
    }
    let span = if v.len() >= 7 {
        Some((
            count(v[5], "Nspan", file, d.number)?,
            spacing(v[6], file, d.number)?,
        ))
    } else {
        None
    };
    Ok((
        Section {
            leading_edge: [v[0], v[1], v[2]],
            chord: v[3],
            incidence_deg: v[4],
        },
        span,
        CamberLine::flat(),
    ))
}

/// The mean line a NACA, AIRFOIL or AFILE keyword at line `at` gives: NACA's four digits,
/// AIRFOIL's coordinates up to the next keyword, AFILE's file beside the AVL file.
fn camber_of(
    key: &str,
    it: &mut Lines,
    file: &str,
    base: &Path,
    at: usize,
) -> Result<CamberLine, String> {
    match key {
        "NACA" => {
            let d = data_line(it, "NACA digits", file, at)?;
            let digits = d.text.split_whitespace().next().unwrap_or("");
            naca4_mean_line(digits, 400)
                .map_err(|e| format!("{file}:{}: NACA {digits}: {e}", d.number))
        }
        "AIRF" => {
            let mut body = String::new();
            while let Some(p) = it.peek() {
                if keyword(strip(p.text)).is_some() {
                    break;
                }
                body.push_str(strip(p.text));
                body.push('\n');
                it.next();
            }
            mean_line(&body).map_err(|e| format!("{file}:{at}: AIRFOIL: {e}"))
        }
        _ => {
            let d = data_line(it, "AFILE name", file, at)?;
            let name: PathBuf = base.join(d.text.trim().trim_matches('"'));
            let text = std::fs::read_to_string(&name)
                .map_err(|e| format!("{file}:{}: AFILE {}: {e}", d.number, name.display()))?;
            mean_line(&text)
                .map_err(|e| format!("{file}:{}: AFILE {}: {e}", d.number, name.display()))
        }
    }
}

/// A surface-wide keyword's line: YDUPLICATE (about y = 0 only), SCALE, TRANSLATE, ANGLE,
/// COMPONENT (or INDEX).
fn surface_attribute(
    key: &str,
    b: &mut Building,
    it: &mut Lines,
    file: &str,
    at: usize,
) -> Result<(), String> {
    let name = match key {
        "YDUP" => "YDUPLICATE",
        "SCAL" => "SCALE",
        "TRAN" => "TRANSLATE",
        "ANGL" => "ANGLE",
        "COMP" => "COMPONENT",
        _ => "INDEX",
    };
    let d = data_line(it, name, file, at)?;
    let v = numbers(&d, name, file)?;
    match key {
        "YDUP" => {
            if v.first().copied().unwrap_or(0.0) != 0.0 {
                return Err(format!(
                    "{file}:{}: YDUPLICATE {}: only the plane y = 0 is modelled",
                    d.number, v[0]
                ));
            }
            b.mirror = true;
        }
        "SCAL" | "TRAN" => {
            if v.len() < 3 {
                return Err(format!(
                    "{file}:{}: {name}: three numbers expected",
                    d.number
                ));
            }
            if key == "SCAL" {
                b.scale = [v[0], v[1], v[2]];
            } else {
                b.translate = [v[0], v[1], v[2]];
            }
        }
        "ANGL" => b.angle = v.first().copied().unwrap_or(0.0),
        _ => b.component = Some(v.first().copied().unwrap_or(0.0).round() as i64),
    }
    Ok(())
}

/// The last section read takes the mean line.
fn set_camber(
    current: &mut Option<Building>,
    mean: CamberLine,
    file: &str,
    line: usize,
) -> Result<(), String> {
    let b = current.as_mut().expect("checked by the caller");
    let last = b
        .sections
        .last_mut()
        .ok_or_else(|| format!("{file}:{line}: an airfoil before any SECTION"))?;
    last.2 = mean;
    Ok(())
}

/// The mean line of airfoil coordinates (x y per line, around the section).
fn mean_line(text: &str) -> Result<CamberLine, String> {
    let foil = parse_dat(text)?;
    let (unit, _) = foil.normalised();
    Ok(unit.camber_line(400))
}

/// The surface as the lattice takes it: scaled, translated and pitched as AVL does. Where
/// every pair of sections has the same Nspan and Sspace (or there are two sections), one
/// surface, AVL's own lattice; else one surface per pair of sections, the surface-wide
/// Nspan shared by their y-z lengths (with a warning: AVL places those nodes otherwise).
fn surface_of(
    b: Building,
    iysym: bool,
    file: &str,
    warnings: &mut Vec<String>,
) -> Result<Vec<Surface>, String> {
    let n = b.sections.len();
    if n < 2 {
        return Err(format!(
            "{file}:{}: SURFACE {}: two SECTIONs or more are needed",
            b.line, b.name
        ));
    }
    let sections: Vec<Section> = b
        .sections
        .iter()
        .map(|(s, ..)| Section {
            leading_edge: std::array::from_fn(|k| s.leading_edge[k] * b.scale[k] + b.translate[k]),
            chord: s.chord * b.scale[0],
            incidence_deg: s.incidence_deg + b.angle,
        })
        .collect();
    let camber: Vec<CamberLine> = b.sections.iter().map(|(.., c)| c.clone()).collect();
    // Per pair of sections: its strips and their spacing.
    let regions: Vec<(usize, Spacing)> = match b.span {
        Some((total, sspace)) if n > 2 => {
            warnings.push(format!(
                "{file}:{}: SURFACE {}: a surface-wide Nspan over {n} sections is shared out by their spans, each spaced on its own; AVL spaces the whole surface and moves nodes onto the sections, so these strips are not AVL's (give each SECTION its Nspan and Sspace to match)",
                b.line, b.name
            ));
            let length = |k: usize| {
                let (a, c) = (sections[k].leading_edge, sections[k + 1].leading_edge);
                ((c[1] - a[1]).powi(2) + (c[2] - a[2]).powi(2)).sqrt()
            };
            let all: f64 = (0..n - 1).map(length).sum();
            (0..n - 1)
                .map(|k| {
                    let share = total as f64 * length(k) / all.max(f64::MIN_POSITIVE);
                    ((share.round() as usize).max(1), sspace)
                })
                .collect()
        }
        Some(span) => vec![span],
        None => b.sections[..n - 1]
            .iter()
            .map(|(_, s, _)| {
                s.ok_or_else(|| {
                    format!(
                        "{file}:{}: SURFACE {}: no Nspan on the SURFACE line or on its SECTIONs",
                        b.line, b.name
                    )
                })
            })
            .collect::<Result<_, _>>()?,
    };
    let flat = |c: &[CamberLine]| c.iter().all(|m| m.z.iter().all(|z| *z == 0.0));
    let mirror = b.mirror || iysym;
    let one = |name: String, secs: Vec<Section>, cam: Vec<CamberLine>, (span, spacing)| Surface {
        name,
        sections: secs,
        span_panels: span,
        span_spacing: spacing,
        chord_panels: b.chord_panels,
        chord_spacing: b.chord_spacing,
        mirror,
        camber: if flat(&cam) { Vec::new() } else { cam },
    };
    if regions.windows(2).all(|w| w[0] == w[1]) {
        return Ok(vec![one(b.name.clone(), sections, camber, regions[0])]);
    }
    Ok((0..n - 1)
        .map(|k| {
            one(
                format!("{} ({}-{})", b.name, k + 1, k + 2),
                sections[k..k + 2].to_vec(),
                camber[k..k + 2].to_vec(),
                regions[k],
            )
        })
        .collect())
}
