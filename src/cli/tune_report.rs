//! What a finished `pullsense tune` prints and draws: each race's table, the race picture
//! (candidates alive against worlds) and the trade-off picture (the figures against the value).

use super::io::write_text;
use super::tune_param::TuneParam;
use pullsense::batch::{BatchRecord, Equivalence, Standing};
use pullsense::config::SuccessCriteria;
use serde::Serialize;
use std::path::Path;

/// One friction setting's race, as written to the JSON outcome.
#[derive(Debug, Serialize)]
pub struct RaceOutcome {
    pub mu_s: f64,
    pub mu_k: f64,
    /// Worlds the survivors ran.
    pub worlds: usize,
    /// Runs this race flew.
    pub runs: u64,
    /// The best candidate's value.
    pub best: f64,
    /// The survivors' values: the candidates the race could not tell from the best.
    pub band: Vec<f64>,
    /// Why the race ended: one left, equivalent, worlds exhausted, or budget spent.
    pub ended: &'static str,
    pub advice: String,
    pub standings: Vec<Standing>,
    /// Every survivor but the best against the best: the equivalence bounds.
    pub versus: Vec<Versus>,
    /// `(worlds, candidates alive)` after each round.
    pub rounds: Vec<(usize, usize)>,
}

/// A survivor measured against the best.
#[derive(Debug, Serialize)]
pub struct Versus {
    /// The survivor's value.
    pub value: f64,
    #[serde(flatten)]
    pub equivalence: Equivalence,
}

/// Where a tune's pictures go (each optional) and what their titles say.
pub struct Pictures<'a> {
    /// The race picture.
    pub race: Option<&'a Path>,
    /// The trade-off picture.
    pub tradeoff: Option<&'a Path>,
    /// The command's gist, the first line of each title.
    pub head: String,
    /// The races' alpha.
    pub alpha: f64,
    /// The parameter raced.
    pub param: TuneParam,
}

impl Pictures<'_> {
    /// Draw the pictures asked for from `outcomes` (the races of the friction settings `mine`,
    /// in order) and `records` (in index order, `c` candidates and `n` worlds per setting).
    pub fn draw(
        &self,
        outcomes: &[RaceOutcome],
        mine: &[usize],
        records: &[BatchRecord],
        (c, n): (usize, usize),
        success: &SuccessCriteria,
    ) -> anyhow::Result<()> {
        let title = |what: &str| format!("{}\nsuccess: {}; {what}", self.head, success.describe());
        if let Some(path) = self.race {
            let panels: Vec<pullsense::render::RacePanel> = outcomes
                .iter()
                .map(|o| pullsense::render::RacePanel {
                    title: format!("mu_s {} / mu_k {}", o.mu_s, o.mu_k),
                    standings: o.standings.clone(),
                })
                .collect();
            let title = title(&format!(
                "dropped: significantly worse than the best on the same worlds (Holm, alpha {})",
                self.alpha
            ));
            let svg = pullsense::render::render_race(&panels, self.param.unit(), &title)
                .map_err(|e| anyhow::anyhow!(e))?;
            write_text(path, &svg)?;
            println!("  wrote {}", path.display());
        }
        if let Some(path) = self.tradeoff {
            let panels: Vec<pullsense::render::TradeoffPanel> = mine
                .iter()
                .zip(outcomes)
                .map(|(&f, o)| pullsense::render::TradeoffPanel {
                    title: format!("mu_s {} / mu_k {}", o.mu_s, o.mu_k),
                    points: o
                        .standings
                        .iter()
                        .enumerate()
                        .map(|(cand, st)| {
                            let runs: Vec<_> = (0..st.runs)
                                .filter_map(|w| run_at(records, (f * c + cand) * n + w))
                                .collect();
                            tradeoff_point(st.value, &runs, success)
                        })
                        .collect(),
                })
                .collect();
            let title =
                title("every figure with its 95% interval, each candidate over the worlds it ran");
            let axis = format!("{} ({})", self.param.name(), self.param.unit());
            let svg = pullsense::render::render_tradeoff(&panels, &axis, &title)
                .map_err(|e| anyhow::anyhow!(e))?;
            write_text(path, &svg)?;
            println!("  wrote {}", path.display());
        }
        Ok(())
    }
}

/// The run of index `i` among `records` (in index order), if it was flown.
pub fn run_at(records: &[BatchRecord], i: usize) -> Option<&pullsense::eval::RunRecord> {
    records
        .binary_search_by_key(&(i as u64), |r| r.index)
        .ok()
        .map(|k| &records[k].run)
}

/// A candidate's figures over `runs` for the trade-off picture.
fn tradeoff_point(
    value: f64,
    runs: &[&pullsense::eval::RunRecord],
    success: &pullsense::config::SuccessCriteria,
) -> pullsense::render::TradeoffPoint {
    use pullsense::render::Estimate;
    let n = runs.len() as u64;
    let won = runs.iter().filter(|r| r.succeeded(success)).count() as u64;
    let (lo, hi) = pullsense::batch::wilson_interval(won, n);
    let of = |f: &dyn Fn(&pullsense::eval::RunRecord) -> f64| {
        Estimate::mean_of(&runs.iter().map(|r| f(r)).collect::<Vec<_>>())
    };
    pullsense::render::TradeoffPoint {
        value,
        runs: runs.len(),
        success: Estimate {
            value: if n > 0 { won as f64 / n as f64 } else { 0.0 },
            lo,
            hi,
        },
        robot_time_s: of(&|r| r.sim_time_s),
        shape_error_mm: of(&|r| r.metrics.shape_error_max_m * 1e3),
        areas: of(&|r| r.areas_registered as f64),
    }
}

/// The table of one race.
pub fn print_race(param: TuneParam, o: &RaceOutcome) {
    println!(
        "race mu_s {} mu_k {}: {} ({} worlds, {} runs); best {} {} {}",
        o.mu_s,
        o.mu_k,
        o.ended,
        o.worlds,
        o.runs,
        param.name(),
        o.best,
        param.unit()
    );
    println!(
        "  {:>10} {:>6} {:>22} {:>10}  status",
        param.name(),
        "worlds",
        "success (95% Wilson)",
        "sim s/run"
    );
    for s in &o.standings {
        let status = match s.dropped {
            None => match o.versus.iter().find(|v| v.value == s.value) {
                None => "in the band (best)".to_string(),
                Some(v) => {
                    let e = &v.equivalence;
                    format!(
                        "in the band (only the best {}, only it {}: deficit ≤ {:.1} points; time ×{:.2}–{:.2} of the best)",
                        e.only_best,
                        e.only_other,
                        100.0 * e.deficit_hi,
                        e.time_ratio.0,
                        e.time_ratio.1
                    )
                }
            },
            Some(d) => format!(
                "dropped on {} after {} worlds (Holm p {:.2e} against {})",
                d.on.name(),
                d.after_worlds,
                d.p_holm,
                o.standings[d.best].value
            ),
        };
        println!(
            "  {:>10} {:>6} {:>8} ({:>3.0}–{:>3.0}%) {:>10.1}  {status}",
            s.value,
            s.runs,
            format!("{}/{}", s.successes, s.runs),
            100.0 * s.success_ci.0,
            100.0 * s.success_ci.1,
            s.sim_time_mean_s
        );
    }
    println!("  advice: {}", o.advice);
}
