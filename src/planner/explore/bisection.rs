//! The local concave point search after the initial pass (Theorems 2 and 3): swing, divide,
//! insert, until the tip converges, the probe has lost rotation both ways, or an insertion
//! rounds one of the area's ends.

use super::super::area::{Area, Posture};
use super::super::regions::swing_limits;
use super::super::rules::hooks::{Line, Touch};
use super::super::tracing::{FinalState, final_state};
use super::Run;
use crate::geometry::Segment;
use crate::probe::Probe as _;
use crate::probe::{Insertion, MotionEnd, Turn};

/// How a local concave point search ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Search {
    /// At the local concave point, with the final state `(Y1, Y2)` there: trace from it.
    Found(Posture, FinalState),
    /// An insertion rounded one of the area's ends and no point of the search could be regained:
    /// the latest point of the area it found (clear of both ends), to split the area at.
    LeftArea(Posture),
}

impl Run<'_> {
    /// Swing–divide–insert from `start` until the tip converges.
    ///
    /// The swings are bounded by the rays from the joint through the area's ends, so the search
    /// closes in on an end when the contour is straight towards it. An insertion along a ray that
    /// passes within a diameter of an end and meets surface past it
    /// ([`Scale::insertion_rounded_an_end`], the rule the passes keep) slid round the corner
    /// there: what it met is the neighbouring stretch, not this area's. The search then ends on
    /// the last point it had, with the tip put back there along that posture's own line (or on
    /// the one before, when that line slides round the corner again). When neither line holds
    /// the tip there (a probe lying along a wall touches it on the way in), the search ends with
    /// [`Search::LeftArea`]: tracing from where the tip is would start outside the area.
    ///
    /// [`Scale::insertion_rounded_an_end`]: super::accept::Scale::insertion_rounded_an_end
    pub(super) fn bisection(&mut self, area: &Area, lid: Segment, start: Posture) -> Search {
        let mut current = start;
        let mut visited = vec![start];
        let reach = self.cfg.motion.insert_reach_probes * self.probe_m();
        for _ in 0..self.cfg.max_bisections {
            if self.over_budget() {
                break;
            }
            let free = self.probe.rotation_freedom();
            if !free.ccw_free && !free.cw_free {
                break;
            }
            let s = self.probe.sensors().clone();
            let (lim_ccw, lim_cw) = swing_limits(area, s.joint_pos, s.probe_angle());
            let turn = match (free.ccw_free, free.cw_free) {
                (true, false) => Turn::Ccw,
                (false, true) => Turn::Cw,
                _ if lim_ccw >= lim_cw => Turn::Ccw,
                _ => Turn::Cw,
            };
            let limit = if turn == Turn::Ccw { lim_ccw } else { lim_cw };
            if limit < self.cfg.motion.min_swing_rad {
                break;
            }
            let sw = self.probe.swing(turn, limit);
            self.probe
                .rotate_by(-turn.sign() * self.cfg.motion.divide_frac * sw.travelled);
            let s = self.probe.sensors();
            let from = s.joint_pos + s.probe_dir * self.probe_m();
            let ins = self.probe.insert(Insertion::slow(reach));
            let s = self.probe.sensors();
            let Some(tip) = Posture::tip(s).filter(|_| ins.end == MotionEnd::Contact) else {
                break;
            };
            if self.scale.insertion_rounded_an_end(area, from, tip.contact) {
                self.out.counters.rounded_ends += 1;
                // Back to the latest point whose own line still holds it: the line of a point
                // pressed on the corner itself may slide round it again.
                let back = visited.iter().rev().take(2).find_map(|&p| {
                    let t = (p.contact - p.joint).normalize();
                    self.reapproach(lid, p, t, Line::Own, Touch::MustHold)
                });
                if let Some(p) = back {
                    current = p;
                    break;
                }
                if let Some(&p) = visited
                    .iter()
                    .rev()
                    .find(|p| self.scale.clear_of_ends(area, p.contact))
                {
                    return Search::LeftArea(p);
                }
            }
            let moved = (tip.contact - current.contact).norm();
            current = tip;
            visited.push(tip);
            if moved < self.cfg.converge_eps_frac * self.scale.eps {
                break;
            }
        }
        let free = self.probe.rotation_freedom();
        Search::Found(current, final_state(self.probe.sensors(), free))
    }
}
