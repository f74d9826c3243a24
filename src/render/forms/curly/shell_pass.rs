//! Pass: curly hair as alpha-blended shells and silhouette fins (`glsl/curly/shells/`).

use crate::error::Result;
use crate::gpu::{Binding, Blend, Bound, Buffer, Gpu, Pipeline, Sampler, TexelBuffer};
use crate::model::curly::{
    fin_may_show, hidden_layers, CurlyParams, GridLevel, ShellMesh, ShellPatches, INSIDE_SHELLS,
    SKIRT_HEIGHT_M,
};
use crate::render::detail::Detail;
use crate::render::forms::curly::shell_gen::ShellTextures;
use crate::render::osm_pass::{LightPipelines, LightTarget};
use crate::render::scalp_mesh::{hairline_masks, ShellMeshBuffers, SHELL_MESH_STREAMS};
use crate::render::targets::{with_frame_bindings, Draw, FrameInputs, RasterTargets};
use crate::shared::{BIND_SHELL_MASK, BIND_SHELL_OPACITY, BIND_SHELL_TANGENT};
use ash::vk;

/// Push constants of both pipelines (64 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ShellDraw {
    shells: u32,
    shading: u32,
    shadow_floor: f32,
    shadow_gamma: f32,
    fins: u32,
    /// Shells drawn, spread evenly over `shells` (level of detail; the light's maps take
    /// [`light_shells`]).
    drawn: u32,
    /// The seed of the fins' clumps.
    seed: u32,
    /// Tile side, mm.
    tile: f32,
    /// The coil field as the fins draw it side-on (mm): coil radius, pitch, a clump's
    /// width, and the distance between clumps along a fin.
    coils: [f32; 4],
    /// The style's variation, 0..1.
    randomness: f32,
    /// 1: draw the shells seen from inside, outermost first (see [`INSIDE_SHELLS`]).
    inside: u32,
    /// The style's hair height, mm.
    height: f32,
    pad: u32,
}

impl ShellDraw {
    /// The draw of `p`'s shells over a mesh whose fins stand `fin_spacing` (m) apart.
    fn new(p: &CurlyParams, fin_spacing: f32, seed: u32) -> ShellDraw {
        // Each fin shows the slab of hair between it and the next side-on: the clumps of
        // the slab in one row, as wide as their strands side by side.
        let clumps_per_mm = p.density / 100.0 * (1000.0 * fin_spacing) / p.clump_size.max(1.0);
        // (fins.frag widens them where the hair is dense.)
        let width = 1.5 * p.thickness * p.clump_size.max(1.0).sqrt();
        let spacing = 1.0 / clumps_per_mm.max(1e-3);
        ShellDraw {
            shells: p.shells,
            shading: p.shading.shader_value(),
            shadow_floor: p.shadow_floor,
            shadow_gamma: p.shadow_gamma,
            fins: p.fins as u32,
            drawn: p.shells,
            seed,
            tile: p.tile,
            randomness: p.randomness,
            inside: 0,
            height: p.height,
            pad: 0,
            coils: [p.coil_radius, p.pitch, width, spacing],
        }
    }
}

/// The fins' quads, kept on the CPU so they can be drawn back to front: blending has no
/// order of its own, and at the silhouette near and far fins overlap.
struct FinOrder {
    quads: Vec<FinQuad>,
    /// The eye the index buffer is sorted for.
    eye: Option<glam::Vec3>,
    /// How many indices (of the quads that can show from that eye) it holds.
    count: u32,
}

/// One fin: its six indices, its centre, its corners (world position, shell surface
/// normal), and whether it is on the hairline's skirt (drawn from every side).
struct FinQuad {
    indices: [u32; 6],
    centre: glam::Vec3,
    corners: [(glam::Vec3, glam::Vec3); 4],
    skirt: bool,
}

/// The index ranges of the shell patches that can face `eye` (all of them before any), and
/// of those that can turn away from it.
struct Facing {
    eye: Option<glam::Vec3>,
    /// The grid the ranges are of.
    level: GridLevel,
    ranges: Vec<(u32, u32)>,
    /// The facing ranges that are not solid (`ShellPatch::solid`).
    thin: Vec<(u32, u32)>,
    away: Vec<(u32, u32)>,
    /// Shells to draw for this view.
    drawn: u32,
    /// Whether the fins are drawn: not from level of detail 2 on, where their overdraw
    /// costs more than all the shells and the silhouette is a few pixels.
    fins: bool,
}

