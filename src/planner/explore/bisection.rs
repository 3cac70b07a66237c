//! The local concave point search after the initial pass (Theorems 2 and 3): swing, divide,
//! insert, until the tip converges or the probe has lost rotation both ways.

use super::super::area::{Area, Posture};
use super::super::regions::swing_limits;
use super::super::tracing::{FinalState, final_state};
use super::Run;
use crate::probe::Probe as _;
use crate::probe::{Insertion, MotionEnd, Turn};

impl Run<'_> {
    /// Swing–divide–insert from `start` until the tip converges; returns the final posture and
    /// the final state `(Y1, Y2)`.
    pub(super) fn bisection(&mut self, area: &Area, start: Posture) -> (Posture, FinalState) {
        let mut current = start;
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
            let ins = self.probe.insert(Insertion::slow(reach));
            let s = self.probe.sensors();
            let Some(tip) = Posture::tip(s).filter(|_| ins.end == MotionEnd::Contact) else {
                break;
            };
            let moved = (tip.contact - current.contact).norm();
            current = tip;
            if moved < self.cfg.converge_eps_frac * self.scale.eps {
                break;
            }
        }
        let free = self.probe.rotation_freedom();
        (current, final_state(self.probe.sensors(), free))
    }
}
