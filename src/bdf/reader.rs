//! Reading a deck from disk: the executive, case control and bulk data sections, INCLUDE
//! files (quoted, unquoted, continued over lines, nested), relative to the including file.

use std::path::{Path, PathBuf};

use super::bulk::{is_begin_bulk, parallel_worthwhile, read_parallel, strip_comment, Bulk};
use super::case_control::CaseControl;
use super::deck::{CardCounts, Deck};
use super::diagnostics::{Diagnostic, Diagnostics, Location, SourceFiles};
use super::lexer::CardAssembler;
use super::options::ReadOptions;

/// What a read gives: the deck (usable when there are no errors), where it came from, what
/// was wrong with it, and how many of each card were read.
#[derive(Debug)]
pub struct Reading {
    pub deck: Deck,
    pub files: SourceFiles,
    pub diagnostics: Diagnostics,
    pub counts: CardCounts,
}

impl Reading {
    pub fn is_usable(&self) -> bool {
        !self.diagnostics.has_errors()
    }
}

/// How deep INCLUDEs may nest (each level is a frame of the reader's recursion).
const MAX_INCLUDE_DEPTH: usize = 64;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Section {
    Executive,
    Case,
    Bulk,
}

struct Reader {
    files: SourceFiles,
    section: Section,
    bulk: Bulk,
    case_lines: Vec<(String, Location)>,
    /// Canonical paths of the files being read, outermost first, for cycle detection.
    chain: Vec<PathBuf>,
}

impl Reader {
    fn new() -> Reader {
        Reader {
            files: SourceFiles::default(),
            section: Section::Bulk,
            bulk: Bulk::default(),
            case_lines: Vec::new(),
            chain: Vec::new(),
        }
    }

    fn finish(mut self, options: &ReadOptions) -> Reading {
        let mut diags = std::mem::take(&mut self.bulk.diags);
        let mut deck = std::mem::take(&mut self.bulk.deck);
        deck.case = CaseControl::parse(&self.case_lines, &mut diags);
        super::xref::cross_reference(&mut deck, options, &mut diags);
        if let Some(sol) = &deck.exec.sol {
            if let Some(m) = sol.unknown() {
                diags.push(Diagnostic::warning(Some(sol.loc), "SOL", m).strict());
            }
        }
        if options.strict {
            for d in diags.iter_mut().filter(|d| d.strict) {
                d.severity = super::Severity::Error;
            }
        }
        deck.files = self.files.clone();
        Reading {
            deck,
            files: self.files,
            diagnostics: Diagnostics { items: diags },
            counts: std::mem::take(&mut self.bulk.counts).into_map(),
        }
    }
}

/// Reads the deck at `path` and cross-references it.
pub fn read_deck(path: &Path, options: &ReadOptions) -> Reading {
    read_deck_with(path, &[], options)
}

/// Reads the deck at `path`, then each of `extra_bulk` as bulk data, as if the deck's bulk
/// data went on with them (a reference axis of RBE3s kept in a file beside the deck); the
/// deck's ENDDATA does not end them.
pub fn read_deck_with(
    path: &Path,
    extra_bulk: &[std::path::PathBuf],
    options: &ReadOptions,
) -> Reading {
    let mut r = Reader::new();
    r.read_file(path, None, true);
    let ended = r.bulk.ended;
    for extra in extra_bulk {
        r.section = Section::Bulk;
        r.bulk.ended = false;
        r.read_file(extra, None, false);
    }
    let mut reading = r.finish(options);
    whole_file_checks(&mut reading, path, ended, options);
    reading
}

/// What only the whole file shows: a recipe given as a deck, a deck of no card, a main file
/// without ENDDATA (a truncated file, or a bulk-data file given alone; an error under
/// --strict, as NASTRAN stops on it).
fn whole_file_checks(reading: &mut Reading, path: &Path, ended: bool, options: &ReadOptions) {
    let shown = path.display();
    let diags = &mut reading.diagnostics.items;
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
    {
        diags.insert(0, Diagnostic::error(
            None,
            "DECK",
            format!("{shown} is a recipe or an aero file (TOML), not a NASTRAN deck: give a recipe to `reduce`, `validate` or `run`"),
        ));
        return;
    }
    // (A file already refused, unreadable or not text, needs no more words.)
    if diags.iter().any(|d| d.severity == super::Severity::Error) {
        return;
    }
    if reading.counts.is_empty() {
        diags.push(Diagnostic::error(
            None,
            "DECK",
            format!("{shown} holds no bulk data card: an empty deck, or not a deck"),
        ));
        return;
    }
    if !ended {
        let message =
            format!("{shown}: no ENDDATA: the bulk data ends with the file (a truncated file?)");
        diags.push(if options.strict {
            Diagnostic::error(None, "ENDDATA", message)
        } else {
            Diagnostic::warning(None, "ENDDATA", message)
        });
    }
}

