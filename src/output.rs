//! Writing output files (PNG images, SVG figures) so that a failure never leaves a
//! half-written or clobbered file.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Why an output file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("{}: expected an output file name ending in .{}", .0.display(), .1)]
    WrongExtension(PathBuf, &'static str),
    #[error("{}: is a directory; expected a .{} file name", .0.display(), .1)]
    IsDirectory(PathBuf, &'static str),
    #[error("{}: the folder {} does not exist", .0.display(), .1.display())]
    NoFolder(PathBuf, PathBuf),
    #[error("{}: cannot write: {}", .0.display(), .1)]
    Write(PathBuf, std::io::Error),
    #[error("{}: cannot encode the image: {}", .0.display(), .1)]
    Encode(PathBuf, String),
    #[error("interrupted: nothing was written, {} is as it was", .0.display())]
    Interrupted(PathBuf),
}

/// Check an output path, meant to end in `.extension`, before any work is done for it.
pub fn check_output(path: &Path, extension: &'static str) -> Result<(), OutputError> {
    if path.is_dir() {
        return Err(OutputError::IsDirectory(path.to_path_buf(), extension));
    }
    let fits = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case(extension));
    if !fits {
        return Err(OutputError::WrongExtension(path.to_path_buf(), extension));
    }
    let folder = folder_of(path);
    if !folder.is_dir() {
        return Err(OutputError::NoFolder(
            path.to_path_buf(),
            folder.to_path_buf(),
        ));
    }
    // Creating (and at once removing) a file there is the one sure test that the folder
    // can be written, before a long render is spent.
    tempfile::Builder::new()
        .prefix(".raytree-")
        .tempfile_in(folder)
        .map_err(|e| OutputError::Write(path.to_path_buf(), e))?;
    Ok(())
}

fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Put `bytes` at `path` atomically: they go to a temporary file beside it, renamed over
/// `path` only once complete. On any error, or if `stop` is set before the rename, the
/// temporary file is removed and an existing `path` is left as it was.
pub fn write_atomic(
    path: &Path,
    extension: &'static str,
    bytes: &[u8],
    stop: &AtomicBool,
) -> Result<(), OutputError> {
    check_output(path, extension)?;
    let write_error = |e| OutputError::Write(path.to_path_buf(), e);
    let mut temp = tempfile::Builder::new()
        .prefix(".raytree-")
        .suffix(&format!(".{extension}.part"))
        .tempfile_in(folder_of(path))
        .map_err(write_error)?;
    temp.write_all(bytes).map_err(write_error)?;
    // A temporary file is private (0600); the output is an ordinary file.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let readable = std::fs::Permissions::from_mode(0o644);
        temp.as_file()
            .set_permissions(readable)
            .map_err(write_error)?;
    }
    temp.as_file().sync_all().map_err(write_error)?;
    if stop.load(Ordering::Relaxed) {
        // Dropping `temp` deletes it.
        return Err(OutputError::Interrupted(path.to_path_buf()));
    }
    temp.persist(path).map_err(|e| write_error(e.error))?;
    Ok(())
}
