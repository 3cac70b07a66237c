//! Phase 2, tracing by pulling (Theorem 4): the legs from the local concave point, each watched
//! sample by sample, classified into the paper's cases and followed by the case's policy. Under
//! the pushing law each leg starts from the same posture towards the same end and is flown by
//! the surface follower with the tip leading (`push.rs`); everything else is the same.

use super::super::area::{Area, Destination, Posture};
use super::super::config::{Fallback, TracingLaw};
use super::super::exploration::Case;
use super::super::rules::hooks::{Line, Retry, Touch, TraceEnd};
use super::super::rules::{tilted_retry, wall_hug};
use super::super::tracing::{FinalState, TraceChoice, pushing_start, tracing_plan};
use super::Run;
use super::cases::{FollowUp, Leg, TraceStop, TraceWatch, classify, follow_up, left_of_way};
use crate::geometry::Segment;
use crate::probe::Probe as _;
use crate::probe::{Sensors, TraceCommand};

impl Run<'_> {
    /// Trace from the local concave point `d` in the directions Theorem 4 allows for `state`;
    /// register what is left on each side.
    pub(super) fn trace_from(
        &mut self,
        area: &Area,
        lid: Segment,
        d: Posture,
        state: FinalState,
        stack: &mut Vec<Area>,
    ) {
        let t = (d.contact - d.joint).normalize();
        let plan = tracing_plan(state, t, self.cfg.lean_rad);
        let mut first_leg = true;
        for choice in &plan {
            let mut start = d;
            if !first_leg {
                // Back to the local concave point through F for the other direction.
                match self.reapproach(lid, d, t, Line::Own, Touch::MustHold) {
                    Some(p) => start = p,
                    None => {
                        let fin = self.end_posture(area, choice.dest);
                        self.push_area(Area::register(choice.dest, d, fin), stack);
                        continue;
                    }
                }
            }
            first_leg = false;
            self.trace_leg(area, lid, start, *choice, stack, Leg::First);
        }
        if plan.len() == 1 {
            // Theorem 4 traces one way only from this state: the other side stays unknown,
            // an area between the local point and that end.
            let other = match plan[0].dest {
                Destination::A => Destination::B,
                Destination::B => Destination::A,
            };
            let fin = self.end_posture(area, other);
            self.push_area(Area::register(other, d, fin), stack);
        }
    }

    /// One tracing motion from posture `d` along `choice`, then the policy of its case.
    /// Whether it gained anything (a trace from an end that stayed on its end did not).
    pub(super) fn trace_leg(
        &mut self,
        area: &Area,
        lid: Segment,
        d: Posture,
        choice: TraceChoice,
        stack: &mut Vec<Area>,
        leg: Leg,
    ) -> bool {
        let fin = match choice.dest {
            Destination::A => area.a,
            Destination::B => area.b,
        };
        // The pushing law comes back to the point leaning the other way and pushes from there.
        let (d, motion) = match self.cfg.tracing_law {
            TracingLaw::Pulling => (d, choice),
            TracingLaw::Pushing => {
                let t = (d.contact - d.joint).normalize();
                (d, pushing_start(t, choice))
            }
        };
        let TraceChoice {
            v,
            torque_sign,
            dest,
        } = motion;
        // P_fin with the surface point of the posture that found it (a stand-in where none did).
        let fin_posture = self.end_posture(area, dest);
        let watched_fin = if fin_posture.contact == fin {
            fin_posture
        } else {
            Posture::new(fin_posture.joint, fin)
        };
        let mut watch = TraceWatch::new(d, v, watched_fin, lid, &self.cfg, self.scale);
        let max_d = self.cfg.trace.max_travel_factor * ((area.a - area.b).norm() + self.probe_m());
        match self.cfg.tracing_law {
            TracingLaw::Pulling => {
                self.probe.trace(
                    TraceCommand {
                        direction: v,
                        torque_sign,
                        max_distance_m: max_d,
                    },
                    &mut |s: &Sensors| watch.sample(s),
                );
            }
            TracingLaw::Pushing => self.push_along(&mut watch, v, max_d),
        }
        let traced = watch.finish();
        // A jump is Case 2-1 when it lands inside what is left of the way, not anywhere in the
        // area.
        let case = classify(
            &traced,
            &left_of_way(dest, &traced, fin_posture),
            &self.scale,
        );
        if leg == Leg::FromEnd
            && case != Case::Reached
            && self.scale.same(traced.last.contact, d.contact)
        {
            // Nothing gained from the end: the caller goes on to its verdict.
            self.out.trace_cases.push(None);
            return false;
        }
        self.out.trace_cases.push(Some(case));
        if traced.line.len() >= 2 {
            self.w1_axis.push(traced.line.clone());
            if !traced.surface.is_empty() {
                self.out.w1.push(traced.surface.clone());
            }
        }
        self.out.cases.add(case);
        let last = traced.last;
        match follow_up(case) {
            FollowUp::Done => {}
            FollowUp::Continue => {
                let TraceStop::Jumped(second) = traced.stop else {
                    unreachable!("Case 2-1 is a jump")
                };
                self.push_area(Area::register(dest, last, second), stack);
                let s = self.probe.sensors();
                let on_tip = Posture::tip_alone(s).is_some();
                let depth = match leg {
                    Leg::First | Leg::Retried(_) | Leg::FromEnd => 0,
                    Leg::Continued(n) => n,
                };
                if on_tip && depth < self.cfg.trace.max_continuations && !self.over_budget() {
                    let next = Leg::Continued(depth + 1);
                    self.trace_leg(area, lid, second, choice, stack, next);
                } else {
                    self.push_area(Area::register(dest, second, fin_posture), stack);
                }
            }
            FollowUp::RegisterRest => {
                let end = TraceEnd {
                    case,
                    first: leg == Leg::First,
                    lifted_at_once: traced.lifted_at_once(),
                    jump_at_lid_end: traced.jump_at_lid_end,
                    pulling: self.cfg.tracing_law == TracingLaw::Pulling,
                    start: d,
                    choice,
                    dest,
                };
                if let Some((rule, retry)) = self.retry_within_trace(&end)
                    && !self.over_budget()
                    && let Some(p) =
                        self.reapproach(lid, retry.from, retry.t, retry.line, retry.touch)
                {
                    let again = retry.direction.choice(self.cfg.lean_rad, p);
                    self.out.found_by.fallback(rule);
                    self.trace_leg(area, lid, p, again, stack, Leg::Retried(rule));
                    return true;
                }
                self.push_area(Area::register(dest, last, fin_posture), stack);
            }
        }
        true
    }

    /// The retries within a trace in use, in the configured order: the first that applies to
    /// `end`, with its rule.
    fn retry_within_trace(&self, end: &TraceEnd) -> Option<(Fallback, Retry)> {
        self.cfg.fallbacks.iter().find_map(|&f| {
            let retry = match f {
                Fallback::TiltedRetry => tilted_retry(end),
                Fallback::WallHug => wall_hug(end, &self.cfg.rules.wall_hug),
                _ => None,
            };
            retry.map(|r| (f, r))
        })
    }
}
