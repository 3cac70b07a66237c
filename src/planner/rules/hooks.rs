//! What the loop hands a rule, and what a rule hands back: the hook points' narrow contexts.
//!
//! - Inside a pass (`reinsert`, `felt-graze`): the probe alone, its sensors and primitives.
//! - Before a `W3` verdict (`flush-close`, `end-traces`, `straight-on`): the area, the pass's
//!   touch, and [`Motions`], the two motions of the loop a rule may fly (a trace again from an
//!   end; a way in at a sensed point) with the budget they count against; a [`Rescue`] back.
//! - Inside tracing (`tilted-retry`, `wall-hug`): how a trace ended ([`TraceEnd`]); a [`Retry`]
//!   back, which the loop flies.
//!
//! No hook gets the run's state (the sensed sets, the queue of areas, the counters).

use super::super::area::{Area, Destination, Posture, v_side};
use super::super::exploration::Case;
use super::super::reason::Reason;
use super::super::tracing::{TraceChoice, hugging, pulling_directions};
use super::passes::PassLine;
use crate::geometry::{Vec2, turned};

/// Which line a re-approach comes in on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Line {
    /// The line of the posture that found the point: it leads back out of the pit.
    Own,
    /// Another line through the point: it may meet the surface anywhere below the lid.
    Turned,
}

/// What a re-approach accepts as being back on the point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Touch {
    /// A tip contact that holds.
    MustHold,
    /// Also a touch that did not hold (a face met at a grazing angle).
    MayGraze,
}

/// What a fallback made of an area no pass entered.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rescue {
    /// The area is closed like a `W2` area at this touch (which joins `W1`).
    Closed(Posture),
    /// The area was dealt with (traced into).
    Done,
    /// Nothing: the next fallback, or the `W3` verdict.
    Nothing,
}

/// How a rule's trace goes on from where its re-approach put the tip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Direction {
    /// Pull (Theorem 4) at the planner's lean from the probe direction `t`, towards `dest`.
    Pull {
        /// The probe direction the pulling directions are taken from.
        t: Vec2,
        /// Where the trace heads.
        dest: Destination,
    },
    /// [`crate::planner::tracing::hugging`]: `choice`'s torque and destination, the joint
    /// `hug_rad` off the re-approached probe's line.
    Hug {
        /// The pulling choice hugged.
        choice: TraceChoice,
        /// Radians off the probe's line.
        hug_rad: f64,
    },
}

impl Direction {
    /// The tracing choice, at the planner's `lean_rad`, from `p`, the posture the re-approach
    /// put the tip back in.
    pub fn choice(self, lean_rad: f64, p: Posture) -> TraceChoice {
        match self {
            Direction::Pull { t, dest } => {
                let (to_b, to_a) = pulling_directions(t, lean_rad);
                if dest == Destination::A { to_a } else { to_b }
            }
            Direction::Hug { choice, hug_rad } => {
                hugging(choice, (p.contact - p.joint).normalize(), hug_rad)
            }
        }
    }
}

/// A trace tried again: come back to `from` with the probe along `t` (on `line`, accepting
/// `touch`), then trace in `direction`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Retry {
    /// The point to come back to.
    pub from: Posture,
    /// The probe's direction on the way in.
    pub t: Vec2,
    /// Which line that is.
    pub line: Line,
    /// What counts as back on the point.
    pub touch: Touch,
    /// How the trace goes on.
    pub direction: Direction,
}

/// How the first trace of a tracing motion ended, as the retries within a trace see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceEnd {
    /// The paper's case.
    pub case: Case,
    /// Whether it was the motion's first trace (not a continuation or a retry).
    pub first: bool,
    /// Whether the tip lifted off (or the side met the surface) before it moved.
    pub lifted_at_once: bool,
    /// Whether its jump landed at a lid end.
    pub jump_at_lid_end: bool,
    /// Whether the tracing law is pulling (not the pushing twin).
    pub pulling: bool,
    /// The posture it started from.
    pub start: Posture,
    /// The direction it was driven in.
    pub choice: TraceChoice,
    /// Where it headed.
    pub dest: Destination,
}

/// The loop's motions a fallback before a `W3` verdict may fly, and what they count against.
pub trait Motions {
    /// The budget that has run out, if one has.
    fn budget(&self) -> Option<Reason>;
    /// Fly `retry`'s re-approach and, if it put the tip back, trace on from there inside `area`
    /// (a trace from an end): whether that trace gained anything, `None` when the re-approach
    /// failed.
    fn trace_from_end(&mut self, area: &Area, retry: Retry) -> Option<bool>;
    /// Fly the pass `line` again and, if its tip holds on the surface within the re-approach
    /// tolerance of `p` (the point it met before), go on from there as a new point of `area`
    /// (the escape, or the local concave point search and tracing): whether it did.
    fn enter_by(&mut self, area: &Area, line: &PassLine, p: Posture) -> bool;
}

/// The sign of the turn of posture `p`'s line about its contact (`p.contact - joint` turned by a
/// positive angle is counter-clockwise) that moves a probe of length `probe_m`'s joint to the
/// free side of `area`'s chord: `1.0` or `-1.0`.
pub fn free_side_turn(area: &Area, p: Posture, probe_m: f64) -> f64 {
    let t0 = (p.contact - p.joint).normalize();
    let v = |a: f64| v_side(area.a, area.b, p.contact - turned(t0, a) * probe_m);
    if v(0.01) >= v(-0.01) { 1.0 } else { -1.0 }
}
