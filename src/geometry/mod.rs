//! Plane geometry in `f64`: points, segments, polygons and sets of directions.
//!
//! Everything here is pure math with no notion of a world, a probe or a simulation, so every other
//! module (including the planner) may use it.

mod angle_set;
mod polygon;
mod polyline;
mod probe_shape;
mod segment;

pub use angle_set::{AngleInterval, AngleSet};
pub use polygon::{convex_hull, point_in_convex_polygon, point_in_polygon, signed_area};
pub use polyline::Polyline;
pub use probe_shape::ProbeShape;
pub use segment::{Segment, cross, segment_distance, segments_intersect};

/// A point or vector in the plane, metres. `+x` right, `+y` up.
pub type Vec2 = nalgebra::Vector2<f64>;

/// Shorthand constructor for [`Vec2`].
#[inline]
pub fn v2(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

/// The angle of `v` in `(-pi, pi]`, counter-clockwise from `+x`.
#[inline]
pub fn angle_of(v: Vec2) -> f64 {
    v.y.atan2(v.x)
}

/// The unit vector at angle `a` (counter-clockwise from `+x`).
#[inline]
pub fn unit(a: f64) -> Vec2 {
    v2(a.cos(), a.sin())
}

/// `v` turned by `a` radians, counter-clockwise positive.
#[inline]
pub fn turned(v: Vec2, a: f64) -> Vec2 {
    let (sin, cos) = a.sin_cos();
    v2(v.x * cos - v.y * sin, v.x * sin + v.y * cos)
}

/// `a` wrapped into `(-pi, pi]`.
pub fn wrap_pi(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut r = a % two_pi;
    if r <= -std::f64::consts::PI {
        r += two_pi;
    } else if r > std::f64::consts::PI {
        r -= two_pi;
    }
    r
}
