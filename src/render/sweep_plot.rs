//! The sweep picture: success rate (with its 95% interval) and simulated time per run against
//! `tau0`, one line per strategy, friction setting, drive and lean.

use crate::batch::{Setting, SweepRow, settings};
use plotters::prelude::*;

pub(super) const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// A picture's title: `head`, then what it was made from and under (the worlds, the backend,
/// every grid axis that holds one value, the ones that vary) and the success criteria, one line
/// each, so two pictures of different data never share a title.
pub fn plot_title(
    head: &str,
    rows: &[SweepRow],
    worlds: &str,
    backend: &str,
    criteria: &crate::config::SuccessCriteria,
) -> String {
    let mut fixed = Vec::new();
    let mut varied = Vec::new();
    let mut axis = |name: &str, values: Vec<String>, unit: &str| {
        let mut v = values;
        v.dedup();
        let mut seen = Vec::new();
        for x in v {
            if !seen.contains(&x) {
                seen.push(x);
            }
        }
        match seen.len() {
            0 => {}
            1 => fixed.push(format!("{name} {}{unit}", seen[0])),
            n if n > 5 => varied.push(format!(
                "{name} {}–{}{unit} ({n} values)",
                seen[0],
                seen[n - 1]
            )),
            _ => varied.push(format!("{name} {}{unit}", seen.join(", "))),
        }
    };
    axis(
        "strategy",
        rows.iter().map(|r| r.strategy.clone()).collect(),
        "",
    );
    axis(
        "mu_s",
        rows.iter().map(|r| r.mu_s.to_string()).collect(),
        "",
    );
    let ratios: Vec<String> = rows
        .iter()
        .map(|r| {
            if r.mu_s > 0.0 {
                format!("{}", crate::batch::round_sig(r.mu_k / r.mu_s))
            } else {
                "–".to_string()
            }
        })
        .filter(|s| s != "–")
        .collect();
    axis("mu_k/mu_s", ratios, "");
    axis(
        "tau0",
        rows.iter().map(|r| r.tau0.to_string()).collect(),
        " N·m",
    );
    axis(
        "lean",
        rows.iter()
            .filter(|r| r.strategy != "naive" || rows.iter().all(|x| x.strategy == "naive"))
            .map(|r| r.lean_deg.to_string())
            .collect(),
        "°",
    );
    axis("drive", rows.iter().map(|r| r.drive.clone()).collect(), "");
    // The noise-free sensing is the default and goes unsaid.
    if rows.iter().any(|r| r.sensing != "ideal") {
        axis(
            "sensing",
            rows.iter().map(|r| r.sensing.clone()).collect(),
            "",
        );
    }
    let runs: u64 = rows.iter().map(|r| r.runs).max().unwrap_or(0);
    let mut lines = vec![
        head.to_string(),
        format!("worlds: {worlds} ({runs} per point), {backend} backend"),
    ];
    if !fixed.is_empty() {
        lines.push(format!("fixed: {}", fixed.join(", ")));
    }
    if !varied.is_empty() {
        lines.push(format!("varied: {}", varied.join("; ")));
    }
    lines.push(format!("success: {}", criteria.describe()));
    lines.join("\n")
}

/// Draw `rows` as an SVG document; `title` goes on top.
pub fn render_sweep(rows: &[SweepRow], title: &str) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 760)).into_drawing_area();
        draw(&root, rows, title).map_err(|e| format!("drawing the sweep: {e}"))?;
        root.present()
            .map_err(|e| format!("drawing the sweep: {e}"))?;
    }
    Ok(svg)
}

pub(super) type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

/// Put `title` on top of `area`: its first line as the title, any further lines (the settings
/// and criteria the picture was made under) smaller beneath; returns the area left below.
pub(super) fn titled<'a>(
    area: &Area<'a>,
    title: &str,
) -> Result<Area<'a>, Box<dyn std::error::Error>> {
    let mut lines = title.lines();
    let head = lines.next().unwrap_or("");
    let rest: Vec<&str> = lines.collect();
    let (top, body) = area.split_vertically(34 + 17 * rest.len() as u32);
    top.draw(&Text::new(
        head.to_string(),
        (12, 8),
        ("sans-serif", 20).into_font(),
    ))?;
    for (i, line) in rest.iter().enumerate() {
        top.draw(&Text::new(
            line.to_string(),
            (12, 34 + 17 * i as i32),
            ("sans-serif", 13).into_font().color(&RGBColor(60, 60, 60)),
        ))?;
    }
    Ok(body)
}

