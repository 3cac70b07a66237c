//! [`Episode`]: one world explored one primitive at a time by whoever chooses the primitives (a
//! learned agent, a planner on a [`Stepper`](crate::planner::Stepper)), each step rewarded with
//! the touchable length its sensed contacts newly cover. What a Gymnasium environment steps.

use super::{Backend, Metrics, SensedCoverage, score};
use crate::config::Config;
use crate::geometry::{ProbeShape, Vec2};
use crate::ideal::IdealProbe;
use crate::oracle::{Touchability, touchability};
use crate::planner::{Exploration, Setup};
use crate::probe::{ArmGeometry, Command, Probe, Reply, Sensors, TraceControl};
use crate::sim::Rig;
use crate::world::World;

/// One world on one backend, stepped a primitive at a time and scored as it goes.
pub struct Episode {
    world: World,
    probe: Box<dyn Probe>,
    config: Config,
    seed: u64,
    lids: Vec<(Vec2, Vec2)>,
    touch: Touchability,
    coverage: SensedCoverage,
    primitives: usize,
    sim_time_s: f64,
}

impl std::fmt::Debug for Episode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Episode")
            .field("world", &self.world.name())
            .field("primitives", &self.primitives)
            .field("covered_m", &self.coverage.covered_m())
            .finish()
    }
}

impl Episode {
    /// Build the backend for `world` (the rig's sensor noise seeded by `seed`), compute the
    /// oracle for the probe it sized, and start with nothing covered.
    pub fn new(
        world: &World,
        backend: Backend,
        config: &Config,
        seed: u64,
    ) -> Result<Episode, String> {
        let probe = Episode::backend(world, backend, config, seed)?;
        let shape = ProbeShape {
            length_m: probe.arm().probe_m,
            radius_m: match backend {
                Backend::Physics => config.rig.probe.radius_m,
                Backend::Ideal => 0.0,
            },
        };
        let touch = touchability(world, shape, &config.oracle);
        let coverage = SensedCoverage::new(world, &touch);
        let sim_time_s = probe.sensors().time_s;
        Ok(Episode {
            world: world.clone(),
            probe,
            config: config.clone(),
            seed,
            lids: world.lids().iter().map(|&l| world.lid_points(l)).collect(),
            touch,
            coverage,
            primitives: 0,
            sim_time_s,
        })
    }

    /// The bare backend an episode steps (the rig's sensor noise seeded by `seed`).
    pub fn backend(
        world: &World,
        backend: Backend,
        config: &Config,
        seed: u64,
    ) -> Result<Box<dyn Probe>, String> {
        let mut rig_cfg = config.rig.clone();
        rig_cfg.noise_seed = seed;
        Ok(match backend {
            Backend::Physics => Box::new(Rig::new(world, &rig_cfg).map_err(|e| e.to_string())?),
            Backend::Ideal => {
                Box::new(IdealProbe::new(world, &rig_cfg).map_err(|e| e.to_string())?)
            }
        })
    }

    /// Fly `cmd` (a trace's samples also go to `watch`, which may stop it) and score every
    /// contact it sensed: the reply, and the touchable length newly covered, metres.
    pub fn step(
        &mut self,
        cmd: &Command,
        watch: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> (Reply, f64) {
        let coverage = &mut self.coverage;
        let mut gained = 0.0;
        let mut sense = |s: &Sensors, gained: &mut f64| {
            for c in &s.contacts {
                *gained += coverage.mark(s.contact_point(c));
            }
        };
        let reply = cmd.apply(self.probe.as_mut(), &mut |s| {
            sense(s, &mut gained);
            watch(s)
        });
        match &reply {
            Reply::Motion(m) => sense(&m.sensors, &mut gained),
            Reply::Freedom(f) => {
                if let Some(s) = &f.blocked {
                    sense(s, &mut gained);
                }
                sense(self.probe.sensors(), &mut gained);
            }
        }
        self.primitives += 1;
        self.sim_time_s = self.probe.sensors().time_s;
        (reply, gained)
    }

    /// The latest sensor snapshot.
    pub fn sensors(&self) -> &Sensors {
        self.probe.sensors()
    }

    /// The arm and probe geometry.
    pub fn arm(&self) -> ArmGeometry {
        *self.probe.arm()
    }

    /// The lids `(A0, B0)`, metres.
    pub fn lids(&self) -> &[(Vec2, Vec2)] {
        &self.lids
    }

    /// What a planner may know before it starts (the episode's seed is the planner's).
    pub fn setup(&self) -> Setup<'_> {
        Setup {
            lids: &self.lids,
            eps: self.world.eps(),
            arm: *self.probe.arm(),
            config: &self.config.planner,
            seed: self.seed,
        }
    }

    /// Primitives flown so far.
    pub fn primitives(&self) -> usize {
        self.primitives
    }

    /// Simulated time so far, seconds.
    pub fn sim_time_s(&self) -> f64 {
        self.sim_time_s
    }

    /// The sensed coverage so far.
    pub fn coverage(&self) -> &SensedCoverage {
        &self.coverage
    }

    /// The oracle for the probe this backend sized.
    pub fn touchability(&self) -> &Touchability {
        &self.touch
    }

    /// The scores of an exploration of this episode's world (a stepped planner's output).
    pub fn score(&self, exp: &Exploration) -> Metrics {
        score(&self.world, &self.touch, exp)
    }

    /// The world's name.
    pub fn world_name(&self) -> &str {
        self.world.name()
    }
}
