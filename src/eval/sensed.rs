//! [`SensedCoverage`]: how much of the touchable contour the probe's tactile sensors have
//! reported a contact near, kept up to date point by point (the reward of a stepped episode).

use crate::geometry::Vec2;
use crate::oracle::Touchability;
use crate::world::World;

/// The touchable contour, sampled as the scores sample it, and which samples a sensed contact has come within the
/// scores' tolerance `max(eps, 1 mm)` of.
#[derive(Debug, Clone)]
pub struct SensedCoverage {
    points: Vec<Vec2>,
    length_m: Vec<f64>,
    covered: Vec<bool>,
    grid: Grid,
    tol_m: f64,
    touchable_m: f64,
    covered_m: f64,
}

impl SensedCoverage {
    /// The touchable samples of `world`'s lid contours under `touch`, none covered yet.
    pub fn new(world: &World, touch: &Touchability) -> SensedCoverage {
        let tol_m = super::metrics::tolerance_m(world);
        let (points, length_m): (Vec<Vec2>, Vec<f64>) =
            super::metrics::touchable_samples(world, touch)
                .into_iter()
                .unzip();
        SensedCoverage {
            grid: Grid::new(&points, tol_m),
            covered: vec![false; points.len()],
            points,
            length_m,
            tol_m,
            touchable_m: touch.touchable_length_m(),
            covered_m: 0.0,
        }
    }

    /// A contact sensed at `p`: the touchable length it newly covers, metres.
    pub fn mark(&mut self, p: Vec2) -> f64 {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return 0.0;
        }
        let Some((cx, cy)) = self.grid.cell(p) else {
            return 0.0;
        };
        let mut gained = 0.0;
        for x in cx.saturating_sub(1)..=(cx + 1).min(self.grid.nx - 1) {
            for y in cy.saturating_sub(1)..=(cy + 1).min(self.grid.ny - 1) {
                for &k in self.grid.items(x, y) {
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

/// The samples bucketed in square cells of the tolerance's size over their bounding box, so a
/// point's candidates are the samples of its cell and the eight around it.
#[derive(Debug, Clone)]
struct Grid {
    origin: Vec2,
    cell_m: f64,
    nx: usize,
    ny: usize,
    /// Cell `i`'s samples are `items[start[i]..start[i + 1]]`.
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    fn new(points: &[Vec2], cell_m: f64) -> Grid {
        let (mut lo, mut hi) = (Vec2::new(0.0, 0.0), Vec2::new(0.0, 0.0));
        if let Some(&p0) = points.first() {
            (lo, hi) = (p0, p0);
            for p in points {
                lo = lo.inf(p);
                hi = hi.sup(p);
            }
        }
        let nx = ((hi.x - lo.x) / cell_m).floor() as usize + 1;
        let ny = ((hi.y - lo.y) / cell_m).floor() as usize + 1;
        let mut g = Grid {
            origin: lo,
            cell_m,
            nx,
            ny,
            start: vec![0; nx * ny + 1],
            items: vec![0; points.len()],
        };
        let idx: Vec<usize> = points
            .iter()
            .map(|&p| g.cell(p).map_or(0, |(x, y)| x * ny + y))
            .collect();
        for &i in &idx {
            g.start[i + 1] += 1;
        }
        for i in 0..nx * ny {
            g.start[i + 1] += g.start[i];
        }
        let mut fill = g.start.clone();
        for (k, &i) in idx.iter().enumerate() {
            g.items[fill[i] as usize] = k as u32;
            fill[i] += 1;
        }
        g
    }

    /// The cell of `p`, if it is within one cell of the box.
    fn cell(&self, p: Vec2) -> Option<(usize, usize)> {
        let fx = ((p.x - self.origin.x) / self.cell_m).floor();
        let fy = ((p.y - self.origin.y) / self.cell_m).floor();
        let (nx, ny) = (self.nx as f64, self.ny as f64);
        if fx < -1.0 || fy < -1.0 || fx > nx || fy > ny {
            return None;
        }
        Some((
            fx.clamp(0.0, nx - 1.0) as usize,
            fy.clamp(0.0, ny - 1.0) as usize,
        ))
    }

    fn items(&self, x: usize, y: usize) -> &[u32] {
        let i = x * self.ny + y;
        &self.items[self.start[i] as usize..self.start[i + 1] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{ProbeShape, v2};
    use crate::oracle::{OracleConfig, touchability};

    #[test]
    fn a_point_covers_the_samples_within_the_tolerance_once() {
        let w =
            World::from_toml_str(include_str!("../../worlds/v-groove.toml"), "v-groove").unwrap();
        let shape = ProbeShape {
            length_m: 0.2,
            radius_m: 0.0,
        };
        let t = touchability(&w, shape, &OracleConfig::default());
        let mut c = SensedCoverage::new(&w, &t);
        assert_eq!(c.mark(v2(5.0, 5.0)), 0.0, "far from the contour: nothing");
        assert_eq!(c.covered_m(), 0.0);
        let apex = v2(0.0, -0.08);
        let got = c.mark(apex);
        let tol = w.eps().max(1e-3);
        assert!(got > 1.5 * tol && got < 2.0 * tol + 1e-3, "{got}");
        assert_eq!(c.mark(apex), 0.0, "the same point again: nothing new");
        // Walking the whole contour covers all of it.
        let contour = w.lid_contour(w.lids()[0]);
        let n = (contour.length() / 1e-4) as usize;
        for i in 0..=n {
            c.mark(contour.point_at(contour.length() * i as f64 / n as f64));
        }
        assert!((c.fraction() - 1.0).abs() < 1e-9, "{}", c.fraction());
    }
}
