//! The known contour: whether the planner's own output already joins an area's two ends, and how
//! far a line runs clear of everything it knows.
//!
//! An area is an unknown stretch between `A` and `B`. When earlier traces (`W1`) and closures
//! (`W2`) already run from `A` to `B` without a gap of `eps` or more, the stretch is known and
//! exploring it again can only find the same points (and, through the escape, split it forever).
//! The test walks the sensed points only, never the world.

use super::area::Area;
use crate::geometry::{Segment, Vec2, cross};
use std::collections::{HashMap, VecDeque};

/// Whether the sensed contour (`w1` polylines and `w2` chords) joins `area.a` to `area.b` by a
/// chain of points each less than `gap` from the next, every point lying between the chord's
/// ends (within `gap` of the perpendiculars there), so the chain cannot go round the other way.
/// `end_tol` is how near a sensed point must be to an end to stand for it.
pub fn joins(area: &Area, w1: &[Vec<Vec2>], w2: &[[Vec2; 2]], gap: f64, end_tol: f64) -> bool {
    let d = area.b - area.a;
    let len = d.norm();
    if len <= 0.0 || gap <= 0.0 {
        return false;
    }
    let dir = d / len;
    let in_slab = |p: Vec2| {
        let along = (p - area.a).dot(&dir);
        along > -gap && along < len + gap
    };
    // Nodes: sensed points in the slab; edges: along each polyline, along each W2 chord, and
    // between any two points closer than `gap`.
    let mut nodes: Vec<Vec2> = Vec::new();
    let mut edges: Vec<(usize, usize)> = Vec::new();
    let chains = w1
        .iter()
        .map(|l| l.as_slice())
        .chain(w2.iter().map(|s| s.as_slice()));
    for chain in chains {
        let mut prev: Option<usize> = None;
        for &p in chain {
            if !in_slab(p) {
                prev = None;
                continue;
            }
            nodes.push(p);
            let i = nodes.len() - 1;
            if let Some(j) = prev {
                edges.push((j, i));
            }
            prev = Some(i);
        }
    }
    let start: Vec<usize> = (0..nodes.len())
        .filter(|&i| (nodes[i] - area.a).norm() < end_tol)
        .collect();
    if start.is_empty() || !nodes.iter().any(|p| (p - area.b).norm() < end_tol) {
        return false;
    }
    // A grid of cell `gap` finds the near pairs.
    let cell = |p: Vec2| ((p.x / gap).floor() as i64, (p.y / gap).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, &p) in nodes.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(i);
    }
    let mut adjacent: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    for (i, j) in edges {
        adjacent[i].push(j);
        adjacent[j].push(i);
    }
    let mut seen = vec![false; nodes.len()];
    let mut queue: VecDeque<usize> = start.into_iter().collect();
    for &i in &queue {
        seen[i] = true;
    }
    while let Some(i) = queue.pop_front() {
        let p = nodes[i];
        if (p - area.b).norm() < end_tol {
            return true;
        }
        let (cx, cy) = cell(p);
        let near = (cx - 1..=cx + 1)
            .flat_map(|x| (cy - 1..=cy + 1).map(move |y| (x, y)))
            .filter_map(|c| grid.get(&c))
            .flatten()
            .copied()
            .filter(|&j| (nodes[j] - p).norm() < gap);
        for j in adjacent[i].iter().copied().chain(near).collect::<Vec<_>>() {
            if !seen[j] {
                seen[j] = true;
                queue.push_back(j);
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    fn area() -> Area {
        Area::lid(v2(0.0, 0.0), v2(1.0, 0.0))
    }

    #[test]
    fn a_traced_bump_between_the_ends_joins_them() {
        // A contour bulging over the chord, traced in two pieces that meet.
        let left = vec![v2(0.0, 0.0), v2(0.2, 0.1), v2(0.5, 0.15)];
        let right = vec![v2(0.505, 0.15), v2(0.8, 0.1), v2(1.0, 0.0)];
        assert!(joins(
            &area(),
            &[left.clone(), right.clone()],
            &[],
            0.02,
            0.01
        ));
        // With a gap wider than `gap` in the middle, it does not.
        let right_far = vec![v2(0.55, 0.15), v2(0.8, 0.1), v2(1.0, 0.0)];
        assert!(!joins(&area(), &[left, right_far], &[], 0.02, 0.01));
    }

    #[test]
    fn a_w2_chord_bridges_a_gap_and_points_outside_the_slab_do_not_count() {
        let left = vec![v2(0.0, 0.0), v2(0.4, -0.2)];
        let right = vec![v2(0.6, -0.2), v2(1.0, 0.0)];
        let w2 = [[v2(0.4, -0.2), v2(0.6, -0.2)]];
        assert!(joins(
            &area(),
            &[left.clone(), right.clone()],
            &w2,
            0.02,
            0.01
        ));
        assert!(!joins(&area(), &[left, right], &[], 0.02, 0.01));
        // The way round outside the chord's ends is no join.
        let round = vec![
            v2(0.0, 0.0),
            v2(-0.5, 0.0),
            v2(-0.5, 1.0),
            v2(1.5, 1.0),
            v2(1.0, 0.0),
        ];
        assert!(!joins(&area(), &[round], &[], 0.02, 0.01));
    }
}

/// The stretch `(from, to)` of the line `tip + s·dir`, `0 <= s <= max_m`, that keeps clear of
/// everything the planner knows or expects by `zone_m`: it ends `zone_m` before the line would
/// first cross a segment of a sensed `w1` polyline or one of the `chords` (of the areas still
/// open, closed or verified, behind which the unknown contour lies), and it keeps `zone_m` from
/// every point where known surface ends (a polyline's ends, a lone sensed point, a lid's ends in
/// `points`), beyond which the surface may turn any way. Of the stretches that are clear, the
/// longest; `(0, 0)` if none is. Nothing is known to lie on it; what the planner does not know
/// of may, which is why an approach flown on it is guarded.
pub fn clear_span(
    tip: Vec2,
    dir: Vec2,
    max_m: f64,
    zone_m: f64,
    known: KnownEdges<'_>,
) -> (f64, f64) {
    let edges = segments(known.w1).chain(known.chords.iter().copied());
    let end = edges
        .filter_map(|e| e.ray_hit(tip, dir, 0.0).map(|s| s - zone_m))
        .fold(max_m, f64::min);
    let ends = known
        .w1
        .iter()
        .flat_map(|l| [l.first(), l.last()])
        .flatten()
        .chain(known.points);
    let mut near: Vec<(f64, f64)> = ends
        .filter_map(|&p| {
            let w = p - tip;
            let along = w.dot(&dir);
            let half2 = zone_m * zone_m - (w.norm_squared() - along * along);
            (half2 >= 0.0).then(|| (along - half2.sqrt(), along + half2.sqrt()))
        })
        .collect();
    near.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best = (0.0, 0.0);
    let mut from = 0.0f64;
    for (lo, hi) in near.into_iter().chain([(end, f64::INFINITY)]) {
        let to = lo.min(end);
        if to - from > best.1 - best.0 {
            best = (from, to);
        }
        from = from.max(hi);
        if from >= end {
            break;
        }
    }
    best
}

/// The segments of sensed polylines (a lone point has none).
fn segments(w1: &[Vec<Vec2>]) -> impl Iterator<Item = Segment> + '_ {
    w1.iter()
        .flat_map(|l| l.windows(2).map(|w| Segment::new(w[0], w[1])))
}

/// Whether the line from `start` along `dir` meets traced surface (`w1`, on the probe's axis)
/// more than `margin_m` before it crosses `chord`: an insertion along it stops on known surface
/// short of the chord, so no contact it can make counts as beyond the chord. `true` also when it
/// never crosses the chord but meets `w1`.
pub fn blocked_before(
    start: Vec2,
    dir: Vec2,
    chord: Segment,
    w1: &[Vec<Vec2>],
    margin_m: f64,
) -> bool {
    let hit = segments(w1)
        .filter_map(|e| e.ray_hit(start, dir, 0.0))
        .fold(f64::INFINITY, f64::min);
    hit.is_finite()
        && chord
            .ray_hit(start, dir, 0.0)
            .is_none_or(|at| hit < at - margin_m)
}

/// Whether the known contour (`known`: sensed points on the probe's axis, of `W1` and of the
/// chords closed as `W2`) runs straight through `end` towards `p`: the points on the far side of
/// `end` from `p`, within `reach_m` of it, reach at
/// least half that far, number two or more and lie within `tol_m` of one line through `end`, and
/// `p`, within `reach_m` of `end`, lies on that line's continuation. Past a convex corner at `end`
/// that continuation runs in free space and past a concave one in the solid, so a contact on it
/// is the same face going on.
pub fn straight_through(known: &[Vec2], end: Vec2, p: Vec2, reach_m: f64, tol_m: f64) -> bool {
    let out = p - end;
    if out.norm() > reach_m {
        return false;
    }
    let behind: Vec<Vec2> = known
        .iter()
        .copied()
        .filter(|&q| {
            let d = q - end;
            d.norm() > tol_m && d.norm() <= reach_m && d.dot(&out) < 0.0
        })
        .collect();
    let Some(far) = behind
        .iter()
        .copied()
        .max_by(|a, b| (*a - end).norm().total_cmp(&(*b - end).norm()))
    else {
        return false;
    };
    if behind.len() < 2 || (far - end).norm() < reach_m / 2.0 {
        return false;
    }
    let u = (end - far).normalize();
    let off = |q: Vec2| cross(u, q - end).abs();
    behind.iter().all(|&q| off(q) <= tol_m) && off(p) <= tol_m && out.dot(&u) > 0.0
}

/// What [`clear_span`] keeps clear of.
#[derive(Debug, Clone, Copy)]
pub struct KnownEdges<'a> {
    /// Sensed polylines.
    pub w1: &'a [Vec<Vec2>],
    /// Known surface points.
    pub points: &'a [Vec2],
    /// Chords.
    pub chords: &'a [Segment],
}

