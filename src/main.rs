//! The `afrohair` command line.

use afrohair::error::{Error, Result};
use afrohair::gpu::{self, GpuOptions, GpuShared};
use afrohair::render::{Camera, RenderSettings, Renderer};
use afrohair::style::names::Named;
use afrohair::style::values::{parse_light, parse_move, parse_vec3};
use afrohair::style::{self, presets, IlluminationMode, Light, PointMove};
use clap::{Parser, Subcommand};
use glam::Vec3;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "afrohair",
    version,
    about = "Render African hairstyles with Vulkan: curly shells, straightened strands, braids and twists",
    long_about = "afrohair renders African hairstyles after Patrick, Bangay and Lobb, \"Modelling and \
Rendering Techniques for African Hairstyles\". It runs on any Vulkan 1.3 device, including \
lavapipe (Mesa's CPU driver) when there is no GPU.\n\n\
Environment:\n  \
AFROHAIR_DEVICE=N|NAME          pick a device by index or name substring (as --device)\n  \
AFROHAIR_VALIDATION=1           load the Khronos validation layer with synchronization \
validation; any error or hazard fails the run (exit 4)\n  \
AFROHAIR_GPU_MEMORY_MB=N        GPU memory afrohair lets itself use (default: the device's \
memory budget, or its largest device-local heap)\n  \
AFROHAIR_PIPELINE_STATISTICS=0|1  per-pass pipeline-statistics counters in bench and the \
viewer (default: on for GPUs, off for CPU devices)\n  \
AFROHAIR_INJECT_DEVICE_LOST=N   testing: the N-th GPU submission reports \
VK_ERROR_DEVICE_LOST\n\n\
Exit codes:\n  0 success   1 a file or the machine failed   2 bad input (the message names \
the file, line and key)\n  3 no usable Vulkan device or display   4 validation errors or \
hazards\n  5 the GPU was lost (VK_ERROR_DEVICE_LOST)   6 out of GPU memory"
)]
struct Cli {
    /// Device index or name substring (see `afrohair devices`); default: the best-scored device.
    #[arg(long, global = true, env = "AFROHAIR_DEVICE")]
    device: Option<String>,
    /// More messages on standard error: -v adds debug detail, -vv everything (also from
    /// the Vulkan allocator and the window system). RUST_LOG overrides both.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    verbose: u8,
    /// Only warnings and errors on standard error.
    #[arg(short, long, global = true, conflicts_with = "verbose")]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

// Parsed once per run; boxing the big variant would buy nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Subcommand)]
enum Command {
    /// Render a hairstyle offscreen to a PNG.
    Render(RenderArgs),
    /// List the Vulkan devices, their type and driver, and whether afrohair can use them.
    Devices,
    /// List the built-in hairstyles, or print one as a complete style file.
    Presets {
        /// Print preset NAME as a TOML style file to copy and edit (`--style-file`).
        #[arg(long, value_name = "NAME")]
        show: Option<String>,
    },
    /// Benchmark offscreen frames: per-pass GPU timestamps (median, min, max) against floors
    /// measured in the same run (buffer-copy bandwidth, a full-screen blended quad).
    Bench(BenchArgs),
    /// Render every preset into a folder, with an index.html contact sheet.
    Gallery {
        /// Folder to write into (created if missing).
        #[arg(long, default_value = "gallery")]
        out: PathBuf,
        /// Image width in pixels.
        #[arg(long, default_value_t = 960)]
        width: u32,
        /// Image height in pixels.
        #[arg(long, default_value_t = 540)]
        height: u32,
    },
    /// Open a window on a hairstyle: orbit it, move the light, switch layers and modes, and
    /// watch the style file and glsl/ for changes (hot reload).
    #[command(after_help = afrohair::view::CONTROLS)]
    View(ViewArgs),
    /// Write every shell's opacity and tangent maps of a curly style as PNGs
    /// (shell-NN-opacity.png, shell-NN-tangent.png) for inspection.
    Textures {
        /// The style (default: the `curly` preset).
        #[command(flatten)]
        source: StyleSource,
        /// Folder to write into (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
    /// Export a hairstyle's geometry for other tools: the GPU-expanded strands (read back)
    /// as Cem Yuksel's .hair format and as OBJ polylines (strands.hair, strands.obj), the
    /// braid and twist wisps (braids.obj), the parted-hair caps (cap.obj) and the head
    /// (head.obj), in metres with +y up and +z towards the face.
    Export {
        /// The style (default: the `straight` preset).
        #[command(flatten)]
        source: StyleSource,
        /// Folder to write into (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
}

/// Which style a command works on: a preset or a style file, and a seed.
#[derive(clap::Args)]
struct StyleSource {
    /// Preset hairstyle (`afrohair presets`).
    #[arg(long, conflicts_with = "style_file")]
    style: Option<String>,
    /// A TOML hairstyle file instead of a preset.
    #[arg(long)]
    style_file: Option<PathBuf>,
    /// Seed of all random variation.
    #[arg(long)]
    seed: Option<u32>,
}

impl StyleSource {
    /// The style file if given, else the preset (`default` when none is named), with the
    /// seed if given.
    fn load(&self, default: &str) -> Result<style::Style> {
        let mut style = match &self.style_file {
            Some(path) => style::file::load(path)?,
            None => presets::preset(self.style.as_deref().unwrap_or(default))?,
        };
        if let Some(s) = self.seed {
            style.seed = s;
        }
        Ok(style)
    }
}

/// Ways to accumulate opacity shadow map slices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum OsmAccumulate {
    /// Four RGBA16F render targets per pass, 16 slices per geometry pass.
    Mrt,
    /// Layered rendering: instance i draws into array layer i through gl_Layer.
    Layered,
}

#[derive(clap::Args)]
struct BenchArgs {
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
    #[arg(long, value_parser = named::<style::ShadowMode>())]
    shadows: Vec<style::ShadowMode>,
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
}

#[derive(clap::Args)]
struct ViewArgs {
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
}

#[derive(clap::Args)]
struct RenderArgs {
    /// Preset hairstyle (see `afrohair presets`).
    #[arg(long, default_value = "straight", conflicts_with = "style_file")]
    style: String,
    /// A TOML hairstyle file (see docs/STYLE_FORMAT.md); it starts from its `base` preset.
    #[arg(long)]
    style_file: Option<PathBuf>,
    /// Output PNG, written atomically; `-` for standard output. An existing device or
    /// FIFO is written to in place, never replaced. Default: NAME.png after the style's
    /// `name` key, its file's name, or the preset.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Image width in pixels.
    #[arg(long, default_value_t = 1280)]
    width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 720)]
    height: u32,
    /// Seed of all random variation (root jitter, lengths, frizz).
    #[arg(long)]
    seed: Option<u32>,
    /// Camera yaw in degrees: 0 faces the face, 90 the head's left side, 180 the back.
    #[arg(long, allow_hyphen_values = true)]
    yaw: Option<f32>,
    /// Camera pitch in degrees above the horizontal (-89..89).
    #[arg(long, allow_hyphen_values = true)]
    pitch: Option<f32>,
    /// Camera distance from the head in metres.
    #[arg(long)]
    distance: Option<f32>,
    /// Direction towards the key light as x,y,z (+x the head's left, +y up, +z the face).
    #[arg(long, value_parser = parse_vec3, allow_hyphen_values = true)]
    light_dir: Option<Vec3>,
    /// Illumination model for the hair: the paper's combined model, Kajiya-Kay (eq. 1),
    /// Lambert/Phong on tubes (Fig. 6a) or flat colour.
    #[arg(long, value_parser = named::<IlluminationMode>())]
    illumination: Option<IlluminationMode>,
    /// A light, replacing the style's lights (repeatable, at most 4):
    /// dir:x,y,z[:r,g,b] (towards the light) or point:x,y,z[:r,g,b] (its position, metres).
    #[arg(long = "light", value_parser = parse_light, allow_hyphen_values = true)]
    lights: Vec<Light>,
    /// Ambient light La as r,g,b.
    #[arg(long, value_parser = parse_vec3)]
    ambient: Option<Vec3>,
    /// Hair colour: black, dark-brown, auburn, or linear r,g,b.
    #[arg(long)]
    hair_color: Option<String>,
    /// Hair colour from melanin concentrations EUMELANIN,PHEOMELANIN (black is about 8,0).
    #[arg(long, conflicts_with = "hair_color")]
    melanin: Option<String>,
    /// Ambient coefficient ka of the combined model.
    #[arg(long)]
    ka: Option<f64>,
    /// Diffuse coefficient kd.
    #[arg(long)]
    kd: Option<f64>,
    /// Specular coefficient ks.
    #[arg(long)]
    ks: Option<f64>,
    /// Phong exponent n of the specular term.
    #[arg(long = "phong-n")]
    phong_n: Option<f64>,
    /// Banks' excess-brightness exponent k of the diffuse term (paper: 4.7635).
    #[arg(long = "excess-k")]
    excess_k: Option<f64>,
    /// ρ_reflect, backward scattering in [0, 1] (black hair: 1).
    #[arg(long)]
    rho_reflect: Option<f64>,
    /// ρ_transmit, forward scattering in [0, 1] (black hair: 0).
    #[arg(long)]
    rho_transmit: Option<f64>,
    /// Total strands grown from the control hairs (paper: 2720 = 68 × 40).
    #[arg(long, allow_hyphen_values = true)]
    strands: Option<i64>,
    /// Number of control hairs (paper: 68).
    #[arg(long, allow_hyphen_values = true)]
    control_hairs: Option<i64>,
    /// Hair length in centimetres.
    #[arg(long, allow_hyphen_values = true)]
    length_cm: Option<f32>,
    /// Hair shadows: opacity shadow maps (default), a classic 2048² shadow map with PCF
    /// (the paper's), deep opacity maps, or none.
    #[arg(long, value_parser = named::<style::ShadowMode>())]
    shadows: Option<style::ShadowMode>,
    /// How many lights cast hair shadows, each with its own maps (1..=4, default 1: the
    /// key light).
    #[arg(long, allow_hyphen_values = true)]
    shadow_lights: Option<i64>,
    /// Opacity shadow map slices K (4..=64, default 16).
    #[arg(long, allow_hyphen_values = true)]
    osm_slices: Option<i64>,
    /// Opacity shadow map resolution per side (16..=4096, default 1024).
    #[arg(long, allow_hyphen_values = true)]
    osm_resolution: Option<i64>,
    /// Curly hair: number of shells (paper: at least 12).
    #[arg(long, allow_hyphen_values = true)]
    shells: Option<i64>,
    /// Curly hair: strands per cm² of scalp (African scalps: 190 ± 40).
    #[arg(long, allow_hyphen_values = true)]
    density: Option<f32>,
    /// Curly hair: hair height in millimetres.
    #[arg(long, allow_hyphen_values = true)]
    height_mm: Option<f32>,
    /// Curly hair: Fig. 7 shading of the shells.
    #[arg(long, value_parser = named::<afrohair::model::curly::ShellShading>())]
    shell_shading: Option<afrohair::model::curly::ShellShading>,
    /// Curly hair: no silhouette fins (to see the stacked slices they hide).
    #[arg(long)]
    no_fins: bool,
    /// Curly hair: draw the same coils as explicit strands at the style's density, instead
    /// of shells (slow: the paper's argument for shells, made measurable).
    #[arg(long)]
    explicit_coils: bool,
    /// Delete a strand by index (repeatable): the paper's stray-strand fix.
    #[arg(long = "delete-strand")]
    delete: Vec<u32>,
    /// Move control point P of strand S by (dx,dy,dz) millimetres: S:P:dx,dy,dz (repeatable).
    #[arg(long = "move-point", value_parser = parse_move, allow_hyphen_values = true)]
    moves: Vec<PointMove>,
}

