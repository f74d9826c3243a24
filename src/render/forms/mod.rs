//! The forms of hair, a folder each. A form's folder holds its parameters (the type that
//! implements [`HairForm`]), its table in a style file (keys, parse, print and checks, from
//! one declaration), its layers on the GPU (which implement [`Form`]), its passes and their
//! pipelines, beside its shaders in `glsl/NAME/`.
//!
//! A new form is that folder and two lines here: its `mod`, and its line in
//! `each_form!`. Everything that goes through every form (the scene's [`Hair`], the style
//! file's tables, the pipelines, the profiler's scopes, validation, printing) is made from
//! that list.
//!
//! [`Hair`]: crate::render::scene::Hair

pub mod braids;
pub mod curly;
pub mod imported;
pub mod straight;

mod form;
pub mod pipelines;
pub mod strands;
mod strays;

pub use braids::BraidLayer;
pub use curly::{CoilLayer, ShellLayer};
pub use form::{draw_light_strands, draw_strands, Drawn, Form, Pass};
pub use straight::{StraightLayer, StraightModel};
pub use strays::Strays;

use crate::error::Result;
use crate::gpu::Gpu;
use crate::model::scalp::Scalp;
use crate::render::head_model::HeadModel;
use crate::render::scene::keys::RegionTable;
use crate::render::scene::region::Region;
use crate::render::scene::table::Key;
use glam::Vec2;
use std::path::PathBuf;
use std::sync::OnceLock;

/// Every form of hair, in the order a style file's tables are read and the profiler lists
/// their passes: its table's name, its variant of `Hair`, and its parameters' type (which
/// implements [`HairForm`]). Calls `$then!` with the list, to make what goes through every
/// form.
macro_rules! each_form {
    ($then:ident) => {
        $then! {
            straight: Straight($crate::render::forms::straight::StraightHair),
            curly: Curly($crate::model::curly::CurlyParams),
            braids: Braids($crate::render::forms::braids::BraidHair),
            imported: Imported($crate::render::forms::imported::ImportedHair),
        }
    };
}
pub(crate) use each_form;

/// The profiler scopes a form's layers record in: its generation passes, its opaque camera
/// passes, and the camera passes that blend (drawn after every opaque one).
#[derive(Debug, Clone, Copy)]
pub struct Scopes {
    /// Generation passes, in the order they run.
    pub generation: &'static [&'static str],
    /// Opaque camera passes.
    pub camera: &'static [&'static str],
    /// Camera passes that blend over what is drawn.
    pub blended: &'static [&'static str],
}

/// A form's table in a style file, every key optional: how it is read over a base, written
/// back and checked. Each form's `table.rs` declares it with `tables!` and implements this.
pub trait FormTable:
    Default + std::fmt::Debug + serde::Serialize + serde::de::DeserializeOwned
{
    /// The hair it describes.
    type Hair;
    /// Its numeric keys, in order (docs/STYLE_FORMAT.md, `--help`).
    const KEYS: &'static [Key];
    /// The table laid over `base` (`None`: the form's defaults); `path` names the table in
    /// messages (`layer[2].braids`).
    fn read(self, base: Option<&Self::Hair>, path: &str) -> Result<Self::Hair>;
    /// The table that reads back as `hair`, with the layer's `region`.
    fn write(hair: &Self::Hair, region: Option<RegionTable>) -> Self;
    /// Its `region`, taken out of it: where the layer grows.
    fn take_region(&mut self) -> Option<RegionTable>;
    /// Checks every value of `hair`, naming each `path.key` and what is allowed.
    fn validate(hair: &Self::Hair, path: &str) -> Result<()>;
}

/// A form of hair: its parameters (the type this is implemented for), its table in a style
/// file, and how a layer of it is made ready on the GPU.
pub trait HairForm: Clone + PartialEq + std::fmt::Debug + Send + Sync + 'static {
    /// Its name: its table in a style file (`[curly]`, `[layer.curly]`), and in messages.
    const NAME: &'static str;
    /// The heading of its keys' section in docs/STYLE_FORMAT.md.
    const HEADING: &'static str;
    /// The profiler scopes its layers record in.
    const SCOPES: Scopes;
    /// Its table in a style file.
    type Table: FormTable<Hair = Self>;
    /// Its generation pipelines (`()` for none).
    type Compute: pipelines::ComputeSet;
    /// Its raster pipelines (`()` for none: forms drawn as strands use the strand pass).
    type Raster: pipelines::RasterSet;

    /// A layer of this hair made ready on the GPU; `None` where nothing of it grows.
    fn prepare(&self, layer: &Layer) -> Result<Option<Box<dyn Form>>>;
    /// Whether its layers draw as strands only (layered light accumulation draws those).
    fn strands_only(&self) -> bool {
        false
    }
    /// Files it names, for a style file's loader to find beside the file.
    fn files_mut(&mut self) -> Vec<&mut PathBuf> {
        Vec::new()
    }
    /// How much of the scalp at `uv` its hair covers, where less than all of its region
    /// (a fade's short sides show the scalp); `None` where it covers all of it.
    fn scalp_cover(&self, _scalp: &Scalp, _uv: Vec2) -> Option<f32> {
        None
    }
}

