//! Hairstyle files (TOML): every key optional, laid over a preset (`base`, default
//! "straight"). Errors name the file, line, column and key, and say what is allowed.

use super::diagnostics::{locate, suggest};
pub use super::scene_tables::named_hair_color;
use super::scene_tables::{apply_head, apply_view};
pub use super::tables::*;
use crate::error::{Error, Result};
use crate::render::forms::{self, FormTable, HairForm};
use crate::render::scene::table::BoundTable;
use crate::render::scene::{Hair, HairLayer, Region, Scene};
use std::path::Path;

impl StyleFile {
    /// Lays the file over its base preset. Also gives, per layer, the key path of the
    /// table that set it (`straight`, `layer[2].braids`), for error messages.
    fn apply(mut self) -> Result<(Scene, Vec<Option<String>>)> {
        let base = self.base.as_deref().unwrap_or("straight");
        let mut style = super::preset(base).map_err(|e| Error::Input(format!("base: {e}")))?;
        if let Some(n) = self.name.take() {
            style.name = n;
        }
        if let Some(s) = self.seed {
            style.seed = s;
        }
        if let Some(h) = self.head.take() {
            apply_head(h, &mut style)?;
        }
        apply_view(&mut self, &mut style)?;
        let mut paths: Vec<Option<String>> = vec![None; style.layers.len()];
        apply_forms(&mut self, &mut style, &mut paths)?;
        for (k, l) in self
            .layer
            .take()
            .unwrap_or_default()
            .into_iter()
            .enumerate()
        {
            let (layer, path) = layer_from(k, l)?;
            style.layers.push(layer);
            paths.push(Some(path));
        }
        Ok((style, paths))
    }
}

/// "a, b, c or d".
fn one_of(names: &[&str]) -> String {
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => names.join(""),
    }
}

/// Reading each form's tables, from the forms' list.
macro_rules! read_forms {
    ($($name:ident: $variant:ident($ty:ty),)*) => {
        /// Lays each top-level form table (`[curly]`) over the first layer of its form, or
        /// adds a whole-scalp layer where the base has none.
        fn apply_forms(f: &mut StyleFile, style: &mut Scene, paths: &mut Vec<Option<String>>) -> Result<()> {
            $(
                if let Some(mut t) = f.$name.take() {
                    let name = <$ty as HairForm>::NAME;
                    let region = t.take_region();
                    set_top(style, paths, name, region, |h| {
                        let base = h.as_ref().and_then(|h| h.get::<$ty>());
                        Ok(Hair::from(t.read(base, name)?))
                    })?;
                }
            )*
            Ok(())
        }

        /// `[[layer]]` number `k`: its layer, and the key path of its form's table.
        fn layer_from(k: usize, mut l: LayerTable) -> Result<(HairLayer, String)> {
            let given = [$(l.$name.is_some()),*].iter().filter(|&&g| g).count();
            if given != 1 {
                let tables = [$(concat!("[layer.", stringify!($name), "]")),*];
                return Err(Error::Input(format!(
                    "layer[{k}]: a layer holds exactly one of {}, got {given}",
                    one_of(&tables)
                )));
            }
            $(
                if let Some(mut t) = l.$name.take() {
                    let region = t.take_region();
                    let p = format!("layer[{k}].{}", <$ty as HairForm>::NAME);
                    let hair = Hair::from(t.read(None, &p)?);
                    let layer = HairLayer {
                        name: l.name.take().unwrap_or_else(|| hair.form().to_string()),
                        region: region.map_or(Region::ALL, |r| region_from(r, Region::ALL)),
                        hair,
                    };
                    return Ok((layer, p));
                }
            )*
            unreachable!("exactly one form was checked above")
        }
    };
}

forms::each_form!(read_forms);

/// Lays a top-level form table over the first layer of its form, or adds a whole-scalp
/// layer when the base has none.
fn set_top(
    style: &mut Scene,
    paths: &mut Vec<Option<String>>,
    form: &str,
    region: Option<RegionTable>,
    make: impl FnOnce(Option<Hair>) -> Result<Hair>,
) -> Result<()> {
    let i = match style.layers.iter().position(|l| l.hair.form() == form) {
        Some(i) => {
            let old = style.layers[i].hair.clone();
            style.layers[i].hair = make(Some(old))?;
            i
        }
        None => {
            style.layers.push(HairLayer::new(make(None)?));
            paths.push(None);
            style.layers.len() - 1
        }
    };
    if let Some(r) = region {
        style.layers[i].region = region_from(r, style.layers[i].region);
    }
    paths[i] = Some(form.to_string());
    Ok(())
}

/// A region from its table, over `base`.
fn region_from(t: RegionTable, mut base: Region) -> Region {
    t.lay_over(&mut base);
    base
}

/// Parses and validates a style from TOML text; `origin` names it in messages.
pub fn parse(text: &str, origin: &str) -> Result<Scene> {
    parse_named(text, origin).map(|(style, _)| style)
}

/// [`parse`], and whether the file has a `name` key.
fn parse_named(text: &str, origin: &str) -> Result<(Scene, bool)> {
    let file: StyleFile = toml::from_str(text).map_err(|e| {
        let message = e.message().to_string();
        let place = e
            .span()
            .map(|s| {
                let line = text[..s.start].matches('\n').count() + 1;
                let col = s.start - text[..s.start].rfind('\n').map_or(0, |i| i + 1) + 1;
                format!("{origin}:{line}:{col}")
            })
            .unwrap_or_else(|| origin.to_string());
        let hint = suggest(&message)
            .map(|h| format!(" ({h})"))
            .unwrap_or_default();
        Error::Input(format!("{place}: {message}{hint}"))
    })?;
    let with_place = |e: Error| match e {
        Error::Input(m) => {
            let key = m.split([':', ' ']).next().unwrap_or("");
            match locate(text, key) {
                Some((line, col)) => Error::Input(format!("{origin}:{line}:{col}: {m}")),
                None => Error::Input(format!("{origin}: {m}")),
            }
        }
        other => other,
    };
    let named = file.name.is_some();
    let (style, paths) = file.apply().map_err(with_place)?;
    style
        .validate_with(|i, form| paths[i].clone().unwrap_or_else(|| form.to_string()))
        .map_err(with_place)?;
    Ok((style, named))
}

/// Reads, parses and validates a style file.
pub fn load(path: &Path) -> Result<Scene> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        action: "read",
        path: path.to_path_buf(),
        source,
    })?;
    let (mut style, named) = parse_named(&text, &path.display().to_string())?;
    // Imported hair files and head meshes are found next to the style file.
    let dir = path.parent().unwrap_or(Path::new(""));
    if let Some(m) = &mut style.head_mesh {
        let obj = match &mut m.obj {
            crate::model::obj_head::ObjSource::File(p) => Some(p),
            crate::model::obj_head::ObjSource::Builtin(_) => None,
        };
        for p in obj.into_iter().chain(m.mask.as_mut()) {
            if p.is_relative() {
                *p = dir.join(&*p);
            }
        }
    }
    for l in &mut style.layers {
        for file in l.hair.as_form_mut().files_mut() {
            if file.is_relative() {
                *file = dir.join(&*file);
            }
        }
    }
    // Without a `name` key the style is named after its file, not after its base preset.
    if !named || style.name.is_empty() {
        style.name = path
            .file_stem()
            .map_or(style.name.clone(), |s| s.to_string_lossy().into_owned());
    }
    Ok(style)
}
