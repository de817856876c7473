//! Issue 18: the library's import graph runs one way. docs/architecture.md lists the
//! top-level modules lowest first (its `<!-- layers: ... -->` line); every path into
//! another module (`crate::x` in the library, `fem2beam::x` in the binary) must point to an
//! earlier layer, which leaves no circle. Comments are read too: a doc link to a higher
//! layer is a dependency of the reader's understanding, and is kept out as well.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn layers() -> Vec<String> {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/architecture.md"))
        .unwrap();
    let line = doc
        .lines()
        .find_map(|l| l.trim().strip_prefix("<!-- layers:"))
        .expect("docs/architecture.md lists the layers");
    line.trim_end_matches("-->")
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

fn rust_files(dir: &Path, into: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, into);
        } else if p.extension().is_some_and(|x| x == "rs") {
            into.push(p);
        }
    }
}

/// The layer a source file belongs to: its top-level module (`src/fem/...` is `fem`,
/// `src/finite.rs` is `finite`); the binary (`main.rs`, `cli/`) is `cli`; `lib.rs` is none.
fn layer_of(src: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel
        .components()
        .next()?
        .as_os_str()
        .to_string_lossy()
        .to_string();
    match first.as_str() {
        "lib.rs" => None,
        "main.rs" => Some("cli".into()),
        f => Some(f.trim_end_matches(".rs").to_string()),
    }
}

/// Every path `text` writes after `prefix` (`crate::fem::mass::skew` gives
/// `fem::mass::skew`), where the prefix is not the end of a longer word.
fn paths_after(text: &str, prefix: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find(prefix) {
        let before = rest[..i].chars().last();
        rest = &rest[i + prefix.len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let path: String = rest
            .chars()
            .take_while(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || *c == '_' || *c == ':')
            .collect();
        if !path.is_empty() {
            found.push(path);
        }
    }
    found
}

/// The top-level modules `text` names by `prefix::module`.
fn named_modules(text: &str, prefix: &str) -> BTreeSet<String> {
    paths_after(text, prefix)
        .into_iter()
        .filter_map(|p| {
            p.split("::")
                .next()
                .filter(|m| !m.is_empty())
                .map(str::to_string)
        })
        .collect()
}

/// Every arrow from a file to a module of its own layer or a higher one.
fn upward_arrows(layers: &[String]) -> Vec<String> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let rank = |m: &str| layers.iter().position(|l| l == m);
    let mut wrong = Vec::new();
    for file in &files {
        let Some(layer) = layer_of(&src, file) else {
            continue;
        };
        let own = rank(&layer).unwrap_or_else(|| {
            panic!(
                "{}: module {layer} is not in docs/architecture.md's layers",
                file.display()
            )
        });
        let text = std::fs::read_to_string(file).unwrap();
        let prefix = if layer == "cli" {
            "fem2beam::"
        } else {
            "crate::"
        };
        for m in named_modules(&text, prefix) {
            // A crate-root macro (`crate::for_each_card_table!`) is no module.
            let Some(theirs) = rank(&m) else { continue };
            if theirs > own {
                wrong.push(format!(
                    "{} ({layer}) uses {m}, a higher layer",
                    file.strip_prefix(&src).unwrap().display()
                ));
            }
        }
    }
    wrong
}

#[test]
fn no_layer_uses_a_higher_one() {
    let layers = layers();
    assert!(layers.len() >= 10, "{layers:?}");
    let wrong = upward_arrows(&layers);
    assert!(
        wrong.is_empty(),
        "imports against docs/architecture.md's layers:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn every_top_level_module_has_a_layer() {
    let layers = layers();
    let lib = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/lib.rs")).unwrap();
    for m in lib
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub mod "))
    {
        let m = m.trim_end_matches(';');
        assert!(
            layers.iter().any(|l| l == m),
            "module {m} has no layer in docs/architecture.md"
        );
    }
}

/// The check itself: a path to a higher layer is caught, a crate-root macro and a longer
/// word ending in `crate` are not.
#[test]
fn the_check_reads_module_paths() {
    let found = named_modules(
        "use crate::fem::x; crate::for_each_card_table!(); mycrate::job; `crate::job`",
        "crate::",
    );
    let want: BTreeSet<String> = ["fem", "for_each_card_table", "job"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(found, want);
}

/// A source file's module path: `src/fem/mass.rs` is fem::mass, `src/fem/mod.rs` is fem.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .components()
        .map(|c| c.as_os_str().to_string_lossy().to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    parts
}

/// The modules a file's code (comments left out) names by `crate::`, `super::` or
/// `self::` paths, each resolved to the longest path that is a module.
fn file_arrows(src: &Path, file: &Path, modules: &BTreeSet<Vec<String>>) -> BTreeSet<Vec<String>> {
    let own = module_of(src, file);
    let is_dir = file.ends_with("mod.rs") || file.ends_with("lib.rs");
    let code: String = std::fs::read_to_string(file)
        .unwrap()
        .lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n");
    let mut found = BTreeSet::new();
    for (prefix, base) in [
        ("crate::", Vec::new()),
        // `super` of a file is its folder's module; of a folder's mod.rs, the folder's parent.
        ("super::", own[..own.len().saturating_sub(1)].to_vec()),
        (
            "self::",
            if is_dir {
                own.clone()
            } else {
                own[..own.len().saturating_sub(1)].to_vec()
            },
        ),
    ] {
        for path in paths_after(&code, prefix) {
            let mut at = base.clone();
            let mut best = None;
            for part in path.split("::").filter(|p| !p.is_empty()) {
                at.push(part.to_string());
                if modules.contains(&at) {
                    best = Some(at.clone());
                }
            }
            if let Some(m) = best.filter(|m| *m != own) {
                found.insert(m);
            }
        }
    }
    found
}

/// A circle among the library's files, if there is one (depth-first search).
fn file_circle() -> Option<Vec<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.retain(|f| layer_of(&src, f).is_some_and(|l| l != "cli"));
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(&src, f)).collect();
    let arrows: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = files
        .iter()
        .map(|f| (module_of(&src, f), file_arrows(&src, f, &modules)))
        .collect();
    // 0 unseen, 1 on the current path, 2 done.
    let mut state: BTreeMap<&Vec<String>, u8> = BTreeMap::new();
    fn visit<'a>(
        m: &'a Vec<String>,
        arrows: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        state: &mut BTreeMap<&'a Vec<String>, u8>,
        path: &mut Vec<&'a Vec<String>>,
    ) -> Option<Vec<String>> {
        state.insert(m, 1);
        path.push(m);
        for n in arrows.get(m).into_iter().flatten() {
            match state.get(n).copied().unwrap_or(0) {
                1 => {
                    let start = path.iter().position(|p| *p == n).unwrap();
                    let mut circle: Vec<String> =
                        path[start..].iter().map(|p| p.join("::")).collect();
                    circle.push(n.join("::"));
                    return Some(circle);
                }
                0 => {
                    if let Some(c) = visit(n, arrows, state, path) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        path.pop();
        state.insert(m, 2);
        None
    }
    for m in arrows.keys() {
        if state.get(m).copied().unwrap_or(0) == 0 {
            if let Some(c) = visit(m, &arrows, &mut state, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn no_circle_between_files() {
    if let Some(c) = file_circle() {
        panic!(
            "the library's files use each other in a circle: {}",
            c.join(" -> ")
        );
    }
}