fn draw(root: &Area<'_>, rows: &[SweepRow], title: &str) -> Result<(), Box<dyn std::error::Error>> {
    root.fill(&WHITE)?;
    let root = titled(root, title)?;
    let (top, bottom) = root.split_vertically(400);
    let settings = lines(rows);
    let leans = distinct(rows.iter().map(|r| r.lean_deg));
    let drives = distinct(rows.iter().map(|r| r.drive.clone()));
    let sensings = distinct(rows.iter().map(|r| r.sensing.clone()));
    let (t_lo, t_hi) = rows
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
            (a.min(r.tau0), b.max(r.tau0))
        });
    let pad = ((t_hi - t_lo) * 0.05).max(0.01);
    let x = (t_lo - pad)..(t_hi + pad);
    let time_hi = rows
        .iter()
        .map(|r| r.sim_time_mean_s)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
        .max(1.0)
        * 1.1;
    let series = |key: &(Setting, f64)| {
        let mut v: Vec<&SweepRow> = rows
            .iter()
            .filter(|r| r.setting() == key.0 && r.lean_deg == key.1 && r.runs > 0)
            .collect();
        v.sort_by(|a, b| a.tau0.total_cmp(&b.tau0));
        v
    };

    let success: Vec<SuccessLine> = settings
        .iter()
        .enumerate()
        .map(|(i, key)| SuccessLine {
            colour: PALETTE[i % PALETTE.len()],
            label: label(key, drives.len() > 1, leans.len() > 1, sensings.len() > 1),
            points: series(key)
                .iter()
                .map(|r| (r.tau0, r.success_rate, r.success_lo, r.success_hi))
                .collect(),
        })
        .collect();
    let at = (x.clone(), "tau0 (N·m)");
    success_panel(&top, at, &success)?;

    let time: Vec<_> = settings
        .iter()
        .enumerate()
        .map(|(i, key)| {
            let pts = series(key)
                .iter()
                .map(|r| (r.tau0, r.sim_time_mean_s))
                .collect();
            (PALETTE[i % PALETTE.len()], pts)
        })
        .collect();
    let axes = ("tau0 (N·m)", "simulated time per run (s)");
    dotted_lines(&bottom, (x, 0.0..time_hi), axes, &time)
}

/// One line of a success panel: its colour, legend, and `(x, rate, low, high)` per point.
pub(super) struct SuccessLine {
    pub colour: RGBColor,
    pub label: String,
    pub points: Vec<(f64, f64, f64, f64)>,
}

/// A panel of success rates over `x` (described by `x_desc`), each point with its 95% interval,
/// one line per [`SuccessLine`], and the legend at `legend`.
pub(super) fn success_panel(
    area: &Area<'_>,
    (x, x_desc): (std::ops::Range<f64>, &str),
    lines: &[SuccessLine],
) -> Result<(), Box<dyn std::error::Error>> {
    let (plot, key) = area.split_horizontally(area.dim_in_pixel().0.saturating_sub(KEY_W));
    let mut chart = ChartBuilder::on(&plot)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x, 0.0..1.02)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("success rate (95% Wilson interval)")
        .draw()?;
    for l in lines {
        let c = l.colour;
        chart.draw_series(LineSeries::new(
            l.points.iter().map(|&(x, rate, _, _)| (x, rate)),
            c.stroke_width(2),
        ))?;
        chart.draw_series(
            l.points
                .iter()
                .map(|&(x, rate, lo, hi)| ErrorBar::new_vertical(x, lo, rate, hi, c, 6)),
        )?;
        chart.draw_series(
            l.points
                .iter()
                .map(|&(x, rate, _, _)| Circle::new((x, rate), 3, c.filled())),
        )?;
    }
    // The key, beside the chart so that it covers no line.
    for (i, l) in lines.iter().enumerate() {
        let y = 24 + 20 * i as i32;
        key.draw(&PathElement::new(
            vec![(4, y), (24, y)],
            l.colour.stroke_width(2),
        ))?;
        key.draw(&Text::new(
            l.label.clone(),
            (30, y - 6),
            ("sans-serif", 12).into_font(),
        ))?;
    }
    Ok(())
}

/// Width of the key beside a panel, pixels.
pub(super) const KEY_W: u32 = 200;

/// A panel of lines with a dot at each point, one `(colour, points)` per line, over the
/// `(x, y)` ranges, with the axes' descriptions.
pub(super) fn dotted_lines(
    area: &Area<'_>,
    (x, y): (std::ops::Range<f64>, std::ops::Range<f64>),
    (x_desc, y_desc): (&str, &str),
    lines: &[(RGBColor, Vec<(f64, f64)>)],
) -> Result<(), Box<dyn std::error::Error>> {
    // The same width as a success panel's chart, so the x axes line up.
    let (plot, _key) = area.split_horizontally(area.dim_in_pixel().0.saturating_sub(KEY_W));
    let mut chart = ChartBuilder::on(&plot)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()?;
    for (c, pts) in lines {
        chart.draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))?;
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
    }
    Ok(())
}

/// The lines: each setting with each of its leans, in order of first appearance.
fn lines(rows: &[SweepRow]) -> Vec<(Setting, f64)> {
    let mut out = Vec::new();
    for s in settings(rows) {
        for r in rows.iter().filter(|r| r.setting() == s) {
            if !out.contains(&(s.clone(), r.lean_deg)) {
                out.push((s.clone(), r.lean_deg));
            }
        }
    }
    out
}

fn distinct<T: PartialEq>(values: impl Iterator<Item = T>) -> Vec<T> {
    let mut out = Vec::new();
    for v in values {
        if !out.contains(&v) {
            out.push(v);
        }
    }
    out
}

/// A line's legend: the drive and the lean only when the sweep has more than one of them.
fn label((s, lean): &(Setting, f64), drive: bool, lean_too: bool, sensing: bool) -> String {
    let mut out = format!("{} mu_s {} mu_k {}", s.strategy, s.mu_s, s.mu_k);
    if sensing {
        out += &format!(" {}", s.sensing);
    }
    if drive {
        out += &format!(" {}", s.drive);
    }
    if lean_too {
        out += &format!(" lean {lean}°");
    }
    out
}
