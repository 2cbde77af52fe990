//! TOML run files ([`dustagg::growth::RunFile`]): the same fields as the `grow` flags, so a
//! run can be written down, shared and repeated. This module reads one from disk and names the
//! file in its errors.

use anyhow::{anyhow, Context};
use dustagg::growth::RunFile;
use std::path::Path;

/// Reads and parses a run file; errors name the file, the line and the field.
pub fn read(path: &Path) -> anyhow::Result<RunFile> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read run file {}", path.display()))?;
    RunFile::parse(&text).map_err(|error| anyhow!("{}: {error}", path.display()))
}
