//! Seeded random concave worlds (`pits`, `undercut`, `mixed`, and the held-out `slots` and
//! `shelves`), byte-identical on every machine.
//!
//! Randomness comes from `ChaCha8Rng` seeded with the world seed; trigonometry goes through the
//! pure-Rust `libm`, and coordinates are rounded to 1 µm, so a seed and family give the same
//! file everywhere.
//!
//! Ranges (metres), see [`Family`]:
//! - `pits`: one pit (70%) or two pits (30%) separated by a plateau; each pit 0.06–0.5 m wide
//!   (0.06–0.26 m when there are two) and 0.02–0.2 m deep (at most 0.8 × width); the floor is a
//!   height field with 0–3 hills, so 1–4 local concave points; shoulders 0.05–0.15 m, level with
//!   the lid or dropping up to 0.03 m; the whole world tilted by up to ±0.15 (slope).
//! - `undercut`: one of a lipped pit (overhang 0.015–0.08 m on one or both sides), a side pocket
//!   at the bottom of a shaft (0.02–0.1 m deep), or a bent slot (0.014–0.04 m wide, bent 60–110°
//!   to a blind end); opening 0.03–0.3 m, depth 0.04–0.22 m.
//! - `mixed`: each seed picks `pits` or `undercut` with equal probability.
//! - `slots` (held out: no planner rule was tuned on it): a narrow straight slot (0.012–0.03 m
//!   wide, 0.04–0.15 m long, tilted up to ±45° from vertical, 50%) or a slot bent 30–120° to a
//!   blind end (tilted up to ±40°).
//! - `shelves` (held out): a pit 0.1–0.3 m wide and 0.06–0.2 m deep whose walls carry 0–2
//!   features each, at least 0.03 m apart in depth: ledges (the wall steps 0.01–0.04 m inwards)
//!   and shelves (a plate 0.008–0.02 m thick sticking 0.01–0.04 m into the pit, with an
//!   undercut beneath it); at least one feature per world.

use super::{DEFAULT_EPS, World, WorldFile};
use crate::geometry::{Vec2, v2};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A family of random worlds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Family {
    /// Height-field pits and hills: every point touchable from above.
    Pits,
    /// Overhangs, side pockets and bent slots: some surface never touchable.
    Undercut,
    /// Either, chosen per seed.
    #[default]
    Mixed,
    /// Narrow slanted and bent slots (held out from the planner's development).
    Slots,
    /// Pits with ledges and overhanging shelves on their walls (held out).
    Shelves,
}

impl Family {
    /// The family's name as written on the command line and in world names.
    pub fn name(self) -> &'static str {
        match self {
            Family::Pits => "pits",
            Family::Undercut => "undercut",
            Family::Mixed => "mixed",
            Family::Slots => "slots",
            Family::Shelves => "shelves",
        }
    }
}

impl std::str::FromStr for Family {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "pits" => Ok(Family::Pits),
            "undercut" => Ok(Family::Undercut),
            "mixed" => Ok(Family::Mixed),
            "slots" => Ok(Family::Slots),
            "shelves" => Ok(Family::Shelves),
            _ => Err(format!(
                "unknown family `{s}` (expected pits, undercut, mixed, slots or shelves)"
            )),
        }
    }
}

/// The random world of `family` for `seed`, as a file. It always validates.
pub fn generate(seed: u64, family: Family) -> WorldFile {
    // Each attempt uses its own stream; an invalid draw (rare) moves to the next one.
    for attempt in 0..64u64 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(attempt);
        let fam = match family {
            Family::Mixed => {
                if rng.random_bool(0.5) {
                    Family::Pits
                } else {
                    Family::Undercut
                }
            }
            f => f,
        };
        let (surface, kind) = match fam {
            Family::Pits => pits(&mut rng),
            Family::Slots => slots(&mut rng),
            Family::Shelves => shelves(&mut rng),
            Family::Undercut | Family::Mixed => undercut(&mut rng),
        };
        let file = WorldFile {
            format: 1,
            name: format!("random-{}-{seed}", family.name()),
            description: Some(format!("Random {} world, seed {seed}: {kind}.", fam.name())),
            eps: Some(DEFAULT_EPS),
            surface: surface
                .iter()
                .map(|p| vec![round_um(p.x), round_um(p.y)])
                .collect(),
            unknown: None,
        };
        if World::from_file(&file).is_ok() {
            return file;
        }
    }
    unreachable!("64 attempts of seed {seed} gave no valid world")
}

fn round_um(x: f64) -> f64 {
    let r = libm::round(x * 1e6) / 1e6;
    if r == 0.0 { 0.0 } else { r }
}

