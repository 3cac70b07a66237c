//! Build script: records the git commit the crate is built from (`pullsense::build::GIT_COMMIT`),
//! so every results file can say which source made it.

use std::path::Path;
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let root = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    // Re-run when the checked-out commit, the index or the sources change (the dirty mark).
    for p in [
        ".git/HEAD",
        ".git/index",
        ".git/refs/heads",
        ".git/packed-refs",
        "src",
        "Cargo.toml",
    ] {
        if Path::new(&root).join(p).exists() {
            println!("cargo:rerun-if-changed={p}");
        }
    }
    println!("cargo:rerun-if-env-changed=PULLSENSE_GIT_COMMIT");
    let commit = std::env::var("PULLSENSE_GIT_COMMIT").ok().or_else(|| {
        let head = git(&["-C", &root, "rev-parse", "HEAD"])?;
        let dirty = git(&[
            "-C",
            &root,
            "status",
            "--porcelain",
            "--untracked-files=no",
            "--",
            "src",
            "Cargo.toml",
            "Cargo.lock",
            "build.rs",
        ])
        .is_some_and(|s| !s.is_empty());
        Some(if dirty { format!("{head}-dirty") } else { head })
    });
    println!(
        "cargo:rustc-env=PULLSENSE_GIT_COMMIT={}",
        commit.unwrap_or_else(|| "unknown".into())
    );
}
