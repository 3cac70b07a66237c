//! Where the arm stands and how long its links are, for a world.

use super::RigConfig;
use crate::geometry::{Vec2, v2};
use crate::probe::ArmGeometry;
use crate::world::World;

/// The automatic arm layout for a world and probe length `probe_m`:
///
/// - the work box `R` spans the lids' end points (the task's known input, never the hidden
///   contour), widened by `L/2` on each side, from `L/2` below the lowest lid end to `1.5·L`
///   above the highest (where the end joint works, in `F`);
/// - the shoulder stands above the middle of `R`, at least 0.1 m above its top and high enough
///   that `R`'s nearest point is at least a third as far as its farthest corner (distance `D`);
/// - both links have length `D / 1.8`, so the arm reaches every point of `R` at no more than 90%
///   extension and never folds its elbow past ~145° (away from both singularities).
///
/// `RigConfig::base_m` and `RigConfig::link_lengths_m` override either part.
pub fn arm_layout(world: &World, cfg: &RigConfig, probe_m: f64) -> ArmGeometry {
    let (mut lo, mut hi) = (
        v2(f64::INFINITY, f64::INFINITY),
        v2(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for &lid in world.lids() {
        let (a, b) = world.lid_points(lid);
        for p in [a, b] {
            lo = lo.inf(&p);
            hi = hi.sup(&p);
        }
    }
    let x0 = lo.x - 0.5 * probe_m;
    let x1 = hi.x + 0.5 * probe_m;
    let y0 = lo.y - 0.5 * probe_m;
    let y1 = hi.y + 1.5 * probe_m;
    let far_from = |base: Vec2| {
        [v2(x0, y0), v2(x1, y0), v2(x0, y1), v2(x1, y1)]
            .iter()
            .map(|c: &Vec2| (c - base).norm())
            .fold(0.0, f64::max)
    };
    let base = match cfg.base_m {
        Some(b) => v2(b[0], b[1]),
        None => {
            // Raise the shoulder until the nearest point of the box is at least a third of the
            // farthest: with links of D/1.8 the elbow then never folds past ~145°.
            let mut h: f64 = 0.1;
            for _ in 0..50 {
                h = h.max(far_from(v2(0.5 * (x0 + x1), y1 + h)) / 3.0);
            }
            v2(0.5 * (x0 + x1), y1 + h)
        }
    };
    let far = far_from(base);
    let [l1, l2] = cfg.link_lengths_m.unwrap_or([far / 1.8, far / 1.8]);
    ArmGeometry {
        base,
        link1_m: l1,
        link2_m: l2,
        probe_m,
        probe_radius_m: cfg.probe.radius_m,
    }
}
