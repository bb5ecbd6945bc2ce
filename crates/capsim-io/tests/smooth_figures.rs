//! The figures are smooth at any zoom: plotters' SVG backend rounds coordinates to integer
//! pixels, so the charts are drawn on a canvas `FINE` times larger and displayed at their size
//! by the viewBox. Truth: a smooth curve's points, mapped to the displayed pixels, fall mostly
//! between pixels (a stair-stepped curve would land every one of them on the grid); the
//! displayed size is the frame's; tick labels carry no "-0" and no float noise.

use capsim_io::plot::{line_chart, Curve, Frame, FINE};

/// The coordinates of every polyline of `svg`, on the fine canvas.
fn polyline_coordinates(svg: &str) -> Vec<f64> {
    svg.split("points=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .flat_map(|points| points.split([' ', ',']))
        .filter_map(|v| v.parse::<f64>().ok())
        .collect()
}

#[test]
fn a_curve_is_not_quantised_to_the_displayed_pixels() {
    let points: Vec<(f64, f64)> = (0..=400)
        .map(|k| {
            let x = k as f64 / 400.0 * 6.0;
            (x, x.sin())
        })
        .collect();
    let curves = vec![Curve::new("sin", points, 0)];
    let frame = Frame::fitted("a smooth curve", "x", "y", &curves);
    let svg = line_chart(&frame, &curves).unwrap();
    assert!(svg.starts_with("<svg width=\"720\" height=\"480\" viewBox=\"0 0 7200 4800\""));
    let coordinates = polyline_coordinates(&svg);
    assert!(coordinates.len() > 800, "{}", coordinates.len());
    let on_grid = coordinates
        .iter()
        .filter(|&&c| (c / FINE as f64).fract() == 0.0)
        .count();
    // On a uniform sub-pixel grid about one in FINE lands on a pixel; 0.3 leaves room.
    assert!(
        (on_grid as f64) < 0.3 * coordinates.len() as f64,
        "{on_grid} of {} coordinates on the displayed pixels",
        coordinates.len()
    );
}

#[test]
fn tick_labels_have_no_negative_zero_and_no_float_noise() {
    let points = vec![(-0.3, -0.2), (0.3, 0.2)];
    let curves = vec![Curve::new("line", points, 0)];
    let frame = Frame::fitted("ticks", "x", "y", &curves);
    let svg = line_chart(&frame, &curves).unwrap();
    let labels: Vec<&str> = svg
        .split('>')
        .filter_map(|s| s.split('<').next())
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    assert!(
        !labels.contains(&"-0") && !labels.contains(&"-0.0"),
        "{labels:?}"
    );
    assert!(labels.contains(&"0"), "{labels:?}");
    assert!(labels.iter().all(|l| l.len() < 12), "{labels:?}");
}
