//! Which contacts count: the rules that decide whether a sensed point is a new point of an
//! area's own contour, for pass contacts and for the jumps of a trace.

use super::super::area::Area;
use super::super::config::PlannerConfig;
use super::super::regions::{GRegion, g_region};
use super::super::rules::passes::{Acceptance, PassLine};
use crate::geometry::{Segment, Vec2, cross, point_in_polygon};

/// The lengths the rules are measured in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    /// The world's smoothness scale, metres.
    pub eps: f64,
    /// Two points closer than this are the same point, metres.
    pub same_m: f64,
    /// A pass contact counts as beyond the chord up to this far before it, metres.
    pub chord_tol_m: f64,
    /// A jump lands inside an area when this far beyond its chord, metres.
    pub inside_margin_m: f64,
    /// A line this close to a sensed point may have touched the surface behind it: the
    /// probe's diameter (a sensed point lies a radius off the surface), metres.
    pub graze_m: f64,
}

impl Scale {
    /// The lengths of `cfg` for a world of smoothness scale `eps` and a probe of radius
    /// `probe_radius_m`.
    pub fn new(cfg: &PlannerConfig, eps: f64, probe_radius_m: f64) -> Scale {
        Scale {
            graze_m: 2.0 * probe_radius_m,
            eps,
            same_m: cfg.same_point_eps_frac * eps,
            chord_tol_m: cfg.motion.chord_tol_eps * eps,
            inside_margin_m: cfg.trace.inside_margin_eps * eps,
        }
    }

    /// Whether `p` and `q` are the same point.
    pub fn same(&self, p: Vec2, q: Vec2) -> bool {
        (p - q).norm() < self.same_m
    }

    /// A new point: not the same point as either end (otherwise a split there, or the
    /// escape's, would hand back the same area).
    pub fn clear_of_ends(&self, area: &Area, p: Vec2) -> bool {
        (p - area.a).norm() > self.same_m && (p - area.b).norm() > self.same_m
    }

    /// Whether the insertion along `line` crossed the chord between its ends before its
    /// contact `p`: the chord and the contour bound the pocket the line entered, so the first
    /// thing it meets beyond the chord is the contour. "Before" has `chord_tol_m` of slack
    /// across the chord, whatever the angle the line meets it at: a contact within that of the
    /// chord, between its ends, on a line that starts in front of it, is on it (a line nearly
    /// along the chord reaches the chord's line long after it met a wall that runs a fraction of
    /// a millimetre in front of it). `straight` says, for `A` and `B`, whether the known contour
    /// runs straight through that end towards `p` (see [`Self::rounded_an_end`]).
    pub fn crossed_chord(
        &self,
        area: &Area,
        line: &PassLine,
        p: Vec2,
        straight: [bool; 2],
    ) -> bool {
        let d = area.b - area.a;
        let below = -chord_frame(area, p).across;
        if below <= -self.chord_tol_m || self.same(p, area.a) || self.same(p, area.b) {
            return false;
        }
        let (start, dir) = (line.on_lid, line.direction());
        let den = cross(dir, d);
        den.abs() > 1e-12 && {
            // start + t·dir = a + u·d
            let t = cross(area.a - start, d) / den;
            let u = cross(area.a - start, dir) / den;
            (0.0..1.0).contains(&u)
                && ((p - start).dot(&dir) >= t - self.chord_tol_m
                    || (below < self.chord_tol_m
                        && chord_frame(area, start).across > 0.0
                        && self.between_ends(area, p)))
                && !self.rounded_an_end(area, Segment::new(start + dir * t, p), straight)
        }
    }

    /// Whether the path from the chord's crossing to the contact, `path`, ends past one of the
    /// chord's ends (beyond the perpendicular there) after passing within `graze_m` of that end.
    /// An end is a sensed point a radius off the surface, so such a probe may have touched the
    /// corner there and slid round it: what it met lies past the corner, not between the ends.
    /// Not where `straight` says the known contour runs straight through that end towards
    /// the contact (`known::straight_through`): past a corner there, convex or concave, that
    /// line runs in free space or in the solid, so surface met on it is the same face going on
    /// into the area.
    pub fn rounded_an_end(&self, area: &Area, path: Segment, straight: [bool; 2]) -> bool {
        let ChordFrame { along, len, .. } = chord_frame(area, path.b);
        (along < 0.0 && !straight[0] && path.distance_to(area.a) < self.graze_m)
            || (along > len && !straight[1] && path.distance_to(area.b) < self.graze_m)
    }

