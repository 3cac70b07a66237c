//! The recommended band of one setting (strategy, friction, drive): the `(tau0, lean)` points
//! whose success is within 2 points of the best, and the fastest of them.

use super::sweep::{Setting, SweepRow, sensing_words, settings};
use serde::Serialize;
use std::fmt;

/// Success within this of the best counts as as good (2 percentage points).
pub const BAND_TOLERANCE: f64 = 0.02;

/// The recommended reference torques and leans of one setting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Band {
    /// Strategy, friction and drive.
    pub setting: Setting,
    /// Best success rate over the `(tau0, lean)` points tried.
    pub best_rate: f64,
    /// The `(tau0 N·m, lean °)` points whose success is within [`BAND_TOLERANCE`] of the best,
    /// by `tau0`, then lean.
    pub within: Vec<(f64, f64)>,
    /// The fastest of them (least mean simulated time per run, which is deterministic; the first
    /// in `within` order among equals).
    pub fastest: (f64, f64),
    /// Its mean simulated time per run, seconds.
    pub fastest_sim_time_s: f64,
}

/// Per setting (in order of first appearance): the points within [`BAND_TOLERANCE`] of the best
/// success rate, and the fastest of them. Points without runs are left out.
pub fn recommend_bands(rows: &[SweepRow]) -> Vec<Band> {
    settings(rows)
        .into_iter()
        .filter_map(|setting| {
            let mut mine: Vec<&SweepRow> = rows
                .iter()
                .filter(|r| r.setting() == setting && r.runs > 0)
                .collect();
            mine.sort_by(|a, b| {
                a.tau0
                    .total_cmp(&b.tau0)
                    .then(a.lean_deg.total_cmp(&b.lean_deg))
            });
            let best = mine.iter().map(|r| r.success_rate).fold(f64::NAN, f64::max);
            let good: Vec<&&SweepRow> = mine
                .iter()
                .filter(|r| r.success_rate >= best - BAND_TOLERANCE - 1e-12)
                .collect();
            let fastest = good
                .iter()
                .min_by(|a, b| a.sim_time_mean_s.total_cmp(&b.sim_time_mean_s))?;
            Some(Band {
                setting,
                best_rate: best,
                within: good.iter().map(|r| (r.tau0, r.lean_deg)).collect(),
                fastest: (fastest.tau0, fastest.lean_deg),
                fastest_sim_time_s: fastest.sim_time_mean_s,
            })
        })
        .collect()
}

impl fmt::Display for Band {
    /// One line: `pulling mu_s 0.3 mu_k 0.24 drive stiff: best 100.0%; (tau0 N·m, lean °) in
    /// {(0.2, 45), (0.3, 45)}; fastest tau0 0.3 N·m lean 45° (12.0 s sim per run)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = &self.setting;
        let within: Vec<String> = self
            .within
            .iter()
            .map(|(t, l)| format!("({t}, {l})"))
            .collect();
        write!(
            f,
            "{}{} mu_s {} mu_k {} drive {}: best {:.1}%; (tau0 N·m, lean °) in {{{}}}; fastest tau0 {} N·m lean {}° ({:.1} s sim per run)",
            s.strategy,
            sensing_words(&s.sensing)
                .map(|w| format!(" {w}"))
                .unwrap_or_default(),
            s.mu_s,
            s.mu_k,
            s.drive,
            100.0 * self.best_rate,
            within.join(", "),
            self.fastest.0,
            self.fastest.1,
            self.fastest_sim_time_s
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::sweep::test_row;

    fn row(mu: f64, drive: &str, lean: f64, tau0: f64, rate: f64, sim: f64) -> SweepRow {
        let mut r = test_row("pulling", drive, (mu, mu), lean, tau0);
        r.success_rate = rate;
        r.sim_time_mean_s = sim;
        r
    }

    #[test]
    fn band_is_within_two_points_and_fastest_wins() {
        let rows = vec![
            row(0.5, "stiff", 45.0, 0.1, 0.80, 50.0),
            row(0.5, "stiff", 45.0, 0.2, 0.97, 60.0),
            row(0.5, "stiff", 45.0, 0.3, 0.99, 70.0),
            row(0.5, "stiff", 45.0, 0.4, 0.90, 10.0),
            row(0.9, "stiff", 45.0, 0.2, 0.50, 30.0),
            row(0.9, "stiff", 45.0, 0.3, 0.50, 20.0),
        ];
        let b = recommend_bands(&rows);
        assert_eq!(b.len(), 2);
        assert_eq!(b[0].within, vec![(0.2, 45.0), (0.3, 45.0)]);
        assert_eq!(b[0].fastest, (0.2, 45.0));
        assert_eq!(b[1].within, vec![(0.2, 45.0), (0.3, 45.0)]);
        assert_eq!(b[1].fastest, (0.3, 45.0));
    }

    #[test]
    fn bands_are_per_drive_and_over_tau0_and_lean() {
        let rows = vec![
            row(0.5, "stiff", 30.0, 0.2, 0.60, 10.0),
            row(0.5, "stiff", 60.0, 0.2, 0.90, 30.0),
            row(0.5, "stiff", 30.0, 0.3, 0.89, 20.0),
            row(0.5, "stiff", 60.0, 0.3, 0.70, 5.0),
            row(0.5, "compliant", 30.0, 0.2, 0.40, 50.0),
            row(0.5, "compliant", 60.0, 0.2, 0.40, 40.0),
        ];
        let b = recommend_bands(&rows);
        assert_eq!(b.len(), 2);
        assert_eq!(b[0].setting.drive, "stiff");
        assert_eq!(b[0].within, vec![(0.2, 60.0), (0.3, 30.0)]);
        assert_eq!(b[0].fastest, (0.3, 30.0));
        assert_eq!(b[1].setting.drive, "compliant");
        assert_eq!(b[1].within, vec![(0.2, 30.0), (0.2, 60.0)]);
        assert_eq!(b[1].fastest, (0.2, 60.0));
        assert_eq!(
            b[0].to_string(),
            "pulling mu_s 0.5 mu_k 0.5 drive stiff: best 90.0%; (tau0 N·m, lean °) in {(0.2, 60), (0.3, 30)}; fastest tau0 0.3 N·m lean 30° (20.0 s sim per run)"
        );
    }
}