/// The shell and fin meshes on the GPU.
pub struct ShellBuffers {
    shells: ShellMeshBuffers,
    /// The shell mesh's patches, and those that face the eye.
    patches: (ShellPatches, std::sync::Mutex<Facing>),
    /// The coarser shell triangles of the light's maps, and their index count.
    light_indices: (Buffer, u32),
    /// The triangles of every fourth and every eighth grid line
    /// (`ShellMesh::coarser_indices` and `coarsest_indices`).
    coarser_indices: [Buffer; 2],
    /// The hairline mask at every grid vertex, which the shells look up per fragment.
    masks: TexelBuffer,
    fins: std::sync::Mutex<(ShellMeshBuffers, FinOrder)>,
    draw: ShellDraw,
    /// The style's hair height (m) and the middle of its scalp, for the level of detail.
    height: f32,
    /// How many inner layers lie under opaque hair where it is whole (`hidden_layers`).
    hidden: u32,
    centre: glam::Vec3,
    /// The side of a fine grid cell (m), for the grid's level of detail (infinite: the
    /// fine grid always).
    fine_cell: f32,
}

impl ShellBuffers {
    /// Uploads the meshes; `seed` varies the fins' clumps.
    pub fn new(gpu: &Gpu, mesh: &ShellMesh, p: &CurlyParams, seed: u32) -> Result<ShellBuffers> {
        let quads = mesh
            .fin_quads()
            .map(|(indices, corners)| FinQuad {
                indices,
                centre: corners.iter().map(|c| c.0).sum::<glam::Vec3>() / 4.0,
                corners,
                skirt: mesh.fin_vertices[indices[0] as usize].is_skirt(),
            })
            .collect();
        let index_buffer = |name, indices: &[u32]| {
            Buffer::with_data(gpu, name, indices, vk::BufferUsageFlags::INDEX_BUFFER)
        };
        Ok(ShellBuffers {
            shells: ShellMeshBuffers::scalp(gpu, "shell", mesh)?,
            patches: (
                mesh.patches.clone(),
                std::sync::Mutex::new(Facing {
                    eye: None,
                    level: GridLevel::Fine,
                    ranges: vec![(0, mesh.indices.len() as u32)],
                    thin: vec![(0, mesh.indices.len() as u32)],
                    away: vec![(0, mesh.light_indices.len() as u32)],
                    drawn: p.shells,
                    fins: true,
                }),
            ),
            light_indices: (
                Buffer::with_data(
                    gpu,
                    "shell light indices",
                    &mesh.light_indices,
                    vk::BufferUsageFlags::INDEX_BUFFER,
                )?,
                mesh.light_indices.len() as u32,
            ),
            masks: hairline_masks(gpu, "shell hairline masks", mesh)?,
            coarser_indices: [
                index_buffer("shell indices, every fourth line", &mesh.coarser_indices)?,
                index_buffer("shell indices, every eighth line", &mesh.coarsest_indices)?,
            ],
            fins: std::sync::Mutex::new((
                ShellMeshBuffers::new(
                    gpu,
                    "fin",
                    &mesh.fin_vertices,
                    &mesh.fin_texcoords,
                    &mesh.fin_indices,
                )?,
                FinOrder {
                    quads,
                    eye: None,
                    count: mesh.fin_indices.len() as u32,
                },
            )),
            draw: ShellDraw::new(p, mesh.fin_spacing, seed),
            height: p.height / 1000.0,
            // The variable draws every shell everywhere, to compare (tests/hidden_shells.rs).
            hidden: match std::env::var_os("AFROHAIR_DRAW_HIDDEN_SHELLS") {
                Some(_) => 0,
                None => hidden_layers(p),
            },
            centre: mesh.patches.centre(),
            // The variable keeps the fine grid, to compare (tests/shell_grid.rs).
            fine_cell: match std::env::var_os("AFROHAIR_FINE_SHELL_GRID") {
                Some(_) => f32::INFINITY,
                None => mesh.fine_cell(),
            },
        })
    }
}

/// Fewest shells a coarser level of detail draws: enough for the volume to read while the
/// view moves.
pub const MIN_DETAIL_SHELLS: u32 = 4;

