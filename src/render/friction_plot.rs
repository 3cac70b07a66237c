//! The thesis picture: success rate (with its 95% interval) and mean coverage against the
//! static friction `mu_s`, one line per strategy (and per drive, lean and `tau0` when the sweep
//! has more than one of them).

use super::sweep_plot::{Area, PALETTE, SuccessLine, dotted_lines, success_panel};
use crate::batch::SweepRow;
use plotters::prelude::*;

/// One line of the picture: the grid axes other than friction.
#[derive(Debug, Clone, PartialEq)]
struct Line {
    strategy: String,
    sensing: String,
    drive: String,
    lean_deg: f64,
    tau0: f64,
}

impl Line {
    fn of(r: &SweepRow) -> Line {
        Line {
            strategy: r.strategy.clone(),
            sensing: r.sensing.clone(),
            drive: r.drive.clone(),
            lean_deg: r.lean_deg,
            tau0: r.tau0,
        }
    }
}

/// Draw `rows` as an SVG document: success and coverage against `mu_s`; `title` goes on top.
/// Rows with no runs are left out; an error if no row has a run.
pub fn render_friction(rows: &[SweepRow], title: &str) -> Result<String, String> {
    let rows: Vec<&SweepRow> = rows.iter().filter(|r| r.runs > 0).collect();
    if rows.is_empty() {
        return Err("drawing the friction plot: no grid point has a run".into());
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 760)).into_drawing_area();
        draw(&root, &rows, title).map_err(|e| format!("drawing the friction plot: {e}"))?;
        root.present()
            .map_err(|e| format!("drawing the friction plot: {e}"))?;
    }
    Ok(svg)
}

fn draw(
    root: &Area<'_>,
    rows: &[&SweepRow],
    title: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    root.fill(&WHITE)?;
    let root = super::sweep_plot::titled(root, title)?;
    let (top, bottom) = root.split_vertically(380);
    let mut lines: Vec<Line> = Vec::new();
    for r in rows {
        if !lines.contains(&Line::of(r)) {
            lines.push(Line::of(r));
        }
    }
    let varies = |f: fn(&Line) -> String| {
        lines
            .iter()
            .map(f)
            .collect::<std::collections::BTreeSet<_>>()
            .len()
            > 1
    };
    let (sensing, drive, lean, tau0) = (
        varies(|l| l.sensing.clone()),
        varies(|l| l.drive.clone()),
        varies(|l| l.lean_deg.to_string()),
        varies(|l| l.tau0.to_string()),
    );
    let label = |l: &Line| {
        let mut s = l.strategy.clone();
        if sensing {
            s += &format!(" {}", l.sensing);
        }
        if drive {
            s += &format!(" {}", l.drive);
        }
        if lean && l.strategy != "naive" {
            s += &format!(" lean {}°", l.lean_deg);
        }
        if tau0 {
            s += &format!(" tau0 {}", l.tau0);
        }
        s
    };
    let hi = rows.iter().map(|r| r.mu_s).fold(0.0, f64::max);
    let pad = (hi * 0.05).max(0.02);
    let x = -pad..(hi + pad);
    let series = |l: &Line| {
        let mut v: Vec<&SweepRow> = rows.iter().copied().filter(|r| Line::of(r) == *l).collect();
        v.sort_by(|a, b| a.mu_s.total_cmp(&b.mu_s));
        v
    };

    // Each line's intervals sit a little apart so that equal ones do not hide each other.
    let shift = |i: usize| (i as f64 - (lines.len() as f64 - 1.0) / 2.0) * 0.01 * (hi + 2.0 * pad);
    let success: Vec<SuccessLine> = lines
        .iter()
        .enumerate()
        .map(|(i, l)| SuccessLine {
            colour: PALETTE[i % PALETTE.len()],
            label: label(l),
            points: series(l)
                .iter()
                .map(|r| {
                    (
                        r.mu_s + shift(i),
                        r.success_rate,
                        r.success_lo,
                        r.success_hi,
                    )
                })
                .collect(),
        })
        .collect();
    let at = (x.clone(), "static friction mu_s");
    success_panel(&top, at, &success)?;

    let coverage: Vec<_> = lines
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let pts = series(l)
                .iter()
                .map(|r| (r.mu_s, r.coverage_mean))
                .collect();
            (PALETTE[i % PALETTE.len()], pts)
        })
        .collect();
    let axes = ("static friction mu_s", "mean coverage");
    dotted_lines(&bottom, (x, 0.0..1.02), axes, &coverage)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(text: &str) -> Vec<SweepRow> {
        let head = "strategy,mu_s,mu_k,tau0,lean_deg,drive,runs,successes,success_rate,success_lo,success_hi,coverage_mean,coverage_p5,shape_error_max_m,pushing_slide_mean_m,jams_mean,stick_slip_mean,sim_time_mean_s,jam_phi_mean_deg,wall_time_mean_s\n";
        csv::Reader::from_reader(format!("{head}{text}").as_bytes())
            .deserialize()
            .map(|r| r.unwrap())
            .collect()
    }

    #[test]
    fn one_line_per_strategy_against_mu_s() {
        let svg = render_friction(
            &rows(
                "pulling,0.0,0.0,0.3,45.0,stiff,10,10,1.0,0.72,1.0,0.999,0.997,0.001,0.0,0.2,0.0,290,,3\n\
                 pulling,0.9,0.72,0.3,45.0,stiff,10,9,0.9,0.6,0.98,0.999,0.996,0.001,0.0,0.4,0.0,432,,3\n\
                 pushing,0.0,0.0,0.3,45.0,stiff,10,0,0.0,0.0,0.28,0.94,0.76,0.001,0.29,5.1,0.0,2325,,30\n\
                 pushing,0.9,0.72,0.3,45.0,stiff,10,0,0.0,0.0,0.28,0.63,0.46,0.001,0.09,86.4,0.1,3176,,40\n",
            ),
            "t",
        )
        .unwrap();
        assert!(svg.contains("static friction mu_s") && svg.contains("mean coverage"));
        // One legend entry per strategy, with no lean or tau0 (neither varies).
        assert!(
            svg.contains(">\npulling\n<") && svg.contains(">\npushing\n<"),
            "{svg}"
        );
        assert!(!svg.contains("lean"));
    }

    #[test]
    fn a_sweep_with_no_run_is_an_error() {
        let r =
            rows("pulling,0.0,0.0,0.3,45.0,stiff,0,0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0,,0\n");
        assert!(render_friction(&r, "t").is_err());
    }
}