    /// Whether an insertion whose tip went from `from` to its contact `p` rounded one of the
    /// chord's ends: it started no more than `same_m` past that end's perpendicular (a tip
    /// pressed on the end itself starts a little past it), passed within `graze_m` of the end,
    /// and met surface more than `same_m` past the perpendicular. What it met is the stretch
    /// beyond the corner there, not the area's.
    pub fn insertion_rounded_an_end(&self, area: &Area, from: Vec2, p: Vec2) -> bool {
        let (start, end) = (chord_frame(area, from), chord_frame(area, p));
        let past_a = start.along >= -self.same_m && end.along < -self.same_m;
        let past_b = start.along <= start.len + self.same_m && end.along > end.len + self.same_m;
        (past_a || past_b) && self.rounded_an_end(area, Segment::new(from, p), [false; 2])
    }

    /// Whether `p` lies between the perpendiculars to the chord at its ends, and is not an end:
    /// a contour bulging over its chord is met before the chord, but still between its ends.
    pub fn between_ends(&self, area: &Area, p: Vec2) -> bool {
        let ChordFrame { along, len, .. } = chord_frame(area, p);
        along > 0.0 && along < len && !self.same(p, area.a) && !self.same(p, area.b)
    }

    /// Whether `p` lies in the area's `G` (Definition 1: between the postures that found its
    /// ends), within `eps` of it, or across the chord from both postures' joints. The contour
    /// between the ends cannot cross those probes, so where it bulges over its chord it stays
    /// inside `G`; a point outside is another stretch of surface that a line aimed between the
    /// ends met first. (The tolerance is `eps`, not
    /// `same_m`: sensed points lie on the probe's axis, a radius off the surface on the side the
    /// probe came from, so points of one straight wall found from two sides differ by up to a
    /// diameter, and a chord along that wall is an edge of `G`.)
    pub fn in_g(&self, area: &Area, p: Vec2) -> bool {
        let near = |poly: &[Vec2]| {
            point_in_polygon(poly, p)
                || (0..poly.len()).any(|i| {
                    Segment::new(poly[i], poly[(i + 1) % poly.len()]).distance_to(p) < self.eps
                })
        };
        // The joints' side of the chord is the side the probes came from, whatever the area's
        // orientation says: a point across the chord from both is beyond it.
        let d = area.b - area.a;
        let side = |q: Vec2| cross(d, q - area.a);
        if let (Some(pa), Some(pb)) = (area.posture_a, area.posture_b) {
            let s = side(p);
            if s * side(pa.joint) < 0.0 && s * side(pb.joint) < 0.0 {
                return true;
            }
        }
        match g_region(area) {
            GRegion::Lid | GRegion::Segment => true,
            GRegion::Polygon(poly) => near(&poly),
            GRegion::TwoTriangles { apex, upper } => near(&[apex, area.a, area.b]) || near(&upper),
        }
    }

    /// Whether `p` lies on the chord (within `chord_tol_m` of it) in its middle half: the
    /// surface there is flush with the chord.
    pub fn on_chord_middle(&self, area: &Area, p: Vec2) -> bool {
        let ChordFrame { along, across, len } = chord_frame(area, p);
        across.abs() < self.chord_tol_m && (0.25 * len..=0.75 * len).contains(&along)
    }

    /// Whether a touch at `p` on the chord's middle half leaves the tip no way into `area`: the
    /// stretches of the chord on either side of it are both narrower than the probe's diameter,
    /// so whatever the contour does behind them, the round tip cannot pass between `p` and an
    /// end, and the surface it can touch there lies within a radius of the chord.
    pub fn shuts(&self, area: &Area, p: Vec2) -> bool {
        self.on_chord_middle(area, p)
            && (p - area.a).norm() < self.graze_m
            && (p - area.b).norm() < self.graze_m
    }

    /// Whether `p` lies on the chord's own line past one of its ends (within `same_m` of the
    /// line, farther than `same_m` beyond the end): the surface the chord lies along, continuing
    /// past that end, not the area's contour between the ends.
    pub fn past_an_end_on_the_line(&self, area: &Area, p: Vec2) -> bool {
        let ChordFrame { along, across, len } = chord_frame(area, p);
        across.abs() < self.same_m && (along < -self.same_m || along > len + self.same_m)
    }

    /// Whether `p` is one of the lid's ends: a known point of the contour that no area below the
    /// lid holds as new (a pass aimed past an end meets the corner there first).
    pub fn at_a_lid_end(&self, lid: Segment, p: Vec2) -> bool {
        self.same(p, lid.a) || self.same(p, lid.b)
    }

