//! `flush-close`: before a `W3` verdict, a short area whose chord a pass's tip touched in its
//! middle is closed like a `W2` area: the contour lies along the chord there.

use super::super::area::{Area, Posture};
use super::Info;
use super::hooks::Rescue;
use crate::geometry::Vec2;

/// The registry's entry.
pub(super) const INFO: Info = Info {
    what: "before a `W3` verdict on an area whose chord is shorter than 2 `eps` (or that a touch \
           shuts: `shut-narrow`), a pass's tip touch on the chord's middle half (within \
           `motion.chord_tol_eps`) closes it like a `W2` area; the touch joins `W1`.",
    why: "a new point must lie `same_point_eps_frac · eps` from both ends, so a chord just over \
          `eps` leaves a window a few tenths of a millimetre wide that a physical tip's scatter \
          misses; the touch shows the contour lies along the chord there.",
    location: "`planner/rules/flush_close.rs`.",
};

/// `Closed` at `flush` (a pass's tip touch on the chord's middle half, if there was one) when
/// the chord is shorter than two `eps` or the touch shuts the area (`shuts`: no gap beside it
/// that the tip fits through); else `Nothing`.
pub fn flush_close(
    area: &Area,
    flush: Option<Posture>,
    eps: f64,
    shuts: impl Fn(Vec2) -> bool,
) -> Rescue {
    match flush.filter(|f| area.width() < 2.0 * eps || shuts(f.contact)) {
        Some(p) => Rescue::Closed(p),
        None => Rescue::Nothing,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::v2;

    #[test]
    fn only_a_short_area_or_a_shutting_touch_on_its_chord_closes_flush() {
        let eps = 0.002;
        let p = Posture::new(v2(0.001, 0.2), v2(0.001, -0.02));
        let touch = Some(p);
        let short = Area::lid(v2(0.0, -0.02), v2(0.0021, -0.02));
        assert_eq!(
            flush_close(&short, touch, eps, |_| false),
            Rescue::Closed(p)
        );
        assert_eq!(flush_close(&short, None, eps, |_| true), Rescue::Nothing);
        // Two eps and wider: only a touch that shuts the area closes it.
        let wide = Area::lid(v2(0.0, -0.02), v2(0.004, -0.02));
        assert_eq!(flush_close(&wide, touch, eps, |_| false), Rescue::Nothing);
        assert_eq!(flush_close(&wide, touch, eps, |_| true), Rescue::Closed(p));
    }
}
