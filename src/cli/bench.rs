//! `afrohair bench`: per-pass GPU timings against floors measured in the same run.

use super::common::{check_size, named, open_gpu, validation_result};
use afrohair::error::{Error, Result};
use afrohair::model::heads::HeadChoice;
use afrohair::model::names::Named;
use afrohair::render::scene;
use afrohair::style::{self, presets};
use std::path::{Path, PathBuf};

/// Ways to accumulate opacity shadow map slices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum OsmAccumulate {
    /// Four RGBA16F render targets per pass, 16 slices per geometry pass.
    Mrt,
    /// Layered rendering: instance i draws into array layer i through gl_Layer.
    Layered,
}

#[derive(clap::Args)]
pub(crate) struct BenchArgs {
    /// Preset to measure (repeatable). Default: straight.
    #[arg(long = "style")]
    styles: Vec<String>,
    /// Style file to measure (repeatable).
    #[arg(long = "style-file")]
    style_files: Vec<PathBuf>,
    /// Measure every preset.
    #[arg(long)]
    all: bool,
    /// Shadow mode to measure each style in (repeatable, e.g. `--shadows none --shadows osm`
    /// for the OSM overhead). Default: each style's own.
    #[arg(long, value_parser = named::<scene::ShadowMode>())]
    shadows: Vec<scene::ShadowMode>,
    /// How opacity slices are accumulated (repeatable): `mrt`, four RGBA targets per pass
    /// (the renderer's way), or `layered`, one instance per RGBA layer writing gl_Layer
    /// from the vertex stage (straight hair only; for comparison).
    #[arg(long, value_enum)]
    osm_accumulate: Vec<OsmAccumulate>,
    /// Frames measured per style, after the warm-up.
    #[arg(long, default_value_t = 20)]
    frames: usize,
    /// Frames rendered first and not counted. Keep at least 1 for compute-pass figures: on
    /// lavapipe the first frame after a style is prepared times strand expansion at about
    /// 0.1 ms whatever the strand count.
    #[arg(long, default_value_t = 3)]
    warmup: usize,
    /// Target width.
    #[arg(long, default_value_t = 1280)]
    width: u32,
    /// Target height.
    #[arg(long, default_value_t = 720)]
    height: u32,
    /// Also write the results as JSON (device, driver, passes, frame, floors, styles);
    /// `-` for standard output (the table then goes to standard error).
    #[arg(long)]
    json: Option<PathBuf>,
    /// Also write a Chrome-trace / Perfetto JSON of every measured frame's passes (`-`:
    /// standard output).
    #[arg(long)]
    trace: Option<PathBuf>,
    /// Repeat the benchmark over one variable: strands=1000,4000,16000 (straight hair),
    /// shells=8,16,32 or density=100,200,400 (curly), resolution=360,720,1080 (image
    /// height at 16:9) or slices=4,16,64 (OSM). Writes sweep-STYLE-VAR.csv and .png (median
    /// GPU time of each pass against the value) and prints a linear fit per pass.
    #[arg(long, value_name = "VAR=V1,V2,...")]
    sweep: Option<String>,
    /// Folder for the sweep's CSV and PNG files.
    #[arg(long, default_value = ".")]
    sweep_dir: PathBuf,
    /// Measure frames as the viewer draws them: generation and light maps once (in the
    /// warm-up), not every frame. Keep --warmup at least 1.
    #[arg(long)]
    viewer: bool,
    /// MSAA samples: 4 (what `afrohair render` draws) or 1 (the viewer's coarser frames).
    #[arg(long, default_value_t = 4)]
    samples: u32,
    /// Level of detail of the camera passes, 0 (full, what `render` draws) to 3: fewer
    /// strands and shells, coarser wisps and head (docs/ARCHITECTURE.md).
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u32).range(0..=3))]
    detail: u32,
}

