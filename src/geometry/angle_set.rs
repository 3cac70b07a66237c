//! Sets of directions: finite unions of arcs of the unit circle.

use std::f64::consts::TAU;

/// One arc of directions: from `start` counter-clockwise by `len` radians (`0 < len <= 2π`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleInterval {
    /// Start angle, radians in `[0, 2π)`.
    pub start: f64,
    /// Counter-clockwise extent, radians.
    pub len: f64,
}

impl AngleInterval {
    /// The middle direction of the arc, radians in `[0, 2π)`.
    pub fn mid(&self) -> f64 {
        (self.start + 0.5 * self.len).rem_euclid(TAU)
    }
}

/// A set of directions, kept as sorted disjoint closed arcs `[lo, hi]` within `[0, 2π]`.
/// Arcs shorter than [`AngleSet::MIN_ARC`] are dropped, so boundaries have measure zero.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AngleSet {
    arcs: Vec<(f64, f64)>,
}

impl AngleSet {
    /// Arcs shorter than this (radians) are treated as empty.
    pub const MIN_ARC: f64 = 1e-12;

    /// No direction.
    pub fn empty() -> Self {
        AngleSet { arcs: Vec::new() }
    }

    /// Every direction.
    pub fn full() -> Self {
        AngleSet {
            arcs: vec![(0.0, TAU)],
        }
    }

    /// The arc from `start` counter-clockwise by `len` (clamped to `[0, 2π]`).
    pub fn arc(start: f64, len: f64) -> Self {
        let len = len.min(TAU);
        if len < Self::MIN_ARC || !start.is_finite() {
            return Self::empty();
        }
        if len >= TAU {
            return Self::full();
        }
        let lo = start.rem_euclid(TAU);
        let hi = lo + len;
        let mut s = AngleSet::empty();
        if hi <= TAU {
            s.arcs.push((lo, hi));
        } else {
            s.arcs.push((0.0, hi - TAU));
            s.arcs.push((lo, TAU));
        }
        s
    }

    /// The arc from angle `a` counter-clockwise to angle `b`.
    pub fn between(a: f64, b: f64) -> Self {
        Self::arc(a, (b - a).rem_euclid(TAU))
    }

    fn normalize(mut arcs: Vec<(f64, f64)>) -> Self {
        arcs.retain(|&(lo, hi)| hi - lo >= Self::MIN_ARC);
        arcs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut out: Vec<(f64, f64)> = Vec::with_capacity(arcs.len());
        for (lo, hi) in arcs {
            match out.last_mut() {
                Some(last) if lo <= last.1 => last.1 = last.1.max(hi),
                _ => out.push((lo, hi)),
            }
        }
        AngleSet { arcs: out }
    }

    /// Whether no direction is in the set.
    pub fn is_empty(&self) -> bool {
        self.arcs.is_empty()
    }

    /// Total angle covered, radians.
    pub fn measure(&self) -> f64 {
        self.arcs.iter().map(|(lo, hi)| hi - lo).sum()
    }

    /// Whether direction `a` (any real angle) is in the set.
    pub fn contains(&self, a: f64) -> bool {
        let a = a.rem_euclid(TAU);
        self.arcs.iter().any(|&(lo, hi)| lo <= a && a <= hi)
    }

    /// The union of two sets.
    pub fn union(&self, other: &AngleSet) -> AngleSet {
        let mut arcs = self.arcs.clone();
        arcs.extend_from_slice(&other.arcs);
        Self::normalize(arcs)
    }

    /// The union of many sets, normalised once.
    pub fn union_all(sets: &[AngleSet]) -> AngleSet {
        Self::normalize(sets.iter().flat_map(|s| s.arcs.iter().copied()).collect())
    }

    /// Add the arcs of `other` to `self`.
    pub fn add(&mut self, other: &AngleSet) {
        *self = self.union(other);
    }

    /// Every direction not in the set.
    pub fn complement(&self) -> AngleSet {
        let mut arcs = Vec::with_capacity(self.arcs.len() + 1);
        let mut at = 0.0;
        for &(lo, hi) in &self.arcs {
            if lo > at {
                arcs.push((at, lo));
            }
            at = hi;
        }
        if at < TAU {
            arcs.push((at, TAU));
        }
        Self::normalize(arcs)
    }

    /// The directions in both sets.
    pub fn intersect(&self, other: &AngleSet) -> AngleSet {
        self.complement().union(&other.complement()).complement()
    }

    /// The arcs, with an arc that wraps through angle 0 reported once.
    pub fn intervals(&self) -> Vec<AngleInterval> {
        let mut arcs = self.arcs.clone();
        if arcs.len() >= 2 && arcs[0].0 == 0.0 && arcs[arcs.len() - 1].1 >= TAU {
            let first = arcs.remove(0);
            let last = arcs.last_mut().unwrap();
            last.1 = TAU + first.1;
        }
        arcs.iter()
            .map(|&(lo, hi)| AngleInterval {
                start: lo,
                len: hi - lo,
            })
            .collect()
    }

    /// The widest arc of the set, if any.
    pub fn widest(&self) -> Option<AngleInterval> {
        self.intervals()
            .into_iter()
            .max_by(|a, b| a.len.total_cmp(&b.len))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrapping_arcs_union_and_complement() {
        let a = AngleSet::arc(1.5 * PI, PI); // wraps through 0
        assert!(a.contains(0.0) && a.contains(-0.1) && !a.contains(PI));
        assert!((a.measure() - PI).abs() < 1e-12);
        assert_eq!(a.intervals().len(), 1);
        let c = a.complement();
        assert!((c.measure() - PI).abs() < 1e-12 && c.contains(PI));
        assert!(a.intersect(&c).is_empty());
        assert!((a.union(&c).measure() - TAU).abs() < 1e-12);
        let b = AngleSet::between(0.25 * PI, 0.75 * PI);
        assert!((a.intersect(&b).measure() - 0.25 * PI).abs() < 1e-12);
        assert!((b.widest().unwrap().mid() - 0.5 * PI).abs() < 1e-12);
    }
}
