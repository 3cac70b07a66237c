//! Oracle statistics over many random worlds, computed in parallel and reported in seed order.

use crate::config::Config;
use crate::oracle::touchability;
use crate::world::{Family, World, generate};
use rayon::prelude::*;
use std::fmt::Write;

/// Length of one never-touchable stretch above which a world counts as holding never-touchable
/// contour, metres (well above the millimetre or two a 1 mm probe cannot reach in a corner).
pub const HIDDEN_CONTOUR_MIN_M: f64 = 0.005;

/// Which worlds to survey.
#[derive(Debug, Clone, PartialEq)]
pub struct SurveyConfig {
    /// World family.
    pub family: Family,
    /// First seed.
    pub first_seed: u64,
    /// Number of consecutive seeds.
    pub count: u64,
    /// Worker threads (`None`: all cores).
    pub threads: Option<usize>,
}

/// One surveyed world.
#[derive(Debug, Clone, PartialEq)]
pub struct SurveyRow {
    /// Seed.
    pub seed: u64,
    /// Number of lids.
    pub lids: usize,
    /// Probe length used, metres.
    pub probe_length_m: f64,
    /// Unknown contour length, metres.
    pub contour_length_m: f64,
    /// Touchable length, metres.
    pub touchable_length_m: f64,
    /// The longest never-touchable interval, metres.
    pub largest_hidden_m: f64,
}

impl SurveyRow {
    /// Touchable fraction of the unknown contour.
    pub fn touchable_fraction(&self) -> f64 {
        self.touchable_length_m / self.contour_length_m
    }
    /// Whether the world holds a never-touchable stretch longer than [`HIDDEN_CONTOUR_MIN_M`].
    pub fn has_hidden_contour(&self) -> bool {
        self.largest_hidden_m > HIDDEN_CONTOUR_MIN_M
    }
}

/// The survey's rows, in seed order.
#[derive(Debug, Clone, PartialEq)]
pub struct SurveyReport {
    /// What was surveyed.
    pub config: SurveyConfig,
    /// One row per seed.
    pub rows: Vec<SurveyRow>,
}

/// Generate and run the oracle on `cfg.count` worlds.
pub fn survey(
    cfg: &SurveyConfig,
    config: &Config,
) -> Result<SurveyReport, rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(cfg.threads.unwrap_or(0))
        .build()?;
    let rows = pool.install(|| {
        (cfg.first_seed..cfg.first_seed + cfg.count)
            .into_par_iter()
            .map(|seed| {
                let file = generate(seed, cfg.family);
                let world = World::from_file(&file).expect("generated worlds validate");
                let probe = config.rig.probe.shape_for(&world);
                let t = touchability(&world, probe, &config.oracle);
                SurveyRow {
                    seed,
                    lids: world.lids().len(),
                    probe_length_m: probe.length_m,
                    contour_length_m: t.contour_length_m(),
                    touchable_length_m: t.touchable_length_m(),
                    largest_hidden_m: t
                        .lids
                        .iter()
                        .flat_map(|l| &l.untouchable)
                        .map(|iv| iv[1] - iv[0])
                        .fold(0.0, f64::max),
                }
            })
            .collect()
    });
    Ok(SurveyReport {
        config: cfg.clone(),
        rows,
    })
}

/// The `q`-quantile (nearest rank) of sorted `v`.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1;
    sorted[i]
}

impl SurveyReport {
    /// Fraction of worlds with never-touchable contour.
    pub fn hidden_fraction(&self) -> f64 {
        self.rows.iter().filter(|r| r.has_hidden_contour()).count() as f64
            / self.rows.len().max(1) as f64
    }

    /// A human summary table.
    pub fn summary(&self) -> String {
        let mut f: Vec<f64> = self.rows.iter().map(|r| r.touchable_fraction()).collect();
        f.sort_by(f64::total_cmp);
        let mut c: Vec<f64> = self.rows.iter().map(|r| r.contour_length_m).collect();
        c.sort_by(f64::total_cmp);
        let lids: usize = self.rows.iter().map(|r| r.lids).sum();
        let mut s = String::new();
        let cfg = &self.config;
        let _ = writeln!(
            s,
            "survey: {} `{}` worlds, seeds {}..={}, {} lids",
            self.rows.len(),
            cfg.family.name(),
            cfg.first_seed,
            cfg.first_seed + cfg.count - 1,
            lids
        );
        let _ = writeln!(
            s,
            "{:<28}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}",
            "", "min", "p10", "p50", "p90", "max", "mean"
        );
        for (name, v) in [("touchable fraction", &f), ("unknown contour (m)", &c)] {
            let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
            let _ = writeln!(
                s,
                "{:<28}{:>8.3}{:>8.3}{:>8.3}{:>8.3}{:>8.3}{:>8.3}",
                name,
                quantile(v, 0.0),
                quantile(v, 0.1),
                quantile(v, 0.5),
                quantile(v, 0.9),
                quantile(v, 1.0),
                mean
            );
        }
        let _ = writeln!(
            s,
            "worlds with a never-touchable stretch > {} mm: {:.1}%",
            HIDDEN_CONTOUR_MIN_M * 1000.0,
            100.0 * self.hidden_fraction()
        );
        s
    }
}