#[cfg(test)]
mod blocked_before_tests {
    use super::*;

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    #[test]
    fn a_line_is_answered_when_traced_surface_stands_before_the_chord() {
        let chord = Segment::new(v(-0.05, -0.1), v(0.05, -0.1));
        let down = v(0.0, -1.0);
        // A traced ledge at y = -0.05 under x in [-0.02, 0.02].
        let w1 = vec![vec![v(-0.02, -0.05), v(0.0, -0.05), v(0.02, -0.05)]];
        assert!(blocked_before(v(0.0, 0.0), down, chord, &w1, 0.001));
        // Beside the ledge the line reaches the chord.
        assert!(!blocked_before(v(0.03, 0.0), down, chord, &w1, 0.001));
        // Traced surface at the chord itself (within the margin) does not answer the line.
        let at = vec![vec![v(-0.01, -0.0995), v(0.01, -0.0995)]];
        assert!(!blocked_before(v(0.0, 0.0), down, chord, &at, 0.001));
        // A line that misses the chord but meets the ledge is answered; one meeting nothing is not.
        let shallow = v(1.0, -0.5).normalize();
        assert!(chord.ray_hit(v(-0.1, 0.0), shallow, 0.0).is_none());
        assert!(blocked_before(v(-0.1, 0.0), shallow, chord, &w1, 0.001));
        assert!(!blocked_before(
            v(0.1, 0.0),
            v(0.6, -0.8),
            chord,
            &w1,
            0.001
        ));
        // Lone points (a split) are not surface a line can be stopped by.
        assert!(!blocked_before(
            v(0.0, 0.0),
            down,
            chord,
            &[vec![v(0.0, -0.05)]],
            0.001
        ));
    }
}

