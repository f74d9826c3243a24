//! `afrohair export`: the geometry for other tools.

use super::common::{open_gpu, validation_result, StyleSource};
use afrohair::error::Result;
use afrohair::render::Renderer;
use std::path::PathBuf;

pub(crate) fn export(device: Option<String>, source: &StyleSource, out: PathBuf) -> Result<()> {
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