/// A parser for a [`Named`] enum of the library: its names, each with its help line.
fn named<T: Named + Send + Sync + Clone>() -> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(
        T::ALL
            .iter()
            .map(|(n, _, help)| PossibleValue::new(*n).help(*help)),
    )
    .map(|s| T::from_name(&s).expect("clap allowed only the names"))
}

/// The context for `--device` (or AFROHAIR_DEVICE), validation per AFROHAIR_VALIDATION.
fn open_gpu(device: Option<String>) -> Result<afrohair::gpu::Gpu> {
    open_context(device, false)
}

/// The context; `window` when it must present to a window (the viewer).
fn open_context(device: Option<String>, window: bool) -> Result<afrohair::gpu::Gpu> {
    GpuShared::new(&gpu_options(device, window))
}

/// The environment's context options, with `--device` and the window need applied.
fn gpu_options(device: Option<String>, window: bool) -> GpuOptions {
    let mut options = GpuOptions::from_env();
    options.device = device.or(options.device);
    options.window = window;
    options
}

/// A run fails if the validation layer reported anything (their messages are on stderr).
fn validation_result(gpu: &afrohair::gpu::Gpu) -> Result<()> {
    match gpu.validation_errors().len() {
        0 => Ok(()),
        n => Err(Error::Validation(n)),
    }
}

