//! Pass lines: what a pass-line family makes (`PassLine`, with the contacts it may count) from
//! what the planner knows (`LineContext`: the area, the lid, `eps`), and the candidate lines of
//! the families named in `PlannerConfig::passes`, in that order. Each family is one file of
//! this folder.

use super::super::area::Area;
use super::super::regions::{GRegion, InitialPass, g_region, initial_pass};
use super::{PassFamily, RulesConfig};
use crate::geometry::{Segment, Vec2};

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

/// Theorem 1's line into an area, if the lid has one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Entry {
    /// The line of Theorem 1.
    Theorem1(InitialPass),
    /// The lid misses `G ∩ V` (the postures lie barely above the lid): only the other families
    /// have lines.
    LidMissesGv,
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
    /// Theorem 1's line, if the lid has one.
    pub entry: Entry,
    /// Smallest sine of the angle between a pass line and the lid for it to be tried (the
    /// families that test it themselves).
    pub min_dive: f64,
}

impl LineContext<'_> {
    /// The point a fraction `f` of the way from `A` to `B`.
    pub(super) fn on_ab(&self, f: f64) -> Vec2 {
        self.area.a + (self.area.b - self.area.a) * f
    }
    /// The chord's middle.
    pub(super) fn mid(&self) -> Vec2 {
        (self.area.a + self.area.b) * 0.5
    }
    /// The lid's inward normal.
    pub(super) fn down(&self) -> Vec2 {
        let d = (self.lid.b - self.lid.a).normalize();
        Vec2::new(d.y, -d.x)
    }
}

/// Theorem 1's line into `area` (or that the lid misses `G ∩ V`, and the other families decide);
/// `None` when `Area(G) = 0`.
pub fn entry_of(area: &Area, lid: Segment) -> Option<Entry> {
    match (initial_pass(area, lid), g_region(area)) {
        (Some(p), _) => Some(Entry::Theorem1(p)),
        (None, GRegion::Segment) => None,
        (None, _) => Some(Entry::LidMissesGv),
    }
}

/// The candidate lines of every family in `families`, in that order.
pub fn candidate_lines(
    families: &[PassFamily],
    ctx: &LineContext,
    rules: &RulesConfig,
) -> Vec<PassLine> {
    families
        .iter()
        .flat_map(|&f| lines(f, ctx, rules))
        .collect()
}

