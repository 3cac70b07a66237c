//! The layout rules of ARCHITECTURE.md that a file can break on its own: every Rust file of the
//! library and of the Python package opens with a `//!` line saying what it is, and none is
//! longer than 500 lines (split it by what it does instead).

mod common;

use std::path::PathBuf;

const MAX_LINES: usize = 500;

/// `(file, what is wrong)` for every file under `dirs` that breaks a rule.
fn breaches(dirs: &[PathBuf]) -> Vec<(PathBuf, String)> {
    let files = dirs.iter().flat_map(|d| common::rust_files(d));
    let mut out = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        if !text.starts_with("//!") {
            out.push((f.clone(), "does not open with a `//!` line".to_string()));
        }
        let n = text.lines().count();
        if n > MAX_LINES {
            out.push((f, format!("{n} lines (at most {MAX_LINES})")));
        }
    }
    out
}

#[test]
fn every_source_file_says_what_it_is_and_stays_short() {
    let root = common::root();
    let dirs = [root.join("src"), root.join("python").join("src")];
    assert!(dirs.iter().all(|d| d.is_dir()));
    let found = breaches(&dirs);
    assert!(
        found.is_empty(),
        "{}",
        found
            .iter()
            .map(|(f, why)| format!("{}: {why}", f.display()))
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn the_check_fires_on_a_long_file_and_one_without_its_line() {
    let dir = std::env::temp_dir().join(format!("pullsense-file-size-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("short.rs"), "//! Short.\nfn f() {}\n").unwrap();
    std::fs::write(dir.join("bare.rs"), "fn f() {}\n").unwrap();
    let long = format!("//! Long.\n{}", "fn f() {}\n".repeat(MAX_LINES));
    std::fs::write(dir.join("long.rs"), long).unwrap();
    let found = breaches(std::slice::from_ref(&dir));
    let names: Vec<(String, bool)> = found
        .iter()
        .map(|(f, why)| {
            (
                f.file_name().unwrap().to_string_lossy().into_owned(),
                why.contains("lines"),
            )
        })
        .collect();
    assert_eq!(
        names,
        vec![
            ("bare.rs".to_string(), false),
            ("long.rs".to_string(), true)
        ]
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
