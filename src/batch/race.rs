//! A race (F-Race style) among candidate values of one parameter: every surviving candidate runs
//! on the next block of worlds, and after each block the candidates that are significantly worse
//! than the best on the same worlds drop out.
//!
//! The criterion, in order: **success** (exact McNemar test of each challenger against the
//! best over the worlds both ran, Holm-adjusted over the challengers of the round), then
//! **robot time** as the tie-breaker (Wilcoxon signed-rank test on the paired simulated times,
//! Holm-adjusted likewise) for challengers with no more successes than the best. The best is
//! the candidate with the most successes, then the least total robot time, then the first.
//!
//! A race whose survivors cannot be told apart can also stop early: once every survivor is
//! shown equivalent to the best within stated margins ([`super::equivalence`]), more worlds
//! would only confirm the band.

use super::equivalence::{Equivalence, Margins, equivalence};
use super::paired::mcnemar_exact;
use super::rank_tests::{holm, wilcoxon_signed_rank};
use super::stats::wilson_interval;
use serde::Serialize;

/// One run as the race judges it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Outcome {
    /// The run met the success criteria.
    pub success: bool,
    /// Its simulated (robot) time, seconds.
    pub sim_time_s: f64,
}

/// The race's statistical rules.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RaceRules {
    /// Family-wise error rate of each round's eliminations (Holm).
    pub alpha: f64,
    /// Worlds every candidate runs before the first elimination.
    pub min_worlds: usize,
    /// Stop once every survivor is equivalent to the best within these margins (each bound at
    /// `alpha`); `None` races to the last world.
    pub equivalence: Option<Margins>,
}

impl Default for RaceRules {
    fn default() -> Self {
        RaceRules {
            alpha: 0.05,
            min_worlds: 10,
            equivalence: Some(Margins::default()),
        }
    }
}

/// What dropped a candidate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Criterion {
    /// Fewer successes than the best, significantly.
    Success,
    /// No more successes than the best and significantly more robot time.
    RobotTime,
}

impl Criterion {
    /// The name in tables and advice.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::Success => "success",
            Criterion::RobotTime => "robot time",
        }
    }
}

/// A candidate's elimination.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Dropped {
    /// The criterion it lost on.
    pub on: Criterion,
    /// Worlds it had run when it dropped.
    pub after_worlds: usize,
    /// The Holm-adjusted p-value of that comparison.
    pub p_holm: f64,
    /// The candidate that was best then (its index).
    pub best: usize,
}

/// One candidate's standing: its runs so far and, if it dropped, why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Standing {
    /// The candidate's value.
    pub value: f64,
    /// Worlds run.
    pub runs: usize,
    /// Successful runs.
    pub successes: usize,
    /// 95% Wilson interval of its success rate.
    pub success_ci: (f64, f64),
    /// Mean robot time per run, seconds.
    pub sim_time_mean_s: f64,
    /// `None` while it survives.
    pub dropped: Option<Dropped>,
}

/// A race among `values`, fed block by block.
#[derive(Debug, Clone, PartialEq)]
pub struct Race {
    values: Vec<f64>,
    outcomes: Vec<Vec<Outcome>>,
    dropped: Vec<Option<Dropped>>,
    /// `(worlds, candidates alive after the round)` per round.
    rounds: Vec<(usize, usize)>,
}

impl Race {
    /// A race among candidate `values` (in the order given; indices refer to it).
    pub fn new(values: Vec<f64>) -> Race {
        let n = values.len();
        Race {
            values,
            outcomes: vec![Vec::new(); n],
            dropped: vec![None; n],
            rounds: Vec::new(),
        }
    }

    /// The candidates' values.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Indices of the candidates still in the race.
    pub fn alive(&self) -> Vec<usize> {
        (0..self.values.len())
            .filter(|&c| self.dropped[c].is_none())
            .collect()
    }

    /// Worlds the surviving candidates have run (all the same).
    pub fn worlds(&self) -> usize {
        self.alive().first().map_or(0, |&c| self.outcomes[c].len())
    }

    /// `(worlds, candidates alive)` after each round.
    pub fn rounds(&self) -> &[(usize, usize)] {
        &self.rounds
    }

