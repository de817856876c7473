//! A run's output folder written as one (issue 17, class 5): every file goes into a fresh
//! stage folder beside the target, and only a run that ends swaps it in, with a manifest
//! that says which run wrote what. So the target holds either the old complete folder or
//! the new one: two runs on one folder leave the one that swapped last, and a run killed
//! midway leaves the old folder as it was (its stage, named for its process, is removed by
//! the next run once that process is gone).
//!
//! A target that holds anything fem2beam did not write (other file kinds, folders) is never
//! replaced: the run refuses before any work.

use std::io;
use std::path::{Path, PathBuf};

/// The manifest a finished run leaves in its folder.
pub const MANIFEST: &str = "fem2beam-run.json";

/// The kinds of file a run writes: a folder of only these (and no subfolder) may be
/// replaced even without a manifest (one written before manifests existed).
const WRITTEN: [&str; 5] = ["json", "csv", "svg", "md", "html"];

/// A stage folder for `target`, swapped in by [`Staged::commit`]; removed when dropped
/// uncommitted.
pub struct Staged {
    target: PathBuf,
    stage: PathBuf,
    done: bool,
}

/// The prefix of the stage folders of `target` (hidden, beside it).
fn stage_prefix(target: &Path) -> String {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "out".into());
    format!(".{name}.fem2beam-")
}

/// Whether `target` may be replaced: missing, empty, holding a manifest, or only files of
/// the kinds a run writes. Otherwise the error names what it holds.
fn replaceable(target: &Path) -> io::Result<()> {
    let entries = match std::fs::read_dir(target) {
        Ok(e) => e,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) if e.kind() == io::ErrorKind::NotADirectory => {
            return Err(io::Error::new(
                io::ErrorKind::AlreadyExists,
                format!("{} is a file, not a folder", target.display()),
            ))
        }
        Err(e) => return Err(e),
    };
    if target.join(MANIFEST).is_file() {
        return Ok(());
    }
    for e in entries {
        let e = e?;
        let path = e.path();
        let written = e.file_type()?.is_file()
            && path
                .extension()
                .is_some_and(|x| WRITTEN.iter().any(|w| x.eq_ignore_ascii_case(w)));
        if !written {
            return Err(io::Error::new(
                io::ErrorKind::AlreadyExists,
                format!(
                    "{} holds {}, which fem2beam did not write: a run replaces its whole folder, so give --out a new folder or empty this one",
                    target.display(),
                    path.display()
                ),
            ));
        }
    }
    Ok(())
}

/// Removes stage folders of `target` whose process is gone (Linux's /proc tells; elsewhere
/// they are left).
fn remove_stale_stages(target: &Path) {
    let prefix = stage_prefix(target);
    let dir = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !Path::new("/proc/self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        let Some(rest) = name.strip_prefix(&prefix) else {
            continue;
        };
        let pid = rest.split(['-', '.']).next().unwrap_or("");
        let alive = pid
            .parse::<u32>()
            .is_ok_and(|p| p == std::process::id() || Path::new(&format!("/proc/{p}")).exists());
        if !alive {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

impl Staged {
    /// A fresh stage for `target`, after checking that the target may be replaced.
    pub fn begin(target: &Path) -> io::Result<Staged> {
        replaceable(target)?;
        remove_stale_stages(target);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos());
        let stage = target.with_file_name(format!(
            "{}{}-{nanos}",
            stage_prefix(target),
            std::process::id()
        ));
        std::fs::create_dir_all(&stage)?;
        Ok(Staged {
            target: target.to_path_buf(),
            stage,
            done: false,
        })
    }

    /// Where the run writes.
    pub fn path(&self) -> &Path {
        &self.stage
    }

    /// Writes `manifest` (its JSON, the list of files added here) and swaps the stage in
    /// for the target. A concurrent run may swap between our two renames; each try moves
    /// whatever stands at the target aside first, so one complete folder always stands.
    pub fn commit(mut self, mut manifest: serde_json::Value) -> io::Result<()> {
        let mut files: Vec<String> = std::fs::read_dir(&self.stage)?
            .flatten()
            .map(|e| e.file_name().to_string_lossy().to_string())
            .collect();
        files.sort();
        manifest["files"] = serde_json::json!(files);
        let text = serde_json::to_string_pretty(&manifest).map_err(io::Error::other)?;
        super::atomic::write_atomic(&self.stage.join(MANIFEST), text.as_bytes())?;
        let aside = self.target.with_file_name(format!(
            "{}{}-old",
            stage_prefix(&self.target),
            std::process::id()
        ));
        let mut last = None;
        for _ in 0..20 {
            if self.target.exists() {
                let _ = std::fs::remove_dir_all(&aside);
                match std::fs::rename(&self.target, &aside) {
                    Ok(()) => {}
                    Err(e) if e.kind() == io::ErrorKind::NotFound => {}
                    Err(e) => return Err(e),
                }
            }
            match std::fs::rename(&self.stage, &self.target) {
                Ok(()) => {
                    self.done = true;
                    let _ = std::fs::remove_dir_all(&aside);
                    return Ok(());
                }
                // Another run's folder came to stand there: move it aside and try again.
                Err(e) => last = Some(e),
            }
        }
        // Never leave the target empty: the old folder goes back if it was moved aside.
        if !self.target.exists() && aside.exists() {
            let _ = std::fs::rename(&aside, &self.target);
        }
        Err(last.unwrap_or_else(|| io::Error::other("the folder could not be swapped in")))
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_dir_all(&self.stage);
        }
    }
}
