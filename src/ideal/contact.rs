//! Exact first contacts of a segment probe that turns about its end joint or slides.

use crate::geometry::{Segment, Vec2, angle_of, cross, point_in_polygon, unit};
use crate::probe::Face;
use std::f64::consts::TAU;

/// A contact between the probe segment and the environment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Distance from the end joint along the probe, metres.
    pub s_m: f64,
    /// The face touched.
    pub face: Face,
}

/// The environment as the ideal backend sees it: the solid polygon and its edges.
#[derive(Debug, Clone)]
pub struct Solid {
    poly: Vec<Vec2>,
    edges: Vec<Segment>,
    /// The polygon's bounding box, grown by `TOUCH_M`: a probe wholly outside it is free.
    lo: Vec2,
    hi: Vec2,
}

/// Contacts within this distance of the tip are tip contacts, metres.
pub const TIP_ZONE_M: f64 = 1e-4;

/// Distances closer than this count as touching, metres.
pub const TOUCH_M: f64 = 1e-7;

impl Solid {
    /// The solid polygon (closed).
    pub fn new(poly: &[Vec2]) -> Solid {
        let n = poly.len();
        let edges = (0..n)
            .map(|i| Segment::new(poly[i], poly[(i + 1) % n]))
            .collect();
        let grow = Vec2::new(TOUCH_M, TOUCH_M) * 2.0;
        let lo = poly
            .iter()
            .fold(Vec2::repeat(f64::INFINITY), |m, p| m.inf(p))
            - grow;
        let hi = poly
            .iter()
            .fold(Vec2::repeat(f64::NEG_INFINITY), |m, p| m.sup(p))
            + grow;
        Solid {
            poly: poly.to_vec(),
            edges,
            lo,
            hi,
        }
    }

    /// Whether the segment `a → b` lies wholly outside the (grown) bounding box.
    fn clear_of_box(&self, a: Vec2, b: Vec2) -> bool {
        a.x.max(b.x) < self.lo.x
            || a.x.min(b.x) > self.hi.x
            || a.y.max(b.y) < self.lo.y
            || a.y.min(b.y) > self.hi.y
    }

