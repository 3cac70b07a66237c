//! Command-line parsing and dispatch; the only code that touches files.
//!
//! Exit codes: 0 success, 1 a command failed, 2 bad input (a malformed world or config, an
//! impossible parameter). Errors print as one line on stderr.

mod ablate_cmd;
mod batch_cmd;
mod compare_cmd;
mod io;
mod merge_cmd;
mod overrides;
mod replay_cmd;
mod results_file;
mod results_read;
mod rig_cmd;
mod run_cmd;
mod shard_flag;
mod sweep_cmd;
mod sweep_grid;
mod sweep_report;
mod world_cmd;
mod world_spec;

use clap::{Parser, Subcommand};
use std::path::PathBuf;

pub use io::BadInput;

/// pullsense: the Kaneko–Tsuji pulling-motion tactile-sensing planner under rapier2d physics.
#[derive(Debug, Parser)]
#[command(name = "pullsense", version, about, long_about = None)]
pub struct Cli {
    /// Configuration file (TOML); any field left out keeps its embedded default.
    #[arg(long, global = true, value_name = "FILE")]
    config: Option<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check, generate, inspect and draw worlds.
    #[command(subcommand)]
    World(world_cmd::WorldCommand),
    /// Explore one world with the pulling-motion planner and score it against the oracle.
    Run(run_cmd::RunArgs),
    /// Run many worlds in parallel and summarise: success rate, coverage, errors, friction events.
    Batch(batch_cmd::BatchArgs),
    /// Re-run one record of a results file, check it reproduces, and write its replay page.
    Replay(replay_cmd::ReplayArgs),
    /// Sweep strategy × drive × friction × lean × reference torque over worlds: CSV, plots, and the
    /// recommended tau0 and lean band.
    Sweep(Box<sweep_cmd::SweepArgs>),
    /// Leave each named planner rule out in turn and compare with the full planner.
    Ablate(ablate_cmd::AblateArgs),
    /// Merge the results files of a sharded batch or sweep (`--shard`) into one, in index order.
    Merge(merge_cmd::MergeArgs),
    /// Judge a change: pair two batches' runs by world and test whether NEW is worse.
    Compare(compare_cmd::CompareArgs),
    /// Look at the physics rig on a world.
    #[command(subcommand)]
    Rig(rig_cmd::RigCommand),
    /// Print the embedded default configuration.
    Config,
}

/// Run the command line; returns the process exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(e) => {
            let code = if e.downcast_ref::<BadInput>().is_some() {
                2
            } else {
                1
            };
            eprintln!("error: {}", one_line(&e));
            code
        }
    }
}

fn one_line(e: &anyhow::Error) -> String {
    let chain: Vec<String> = e.chain().map(|c| c.to_string()).collect();
    chain
        .join(": ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

fn run(cli: Cli) -> anyhow::Result<i32> {
    let config = io::load_config(cli.config.as_deref())?;
    match cli.command {
        Command::World(cmd) => world_cmd::run(cmd, &config),
        Command::Rig(cmd) => rig_cmd::run(cmd, &config),
        Command::Run(args) => run_cmd::run(args, &config),
        Command::Batch(args) => batch_cmd::run(args, &config),
        Command::Sweep(args) => sweep_cmd::run(*args, &config),
        Command::Ablate(args) => ablate_cmd::run(args, &config),
        Command::Merge(args) => merge_cmd::run(args, &config),
        Command::Replay(args) => replay_cmd::run(args, &config),
        Command::Compare(args) => compare_cmd::run(args, &config),
        Command::Config => {
            print!("{}", pullsense::config::DEFAULT_CONFIG_TOML);
            Ok(0)
        }
    }
}
