//! What a finished sweep writes and prints: the CSV, the table, the recommended bands and the
//! pictures (`--plot`, `--friction-plot`, `--jam-map`, `--stick-slip-plot`).

use super::io::{bad, write_text};
use anyhow::Context;
use pullsense::batch::{JamMap, SweepRow, recommend_bands, stick_slip_lines};
use pullsense::render::{render_friction, render_jam_map, render_stick_slip, render_sweep};
use std::path::{Path, PathBuf};

/// Where the pictures go (each optional) and their title.
pub struct Pictures {
    /// Success and time against `tau0`.
    pub plot: Option<PathBuf>,
    /// Success and coverage against `mu_s`.
    pub friction_plot: Option<PathBuf>,
    /// The jam map.
    pub jam_map: Option<PathBuf>,
    /// Stick-slip against `mu_s − mu_k`.
    pub stick_slip: Option<PathBuf>,
    /// The title on top of each.
    pub title: String,
}

/// Write the CSV to `out`, print the table and the bands, and draw the pictures.
pub fn report(rows: &[SweepRow], out: &Path, pictures: &Pictures) -> anyhow::Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(pullsense::eval::with_record_digits(r))?;
    }
    let text = String::from_utf8(w.into_inner().context("writing CSV")?)?;
    write_text(out, &text)?;
    println!(
        "{:>8} {:>9} {:>6} {:>6} {:>5} {:>7} {:>6} {:>17} {:>8} {:>8} {:>9} {:>7} {:>6} {:>7} {:>7} {:>9}",
        "strategy",
        "drive",
        "mu_s",
        "mu_k",
        "lean",
        "tau0",
        "runs",
        "success (95% CI)",
        "cov",
        "cov p5",
        "slide mm",
        "jams",
        "phi °",
        "st-sl",
        "j-rel",
        "sim s"
    );
    let several = rows.iter().any(|r| r.sensing != rows[0].sensing);
    for (i, r) in rows.iter().enumerate() {
        if several && (i == 0 || rows[i - 1].sensing != r.sensing) {
            println!("sensing {}:", r.sensing);
        }
        println!(
            "{:>8} {:>9} {:>6} {:>6} {:>5} {:>7} {:>6} {:>5.1}% ({:>3.0}–{:>3.0}%) {:>8.3} {:>8.3} {:>9.2} {:>7.2} {:>6} {:>7.2} {:>7} {:>9.1}",
            r.strategy,
            r.drive,
            r.mu_s,
            r.mu_k,
            r.lean_deg,
            r.tau0,
            r.runs,
            100.0 * r.success_rate,
            100.0 * r.success_lo,
            100.0 * r.success_hi,
            r.coverage_mean,
            r.coverage_p5,
            1e3 * r.pushing_slide_mean_m,
            r.jams_mean,
            r.jam_phi_mean_deg
                .map_or("–".to_string(), |p| format!("{p:.1}")),
            r.stick_slip_mean,
            r.jam_release_mean
                .map_or("–".to_string(), |j| format!("{j:.2}")),
            r.sim_time_mean_s
        );
    }
    println!(
        "recommended tau0 and lean per strategy, friction and drive (success within 2 points of the best; fastest = least sim time per run):"
    );
    for b in recommend_bands(rows) {
        println!("  {b}");
    }
    println!("  wrote {}", out.display());
    if let Some(path) = &pictures.plot {
        let svg = render_sweep(rows, &pictures.title).map_err(anyhow::Error::msg)?;
        write_text(path, &svg)?;
        println!("  wrote {}", path.display());
    }
    if let Some(path) = &pictures.friction_plot {
        let svg = render_friction(rows, &pictures.title).map_err(anyhow::Error::msg)?;
        write_text(path, &svg)?;
        println!("  wrote {}", path.display());
    }
    if let Some(path) = &pictures.jam_map {
        let map = JamMap::of(rows).ok_or_else(|| {
            bad("command line: --jam-map: no run of the pushing or pulling strategy")
        })?;
        let svg = render_jam_map(&map, &pictures.title).map_err(anyhow::Error::msg)?;
        write_text(path, &svg)?;
        println!("  wrote {}", path.display());
    }
    if let Some(path) = &pictures.stick_slip {
        let svg = render_stick_slip(&stick_slip_lines(rows), &pictures.title)
            .map_err(anyhow::Error::msg)?;
        write_text(path, &svg)?;
        println!("  wrote {}", path.display());
    }
    Ok(())
}