    /// Whether the segment `a → b` enters the solid's interior (touching is not entering).
    pub fn penetrates(&self, a: Vec2, b: Vec2) -> bool {
        if self.clear_of_box(a, b) {
            return false;
        }
        let probe = Segment::new(a, b);
        let inside = |p: Vec2| {
            point_in_polygon(&self.poly, p) && self.edges.iter().all(|e| e.distance_to(p) > TOUCH_M)
        };
        if inside(b) || inside(probe.at(0.5)) {
            return true;
        }
        // A proper crossing of any edge, or a touching point at which the probe dips inside.
        for e in &self.edges {
            if proper_cross(probe, *e) {
                return true;
            }
        }
        // Probe points just beside each vertex it passes through.
        let d = b - a;
        let len = d.norm();
        for &v in &self.poly {
            let t = (v - a).dot(&d) / (len * len);
            if t > 0.0 && t < 1.0 && probe.distance_to(v) <= TOUCH_M {
                for dt in [-1e-6, 1e-6] {
                    let p = probe.at((t + dt / len).clamp(0.0, 1.0));
                    if inside(p) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// The contacts of the segment `joint → tip` (points of the environment within [`TOUCH_M`]).
    pub fn contacts(&self, joint: Vec2, tip: Vec2) -> Vec<Hit> {
        if self.clear_of_box(joint, tip) {
            return Vec::new();
        }
        let probe = Segment::new(joint, tip);
        let d = tip - joint;
        let len = d.norm();
        let mut hits: Vec<Hit> = Vec::new();
        let mut push = |s: f64, face: Face| {
            if !hits
                .iter()
                .any(|h| h.face == face && (h.s_m - s).abs() < 1e-6)
            {
                hits.push(Hit { s_m: s, face });
            }
        };
        for e in &self.edges {
            if e.distance_to(tip) <= TOUCH_M {
                push(len, Face::Tip);
            }
        }
        for &v in &self.poly {
            if probe.distance_to(v) <= TOUCH_M {
                let s = (v - joint).dot(&d) / len;
                // A vertex this close to the tip is the tip's own contact, not the side's.
                if s < len - TIP_ZONE_M {
                    push(
                        s,
                        if cross(d, v - joint) >= 0.0 {
                            Face::Left
                        } else {
                            Face::Right
                        },
                    );
                }
            }
        }
        hits
    }

    /// The smallest turn in `sense` (+1 counter-clockwise) by which the probe of length `len` at
    /// `angle` about `joint` first touches the environment, up to `max` radians, ignoring touches
    /// closer than `min` (the contact it starts from).
    pub fn first_turn_hit(
        &self,
        joint: Vec2,
        angle: f64,
        len: f64,
        sense: f64,
        min: f64,
        max: f64,
    ) -> Option<f64> {
        let mut best: Option<f64> = None;
        let mut consider = |dir: Vec2| {
            let delta = ((angle_of(dir) - angle) * sense).rem_euclid(TAU);
            if delta > min && delta <= max && best.is_none_or(|b| delta < b) {
                best = Some(delta);
            }
        };
        for e in &self.edges {
            // The tip's circle meets the edge.
            let dd = e.b - e.a;
            let f = e.a - joint;
            let (qa, qb, qc) = (dd.dot(&dd), 2.0 * f.dot(&dd), f.dot(&f) - len * len);
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 && qa > 0.0 {
                for sg in [-1.0, 1.0] {
                    let t = (-qb + sg * disc.sqrt()) / (2.0 * qa);
                    if (0.0..=1.0).contains(&t) {
                        consider(e.a + dd * t - joint);
                    }
                }
            }
        }
        for &v in &self.poly {
            // A vertex within reach meets the probe's side.
            let r = (v - joint).norm();
            if r < len && r > 0.0 {
                consider(v - joint);
            }
        }
        best
    }

    /// The distance the probe `joint → tip` slides along unit `dir` before it first touches the
    /// environment, up to `max`, ignoring touches closer than `min`.
    pub fn first_slide_hit(
        &self,
        joint: Vec2,
        tip: Vec2,
        dir: Vec2,
        min: f64,
        max: f64,
    ) -> Option<f64> {
        let mut best: Option<f64> = None;
        let mut consider = |d: f64| {
            if d > min && d <= max && best.is_none_or(|b| d < b) {
                best = Some(d);
            }
        };
        for e in &self.edges {
            for p in [tip, joint] {
                if let Some(d) = e.ray_hit(p, dir, 0.0) {
                    consider(d);
                }
            }
        }
        let probe = Segment::new(joint, tip);
        for &v in &self.poly {
            if let Some(d) = probe.ray_hit(v, -dir, 0.0) {
                consider(d);
            }
        }
        best
    }

    /// Whether the straight move of the probe from one pose to another stays out of the solid
    /// (checked at `steps` intermediate poses).
    pub fn path_is_free(&self, from: (Vec2, f64), to: (Vec2, f64), len: f64, steps: usize) -> bool {
        let da = crate::geometry::wrap_pi(to.1 - from.1);
        (0..=steps).all(|i| {
            let f = i as f64 / steps as f64;
            let j = from.0 + (to.0 - from.0) * f;
            let a = from.1 + da * f;
            // The start may touch (moving off a contact is free); nothing after it may.
            !self.penetrates(j, j + unit(a) * len)
                && (i == 0 || self.contacts(j, j + unit(a) * len).is_empty())
        })
    }
}

/// Whether two segments cross at a single point interior to both.
fn proper_cross(p: Segment, q: Segment) -> bool {
    let o = |a: Vec2, b: Vec2, c: Vec2| cross(b - a, c - a);
    let (d1, d2) = (o(p.a, p.b, q.a), o(p.a, p.b, q.b));
    let (d3, d4) = (o(q.a, q.b, p.a), o(q.a, q.b, p.b));
    let eps = 1e-15;
    ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps))
        && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps))
}
