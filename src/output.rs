//! Writing results without ever leaving a half-written file or replacing what is not ours.
//!
//! - `-` means standard output.
//! - A regular file (or a symlink to one) is replaced atomically: a temporary file in the
//!   target's folder, then a rename. A symlink stays a symlink: its target is replaced.
//! - Anything else that exists (a device such as `/dev/null`, a FIFO, a socket, or a
//!   symlink to one) is opened and written to directly, never renamed over.
//! - A folder is refused.

use crate::error::{Error, Result};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// What [`write_atomic`] did, for the message that names it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Written {
    /// Replaced or created a regular file at this path.
    File(PathBuf),
    /// Wrote into an existing special file (device, FIFO, socket).
    Special(PathBuf),
    /// Wrote to standard output.
    Stdout,
}

impl std::fmt::Display for Written {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Written::File(p) | Written::Special(p) => write!(f, "{}", p.display()),
            Written::Stdout => write!(f, "standard output"),
        }
    }
}

/// Creates folder `dir` and its parents, if missing, for the files a command writes.
pub fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        action: "create",
        path: dir.to_path_buf(),
        source,
    })
}

/// Whether `path` names standard output (`-`).
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// Writes `bytes` to `path`: `-` is standard output, a regular file is replaced through a
/// temporary file and a rename, and an existing special file is written to in place.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<Written> {
    let io = |source| Error::Io {
        action: "write",
        path: path.to_path_buf(),
        source,
    };
    if is_stdout(path) {
        let mut out = std::io::stdout().lock();
        out.write_all(bytes).and_then(|_| out.flush()).map_err(io)?;
        return Ok(Written::Stdout);
    }
    // `metadata` follows symlinks: what matters is what the write would land on. Under
    // /dev and /proc (`/dev/stdout` redirected to a file) the path is a view of a file
    // someone else opened, so it is written in place too.
    let kernel_view = path.starts_with("/dev") || path.starts_with("/proc");
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => {
            return Err(Error::Input(format!(
                "cannot write {}: it is a folder; name a file",
                path.display()
            )))
        }
        Ok(m) if !m.is_file() || kernel_view => {
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(io)?;
            f.write_all(bytes).and_then(|_| f.flush()).map_err(io)?;
            return Ok(Written::Special(path.to_path_buf()));
        }
        _ => {}
    }
    // A symlink to a regular file: replace the file it points at, keep the link.
    let target = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => std::fs::canonicalize(path).map_err(io)?,
        _ => path.to_path_buf(),
    };
    let dir = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = target
        .file_name()
        .ok_or_else(|| Error::Input(format!("{} is not a file path", path.display())))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, &target)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(io(e));
    }
    Ok(Written::File(path.to_path_buf()))
}

/// Refuses to send binary data to a terminal: `--out -` is for pipes and redirections.
pub fn check_binary_stdout(path: &Path) -> Result<()> {
    if is_stdout(path) && std::io::stdout().is_terminal() {
        return Err(Error::Input(
            "--out - writes the PNG to standard output, which is a terminal here; redirect it \
             (`> file.png`, `| viewer`) or name a file"
                .into(),
        ));
    }
    Ok(())
}

/// Encodes an image as PNG (RGB) and writes it with [`write_atomic`].
pub fn write_png(path: &Path, image: &image::RgbaImage) -> Result<Written> {
    let rgb = image::DynamicImage::ImageRgba8(image.clone()).to_rgb8();
    let mut bytes = Vec::new();
    rgb.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .map_err(|e| Error::Environment(format!("PNG encoding of {} failed: {e}", path.display())))?;
    write_atomic(path, &bytes)
}

/// A file name made from a style's name: letters, digits, `-`, `_` and `.` kept, anything
/// else (a path separator, a space) turned into `-`.
pub fn file_stem(name: &str) -> String {
    let stem: String = name
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '-'
            }
        })
        .collect();
    let stem = stem.trim_start_matches('.');
    if stem.is_empty() {
        "style".into()
    } else {
        stem.into()
    }
}
