//! The picture of one exploration: world, `W1`, `W2`, `W3`, registered areas, probe postures.

use super::world_view::legend;
use super::{Style, WorldPalette, draw_world};
use crate::eval::RunRecord;
use crate::oracle::Touchability;
use crate::planner::Exploration;
use crate::world::World;

const W1: &str = "#1f3fbf";
const W2: &str = "#9b30c0";
const W3: &str = "#d62728";
const AREA: &str = "#ff9900";
const PROBE: &str = "#666666";

/// The exploration drawn over the world, with a legend and the run's figures.
pub fn render_exploration(
    world: &World,
    touch: &Touchability,
    exp: &Exploration,
    r: &RunRecord,
) -> String {
    let extra: Vec<_> = exp.postures.iter().flat_map(|&(j, t)| [j, t]).collect();
    let (mut cv, y) = draw_world(world, Some(touch), &extra, 1000.0, 120.0);
    for &(j, t) in &exp.postures {
        cv.line(j, t, &Style::stroke(PROBE, 1.0).faded(0.15));
    }
    for a in &exp.registered {
        cv.line(a.a, a.b, &Style::stroke(AREA, 1.2).dashed("3 3"));
    }
    for line in &exp.w1 {
        cv.polyline(line, &Style::stroke(W1, 2.5));
    }
    for s in &exp.w2 {
        cv.line(s[0], s[1], &Style::stroke(W2, 3.0));
    }
    for s in &exp.w3 {
        cv.line(s[0], s[1], &Style::stroke(W3, 2.0).dashed("2 3"));
    }
    cv.scale_bar(y + 10.0);
    legend(
        &mut cv,
        y + 40.0,
        &[
            (WorldPalette::TOUCHABLE, false, "touchable"),
            (WorldPalette::UNTOUCHABLE, false, "never touchable"),
            (W1, false, "W1 traced"),
            (W2, false, "W2 closed"),
            (W3, true, "W3 claimed"),
            (AREA, true, "registered areas"),
            (PROBE, false, "probe postures"),
        ],
    );
    let caption = format!(
        "{} [{}] {} — coverage {:.3}, shape error max {:.2} mm, false W3 {:.1} mm, {} insertions, {} traces, {} areas, sim {:.0} s",
        r.world,
        r.backend,
        r.status,
        r.metrics.coverage,
        r.metrics.shape_error_max_m * 1e3,
        r.metrics.false_w3_m * 1e3,
        r.insertions,
        r.traces,
        r.areas_registered,
        r.sim_time_s
    );
    cv.text_px(30.0, y + 75.0, 13.0, "start", "#222", &caption);
    cv.finish()
}
