//! SVG figures of the report (plotters): best fitness per generation (Figs. 5a/5b) and
//! curves against demo length (Figs. 6/7).

use crate::error::{Error, Result};
use plotters::prelude::*;
use std::path::Path;

/// One named curve.
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
}

/// Twelve distinct colours (a replication has 12 runs per phase; none repeats).
const COLOURS: [RGBColor; 12] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
    RGBColor(152, 223, 138),
];

/// A line chart with an optional dashed reference line at `reference` (e.g. 0.9).
pub fn lines(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    y_range: (f64, f64),
    reference: Option<(f64, &str)>,
) -> Result<()> {
    let err = |e: String| Error::input(format!("{}: cannot draw: {e}", path.display()));
    let x_max = series.iter().flat_map(|s| s.points.iter().map(|p| p.0)).fold(1.0, f64::max);
    let x_min = series.iter().flat_map(|s| s.points.iter().map(|p| p.0)).fold(x_max, f64::min).min(0.0);
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
    }
    let tmp = path.with_extension("svg.tmp");
    {
        let root = SVGBackend::new(&tmp, (800, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(x_min..x_max, y_range.0..y_range.1)
            .map_err(|e| err(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            // Generations and demo lengths are whole numbers (no label between them).
            .x_label_formatter(&|x| if x.fract() == 0.0 { format!("{x:.0}") } else { String::new() })
            .draw()
            .map_err(|e| err(e.to_string()))?;
        if let Some((y, name)) = reference {
            chart
                .draw_series(DashedLineSeries::new(vec![(x_min, y), (x_max, y)], 6, 4, BLACK.stroke_width(1)))
                .map_err(|e| err(e.to_string()))?
                .label(name)
                // Dashed in the legend too: two short strokes.
                .legend(|(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (7, 0)], BLACK)
                        + PathElement::new(vec![(11, 0), (18, 0)], BLACK)
                });
        }
        for (i, s) in series.iter().enumerate() {
            let c = COLOURS[i % COLOURS.len()];
            chart
                .draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(2)))
                .map_err(|e| err(e.to_string()))?
                .label(s.name.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(e.to_string()))?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn writes_an_svg_with_labels() {
        let dir = std::env::temp_dir().join(format!("mimic-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("f.svg");
        let s = vec![Series { name: "run 0".into(), points: (0..50).map(|g| (g as f64, g as f64 / 60.0)).collect() }];
        lines(&p, "best fitness", "generation", "fitness", &s, (0.0, 1.0), Some((0.9, "max 0.9"))).unwrap();
        let svg = std::fs::read_to_string(&p).unwrap();
        assert!(svg.contains("<svg") && svg.contains("run 0") && svg.contains("generation"));
        std::fs::remove_file(&p).unwrap();
        // Twelve runs, twelve colours.
        let s: Vec<Series> =
            (0..12).map(|k| Series { name: format!("run {k}"), points: vec![(0.0, 0.1), (1.0, 0.2)] }).collect();
        lines(&p, "t", "x", "y", &s, (0.0, 1.0), None).unwrap();
        let svg = std::fs::read_to_string(&p).unwrap();
        for c in COLOURS {
            let hex = format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
            assert!(svg.to_uppercase().contains(&hex), "{hex} not drawn");
        }
        let distinct: std::collections::HashSet<_> = COLOURS.iter().map(|c| (c.0, c.1, c.2)).collect();
        assert_eq!(distinct.len(), 12);
        std::fs::remove_dir_all(&dir).ok();
    }
}
