//! Hot reload: polls the modification times of the watched files and folders (a style file,
//! `glsl/`), a few times a second, so no platform file-watching API is needed.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

/// How often the files are looked at.
const POLL: Duration = Duration::from_millis(250);

/// Watches files and folder trees for changes.
pub struct Watcher {
    roots: Vec<PathBuf>,
    seen: Vec<(PathBuf, Option<SystemTime>)>,
    last: Instant,
}

impl Watcher {
    /// Starts watching `roots` (files, or folders walked recursively).
    pub fn new(roots: Vec<PathBuf>) -> Watcher {
        let seen = snapshot(&roots);
        Watcher {
            roots,
            seen,
            last: Instant::now(),
        }
    }

    /// The paths changed, added or removed since the last poll that found changes; `None`
    /// when nothing changed or it is too soon to look again.
    pub fn poll(&mut self) -> Option<Vec<PathBuf>> {
        if self.last.elapsed() < POLL {
            return None;
        }
        self.last = Instant::now();
        let now = snapshot(&self.roots);
        let mut changed: Vec<PathBuf> = now
            .iter()
            .filter(|e| !self.seen.contains(e))
            .chain(self.seen.iter().filter(|e| !now.contains(e)))
            .map(|(p, _)| p.clone())
            .collect();
        changed.dedup();
        self.seen = now;
        (!changed.is_empty()).then_some(changed)
    }
}

fn snapshot(roots: &[PathBuf]) -> Vec<(PathBuf, Option<SystemTime>)> {
    let mut out = Vec::new();
    for r in roots {
        walk(r, &mut out);
    }
    out.sort();
    out
}

fn walk(path: &Path, out: &mut Vec<(PathBuf, Option<SystemTime>)>) {
    match std::fs::read_dir(path) {
        Ok(entries) => {
            for e in entries.flatten() {
                walk(&e.path(), out);
            }
        }
        Err(_) => {
            let modified = std::fs::metadata(path).and_then(|m| m.modified()).ok();
            out.push((path.to_path_buf(), modified));
        }
    }
}
