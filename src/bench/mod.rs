//! `afrohair bench`: offscreen frames timed by GPU timestamps, per pass, against floors
//! measured in the same run on the same device (docs/ARCHITECTURE.md, "Performance
//! method"). Tests never time anything; speed claims come from here.

use crate::error::{Error, Result};
use crate::gpu::{select, Gpu, PipelineStatistics};
pub mod floors;

use crate::render::scene::Scene;
use crate::render::targets::COLOR_FORMAT;
use crate::render::{PreparedScene, RenderSettings, Renderer};
use floors::Floors;
use serde_json::{json, Value};
use std::time::Instant;

/// What to measure.
#[derive(Debug, Clone)]
pub struct BenchOptions {
    /// Frames measured per style, after the warm-up.
    pub frames: usize,
    /// Frames rendered first and thrown away.
    pub warmup: usize,
    /// Target width.
    pub width: u32,
    /// Target height.
    pub height: u32,
    /// Measure frames as a viewer draws them once a scene is up: the generation passes and
    /// the light maps run once, in the warm-up, not in every frame.
    pub viewer: bool,
    /// MSAA samples (4 as `afrohair render` draws; 1 as the viewer's coarser rungs do).
    pub samples: u32,
    /// Level of detail of the camera passes (see `render::Detail`).
    pub detail: crate::render::Detail,
}

/// Median, minimum and maximum of a series, in microseconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    /// Median.
    pub median: f64,
    /// Minimum.
    pub min: f64,
    /// Maximum.
    pub max: f64,
}

impl Stats {
    /// Statistics of `v` (not empty).
    pub fn of(v: &[f64]) -> Stats {
        let mut s = v.to_vec();
        s.sort_by(f64::total_cmp);
        let median = if s.len() % 2 == 1 {
            s[s.len() / 2]
        } else {
            0.5 * (s[s.len() / 2 - 1] + s[s.len() / 2])
        };
        Stats {
            median,
            min: s[0],
            max: s[s.len() - 1],
        }
    }
}

/// One pass of one style.
#[derive(Debug, Clone)]
pub struct PassReport {
    /// Pass name.
    pub name: String,
    /// GPU microseconds.
    pub stats: Stats,
    /// What the device could do at best for this pass, if a floor applies.
    pub floor_us: Option<f64>,
    /// Bytes the pass writes, for passes that write geometry or textures.
    pub bytes_written: Option<f64>,
    /// The last measured frame's pipeline-statistics counters, where the device has them.
    pub statistics: Option<PipelineStatistics>,
}

/// One style's results.
#[derive(Debug, Clone)]
pub struct StyleReport {
    /// Style name.
    pub style: String,
    /// Per pass, in frame order.
    pub passes: Vec<PassReport>,
    /// Sum of the passes per frame.
    pub frame: Stats,
    /// CPU wall time per frame, microseconds.
    pub cpu_frame: Stats,
    /// Most GPU memory in use during a frame.
    pub peak_gpu_bytes: u64,
    /// Each frame's passes, for traces: (name, start µs in frame, duration µs).
    pub timeline: Vec<Vec<(String, f64, f64)>>,
}

/// Benchmarks `styles` on `gpu`.
pub fn run(
    gpu: &Gpu,
    styles: &[Scene],
    o: &BenchOptions,
    floors: &Floors,
) -> Result<Vec<StyleReport>> {
    if gpu.timestamp_period.is_none() {
        return Err(Error::NoDevice(format!(
            "{} has no timestamp queries, which the benchmark needs",
            gpu.info.name
        )));
    }
    let mut renderer = Renderer::with_samples(gpu, o.samples)?;
    styles
        .iter()
        .map(|style| measure(&mut renderer, style, o, floors))
        .collect()
}

/// Every pass's times, by name, and its pipeline statistics where the device counts them.
#[derive(Default)]
struct Series {
    times: Vec<(String, Vec<f64>)>,
    counters: Vec<(String, PipelineStatistics)>,
}

