//! The passes and the frame that orders them; one file per pass, beside its shaders in `glsl/`.

pub mod accessory_pass;
pub mod braid_extrude;
pub mod braid_pass;
pub mod braid_splat;
pub mod camera;
pub mod coil_expand;
pub mod detail;
pub mod forms;
pub mod frame;
pub mod head_model;
pub mod head_pass;
pub mod light_shadows;
pub mod osm_pass;
pub mod pipelines;
pub mod prepared;
pub mod readback;
pub mod readers;
pub mod scene;
pub mod shell_gen;
pub mod shell_pass;
pub mod strand_expand;
pub mod strand_pass;
pub mod targets;
pub mod uniforms;

pub use camera::Camera;
pub use detail::Detail;
pub use frame::{RenderSettings, Rendered, Renderer};
pub use prepared::PreparedScene;
pub use scene::Scene;
