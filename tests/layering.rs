//! The module boundaries of ARCHITECTURE.md, checked on the source text.

mod common;

use std::path::Path;

fn sources(dir: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(sources(&p));
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push((
                p.display().to_string(),
                std::fs::read_to_string(&p).unwrap(),
            ));
        }
    }
    out
}

/// Lines that are code (not comments).
fn code(text: &str) -> impl Iterator<Item = &str> {
    text.lines().filter(|l| {
        let t = l.trim_start();
        !t.starts_with("//")
    })
}

#[test]
fn only_sim_imports_rapier() {
    for (file, text) in sources(&common::root().join("src")) {
        if file.contains("/src/sim/") {
            continue;
        }
        assert!(
            !code(&text).any(|l| l.contains("rapier2d")),
            "{file} names rapier2d"
        );
    }
}

/// Panic if any code line under `dir` names one of `banned`.
fn assert_names_none(dir: &str, banned: &[&str]) {
    for (file, text) in sources(&common::root().join(dir)) {
        for l in code(&text) {
            for b in banned {
                assert!(!l.contains(b), "{file} names {b}: {l}");
            }
        }
    }
}

#[test]
fn the_probe_interface_sees_only_geometry() {
    assert_names_none(
        "src/probe",
        &[
            "crate::world",
            "crate::oracle",
            "crate::sim",
            "crate::config",
            "rapier2d",
            "World",
        ],
    );
}

#[test]
fn the_planner_sees_only_the_probe_interface() {
    assert_names_none(
        "src/planner",
        &[
            "crate::world",
            "crate::oracle",
            "crate::sim",
            "crate::ideal",
            "crate::config",
            "rapier2d",
            "World",
        ],
    );
}

#[test]
fn batches_drive_runs_only_through_eval() {
    assert_names_none(
        "src/batch",
        &[
            "crate::sim",
            "crate::ideal",
            "crate::planner",
            "crate::oracle",
            "rapier2d",
        ],
    );
}

#[test]
fn only_the_cli_touches_files() {
    for (file, text) in sources(&common::root().join("src")) {
        if file.contains("/src/cli/") {
            continue;
        }
        for l in code(&text) {
            for banned in ["std::fs", "File::open", "File::create"] {
                assert!(!l.contains(banned), "{file} touches files: {l}");
            }
        }
    }
}
