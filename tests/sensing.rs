//! The sensor model and its profiles on the rig: phantom contacts read zero where the skin
//! cannot invent one and fire where it can, the driver's debounce holds them back, a slow skin
//! reports where a contact was felt, and a planner under phantoms records no point off the
//! surface.

mod common;

use pullsense::config::Config;
use pullsense::eval::{Backend, RunSettings, Strategy, run_world};
use pullsense::geometry::v2;
use pullsense::probe::{Insertion, Probe};
use pullsense::sim::{Rig, RigConfig, Sensing};
use std::f64::consts::FRAC_PI_2;

/// A rig on v-groove with the probe held in free space, 2 cm above the lid, for 1 s.
fn held_in_the_air(cfg: &RigConfig) -> Rig {
    let w = common::hand_made("v-groove");
    let mut rig = Rig::new(&w, cfg).unwrap();
    let l = rig.arm().probe_m;
    rig.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
    rig.hold(1.0);
    rig
}

fn profile(text: &str) -> RigConfig {
    let mut cfg = RigConfig::default();
    text.parse::<Sensing>().unwrap().apply(&mut cfg);
    cfg
}

#[test]
fn phantoms_read_zero_where_the_skin_cannot_invent_a_contact_and_fire_where_it_can() {
    // Noise-free, and noise on a continuous skin (it rides only on real contacts): none.
    for cfg in [
        RigConfig::default(),
        RigConfig {
            force_noise_n: 0.04,
            ..RigConfig::default()
        },
        profile("skin-arm"),
    ] {
        let i = held_in_the_air(&cfg).instruments();
        assert_eq!((i.phantom_readings, i.phantom_contacts), (0, 0), "{cfg:?}");
    }
    // Taxels read with noise at 2.5 sigma under the threshold: phantom readings, and with no
    // debounce every one reaches the planner; a debounce of 3 samples holds most back.
    let noisy = |confirm| RigConfig {
        taxel_spacing_m: 0.005,
        force_noise_n: 0.02,
        confirm_samples: confirm,
        ..RigConfig::default()
    };
    let raw = held_in_the_air(&noisy(1)).instruments();
    assert!(raw.phantom_readings > 100, "{raw:?}");
    assert_eq!(raw.phantom_contacts, raw.phantom_readings);
    let debounced = held_in_the_air(&noisy(3)).instruments();
    assert!(debounced.phantom_readings > 100, "{debounced:?}");
    assert!(
        debounced.phantom_contacts * 20 < debounced.phantom_readings,
        "{debounced:?}"
    );
}

#[test]
fn a_slow_skin_holds_its_sample_and_says_where_it_was_taken() {
    let cfg = profile("tactile-rate");
    assert_eq!(cfg.tactile_rate_hz, 100.0);
    let w = common::hand_made("v-groove");
    let mut rig = Rig::new(&w, &cfg).unwrap();
    let l = rig.arm().probe_m;
    rig.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
    let out = rig.insert(Insertion::slow(0.5));
    let s = &out.sensors;
    let tip = s.tip_point().expect("a touch");
    // Where it was felt: on the rig's own contact, even if the arm moved since the sample.
    let exact = rig.contacts().iter().map(|c| c.point).fold(
        None,
        |best: Option<pullsense::geometry::Vec2>, p| {
            Some(match best {
                Some(b) if (b - tip).norm() <= (p - tip).norm() => b,
                _ => p,
            })
        },
    );
    assert!((exact.unwrap() - tip).norm() < 5e-4, "{tip:?} vs {exact:?}");
    // Between samples the contacts do not change; every tenth step they may.
    let mut changes = 0;
    let mut last = rig.sensors().contacts.clone();
    for _ in 0..100 {
        rig.hold(0.001);
        if rig.sensors().contacts != last {
            changes += 1;
            last = rig.sensors().contacts.clone();
        }
    }
    assert!(changes <= 10, "{changes} changes in 100 steps at 100 Hz");
    assert!(rig.sensors().tactile_pose.is_some() || changes > 0);
}

#[test]
fn the_debounce_costs_travel_on_every_touch() {
    let travel = |confirm| {
        let cfg = RigConfig {
            confirm_samples: confirm,
            tactile_rate_hz: 100.0,
            approach_speed_mps: 0.0,
            ..RigConfig::default()
        };
        let w = common::hand_made("v-groove");
        let mut rig = Rig::new(&w, &cfg).unwrap();
        let l = rig.arm().probe_m;
        rig.reset(v2(0.0, l + 0.02), -FRAC_PI_2).unwrap();
        let out = rig.insert(Insertion::slow(0.5));
        (out.travelled, rig.instruments().max_penetration_m)
    };
    let (one, three) = (travel(1), travel(3));
    assert!(
        three.1 > one.1,
        "pressing deeper before it is confirmed: {one:?} {three:?}"
    );
}

#[test]
fn under_phantom_contacts_the_planner_records_no_point_off_the_surface() {
    let mut config = Config::default();
    "force-noise*2"
        .parse::<Sensing>()
        .unwrap()
        .apply(&mut config.rig);
    let settings = RunSettings {
        backend: Backend::Physics,
        strategy: Strategy::PULLING,
        config,
        seed: 0,
    };
    let mut phantoms = 0;
    for name in ["v-groove", "fig17-pit"] {
        let out = run_world(&common::hand_made(name), &settings);
        let r = &out.record;
        phantoms += r.phantom_contacts;
        assert!(
            r.metrics.shape_error_max_m <= 1e-3,
            "{name}: a W1 point {} mm off the surface",
            r.metrics.shape_error_max_m * 1e3
        );
        assert_eq!(r.sensing.as_deref(), Some("force-noise*2"));
    }
    assert!(phantoms > 20, "the planner met phantoms: {phantoms}");
}

#[test]
fn a_free_move_goes_on_past_phantoms_and_still_stops_on_a_real_touch() {
    use pullsense::probe::MotionEnd;
    // Taxels read with noise at 2.5 sigma under the threshold and a 2-sample debounce: phantoms
    // reach the driver in free air.
    let cfg = RigConfig {
        taxel_spacing_m: 0.005,
        force_noise_n: 0.02,
        confirm_samples: 2,
        ..RigConfig::default()
    };
    assert!(cfg.reads_phantoms());
    let mut rig = held_in_the_air(&cfg);
    let l = rig.arm().probe_m;
    let before = rig.instruments().phantom_contacts;
    // Across the air above the lid: the move arrives, though phantoms were read on the way.
    let across = rig.move_free(0.0, v2(0.06, l + 0.02), -FRAC_PI_2);
    assert_eq!(across.end, MotionEnd::Limit, "{across:?}");
    assert!(rig.instruments().phantom_contacts > before);
    // Down into the groove, past its surface: the touch holds, and the move ends on it.
    let down = rig.move_free(0.0, v2(0.0, l - 0.2), -FRAC_PI_2);
    assert_eq!(down.end, MotionEnd::Contact, "{down:?}");
    assert!(rig.sensors().in_contact());
}
