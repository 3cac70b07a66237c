//! The fallbacks tried, in the configured order, when no pass line entered an area, before the
//! area is called non-reachable (`W3`). Each says why it exists; each is switched by name in
//! `PlannerConfig::fallbacks` and counted in `found_by`.

use super::super::area::{Area, Destination, Posture};
use super::super::config::Fallback;
use super::super::reason::Reason;
use super::super::tracing::pulling_directions;
use super::Run;
use super::accept::Scale;
use super::cases::Leg;
use super::entry::EntryResult;
use super::motion::{Line, Touch, free_side_turn};
use crate::geometry::{Segment, turned};

/// What a fallback made of an unentered area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Rescue {
    /// A point to enter the area from, as a pass would have given.
    Entered(Posture),
    /// The area was dealt with (split or traced into).
    Done,
    /// Nothing: the next fallback, or the `W3` verdict.
    Nothing,
    /// The motions that should have decided the area failed (or a budget ran out): it stays
    /// unknown for this reason.
    Undecided(Reason),
}

impl Run<'_> {
    /// Run the fallback `f` on an area the passes did not enter.
    pub(super) fn rescue(
        &mut self,
        f: Fallback,
        area: &Area,
        lid: Segment,
        entry: &EntryResult,
        stack: &mut Vec<Area>,
    ) -> Rescue {
        match f {
            // Reinsert and the tilted retry act inside the motions they rescue.
            Fallback::Reinsert
            | Fallback::FeltGraze
            | Fallback::TiltedRetry
            | Fallback::WallHug => Rescue::Nothing,
            Fallback::FlushClose => {
                // Too narrow for a new point to stand clear of both ends, and a pass met the
                // surface on the chord: what lies between the ends is the chord, within eps.
                let Some(p) = flush_point(area, entry.flush, &self.scale) else {
                    return Rescue::Nothing;
                };
                self.know_point(p);
                self.out.w2.push([area.a, area.b]);
                self.out.counters.flush_closures += 1;
                Rescue::Done
            }
            Fallback::EndTraces => {
                if self.trace_from_ends(area, lid, stack) {
                    Rescue::Done
                } else {
                    Rescue::Nothing
                }
            }
            Fallback::TipRotation => self.tip_rotation(area, lid),
        }
    }

    /// Trace from each end that a posture found towards the other, starting from that posture
    /// again. A stretch that no pass line reaches can still be followed from where the contour
    /// is known (a wall met only at grazing angles, which an insertion cannot hold but the
    /// pulling torque can). Whether it gained anything.
    fn trace_from_ends(&mut self, area: &Area, lid: Segment, stack: &mut Vec<Area>) -> bool {
        for (posture, dest) in [
            (area.posture_a, Destination::B),
            (area.posture_b, Destination::A),
        ] {
            let Some(p) = posture else { continue };
            let t0 = (p.contact - p.joint).normalize();
            let l = self.probe_m();
            // The posture's own line first, then that line turned about the contact so the
            // joint moves to the free side (a line that grazed a corner on its way in clears it).
            let side = free_side_turn(area, p, l);
            for turn in self.cfg.trace.end_trace_turns_rad.clone() {
                if self.over_budget() {
                    return false;
                }
                let t = turned(t0, side * turn);
                let line = if turn == 0.0 { Line::Own } else { Line::Turned };
                let Some(start) = self.reapproach(lid, p, t, line, Touch::MayGraze) else {
                    continue;
                };
                let (to_b, to_a) = pulling_directions(t, self.cfg.lean_rad);
                let choice = if dest == Destination::B { to_b } else { to_a };
                self.out.counters.end_traces += 1;
                if self.trace_leg(area, lid, start, choice, stack, Leg::FromEnd) {
                    return true;
                }
                break;
            }
        }
        false
    }
}

/// The touch that closes `area` by `flush-close`: the pass's touch on the chord's middle half,
/// if the chord is shorter than two `eps` or the touch shuts the area ([`Scale::shuts`]).
fn flush_point(area: &Area, flush: Option<Posture>, scale: &Scale) -> Option<Posture> {
    flush.filter(|f| area.width() < 2.0 * scale.eps || scale.shuts(area, f.contact))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;
    use crate::planner::config::PlannerConfig;

    #[test]
    fn only_a_short_area_with_a_touch_on_its_chord_closes_flush() {
        // eps 2 mm, a 1 mm probe radius.
        let scale = Scale::new(&PlannerConfig::default(), 0.002, 0.001);
        let touch = Some(Posture::new(v2(0.001, 0.2), v2(0.001, -0.02)));
        let short = Area::lid(v2(0.0, -0.02), v2(0.0021, -0.02));
        assert_eq!(flush_point(&short, touch, &scale), touch);
        assert_eq!(flush_point(&short, None, &scale), None);
        // Two eps and wider: room for a new point clear of both ends, so no closing on a touch
        // (the stretch beyond the touch, 3 mm, is wider than the tip).
        let wide = Area::lid(v2(0.0, -0.02), v2(0.004, -0.02));
        assert_eq!(flush_point(&wide, touch, &scale), None);
    }

    #[test]
    fn a_touch_that_leaves_no_gap_the_tip_fits_shuts_the_area_at_any_eps() {
        // eps 1 mm, so a 3 mm chord is wider than two eps; the tip is 2 mm across.
        let scale = Scale::new(&PlannerConfig::default(), 0.001, 0.001);
        let area = Area::lid(v2(0.0, -0.02), v2(0.003, -0.02));
        let at = |x: f64| Posture::new(v2(x, 0.2), v2(x, -0.02));
        // In the middle: 1.5 mm either side, too narrow for the tip.
        assert!(scale.shuts(&area, at(0.0015).contact));
        assert_eq!(
            flush_point(&area, Some(at(0.0015)), &scale),
            Some(at(0.0015))
        );
        // Off the middle: 2.2 mm on one side, room for the tip.
        assert!(!scale.shuts(&area, at(0.0008).contact));
        assert_eq!(flush_point(&area, Some(at(0.0008)), &scale), None);
        // Not on the chord: no evidence of anything.
        let off = Posture::new(v2(0.0015, 0.2), v2(0.0015, -0.025));
        assert!(!scale.shuts(&area, off.contact));
    }
}
