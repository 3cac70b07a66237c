//! File input and output for the command line: worlds, configs and written results.

use anyhow::Context;
use pullsense::config::Config;
use pullsense::world::World;
use std::path::Path;

/// An error caused by the user's input (exit code 2), already worded as one line.
#[derive(Debug)]
pub struct BadInput(pub String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// Bad input as an `anyhow` error.
pub fn bad(msg: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(BadInput(msg.into()))
}

/// Load the configuration: the embedded default, or `path` over it.
pub fn load_config(path: Option<&Path>) -> anyhow::Result<Config> {
    let Some(path) = path else {
        return Ok(Config::default());
    };
    let bytes =
        std::fs::read(path).map_err(|e| bad(format!("{}: cannot read: {e}", path.display())))?;
    let text =
        String::from_utf8(bytes).map_err(|_| bad(format!("{}: not UTF-8 text", path.display())))?;
    Config::from_toml_str(&text, &path.display().to_string()).map_err(|e| bad(e.to_string()))
}

/// Load and validate a world file.
pub fn load_world(path: &Path) -> anyhow::Result<World> {
    let bytes =
        std::fs::read(path).map_err(|e| bad(format!("{}: cannot read: {e}", path.display())))?;
    World::from_toml_bytes(&bytes, &path.display().to_string()).map_err(|e| bad(e.to_string()))
}

/// Write `text` to `path`, creating parent directories.
pub fn write_text(path: &Path, text: &str) -> anyhow::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}
