//! `graze`: lines that graze two known corners, from just inside a lid end past an area end on the
//! area's side: the deepest straight lines into a pocket behind that end.

use super::passes::LineContext;
use super::{Info, Invalid, positive, positives};
use crate::geometry::Vec2;
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "for each end `E` of `AB` and each lid end (`rules.graze.lid_inset_eps`, 0.25 `eps`, \
           inside it), the line from that lid point passing `E` at 0.5 and 1 `eps` on the other \
           end's side (`rules.graze.offsets_eps`).",
    why: "behind a convex corner at `E`, the line from the far lid end grazing `E` is the deepest \
          any straight line from the lid reaches into the pocket; `pivot`'s lines meet the corner \
          itself.",
    location: "`planner/rules/graze.rs`.",
};

/// `[planner.rules.graze]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// How far the lines pass an area's end, on the area's side, in `eps` (each > 0).
    pub offsets_eps: Vec<f64>,
    /// The lines start this many `eps` inside a lid end (> 0).
    pub lid_inset_eps: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            offsets_eps: vec![0.5, 1.0],
            lid_inset_eps: 0.25,
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        positives("offsets_eps", &self.offsets_eps, "an offset")?;
        positive("lid_inset_eps", self.lid_inset_eps)
    }
}

/// For each end `E` of the area and each lid end (moved `lid_inset_eps` inside), the line from
/// that lid point passing `E` at `offsets_eps` on the side of the area's other end, when it dives
/// at least `min_dive`. Returned as `(point on the lid's line, aim)`.
pub(super) fn lines(ctx: &LineContext, c: &Params) -> Vec<(Vec2, Vec2)> {
    let (area, lid, eps) = (ctx.area, ctx.lid, ctx.eps);
    let up = -ctx.down();
    let height = |p: Vec2| (p - lid.a).dot(&up);
    let mut out = Vec::new();
    for (end, other) in [(area.a, area.b), (area.b, area.a)] {
        for (l_end, l_other) in [(lid.a, lid.b), (lid.b, lid.a)] {
            let from = l_end + (l_other - l_end).normalize() * (c.lid_inset_eps * eps);
            if height(end) >= 0.0 || (end - from).norm() < 1e-9 {
                continue;
            }
            let d = (end - from).normalize();
            // The normal to the line on the side of the other end.
            let mut n = Vec2::new(-d.y, d.x);
            if n.dot(&(other - end)) < 0.0 {
                n = -n;
            }
            for &m in &c.offsets_eps {
                let aim = end + n * (m * eps);
                let dir = (aim - from).normalize();
                if -dir.dot(&up) >= ctx.min_dive {
                    out.push((from, aim));
                }
            }
        }
    }
    out
}
