//! The CPU model of a style, built once and cached per head: mesh, scalp and control hairs.

use crate::model::body::{Body, MeshField};
use crate::model::control_hairs::{self, ControlHair};
use crate::model::head::{Head, Mesh};
use crate::model::head_lod::{head_lods, HeadLod};
use crate::model::scalp::Scalp;
use crate::model::strands::{ExpandInputs, ExpandParams, StrandEdit};
use crate::render::scene::StraightHair;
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

/// The head model of `style`: the built-in head, or its OBJ mesh with a scalp map
/// rasterized from it (cached by file and placement).
pub fn head_model_for(style: &crate::render::scene::Scene) -> crate::error::Result<Arc<HeadModel>> {
    let Some(m) = &style.head_mesh else {
        return Ok(head_model(style.head));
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
        style.head.scale
    );
    if let Some((_, model)) = cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .iter()
        .find(|(k, _)| *k == key)
    {
        return Ok(model.clone());
    }
    let (mesh, mask, scalp) = crate::model::obj_head::load(m, style.head)?;
    let body = Box::new(MeshField::new(&mesh));
    let model = Arc::new(HeadModel {
        head: style.head,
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

/// Control hairs and the packed inputs of the expansion pass for a style's straight hair.
pub struct StraightModel {
    /// The control hairs (CPU, paper §3.2).
    pub controls: Vec<ControlHair>,
    /// What the GPU expansion reads.
    pub inputs: ExpandInputs,
}

/// Computes the control hairs of a straight layer over `scalp` (the head's, limited to the
/// layer's region), the only hair work done on the CPU. Explicit control hairs stand where
/// they are given; combed ones are spread over the region.
pub fn straight_model(
    hair: &StraightHair,
    seed: u32,
    head: &dyn Body,
    scalp: &Scalp,
) -> Option<StraightModel> {
    let controls = if hair.controls.is_empty() {
        control_hairs::generate(head, scalp, &hair.comb)
    } else {
        control_hairs::explicit(scalp, &hair.controls)
    };
    let count = controls.len() as u32;
    if count == 0 {
        return None;
    }
    let spacing = controls
        .iter()
        .map(|c| {
            let s = scalp.metres_per_uv(c.root_uv);
            (c.jitter_uv * s).x / 0.75
        })
        .sum::<f32>()
        / count as f32;
    let params = ExpandParams {
        strand_count: hair.strands,
        copies: hair.strands.div_ceil(count),
        control_count: count,
        seed,
        blend_radius: 1.6 * spacing,
        length_jitter: hair.length_jitter,
        frizz: hair.frizz,
        taper_start: hair.taper_start,
        ..Default::default()
    };
    let edits: Vec<StrandEdit> = hair
        .moves
        .iter()
        .map(|m| StrandEdit {
            strand: m.strand,
            point: m.point,
            pad: [0; 2],
            offset: m.offset.extend(0.0).to_array(),
        })
        .collect();
    let inputs = ExpandInputs::new(params, &controls, &hair.deleted, &edits);
    Some(StraightModel { controls, inputs })
}
