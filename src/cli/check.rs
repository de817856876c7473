//! `fem2beam check DECK [--json FILE] [--strict]`.
//!
//! JSON schema (version 1):
//! ```text
//! { "schema": "fem2beam-check/1", "deck": path, "files": [path, ...],
//!   "sol": { "number": 101 | null, "name": "SESTATIC" | null } | null,
//!   "usable": bool,
//!   "counts": { "GRID": n, ... },            every card read, by name
//!   "unsupported": { "CAERO1": n, ... },     cards kept as text
//!   "warnings": [ diagnostic ], "errors": [ diagnostic ] }
//! diagnostic = { "file": path | null, "line": n | null, "card": "CQUAD4", "id": n | null,
//!                "message": text, "related": { "file": path, "line": n } | null }
//! ```

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Args;
use serde_json::{json, Value};

use fem2beam::bdf::{read_deck, Diagnostic, ReadOptions, Reading, SourceFiles};
use fem2beam::report::atomic::write_atomic;

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The deck (.bdf, .dat, .nas): executive and case control optional.
    pub deck: PathBuf,
    /// Write the report as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Treat cards fem2beam does not model as errors.
    #[arg(long)]
    pub strict: bool,
    /// Print at most this many diagnostics of each kind (the JSON has all of them).
    #[arg(long, default_value_t = 50)]
    pub max_messages: usize,
}

fn diag_json(d: &Diagnostic, files: &SourceFiles) -> Value {
    json!({
        "file": d.location.map(|l| files.path(l.file).display().to_string()),
        "line": d.location.map(|l| l.line),
        "card": d.card,
        "id": d.id,
        "message": d.message,
        "related": d.related.map(|l| json!({ "file": files.path(l.file).display().to_string(), "line": l.line })),
    })
}

pub fn report_json(reading: &Reading, deck: &std::path::Path) -> Value {
    let counts: BTreeMap<&str, usize> = reading
        .counts
        .iter()
        .map(|(k, v)| (k.as_str(), *v))
        .collect();
    let mut unsupported: BTreeMap<&str, usize> = BTreeMap::new();
    for c in &reading.deck.unsupported.items {
        *unsupported.entry(c.name.as_str()).or_default() += 1;
    }
    let sol = reading
        .deck
        .exec
        .sol
        .as_ref()
        .map(|s| json!({ "number": s.number, "name": s.name }));
    json!({
        "schema": "fem2beam-check/1",
        "deck": deck.display().to_string(),
        "files": reading.files.paths().iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
        "sol": sol,
        "usable": reading.is_usable(),
        "counts": counts,
        "unsupported": unsupported,
        "warnings": reading.diagnostics.warnings().map(|d| diag_json(d, &reading.files)).collect::<Vec<_>>(),
        "errors": reading.diagnostics.errors().map(|d| diag_json(d, &reading.files)).collect::<Vec<_>>(),
    })
}

pub fn run(a: CheckArgs) -> Result<ExitCode, String> {
    let reading = read_deck(&a.deck, &ReadOptions { strict: a.strict });
    let r = &reading;
    say!(
        "deck: {} ({} file(s))",
        a.deck.display(),
        r.files.paths().len()
    );
    if let Some(s) = &r.deck.exec.sol {
        match (&s.number, &s.name) {
            (Some(n), Some(name)) => say!("SOL {n} ({name})"),
            (Some(n), None) => say!("SOL {n}"),
            (None, Some(name)) => say!("SOL {name}"),
            _ => {}
        }
    }
    let mut counts: Vec<(&String, &usize)> = r.counts.iter().collect();
    counts.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    let total: usize = r.counts.values().sum();
    say!("cards: {total}");
    for (name, n) in &counts {
        say!("  {name:<10} {n:>9}");
    }
    let mut unsupported: BTreeMap<&str, usize> = BTreeMap::new();
    for c in &r.deck.unsupported.items {
        *unsupported.entry(c.name.as_str()).or_default() += 1;
    }
    if !unsupported.is_empty() {
        let list: Vec<String> = unsupported
            .iter()
            .map(|(k, v)| format!("{k} {v}"))
            .collect();
        say!("kept as text (not modelled): {}", list.join(", "));
    }
    let print = |label: &str, items: Vec<&Diagnostic>| {
        if items.is_empty() {
            return;
        }
        say!("{label}: {}", items.len());
        for d in items.iter().take(a.max_messages) {
            say!("{}", d.render(&r.files));
        }
        if items.len() > a.max_messages {
            say!("... and {} more (see --json)", items.len() - a.max_messages);
        }
    };
    print("warnings", r.diagnostics.warnings().collect());
    print("errors", r.diagnostics.errors().collect());
    say!(
        "{}",
        if r.is_usable() {
            "usable: yes"
        } else {
            "usable: no"
        }
    );
    if let Some(path) = &a.json {
        let text =
            serde_json::to_string_pretty(&report_json(r, &a.deck)).map_err(|e| e.to_string())?;
        write_atomic(path, text.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    Ok(if r.is_usable() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