fn view(device: Option<String>, a: ViewArgs) -> Result<()> {
    let (w, h) = (a.width, a.height);
    check_size(w, h)?;
    if a.frames == Some(0) || a.reload_every == Some(0) || !a.orbit.is_finite() {
        return Err(Error::Input(
            "--frames and --reload-every must be at least 1, and --orbit a finite number".into(),
        ));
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

/// `--width` and `--height` within what the renderer accepts.
fn check_size(width: u32, height: u32) -> Result<()> {
    let max = afrohair::render::frame::MAX_SIDE;
    if width == 0 || height == 0 || width > max || height > max {
        return Err(Error::Input(format!(
            "--width and --height must be between 1 and {max}, got {width}x{height}"
        )));
    }
    Ok(())
}

fn count(flag: &str, v: i64, max: u32) -> Result<u32> {
    if v <= 0 || v > max as i64 {
        return Err(Error::Input(format!(
            "--{flag} must be between 1 and {max}, got {v}"
        )));
    }
    Ok(v as u32)
}

fn render(device: Option<String>, a: RenderArgs) -> Result<()> {
    let started = Instant::now();
    let mut style = match &a.style_file {
        Some(path) => style::file::load(path)?,
        None => presets::preset(&a.style)?,
    };
    if let Some(seed) = a.seed {
        style.seed = seed;
    }
    let cam = &mut style.camera;
    *cam = Camera {
        yaw: a.yaw.unwrap_or(cam.yaw),
        pitch: a.pitch.unwrap_or(cam.pitch),
        distance: a.distance.unwrap_or(cam.distance),
        ..*cam
    };
    if let Some(d) = a.light_dir {
        let key = style
            .look
            .lights
            .first()
            .map_or(Vec3::splat(2.4), |l| l.color);
        let light = Light {
            direction: d,
            point: false,
            color: key,
        };
        match style.look.lights.first_mut() {
            Some(l) => *l = light,
            None => style.look.lights.push(light),
        }
    }
    if let Some(m) = a.illumination {
        style.look.mode = m;
    }
    if let Some(m) = a.shadows {
        style.shadows.mode = m;
    }
    if let Some(k) = a.osm_slices {
        style.shadows.slices = count("osm-slices", k, afrohair::shared::OSM_MAX_SLICES)?;
    }
    if let Some(r) = a.osm_resolution {
        style.shadows.resolution = count("osm-resolution", r, 4096)?;
    }
    if let Some(n) = a.shadow_lights {
        style.shadows.lights = count("shadow-lights", n, afrohair::shared::MAX_LIGHTS)?;
    }
    if !a.lights.is_empty() {
        style.look.lights = a.lights.clone();
    }
    if let Some(amb) = a.ambient {
        style.look.ambient = amb;
    }
    if let Some(c) = &a.hair_color {
        let (albedo, spec) = match style::file::named_hair_color(c) {
            Some(named) => named,
            None => (
                parse_vec3(c).map_err(|e| {
                    Error::Input(format!(
                        "--hair-color: {e}; or use black, dark-brown, auburn"
                    ))
                })?,
                style.look.spec_color,
            ),
        };
        style.look.hair_color = albedo;
        style.look.spec_color = spec;
    }
    if let Some(m) = &a.melanin {
        let v: Vec<f64> = m
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| {
                Error::Input(format!(
                    "--melanin expects EUMELANIN,PHEOMELANIN, got '{m}'"
                ))
            })?;
        if v.len() != 2 || v.iter().any(|c| !c.is_finite() || *c < 0.0 || *c > 50.0) {
            return Err(Error::Input(format!(
                "--melanin expects two concentrations between 0 and 50, got '{m}'"
            )));
        }
        let (albedo, spec) = afrohair::shading::melanin_color(v[0], v[1]);
        style.look.hair_color = albedo.as_vec3();
        style.look.spec_color = spec.as_vec3();
    }
    let m = &mut style.look.illumination;
    for (slot, value) in [
        (&mut m.ka, a.ka),
        (&mut m.kd, a.kd),
        (&mut m.ks, a.ks),
        (&mut m.n, a.phong_n),
        (&mut m.k, a.excess_k),
        (&mut m.rho_reflect, a.rho_reflect),
        (&mut m.rho_transmit, a.rho_transmit),
    ] {
        if let Some(v) = value {
            *slot = v;
        }
    }
    let wants_hair = a.strands.is_some() || a.control_hairs.is_some() || a.length_cm.is_some();
    if wants_hair || !a.delete.is_empty() || !a.moves.is_empty() {
        let Some(hair) = style.straight_mut() else {
            return Err(Error::Input(format!(
                "style '{}' has no straightened hair, so strand options do not apply",
                style.name
            )));
        };
        if let Some(n) = a.strands {
            hair.strands = count("strands", n, style::MAX_STRANDS)?;
        }
        if let Some(n) = a.control_hairs {
            hair.comb.count = count("control-hairs", n, 10_000)?;
        }
        if let Some(cm) = a.length_cm {
            hair.comb.length = cm / 100.0;
        }
        hair.deleted = a.delete.clone();
        hair.moves = a.moves.clone();
    }
    let curly_flags = a.shells.is_some()
        || a.density.is_some()
        || a.height_mm.is_some()
        || a.shell_shading.is_some()
        || a.no_fins
        || a.explicit_coils;
    if curly_flags {
        let Some(c) = style.curly_mut() else {
            return Err(Error::Input(format!(
                "style '{}' has no curly hair, so shell options do not apply",
                style.name
            )));
        };
        if let Some(n) = a.shells {
            c.shells = count("shells", n, afrohair::shared::MAX_SHELLS)?;
        }
        c.density = a.density.unwrap_or(c.density);
        c.height = a.height_mm.unwrap_or(c.height);
        c.shading = a.shell_shading.unwrap_or(c.shading);
        c.fins &= !a.no_fins;
        c.explicit |= a.explicit_coils;
    }
    check_size(a.width, a.height)?;
    style.validate()?;
    // The default name is the style's: its `name` key, else the style file's stem, else
    // the preset's name.
    let out = a.out.unwrap_or_else(|| {
        PathBuf::from(format!("{}.png", afrohair::output::file_stem(&style.name)))
    });
    afrohair::output::check_binary_stdout(&out)?;
    // Fail on an unwritable path before spending time on the render.
    if let Some(dir) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        if !dir.is_dir() {
            return Err(Error::Input(format!(
                "cannot write {}: folder {} does not exist",
                out.display(),
                dir.display()
            )));
        }
    }

    let gpu = open_gpu(device)?;
    let mut renderer = Renderer::new(&gpu)?;
    log::info!("preparing '{}' ...", style.name);
    let t = Instant::now();
    let scene = renderer.prepare(&style)?;
    if let Some(s) = scene.straight() {
        log::info!(
            "{} control hairs, {} strands (CPU model {:.0} ms)",
            s.controls.len(),
            s.inputs.params.strand_count,
            t.elapsed().as_secs_f64() * 1e3
        );
    }
    log::info!(
        "GPU memory in use {:.1} MB",
        gpu.allocated_bytes() as f64 / 1e6
    );
    if let Some(n) = scene.braid_triangles() {
        log::info!("{n} braid triangles");
    }
    if let Some(n) = scene.coiled_strands() {
        log::info!("{n} explicit coiled strands");
    }
    let settings = RenderSettings {
        width: a.width,
        height: a.height,
        camera: style.camera,
        regenerate: false,
    };
    let t = Instant::now();
    let rendered = renderer.render(&scene, &settings)?;
    let cpu_ms = t.elapsed().as_secs_f64() * 1e3;
    let gpu_total: f64 = rendered.passes.iter().map(|p| p.micros).sum::<f64>() / 1e3;
    let per_pass: Vec<String> = rendered
        .passes
        .iter()
        .map(|p| format!("{} {:.2} ms", p.name, p.micros / 1e3))
        .collect();
    log::info!(
        "frame {cpu_ms:.0} ms wall, GPU {gpu_total:.2} ms ({})",
        per_pass.join(", ")
    );
    let written = afrohair::output::write_png(&out, &rendered.image)?;
    log::info!(
        "wrote {written} ({}x{}) in {:.1} s",
        a.width,
        a.height,
        started.elapsed().as_secs_f64()
    );
    drop(scene);
    drop(renderer);
    validation_result(&gpu)
}

