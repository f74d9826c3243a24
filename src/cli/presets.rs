//! `afrohair presets`: the built-in hairstyles, or one as a complete style file.

use afrohair::error::Result;
use afrohair::style::{
    self,
    presets::{self, Preset},
};

/// Lists the presets with their paper figures, or prints preset `show` as TOML.
pub(crate) fn presets(show: Option<String>) -> Result<()> {
    if let Some(name) = show {
        print!("{}", style::print::to_toml(&style::preset(&name)?));
        return Ok(());
    }
    for Preset {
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
