//! `pullsense report`: the results document rendered from committed results files through a
//! manifest (tables, pictures, captions from the files' headers), written or checked.

use super::io::{bad, write_text};
use super::results_read::read_results;
use clap::Args;
use pullsense::report::{Dataset, Ledger, Manifest, render};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense report docs/results/results.toml            # re-render docs/results.md and its figures
  pullsense report docs/results/results.toml --check    # exit 1 if they differ from the files

The manifest names each section's results files (JSON lines, `.gz` read compressed); every file
needs a header (what made it), and every evaluation range in them must be in the ledger.")]
pub struct ReportArgs {
    /// The manifest (TOML): the document's sections and their results files.
    manifest: PathBuf,
    /// Write nothing: exit 1 when the document or a picture differs from its re-render.
    #[arg(long)]
    check: bool,
}

/// `a/b/../c` as `a/c` (for messages).
fn tidy(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            std::path::Component::ParentDir if out.file_name().is_some() => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    out
}

fn read_text(path: &Path) -> anyhow::Result<String> {
    std::fs::read_to_string(path).map_err(|e| bad(format!("{}: cannot read: {e}", path.display())))
}

pub fn run(args: ReportArgs) -> anyhow::Result<i32> {
    let shown = args.manifest.display().to_string();
    let manifest = Manifest::from_toml(&read_text(&args.manifest)?, &shown).map_err(bad)?;
    let base = args.manifest.parent().unwrap_or(Path::new("."));
    let ledger_path = base.join(&manifest.ledger);
    let ledger = Ledger::from_toml(
        &read_text(&ledger_path)?,
        &ledger_path.display().to_string(),
    )
    .map_err(bad)?;
    let mut data = BTreeMap::new();
    for s in &manifest.sections {
        for f in &s.data {
            if data.contains_key(f) {
                continue;
            }
            let path = base.join(f);
            let file = read_results(&path)?;
            let header = file.header.ok_or_else(|| {
                bad(format!(
                    "{}: has no header (results schema 1): nothing says what made it, so it cannot be in the results [rule: header-required]",
                    path.display()
                ))
            })?;
            let mut records = file.records;
            records.sort_by_key(|r| r.index);
            data.insert(
                f.clone(),
                Dataset {
                    file: f.clone(),
                    header,
                    records,
                },
            );
        }
    }
    let out = render(&manifest, &data, &ledger).map_err(|e| bad(format!("{shown}: {e}")))?;
    let doc = tidy(&base.join(&manifest.output));
    let figures = tidy(&base.join(&manifest.figures));
    let mut files: Vec<(PathBuf, &str)> = vec![(doc.clone(), out.markdown.as_str())];
    for (name, svg) in &out.figures {
        files.push((figures.join(name), svg.as_str()));
    }
    if args.check {
        let stale: Vec<String> = files
            .iter()
            .filter(|(p, text)| std::fs::read_to_string(p).ok().as_deref() != Some(*text))
            .map(|(p, _)| p.display().to_string())
            .collect();
        if stale.is_empty() {
            println!(
                "report: {} and {} figures match their re-render from {} results files",
                doc.display(),
                out.figures.len(),
                data.len()
            );
            return Ok(0);
        }
        eprintln!(
            "error: {} differ from their re-render: run `pullsense report {shown}` and commit the result",
            stale.join(", ")
        );
        return Ok(1);
    }
    for (p, text) in &files {
        write_text(p, text)?;
    }
    println!(
        "report: wrote {} and {} figures from {} results files",
        doc.display(),
        out.figures.len(),
        data.len()
    );
    Ok(0)
}
