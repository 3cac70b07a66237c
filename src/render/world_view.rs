//! The world picture: solid, lids, touchable and never-touchable contour, labels, scale, legend.

use super::{Style, SvgCanvas};
use crate::geometry::{Vec2, v2};
use crate::oracle::Touchability;
use crate::world::World;

/// Never-touchable stretches shorter than this are not drawn, metres.
pub const MIN_DRAWN_M: f64 = 5e-4;

/// Colours of the world picture (shared by the planner's pictures).
#[derive(Debug, Clone, Copy)]
pub struct WorldPalette;

impl WorldPalette {
    /// Solid fill.
    pub const SOLID: &'static str = "#d9d4c7";
    /// Known surface outside the lids.
    pub const KNOWN: &'static str = "#555555";
    /// Touchable unknown contour.
    pub const TOUCHABLE: &'static str = "#1f9e4a";
    /// Never-touchable unknown contour.
    pub const UNTOUCHABLE: &'static str = "#d62728";
    /// Lids.
    pub const LID: &'static str = "#1f5fbf";
}

/// Draw the world (and its touchability, if given) on a fresh canvas sized to it. Returns the
/// canvas (for more drawing) and the pixel row below the picture where a legend may start.
/// `extra` points (an arm, say) are kept inside the picture too.
pub fn draw_world(
    world: &World,
    touch: Option<&Touchability>,
    extra: &[Vec2],
    width_px: f64,
    footer_px: f64,
) -> (SvgCanvas, f64) {
    draw_world_with(world, touch, extra, width_px, footer_px, 3.0)
}

/// [`draw_world`] with the contour drawn `band_px` wide (a wide band shows under what a run
/// drew over it).
pub fn draw_world_with(
    world: &World,
    touch: Option<&Touchability>,
    extra: &[Vec2],
    width_px: f64,
    footer_px: f64,
    band_px: f64,
) -> (SvgCanvas, f64) {
    let pts = world.surface().points();
    let (mut min, mut max) = (
        v2(f64::INFINITY, f64::INFINITY),
        v2(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for p in pts.iter().chain(extra) {
        min = min.inf(p);
        max = max.sup(p);
    }
    let pad = 0.08 * (max.x - min.x).max(max.y - min.y);
    let top = max.y + pad;
    let bottom = min.y - 0.3 * crate::world::FLOOR_DEPTH;
    let mut cv = SvgCanvas::new(
        v2(min.x - 0.02 * pad, bottom),
        v2(max.x + 0.02 * pad, top),
        width_px,
        30.0,
        footer_px,
    );
    // Solid, clipped at the picture's bottom edge.
    let mut solid: Vec<Vec2> = pts.to_vec();
    solid.push(v2(pts[pts.len() - 1].x, bottom));
    solid.push(v2(pts[0].x, bottom));
    cv.polygon(&solid, &Style::fill(WorldPalette::SOLID));
    cv.polyline(pts, &Style::stroke(WorldPalette::KNOWN, 2.0));
    for (k, &lid) in world.lids().iter().enumerate() {
        let contour = world.lid_contour(lid);
        let (a, b) = world.lid_points(lid);
        cv.polyline(
            contour.points(),
            &Style::stroke(WorldPalette::TOUCHABLE, band_px),
        );
        if let Some(t) = touch.and_then(|t| t.lids.get(k)) {
            // Stretches under half a millimetre (a round probe's corner gaps) would only
            // speckle the contour.
            for iv in t
                .untouchable
                .iter()
                .filter(|iv| iv[1] - iv[0] >= MIN_DRAWN_M)
            {
                cv.polyline(
                    contour.slice(iv[0], iv[1]).points(),
                    &Style::stroke(WorldPalette::UNTOUCHABLE, band_px + 1.0),
                );
            }
        }
        cv.line(a, b, &Style::stroke(WorldPalette::LID, 1.5).dashed("6 4"));
        let suffix = if world.lids().len() > 1 {
            format!("{k}")
        } else {
            String::new()
        };
        for (p, name) in [(a, "A"), (b, "B")] {
            cv.dot(p, 3.5, &Style::fill(WorldPalette::LID));
            cv.text(
                p,
                0.0,
                -9.0,
                13.0,
                WorldPalette::LID,
                &format!("{name}0{suffix}"),
            );
        }
    }
    let (_, h) = cv.size_px();
    (cv, h - footer_px)
}

/// A legend of `(colour, dashed, label)` rows starting at pixel row `y`.
pub fn legend(cv: &mut SvgCanvas, y: f64, rows: &[(&str, bool, &str)]) {
    let mut x = 30.0;
    for &(colour, dashed, label) in rows {
        let mut st = Style::stroke(colour, 3.0);
        if dashed {
            st = st.dashed("6 4");
        }
        cv.line_px((x, y), (x + 24.0, y), &st);
        cv.text_px(x + 30.0, y + 4.0, 12.0, "start", "#222", label);
        x += 44.0 + 7.2 * label.len() as f64;
    }
}

/// The world picture as SVG: solid filled, lids dashed, touchable contour green, never-touchable
/// red, `A0`/`B0` labelled, a scale bar, a legend and the oracle's figures.
pub fn render_world(world: &World, touch: &Touchability) -> String {
    let (mut cv, y) = draw_world(world, Some(touch), &[], 900.0, 90.0);
    cv.scale_bar(y + 10.0);
    legend(
        &mut cv,
        y + 40.0,
        &[
            (WorldPalette::KNOWN, false, "known surface"),
            (WorldPalette::TOUCHABLE, false, "touchable"),
            (
                WorldPalette::UNTOUCHABLE,
                false,
                "never touchable (>= 0.5 mm)",
            ),
            (WorldPalette::LID, true, "lid A0B0"),
        ],
    );
    let summary = format!(
        "{} — probe L = {:.3} m, r = {:.1} mm — unknown contour {:.3} m, touchable {:.3} m ({:.1}%)",
        world.name(),
        touch.probe.length_m,
        touch.probe.radius_m * 1000.0,
        touch.contour_length_m(),
        touch.touchable_length_m(),
        100.0 * touch.touchable_length_m() / touch.contour_length_m().max(1e-12)
    );
    cv.text_px(30.0, y + 70.0, 13.0, "start", "#222", &summary);
    cv.finish()
}
