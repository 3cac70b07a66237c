//! The pushing twin's tracing leg: the lean-holding surface follower ([`crate::planner::follower`])
//! in segments under one [`TraceWatch`], the tip leading the end joint with the probe at
//! `lean_rad` from the surface's tangent and pressed onto the surface, until the watch stops it.

use super::super::follower::{SEGMENT_EPS, chord_normal, felt_normal, segment, tangent_towards};
use super::Run;
use super::cases::TraceWatch;
use crate::geometry::Vec2;
use crate::probe::Probe as _;
use crate::probe::{MotionEnd, Sensors};

impl Run<'_> {
    /// Push along the surface from the current posture, heading the way `v` points along it, for
    /// at most `max_d` of joint travel. Each segment reads the surface's normal where the tip
    /// touches (the round tip's contact; the chord of the traced line for a probe of no
    /// thickness; before anything is felt, the contour already traced there, else the probe's own
    /// axis) and holds the probe at `lean_rad` from the tangent, tip ahead. The leg ends when the
    /// watch stops it, its travel is spent, or a segment jams before the tip got `eps` on.
    pub(super) fn push_along(&mut self, watch: &mut TraceWatch, v: Vec2, max_d: f64) {
        let eps = self.scale.eps;
        let seg = SEGMENT_EPS * eps;
        let l = self.probe_m();
        let lean = self.cfg.lean_rad;
        let radius = self.probe.arm().probe_radius_m;
        let mut along = v;
        let mut felt = felt_normal(self.probe.sensors(), radius, along)
            .or_else(|| self.known_normal(watch.last_contact(), eps));
        let mut gone = 0.0;
        while gone < max_d {
            let t = self.probe.sensors().probe_dir;
            // Nothing felt yet: the probe's own axis stands in for the normal.
            let m = felt
                .or_else(|| chord_normal(watch.line(), t, 0.5 * seg))
                .unwrap_or(t);
            along = tangent_towards(m, along);
            let cmd = segment(t, m, along, 1.0, lean, l, seg);
            let from = watch.last_contact();
            let mut normal = None;
            let flown = cmd.fly(&mut self.probe, max_d - gone, &mut |s: &Sensors| {
                normal = felt_normal(s, radius, along).or(normal);
                watch.sample(s)
            });
            gone += flown.spent_m;
            felt = normal;
            let gained = (watch.last_contact() - from).norm() >= eps;
            match flown.end {
                MotionEnd::Limit => {}
                MotionEnd::Blocked if gained => {}
                _ => break,
            }
        }
    }

    /// The surface's normal at `p` from the contour traced so far (on the probe's axis, pointing
    /// the way the probe points): the direction of the traced stretch that passes within `eps`
    /// of `p` over at least `eps` each way; none where no such stretch is known.
    fn known_normal(&self, p: Vec2, eps: f64) -> Option<Vec2> {
        let t = self.probe.sensors().probe_dir;
        self.w1_axis
            .iter()
            .filter_map(|line| {
                let (k, d) = line
                    .iter()
                    .enumerate()
                    .map(|(k, q)| (k, (q - p).norm()))
                    .min_by(|a, b| a.1.total_cmp(&b.1))?;
                let back = line[..k].iter().rev().find(|q| (*q - p).norm() >= eps)?;
                let ahead = line[k..].iter().find(|q| (*q - p).norm() >= eps)?;
                (d <= eps).then(|| (d, *ahead - *back))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, c)| {
                let n = Vec2::new(-c.y, c.x).normalize();
                if n.dot(&t) >= 0.0 { n } else { -n }
            })
    }
}
