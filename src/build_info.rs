//! What this build is: the crate's version and the git commit it was built from.

/// The crate version (`Cargo.toml`).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The git commit the binary was built from (40 hex digits, with `-dirty` when the sources
/// differed from it), or `unknown` when built outside a git checkout.
pub const GIT_COMMIT: &str = env!("PULLSENSE_GIT_COMMIT");

/// `0.1.0 (3f2a9c1d0e4b)`: the version and the commit's first 12 digits.
pub fn describe() -> String {
    let short: String = GIT_COMMIT.chars().take(12).collect();
    let dirty = if GIT_COMMIT.ends_with("-dirty") {
        "-dirty"
    } else {
        ""
    };
    format!("{VERSION} ({short}{dirty})")
}
