//! The scores of one exploration against the oracle.

use crate::geometry::{Polyline, Segment, Vec2};
use crate::oracle::Touchability;
use crate::planner::Exploration;
use crate::world::World;

/// What the planner's output is worth (the definitions are in docs/schema.md).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Metrics {
    /// Unknown contour length, metres.
    pub contour_length_m: f64,
    /// Touchable part of it (oracle, same probe), metres.
    pub touchable_length_m: f64,
    /// Length of the detected contour (`W1` polylines plus `W2` segments), metres.
    pub detected_length_m: f64,
    /// Touchable length within `max(eps, 1 mm)` of the detected contour ÷ touchable length.
    pub coverage: f64,
    /// Length of the `W1` polylines, metres.
    pub w1_length_m: f64,
    /// Length of the `W2` segments, metres.
    pub w2_length_m: f64,
    /// Contour length between the ends of the `W3` areas, metres.
    pub w3_length_m: f64,
    /// Part of the `W3` contour the oracle calls touchable, metres.
    pub false_w3_m: f64,
    /// Part of the `W3` contour within `max(eps, 1 mm)` of the planner's own `W1` (farther than
    /// twice that from the claim's ends, which are sensed points by construction): contour the
    /// planner claimed never touchable though it had touched it, metres. Zero from a planner
    /// that reads its own data. `None` in files from before it was recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub w3_over_traced_m: Option<f64>,
    /// Contour length between the ends of the areas left unknown, metres.
    pub unknown_left_m: f64,
    /// Largest distance from a detected `W1` point to the true surface, metres.
    pub shape_error_max_m: f64,
    /// Mean distance from the detected `W1` points to the true surface, metres.
    pub shape_error_mean_m: f64,
}

const SAMPLE_M: f64 = 5e-4;