impl ShellBuffers {
    /// Readies the meshes for a view from `eye`, where one pixel spans `pixel_angle`
    /// radians, at `detail`: picks the grid ([`GridLevel::for_view`]) and the shell patches
    /// that can face the eye, and orders the fins back to front. Below full detail a coarser
    /// grid is drawn, and half as many shells per level (at least [`MIN_DETAIL_SHELLS`]).
    pub fn face(&self, eye: glam::Vec3, pixel_angle: f32, detail: Detail) {
        let mut facing = self.patches.1.lock().unwrap_or_else(|e| e.into_inner());
        let pixel = eye.distance(self.centre) * pixel_angle;
        let at_least = match detail.lod {
            0 => GridLevel::Fine,
            _ => GridLevel::Coarse,
        };
        let level = GridLevel::for_view(self.fine_cell, pixel, at_least);
        if !facing.eye.is_some_and(|e| same_eye(e, eye)) || facing.level != level {
            let (ranges, thin) = self.patches.0.view_ranges(eye, level);
            *facing = Facing {
                eye: Some(eye),
                level,
                ranges,
                thin,
                away: self.patches.0.away_ranges(eye),
                drawn: facing.drawn,
                fins: facing.fins,
            };
        }
        let drawn = crate::model::curly::lod_shells(self.draw.shells, self.height, pixel);
        facing.drawn = (drawn >> detail.lod.min(Detail::MAX_LOD))
            .max(MIN_DETAIL_SHELLS)
            .min(drawn);
        facing.fins = detail.lod < 2;
        let fins = facing.fins;
        drop(facing);
        if fins {
            self.sort_fins(eye);
        }
    }

    /// Orders the fins back to front as seen from `eye` (when it has moved), rewriting
    /// their host-visible index buffer. Renders wait for their frame, so no draw still
    /// reads it.
    fn sort_fins(&self, eye: glam::Vec3) {
        if self.draw.fins == 0 {
            return;
        }
        let mut guard = self.fins.lock().unwrap_or_else(|e| e.into_inner());
        let (buffers, order) = &mut *guard;
        if order.eye.is_some_and(|e| same_eye(e, eye)) {
            return;
        }
        order.quads.sort_by(|a, b| {
            b.centre
                .distance_squared(eye)
                .total_cmp(&a.centre.distance_squared(eye))
        });
        // Only the fins near the silhouette: fins.frag discards every fragment of the rest.
        let indices: Vec<u32> = order
            .quads
            .iter()
            .filter(|q| q.skirt || fin_may_show(&q.corners, eye))
            .flat_map(|q| q.indices)
            .collect();
        buffers.write_indices(&indices);
        order.count = indices.len() as u32;
        order.eye = Some(eye);
    }
}

/// Whether two eye points are the same view for culling and sorting (0.1 mm apart).
fn same_eye(a: glam::Vec3, b: glam::Vec3) -> bool {
    a.distance(b) < 1e-4
}

/// The shell and fin pipelines and their sampler.
pub struct ShellPass {
    shells: Pipeline<ShellDraw>,
    fins: Pipeline<ShellDraw>,
    light: LightPipelines<ShellDraw>,
    sampler: Sampler,
}

/// How many of `shells` shells the light's maps draw: every LIGHT_SHELL_STRIDE-th, at most
/// LIGHT_SHELLS.
pub fn light_shells(shells: u32) -> u32 {
    use crate::shared::{LIGHT_SHELLS, LIGHT_SHELL_STRIDE};
    shells.div_ceil(LIGHT_SHELL_STRIDE).clamp(1, LIGHT_SHELLS)
}

impl ShellPass {
    /// Builds both pipelines for the given targets.
    pub fn new(gpu: &Gpu, targets: RasterTargets) -> Result<ShellPass> {
        let bindings = with_frame_bindings([
            Binding::sampler(BIND_SHELL_OPACITY),
            Binding::sampler(BIND_SHELL_TANGENT),
            Binding::texels(BIND_SHELL_MASK),
        ]);
        let desc = |vertex, fragment| {
            targets
                .desc(vertex, fragment)
                .bindings(&bindings)
                .vertex_streams(SHELL_MESH_STREAMS)
                .blend(Blend::PremultipliedOver, false)
        };
        let shells = desc("curly/shells/shells.vert", "curly/shells/shells.frag");
        Ok(ShellPass {
            shells: Pipeline::graphics(gpu, "shells", &shells)?,
            fins: Pipeline::graphics(
                gpu,
                "fins",
                &desc("curly/shells/fins.vert", "curly/shells/fins.frag"),
            )?,
            light: LightPipelines::new(gpu, "shell", shells, "curly/shells/shells_osm.frag")?,
            sampler: Sampler::new(gpu, "shell sampler", true)?,
        })
    }

