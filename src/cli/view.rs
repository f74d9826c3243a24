//! `afrohair view`: the window.

use super::common::{check_size, gpu_options, open_context, validation_result};
use afrohair::error::{Error, Result};
use afrohair::model::heads::HeadChoice;
use std::path::PathBuf;

#[derive(clap::Args)]
pub(crate) struct ViewArgs {
    /// Preset to show first (Tab cycles through the others; see `afrohair presets`).
    #[arg(long, conflicts_with = "style_file")]
    style: Option<String>,
    /// A TOML hairstyle file; saving it updates the view.
    #[arg(long)]
    style_file: Option<PathBuf>,
    /// Window width in pixels.
    #[arg(long, default_value_t = 1280)]
    width: u32,
    /// Window height in pixels.
    #[arg(long, default_value_t = 720)]
    height: u32,
    /// Present without waiting for vertical blank (vsync is on by default).
    #[arg(long)]
    no_vsync: bool,
    /// Scripted run: render this many frames through the window, then exit 0.
    #[arg(long)]
    frames: Option<u64>,
    /// Scripted run: save the last frame to this PNG.
    #[arg(long, requires = "frames")]
    screenshot: Option<PathBuf>,
    /// Scripted run: turn the camera by this many degrees per frame (turntables).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    orbit: f32,
    /// Scripted run: reload the style file and recompile glsl/ every N frames (soak tests).
    #[arg(long, requires = "frames")]
    reload_every: Option<u64>,
    /// Shader sources to watch for hot reload (compiled with glslc).
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/glsl"))]
    glsl_dir: PathBuf,
    /// Frames a second to hold while the view moves: the viewer renders at a lower
    /// resolution, with one sample and less geometry, as far as it must, and refines to
    /// the full-quality image (what `afrohair render` draws) when the view rests.
    /// [default: 10 on CPU devices such as lavapipe, 60 on GPUs]
    #[arg(long)]
    target_fps: Option<f64>,
}

pub(crate) fn view(device: Option<String>, head: Option<HeadChoice>, a: ViewArgs) -> Result<()> {
    let (w, h) = (a.width, a.height);
    check_size(w, h)?;
    if a.frames == Some(0) || a.reload_every == Some(0) || !a.orbit.is_finite() {
        return Err(Error::Input(
            "--frames and --reload-every must be at least 1, and --orbit a finite number".into(),
        ));
    }
    if a.target_fps.is_some_and(|f| !(0.5..=1000.0).contains(&f)) {
        return Err(Error::Input(format!(
            "--target-fps must be 0.5 to 1000 frames a second, got {}",
            a.target_fps.unwrap_or_default()
        )));
    }
    let device_for_recovery = device.clone();
    let gpu = open_context(device, true)?;
    let report = afrohair::view::run(
        &gpu,
        afrohair::view::ViewOptions {
            preset: a.style,
            style_file: a.style_file,
            size: (w, h),
            vsync: !a.no_vsync,
            frames: a.frames,
            screenshot: a.screenshot,
            orbit: a.orbit,
            reload_every: a.reload_every,
            glsl_dir: a.glsl_dir,
            gpu: gpu_options(device_for_recovery, true),
            head,
            target_fps: a.target_fps,
        },
    )?;
    let mb = |b: u64| b as f64 / 1e6;
    log::info!(
        "{} frames in {:.1} s ({:.2} fps after the first), {} reloads; GPU memory \
         {:.1} → {:.1} MB, RSS {:.1} → {:.1} MB (after frame {}: {:.1} MB, peak {:.1} MB); GPU memory \
         at exit: {} bytes",
        report.frames,
        report.seconds,
        report.frames.saturating_sub(1) as f64 / report.frame_seconds.max(1e-9),
        report.reloads,
        mb(report.gpu_bytes.0),
        mb(report.gpu_bytes.1),
        mb(report.rss.0),
        mb(report.rss.1),
        report.frames.min(10),
        mb(report.rss_warm_peak.0),
        mb(report.rss_warm_peak.1),
        report.gpu_bytes_at_exit
    );
    log::info!(
        "quality while moving: {} (rung {} of the ladder, 0 is full quality)",
        afrohair::view::quality::describe(report.settled_level),
        report.settled_level
    );
    if let Some((seconds, frames)) = report.refine {
        log::info!(
            "refined to full quality in {seconds:.2} s ({frames} frames) once the view rested"
        );
    }
    if report.device_losses > 0 {
        log::info!(
            "the GPU was lost {} time(s); each time a new context took over",
            report.device_losses
        );
    }
    if report.gpu_bytes_at_exit != 0 {
        return Err(Error::Environment(format!(
            "{} bytes of GPU memory were still allocated at exit (a leak)",
            report.gpu_bytes_at_exit
        )));
    }
    if report.later_validation_errors > 0 {
        return Err(Error::Validation(report.later_validation_errors));
    }
    validation_result(&gpu)
}