fn export(device: Option<String>, source: &StyleSource, out: PathBuf) -> Result<()> {
    let style = source.load("straight")?;
    let gpu = open_gpu(device)?;
    let renderer = Renderer::new(&gpu)?;
    let scene = renderer.prepare(&style)?;
    let written = afrohair::interchange::export::export(&renderer, &scene, &out)?;
    for (path, what) in &written {
        log::info!("wrote {} ({what})", path.display());
    }
    drop(scene);
    drop(renderer);
    validation_result(&gpu)
}

fn textures(device: Option<String>, source: &StyleSource, out: PathBuf) -> Result<()> {
    let style = source.load("curly")?;
    if style.curly().is_none() {
        return Err(Error::Input(format!(
            "style '{}' has no curly hair, so it has no shell textures",
            style.name
        )));
    }
    std::fs::create_dir_all(&out).map_err(|source| Error::Io {
        action: "create",
        path: out.clone(),
        source,
    })?;
    let gpu = open_gpu(device)?;
    let renderer = Renderer::new(&gpu)?;
    let scene = renderer.prepare(&style)?;
    let maps = renderer.shell_maps(&scene)?.unwrap_or_default();
    for (i, (opacity, tangent)) in maps.iter().enumerate() {
        let o = out.join(format!("shell-{i:02}-opacity.png"));
        afrohair::output::write_png(&o, opacity)?;
        afrohair::output::write_png(&out.join(format!("shell-{i:02}-tangent.png")), tangent)?;
    }
    log::info!(
        "wrote {} shells' opacity and tangent maps to {}",
        maps.len(),
        out.display()
    );
    drop(scene);
    drop(renderer);
    validation_result(&gpu)
}

