//! The data block of a replay page: the recording thinned to a frame budget, as compact JSON
//! (columns of numbers rounded to what a picture can show).

use crate::geometry::Vec2;
use crate::planner::Case;
use crate::probe::Face;
use crate::replay::{Frame, Recording, Timed, Timeline};
use serde_json::{Value, json};

/// How much of a recording goes into a page.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PageConfig {
    /// Most frames in the page; more are thinned evenly (the last frame of each primitive and
    /// each event's frame are kept besides).
    pub max_frames: usize,
    /// Picture width, pixels.
    pub width_px: f64,
}

impl Default for PageConfig {
    fn default() -> Self {
        PageConfig {
            max_frames: 20_000,
            width_px: 900.0,
        }
    }
}

/// `v` rounded to `d` decimals (so JSON prints it short).
fn r(v: f64, d: i32) -> f64 {
    let s = 10f64.powi(d);
    let x = (v * s).round() / s;
    if x == 0.0 { 0.0 } else { x }
}

fn face_code(f: Face) -> f64 {
    match f {
        Face::Left => 0.0,
        Face::Right => 1.0,
        Face::Tip => 2.0,
    }
}

/// Indices of the frames a page keeps.
pub fn thin(frames: &[Frame], event_times: &[f64], max_frames: usize) -> Vec<usize> {
    let n = frames.len();
    if n <= max_frames {
        return (0..n).collect();
    }
    let stride = n.div_ceil(max_frames.max(1));
    let mut ev = event_times.iter().peekable();
    (0..n)
        .filter(|&i| {
            let f = &frames[i];
            let span_end = i + 1 == n || frames[i + 1].span != f.span;
            let mut event = false;
            while ev.peek().is_some_and(|&&t| t <= f.t) {
                ev.next();
                event = true;
            }
            i % stride == 0 || span_end || event
        })
        .collect()
}

fn chords(list: &[Timed]) -> Value {
    Value::from(
        list.iter()
            .map(|(c, t)| {
                json!([
                    r(c[0].x, 5),
                    r(c[0].y, 5),
                    r(c[1].x, 5),
                    r(c[1].y, 5),
                    r(*t, 3)
                ])
            })
            .collect::<Vec<_>>(),
    )
}

/// The paper's name of a tracing case.
fn case_name(c: Case) -> &'static str {
    match c {
        Case::Reached => "1",
        Case::JumpInside => "2-1",
        Case::JumpOutside => "2-2",
        Case::LeftFree => "2-3",
        Case::Pushing => "3",
        Case::Stalled => "4",
    }
}

fn pt(p: Vec2) -> Value {
    json!([r(p.x, 5), r(p.y, 5)])
}

/// The frames, spans, events and timeline as the page's JSON value.
/// `trace_cases` names the planner's case for each tracing motion, in order; the page shows it
/// with the trace's end.
pub fn page_data(
    rec: &Recording,
    tl: &Timeline,
    trace_cases: &[Option<Case>],
    cfg: &PageConfig,
) -> Value {
    let tape = &rec.tape;
    let ev_t: Vec<f64> = tape.events.iter().map(|e| e.t).collect();
    let keep = thin(&tape.frames, &ev_t, cfg.max_frames);
    let mut t = Vec::with_capacity(keep.len());
    let mut q = Vec::with_capacity(keep.len() * 3);
    let (mut fnorm, mut ftan, mut tau, mut slip, mut stick, mut span, mut contacts) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for &i in &keep {
        let f = &tape.frames[i];
        t.push(r(f.t, 3));
        q.extend(f.q.iter().map(|&a| r(a, 5)));
        fnorm.push(r(f.tip_normal_n, 3));
        ftan.push(f.tip_tangential_n.map(|v| r(v, 3)));
        tau.push(r(f.end_torque_nm, 4));
        slip.push(r(f.slip_mps * 1e3, 2));
        stick.push(match f.stick {
            Some(true) => 1,
            Some(false) => 0,
            None => -1,
        });
        span.push(f.span);
        let c: Vec<f64> = f
            .contacts
            .iter()
            .flat_map(|c| {
                let f = c.force.unwrap_or_else(Vec2::zeros);
                [
                    r(c.point.x, 5),
                    r(c.point.y, 5),
                    r(f.x, 3),
                    r(f.y, 3),
                    r(c.normal_n, 3),
                    face_code(c.face),
                ]
            })
            .collect();
        contacts.push(c);
    }
    let mut traces = trace_cases.iter();
    let spans: Vec<Value> = tape
        .spans
        .iter()
        .map(|s| {
            let case = if s.kind == "trace" {
                traces.next()
            } else {
                None
            };
            let end = match case {
                Some(Some(c)) => format!("{} · Case {}", s.end, case_name(*c)),
                Some(None) => format!("{} · nothing gained", s.end),
                None => s.end.clone(),
            };
            json!([r(s.t0, 3), r(s.t1, 3), s.kind, s.detail, end])
        })
        .collect();
    let events: Vec<Value> = tape
        .events
        .iter()
        .map(|e| json!([r(e.t, 3), e.kind]))
        .collect();
    let w1: Vec<Value> = tl
        .w1
        .iter()
        .map(|line| {
            Value::from(
                line.iter()
                    .flat_map(|&(p, t)| [r(p.x, 5), r(p.y, 5), r(t, 3)])
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    let a = &rec.arm;
    json!({
        "arm": {"base": pt(a.base), "l1": a.link1_m, "l2": a.link2_m, "lp": a.probe_m,
                "r": a.probe_radius_m},
        "truth": tape.has_truth(),
        "slip_threshold_mmps": rec.slip_threshold_mps * 1e3,
        "frames": {"t": t, "q": q, "fn": fnorm, "ft": ftan, "tau": tau, "slip": slip,
                   "stick": stick, "span": span, "c": contacts},
        "frames_recorded": tape.frames.len(),
        "spans": spans,
        "events": events,
        "w1": w1,
        "w2": chords(&tl.w2),
        "w3": chords(&tl.w3),
        "areas": chords(&tl.areas),
        "unmatched": tl.unmatched,
    })
}