#[cfg(test)]
mod straight_through_tests {
    use super::*;

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    /// A floor at y = -0.07 traced from the right up to its end at x = 0 (points every 0.5 mm).
    fn floor() -> Vec<Vec2> {
        (0..=8).rev().map(|i| v(0.0005 * i as f64, -0.07)).collect()
    }

    #[test]
    fn a_contact_on_the_traced_face_going_on_past_its_end_is_straight_through() {
        let end = v(0.0, -0.07);
        let through = |known: &[Vec2], p: Vec2| straight_through(known, end, p, 0.004, 0.0005);
        assert!(through(&floor(), v(-0.0023, -0.0701)));
        // Off the line (a corner at the end), on the traced side, or too far: not.
        assert!(!through(&floor(), v(-0.0023, -0.0685)));
        assert!(!through(&floor(), v(0.0023, -0.07)));
        assert!(!through(&floor(), v(-0.006, -0.07)));
        // A traced stretch shorter than half the reach, a lone point, or a bent one: not.
        let short = [v(0.001, -0.07), v(0.0005, -0.07), v(0.0, -0.07)];
        assert!(!through(&short, v(-0.0023, -0.07)));
        assert!(!through(&[v(0.003, -0.07)], v(-0.0023, -0.07)));
        let mut bent = floor();
        bent[1] = v(0.0035, -0.0685);
        assert!(!through(&bent, v(-0.0023, -0.07)));
        // Nothing traced: not.
        assert!(!through(&[], v(-0.0023, -0.07)));
    }
}

