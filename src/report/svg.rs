//! A small SVG writer that maps battlefield metres to pixels.
//!
//! Written by hand rather than with the `svg` crate: our figures need only a handful of
//! elements, and we want byte-deterministic output with fixed number formatting, which plain
//! `format!` gives directly.

use crate::geom::Point;
use crate::scenario::Area;
use std::fmt::Write;

/// Stroke and fill of one element.
#[derive(Debug, Clone, Copy)]
pub struct Style {
    /// Stroke colour (CSS), or "none".
    pub stroke: &'static str,
    /// Stroke width, px.
    pub width: f64,
    /// Fill colour (CSS), or "none".
    pub fill: &'static str,
    /// Fill opacity, 0–1.
    pub fill_opacity: f64,
    /// Dash pattern, e.g. "6 4", or "" for a solid line.
    pub dash: &'static str,
}

impl Style {
    /// A solid stroke with no fill.
    pub const fn line(stroke: &'static str, width: f64) -> Self {
        Self {
            stroke,
            width,
            fill: "none",
            fill_opacity: 1.0,
            dash: "",
        }
    }

    /// This style with a dash pattern.
    pub const fn dashed(self, dash: &'static str) -> Self {
        Self { dash, ..self }
    }

    /// This style with a fill.
    pub const fn filled(self, fill: &'static str, opacity: f64) -> Self {
        Self {
            fill,
            fill_opacity: opacity,
            ..self
        }
    }

