//! `pivot`: lines turned about chord points next to each end, reaching past where a probe stopped
//! by a corner (tip on one end, side on the corner at the other) could.

use super::passes::LineContext;
use super::{Info, Invalid, positive, positives};
use crate::geometry::{Vec2, cross, turned};
use serde::{Deserialize, Serialize};

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "lines turned about chord points 1, 2, 4 `eps` from each end (`rules.pivot.pivots_eps`, \
           at most `max_chord_frac` of the chord) by a ladder of turns (`steps` × `step_eps`, at \
           most `max_rad`) and by the steepest turn the lid allows (the line `lid_inset_eps` \
           inside a lid end).",
    why: "behind a corner that stopped a probe (tip on one end, side on the corner at the other) \
          these reach past where that probe could; a sensed end lies a few `eps` from its corner.",
    location: "`planner/rules/pivot.rs`.",
};

/// `[planner.rules.pivot]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Params {
    /// Distances of the pivot points from each end along `AB`, in `eps` (each > 0).
    pub pivots_eps: Vec<f64>,
    /// Largest pivot distance, as a fraction of the chord (> 0).
    pub max_chord_frac: f64,
    /// One turning step moves the line's far end this many `eps` (> 0).
    pub step_eps: f64,
    /// The turns tried, in steps (each > 0).
    pub steps: Vec<f64>,
    /// Largest turn, radians (> 0).
    pub max_rad: f64,
    /// The steepest lines pass this many `eps` inside the lid's ends (> 0).
    pub lid_inset_eps: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            pivots_eps: vec![1.0, 2.0, 4.0],
            max_chord_frac: 0.25,
            step_eps: 0.75,
            steps: vec![1.0, 2.0, 3.0, 5.0, 8.0, 13.0],
            max_rad: 0.5,
            lid_inset_eps: 0.25,
        }
    }
}

impl Params {
    pub(super) fn validate(&self) -> Result<(), Invalid> {
        positives("pivots_eps", &self.pivots_eps, "a distance")?;
        positives("steps", &self.steps, "a step")?;
        positive("max_chord_frac", self.max_chord_frac)?;
        positive("step_eps", self.step_eps)?;
        positive("max_rad", self.max_rad)?;
        positive("lid_inset_eps", self.lid_inset_eps)
    }
}

/// The pivot ladder: for each end `E`, lines through the chord points `pivots_eps` from `E` (at
/// most `max_chord_frac` of the chord), starting along the chord towards the other end and turned
/// so that end moves beyond the chord, by `steps` steps that each move it `step_eps`, and by the
/// steepest turn the lid allows (the line just inside either lid end). Lines that would cross the
/// lid's line outside the lid (a shoulder) or dive less than `min_dive` are left out. Returned as
/// `(point on the lid's line, aim)`.
pub(super) fn lines(ctx: &LineContext, c: &Params) -> Vec<(Vec2, Vec2)> {
    let (area, lid, eps) = (ctx.area, ctx.lid, ctx.eps);
    let width = area.width();
    if width < 1e-9 {
        return Vec::new();
    }
    let up = -ctx.down();
    let height = |p: Vec2| (p - lid.a).dot(&up);
    // The solid side of the chord.
    let chord = (area.b - area.a) / width;
    let mid = (area.a + area.b) * 0.5;
    let normal = Vec2::new(-chord.y, chord.x);
    let beyond = if area.in_v(mid + normal * 1e-6) {
        -normal
    } else {
        normal
    };
    let mut out = Vec::new();
    let pivots = [(area.b, area.a), (area.a, area.b)]
        .into_iter()
        .flat_map(|(end, other)| c.pivots_eps.iter().map(move |&m| (end, other, m)));
    for (end, other, m) in pivots {
        let pivot = end + (other - end) / width * (m * eps).min(c.max_chord_frac * width);
        let reach = (other - pivot).norm();
        let step = c.step_eps * eps / reach;
        let d0 = (other - pivot) / reach;
        // The sense of turning that moves the far end beyond the chord.
        let sense = cross(d0, beyond).signum();
        let mut dirs: Vec<Vec2> = c
            .steps
            .iter()
            .map(|&k| step * k)
            .filter(|&a| a <= c.max_rad)
            .map(|a| turned(d0, sense * a))
            .collect();
        // The steepest turn the lid allows: the line just inside each end of the lid.
        for (l_end, l_other) in [(lid.a, lid.b), (lid.b, lid.a)] {
            let inside = l_end + (l_other - l_end).normalize() * (c.lid_inset_eps * eps);
            let d = (pivot - inside).normalize();
            let turn = cross(d0, d).atan2(d0.dot(&d));
            if turn * sense > 0.0 && turn.abs() <= c.max_rad {
                dirs.push(d);
            }
        }
        for d in dirs {
            let dive = -d.dot(&up);
            if dive < ctx.min_dive {
                continue;
            }
            let on_lid = pivot + d * (height(pivot) / dive);
            // A line that meets the lid's line outside the lid would cross a shoulder.
            let along = (on_lid - lid.a).dot(&(lid.b - lid.a)) / (lid.b - lid.a).norm_squared();
            if (-1e-9..=1.0 + 1e-9).contains(&along) {
                out.push((on_lid, pivot));
            }
        }
    }
    out
}
