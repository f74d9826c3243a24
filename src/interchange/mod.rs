//! Hair and meshes in and out: glTF binary, USD, Cem Yuksel's `.hair` format and Wavefront
//! OBJ, so that hair made here reaches other tools and other people's hair models render here.

pub mod export;
pub mod gltf;
pub mod hair_file;
pub mod import;
pub mod obj;
pub mod scene;
pub mod usd;
