//! Shared helpers for the integration tests.
#![allow(dead_code)]

use pullsense::world::World;
use std::path::{Path, PathBuf};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `.rs` file under `dir`, at any depth, sorted.
pub fn rust_files(dir: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, &mut out);
    out.sort();
    out
}

/// Every hand-made world file, sorted.
pub fn world_files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("worlds"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

/// Load a world file, panicking with its error.
pub fn load(path: &Path) -> World {
    let text = std::fs::read_to_string(path).unwrap();
    World::from_toml_str(&text, &path.display().to_string()).unwrap_or_else(|e| panic!("{e}"))
}

/// Load a hand-made world by stem.
pub fn hand_made(name: &str) -> World {
    load(&root().join("worlds").join(format!("{name}.toml")))
}

/// A world from inline points (lids computed).
pub fn world_of(points: &[[f64; 2]]) -> World {
    let file = pullsense::world::WorldFile {
        format: 1,
        name: "test".into(),
        description: None,
        eps: None,
        surface: points.iter().map(|p| p.to_vec()).collect(),
        unknown: None,
    };
    World::from_file(&file).unwrap_or_else(|e| panic!("{e}"))
}

/// Run the `pullsense` binary with `args` (in the test's working directory).
pub fn run(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_pullsense"))
        .args(args)
        .output()
        .unwrap()
}

/// Run the binary from the repository root, without any Slurm variable of the caller's.
pub fn pullsense(args: &[&str]) -> std::process::Output {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_pullsense"));
    for (k, _) in std::env::vars().filter(|(k, _)| k.starts_with("SLURM_")) {
        c.env_remove(k);
    }
    c.args(args).current_dir(root()).output().unwrap()
}

/// The process exited 0 (else its stderr is the message).
pub fn ok(o: &std::process::Output) {
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
}

/// A refusal: exit 2 and one line on stderr holding every one of `needles`.
pub fn refused(o: &std::process::Output, needles: &[&str]) {
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "`{n}` not in: {err}");
    }
}

/// A path as `&str`.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The lines of a sweep's output from the recommended bands up to the paired verdict, without
/// the paths and wall time.
pub fn bands(o: &std::process::Output) -> Vec<String> {
    section(o, "recommended", "paired verdict")
}

/// The lines of a sweep's paired verdict (its header and one line per setting).
pub fn paired_verdict(o: &std::process::Output) -> Vec<String> {
    section(o, "paired verdict", "wrote")
}

fn section(o: &std::process::Output, from: &str, to: &str) -> Vec<String> {
    text(&o.stdout)
        .lines()
        .skip_while(|l| !l.starts_with(from))
        .take_while(|l| l.starts_with(from) || !l.starts_with(to))
        .filter(|l| !l.contains("wrote") && !l.contains(" s wall"))
        .map(String::from)
        .collect()
}

/// A CSV's lines without the last column (mean wall time, the one allowed to differ).
pub fn csv_rows(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.rsplit_once(',').unwrap().0.to_string())
        .collect()
}

/// Bytes from a process as text.
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A fresh, empty scratch directory for this test binary and `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "pullsense-{}-{}-{name}",
        env!("CARGO_CRATE_NAME"),
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The header line of a results file (its first line), as JSON.
pub fn header(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap();
    let first = text
        .lines()
        .next()
        .expect("a results file has a header line");
    let v: serde_json::Value = serde_json::from_str(first).unwrap();
    assert_eq!(v["pullsense_results"], 2, "{first}");
    v
}

/// The record lines of a results file (the header line left out).
pub fn record_lines(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("{\"pullsense_results\""))
        .map(String::from)
        .collect()
}

/// The records of a results file, without the wall time (the one field allowed to differ).
pub fn records_without_wall_time(path: &Path) -> Vec<serde_json::Value> {
    record_lines(path)
        .iter()
        .map(|l| {
            let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
            v.as_object_mut().unwrap().remove("wall_time_s");
            v
        })
        .collect()
}