/// `o.frames` frames of `style` after `o.warmup`, against `floors`.
fn measure(
    renderer: &mut Renderer,
    style: &Scene,
    o: &BenchOptions,
    floors: &Floors,
) -> Result<StyleReport> {
    let scene = renderer.prepare(style)?;
    let settings = RenderSettings {
        width: o.width,
        height: o.height,
        camera: style.camera,
        regenerate: !o.viewer,
        detail: o.detail,
        light_height: o.height,
    };
    let mut series = Series::default();
    let (mut frames, mut cpu, mut timeline, mut peak) = (Vec::new(), Vec::new(), Vec::new(), 0u64);
    for i in 0..o.warmup + o.frames {
        let t = Instant::now();
        let r = renderer.render(&scene, &settings)?;
        let wall = t.elapsed().as_secs_f64() * 1e6;
        if i < o.warmup {
            continue;
        }
        peak = peak.max(r.gpu_bytes);
        cpu.push(wall);
        frames.push(r.passes.iter().map(|p| p.micros).sum());
        timeline.push(
            r.passes
                .iter()
                .map(|p| (p.name.clone(), p.start_micros, p.micros))
                .collect(),
        );
        for p in &r.passes {
            match series.times.iter_mut().find(|(n, _)| *n == p.name) {
                Some((_, v)) => v.push(p.micros),
                None => series.times.push((p.name.clone(), vec![p.micros])),
            }
            if let Some(s) = p.statistics {
                series.counters.retain(|(n, _)| *n != p.name);
                series.counters.push((p.name.clone(), s));
            }
        }
    }
    Ok(StyleReport {
        style: style.name.clone(),
        passes: pass_reports(series, &scene, floors),
        frame: Stats::of(&frames),
        cpu_frame: Stats::of(&cpu),
        peak_gpu_bytes: peak,
        timeline,
    })
}

/// Each pass's statistics against its floor: the copy floor for the bytes a generation pass
/// wrote (braids write only the meshes they draw), a blended quad a shell for the shells.
fn pass_reports(series: Series, scene: &PreparedScene, floors: &Floors) -> Vec<PassReport> {
    let bytes = scene.bytes_written();
    let shells = scene.shell_count();
    series
        .times
        .into_iter()
        .map(|(name, v)| {
            let written = bytes
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, b)| *b as f64);
            let floor_us = match (name.as_str(), written) {
                (_, Some(b)) => Some(b / floors.copy_bytes_per_us),
                ("shells", _) => shells.map(|n| n as f64 * floors.blend_quad_us),
                _ => None,
            };
            let counters = &series.counters;
            PassReport {
                stats: Stats::of(&v),
                statistics: counters.iter().find(|(n, _)| *n == name).map(|(_, s)| *s),
                name,
                floor_us,
                bytes_written: written,
            }
        })
        .collect()
}

/// The readable table.
pub fn table(gpu: &Gpu, o: &BenchOptions, floors: &Floors, reports: &[StyleReport]) -> String {
    let mut s = format!(
        "device: {} ({}), {}\nfloors (same run): buffer copy {:.2} GB/s, full-screen blended quad {:.1} µs at {}x{}\n",
        gpu.info.name,
        select::type_name(gpu.info.device_type),
        gpu.info.driver,
        floors.copy_bytes_per_us / 1e3,
        floors.blend_quad_us,
        o.width,
        o.height
    );
    s += &format!(
        "                   compute shader that only stores {:.2} GB/s ({:.0} % of the copy)\n",
        floors.store_bytes_per_us / 1e3,
        100.0 * floors.store_bytes_per_us / floors.copy_bytes_per_us
    );
    for r in reports {
        s += &style_table(r, o, floors);
    }
    s
}

/// One style's part of the table: its passes against their floors, the frame, and the
/// pipeline statistics where the device counts them.
fn style_table(r: &StyleReport, o: &BenchOptions, floors: &Floors) -> String {
    let mut s = format!(
        "\nstyle {} ({}x{}, {} frames after {} warm-up)\n",
        r.style, o.width, o.height, o.frames, o.warmup
    );
    s += &format!(
        "{:<20} {:>12} {:>12} {:>12} {:>12} {:>9}\n",
        "pass", "median µs", "min µs", "max µs", "floor µs", "/floor"
    );
    for p in &r.passes {
        let (floor, ratio) = match p.floor_us {
            Some(f) => (format!("{f:.1}"), format!("{:.1}×", p.stats.median / f)),
            None => ("-".into(), "-".into()),
        };
        s += &format!(
            "{:<20} {:>12.1} {:>12.1} {:>12.1} {:>12} {:>9}\n",
            p.name, p.stats.median, p.stats.min, p.stats.max, floor, ratio
        );
    }
    for p in &r.passes {
        if let Some(b) = p.bytes_written {
            let rate = b / p.stats.median;
            s += &format!(
                "  {} writes {:.2} MB at {:.2} GB/s: {:.1} % of the copy, {:.1} % of the store floor\n",
                p.name,
                b / 1e6,
                rate / 1e3,
                100.0 * rate / floors.copy_bytes_per_us,
                100.0 * rate / floors.store_bytes_per_us
            );
        }
    }
    s += &format!(
        "{:<20} {:>12.1} {:>12.1} {:>12.1}\n",
        "frame (GPU)", r.frame.median, r.frame.min, r.frame.max
    );
    s += &format!(
        "{:<20} {:>12.1} {:>12.1} {:>12.1}\npeak GPU memory {:.1} MB\n",
        "frame (CPU wall)",
        r.cpu_frame.median,
        r.cpu_frame.min,
        r.cpu_frame.max,
        r.peak_gpu_bytes as f64 / 1e6
    );
    if r.passes.iter().any(|p| p.statistics.is_some()) {
        s += &format!(
            "pipeline statistics (last frame)\n{:<20} {:>12} {:>12} {:>12} {:>14} {:>14}\n",
            "pass", "primitives", "vertices", "clipped", "fragments", "compute"
        );
        for p in &r.passes {
            if let Some(c) = p.statistics {
                s += &format!(
                    "{:<20} {:>12} {:>12} {:>12} {:>14} {:>14}\n",
                    p.name,
                    c.input_primitives,
                    c.vertex_invocations,
                    c.clipping_primitives,
                    c.fragment_invocations,
                    c.compute_invocations
                );
            }
        }
    }
    s
}

