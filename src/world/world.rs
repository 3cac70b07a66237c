//! The validated world: the surface, the solid polygon, its convex hull and the lids.

use super::{WORLD_FORMAT, WORLD_KEYS, WorldError, WorldErrorKind, WorldFile};
use crate::geometry::{
    Polyline, Segment, Vec2, convex_hull, cross, point_in_convex_polygon, segment_distance,
    segments_intersect, signed_area, v2,
};
use serde::Deserialize;

/// Default smoothness scale `eps`, metres.
pub const DEFAULT_EPS: f64 = 0.002;
/// Largest allowed `eps`, metres.
pub const MAX_EPS: f64 = 0.05;
/// Largest allowed |coordinate|, metres.
pub const MAX_COORD: f64 = 10.0;
/// Depth of the floor below the lowest surface point, metres.
pub const FLOOR_DEPTH: f64 = 0.05;

/// One initial unknown area: the chord from surface vertex `a` (`A0`) to vertex `b` (`B0`), `a < b`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Lid {
    /// Index of `A0` in the surface.
    pub a: usize,
    /// Index of `B0` in the surface.
    pub b: usize,
}

/// A loaded, validated world (see [`WorldFile`] for the file form). Immutable.
#[derive(Debug, Clone, PartialEq)]
pub struct World {
    name: String,
    description: Option<String>,
    eps: f64,
    surface: Polyline,
    solid: Vec<Vec2>,
    hull: Vec<Vec2>,
    lids: Vec<Lid>,
    lids_given: bool,
    y_floor: f64,
}

impl World {
    /// Parse and validate a world from raw file bytes (refusing text that is not UTF-8).
    pub fn from_toml_bytes(bytes: &[u8], origin: &str) -> Result<World, WorldError> {
        match std::str::from_utf8(bytes) {
            Ok(text) => World::from_toml_str(text, origin),
            Err(e) => {
                let line = bytes[..e.valid_up_to()]
                    .iter()
                    .filter(|&&c| c == b'\n')
                    .count()
                    + 1;
                let message = format!("byte {} is not UTF-8 text", e.valid_up_to());
                Err(WorldError {
                    file: origin.to_string(),
                    kind: WorldErrorKind::Syntax { line, message },
                })
            }
        }
    }

