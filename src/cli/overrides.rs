//! Command-line overrides of the friction and the reference torque, shared by `run` and `batch`.

use super::io::bad;
use super::results_file::Existing;
use clap::Args;
use pullsense::config::Config;
use pullsense::eval::{Backend, Strategy};

/// The runs of `batch` and `ablate`: which worlds, what drives them, at which friction and
/// torque, how many at once, with which noise seed.
#[derive(Debug, Args)]
pub struct RunsArgs {
    /// Worlds: files, globs, directories, or random:N[:family][@seed] (N generated worlds, seeds
    /// seed..seed+N, family pits|undercut|mixed|slots|shelves, default mixed@0).
    #[arg(long, num_args = 1.., required = true, value_name = "SPEC")]
    pub worlds: Vec<String>,
    #[command(flatten)]
    pub plan: PlanArgs,
    #[command(flatten)]
    pub friction: FrictionArgs,
    /// Worker threads (each run is single-threaded); default: all cores.
    #[arg(short = 'j', long, default_value_t = 0)]
    pub threads: usize,
    /// Seed of the sensor noise (the same for every run).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

/// `--backend`, `--strategy`: what drives the runs of `run` and `batch`.
#[derive(Debug, Clone, Args)]
pub struct PlanArgs {
    /// Probe backend: ideal (exact geometry) or physics (the rapier rig).
    #[arg(long, default_value = "physics")]
    pub backend: Backend,
    /// Planner: pulling (Kaneko–Tsuji), pushing (its twin with the mirrored tracing law) or naive
    /// (the pushing baseline of Fig. 2(a)).
    #[arg(long, default_value = "pulling")]
    pub strategy: Strategy,
}

/// `--resume`, `--overwrite`: what `batch` and `sweep` do with an existing results file.
#[derive(Debug, Clone, Args)]
pub struct ResumeArgs {
    /// Keep the runs already in the results file and run only the missing ones.
    #[arg(long, conflicts_with = "overwrite")]
    pub resume: bool,
    /// Replace a results file that already holds runs.
    #[arg(long)]
    pub overwrite: bool,
}

impl ResumeArgs {
    /// The policy for the results file.
    pub fn existing(&self) -> Existing {
        Existing::from_flags(self.resume, self.overwrite)
    }
}

/// `--mu-s`, `--mu-k`, `--tau0`.
#[derive(Debug, Clone, Args)]
pub struct FrictionArgs {
    /// Static friction (overrides the config; mu_k follows down to it unless given).
    #[arg(long)]
    pub mu_s: Option<f64>,
    /// Kinetic friction (overrides the config).
    #[arg(long)]
    pub mu_k: Option<f64>,
    /// Reference torque tau0, N·m (overrides the config).
    #[arg(long)]
    pub tau0: Option<f64>,
}

impl FrictionArgs {
    /// `config` with the overrides applied and validated (bad values are bad input).
    pub fn apply(&self, config: &Config) -> anyhow::Result<Config> {
        let mut config = config.clone();
        set(&mut config, self.mu_s, self.mu_k, self.tau0);
        config
            .validate()
            .map_err(|e| bad(format!("command line: {}", flag_names(&e))))?;
        Ok(config)
    }
}

/// Put friction and torque values into `config` (mu_k follows mu_s down unless given).
pub fn set(config: &mut Config, mu_s: Option<f64>, mu_k: Option<f64>, tau0: Option<f64>) {
    if let Some(v) = mu_s {
        config.rig.mu_s = v;
        if mu_k.is_none() {
            config.rig.mu_k = config.rig.mu_k.min(v);
        }
    }
    if let Some(v) = mu_k {
        config.rig.mu_k = v;
    }
    if let Some(v) = tau0 {
        config.rig.tau0_nm = v;
    }
}

/// A config validation message with the overridable fields named as their flags.
pub fn flag_names(message: &str) -> String {
    message
        .replace("rig.mu_s", "--mu-s")
        .replace("rig.mu_k", "--mu-k")
        .replace("rig.tau0_nm", "--tau0")
        .replace("rig.drive", "--drive")
}
