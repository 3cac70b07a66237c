//! The regions of the paper's local concave point search: `G` (Definition 1), `V` (Definition 3),
//! the wedge `T` (Definition 4), the initial pass of Theorem 1 and the swing limits of Theorem 2.

use super::area::{Area, Destination, Posture, v_side};
use crate::geometry::{Segment, Vec2, angle_of, cross, wrap_pi};

/// The shape of `G`, the region swept between the two postures that found `A` and `B`.
#[derive(Debug, Clone, PartialEq)]
pub enum GRegion {
    /// One polygon `J_A, A, B, J_B` (a quadrangle, or a triangle when degenerate).
    Polygon(Vec<Vec2>),
    /// The two probe segments cross at `apex`: triangles `(apex, A, B)` and `(apex, J_B, J_A)`.
    TwoTriangles {
        /// The crossing point, common to both triangles.
        apex: Vec2,
        /// The triangle on the lid's side: `apex, J_B, J_A`.
        upper: [Vec2; 3],
    },
    /// Both ends were found by one posture: `G` is a segment and `Area(G) = 0`.
    Segment,
    /// An initial lid: no postures, `G` is the whole free side.
    Lid,
}

/// `G` of an area.
pub fn g_region(area: &Area) -> GRegion {
    let (Some(pa), Some(pb)) = (area.posture_a, area.posture_b) else {
        return GRegion::Lid;
    };
    if (pa.joint - pb.joint).norm() < 1e-9 {
        return GRegion::Segment;
    }
    let sa = Segment::new(pa.joint, area.a);
    let sb = Segment::new(pb.joint, area.b);
    if let Some(x) = crossing(sa, sb) {
        return GRegion::TwoTriangles {
            apex: x,
            upper: [x, pb.joint, pa.joint],
        };
    }
    GRegion::Polygon(vec![pa.joint, area.a, area.b, pb.joint])
}

/// Definition 1's single posture: the end whose posture found both ends, its tip on that end
/// and its side within `tol_m` of the other (the probe lay along the chord). A tip contact is
/// one `probe_m` (within `tol_m`) from the joint. `None` when two postures found the ends.
pub fn one_posture(area: &Area, probe_m: f64, tol_m: f64) -> Option<Destination> {
    let found_both = |p: Option<Posture>, end: Vec2, other: Vec2| {
        p.is_some_and(|p| {
            (p.contact - end).norm() < tol_m
                && (p.contact - p.joint).norm() > probe_m - tol_m
                && Segment::new(p.joint, p.contact).distance_to(other) < tol_m
        })
    };
    if found_both(area.posture_a, area.a, area.b) {
        Some(Destination::A)
    } else if found_both(area.posture_b, area.b, area.a) {
        Some(Destination::B)
    } else {
        None
    }
}

/// The point where two segments cross, if they do at one point.
fn crossing(p: Segment, q: Segment) -> Option<Vec2> {
    let d1 = p.b - p.a;
    let d2 = q.b - q.a;
    let den = cross(d1, d2);
    if den.abs() < 1e-15 {
        return None;
    }
    let t = cross(q.a - p.a, d2) / den;
    let u = cross(q.a - p.a, d1) / den;
    ((1e-9..=1.0 - 1e-9).contains(&t) && (1e-9..=1.0 - 1e-9).contains(&u)).then(|| p.at(t))
}

/// The part of segment `s` inside the convex polygon `poly` (either orientation), if any.
fn clip_convex(s: Segment, poly: &[Vec2]) -> Option<Segment> {
    let n = poly.len();
    let area: f64 = (0..n).map(|i| cross(poly[i], poly[(i + 1) % n])).sum();
    let orient = area.signum();
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let d = s.b - s.a;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let e = b - a;
        // Inside: orient * cross(e, p - a) >= 0.
        let num = orient * cross(e, s.a - a);
        let den = orient * cross(e, d);
        if den.abs() < 1e-18 {
            if num < 0.0 {
                return None;
            }
            continue;
        }
        let t = -num / den;
        if den > 0.0 {
            t0 = t0.max(t)
        } else {
            t1 = t1.min(t)
        }
        if t0 > t1 {
            return None;
        }
    }
    Some(Segment::new(s.at(t0), s.at(t1)))
}

