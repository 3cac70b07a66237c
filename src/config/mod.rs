//! Typed configuration with documented units, an embedded default, and validation.
//!
//! Every command runs on [`Config::default`] (identical to the embedded `default.toml`, shown by
//! `pullsense config`); `--config FILE` replaces any subset of it.

mod success;

pub use crate::planner::{AreaOrder, Fallback, PassFamily, PlannerConfig};
pub use crate::sim::{Drive, ProbeConfig};
pub use success::SuccessCriteria;

use crate::oracle::OracleConfig;
use crate::sim::RigConfig;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The embedded default configuration, as TOML.
pub const DEFAULT_CONFIG_TOML: &str = include_str!("default.toml");

/// The whole configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// The physics rig, including the probe's shape.
    pub rig: RigConfig,
    /// The planner's parameters.
    pub planner: PlannerConfig,
    /// The touchability oracle's resolution.
    pub oracle: OracleConfig,
    /// What a successful run is (batch summaries and sweeps).
    pub success: SuccessCriteria,
}

/// A configuration that failed to load: the file, the field and the rule.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{file}: {message}")]
pub struct ConfigError {
    /// Where the configuration came from.
    pub file: String,
    /// What was wrong, naming the field and the rule.
    pub message: String,
}

impl Config {
    /// Parse and validate a configuration; absent fields keep their defaults.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Config, ConfigError> {
        let err = |message: String| ConfigError {
            file: origin.to_string(),
            message,
        };
        let cfg: Config = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].lines().count().max(1))
                .unwrap_or(1);
            err(format!(
                "line {line}: {}",
                e.message().split_whitespace().collect::<Vec<_>>().join(" ")
            ))
        })?;
        cfg.validate().map_err(err)?;
        Ok(cfg)
    }

    /// Check every field against its rule; the message names the field.
    pub fn validate(&self) -> Result<(), String> {
        self.rig.validate()?;
        // Measured (README, "Configuration envelope"): below this damping the arm rings at the
        // end of a free move, approaches time out and runs spend their budget on re-approaches
        // (compliant kd 6 N·s/m: v-groove incomplete on a primitive timeout; kd 8: fig17-pit
        // incomplete on the primitive budget; kd 10: both complete).
        let zeta = self.rig.drive_damping_ratio();
        if zeta.is_nan() || zeta < crate::sim::MIN_DRIVE_DAMPING_RATIO {
            let name = match self.rig.drive {
                crate::sim::Drive::Stiff => "stiff",
                crate::sim::Drive::Compliant => "compliant",
            };
            return Err(format!(
                "field `rig.{name}.kd_ns_per_m`: the drive's damping ratio kd/(2·sqrt(kp·m)) is {zeta:.3}, below {} (the arm does not settle at the end of a free move)",
                crate::sim::MIN_DRIVE_DAMPING_RATIO
            ));
        }
        self.planner.validate()?;
        self.success.validate()?;
        let o = &self.oracle;
        if !(o.spacing_m > 0.0 && o.spacing_m <= 0.01) {
            return Err(format!(
                "field `oracle.spacing_m`: {} is outside 0 < spacing_m <= 0.01 m",
                o.spacing_m
            ));
        }
        if !(o.bisect_tol_m > 0.0 && o.bisect_tol_m <= o.spacing_m) {
            return Err(format!(
                "field `oracle.bisect_tol_m`: {} is outside 0 < bisect_tol_m <= spacing_m",
                o.bisect_tol_m
            ));
        }
        if !(2..=1000).contains(&o.vertex_normals) {
            return Err(format!(
                "field `oracle.vertex_normals`: {} is outside 2..=1000",
                o.vertex_normals
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_is_the_default() {
        assert_eq!(
            Config::from_toml_str(DEFAULT_CONFIG_TOML, "default.toml").unwrap(),
            Config::default()
        );
    }

    #[test]
    fn bad_fields_are_named() {
        let e = Config::from_toml_str("[rig.probe]\nradius_m = -1.0\n", "c.toml").unwrap_err();
        assert!(e.to_string().contains("rig.probe.radius_m"), "{e}");
        let e = Config::from_toml_str("[rig]\nmu_s = 0.3\nmu_k = 0.5\n", "c.toml").unwrap_err();
        assert!(e.to_string().contains("rig.mu_k"), "{e}");
        let e = Config::from_toml_str("[rig.probe]\nradus_m = 1.0\n", "c.toml").unwrap_err();
        assert!(e.to_string().contains("radus_m"), "{e}");
        let e = Config::from_toml_str("[planner]\npasses = [\"fan\", \"sideways\"]\n", "c.toml")
            .unwrap_err();
        assert!(
            e.to_string().contains("sideways") && e.to_string().contains("line 2"),
            "{e}"
        );
        let e = Config::from_toml_str("[planner]\npasses = [\"fan\", \"fan\"]\n", "c.toml")
            .unwrap_err();
        assert!(e.to_string().contains("planner.passes"), "{e}");
    }
}
