//! [`SensedCoverage`]: how much of the touchable contour the probe's tactile sensors have
//! reported a contact near, kept up to date point by point (the reward of a stepped episode).

use crate::geometry::Vec2;
use crate::oracle::Touchability;
use crate::world::World;
use std::collections::HashMap;

/// Spacing of the contour samples, metres (the scores' spacing).
const SAMPLE_M: f64 = 5e-4;

/// The touchable contour, sampled, and which samples a sensed contact has come within the
/// scores' tolerance `max(eps, 1 mm)` of.
#[derive(Debug, Clone)]
pub struct SensedCoverage {
    points: Vec<Vec2>,
    length_m: Vec<f64>,
    covered: Vec<bool>,
    grid: HashMap<(i64, i64), Vec<u32>>,
    tol_m: f64,
    touchable_m: f64,
    covered_m: f64,
}

impl SensedCoverage {
    /// The touchable samples of `world`'s lid contours under `touch`, none covered yet.
    pub fn new(world: &World, touch: &Touchability) -> SensedCoverage {
        let tol_m = world.eps().max(1e-3);
        let mut out = SensedCoverage {
            points: Vec::new(),
            length_m: Vec::new(),
            covered: Vec::new(),
            grid: HashMap::new(),
            tol_m,
            touchable_m: touch.touchable_length_m(),
            covered_m: 0.0,
        };
        for (lid, t) in world.lids().iter().zip(&touch.lids) {
            let c = world.lid_contour(*lid);
            let n = (c.length() / SAMPLE_M).ceil().max(1.0) as usize;
            let ds = c.length() / n as f64;
            for i in 0..n {
                let s = (i as f64 + 0.5) * ds;
                if t.is_untouchable_at(s) {
                    continue;
                }
                let p = c.point_at(s);
                let k = out.points.len() as u32;
                out.grid.entry(out.cell(p)).or_default().push(k);
                out.points.push(p);
                out.length_m.push(ds);
                out.covered.push(false);
            }
        }
        out
    }

    fn cell(&self, p: Vec2) -> (i64, i64) {
        (
            (p.x / self.tol_m).floor() as i64,
            (p.y / self.tol_m).floor() as i64,
        )
    }

    /// A contact sensed at `p`: the touchable length it newly covers, metres.
    pub fn mark(&mut self, p: Vec2) -> f64 {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return 0.0;
        }
        let (cx, cy) = self.cell(p);
        let mut gained = 0.0;
        for dx in -1..=1 {
            for dy in -1..=1 {
                let Some(ks) = self.grid.get(&(cx + dx, cy + dy)) else {
                    continue;
                };
                for &k in ks {
                    let k = k as usize;
                    if !self.covered[k] && (self.points[k] - p).norm() <= self.tol_m {
                        self.covered[k] = true;
                        gained += self.length_m[k];
                    }
                }
            }
        }
        self.covered_m += gained;
        gained
    }

    /// Touchable length covered so far, metres.
    pub fn covered_m(&self) -> f64 {
        self.covered_m
    }

    /// The oracle's touchable length, metres.
    pub fn touchable_m(&self) -> f64 {
        self.touchable_m
    }

    /// Covered ÷ touchable (1 when nothing is touchable).
    pub fn fraction(&self) -> f64 {
        if self.touchable_m > 0.0 {
            (self.covered_m / self.touchable_m).min(1.0)
        } else {
            1.0
        }
    }
}
