//! SVG figures (plotters, SVG backend: no system fonts needed).

use anyhow::{anyhow, Result};
use plotters::prelude::*;

/// A named curve.
pub struct Curve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub dashed: bool,
    /// Draw a marker at each point (data points rather than a resolved curve).
    pub markers: bool,
    /// Join the points by a line (false for measured points: markers only).
    pub line: bool,
}

impl Curve {
    /// A solid curve in the palette colour of index `i`.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, i: usize) -> Self {
        Curve {
            label: label.into(),
            points,
            color: PALETTE[i % PALETTE.len()],
            dashed: false,
            markers: false,
            line: true,
        }
    }

    /// The same curve dashed.
    pub fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }

    /// The same curve with markers at the points.
    pub fn with_markers(mut self) -> Self {
        self.markers = true;
        self
    }
}

/// The grey of reference lines (the rest shape, a zero line).
pub const GREY: RGBColor = RGBColor(120, 120, 120);

/// Palette for successive curves.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// Axis ranges.
pub struct Frame {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x: (f64, f64),
    pub y: (f64, f64),
    pub size: (u32, u32),
}

fn bounds(curves: &[Curve], pick: fn(&(f64, f64)) -> f64) -> (f64, f64) {
    let vals = curves
        .iter()
        .flat_map(|c| c.points.iter().map(pick))
        .filter(|v| v.is_finite());
    let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-3)
    };
    (lo - pad, hi + pad)
}

impl Frame {
    /// A frame fitted to the curves.
    pub fn fitted(title: &str, x_label: &str, y_label: &str, curves: &[Curve]) -> Self {
        Frame {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x: bounds(curves, |p| p.0),
            y: bounds(curves, |p| p.1),
            size: (720, 480),
        }
    }
}

/// The corner of the frame where the curves pass least (for the legend): counts the points
/// falling in a box of 40 % × 35 % of the frame at each corner.
fn emptiest_corner(frame: &Frame, curves: &[Curve]) -> SeriesLabelPosition {
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let count = |right: bool, upper: bool| {
        curves
            .iter()
            .flat_map(|c| c.points.iter())
            .filter(|&&(x, y)| {
                let u = (x - frame.x.0) / (frame.x.1 - frame.x.0);
                let v = (y - frame.y.0) / (frame.y.1 - frame.y.0);
                (if right { u > 0.6 } else { u < 0.4 }) && (if upper { v > 0.65 } else { v < 0.35 })
            })
            .count()
    };
    corners
        .into_iter()
        .min_by_key(|&(_, right, upper)| count(right, upper))
        .map(|c| c.0)
        .unwrap_or(SeriesLabelPosition::UpperRight)
}

/// The factor by which a figure is drawn on a finer canvas than its displayed size: plotters'
/// SVG backend rounds every coordinate to an integer pixel (its issue #128), so the figure is
/// drawn at `FINE`× the size and shown at its size through the SVG's `viewBox`, which leaves
/// the curves' coordinates on a grid `FINE` times finer than the display's pixels.
pub const FINE: u32 = 10;

/// A length of the displayed figure (pixels) on the fine canvas.
fn px(v: u32) -> u32 {
    v * FINE
}

