//! The renderer: the [`Scene`] it takes, the forms of hair ([`forms`], a folder each), the
//! passes every form shares and the frame that orders them; one file per pass, beside its
//! shaders in `glsl/`.

pub mod camera;
pub mod detail;
pub mod forms;
pub mod frame;
pub mod head_model;
pub mod head_pass;
pub mod light_shadows;
pub mod light_splat;
pub mod osm_pass;
pub mod prepared;
pub mod readback;
pub mod readers;
pub mod scalp_mesh;
pub mod scene;
pub mod strand_pass;
pub mod targets;
pub mod uniforms;

pub use camera::Camera;
pub use detail::Detail;
pub use frame::{RenderSettings, Rendered, Renderer};
pub use prepared::PreparedScene;
pub use scene::Scene;