pub(crate) fn bench(device: Option<String>, head: Option<HeadChoice>, a: BenchArgs) -> Result<()> {
    if a.frames == 0 || a.frames > 100_000 || a.warmup > 100_000 {
        return Err(Error::Input(format!(
            "--frames must be 1..=100000 and --warmup at most 100000, got {} and {}",
            a.frames, a.warmup
        )));
    }
    check_size(a.width, a.height)?;
    let styles: Vec<_> = bench_styles(&a)?
        .into_iter()
        .map(|s| super::common::with_head(s, head))
        .collect();
    let sweep = a
        .sweep
        .as_deref()
        .map(afrohair::sweep::Sweep::parse)
        .transpose()?;
    let o = afrohair::bench::BenchOptions {
        frames: a.frames,
        warmup: a.warmup,
        width: a.width,
        height: a.height,
        viewer: a.viewer,
        samples: a.samples,
        detail: afrohair::render::Detail { lod: a.detail },
    };
    if a.samples != 1 && a.samples != 4 {
        return Err(Error::Input(format!(
            "--samples must be 1 or 4, got {}",
            a.samples
        )));
    }
    if a.viewer && a.warmup == 0 {
        return Err(Error::Input(
            "--viewer measures frames after the scene is up: give --warmup 1 or more".into(),
        ));
    }
    if let Some(sw) = &sweep {
        // Check every point before any GPU work.
        for s in &styles {
            for &v in &sw.values {
                sw.apply(s, &o, v)?;
            }
        }
    }
    let gpu = open_gpu(device)?;
    log::info!("measuring floors ...");
    let samples = gpu.msaa_samples(o.samples);
    let floors = afrohair::bench::floors(samples, &gpu, &o)?;
    if let Some(sw) = &sweep {
        bench_sweep(&gpu, sw, &styles, &o, &floors, &a.sweep_dir)?;
        return validation_result(&gpu);
    }
    let bar = indicatif::ProgressBar::new(styles.len() as u64);
    let mut reports = Vec::new();
    for s in &styles {
        bar.set_message(s.name.clone());
        reports.extend(afrohair::bench::run(
            &gpu,
            std::slice::from_ref(s),
            &o,
            &floors,
        )?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    write_reports(&gpu, &a, &o, &floors, &reports)?;
    validation_result(&gpu)
}

/// Runs `sweep` over each style; writes its CSV and plot and prints a linear fit per pass.
pub(crate) fn bench_sweep(
    gpu: &afrohair::gpu::Gpu,
    sweep: &afrohair::sweep::Sweep,
    styles: &[scene::Scene],
    o: &afrohair::bench::BenchOptions,
    floors: &afrohair::bench::floors::Floors,
    dir: &Path,
) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        action: "create",
        path: dir.to_path_buf(),
        source,
    })?;
    let bar = indicatif::ProgressBar::new((styles.len() * sweep.values.len()) as u64);
    for s in styles {
        let mut reports = Vec::new();
        for &v in &sweep.values {
            let (style, options) = sweep.apply(s, o, v)?;
            bar.set_message(style.name.clone());
            reports.extend(afrohair::bench::run(
                gpu,
                std::slice::from_ref(&style),
                &options,
                floors,
            )?);
            bar.inc(1);
        }
        let stem: String = s
            .name
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect();
        let base = dir.join(format!("sweep-{stem}-{}", sweep.name()));
        let (csv, png) = (base.with_extension("csv"), base.with_extension("png"));
        afrohair::output::write_atomic(&csv, afrohair::sweep::csv(sweep, &reports).as_bytes())?;
        let title = format!(
            "{}: GPU time against {} ({})",
            s.name,
            sweep.name(),
            gpu.info.name
        );
        afrohair::sweep::plot(&png, &title, sweep, &reports)?;
        bar.suspend(|| {
            println!(
                "sweep of {} over {} on {}",
                s.name,
                sweep.name(),
                gpu.info.name
            );
            println!(
                "{:<24} {:>14} {:>14} {:>8}",
                "pass", "µs per unit", "intercept µs", "R²"
            );
            for (name, pts) in afrohair::sweep::series(&sweep.values, &reports) {
                if pts.len() == sweep.values.len() {
                    let (slope, icpt, r2) = afrohair::sweep::linear_fit(&pts);
                    println!("{name:<24} {slope:>14.4} {icpt:>14.1} {r2:>8.4}");
                }
            }
            println!("wrote {} and {}\n", csv.display(), png.display());
        });
    }
    bar.finish_and_clear();
    Ok(())
}

/// The styles to measure: the presets and files named (all presets with `--all`, else
/// `straight`), each once per `--shadows` mode and per `--osm-accumulate` way asked for.
fn bench_styles(a: &BenchArgs) -> Result<Vec<scene::Scene>> {
    let names: Vec<String> = if a.all {
        presets::PRESETS
            .iter()
            .map(|p| p.name.to_string())
            .collect()
    } else if a.styles.is_empty() && a.style_files.is_empty() {
        vec!["straight".into()]
    } else {
        a.styles.clone()
    };
    let mut styles = Vec::new();
    for n in &names {
        styles.push(style::preset(n)?);
    }
    for f in &a.style_files {
        styles.push(style::file::load(f)?);
    }
    let styles = each_way(styles, &a.shadows, |s, mode| {
        s.name = format!("{} (shadows {})", s.name, mode.name());
        s.shadows.mode = mode;
    });
    Ok(each_way(styles, &a.osm_accumulate, |s, way| {
        s.shadows.layered = way == OsmAccumulate::Layered;
        s.name = format!("{} ({way:?} accumulation)", s.name).to_lowercase();
    }))
}

/// Every style once per way in `ways`, changed by `change`; the styles as they are when
/// `ways` is empty.
fn each_way<T: Copy>(
    styles: Vec<scene::Scene>,
    ways: &[T],
    change: impl Fn(&mut scene::Scene, T),
) -> Vec<scene::Scene> {
    if ways.is_empty() {
        return styles;
    }
    let change = &change;
    styles
        .iter()
        .flat_map(|s| {
            ways.iter().map(move |&way| {
                let mut s = s.clone();
                change(&mut s, way);
                s
            })
        })
        .collect()
}

/// Prints the table, and writes the JSON report and trace where asked.
fn write_reports(
    gpu: &afrohair::gpu::Gpu,
    a: &BenchArgs,
    o: &afrohair::bench::BenchOptions,
    floors: &afrohair::bench::floors::Floors,
    reports: &[afrohair::bench::StyleReport],
) -> Result<()> {
    // With `--json -` or `--trace -` standard output carries the JSON alone.
    let table = afrohair::bench::table(gpu, o, floors, reports);
    let to_stdout = |p: &Option<PathBuf>| p.as_deref().is_some_and(afrohair::output::is_stdout);
    if to_stdout(&a.json) || to_stdout(&a.trace) {
        eprint!("{table}");
    } else {
        print!("{table}");
    }
    let write_json = |path: &PathBuf, v: serde_json::Value| {
        let text = serde_json::to_string_pretty(&v).expect("JSON values serialize");
        afrohair::output::write_atomic(path, text.as_bytes())
    };
    if let Some(p) = &a.json {
        let written = write_json(p, afrohair::bench::to_json(gpu, o, floors, reports))?;
        log::info!("wrote {written}");
    }
    if let Some(p) = &a.trace {
        let written = write_json(p, afrohair::bench::to_trace(reports))?;
        log::info!("wrote {written} (open in ui.perfetto.dev or chrome://tracing)");
    }
    Ok(())
}
