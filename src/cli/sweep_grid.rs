//! The grid of `pullsense sweep`: its axes from the command line, and every grid point's
//! configuration, validated like any other (bad values are one line and exit 2).

use super::io::bad;
use super::overrides::{flag_names, set};
use clap::Args;
use pullsense::batch::{
    GridPoint, drive_name, parse_drive, parse_list, round_sig, sensing_name, sensing_words,
};
use pullsense::config::{Config, Drive, Sensing};
use pullsense::eval::Strategy;

/// The grid flags (every shard of a sweep and its `--from-runs` report take the same).
#[derive(Debug, Args)]
pub struct GridArgs {
    /// Static friction values: a,b,c or START:STOP:N.
    #[arg(long, value_name = "LIST")]
    mu_s: String,
    /// Kinetic friction values (pairs with mu_k > mu_s are skipped).
    #[arg(long, value_name = "LIST", conflicts_with = "mu_ratio")]
    mu_k: Option<String>,
    /// mu_k = R · mu_s (default: the config's mu_k / mu_s).
    #[arg(long, value_name = "R")]
    mu_ratio: Option<f64>,
    /// Reference torques, N·m: a,b,c or START:STOP:N.
    #[arg(long, value_name = "LIST")]
    tau0: String,
    /// Tracing leans in DEGREES, 0 < lean < 90 (the planner's `lean_rad`: for pulling the angle
    /// between the end joint's velocity and the probe while tracing; for pushing and naive the
    /// angle the surface follower holds the probe at from the surface's tangent, so a pushed
    /// probe on a straight stretch is at 90° − lean from its normal): a,b,c or START:STOP:N.
    /// Default: the config's lean.
    #[arg(long, value_name = "LIST")]
    lean: Option<String>,
    /// Drives, comma-separated: stiff, compliant (the rig's Cartesian gain set, `rig.drive`).
    /// Default: the config's drive.
    #[arg(long, value_name = "LIST")]
    drive: Option<String>,
    /// Planners, comma-separated: pulling, pushing, naive (each is a dimension of the grid).
    #[arg(long, default_value = "pulling", value_delimiter = ',')]
    strategy: Vec<Strategy>,
}

/// The grid points in order (strategy, sensor profile, drive, friction setting, lean, `tau0`,
/// outermost first)
/// and each one's configuration.
pub struct Grid {
    /// The points.
    pub points: Vec<GridPoint>,
    /// The configuration each point runs with (same order).
    pub configs: Vec<Config>,
}

fn list(flag: &str, text: &str) -> anyhow::Result<Vec<f64>> {
    parse_list(text).map_err(|e| bad(format!("command line: {flag}: {e}")))
}

/// `(mu_s, mu_k)` pairs of the grid's flags, `mu_s` outermost.
fn friction(args: &GridArgs, config: &Config) -> anyhow::Result<Vec<(f64, f64)>> {
    friction_pairs(&args.mu_s, args.mu_k.as_deref(), args.mu_ratio, config)
}

/// `(mu_s, mu_k)` pairs, `mu_s` outermost, of `--mu-s LIST` with `--mu-k LIST` (every pair with
/// `mu_k <= mu_s`) or `--mu-ratio R` (`mu_k = R · mu_s`; default: the config's ratio).
pub fn friction_pairs(
    mu_s: &str,
    mu_k: Option<&str>,
    mu_ratio: Option<f64>,
    config: &Config,
) -> anyhow::Result<Vec<(f64, f64)>> {
    let mu_s = list("--mu-s", mu_s)?;
    let mut out: Vec<(f64, f64)> = Vec::new();
    match (mu_k, mu_ratio) {
        (Some(k), _) => {
            let mu_k = list("--mu-k", k)?;
            for &s in &mu_s {
                out.extend(mu_k.iter().filter(|&&k| k <= s).map(|&k| (s, k)));
            }
            if out.is_empty() {
                return Err(bad(
                    "command line: --mu-k: every value exceeds every --mu-s (rule: mu_k <= mu_s)",
                ));
            }
        }
        (None, r) => {
            let r = r.unwrap_or(if config.rig.mu_s > 0.0 {
                config.rig.mu_k / config.rig.mu_s
            } else {
                1.0
            });
            if !(0.0..=1.0).contains(&r) {
                return Err(bad(format!(
                    "command line: --mu-ratio: {r} is outside 0..=1 (rule: mu_k <= mu_s)"
                )));
            }
            out.extend(mu_s.iter().map(|&s| (s, round_sig(s * r))));
        }
    }
    Ok(out)
}

