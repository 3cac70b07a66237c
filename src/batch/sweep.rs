//! Sweeps: a grid of strategies, sensor profiles, drives, friction settings, leans and reference
//! torques over a set of worlds, and one summary row per grid point.

use super::{BatchRecord, Summary, round_sig};
use crate::config::{Drive, Sensing, SuccessCriteria};
use crate::eval::{RunRecord, Strategy};
use serde::{Deserialize, Serialize};

/// One grid point. A sweep's grid runs in this nesting order, outermost first: strategy, sensor
/// profile, drive, friction setting `(mu_s, mu_k)`, lean, `tau0` (so grid point `p` holds the
/// runs with index `p · worlds + w`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GridPoint {
    /// The planner.
    pub strategy: Strategy,
    /// The sensor profile whose levels the rig's sensor fields carry (`None`: levels of no
    /// profile, a configuration's own).
    #[serde(default)]
    pub sensing: Option<Sensing>,
    /// The rig's Cartesian gain set.
    pub drive: Drive,
    /// Static friction.
    pub mu_s: f64,
    /// Kinetic friction.
    pub mu_k: f64,
    /// The tracing lean (`PlannerConfig::lean_rad`), degrees: for `pulling`, the angle between
    /// the end joint's velocity and the probe while tracing; for `pushing` and `naive`, the
    /// angle the surface follower holds the probe at from the surface's tangent (the way it
    /// moves). A pushed probe on a straight stretch is at `90° − lean` from the normal.
    pub lean_deg: f64,
    /// Reference torque, N·m.
    pub tau0: f64,
}

impl GridPoint {
    /// The grid point a run's settings make (the lean rounded as a sweep's grid rounds it).
    pub fn of(settings: &crate::eval::RunSettings) -> GridPoint {
        let c = &settings.config;
        GridPoint {
            strategy: settings.strategy,
            sensing: Sensing::identify(&c.rig),
            drive: c.rig.drive,
            mu_s: c.rig.mu_s,
            mu_k: c.rig.mu_k,
            lean_deg: round_sig(c.planner.lean_rad.to_degrees()),
            tau0: c.rig.tau0_nm,
        }
    }
}

/// A sensor profile's name in CSV rows and reports (`ideal`, `skin-arm*2`, …; `custom` for
/// levels of no profile).
pub fn sensing_name(sensing: Option<Sensing>) -> String {
    sensing.map_or_else(|| "custom".to_string(), |s| s.to_string())
}

/// A sensor profile named beside a setting in reports: `sensing NAME`, or nothing for the
/// noise-free default.
pub fn sensing_words(name: &str) -> Option<String> {
    (name != "ideal").then(|| format!("sensing {name}"))
}

fn ideal() -> String {
    "ideal".to_string()
}

/// A drive's name in CSV rows and reports (`stiff`, `compliant`), as in the config file.
pub fn drive_name(drive: Drive) -> &'static str {
    match drive {
        Drive::Stiff => "stiff",
        Drive::Compliant => "compliant",
    }
}

/// Parse a drive name (`stiff` or `compliant`).
pub fn parse_drive(text: &str) -> Result<Drive, String> {
    match text.trim() {
        "stiff" => Ok(Drive::Stiff),
        "compliant" => Ok(Drive::Compliant),
        other => Err(format!("`{other}` is neither stiff nor compliant")),
    }
}