/// The part of `s` where `V > 0` for the chord `a → b`.
fn clip_v(s: Segment, a: Vec2, b: Vec2) -> Option<Segment> {
    let (va, vb) = (v_side(a, b, s.a), v_side(a, b, s.b));
    match (va > 0.0, vb > 0.0) {
        (true, true) => Some(s),
        (false, false) => None,
        _ => {
            let t = va / (va - vb);
            let m = s.at(t);
            Some(if va > 0.0 {
                Segment::new(s.a, m)
            } else {
                Segment::new(m, s.b)
            })
        }
    }
}

/// The line of an initial pass (Theorem 1): from a point on the lid to a point of `AB`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialPass {
    /// Where the line crosses the lid: the midpoint of `lid ∩ G ∩ V`.
    pub on_lid: Vec2,
    /// Where it aims: the midpoint of `AB`, or the apex of two triangles.
    pub aim: Vec2,
}

impl InitialPass {
    /// Unit direction of the insertion.
    pub fn direction(&self) -> Vec2 {
        (self.aim - self.on_lid).normalize()
    }
}

/// The initial pass into `area` for the lid `lid` (`A0 → B0`): `None` when `Area(G) = 0` or the
/// lid does not meet `G ∩ V` (then the area is `W3`).
pub fn initial_pass(area: &Area, lid: Segment) -> Option<InitialPass> {
    let mid_ab = (area.a + area.b) * 0.5;
    match g_region(area) {
        GRegion::Lid => {
            // The very first pass: straight into the area from above the lid's middle.
            let m = lid.at(0.5);
            // Away from the free side (which is on the left of A → B).
            let d = (area.b - area.a).normalize();
            let down = Vec2::new(d.y, -d.x);
            Some(InitialPass {
                on_lid: m,
                aim: m + down,
            })
        }
        GRegion::Segment => None,
        GRegion::Polygon(poly) => {
            // G ∩ V is convex for every quadrangle of Fig. 5 (a concave one becomes convex).
            let cut = clip_v(lid, area.a, area.b)?;
            let hull = convex_part(&poly);
            let on = clip_convex(cut, &hull)?;
            (on.length() > 1e-9).then(|| InitialPass {
                on_lid: on.at(0.5),
                aim: mid_ab,
            })
        }
        GRegion::TwoTriangles { apex, upper } => {
            let cut = clip_v(lid, area.a, area.b)?;
            let on = clip_convex(cut, &upper)?;
            (on.length() > 1e-9).then(|| InitialPass {
                on_lid: on.at(0.5),
                aim: apex,
            })
        }
    }
}

/// The convex hull of a small polygon (used for `G ∩ V` of a quadrangle).
fn convex_part(poly: &[Vec2]) -> Vec<Vec2> {
    crate::geometry::convex_hull(poly)
        .into_iter()
        .map(|i| poly[i])
        .collect()
}

