//! The report's figures (plotters): best fitness per generation (Figs. 5a/5b) and curves
//! against demo length (Figs. 6/7), each drawn twice from one drawing function: an SVG,
//! and a PNG beside it (same name, same size) for slides and issue threads. The PNG's
//! text is drawn with DejaVu Sans embedded in the binary (`assets/fonts/`), so no system
//! font or fontconfig is needed; the SVG's layout uses the same font's metrics.

use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::OnceLock;

/// One named curve.
pub(crate) struct Series {
    pub(crate) name: String,
    pub(crate) points: Vec<(f64, f64)>,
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

/// The figure size in pixels (SVG and PNG alike).
pub(crate) const SIZE: (u32, u32) = (800, 500);

/// DejaVu Sans (Bitstream Vera licence, `assets/fonts/LICENSE-DejaVu.txt`).
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font as "sans-serif", once per process.
fn font() -> Result<()> {
    static OK: OnceLock<bool> = OnceLock::new();
    let ok = *OK.get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err(Error::system("the embedded font assets/fonts/DejaVuSans.ttf is not a valid font (a broken build)"))
    }
}

/// What one line chart shows.
struct Chart<'a> {
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    series: &'a [Series],
    y_range: (f64, f64),
    reference: Option<(f64, &'a str)>,
}

/// A line chart with an optional dashed reference line at `reference` (e.g. 0.9), written
/// as `path` (an SVG) and as the same name with `.png` beside it.
pub(crate) fn lines(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    y_range: (f64, f64),
    reference: Option<(f64, &str)>,
) -> Result<()> {
    font()?;
    let chart = Chart { title, x_label, y_label, series, y_range, reference };
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
    }
    // Temp files are hidden (dot names), so a kill never leaves one publish would copy.
    let name = path.file_stem().unwrap_or_default().to_string_lossy().into_owned();
    let dir = path.parent().unwrap_or(Path::new(""));
    let tmp = dir.join(format!(".{name}.svg.tmp"));
    chart.draw(SVGBackend::new(&tmp, SIZE).into_drawing_area(), path)?;
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))?;
    // The bitmap backend picks its encoder by the extension: the temp file ends in .png.
    let png = path.with_extension("png");
    let tmp = dir.join(format!(".{name}.tmp.png"));
    chart.draw(BitMapBackend::new(&tmp, SIZE).into_drawing_area(), &png)?;
    std::fs::rename(&tmp, &png).map_err(|e| Error::io(&png, e))
}

impl Chart<'_> {
    /// Draws the chart on `root`; a failure of the backend (not the user's) names `path`,
    /// the figure being made.
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>, path: &Path) -> Result<()> {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| Error::system(format!("{}: cannot draw: {e}", path.display()));
        let series = self.series;
        let x_max = series.iter().flat_map(|s| s.points.iter().map(|p| p.0)).fold(1.0, f64::max);
        let x_min = series.iter().flat_map(|s| s.points.iter().map(|p| p.0)).fold(x_max, f64::min).min(0.0);
        root.fill(&WHITE).map_err(e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(self.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(x_min..x_max, self.y_range.0..self.y_range.1)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            // Generations and demo lengths are whole numbers (no label between them).
            .x_label_formatter(&|x| if x.fract() == 0.0 { format!("{x:.0}") } else { String::new() })
            .draw()
            .map_err(e)?;
        if let Some((y, name)) = self.reference {
            chart
                .draw_series(DashedLineSeries::new(vec![(x_min, y), (x_max, y)], 6, 4, BLACK.stroke_width(1)))
                .map_err(e)?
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
                .map_err(e)?
                .label(s.name.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(e)?;
        root.present().map_err(e)
    }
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
        std::fs::remove_file(p.with_extension("png")).unwrap();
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

    /// The PNG of a figure, decoded: (width, height, RGB bytes).
    fn decode(p: &Path) -> (u32, u32, Vec<u8>) {
        let mut r = png::Decoder::new(std::fs::File::open(p).unwrap()).read_info().unwrap();
        let mut buf = vec![0; r.output_buffer_size()];
        let info = r.next_frame(&mut buf).unwrap();
        assert_eq!(info.color_type, png::ColorType::Rgb, "{}", p.display());
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    /// Beside every SVG a PNG of the same name and size, drawn: the curve's colour, the
    /// title's text (the embedded font at work: no system font is asked for), and no temp
    /// file left.
    #[test]
    fn writes_a_png_beside_the_svg() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("fig5a.svg");
        let s = vec![Series { name: "run 0".into(), points: (0..50).map(|g| (g as f64, g as f64 / 60.0)).collect() }];
        lines(&p, "Fig. 5a: best fitness", "generation", "fitness", &s, (0.0, 1.0), Some((0.9, "max 0.9"))).unwrap();
        let png = dir.path().join("fig5a.png");
        assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG\r\n\x1a\n"));
        let (w, h, px) = decode(&png);
        assert_eq!((w, h), SIZE);
        let at = |x: u32, y: u32| &px[3 * (y * w + x) as usize..][..3];
        assert!(at(0, 0) == [255, 255, 255], "white background");
        let c = COLOURS[0];
        let drawn = px.chunks(3).filter(|p| p == &[c.0, c.1, c.2]).count();
        assert!(drawn > 100, "the curve is drawn: {drawn} pixels of its colour");
        // The caption sits in the top 40 rows, centred: some of its pixels are dark.
        let title = (0..40).flat_map(|y| (200..600).map(move |x| (x, y))).filter(|&(x, y)| at(x, y)[0] < 128).count();
        assert!(title > 50, "the title's text is drawn: {title} dark pixels");
        let names: Vec<String> =
            std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into()).collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(sorted, ["fig5a.png", "fig5a.svg"], "{names:?}");
    }
}
