//! Line charts with independent x and y scales (coordination functions, time against
//! distance, TOT distributions), as SVG fragments placed side by side in one document.

use super::svg::{Style, esc, tick_step_m, ticks};
use crate::scenario::VehicleIx;
use std::fmt::Write;

/// One panel: data ranges, pixel frame, and the SVG drawn so far.
pub struct Chart {
    x: (f64, f64),
    y: (f64, f64),
    origin: (f64, f64),
    size: (f64, f64),
    body: String,
}

/// Width of the legend column right of every panel, px (the legend never covers data), and
/// the height of one legend row.
const LEGEND_STRIP: f64 = 150.0;
const LEGEND_ROW: f64 = 16.0;
/// Most legend rows: a longer legend ends with "… and N more".
const LEGEND_ROWS: usize = 20;

/// Width and height of one panel's plotting area, px.
pub const PANEL: (f64, f64) = (420.0, 280.0);

impl Chart {
    /// A panel showing x ∈ `x`, y ∈ `y` with its plotting area's top-left corner at `origin`
    /// (px). Empty or inverted ranges are widened so every point maps somewhere finite.
    pub fn new(x: (f64, f64), y: (f64, f64), origin: (f64, f64)) -> Self {
        Self {
            x: widen(x),
            y: widen(y),
            origin,
            size: PANEL,
            body: String::new(),
        }
    }

    fn px(&self, x: f64, y: f64) -> (f64, f64) {
        let fx = (x - self.x.0) / (self.x.1 - self.x.0);
        let fy = (y - self.y.0) / (self.y.1 - self.y.0);
        (
            self.origin.0 + fx * self.size.0,
            self.origin.1 + (1.0 - fy) * self.size.1,
        )
    }

    /// Frame, ticks, axis labels and a title.
    pub fn axes(&mut self, title: &str, x_label: &str, y_label: &str) {
        let rows: Vec<(f64, String)> = ticks(self.y.0, self.y.1, tick_step_m(self.y.1 - self.y.0))
            .map(|ty| (ty, tick(ty)))
            .collect();
        self.axes_with_rows(title, x_label, y_label, &rows);
    }

    /// Frame, x ticks, a tick and a name at each of `rows`' y values (categories such as
    /// vehicles instead of numbers), axis labels and a title.
    pub fn axes_with_rows(
        &mut self,
        title: &str,
        x_label: &str,
        y_label: &str,
        rows: &[(f64, String)],
    ) {
        let ((x0, y0), (w, h)) = (self.origin, self.size);
        let _ = write!(
            self.body,
            r##"<rect x="{x0:.2}" y="{y0:.2}" width="{w:.2}" height="{h:.2}" fill="#fbfbf6" stroke="black"/>"##
        );
        for tx in ticks(self.x.0, self.x.1, tick_step_m(self.x.1 - self.x.0)) {
            let (px, py) = self.px(tx, self.y.0);
            let _ = write!(
                self.body,
                r#"<line x1="{px:.2}" y1="{py:.2}" x2="{px:.2}" y2="{:.2}" stroke="black"/>"#,
                py + 5.0
            );
            self.text(px, py + 18.0, &tick(tx), "middle");
        }
        for (ty, name) in rows {
            let (px, py) = self.px(self.x.0, *ty);
            let _ = write!(
                self.body,
                r#"<line x1="{:.2}" y1="{py:.2}" x2="{px:.2}" y2="{py:.2}" stroke="black"/>"#,
                px - 5.0
            );
            self.text(px - 8.0, py + 4.0, name, "end");
        }
        self.text(x0 + w / 2.0, y0 + h + 36.0, x_label, "middle");
        self.text(x0, y0 - 8.0, y_label, "start");
        self.text(x0 + w / 2.0, y0 - 24.0, title, "middle");
    }

    /// A polyline through data points; `None` breaks the line.
    pub fn line(&mut self, pts: &[Option<(f64, f64)>], style: Style, title: &str) {
        let _ = write!(self.body, "<g><title>{}</title>", esc(title));
        for run in pts.split(|p| p.is_none()).filter(|r| r.len() > 1) {
            let coords: Vec<String> = run
                .iter()
                .flatten()
                .map(|&(x, y)| {
                    let (px, py) = self.px(x, y);
                    format!("{px:.2},{py:.2}")
                })
                .collect();
            let _ = write!(
                self.body,
                r#"<polyline points="{}" {}/>"#,
                coords.join(" "),
                style.attrs()
            );
        }
        self.body.push_str("</g>");
    }

    /// A vertical marker at x with a label at the top (none when empty).
    pub fn vline(&mut self, x: f64, style: Style, label: &str) {
        self.vline_at_row(x, style, label, 0);
    }

