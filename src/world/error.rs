//! Why a world file was refused: one variant per validation rule.

use thiserror::Error;

/// A world file that failed to load, with the file it came from.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{file}: {kind}")]
pub struct WorldError {
    /// The file (or other origin) the world came from.
    pub file: String,
    /// Which rule failed, with the offending values.
    pub kind: WorldErrorKind,
}

/// One validation rule of format 1, with the values that broke it.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum WorldErrorKind {
    /// The text is not TOML (or not UTF-8).
    #[error("line {line}: not valid TOML: {message} [rule: toml-syntax]")]
    Syntax {
        /// 1-based line of the problem.
        line: usize,
        /// The parser's message, on one line.
        message: String,
    },
    /// A key that format 1 does not have.
    #[error(
        "unknown key `{key}` (allowed: format, name, description, eps, surface, unknown) [rule: known-keys]"
    )]
    UnknownKey {
        /// The key as written.
        key: String,
    },
    /// A required key is absent.
    #[error("missing required key `{key}` [rule: required-keys]")]
    MissingKey {
        /// The missing key.
        key: &'static str,
    },
    /// A key holds a value of the wrong type.
    #[error("field `{key}`: {message} [rule: field-type]")]
    FieldType {
        /// The key.
        key: String,
        /// What was wrong.
        message: String,
    },
    /// `format` is not 1.
    #[error("field `format`: found {found}, only format 1 exists [rule: format]")]
    Format {
        /// The value found.
        found: i64,
    },
    /// `name` is empty.
    #[error("field `name`: must be non-empty [rule: name]")]
    EmptyName,
    /// `eps` outside `(0, 0.05]`.
    #[error("field `eps`: {value} m is outside 0 < eps <= 0.05 [rule: eps-range]")]
    Eps {
        /// The value found.
        value: f64,
    },
    /// A point that is not exactly two numbers.
    #[error(
        "surface[{index}]: has {count} numbers, each point is exactly [x, y] [rule: point-arity]"
    )]
    PointArity {
        /// Point index.
        index: usize,
        /// How many numbers it held.
        count: usize,
    },
    /// A coordinate that is NaN or infinite.
    #[error("surface[{index}]: coordinate {value:?} is not a finite number [rule: finite]")]
    NonFinite {
        /// Point index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A coordinate beyond ±10 m.
    #[error(
        "surface[{index}]: coordinate {value:?} is outside |c| <= 10 m [rule: coordinate-range]"
    )]
    OutOfRange {
        /// Point index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// Fewer than three points.
    #[error("field `surface`: {count} points, at least 3 are needed [rule: min-points]")]
    TooFewPoints {
        /// How many points there were.
        count: usize,
    },
    /// An edge shorter than `eps`.
    #[error("surface edge {index} (points {index}→{next}): length {length:.6} m is shorter than eps = {eps} m [rule: edge-length]", next = index + 1)]
    ShortEdge {
        /// Edge index (from point `index` to `index + 1`).
        index: usize,
        /// Its length, metres.
        length: f64,
        /// The world's eps.
        eps: f64,
    },
    /// Two edges of the solid polygon cross or touch.
    #[error(
        "solid polygon is not simple: {first} and {second} cross or touch [rule: simple-polygon]"
    )]
    NotSimple {
        /// The first edge, named (`surface edge i`, `floor`, `left side`, `right side`).
        first: String,
        /// The second edge.
        second: String,
    },
    /// The solid is on the left of travel.
    #[error(
        "field `surface`: the solid lies on the left of travel (signed area {area:.6} m² > 0); walk the surface left to right with the solid on the right [rule: orientation]"
    )]
    UpsideDown {
        /// Signed area of the solid polygon as listed.
        area: f64,
    },
    /// Two non-adjacent surface edges closer than `eps`.
    #[error(
        "surface edges {first} and {second} are {distance:.6} m apart, closer than eps = {eps} m [rule: edge-separation]"
    )]
    TooClose {
        /// First edge index.
        first: usize,
        /// Second edge index.
        second: usize,
        /// Their distance, metres.
        distance: f64,
        /// The world's eps.
        eps: f64,
    },
    /// An `unknown` entry that is not a pair.
    #[error(
        "unknown[{pair}]: has {count} numbers, each entry is a pair [a, b] [rule: unknown-arity]"
    )]
    UnknownArity {
        /// Entry index.
        pair: usize,
        /// How many numbers it held.
        count: usize,
    },
    /// An `unknown` pair with indices out of order or range.
    #[error("unknown[{pair}]: [{a}, {b}] breaks 0 <= a < b < {n} [rule: unknown-index]")]
    UnknownIndex {
        /// Entry index.
        pair: usize,
        /// First index.
        a: i64,
        /// Second index.
        b: i64,
        /// Number of surface points.
        n: usize,
    },
    /// An `unknown` pair of neighbouring vertices.
    #[error("unknown[{pair}]: [{a}, {b}] spans no vertex, b - a must be >= 2 [rule: unknown-span]")]
    UnknownSpan {
        /// Entry index.
        pair: usize,
        /// First index.
        a: usize,
        /// Second index.
        b: usize,
    },
    /// A vertex under an `unknown` pair that is not strictly below its chord.
    #[error(
        "unknown[{pair}]: surface[{vertex}] is not strictly below the chord {a}→{b} [rule: unknown-below]"
    )]
    UnknownNotBelow {
        /// Entry index.
        pair: usize,
        /// First index.
        a: usize,
        /// Second index.
        b: usize,
        /// The offending vertex.
        vertex: usize,
    },
    /// An `unknown` chord that crosses the surface.
    #[error(
        "unknown[{pair}]: the chord {a}→{b} crosses surface edge {edge} [rule: unknown-crossing]"
    )]
    UnknownCrosses {
        /// Entry index.
        pair: usize,
        /// First index.
        a: usize,
        /// Second index.
        b: usize,
        /// The crossed edge.
        edge: usize,
    },
    /// Nothing to explore: no lid and no `unknown` pair.
    #[error(
        "field `surface`: no unknown area (the surface has no concavity under its convex hull) and no `unknown` pairs [rule: has-unknown]"
    )]
    NoUnknownArea,
}