#[cfg(test)]
mod clear_span_tests {
    use super::*;

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    fn known<'a>(w1: &'a [Vec<Vec2>], points: &'a [Vec2], chords: &'a [Segment]) -> KnownEdges<'a> {
        KnownEdges { w1, points, chords }
    }

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9
    }

    const DOWN: Vec2 = Vec2::new(0.0, -1.0);

    #[test]
    fn nothing_known_ahead_is_the_whole_reach() {
        let w1 = vec![vec![v(1.0, 0.0), v(1.0, -1.0)]];
        let span = clear_span(v(0.0, 0.0), DOWN, 0.4, 0.01, known(&w1, &[], &[]));
        assert_eq!(span, (0.0, 0.4));
    }

    #[test]
    fn the_first_known_edge_or_chord_ahead_ends_it_short_of_it() {
        let w1 = vec![vec![v(-1.0, -0.3), v(1.0, -0.3)]];
        let chords = [Segment::new(v(-1.0, -0.2), v(1.0, -0.2))];
        let span = clear_span(v(0.0, 0.0), DOWN, 1.0, 0.01, known(&w1, &[], &chords));
        assert!(close(span, (0.0, 0.19)), "{span:?}");
        let span = clear_span(v(0.0, 0.0), DOWN, 1.0, 0.01, known(&w1, &[], &[]));
        assert!(close(span, (0.0, 0.29)), "{span:?}");
        // Behind the tip counts for nothing; within the zone already leaves nothing clear.
        let span = clear_span(v(0.0, -0.35), DOWN, 1.0, 0.01, known(&w1, &[], &[]));
        assert_eq!(span, (0.0, 1.0));
        let span = clear_span(v(0.0, -0.295), DOWN, 1.0, 0.01, known(&w1, &[], &[]));
        assert_eq!(span, (0.0, 0.0));
    }

    #[test]
    fn a_point_passed_within_the_zone_is_flown_past_slowly() {
        // A lid's end 5 mm to the side of the line, 5 mm below the tip: clear only once the tip
        // is 1 cm past it.
        let p = [v(0.005, -0.005)];
        let span = clear_span(v(0.0, 0.0), DOWN, 0.3, 0.01, known(&[], &p, &[]));
        let half = (0.01f64.powi(2) - 0.005f64.powi(2)).sqrt();
        assert!(close(span, (0.005 + half, 0.3)), "{span:?}");
        // 2 cm to the side: never within the zone.
        let p = [v(0.02, -0.1)];
        let span = clear_span(v(0.0, 0.0), DOWN, 1.0, 0.01, known(&[], &p, &[]));
        assert_eq!(span, (0.0, 1.0));
        // A lone sensed point on the line, farther on: the longer stretch before it.
        let w1 = vec![vec![v(0.0, -0.25)]];
        let span = clear_span(v(0.0, 0.0), DOWN, 0.3, 0.01, known(&w1, &[], &[]));
        assert!(close(span, (0.0, 0.24)), "{span:?}");
    }

    #[test]
    fn a_line_along_a_traced_wall_is_clear_until_it_would_cross() {
        // A wall x = 0.02 from above the tip's start down to y = -0.5: a line slanting towards
        // it from x = 0 is clear until 1 cm before it would cross it.
        let wall = vec![vec![v(0.02, 0.05), v(0.02, -0.5)]];
        let dir = v(0.1, -1.0).normalize();
        let span = clear_span(v(0.0, 0.0), dir, 1.0, 0.01, known(&wall, &[], &[]));
        assert!(close(span, (0.0, 0.02 / dir.x - 0.01)), "{span:?}");
        // A wall from y = -0.1 down, and a line parallel to it 5 mm off: clear until the tip
        // nears the wall's upper end, and clear again once past it.
        let wall = vec![vec![v(0.02, -0.1), v(0.02, -0.5)]];
        let span = clear_span(v(0.015, 0.0), DOWN, 0.3, 0.01, known(&wall, &[], &[]));
        let half = (0.01f64.powi(2) - 0.005f64.powi(2)).sqrt();
        assert!(close(span, (0.1 + half, 0.3)), "{span:?}");
    }
}
