//! Polygons: signed area, point containment and the convex hull.

use super::{Vec2, cross};

/// Signed area of the closed polygon `pts` (positive when counter-clockwise).
pub fn signed_area(pts: &[Vec2]) -> f64 {
    let n = pts.len();
    (0..n).map(|i| cross(pts[i], pts[(i + 1) % n])).sum::<f64>() * 0.5
}

/// Whether `p` is inside the closed simple polygon `pts` (even-odd rule; boundary undefined).
pub fn point_in_polygon(pts: &[Vec2], p: Vec2) -> bool {
    let n = pts.len();
    let mut inside = false;
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (pts[i], pts[j]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

/// Whether `p` is strictly inside the counter-clockwise convex polygon `hull`, by more than `tol`.
pub fn point_in_convex_polygon(hull: &[Vec2], p: Vec2, tol: f64) -> bool {
    let n = hull.len();
    (0..n).all(|i| {
        let a = hull[i];
        let b = hull[(i + 1) % n];
        let e = b - a;
        let l = e.norm();
        l == 0.0 || cross(e, p - a) / l > tol
    })
}

/// Indices of the convex hull of `pts`, counter-clockwise, without collinear points
/// (Andrew's monotone chain). Ties in `x` are broken by `y`, then by index.
pub fn convex_hull(pts: &[Vec2]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..pts.len()).collect();
    idx.sort_by(|&i, &j| {
        pts[i]
            .x
            .total_cmp(&pts[j].x)
            .then(pts[i].y.total_cmp(&pts[j].y))
            .then(i.cmp(&j))
    });
    idx.dedup_by(|a, b| pts[*a] == pts[*b]);
    if idx.len() < 3 {
        return idx;
    }
    let turn = |o: usize, a: usize, b: usize| cross(pts[a] - pts[o], pts[b] - pts[o]);
    let mut hull: Vec<usize> = Vec::with_capacity(2 * idx.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &usize>> = if pass == 0 {
            Box::new(idx.iter())
        } else {
            Box::new(idx.iter().rev())
        };
        for &i in iter {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], i) <= 0.0
            {
                hull.pop();
            }
            hull.push(i);
        }
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    #[test]
    fn hull_of_square_with_inner_and_collinear_points() {
        let pts = [
            v2(0.0, 0.0),
            v2(1.0, 0.0),
            v2(0.5, 0.0),
            v2(1.0, 1.0),
            v2(0.0, 1.0),
            v2(0.5, 0.5),
        ];
        let h = convex_hull(&pts);
        assert_eq!(h, vec![0, 1, 3, 4]);
        let hp: Vec<Vec2> = h.iter().map(|&i| pts[i]).collect();
        assert!(signed_area(&hp) > 0.0);
        assert!(point_in_convex_polygon(&hp, v2(0.5, 0.5), 0.0));
        assert!(!point_in_convex_polygon(&hp, v2(1.5, 0.5), 0.0));
        assert!(point_in_polygon(&hp, v2(0.2, 0.7)));
    }
}
