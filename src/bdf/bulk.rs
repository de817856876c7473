//! The bulk data section: lines into typed cards. A large stretch of bulk data with no
//! INCLUDE in it (the mesh file of a real deck) is cut at card starts into chunks that are
//! read in parallel, one chunk a thread at a time, and merged in file order, so that the
//! result and its diagnostics are those of a sequential read.

use rayon::prelude::*;

use super::deck::{CardCounts, Deck};
use super::diagnostics::{Diagnostic, Location};
use super::lexer::{CardAssembler, RawCard};

/// Below this many bytes a stretch is read on one thread: splitting costs more than it saves.
const PARALLEL_MIN: usize = 4 << 20;
/// Target chunk size for parallel reads.
const CHUNK: usize = 2 << 20;

/// Card counts by name, kept in order of first appearance. Decks write cards in long runs of
/// one name, so the last name looked up is tried first.
#[derive(Debug, Default)]
pub struct NameCounts {
    names: Vec<(String, usize)>,
    last: usize,
}

impl NameCounts {
    pub fn count(&mut self, name: &str) {
        self.add(name, 1);
    }
    fn add(&mut self, name: &str, n: usize) {
        if let Some(e) = self.names.get_mut(self.last).filter(|e| e.0 == name) {
            e.1 += n;
            return;
        }
        match self.names.iter().position(|e| e.0 == name) {
            Some(i) => {
                self.names[i].1 += n;
                self.last = i;
            }
            None => {
                self.names.push((name.to_string(), n));
                self.last = self.names.len() - 1;
            }
        }
    }
    pub fn into_map(self) -> CardCounts {
        self.names.into_iter().collect()
    }
}

/// What bulk-data lines give: the typed cards, their counts, and the problems found.
#[derive(Default)]
pub struct Bulk {
    pub deck: Deck,
    pub counts: NameCounts,
    pub diags: Vec<Diagnostic>,
    /// ENDDATA was read: nothing after it counts.
    pub ended: bool,
    /// Fixed-format lines with text past column 80 in the current file: (first, count).
    pub past_column_80: Option<(u32, u32)>,
}

/// Strips a `$` comment and the line end.
pub fn strip_comment(line: &str) -> &str {
    let line = line.strip_suffix('\r').unwrap_or(line);
    match memchr::memchr(b'$', line.as_bytes()) {
        Some(i) => &line[..i],
        None => line,
    }
}

/// `BEGIN BULK`, `BEGIN,BULK`, `BEGIN SUPER=n` or a bare `BEGIN` (upper case given).
pub fn is_begin_bulk(upper: &str) -> bool {
    let u = upper.trim_start();
    u.starts_with("BEGIN BULK")
        || u.starts_with("BEGIN,BULK")
        || u.starts_with("BEGIN SUPER")
        || u.trim() == "BEGIN"
}

impl Bulk {
    pub fn take_card(&mut self, card: &RawCard) {
        self.counts.count(&card.name);
        self.deck.add(card, &mut self.diags);
    }

    /// One bulk-data line: `line` with its comment stripped, `trimmed` without leading
    /// blanks and not empty. Returns false at ENDDATA.
    pub fn line(
        &mut self,
        line: &str,
        trimmed: &str,
        loc: Location,
        asm: &mut CardAssembler,
    ) -> bool {
        let b = trimmed.as_bytes();
        if b.len() >= 7 && b[..7].eq_ignore_ascii_case(b"ENDDATA") {
            self.end_of_text(asm);
            self.ended = true;
            return false;
        }
        if (b[0] | 0x20) == b'b' && is_begin_bulk(&trimmed.to_ascii_uppercase()) {
            return true; // BEGIN SUPER=n: the parts are read as one model
        }
        if asm.push_line(line, loc, &mut self.diags) {
            self.take_card(asm.done());
        }
        true
    }

    /// The end of a stretch of text (a file, a chunk, an INCLUDE): the card in progress ends.
    pub fn end_of_text(&mut self, asm: &mut CardAssembler) {
        if asm.finish(&mut self.diags) {
            self.take_card(asm.done());
        }
    }

    /// Notes what the assembler saw past column 80 (at the end of its stretch of text).
    pub fn note_column_80(&mut self, asm: &mut CardAssembler) {
        if let Some((line, count)) = asm.past_column_80.take() {
            let e = self.past_column_80.get_or_insert((line, 0));
            e.0 = e.0.min(line);
            e.1 += count;
        }
    }

