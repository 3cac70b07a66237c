//! The pass-line families: pure generators of candidate insertion lines from what the planner
//! knows (the area, the lid, `eps`), each named in `PlannerConfig::passes`.
//!
//! Theorem 1 gives one line; the others exist because a sensed area's mouth often admits only a
//! narrow band of lines (a pocket behind a corner, a chord lying along the lid's line, a face
//! every line meets at a grazing angle). They are tried in the configured order until one finds
//! a new point of the area.

use super::super::area::Area;
use super::super::config::{PassFamily, PassLinesConfig};
use super::super::regions::InitialPass;
use crate::geometry::{Segment, Vec2, cross, turned};

/// Which contacts a line's insertion may count (see `accept`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Acceptance {
    /// Only a contact met after the line crossed the chord between its ends.
    BeyondChord,
    /// Also a contact met before the chord but between its ends (a contour bulging over its
    /// chord): Theorem 1's lines, which aim at the chord itself.
    BetweenEnds,
}

/// One candidate insertion line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassLine {
    /// The family that made it.
    pub family: PassFamily,
    /// A point of the line on the lid's line (where the tip crosses into the hull).
    pub on_lid: Vec2,
    /// A second point of the line, inside: the line runs from `on_lid` towards it.
    pub aim: Vec2,
    /// Which contacts count.
    pub accept: Acceptance,
}

impl PassLine {
    /// Unit direction of the insertion.
    pub fn direction(&self) -> Vec2 {
        (self.aim - self.on_lid).normalize()
    }
}

/// Theorem 1's line into an area, and whether it is the real one or the `gv-miss` stand-in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Entry {
    /// The line of Theorem 1.
    Theorem1(InitialPass),
    /// The lid misses `G ∩ V`: from the lid point nearest `AB`'s middle towards it.
    GvMiss(InitialPass),
}

impl Entry {
    fn pass(&self) -> InitialPass {
        match *self {
            Entry::Theorem1(p) | Entry::GvMiss(p) => p,
        }
    }
}

/// What the families are made from.
#[derive(Debug, Clone, Copy)]
pub struct LineContext<'a> {
    /// The area to enter.
    pub area: &'a Area,
    /// Its lid (`A0 → B0`).
    pub lid: Segment,
    /// The world's smoothness scale, metres.
    pub eps: f64,
    /// Theorem 1's line (or its stand-in).
    pub entry: Entry,
    /// The families' geometry.
    pub cfg: &'a PassLinesConfig,
}

impl LineContext<'_> {
    fn on_ab(&self, f: f64) -> Vec2 {
        self.area.a + (self.area.b - self.area.a) * f
    }
    fn mid(&self) -> Vec2 {
        (self.area.a + self.area.b) * 0.5
    }
    /// The lid's inward normal.
    fn down(&self) -> Vec2 {
        let d = (self.lid.b - self.lid.a).normalize();
        Vec2::new(d.y, -d.x)
    }
}

/// The candidate lines of every family in `families`, in that order.
pub fn candidate_lines(families: &[PassFamily], ctx: &LineContext) -> Vec<PassLine> {
    families.iter().flat_map(|&f| lines(f, ctx)).collect()
}

/// The lines of one family; degenerate (zero-length) lines are left out.
pub fn lines(family: PassFamily, ctx: &LineContext) -> Vec<PassLine> {
    let line = |on_lid: Vec2, aim: Vec2, accept| PassLine {
        family,
        on_lid,
        aim,
        accept,
    };
    let c = ctx.cfg;
    let lid = ctx.lid;
    let down = ctx.down();
    let out: Vec<PassLine> = match family {
        PassFamily::Theorem1 => match ctx.entry {
            Entry::Theorem1(p) => vec![line(p.on_lid, p.aim, Acceptance::BetweenEnds)],
            Entry::GvMiss(_) => vec![],
        },
        PassFamily::GvMiss => match ctx.entry {
            Entry::GvMiss(p) => vec![line(p.on_lid, p.aim, Acceptance::BetweenEnds)],
            Entry::Theorem1(_) => vec![],
        },
        PassFamily::QuarterAims => {
            let from = ctx.entry.pass().on_lid;
            c.quarter_aims
                .iter()
                .map(|&f| line(from, ctx.on_ab(f), Acceptance::BetweenEnds))
                .collect()
        }
        PassFamily::LidToMiddle => c
            .lid_to_middle
            .iter()
            .map(|&f| line(lid.at(f), ctx.mid(), Acceptance::BeyondChord))
            .collect(),
        PassFamily::LidDown => c
            .lid_down
            .iter()
            .map(|&f| line(lid.at(f), lid.at(f) + down, Acceptance::BeyondChord))
            .collect(),
        PassFamily::AboveChord => c
            .above_chord
            .iter()
            .map(|&g| {
                let above = lid.closest_point(ctx.on_ab(g));
                line(above, above + down, Acceptance::BeyondChord)
            })
            .collect(),
        PassFamily::Fan => c
            .fan_lid
            .iter()
            .flat_map(|&f| {
                c.fan_chord
                    .iter()
                    .map(move |&g| line(lid.at(f), ctx.on_ab(g), Acceptance::BeyondChord))
            })
            .collect(),
        PassFamily::Graze => graze_lines(ctx)
            .into_iter()
            .map(|(o, a)| line(o, a, Acceptance::BeyondChord))
            .collect(),
        PassFamily::Pivot => pivot_lines(ctx)
            .into_iter()
            .map(|(o, a)| line(o, a, Acceptance::BeyondChord))
            .collect(),
    };
    out.into_iter()
        .filter(|l| (l.aim - l.on_lid).norm() >= 1e-9)
        .collect()
}

