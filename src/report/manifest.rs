//! The results document's manifest: which results files make which section, in which order,
//! with which pictures.

use crate::config::SuccessCriteria;
use serde::Deserialize;

/// `docs/results/results.toml`, parsed.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// The document's title.
    pub title: String,
    /// Markdown under the title.
    #[serde(default)]
    pub intro: String,
    /// The document, relative to the manifest's folder.
    pub output: String,
    /// Where the pictures go, relative to the manifest's folder.
    pub figures: String,
    /// The same folder as the document sees it (the pictures' links).
    pub figures_link: String,
    /// The evaluation ledger, relative to the manifest's folder.
    pub ledger: String,
    /// The sections, in order.
    #[serde(rename = "section")]
    pub sections: Vec<Section>,
}

/// What a section shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// One results file's summary as a table of figures.
    Summary,
    /// One row per results file: runs, success, coverage, robot time, reasons.
    Rows,
    /// A sweep's rows and recommended bands (and its pictures).
    Sweep,
    /// An ablation's table.
    Ablation,
}

/// One section of the document.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Section {
    /// The anchor (`#id`).
    pub id: String,
    /// The heading.
    pub title: String,
    /// What it shows.
    pub kind: Kind,
    /// The results files, relative to the manifest's folder.
    pub data: Vec<String>,
    /// A label per file (`rows`), default: the file's name.
    #[serde(default)]
    pub labels: Vec<String>,
    /// Markdown after the table: how to read it.
    #[serde(default)]
    pub text: String,
    /// Judge under these criteria instead of the ones the runs were made with.
    #[serde(default)]
    pub success: Option<SuccessCriteria>,
    /// `sweep`: a second success column under these criteria (e.g. the slide criterion lifted).
    #[serde(default)]
    pub also_success: Option<SuccessCriteria>,
    /// `sweep`: success and time against `tau0` (file name in the figures folder).
    #[serde(default)]
    pub plot: Option<String>,
    /// `sweep`: success and coverage against `mu_s`.
    #[serde(default)]
    pub friction_plot: Option<String>,
    /// `sweep`: the jam map.
    #[serde(default)]
    pub jam_map: Option<String>,
    /// `sweep`: stick-slip against `mu_s − mu_k`.
    #[serde(default)]
    pub stick_slip_plot: Option<String>,
}

impl Manifest {
    /// Parse a manifest (`file` names it in messages).
    pub fn from_toml(text: &str, file: &str) -> Result<Manifest, String> {
        toml::from_str(text).map_err(|e| {
            format!(
                "{file}: {} [rule: manifest]",
                e.to_string()
                    .split_whitespace()
                    .collect::<Vec<_>>()
                    .join(" ")
            )
        })
    }
}