fn polyline_length(p: &[Vec2]) -> f64 {
    p.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// The union of contour intervals `(lid, s0, s1)`: overlapping or touching intervals on one lid
/// become one, sorted by lid and start.
fn merge_intervals(mut v: Vec<(usize, f64, f64)>) -> Vec<(usize, f64, f64)> {
    v.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut out: Vec<(usize, f64, f64)> = Vec::with_capacity(v.len());
    for (k, s0, s1) in v {
        match out.last_mut() {
            Some(last) if last.0 == k && s0 <= last.2 => last.2 = last.2.max(s1),
            _ => out.push((k, s0, s1)),
        }
    }
    out
}

/// How near a detected point must come to the contour to cover it: `max(eps, 1 mm)`, metres.
pub(super) fn tolerance_m(world: &World) -> f64 {
    world.eps().max(1e-3)
}

/// The touchable contour as samples `(point, length it stands for)`: each lid's contour cut into
/// pieces of at most [`SAMPLE_M`], their midpoints, those the oracle calls touchable, lid by lid.
pub(super) fn touchable_samples(world: &World, touch: &Touchability) -> Vec<(Vec2, f64)> {
    let mut out = Vec::new();
    for (&l, lid) in world.lids().iter().zip(&touch.lids) {
        let c = world.lid_contour(l);
        let n = (c.length() / SAMPLE_M).ceil().max(1.0) as usize;
        let ds = c.length() / n as f64;
        for i in 0..n {
            let s = (i as f64 + 0.5) * ds;
            if !lid.is_untouchable_at(s) {
                out.push((c.point_at(s), ds));
            }
        }
    }
    out
}

/// Score `exp` on `world` against `touch` (computed for the probe the run used).
pub fn score(world: &World, touch: &Touchability, exp: &Exploration) -> Metrics {
    let tol = tolerance_m(world);
    let mut segs: Vec<Segment> = Vec::new();
    for line in &exp.w1 {
        for w in line.windows(2) {
            segs.push(Segment::new(w[0], w[1]));
        }
        if line.len() == 1 {
            segs.push(Segment::new(line[0], line[0]));
        }
    }
    let w1_segs = segs.len();
    for s in &exp.w2 {
        segs.push(Segment::new(s[0], s[1]));
    }
    let near = |p: Vec2| segs.iter().any(|s| s.distance_to(p) <= tol);
    let traced = |p: Vec2| segs[..w1_segs].iter().any(|s| s.distance_to(p) <= tol);
    let mut m = Metrics {
        contour_length_m: touch.contour_length_m(),
        touchable_length_m: touch.touchable_length_m(),
        ..Metrics::default()
    };
    let mut covered = 0.0;
    for (p, ds) in touchable_samples(world, touch) {
        if near(p) {
            covered += ds;
        }
    }
    let contours: Vec<Polyline> = world.lids().iter().map(|&l| world.lid_contour(l)).collect();
    m.coverage = if m.touchable_length_m > 0.0 {
        (covered / m.touchable_length_m).min(1.0)
    } else {
        1.0
    };
    m.w1_length_m = exp.w1.iter().map(|l| polyline_length(l)).sum();
    m.w2_length_m = exp.w2.iter().map(|s| (s[1] - s[0]).norm()).sum();
    m.detected_length_m = m.w1_length_m + m.w2_length_m;
    // Contour stretches claimed W3 or left unknown: between the projections of their ends.
    let stretch = |a: Vec2, b: Vec2| -> (usize, f64, f64) {
        let mut best = (0, 0.0, 0.0, f64::INFINITY);
        for (k, c) in contours.iter().enumerate() {
            let (sa, da) = c.project(a);
            let (sb, db) = c.project(b);
            if da + db < best.3 {
                best = (k, sa.min(sb), sa.max(sb), da + db);
            }
        }
        (best.0, best.1, best.2)
    };
    // Overlapping W3 areas claim one stretch once: the union of their intervals per lid.
    let claimed = merge_intervals(exp.w3.iter().map(|w| stretch(w[0], w[1])).collect());
    let claim_ends: Vec<Vec2> = exp.w3.iter().flat_map(|w| [w[0], w[1]]).collect();
    let mut over_traced = 0.0;
    for &(k, s0, s1) in &claimed {
        m.w3_length_m += s1 - s0;
        let lid = &touch.lids[k];
        let n = ((s1 - s0) / SAMPLE_M).ceil().max(1.0) as usize;
        let ds = (s1 - s0) / n as f64;
        let at = |i: usize| s0 + (i as f64 + 0.5) * ds;
        m.false_w3_m += (0..n).filter(|&i| !lid.is_untouchable_at(at(i))).count() as f64 * ds;
        over_traced += (0..n)
            .map(|i| contours[k].point_at(at(i)))
            .filter(|&p| claim_ends.iter().all(|e| (p - e).norm() > 2.0 * tol) && traced(p))
            .count() as f64
            * ds;
    }
    m.w3_over_traced_m = Some(over_traced);
    for a in &exp.unknown {
        let (_, s0, s1) = stretch(a.a, a.b);
        m.unknown_left_m += s1 - s0;
    }
    let (mut count, mut sum, mut worst) = (0usize, 0.0, 0.0f64);
    for line in &exp.w1 {
        for &p in line {
            let d = world.surface().project(p).1;
            count += 1;
            sum += d;
            worst = worst.max(d);
        }
    }
    m.shape_error_max_m = worst;
    m.shape_error_mean_m = if count > 0 { sum / count as f64 } else { 0.0 };
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::ProbeShape;
    use crate::oracle::{OracleConfig, touchability};

    fn v_groove() -> (World, Touchability, Polyline) {
        let w = World::from_toml_str(include_str!("../../worlds/v-groove.toml"), "v-groove.toml")
            .unwrap();
        let shape = ProbeShape {
            length_m: 0.2,
            radius_m: 0.001,
        };
        let t = touchability(&w, shape, &OracleConfig::default());
        let c = w.lid_contour(w.lids()[0]);
        (w, t, c)
    }

    #[test]
    fn overlapping_w3_areas_count_once() {
        let (w, t, c) = v_groove();
        let l = c.length();
        let (a, b, mid) = (
            c.point_at(0.2 * l),
            c.point_at(0.6 * l),
            c.point_at(0.4 * l),
        );
        let mut one = Exploration::empty();
        one.w3 = vec![[a, b]];
        let mut twice = Exploration::empty();
        twice.w3 = vec![[a, b], [b, a], [mid, b]];
        let m1 = score(&w, &t, &one);
        let m2 = score(&w, &t, &twice);
        assert!(
            (m1.w3_length_m - 0.4 * l).abs() < 1e-6,
            "{}",
            m1.w3_length_m
        );
        assert!((m2.w3_length_m - m1.w3_length_m).abs() < 1e-9);
        assert!((m2.false_w3_m - m1.false_w3_m).abs() < 1e-9);
        // The v-groove is touchable everywhere: the whole claim is false.
        assert!(m1.false_w3_m > 0.39 * l, "{}", m1.false_w3_m);
    }

    #[test]
    fn a_w3_claim_over_traced_contour_is_counted_and_one_over_untouched_contour_is_not() {
        let (w, t, c) = v_groove();
        let l = c.length();
        let (a, b) = (c.point_at(0.2 * l), c.point_at(0.6 * l));
        // Traced up to the claim's ends only: nothing of the claim was touched.
        let mut e = Exploration::empty();
        e.w1 = vec![vec![c.point_at(0.0), a], vec![b, c.point_at(l)]];
        e.w3 = vec![[a, b]];
        let m = score(&w, &t, &e);
        assert_eq!(m.w3_over_traced_m, Some(0.0));
        assert!(m.false_w3_m > 0.39 * l);
        // A trace that ran through the middle of the claimed stretch: about that length.
        let traced: Vec<Vec2> = (30..=50)
            .map(|i| c.point_at(i as f64 / 100.0 * l))
            .collect();
        e.w1.push(traced);
        let m = score(&w, &t, &e);
        let tol = tolerance_m(&w);
        let over = m.w3_over_traced_m.unwrap();
        assert!(
            over > 0.2 * l && over < 0.2 * l + 2.0 * tol + 1e-3,
            "{over} of {}",
            0.2 * l
        );
    }

    #[test]
    fn disjoint_w3_areas_add_up() {
        let (w, t, c) = v_groove();
        let l = c.length();
        let mut e = Exploration::empty();
        e.w3 = vec![
            [c.point_at(0.1 * l), c.point_at(0.2 * l)],
            [c.point_at(0.5 * l), c.point_at(0.8 * l)],
        ];
        let m = score(&w, &t, &e);
        assert!((m.w3_length_m - 0.4 * l).abs() < 1e-6, "{}", m.w3_length_m);
    }
}
