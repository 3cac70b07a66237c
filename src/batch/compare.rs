//! The regression verdict between two batches over the same worlds: runs paired by world,
//! success compared by the exact McNemar test, continuous figures by a paired bootstrap
//! interval of the mean difference (new − base), and the runs whose success flipped.

use super::BatchRecord;
use super::paired::{Interval, mcnemar_exact, paired_bootstrap};
use crate::config::SuccessCriteria;
use crate::eval::RunRecord;
use serde::Serialize;

/// A continuous per-run figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Figure {
    /// Coverage of the touchable contour (higher is better).
    Coverage,
    /// Simulated time, seconds (lower is better).
    SimTime,
    /// Pushing slide, metres (lower is better).
    PushingSlide,
}

impl Figure {
    /// Every figure, in report order.
    pub const ALL: [Figure; 3] = [Figure::Coverage, Figure::SimTime, Figure::PushingSlide];

    /// The name on the command line and in records.
    pub fn name(self) -> &'static str {
        match self {
            Figure::Coverage => "coverage",
            Figure::SimTime => "sim-time",
            Figure::PushingSlide => "pushing-slide",
        }
    }

    /// The figure of one run.
    pub fn of(self, r: &RunRecord) -> f64 {
        match self {
            Figure::Coverage => r.metrics.coverage,
            Figure::SimTime => r.sim_time_s,
            Figure::PushingSlide => r.pushing_slide_m,
        }
    }

    /// Whether a larger value is better.
    pub fn higher_is_better(self) -> bool {
        matches!(self, Figure::Coverage)
    }
}

impl std::str::FromStr for Figure {
    type Err = String;
    fn from_str(s: &str) -> Result<Figure, String> {
        Figure::ALL
            .into_iter()
            .find(|f| f.name() == s)
            .ok_or_else(|| {
                format!("unknown figure `{s}` (expected coverage, sim-time or pushing-slide)")
            })
    }
}

/// How to judge.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareConfig {
    /// Significance level of every test.
    pub alpha: f64,
    /// Figures on which a significant worsening fails the comparison (success always does).
    pub fail_on: Vec<Figure>,
    /// Bootstrap resamples.
    pub resamples: usize,
    /// Seed of the bootstrap.
    pub seed: u64,
}

impl Default for CompareConfig {
    fn default() -> Self {
        CompareConfig {
            alpha: 0.05,
            fail_on: Vec::new(),
            resamples: 10_000,
            seed: 0,
        }
    }
}

/// Success in both batches, paired.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuccessVerdict {
    /// Successes in the base batch.
    pub base: u64,
    /// Successes in the new batch.
    pub new: u64,
    /// Pairs that succeeded only in the base batch.
    pub only_base: u64,
    /// Pairs that succeeded only in the new batch.
    pub only_new: u64,
    /// The exact McNemar p-value (two-sided).
    pub p_value: f64,
    /// More pairs lost than gained, and `p_value < alpha`.
    pub worse: bool,
}

/// One continuous figure in both batches, paired.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigureVerdict {
    /// Which figure.
    pub figure: Figure,
    /// Mean over the base batch.
    pub base_mean: f64,
    /// Mean over the new batch.
    pub new_mean: f64,
    /// Bootstrap interval of the mean of `new − base`.
    pub diff: Interval,
    /// The interval lies wholly on the worse side of 0.
    pub worse: bool,
    /// The interval lies wholly on the better side of 0.
    pub better: bool,
}

/// A world whose success differs between the batches.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Flip {
    /// World name.
    pub world: String,
    /// Its index in the base batch.
    pub base_index: u64,
    /// Its index in the new batch.
    pub new_index: u64,
    /// Success in the new batch (so `false` is a regression).
    pub new_success: bool,
}

/// The verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Paired runs.
    pub pairs: usize,
    /// The significance level used.
    pub alpha: f64,
    /// Success.
    pub success: SuccessVerdict,
    /// The continuous figures.
    pub figures: Vec<FigureVerdict>,
    /// Worlds whose success flipped, in batch order.
    pub flips: Vec<Flip>,
    /// What failed the comparison (`success` and the named figures that got worse).
    pub failed_on: Vec<String>,
    /// The base batch's runs that are not complete, by reason (see [`super::reasons`]).
    pub base_reasons: Vec<(String, u64)>,
    /// The same for the new batch.
    pub new_reasons: Vec<(String, u64)>,
}

