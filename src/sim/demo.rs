//! A scripted tour of the primitives on a world: what `pullsense rig demo` shows.

use super::{Instruments, Rig, RigConfig, RigError};
use crate::geometry::Vec2;
use crate::probe::{Insertion, MotionOutcome, Probe, TraceCommand, TraceControl, Turn};
use crate::world::World;

/// What the demo did.
#[derive(Debug, Clone)]
pub struct DemoReport {
    /// Each primitive's name and outcome, in order.
    pub steps: Vec<(String, MotionOutcome)>,
    /// Joint angles at the end of each primitive.
    pub postures: Vec<[f64; 3]>,
    /// Tip contact points sensed while tracing.
    pub traced: Vec<Vec2>,
    /// The rig's counters at the end.
    pub instruments: Instruments,
    /// The rig it ran on.
    pub arm: crate::probe::ArmGeometry,
    /// Wall time of the motions alone (rig construction excluded), seconds.
    pub motion_wall_s: f64,
}

/// Insert into the first lid from above its middle, check rotation freedom, swing the free way,
/// rotate back by half (one bisection step), insert again, then trace by pulling away from the
/// tip under the constant end-joint torque, and retract through free space.
pub fn run_demo(world: &World, cfg: &RigConfig) -> Result<DemoReport, RigError> {
    let mut rig = Rig::new(world, cfg)?;
    let (a, b) = world.lid_points(world.lids()[0]);
    let l = rig.arm().probe_m;
    let start = (a + b) * 0.5 + Vec2::new(0.0, l + 0.02);
    rig.reset(start, -std::f64::consts::FRAC_PI_2)?;
    let t0 = std::time::Instant::now();
    let mut steps = Vec::new();
    steps.push(("insert".to_string(), rig.insert(Insertion::slow(2.0 * l))));
    let free = rig.rotation_freedom();
    let turn = if free.ccw_free { Turn::Ccw } else { Turn::Cw };
    let swing = rig.swing(turn, 0.8);
    let back = -turn.sign() * 0.5 * swing.travelled;
    steps.push((format!("swing {turn:?}"), swing));
    steps.push(("rotate back half".to_string(), rig.rotate_by(back)));
    steps.push(("insert".to_string(), rig.insert(Insertion::slow(2.0 * l))));
    // Pull: move the joint away from the tip, horizontally, with the torque pressing the tip
    // down onto the surface.
    let t = rig.sensors().probe_dir;
    let dir = Vec2::new(-t.x.signum(), 0.0);
    let torque_sign = if t.x >= 0.0 { -1.0 } else { 1.0 };
    let mut traced = Vec::new();
    let mut lost = 0;
    let trace = rig.trace(
        TraceCommand {
            direction: dir,
            torque_sign,
            max_distance_m: 0.5 * (b - a).norm(),
        },
        &mut |s| {
            match s.tip() {
                Some(tip) => {
                    lost = 0;
                    traced.push(s.contact_point(tip));
                }
                None => lost += 1,
            }
            // Stop when the tip is lost, or when the motion would turn into pushing (v·t > 0).
            if lost > 20 || dir.dot(&s.probe_dir) > 0.0 {
                TraceControl::Stop
            } else {
                TraceControl::Continue
            }
        },
    );
    steps.push(("trace (pull)".to_string(), trace));
    steps.push((
        "move free".to_string(),
        rig.move_free(0.02, start, -std::f64::consts::FRAC_PI_2),
    ));
    Ok(DemoReport {
        steps,
        postures: rig.postures().to_vec(),
        traced,
        instruments: rig.instruments(),
        arm: *rig.arm(),
        motion_wall_s: t0.elapsed().as_secs_f64(),
    })
}
