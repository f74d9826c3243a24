//! The native viewer: a winit window showing a hairstyle, with orbit controls, layer and
//! mode toggles, live GPU timings in the title bar, and hot reload of the style file and of
//! `glsl/`. A scripted mode renders a fixed number of frames through the real swapchain.

mod frame;
mod input;
mod present;
pub mod quality;
mod title;
mod watch;

use crate::error::{Error, Result};
use crate::gpu::{Gpu, GpuOptions, GpuShared};
use crate::model::curly::ShellShading;
use crate::render::scene::{IlluminationMode, Scene, ShadowMode};
use crate::render::{Camera, PreparedScene, Renderer};
use crate::style::{self, presets};
use ash::vk;
use glam::Vec3;
use present::Presenter;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;
use watch::Watcher;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowId};

/// The controls, as `--help` and the `H` key show them.
pub const CONTROLS: &str = "\
Controls:
  left drag      orbit the camera        right drag   pan
  wheel          zoom                    R            reset the camera
  arrow keys     move the key light      Tab / S-Tab  next / previous preset
  1 … 9          toggle hair layer 1 … 9 (the style's layers, in order)
  I              cycle illumination (hair, Kajiya-Kay, Lambert/Phong = Fig. 6a-b, unlit)
  U              cycle shell shading (Fig. 7a unlit, 7b self-shadow, 7c full)
  M              cycle shadow mode (osm, deep-opacity, shadow-map, none)
  + / -          more / fewer shells     ] / [        denser / sparser curls
  P              screenshot to afrohair-view-N.png   V  vsync on / off
  H              help in the title bar   Esc / Q      quit";

/// What to show and how.
#[derive(Debug, Clone)]
pub struct ViewOptions {
    /// A preset name, shown first (Tab cycles through the others).
    pub preset: Option<String>,
    /// A style file, watched for changes.
    pub style_file: Option<PathBuf>,
    /// Window size in pixels.
    pub size: (u32, u32),
    /// FIFO presentation.
    pub vsync: bool,
    /// Scripted: render this many frames, then exit.
    pub frames: Option<u64>,
    /// Scripted: save the last frame here.
    pub screenshot: Option<PathBuf>,
    /// Scripted: degrees of yaw added per frame.
    pub orbit: f32,
    /// Scripted: reload the style and shaders every this many frames (soak tests).
    pub reload_every: Option<u64>,
    /// Shader sources watched for hot reload.
    pub glsl_dir: PathBuf,
    /// How the context was made, to make a new one when the device is lost.
    pub gpu: GpuOptions,
    /// Draw every style on this head instead of its own.
    pub head: Option<crate::model::heads::HeadChoice>,
    /// Frames a second to hold while the view moves (None: 10 on CPU devices, 60 on GPUs).
    pub target_fps: Option<f64>,
}

/// What a run measured, for soak reports.
#[derive(Debug, Clone, Default)]
pub struct ViewReport {
    /// Frames presented.
    pub frames: u64,
    /// Reloads done.
    pub reloads: u64,
    /// GPU bytes allocated after the first frame and after the last.
    pub gpu_bytes: (u64, u64),
    /// Resident set size (bytes) after the first frame and after the last.
    pub rss: (u64, u64),
    /// Resident set size after frame 10, or the last if fewer (the device memory touched,
    /// every shader built), and the most seen after any frame.
    pub rss_warm_peak: (u64, u64),
    /// GPU bytes still allocated once everything was dropped.
    pub gpu_bytes_at_exit: u64,
    /// Times the device was lost and a new context taken, the view kept.
    pub device_losses: u64,
    /// Validation errors recorded by the contexts made after a loss (the first context's
    /// are the caller's to read).
    pub later_validation_errors: usize,
    /// Wall time.
    pub seconds: f64,
    /// Seconds from the first frame presented to the last (the steady frame rate's span,
    /// without start-up).
    pub frame_seconds: f64,
    /// The quality rung most moving frames were drawn at (0: full quality).
    pub settled_level: usize,
    /// Scripted runs with a screenshot: seconds from the view coming to rest to the
    /// full-quality frame, and the frames it took.
    pub refine: Option<(f64, u64)>,
}

/// Opens the window and runs until it closes (or the scripted frames are done).
pub fn run(gpu: &Gpu, options: ViewOptions) -> Result<ViewReport> {
    // The style first: a bad preset or file is reported as such, display or not.
    let mut app = App::new(gpu, options)?;
    let event_loop = EventLoop::new().map_err(|e| Error::NoWindow(e.to_string()))?;
    event_loop.set_control_flow(ControlFlow::Poll);
    event_loop
        .run_app(&mut app)
        .map_err(|e| Error::NoWindow(format!("the event loop failed: {e}")))?;
    if let Some(e) = app.fatal.take() {
        return Err(e);
    }
    let mut report = std::mem::take(&mut app.report);
    report.seconds = app.started.elapsed().as_secs_f64();
    if app.options.frames.is_some() && !app.stats.title.is_empty() {
        // The last title: the frame rate and per-pass GPU times of the last half second.
        log::info!("last title: {}", app.stats.title);
    }
    let current = app.gpu.clone();
    drop(app);
    report.gpu_bytes_at_exit = gpu.allocated_bytes() + current.allocated_bytes();
    if !Arc::ptr_eq(gpu, &current) {
        report.later_validation_errors = current.validation_errors().len();
    }
    Ok(report)
}

/// Hair layers switched off, by index into the style's layers.
#[derive(Debug, Clone, Default)]
struct Layers {
    hidden: Vec<usize>,
}

/// What the user changed on top of the style.
#[derive(Debug, Clone, Copy, Default)]
struct Tweaks {
    illumination: Option<IlluminationMode>,
    shell_shading: Option<ShellShading>,
    shadows: Option<ShadowMode>,
    shells: Option<u32>,
    density_scale: f32,
    light: Option<Vec3>,
}

struct App {
    gpu: Gpu,
    options: ViewOptions,
    window: Option<Arc<Window>>,
    presenter: Option<Presenter>,
    renderer: Renderer,
    /// One-sample pipelines for the coarser rungs (`None` where the device has no MSAA,
    /// and `renderer` is one-sample already).
    fast: Option<Renderer>,
    governor: quality::Governor,
    /// The camera of the last frame presented, to tell a moving view from a resting one.
    shown_camera: Option<Camera>,
    /// Scripted frames done: the view rests and refines for the screenshot, since this.
    settling: Option<Instant>,
    /// The style as loaded, the one shown (with layers and tweaks), and its GPU scene.
    base: Scene,
    shown: Option<(Scene, PreparedScene)>,
    preset_index: usize,
    layers: Layers,
    tweaks: Tweaks,
    camera: Camera,
    drag: Option<(MouseButton, (f64, f64))>,
    cursor: (f64, f64),
    watcher: Watcher,
    error: Option<String>,
    help: bool,
    screenshots: u32,
    pending_screenshot: bool,
    modifiers: winit::keyboard::ModifiersState,
    stats: Stats,
    report: ViewReport,
    fatal: Option<Error>,
    started: Instant,
    first_frame: Option<Instant>,
}

/// Timings gathered between title updates.
#[derive(Default)]
struct Stats {
    since: Option<Instant>,
    frames: u32,
    passes: Vec<(String, f64)>,
    cpu_ms: f64,
    title: String,
    /// The quality rung of the last frame.
    level: usize,
}

fn load_style(options: &ViewOptions, preset_index: usize) -> Result<Scene> {
    let mut style = match &options.style_file {
        Some(f) if preset_index == usize::MAX => crate::style::file::load(f),
        _ => style::preset(presets::PRESETS[preset_index % presets::PRESETS.len()].name),
    }?;
    if let Some(h) = options.head {
        style.set_head(h);
    }
    Ok(style)
}

impl App {
    fn new(gpu: &Gpu, options: ViewOptions) -> Result<App> {
        let preset_index = match (&options.style_file, &options.preset) {
            (Some(_), _) => usize::MAX,
            (None, Some(name)) => presets::PRESETS
                .iter()
                .position(|p| p.name == name)
                .ok_or_else(|| {
                    Error::Input(format!(
                        "unknown preset '{name}'; `afrohair presets` lists them"
                    ))
                })?,
            (None, None) => 0,
        };
        let base = load_style(&options, preset_index)?;
        start_from_sources(&options.glsl_dir);
        let mut watched = vec![options.glsl_dir.clone()];
        watched.extend(options.style_file.clone());
        let renderer = Renderer::new(gpu)?;
        let fast = one_sample(gpu, &renderer)?;
        let cpu = gpu.info.device_type == vk::PhysicalDeviceType::CPU;
        let fps = options.target_fps.unwrap_or(if cpu { 10.0 } else { 60.0 });
        // A CPU device starts at the coarsest rung and works up; a GPU at full quality.
        let start = if cpu { quality::COARSEST } else { 0 };
        Ok(App {
            gpu: gpu.clone(),
            renderer,
            fast,
            governor: quality::Governor::new(fps, start),
            shown_camera: None,
            settling: None,
            camera: base.camera,
            base,
            shown: None,
            preset_index,
            layers: Layers::default(),
            tweaks: Tweaks {
                density_scale: 1.0,
                ..Tweaks::default()
            },
            drag: None,
            cursor: (0.0, 0.0),
            watcher: Watcher::new(watched),
            error: None,
            help: false,
            screenshots: 0,
            pending_screenshot: false,
            modifiers: Default::default(),
            stats: Stats::default(),
            report: ViewReport::default(),
            fatal: None,
            started: Instant::now(),
            first_frame: None,
            window: None,
            presenter: None,
            options,
        })
    }

    /// The style with the layer switches and tweaks applied.
    fn effective_style(&self) -> Scene {
        let mut s = self.base.clone();
        let t = &self.tweaks;
        let mut index = 0;
        s.layers.retain(|_| {
            index += 1;
            !self.layers.hidden.contains(&(index - 1))
        });
        if let Some(m) = t.illumination {
            s.look.mode = m;
        }
        if let Some(m) = t.shadows {
            s.shadows.mode = m;
        }
        for c in s.layers.iter_mut().filter_map(|l| match &mut l.hair {
            crate::render::scene::Hair::Curly(c) => Some(c),
            _ => None,
        }) {
            if let Some(sh) = t.shell_shading {
                c.shading = sh;
            }
            if let Some(n) = t.shells {
                c.shells = n;
            }
            c.density *= t.density_scale;
        }
        if let (Some(l), Some(first)) = (t.light, s.look.lights.first_mut()) {
            first.direction = l;
            first.point = false;
        }
        s
    }

    /// Prepares the shown style if it changed (and says so); an invalid one keeps the last
    /// good scene.
    fn refresh_scene(&mut self) -> bool {
        let style = self.effective_style();
        if self.shown.as_ref().is_some_and(|(s, _)| *s == style) {
            return false;
        }
        match self.renderer.prepare(&style) {
            Ok(scene) => {
                self.shown = None;
                self.shown = Some((style, scene));
                self.error = None;
                true
            }
            Err(e) => {
                self.report_error(format!("{e}"));
                false
            }
        }
    }

    /// After a lost device: a new context, renderer and swapchain on the same window,
    /// with the style, camera, layers and tweaks kept. The title says so.
    fn recover(&mut self, lost: &Error) -> Result<()> {
        log::error!("{lost}");
        log::warn!("starting a new device context; the view, style and settings are kept");
        self.presenter = None;
        self.shown = None;
        let gpu = GpuShared::new(&self.options.gpu)?;
        self.renderer = Renderer::new(&gpu)?;
        self.fast = None;
        self.fast = one_sample(&gpu, &self.renderer)?;
        self.gpu = gpu;
        if let Some(window) = &self.window {
            let size = window.inner_size();
            self.presenter = Some(Presenter::new(
                &self.gpu,
                window,
                (size.width, size.height),
                self.options.vsync,
            )?);
        }
        self.report.device_losses += 1;
        Ok(())
    }

    fn report_error(&mut self, message: String) {
        if self.error.as_deref() != Some(message.as_str()) {
            log::error!("{message}");
        }
        self.error = Some(message);
    }

    /// Re-reads the style file and recompiles `glsl/`; failures keep the last good state.
    /// `shaders` lists the changed files under `glsl/`, or is empty to recompile them all.
    fn reload(&mut self, style: bool, shaders: Option<&[PathBuf]>) {
        self.report.reloads += 1;
        if style {
            match load_style(&self.options, self.preset_index) {
                Ok(s) => {
                    self.base = s;
                    self.error = None;
                }
                Err(e) => return self.report_error(format!("{e}")),
            }
        }
        if let Some(changed) = shaders {
            let started = Instant::now();
            let (asked, created) = crate::gpu::pipeline_counts();
            let changed = (!changed.is_empty()).then_some(changed);
            match crate::gpu::shaders::compile_tree(&self.options.glsl_dir, changed) {
                Ok(map) => {
                    let stages = map.len();
                    let renderers = crate::gpu::shaders::try_overrides(map, || {
                        let r = Renderer::new(&self.gpu)?;
                        Ok((one_sample(&self.gpu, &r)?, r))
                    });
                    match renderers {
                        Ok((fast, r)) => {
                            self.renderer = r;
                            self.fast = fast;
                            self.error = None;
                            // Compute shaders may have changed what the scene generates.
                            if let Some((_, scene)) = &self.shown {
                                scene.regenerate();
                            }
                            let (a, c) = crate::gpu::pipeline_counts();
                            log::info!(
                                "{stages} shader stage(s) recompiled, {} of {} pipelines rebuilt (the rest unchanged) in {:.0} ms; RSS {:.1} MB",
                                c - created,
                                a - asked,
                                started.elapsed().as_secs_f64() * 1000.0,
                                resident_bytes() as f64 / 1e6
                            );
                        }
                        Err(e) => self.report_error(format!("{e}")),
                    }
                }
                Err(e) => self.report_error(format!("shader error:\n{e}")),
            }
        }
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        let (w, h) = self.options.size;
        let attributes = Window::default_attributes()
            .with_title(format!("afrohair — {}", self.base.name))
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window = match event_loop.create_window(attributes) {
            Ok(w) => Arc::new(w),
            Err(e) => {
                self.fatal = Some(Error::NoWindow(e.to_string()));
                return event_loop.exit();
            }
        };
        let size = window.inner_size();
        match Presenter::new(
            &self.gpu,
            &window,
            (size.width, size.height),
            self.options.vsync,
        ) {
            Ok(p) => self.presenter = Some(p),
            Err(e) => {
                self.fatal = Some(e);
                return event_loop.exit();
            }
        }
        self.window = Some(window);
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                if let Some(p) = self.presenter.as_mut() {
                    if size.width > 0 && size.height > 0 {
                        if let Err(e) = p.rebuild((size.width, size.height)) {
                            self.fatal = Some(e);
                            event_loop.exit();
                        }
                    }
                }
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                let shift = self.modifiers.shift_key();
                self.key(event_loop, &event.logical_key, shift);
            }
            WindowEvent::ModifiersChanged(m) => self.modifiers = m.state(),
            WindowEvent::MouseInput { state, button, .. } => {
                self.drag = (state == ElementState::Pressed).then_some((button, self.cursor));
            }
            WindowEvent::CursorMoved { position, .. } => self.mouse_moved(position.x, position.y),
            WindowEvent::MouseWheel { delta, .. } => {
                let lines = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                self.camera.distance = (self.camera.distance * 0.9f32.powf(lines)).clamp(0.15, 5.0);
            }
            WindowEvent::RedrawRequested => {
                if let Some(changed) = self.watcher.poll() {
                    let glsl = &self.options.glsl_dir;
                    let (shaders, style): (Vec<PathBuf>, Vec<PathBuf>) =
                        changed.into_iter().partition(|p| p.starts_with(glsl));
                    let shaders = (!shaders.is_empty()).then_some(shaders);
                    self.reload(!style.is_empty(), shaders.as_deref());
                }
                let result = match self.frame(event_loop) {
                    Err(e) if e.is_device_lost() => self.recover(&e),
                    other => other,
                };
                if let Err(e) = result {
                    self.fatal = Some(e);
                    event_loop.exit();
                }
            }
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _event_loop: &ActiveEventLoop) {
        if let Some(w) = &self.window {
            w.request_redraw();
        }
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        // The swapchain and surface go while the window and its display connection still
        // exist: on Wayland the connection closes with the event loop.
        self.presenter = None;
        self.window = None;
    }
}

