//! Paired statistics for two batches over the same worlds: the exact McNemar test on a yes/no
//! outcome and a seeded paired bootstrap interval on a continuous figure.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// `ln C(n, k)`.
fn ln_choose(n: u64, k: u64) -> f64 {
    let k = k.min(n - k);
    (0..k).map(|i| ((n - i) as f64 / (i + 1) as f64).ln()).sum()
}

/// `P(X <= k)` for `X ~ Binomial(n, 1/2)`.
pub fn binomial_half_cdf(k: u64, n: u64) -> f64 {
    if k >= n {
        return 1.0;
    }
    let ln_half_n = -(n as f64) * std::f64::consts::LN_2;
    let terms: Vec<f64> = (0..=k).map(|i| ln_choose(n, i) + ln_half_n).collect();
    let top = terms.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (top.exp() * terms.iter().map(|t| (t - top).exp()).sum::<f64>()).min(1.0)
}

/// The exact (binomial) McNemar test, two-sided: `b` pairs succeeded only in the first batch,
/// `c` only in the second. Under no difference each discordant pair is a fair coin, so
/// `p = min(1, 2 · P(X <= min(b, c)))`, `X ~ Binomial(b + c, 1/2)`; 1 when there is no
/// discordant pair.
pub fn mcnemar_exact(b: u64, c: u64) -> f64 {
    let n = b + c;
    if n == 0 {
        return 1.0;
    }
    (2.0 * binomial_half_cdf(b.min(c), n)).min(1.0)
}

/// A bootstrap interval of the mean of paired differences.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Interval {
    /// The mean difference.
    pub mean: f64,
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// The percentile bootstrap interval (level `1 - alpha`) of the mean of `diffs`, from
/// `resamples` resamples drawn with a `ChaCha8Rng` seeded with `seed` (deterministic).
pub fn paired_bootstrap(diffs: &[f64], alpha: f64, resamples: usize, seed: u64) -> Interval {
    let n = diffs.len();
    if n == 0 {
        return Interval {
            mean: f64::NAN,
            lo: f64::NAN,
            hi: f64::NAN,
        };
    }
    let mean = diffs.iter().sum::<f64>() / n as f64;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut means: Vec<f64> = (0..resamples.max(1))
        .map(|_| (0..n).map(|_| diffs[rng.random_range(0..n)]).sum::<f64>() / n as f64)
        .collect();
    means.sort_by(f64::total_cmp);
    let at = |q: f64| super::percentile(&means, q);
    Interval {
        mean,
        lo: at(alpha / 2.0),
        hi: at(1.0 - alpha / 2.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mcnemar_matches_hand_computation() {
        // b = 0, c = 5: 2 · (1/2)^5 = 1/16.
        assert!((mcnemar_exact(0, 5) - 0.0625).abs() < 1e-12);
        // b = 1, c = 9: 2 · (1 + 10) / 1024 = 22/1024.
        assert!((mcnemar_exact(9, 1) - 22.0 / 1024.0).abs() < 1e-12);
        // b = 2, c = 8: 2 · (1 + 10 + 45) / 1024 = 112/1024.
        assert!((mcnemar_exact(2, 8) - 112.0 / 1024.0).abs() < 1e-12);
        // b = 3, c = 3: symmetric, 2 · 42/64 > 1, so 1.
        assert_eq!(mcnemar_exact(3, 3), 1.0);
        // b = 0, c = 1: 2 · 1/2 = 1.
        assert_eq!(mcnemar_exact(0, 1), 1.0);
        assert_eq!(mcnemar_exact(0, 0), 1.0);
        // b = 0, c = 6: 2/64 = 0.03125, the smallest count significant at 0.05.
        assert!((mcnemar_exact(6, 0) - 0.03125).abs() < 1e-12);
        // Large n stays finite: b = 0, c = 2000 is 2^-1999, below any alpha.
        assert!(mcnemar_exact(0, 2000) < 1e-300);
    }

    #[test]
    fn binomial_cdf_sums_to_one_and_is_symmetric() {
        assert!((binomial_half_cdf(10, 10) - 1.0).abs() < 1e-12);
        // P(X <= 4) + P(X >= 6) + P(X = 5) = 1, with P(X = 5) = 252/1024.
        let lo = binomial_half_cdf(4, 10);
        assert!((2.0 * lo + 252.0 / 1024.0 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn bootstrap_is_deterministic_and_covers_the_mean() {
        let d: Vec<f64> = (0..40)
            .map(|i| 0.01 * ((i * 7) % 11) as f64 - 0.02)
            .collect();
        let a = paired_bootstrap(&d, 0.05, 2000, 3);
        assert_eq!(a, paired_bootstrap(&d, 0.05, 2000, 3));
        assert!(a.lo < a.mean && a.mean < a.hi, "{a:?}");
        let zero = paired_bootstrap(&[0.0; 10], 0.05, 500, 0);
        assert_eq!((zero.lo, zero.mean, zero.hi), (0.0, 0.0, 0.0));
        // A shift every pair shares is found.
        let worse: Vec<f64> = d.iter().map(|x| x - 0.2).collect();
        assert!(paired_bootstrap(&worse, 0.05, 2000, 0).hi < 0.0);
    }
}