/// Line chart as SVG text.
pub fn line_chart(frame: &Frame, curves: &[Curve]) -> Result<String> {
    let mut buf = String::new();
    {
        let size = (px(frame.size.0), px(frame.size.1));
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e:?}"))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&frame.title, ("sans-serif", px(18)))
            .margin(px(12))
            .x_label_area_size(px(42))
            .y_label_area_size(px(60))
            .build_cartesian_2d(frame.x.0..frame.x.1, frame.y.0..frame.y.1)
            .map_err(|e| anyhow!("{e:?}"))?;
        chart
            .configure_mesh()
            .x_desc(&frame.x_label)
            .y_desc(&frame.y_label)
            .label_style(("sans-serif", px(12)))
            .axis_desc_style(("sans-serif", px(14)))
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .set_all_tick_mark_size(px(5))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(200, 200, 200).stroke_width(FINE))
            .axis_style(BLACK.stroke_width(FINE))
            .draw()
            .map_err(|e| anyhow!("{e:?}"))?;
        for c in curves {
            draw_curve(&mut chart, c)?;
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", px(12)))
            .legend_area_size(px(24))
            .margin(px(8))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.stroke_width(FINE))
            .position(emptiest_corner(frame, curves))
            .draw()
            .map_err(|e| anyhow!("{e:?}"))?;
        root.present().map_err(|e| anyhow!("{e:?}"))?;
    }
    Ok(displayed(&buf, frame.size))
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// One curve of a chart (line, dashed line, markers) with its legend entry.
fn draw_curve<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, c: &Curve) -> Result<()> {
    let color = c.color;
    let style = ShapeStyle::from(&color).stroke_width(px(2));
    let series = if c.line { c.points.clone() } else { vec![] };
    let anno = if c.dashed {
        chart
            .draw_series(DashedLineSeries::new(series, px(6), px(4), style))
            .map_err(|e| anyhow!("{e:?}"))?
    } else {
        chart
            .draw_series(LineSeries::new(series, style))
            .map_err(|e| anyhow!("{e:?}"))?
    };
    if !c.label.is_empty() {
        // Two segments: joined for a solid curve, with a gap for a dashed one (no label:
        // the continuation of the previous curve, no legend entry).
        let gap = if c.dashed { px(6) as i32 } else { 0 };
        let (half, whole) = (px(10) as i32, px(20) as i32);
        anno.label(c.label.clone()).legend(move |(x, y)| {
            let style = ShapeStyle::from(&color).stroke_width(px(2));
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (half - gap / 2, 0)], style)
                + PathElement::new(vec![(half + gap / 2, 0), (whole, 0)], style)
        });
    }
    if c.markers {
        chart
            .draw_series(
                c.points
                    .iter()
                    .map(|&p| Circle::new(p, px(4), ShapeStyle::from(&color).filled())),
            )
            .map_err(|e| anyhow!("{e:?}"))?;
    }
    Ok(())
}

/// The SVG drawn on the fine canvas, displayed at `size`: its `width` and `height` set to
/// the displayed size, the `viewBox` kept at the fine canvas.
fn displayed(svg: &str, size: (u32, u32)) -> String {
    let fine = format!("width=\"{}\" height=\"{}\"", px(size.0), px(size.1));
    let shown = format!("width=\"{}\" height=\"{}\"", size.0, size.1);
    svg.replacen(&fine, &shown, 1)
}

/// A tick label: at most four significant digits without trailing zeros, no "-0".
fn tick(v: f64) -> String {
    if v == 0.0 || v.abs() < 1e-12 {
        return "0".into();
    }
    let text = if (1e-3..1e5).contains(&v.abs()) {
        let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 8) as usize;
        format!("{v:.digits$}")
    } else {
        format!("{v:.2e}")
    };
    if text.contains('.') && !text.contains('e') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// Frame with equal scales on both axes (for meridian profiles drawn to scale).
pub fn to_scale(title: &str, curves: &[Curve]) -> Frame {
    let mut f = Frame::fitted(title, "x / d", "r / d", curves);
    let (w, h) = (f.x.1 - f.x.0, f.y.1 - f.y.0);
    let (pw, ph) = (f.size.0 as f64 - 90.0, f.size.1 as f64 - 80.0);
    // Units per pixel equal on both axes.
    let scale = (w / pw).max(h / ph);
    let (cx, cy) = (0.5 * (f.x.0 + f.x.1), 0.5 * (f.y.0 + f.y.1));
    f.x = (cx - 0.5 * scale * pw, cx + 0.5 * scale * pw);
    f.y = (cy - 0.5 * scale * ph, cy + 0.5 * scale * ph);
    f
}

/// A closed meridian from its upper half (pole to pole, r ≥ 0), mirrored below the axis.
pub fn closed_profile(upper: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut pts = upper.to_vec();
    pts.extend(upper.iter().rev().map(|&(x, r)| (x, -r)));
    pts
}
