//! The paired verdict of a sweep over `tau0`: per setting (strategy, drive, friction, lean),
//! the reference torques that cannot be told from the best on the same worlds, by the tests of
//! `tune` run once over every world (a [`Race`] of one block).

use super::BatchRecord;
use super::race::{Outcome, Race, RaceRules};
use super::sweep::{GridPoint, drive_name, sensing_name, sensing_words};
use crate::config::SuccessCriteria;

/// One setting's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct PairedBand {
    /// The setting, as a label (`pulling, stiff drive, lean 45°, mu_s 0.3 / mu_k 0.24`).
    pub setting: String,
    /// The race over its `tau0` values, decided in one round over every world.
    pub race: Race,
}

/// The verdict per setting of a sweep whose grid has `worlds` worlds per point, for the settings
/// with at least two `tau0` values whose every run is in `records`.
pub fn paired_bands(
    points: &[GridPoint],
    worlds: u64,
    records: &[BatchRecord],
    success: &SuccessCriteria,
    alpha: f64,
) -> Vec<PairedBand> {
    let n = worlds as usize;
    let outcome = |p: usize, w: usize| {
        let i = (p * n + w) as u64;
        records
            .binary_search_by_key(&i, |r| r.index)
            .ok()
            .map(|at| Outcome {
                success: records[at].run.succeeded(success),
                sim_time_s: records[at].run.sim_time_s,
            })
    };
    let same_setting = |a: &GridPoint, b: &GridPoint| {
        a.strategy == b.strategy
            && a.sensing == b.sensing
            && a.drive == b.drive
            && a.mu_s == b.mu_s
            && a.mu_k == b.mu_k
            && a.lean_deg == b.lean_deg
    };
    let mut out = Vec::new();
    let mut start = 0;
    while start < points.len() {
        let mut stop = start + 1;
        while stop < points.len() && same_setting(&points[start], &points[stop]) {
            stop += 1;
        }
        let group: Vec<usize> = (start..stop).collect();
        start = stop;
        if group.len() < 2 || n == 0 {
            continue;
        }
        let block: Option<Vec<(usize, Vec<Outcome>)>> = group
            .iter()
            .enumerate()
            .map(|(c, &p)| {
                (0..n)
                    .map(|w| outcome(p, w))
                    .collect::<Option<Vec<_>>>()
                    .map(|o| (c, o))
            })
            .collect();
        let Some(block) = block else {
            continue;
        };
        let mut race = Race::new(group.iter().map(|&p| points[p].tau0).collect());
        race.add_block(
            &block,
            &RaceRules {
                alpha,
                min_worlds: n,
                equivalence: None,
            },
        );
        let g = &points[group[0]];
        out.push(PairedBand {
            setting: format!(
                "{}, {}{} drive, lean {}°, mu_s {} / mu_k {}",
                g.strategy,
                sensed(g.sensing),
                drive_name(g.drive),
                g.lean_deg,
                g.mu_s,
                g.mu_k
            ),
            race,
        });
    }
    out
}

/// `sensing skin-arm, ` for a sensor profile other than the noise-free one, else nothing.
fn sensed(s: Option<crate::config::Sensing>) -> String {
    sensing_words(&sensing_name(s))
        .map(|w| format!("{w}, "))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::{Strategy, run_world};

    /// A sweep's records: `tau0` 0.1 and 0.3 at one setting over 12 worlds, every run the same
    /// real ideal run, robot time scaled by `slower` for `tau0` 0.1.
    fn sweep(slower: f64) -> (Vec<GridPoint>, Vec<BatchRecord>) {
        let (world, settings) = crate::batch::summary::tests::pits_3_ideal();
        let run = run_world(&world, &settings).record;
        let point = |tau0| GridPoint {
            strategy: Strategy::PULLING,
            tau0,
            ..GridPoint::of(&settings)
        };
        let points = vec![point(0.1), point(0.3)];
        let records = (0..24u64)
            .map(|i| {
                let mut r = run.clone();
                if i < 12 {
                    r.sim_time_s *= slower * (1.0 + 0.01 * i as f64);
                }
                BatchRecord {
                    index: i,
                    run: r,
                    batch: None,
                }
            })
            .collect();
        (points, records)
    }

    #[test]
    fn a_slower_torque_drops_on_robot_time_and_equal_ones_stay() {
        let success = SuccessCriteria::default();
        let (points, records) = sweep(1.5);
        let v = paired_bands(&points, 12, &records, &success, 0.05);
        assert_eq!(v.len(), 1);
        assert_eq!(v[0].race.alive(), vec![1]);
        assert!(v[0].setting.contains("mu_s"), "{}", v[0].setting);
        assert!(
            v[0].race
                .advice("tau0", "N·m", "x")
                .contains("0.1 on robot time")
        );
        // The same runs at both torques: nothing told apart.
        let (points, mut records) = sweep(1.0);
        for r in &mut records {
            r.run.sim_time_s = records_time(r.index);
        }
        let v = paired_bands(&points, 12, &records, &success, 0.05);
        assert_eq!(v[0].race.alive(), vec![0, 1]);
        // A setting with a run missing gets no verdict.
        records.pop();
        assert!(paired_bands(&points, 12, &records, &success, 0.05).is_empty());
    }

    /// The same robot time for both torques on each world.
    fn records_time(index: u64) -> f64 {
        100.0 + (index % 12) as f64
    }
}
