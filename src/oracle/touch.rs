//! Per-point touchability and its integration along each lid's contour.

use crate::geometry::{
    AngleSet, ProbeShape, Segment, Vec2, angle_of, cross, point_in_convex_polygon, wrap_pi,
};
use crate::world::{Lid, World};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// Resolution of the oracle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OracleConfig {
    /// Largest gap between status samples along an edge, metres.
    pub spacing_m: f64,
    /// Status changes are located to within this arc length, metres.
    pub bisect_tol_m: f64,
    /// Normals sampled across the normal cone of a convex vertex (`r > 0` only).
    pub vertex_normals: usize,
}

impl Default for OracleConfig {
    /// ```
    /// let c = pullsense::oracle::OracleConfig::default();
    /// assert_eq!((c.spacing_m, c.bisect_tol_m, c.vertex_normals), (2.5e-4, 1e-7, 9));
    /// ```
    fn default() -> Self {
        OracleConfig {
            spacing_m: 2.5e-4,
            bisect_tol_m: 1e-7,
            vertex_normals: 9,
        }
    }
}

/// The oracle's answer for one lid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LidTouchability {
    /// Index of `A0`.
    pub a: usize,
    /// Index of `B0`.
    pub b: usize,
    /// Length of the unknown contour `C(A0, B0)`, metres.
    pub contour_length_m: f64,
    /// Touchable part of it, metres.
    pub touchable_length_m: f64,
    /// Never-touchable intervals `[s0, s1]` in arc length from `A0`, metres.
    pub untouchable: Vec<[f64; 2]>,
}

impl LidTouchability {
    /// Whether arc length `s` (from `A0`) lies in a never-touchable interval.
    pub fn is_untouchable_at(&self, s: f64) -> bool {
        self.untouchable.iter().any(|iv| iv[0] <= s && s <= iv[1])
    }
}

/// The oracle's answer for a world and probe.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Touchability {
    /// The probe it was computed for.
    pub probe: ProbeShape,
    /// One entry per lid, in the world's order.
    pub lids: Vec<LidTouchability>,
}

impl Touchability {
    /// Total unknown contour length, metres.
    pub fn contour_length_m(&self) -> f64 {
        self.lids.iter().map(|l| l.contour_length_m).sum()
    }
    /// Total touchable length, metres.
    pub fn touchable_length_m(&self) -> f64 {
        self.lids.iter().map(|l| l.touchable_length_m).sum()
    }
}

/// Touchability of every lid of `world` for `probe`.
pub fn touchability(world: &World, probe: ProbeShape, cfg: &OracleConfig) -> Touchability {
    let ctx = Context::new(world, probe, cfg);
    let lids = world.lids().iter().map(|&lid| ctx.lid(lid)).collect();
    Touchability { probe, lids }
}

/// Whether the point at parameter `t` of surface edge `edge` is touchable (`t = 0` or `1` is the
/// vertex itself).
pub fn is_touchable(world: &World, probe: ProbeShape, edge: usize, t: f64) -> bool {
    Context::new(world, probe, &OracleConfig::default()).point(edge, t)
}

struct Context<'a> {
    world: &'a World,
    edges: Vec<Segment>,
    probe: ProbeShape,
    cfg: OracleConfig,
}

impl<'a> Context<'a> {
    fn new(world: &'a World, probe: ProbeShape, cfg: &OracleConfig) -> Self {
        Context {
            world,
            edges: world.solid_edges().collect(),
            probe,
            cfg: *cfg,
        }
    }

