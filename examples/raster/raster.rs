//! Raster probing: a simple exploration strategy that is not the paper's, written against the
//! public [`Planner`] trait. For each lid it inserts the probe along a grid of parallel lines
//! across the lid (straight in, and tilted both ways to reach walls), registers each touch, and
//! joins touches of neighbouring lines into `W1` polylines where they lie close enough to be one
//! stretch of surface. It claims nothing as never touchable and never traces, so it is a
//! baseline for what sensing by insertions alone finds.

use pullsense::geometry::{Vec2, v2};
use pullsense::planner::{Exploration, Planner, Setup};
use pullsense::probe::{Insertion, MotionEnd, Probe};

/// The raster's settings.
#[derive(Debug, Clone)]
pub struct Raster {
    /// Distance between neighbouring lines along the lid, in multiples of the world's `eps`.
    pub spacing_eps: f64,
    /// The line families' tilts from the lid's inward normal, degrees (0: straight in).
    pub tilts_deg: Vec<f64>,
    /// Two touches of neighbouring lines join into one `W1` stretch when they are at most this
    /// many line spacings apart (farther: a wall or a step lies between them, unseen).
    pub join_spacings: f64,
}

impl Default for Raster {
    fn default() -> Self {
        Raster {
            spacing_eps: 2.0,
            tilts_deg: vec![0.0, -35.0, 35.0],
            join_spacings: 2.0,
        }
    }
}

fn rotate(v: Vec2, rad: f64) -> Vec2 {
    let (s, c) = rad.sin_cos();
    v2(c * v.x - s * v.y, s * v.x + c * v.y)
}

impl Planner for Raster {
    fn name(&self) -> &str {
        "raster"
    }

    fn explore(&self, probe: &mut dyn Probe, setup: &Setup<'_>) -> Exploration {
        let mut out = Exploration::empty();
        let probe_m = setup.arm.probe_m;
        let clearance = setup.config.approach_clearance_m;
        let spacing = (self.spacing_eps * setup.eps).max(1e-4);
        for &(a, b) in setup.lids {
            let width = (b - a).norm();
            let along = (b - a) / width;
            // The solid is on the right of A0 → B0: the unknown contour lies that way.
            let inward = v2(along.y, -along.x);
            let lines = ((width / spacing).floor() as usize).max(1);
            for &tilt in &self.tilts_deg {
                let t = rotate(inward, tilt.to_radians());
                let angle = t.y.atan2(t.x);
                let mut stretch: Vec<Vec2> = Vec::new();
                for i in 0..lines {
                    let on_lid = a + along * ((i as f64 + 0.5) * width / lines as f64);
                    // The tip starts `clearance` outside the lid, on the line.
                    let joint = on_lid - t * (probe_m + clearance);
                    let went = probe.move_free(0.0, joint, angle);
                    if went.end != MotionEnd::Limit && went.end != MotionEnd::Contact {
                        continue;
                    }
                    let reach = 2.0 * probe_m;
                    let touch = probe.insert(Insertion::approach(0.0, clearance, reach));
                    let point = (touch.end == MotionEnd::Contact)
                        .then(|| touch.sensors.tip_point())
                        .flatten();
                    // Back out along the line to where it started, clear of the surface.
                    probe.move_free(touch.travelled + 0.002, joint, angle);
                    let Some(p) = point else {
                        if !stretch.is_empty() {
                            out.w1.push(std::mem::take(&mut stretch));
                        }
                        continue;
                    };
                    let joins = stretch
                        .last()
                        .is_some_and(|q| (p - *q).norm() <= self.join_spacings * spacing);
                    if !joins && !stretch.is_empty() {
                        out.w1.push(std::mem::take(&mut stretch));
                    }
                    stretch.push(p);
                }
                if !stretch.is_empty() {
                    out.w1.push(stretch);
                }
            }
        }
        out
    }
}
