//! What counts as a successful run, for batch summaries and sweeps.

use serde::{Deserialize, Serialize};

/// The success criteria of one run record (all must hold).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SuccessCriteria {
    /// The run must end `complete`.
    pub require_complete: bool,
    /// Least coverage, fraction of the touchable length.
    pub min_coverage: f64,
    /// Largest `shape_error_max_m`, metres.
    pub max_shape_error_m: f64,
    /// Largest `false_w3_m`, as a fraction of the touchable length.
    pub max_false_w3_frac: f64,
    /// Largest `pushing_slide_m`, metres.
    pub max_pushing_slide_m: f64,
}

impl Default for SuccessCriteria {
    fn default() -> Self {
        SuccessCriteria {
            require_complete: true,
            min_coverage: 0.95,
            max_shape_error_m: 0.002,
            max_false_w3_frac: 0.02,
            max_pushing_slide_m: 0.001,
        }
    }
}

impl SuccessCriteria {
    /// What these criteria change against `base`, in words (`pushing slide not judged`), or
    /// the whole description when everything differs.
    pub fn describe_against(&self, base: &SuccessCriteria) -> String {
        let (mine, theirs) = (self.describe(), base.describe());
        let changed: Vec<&str> = mine
            .split(", ")
            .filter(|part| !theirs.split(", ").any(|t| t == *part))
            .collect();
        if changed.is_empty() {
            mine
        } else {
            changed.join(", ")
        }
    }

    /// The criteria in words: `complete, coverage >= 0.95, shape error <= 2 mm, false W3 <= 2%,
    /// pushing slide <= 1 mm` (a slide bound of a metre or more reads `pushing slide not judged`).
    pub fn describe(&self) -> String {
        let slide = if self.max_pushing_slide_m >= 1.0 {
            "pushing slide not judged".to_string()
        } else {
            format!("pushing slide <= {} mm", self.max_pushing_slide_m * 1e3)
        };
        format!(
            "{}coverage >= {}, shape error <= {} mm, false W3 <= {}%, {slide}",
            if self.require_complete {
                "complete, "
            } else {
                ""
            },
            self.min_coverage,
            self.max_shape_error_m * 1e3,
            self.max_false_w3_frac * 100.0,
        )
    }

    /// Check the fields' ranges; the message names the field.
    pub fn validate(&self) -> Result<(), String> {
        let unit = |name: &str, v: f64| {
            if (0.0..=1.0).contains(&v) {
                Ok(())
            } else {
                Err(format!(
                    "field `success.{name}`: {v} is outside 0..=1 [rule: fraction]"
                ))
            }
        };
        unit("min_coverage", self.min_coverage)?;
        unit("max_false_w3_frac", self.max_false_w3_frac)?;
        for (name, v) in [
            ("max_shape_error_m", self.max_shape_error_m),
            ("max_pushing_slide_m", self.max_pushing_slide_m),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!(
                    "field `success.{name}`: {v} must be a finite length >= 0 [rule: non-negative]"
                ));
            }
        }
        Ok(())
    }
}
