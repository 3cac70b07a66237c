//! Practical equivalence of a candidate to the best on the same worlds: the test a race uses to
//! stop once its survivors are shown to be no worse than the best by more than stated margins.
//!
//! Two one-sided (non-inferiority) bounds, each at level `alpha`:
//! - **success**: the upper bound of the best's success rate minus the candidate's, from the
//!   Bonett–Price adjusted Wald interval for paired proportions (Bonett and Price, *J. Educ.
//!   Behav. Stat.* 37, 2012), at most the margin;
//! - **robot time**: the upper end of the seeded paired bootstrap interval (level `1 - 2·alpha`)
//!   of the candidate's time over the best's (geometric mean of the per-world ratios), at most
//!   `1 +` the margin.
//!
//! A set of survivors is settled when every one is equivalent to the best. That is an
//! intersection–union test: it holds its level without a multiplicity adjustment.

use super::paired::paired_bootstrap;
use super::race::Outcome;
use super::rank_tests::normal_upper_tail;
use serde::Serialize;

/// How close counts as "as good": the race stops when every survivor is within both.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margins {
    /// Largest deficit of success rate, as a fraction (0.1 = 10 points).
    pub success: f64,
    /// Largest excess of robot time, as a fraction (0.1 = 10% slower).
    pub time: f64,
}

impl Default for Margins {
    fn default() -> Self {
        Margins {
            success: 0.1,
            time: 0.1,
        }
    }
}

/// A challenger measured against the best on the worlds both ran.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Equivalence {
    /// Worlds compared.
    pub worlds: usize,
    /// Worlds only the best succeeded on.
    pub only_best: usize,
    /// Worlds only the challenger succeeded on.
    pub only_other: usize,
    /// Upper confidence bound (level `1 - alpha`) of the best's success rate minus the
    /// challenger's.
    pub deficit_hi: f64,
    /// Interval (level `1 - 2·alpha`) of the challenger's robot time over the best's.
    pub time_ratio: (f64, f64),
    /// Both upper bounds inside the margins.
    pub within: bool,
}