/// The lines of one family; degenerate (zero-length) lines are left out.
pub fn lines(family: PassFamily, ctx: &LineContext, k: &RulesConfig) -> Vec<PassLine> {
    use super::{above_chord, fan, graze, lid_to_middle, pivot, theorem1};
    let made = match family {
        PassFamily::Theorem1 => theorem1::lines(ctx),
        PassFamily::LidToMiddle => lid_to_middle::lines(ctx, &k.lid_to_middle),
        PassFamily::AboveChord => above_chord::lines(ctx, &k.above_chord),
        PassFamily::Fan => fan::lines(ctx, &k.fan),
        PassFamily::Pivot => pivot::lines(ctx, &k.pivot),
        PassFamily::Graze => graze::lines(ctx, &k.graze),
    };
    // Theorem 1's lines aim at the chord itself; the others count only beyond it.
    let accept = match family {
        PassFamily::Theorem1 => Acceptance::BetweenEnds,
        _ => Acceptance::BeyondChord,
    };
    made.into_iter()
        .filter(|(on_lid, aim)| (aim - on_lid).norm() >= 1e-9)
        .map(|(on_lid, aim)| PassLine {
            family,
            on_lid,
            aim,
            accept,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{cross, v2};
    use crate::planner::area::Posture;

    /// A lid from (-0.1, 0) to (0.1, 0) and an area on the pit's floor below its left half.
    fn fixture() -> (Area, Segment, RulesConfig) {
        let lid = Segment::new(v2(-0.1, 0.0), v2(0.1, 0.0));
        let area = Area {
            a: v2(-0.06, -0.05),
            b: v2(0.0, -0.08),
            posture_a: Some(Posture::new(v2(-0.06, 0.1), v2(-0.06, -0.05))),
            posture_b: Some(Posture::new(v2(0.0, 0.1), v2(0.0, -0.08))),
        };
        (area, lid, RulesConfig::default())
    }

    fn ctx(area: &Area, lid: Segment, entry: Entry) -> LineContext<'_> {
        LineContext {
            area,
            lid,
            eps: 0.002,
            entry,
            min_dive: 0.1,
        }
    }

    fn entry() -> InitialPass {
        InitialPass {
            on_lid: v2(-0.03, 0.0),
            aim: v2(-0.03, -0.065),
        }
    }

    #[test]
    fn theorem1_has_its_line_only_where_the_lid_meets_g_and_v() {
        let (area, lid, cfg) = fixture();
        let t = ctx(&area, lid, Entry::Theorem1(entry()));
        let l = lines(PassFamily::Theorem1, &t, &cfg);
        assert_eq!(l.len(), 1);
        assert_eq!(l[0].accept, Acceptance::BetweenEnds);
        let miss = ctx(&area, lid, Entry::LidMissesGv);
        assert!(lines(PassFamily::Theorem1, &miss, &cfg).is_empty());
        assert!(!lines(PassFamily::Fan, &miss, &cfg).is_empty());
    }

    #[test]
    fn straight_in_lines_are_normal_to_the_lid() {
        let (area, lid, cfg) = fixture();
        let c = ctx(&area, lid, Entry::Theorem1(entry()));
        let above = lines(PassFamily::AboveChord, &c, &cfg);
        assert_eq!(above.len(), 3);
        for l in &above {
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
            &ctx(&area, lid, Entry::Theorem1(entry())),
            &cfg,
        );
        assert_eq!(l.len(), 9);
        assert!((l[0].on_lid - lid.at(0.1)).norm() < 1e-12);
        assert!((l[8].aim - (area.a + (area.b - area.a) * 0.85)).norm() < 1e-12);
    }

    #[test]
    fn graze_lines_start_inside_the_lid_ends_and_pass_each_end_on_the_areas_side() {
        let (area, lid, cfg) = fixture();
        let c = ctx(&area, lid, Entry::Theorem1(entry()));
        let l = lines(PassFamily::Graze, &c, &cfg);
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
        let c = ctx(&high, lid, Entry::Theorem1(entry()));
        assert_eq!(lines(PassFamily::Graze, &c, &cfg).len(), 4);
    }

    #[test]
    fn pivot_lines_pass_through_chord_points_near_the_ends_and_cross_the_lid() {
        let (area, lid, cfg) = fixture();
        let c = ctx(&area, lid, Entry::Theorem1(entry()));
        let l = lines(PassFamily::Pivot, &c, &cfg);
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
            assert!(-p.direction().y >= c.min_dive);
        }
        // On a shallow level chord the ladder's own turns reach the lid too; without them only
        // the lid-limited lines are left.
        let shallow = Area::lid(v2(-0.06, -0.01), v2(0.0, -0.01));
        let all = lines(
            PassFamily::Pivot,
            &ctx(&shallow, lid, Entry::Theorem1(entry())),
            &cfg,
        );
        let mut few = cfg.clone();
        few.pivot.steps.clear();
        let limited = lines(
            PassFamily::Pivot,
            &ctx(&shallow, lid, Entry::Theorem1(entry())),
            &few,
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
        let c = ctx(&area, lid, Entry::Theorem1(entry()));
        let order = [PassFamily::Fan, PassFamily::Theorem1];
        let l = candidate_lines(&order, &c, &cfg);
        assert_eq!(l.len(), 10);
        assert_eq!(l[0].family, PassFamily::Fan);
        assert_eq!(l[9].family, PassFamily::Theorem1);
    }
}
