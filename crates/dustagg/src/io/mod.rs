//! Aggregate files: the native `.npz` (numpy-loadable, with JSON metadata), a plain text
//! sphere list `x y z r` for light-scattering codes, and binary PLY for ParaView. Every write
//! is atomic (temporary file, fsync, rename) and refuses to replace a file unless told to.

mod atomic;
mod checkpoint;
mod metadata;
mod npz;
mod ply;
mod text;

pub use atomic::{check_destination, write_atomically, Overwrite};
pub use checkpoint::{
    checkpoint_from_bytes, checkpoint_path, checkpoint_to_bytes, read_checkpoint, write_checkpoint,
    CHECKPOINT_FORMAT, CHECKPOINT_FORMAT_VERSION,
};
pub use metadata::{Metadata, FORMAT_NAME, FORMAT_VERSION, IMPORTED_MODE};
pub use npz::{read_npz, write_npz};
pub use ply::write_ply;
pub use text::{read_text, write_text};

use std::path::PathBuf;

/// An aggregate together with the metadata stored beside it.
#[derive(Clone, Debug, PartialEq)]
pub struct AggregateFile {
    /// The monomers.
    pub aggregate: crate::aggregate::Aggregate,
    /// Provenance and parameters.
    pub metadata: Metadata,
}

/// Why an aggregate file cannot be read or written.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// The file system refused.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the file system said.
        #[source]
        source: std::io::Error,
    },
    /// The output exists and overwriting was not allowed.
    #[error("{path} already exists; refusing to replace it")]
    Exists {
        /// The output.
        path: PathBuf,
    },
    /// The output's folder does not exist.
    #[error("{path}: folder {folder} does not exist; create it first or choose another path")]
    MissingFolder {
        /// The output.
        path: PathBuf,
        /// Its missing folder.
        folder: PathBuf,
    },
    /// The file is not an aggregate file of a supported kind, or is damaged.
    #[error("{path}: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
}

impl FileError {
    /// A file that is not what it should be.
    pub fn invalid(path: &std::path::Path, reason: impl Into<String>) -> Self {
        FileError::Invalid {
            path: path.to_path_buf(),
            reason: reason.into(),
        }
    }

    pub(crate) fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        FileError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// Aggregate file formats the library reads, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileFormat {
    /// `.npz`: the native format.
    Npz,
    /// `.txt`/`.dat`: the `x y z r` sphere list.
    Text,
    /// `.ply`: binary PLY (write only).
    Ply,
}

impl FileFormat {
    /// The format implied by a path's extension.
    pub fn from_path(path: &std::path::Path) -> Option<Self> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "npz" => Some(FileFormat::Npz),
            "txt" | "dat" | "xyzr" => Some(FileFormat::Text),
            "ply" => Some(FileFormat::Ply),
            _ => None,
        }
    }
}

/// Reads an aggregate file (`.npz` or text), choosing the format by extension.
pub fn read_aggregate(path: &std::path::Path) -> Result<AggregateFile, FileError> {
    match FileFormat::from_path(path) {
        Some(FileFormat::Npz) => read_npz(path),
        Some(FileFormat::Text) => read_text(path),
        _ => Err(FileError::invalid(
            path,
            "unknown file type; dustagg reads .npz aggregate files and .txt sphere lists",
        )),
    }
}