/// Where a layer is made ready: the device, the head, the layer's part of the scalp and its
/// region, and the scene's seed.
pub struct Layer<'a> {
    /// The device.
    pub gpu: &'a Gpu,
    /// The head.
    pub head: &'a HeadModel,
    /// The head's scalp, limited to the layer's region.
    pub scalp: &'a Scalp,
    /// The layer's region.
    pub region: &'a Region,
    /// Seed of all random variation.
    pub seed: u32,
}

/// What is asked of a layer's hair whatever its form: [`HairForm`]'s methods, callable
/// through a `dyn` (`Hair::as_form`).
pub trait LayerHair {
    /// [`HairForm::NAME`].
    fn name(&self) -> &'static str;
    /// [`FormTable::validate`] of its table.
    fn validate(&self, path: &str) -> Result<()>;
    /// [`HairForm::prepare`].
    fn prepare(&self, layer: &Layer) -> Result<Option<Box<dyn Form>>>;
    /// [`HairForm::strands_only`].
    fn strands_only(&self) -> bool;
    /// [`HairForm::files_mut`].
    fn files_mut(&mut self) -> Vec<&mut PathBuf>;
    /// [`HairForm::scalp_cover`].
    fn scalp_cover(&self, scalp: &Scalp, uv: Vec2) -> Option<f32>;
}

impl<T: HairForm> LayerHair for T {
    fn name(&self) -> &'static str {
        T::NAME
    }
    fn validate(&self, path: &str) -> Result<()> {
        T::Table::validate(self, path)
    }
    fn prepare(&self, layer: &Layer) -> Result<Option<Box<dyn Form>>> {
        HairForm::prepare(self, layer)
    }
    fn strands_only(&self) -> bool {
        HairForm::strands_only(self)
    }
    fn files_mut(&mut self) -> Vec<&mut PathBuf> {
        HairForm::files_mut(self)
    }
    fn scalp_cover(&self, scalp: &Scalp, uv: Vec2) -> Option<f32> {
        HairForm::scalp_cover(self, scalp, uv)
    }
}

/// Every form's scopes, in the list's order.
macro_rules! all_scopes {
    ($($name:ident: $variant:ident($ty:ty),)*) => {
        &[$(<$ty as HairForm>::SCOPES),*]
    };
}

/// Each scope once, in order.
fn scopes_of(pick: impl Fn(&Scopes) -> &'static [&'static str]) -> Vec<&'static str> {
    let all: &[Scopes] = each_form!(all_scopes);
    let mut out: Vec<&'static str> = Vec::new();
    for name in all.iter().flat_map(|s| pick(s).iter()) {
        if !out.contains(name) {
            out.push(name);
        }
    }
    out
}

/// The generation passes' profiler scopes, in the order the frame runs them.
pub fn generation_scopes() -> &'static [&'static str] {
    static SCOPES: OnceLock<Vec<&'static str>> = OnceLock::new();
    SCOPES.get_or_init(|| scopes_of(|s| s.generation))
}

/// The camera passes' profiler scopes after the head, in drawing order: the opaque ones,
/// then those that blend over everything. The light passes draw in the same order.
pub fn camera_scopes() -> &'static [&'static str] {
    static SCOPES: OnceLock<Vec<&'static str>> = OnceLock::new();
    SCOPES.get_or_init(|| {
        let mut all = scopes_of(|s| s.camera);
        all.extend(scopes_of(|s| s.blended));
        all
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_run_in_the_order_they_always_have() {
        let generation = [
            "strand expansion",
            "shell generation",
            "coil expansion",
            "braid extrusion",
        ];
        assert_eq!(generation_scopes(), generation);
        // Shells blend, so they come last.
        let camera = ["strands", "coiled strands", "braids", "shells"];
        assert_eq!(camera_scopes(), camera);
    }
}
