//! When the planner learned what it knew: time stamps for `W1` points, registered areas and the
//! `W2` / `W3` verdicts of a finished exploration, from the contact points the sensors reported.
//!
//! The planner does not say when it decides anything (it does not know it is recorded), so
//! times are assigned from what the probe reported and the order of the planner's lists:
//! - a `W1` point appears when the sensors first reported a contact within the match tolerance
//!   of it (a `W1` point is a sensed contact point, so one is always near);
//! - a registered area appears when the later of its two ends was first sensed (the lids of the
//!   world, never sensed, at time 0), and never before the area registered before it;
//! - a `W2` or `W3` chord appears at the time of the registered area with the same ends (0 for a
//!   lid), and never before the verdict listed before it. A verdict can come later than this
//!   (after the passes that failed to reach the area), never earlier.

use super::Tape;
use crate::geometry::Vec2;
use crate::planner::Exploration;
use std::collections::HashMap;

/// A segment and the time it appears, seconds.
pub type Timed = ([Vec2; 2], f64);

/// The exploration's results with the time each appeared.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Timeline {
    /// `W1` polylines: each point with its time.
    pub w1: Vec<Vec<(Vec2, f64)>>,
    /// `W2` chords.
    pub w2: Vec<Timed>,
    /// `W3` chords.
    pub w3: Vec<Timed>,
    /// Registered areas (chords), in order.
    pub areas: Vec<Timed>,
    /// Points with no sensed contact within the tolerance (stamped like the point before).
    pub unmatched: usize,
}

/// First-sensed times of contact points on a grid of cells `tol` wide.
struct FirstSeen {
    tol: f64,
    cells: HashMap<(i64, i64), Vec<(f64, Vec2)>>,
}

impl FirstSeen {
    fn new(sensed: &[(f64, Vec2)], tol: f64) -> FirstSeen {
        let mut cells: HashMap<(i64, i64), Vec<(f64, Vec2)>> = HashMap::new();
        for &(t, p) in sensed {
            cells.entry(Self::cell(p, tol)).or_default().push((t, p));
        }
        FirstSeen { tol, cells }
    }

    fn cell(p: Vec2, tol: f64) -> (i64, i64) {
        ((p.x / tol).floor() as i64, (p.y / tol).floor() as i64)
    }

    /// The earliest time a contact was sensed within `tol` of `p`.
    fn time(&self, p: Vec2) -> Option<f64> {
        let (cx, cy) = Self::cell(p, self.tol);
        let mut best: Option<f64> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &(t, q) in self.cells.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    if (q - p).norm() <= self.tol && best.is_none_or(|b| t < b) {
                        best = Some(t);
                    }
                }
            }
        }
        best
    }
}

fn same_chord(a: [Vec2; 2], b: [Vec2; 2]) -> bool {
    let d = |p: Vec2, q: Vec2| (p - q).norm() < 1e-9;
    (d(a[0], b[0]) && d(a[1], b[1])) || (d(a[0], b[1]) && d(a[1], b[0]))
}

/// Stamp `exp`'s results with times from `tape`; `tol_m` is the match tolerance, metres.
pub fn timeline(tape: &Tape, exp: &Exploration, lids: &[(Vec2, Vec2)], tol_m: f64) -> Timeline {
    let seen = FirstSeen::new(&tape.sensed, tol_m);
    let mut unmatched = 0;
    let w1 = exp
        .w1
        .iter()
        .map(|line| {
            let mut prev = 0.0;
            line.iter()
                .map(|&p| {
                    let t = seen.time(p).unwrap_or_else(|| {
                        unmatched += 1;
                        prev
                    });
                    prev = t;
                    (p, t)
                })
                .collect()
        })
        .collect();
    let is_lid = |c: [Vec2; 2]| lids.iter().any(|&(a, b)| same_chord(c, [a, b]));
    let mut last = 0.0f64;
    let areas: Vec<Timed> = exp
        .registered
        .iter()
        .map(|a| {
            let chord = [a.a, a.b];
            let t = if is_lid(chord) {
                0.0
            } else {
                let ta = seen.time(a.a);
                let tb = seen.time(a.b);
                if ta.is_none() || tb.is_none() {
                    unmatched += 1;
                }
                ta.unwrap_or(last).max(tb.unwrap_or(last))
            };
            last = last.max(t);
            (chord, last)
        })
        .collect();
    let verdicts = |chords: &[[Vec2; 2]]| -> Vec<Timed> {
        let mut last = 0.0f64;
        chords
            .iter()
            .map(|&c| {
                let t = areas
                    .iter()
                    .find(|(a, _)| same_chord(*a, c))
                    .map(|&(_, t)| t)
                    .unwrap_or(0.0);
                last = last.max(t);
                (c, last)
            })
            .collect()
    };
    Timeline {
        w1,
        w2: verdicts(&exp.w2),
        w3: verdicts(&exp.w3),
        areas,
        unmatched,
    }
}