    /// Draws the shells into the opacity shadow maps (no fins: they only dress silhouettes).
    pub fn record_osm(&self, d: Draw, b: &ShellBuffers, t: &ShellTextures, target: LightTarget) {
        let Draw { gpu, cmd, frame } = d;
        let pipeline = self.light.get(target);
        pipeline.bind(cmd, &self.bound(frame, b, t));
        // Every LIGHT_SHELL_STRIDE-th shell (at most LIGHT_SHELLS), each as opaque as those
        // it stands for.
        let draw = ShellDraw {
            drawn: light_shells(b.draw.shells),
            ..b.draw
        };
        pipeline.push(cmd, &draw);
        let light = (&b.light_indices.0, b.light_indices.1);
        b.shells.draw_other(gpu, cmd, draw.drawn, light);
    }

    fn bound(&self, frame: &FrameInputs, b: &ShellBuffers, t: &ShellTextures) -> Vec<Bound> {
        let image = |img: &crate::gpu::Image, binding| {
            Bound::Image(
                binding,
                vk::DescriptorImageInfo {
                    sampler: self.sampler.raw,
                    image_view: img.view,
                    image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
                },
            )
        };
        frame.bound_with([
            image(&t.opacity, BIND_SHELL_OPACITY),
            image(&t.tangent, BIND_SHELL_TANGENT),
            Bound::Texels(BIND_SHELL_MASK, b.masks.view),
        ])
    }

    /// Draws the shells seen from inside (outer to inner), then those seen from outside
    /// (inner to outer: back to front either way), then the fins.
    pub fn record(&self, d: Draw, b: &ShellBuffers, t: &ShellTextures) {
        let Draw { gpu, cmd, frame } = d;
        let bound = self.bound(frame, b, t);
        self.shells.bind(cmd, &bound);
        // Only the patches that can face the eye: the shader would discard all the rest,
        // but not before lavapipe had set up and rasterized their triangles.
        let facing = b.patches.1.lock().unwrap_or_else(|e| e.into_inner());
        let draw = ShellDraw {
            drawn: facing.drawn,
            ..b.draw
        };
        // First the shells seen from inside, behind all the others.
        let tall = b.height >= SKIRT_HEIGHT_M;
        let inside = ShellDraw {
            drawn: if tall {
                draw.drawn.min(INSIDE_SHELLS)
            } else {
                0
            },
            inside: 1,
            ..draw
        };
        self.shells.push(cmd, &inside);
        let coarse = Some(&b.light_indices.0);
        b.shells
            .draw_copies(gpu, cmd, inside.drawn, coarse, |_| &facing.away);
        self.shells.push(cmd, &draw);
        // Shells under opaque hair only where the hair is thin (hidden_layers). Copy i is
        // the shell shells.vert makes of it.
        let per_drawn = draw.shells as f32 / draw.drawn.max(1) as f32;
        let deep = |i: u32| ((i + 1) as f32 * per_drawn).round() as u32 <= b.hidden;
        let grid = match facing.level {
            GridLevel::Fine => None,
            GridLevel::Coarse => Some(&b.light_indices.0),
            GridLevel::Coarser => Some(&b.coarser_indices[0]),
            GridLevel::Coarsest => Some(&b.coarser_indices[1]),
        };
        b.shells
            .draw_copies(gpu, cmd, draw.drawn, grid, |i| match deep(i) {
                true => &facing.thin,
                false => &facing.ranges,
            });
        if b.draw.fins != 0 && facing.fins {
            self.fins.bind(cmd, &bound);
            self.fins.push(cmd, &b.draw);
            let fins = b.fins.lock().unwrap_or_else(|e| e.into_inner());
            fins.0.draw_ranges(gpu, cmd, 1, &[(0, fins.1.count)]);
        }
    }
}
