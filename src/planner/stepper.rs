//! A planner driven one primitive at a time: [`Stepper`] runs any [`Planner`] on a thread of its
//! own against a probe that hands each primitive out as a [`Command`] and waits for its
//! [`Reply`], so whoever owns the real probe (a Gymnasium environment stepping an episode, a
//! remote rig) flies every primitive itself.
//!
//! The two sides move in lockstep (one waits while the other works), so a stepped run is the
//! same run as a direct one: same commands, same samples, same exploration.

use super::config::PlannerConfig;
use super::exploration::Exploration;
use super::strategy::{Planner, Setup};
use crate::geometry::Vec2;
use crate::probe::{
    ArmGeometry, Command, Insertion, MotionOutcome, Probe, Reply, RotationFreedom, Sensors,
    TraceCommand, TraceControl, TraceStop, Turn,
};
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

/// What the planner asks for next.
#[derive(Debug, Clone, PartialEq)]
pub enum Next {
    /// Fly this primitive, then [`Stepper::reply`] (for a trace, answer every sample with
    /// [`Stepper::sample`] first).
    Command(Command),
    /// The planner returned.
    Done(Box<Exploration>),
    /// The planner panicked (the message).
    Failed(String),
}

enum ToPlanner {
    Sample(Sensors),
    Reply(Reply, Sensors),
}

enum FromPlanner {
    Command(Command),
    Verdict(TraceControl),
    Done(Box<Exploration>),
    Failed(String),
}

/// The unwinding payload that ends a planner whose stepper was dropped.
struct Abandoned;

fn abandon() -> ! {
    std::panic::resume_unwind(Box::new(Abandoned))
}

/// A planner on its own thread, one primitive at a time.
pub struct Stepper {
    tx: Sender<ToPlanner>,
    rx: Receiver<FromPlanner>,
    flying: Option<Command>,
    finished: bool,
}

impl std::fmt::Debug for Stepper {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Stepper")
            .field("flying", &self.flying)
            .field("finished", &self.finished)
            .finish()
    }
}

impl Stepper {
    /// Start `planner` with `setup`; `sensors` is what the probe reads now.
    pub fn start(planner: Arc<dyn Planner>, setup: &Setup<'_>, sensors: &Sensors) -> Stepper {
        let (to_planner, from_caller) = channel::<ToPlanner>();
        let (to_caller, from_planner) = channel::<FromPlanner>();
        let lids: Vec<(Vec2, Vec2)> = setup.lids.to_vec();
        let config: PlannerConfig = setup.config.clone();
        let (eps, arm, seed) = (setup.eps, setup.arm, setup.seed);
        let sensors = sensors.clone();
        std::thread::spawn(move || {
            let setup = Setup {
                lids: &lids,
                eps,
                arm,
                config: &config,
                seed,
            };
            let mut remote = Remote {
                arm,
                sensors,
                tx: to_caller.clone(),
                rx: from_caller,
            };
            let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                planner.explore(&mut remote, &setup)
            }));
            let msg = match out {
                Ok(exp) => FromPlanner::Done(Box::new(exp)),
                Err(p) if p.is::<Abandoned>() => return,
                Err(p) => FromPlanner::Failed(
                    p.downcast_ref::<String>()
                        .cloned()
                        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                        .unwrap_or_else(|| "panic".to_string()),
                ),
            };
            let _ = to_caller.send(msg);
        });
        Stepper {
            tx: to_planner,
            rx: from_planner,
            flying: None,
            finished: false,
        }
    }

    /// The planner's next request. Call it once per primitive, after [`Stepper::reply`] to the
    /// one before.
    ///
    /// # Panics
    /// If a command is still waiting for its reply, or the planner already finished.
    pub fn request(&mut self) -> Next {
        assert!(self.flying.is_none(), "reply to the last command first");
        assert!(!self.finished, "the planner has finished");
        let next = match self.rx.recv() {
            Ok(FromPlanner::Command(c)) => {
                self.flying = Some(c);
                Next::Command(c)
            }
            Ok(FromPlanner::Done(e)) => Next::Done(e),
            Ok(FromPlanner::Failed(m)) => Next::Failed(m),
            Ok(FromPlanner::Verdict(_)) => Next::Failed("a verdict outside a trace".into()),
            Err(_) => Next::Failed("the planner's thread ended without an answer".into()),
        };
        self.finished = !matches!(next, Next::Command(_));
        next
    }

    /// The planner's verdict on one sample of the trace being flown.
    pub fn sample(&mut self, s: &Sensors) -> TraceControl {
        if !matches!(self.flying, Some(Command::Trace { .. })) {
            return TraceControl::Continue;
        }
        if self.tx.send(ToPlanner::Sample(s.clone())).is_err() {
            return TraceControl::Stop;
        }
        match self.rx.recv() {
            Ok(FromPlanner::Verdict(v)) => v,
            _ => TraceControl::Stop,
        }
    }

    /// Answer the command being flown: what it returned, and what the probe reads after it.
    pub fn reply(&mut self, reply: Reply, sensors: &Sensors) {
        if self.flying.take().is_some() {
            let _ = self.tx.send(ToPlanner::Reply(reply, sensors.clone()));
        }
    }

    /// Drive the planner to its end on `probe`: what a direct run does, one primitive at a time.
    pub fn run(mut self, probe: &mut dyn Probe) -> Result<Exploration, String> {
        loop {
            match self.request() {
                Next::Command(c) => {
                    let r = c.apply(probe, &mut |s| self.sample(s));
                    self.reply(r, probe.sensors());
                }
                Next::Done(e) => return Ok(*e),
                Next::Failed(m) => return Err(m),
            }
        }
    }
}

