//! `afrohair export`: the meshes and strands for other tools.

use super::common::{open_gpu, validation_result, StyleSource};
use afrohair::error::Result;
use afrohair::interchange::export::Format;
use afrohair::render::Renderer;
use std::path::PathBuf;

/// A `--format` value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum ExportFormat {
    /// glTF 2.0 binary: every mesh, with materials (meshes.glb).
    Glb,
    /// Cem Yuksel's .hair: every strand (strands.hair).
    Hair,
    /// USD text: strands as BasisCurves with widths, meshes and materials (hair.usda).
    Usd,
    /// Wavefront OBJ: strands as line segments, meshes (strands.obj, head.obj, ...).
    Obj,
    /// Every format above.
    All,
}

impl std::fmt::Display for ExportFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use clap::ValueEnum;
        let v = self.to_possible_value().expect("no skipped values");
        f.write_str(v.get_name())
    }
}

pub(crate) fn export(
    device: Option<String>,
    source: &StyleSource,
    out: PathBuf,
    formats: &[ExportFormat],
) -> Result<()> {
    let mut wanted: Vec<Format> = formats
        .iter()
        .flat_map(|f| match f {
            ExportFormat::Glb => &[Format::Glb][..],
            ExportFormat::Hair => &[Format::Hair],
            ExportFormat::Usd => &[Format::Usd],
            ExportFormat::Obj => &[Format::Obj],
            ExportFormat::All => Format::ALL,
        })
        .copied()
        .collect();
    wanted.sort();
    wanted.dedup();
    let style = source.load("straight")?;
    let gpu = open_gpu(device)?;
    let renderer = Renderer::new(&gpu)?;
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {elapsed_precise} export: {msg}")
            .expect("a valid template"),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    bar.set_message(format!("preparing '{}'", style.name));
    let scene = renderer.prepare(&style)?;
    let written =
        afrohair::interchange::export::export(&renderer, &scene, &out, &wanted, &mut |step| {
            bar.set_message(step.to_string())
        });
    bar.finish_and_clear();
    for (path, what) in &written? {
        let size: u64 = match std::fs::read_dir(path) {
            Ok(entries) => entries
                .filter_map(|e| e.ok()?.metadata().ok())
                .map(|m| m.len())
                .sum(),
            Err(_) => std::fs::metadata(path).map_or(0, |m| m.len()),
        };
        log::info!(
            "wrote {} ({what}, {:.1} MB)",
            path.display(),
            size as f64 / 1e6
        );
    }
    drop(scene);
    drop(renderer);
    validation_result(&gpu)
}
