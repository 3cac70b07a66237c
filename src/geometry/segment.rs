//! Line segments: distances and intersection tests.

use super::Vec2;

/// The 2D cross product `a.x * b.y - a.y * b.x` (positive when `b` is counter-clockwise of `a`).
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// A closed line segment from `a` to `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start point.
    pub a: Vec2,
    /// End point.
    pub b: Vec2,
}

impl Segment {
    /// A segment from `a` to `b`.
    pub fn new(a: Vec2, b: Vec2) -> Self {
        Segment { a, b }
    }

    /// Length, metres.
    pub fn length(&self) -> f64 {
        (self.b - self.a).norm()
    }

    /// The point at parameter `t` in `[0, 1]`.
    pub fn at(&self, t: f64) -> Vec2 {
        self.a + (self.b - self.a) * t
    }

    /// The parameter in `[0, 1]` of the point of the segment closest to `p`.
    pub fn closest_param(&self, p: Vec2) -> f64 {
        let d = self.b - self.a;
        let l2 = d.norm_squared();
        if l2 == 0.0 {
            return 0.0;
        }
        ((p - self.a).dot(&d) / l2).clamp(0.0, 1.0)
    }

    /// The point of the segment closest to `p`.
    pub fn closest_point(&self, p: Vec2) -> Vec2 {
        self.at(self.closest_param(p))
    }

    /// Distance from `p` to the segment.
    pub fn distance_to(&self, p: Vec2) -> f64 {
        (p - self.closest_point(p)).norm()
    }

    /// The unit normal on the left of travel `a → b` (for a surface walked with the solid on the
    /// right, this points into free space).
    pub fn left_normal(&self) -> Vec2 {
        let d = (self.b - self.a).normalize();
        Vec2::new(-d.y, d.x)
    }

    /// Distance along the ray `o + s·d` (`d` unit) to the first point of this segment, if any,
    /// ignoring hits closer than `s_min`.
    pub fn ray_hit(&self, o: Vec2, d: Vec2, s_min: f64) -> Option<f64> {
        let e = self.b - self.a;
        let den = cross(d, e);
        let w = self.a - o;
        if den.abs() < 1e-300 {
            // Parallel: hits only if collinear; take the nearer end in front.
            if cross(w, d).abs() > 1e-12 * (1.0 + w.norm()) {
                return None;
            }
            let sa = w.dot(&d);
            let sb = (self.b - o).dot(&d);
            let s = sa.min(sb).max(s_min);
            return (s <= sa.max(sb)).then_some(s);
        }
        let s = cross(w, e) / den;
        let t = cross(w, d) / den;
        ((-1e-12..=1.0 + 1e-12).contains(&t) && s >= s_min).then_some(s)
    }
}

/// Whether two closed segments share at least one point (crossing, touching or overlapping).
pub fn segments_intersect(p: Segment, q: Segment) -> bool {
    let o1 = orient(p.a, p.b, q.a);
    let o2 = orient(p.a, p.b, q.b);
    let o3 = orient(q.a, q.b, p.a);
    let o4 = orient(q.a, q.b, p.b);
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return true;
    }
    (o1 == 0.0 && on_segment(p, q.a))
        || (o2 == 0.0 && on_segment(p, q.b))
        || (o3 == 0.0 && on_segment(q, p.a))
        || (o4 == 0.0 && on_segment(q, p.b))
}

fn orient(a: Vec2, b: Vec2, c: Vec2) -> f64 {
    let v = cross(b - a, c - a);
    // Snap near-zero orientations so that collinear touching is caught despite rounding.
    let scale = (b - a).norm() * (c - a).norm();
    if v.abs() <= 1e-12 * scale {
        0.0
    } else {
        v.signum()
    }
}

fn on_segment(s: Segment, p: Vec2) -> bool {
    let min_x = s.a.x.min(s.b.x) - 1e-12;
    let max_x = s.a.x.max(s.b.x) + 1e-12;
    let min_y = s.a.y.min(s.b.y) - 1e-12;
    let max_y = s.a.y.max(s.b.y) + 1e-12;
    (min_x..=max_x).contains(&p.x) && (min_y..=max_y).contains(&p.y)
}

/// The smallest distance between two closed segments (0 when they intersect).
pub fn segment_distance(p: Segment, q: Segment) -> f64 {
    if segments_intersect(p, q) {
        return 0.0;
    }
    p.distance_to(q.a)
        .min(p.distance_to(q.b))
        .min(q.distance_to(p.a))
        .min(q.distance_to(p.b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    #[test]
    fn crossing_touching_and_apart() {
        let s = Segment::new(v2(0.0, 0.0), v2(1.0, 0.0));
        assert!(segments_intersect(
            s,
            Segment::new(v2(0.5, -1.0), v2(0.5, 1.0))
        ));
        assert!(segments_intersect(
            s,
            Segment::new(v2(1.0, 0.0), v2(2.0, 1.0))
        ));
        assert!(segments_intersect(
            s,
            Segment::new(v2(0.5, 0.0), v2(2.0, 0.0))
        ));
        assert!(!segments_intersect(
            s,
            Segment::new(v2(0.5, 0.1), v2(2.0, 1.0))
        ));
        let d = segment_distance(s, Segment::new(v2(0.5, 0.1), v2(2.0, 1.0)));
        assert!((d - 0.1).abs() < 1e-12);
    }

    #[test]
    fn ray_hits_segment() {
        let s = Segment::new(v2(-1.0, 1.0), v2(1.0, 1.0));
        let hit = s.ray_hit(v2(0.0, 0.0), v2(0.0, 1.0), 0.0).unwrap();
        assert!((hit - 1.0).abs() < 1e-12);
        assert!(s.ray_hit(v2(0.0, 0.0), v2(0.0, -1.0), 0.0).is_none());
    }
}
