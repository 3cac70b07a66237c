//! Reading results files (JSON lines, optionally gzip-compressed `.gz`): the header and the
//! records, for resume, merge, replay, compare, export and the results document.

use super::io::bad;
use pullsense::batch::{
    BatchRecord, ResultsHeader, ResultsText, decode_results_bytes, parse_results,
};
use std::path::Path;

/// The text of `path`, gunzipped when its name ends in `.gz`; `None` when there is no file.
pub fn read_text(path: &Path) -> anyhow::Result<Option<String>> {
    let shown = path.display();
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(bad(format!("{shown}: cannot read: {e}"))),
    };
    decode_results_bytes(bytes, &shown.to_string())
        .map(Some)
        .map_err(bad)
}

/// The header and records of `path` (see [`parse_results`]); a missing file holds nothing.
pub fn read_records(path: &Path) -> anyhow::Result<ResultsText> {
    let text = read_text(path)?.unwrap_or_default();
    parse_results(&text, &path.display().to_string()).map_err(bad)
}

/// A finished results file: it must exist and hold at least one record.
pub struct Results {
    /// The header (absent in schema 1 files).
    pub header: Option<ResultsHeader>,
    /// The records, in file order.
    pub records: Vec<BatchRecord>,
}

/// Every record of `path`, in file order, with its header.
pub fn read_results(path: &Path) -> anyhow::Result<Results> {
    let shown = path.display();
    if !path.exists() {
        return Err(bad(format!("{shown}: no such file")));
    }
    let read = read_records(path)?;
    if read.records.is_empty() {
        return Err(bad(format!("{shown}: holds no run record")));
    }
    Ok(Results {
        header: read.header,
        records: read.records.into_iter().map(|(_, r)| r).collect(),
    })
}
