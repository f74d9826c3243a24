//! `afrohair bench --sweep VAR=V1,V2,...`: the benchmark repeated over one variable (strand
//! count, shell count, curl density, resolution or opacity slices), written as a CSV and a
//! PNG plot of each pass's median GPU time against the swept value.

use crate::bench::{BenchOptions, StyleReport};
use crate::error::{Error, Result};
use crate::model::curly::CurlyParams;
use crate::render::forms::straight::StraightHair;
use crate::render::scene::{Scene, ShadowMode};
use std::path::Path;

/// What can be swept.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variable {
    /// Straightened strands (`[straight] strands`).
    Strands,
    /// Curly shells (`[curly] shells`).
    Shells,
    /// Curl density, strands per cm² (`[curly] density`).
    Density,
    /// Image height in pixels, at 16:9.
    Resolution,
    /// Opacity shadow map slices K (OSM).
    Slices,
}

const VARIABLES: [(&str, Variable); 5] = [
    ("strands", Variable::Strands),
    ("shells", Variable::Shells),
    ("density", Variable::Density),
    ("resolution", Variable::Resolution),
    ("slices", Variable::Slices),
];

/// A variable and the values it takes.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The variable.
    pub variable: Variable,
    /// Its values, in the order given.
    pub values: Vec<f64>,
}

impl Sweep {
    /// Parses `VAR=V1,V2,...`, e.g. `strands=1000,4000,16000`.
    pub fn parse(spec: &str) -> Result<Sweep> {
        let names = VARIABLES.map(|(n, _)| n).join(", ");
        let (name, list) = spec.split_once('=').ok_or_else(|| {
            Error::Input(format!(
                "--sweep '{spec}': write VAR=V1,V2,... with VAR one of {names}"
            ))
        })?;
        let variable = VARIABLES
            .iter()
            .find(|(n, _)| *n == name.trim())
            .map(|(_, v)| *v)
            .ok_or_else(|| {
                Error::Input(format!(
                    "--sweep: '{name}' cannot be swept; use one of {names}"
                ))
            })?;
        let values = list
            .split(',')
            .map(|v| {
                v.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite() && *x > 0.0)
                    .ok_or_else(|| {
                        Error::Input(format!("--sweep {name}: '{v}' is not a positive number"))
                    })
            })
            .collect::<Result<Vec<f64>>>()?;
        if values.len() < 2 {
            return Err(Error::Input(format!(
                "--sweep {name}: give at least two values, got {}",
                values.len()
            )));
        }
        Ok(Sweep { variable, values })
    }

    /// The variable's name, as written in `--sweep`.
    pub fn name(&self) -> &'static str {
        VARIABLES
            .iter()
            .find(|(_, v)| *v == self.variable)
            .map_or("", |(n, _)| n)
    }

    /// `style` and `options` with the variable set to `value`, validated.
    pub fn apply(
        &self,
        style: &Scene,
        options: &BenchOptions,
        value: f64,
    ) -> Result<(Scene, BenchOptions)> {
        let (mut s, mut o) = (style.clone(), options.clone());
        let needs = |what: &str| {
            Error::Input(format!(
                "--sweep {}: style '{}' has no {what}",
                self.name(),
                style.name
            ))
        };
        let whole = |v: f64| v.round().clamp(1.0, u32::MAX as f64) as u32;
        match self.variable {
            Variable::Strands => {
                s.first_mut::<StraightHair>()
                    .ok_or_else(|| needs("straight hair"))?
                    .strands = whole(value)
            }
            Variable::Shells => {
                s.first_mut::<CurlyParams>()
                    .ok_or_else(|| needs("curly hair"))?
                    .shells = whole(value)
            }
            Variable::Density => {
                s.first_mut::<CurlyParams>()
                    .ok_or_else(|| needs("curly hair"))?
                    .density = value as f32
            }
            Variable::Slices => {
                s.shadows.mode = ShadowMode::Osm;
                s.shadows.slices = whole(value);
            }
            Variable::Resolution => {
                o.height = whole(value);
                o.width = whole(value * 16.0 / 9.0);
            }
        }
        s.name = format!("{} {}={value}", style.name, self.name());
        s.validate()?;
        Ok((s, o))
    }
}