    /// The warning for text past column 80 in one file's lines (at the end of the file).
    pub fn column_80_warning(&mut self, file: u32) {
        if let Some((line, count)) = self.past_column_80.take() {
            self.diags.push(Diagnostic::warning(
                Some(Location { file, line }),
                "BULK DATA",
                format!("{count} fixed-format line(s) carry text past column 80; it was ignored"),
            ));
        }
    }

    /// Appends what a later stretch of the same deck gave.
    pub fn merge(&mut self, other: Bulk) {
        for (name, n) in other.counts.names {
            self.counts.add(&name, n);
        }
        self.deck.merge(other.deck, &mut self.diags);
        self.diags.extend(other.diags);
        self.ended |= other.ended;
        if let Some((line, count)) = other.past_column_80 {
            let e = self.past_column_80.get_or_insert((line, 0));
            e.0 = e.0.min(line);
            e.1 += count;
        }
    }
}

/// Lines that start (after blanks) with INCLUDE: those need the sequential reader.
pub fn has_include(text: &str) -> bool {
    let b = text.as_bytes();
    let starts = std::iter::once(0).chain(memchr::memchr_iter(b'\n', b).map(|i| i + 1));
    starts.into_iter().any(|s| {
        let rest = &b[s.min(b.len())..];
        let k = rest
            .iter()
            .position(|&c| c != b' ' && c != b'\t')
            .unwrap_or(rest.len());
        rest.len() >= k + 7 && rest[k..k + 7].eq_ignore_ascii_case(b"INCLUDE")
    })
}

/// Whether a stretch of bulk data is worth reading in parallel.
pub fn parallel_worthwhile(text: &str) -> bool {
    text.len() >= PARALLEL_MIN && rayon::current_num_threads() > 1 && !has_include(text)
}

/// Reads the lines of `text` (no INCLUDE among them), the first being line `first_line`.
fn read_stretch(text: &str, file: u32, first_line: u32) -> Bulk {
    let mut bulk = Bulk::default();
    let mut asm = CardAssembler::default();
    // Lines found with memchr: str::split('\n') costs a char search and compare per line.
    let bytes = text.as_bytes();
    let ends = memchr::memchr_iter(b'\n', bytes).chain(std::iter::once(bytes.len()));
    let mut start = 0;
    for (n, end) in ends.enumerate() {
        let raw = &text[start..end];
        start = end + 1;
        if raw.starts_with('$') {
            continue;
        }
        let line = strip_comment(raw);
        let trimmed = line.trim_start();
        if trimmed.is_empty() {
            continue;
        }
        let loc = Location {
            file,
            line: first_line + n as u32,
        };
        if !bulk.line(line, trimmed, loc, &mut asm) {
            break;
        }
    }
    bulk.end_of_text(&mut asm);
    bulk.note_column_80(&mut asm);
    bulk
}

/// Card-start lines of the few card types that make up the bulk of a large deck.
#[derive(Default)]
struct CardStarts([usize; BIG_CARDS.len()]);

/// The card types worth reserving table space for.
const BIG_CARDS: [&str; 8] = [
    "GRID", "CQUAD4", "CTRIA3", "CBAR", "CBEAM", "CROD", "CONM2", "PLOAD4",
];

impl CardStarts {
    fn add(&mut self, o: &CardStarts) {
        for (a, b) in self.0.iter_mut().zip(o.0) {
            *a += b;
        }
    }
    fn by_name(&self) -> Vec<(&'static str, usize)> {
        BIG_CARDS.iter().copied().zip(self.0).collect()
    }
}

/// Lines in a chunk, and the card-start lines of the big card types (an upper bound: a
/// start line may still be a bad card).
fn scan_chunk(c: &str) -> (u32, CardStarts) {
    let b = c.as_bytes();
    let mut starts = CardStarts::default();
    let mut lines = 0;
    let mut at = 0;
    loop {
        let rest = &b[at..];
        let name_end = rest
            .iter()
            .take(9)
            .position(|&x| matches!(x, b' ' | b',' | b'\t' | b'*' | b'\n' | b'\r'));
        if let Some(k) = name_end.filter(|&k| k > 0) {
            if let Some(i) = BIG_CARDS
                .iter()
                .position(|n| n.as_bytes().eq_ignore_ascii_case(&rest[..k]))
            {
                starts.0[i] += 1;
            }
        }
        match memchr::memchr(b'\n', rest) {
            Some(i) => {
                lines += 1;
                at += i + 1;
            }
            None => break,
        }
    }
    (lines, starts)
}

/// Reads `text` (bulk data with no INCLUDE, starting at line `first_line` of `file`) in
/// parallel chunks cut where a line starts a card.
pub fn read_parallel(text: &str, file: u32, first_line: u32) -> Bulk {
    read_parallel_chunked(text, file, first_line, CHUNK)
}

