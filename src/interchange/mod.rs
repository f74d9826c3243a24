//! Hair and meshes out: glTF binary, USD, Cem Yuksel's `.hair` format and Wavefront OBJ,
//! read back from the renderer, so that hair made here reaches other tools. Other people's
//! `.hair` models come in below the renderer ([`crate::model::hair_file`]), as a layer of
//! the imported form.

pub mod export;
pub mod gltf;
pub mod obj;
pub mod scene;
pub mod usd;