/// A least-squares line through `points`: (slope, intercept, R²).
pub fn linear_fit(points: &[(f64, f64)]) -> (f64, f64, f64) {
    let n = points.len() as f64;
    let (mx, my) = (
        points.iter().map(|p| p.0).sum::<f64>() / n,
        points.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = points.iter().map(|p| (p.1 - my).powi(2)).sum();
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let r2 = if sxx > 0.0 && syy > 0.0 {
        sxy * sxy / (sxx * syy)
    } else {
        1.0
    };
    (slope, my - slope * mx, r2)
}

/// Median GPU µs against the swept value, per pass and for the whole frame ("frame").
pub fn series(values: &[f64], reports: &[StyleReport]) -> Vec<(String, Vec<(f64, f64)>)> {
    let mut out: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for (&v, r) in values.iter().zip(reports) {
        let rows = r
            .passes
            .iter()
            .map(|p| (p.name.clone(), p.stats.median))
            .chain([("frame".to_string(), r.frame.median)]);
        for (name, us) in rows {
            match out.iter_mut().find(|(n, _)| *n == name) {
                Some((_, pts)) => pts.push((v, us)),
                None => out.push((name, vec![(v, us)])),
            }
        }
    }
    out
}

/// The CSV: one row per value and pass (`value,pass,median_us,min_us,max_us`).
pub fn csv(sweep: &Sweep, reports: &[StyleReport]) -> String {
    let mut text = format!("{},pass,median_us,min_us,max_us\n", sweep.name());
    for (&v, r) in sweep.values.iter().zip(reports) {
        for p in &r.passes {
            let s = p.stats;
            text += &format!("{v},{},{:.1},{:.1},{:.1}\n", p.name, s.median, s.min, s.max);
        }
        let f = r.frame;
        text += &format!("{v},frame,{:.1},{:.1},{:.1}\n", f.median, f.min, f.max);
    }
    text
}

/// Draws each pass's median time (ms) against the swept value and writes it to `path` as a
/// PNG (atomically). The labels' font (DejaVu Sans) is built into the binary.
pub fn plot(path: &Path, title: &str, sweep: &Sweep, reports: &[StyleReport]) -> Result<()> {
    use plotters::prelude::*;
    use std::sync::OnceLock;
    static FONT: OnceLock<bool> = OnceLock::new();
    let registered = *FONT.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
            .is_ok()
    });
    if !registered {
        return Err(Error::Environment(
            "cannot label the sweep plot: the built-in DejaVu Sans font did not load".into(),
        ));
    }
    let (w, h) = (960u32, 600u32);
    let mut pixels = vec![0u8; (w * h * 3) as usize];
    let lines = series(&sweep.values, reports);
    let plot_error = |e: String| Error::Environment(format!("drawing the sweep plot failed: {e}"));
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_error(e.to_string()))?;
        let xmax = sweep.values.iter().cloned().fold(0.0, f64::max) * 1.05;
        let ymax = lines
            .iter()
            .flat_map(|(_, p)| p.iter().map(|q| q.1 / 1000.0))
            .fold(0.0, f64::max)
            .max(1e-3)
            * 1.1;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..xmax, 0.0..ymax)
            .map_err(|e| plot_error(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(sweep.name())
            .y_desc("median GPU time (ms)")
            .label_style(("sans-serif", 15))
            .draw()
            .map_err(|e| plot_error(e.to_string()))?;
        for (i, (name, pts)) in lines.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            let ms: Vec<(f64, f64)> = pts.iter().map(|(x, y)| (*x, y / 1000.0)).collect();
            chart
                .draw_series(LineSeries::new(ms.clone(), color.stroke_width(2)))
                .map_err(|e| plot_error(e.to_string()))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart
                .draw_series(ms.iter().map(|p| Circle::new(*p, 3, color.filled())))
                .map_err(|e| plot_error(e.to_string()))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font(("sans-serif", 15))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(|e| plot_error(e.to_string()))?;
        root.present().map_err(|e| plot_error(e.to_string()))?;
    }
    let rgb = image::RgbImage::from_raw(w, h, pixels).expect("a full plot buffer");
    let rgba = image::DynamicImage::ImageRgb8(rgb).to_rgba8();
    crate::output::write_png(path, &rgba)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_fits_exactly() {
        let pts = [(1.0, 5.0), (2.0, 7.0), (4.0, 11.0)];
        let (slope, intercept, r2) = linear_fit(&pts);
        assert!((slope - 2.0).abs() < 1e-12 && (intercept - 3.0).abs() < 1e-12);
        assert!((r2 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn scatter_lowers_r2() {
        // By hand: x̄ = ȳ = 1.5, Sxx = 5, Sxy = 3, Syy = 9, so R² = 3² / (5 · 9) = 0.2.
        let (_, _, r2) = linear_fit(&[(0.0, 0.0), (1.0, 3.0), (2.0, 0.0), (3.0, 3.0)]);
        assert!((r2 - 0.2).abs() < 1e-12, "{r2}");
    }

    #[test]
    fn specs_parse_and_refuse() {
        let s = Sweep::parse("strands=1000, 4000,16000").unwrap();
        assert_eq!(s.variable, Variable::Strands);
        assert_eq!(s.values, vec![1000.0, 4000.0, 16000.0]);
        assert!(Sweep::parse("strands").is_err());
        assert!(Sweep::parse("strands=5").is_err());
        assert!(Sweep::parse("strands=5,-1").is_err());
        assert!(Sweep::parse("strands=5,NaN").is_err());
    }
}