/// Reads deck text given in memory (for tests and fuzzing); INCLUDEs resolve against `dir`.
pub fn read_deck_text(text: &str, name: &str, dir: &Path, options: &ReadOptions) -> Reading {
    let mut r = Reader::new();
    let file = r.files.add(&dir.join(name));
    r.section = initial_section(text);
    r.read_text(text, file, dir);
    r.finish(options)
}

/// Where the main file starts: with executive control when it has a CEND, with case control
/// when it has only BEGIN BULK, else it is bulk data alone.
fn initial_section(text: &str) -> Section {
    let mut begin = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with('$') {
            continue;
        }
        let head: String = t.chars().take(10).collect::<String>().to_ascii_uppercase();
        if head.starts_with("CEND") && head[4..].trim().is_empty() {
            return Section::Executive;
        }
        if is_begin_bulk(&head) {
            begin = true;
        }
    }
    if begin {
        Section::Case
    } else {
        Section::Bulk
    }
}

/// The file name of an INCLUDE statement, or what is missing: `Ok(None)` means the quoted
/// name goes on past this line.
fn include_name(rest: &str) -> Result<Option<String>, String> {
    let rest = rest.trim();
    if let Some(q) = rest.strip_prefix('\'').or_else(|| rest.strip_prefix('"')) {
        let quote = rest.as_bytes()[0] as char;
        return Ok(q.find(quote).map(|end| q[..end].to_string()));
    }
    let name = rest.split_whitespace().next().unwrap_or("");
    if name.is_empty() {
        Err("INCLUDE names no file".into())
    } else {
        Ok(Some(name.to_string()))
    }
}

fn is_include(trimmed: &str) -> bool {
    trimmed.len() >= 7
        && trimmed.as_bytes()[..7].eq_ignore_ascii_case(b"INCLUDE")
        && trimmed[7..].starts_with([' ', '\t', '\'', '"'])
}

impl Reader {
    fn error(&mut self, loc: Option<Location>, card: &str, msg: String) {
        self.bulk.diags.push(Diagnostic::error(loc, card, msg));
    }

    /// " (included by a -> b)" for a file read from an INCLUDE, else nothing.
    fn included_by(&self) -> String {
        if self.chain.is_empty() {
            return String::new();
        }
        let names: Vec<String> = self.chain.iter().map(|p| p.display().to_string()).collect();
        format!(" (included by {})", names.join(" -> "))
    }

    fn read_file(&mut self, path: &Path, from: Option<Location>, main: bool) {
        let shown = path.to_path_buf();
        let canonical = std::fs::canonicalize(path).unwrap_or_else(|_| shown.clone());
        if self.chain.contains(&canonical) {
            let mut names: Vec<String> =
                self.chain.iter().map(|p| p.display().to_string()).collect();
            names.push(canonical.display().to_string());
            self.error(
                from,
                "INCLUDE",
                format!("INCLUDE cycle: {}", names.join(" -> ")),
            );
            return;
        }
        if self.chain.len() >= MAX_INCLUDE_DEPTH {
            self.error(
                from,
                "INCLUDE",
                format!(
                    "INCLUDE nested {} deep at '{}': more than {MAX_INCLUDE_DEPTH} files deep is taken for a runaway chain (a deck includes a file that includes ...); flatten the chain",
                    self.chain.len() + 1,
                    shown.display()
                ),
            );
            return;
        }
        // The deck itself is no INCLUDE: its own errors are the file's.
        let card = if from.is_none() { "FILE" } else { "INCLUDE" };
        // Only a regular file is a deck: a FIFO would block the read forever and a device
        // (/dev/zero) would fill memory before any check.
        match std::fs::metadata(path) {
            Ok(m) if !m.is_file() => {
                let what = if m.is_dir() {
                    "a folder"
                } else {
                    "not a regular file (a FIFO, a socket or a device)"
                };
                let msg = format!(
                    "'{}' is {what}: a deck is a file{}",
                    shown.display(),
                    self.included_by()
                );
                self.error(from, card, msg);
                return;
            }
            _ => {}
        }
        let bytes = match std::fs::read(path) {
            Ok(b) => b,
            Err(e) => {
                let msg = format!(
                    "cannot read '{}': {e}{}",
                    shown.display(),
                    self.included_by()
                );
                self.error(from, card, msg);
                return;
            }
        };
        let file = self.files.add(&shown);
        // A UTF-8 byte-order mark is not the first card's name.
        let bytes = match bytes.strip_prefix(b"\xef\xbb\xbf") {
            Some(rest) => rest.to_vec(),
            None => bytes,
        };
        if let Some(pos) = memchr::memchr(0, &bytes) {
            let line = bytes[..pos].iter().filter(|&&b| b == b'\n').count() as u32 + 1;
            let msg = format!(
                "'{}' is not a text deck (a NUL byte at offset {pos})",
                shown.display()
            );
            self.error(Some(Location { file, line }), "FILE", msg);
            return;
        }
        // Valid UTF-8 (almost every deck) is checked fast; anything else is read with
        // replacement characters, which then fail field parsing with a located message.
        let text = match std::str::from_utf8(&bytes) {
            Ok(t) => std::borrow::Cow::Borrowed(t),
            Err(_) => String::from_utf8_lossy(&bytes),
        };
        if main {
            self.section = initial_section(&text);
        }
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        self.chain.push(canonical);
        self.read_text(&text, file, &dir);
        self.chain.pop();
    }

