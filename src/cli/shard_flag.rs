//! `--shard K/N|slurm`, shared by `batch` and `sweep`: which part of the batch this process runs.

use super::io::bad;
use clap::Args;
use pullsense::batch::{Shard, SlurmArrayEnv};

/// `--shard`.
#[derive(Debug, Clone, Args)]
pub struct ShardFlag {
    /// Run only shard K of N (K from 1): the runs whose index is K-1 modulo N. `slurm` takes K and
    /// N from the array job's SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT.
    /// Merge the shards' results files with `pullsense merge`.
    #[arg(long, value_name = "K/N|slurm")]
    pub shard: Option<String>,
}

impl ShardFlag {
    /// The shard to run (`1/1` without the flag); bad input names the flag and the rule.
    pub fn resolve(&self) -> anyhow::Result<Shard> {
        let Some(text) = self.shard.as_deref() else {
            return Ok(Shard::WHOLE);
        };
        let shard = if text == "slurm" {
            let var = |name: &str| std::env::var(name).ok();
            let (id, min, count, step) = (
                var("SLURM_ARRAY_TASK_ID"),
                var("SLURM_ARRAY_TASK_MIN"),
                var("SLURM_ARRAY_TASK_COUNT"),
                var("SLURM_ARRAY_TASK_STEP"),
            );
            Shard::from_slurm(SlurmArrayEnv {
                task_id: id.as_deref(),
                task_min: min.as_deref(),
                task_count: count.as_deref(),
                task_step: step.as_deref(),
            })
        } else {
            Shard::parse(text)
        };
        shard.map_err(|e| bad(format!("command line: --shard {text}: {e}")))
    }
}