/// The swing limits of Theorem 2 at end joint `p` with the probe at absolute `angle`: the
/// largest counter-clockwise and clockwise turns (radians, both `>= 0`) that keep the probe
/// inside the wedge `T` between the rays `p → A` and `p → B`.
pub fn swing_limits(area: &Area, p: Vec2, angle: f64) -> (f64, f64) {
    let ra = angle_of(area.a - p);
    let rb = angle_of(area.b - p);
    // The wedge runs from one ray to the other through the probe's direction.
    let (da, db) = (wrap_pi(ra - angle), wrap_pi(rb - angle));
    let ccw = da.max(db).max(0.0);
    let cw = (-da.min(db)).max(0.0);
    (ccw, cw)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;
    use crate::planner::area::Posture;

    fn lid() -> Segment {
        Segment::new(v2(-0.2, 0.0), v2(0.2, 0.0))
    }

    #[test]
    fn the_first_pass_goes_straight_down_the_lid_middle() {
        let pass = initial_pass(&Area::lid(v2(-0.2, 0.0), v2(0.2, 0.0)), lid()).unwrap();
        assert!((pass.on_lid - v2(0.0, 0.0)).norm() < 1e-12);
        assert!((pass.direction() - v2(0.0, -1.0)).norm() < 1e-12);
    }

    #[test]
    fn quadrangle_pass_aims_at_the_middle_of_ab() {
        // A and B found by two postures leaning outwards: G is a quadrangle through the lid.
        let area = Area {
            a: v2(-0.05, -0.1),
            b: v2(0.05, -0.1),
            posture_a: Some(Posture::new(v2(-0.15, 0.1), v2(-0.05, -0.1))),
            posture_b: Some(Posture::new(v2(0.15, 0.1), v2(0.05, -0.1))),
        };
        assert!(matches!(g_region(&area), GRegion::Polygon(_)));
        let pass = initial_pass(&area, lid()).unwrap();
        assert!((pass.aim - v2(0.0, -0.1)).norm() < 1e-12);
        assert!(pass.on_lid.y.abs() < 1e-12 && pass.on_lid.x.abs() < 1e-12);
    }

    #[test]
    fn crossed_postures_make_two_triangles_and_aim_at_the_apex() {
        let area = Area {
            a: v2(-0.05, -0.1),
            b: v2(0.05, -0.1),
            posture_a: Some(Posture::new(v2(0.1, 0.1), v2(-0.05, -0.1))),
            posture_b: Some(Posture::new(v2(-0.1, 0.1), v2(0.05, -0.1))),
        };
        let GRegion::TwoTriangles { apex, .. } = g_region(&area) else {
            panic!("not two triangles")
        };
        let pass = initial_pass(&area, lid()).unwrap();
        assert!((pass.aim - apex).norm() < 1e-12);
        // The line through the lid point and the apex stays between the two probe segments.
        assert!(pass.on_lid.x.abs() < 0.1);
    }

    #[test]
    fn single_posture_areas_have_no_pass() {
        let p = Posture::new(v2(0.0, 0.1), v2(0.0, -0.1));
        let area = Area {
            a: v2(-0.01, -0.1),
            b: v2(0.01, -0.1),
            posture_a: Some(p),
            posture_b: Some(p),
        };
        assert_eq!(g_region(&area), GRegion::Segment);
        assert!(initial_pass(&area, lid()).is_none());
    }

    #[test]
    fn one_posture_is_a_tip_on_one_end_and_a_side_along_the_other() {
        // A 0.2 m probe pointing down-right, its tip on B, its side passing A.
        let joint = v2(-0.1, 0.1);
        let b = v2(0.1, -0.1);
        let a = joint + (b - joint) * 0.8 + v2(0.0005, 0.0);
        let probe_m = (b - joint).norm();
        let tip_on_b = Posture::new(joint, b);
        let area = Area {
            a,
            b,
            posture_a: Some(Posture::new(joint + (a - b), a)),
            posture_b: Some(tip_on_b),
        };
        assert_eq!(one_posture(&area, probe_m, 0.002), Some(Destination::B));
        // The same posture for both ends (G a segment): still the one whose tip is on B.
        let same = Area {
            posture_a: Some(tip_on_b),
            ..area
        };
        assert_eq!(g_region(&same), GRegion::Segment);
        assert_eq!(one_posture(&same, probe_m, 0.002), Some(Destination::B));
        // Two postures from either side: no single posture.
        let two = Area {
            a: v2(-0.05, -0.1),
            b: v2(0.05, -0.1),
            posture_a: Some(Posture::new(v2(-0.15, 0.1), v2(-0.05, -0.1))),
            posture_b: Some(Posture::new(v2(0.15, 0.1), v2(0.05, -0.1))),
        };
        assert_eq!(one_posture(&two, (v2(0.1, 0.2)).norm(), 0.002), None);
        // A side 5 mm off the other end is not along it.
        let off = Area {
            a: a + v2(0.0, 0.005),
            ..area
        };
        assert_eq!(one_posture(&off, probe_m, 0.002), None);
    }

    #[test]
    fn swing_limits_stop_at_the_rays_to_a_and_b() {
        let area = Area::lid(v2(-0.1, -0.1), v2(0.1, -0.1));
        let (ccw, cw) = swing_limits(&area, v2(0.0, 0.0), -std::f64::consts::FRAC_PI_2);
        assert!((ccw - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        assert!((cw - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }
}