/// The `z` with `P(Z > z) = alpha` for a standard normal `Z` (bisection; `alpha` in (0, 1)).
fn normal_quantile_upper(alpha: f64) -> f64 {
    let (mut lo, mut hi) = (-10.0, 10.0);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if normal_upper_tail(mid) > alpha {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The Bonett–Price one-sided upper bound (level `1 - alpha`) of `p1 - p2` on `n` paired
/// trials, `b` of which succeeded only in the first and `c` only in the second.
pub fn paired_difference_upper(b: u64, c: u64, n: u64, alpha: f64) -> f64 {
    let m = (n + 2) as f64;
    let (p12, p21) = ((b + 1) as f64 / m, (c + 1) as f64 / m);
    let d = p12 - p21;
    let se = ((p12 + p21 - d * d) / m).sqrt();
    (d + normal_quantile_upper(alpha) * se).min(1.0)
}

/// Bootstrap resamples of the time-ratio interval, and their seed (fixed: the same outcomes
/// give the same verdict).
const RESAMPLES: usize = 2000;
const SEED: u64 = 0x5eed;

/// `other` against `best` on the worlds both ran (the first `min(len)` of each).
pub fn equivalence(
    best: &[Outcome],
    other: &[Outcome],
    margins: &Margins,
    alpha: f64,
) -> Equivalence {
    let n = best.len().min(other.len());
    let only_best = (0..n)
        .filter(|&w| best[w].success && !other[w].success)
        .count();
    let only_other = (0..n)
        .filter(|&w| other[w].success && !best[w].success)
        .count();
    let deficit_hi = paired_difference_upper(only_best as u64, only_other as u64, n as u64, alpha);
    let logs: Vec<f64> = (0..n)
        .map(|w| (other[w].sim_time_s.max(1e-9) / best[w].sim_time_s.max(1e-9)).ln())
        .collect();
    let ci = paired_bootstrap(&logs, 2.0 * alpha, RESAMPLES, SEED);
    let time_ratio = (ci.lo.exp(), ci.hi.exp());
    let within = n > 0 && deficit_hi <= margins.success && time_ratio.1 <= 1.0 + margins.time;
    Equivalence {
        worlds: n,
        only_best,
        only_other,
        deficit_hi,
        time_ratio,
        within,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn runs(success: &[bool], t: &[f64]) -> Vec<Outcome> {
        success
            .iter()
            .zip(t)
            .map(|(&success, &sim_time_s)| Outcome {
                success,
                sim_time_s,
            })
            .collect()
    }

    #[test]
    fn the_bound_matches_the_hand_computation() {
        assert!((normal_quantile_upper(0.05) - 1.644_854).abs() < 1e-5);
        assert!((normal_quantile_upper(0.5)).abs() < 1e-6);
        // No discordant pair in 30: 1.645 · sqrt((2/32) / 32) = 0.0727.
        let u = paired_difference_upper(0, 0, 30, 0.05);
        assert!(
            (u - 1.644_854 * (2.0f64 / 32.0 / 32.0).sqrt()).abs() < 1e-5,
            "{u}"
        );
        // b = 4, c = 1 in 50: d = 3/52, se = sqrt((7/52 - d²)/52).
        let d = 3.0 / 52.0;
        let want = d + 1.644_854 * ((7.0 / 52.0 - d * d) / 52.0f64).sqrt();
        assert!((paired_difference_upper(4, 1, 50, 0.05) - want).abs() < 1e-5);
        // Discordance in the challenger's favour lowers the bound; more worlds narrow it.
        assert!(paired_difference_upper(1, 4, 50, 0.05) < paired_difference_upper(4, 1, 50, 0.05));
        assert!(paired_difference_upper(0, 0, 100, 0.05) < u);
    }

    #[test]
    fn identical_candidates_become_equivalent_once_the_worlds_suffice() {
        let m = Margins::default();
        let t: Vec<f64> = (0..40).map(|w| 100.0 + (w * 37 % 50) as f64).collect();
        let ok = [true; 40];
        let at =
            |n: usize| equivalence(&runs(&ok[..n], &t[..n]), &runs(&ok[..n], &t[..n]), &m, 0.05);
        // 20 worlds: 1.645 · sqrt(2/22/22) = 0.106, above 10 points.
        let e = at(20);
        assert!(!e.within && e.deficit_hi > 0.1, "{e:?}");
        assert_eq!(e.time_ratio, (1.0, 1.0));
        // 22 worlds: 0.097, within.
        assert!(at(22).within, "{:?}", at(22));
    }

    #[test]
    fn a_slower_or_less_successful_candidate_is_not_equivalent() {
        let m = Margins::default();
        let ok = [true; 60];
        let t: Vec<f64> = (0..60).map(|w| 100.0 + (w * 37 % 50) as f64).collect();
        // 20% slower on every world.
        let slow: Vec<f64> = t.iter().map(|x| x * 1.2).collect();
        let e = equivalence(&runs(&ok, &t), &runs(&ok, &slow), &m, 0.05);
        assert!(!e.within && e.time_ratio.0 > 1.1, "{e:?}");
        // 5% slower on every world, or 20% faster: within.
        for f in [1.05, 0.8] {
            let near: Vec<f64> = t.iter().map(|x| x * f).collect();
            let e = equivalence(&runs(&ok, &t), &runs(&ok, &near), &m, 0.05);
            assert!(e.within, "{e:?}");
        }
        // Fails one world in six: 10 worlds only the best succeeded on, a deficit bound above
        // 10 points.
        let some: Vec<bool> = (0..60).map(|w| w % 6 != 0).collect();
        let e = equivalence(&runs(&ok, &t), &runs(&some, &t), &m, 0.05);
        assert_eq!((e.only_best, e.only_other), (10, 0));
        assert!(!e.within && e.deficit_hi > 0.1, "{e:?}");
    }
}