/// The pivot ladder: for each end `E`, lines through the chord points `pivot_eps` from `E` (at
/// most `pivot_max_chord_frac` of the chord), starting along the chord towards the other end and
/// turned so that end moves beyond the chord, by `pivot_steps` steps that each move it
/// `pivot_step_eps`, and by the steepest turn the lid allows (the line just inside either lid
/// end). Behind a corner that stopped a probe (its tip on one end, its side on the corner at the
/// other) they reach past where that probe could; a sensed end lies up to a few `eps` from the
/// corner it stands for. Lines that would cross the lid's line outside the lid (a shoulder) or
/// dive less than `min_dive` are left out. Returned as `(point on the lid's line, aim)`.
/// `graze`: for each end `E` of the area and each lid end (moved `pivot_lid_inset_eps` inside),
/// the line from that lid point passing `E` at `graze_offsets_eps` on the side of the area's
/// other end. Behind a convex corner at `E`, the line from the far lid end grazing it is the
/// deepest any straight line from the lid reaches into the pocket; the lines through chord
/// points (`pivot`) meet the corner itself.
fn graze_lines(ctx: &LineContext) -> Vec<(Vec2, Vec2)> {
    let (area, lid, eps, c) = (ctx.area, ctx.lid, ctx.eps, ctx.cfg);
    let up = -ctx.down();
    let height = |p: Vec2| (p - lid.a).dot(&up);
    let mut out = Vec::new();
    for (end, other) in [(area.a, area.b), (area.b, area.a)] {
        for (l_end, l_other) in [(lid.a, lid.b), (lid.b, lid.a)] {
            let from = l_end + (l_other - l_end).normalize() * (c.pivot_lid_inset_eps * eps);
            if height(end) >= 0.0 || (end - from).norm() < 1e-9 {
                continue;
            }
            let d = (end - from).normalize();
            // The normal to the line on the side of the other end.
            let mut n = Vec2::new(-d.y, d.x);
            if n.dot(&(other - end)) < 0.0 {
                n = -n;
            }
            for &m in &c.graze_offsets_eps {
                let aim = end + n * (m * eps);
                let dir = (aim - from).normalize();
                if -dir.dot(&up) >= c.min_dive {
                    out.push((from, aim));
                }
            }
        }
    }
    out
}

