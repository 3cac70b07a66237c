//! The known contour: whether the planner's own output already joins an area's two ends.
//!
//! An area is an unknown stretch between `A` and `B`. When earlier traces (`W1`) and closures
//! (`W2`) already run from `A` to `B` without a gap of `eps` or more, the stretch is known and
//! exploring it again can only find the same points (and, through the escape, split it forever).
//! The test walks the sensed points only, never the world.

use super::area::Area;
use crate::geometry::Vec2;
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
