//! `afrohair render`: one hairstyle offscreen to a PNG.

use super::common::{check_size, count, named, open_gpu, validation_result};
use afrohair::error::{Error, Result};
use afrohair::model::curly::CurlyParams;
use afrohair::model::heads::HeadChoice;
use afrohair::render::forms::straight::PointMove;
use afrohair::render::forms::straight::StraightHair;
use afrohair::render::scene;
use afrohair::render::scene::keys::Key;
use afrohair::render::scene::{IlluminationMode, Light};
use afrohair::render::{Camera, RenderSettings, Renderer};
use afrohair::style;
use afrohair::style::values::{parse_light, parse_move, parse_vec3};
use glam::Vec3;
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub(crate) struct RenderArgs {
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
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    yaw: Option<f32>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    pitch: Option<f32>,
    // Help from the scene's keys (see KEYED_FLAGS).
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
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long)]
    ka: Option<f64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long)]
    kd: Option<f64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long)]
    ks: Option<f64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long = "phong-n")]
    phong_n: Option<f64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long = "excess-k")]
    excess_k: Option<f64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long)]
    rho_reflect: Option<f64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long)]
    rho_transmit: Option<f64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    strands: Option<i64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    control_hairs: Option<i64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    length_cm: Option<f32>,
    /// Hair shadows: opacity shadow maps (default), a classic 2048² shadow map with PCF
    /// (the paper's), deep opacity maps, or none.
    #[arg(long, value_parser = named::<scene::ShadowMode>())]
    shadows: Option<scene::ShadowMode>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    shadow_lights: Option<i64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    osm_slices: Option<i64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    osm_resolution: Option<i64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    shells: Option<i64>,
    // Help from the scene's keys (see KEYED_FLAGS).
    #[arg(long, allow_hyphen_values = true)]
    density: Option<f32>,
    // Help from the scene's keys (see KEYED_FLAGS).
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

/// The flags that set a style key: their help is the key's meaning and range from
/// the scene's keys, after a prefix naming the form, and before a note.
pub(crate) const KEYED_FLAGS: &[(&str, Key, &str, &str)] = {
    use afrohair::render::forms::{curly::keys as curly, straight::keys as straight};
    use afrohair::render::scene::keys::{camera, illumination as il, shadows};
    &[
        (
            "yaw",
            camera::yaw,
            "Camera yaw: ",
            " 90 is the head's left side.",
        ),
        ("pitch", camera::pitch, "Camera pitch: ", ""),
        ("distance", camera::distance, "Camera: ", ""),
        ("ka", il::ka, "Combined model: ", " ka."),
        ("kd", il::kd, "Combined model: ", " kd."),
        ("ks", il::ks, "Combined model: ", " ks."),
        ("phong_n", il::n, "Combined model: ", " n."),
        (
            "excess_k",
            il::k,
            "Combined model: ",
            " Banks' k; the paper's is 4.7635.",
        ),
        (
            "rho_reflect",
            il::rho_reflect,
            "Combined model: ",
            " Black hair: 1.",
        ),
        (
            "rho_transmit",
            il::rho_transmit,
            "Combined model: ",
            " Black hair: 0.",
        ),
        (
            "strands",
            straight::strands,
            "Straight hair: ",
            " Paper: 2720 = 68 × 40.",
        ),
        (
            "control_hairs",
            straight::control_hairs,
            "Straight hair: ",
            " Paper: 68.",
        ),
        (
            "length_cm",
            straight::length_cm,
            "Straight hair: ",
            " In centimetres.",
        ),
        (
            "shadow_lights",
            shadows::lights,
            "Shadows: ",
            " Default 1: the key light.",
        ),
        ("osm_slices", shadows::slices, "Shadows: ", " Default 16."),
        (
            "osm_resolution",
            shadows::resolution,
            "Shadows: ",
            " Default 1024.",
        ),
        ("shells", curly::shells, "Curly hair: ", ""),
        (
            "density",
            curly::density,
            "Curly hair: ",
            " African scalps: 190 ± 40.",
        ),
        (
            "height_mm",
            curly::height_mm,
            "Curly hair: ",
            " In millimetres.",
        ),
    ]
};

/// `render`'s command with the help of [`KEYED_FLAGS`] filled in.
pub(crate) fn keyed_help(render: clap::Command) -> clap::Command {
    KEYED_FLAGS
        .iter()
        .fold(render, |c, (id, key, prefix, note)| {
            c.mut_arg(*id, |a| a.help(format!("{prefix}{}{note}", key.help())))
        })
}

pub(crate) fn render(
    device: Option<String>,
    head: Option<HeadChoice>,
    a: RenderArgs,
) -> Result<()> {
    let started = Instant::now();
    let style = super::common::with_head(styled(&a)?, head);
    let out = output_path(&a, &style)?;
    draw(device, &style, &out, (a.width, a.height), started)
}

/// The style the arguments name, with every override applied and checked.
fn styled(a: &RenderArgs) -> Result<scene::Scene> {
    let mut style = match &a.style_file {
        Some(path) => style::file::load(path)?,
        None => style::preset(&a.style)?,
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
    apply_look(&mut style, a)?;
    apply_hair(&mut style, a)?;
    check_size(a.width, a.height)?;
    style.validate()?;
    Ok(style)
}

/// The illumination and colour overrides.
fn apply_look(style: &mut scene::Scene, a: &RenderArgs) -> Result<()> {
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
    Ok(())
}

/// The strand and shell overrides, refused for a style without that form of hair.
fn apply_hair(style: &mut scene::Scene, a: &RenderArgs) -> Result<()> {
    let wants_hair = a.strands.is_some() || a.control_hairs.is_some() || a.length_cm.is_some();
    if wants_hair || !a.delete.is_empty() || !a.moves.is_empty() {
        let Some(hair) = style.first_mut::<StraightHair>() else {
            return Err(Error::Input(format!(
                "style '{}' has no straightened hair, so strand options do not apply",
                style.name
            )));
        };
        if let Some(n) = a.strands {
            hair.strands = count("strands", n, afrohair::render::forms::straight::MAX_STRANDS)?;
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
        let Some(c) = style.first_mut::<CurlyParams>() else {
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
    Ok(())
}

/// Where the PNG goes, checked before any GPU work.
fn output_path(a: &RenderArgs, style: &scene::Scene) -> Result<PathBuf> {
    // The default name is the style's: its `name` key, else the style file's stem, else
    // the preset's name.
    let out = a.out.clone().unwrap_or_else(|| {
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

    Ok(out)
}

/// Prepares, renders and writes `style`, reporting the scene and the timings.
fn draw(
    device: Option<String>,
    style: &scene::Scene,
    out: &std::path::Path,
    (width, height): (u32, u32),
    started: Instant,
) -> Result<()> {
    let gpu = open_gpu(device)?;
    let mut renderer = Renderer::new(&gpu)?;
    log::info!("preparing '{}' ...", style.name);
    let t = Instant::now();
    let scene = renderer.prepare(style)?;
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
        width,
        height,
        camera: style.camera,
        regenerate: false,
        detail: afrohair::render::Detail::FULL,
        light_height: height,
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
    let written = afrohair::output::write_png(out, &rendered.image)?;
    log::info!(
        "wrote {written} ({}x{}) in {:.1} s",
        width,
        height,
        started.elapsed().as_secs_f64()
    );
    drop(scene);
    drop(renderer);
    validation_result(&gpu)
}