    fn lid(&self, lid: Lid) -> LidTouchability {
        let pts = self.world.surface().points();
        let mut s_at = 0.0;
        let mut bad: Vec<[f64; 2]> = Vec::new();
        let mut push = |s0: f64, s1: f64| {
            if s1 <= s0 {
                return;
            }
            match bad.last_mut() {
                Some(last) if s0 - last[1] <= 1e-9 => last[1] = s1,
                _ => bad.push([s0, s1]),
            }
        };
        for e in lid.a..lid.b {
            let len = (pts[e + 1] - pts[e]).norm();
            let m = ((len / self.cfg.spacing_m).ceil() as usize).max(2) + 2;
            // Interior samples, plus one within `bisect_tol_m` of each end so that the small
            // gap a round probe leaves at every concave vertex is always found.
            let edge_t = (self.cfg.bisect_tol_m / len).min(0.25 / m as f64);
            let tt = |k: usize| match k {
                0 => edge_t,
                _ if k == m - 1 => 1.0 - edge_t,
                _ => (k as f64 - 0.5) / (m - 2) as f64,
            };
            let status: Vec<bool> = (0..m).map(|k| self.point(e, tt(k))).collect();
            let mut start = if status[0] { None } else { Some(0.0) };
            for k in 1..m {
                if status[k] != status[k - 1] {
                    let t = self.bisect(e, tt(k - 1), tt(k), status[k - 1], len);
                    if status[k] {
                        push(s_at + start.take().unwrap_or(0.0) * len, s_at + t * len);
                    } else {
                        start = Some(t);
                    }
                }
            }
            if let Some(t0) = start {
                push(s_at + t0 * len, s_at + len);
            }
            s_at += len;
        }
        let untouchable: f64 = bad.iter().map(|iv| iv[1] - iv[0]).sum();
        LidTouchability {
            a: lid.a,
            b: lid.b,
            contour_length_m: s_at,
            touchable_length_m: (s_at - untouchable).max(0.0),
            untouchable: bad,
        }
    }