    /// One block: the outcomes of every surviving candidate on the block's worlds (in the same
    /// world order for all), as `(candidate, outcomes)`; then the round's eliminations, which
    /// it returns. A candidate missing from the block, or a block of unequal lengths, is a bug
    /// of the caller and panics.
    pub fn add_block(&mut self, block: &[(usize, Vec<Outcome>)], rules: &RaceRules) -> Vec<usize> {
        let alive = self.alive();
        assert_eq!(
            block.len(),
            alive.len(),
            "every surviving candidate runs the block"
        );
        for (c, o) in block {
            assert!(alive.contains(c), "candidate {c} is not in the race");
            self.outcomes[*c].extend_from_slice(o);
        }
        let n = self.worlds();
        assert!(
            alive.iter().all(|&c| self.outcomes[c].len() == n),
            "the block's candidates ran different worlds"
        );
        let out = if n >= rules.min_worlds && alive.len() > 1 {
            self.eliminate(&alive, rules)
        } else {
            Vec::new()
        };
        self.rounds.push((n, self.alive().len()));
        out
    }

    /// Every survivor but the best, measured against the best on the worlds run (empty with
    /// fewer than two survivors).
    pub fn equivalences(&self, margins: &Margins, alpha: f64) -> Vec<(usize, Equivalence)> {
        let Some(best) = self.best() else {
            return Vec::new();
        };
        self.alive()
            .into_iter()
            .filter(|&c| c != best)
            .map(|c| {
                let e = equivalence(&self.outcomes[best], &self.outcomes[c], margins, alpha);
                (c, e)
            })
            .collect()
    }

    /// The race can stop: several survive, every one is equivalent to the best under the
    /// rules' margins, and the worlds run reach the rules' minimum.
    pub fn settled(&self, rules: &RaceRules) -> bool {
        let Some(margins) = rules.equivalence else {
            return false;
        };
        let e = self.equivalences(&margins, rules.alpha);
        self.worlds() >= rules.min_worlds && !e.is_empty() && e.iter().all(|(_, e)| e.within)
    }

    /// The best surviving candidate: most successes, then least robot time, then first.
    pub fn best(&self) -> Option<usize> {
        let key = |c: usize| {
            let o = &self.outcomes[c];
            (
                o.iter().filter(|x| x.success).count(),
                o.iter().map(|x| x.sim_time_s).sum::<f64>(),
            )
        };
        self.alive().into_iter().reduce(|b, c| {
            let (kb, kc) = (key(b), key(c));
            if kc.0 > kb.0 || (kc.0 == kb.0 && kc.1 < kb.1) {
                c
            } else {
                b
            }
        })
    }

    fn eliminate(&mut self, alive: &[usize], rules: &RaceRules) -> Vec<usize> {
        let Some(best) = self.best() else {
            return Vec::new();
        };
        let n = self.outcomes[best].len();
        let challengers: Vec<usize> = alive.iter().copied().filter(|&c| c != best).collect();
        let wins: Vec<usize> = (0..self.values.len())
            .map(|c| self.outcomes[c].iter().filter(|x| x.success).count())
            .collect();
        let total: Vec<f64> = (0..self.values.len())
            .map(|c| self.outcomes[c].iter().map(|x| x.sim_time_s).sum::<f64>())
            .collect();
        let success_p: Vec<f64> = challengers
            .iter()
            .map(|&c| {
                let (b, o) = (&self.outcomes[best], &self.outcomes[c]);
                let only_best = (0..n).filter(|&w| b[w].success && !o[w].success).count();
                let only_c = (0..n).filter(|&w| o[w].success && !b[w].success).count();
                mcnemar_exact(only_best as u64, only_c as u64)
            })
            .collect();
        let success_holm = holm(&success_p);
        let mut drops = Vec::new();
        let mut left = Vec::new();
        for (k, &c) in challengers.iter().enumerate() {
            if success_holm[k] < rules.alpha && wins[c] < wins[best] {
                drops.push((c, Criterion::Success, success_holm[k]));
            } else if wins[c] <= wins[best] {
                left.push(c);
            }
        }
        // The tie-breaker, among those no better on success.
        let time_p: Vec<f64> = left
            .iter()
            .map(|&c| {
                let d: Vec<f64> = (0..n)
                    .map(|w| self.outcomes[c][w].sim_time_s - self.outcomes[best][w].sim_time_s)
                    .collect();
                wilcoxon_signed_rank(&d)
            })
            .collect();
        let time_holm = holm(&time_p);
        for (k, &c) in left.iter().enumerate() {
            if time_holm[k] < rules.alpha && total[c] > total[best] {
                drops.push((c, Criterion::RobotTime, time_holm[k]));
            }
        }
        let mut out = Vec::new();
        for (c, on, p) in drops {
            self.drop(c, on, n, p, best);
            out.push(c);
        }
        out.sort_unstable();
        out
    }

