//! The touchability oracle: which parts of each unknown contour some straight probe can touch.
//!
//! Ground truth for every later metric; the planner never sees it. A surface point `p` is
//! **touchable** by a probe of length `L` and radius `r` when some straight posture has its tip
//! on `p`, overlaps no solid, and has its far end (the end joint) strictly outside the convex hull
//! of the solid (in `F`). The arm itself is assumed dexterous enough (paper 3.2).
//!
//! Method (exact per point, sampled along the contour):
//! - `r = 0`: from `p`, every solid edge not through `p` blocks the arc of directions it subtends;
//!   the edges through `p` leave the free wedge. The joint is at `p + L·d`.
//! - `r > 0`: the tip's cap centre is `c = p + r·n` for a surface normal `n` at `p` (the normal cone
//!   at a convex vertex is sampled); the ball there must clear every edge, and each edge, grown by
//!   `r`, blocks the arc of axis directions that would pass within `r` of it. The joint is at
//!   `c + (L - r)·d`.
//! - Directions whose joint lands outside the hull form a second arc set (the circle of the axis
//!   length cut by the hull edges). `p` is touchable iff the free and the reach sets overlap.
//! - The contour is sampled every `spacing_m` inside each edge and within `bisect_tol_m` of each
//!   end (where a round probe leaves a gap at every concave vertex), and every change of status is
//!   bisected to `bisect_tol_m`, so only features narrower than the spacing can be missed away
//!   from vertices. `tests/oracle_analytic.rs` checks hand-computed shapes to 1e-5 m.

mod touch;

pub use touch::{LidTouchability, OracleConfig, Touchability, is_touchable, touchability};
