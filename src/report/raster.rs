//! Grid values to a PNG on a logarithmic colour scale (for the field figure).

use crate::field::Field;

/// Decades of the colour scale below the largest value.
pub const LOG_DECADES: f64 = 12.0;

/// Encodes `field` as an RGB PNG, one pixel per cell, north up: log₁₀ of the value over
/// [max − 12 decades, max] on a viridis-like ramp, held zero cells dark grey, negative values
/// (sink fields) magenta.
pub fn field_png(field: &Field) -> Vec<u8> {
    let (nx, ny) = (field.grid.nx, field.grid.ny);
    let top = top_decade(field);
    let mut rgb = Vec::with_capacity(nx * ny * 3);
    for j in (0..ny).rev() {
        for i in 0..nx {
            let k = j * nx + i;
            let v = field.u[k];
            let c = if field.grid.fixed[k] && v == 0.0 {
                [70, 70, 70]
            } else if v < 0.0 {
                [200, 40, 160]
            } else if v == 0.0 {
                [20, 10, 40]
            } else {
                ramp(((v.log10() - top) / LOG_DECADES + 1.0).clamp(0.0, 1.0))
            };
            rgb.extend_from_slice(&c);
        }
    }
    rgb_png(&rgb, nx, ny)
}

/// log₁₀ of the field's largest value: the top of its colour scale.
pub fn top_decade(field: &Field) -> f64 {
    field
        .u
        .iter()
        .copied()
        .fold(f64::MIN_POSITIVE, f64::max)
        .log10()
}

/// The colour scale itself as a PNG one pixel wide and `rows` tall, the top row the top of
/// the scale (for the figure's colour bar).
pub fn colour_bar_png(rows: usize) -> Vec<u8> {
    let rgb: Vec<u8> = (0..rows)
        .flat_map(|r| ramp(1.0 - r as f64 / (rows.max(2) - 1) as f64))
        .collect();
    rgb_png(&rgb, 1, rows)
}

fn rgb_png(rgb: &[u8], nx: usize, ny: usize) -> Vec<u8> {
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, nx as u32, ny as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    // Writing to a Vec cannot fail for a well-sized buffer; an empty image is still a figure.
    if let Ok(mut w) = enc.write_header() {
        let _ = w.write_image_data(rgb);
    }
    out
}

/// Viridis-like ramp from t = 0 (dark purple) to t = 1 (yellow).
fn ramp(t: f64) -> [u8; 3] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let mix = |c: usize| (STOPS[i][c] * (1.0 - f) + STOPS[i + 1][c] * f).round() as u8;
    [mix(0), mix(1), mix(2)]
}

/// The field export of the file contract: `{ nx, ny, cell_m, origin_m, kind, u, fixed }`, row
/// major (index j·nx + i), with `gamma` and the scenario's provenance (`coplan_version`,
/// `scenario_sha256`, `options`).
pub fn field_json(scenario: &crate::scenario::Scenario, field: &Field, gamma: f64) -> String {
    #[derive(serde::Serialize)]
    struct Export<'a> {
        #[serde(flatten)]
        provenance: super::plan_json::Provenance<'a>,
        nx: usize,
        ny: usize,
        cell_m: f64,
        origin_m: [f64; 2],
        kind: String,
        #[serde(skip_serializing_if = "Option::is_none")]
        time_s: Option<f64>,
        u: &'a [f64],
        fixed: Vec<u8>,
        gamma: f64,
    }
    let time_s = match field.kind {
        crate::field::FieldKind::Snapshot { time_s, .. } => Some(time_s),
        _ => None,
    };
    let g = &field.grid;
    let export = Export {
        provenance: super::plan_json::provenance(scenario),
        nx: g.nx,
        ny: g.ny,
        cell_m: g.cell_m,
        origin_m: g.origin.into(),
        kind: field.kind.label(),
        time_s,
        u: &field.u,
        fixed: g.fixed.iter().map(|&f| u8::from(f)).collect(),
        gamma,
    };
    serde_json::to_string(&export).unwrap_or_default()
}
