//! `afrohair textures`: a curly style's shell maps as PNGs.

use super::common::{open_gpu, validation_result, StyleSource};
use afrohair::error::{Error, Result};
use afrohair::model::curly::CurlyParams;
use afrohair::render::Renderer;
use std::path::PathBuf;

pub(crate) fn textures(device: Option<String>, source: &StyleSource, out: PathBuf) -> Result<()> {
    let style = source.load("curly")?;
    if style.first::<CurlyParams>().is_none() {
        return Err(Error::Input(format!(
            "style '{}' has no curly hair, so it has no shell textures",
            style.name
        )));
    }
    afrohair::output::create_dir(&out)?;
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
