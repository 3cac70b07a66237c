//! The on-disk world format (format 1): a serde struct, parsed and written as TOML.

use serde::{Deserialize, Serialize};

/// The only world file format version.
pub const WORLD_FORMAT: i64 = 1;

/// The keys a format-1 world file may hold.
pub const WORLD_KEYS: [&str; 6] = ["format", "name", "description", "eps", "surface", "unknown"];

/// A world file exactly as written on disk (format 1, metres). Convert it into a validated
/// [`World`](super::World) with `World::try_from`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldFile {
    /// Format version; must be 1.
    pub format: i64,
    /// Non-empty world name.
    pub name: String,
    /// Optional one-line description.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Smoothness scale `eps`, metres (default 0.002; `0 < eps <= 0.05`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eps: Option<f64>,
    /// The surface polyline, left to right with the solid on the right of travel: `[x, y]` points.
    pub surface: Vec<Vec<f64>>,
    /// Optional unknown areas as pairs `[a, b]` of surface vertex indices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unknown: Option<Vec<Vec<i64>>>,
}

impl WorldFile {
    /// The file as TOML text, one surface point per line. Numbers are written in Rust's shortest
    /// round-trip form (always with a decimal point), so the same values give the same bytes.
    pub fn to_toml_string(&self) -> String {
        let mut s = String::new();
        s.push_str(&format!("format = {}\n", self.format));
        s.push_str(&format!("name = {}\n", toml_string(&self.name)));
        if let Some(d) = &self.description {
            s.push_str(&format!("description = {}\n", toml_string(d)));
        }
        if let Some(e) = self.eps {
            s.push_str(&format!("eps = {}\n", toml_float(e)));
        }
        s.push_str("surface = [\n");
        for p in &self.surface {
            let coords: Vec<String> = p.iter().map(|&c| toml_float(c)).collect();
            s.push_str(&format!("  [{}],\n", coords.join(", ")));
        }
        s.push_str("]\n");
        if let Some(u) = &self.unknown {
            let pairs: Vec<String> = u
                .iter()
                .map(|p| {
                    format!(
                        "[{}]",
                        p.iter()
                            .map(|i| i.to_string())
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                })
                .collect();
            s.push_str(&format!("unknown = [{}]\n", pairs.join(", ")));
        }
        s
    }
}

fn toml_float(x: f64) -> String {
    let s = format!("{x}");
    if s.contains(['.', 'e', 'E', 'n', 'i']) {
        s
    } else {
        format!("{s}.0")
    }
}

fn toml_string(s: &str) -> String {
    // serde_json's string escaping is a valid TOML basic string.
    serde_json::to_string(s).unwrap_or_else(|_| "\"\"".to_string())
}