fn range(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

/// A height-field pit from `x0` of width `w` and depth `d` with 0–3 hills; returns the interior
/// points (the rims at `(x0, 0)` and `(x0 + w, 0)` are not included).
fn pit_floor(rng: &mut ChaCha8Rng, x0: f64, w: f64, d: f64) -> (Vec<Vec2>, usize) {
    let steep = range(rng, 0.35, 1.4);
    let hills = rng.random_range(0..=3usize);
    let mut bumps = Vec::new();
    let mut total = 0.0;
    for _ in 0..hills {
        let a = range(rng, 0.2, 0.7);
        if total + a > 0.85 {
            break;
        }
        total += a;
        bumps.push((a, range(rng, 0.15, 0.85), range(rng, 0.05, 0.2)));
    }
    let g = |t: f64| {
        let base = libm::pow(libm::sin(PI * t), steep);
        let hill: f64 = bumps
            .iter()
            .map(|&(a, c, s)| a * libm::exp(-((t - c) / s).powi(2)))
            .sum();
        base * (1.0 - hill)
    };
    let n = ((w / 0.006) as usize).clamp(12, 120);
    let gmax = (1..n).map(|i| g(i as f64 / n as f64)).fold(0.0, f64::max);
    let pts = (1..n).map(|i| {
        let t = i as f64 / n as f64;
        v2(x0 + w * t, -d * g(t) / gmax)
    });
    (pts.collect(), bumps.len())
}

fn shoulder(rng: &mut ChaCha8Rng) -> (f64, f64) {
    let len = range(rng, 0.05, 0.15);
    let drop = if rng.random_bool(0.3) {
        0.0
    } else {
        range(rng, 0.005, 0.03)
    };
    (len, drop)
}

fn pits(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, String) {
    let two = rng.random_bool(0.3);
    let (wmax, count) = if two { (0.26, 2) } else { (0.5, 1) };
    let (sl, dl) = shoulder(rng);
    let mut pts = vec![v2(-sl, -dl), v2(0.0, 0.0)];
    let mut x = 0.0;
    let mut minima = 0;
    for k in 0..count {
        let w = range(rng, 0.06, wmax);
        let d = range(rng, 0.02, 0.2).min(0.8 * w);
        let (floor, hills) = pit_floor(rng, x, w, d);
        minima += hills + 1;
        pts.extend(floor);
        x += w;
        pts.push(v2(x, 0.0));
        if k + 1 < count {
            x += range(rng, 0.03, 0.12);
            pts.push(v2(x, 0.0));
        }
    }
    let (sr, dr) = shoulder(rng);
    pts.push(v2(x + sr, -dr));
    let tilt = range(rng, -0.15, 0.15);
    for p in &mut pts {
        p.y += tilt * p.x;
    }
    (
        pts,
        format!("{count} height-field pit(s), up to {minima} local concave points"),
    )
}

fn undercut(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, String) {
    let (sl, dl) = shoulder(rng);
    let (sr, dr) = shoulder(rng);
    let mirror = rng.random_bool(0.5);
    let (mut inner, kind) = match rng.random_range(0..3u32) {
        0 => lipped_pit(rng),
        1 => side_pocket(rng),
        _ => bent_slot(rng),
    };
    if mirror {
        // Mirror in x and walk the other way so the solid stays on the right.
        let w = inner.last().unwrap().x;
        inner = inner.iter().rev().map(|p| v2(w - p.x, p.y)).collect();
    }
    (
        between_shoulders(inner, (sl, dl), (sr, dr)),
        kind.to_string(),
    )
}

/// `inner` (from `(0, 0)` to `(w, 0)`) between a left and a right shoulder, each `(length,
/// drop)`.
fn between_shoulders(inner: Vec<Vec2>, left: (f64, f64), right: (f64, f64)) -> Vec<Vec2> {
    let w = inner.last().unwrap().x;
    let mut pts = vec![v2(-left.0, -left.1)];
    pts.extend(inner);
    pts.push(v2(w + right.0, -right.1));
    pts
}

/// Surface from `(0, 0)` to `(w, 0)` of a pit whose rims overhang its walls.
fn lipped_pit(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, &'static str) {
    let w = range(rng, 0.04, 0.3);
    let d = range(rng, 0.05, 0.22);
    let t_l = range(rng, 0.008, 0.03);
    let t_r = range(rng, 0.008, 0.03);
    let which = rng.random_range(0..3u32);
    let o_l = if which != 1 {
        range(rng, 0.015, 0.08)
    } else {
        0.0
    };
    let o_r = if which != 0 {
        range(rng, 0.015, 0.08)
    } else {
        0.0
    };
    let mut pts = vec![v2(0.0, 0.0)];
    if o_l > 0.0 {
        pts.push(v2(0.0, -t_l));
        pts.push(v2(-o_l, -t_l));
    }
    let x0 = -o_l;
    let x1 = w + o_r;
    let slant_l = range(rng, -0.3, 0.3) * (d - t_l);
    let slant_r = range(rng, -0.3, 0.3) * (d - t_r);
    let (fx0, fx1) = (x0 + slant_l.max(0.0), x1 - slant_r.max(0.0));
    pts.push(v2(fx0, -d));
    // A bumpy floor: a shallow height field between the wall feet.
    let fw = fx1 - fx0;
    let n = ((fw / 0.008) as usize).clamp(4, 60);
    let amp = range(rng, 0.0, 0.3) * d.min(0.5 * fw);
    let phase = range(rng, 0.0, 2.0 * PI);
    let waves = rng.random_range(1..=3u32) as f64;
    for i in 1..n {
        let t = i as f64 / n as f64;
        let bump = amp * libm::sin(PI * t) * (0.5 + 0.5 * libm::sin(2.0 * PI * waves * t + phase));
        pts.push(v2(fx0 + fw * t, -d + bump));
    }
    pts.push(v2(fx1, -d));
    if o_r > 0.0 {
        pts.push(v2(x1, -t_r));
        pts.push(v2(w, -t_r));
    }
    pts.push(v2(w, 0.0));
    (pts, "pit with overhanging lips")
}

/// Surface from `(0, 0)` to `(w, 0)` of a shaft whose bottom opens into a side pocket.
fn side_pocket(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, &'static str) {
    let w = range(rng, 0.03, 0.15);
    let d = range(rng, 0.05, 0.2);
    let hp = range(rng, 0.02, 0.5 * d).max(0.015);
    let e = range(rng, 0.03, 0.12);
    let pts = vec![
        v2(0.0, 0.0),
        v2(0.0, -d),
        v2(w + e, -d),
        v2(w + e, -d + hp),
        v2(w, -d + hp),
        v2(w, 0.0),
    ];
    (pts, "shaft with a side pocket")
}

/// The ranges of a bent slot.
struct SlotRanges {
    width_m: (f64, f64),
    tilt_deg: f64,
    bend_deg: (f64, f64),
}

/// Surface from `(0, 0)` to `(w, 0)` of a slot that bends sideways to a blind end.
fn bent_slot(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, &'static str) {
    bent_slot_in(
        rng,
        &SlotRanges {
            width_m: (0.014, 0.04),
            tilt_deg: 30.0,
            bend_deg: (60.0, 110.0),
        },
    )
}

fn bent_slot_in(rng: &mut ChaCha8Rng, r: &SlotRanges) -> (Vec<Vec2>, &'static str) {
    let ws = range(rng, r.width_m.0, r.width_m.1);
    let tilt = range(rng, -r.tilt_deg, r.tilt_deg).to_radians();
    let bend = range(rng, r.bend_deg.0, r.bend_deg.1).to_radians();
    let miter = 0.5 * ws * libm::tan(0.5 * bend);
    let l1 = range(rng, 0.05, 0.15).max(2.0 * miter + 0.02);
    let l2 = range(rng, 0.03, 0.1).max(2.0 * miter + 0.02);
    // Centre line: down from the opening at `tilt` from vertical, then bend towards +x.
    let dir = |a: f64| v2(libm::sin(a), -libm::cos(a));
    let d1 = dir(tilt);
    let d2 = dir(tilt + bend);
    let c0 = v2(0.5 * ws / libm::cos(tilt), 0.0);
    let c1 = c0 + d1 * l1;
    let c2 = c1 + d2 * l2;
    let left = |d: Vec2| v2(-d.y, d.x);
    let (n1, n2) = (left(d1), left(d2));
    // Miter point of an offset polyline at the bend.
    let join = |s: f64| {
        let m = (n1 + n2).normalize();
        c1 + m * (s * 0.5 * ws / m.dot(&n1))
    };
    let top = |s: f64| {
        // Where the offset line `c0 + s·n1·ws/2 + u·d1` meets y = 0.
        let p = c0 + n1 * (s * 0.5 * ws);
        p - d1 * (p.y / d1.y)
    };
    let pts = vec![
        top(-1.0),
        join(-1.0),
        c2 - n2 * (0.5 * ws),
        c2 + n2 * (0.5 * ws),
        join(1.0),
        top(1.0),
    ];
    let x0 = pts[0].x;
    let pts = pts
        .into_iter()
        .map(|p| v2(p.x - x0, p.y))
        .collect::<Vec<_>>();
    let w = pts[5].x;
    let mut out = pts;
    out[0] = v2(0.0, 0.0);
    out[5] = v2(w, 0.0);
    (out, "slot bent to a blind end")
}

/// A `slots` world: shoulders, and a straight slanted slot or a bent slot between them.
fn slots(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, String) {
    let (sl, dl) = shoulder(rng);
    let (sr, dr) = shoulder(rng);
    let (inner, kind) = if rng.random_bool(0.5) {
        straight_slot(rng)
    } else {
        bent_slot_in(
            rng,
            &SlotRanges {
                width_m: (0.012, 0.03),
                tilt_deg: 40.0,
                bend_deg: (30.0, 120.0),
            },
        )
    };
    (
        between_shoulders(inner, (sl, dl), (sr, dr)),
        kind.to_string(),
    )
}

/// Surface from `(0, 0)` to `(w, 0)` of a straight slot with a square blind end, tilted from
/// vertical.
fn straight_slot(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, &'static str) {
    let ws = range(rng, 0.012, 0.03);
    let tilt = range(rng, -45.0, 45.0).to_radians();
    let len = range(rng, 0.04, 0.15);
    let d = v2(libm::sin(tilt), -libm::cos(tilt));
    // The slot's walls are the lines through (0, 0) and (w, 0) along `d`, `w = ws / cos(tilt)`.
    let w = ws / libm::cos(tilt);
    let a = v2(0.0, 0.0);
    let b = v2(w, 0.0);
    // The blind end: both walls run `len` along `d` from the middle of the opening.
    let end = v2(0.5 * w, 0.0) + d * len;
    let foot = |p: Vec2| p + d * (end - p).dot(&d);
    (
        vec![a, foot(a), foot(b), b],
        "narrow slot slanted from vertical",
    )
}

/// A `shelves` world: a pit whose walls carry ledges and overhanging shelves.
fn shelves(rng: &mut ChaCha8Rng) -> (Vec<Vec2>, String) {
    let w = range(rng, 0.1, 0.3);
    let d = range(rng, 0.06, 0.2);
    let (sl, dl) = shoulder(rng);
    let (sr, dr) = shoulder(rng);
    let mut counts = (rng.random_range(0..=2usize), rng.random_range(0..=2usize));
    if counts == (0, 0) {
        counts.0 = 1;
    }
    let mut kinds = (0usize, 0usize);
    // One wall, walked downwards, with x measured into the pit from the wall's top.
    let mut wall = |rng: &mut ChaCha8Rng, count: usize| -> (Vec<Vec2>, f64) {
        let mut depths: Vec<f64> = Vec::new();
        for _ in 0..count {
            let y = range(rng, 0.15, 0.75) * d;
            if depths.iter().all(|&z| (z - y).abs() >= 0.03) {
                depths.push(y);
            }
        }
        depths.sort_by(f64::total_cmp);
        let mut x = 0.0;
        let mut pts = Vec::new();
        for y in depths {
            let p = range(rng, 0.01, 0.04).min(0.15 * w);
            pts.push(v2(x, -y));
            if rng.random_bool(0.5) {
                // A ledge: the wall steps inwards.
                kinds.0 += 1;
                x += p;
                pts.push(v2(x, -y));
            } else {
                // A shelf: a plate out into the pit, the wall going on beneath it.
                kinds.1 += 1;
                let t = range(rng, 0.008, 0.02).min(0.5 * (d - y));
                pts.push(v2(x + p, -y));
                pts.push(v2(x + p, -y - t));
                pts.push(v2(x, -y - t));
            }
        }
        pts.push(v2(x, -d));
        (pts, x)
    };
    let (left, _) = wall(rng, counts.0);
    let (right, _) = wall(rng, counts.1);
    let mut pts = vec![v2(-sl, -dl), v2(0.0, 0.0)];
    pts.extend(left);
    pts.extend(right.iter().rev().map(|p| v2(w - p.x, p.y)));
    pts.push(v2(w, 0.0));
    pts.push(v2(w + sr, -dr));
    (
        pts,
        format!("pit with {} ledge(s) and {} shelf(s)", kinds.0, kinds.1),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_bytes() {
        for fam in [
            Family::Pits,
            Family::Undercut,
            Family::Mixed,
            Family::Slots,
            Family::Shelves,
        ] {
            let a = generate(7, fam).to_toml_string();
            let b = generate(7, fam).to_toml_string();
            assert_eq!(a, b);
            assert_ne!(a, generate(8, fam).to_toml_string());
        }
    }
}
