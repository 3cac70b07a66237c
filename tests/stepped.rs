//! A planner driven one primitive at a time (`planner::Stepper`) is the same run as a direct
//! one, and an `eval::Episode`'s reward is the touchable length its sensed contacts newly cover:
//! nothing for a motion that touches nothing, the contour it felt for one that does.

use pullsense::config::Config;
use pullsense::eval::{Backend, Episode, RunSettings, Strategy, run_world};
use pullsense::geometry::v2;
use pullsense::ideal::IdealProbe;
use pullsense::planner::{Next, Planner, PullingPlanner, Setup, Stepper};
use pullsense::probe::{Command, Insertion, Probe, TraceControl};
use pullsense::world::{Family, World, generate};
use std::sync::Arc;

fn world(name: &str) -> World {
    let text = std::fs::read_to_string(format!("worlds/{name}.toml")).unwrap();
    World::from_toml_str(&text, name).unwrap()
}

fn direct_and_stepped(
    w: &World,
) -> (
    pullsense::planner::Exploration,
    pullsense::planner::Exploration,
) {
    let cfg = Config::default();
    let lids: Vec<_> = w.lids().iter().map(|&l| w.lid_points(l)).collect();
    let mut a = IdealProbe::new(w, &cfg.rig).unwrap();
    let setup = Setup {
        lids: &lids,
        eps: w.eps(),
        arm: *a.arm(),
        config: &cfg.planner,
        seed: 0,
    };
    let direct = PullingPlanner.explore(&mut a, &setup);
    let mut b = IdealProbe::new(w, &cfg.rig).unwrap();
    let stepper = Stepper::start(Arc::new(PullingPlanner), &setup, b.sensors());
    let stepped = stepper.run(&mut b).unwrap();
    (direct, stepped)
}

#[test]
fn a_stepped_planner_explores_exactly_as_a_direct_one() {
    for w in [world("v-groove"), world("undercut-pocket")] {
        let (direct, stepped) = direct_and_stepped(&w);
        assert!(!direct.w1.is_empty(), "{}", w.name());
        assert_eq!(direct, stepped, "{}", w.name());
    }
}

#[test]
fn a_dropped_stepper_ends_its_planner_quietly() {
    let w = world("v-groove");
    let cfg = Config::default();
    let ep = Episode::new(&w, Backend::Ideal, &cfg, 0).unwrap();
    let mut s = Stepper::start(Arc::new(PullingPlanner), &ep.setup(), ep.sensors());
    assert!(matches!(s.request(), Next::Command(_)));
    drop(s);
}

#[test]
fn the_reward_is_zero_in_free_space_and_the_felt_contour_on_contact() {
    let w = world("v-groove");
    let ep_cfg = Config::default();
    let mut ep = Episode::new(&w, Backend::Ideal, &ep_cfg, 0).unwrap();
    let (a, b) = ep.lids()[0];
    let mid = (a + b) / 2.0;
    let above = mid + v2(0.0, ep.arm().probe_m + 0.02);
    let angle = -std::f64::consts::FRAC_PI_2;
    let (_, r) = ep.step(
        &Command::MoveFree {
            retract_m: 0.01,
            joint: above,
            angle_rad: angle,
        },
        &mut |_| TraceControl::Continue,
    );
    assert_eq!(r, 0.0, "a free move above the lid touches nothing");
    let (reply, r) = ep.step(&Command::Insert(Insertion::slow(0.5)), &mut |_| {
        TraceControl::Continue
    });
    let touched = reply.motion().unwrap().sensors.tip().is_some();
    assert!(touched, "the insertion reaches the groove");
    let tol = w.eps().max(1e-3);
    assert!(
        r > 1.5 * tol && r <= 2.0 * tol + 1e-3,
        "one touch covers about 2·tol of contour: {r}"
    );
    // The same touch again covers nothing new.
    let (_, r2) = ep.step(&Command::Insert(Insertion::slow(0.5)), &mut |_| {
        TraceControl::Continue
    });
    assert_eq!(r2, 0.0);
    assert_eq!(ep.primitives(), 3);
}

#[test]
fn the_pulling_planner_stepped_through_an_episode_covers_what_it_traced() {
    let cfg = Config::default();
    let w = World::from_file(&generate(3, Family::Mixed)).unwrap();
    let mut ep = Episode::new(&w, Backend::Ideal, &cfg, 0).unwrap();
    let mut s = Stepper::start(Arc::new(PullingPlanner), &ep.setup(), ep.sensors());
    let mut total = 0.0;
    let exp = loop {
        match s.request() {
            Next::Command(c) => {
                let (reply, r) = ep.step(&c, &mut |x| s.sample(x));
                total += r;
                s.reply(reply, ep.sensors());
            }
            Next::Done(e) => break *e,
            Next::Failed(m) => panic!("{m}"),
        }
    };
    let direct = run_world(
        &w,
        &RunSettings {
            backend: Backend::Ideal,
            strategy: Strategy::PULLING,
            config: cfg.clone(),
            seed: 0,
        },
    )
    .record;
    let m = ep.score(&exp);
    assert_eq!(
        ep.primitives() as u64,
        direct.primitives,
        "same primitives as the bench's run"
    );
    assert!((m.coverage - direct.metrics.coverage).abs() < 1e-6);
    assert!((total - ep.coverage().covered_m()).abs() < 1e-9);
    assert!(
        ep.coverage().fraction() > 0.9,
        "the sensed contacts cover what the planner traced: {}",
        ep.coverage().fraction()
    );
}