fn read_parallel_chunked(text: &str, file: u32, first_line: u32, chunk: usize) -> Bulk {
    let b = text.as_bytes();
    let mut cuts = vec![0];
    let mut at = chunk;
    while at < b.len() {
        // The next line that starts with a letter starts a card: no card spans the cut.
        let Some(off) = b[at..]
            .windows(2)
            .position(|w| w[0] == b'\n' && w[1].is_ascii_alphabetic())
        else {
            break;
        };
        let cut = at + off + 1;
        cuts.push(cut);
        at = cut + chunk;
    }
    cuts.push(b.len());
    let chunks: Vec<&str> = cuts.windows(2).map(|w| &text[w[0]..w[1]]).collect();
    // First pass: lines per chunk (for line numbers) and card starts (to size the tables
    // once, so that merging waves never copies a large table).
    let scans: Vec<(u32, CardStarts)> = chunks.par_iter().map(|c| scan_chunk(c)).collect();
    let mut firsts = Vec::with_capacity(chunks.len());
    let mut line = first_line;
    let mut starts = CardStarts::default();
    for (n, s) in &scans {
        firsts.push(line);
        line += n;
        starts.add(s);
    }
    let mut out = Bulk::default();
    out.deck.reserve(&starts.by_name());
    let threads = rayon::current_num_threads().max(1);
    let jobs: Vec<(&str, u32)> = chunks.into_iter().zip(firsts).collect();
    // One chunk per thread at a time, merged before the next wave: memory stays at the deck
    // plus one wave of partial tables.
    for wave in jobs.chunks(threads) {
        let parts: Vec<Bulk> = wave
            .par_iter()
            .map(|&(c, l)| read_stretch(c, file, l))
            .collect();
        for p in parts {
            let ended = p.ended;
            out.merge(p);
            if ended {
                return out;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deck with every line form, a bad card, text past column 80 and cards after ENDDATA.
    fn deck_text() -> String {
        let mut s = String::new();
        for g in 1..=400 {
            match g % 4 {
                0 => s.push_str(&format!("GRID,{g},,{}.,0.,0.\n", g)),
                1 => s.push_str(&format!(
                    "GRID*   {g:>16}{:16}{:>16}{:>16}*\n*       {:>16}\n",
                    "",
                    format!("{g}."),
                    "1.",
                    "0."
                )),
                2 => s.push_str(&format!(
                    "$ comment {g}\nGRID    {g:>8}        {:>8}      2.      0.{:>40}\n",
                    format!("{g}."),
                    "past80"
                )),
                _ => s.push_str(&format!(
                    "GRID    {g:>8}        {:>8}      3.      0.\n",
                    format!("{g}.")
                )),
            }
        }
        s.push_str("GRID           0\n");
        for e in 1..300 {
            s.push_str(&format!(
                "CQUAD4,{e},1,{},{},{},{}\n+,,1,.5,.5,.5,.5\n",
                e,
                e + 1,
                e + 2,
                e + 3
            ));
        }
        s.push_str("ENDDATA\nGRID,9999,,0.,0.,0.\n");
        s
    }

    #[test]
    fn parallel_read_equals_sequential_read() {
        let text = deck_text();
        let seq = read_stretch(&text, 0, 1);
        for chunk in [64, 1000, 10_000] {
            let par = read_parallel_chunked(&text, 0, 1, chunk);
            assert_eq!(par.deck, seq.deck, "chunk {chunk}");
            assert_eq!(par.deck.grids.locs, seq.deck.grids.locs, "chunk {chunk}");
            assert_eq!(par.deck.cquad4.locs, seq.deck.cquad4.locs, "chunk {chunk}");
            assert_eq!(par.counts.names, seq.counts.names, "chunk {chunk}");
            assert_eq!(par.diags, seq.diags, "chunk {chunk}");
            assert_eq!(par.past_column_80, seq.past_column_80, "chunk {chunk}");
            assert!(par.ended);
        }
        assert_eq!(seq.deck.grids.len(), 400); // GRID 0 is an error; GRID 9999 follows ENDDATA
        assert_eq!(seq.diags.len(), 1);
        assert_eq!(seq.past_column_80.map(|p| p.1), Some(100));
    }

    #[test]
    fn include_lines_are_found() {
        assert!(has_include("GRID,1\n  include 'x.bdf'\n"));
        assert!(has_include("INCLUDE a"));
        assert!(!has_include("GRID,1\n$ include x\n"));
    }
}
