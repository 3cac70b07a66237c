//! The Wilcoxon signed-rank test on paired differences, and Holm's step-down adjustment of a
//! family of p-values.

/// Differences within this of zero count as ties of the pair (dropped, as Wilcoxon's test
/// drops zero differences).
const ZERO: f64 = 1e-12;

/// Largest number of non-zero differences for which the p-value is exact (the permutation
/// distribution of the signs, by dynamic programming over doubled ranks); above it, the normal
/// approximation with the tie correction and a continuity correction.
pub const EXACT_MAX: usize = 60;

/// Two-sided p-value of the Wilcoxon signed-rank test that the paired differences `diffs` are
/// centred on zero. Zero differences are dropped; tied magnitudes share their mean rank. With
/// no non-zero difference, 1.
pub fn wilcoxon_signed_rank(diffs: &[f64]) -> f64 {
    signed_rank(diffs, EXACT_MAX)
}

/// [`wilcoxon_signed_rank`], exact up to `exact_max` non-zero differences.
fn signed_rank(diffs: &[f64], exact_max: usize) -> f64 {
    let mut d: Vec<f64> = diffs
        .iter()
        .copied()
        .filter(|x| x.is_finite() && x.abs() > ZERO)
        .collect();
    let n = d.len();
    if n == 0 {
        return 1.0;
    }
    d.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    // Doubled ranks (integers even with ties: a tie over ranks i+1..=j has mean (i+1+j)/2).
    let mut rank2 = vec![0u64; n];
    let mut ties_term = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && (d[j].abs() - d[i].abs()).abs() <= ZERO {
            j += 1;
        }
        for r in &mut rank2[i..j] {
            *r = (i + 1 + j) as u64;
        }
        let t = (j - i) as f64;
        ties_term += t * t * t - t;
        i = j;
    }
    let total2: u64 = rank2.iter().sum();
    let plus2: u64 = d
        .iter()
        .zip(&rank2)
        .filter(|(x, _)| **x > 0.0)
        .map(|(_, r)| r)
        .sum();
    let low2 = plus2.min(total2 - plus2);
    if n <= exact_max {
        // Number of sign assignments giving each doubled rank sum.
        let mut ways = vec![0f64; total2 as usize + 1];
        ways[0] = 1.0;
        let mut reach = 0usize;
        for &r in &rank2 {
            let r = r as usize;
            for s in (0..=reach).rev() {
                if ways[s] > 0.0 {
                    ways[s + r] += ways[s];
                }
            }
            reach += r;
        }
        let all: f64 = ways.iter().sum();
        let tail: f64 = ways[..=low2 as usize].iter().sum();
        return (2.0 * tail / all).min(1.0);
    }
    let nf = n as f64;
    let mean = nf * (nf + 1.0) / 4.0;
    let var = nf * (nf + 1.0) * (2.0 * nf + 1.0) / 24.0 - ties_term / 48.0;
    if var <= 0.0 {
        return 1.0;
    }
    let z = ((mean - low2 as f64 / 2.0).abs() - 0.5).max(0.0) / var.sqrt();
    (2.0 * normal_upper_tail(z)).min(1.0)
}

/// `P(Z > z)` for a standard normal `Z` (Abramowitz and Stegun 7.1.26 on erfc; absolute error
/// below 1.5e-7).
pub(crate) fn normal_upper_tail(z: f64) -> f64 {
    let x = z / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    let erfc = poly * (-x * x).exp();
    if x >= 0.0 {
        0.5 * erfc
    } else {
        1.0 - 0.5 * erfc
    }
}

/// Holm's step-down adjusted p-values of a family (same order as given): the `k`-th smallest
/// p-value times `m − k + 1`, made non-decreasing, capped at 1. Rejecting where the adjusted
/// value is below `alpha` controls the family-wise error rate at `alpha`.
pub fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]).then(a.cmp(&b)));
    let mut adjusted = vec![1.0; m];
    let mut running: f64 = 0.0;
    for (k, &i) in order.iter().enumerate() {
        running = running.max(((m - k) as f64 * p[i]).min(1.0));
        adjusted[i] = running;
    }
    adjusted
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signed_rank_matches_hand_computation() {
        // Five positive differences: only 1 of 32 sign patterns is as extreme each way.
        assert!((wilcoxon_signed_rank(&[1.0, 2.0, 3.0, 4.0, 5.0]) - 2.0 / 32.0).abs() < 1e-12);
        // Ranks 1..4, one negative (rank 1): W- = 1; P(W <= 1) = 2/16 each way.
        assert!((wilcoxon_signed_rank(&[-1.0, 2.0, 3.0, 4.0]) - 4.0 / 16.0).abs() < 1e-12);
        // Zeros are dropped; nothing left means no evidence.
        assert_eq!(wilcoxon_signed_rank(&[0.0, 0.0]), 1.0);
        assert_eq!(wilcoxon_signed_rank(&[]), 1.0);
        // Symmetric differences: no evidence either way.
        assert_eq!(wilcoxon_signed_rank(&[-1.0, 1.0, -2.0, 2.0]), 1.0);
    }

    #[test]
    fn ties_share_ranks_and_the_large_sample_agrees_with_the_exact_one() {
        // Three equal magnitudes, all positive: as extreme as can be, 2 / 8.
        assert!((wilcoxon_signed_rank(&[2.0, 2.0, 2.0]) - 0.25).abs() < 1e-12);
        // 40 differences with ties, exact against the normal approximation.
        let d: Vec<f64> = (0..40)
            .map(|i| ((i / 2) as f64 + 1.0) * if i % 4 == 0 { -1.0 } else { 1.0 })
            .collect();
        let (exact, approx) = (signed_rank(&d, EXACT_MAX), signed_rank(&d, 0));
        assert!(exact < 0.05 && approx < 0.05, "{exact} {approx}");
        assert!((exact.ln() - approx.ln()).abs() < 0.3, "{exact} {approx}");
        assert!(normal_upper_tail(0.0) - 0.5 < 1e-7);
        assert!((normal_upper_tail(1.959_964) - 0.025).abs() < 1e-6);
    }

    #[test]
    fn holm_multiplies_by_the_remaining_family_and_keeps_order() {
        let a = holm(&[0.01, 0.04, 0.03, 0.5]);
        // Sorted 0.01, 0.03, 0.04, 0.5 times 4, 3, 2, 1: 0.04, 0.09, 0.08 -> 0.09, 0.5.
        let want = [0.04, 0.09, 0.09, 0.5];
        for (x, w) in a.iter().zip(want) {
            assert!((x - w).abs() < 1e-12, "{a:?}");
        }
        assert_eq!(holm(&[0.9, 0.8]), vec![1.0, 1.0]);
        assert!(holm(&[]).is_empty());
    }
}
