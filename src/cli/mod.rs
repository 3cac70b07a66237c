//! Command-line parsing and dispatch; the only code that touches files.
//!
//! Exit codes: 0 success, 1 a command failed, 2 bad input (a malformed world or config, an
//! impossible parameter). Errors print as one line on stderr.

mod ablate_cmd;
mod batch_cmd;
mod compare_cmd;
mod export_cmd;
mod io;
mod merge_cmd;
mod overrides;
mod progress;
mod replay_cmd;
mod report_cmd;
mod results_file;
mod results_read;
mod rig_cmd;
mod run_cmd;
mod shard_flag;
mod sweep_cmd;
mod sweep_grid;
mod sweep_report;
mod tune_cmd;
mod tune_param;
mod tune_report;
mod world_cmd;
mod world_spec;

use clap::{CommandFactory, Parser, Subcommand};
use std::path::PathBuf;

pub use io::BadInput;

/// pullsense: the Kaneko–Tsuji pulling-motion tactile-sensing planner under rapier2d physics.
#[derive(Debug, Parser)]
#[command(
    name = "pullsense",
    version = version(),
    about,
    long_about = None,
    after_help = "Examples:
  pullsense world check worlds/*.toml
  pullsense run worlds/v-groove.toml --svg run.svg --html run.html
  pullsense batch --worlds random:20 -o runs.jsonl
  pullsense replay runs.jsonl --index 3 --html run3.html

Exit codes: 0 done, 1 a command failed (a run errored, a comparison found NEW worse),
2 bad input (the one-line error names the file, the field and the rule).
The manual: docs/guide.md."
)]
pub struct Cli {
    /// Configuration file (TOML); any field left out keeps its embedded default.
    #[arg(long, global = true, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Sensor profile, overriding the config's sensor fields: ideal (noise-free, the default),
    /// skin-arm (joint-torque sensing and a tactile skin), or one of its effects alone
    /// (force-noise, position-noise, encoder-noise, torque-noise, tactile-rate); PROFILE*K for
    /// K times the noise and 1/K the tactile rate. `sweep` takes a comma-separated list, one
    /// grid axis. See docs/sensing.md.
    #[arg(long, global = true, value_name = "PROFILE", value_delimiter = ',')]
    sensing: Vec<pullsense::sim::Sensing>,
    /// No progress and no notes on stderr (results and errors still print).
    #[arg(short, long, global = true)]
    quiet: bool,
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
    /// Race candidate values of tau0, the lean or a speed per friction setting: paired tests drop
    /// the worse after each block of worlds, leaving the band to use.
    Tune(Box<tune_cmd::TuneArgs>),
    /// Leave each named planner rule out in turn and compare with the full planner.
    Ablate(ablate_cmd::AblateArgs),
    /// Merge the results files of a sharded batch or sweep (`--shard`) into one, in index order.
    Merge(merge_cmd::MergeArgs),
    /// Judge a change: pair two batches' runs by world and test whether NEW is worse.
    Compare(compare_cmd::CompareArgs),
    /// Write a results file as CSV, one flat row per run.
    Export(export_cmd::ExportArgs),
    /// Render the results document from committed results files (or check it is up to date).
    Report(report_cmd::ReportArgs),
    /// Look at the physics rig on a world.
    #[command(subcommand)]
    Rig(rig_cmd::RigCommand),
    /// Print the embedded default configuration.
    #[command(after_help = "Examples:
  pullsense config > my.toml          # edit, keep only what you change
  pullsense --config my.toml batch --worlds random:20 -o runs.jsonl")]
    Config,
    /// List the planner's rules: name, part of the loop, how each is switched off.
    #[command(after_help = "Examples:
  pullsense rules                     # one line per rule
  pullsense rules --markdown > docs/rules.md")]
    Rules {
        /// Print the full rule list (what, why, where, switch) as Markdown.
        #[arg(long)]
        markdown: bool,
    },
    /// Print a shell completion script.
    #[command(after_help = "Examples:
  pullsense completions bash > ~/.local/share/bash-completion/completions/pullsense
  pullsense completions zsh > ~/.zfunc/_pullsense
  pullsense completions fish > ~/.config/fish/completions/pullsense.fish")]
    Completions {
        /// The shell: bash, zsh, fish, elvish or powershell.
        shell: clap_complete::Shell,
    },
    /// Write the manual pages (roff): pullsense(1) and one per subcommand.
    #[command(after_help = "Examples:
  pullsense man --dir ~/.local/share/man/man1 && man pullsense
  pullsense man | man -l -             # just pullsense(1), to standard output")]
    Man {
        /// Write pullsense.1 and pullsense-SUBCOMMAND.1 here (default: pullsense.1 to standard
        /// output).
        #[arg(long, value_name = "DIR")]
        dir: Option<PathBuf>,
    },
}

/// `0.1.0 (3f2a9c1d0e4b)`.
fn version() -> &'static str {
    static V: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    V.get_or_init(pullsense::build_info::describe)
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
    progress::set_quiet(cli.quiet);
    let mut config = io::load_config(cli.config.as_deref())?;
    // A sweep takes its profiles as a grid axis; every other command takes one.
    let sweep = matches!(cli.command, Command::Sweep(_));
    if cli.sensing.len() > 1 && !sweep {
        return Err(io::bad(format!(
            "command line: --sensing: {} profiles given (rule: a list of profiles is a grid axis of `sweep`; other commands take one)",
            cli.sensing.len()
        )));
    }
    if let (false, Some(sensing)) = (sweep, cli.sensing.first()) {
        sensing.apply(&mut config.rig);
    }
    let config_given = cli.config.is_some() || !cli.sensing.is_empty();
    match cli.command {
        Command::World(cmd) => world_cmd::run(cmd, &config),
        Command::Rig(cmd) => rig_cmd::run(cmd, &config),
        Command::Run(args) => run_cmd::run(args, &config),
        Command::Batch(args) => batch_cmd::run(args, &config),
        Command::Sweep(args) => sweep_cmd::run(*args, &config, &cli.sensing),
        Command::Tune(args) => tune_cmd::run(*args, &config),
        Command::Ablate(args) => ablate_cmd::run(args, &config),
        Command::Merge(args) => merge_cmd::run(args, &config),
        Command::Replay(args) => replay_cmd::run(args, &config, config_given),
        Command::Compare(args) => compare_cmd::run(args, &config),
        Command::Export(args) => export_cmd::run(args),
        Command::Report(args) => report_cmd::run(args),
        Command::Config => {
            print!("{}", pullsense::config::DEFAULT_CONFIG_TOML);
            Ok(0)
        }
        Command::Rules { markdown } => {
            rules(markdown);
            Ok(0)
        }
        Command::Completions { shell } => {
            clap_complete::generate(
                shell,
                &mut Cli::command(),
                "pullsense",
                &mut std::io::stdout(),
            );
            Ok(0)
        }
        Command::Man { dir } => man(dir.as_deref()),
    }
}

/// `pullsense rules`: the registry, one line per rule, or as Markdown.
fn rules(markdown: bool) {
    use pullsense::planner::rules::{self, Switch};
    if markdown {
        print!("{}", rules::markdown());
        return;
    }
    println!("{:<24} {:<12} switch", "rule", "part");
    for r in rules::rules() {
        let switch = match r.switch {
            Switch::Pass(_) => "planner.passes",
            Switch::Fallback(_) => "planner.fallbacks",
            Switch::Setting(s) => s.text(),
            Switch::Core(_) => "core (always on)",
            Switch::Rig => "rig (always on)",
        };
        println!("{:<24} {:<12} {switch}", r.name, r.group.key());
    }
}

/// `pullsense man`: pullsense(1) to standard output, or every page into `dir`.
fn man(dir: Option<&std::path::Path>) -> anyhow::Result<i32> {
    use anyhow::Context;
    let cmd = Cli::command();
    let Some(dir) = dir else {
        clap_mangen::Man::new(cmd).render(&mut std::io::stdout())?;
        return Ok(0);
    };
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    clap_mangen::generate_to(cmd, dir)
        .with_context(|| format!("writing into {}", dir.display()))?;
    let pages = std::fs::read_dir(dir)
        .map(|d| {
            d.filter_map(Result::ok)
                .filter(|e| e.path().extension().is_some_and(|x| x == "1"))
                .count()
        })
        .unwrap_or(0);
    eprintln!("man: {pages} pages in {}", dir.display());
    Ok(0)
}