fn bench(device: Option<String>, a: BenchArgs) -> Result<()> {
    if a.frames == 0 || a.frames > 100_000 || a.warmup > 100_000 {
        return Err(Error::Input(format!(
            "--frames must be 1..=100000 and --warmup at most 100000, got {} and {}",
            a.frames, a.warmup
        )));
    }
    check_size(a.width, a.height)?;
    let mut styles = Vec::new();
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
    for n in &names {
        styles.push(presets::preset(n)?);
    }
    for f in &a.style_files {
        styles.push(style::file::load(f)?);
    }
    if !a.shadows.is_empty() {
        styles = styles
            .iter()
            .flat_map(|s| {
                a.shadows.iter().map(move |&mode| {
                    let mut s = s.clone();
                    s.name = format!("{} (shadows {})", s.name, mode.name());
                    s.shadows.mode = mode;
                    s
                })
            })
            .collect();
    }
    if !a.osm_accumulate.is_empty() {
        styles = styles
            .iter()
            .flat_map(|s| {
                a.osm_accumulate.iter().map(move |&way| {
                    let mut s = s.clone();
                    s.shadows.layered = way == OsmAccumulate::Layered;
                    s.name = format!("{} ({way:?} accumulation)", s.name).to_lowercase();
                    s
                })
            })
            .collect();
    }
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
    };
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
    let samples = gpu.msaa_samples(4);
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
    // With `--json -` or `--trace -` standard output carries the JSON alone.
    let table = afrohair::bench::table(&gpu, &o, &floors, &reports);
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
        let written = write_json(p, afrohair::bench::to_json(&gpu, &o, &floors, &reports))?;
        log::info!("wrote {written}");
    }
    if let Some(p) = &a.trace {
        let written = write_json(p, afrohair::bench::to_trace(&reports))?;
        log::info!("wrote {written} (open in ui.perfetto.dev or chrome://tracing)");
    }
    validation_result(&gpu)
}