    fn drop(&mut self, c: usize, on: Criterion, after_worlds: usize, p_holm: f64, best: usize) {
        self.dropped[c] = Some(Dropped {
            on,
            after_worlds,
            p_holm,
            best,
        });
    }

    /// One line a user acts on, for the race at `setting` of a parameter named `param` in
    /// `unit`: the band to use, and on what the candidates on either side of it dropped.
    pub fn advice(&self, param: &str, unit: &str, setting: &str) -> String {
        self.advice_settled(param, unit, setting, None)
    }

    /// [`Race::advice`] for a race that stopped because its survivors were shown equivalent to
    /// the best within `settled`, which the line then states.
    pub fn advice_settled(
        &self,
        param: &str,
        unit: &str,
        setting: &str,
        settled: Option<&Margins>,
    ) -> String {
        let standings = self.standings();
        let mut band: Vec<f64> = self.alive().iter().map(|&a| self.values[a]).collect();
        band.sort_by(f64::total_cmp);
        let span = |v: &[f64]| match v {
            [] => String::new(),
            [one] => one.to_string(),
            [first, .., last] => format!("{first}–{last}"),
        };
        let (lo, hi) = (band[0], band[band.len() - 1]);
        let side = |below: bool| {
            let mut by: Vec<(f64, Criterion)> = standings
                .iter()
                .filter(|s| if below { s.value < lo } else { s.value > hi })
                .filter_map(|s| s.dropped.map(|d| (s.value, d.on)))
                .collect();
            by.sort_by(|a, b| a.0.total_cmp(&b.0));
            [Criterion::Success, Criterion::RobotTime]
                .into_iter()
                .filter_map(|on| {
                    let v: Vec<f64> = by.iter().filter(|x| x.1 == on).map(|x| x.0).collect();
                    (!v.is_empty()).then(|| format!("{} on {}", span(&v), on.name()))
                })
                .collect::<Vec<_>>()
        };
        let mut why: Vec<String> = side(true)
            .into_iter()
            .map(|p| format!("below: {p}"))
            .collect();
        why.extend(side(false).into_iter().map(|p| format!("above: {p}")));
        let inside = standings
            .iter()
            .filter(|s| s.dropped.is_some() && s.value > lo && s.value < hi)
            .count();
        if inside > 0 {
            why.push(format!("{inside} inside the span dropped too"));
        }
        let head = format!("{setting}: use {param} {} {unit}", span(&band));
        let tail = match settled {
            Some(m) => format!(
                "every one within {:.0} points of success and {:.0}% of robot time of the best",
                100.0 * m.success,
                100.0 * m.time
            ),
            None => "more worlds may separate them".to_string(),
        };
        if why.is_empty() {
            format!(
                "{head} (no candidate could be told from the best on {} worlds; {tail})",
                self.worlds()
            )
        } else if settled.is_some() {
            format!(
                "{head} ({} of {} left after {} worlds; dropped {}; {tail})",
                band.len(),
                self.values.len(),
                self.worlds(),
                why.join("; ")
            )
        } else {
            format!(
                "{head} ({} of {} left after {} worlds; dropped {})",
                band.len(),
                self.values.len(),
                self.worlds(),
                why.join("; ")
            )
        }
    }

    /// Every candidate's standing, in candidate order.
    pub fn standings(&self) -> Vec<Standing> {
        (0..self.values.len())
            .map(|c| {
                let o = &self.outcomes[c];
                let s = o.iter().filter(|x| x.success).count();
                let mean = if o.is_empty() {
                    f64::NAN
                } else {
                    o.iter().map(|x| x.sim_time_s).sum::<f64>() / o.len() as f64
                };
                Standing {
                    value: self.values[c],
                    runs: o.len(),
                    successes: s,
                    success_ci: wilson_interval(s as u64, o.len() as u64),
                    sim_time_mean_s: mean,
                    dropped: self.dropped[c],
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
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
        let time =
            |c: usize, w: usize| (80.0 + (w * 29 % 41) as f64) * if c == 1 { 1.15 } else { 1.0 };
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
}
