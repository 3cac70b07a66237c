//! Whether two results files hold the same run records, field by field: the check that a
//! refactor changed no behaviour.
//!
//! ```sh
//! cargo run --release --example same_records -- BEFORE.jsonl AFTER.jsonl [--ignore f1,f2]
//! ```
//!
//! Records are paired by line (both files are in index order; headers are skipped). `wall_time_s` is always ignored;
//! `--ignore` names more fields (fields only one side has are listed, not compared, so a new field
//! in AFTER does not count as a difference). Exit 0 when every shared field is equal, 1 otherwise.

use serde_json::{Map, Value};
use std::collections::BTreeSet;
use std::process::ExitCode;

fn records(path: &str) -> Vec<Map<String, Value>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with("{\"pullsense_results\""))
        .enumerate()
        .map(|(i, l)| match serde_json::from_str(l) {
            Ok(Value::Object(m)) => m,
            _ => panic!("{path}: line {} is not a JSON object", i + 1),
        })
        .collect()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut files = Vec::new();
    let mut ignore: BTreeSet<String> = ["wall_time_s".to_string()].into();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--ignore" {
            let list = it.next().expect("--ignore takes a comma-separated list");
            ignore.extend(list.split(',').map(str::to_string));
        } else {
            files.push(a.clone());
        }
    }
    let [before, after] = files.as_slice() else {
        eprintln!("usage: same_records BEFORE.jsonl AFTER.jsonl [--ignore f1,f2]");
        return ExitCode::from(2);
    };
    let (a, b) = (records(before), records(after));
    let mut differences = 0usize;
    if a.len() != b.len() {
        println!("record count differs: {} vs {}", a.len(), b.len());
        differences += 1;
    }
    let mut only: BTreeSet<String> = BTreeSet::new();
    for (i, (ra, rb)) in a.iter().zip(&b).enumerate() {
        for (k, va) in ra {
            if ignore.contains(k) {
                continue;
            }
            match rb.get(k) {
                None => {
                    only.insert(format!("{k} (before only)"));
                }
                Some(vb) if vb != va => {
                    differences += 1;
                    let world = ra.get("world").and_then(Value::as_str).unwrap_or("?");
                    println!("record {i} ({world}): {k}: {va} -> {vb}");
                }
                Some(_) => {}
            }
        }
        for k in rb
            .keys()
            .filter(|k| !ra.contains_key(*k) && !ignore.contains(*k))
        {
            only.insert(format!("{k} (after only)"));
        }
    }
    for k in &only {
        println!("not compared: {k}");
    }
    println!(
        "{} records, {differences} differences ({before} vs {after})",
        a.len().min(b.len())
    );
    if differences == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