/// The probe the planner's thread drives: every primitive goes out as a command.
struct Remote {
    arm: ArmGeometry,
    sensors: Sensors,
    tx: Sender<FromPlanner>,
    rx: Receiver<ToPlanner>,
}

impl Remote {
    fn call(
        &mut self,
        cmd: Command,
        mut stop: Option<&mut dyn FnMut(&Sensors) -> TraceControl>,
    ) -> Reply {
        if self.tx.send(FromPlanner::Command(cmd)).is_err() {
            abandon();
        }
        loop {
            match self.rx.recv() {
                Ok(ToPlanner::Sample(s)) => {
                    let v = match stop.as_mut() {
                        Some(f) => f(&s),
                        None => TraceControl::Continue,
                    };
                    if self.tx.send(FromPlanner::Verdict(v)).is_err() {
                        abandon();
                    }
                }
                Ok(ToPlanner::Reply(r, s)) => {
                    self.sensors = s;
                    return r;
                }
                Err(_) => abandon(),
            }
        }
    }

    fn motion(&mut self, cmd: Command) -> MotionOutcome {
        match self.call(cmd, None) {
            Reply::Motion(m) => m,
            Reply::Freedom(_) => abandon(),
        }
    }
}

impl Probe for Remote {
    fn arm(&self) -> &ArmGeometry {
        &self.arm
    }
    fn sensors(&self) -> &Sensors {
        &self.sensors
    }
    fn insert(&mut self, cmd: Insertion) -> MotionOutcome {
        self.motion(Command::Insert(cmd))
    }
    fn swing(&mut self, turn: Turn, max_angle_rad: f64) -> MotionOutcome {
        self.motion(Command::Swing {
            turn,
            max_angle_rad,
        })
    }
    fn rotate_by(&mut self, angle_rad: f64) -> MotionOutcome {
        self.motion(Command::RotateBy { angle_rad })
    }
    fn rotation_freedom(&mut self) -> RotationFreedom {
        match self.call(Command::RotationFreedom, None) {
            Reply::Freedom(f) => f,
            Reply::Motion(_) => abandon(),
        }
    }
    fn trace(
        &mut self,
        cmd: TraceCommand,
        stop: &mut dyn FnMut(&Sensors) -> TraceControl,
    ) -> MotionOutcome {
        let c = Command::Trace {
            cmd,
            stop: TraceStop::Distance,
        };
        match self.call(c, Some(stop)) {
            Reply::Motion(m) => m,
            Reply::Freedom(_) => abandon(),
        }
    }
    fn move_free(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.motion(Command::MoveFree {
            retract_m,
            joint,
            angle_rad,
        })
    }
    fn move_through(&mut self, retract_m: f64, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.motion(Command::MoveThrough {
            retract_m,
            joint,
            angle_rad,
        })
    }
    fn cruise(&mut self, joint: Vec2, angle_rad: f64) -> MotionOutcome {
        self.motion(Command::Cruise { joint, angle_rad })
    }
}
