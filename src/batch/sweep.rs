//! Sweeps: a grid of friction settings and reference torques over a set of worlds, one summary
//! row per grid point, and the recommended `tau0` band per friction setting.

use super::{BatchRecord, Summary, round_sig};
use crate::config::SuccessCriteria;
use crate::eval::{RunRecord, Strategy};
use serde::{Deserialize, Serialize};

/// One grid point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GridPoint {
    /// The planner.
    pub strategy: Strategy,
    /// Static friction.
    pub mu_s: f64,
    /// Kinetic friction.
    pub mu_k: f64,
    /// Reference torque, N·m.
    pub tau0: f64,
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
    /// Mean simulated time per run, seconds.
    pub sim_time_mean_s: f64,
    /// Mean wall time per run, seconds.
    pub wall_time_mean_s: f64,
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
                sim_time_mean_s: s.sim_time_mean_s,
                wall_time_mean_s: s.wall_time_mean_s,
            }
        })
        .collect()
}

/// The recommended reference torques of one strategy and friction setting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Band {
    /// The strategy.
    pub strategy: String,
    /// Static friction.
    pub mu_s: f64,
    /// Kinetic friction.
    pub mu_k: f64,
    /// Best success rate over the `tau0` values tried.
    pub best_rate: f64,
    /// The `tau0` values whose success is within 2 points of the best, ascending.
    pub tau0_within: Vec<f64>,
    /// The fastest of them (least mean simulated time per run, which is deterministic).
    pub fastest_tau0: f64,
    /// Its mean simulated time per run, seconds.
    pub fastest_sim_time_s: f64,
}

/// Success within this of the best counts as as good (2 percentage points).
pub const BAND_TOLERANCE: f64 = 0.02;

/// The `(strategy, mu_s, mu_k)` settings of `rows`, in order of first appearance.
pub fn settings(rows: &[SweepRow]) -> Vec<(String, f64, f64)> {
    let mut out: Vec<(String, f64, f64)> = Vec::new();
    for r in rows {
        let key = (r.strategy.clone(), r.mu_s, r.mu_k);
        if !out.contains(&key) {
            out.push(key);
        }
    }
    out
}

/// Per strategy and friction setting (in order of first appearance): the `tau0` values within
/// [`BAND_TOLERANCE`] of the best success rate, and the fastest of them.
pub fn recommend_bands(rows: &[SweepRow]) -> Vec<Band> {
    settings(rows)
        .into_iter()
        .filter_map(|(strategy, mu_s, mu_k)| {
            let mut mine: Vec<&SweepRow> = rows
                .iter()
                .filter(|r| {
                    r.strategy == strategy && r.mu_s == mu_s && r.mu_k == mu_k && r.runs > 0
                })
                .collect();
            mine.sort_by(|a, b| a.tau0.total_cmp(&b.tau0));
            let best = mine.iter().map(|r| r.success_rate).fold(f64::NAN, f64::max);
            let good: Vec<&&SweepRow> = mine
                .iter()
                .filter(|r| r.success_rate >= best - BAND_TOLERANCE - 1e-12)
                .collect();
            let fastest = good
                .iter()
                .min_by(|a, b| a.sim_time_mean_s.total_cmp(&b.sim_time_mean_s))?;
            Some(Band {
                strategy,
                mu_s,
                mu_k,
                best_rate: best,
                tau0_within: good.iter().map(|r| r.tau0).collect(),
                fastest_tau0: fastest.tau0,
                fastest_sim_time_s: fastest.sim_time_mean_s,
            })
        })
        .collect()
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

    fn row(mu: f64, tau0: f64, rate: f64, sim: f64) -> SweepRow {
        SweepRow {
            strategy: "pulling".to_string(),
            mu_s: mu,
            mu_k: mu,
            tau0,
            runs: 10,
            successes: (rate * 10.0) as u64,
            success_rate: rate,
            success_lo: 0.0,
            success_hi: 1.0,
            coverage_mean: 1.0,
            coverage_p5: 1.0,
            shape_error_max_m: 0.0,
            pushing_slide_mean_m: 0.0,
            jams_mean: 0.0,
            stick_slip_mean: 0.0,
            sim_time_mean_s: sim,
            wall_time_mean_s: sim / 100.0,
        }
    }

    #[test]
    fn band_is_within_two_points_and_fastest_wins() {
        let rows = vec![
            row(0.5, 0.1, 0.80, 50.0),
            row(0.5, 0.2, 0.97, 60.0),
            row(0.5, 0.3, 0.99, 70.0),
            row(0.5, 0.4, 0.90, 10.0),
            row(0.9, 0.2, 0.50, 30.0),
            row(0.9, 0.3, 0.50, 20.0),
        ];
        let b = recommend_bands(&rows);
        assert_eq!(b.len(), 2);
        assert_eq!(b[0].tau0_within, vec![0.2, 0.3]);
        assert_eq!(b[0].fastest_tau0, 0.2);
        assert_eq!(b[1].tau0_within, vec![0.2, 0.3]);
        assert_eq!(b[1].fastest_tau0, 0.3);
    }
}
