//! Shards: a deterministic split of a batch's runs by index, so that N machines each run one part.
//!
//! Shard `K/N` (K counted from 1, as `cargo nextest --partition count:K/N`) holds the runs whose
//! index is `K - 1` modulo `N`: the N shards together hold every run exactly once, and a grid
//! point's runs spread over all shards, so the shards take about as long as each other.

use super::BatchJob;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Shard `k` of `n` (`1 <= k <= n`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub struct Shard {
    k: u64,
    n: u64,
}

/// The Slurm array variables a shard is read from (each `None` when unset).
#[derive(Debug, Clone, Copy, Default)]
pub struct SlurmArrayEnv<'a> {
    /// `SLURM_ARRAY_TASK_ID`.
    pub task_id: Option<&'a str>,
    /// `SLURM_ARRAY_TASK_MIN`.
    pub task_min: Option<&'a str>,
    /// `SLURM_ARRAY_TASK_COUNT`.
    pub task_count: Option<&'a str>,
    /// `SLURM_ARRAY_TASK_STEP` (1 when unset).
    pub task_step: Option<&'a str>,
}

impl Shard {
    /// The whole batch as one shard (`1/1`).
    pub const WHOLE: Shard = Shard { k: 1, n: 1 };

    /// Shard `k` of `n`; an error names the rule when `k` is not in `1..=n`.
    pub fn new(k: u64, n: u64) -> Result<Shard, String> {
        if n == 0 {
            return Err(format!("{k}/{n}: N is 0 (rule: N >= 1)"));
        }
        if k == 0 || k > n {
            return Err(format!(
                "{k}/{n}: K is outside 1..={n} (rule: shards count from 1, 1 <= K <= N)"
            ));
        }
        Ok(Shard { k, n })
    }

    /// Parse `K/N`.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let whole = |s: &str, what: &str| {
            s.trim()
                .parse::<u64>()
                .map_err(|_| format!("`{text}`: {what} `{s}` is not a whole number"))
        };
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| format!("`{text}` is not K/N (for example 2/8) or `slurm`"))?;
        Shard::new(whole(k, "K")?, whole(n, "N")?)
    }

    /// The shard of a Slurm array task: `K = (TASK_ID - TASK_MIN) / TASK_STEP + 1`,
    /// `N = TASK_COUNT`. An error names the variable that is missing or wrong.
    pub fn from_slurm(env: SlurmArrayEnv<'_>) -> Result<Shard, String> {
        let var = |v: Option<&str>, name: &str| -> Result<u64, String> {
            let v = v.ok_or_else(|| {
                format!(
                    "{name} is not set (--shard slurm runs inside a Slurm array job, e.g. sbatch --array=0-3; elsewhere pass --shard K/N)"
                )
            })?;
            v.trim()
                .parse::<u64>()
                .map_err(|_| format!("{name} `{v}` is not a whole number"))
        };
        let id = var(env.task_id, "SLURM_ARRAY_TASK_ID")?;
        let min = var(env.task_min, "SLURM_ARRAY_TASK_MIN")?;
        let count = var(env.task_count, "SLURM_ARRAY_TASK_COUNT")?;
        let step = match env.task_step {
            Some(s) => var(Some(s), "SLURM_ARRAY_TASK_STEP")?.max(1),
            None => 1,
        };
        if id < min || (id - min) % step != 0 {
            return Err(format!(
                "SLURM_ARRAY_TASK_ID {id} is not on the array's range (min {min}, step {step})"
            ));
        }
        let k = (id - min) / step + 1;
        Shard::new(k, count).map_err(|_| {
            format!(
                "SLURM_ARRAY_TASK_ID {id} is task {k} of an array of SLURM_ARRAY_TASK_COUNT {count} tasks; submit the shards as one contiguous array (--array=0-{})",
                count.saturating_sub(1)
            )
        })
    }

    /// K, counted from 1.
    pub fn k(self) -> u64 {
        self.k
    }

    /// N, the number of shards.
    pub fn n(self) -> u64 {
        self.n
    }

    /// Whether run `index` belongs to this shard.
    pub fn holds(self, index: u64) -> bool {
        index % self.n == self.k - 1
    }

    /// The shard of `n` that holds run `index`.
    pub fn of_index(index: u64, n: u64) -> Shard {
        let n = n.max(1);
        Shard {
            k: index % n + 1,
            n,
        }
    }

    /// This shard's jobs, in index order.
    pub fn select(self, jobs: &[BatchJob]) -> Vec<BatchJob> {
        jobs.iter()
            .filter(|j| self.holds(j.index))
            .cloned()
            .collect()
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

impl From<Shard> for String {
    fn from(s: Shard) -> String {
        s.to_string()
    }
}

impl TryFrom<String> for Shard {
    type Error = String;
    fn try_from(s: String) -> Result<Shard, String> {
        Shard::parse(&s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_refuse() {
        assert_eq!(Shard::parse("2/4").unwrap(), Shard { k: 2, n: 4 });
        assert_eq!(Shard::parse("1/1").unwrap(), Shard::WHOLE);
        for bad in ["0/4", "5/4", "1/0", "2", "a/4", "2/b", "-1/4", "1/2/3"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        assert!(Shard::parse("0/4").unwrap_err().contains("count from 1"));
    }

    #[test]
    fn every_index_is_in_exactly_one_shard() {
        for n in 1..=7 {
            for i in 0..50 {
                let owners: Vec<u64> = (1..=n)
                    .filter(|&k| Shard::new(k, n).unwrap().holds(i))
                    .collect();
                assert_eq!(owners.len(), 1, "index {i} of {n} shards: {owners:?}");
                assert_eq!(Shard::of_index(i, n).k(), owners[0]);
            }
        }
    }

    #[test]
    fn slurm_variables_give_k_and_n() {
        let env = |id, min, count, step| SlurmArrayEnv {
            task_id: id,
            task_min: min,
            task_count: count,
            task_step: step,
        };
        let s = Shard::from_slurm(env(Some("3"), Some("0"), Some("4"), None)).unwrap();
        assert_eq!(s.to_string(), "4/4");
        let s = Shard::from_slurm(env(Some("11"), Some("10"), Some("4"), Some("1"))).unwrap();
        assert_eq!(s.to_string(), "2/4");
        let s = Shard::from_slurm(env(Some("4"), Some("0"), Some("3"), Some("2"))).unwrap();
        assert_eq!(s.to_string(), "3/3");
        let e = Shard::from_slurm(env(None, Some("0"), Some("4"), None)).unwrap_err();
        assert!(e.contains("SLURM_ARRAY_TASK_ID is not set"), "{e}");
        let e = Shard::from_slurm(env(Some("1"), Some("0"), None, None)).unwrap_err();
        assert!(e.contains("SLURM_ARRAY_TASK_COUNT is not set"), "{e}");
        let e = Shard::from_slurm(env(Some("7"), Some("0"), Some("4"), None)).unwrap_err();
        assert!(e.contains("contiguous"), "{e}");
        assert!(Shard::from_slurm(env(Some("x"), Some("0"), Some("4"), None)).is_err());
    }

    #[test]
    fn shards_serialise_as_k_slash_n() {
        let s = Shard::new(3, 8).unwrap();
        assert_eq!(serde_json::to_string(&s).unwrap(), "\"3/8\"");
        assert_eq!(serde_json::from_str::<Shard>("\"3/8\"").unwrap(), s);
        assert!(serde_json::from_str::<Shard>("\"9/8\"").is_err());
    }
}