    /// [`Self::vline`] with its label on text row `row` from the top, so that the labels of
    /// markers close together do not print over each other.
    pub fn vline_at_row(&mut self, x: f64, style: Style, label: &str, row: usize) {
        let (px, top) = self.px(x, self.y.1);
        let (_, bottom) = self.px(x, self.y.0);
        let _ = write!(
            self.body,
            r#"<line class="marker" x1="{px:.2}" y1="{top:.2}" x2="{px:.2}" y2="{bottom:.2}" {}/>"#,
            style.attrs()
        );
        if !label.is_empty() {
            self.text(px + 4.0, top + 14.0 * (row + 1) as f64, label, "start");
        }
    }

    /// A warning in words across the top of the panel (nothing to draw, and why).
    pub fn notice(&mut self, text: &str) {
        let (x, y) = (self.origin.0 + 10.0, self.origin.1 + 40.0);
        self.body.push_str(&super::svg::notice_element(x, y, text));
    }

    /// A dot at a data point.
    pub fn dot(&mut self, x: f64, y: f64, style: Style, title: &str) {
        let (px, py) = self.px(x, y);
        let _ = write!(
            self.body,
            r#"<circle cx="{px:.2}" cy="{py:.2}" r="4" {}><title>{}</title></circle>"#,
            style.attrs(),
            esc(title)
        );
    }

    /// Legend rows in the column right of the panel, outside the data (at most
    /// [`LEGEND_ROWS`]; the rest counted in a last row).
    pub fn legend(&mut self, rows: &[(Style, String)]) {
        let shown = if rows.len() > LEGEND_ROWS {
            &rows[..LEGEND_ROWS - 1]
        } else {
            rows
        };
        let more = rows.len() - shown.len();
        let lines = shown.len() + usize::from(more > 0);
        let (bx, by) = (self.origin.0 + self.size.0 + 12.0, self.origin.1);
        let (w, h) = (LEGEND_STRIP - 20.0, LEGEND_ROW * lines as f64 + 8.0);
        let _ = write!(
            self.body,
            r##"<g class="legend"><rect class="legend-box" x="{bx:.2}" y="{by:.2}" width="{w:.2}" height="{h:.2}" fill="white" stroke="#bbb"/>"##
        );
        if more > 0 {
            let y = by + 12.0 + LEGEND_ROW * shown.len() as f64;
            self.text(bx + 4.0, y + 4.0, &format!("… and {more} more"), "start");
        }
        let x0 = bx + 4.0;
        for (i, (style, text)) in shown.iter().enumerate() {
            let y = by + 12.0 + LEGEND_ROW * i as f64;
            let _ = write!(
                self.body,
                r#"<line x1="{x0:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" {}/>"#,
                x0 + 20.0,
                style.attrs()
            );
            self.text(x0 + 26.0, y + 4.0, text, "start");
        }
        self.body.push_str("</g>");
    }

    fn text(&mut self, x: f64, y: f64, text: &str, anchor: &str) {
        let _ = write!(
            self.body,
            r#"<text x="{x:.2}" y="{y:.2}" font-size="12" text-anchor="{anchor}">{}</text>"#,
            esc(text)
        );
    }

    /// The panel's SVG inside a group with this id.
    pub fn finish(self, id: &str) -> String {
        format!("<g id=\"{}\">{}</g>\n", esc(id), self.body)
    }
}

/// A whole document of `rows` × `cols` panels (each [`PANEL`] plus margins) around `body`.
pub fn document(title: &str, rows: usize, cols: usize, body: &str) -> String {
    let (w, h) = (
        cols as f64 * (PANEL.0 + 110.0 + LEGEND_STRIP) + 20.0,
        rows as f64 * (PANEL.1 + 110.0) + 20.0,
    );
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\" font-family=\"sans-serif\">\n<title>{}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{body}</svg>\n",
        esc(title)
    )
}

/// Top-left corner of the plotting area of panel (row, col), px.
pub fn panel_origin(row: usize, col: usize) -> (f64, f64) {
    (
        80.0 + col as f64 * (PANEL.0 + 110.0 + LEGEND_STRIP),
        60.0 + row as f64 * (PANEL.1 + 110.0),
    )
}

/// The vehicles' colours: Okabe and Ito's palette for colour-blind readers, less its yellow
/// (unreadable on white), plus a dark blue-grey; cycled for more vehicles.
pub const SERIES: [&str; 8] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#44546A",
];

/// The colour of vehicle `v` in every figure of every report.
pub fn vehicle_colour(v: VehicleIx) -> &'static str {
    SERIES[v.0 % SERIES.len()]
}

fn widen((lo, hi): (f64, f64)) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi - lo > 1e-9 * lo.abs().max(1.0) {
        (lo, hi)
    } else {
        (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0))
    }
}

fn tick(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    if r == r.trunc() {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}