    /// Whether a tip contact found by `line` enters the area: a new point, met beyond the chord
    /// (or, for Theorem 1's lines, between its ends and inside `G`), and not on the chord's line
    /// past an end. `straight` as for [`Self::crossed_chord`].
    pub fn accepts(&self, area: &Area, line: &PassLine, p: Vec2, straight: [bool; 2]) -> bool {
        self.clear_of_ends(area, p)
            && !self.past_an_end_on_the_line(area, p)
            && (self.crossed_chord(area, line, p, straight)
                || (line.accept == Acceptance::BetweenEnds
                    && self.between_ends(area, p)
                    && self.in_g(area, p)))
    }

    /// Whether a contact lies on the area's own contour (`Int(AB)`): strictly beyond its chord,
    /// between the rays from the chord's ends, and not one of the ends themselves.
    pub fn inside(&self, area: &Area, p: Vec2) -> bool {
        let d = area.b - area.a;
        let len = d.norm();
        let along = (p - area.a).dot(&d) / len;
        let below = -cross(d, p - area.a) / len;
        below > self.inside_margin_m
            && along > -self.eps
            && along < len + self.eps
            && !self.same(p, area.a)
            && !self.same(p, area.b)
    }
}

/// A point in the frame of an area's chord `A → B`.
struct ChordFrame {
    /// Distance along the chord from `A`, metres.
    along: f64,
    /// Signed distance from the chord's line, positive to the left of `A → B`, metres.
    across: f64,
    /// The chord's length, metres.
    len: f64,
}

