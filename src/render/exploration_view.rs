//! The picture of one exploration: world, `W1`, `W2`, `W3`, registered areas, probe postures.

use super::world_view::{draw_world_with, legend};
use super::{Style, WorldPalette};
use crate::eval::RunRecord;
use crate::oracle::Touchability;
use crate::planner::Exploration;
use crate::world::World;

const W1: &str = "#1f3fbf";
const W2: &str = "#9b30c0";
const W3: &str = "#111111";
const AREA: &str = "#ff9900";
const PROBE: &str = "#777777";

/// At most this many probe postures are drawn (evenly spread over the run, the last included):
/// a long run holds hundreds, which would hide the contour.
pub const MAX_POSTURES_DRAWN: usize = 40;

/// Every `k`-th of `n` items, so that at most `max` are kept, the last among them.
fn thinned(n: usize, max: usize) -> Vec<usize> {
    if n <= max {
        return (0..n).collect();
    }
    let step = n.div_ceil(max);
    let mut keep: Vec<usize> = (0..n).rev().step_by(step).collect();
    keep.reverse();
    keep
}

/// The exploration drawn over the world, with a legend and the run's figures: the oracle's
/// touchable (green) and never-touchable (red) contour as wide bands underneath, so a stretch
/// the planner did not trace shows its colour; `W1` blue, `W2` purple, `W3` black dashed with
/// end ticks on top; registered areas' chords orange; a thinned, faded sample of the postures.
pub fn render_exploration(
    world: &World,
    touch: &Touchability,
    exp: &Exploration,
    r: &RunRecord,
) -> String {
    let shown = thinned(exp.postures.len(), MAX_POSTURES_DRAWN);
    let extra: Vec<_> = shown
        .iter()
        .flat_map(|&i| [exp.postures[i].0, exp.postures[i].1])
        .collect();
    let (mut cv, y) = draw_world_with(world, Some(touch), &extra, 1000.0, 140.0, 7.0);
    for &i in &shown {
        let (j, t) = exp.postures[i];
        cv.line(j, t, &Style::stroke(PROBE, 1.0).faded(0.25));
    }
    for a in &exp.registered {
        cv.line(a.a, a.b, &Style::stroke(AREA, 1.0).dashed("3 3").faded(0.7));
    }
    for line in &exp.w1 {
        cv.polyline(line, &Style::stroke(W1, 2.0));
    }
    for s in &exp.w2 {
        cv.line(s[0], s[1], &Style::stroke(W2, 3.0));
    }
    for s in &exp.w3 {
        cv.line(s[0], s[1], &Style::stroke("#ffffff", 5.0));
        cv.line(s[0], s[1], &Style::stroke(W3, 3.0).dashed("5 3"));
        for &p in s {
            cv.dot(p, 3.0, &Style::fill(W3));
        }
    }
    cv.scale_bar(y + 10.0);
    legend(
        &mut cv,
        y + 40.0,
        &[
            (WorldPalette::TOUCHABLE, false, "touchable (oracle)"),
            (WorldPalette::UNTOUCHABLE, false, "never touchable (oracle)"),
            (W1, false, "W1 traced"),
            (W2, false, "W2 closed"),
            (W3, true, "W3 claimed"),
            (AREA, true, "area chords"),
            (PROBE, false, "postures"),
        ],
    );
    let caption = format!(
        "{} [{} {}] {}{} — coverage {:.3}, shape error max {:.2} mm, false W3 {:.1} mm, {} insertions, {} traces, {} areas, sim {:.0} s",
        r.world,
        r.backend,
        r.strategy,
        r.status,
        r.reason.map(|w| format!(" ({w})")).unwrap_or_default(),
        r.metrics.coverage,
        r.metrics.shape_error_max_m * 1e3,
        r.metrics.false_w3_m * 1e3,
        r.insertions,
        r.traces,
        r.areas_registered,
        r.sim_time_s
    );
    cv.text_px(30.0, y + 75.0, 13.0, "start", "#222", &caption);
    let settings = format!(
        "mu_s {} mu_k {} tau0 {} N·m, probe {:.0} mm × r {:.1} mm; {} of {} probe postures drawn",
        r.mu_s,
        r.mu_k,
        r.tau0,
        r.probe_length_m * 1e3,
        r.probe_radius_m * 1e3,
        shown.len(),
        exp.postures.len()
    );
    cv.text_px(30.0, y + 95.0, 12.0, "start", "#444", &settings);
    cv.finish()
}

#[cfg(test)]
mod tests {
    use super::thinned;

    #[test]
    fn postures_are_thinned_evenly_keeping_the_last() {
        assert_eq!(thinned(5, 40), vec![0, 1, 2, 3, 4]);
        let k = thinned(545, 40);
        assert!(k.len() <= 40 && k.len() >= 35, "{}", k.len());
        assert_eq!(*k.last().unwrap(), 544);
        assert!(k.windows(2).all(|w| w[1] - w[0] == 14));
    }
}
