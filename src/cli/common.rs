//! What the commands share: the style they work on, the GPU context, validation, and
//! the checks of counts and sizes.

use afrohair::error::{Error, Result};
use afrohair::gpu::{GpuOptions, GpuShared};
use afrohair::model::heads::HeadChoice;
use afrohair::model::names::Named;
use afrohair::render::scene;
use afrohair::style;
use std::path::PathBuf;

/// Which style a command works on: a preset or a style file, and a seed.
#[derive(clap::Args)]
pub(crate) struct StyleSource {
    /// Preset hairstyle (`afrohair presets`).
    #[arg(long, conflicts_with = "style_file")]
    style: Option<String>,
    /// A TOML hairstyle file instead of a preset.
    #[arg(long)]
    style_file: Option<PathBuf>,
    /// Seed of all random variation.
    #[arg(long)]
    seed: Option<u32>,
    /// The head, from the global `--head`.
    #[arg(skip)]
    head: Option<HeadChoice>,
}

impl StyleSource {
    /// The style file if given, else the preset (`default` when none is named), with the
    /// seed if given.
    pub(crate) fn load(&self, default: &str) -> Result<scene::Scene> {
        let mut style = match &self.style_file {
            Some(path) => style::file::load(path)?,
            None => style::preset(self.style.as_deref().unwrap_or(default))?,
        };
        if let Some(s) = self.seed {
            style.seed = s;
        }
        Ok(with_head(style, self.head))
    }

    /// The same source, drawn on `head` where given.
    pub(crate) fn with_head(self, head: Option<HeadChoice>) -> StyleSource {
        StyleSource { head, ..self }
    }
}

/// `style` drawn on `head`, where one is given (`--head`).
pub(crate) fn with_head(mut style: scene::Scene, head: Option<HeadChoice>) -> scene::Scene {
    if let Some(h) = head {
        style.set_head(h);
    }
    style
}

/// A parser for a [`Named`] enum of the library: its names, each with its help line.
pub(crate) fn named<T: Named + Send + Sync + Clone>(
) -> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(
        T::ALL
            .iter()
            .map(|(n, _, help)| PossibleValue::new(*n).help(*help)),
    )
    .map(|s| T::from_name(&s).expect("clap allowed only the names"))
}

/// The context for `--device` (or AFROHAIR_DEVICE), validation per AFROHAIR_VALIDATION.
pub(crate) fn open_gpu(device: Option<String>) -> Result<afrohair::gpu::Gpu> {
    open_context(device, false)
}

/// The context; `window` when it must present to a window (the viewer).
pub(crate) fn open_context(device: Option<String>, window: bool) -> Result<afrohair::gpu::Gpu> {
    GpuShared::new(&gpu_options(device, window))
}

/// The environment's context options, with `--device` and the window need applied.
pub(crate) fn gpu_options(device: Option<String>, window: bool) -> GpuOptions {
    let mut options = GpuOptions::from_env();
    options.device = device.or(options.device);
    options.window = window;
    options
}

/// A run fails if the validation layer reported anything (their messages are on stderr).
pub(crate) fn validation_result(gpu: &afrohair::gpu::Gpu) -> Result<()> {
    match gpu.validation_errors().len() {
        0 => Ok(()),
        n => Err(Error::Validation(n)),
    }
}

/// `--width` and `--height` within what the renderer accepts.
pub(crate) fn check_size(width: u32, height: u32) -> Result<()> {
    let max = afrohair::render::targets::MAX_SIDE;
    if width == 0 || height == 0 || width > max || height > max {
        return Err(Error::Input(format!(
            "--width and --height must be between 1 and {max}, got {width}x{height}"
        )));
    }
    Ok(())
}

pub(crate) fn count(flag: &str, v: i64, max: u32) -> Result<u32> {
    if v <= 0 || v > max as i64 {
        return Err(Error::Input(format!(
            "--{flag} must be between 1 and {max}, got {v}"
        )));
    }
    Ok(v as u32)
}

/// Messages on standard error: afrohair's own at info (or as -v/-q say), other crates'
/// warnings only, unless RUST_LOG says otherwise.
pub(crate) fn init_logging(verbose: u8, quiet: bool) {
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
