//! Progress of a batch on stderr: a bar on a terminal; off a terminal (a Slurm node, `nohup`,
//! CI) a plain line every few seconds with done/total, rate and ETA; nothing under `--quiet`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

static QUIET: AtomicBool = AtomicBool::new(false);

/// Seconds between plain progress lines (default 10; `PULLSENSE_PROGRESS_EVERY_S` sets it).
fn every() -> Duration {
    let s = std::env::var("PULLSENSE_PROGRESS_EVERY_S")
        .ok()
        .and_then(|v| v.parse::<f64>().ok())
        .filter(|v| v.is_finite() && *v >= 0.0)
        .unwrap_or(10.0);
    Duration::from_secs_f64(s)
}

/// `-q/--quiet`: no progress and no notes on stderr (results and errors still print).
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Whether `--quiet` was given.
pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

/// A note on stderr (`resuming …`), unless quiet.
pub fn note(text: &str) {
    if !quiet() {
        eprintln!("{text}");
    }
}

enum Mode {
    Quiet,
    Bar(ProgressBar),
    Lines {
        every: Duration,
        last: Mutex<Instant>,
    },
}

/// The progress of `total` runs.
pub struct Progress {
    mode: Mode,
    total: u64,
    done: Mutex<u64>,
    start: Instant,
    label: String,
}

fn clock(d: Duration) -> String {
    let s = d.as_secs();
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, (s % 3600) / 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

impl Progress {
    /// Progress of `total` runs labelled `label` (`runs`, `shard 2/4 runs`).
    pub fn new(total: u64, label: &str) -> Progress {
        let mode = if quiet() {
            Mode::Quiet
        } else if std::io::stderr().is_terminal() {
            let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template(&format!(
                    "{{bar:24}} {{pos}}/{{len}} {label}  {{per_sec}}  elapsed {{elapsed}}  ETA {{eta}}  {{wide_msg}}"
                ))
                .expect("valid template"),
            );
            Mode::Bar(bar)
        } else {
            eprintln!("progress: 0/{total} {label}");
            Mode::Lines {
                every: every(),
                last: Mutex::new(Instant::now()),
            }
        };
        Progress {
            mode,
            total,
            done: Mutex::new(0),
            start: Instant::now(),
            label: label.to_string(),
        }
    }

    fn line(&self, done: u64) -> String {
        let elapsed = self.start.elapsed();
        let rate = done as f64 / elapsed.as_secs_f64().max(1e-9);
        let eta = if done == 0 {
            "?".to_string()
        } else {
            clock(Duration::from_secs_f64(
                (self.total - done.min(self.total)) as f64 / rate,
            ))
        };
        format!(
            "progress: {done}/{} {} ({:.0}%), {:.2} runs/s, elapsed {}, ETA {eta}",
            self.total,
            self.label,
            100.0 * done as f64 / self.total.max(1) as f64,
            rate,
            clock(elapsed)
        )
    }

    /// One run finished (`what`: the world and its status).
    pub fn inc(&self, what: &str) {
        let done = {
            let mut d = self.done.lock().unwrap_or_else(|p| p.into_inner());
            *d += 1;
            *d
        };
        match &self.mode {
            Mode::Quiet => {}
            Mode::Bar(bar) => {
                bar.set_message(format!("last: {what}"));
                bar.inc(1);
            }
            Mode::Lines { every, last } => {
                let mut last = last.lock().unwrap_or_else(|p| p.into_inner());
                if last.elapsed() >= *every && done < self.total {
                    *last = Instant::now();
                    eprintln!("{}", self.line(done));
                }
            }
        }
    }

    /// The runs are done: clear the bar, or print the last line.
    pub fn finish(self) {
        let done = *self.done.lock().unwrap_or_else(|p| p.into_inner());
        match self.mode {
            Mode::Quiet => {}
            Mode::Bar(bar) => bar.finish_and_clear(),
            Mode::Lines { .. } => eprintln!("{}", self.line(done)),
        }
    }
}
