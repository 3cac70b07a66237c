//! The parameters `pullsense tune` races: their names, units and where each is set.

use clap::ValueEnum;
use pullsense::config::Config;
use serde::Serialize;

/// The parameters a race can tune.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TuneParam {
    /// The reference torque of the tracing law, N·m (`rig.tau0_nm`).
    Tau0,
    /// The tracing lean, degrees (`planner.lean_rad`).
    Lean,
    /// The tracing speed, m/s (`rig.trace_speed_mps`).
    TraceSpeed,
    /// The insertion speed, m/s (`rig.insert_speed_mps`).
    InsertSpeed,
    /// The free-move speed, m/s (`rig.free_speed_mps`).
    FreeSpeed,
}

impl TuneParam {
    pub fn name(self) -> &'static str {
        match self {
            TuneParam::Tau0 => "tau0",
            TuneParam::Lean => "lean",
            TuneParam::TraceSpeed => "trace-speed",
            TuneParam::InsertSpeed => "insert-speed",
            TuneParam::FreeSpeed => "free-speed",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            TuneParam::Tau0 => "N·m",
            TuneParam::Lean => "°",
            _ => "m/s",
        }
    }

    pub fn set(self, config: &mut Config, v: f64) {
        match self {
            TuneParam::Tau0 => config.rig.tau0_nm = v,
            TuneParam::Lean => config.planner.lean_rad = v.to_radians(),
            TuneParam::TraceSpeed => config.rig.trace_speed_mps = v,
            TuneParam::InsertSpeed => config.rig.insert_speed_mps = v,
            TuneParam::FreeSpeed => config.rig.free_speed_mps = v,
        }
    }
}

/// `v` to 3 significant digits (the values of a `START:STOP:N` list, so that 0.05:0.8:8 reads
/// 0.05, 0.157, 0.264, … rather than 0.1571428571).
pub fn three_digits(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let scale = 10f64.powi(2 - v.abs().log10().floor() as i32);
    (v * scale).round() / scale
}

#[cfg(test)]
mod tests {
    use super::three_digits;

    #[test]
    fn stepped_candidates_read_to_three_digits() {
        assert_eq!(three_digits(0.157_142_857_142_857), 0.157);
        assert_eq!(three_digits(0.05), 0.05);
        assert_eq!(three_digits(0.8), 0.8);
        assert_eq!(three_digits(47.85714), 47.9);
        assert_eq!(three_digits(0.0), 0.0);
    }
}
