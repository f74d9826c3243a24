//! The CPU model of a head, built once and cached: its mesh, hair mask, scalp map, distance
//! field and levels of detail.

use crate::model::body::{Body, MeshField};
use crate::model::head::{Head, Mesh};
use crate::model::head_lod::{head_lods, HeadLod};
use crate::model::obj_head::HeadMesh;
use crate::model::scalp::Scalp;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Grid spacing of the head mesh, metres.
pub const HEAD_CELL: f32 = 0.0032;

/// A head's mesh (with a hair mask per vertex) and its scalp map.
pub struct HeadModel {
    /// The head.
    pub head: Head,
    /// Its mesh.
    pub mesh: Mesh,
    /// Hairline mask per mesh vertex.
    pub mask: Vec<f32>,
    /// Its scalp coordinates.
    pub scalp: Scalp,
    /// What hair keeps clear of: the procedural head, or the mesh's distance field.
    pub body: Box<dyn Body + Send>,
    /// Its levels of detail for a bald head and under hair (see [`HeadModel::lods`]).
    lods: [OnceLock<Vec<HeadLod>>; 2],
}

impl HeadModel {
    /// The mesh's levels of detail, finest (the whole mesh) first; under `hair`, keeping
    /// the scalp inside the hairline. Made when first asked for.
    pub fn lods(&self, hair: bool) -> &[HeadLod] {
        self.lods[usize::from(hair)].get_or_init(|| head_lods(&self.mesh, &self.mask, hair))
    }
}

/// Builds (or reuses) the model of a head. Meshing takes a moment, so it is cached.
pub fn head_model(head: Head) -> Arc<HeadModel> {
    static CACHE: OnceLock<Mutex<HashMap<u32, Arc<HeadModel>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    if let Some(m) = cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .get(&head.scale.to_bits())
    {
        return m.clone();
    }
    let scalp = Scalp::new(head);
    let mesh = head.mesh(HEAD_CELL * head.scale);
    let mask = mesh.positions.iter().map(|&p| scalp.mask_at(p)).collect();
    let model = Arc::new(HeadModel {
        head,
        lods: Default::default(),
        mesh,
        mask,
        scalp,
        body: Box::new(head),
    });
    cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .insert(head.scale.to_bits(), model.clone());
    model
}

/// The model of `head` drawn with `mesh`: the built-in head, or an OBJ mesh with a scalp
/// map rasterized from it (cached by file and placement).
pub fn head_model_for(head: Head, mesh: Option<&HeadMesh>) -> crate::error::Result<Arc<HeadModel>> {
    let Some(m) = mesh else {
        return Ok(head_model(head));
    };
    type Cache = Mutex<Vec<(String, Arc<HeadModel>)>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    let modified = |p: &std::path::Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let key = format!(
        "{m:?} {:?} {:?} {}",
        match &m.obj {
            crate::model::obj_head::ObjSource::File(p) => modified(p),
            crate::model::obj_head::ObjSource::Builtin(_) => None,
        },
        m.mask.as_deref().map(modified),
        head.scale
    );
    if let Some((_, model)) = cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .find(|(k, _)| *k == key)
    {
        return Ok(model.clone());
    }
    let (mesh, mask, scalp) = crate::model::obj_head::load(m, head)?;
    let body = Box::new(MeshField::new(&mesh));
    let model = Arc::new(HeadModel {
        head,
        lods: Default::default(),
        mesh,
        mask,
        scalp,
        body,
    });
    let mut c = cache.lock().unwrap_or_else(|e| e.into_inner());
    if c.len() >= 4 {
        c.remove(0);
    }
    c.push((key, model.clone()));
    Ok(model)
}