    fn bisect(&self, e: usize, mut lo: f64, mut hi: f64, lo_status: bool, len: f64) -> f64 {
        while (hi - lo) * len > self.cfg.bisect_tol_m {
            let mid = 0.5 * (lo + hi);
            if self.point(e, mid) == lo_status {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// Status of the point at parameter `t` on surface edge `e`.
    fn point(&self, e: usize, t: f64) -> bool {
        let pts = self.world.surface().points();
        let n = pts.len();
        let (p, vertex) = if t <= 0.0 {
            (pts[e], Some(e))
        } else if t >= 1.0 {
            (pts[e + 1], Some(e + 1))
        } else {
            (pts[e] + (pts[e + 1] - pts[e]) * t, None)
        };
        // Directions of the surface on either side of `p`: incoming `u1`, outgoing `u2`.
        let (u1, u2) = match vertex {
            None => {
                let u = (pts[e + 1] - pts[e]).normalize();
                (u, u)
            }
            Some(v) => {
                let m = self.world.solid().len();
                let prev = if v == 0 {
                    self.world.solid()[m - 1]
                } else {
                    pts[v - 1]
                };
                let next = if v + 1 == n {
                    self.world.solid()[n]
                } else {
                    pts[v + 1]
                };
                ((pts[v] - prev).normalize(), (next - pts[v]).normalize())
            }
        };
        if self.probe.radius_m <= 0.0 {
            // Free wedge from the outgoing edge counter-clockwise round to the incoming one.
            let wedge = AngleSet::between(angle_of(u2), angle_of(-u1));
            let blocked: Vec<AngleSet> = self
                .edges
                .iter()
                .filter(|s| {
                    let d = s.distance_to(p);
                    d > 1e-12 && d < self.probe.length_m
                })
                .map(|s| subtended(p, s))
                .collect();
            let free = wedge.intersect(&AngleSet::union_all(&blocked).complement());
            return self.reaches_out(p, self.probe.length_m, &free);
        }
        let r = self.probe.radius_m;
        let normals: Vec<Vec2> = {
            let n1 = Vec2::new(-u1.y, u1.x);
            let n2 = Vec2::new(-u2.y, u2.x);
            let turn = cross(u1, u2);
            if vertex.is_none() || (turn.abs() < 1e-12 && u1.dot(&u2) > 0.0) {
                vec![n2]
            } else if turn > 0.0 {
                // Reflex from the free side (a concave corner): no ball touches the vertex alone.
                return false;
            } else {
                let a1 = angle_of(n1);
                let sweep = wrap_pi(angle_of(n2) - a1);
                let k = self.cfg.vertex_normals.max(2);
                (0..k)
                    .map(|i| crate::geometry::unit(a1 + sweep * i as f64 / (k - 1) as f64))
                    .collect()
            }
        };
        let axis = self.probe.length_m - r;
        normals.into_iter().any(|nrm| {
            let c = p + nrm * r;
            if self
                .edges
                .iter()
                .any(|s| s.distance_to(c) < r * (1.0 - 1e-9))
            {
                return false;
            }
            let blocked: Vec<AngleSet> = self
                .edges
                .iter()
                .filter(|s| s.distance_to(c) < axis + r)
                .map(|s| grown_subtended(c, s, r))
                .collect();
            let free = AngleSet::union_all(&blocked).complement();
            self.reaches_out(c, axis, &free)
        })
    }

    /// Whether some direction in `free` puts the joint, at distance `len` from `o`, outside the hull.
    fn reaches_out(&self, o: Vec2, len: f64, free: &AngleSet) -> bool {
        if free.is_empty() || len <= 0.0 {
            return false;
        }
        let hull = self.world.hull();
        let h = hull.len();
        let mut cuts: Vec<f64> = Vec::new();
        for i in 0..h {
            let (a, b) = (hull[i], hull[(i + 1) % h]);
            let d = b - a;
            let f = a - o;
            let (qa, qb, qc) = (d.dot(&d), 2.0 * f.dot(&d), f.dot(&f) - len * len);
            let disc = qb * qb - 4.0 * qa * qc;
            if disc < 0.0 || qa == 0.0 {
                continue;
            }
            for sgn in [-1.0, 1.0] {
                let t = (-qb + sgn * disc.sqrt()) / (2.0 * qa);
                if (0.0..=1.0).contains(&t) {
                    cuts.push(angle_of(a + d * t - o).rem_euclid(std::f64::consts::TAU));
                }
            }
        }
        let outside =
            |ang: f64| !point_in_convex_polygon(hull, o + crate::geometry::unit(ang) * len, -1e-12);
        let reach = if cuts.is_empty() {
            if outside(0.0) {
                AngleSet::full()
            } else {
                AngleSet::empty()
            }
        } else {
            cuts.sort_by(f64::total_cmp);
            let k = cuts.len();
            let arcs: Vec<AngleSet> = (0..k)
                .filter_map(|i| {
                    let (lo, hi) = (
                        cuts[i],
                        if i + 1 < k {
                            cuts[i + 1]
                        } else {
                            cuts[0] + std::f64::consts::TAU
                        },
                    );
                    outside(0.5 * (lo + hi)).then(|| AngleSet::arc(lo, hi - lo))
                })
                .collect();
            AngleSet::union_all(&arcs)
        };
        free.intersect(&reach).measure() > 1e-9
    }
}

/// The arc of directions from `o` that hit segment `s` (`o` not on it).
fn subtended(o: Vec2, s: &Segment) -> AngleSet {
    let (a, b) = (angle_of(s.a - o), angle_of(s.b - o));
    let d = wrap_pi(b - a);
    if d >= 0.0 {
        AngleSet::arc(a, d)
    } else {
        AngleSet::arc(b, -d)
    }
}

/// The arc of directions of a ray from `o` that passes within `r` of segment `s`.
fn grown_subtended(o: Vec2, s: &Segment, r: f64) -> AngleSet {
    let q = s.closest_point(o);
    let dist = (q - o).norm();
    let towards = angle_of(q - o);
    if dist <= r * (1.0 + 1e-7) {
        // `o` is on the grown segment's boundary: every direction into it is blocked.
        return AngleSet::arc(towards - FRAC_PI_2, PI);
    }
    let mut lo: f64 = 0.0;
    let mut hi: f64 = 0.0;
    let mut widen = |centre: Vec2, half: f64| {
        let a = wrap_pi(angle_of(centre - o) - towards);
        lo = lo.min(a - half);
        hi = hi.max(a + half);
    };
    for end in [s.a, s.b] {
        let de = (end - o).norm();
        widen(end, (r / de).min(1.0).asin());
    }
    widen(q, (r / dist).min(1.0).asin());
    AngleSet::arc(towards + lo, hi - lo)
}