impl Comparison {
    /// Whether the new batch is significantly worse on anything it is judged on.
    pub fn failed(&self) -> bool {
        !self.failed_on.is_empty()
    }
}

/// Compare `new` with `base`; both must hold the same worlds in the same order (by index).
pub fn compare(
    base: &[BatchRecord],
    new: &[BatchRecord],
    criteria: &SuccessCriteria,
    cfg: &CompareConfig,
) -> Result<Comparison, String> {
    let sorted = |v: &[BatchRecord]| {
        let mut v: Vec<BatchRecord> = v.to_vec();
        v.sort_by_key(|r| r.index);
        v
    };
    let (base, new) = (sorted(base), sorted(new));
    if base.len() != new.len() {
        return Err(format!(
            "the batches hold {} and {} runs; compare needs the same worlds in the same order",
            base.len(),
            new.len()
        ));
    }
    if let Some((i, (a, b))) = base
        .iter()
        .zip(&new)
        .enumerate()
        .find(|(_, (a, b))| a.run.world != b.run.world)
    {
        return Err(format!(
            "run {} is world `{}` (index {}) in the base batch but `{}` (index {}) in the new one; compare needs the same worlds in the same order",
            i + 1,
            a.run.world,
            a.index,
            b.run.world,
            b.index
        ));
    }
    let ok = |r: &BatchRecord| r.run.succeeded(criteria);
    let count = |f: &dyn Fn(&(&BatchRecord, &BatchRecord)) -> bool| {
        base.iter().zip(&new).filter(|p| f(p)).count() as u64
    };
    let only_base = count(&|(a, b)| ok(a) && !ok(b));
    let only_new = count(&|(a, b)| !ok(a) && ok(b));
    let p_value = mcnemar_exact(only_base, only_new);
    let success = SuccessVerdict {
        base: base.iter().filter(|r| ok(r)).count() as u64,
        new: new.iter().filter(|r| ok(r)).count() as u64,
        only_base,
        only_new,
        p_value,
        worse: only_base > only_new && p_value < cfg.alpha,
    };
    let n = base.len() as f64;
    let figures: Vec<FigureVerdict> = Figure::ALL
        .iter()
        .enumerate()
        .map(|(k, &figure)| {
            let diffs: Vec<f64> = base
                .iter()
                .zip(&new)
                .map(|(a, b)| figure.of(&b.run) - figure.of(&a.run))
                .collect();
            let diff = paired_bootstrap(&diffs, cfg.alpha, cfg.resamples, cfg.seed + k as u64);
            let (below, above) = (diff.hi < 0.0, diff.lo > 0.0);
            let (worse, better) = if figure.higher_is_better() {
                (below, above)
            } else {
                (above, below)
            };
            FigureVerdict {
                figure,
                base_mean: base.iter().map(|r| figure.of(&r.run)).sum::<f64>() / n,
                new_mean: new.iter().map(|r| figure.of(&r.run)).sum::<f64>() / n,
                diff,
                worse,
                better,
            }
        })
        .collect();
    let flips = base
        .iter()
        .zip(&new)
        .filter(|(a, b)| ok(a) != ok(b))
        .map(|(a, b)| Flip {
            world: a.run.world.clone(),
            base_index: a.index,
            new_index: b.index,
            new_success: ok(b),
        })
        .collect();
    let mut failed_on = Vec::new();
    if success.worse {
        failed_on.push("success".to_string());
    }
    for f in &figures {
        if f.worse && cfg.fail_on.contains(&f.figure) {
            failed_on.push(f.figure.name().to_string());
        }
    }
    let reasons = |v: &[BatchRecord]| {
        super::reasons(&v.iter().map(|r| r.run.clone()).collect::<Vec<RunRecord>>())
    };
    Ok(Comparison {
        base_reasons: reasons(&base),
        new_reasons: reasons(&new),
        pairs: base.len(),
        alpha: cfg.alpha,
        success,
        figures,
        flips,
        failed_on,
    })
}
