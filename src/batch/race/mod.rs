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
        if self.worlds() < rules.min_worlds {
            return false;
        }
        let e = self.equivalences(&margins, rules.alpha);
        !e.is_empty() && e.iter().all(|(_, e)| e.within)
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
        } else {
            format!(
                "{head} ({} of {} left after {} worlds; dropped {}{})",
                band.len(),
                self.values.len(),
                self.worlds(),
                why.join("; "),
                if settled.is_some() {
                    format!("; {tail}")
                } else {
                    String::new()
                }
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
mod tests;
