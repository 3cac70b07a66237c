//! The batch identity every record carries: how many runs the whole batch has, fingerprints of its
//! worlds and of its settings, and the shard that ran the record. Resume and merge compare it.

use super::{BatchJob, Shard};
use crate::eval::RunSettings;
use crate::world::World;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Which batch a record belongs to, and which shard of it ran the record.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct BatchTag {
    /// Runs in the whole batch (every shard).
    pub runs: u64,
    /// Fingerprint of every run's world (name, `eps`, surface, lids), in index order:
    /// 16 hex digits of 64-bit FNV-1a.
    pub worlds: String,
    /// Fingerprint of every run's settings (backend, strategy, the whole configuration, seed),
    /// in index order, the same way.
    pub settings: String,
    /// The shard that ran this record (`1/1` for an unsharded batch and a merged one).
    pub shard: Shard,
}

/// 64-bit FNV-1a, a stable hash (the same on every machine and every Rust version).
#[derive(Debug, Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    fn new() -> Fnv {
        Fnv(0xcbf2_9ce4_8422_2325)
    }

    fn eat(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    fn of(bytes: &[u8]) -> u64 {
        let mut h = Fnv::new();
        h.eat(bytes);
        h.0
    }

    fn hex(self) -> String {
        format!("{:016x}", self.0)
    }
}

fn world_digest(world: &World) -> u64 {
    let mut file = world.to_file();
    file.description = None;
    Fnv::of(&serde_json::to_vec(&file).expect("a world file serialises"))
}

/// Everything that makes a run what it is. The `[success]` criteria are left out: they judge
/// records after the run and change nothing in it, so a batch can be re-judged (`sweep
/// --from-runs` under other criteria) without running it again.
fn settings_digest(s: &RunSettings) -> u64 {
    let mut config = s.config.clone();
    config.success = crate::config::SuccessCriteria::default();
    let text =
        serde_json::to_vec(&(s.backend, s.strategy, &config, s.seed)).expect("settings serialise");
    Fnv::of(&text)
}

impl BatchTag {
    /// The tag of `shard` of the batch made of `jobs` (the whole batch, in index order).
    pub fn of(jobs: &[BatchJob], shard: Shard) -> BatchTag {
        let (mut worlds, mut settings) = (Fnv::new(), Fnv::new());
        // A sweep repeats each world and each grid point's settings many times: digest each once.
        let mut last_world: Option<(&Arc<World>, u64)> = None;
        let mut last_settings: Option<(&RunSettings, u64)> = None;
        for job in jobs {
            let w = match last_world {
                Some((prev, d)) if Arc::ptr_eq(prev, &job.world) => d,
                _ => world_digest(&job.world),
            };
            let s = match last_settings {
                Some((prev, d)) if *prev == job.settings => d,
                _ => settings_digest(&job.settings),
            };
            last_world = Some((&job.world, w));
            last_settings = Some((&job.settings, s));
            worlds.eat(&job.index.to_le_bytes());
            worlds.eat(&w.to_le_bytes());
            settings.eat(&job.index.to_le_bytes());
            settings.eat(&s.to_le_bytes());
        }
        BatchTag {
            runs: jobs.len() as u64,
            worlds: worlds.hex(),
            settings: settings.hex(),
            shard,
        }
    }

    /// This tag for another shard of the same batch.
    pub fn for_shard(&self, shard: Shard) -> BatchTag {
        BatchTag {
            shard,
            ..self.clone()
        }
    }

    /// `None` when `other` is from the same batch split the same way (any shard of it); else what
    /// differs, worded for an error message about `other`.
    pub fn differs_from(&self, other: &BatchTag) -> Option<String> {
        if other.runs != self.runs {
            Some(format!(
                "its batch has {} runs, not {}",
                other.runs, self.runs
            ))
        } else if other.worlds != self.worlds {
            Some(format!(
                "its worlds differ (fingerprint {}, not {}): not the same --worlds",
                other.worlds, self.worlds
            ))
        } else if other.settings != self.settings {
            Some(format!(
                "its settings differ (fingerprint {}, not {}): not the same backend, strategy, friction, tau0, lean, drive, --config or --seed",
                other.settings, self.settings
            ))
        } else if other.shard.n() != self.shard.n() {
            Some(format!(
                "it is from shard {} of a batch split into {} shards, not {}",
                other.shard,
                other.shard.n(),
                self.shard.n()
            ))
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::{RandomSpec, random_worlds};
    use crate::eval::Backend;
    use crate::world::Family;

    fn jobs(seed: u64, noise: u64) -> Vec<BatchJob> {
        let worlds = random_worlds(RandomSpec {
            count: 3,
            family: Family::Pits,
            seed,
        });
        let settings = RunSettings {
            backend: Backend::Ideal,
            seed: noise,
            ..RunSettings::default()
        };
        BatchJob::for_worlds(worlds.into_iter().map(Arc::new), &settings)
    }

    #[test]
    fn the_tag_follows_worlds_and_settings() {
        let a = BatchTag::of(&jobs(1, 0), Shard::WHOLE);
        assert_eq!(a, BatchTag::of(&jobs(1, 0), Shard::WHOLE), "stable");
        assert_eq!(a.runs, 3);
        assert_eq!(a.worlds.len(), 16);
        let other_worlds = BatchTag::of(&jobs(2, 0), Shard::WHOLE);
        assert!(other_worlds.worlds != a.worlds && other_worlds.settings == a.settings);
        assert!(a.differs_from(&other_worlds).unwrap().contains("worlds"));
        let other_seed = BatchTag::of(&jobs(1, 5), Shard::WHOLE);
        assert!(other_seed.worlds == a.worlds && other_seed.settings != a.settings);
        assert!(a.differs_from(&other_seed).unwrap().contains("settings"));
        let two = a.for_shard(Shard::new(2, 2).unwrap());
        assert!(a.differs_from(&two).unwrap().contains("2 shards"));
        let half = a.for_shard(Shard::new(1, 2).unwrap());
        assert_eq!(half.differs_from(&two), None, "same batch, other shard");
    }

    #[test]
    fn the_success_criteria_are_not_part_of_a_runs_identity() {
        let a = BatchTag::of(&jobs(1, 0), Shard::WHOLE);
        let mut judged = jobs(1, 0);
        for j in &mut judged {
            j.settings.config.success.max_pushing_slide_m = 10.0;
        }
        assert_eq!(BatchTag::of(&judged, Shard::WHOLE), a);
        for j in &mut judged {
            j.settings.config.rig.mu_s = 0.9;
        }
        assert!(BatchTag::of(&judged, Shard::WHOLE).settings != a.settings);
    }

    #[test]
    fn the_tag_serialises_with_the_shard_as_text() {
        let t = BatchTag::of(&jobs(1, 0), Shard::new(2, 3).unwrap());
        let json = serde_json::to_string(&t).unwrap();
        assert!(json.contains("\"shard\":\"2/3\""), "{json}");
        assert_eq!(serde_json::from_str::<BatchTag>(&json).unwrap(), t);
    }
}