fn stats_json(s: &Stats) -> Value {
    json!({ "median_us": s.median, "min_us": s.min, "max_us": s.max })
}

fn style_json(r: &StyleReport) -> Value {
    let passes: Vec<Value> = r
        .passes
        .iter()
        .map(|p| {
            json!({
                "name": p.name, "median_us": p.stats.median, "min_us": p.stats.min, "max_us": p.stats.max,
                "floor_us": p.floor_us, "ratio": p.floor_us.map(|f| p.stats.median / f),
                "bytes_written": p.bytes_written,
                "pipeline_statistics": p.statistics.map(|c| json!({
                    "input_primitives": c.input_primitives,
                    "vertex_invocations": c.vertex_invocations,
                    "clipping_primitives": c.clipping_primitives,
                    "fragment_invocations": c.fragment_invocations,
                    "compute_invocations": c.compute_invocations,
                })),
            })
        })
        .collect();
    json!({
        "style": r.style, "passes": passes, "frame": stats_json(&r.frame),
        "cpu_frame": stats_json(&r.cpu_frame), "peak_gpu_bytes": r.peak_gpu_bytes,
    })
}

/// The JSON report: the first style's `passes` and `frame` at the top level, every style
/// under `styles`.
pub fn to_json(gpu: &Gpu, o: &BenchOptions, floors: &Floors, reports: &[StyleReport]) -> Value {
    let styles: Vec<Value> = reports.iter().map(style_json).collect();
    let first = styles.first().cloned().unwrap_or(json!({}));
    let api = gpu.info.api_version;
    json!({
        "device": gpu.info.name,
        "device_type": select::type_name(gpu.info.device_type),
        "driver": gpu.info.driver,
        "api_version": format!("{}.{}.{}", ash::vk::api_version_major(api), ash::vk::api_version_minor(api), ash::vk::api_version_patch(api)),
        "width": o.width, "height": o.height, "frames": o.frames, "warmup": o.warmup,
        "floors": {
            "copy_gb_per_s": floors.copy_bytes_per_us / 1e3,
            "store_gb_per_s": floors.store_bytes_per_us / 1e3,
            "blend_quad_us": floors.blend_quad_us,
        },
        "passes": first["passes"], "frame": first["frame"],
        "styles": styles,
    })
}

/// A Chrome-trace / Perfetto JSON of every pass of every measured frame, one track per style.
pub fn to_trace(reports: &[StyleReport]) -> Value {
    let mut events = Vec::new();
    for (tid, r) in reports.iter().enumerate() {
        let mut t0 = 0.0;
        for frame in &r.timeline {
            for (name, start, dur) in frame {
                events.push(json!({ "name": name, "cat": r.style, "ph": "X", "ts": t0 + start, "dur": dur, "pid": 1, "tid": tid + 1 }));
            }
            t0 += frame.last().map_or(0.0, |(_, s, d)| s + d) + 10.0;
        }
        events.push(json!({ "name": "thread_name", "ph": "M", "pid": 1, "tid": tid + 1, "args": { "name": r.style } }));
    }
    json!({ "traceEvents": events, "displayTimeUnit": "ms" })
}

/// Measures the floors for these options.
pub fn floors(
    renderer_samples: ash::vk::SampleCountFlags,
    gpu: &Gpu,
    o: &BenchOptions,
) -> Result<Floors> {
    Floors::measure(gpu, o.width, o.height, renderer_samples, COLOR_FORMAT, 5)
}
