//! Plots as PNG and SVG (plotters). PNG text uses the embedded DejaVu Sans font (registered once
//! with plotters' ab_glyph backend), so no system font is needed; SVG text needs none.
use std::path::Path;
use std::sync::Once;

use anyhow::{anyhow, Result};
use plotters::coord::Shift;
use plotters::prelude::*;

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    });
}

/// A named polyline.
#[derive(Debug, Clone)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// Draw point markers too.
    pub markers: bool,
    /// Dashed look (drawn with markers only and a thinner line).
    pub thin: bool,
    /// Drawn as a dashed line.
    pub dashed: bool,
    /// The palette's colour of this index (default: the series' own index).
    pub color: Option<usize>,
}

impl Series {
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { name: name.into(), points, markers: false, thin: false, dashed: false, color: None }
    }
    pub fn marked(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { name: name.into(), points, markers: true, thin: false, dashed: false, color: None }
    }
}

/// A line chart: title, axis labels, series; `invert_y` puts the y minimum at the top (depth).
pub struct LineChart<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub series: Vec<Series>,
    pub invert_y: bool,
    /// Force these limits (else from the data with a margin).
    pub y_range: Option<(f64, f64)>,
}

fn bounds(series: &[Series]) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &(a, b) in &s.points {
            if a.is_finite() && b.is_finite() {
                x = (x.0.min(a), x.1.max(a));
                y = (y.0.min(b), y.1.max(b));
            }
        }
    }
    let pad = |(lo, hi): (f64, f64)| {
        if !lo.is_finite() {
            return (0.0, 1.0);
        }
        let d = if hi > lo { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1.0) };
        (lo - d, hi + d)
    };
    (pad(x), pad(y))
}

fn draw_lines<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &LineChart) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("{e:?}"))?;
    let ((x0, x1), (mut y0, mut y1)) = bounds(&c.series);
    if let Some((a, b)) = c.y_range {
        y0 = a;
        y1 = b;
    }
    let (ya, yb) = if c.invert_y { (y1, y0) } else { (y0, y1) };
    let mut chart = ChartBuilder::on(root)
        .caption(c.title, ("sans-serif", 22))
        .margin(18)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, ya..yb)
        .map_err(|e| anyhow!("{e:?}"))?;
    chart
        .configure_mesh()
        .x_desc(c.x_label)
        .y_desc(c.y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow!("{e:?}"))?;
    for (i, s) in c.series.iter().enumerate() {
        let color = Palette99::pick(s.color.unwrap_or(i)).to_rgba();
        let width = if s.thin { 1 } else { 2 };
        let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
        draw_polyline(&mut chart, s, pts.clone(), color.stroke_width(width), color.stroke_width(2))?;
        if s.markers {
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled()))).map_err(|e| anyhow!("{e:?}"))?;
        }
    }
    if c.series.len() > 1 {
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 14))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| anyhow!("{e:?}"))?;
    }
    root.present().map_err(|e| anyhow!("{e:?}"))?;
    Ok(())
}

type Chart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// Draws one series' line, solid or dashed, with its legend entry.
fn draw_polyline<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    s: &Series,
    pts: Vec<(f64, f64)>,
    style: ShapeStyle,
    legend_style: ShapeStyle,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let entry = if s.dashed {
        chart.draw_series(DashedLineSeries::new(pts, 8, 5, style)).map_err(|e| anyhow!("{e:?}"))?
    } else {
        chart.draw_series(LineSeries::new(pts, style)).map_err(|e| anyhow!("{e:?}"))?
    };
    let entry = entry.label(s.name.clone());
    if s.dashed {
        // two short strokes, placed relative to the entry's anchor
        entry.legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (7, 0)], legend_style)
                + PathElement::new(vec![(12, 0), (20, 0)], legend_style)
        });
    } else {
        entry.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], legend_style));
    }
    Ok(())
}

