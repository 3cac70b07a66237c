//! An SVG canvas that maps world metres (`+y` up) to picture pixels (`+y` down).

use crate::geometry::Vec2;
use std::fmt::Write;

/// Stroke and fill of a shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Style {
    /// Stroke colour (any SVG colour) or `none`.
    pub stroke: String,
    /// Stroke width, pixels.
    pub width: f64,
    /// Fill colour or `none`.
    pub fill: String,
    /// Dash pattern (`stroke-dasharray`), empty for solid.
    pub dash: String,
    /// Opacity in `[0, 1]`.
    pub opacity: f64,
}

impl Style {
    /// A solid stroke.
    pub fn stroke(colour: &str, width: f64) -> Style {
        Style {
            stroke: colour.into(),
            width,
            fill: "none".into(),
            dash: String::new(),
            opacity: 1.0,
        }
    }
    /// A filled shape without outline.
    pub fn fill(colour: &str) -> Style {
        Style {
            stroke: "none".into(),
            width: 0.0,
            fill: colour.into(),
            dash: String::new(),
            opacity: 1.0,
        }
    }
    /// The same style dashed.
    pub fn dashed(mut self, pattern: &str) -> Style {
        self.dash = pattern.into();
        self
    }
    /// The same style at `opacity`.
    pub fn faded(mut self, opacity: f64) -> Style {
        self.opacity = opacity;
        self
    }
    fn attrs(&self) -> String {
        let mut s = format!(
            r#"stroke="{}" stroke-width="{:.2}" fill="{}" stroke-linejoin="round" stroke-linecap="round""#,
            self.stroke, self.width, self.fill
        );
        if !self.dash.is_empty() {
            let _ = write!(s, r#" stroke-dasharray="{}""#, self.dash);
        }
        if self.opacity < 1.0 {
            let _ = write!(s, r#" opacity="{:.3}""#, self.opacity);
        }
        s
    }
}

/// An SVG document whose drawing calls take world coordinates.
#[derive(Debug, Clone)]
pub struct SvgCanvas {
    width_px: f64,
    height_px: f64,
    scale: f64,
    min: Vec2,
    max_y: f64,
    margin_px: f64,
    body: String,
}

impl SvgCanvas {
    /// A canvas showing the world box `min..max` in a picture `width_px` wide (height follows the
    /// aspect ratio), with `margin_px` around it and `footer_px` of extra space below for text.
    pub fn new(min: Vec2, max: Vec2, width_px: f64, margin_px: f64, footer_px: f64) -> SvgCanvas {
        let span = (max - min).map(|c| c.max(1e-6));
        let scale = (width_px - 2.0 * margin_px) / span.x;
        let height_px = span.y * scale + 2.0 * margin_px + footer_px;
        SvgCanvas {
            width_px,
            height_px,
            scale,
            min,
            max_y: max.y,
            margin_px,
            body: String::new(),
        }
    }

    /// Pixels per metre.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Picture size in pixels.
    pub fn size_px(&self) -> (f64, f64) {
        (self.width_px, self.height_px)
    }

    /// Pixel position of world point `p`.
    pub fn px(&self, p: Vec2) -> (f64, f64) {
        (
            self.margin_px + (p.x - self.min.x) * self.scale,
            self.margin_px + (self.max_y - p.y) * self.scale,
        )
    }

    fn points(&self, pts: &[Vec2]) -> String {
        let mut s = String::with_capacity(pts.len() * 16);
        for &p in pts {
            let (x, y) = self.px(p);
            let _ = write!(s, "{x:.2},{y:.2} ");
        }
        s
    }

    /// A closed polygon.
    pub fn polygon(&mut self, pts: &[Vec2], style: &Style) {
        let _ = writeln!(
            self.body,
            r#"<polygon points="{}" {}/>"#,
            self.points(pts),
            style.attrs()
        );
    }

    /// An open polyline.
    pub fn polyline(&mut self, pts: &[Vec2], style: &Style) {
        if pts.len() >= 2 {
            let _ = writeln!(
                self.body,
                r#"<polyline points="{}" {}/>"#,
                self.points(pts),
                style.attrs()
            );
        }
    }

    /// A segment.
    pub fn line(&mut self, a: Vec2, b: Vec2, style: &Style) {
        self.polyline(&[a, b], style);
    }

    /// A circle of radius `r_px` pixels at world point `c`.
    pub fn dot(&mut self, c: Vec2, r_px: f64, style: &Style) {
        let (x, y) = self.px(c);
        let _ = writeln!(
            self.body,
            r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r_px:.2}" {}/>"#,
            style.attrs()
        );
    }

    /// Text at a pixel position.
    pub fn text_px(
        &mut self,
        x: f64,
        y: f64,
        size_px: f64,
        anchor: &str,
        colour: &str,
        text: &str,
    ) {
        let _ = writeln!(
            self.body,
            r#"<text x="{x:.1}" y="{y:.1}" font-family="sans-serif" font-size="{size_px:.1}" text-anchor="{anchor}" fill="{colour}">{}</text>"#,
            escape(text)
        );
    }

    /// Text at a world point, offset by pixels.
    pub fn text(&mut self, p: Vec2, dx: f64, dy: f64, size_px: f64, colour: &str, text: &str) {
        let (x, y) = self.px(p);
        self.text_px(x + dx, y + dy, size_px, "middle", colour, text);
    }

    /// A line in pixel coordinates.
    pub fn line_px(&mut self, a: (f64, f64), b: (f64, f64), style: &Style) {
        let _ = writeln!(
            self.body,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" {}/>"#,
            a.0,
            a.1,
            b.0,
            b.1,
            style.attrs()
        );
    }

    /// A rectangle in pixel coordinates.
    pub fn rect_px(&mut self, x: f64, y: f64, w: f64, h: f64, style: &Style) {
        let _ = writeln!(
            self.body,
            r#"<rect x="{x:.2}" y="{y:.2}" width="{w:.2}" height="{h:.2}" {}/>"#,
            style.attrs()
        );
    }

    /// A scale bar of a round length near a fifth of the picture, at the bottom left.
    pub fn scale_bar(&mut self, y_px: f64) {
        let target = (self.width_px - 2.0 * self.margin_px) / self.scale / 5.0;
        let pow = 10f64.powf(target.log10().floor());
        let len = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * pow)
            .rfind(|&l| l <= target)
            .unwrap_or(pow);
        let x0 = self.margin_px;
        let x1 = x0 + len * self.scale;
        let st = Style::stroke("#222", 2.0);
        self.line_px((x0, y_px), (x1, y_px), &st);
        self.line_px((x0, y_px - 5.0), (x0, y_px + 5.0), &st);
        self.line_px((x1, y_px - 5.0), (x1, y_px + 5.0), &st);
        let label = if len >= 1.0 {
            format!("{len} m")
        } else {
            format!("{} mm", (len * 1000.0).round())
        };
        self.text_px(0.5 * (x0 + x1), y_px - 8.0, 12.0, "middle", "#222", &label);
    }

    /// The finished SVG document.
    pub fn finish(&self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{}</svg>\n",
            self.body,
            w = self.width_px,
            h = self.height_px
        )
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
