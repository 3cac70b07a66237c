//! Random worlds: always valid, byte-identical per seed, and varied as documented.

use pullsense::config::Config;
use pullsense::geometry::ProbeShape;
use pullsense::oracle::{OracleConfig, touchability};
use pullsense::survey::{SurveyConfig, survey};
use pullsense::world::{Family, World, generate};

#[test]
fn hundreds_of_seeds_of_every_family_validate() {
    for fam in [Family::Pits, Family::Undercut, Family::Mixed] {
        for seed in 0..300 {
            let text = generate(seed, fam).to_toml_string();
            World::from_toml_str(&text, "gen")
                .unwrap_or_else(|e| panic!("{} seed {seed}: {e}", fam.name()));
        }
    }
}

#[test]
fn a_seed_gives_the_same_bytes_and_seeds_differ() {
    let a = generate(42, Family::Mixed).to_toml_string();
    assert_eq!(a, generate(42, Family::Mixed).to_toml_string());
    assert_ne!(a, generate(43, Family::Mixed).to_toml_string());
    // Pinned: the generator's output must not drift between machines or releases.
    let digest = a.bytes().fold(0xcbf29ce484222325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    });
    assert_eq!(digest, GEN_42_MIXED_FNV1A, "generator output changed:\n{a}");
}

/// FNV-1a of `pullsense world gen --seed 42 --family mixed`.
const GEN_42_MIXED_FNV1A: u64 = 13435468682092811988;

#[test]
fn pits_are_touchable_from_above() {
    for seed in 0..40 {
        let w = World::from_file(&generate(seed, Family::Pits)).unwrap();
        let t = touchability(
            &w,
            ProbeShape {
                length_m: 1.0,
                radius_m: 0.0,
            },
            &OracleConfig::default(),
        );
        assert!(
            t.touchable_length_m() >= t.contour_length_m() - 1e-6,
            "seed {seed}"
        );
    }
}

#[test]
fn undercut_worlds_hide_surface_and_mixed_often_does() {
    let cfg = |family| SurveyConfig {
        family,
        first_seed: 0,
        count: 200,
        threads: None,
    };
    // Hidden surface is a property of the shape: survey with a probe long enough to reach
    // whatever any straight probe can (the lid-sized default is shorter in deep pits).
    let mut long = Config::default();
    long.rig.probe.length_m = Some(2.0);
    let mixed = survey(&cfg(Family::Mixed), &long).unwrap();
    assert!(mixed.hidden_fraction() >= 0.3, "{}", mixed.summary());
    let under = survey(
        &SurveyConfig {
            count: 60,
            ..cfg(Family::Undercut)
        },
        &long,
    )
    .unwrap();
    assert!(under.hidden_fraction() >= 0.9, "{}", under.summary());
    let pits = survey(
        &SurveyConfig {
            count: 60,
            ..cfg(Family::Pits)
        },
        &long,
    )
    .unwrap();
    assert_eq!(pits.hidden_fraction(), 0.0, "{}", pits.summary());
    // Varied: several lid counts and a wide spread of contour lengths.
    let lens: Vec<f64> = mixed.rows.iter().map(|r| r.contour_length_m).collect();
    let (lo, hi) = lens
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(hi > 3.0 * lo);
    assert!(mixed.rows.iter().any(|r| r.lids >= 2));
}

#[test]
fn the_held_out_families_generate_valid_slots_and_shelves() {
    use pullsense::world::{Family, World, generate};
    let mut straight = 0;
    let mut shelves_with_undercut = 0;
    for seed in 0..60 {
        let slot = generate(seed, Family::Slots);
        let w = World::from_file(&slot).unwrap();
        assert_eq!(w.lids().len(), 1, "seed {seed}");
        let desc = slot.description.clone().unwrap();
        assert!(desc.contains("slot"), "{desc}");
        straight += desc.contains("slanted") as usize;
        // Narrow: the lid (the slot's opening) is at most 0.03 m / cos(45°) wide.
        let (a, b) = w.lid_points(w.lids()[0]);
        assert!(
            (b - a).norm() <= 0.03 / std::f64::consts::FRAC_1_SQRT_2 + 1e-6,
            "seed {seed}"
        );
        let shelf = generate(seed, Family::Shelves);
        let desc = shelf.description.clone().unwrap();
        assert!(
            desc.contains("ledge(s)") && !desc.contains("0 ledge(s) and 0 shelf(s)"),
            "{desc}"
        );
        shelves_with_undercut += !desc.contains("and 0 shelf(s)") as usize;
        World::from_file(&shelf).unwrap();
    }
    // Both slot kinds and plenty of overhanging shelves occur.
    assert!((10..50).contains(&straight), "{straight}");
    assert!(shelves_with_undercut >= 20, "{shelves_with_undercut}");
}