/// Starts from the shaders `glsl` holds now, compiled with glslc, rather than those built
/// into the binary: an edit made before launch shows at once, and reloads then rebuild only
/// the pipelines whose shaders change (glslc's SPIR-V differs from the built-in shaderc's,
/// so otherwise the first reload rebuilds them all). Without glslc, or with a broken
/// shader, the built-in shaders are used and the reason is printed.
fn start_from_sources(glsl: &std::path::Path) {
    if !glsl.is_dir() {
        return;
    }
    let started = Instant::now();
    match crate::gpu::shaders::compile_tree(glsl, None) {
        Ok(map) => {
            log::info!(
                "{} shader stage(s) compiled from {} in {:.0} ms",
                map.len(),
                glsl.display(),
                started.elapsed().as_secs_f64() * 1000.0
            );
            crate::gpu::shaders::set_overrides(map);
        }
        Err(e) => log::warn!("using the built-in shaders; {}:\n{e}", glsl.display()),
    }
}

/// The one-sample renderer of the coarser quality rungs, beside `full`; `None` where
/// `full` has one sample already (a device without MSAA).
fn one_sample(gpu: &Gpu, full: &Renderer) -> Result<Option<Renderer>> {
    (full.samples() != vk::SampleCountFlags::TYPE_1)
        .then(|| Renderer::with_samples(gpu, 1))
        .transpose()
}

/// This process's resident set size in bytes (Linux; 0 elsewhere).
pub fn resident_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| s.split_whitespace().nth(1)?.parse::<u64>().ok())
        .map_or(0, |pages| pages * 4096)
}