/// Parse `a,b,c` or `START:STOP:N` (N evenly spaced values, both ends included).
pub fn parse_list(text: &str) -> Result<Vec<f64>, String> {
    let num = |s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{s}` is not a finite number"))
    };
    let parts: Vec<&str> = text.split(':').collect();
    let values = match parts.as_slice() {
        [start, stop, n] => {
            let (a, b) = (num(start)?, num(stop)?);
            let n: usize =
                n.trim().parse().ok().filter(|&n| n >= 1).ok_or_else(|| {
                    format!("count `{n}` in START:STOP:N is not a whole number >= 1")
                })?;
            if n == 1 {
                vec![a]
            } else {
                // Rounded to 12 significant digits, so 0.1:0.5:5 gives 0.3, not 0.30000000000000004.
                (0..n)
                    .map(|i| round_sig(a + (b - a) * i as f64 / (n - 1) as f64))
                    .collect()
            }
        }
        [list] => list
            .split(',')
            .map(num)
            .collect::<Result<Vec<f64>, String>>()?,
        _ => return Err(format!("`{text}` is neither a,b,c nor START:STOP:N")),
    };
    if values.is_empty() {
        return Err(format!("`{text}` holds no value"));
    }
    Ok(values)
}

/// One row of a sweep's CSV: a grid point and the summary of its runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    /// `pulling`, `pushing` or `naive`.
    pub strategy: String,
    /// Static friction.
    pub mu_s: f64,
    /// Kinetic friction.
    pub mu_k: f64,
    /// Reference torque, N·m.
    pub tau0: f64,
    /// Tracing lean, degrees (see [`GridPoint::lean_deg`]).
    pub lean_deg: f64,
    /// `stiff` or `compliant`.
    pub drive: String,
    /// The sensor profile (see [`sensing_name`]); `ideal` in rows from before it was an axis.
    #[serde(default = "ideal")]
    pub sensing: String,
    /// Runs at this point.
    pub runs: u64,
    /// Successful runs.
    pub successes: u64,
    /// Success rate.
    pub success_rate: f64,
    /// 95% Wilson interval, low end.
    pub success_lo: f64,
    /// 95% Wilson interval, high end.
    pub success_hi: f64,
    /// Mean coverage.
    pub coverage_mean: f64,
    /// 5th-percentile coverage.
    pub coverage_p5: f64,
    /// Worst shape error, metres.
    pub shape_error_max_m: f64,
    /// Mean pushing slide, metres.
    pub pushing_slide_mean_m: f64,
    /// Mean jams per run.
    pub jams_mean: f64,
    /// Mean stick-slip cycles per run.
    pub stick_slip_mean: f64,
    /// Mean jam-releases per run (`None`: the runs predate counting them apart from stick-slip).
    pub jam_release_mean: Option<f64>,
    /// Mean simulated time per run, seconds.
    pub sim_time_mean_s: f64,
    /// Mean angle `phi` between the probe axis and the tip contact's normal over every jam of
    /// these runs with the tip in contact (`Summary::jam_phi_mean_deg`), degrees; empty when
    /// there is none.
    pub jam_phi_mean_deg: Option<f64>,
    // A new per-run column goes here, before the wall time (set in `sweep_rows`): the wall
    // time stays the last column, the one allowed to differ between two runs of a sweep.
    /// Mean wall time per run, seconds.
    pub wall_time_mean_s: f64,
}

/// The setting a recommended band is over: everything but `tau0` and the lean.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Setting {
    /// The strategy.
    pub strategy: String,
    /// The sensor profile.
    pub sensing: String,
    /// Static friction.
    pub mu_s: f64,
    /// Kinetic friction.
    pub mu_k: f64,
    /// The drive.
    pub drive: String,
}

impl SweepRow {
    /// The band this row belongs to.
    pub fn setting(&self) -> Setting {
        Setting {
            strategy: self.strategy.clone(),
            sensing: self.sensing.clone(),
            mu_s: self.mu_s,
            mu_k: self.mu_k,
            drive: self.drive.clone(),
        }
    }
}

/// The settings of `rows`, in order of first appearance.
pub fn settings(rows: &[SweepRow]) -> Vec<Setting> {
    let mut out: Vec<Setting> = Vec::new();
    for r in rows {
        let key = r.setting();
        if !out.contains(&key) {
            out.push(key);
        }
    }
    out
}

/// The rows of a sweep: `records` hold index `p · worlds + w` for grid point `p` and world `w`.
pub fn sweep_rows(
    points: &[GridPoint],
    worlds: u64,
    records: &[BatchRecord],
    success: &SuccessCriteria,
) -> Vec<SweepRow> {
    points
        .iter()
        .enumerate()
        .map(|(p, g)| {
            let lo = p as u64 * worlds;
            let runs: Vec<RunRecord> = records
                .iter()
                .filter(|r| (lo..lo + worlds).contains(&r.index))
                .map(|r| r.run.clone())
                .collect();
            let s = Summary::of(&runs, success);
            SweepRow {
                strategy: g.strategy.name().to_string(),
                mu_s: g.mu_s,
                mu_k: g.mu_k,
                tau0: g.tau0,
                lean_deg: g.lean_deg,
                drive: drive_name(g.drive).to_string(),
                sensing: sensing_name(g.sensing),
                runs: s.runs,
                successes: s.successes,
                success_rate: s.success_rate,
                success_lo: s.success_ci.0,
                success_hi: s.success_ci.1,
                coverage_mean: s.coverage_mean,
                coverage_p5: s.coverage_p5,
                shape_error_max_m: s.shape_error_max_m,
                pushing_slide_mean_m: s.pushing_slide_mean_m,
                jams_mean: s.jams_mean,
                stick_slip_mean: s.stick_slip_mean,
                jam_release_mean: s.jam_release_mean,
                sim_time_mean_s: s.sim_time_mean_s,
                jam_phi_mean_deg: s.jam_phi_mean_deg,
                wall_time_mean_s: s.wall_time_mean_s,
            }
        })
        .collect()
}

/// A row of 10 successful runs at a grid point, for the tests of what is made of rows.
#[cfg(test)]
pub(crate) fn test_row(
    strategy: &str,
    drive: &str,
    (mu_s, mu_k): (f64, f64),
    lean_deg: f64,
    tau0: f64,
) -> SweepRow {
    SweepRow {
        strategy: strategy.to_string(),
        mu_s,
        mu_k,
        tau0,
        lean_deg,
        drive: drive.to_string(),
        sensing: ideal(),
        runs: 10,
        successes: 10,
        success_rate: 1.0,
        success_lo: 0.7,
        success_hi: 1.0,
        coverage_mean: 1.0,
        coverage_p5: 1.0,
        shape_error_max_m: 0.0,
        pushing_slide_mean_m: 0.0,
        jams_mean: 0.0,
        stick_slip_mean: 0.0,
        jam_release_mean: Some(0.0),
        sim_time_mean_s: 100.0,
        jam_phi_mean_deg: None,
        wall_time_mean_s: 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_ranges() {
        assert_eq!(parse_list("0.1,0.2").unwrap(), vec![0.1, 0.2]);
        assert_eq!(parse_list("0.1:0.3:3").unwrap().len(), 3);
        assert!((parse_list("0.1:0.3:3").unwrap()[1] - 0.2).abs() < 1e-12);
        assert_eq!(parse_list("0.5:0.9:1").unwrap(), vec![0.5]);
        assert_eq!(
            parse_list("0.1:0.5:5").unwrap(),
            vec![0.1, 0.2, 0.3, 0.4, 0.5]
        );
        for bad in [
            "",
            "a",
            "0.1:0.2",
            "0.1:0.2:0",
            "1:2:3:4",
            "0.1,,0.2",
            "nan",
        ] {
            assert!(parse_list(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn drives_parse_and_name() {
        for d in [Drive::Stiff, Drive::Compliant] {
            assert_eq!(parse_drive(drive_name(d)), Ok(d));
        }
        assert!(parse_drive("soft").is_err());
    }
}
