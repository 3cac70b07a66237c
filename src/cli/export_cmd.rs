//! `pullsense export`: a results file as a flat CSV, one row per run, nested fields under dotted
//! names (for spreadsheets, pandas, R).

use super::io::write_text;
use super::results_read::read_results;
use anyhow::Context;
use clap::Args;
use pullsense::batch::{cell_text, flat_table};
use std::path::PathBuf;

#[derive(Debug, Args)]
#[command(after_help = "Examples:
  pullsense export runs.jsonl --csv runs.csv
  pullsense export sweep.runs.jsonl --csv sweep.csv --with-config   # every setting as a column")]
pub struct ExportArgs {
    /// The results file (JSON lines; `.gz` is read compressed).
    results: PathBuf,
    /// Write the CSV here (`-` for standard output).
    #[arg(long, value_name = "FILE")]
    csv: PathBuf,
    /// Add every field of each run's configuration from the file's header (`config.rig.mu_s`,
    /// `config.planner.lean_rad`, …).
    #[arg(long)]
    with_config: bool,
}

pub fn run(args: ExportArgs) -> anyhow::Result<i32> {
    let file = read_results(&args.results)?;
    if args.with_config && file.header.is_none() {
        return Err(super::io::bad(format!(
            "{}: --with-config: the file has no header (results schema 1), so no configuration is stored",
            args.results.display()
        )));
    }
    let table = flat_table(&file.records, file.header.as_ref(), args.with_config);
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(&table.columns)?;
    for row in &table.rows {
        w.write_record(row.iter().map(cell_text))?;
    }
    let text = String::from_utf8(w.into_inner().context("writing CSV")?)?;
    if args.csv.as_os_str() == "-" {
        print!("{text}");
    } else {
        write_text(&args.csv, &text)?;
        eprintln!(
            "export: {} runs × {} columns → {}",
            table.rows.len(),
            table.columns.len(),
            args.csv.display()
        );
    }
    Ok(0)
}
