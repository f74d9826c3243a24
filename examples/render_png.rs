//! Renders a preset to a PNG with the library alone (no CLI):
//! `cargo run --example render_png -- afro afro.png`.

use afrohair::gpu::{GpuOptions, GpuShared};
use afrohair::render::{RenderSettings, Renderer};

fn main() -> afrohair::Result<()> {
    let mut args = std::env::args().skip(1);
    let name = args.next().unwrap_or_else(|| "straight".into());
    let out = args.next().unwrap_or_else(|| format!("{name}.png"));
    let gpu = GpuShared::new(&GpuOptions::from_env())?;
    let mut renderer = Renderer::new(&gpu)?;
    let style = afrohair::style::preset(&name)?;
    let scene = renderer.prepare(&style)?;
    let frame = renderer.render(&scene, &RenderSettings::new(960, 540, style.camera))?;
    afrohair::output::write_png(out.as_ref(), &frame.image)?;
    Ok(())
}
