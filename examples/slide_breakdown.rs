//! Where a physics run's pushing slide and jams come from: the planner drives the rig through a
//! wrapper that charges each primitive with the instrument increments it caused.
//!
//! `cargo run --release --example slide_breakdown -- WORLD.toml|random:SEED[:FAMILY]`
//! (`IDEAL=1` for the ideal backend, `VERBOSE=1` for every primitive's outcome, `SLIDES=1` for
//! every primitive that slid more than 0.1 mm)

use pullsense::config::Config;
use pullsense::geometry::Vec2;
use pullsense::planner::explore;
use pullsense::probe::{
    ArmGeometry, Insertion, MotionOutcome, Probe, RotationFreedom, Sensors, TraceCommand,
    TraceControl, Turn,
};
use pullsense::sim::Rig;
use pullsense::world::{Family, World, generate};
use std::collections::BTreeMap;

struct Charged {
    rig: Box<dyn Instrumented>,
    by: BTreeMap<&'static str, (u64, f64, u64, f64)>,
}

/// A probe whose instruments can be read (the rig's; zeros for the ideal backend).
trait Instrumented: Probe {
    fn counts(&self) -> pullsense::sim::Instruments;
}

impl Instrumented for Rig {
    fn counts(&self) -> pullsense::sim::Instruments {
        self.instruments()
    }
}

impl Instrumented for pullsense::ideal::IdealProbe {
    fn counts(&self) -> pullsense::sim::Instruments {
        Default::default()
    }
}

impl Charged {
    fn charge<T: std::fmt::Debug>(
        &mut self,
        name: &'static str,
        f: impl FnOnce(&mut dyn Instrumented) -> T,
    ) -> T {
        let before = self.rig.counts();
        let out = f(self.rig.as_mut());
        if std::env::var_os("VERBOSE").is_some() {
            let s = self.rig.sensors();
            let brief = format!("{out:?}");
            println!(
                "{name:<17} joint ({:.4}, {:.4}) angle {:.3} contacts {:?} -> {}",
                s.joint_pos.x,
                s.joint_pos.y,
                s.probe_angle(),
                s.contacts
                    .iter()
                    .map(|c| (c.face, (c.s_m * 1e3).round() / 1e3))
                    .collect::<Vec<_>>(),
                brief.split(", sensors").next().unwrap_or("")
            );
        }
        let after = self.rig.counts();
        let slid = after.pushing_slide_m - before.pushing_slide_m;
        if slid > 1e-4 && std::env::var_os("SLIDES").is_some() {
            let s = self.rig.sensors();
            println!(
                "{name:<17} slid {:.2} mm at t {:.1} s, joint ({:.4}, {:.4}) angle {:.3} contacts {:?}",
                slid * 1e3,
                s.time_s,
                s.joint_pos.x,
                s.joint_pos.y,
                s.probe_angle(),
                s.contacts
                    .iter()
                    .map(|c| (c.face, (c.s_m * 1e3).round() / 1e3))
                    .collect::<Vec<_>>(),
            );
        }
        let e = self.by.entry(name).or_default();
        e.0 += 1;
        e.1 += after.pushing_slide_m - before.pushing_slide_m;
        e.2 += after.jam_events - before.jam_events;
        e.3 += after.sim_time_s - before.sim_time_s;
        out
    }
}

impl Probe for Charged {
    fn arm(&self) -> &ArmGeometry {
        self.rig.arm()
    }
    fn sensors(&self) -> &Sensors {
        self.rig.sensors()
    }
    fn insert(&mut self, d: Insertion) -> MotionOutcome {
        self.charge("insert", |r| r.insert(d))
    }
    fn swing(&mut self, t: Turn, a: f64) -> MotionOutcome {
        self.charge("swing", |r| r.swing(t, a))
    }
    fn rotate_by(&mut self, a: f64) -> MotionOutcome {
        self.charge("rotate_by", |r| r.rotate_by(a))
    }
    fn rotation_freedom(&mut self) -> RotationFreedom {
        self.charge("rotation_freedom", |r| r.rotation_freedom())
    }
    fn trace(
        &mut self,
        cmd: TraceCommand,
        stop: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> MotionOutcome {
        self.charge("trace", |r| r.trace(cmd, stop))
    }
    fn move_free(&mut self, retract: f64, joint: Vec2, angle: f64) -> MotionOutcome {
        if std::env::var_os("VERBOSE").is_some() {
            println!(
                "  move_free to ({:.4}, {:.4}) angle {:.3} retract {:.4}",
                joint.x, joint.y, angle, retract
            );
        }
        self.charge("move_free", |r| r.move_free(retract, joint, angle))
    }
}

fn main() {
    let arg = std::env::args().nth(1).expect("WORLD.toml or random:SEED");
    let world = match arg.strip_prefix("random:") {
        Some(spec) => {
            let (seed, fam) = spec.split_once(':').unwrap_or((spec, "mixed"));
            World::from_file(&generate(
                seed.parse().unwrap(),
                fam.parse::<Family>().unwrap(),
            ))
            .unwrap()
        }
        None => World::from_toml_bytes(&std::fs::read(&arg).unwrap(), &arg).unwrap(),
    };
    let cfg = Config::default();
    let rig: Box<dyn Instrumented> = if std::env::var_os("IDEAL").is_some() {
        Box::new(pullsense::ideal::IdealProbe::new(&world, &cfg.rig).unwrap())
    } else {
        Box::new(Rig::new(&world, &cfg.rig).unwrap())
    };
    let mut p = Charged {
        rig,
        by: BTreeMap::new(),
    };
    let lids: Vec<_> = world.lids().iter().map(|&l| world.lid_points(l)).collect();
    let exp = explore(&mut p, &lids, world.eps(), &cfg.planner);
    println!("{}: {:?}", world.name(), exp.status);
    for (k, (n, slide, jams, time)) in &p.by {
        println!(
            "  {k:<18} {n:>5} calls  slide {:>8.2} mm  jams {jams}  sim {time:>7.1} s",
            slide * 1e3
        );
    }
}
