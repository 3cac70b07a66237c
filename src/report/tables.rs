//! The sections' tables and pictures, as markdown and SVG.

use super::{Dataset, Kind, Section};
use crate::batch::{
    GridPoint, JamMap, Summary, SweepRow, Variant, ablation_rows, paired_bands, reasons_line,
    stick_slip_lines, sweep_rows,
};
use crate::config::SuccessCriteria;
use crate::eval::RunRecord;
use crate::render::{plot_title, render_friction, render_jam_map, render_stick_slip, render_sweep};

fn pct(x: f64) -> String {
    format!("{:.1}%", 100.0 * x)
}

/// The criteria a section judges by: its own, or those its first file's runs were made with.
fn criteria(s: &Section, d: &Dataset) -> SuccessCriteria {
    s.success.unwrap_or_else(|| {
        d.header
            .settings
            .first()
            .map(|x| x.config.success)
            .unwrap_or_default()
    })
}

/// One section's markdown (pictures pushed onto `figures`, linked under `link`).
pub fn section(
    s: &Section,
    sets: &[&Dataset],
    link: &str,
    figures: &mut Vec<(String, String)>,
) -> Result<String, String> {
    let first = *sets.first().ok_or("no data")?;
    let success = criteria(s, first);
    let mut md = String::new();
    match s.kind {
        Kind::Summary => {
            let runs: Vec<RunRecord> = first.records.iter().map(|r| r.run.clone()).collect();
            let sum = Summary::of(&runs, &success);
            md.push_str("| figure | value |\n|---|---|\n");
            for (k, v) in sum.rows() {
                md.push_str(&format!("| {k} | {} |\n", v.replace('|', "/")));
            }
            md.push_str(&format!("\nSuccess: {}.\n", success.describe()));
            md.push_str(&format!("\nSettings: {}.\n", settings_line(first)));
        }
        Kind::Rows => {
            md.push_str("| worlds | backend | runs | success (95% Wilson) | coverage mean (p5) | runs with false W3 > 2% | worst shape error | sim time per metre (median) | insertions per run (median) | longest wall time | not complete, by reason |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
            for (i, d) in sets.iter().enumerate() {
                let label = s.labels.get(i).cloned().unwrap_or_else(|| d.file.clone());
                let runs: Vec<RunRecord> = d.records.iter().map(|r| r.run.clone()).collect();
                let sum = Summary::of(&runs, &success);
                let false_w3 = runs
                    .iter()
                    .filter(|r| {
                        r.metrics.false_w3_m
                            > success.max_false_w3_frac * r.metrics.touchable_length_m
                    })
                    .count();
                let backend = d.header.settings.first().map_or("?", |x| x.backend.name());
                md.push_str(&format!(
                    "| {label} | {backend} | {} | {}/{} = {} ({}–{}) | {:.3} ({:.3}) | {false_w3} | {:.2} mm | {:.0} s | {:.0} | {:.1} s | {} |\n",
                    sum.runs,
                    sum.successes,
                    sum.runs,
                    pct(sum.success_rate),
                    pct(sum.success_ci.0),
                    pct(sum.success_ci.1),
                    sum.coverage_mean,
                    sum.coverage_p5,
                    1e3 * sum.shape_error_max_m,
                    sum.sim_time_per_m_p50_s,
                    sum.insertions_p50,
                    sum.wall_time_max_s,
                    reasons_line(&sum.reasons)
                ));
            }
            md.push_str(&format!("\nSuccess: {}.\n", success.describe()));
            let mut lines: Vec<String> = sets.iter().map(|d| settings_line(d)).collect();
            lines.dedup();
            let backends_aside: Vec<String> = lines
                .iter()
                .map(|l| {
                    l.split_once(", ")
                        .map_or(l.clone(), |(_, rest)| rest.to_string())
                })
                .collect();
            if backends_aside.windows(2).all(|w| w[0] == w[1]) {
                md.push_str(&format!(
                    "\nSettings (both backends): {}.\n",
                    backends_aside[0]
                ));
            } else {
                for l in lines {
                    md.push_str(&format!("\nSettings: {l}.\n"));
                }
            }
        }
        Kind::Sweep => md.push_str(&sweep(s, first, &success, link, figures)?),
        Kind::Ablation => md.push_str(&ablation(first, &success)?),
    }
    Ok(md)
}

/// A file's (first) settings in words: backend, strategy, drive, friction, torque, lean, and
/// which other fields of the configuration differ from the default.
fn settings_line(d: &Dataset) -> String {
    let Some(s) = d.header.settings.first() else {
        return "not stored".to_string();
    };
    let c = &s.config;
    let shown = [
        "rig.drive",
        "rig.mu_s",
        "rig.mu_k",
        "rig.tau0_nm",
        "planner.lean_rad",
    ];
    let mut differ = Vec::new();
    differing(
        &serde_json::to_value(c).expect("a config serialises"),
        &serde_json::to_value(crate::config::Config::default()).expect("a config serialises"),
        "",
        &mut differ,
    );
    let differ: Vec<String> = differ
        .into_iter()
        .filter(|(k, _)| !shown.contains(&k.as_str()) && !k.starts_with("success."))
        .map(|(k, v)| format!("`{k}` = {v}"))
        .collect();
    format!(
        "{} backend, {} strategy, {} drive, mu_s {} / mu_k {}, tau0 {} N·m, lean {}°; {}",
        s.backend.name(),
        s.strategy.name(),
        crate::batch::drive_name(c.rig.drive),
        c.rig.mu_s,
        c.rig.mu_k,
        c.rig.tau0_nm,
        crate::batch::round_sig(c.planner.lean_rad.to_degrees()),
        if differ.is_empty() {
            "every other setting at its default".to_string()
        } else {
            format!("differing from the default: {}", differ.join(", "))
        }
    )
}

/// The fields of `value` (a configuration as JSON) that differ from `default`'s, as dotted paths
/// and their values; a list is one field, compared and shown whole.
fn differing(
    value: &serde_json::Value,
    default: &serde_json::Value,
    prefix: &str,
    out: &mut Vec<(String, String)>,
) {
    match value {
        serde_json::Value::Object(fields) => {
            for (k, v) in fields {
                let path = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                let d = default.get(k).unwrap_or(&serde_json::Value::Null);
                differing(v, d, &path, out);
            }
        }
        v if v != default => out.push((prefix.to_string(), v.to_string())),
        _ => {}
    }
}

/// Family-wise error rate of the paired verdict under a `tau0` sweep's table.
const PAIRED_ALPHA: f64 = 0.05;

fn rows_of(d: &Dataset, success: &SuccessCriteria) -> Vec<SweepRow> {
    let points: Vec<GridPoint> = d.header.settings.iter().map(GridPoint::of).collect();
    sweep_rows(&points, d.header.worlds, &d.records, success)
}

fn sweep(
    s: &Section,
    d: &Dataset,
    success: &SuccessCriteria,
    link: &str,
    figures: &mut Vec<(String, String)>,
) -> Result<String, String> {
    let rows = rows_of(d, success);
    let also = s.also_success.map(|c| rows_of(d, &c));
    let varies = |f: &dyn Fn(&SweepRow) -> String| {
        rows.iter()
            .map(f)
            .collect::<std::collections::BTreeSet<_>>()
            .len()
            > 1
    };
    let (sensing, drive, lean, tau0, mu) = (
        varies(&|r| r.sensing.clone()),
        varies(&|r| r.drive.clone()),
        varies(&|r| r.lean_deg.to_string()),
        varies(&|r| r.tau0.to_string()),
        varies(&|r| format!("{} {}", r.mu_s, r.mu_k)),
    );
    let mut head = vec!["strategy"];
    let mut rule = vec!["---"];
    for (on, name) in [
        (sensing, "sensing"),
        (drive, "drive"),
        (mu, "mu_s / mu_k"),
        (lean, "lean"),
        (tau0, "tau0 (N·m)"),
    ] {
        if on {
            head.push(name);
            rule.push("---");
        }
    }
    head.extend(["runs", "success (95% Wilson)"]);
    rule.extend(["---", "---"]);
    let also_name = s
        .also_success
        .map(|c| format!("success, {}", c.describe_against(success)));
    if let Some(n) = &also_name {
        head.push(n);
        rule.push("---");
    }
    for h in [
        "coverage mean (p5)",
        "pushing slide mean (mm)",
        "jams per run",
        "jam angle (°)",
        "stick-slip per run",
        "jam-releases per run",
        "sim s per run",
    ] {
        head.push(h);
        rule.push("---");
    }
    let mut md = format!("| {} |\n|{}|\n", head.join(" | "), rule.join("|"));
    for (i, r) in rows.iter().enumerate() {
        let mut cells = vec![r.strategy.clone()];
        if sensing {
            cells.push(r.sensing.clone());
        }
        if drive {
            cells.push(r.drive.clone());
        }
        if mu {
            cells.push(format!("{} / {}", r.mu_s, r.mu_k));
        }
        if lean {
            cells.push(format!("{}°", r.lean_deg));
        }
        if tau0 {
            cells.push(r.tau0.to_string());
        }
        let rate = |r: &SweepRow| {
            format!(
                "{}/{} ({:.0}–{:.0}%)",
                r.successes,
                r.runs,
                100.0 * r.success_lo,
                100.0 * r.success_hi
            )
        };
        cells.push(r.runs.to_string());
        cells.push(rate(r));
        if let Some(a) = &also {
            cells.push(rate(&a[i]));
        }
        cells.push(format!("{:.3} ({:.3})", r.coverage_mean, r.coverage_p5));
        cells.push(format!("{:.2}", 1e3 * r.pushing_slide_mean_m));
        cells.push(format!("{:.2}", r.jams_mean));
        cells.push(
            r.jam_phi_mean_deg
                .map_or("–".to_string(), |p| format!("{p:.1}")),
        );
        cells.push(format!("{:.2}", r.stick_slip_mean));
        cells.push(
            r.jam_release_mean
                .map_or("–".to_string(), |j| format!("{j:.2}")),
        );
        cells.push(format!("{:.0}", r.sim_time_mean_s));
        md.push_str(&format!("| {} |\n", cells.join(" | ")));
    }
    md.push_str(&format!("\nSuccess: {}.\n", success.describe()));
    let points: Vec<GridPoint> = d.header.settings.iter().map(GridPoint::of).collect();
    let verdicts = paired_bands(&points, d.header.worlds, &d.records, success, PAIRED_ALPHA);
    if tau0 && !verdicts.is_empty() {
        md.push_str(&format!(
            "\nPer setting, the torques that cannot be told from the best on the same worlds (success first, by the exact McNemar test; then robot time, by the Wilcoxon signed-rank test; Holm over the challengers, alpha {PAIRED_ALPHA}; the tests `pullsense tune` races with):\n\n"
        ));
        for v in verdicts {
            md.push_str(&format!("- {}\n", v.race.advice("tau0", "N·m", &v.setting)));
        }
    }
    let backend = d.header.settings.first().map_or("?", |x| x.backend.name());
    let worlds = d.header.world_specs.join(" ");
    let title = plot_title(&s.title, &rows, &worlds, backend, success);
    let mut picture = |name: &Option<String>, svg: Result<String, String>| -> Result<(), String> {
        if let Some(name) = name {
            figures.push((name.clone(), svg?));
            md.push_str(&format!("\n![{}]({link}/{name})\n", s.title));
        }
        Ok(())
    };
    picture(&s.plot, render_sweep(&rows, &title))?;
    picture(&s.friction_plot, render_friction(&rows, &title))?;
    if s.jam_map.is_some() {
        let map = JamMap::of(&rows).ok_or("the jam map needs pushing or pulling runs")?;
        picture(&s.jam_map, render_jam_map(&map, &title))?;
    }
    if s.stick_slip_plot.is_some() {
        picture(
            &s.stick_slip_plot,
            render_stick_slip(&stick_slip_lines(&rows), &title),
        )?;
    }
    Ok(md)
}

fn ablation(d: &Dataset, success: &SuccessCriteria) -> Result<String, String> {
    let h = &d.header;
    if h.labels.len() != h.settings.len() {
        return Err("not an ablation's file (its header names no variants)".into());
    }
    let variants: Vec<Variant> = h
        .labels
        .iter()
        .zip(&h.settings)
        .map(|(name, s)| Variant {
            name: name.clone(),
            config: s.config.planner.clone(),
        })
        .collect();
    let rows = ablation_rows(&variants, h.worlds, &d.records, success);
    let mut md = String::from(
        "| left out | success (95% Wilson) | Δ success (points) | coverage | Δ coverage | false W3 (mm per run) | sim s per run | runs as the full planner's | fired in the full planner |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in &rows {
        md.push_str(&format!(
            "| {} | {}/{} = {} ({}–{}) | {:+.1} | {:.4} | {:+.4} | {:.2} | {:.1} | {}/{} | {} |\n",
            if r.variant == "full" {
                "nothing (full planner)".to_string()
            } else {
                format!("`{}`", r.variant.trim_start_matches('-'))
            },
            r.successes,
            r.runs,
            pct(r.success_rate),
            pct(r.success_lo),
            pct(r.success_hi),
            100.0 * r.success_delta,
            r.coverage_mean,
            r.coverage_delta,
            1e3 * r.false_w3_mean_m,
            r.sim_time_mean_s,
            r.same_as_full,
            r.runs,
            if r.variant == "full" {
                "–".to_string()
            } else {
                r.fired_in_full.to_string()
            }
        ));
    }
    let idle: Vec<String> = rows
        .iter()
        .skip(1)
        .filter(|r| r.same_as_full == r.runs)
        .map(|r| format!("`{}`", r.variant.trim_start_matches('-')))
        .collect();
    md.push_str(&format!(
        "\nSuccess: {}. {}\n",
        success.describe(),
        if idle.is_empty() {
            "Every rule changed some run on these worlds.".to_string()
        } else {
            format!("Changed no run on these worlds: {}.", idle.join(", "))
        }
    ));
    Ok(md)
}
