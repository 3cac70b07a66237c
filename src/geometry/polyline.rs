//! Open polylines with an arc-length parametrisation.

use super::{Segment, Vec2};

/// An open polyline with cumulative arc length, for walking a contour by distance.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    points: Vec<Vec2>,
    /// `cum[i]` is the arc length from `points[0]` to `points[i]`.
    cum: Vec<f64>,
}

impl Polyline {
    /// A polyline through `points` (at least one point).
    pub fn new(points: Vec<Vec2>) -> Self {
        let mut cum = Vec::with_capacity(points.len());
        let mut s = 0.0;
        for i in 0..points.len() {
            if i > 0 {
                s += (points[i] - points[i - 1]).norm();
            }
            cum.push(s);
        }
        Polyline { points, cum }
    }

    /// The vertices.
    pub fn points(&self) -> &[Vec2] {
        &self.points
    }

    /// Arc length from the first vertex to vertex `i`.
    pub fn arc_at_vertex(&self, i: usize) -> f64 {
        self.cum[i]
    }

    /// Total length, metres.
    pub fn length(&self) -> f64 {
        *self.cum.last().unwrap_or(&0.0)
    }

    /// The segments, in order.
    pub fn segments(&self) -> impl Iterator<Item = Segment> + '_ {
        self.points.windows(2).map(|w| Segment::new(w[0], w[1]))
    }

    /// The segment index holding arc length `s` (clamped to the polyline) and the parameter on it.
    pub fn locate(&self, s: f64) -> (usize, f64) {
        let n = self.points.len();
        if n < 2 {
            return (0, 0.0);
        }
        let s = s.clamp(0.0, self.length());
        let i = match self.cum.binary_search_by(|c| c.total_cmp(&s)) {
            Ok(i) => i.min(n - 2),
            Err(i) => (i - 1).min(n - 2),
        };
        let len = self.cum[i + 1] - self.cum[i];
        let t = if len > 0.0 {
            (s - self.cum[i]) / len
        } else {
            0.0
        };
        (i, t.clamp(0.0, 1.0))
    }

    /// The point at arc length `s` (clamped).
    pub fn point_at(&self, s: f64) -> Vec2 {
        if self.points.len() < 2 {
            return self.points[0];
        }
        let (i, t) = self.locate(s);
        Segment::new(self.points[i], self.points[i + 1]).at(t)
    }

    /// The arc length of the point of the polyline closest to `p`, and the distance to it.
    pub fn project(&self, p: Vec2) -> (f64, f64) {
        let mut best = (0.0, f64::INFINITY);
        for (i, seg) in self.segments().enumerate() {
            let t = seg.closest_param(p);
            let d = (seg.at(t) - p).norm();
            if d < best.1 {
                best = (self.cum[i] + t * seg.length(), d);
            }
        }
        best
    }

    /// The sub-polyline between arc lengths `s0 <= s1`.
    pub fn slice(&self, s0: f64, s1: f64) -> Polyline {
        let (i0, _) = self.locate(s0);
        let (i1, _) = self.locate(s1);
        let mut pts = vec![self.point_at(s0)];
        for i in (i0 + 1)..=i1 {
            if self.cum[i] > s0 && self.cum[i] < s1 {
                pts.push(self.points[i]);
            }
        }
        pts.push(self.point_at(s1));
        Polyline::new(pts)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    #[test]
    fn walks_by_arc_length() {
        let p = Polyline::new(vec![v2(0.0, 0.0), v2(1.0, 0.0), v2(1.0, 2.0)]);
        assert_eq!(p.length(), 3.0);
        assert_eq!(p.point_at(2.0), v2(1.0, 1.0));
        let (s, d) = p.project(v2(2.0, 1.5));
        assert!((s - 2.5).abs() < 1e-12 && (d - 1.0).abs() < 1e-12);
        assert!((p.slice(0.5, 2.0).length() - 1.5).abs() < 1e-12);
    }
}
