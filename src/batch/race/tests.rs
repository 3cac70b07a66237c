//! The race's elimination and stopping rules on synthetic outcomes.

use super::*;

fn run(success: bool, t: f64) -> Outcome {
    Outcome {
        success,
        sim_time_s: t,
    }
}

/// Candidate `c` on world `w`: success unless `fails(c, w)`, robot time `time(c, w)`.
fn block(
    race: &Race,
    worlds: std::ops::Range<usize>,
    fails: &dyn Fn(usize, usize) -> bool,
    time: &dyn Fn(usize, usize) -> f64,
) -> Vec<(usize, Vec<Outcome>)> {
    race.alive()
        .into_iter()
        .map(|c| {
            let o = worlds
                .clone()
                .map(|w| run(!fails(c, w), time(c, w)))
                .collect();
            (c, o)
        })
        .collect()
}

#[test]
fn a_candidate_that_fails_often_drops_on_success_and_equals_stay() {
    // Candidate 0 fails every other world; 1 and 2 never fail and take the same time.
    let mut race = Race::new(vec![0.05, 0.2, 0.3]);
    let rules = RaceRules {
        alpha: 0.05,
        min_worlds: 10,
        equivalence: None,
    };
    let fails = |c: usize, w: usize| c == 0 && w.is_multiple_of(2);
    let time = |_: usize, w: usize| 100.0 + w as f64;
    // Before min_worlds nothing drops, however clear.
    assert!(
        race.add_block(&block(&race, 0..5, &fails, &time), &rules)
            .is_empty()
    );
    // After 10 worlds: 5 discordant pairs, p = 2/32 · 2 (Holm, 2 challengers) > 0.05.
    assert!(
        race.add_block(&block(&race, 5..10, &fails, &time), &rules)
            .is_empty()
    );
    // After 20: 10 discordant, p = 2/1024 · 2: dropped on success.
    assert_eq!(
        race.add_block(&block(&race, 10..20, &fails, &time), &rules),
        vec![0]
    );
    let s = race.standings();
    let d = s[0].dropped.unwrap();
    assert_eq!((d.on, d.after_worlds), (Criterion::Success, 20));
    assert!((d.p_holm - 4.0 / 1024.0).abs() < 1e-12, "{d:?}");
    // Equal candidates are never told apart.
    for k in 2..10 {
        let r = k * 10..(k + 1) * 10;
        assert!(
            race.add_block(&block(&race, r, &fails, &time), &rules)
                .is_empty()
        );
    }
    assert_eq!(race.alive(), vec![1, 2]);
    assert_eq!(race.worlds(), 100);
    assert_eq!(race.rounds().last(), Some(&(100, 2)));
    // Without margins the race never settles; with them these two are equivalent.
    assert!(!race.settled(&rules));
    let margins = RaceRules {
        equivalence: Some(Margins::default()),
        ..rules
    };
    assert!(race.settled(&margins));
}

#[test]
fn a_race_of_ties_settles_once_the_worlds_bound_the_difference() {
    // Four candidates: 0 and 1 identical, 2 within 3% of them either way, 3 fails one
    // world in four.
    let mut race = Race::new(vec![0.1, 0.2, 0.3, 0.4]);
    let rules = RaceRules::default();
    let fails = |c: usize, w: usize| c == 3 && w % 4 == 1;
    let time = |c: usize, w: usize| {
        let wobble = match (c, w % 2) {
            (2, 0) => 1.03,
            (2, _) => 0.97,
            _ => 1.0,
        };
        (80.0 + (w * 29 % 41) as f64) * wobble
    };
    let mut settled_at = None;
    for k in 0..10 {
        race.add_block(&block(&race, k * 10..(k + 1) * 10, &fails, &time), &rules);
        if race.settled(&rules) {
            settled_at = Some(race.worlds());
            break;
        }
    }
    // 3 dropped on success first; the rest settle at 30 worlds (with no discordant world
    // the deficit bound is 1.645 · sqrt(2/32/32) = 7.3 points; at 20 it is 10.6).
    assert_eq!(settled_at, Some(30));
    assert_eq!(race.alive(), vec![0, 1, 2]);
    assert_eq!(race.standings()[3].dropped.unwrap().on, Criterion::Success);
    // The same race with a 15% slower candidate never settles on 100 worlds, nor drops it
    // before the robot-time test does.
    let mut race = Race::new(vec![0.1, 0.2]);
    let time = |c: usize, w: usize| (80.0 + (w * 29 % 41) as f64) * if c == 1 { 1.15 } else { 1.0 };
    for k in 0..10 {
        race.add_block(
            &block(&race, k * 10..(k + 1) * 10, &|_, _| false, &time),
            &rules,
        );
        assert!(!race.settled(&rules));
    }
}

#[test]
fn robot_time_breaks_a_tie_in_success_but_never_overrules_more_successes() {
    // All succeed but candidate 2 is 10% slower on every world: dropped on robot time.
    let mut race = Race::new(vec![0.1, 0.2, 0.3]);
    let rules = RaceRules::default();
    let time = |c: usize, w: usize| (100.0 + w as f64) * if c == 2 { 1.1 } else { 1.0 };
    let dropped = race.add_block(&block(&race, 0..12, &|_, _| false, &time), &rules);
    assert_eq!(dropped, vec![2]);
    assert_eq!(
        race.standings()[2].dropped.unwrap().on,
        Criterion::RobotTime
    );
    // A slower candidate with more successes than the best is the best, not dropped.
    let mut race = Race::new(vec![0.1, 0.2]);
    let fails = |c: usize, w: usize| c == 0 && w < 3;
    let time = |c: usize, _| if c == 1 { 200.0 } else { 100.0 };
    assert!(
        race.add_block(&block(&race, 0..12, &fails, &time), &rules)
            .is_empty()
    );
    assert_eq!(race.best(), Some(1));
}

#[test]
fn a_race_fed_the_same_outcomes_reaches_the_same_end() {
    let fails = |c: usize, w: usize| (c * 7 + w * 13).is_multiple_of(c + 3);
    let time = |c: usize, w: usize| 50.0 + ((c * 31 + w * 17) % 23) as f64;
    let play = || {
        let mut race = Race::new(vec![0.1, 0.2, 0.3, 0.4]);
        for k in 0..6 {
            race.add_block(
                &block(&race, k * 10..(k + 1) * 10, &fails, &time),
                &RaceRules::default(),
            );
        }
        race
    };
    assert_eq!(play(), play());
}
