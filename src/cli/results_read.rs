//! Reading a finished results file (JSON lines of batch records) for `replay` and `compare`.

use super::io::bad;
use pullsense::batch::BatchRecord;
use std::path::Path;

/// Every record of `path`, in file order; a line that is not a record is bad input.
pub fn read_results(path: &Path) -> anyhow::Result<Vec<BatchRecord>> {
    let shown = path.display();
    let bytes = std::fs::read(path).map_err(|e| bad(format!("{shown}: cannot read: {e}")))?;
    let text = String::from_utf8(bytes).map_err(|_| bad(format!("{shown}: not UTF-8 text")))?;
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let rec: BatchRecord = serde_json::from_str(line)
            .map_err(|e| bad(format!("{shown}: line {}: not a run record: {e}", i + 1)))?;
        out.push(rec);
    }
    if out.is_empty() {
        return Err(bad(format!("{shown}: holds no run record")));
    }
    Ok(out)
}
