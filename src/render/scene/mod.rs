//! The scene the renderer takes: a head, layers of hair, a look, lights, shadows and a
//! camera, resolved from a style file by [`crate::style`] or built in code. Its keys (the
//! names, meanings and ranges a style file gives them) are declared in [`keys`] and in each
//! form's table, and [`Scene::validate`] checks every value against them before any GPU
//! work.
//!
//! The forms of hair import the scene's parts (`look`, `shadows`, `region`), never this
//! module: a [`Hair`] holds one of them.

pub mod keys;
pub mod look;
pub mod region;
pub mod shadows;
pub mod table;
mod validate;

pub use look::{IlluminationMode, Light, Look};
pub use region::Region;
pub use shadows::{ShadowMode, Shadows};

use crate::error::Result;
use crate::model::head::Head;
use crate::render::camera::Camera;
use crate::render::forms::{self, HairForm, LayerHair};
use crate::render::head_model::{self, HeadModel};
use crate::render::uniforms::Lit;
use std::sync::Arc;

/// A form's hair, as [`Hair`] holds it: what [`Hair::get`] and [`Scene::first`] look for.
pub trait Variant: HairForm {
    /// The hair, if it is of this form.
    fn of(hair: &Hair) -> Option<&Self>;
    /// The hair, if it is of this form, to edit.
    fn of_mut(hair: &mut Hair) -> Option<&mut Self>;
}

/// `Hair`, one variant a form, from the forms' list ([`forms::each_form!`]).
macro_rules! hair {
    ($($name:ident: $variant:ident($ty:ty),)*) => {
        /// A layer's hair: its form, and that form's parameters.
        #[derive(Debug, Clone, PartialEq)]
        pub enum Hair {
            $(
                #[doc = concat!("`[", stringify!($name), "]`: [`", stringify!($ty), "`].")]
                $variant($ty),
            )*
        }

        impl Hair {
            /// The hair as its form handles it (validation, preparation).
            pub fn as_form(&self) -> &dyn LayerHair {
                match self {
                    $(Hair::$variant(h) => h,)*
                }
            }

            /// [`Hair::as_form`], to edit.
            pub fn as_form_mut(&mut self) -> &mut dyn LayerHair {
                match self {
                    $(Hair::$variant(h) => h,)*
                }
            }
        }

        $(
            impl Variant for $ty {
                fn of(hair: &Hair) -> Option<&Self> {
                    #[allow(unreachable_patterns)]
                    match hair {
                        Hair::$variant(h) => Some(h),
                        _ => None,
                    }
                }
                fn of_mut(hair: &mut Hair) -> Option<&mut Self> {
                    #[allow(unreachable_patterns)]
                    match hair {
                        Hair::$variant(h) => Some(h),
                        _ => None,
                    }
                }
            }

            impl From<$ty> for Hair {
                fn from(h: $ty) -> Hair {
                    Hair::$variant(h)
                }
            }
        )*
    };
}

forms::each_form!(hair);

impl Hair {
    /// The form's name, as the style file's table is called (`curly`).
    pub fn form(&self) -> &'static str {
        self.as_form().name()
    }

    /// The hair, if it is of form `T`.
    pub fn get<T: Variant>(&self) -> Option<&T> {
        T::of(self)
    }

    /// The hair, if it is of form `T`, to edit.
    pub fn get_mut<T: Variant>(&mut self) -> Option<&mut T> {
        T::of_mut(self)
    }
}

/// A layer of hair: one form, grown over one region of the scalp. A style has any number,
/// of any form; they draw over each other in order within each form's pass.
#[derive(Debug, Clone, PartialEq)]
pub struct HairLayer {
    /// Shown in the viewer and in messages.
    pub name: String,
    /// Where on the scalp it grows.
    pub region: Region,
    /// What grows there.
    pub hair: Hair,
}

impl HairLayer {
    /// A layer over the whole scalp, named for its form.
    pub fn new(hair: impl Into<Hair>) -> HairLayer {
        let hair = hair.into();
        HairLayer {
            name: hair.form().to_string(),
            region: Region::ALL,
            hair,
        }
    }
}

/// Everything needed to render one hairstyle: what a style file resolves into.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Preset or file name, for messages.
    pub name: String,
    /// The head.
    pub head: Head,
    /// A head mesh from an OBJ file in place of the built-in head's, if any.
    pub head_mesh: Option<crate::model::obj_head::HeadMesh>,
    /// The default camera.
    pub camera: Camera,
    /// Colours and lights.
    pub look: Look,
    /// The hair, layer by layer (none for a bald head).
    pub layers: Vec<HairLayer>,
    /// Hair shadows.
    pub shadows: Shadows,
    /// Seed of all random variation.
    pub seed: u32,
}

impl Scene {
    /// Draws the style on a built-in head (the procedural one, or a bust), in place of its
    /// own.
    pub fn set_head(&mut self, choice: crate::model::heads::HeadChoice) {
        self.head_mesh = crate::model::obj_head::HeadMesh::builtin(choice);
    }

    /// Removes every layer of `form` (`straight`, `curly`, `braids`, `imported`).
    pub fn remove_form(&mut self, form: &str) {
        self.layers.retain(|l| l.hair.form() != form);
    }

    /// Adds a layer of `hair` over the whole scalp.
    pub fn add(&mut self, hair: impl Into<Hair>) {
        self.layers.push(HairLayer::new(hair));
    }

    /// The first layer's hair of form `T`, if any.
    pub fn first<T: Variant>(&self) -> Option<&T> {
        self.layers.iter().find_map(|l| l.hair.get())
    }

    /// The first layer's hair of form `T`, to edit.
    pub fn first_mut<T: Variant>(&mut self) -> Option<&mut T> {
        self.layers.iter_mut().find_map(|l| l.hair.get_mut())
    }

    /// Its head's model: the built-in head, or its OBJ mesh with a scalp map rasterized
    /// from it (cached by file and placement).
    pub fn head_model(&self) -> Result<Arc<HeadModel>> {
        head_model::head_model_for(self.head, self.head_mesh.as_ref())
    }

    /// What its frames are lit with.
    pub fn lit(&self) -> Lit<'_> {
        Lit {
            look: &self.look,
            shadows: &self.shadows,
            scale: self.head.scale,
        }
    }
}