    /// Parse and validate a world from TOML text. `origin` names the file in errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<World, WorldError> {
        let err = |kind| WorldError {
            file: origin.to_string(),
            kind,
        };
        let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].lines().count().max(1))
                .unwrap_or(1);
            err(WorldErrorKind::Syntax {
                line,
                message: one_line(e.message()),
            })
        })?;
        for key in table.keys() {
            if !WORLD_KEYS.contains(&key.as_str()) {
                return Err(err(WorldErrorKind::UnknownKey { key: key.clone() }));
            }
        }
        for key in ["format", "name", "surface"] {
            if !table.contains_key(key) {
                return Err(err(WorldErrorKind::MissingKey { key }));
            }
        }
        if let Some(toml::Value::Array(points)) = table.get("surface") {
            // Name the point whose numbers are not numbers.
            for (i, p) in points.iter().enumerate() {
                let ok = match p {
                    toml::Value::Array(cs) => cs.iter().all(|c| c.is_float() || c.is_integer()),
                    _ => false,
                };
                if !ok {
                    let message = format!("{p} is not an array of numbers [x, y]");
                    return Err(err(WorldErrorKind::FieldType {
                        key: format!("surface[{i}]"),
                        message,
                    }));
                }
            }
        }
        for (key, value) in &table {
            // Deserialize key by key so a type error names its field.
            let mut one = toml::Table::new();
            one.insert(key.clone(), value.clone());
            for required in ["format", "name", "surface"] {
                if required != key {
                    one.insert(required.to_string(), placeholder(required));
                }
            }
            if let Err(e) = WorldFile::deserialize(one) {
                return Err(err(WorldErrorKind::FieldType {
                    key: key.clone(),
                    message: one_line(e.message()),
                }));
            }
        }
        let file = WorldFile::deserialize(table).map_err(|e| {
            err(WorldErrorKind::FieldType {
                key: "?".into(),
                message: one_line(e.message()),
            })
        })?;
        World::from_file(&file).map_err(err)
    }

    /// Validate a [`WorldFile`]; the error names the rule that failed.
    pub fn from_file(file: &WorldFile) -> Result<World, WorldErrorKind> {
        use WorldErrorKind as K;
        if file.format != WORLD_FORMAT {
            return Err(K::Format { found: file.format });
        }
        if file.name.trim().is_empty() {
            return Err(K::EmptyName);
        }
        let eps = file.eps.unwrap_or(DEFAULT_EPS);
        if !(eps > 0.0 && eps <= MAX_EPS) {
            return Err(K::Eps { value: eps });
        }
        let mut pts = Vec::with_capacity(file.surface.len());
        for (index, p) in file.surface.iter().enumerate() {
            if p.len() != 2 {
                return Err(K::PointArity {
                    index,
                    count: p.len(),
                });
            }
            for &value in p {
                if !value.is_finite() {
                    return Err(K::NonFinite { index, value });
                }
                if value.abs() > MAX_COORD {
                    return Err(K::OutOfRange { index, value });
                }
            }
            pts.push(v2(p[0], p[1]));
        }
        let n = pts.len();
        if n < 3 {
            return Err(K::TooFewPoints { count: n });
        }
        for index in 0..n - 1 {
            let length = (pts[index + 1] - pts[index]).norm();
            if length < eps {
                return Err(K::ShortEdge { index, length, eps });
            }
        }
        let y_floor = pts.iter().map(|p| p.y).fold(f64::INFINITY, f64::min) - FLOOR_DEPTH;
        let mut solid = pts.clone();
        solid.push(v2(pts[n - 1].x, y_floor));
        solid.push(v2(pts[0].x, y_floor));
        check_simple(&solid)?;
        let area = signed_area(&solid);
        if area >= 0.0 {
            return Err(K::UpsideDown { area });
        }
        for i in 0..n - 1 {
            for j in i + 2..n - 1 {
                let distance = segment_distance(
                    Segment::new(pts[i], pts[i + 1]),
                    Segment::new(pts[j], pts[j + 1]),
                );
                if distance < eps {
                    return Err(K::TooClose {
                        first: i,
                        second: j,
                        distance,
                        eps,
                    });
                }
            }
        }
        let hull: Vec<Vec2> = convex_hull(&solid).into_iter().map(|i| solid[i]).collect();
        let (lids, lids_given) = match &file.unknown {
            Some(pairs) => (check_unknown(&pts, pairs)?, true),
            None => (hull_lids(&solid, n), false),
        };
        if lids.is_empty() {
            return Err(K::NoUnknownArea);
        }
        Ok(World {
            name: file.name.clone(),
            description: file.description.clone(),
            eps,
            surface: Polyline::new(pts),
            solid,
            hull,
            lids,
            lids_given,
            y_floor,
        })
    }

    /// The world back in file form (lids written only if the file gave them).
    pub fn to_file(&self) -> WorldFile {
        WorldFile {
            format: WORLD_FORMAT,
            name: self.name.clone(),
            description: self.description.clone(),
            eps: Some(self.eps),
            surface: self
                .surface
                .points()
                .iter()
                .map(|p| vec![p.x, p.y])
                .collect(),
            unknown: self.lids_given.then(|| {
                self.lids
                    .iter()
                    .map(|l| vec![l.a as i64, l.b as i64])
                    .collect()
            }),
        }
    }

    /// The world's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The description, if any.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }

    /// Smoothness scale `eps`, metres.
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// The surface polyline (left to right, solid on the right).
    pub fn surface(&self) -> &Polyline {
        &self.surface
    }

    /// The solid polygon: the surface, then `(x_last, y_floor)` and `(x_first, y_floor)`. Clockwise.
    pub fn solid(&self) -> &[Vec2] {
        &self.solid
    }

    /// The edges of the solid polygon.
    pub fn solid_edges(&self) -> impl Iterator<Item = Segment> + '_ {
        let n = self.solid.len();
        (0..n).map(move |i| Segment::new(self.solid[i], self.solid[(i + 1) % n]))
    }

    /// The convex hull of the solid, counter-clockwise. Outside it is the free area `F`.
    pub fn hull(&self) -> &[Vec2] {
        &self.hull
    }

    /// Whether `p` is in the free area `F` (strictly outside the convex hull).
    pub fn in_free_area(&self, p: Vec2) -> bool {
        !point_in_convex_polygon(&self.hull, p, -1e-12)
    }

    /// The floor level, metres.
    pub fn y_floor(&self) -> f64 {
        self.y_floor
    }

    /// The initial unknown areas.
    pub fn lids(&self) -> &[Lid] {
        &self.lids
    }

    /// The unknown contour `C(A0, B0)` under a lid, from `A0` to `B0`.
    pub fn lid_contour(&self, lid: Lid) -> Polyline {
        Polyline::new(self.surface.points()[lid.a..=lid.b].to_vec())
    }

    /// The lid's end points `(A0, B0)`.
    pub fn lid_points(&self, lid: Lid) -> (Vec2, Vec2) {
        (self.surface.points()[lid.a], self.surface.points()[lid.b])
    }

    /// The largest distance from an unknown contour vertex to its lid chord (the reach a probe
    /// needs to touch the deepest point straight through the lid), metres.
    pub fn max_lid_depth(&self) -> f64 {
        self.lids
            .iter()
            .flat_map(|&lid| {
                let (a, b) = self.lid_points(lid);
                let chord = Segment::new(a, b);
                self.surface.points()[lid.a..=lid.b]
                    .iter()
                    .map(move |&p| chord.distance_to(p))
            })
            .fold(0.0, f64::max)
    }
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn placeholder(key: &str) -> toml::Value {
    match key {
        "format" => toml::Value::Integer(1),
        "name" => toml::Value::String("x".into()),
        _ => toml::Value::Array(vec![]),
    }
}