fn chord_frame(area: &Area, p: Vec2) -> ChordFrame {
    let d = area.b - area.a;
    let len = d.norm();
    ChordFrame {
        along: (p - area.a).dot(&d) / len,
        across: cross(d, p - area.a) / len,
        len,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;
    use crate::planner::config::PassFamily;

    const SCALE: Scale = Scale {
        eps: 0.002,
        same_m: 0.001,
        chord_tol_m: 0.001,
        inside_margin_m: 0.001,
        graze_m: 0.002,
    };

    /// A level chord from (-0.05, -0.02) to (0.05, -0.02), the solid below it.
    fn area() -> Area {
        Area::lid(v2(-0.05, -0.02), v2(0.05, -0.02))
    }

    fn down_at(x: f64, accept: Acceptance) -> PassLine {
        PassLine {
            family: PassFamily::AboveChord,
            on_lid: v2(x, 0.0),
            aim: v2(x, -1.0),
            accept,
        }
    }

    fn beyond_chord(family: PassFamily, on_lid: Vec2, aim: Vec2) -> PassLine {
        PassLine {
            family,
            on_lid,
            aim,
            accept: Acceptance::BeyondChord,
        }
    }

    #[test]
    fn a_contact_beyond_the_chord_counts_and_one_short_of_it_does_not() {
        let a = area();
        let line = down_at(0.0, Acceptance::BeyondChord);
        assert!(SCALE.accepts(&a, &line, v2(0.0, -0.05), [false; 2]));
        assert!(!SCALE.accepts(&a, &line, v2(0.0, -0.01), [false; 2]));
        // The same contact, found by a Theorem 1 line, is between the ends: it counts.
        let t1 = down_at(0.0, Acceptance::BetweenEnds);
        assert!(SCALE.accepts(&a, &t1, v2(0.0, -0.01), [false; 2]));
    }

    #[test]
    fn a_wall_just_in_front_of_the_chord_counts_whatever_angle_the_line_meets_it_at() {
        // A slanted wall running 0.6 mm in front of a 137 mm chord (sensed points lie a radius
        // off the surface). A line 3 degrees off the chord reaches the chord's line about 10 mm
        // after it met the wall: the wall point is on the chord, it counts.
        let (a, b) = (v2(0.0, 0.0), v2(-0.0574, -0.124));
        let area = Area::lid(a, b);
        let u = (b - a).normalize();
        let n = v2(-u.y, u.x); // the left of A -> B: the side the passes come from
        let wall = a + u * 0.058 + n * 0.0006;
        let line = beyond_chord(PassFamily::LidToMiddle, v2(0.004, 0.0), wall);
        assert!(SCALE.accepts(&area, &line, wall, [false; 2]));
        // 1.5 mm in front of the chord is not on it, nor is the point past B on that side.
        let before = a + u * 0.058 + n * 0.0015;
        let steep = beyond_chord(PassFamily::LidToMiddle, v2(0.004, 0.0), before);
        assert!(!SCALE.accepts(&area, &steep, before, [false; 2]));
        let past = a + u * 0.139 + n * 0.0006;
        let late = beyond_chord(PassFamily::LidToMiddle, v2(0.004, 0.0), past);
        assert!(!SCALE.accepts(&area, &late, past, [false; 2]));
        // A line that starts behind the chord and meets the contour there before it comes out
        // through the chord never crossed it first.
        let behind = a + u * 0.03 - n * 0.005;
        let there = a + u * 0.06 - n * 0.0005;
        let inside = beyond_chord(PassFamily::Fan, behind, there);
        assert!(!SCALE.accepts(&area, &inside, there, [false; 2]));
    }

    #[test]
    fn a_line_that_misses_the_chord_or_an_end_point_never_counts() {
        let a = area();
        let outside = down_at(0.08, Acceptance::BetweenEnds);
        assert!(!SCALE.accepts(&a, &outside, v2(0.08, -0.05), [false; 2]));
        let at_end = down_at(0.05, Acceptance::BetweenEnds);
        assert!(!SCALE.accepts(&a, &at_end, v2(0.0502, -0.02), [false; 2]));
        assert!(!SCALE.clear_of_ends(&a, v2(-0.0502, -0.02)));
    }

    #[test]
    fn a_contact_on_the_chords_line_past_an_end_never_counts() {
        let a = area();
        // A line crossing the chord near B at a grazing angle, landing on the chord's line 3 mm
        // past B (0.08 mm below it).
        let line = PassLine {
            family: PassFamily::Fan,
            on_lid: v2(-0.155, -0.018),
            aim: v2(0.045, -0.02),
            accept: Acceptance::BeyondChord,
        };
        let past = v2(0.053, -0.02008);
        assert!(SCALE.past_an_end_on_the_line(&a, past));
        assert!(!SCALE.accepts(&a, &line, past, [false; 2]));
        // The same distance past B but below the line is the contour beyond: it counts.
        assert!(!SCALE.past_an_end_on_the_line(&a, v2(0.053, -0.03)));
        assert!(SCALE.accepts(&a, &line, v2(0.053, -0.03), [false; 2]));
        // On the line between the ends is not past an end.
        assert!(!SCALE.past_an_end_on_the_line(&a, v2(0.02, -0.02)));
    }

    #[test]
    fn a_line_that_rounds_an_end_closely_meets_what_lies_past_it() {
        // A lip's face sensed from the pocket's side: a nearly upright chord from its lower
        // corner A up to the lid's end B, the pocket under the lip beyond it (x larger).
        let a = Area::lid(v2(0.2972, -0.0115), v2(0.2982, 0.0));
        // A line straight down through the chord's middle slides past A half a millimetre
        // away and meets the floor 38 mm below it: rounded the corner, not the area's.
        let down = beyond_chord(PassFamily::AboveChord, v2(0.2977, 0.0), v2(0.2977, -1.0));
        let floor = v2(0.2971, -0.0499);
        assert!(SCALE.rounded_an_end(&a, Segment::new(v2(0.2977, -0.0057), floor), [false; 2]));
        assert!(!SCALE.crossed_chord(&a, &down, floor, [false; 2]));
        assert!(!SCALE.accepts(&a, &down, floor, [false; 2]));
        // A line that enters through the chord and stays a diameter clear of A meets the
        // pocket past A: that counts.
        let slanted = beyond_chord(PassFamily::Fan, v2(0.2877, 0.0), v2(0.3177, -0.02));
        let under = v2(0.3327, -0.03);
        assert!(SCALE.crossed_chord(&a, &slanted, under, [false; 2]));
        assert!(SCALE.accepts(&a, &slanted, under, [false; 2]));
        // Where the traced face runs straight through A towards the contact, the same close
        // pass counts (see `known::straight_through`).
        assert!(!SCALE.rounded_an_end(&a, Segment::new(v2(0.2977, -0.0057), floor), [true, false]));
        assert!(SCALE.crossed_chord(&a, &down, floor, [true, false]));
        assert!(SCALE.rounded_an_end(&a, Segment::new(v2(0.2977, -0.0057), floor), [false, true]));
        // Met between the ends' perpendiculars, the same close pass counts.
        assert!(!SCALE.rounded_an_end(
            &a,
            Segment::new(v2(0.2977, -0.0057), v2(0.2985, -0.008)),
            [false; 2]
        ));
    }

    #[test]
    fn an_insertion_that_rounds_an_end_is_told_from_one_that_stays_between_them() {
        // A wall sensed above an overhang's corner: the chord runs from the corner A up to the
        // lid's end B, the pocket under the overhang lies past A (y below A's perpendicular).
        let a = Area::lid(v2(0.1441, -0.0335), v2(0.1453, 0.0));
        // A bisection ray from above slides past the corner 0.2 mm away and meets the pocket's
        // floor 21 mm past A's perpendicular: rounded the end.
        let from = v2(0.1443, -0.0326);
        let floor = v2(0.1484, -0.0550);
        assert!(SCALE.insertion_rounded_an_end(&a, from, floor));
        // The same floor met by a ray that stays 3.5 mm clear of the corner did not round it.
        assert!(!SCALE.insertion_rounded_an_end(&a, v2(0.1390, -0.0300), floor));
        // A contact on the wall between the ends, or within `same_m` past A (the end itself),
        // is not past the corner.
        assert!(!SCALE.insertion_rounded_an_end(&a, from, v2(0.1447, -0.0300)));
        assert!(!SCALE.insertion_rounded_an_end(&a, from, v2(0.1442, -0.0340)));
        // A tip pressed on the corner starts a little past it and still rounds it ...
        assert!(SCALE.insertion_rounded_an_end(&a, v2(0.1440, -0.0340), floor));
        // ... but one that starts past the end already rounded nothing on this insertion.
        assert!(!SCALE.insertion_rounded_an_end(&a, v2(0.1456, -0.0548), v2(0.1457, -0.0551)));
        // The mirror at B: a ray past the lid's end B meets what lies beyond it.
        assert!(SCALE.insertion_rounded_an_end(&a, v2(0.1450, -0.0010), v2(0.1470, 0.0150)));
    }

    #[test]
    fn a_contact_between_the_ends_counts_only_inside_g() {
        use super::super::super::area::Posture;
        // The ends were found by probes leaning in from above: G narrows upwards.
        let a = Area {
            posture_a: Some(Posture::new(v2(-0.02, 0.1), v2(-0.05, -0.02))),
            posture_b: Some(Posture::new(v2(0.02, 0.1), v2(0.05, -0.02))),
            ..area()
        };
        let t1 = down_at(0.045, Acceptance::BetweenEnds);
        // A bulge over the chord, between the probes: counts.
        assert!(SCALE.in_g(&a, v2(0.03, -0.005)));
        assert!(SCALE.accepts(&a, &t1, v2(0.03, -0.005), [false; 2]));
        // Between the ends but outside the probes: another surface met first.
        assert!(SCALE.between_ends(&a, v2(0.045, 0.05)));
        assert!(!SCALE.in_g(&a, v2(0.045, 0.05)));
        assert!(!SCALE.accepts(&a, &t1, v2(0.045, 0.05), [false; 2]));
        // Across the chord from both joints is beyond it, whatever the area's orientation.
        let flipped = Area {
            a: a.b,
            b: a.a,
            posture_a: a.posture_b,
            posture_b: a.posture_a,
        };
        assert!(SCALE.in_g(&flipped, v2(0.045, -0.05)));
        // Near G's edge (within eps) still counts; a lid's own area has no G to leave.
        assert!(SCALE.in_g(&a, v2(0.0505, -0.015)));
        assert!(SCALE.in_g(&area(), v2(0.045, 0.05)));
    }

    #[test]
    fn a_contact_flush_with_the_chord_in_its_middle_half() {
        // A 2.1 mm chord on a level floor.
        let a = Area::lid(v2(0.0, -0.02), v2(0.0021, -0.02));
        assert!(SCALE.on_chord_middle(&a, v2(0.001, -0.0204)));
        // Too close to an end, or below the chord by more than the tolerance: not flush.
        assert!(!SCALE.on_chord_middle(&a, v2(0.0003, -0.02)));
        assert!(!SCALE.on_chord_middle(&a, v2(0.001, -0.0215)));
        // Nor past an end on the chord's line.
        assert!(!SCALE.on_chord_middle(&a, v2(0.004, -0.02)));
    }

    #[test]
    fn a_lid_end_is_never_new() {
        let lid = Segment::new(v2(-0.1, 0.0), v2(0.1, 0.0));
        assert!(SCALE.at_a_lid_end(lid, v2(0.1, 0.0)));
        assert!(SCALE.at_a_lid_end(lid, v2(-0.1005, -0.0004)));
        assert!(!SCALE.at_a_lid_end(lid, v2(0.1, -0.002)));
        assert!(!SCALE.at_a_lid_end(lid, v2(0.0, 0.0)));
    }

    #[test]
    fn inside_needs_the_margin_beyond_the_chord() {
        let a = area();
        assert!(SCALE.inside(&a, v2(0.0, -0.03)));
        assert!(!SCALE.inside(&a, v2(0.0, -0.0205)));
        assert!(!SCALE.inside(&a, v2(0.2, -0.03)));
    }
}