/// The leans asked for, degrees (`None`: the config's, left untouched).
fn leans(args: &GridArgs) -> anyhow::Result<Vec<Option<f64>>> {
    let Some(text) = &args.lean else {
        return Ok(vec![None]);
    };
    let values = list("--lean", text)?;
    if let Some(v) = values.iter().find(|&&v| !(v > 0.0 && v < 90.0)) {
        return Err(bad(format!(
            "command line: --lean: {v} is outside 0 < lean < 90 (degrees)"
        )));
    }
    Ok(values.into_iter().map(Some).collect())
}

/// The drives asked for (`None`: the config's).
fn drives(args: &GridArgs) -> anyhow::Result<Vec<Option<Drive>>> {
    let Some(text) = &args.drive else {
        return Ok(vec![None]);
    };
    text.split(',')
        .map(|d| {
            parse_drive(d)
                .map(Some)
                .map_err(|e| bad(format!("command line: --drive: {e}")))
        })
        .collect()
}

/// The grid of `args` over `config`, with the sensor profiles `sensings` (empty: the config's
/// own sensor fields).
pub fn grid(args: &GridArgs, config: &Config, sensings: &[Sensing]) -> anyhow::Result<Grid> {
    let friction = friction(args, config)?;
    let tau0 = list("--tau0", &args.tau0)?;
    let leans = leans(args)?;
    let drives = drives(args)?;
    let mut strategies = args.strategy.clone();
    strategies.dedup();
    let mut grid = Grid {
        points: Vec::new(),
        configs: Vec::new(),
    };
    let mut profiles: Vec<Option<Sensing>> = Vec::new();
    for &s in sensings {
        if !profiles.contains(&Some(s)) {
            profiles.push(Some(s));
        }
    }
    if profiles.is_empty() {
        profiles.push(None);
    }
    for &strategy in &strategies {
        for &sensing in &profiles {
            for &drive in &drives {
                for &(s, k) in &friction {
                    for &lean in &leans {
                        for &t in &tau0 {
                            let mut c = config.clone();
                            if let Some(p) = sensing {
                                p.apply(&mut c.rig);
                            }
                            set(&mut c, Some(s), Some(k), Some(t));
                            if let Some(d) = drive {
                                c.rig.drive = d;
                            }
                            if let Some(l) = lean {
                                c.planner.lean_rad = l.to_radians();
                            }
                            let point = GridPoint {
                                strategy,
                                sensing: Sensing::identify(&c.rig),
                                drive: c.rig.drive,
                                mu_s: s,
                                mu_k: k,
                                lean_deg: lean
                                    .unwrap_or_else(|| round_sig(c.planner.lean_rad.to_degrees())),
                                tau0: t,
                            };
                            c.validate().map_err(|e| {
                            bad(format!(
                                "command line: grid point {strategy}{} drive {} mu_s {s} mu_k {k} lean {}° tau0 {t}: {}",
                                sensing_words(&sensing_name(point.sensing))
                                    .map(|w| format!(" {w}"))
                                    .unwrap_or_default(),
                                drive_name(point.drive),
                                point.lean_deg,
                                flag_names(&e)
                            ))
                        })?;
                            grid.points.push(point);
                            grid.configs.push(c);
                        }
                    }
                }
            }
        }
    }
    Ok(grid)
}
