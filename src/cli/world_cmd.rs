//! `pullsense world …`: check, gen, oracle, render and survey.

use super::io::{bad, load_world, write_text};
use clap::{Args, Subcommand};
use pullsense::config::Config;
use pullsense::oracle::touchability;
use pullsense::render::render_world;
use pullsense::survey::{SurveyConfig, survey};
use pullsense::world::{Family, World, generate};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Debug, Subcommand)]
pub enum WorldCommand {
    /// Validate world files: one line per valid file, a one-line error (exit 2) per invalid one.
    #[command(after_help = "Examples:
  pullsense world check worlds/*.toml
  pullsense world check my-world.toml || echo \"exit $? (2: the line names the field and the rule)\"")]
    Check {
        /// World files (TOML, format 1).
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Write a seeded random world (byte-identical for the same seed and family).
    #[command(after_help = "Examples:
  pullsense world gen --seed 7 --family undercut --out w.toml
  pullsense world gen --seed 123 > w.toml")]
    Gen {
        /// Seed.
        #[arg(long)]
        seed: u64,
        /// Family: pits, undercut, mixed, slots or shelves.
        #[arg(long, default_value = "mixed")]
        family: Family,
        /// Output file (standard output if absent).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Touchability of each lid's contour for a probe.
    #[command(after_help = "Examples:
  pullsense world oracle worlds/fig18-complex.toml
  pullsense world oracle worlds/two-lids.toml --probe-length 0.3 --probe-radius 0 --json")]
    Oracle {
        /// World file.
        file: PathBuf,
        #[command(flatten)]
        probe: ProbeArgs,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Draw a world with its touchable and never-touchable contour as SVG.
    #[command(after_help = "Examples:
  pullsense world render worlds/fig18-complex.toml --svg fig18.svg")]
    Render {
        /// World file.
        file: PathBuf,
        /// Output SVG file.
        #[arg(long)]
        svg: PathBuf,
        #[command(flatten)]
        probe: ProbeArgs,
    },
    /// Oracle statistics over many random worlds (in parallel).
    #[command(after_help = "Examples:
  pullsense world survey --count 500 --family shelves
  pullsense world survey --count 200 --seed 1000 -j 2")]
    Survey {
        /// Number of worlds.
        #[arg(long, default_value_t = 200)]
        count: u64,
        /// First seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Family: pits, undercut, mixed, slots or shelves.
        #[arg(long, default_value = "mixed")]
        family: Family,
        /// Worker threads (default: all cores).
        #[arg(short = 'j', long)]
        threads: Option<usize>,
    },
}

#[derive(Debug, Args)]
pub struct ProbeArgs {
    /// Probe length, metres (default: the config's, sized per world when absent).
    #[arg(long, value_name = "L", allow_negative_numbers = true)]
    probe_length: Option<f64>,
    /// Probe radius, metres (default: the config's, 0.001).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    probe_radius: Option<f64>,
}

impl ProbeArgs {
    fn apply(&self, config: &Config) -> anyhow::Result<Config> {
        let mut c = config.clone();
        if let Some(l) = self.probe_length {
            c.rig.probe.length_m = Some(l);
        }
        if let Some(r) = self.probe_radius {
            c.rig.probe.radius_m = r;
        }
        c.rig.probe.validate().map_err(|e| {
            bad(format!(
                "command line: {}",
                e.replace("rig.probe.length_m", "--probe-length")
                    .replace("rig.probe.radius_m", "--probe-radius")
            ))
        })?;
        Ok(c)
    }
}

pub fn run(cmd: WorldCommand, config: &Config) -> anyhow::Result<i32> {
    match cmd {
        WorldCommand::Check { files } => {
            let mut code = 0;
            for f in files {
                match load_world(&f) {
                    Ok(w) => {
                        let contour: f64 =
                            w.lids().iter().map(|&l| w.lid_contour(l).length()).sum();
                        println!(
                            "{}: ok: {} — {} points, {} lid(s), unknown contour {:.4} m",
                            f.display(),
                            w.name(),
                            w.surface().points().len(),
                            w.lids().len(),
                            contour
                        );
                    }
                    Err(e) => {
                        eprintln!("error: {e}");
                        code = 2;
                    }
                }
            }
            Ok(code)
        }
        WorldCommand::Gen { seed, family, out } => {
            let text = generate(seed, family).to_toml_string();
            match out {
                Some(path) => write_text(&path, &text)?,
                None => print!("{text}"),
            }
            Ok(0)
        }
        WorldCommand::Oracle { file, probe, json } => {
            let config = probe.apply(config)?;
            let world = load_world(&file)?;
            let t0 = Instant::now();
            let touch = touchability(&world, config.rig.probe.shape_for(&world), &config.oracle);
            let elapsed = t0.elapsed().as_secs_f64();
            if json {
                println!("{}", oracle_json(&world, &touch));
            } else {
                println!(
                    "{}: probe L = {:.3} m, r = {:.4} m ({:.1} ms)",
                    world.name(),
                    touch.probe.length_m,
                    touch.probe.radius_m,
                    elapsed * 1e3
                );
                for l in &touch.lids {
                    let ivs: Vec<String> = l
                        .untouchable
                        .iter()
                        .map(|iv| format!("[{:.4}, {:.4}]", iv[0], iv[1]))
                        .collect();
                    println!(
                        "  lid {}–{}: contour {:.4} m, touchable {:.4} m ({:.1}%), never touchable: {}",
                        l.a,
                        l.b,
                        l.contour_length_m,
                        l.touchable_length_m,
                        100.0 * l.touchable_length_m / l.contour_length_m,
                        if ivs.is_empty() {
                            "none".to_string()
                        } else {
                            ivs.join(" ")
                        }
                    );
                }
            }
            Ok(0)
        }
        WorldCommand::Render { file, svg, probe } => {
            let config = probe.apply(config)?;
            let world = load_world(&file)?;
            let touch = touchability(&world, config.rig.probe.shape_for(&world), &config.oracle);
            write_text(&svg, &render_world(&world, &touch))?;
            println!("{}: wrote {}", world.name(), svg.display());
            Ok(0)
        }
        WorldCommand::Survey {
            count,
            seed,
            family,
            threads,
        } => {
            if count == 0 {
                return Err(bad("command line: --count must be at least 1"));
            }
            let t0 = Instant::now();
            let cfg = SurveyConfig {
                family,
                first_seed: seed,
                count,
                threads,
            };
            let report = survey(&cfg, config)?;
            print!("{}", report.summary());
            println!("wall time {:.2} s", t0.elapsed().as_secs_f64());
            Ok(0)
        }
    }
}

fn oracle_json(world: &World, touch: &pullsense::oracle::Touchability) -> String {
    let lids: Vec<serde_json::Value> = touch
        .lids
        .iter()
        .map(|l| {
            serde_json::json!({
                "a": l.a,
                "b": l.b,
                "contour_length_m": l.contour_length_m,
                "touchable_length_m": l.touchable_length_m,
                "untouchable": l.untouchable,
            })
        })
        .collect();
    serde_json::json!({
        "world": world.name(),
        "probe_length_m": touch.probe.length_m,
        "probe_radius_m": touch.probe.radius_m,
        "lids": lids,
    })
    .to_string()
}