/// Runs `sweep` over each style; writes its CSV and plot and prints a linear fit per pass.
fn bench_sweep(
    gpu: &afrohair::gpu::Gpu,
    sweep: &afrohair::sweep::Sweep,
    styles: &[style::Style],
    o: &afrohair::bench::BenchOptions,
    floors: &afrohair::render::floors::Floors,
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

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn gallery(device: Option<String>, out: PathBuf, width: u32, height: u32) -> Result<()> {
    check_size(width, height)?;
    let started = Instant::now();
    std::fs::create_dir_all(&out).map_err(|source| Error::Io {
        action: "create",
        path: out.clone(),
        source,
    })?;
    // One device and one set of pipelines for every preset; the GPU serializes the work.
    let gpu = open_gpu(device)?;
    let mut renderer = Renderer::new(&gpu)?;
    let bar = indicatif::ProgressBar::new(presets::PRESETS.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let mut cards = String::new();
    for presets::Preset {
        name,
        figure,
        about,
        ..
    } in presets::PRESETS
    {
        bar.set_message(format!("rendering {name}"));
        let t = Instant::now();
        let style = presets::preset(name)?;
        let scene = renderer.prepare(&style)?;
        let settings = RenderSettings {
            width,
            height,
            camera: style.camera,
            regenerate: false,
        };
        let rendered = renderer.render(&scene, &settings)?;
        let file = format!("{name}.png");
        afrohair::output::write_png(&out.join(&file), &rendered.image)?;
        let secs = t.elapsed().as_secs_f64();
        let gpu_ms: f64 = rendered.passes.iter().map(|p| p.micros).sum::<f64>() / 1e3;
        let figure = if figure.is_empty() {
            "beyond the paper".to_string()
        } else {
            format!("paper {figure}")
        };
        cards.push_str(&format!(
            "<figure><img src=\"{file}\" alt=\"{name}\"><figcaption><b>{name}</b> · {} · {secs:.1} s ({gpu_ms:.0} ms GPU)<br>{}</figcaption></figure>\n",
            html_escape(&figure),
            html_escape(about)
        ));
        bar.inc(1);
    }
    bar.finish_with_message("done");
    let html = format!(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>afrohair gallery</title><style>\
         body{{font-family:sans-serif;background:#222;color:#ddd;margin:2em}}\
         figure{{display:inline-block;margin:0 1em 1.5em 0;vertical-align:top;width:{w}px}}\
         img{{width:{w}px}} figcaption{{font-size:14px;line-height:1.4}}</style></head><body>\n\
         <h1>afrohair gallery</h1><p>{n} presets at {width}×{height} on {dev} ({drv}), {total:.1} s in all.</p>\n{cards}</body></html>\n",
        w = width.min(480),
        n = presets::PRESETS.len(),
        dev = html_escape(&gpu.info.name),
        drv = html_escape(&gpu.info.driver),
        total = started.elapsed().as_secs_f64(),
    );
    afrohair::output::write_atomic(&out.join("index.html"), html.as_bytes())?;
    log::info!(
        "gallery of {} presets in {} ({:.1} s)",
        presets::PRESETS.len(),
        out.join("index.html").display(),
        started.elapsed().as_secs_f64()
    );
    drop(renderer);
    validation_result(&gpu)
}

fn devices() -> Result<()> {
    let list = gpu::list_devices()?;
    if list.is_empty() {
        println!("no Vulkan devices (run tools/bootstrap to install lavapipe)");
    }
    let best = gpu::select::choose(&list, None).ok();
    for d in &list {
        println!(
            "[{}] {} | {} | {} | Vulkan {}.{}.{} | {}{}",
            d.index,
            d.name,
            d.type_name(),
            d.driver,
            ash::vk::api_version_major(d.api_version),
            ash::vk::api_version_minor(d.api_version),
            ash::vk::api_version_patch(d.api_version),
            d.unusable
                .as_deref()
                .map_or("usable".to_string(), |w| format!("unusable: {w}")),
            if best == Some(d.index) {
                " (default)"
            } else {
                ""
            }
        );
    }
    Ok(())
}

/// Messages on standard error: afrohair's own at info (or as -v/-q say), other crates'
/// warnings only, unless RUST_LOG says otherwise.
fn init_logging(verbose: u8, quiet: bool) {
    use log::LevelFilter;
    let ours = match (quiet, verbose) {
        (true, _) => LevelFilter::Warn,
        (false, 0) => LevelFilter::Info,
        (false, 1) => LevelFilter::Debug,
        (false, _) => LevelFilter::Trace,
    };
    let others = if verbose >= 2 {
        LevelFilter::Debug
    } else {
        LevelFilter::Warn
    };
    env_logger::Builder::new()
        .filter_level(others)
        .filter_module("afrohair", ours)
        .filter_module("vulkan", ours.max(LevelFilter::Warn))
        .parse_default_env()
        .format(|f, record| {
            use std::io::Write;
            let target = record.target();
            match record.level() {
                log::Level::Info => writeln!(f, "afrohair: {}", record.args()),
                log::Level::Warn if target == "vulkan" => {
                    writeln!(f, "[vulkan warning] {}", record.args())
                }
                log::Level::Error if target == "vulkan" => {
                    writeln!(f, "[vulkan error] {}", record.args())
                }
                level => writeln!(
                    f,
                    "afrohair {}: {} ({target})",
                    level.as_str().to_lowercase(),
                    record.args()
                ),
            }
        })
        .init();
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    init_logging(cli.verbose, cli.quiet);
    let result = match cli.command {
        Command::Render(a) => render(cli.device, a),
        Command::Devices => devices(),
        Command::View(a) => view(cli.device, a),
        Command::Bench(a) => bench(cli.device, a),
        Command::Gallery { out, width, height } => gallery(cli.device, out, width, height),
        Command::Textures { source, out } => textures(cli.device, &source, out),
        Command::Export { source, out } => export(cli.device, &source, out),
        Command::Presets { show: Some(name) } => presets::preset(&name).map(|s| {
            print!("{}", style::print::to_toml(&s));
        }),
        Command::Presets { show: None } => {
            for presets::Preset {
                name,
                figure,
                about,
                ..
            } in presets::PRESETS
            {
                let tag = if figure.is_empty() {
                    String::new()
                } else {
                    format!(" [{figure}]")
                };
                println!("{name:<20} {about}{tag}");
            }
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
