//! Pictures of the arm: postures (faded, newest darkest) over the world, with a traced path.

use super::world_view::legend;
use super::{Style, WorldPalette, draw_world};
use crate::geometry::Vec2;
use crate::oracle::Touchability;
use crate::probe::ArmGeometry;
use crate::world::World;

/// Colour of the arm's links.
const ARM: &str = "#7a4fa3";
/// Colour of the probe.
const PROBE: &str = "#e07b00";
/// Colour of sensed tip contacts.
const SENSED: &str = "#000000";

/// The world (with touchability) and the arm at each posture, faded from old to new, plus the
/// sensed contact path and a caption line.
pub fn render_arm(
    world: &World,
    touch: &Touchability,
    arm: &ArmGeometry,
    postures: &[[f64; 3]],
    sensed: &[Vec2],
    caption: &str,
) -> String {
    let mut extra = vec![arm.base];
    for &q in postures {
        extra.push(arm.elbow(q));
        extra.push(arm.joint(q) + arm.probe_dir(q) * arm.probe_m);
    }
    let (mut cv, y) = draw_world(world, Some(touch), &extra, 900.0, 100.0);
    let n = postures.len().max(1) as f64;
    for (i, &q) in postures.iter().enumerate() {
        let fade = 0.25 + 0.75 * (i as f64 + 1.0) / n;
        let (elbow, joint) = (arm.elbow(q), arm.joint(q));
        let tip = joint + arm.probe_dir(q) * arm.probe_m;
        cv.polyline(
            &[arm.base, elbow, joint],
            &Style::stroke(ARM, 2.0).faded(0.35 * fade),
        );
        cv.line(joint, tip, &Style::stroke(PROBE, 2.0).faded(fade));
        cv.dot(joint, 2.5, &Style::fill(PROBE).faded(fade));
    }
    if sensed.len() >= 2 {
        cv.polyline(sensed, &Style::stroke(SENSED, 1.5));
    }
    cv.dot(arm.base, 4.0, &Style::fill(ARM));
    cv.scale_bar(y + 10.0);
    legend(
        &mut cv,
        y + 40.0,
        &[
            (WorldPalette::TOUCHABLE, false, "touchable"),
            (
                WorldPalette::UNTOUCHABLE,
                false,
                "never touchable (>= 0.5 mm)",
            ),
            (PROBE, false, "probe postures (faded: earlier)"),
            (ARM, false, "arm"),
            (SENSED, false, "sensed tip path"),
        ],
    );
    cv.text_px(30.0, y + 70.0, 13.0, "start", "#222", caption);
    cv.finish()
}
