//! The evidence rule: a `W3` verdict rests on motions that happened. The loop counts the pass
//! lines and re-approaches it flies and how each failed as a motion (a free move that did not
//! reach its posture, an insertion that timed out or was blocked touching nothing); an area
//! whose decisive motions mostly failed, or in which no motion was flown at all, is left unknown
//! with the reason, never called `W3`.

use super::super::reason::Reason;
use crate::probe::MotionEnd;

/// Motions flown to decide areas, and how many failed, by kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(super) struct Evidence {
    /// Pass lines and re-approaches flown (a line too shallow to fly is not counted).
    pub tries: u64,
    /// Failed: the way was blocked or the posture unreachable, a primitive timed out, a motion
    /// stopped making progress touching nothing.
    pub failed: [u64; 3],
}

const KINDS: [Reason; 3] = [
    Reason::ApproachUnreachable,
    Reason::PrimitiveTimeout,
    Reason::MotionBlocked,
];

impl Evidence {
    /// One motion flown; `failure` is how it ended when it did not happen as commanded.
    pub fn record(&mut self, failure: Option<MotionEnd>) {
        self.tries += 1;
        if let Some(end) = failure {
            let k = match end {
                MotionEnd::Timeout => 1,
                MotionEnd::Blocked => 2,
                _ => 0,
            };
            self.failed[k] += 1;
        }
    }

    /// Failed motions.
    pub fn failures(&self) -> u64 {
        self.failed.iter().sum()
    }

    /// What was recorded after `before`.
    pub fn since(&self, before: &Evidence) -> Evidence {
        Evidence {
            tries: self.tries - before.tries,
            failed: std::array::from_fn(|k| self.failed[k] - before.failed[k]),
        }
    }

    /// `Some(reason)` when the motions do not support a verdict: none was flown
    /// (`area-unflown`), or more than half of them failed (the commonest failure, the first
    /// kind among equals).
    pub fn lacking(&self) -> Option<Reason> {
        if self.tries == 0 {
            return Some(Reason::AreaUnflown);
        }
        if self.failures() * 2 <= self.tries {
            return None;
        }
        self.commonest_failure()
    }

    /// The commonest kind of failure recorded (the first kind among equals), if any failed.
    pub fn commonest_failure(&self) -> Option<Reason> {
        if self.failures() == 0 {
            return None;
        }
        let k = (0..3).rev().max_by_key(|&k| self.failed[k])?;
        Some(KINDS[k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tally(ok: u64, fails: &[MotionEnd]) -> Evidence {
        let mut e = Evidence::default();
        for _ in 0..ok {
            e.record(None);
        }
        for &f in fails {
            e.record(Some(f));
        }
        e
    }

    #[test]
    fn a_verdict_needs_most_motions_to_have_happened() {
        assert_eq!(
            tally(0, &[]).lacking(),
            Some(Reason::AreaUnflown),
            "no motion flown: nothing supports a verdict"
        );
        assert_eq!(tally(0, &[]).commonest_failure(), None);
        assert_eq!(
            tally(3, &[MotionEnd::Blocked]).commonest_failure(),
            Some(Reason::MotionBlocked)
        );
        assert_eq!(tally(5, &[]).lacking(), None);
        assert_eq!(
            tally(2, &[MotionEnd::Timeout; 2]).lacking(),
            None,
            "half is enough"
        );
        assert_eq!(
            tally(1, &[MotionEnd::Timeout; 2]).lacking(),
            Some(Reason::PrimitiveTimeout)
        );
        assert_eq!(
            tally(0, &[MotionEnd::Contact]).lacking(),
            Some(Reason::ApproachUnreachable)
        );
        let mixed = [
            MotionEnd::Blocked,
            MotionEnd::Blocked,
            MotionEnd::Timeout,
            MotionEnd::Contact,
        ];
        assert_eq!(tally(1, &mixed).lacking(), Some(Reason::MotionBlocked));
        // Equal counts: the first kind.
        let tie = [MotionEnd::Timeout, MotionEnd::Contact];
        assert_eq!(tally(0, &tie).lacking(), Some(Reason::ApproachUnreachable));
    }

    #[test]
    fn since_counts_only_what_came_after() {
        let before = tally(3, &[MotionEnd::Timeout]);
        let mut now = before;
        now.record(Some(MotionEnd::Contact));
        now.record(None);
        let d = now.since(&before);
        assert_eq!((d.tries, d.failed), (2, [1, 0, 0]));
    }
}