fn edge_name(i: usize, n_surface: usize) -> String {
    match i {
        _ if i + 1 < n_surface => format!("surface edge {i}"),
        _ if i + 1 == n_surface => "the right side".to_string(),
        _ if i == n_surface => "the floor".to_string(),
        _ => "the left side".to_string(),
    }
}

fn check_simple(solid: &[Vec2]) -> Result<(), WorldErrorKind> {
    let m = solid.len();
    let n_surface = m - 2;
    let edge = |i: usize| Segment::new(solid[i], solid[(i + 1) % m]);
    let not_simple = |i, j| WorldErrorKind::NotSimple {
        first: edge_name(i, n_surface),
        second: edge_name(j, n_surface),
    };
    for i in 0..m {
        for j in i + 1..m {
            let adjacent = j == i + 1 || (i == 0 && j == m - 1);
            if adjacent {
                // Neighbours share a vertex; they must not fold back onto each other.
                let (p, q) = if j == i + 1 {
                    (edge(i), edge(j))
                } else {
                    (edge(j), edge(i))
                };
                let u = p.b - p.a;
                let w = q.b - q.a;
                if cross(u, w).abs() <= 1e-12 * u.norm() * w.norm() && u.dot(&w) < 0.0 {
                    return Err(not_simple(i, j));
                }
            } else if segments_intersect(edge(i), edge(j)) {
                return Err(not_simple(i, j));
            }
        }
    }
    Ok(())
}

/// The lids: hull edges (with collinear points on them split out) between non-neighbour
/// surface vertices.
fn hull_lids(solid: &[Vec2], n_surface: usize) -> Vec<Lid> {
    let hull = convex_hull(solid);
    let mut lids = Vec::new();
    let h = hull.len();
    for k in 0..h {
        let (u, v) = (hull[k], hull[(k + 1) % h]);
        let seg = Segment::new(solid[u], solid[v]);
        let len = seg.length();
        let tol = 1e-9 * (1.0 + len);
        // Every polygon vertex on this hull edge, in order along it.
        let mut on: Vec<(f64, usize)> = (0..solid.len())
            .filter(|&i| seg.distance_to(solid[i]) <= tol)
            .map(|i| ((solid[i] - seg.a).dot(&(seg.b - seg.a)) / (len * len), i))
            .collect();
        on.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        for w in on.windows(2) {
            let (i, j) = (w[0].1.min(w[1].1), w[0].1.max(w[1].1));
            if j < n_surface && j - i >= 2 && (solid[j] - solid[i]).norm() > tol {
                lids.push(Lid { a: i, b: j });
            }
        }
    }
    lids.sort_by_key(|l| l.a);
    lids.dedup();
    lids
}

fn check_unknown(pts: &[Vec2], pairs: &[Vec<i64>]) -> Result<Vec<Lid>, WorldErrorKind> {
    use WorldErrorKind as K;
    let n = pts.len();
    let mut lids = Vec::new();
    for (pair, p) in pairs.iter().enumerate() {
        if p.len() != 2 {
            return Err(K::UnknownArity {
                pair,
                count: p.len(),
            });
        }
        let (a, b) = (p[0], p[1]);
        if !(0 <= a && a < b && b < n as i64) {
            return Err(K::UnknownIndex { pair, a, b, n });
        }
        let (a, b) = (a as usize, b as usize);
        if b - a < 2 {
            return Err(K::UnknownSpan { pair, a, b });
        }
        let chord = Segment::new(pts[a], pts[b]);
        let d = chord.b - chord.a;
        for (vertex, &p) in pts.iter().enumerate().take(b).skip(a + 1) {
            let side = cross(d, p - chord.a);
            if side >= -1e-12 * d.norm() * (p - chord.a).norm() {
                return Err(K::UnknownNotBelow { pair, a, b, vertex });
            }
        }
        for edge in 0..n - 1 {
            let e = Segment::new(pts[edge], pts[edge + 1]);
            let touches_end = edge + 1 == a || edge == a || edge + 1 == b || edge == b;
            let hit = if touches_end {
                // Sharing an end point is fine; overlapping the chord beyond it is not.
                let shared = if edge == a || edge + 1 == a {
                    pts[a]
                } else {
                    pts[b]
                };
                let other = if e.a == shared { e.b } else { e.a };
                let u = other - shared;
                let along = if shared == pts[a] { d } else { -d };
                cross(along, u).abs() <= 1e-12 * along.norm() * u.norm() && along.dot(&u) > 0.0
            } else {
                segments_intersect(chord, e)
            };
            if hit {
                return Err(K::UnknownCrosses { pair, a, b, edge });
            }
        }
        lids.push(Lid { a, b });
    }
    Ok(lids)
}