/// A plan view: tracks over ground (x east, y north, metres, equal scales) and the waypoints
/// with their acceptance circles.
pub struct PlanView<'a> {
    pub title: &'a str,
    /// (east, north) points per track.
    pub tracks: Vec<Series>,
    /// (east, north) of each waypoint, in route order.
    pub waypoints: Vec<(f64, f64)>,
    pub radius_m: f64,
}

/// The square (east, north) ranges, km, that hold every point and circle with a margin.
fn plan_bounds(v: &PlanView) -> ((f64, f64), (f64, f64)) {
    let mut e = (f64::INFINITY, f64::NEG_INFINITY);
    let mut n = (f64::INFINITY, f64::NEG_INFINITY);
    let pts = v.tracks.iter().flat_map(|t| t.points.iter().copied());
    let circles =
        v.waypoints.iter().flat_map(|&(x, y)| [(x - v.radius_m, y - v.radius_m), (x + v.radius_m, y + v.radius_m)]);
    for (x, y) in pts.chain(circles).filter(|p| p.0.is_finite() && p.1.is_finite()) {
        e = (e.0.min(x), e.1.max(x));
        n = (n.0.min(y), n.1.max(y));
    }
    if !e.0.is_finite() {
        return ((-1.0, 1.0), (-1.0, 1.0));
    }
    let half = 0.55 * (e.1 - e.0).max(n.1 - n.0).max(1.0) / 1000.0;
    let (ce, cn) = ((e.0 + e.1) / 2000.0, (n.0 + n.1) / 2000.0);
    ((ce - half, ce + half), (cn - half, cn + half))
}

fn draw_plan<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, v: &PlanView) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("{e:?}"))?;
    let ((e0, e1), (n0, n1)) = plan_bounds(v);
    let (plot, legend_area) = root.split_horizontally(root.dim_in_pixel().1);
    let mut chart = ChartBuilder::on(&plot)
        .caption(v.title, ("sans-serif", 15))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(e0..e1, n0..n1)
        .map_err(|e| anyhow!("{e:?}"))?;
    chart
        .configure_mesh()
        .x_desc("east (km)")
        .y_desc("north (km)")
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow!("{e:?}"))?;
    let km = |p: &(f64, f64)| (p.0 / 1000.0, p.1 / 1000.0);
    for (k, w) in v.waypoints.iter().enumerate() {
        let circle: Vec<(f64, f64)> = (0..=72)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 72.0;
                km(&(w.0 + v.radius_m * a.cos(), w.1 + v.radius_m * a.sin()))
            })
            .collect();
        chart.draw_series(LineSeries::new(circle, BLACK.stroke_width(1))).map_err(|e| anyhow!("{e:?}"))?;
        let c = km(w);
        chart.draw_series([Cross::new(c, 5, BLACK.stroke_width(2))]).map_err(|e| anyhow!("{e:?}"))?;
        chart
            .draw_series([Text::new(format!("{}", k + 1), (c.0 + 0.04 * (e1 - e0), c.1), ("sans-serif", 15))])
            .map_err(|e| anyhow!("{e:?}"))?;
    }
    for (i, s) in v.tracks.iter().enumerate() {
        let color = Palette99::pick(s.color.unwrap_or(i)).to_rgba();
        let pts: Vec<(f64, f64)> = s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).map(km).collect();
        draw_polyline(&mut chart, s, pts, color.stroke_width(if s.dashed { 1 } else { 2 }), color.stroke_width(2))?;
    }
    // the legend beside the square plot
    for (i, s) in v.tracks.iter().enumerate() {
        let color = Palette99::pick(s.color.unwrap_or(i)).to_rgba();
        let y = 40 + 22 * i as i32;
        let style = color.stroke_width(2);
        if s.dashed {
            legend_area.draw(&PathElement::new(vec![(10, y), (17, y)], style)).map_err(|e| anyhow!("{e:?}"))?;
            legend_area.draw(&PathElement::new(vec![(23, y), (30, y)], style)).map_err(|e| anyhow!("{e:?}"))?;
        } else {
            legend_area.draw(&PathElement::new(vec![(10, y), (30, y)], style)).map_err(|e| anyhow!("{e:?}"))?;
        }
        legend_area.draw(&Text::new(s.name.clone(), (38, y - 7), ("sans-serif", 14))).map_err(|e| anyhow!("{e:?}"))?;
    }
    root.present().map_err(|e| anyhow!("{e:?}"))?;
    Ok(())
}

