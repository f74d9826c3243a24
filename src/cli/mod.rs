//! The `afrohair` command line: one file per command, over the library's API.

use bench::BenchArgs;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use common::StyleSource;
use render::RenderArgs;
use std::path::PathBuf;
use std::process::ExitCode;
use view::ViewArgs;

mod bench;
mod common;
mod devices;
mod export;
use export::ExportFormat;
mod gallery;
mod presets;
mod render;
mod textures;
mod view;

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
VK_ERROR_DEVICE_LOST\n  \
AFROHAIR_DRAW_HIDDEN_SHELLS=1   testing: draw curly hair's shells under opaque hair too (the \
image must not change)\n  \
AFROHAIR_FINE_SHELL_GRID=1      testing: draw curly hair's shells over the fine grid in \
every view (a view takes the coarsest whose cells look at most 16 px)\n\n\
Exit codes:\n  0 success   1 a file or the machine failed   2 bad input (the message names \
the file, line and key)\n  3 no usable Vulkan device or display   4 validation errors or \
hazards\n  5 the GPU was lost (VK_ERROR_DEVICE_LOST)   6 out of GPU memory"
)]
pub(crate) struct Cli {
    /// Device index or name substring (see `afrohair devices`); default: the best-scored device.
    #[arg(long, global = true, env = "AFROHAIR_DEVICE")]
    device: Option<String>,
    /// More messages on standard error: -v adds debug detail, -vv everything (also from
    /// the Vulkan allocator and the window system). RUST_LOG overrides both.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    verbose: u8,
    /// The head every style is drawn on: `female` or `male` (built-in busts) or
    /// `procedural` (the mannequin); default: the style's own (`[head] model`).
    #[arg(long, global = true, value_parser = common::named::<afrohair::model::heads::HeadChoice>())]
    head: Option<afrohair::model::heads::HeadChoice>,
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
    /// Export a hairstyle for other tools, in metres with +y up and +z towards the face:
    /// every mesh (head, braids and twists, parted-hair caps, accessories, curly hair's
    /// shells with their opacity textures) as glTF binary with materials and nodes named by
    /// layer (meshes.glb), and every strand, read back from the GPU, as Cem Yuksel's .hair
    /// (strands.hair). `--format usd` adds USD (strands as BasisCurves), `--format obj`
    /// OBJ; tools/blender/import_afrohair.py loads a folder into Blender. See
    /// docs/INTERCHANGE.md for which tool reads which file.
    Export {
        /// The style (default: the `straight` preset).
        #[command(flatten)]
        source: StyleSource,
        /// Folder to write into (created if missing).
        #[arg(long)]
        out: PathBuf,
        /// Formats to write, comma-separated or repeated: glb (meshes), hair (strands), usd
        /// (strands and meshes, hair.usda), obj (strands as line segments and meshes), or all.
        #[arg(long, value_delimiter = ',', default_values_t = vec![ExportFormat::Glb, ExportFormat::Hair])]
        format: Vec<ExportFormat>,
    },
}

/// Parses the command line, runs the command, and turns its error into the exit code.
pub fn run() -> ExitCode {
    let command = Cli::command().mut_subcommand("render", render::keyed_help);
    let cli = Cli::from_arg_matches(&command.get_matches()).unwrap_or_else(|e| e.exit());
    common::init_logging(cli.verbose, cli.quiet);
    let result = match cli.command {
        Command::Render(a) => render::render(cli.device, cli.head, a),
        Command::Devices => devices::devices(),
        Command::View(a) => view::view(cli.device, cli.head, a),
        Command::Bench(a) => bench::bench(cli.device, cli.head, a),
        Command::Gallery { out, width, height } => {
            gallery::gallery(cli.device, cli.head, out, width, height)
        }
        Command::Textures { source, out } => {
            textures::textures(cli.device, &source.with_head(cli.head), out)
        }
        Command::Export {
            source,
            out,
            format,
        } => export::export(cli.device, &source.with_head(cli.head), out, &format),
        Command::Presets { show } => presets::presets(show),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
