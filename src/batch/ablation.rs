//! Ablations: the planner with each named rule left out in turn (a pass family, a fallback), run
//! on the same worlds as the full planner and compared with it.

use super::{BatchRecord, Summary};
use crate::config::{PlannerConfig, SuccessCriteria};
use crate::eval::RunRecord;
use crate::planner::rules;
use serde::Serialize;

/// One planner variant of an ablation.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// `full`, or `-NAME` for the rule left out.
    pub name: String,
    /// The planner's configuration.
    pub config: PlannerConfig,
}

/// The full planner, then one variant per switchable rule in use, with that rule left out: the
/// registry's pass families, fallbacks and settings ([`crate::planner::rules`]), in its order.
pub fn variants(full: &PlannerConfig) -> Vec<Variant> {
    let mut out = vec![Variant {
        name: "full".into(),
        config: full.clone(),
    }];
    for rule in rules::rules() {
        if let Some(config) = rule.left_out(full) {
            out.push(Variant {
                name: format!("-{}", rule.name),
                config,
            });
        }
    }
    out
}

/// One row of the ablation table.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct AblationRow {
    /// The variant's name.
    pub variant: String,
    /// Runs.
    pub runs: u64,
    /// Successful runs (the batch criteria).
    pub successes: u64,
    /// Success rate.
    pub success_rate: f64,
    /// 95% Wilson interval, low end.
    pub success_lo: f64,
    /// 95% Wilson interval, high end.
    pub success_hi: f64,
    /// Success rate minus the full planner's, in points of 1.
    pub success_delta: f64,
    /// Mean coverage.
    pub coverage_mean: f64,
    /// Mean coverage minus the full planner's.
    pub coverage_delta: f64,
    /// Mean false `W3`, metres.
    pub false_w3_mean_m: f64,
    /// Mean simulated time per run, seconds.
    pub sim_time_mean_s: f64,
    /// Runs whose result equals the full planner's on the same world (status, scores, motions
    /// and simulated time): all of them means the rule changed nothing on these worlds.
    pub same_as_full: u64,
    /// Areas (or motions) the rule entered or rescued in the full planner's runs.
    pub fired_in_full: u64,
}

/// Whether two runs of one world have the same result (wall time and `found_by` aside).
pub fn same_result(a: &RunRecord, b: &RunRecord) -> bool {
    a.status == b.status
        && a.metrics == b.metrics
        && (a.insertions, a.swings, a.traces, a.primitives)
            == (b.insertions, b.swings, b.traces, b.primitives)
        && a.sim_time_s == b.sim_time_s
        && a.cases == b.cases
}

/// The table: `records` hold the variants' runs in order, `worlds` runs per variant (indices
/// `v · worlds + w`).
pub fn ablation_rows(
    variants: &[Variant],
    worlds: u64,
    records: &[BatchRecord],
    success: &SuccessCriteria,
) -> Vec<AblationRow> {
    let of = |v: usize| -> Vec<&RunRecord> {
        let lo = v as u64 * worlds;
        records
            .iter()
            .filter(|r| (lo..lo + worlds).contains(&r.index))
            .map(|r| &r.run)
            .collect()
    };
    let full = of(0);
    let full_summary = Summary::of(
        &full.iter().map(|r| (*r).clone()).collect::<Vec<_>>(),
        success,
    );
    variants
        .iter()
        .enumerate()
        .map(|(v, variant)| {
            let runs = of(v);
            let owned: Vec<RunRecord> = runs.iter().map(|r| (*r).clone()).collect();
            let s = Summary::of(&owned, success);
            let n = owned.len().max(1) as f64;
            let mean = |f: &dyn Fn(&RunRecord) -> f64| owned.iter().map(f).sum::<f64>() / n;
            let rule = variant.name.trim_start_matches('-');
            let fired_in_full = full
                .iter()
                .map(|r| {
                    r.found_by
                        .passes
                        .iter()
                        .filter(|(p, _)| p.name() == rule)
                        .map(|(_, k)| *k)
                        .chain(
                            r.found_by
                                .fallbacks
                                .iter()
                                .filter(|(f, _)| f.name() == rule)
                                .map(|(_, k)| *k),
                        )
                        .sum::<u64>()
                })
                .sum();
            let same_as_full = runs
                .iter()
                .zip(&full)
                .filter(|(a, b)| a.world == b.world && same_result(a, b))
                .count() as u64;
            let coverage_mean = mean(&|r| r.metrics.coverage);
            AblationRow {
                variant: variant.name.clone(),
                runs: s.runs,
                successes: s.successes,
                success_rate: s.success_rate,
                success_lo: s.success_ci.0,
                success_hi: s.success_ci.1,
                success_delta: s.success_rate - full_summary.success_rate,
                coverage_mean,
                coverage_delta: coverage_mean
                    - full.iter().map(|r| r.metrics.coverage).sum::<f64>()
                        / full.len().max(1) as f64,
                false_w3_mean_m: mean(&|r| r.metrics.false_w3_m),
                sim_time_mean_s: mean(&|r| r.sim_time_s),
                same_as_full,
                fired_in_full,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Fallback, PassFamily};

    #[test]
    fn one_variant_per_rule_each_missing_exactly_that_rule() {
        let full = PlannerConfig::default();
        let v = variants(&full);
        assert_eq!(v.len(), 1 + PassFamily::ALL.len() + Fallback::ALL.len());
        assert_eq!(v[0].config, full);
        let fan = v.iter().find(|v| v.name == "-fan").unwrap();
        assert_eq!(fan.config.passes.len(), full.passes.len() - 1);
        assert!(!fan.config.passes.contains(&PassFamily::Fan));
        assert_eq!(fan.config.fallbacks, full.fallbacks);
        let last = v.last().unwrap();
        assert_eq!(
            last.name,
            format!("-{}", Fallback::ALL.last().unwrap().name())
        );
        assert!(!last.config.uses(*Fallback::ALL.last().unwrap()));
    }
}