fn pivot_lines(ctx: &LineContext) -> Vec<(Vec2, Vec2)> {
    let (area, lid, eps, c) = (ctx.area, ctx.lid, ctx.eps, ctx.cfg);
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
        .flat_map(|(end, other)| c.pivot_eps.iter().map(move |&m| (end, other, m)));
    for (end, other, m) in pivots {
        let pivot = end + (other - end) / width * (m * eps).min(c.pivot_max_chord_frac * width);
        let reach = (other - pivot).norm();
        let step = c.pivot_step_eps * eps / reach;
        let d0 = (other - pivot) / reach;
        // The sense of turning that moves the far end beyond the chord.
        let sense = cross(d0, beyond).signum();
        let mut dirs: Vec<Vec2> = c
            .pivot_steps
            .iter()
            .map(|&k| step * k)
            .filter(|&a| a <= c.pivot_max_rad)
            .map(|a| turned(d0, sense * a))
            .collect();
        // The steepest turn the lid allows: the line just inside each end of the lid.
        for (l_end, l_other) in [(lid.a, lid.b), (lid.b, lid.a)] {
            let inside = l_end + (l_other - l_end).normalize() * (c.pivot_lid_inset_eps * eps);
            let d = (pivot - inside).normalize();
            let turn = cross(d0, d).atan2(d0.dot(&d));
            if turn * sense > 0.0 && turn.abs() <= c.pivot_max_rad {
                dirs.push(d);
            }
        }
        for d in dirs {
            let dive = -d.dot(&up);
            if dive < c.min_dive {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;
    use crate::planner::area::Posture;

    /// A lid from (-0.1, 0) to (0.1, 0) and an area on the pit's floor below its left half.
    fn fixture() -> (Area, Segment, PassLinesConfig) {
        let lid = Segment::new(v2(-0.1, 0.0), v2(0.1, 0.0));
        let area = Area {
            a: v2(-0.06, -0.05),
            b: v2(0.0, -0.08),
            posture_a: Some(Posture::new(v2(-0.06, 0.1), v2(-0.06, -0.05))),
            posture_b: Some(Posture::new(v2(0.0, 0.1), v2(0.0, -0.08))),
        };
        (area, lid, PassLinesConfig::default())
    }

    fn ctx<'a>(
        area: &'a Area,
        lid: Segment,
        cfg: &'a PassLinesConfig,
        entry: Entry,
    ) -> LineContext<'a> {
        LineContext {
            area,
            lid,
            eps: 0.002,
            entry,
            cfg,
        }
    }

    fn entry() -> InitialPass {
        InitialPass {
            on_lid: v2(-0.03, 0.0),
            aim: v2(-0.03, -0.065),
        }
    }

    #[test]
    fn theorem1_and_its_stand_in_exclude_each_other() {
        let (area, lid, cfg) = fixture();
        let t = ctx(&area, lid, &cfg, Entry::Theorem1(entry()));
        assert_eq!(lines(PassFamily::Theorem1, &t).len(), 1);
        assert!(lines(PassFamily::GvMiss, &t).is_empty());
        let g = ctx(&area, lid, &cfg, Entry::GvMiss(entry()));
        assert!(lines(PassFamily::Theorem1, &g).is_empty());
        let l = lines(PassFamily::GvMiss, &g);
        assert_eq!(l.len(), 1);
        assert_eq!(l[0].accept, Acceptance::BetweenEnds);
        assert!((l[0].direction() - v2(0.0, -1.0)).norm() < 1e-12);
    }

    #[test]
    fn quarter_aims_start_at_theorem1s_lid_point_and_hit_the_quarters() {
        let (area, lid, cfg) = fixture();
        let l = lines(
            PassFamily::QuarterAims,
            &ctx(&area, lid, &cfg, Entry::Theorem1(entry())),
        );
        assert_eq!(l.len(), 2);
        assert!(l.iter().all(|l| l.on_lid == v2(-0.03, 0.0)));
        assert!((l[0].aim - v2(-0.045, -0.0575)).norm() < 1e-12);
        assert!((l[1].aim - v2(-0.015, -0.0725)).norm() < 1e-12);
    }

    #[test]
    fn straight_in_lines_are_normal_to_the_lid() {
        let (area, lid, cfg) = fixture();
        let c = ctx(&area, lid, &cfg, Entry::Theorem1(entry()));
        let down = lines(PassFamily::LidDown, &c);
        let above = lines(PassFamily::AboveChord, &c);
        assert_eq!((down.len(), above.len()), (2, 3));
        for l in down.iter().chain(&above) {
            assert!((l.direction() - v2(0.0, -1.0)).norm() < 1e-12);
            assert!(l.on_lid.y.abs() < 1e-12);
            assert_eq!(l.accept, Acceptance::BeyondChord);
        }
        // Above the chord: over its quarter, middle and three-quarter points.
        let xs: Vec<f64> = above.iter().map(|l| l.on_lid.x).collect();
        for (x, want) in xs.iter().zip([-0.045, -0.03, -0.015]) {
            assert!((x - want).abs() < 1e-12, "{xs:?}");
        }
    }

    #[test]
    fn the_fan_is_every_lid_point_times_every_chord_point() {
        let (area, lid, cfg) = fixture();
        let l = lines(
            PassFamily::Fan,
            &ctx(&area, lid, &cfg, Entry::Theorem1(entry())),
        );
        assert_eq!(l.len(), 9);
        assert!((l[0].on_lid - lid.at(0.1)).norm() < 1e-12);
        assert!((l[8].aim - (area.a + (area.b - area.a) * 0.85)).norm() < 1e-12);
    }

    #[test]
    fn graze_lines_start_inside_the_lid_ends_and_pass_each_end_on_the_areas_side() {
        let (area, lid, cfg) = fixture();
        let c = ctx(&area, lid, &cfg, Entry::Theorem1(entry()));
        let l = lines(PassFamily::Graze, &c);
        let eps = 0.002;
        // 2 ends x 2 lid ends x 2 offsets, none too shallow here.
        assert_eq!(l.len(), 8);
        for p in &l {
            assert_eq!(p.family, PassFamily::Graze);
            assert_eq!(p.accept, Acceptance::BeyondChord);
            // From 0.25 eps inside an end of the lid.
            let inset = (p.on_lid - lid.a).norm().min((p.on_lid - lid.b).norm());
            assert!((inset - 0.25 * eps).abs() < 1e-12, "{inset}");
            // The aim is 0.5 or 1 eps from an end of the area, across the line from the lid point
            // to that end, on the side of the other end.
            let (end, other) = if (p.aim - area.a).norm() < (p.aim - area.b).norm() {
                (area.a, area.b)
            } else {
                (area.b, area.a)
            };
            let off = (p.aim - end).norm() / eps;
            assert!(
                (off - 0.5).abs() < 1e-9 || (off - 1.0).abs() < 1e-9,
                "{off}"
            );
            let d = (end - p.on_lid).normalize();
            assert!(
                (p.aim - end).dot(&d).abs() < 1e-12,
                "perpendicular to the line"
            );
            assert!(cross(d, p.aim - end) * cross(d, other - end) > 0.0);
        }
        // An area end above the lid's line gives no line.
        let high = Area {
            a: v2(-0.06, 0.01),
            ..area
        };
        let c = ctx(&high, lid, &cfg, Entry::Theorem1(entry()));
        assert_eq!(lines(PassFamily::Graze, &c).len(), 4);
    }

    #[test]
    fn pivot_lines_pass_through_chord_points_near_the_ends_and_cross_the_lid() {
        let (area, lid, cfg) = fixture();
        let c = ctx(&area, lid, &cfg, Entry::Theorem1(entry()));
        let l = lines(PassFamily::Pivot, &c);
        assert!(!l.is_empty());
        let eps = 0.002;
        for p in &l {
            // The aim is a pivot: on the chord, 1, 2 or 4 eps from an end.
            let da = (p.aim - area.a).norm();
            let db = (p.aim - area.b).norm();
            let near = da.min(db) / eps;
            assert!(
                [1.0, 2.0, 4.0].iter().any(|m| (near - m).abs() < 1e-9),
                "{near}"
            );
            // It crosses the lid's line inside the lid and dives steeply enough.
            assert!(
                p.on_lid.y.abs() < 1e-12 && p.on_lid.x >= -0.1 - 1e-9 && p.on_lid.x <= 0.1 + 1e-9
            );
            assert!(-p.direction().y >= cfg.min_dive);
        }
        // On a shallow level chord the ladder's own turns reach the lid too; without them only
        // the lid-limited lines are left.
        let shallow = Area::lid(v2(-0.06, -0.01), v2(0.0, -0.01));
        let all = lines(
            PassFamily::Pivot,
            &ctx(&shallow, lid, &cfg, Entry::Theorem1(entry())),
        );
        let mut few = cfg.clone();
        few.pivot_steps.clear();
        let limited = lines(
            PassFamily::Pivot,
            &ctx(&shallow, lid, &few, Entry::Theorem1(entry())),
        );
        assert!(
            !limited.is_empty() && limited.len() < all.len(),
            "{} {}",
            limited.len(),
            all.len()
        );
    }

    #[test]
    fn candidate_lines_follow_the_configured_order() {
        let (area, lid, cfg) = fixture();
        let c = ctx(&area, lid, &cfg, Entry::Theorem1(entry()));
        let order = [PassFamily::Fan, PassFamily::Theorem1];
        let l = candidate_lines(&order, &c);
        assert_eq!(l.len(), 10);
        assert_eq!(l[0].family, PassFamily::Fan);
        assert_eq!(l[9].family, PassFamily::Theorem1);
    }
}