/// Writes `<stem>.png` and `<stem>.svg` of a plan view.
pub fn plan_view(stem: &Path, v: &PlanView) -> Result<()> {
    register_font();
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    {
        let root = BitMapBackend::new(&png, (1240, 860)).into_drawing_area();
        draw_plan(&root, v).map_err(|e| anyhow!("{}: {e}", png.display()))?;
    }
    {
        let root = SVGBackend::new(&svg, (1240, 860)).into_drawing_area();
        draw_plan(&root, v).map_err(|e| anyhow!("{}: {e}", svg.display()))?;
    }
    Ok(())
}

/// Writes `<stem>.png` and `<stem>.svg`.
pub fn line_chart(stem: &Path, c: &LineChart) -> Result<()> {
    register_font();
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    {
        let root = BitMapBackend::new(&png, (1000, 640)).into_drawing_area();
        draw_lines(&root, c).map_err(|e| anyhow!("{}: {e}", png.display()))?;
    }
    {
        let root = SVGBackend::new(&svg, (1000, 640)).into_drawing_area();
        draw_lines(&root, c).map_err(|e| anyhow!("{}: {e}", svg.display()))?;
    }
    Ok(())
}

/// Grouped bars: one group per category, one bar per group member.
pub struct BarChart<'a> {
    pub title: &'a str,
    pub y_label: &'a str,
    pub categories: Vec<String>,
    /// (member name, one value per category; NaN = no bar).
    pub members: Vec<(String, Vec<f64>)>,
}

fn draw_bars<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &BarChart) -> Result<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| anyhow!("{e:?}"))?;
    let ymax = c.members.iter().flat_map(|m| m.1.iter().copied()).filter(|v| v.is_finite()).fold(0.0, f64::max) * 1.15;
    let n = c.categories.len();
    let mut chart = ChartBuilder::on(root)
        .caption(c.title, ("sans-serif", 22))
        .margin(18)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), 0.0..ymax.max(1e-9))
        .map_err(|e| anyhow!("{e:?}"))?;
    let cats = c.categories.clone();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(n)
        .x_label_formatter(&move |x: &f64| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < cats.len() {
                cats[i as usize].clone()
            } else {
                String::new()
            }
        })
        .y_desc(c.y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow!("{e:?}"))?;
    let k = c.members.len().max(1) as f64;
    let w = 0.8 / k;
    for (j, (name, values)) in c.members.iter().enumerate() {
        let color = Palette99::pick(j).to_rgba();
        let bars: Vec<Rectangle<(f64, f64)>> = values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, v)| {
                let x = i as f64 - 0.4 + j as f64 * w;
                Rectangle::new([(x + 0.02, 0.0), (x + w - 0.02, *v)], color.filled())
            })
            .collect();
        chart
            .draw_series(bars)
            .map_err(|e| anyhow!("{e:?}"))?
            .label(name.clone())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], color.filled()));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| anyhow!("{e:?}"))?;
    root.present().map_err(|e| anyhow!("{e:?}"))?;
    Ok(())
}

pub fn bar_chart(stem: &Path, c: &BarChart) -> Result<()> {
    register_font();
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    {
        let root = BitMapBackend::new(&png, (1000, 640)).into_drawing_area();
        draw_bars(&root, c).map_err(|e| anyhow!("{}: {e}", png.display()))?;
    }
    {
        let root = SVGBackend::new(&svg, (1000, 640)).into_drawing_area();
        draw_bars(&root, c).map_err(|e| anyhow!("{}: {e}", svg.display()))?;
    }
    Ok(())
}