    pub(super) fn attrs(&self) -> String {
        let mut s = format!(
            r#"stroke="{}" stroke-width="{:.2}" fill="{}""#,
            self.stroke, self.width, self.fill
        );
        if self.fill != "none" && self.fill_opacity < 1.0 {
            let _ = write!(s, r#" fill-opacity="{:.2}""#, self.fill_opacity);
        }
        if !self.dash.is_empty() {
            let _ = write!(s, r#" stroke-dasharray="{}""#, self.dash);
        }
        s
    }
}

/// The `<text class="notice">` of a warning in words at (x, y) px: bold, dark red.
pub fn notice_element(x: f64, y: f64, text: &str) -> String {
    format!(
        r##"<text class="notice" x="{x:.2}" y="{y:.2}" font-size="14" font-weight="bold" fill="#b00020">{}</text>"##,
        esc(text)
    )
}

/// An SVG document whose drawing area shows `area` (y up) inside a margin for axes and legend.
pub struct Canvas {
    area: Area,
    scale: f64,
    margin: f64,
    legend_w: f64,
    body: String,
    /// The drawing after the axes sits in a group clipped short of the legend column, so
    /// a threat disc or a label at the area's right edge can never run under the legend.
    clipped: bool,
}

/// Drawing width of the area, px.
const PLOT_PX: f64 = 800.0;

impl Canvas {
    /// A canvas for `area`, with `legend_w` px reserved on the right.
    pub fn new(area: Area, legend_w: f64) -> Self {
        let scale = PLOT_PX / area.width().max(area.height());
        Self {
            area,
            scale,
            margin: 50.0,
            legend_w,
            body: String::new(),
            clipped: false,
        }
    }

    /// Pixel coordinates of a battlefield point.
    pub fn px(&self, p: Point) -> (f64, f64) {
        let x = self.margin + (p.x - self.area.min_m.x) * self.scale;
        let y = self.margin + (self.area.max_m.y - p.y) * self.scale;
        (x, y)
    }

    /// Pixels per metre.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Opens a group with an id (for tools and tests) and a hover title.
    pub fn open_group(&mut self, id: &str, class: &str, title: &str) {
        let _ = write!(
            self.body,
            r#"<g id="{}" class="{class}"><title>{}</title>"#,
            esc(id),
            esc(title)
        );
    }

    /// Closes the last group.
    pub fn close_group(&mut self) {
        self.body.push_str("</g>\n");
    }

    /// A circle of radius `r_m` metres.
    pub fn circle(&mut self, c: Point, r_m: f64, style: Style) {
        let (x, y) = self.px(c);
        let _ = write!(
            self.body,
            r#"<circle cx="{x:.2}" cy="{y:.2}" r="{:.2}" {}/>"#,
            r_m * self.scale,
            style.attrs()
        );
    }

    /// A circle of radius `r_px` pixels (a marker).
    pub fn dot(&mut self, c: Point, r_px: f64, style: Style) {
        let (x, y) = self.px(c);
        let _ = write!(
            self.body,
            r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r_px:.2}" {}/>"#,
            style.attrs()
        );
    }

    /// A raster image (PNG bytes) stretched over the whole area.
    pub fn image_over_area(&mut self, png: &[u8]) {
        let (x0, y0) = self.px(Point::new(self.area.min_m.x, self.area.max_m.y));
        let (w, h) = (
            self.area.width() * self.scale,
            self.area.height() * self.scale,
        );
        self.image_px(x0, y0, w, h, png);
    }

    /// A raster image (PNG bytes) stretched over the pixel box at (`x0`, `y0`), `w` × `h`.
    pub fn image_px(&mut self, x0: f64, y0: f64, w: f64, h: f64, png: &[u8]) {
        use base64::Engine;
        let data = base64::engine::general_purpose::STANDARD.encode(png);
        let _ = write!(
            self.body,
            r#"<image x="{x0:.2}" y="{y0:.2}" width="{w:.2}" height="{h:.2}" preserveAspectRatio="none" style="image-rendering:pixelated" href="data:image/png;base64,{data}"/>"#
        );
    }

    /// An open polyline through battlefield points.
    pub fn polyline(&mut self, pts: &[Point], style: Style) {
        let _ = write!(
            self.body,
            r#"<polyline points="{}" {}/>"#,
            self.points(pts),
            style.attrs()
        );
    }

    /// A closed polygon through battlefield points.
    pub fn polygon(&mut self, pts: &[Point], style: Style) {
        let _ = write!(
            self.body,
            r#"<polygon points="{}" {}/>"#,
            self.points(pts),
            style.attrs()
        );
    }

    /// A triangle marker at `p` pointing along `heading_rad` (counter-clockwise from east).
    pub fn arrow(&mut self, p: Point, heading_rad: f64, size_px: f64, style: Style) {
        let s = size_px / self.scale;
        let tip = p + Point::from_angle(heading_rad) * s;
        let left = p + Point::from_angle(heading_rad + 2.5) * (0.6 * s);
        let right = p + Point::from_angle(heading_rad - 2.5) * (0.6 * s);
        self.polygon(&[tip, left, right], style);
    }

    /// Text at a battlefield point, offset by (dx, dy) px.
    pub fn label(&mut self, p: Point, dx: f64, dy: f64, text: &str) {
        let (x, y) = self.px(p);
        self.text_px(x + dx, y + dy, text, "start");
    }

    /// Text at pixel coordinates.
    pub fn text_px(&mut self, x: f64, y: f64, text: &str, anchor: &str) {
        let _ = write!(
            self.body,
            r#"<text x="{x:.2}" y="{y:.2}" font-size="12" text-anchor="{anchor}">{}</text>"#,
            esc(text)
        );
    }

    /// A warning in words above the drawing area (a failed plan says so on its figure, not
    /// only in its title).
    pub fn notice(&mut self, text: &str) {
        self.unclip();
        let (x, y) = (self.margin, self.margin * 0.5);
        self.body.push_str(&notice_element(x, y, text));
    }

    /// The area's frame with km tick marks on both axes.
    pub fn axes(&mut self) {
        let (a, m) = (self.area, self.margin);
        let (w, h) = (a.width() * self.scale, a.height() * self.scale);
        let _ = write!(
            self.body,
            r##"<g id="axes"><rect x="{m:.2}" y="{m:.2}" width="{w:.2}" height="{h:.2}" fill="#fbfbf6" stroke="black"/>"##
        );
        let step = tick_step_m(a.width().max(a.height()));
        for x in ticks(a.min_m.x, a.max_m.x, step) {
            let (px, py) = self.px(Point::new(x, a.min_m.y));
            let _ = write!(
                self.body,
                r#"<line x1="{px:.2}" y1="{py:.2}" x2="{px:.2}" y2="{:.2}" stroke="black"/>"#,
                py + 5.0
            );
            self.text_px(px, py + 18.0, &km(x), "middle");
        }
        for y in ticks(a.min_m.y, a.max_m.y, step) {
            let (px, py) = self.px(Point::new(a.min_m.x, y));
            let _ = write!(
                self.body,
                r#"<line x1="{:.2}" y1="{py:.2}" x2="{px:.2}" y2="{py:.2}" stroke="black"/>"#,
                px - 5.0
            );
            self.text_px(px - 8.0, py + 4.0, &km(y), "end");
        }
        self.text_px(m + w / 2.0, m + h + 36.0, "x (km east)", "middle");
        self.text_px(12.0, m - 12.0, "y (km north)", "start");
        self.body.push_str("</g>\n");
        // Everything drawn from here to the legend is clipped at the legend column's edge.
        let (right, bottom) = (self.legend_x() - 6.0, 2.0 * m + h);
        let _ = write!(
            self.body,
            r#"<defs><clipPath id="plot"><rect x="0" y="0" width="{right:.2}" height="{bottom:.2}"/></clipPath></defs><g class="plot" clip-path="url(#plot)">"#
        );
        self.clipped = true;
    }

    /// A caption in bold above the legend column (what the figure shows).
    pub fn caption(&mut self, text: &str) {
        let (x, y) = (self.legend_x(), self.margin - 16.0);
        let _ = write!(
            self.body,
            r#"<text class="caption" x="{x:.2}" y="{y:.2}" font-size="13" font-weight="bold">{}</text>"#,
            esc(text)
        );
    }

    /// A vertical colour bar in the legend column from `top_px` down under a `title`, `png`
    /// one pixel wide (top row = top of the scale), with a label at each (fraction from the
    /// top, text).
    pub fn colour_bar(
        &mut self,
        top_px: f64,
        height: f64,
        png: &[u8],
        title: &str,
        labels: &[(f64, String)],
    ) {
        self.unclip();
        let x = self.legend_x();
        self.body.push_str(r#"<g id="colour-bar" class="legend">"#);
        let _ = write!(
            self.body,
            r#"<rect class="legend-box" x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="none" stroke="none"/>"#,
            x - 4.0,
            top_px - 22.0,
            self.legend_w - 20.0,
            height + 26.0
        );
        self.text_px(x, top_px - 8.0, title, "start");
        self.image_px(x, top_px, 16.0, height, png);
        let _ = write!(
            self.body,
            r#"<rect x="{x:.2}" y="{top_px:.2}" width="16" height="{height:.2}" fill="none" stroke="black"/>"#
        );
        for (f, text) in labels {
            let y = top_px + f * height;
            let _ = write!(
                self.body,
                r#"<line x1="{:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="black"/>"#,
                x + 16.0,
                x + 21.0
            );
            self.text_px(x + 24.0, y + 4.0, text, "start");
        }
        self.body.push_str("</g>\n");
    }

    /// Top of the legend column's free space below `rows` legend rows, px.
    pub fn below_legend(&self, rows: usize) -> f64 {
        self.margin + 22.0 * rows as f64 + 16.0
    }

    /// Left edge of the legend column, px.
    fn legend_x(&self) -> f64 {
        self.margin * 1.5 + self.area.width() * self.scale
    }

    /// Ends the clipped drawing group, if open.
    fn unclip(&mut self) {
        if std::mem::take(&mut self.clipped) {
            self.body.push_str("</g>\n");
        }
    }

    /// A legend box at the right: one row per (style, marker?, text).
    pub fn legend<S: AsRef<str>>(&mut self, rows: &[(Style, bool, S)]) {
        self.legend_on(rows, None);
    }

    /// [`Self::legend`] with each swatch drawn on a `backdrop`-coloured tile: the figure's own
    /// background, so that light styles drawn over a dark image stay visible in the legend.
    pub fn legend_on<S: AsRef<str>>(&mut self, rows: &[(Style, bool, S)], backdrop: Option<&str>) {
        self.unclip();
        let x0 = self.legend_x();
        let height = 22.0 * rows.len() as f64;
        let _ = write!(
            self.body,
            r##"<g id="legend" class="legend"><rect class="legend-box" x="{:.2}" y="{:.2}" width="{:.2}" height="{height:.2}" fill="none" stroke="none"/>"##,
            x0 - 4.0,
            self.margin - 2.0,
            self.legend_w - 20.0
        );
        for (i, (style, marker, text)) in rows.iter().enumerate() {
            let y = self.margin + 10.0 + 22.0 * i as f64;
            if let Some(fill) = backdrop {
                let _ = write!(
                    self.body,
                    r#"<rect class="swatch" x="{:.2}" y="{:.2}" width="28" height="16" fill="{fill}"/>"#,
                    x0 - 2.0,
                    y - 8.0
                );
            }
            if *marker {
                let _ = write!(
                    self.body,
                    r#"<circle cx="{:.2}" cy="{y:.2}" r="6" {}/>"#,
                    x0 + 12.0,
                    style.attrs()
                );
            } else {
                let _ = write!(
                    self.body,
                    r#"<line x1="{x0:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" {}/>"#,
                    x0 + 24.0,
                    style.attrs()
                );
            }
            self.text_px(x0 + 32.0, y + 4.0, text.as_ref(), "start");
        }
        self.body.push_str("</g>\n");
    }

    /// The finished document.
    pub fn finish(mut self, title: &str) -> String {
        self.unclip();
        let w = 2.0 * self.margin + self.area.width() * self.scale + self.legend_w;
        let h = 2.0 * self.margin + self.area.height() * self.scale;
        format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\" font-family=\"sans-serif\">\n<title>{}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{}</svg>\n",
            esc(title),
            self.body
        )
    }

    fn points(&self, pts: &[Point]) -> String {
        pts.iter()
            .map(|&p| {
                let (x, y) = self.px(p);
                format!("{x:.2},{y:.2}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// A round tick spacing giving 4–10 ticks over `extent_m`.
pub(super) fn tick_step_m(extent_m: f64) -> f64 {
    let raw = extent_m / 6.0;
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|f| f * mag)
        .find(|s| extent_m / s <= 10.0)
        .unwrap_or(10.0 * mag)
}

pub(super) fn ticks(lo: f64, hi: f64, step: f64) -> impl Iterator<Item = f64> {
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(move |k| k as f64 * step)
}

fn km(m: f64) -> String {
    let k = m / 1000.0;
    if (k - k.round()).abs() < 1e-9 {
        format!("{}", k.round())
    } else {
        format!("{k:.1}")
    }
}

/// Escapes XML special characters in text and attribute values.
pub(super) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