    fn read_text(&mut self, text: &str, file: u32, dir: &Path) {
        let mut asm = CardAssembler::default();
        // A quoted INCLUDE name continued over lines: (text so far, where it began).
        let mut include: Option<(String, Location)> = None;
        let mut parallel_checked = false;
        let bytes = text.as_bytes();
        let mut pos = 0;
        let mut n: u32 = 0;
        while pos < bytes.len() && !self.bulk.ended {
            if self.section == Section::Bulk && !parallel_checked && include.is_none() {
                parallel_checked = true;
                let rest = &text[pos..];
                if parallel_worthwhile(rest) {
                    self.bulk.end_of_text(&mut asm);
                    let part = read_parallel(rest, file, n + 1);
                    self.bulk.merge(part);
                    break;
                }
            }
            let end = memchr::memchr(b'\n', &bytes[pos..]).map_or(bytes.len(), |i| pos + i);
            let raw_line = &text[pos..end];
            pos = end + 1;
            n += 1;
            let loc = Location { file, line: n };
            if let Some((mut acc, at)) = include.take() {
                let part = raw_line.strip_suffix('\r').unwrap_or(raw_line).trim();
                match part.find('\'') {
                    Some(close) => {
                        acc.push_str(&part[..close]);
                        self.include(&acc, at, dir, &mut asm);
                    }
                    None => {
                        acc.push_str(part);
                        include = Some((acc, at));
                    }
                }
                continue;
            }
            if raw_line.starts_with('$') {
                continue;
            }
            let line = strip_comment(raw_line);
            let trimmed = line.trim_start();
            if trimmed.is_empty() {
                continue;
            }
            if is_include(trimmed) {
                match include_name(&trimmed[7..]) {
                    Ok(Some(name)) => self.include(&name, loc, dir, &mut asm),
                    Ok(None) => include = Some((trimmed[7..].trim_start()[1..].to_string(), loc)),
                    Err(m) => self.error(Some(loc), "INCLUDE", m),
                }
                continue;
            }
            match self.section {
                Section::Executive => {
                    let statement = trimmed.trim_end();
                    if statement.eq_ignore_ascii_case("CEND") {
                        self.section = Section::Case;
                    } else if let Err(m) = self.bulk.deck.exec.push_line(statement, loc) {
                        self.error(Some(loc), "SOL", m);
                    }
                }
                Section::Case => {
                    let upper: String = trimmed
                        .chars()
                        .take(12)
                        .collect::<String>()
                        .to_ascii_uppercase();
                    if is_begin_bulk(&upper) {
                        self.section = Section::Bulk;
                    } else {
                        self.case_lines.push((trimmed.trim_end().to_string(), loc));
                    }
                }
                Section::Bulk => {
                    if !self.bulk.line(line, trimmed, loc, &mut asm) {
                        break;
                    }
                }
            }
        }
        if let Some((_, at)) = include {
            self.error(
                Some(at),
                "INCLUDE",
                "the quoted file name is never closed".into(),
            );
        }
        self.bulk.end_of_text(&mut asm);
        self.bulk.note_column_80(&mut asm);
        self.bulk.column_80_warning(file);
    }

    fn include(&mut self, name: &str, at: Location, dir: &Path, asm: &mut CardAssembler) {
        // A card cannot run on across a file boundary; nor can this file's column-80 count.
        self.bulk.end_of_text(asm);
        let mine = self.bulk.past_column_80.take();
        let path = Path::new(name.trim());
        let path = if path.is_absolute() {
            path.to_path_buf()
        } else {
            dir.join(path)
        };
        self.read_file(&path, Some(at), false);
        self.bulk.past_column_80 = mine;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn include_forms() {
        assert_eq!(include_name(" 'geom.inc'"), Ok(Some("geom.inc".into())));
        assert_eq!(include_name(" fem.bdf"), Ok(Some("fem.bdf".into())));
        assert_eq!(include_name(" '/long/path/"), Ok(None));
        assert!(is_include("include 'x'"));
        assert!(is_include("INCLUDE fem.bdf"));
        assert!(!is_include("INCLUDED"));
    }

    #[test]
    fn sections() {
        assert_eq!(
            initial_section("SOL 101\nCEND\nBEGIN BULK\n"),
            Section::Executive
        );
        assert_eq!(initial_section("GRID,1\n"), Section::Bulk);
        assert_eq!(initial_section("TITLE=x\nBEGIN BULK\n"), Section::Case);
    }
}
