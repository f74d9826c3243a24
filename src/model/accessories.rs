//! Accessories worn on braids and twists: beads, metal cuffs, and hair bands and ties. Each
//! one sits on a braid's spine, round its axis, and is a small lathed mesh that the
//! accessory pass lights, under the hair's shadows (`glsl/braids/accessories/`).

use super::braids::{CurveParams, Spine};
use glam::{Vec2, Vec3};

/// What an accessory is; each kind has its own shape and material.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AccessoryKind {
    /// A round bead threaded on the braid (glossy, as wood, glass or plastic).
    Bead,
    /// A tube bead: a short cylinder threaded on the braid.
    TubeBead,
    /// A metal cuff: a ring round the braid with rounded edges, with a metal's specular.
    Cuff,
    /// A hair band or tie: a soft elastic ring round the braid (or round a ponytail's base).
    Band,
}

impl AccessoryKind {
    /// The kind's name in style files.
    pub fn name(self) -> &'static str {
        match self {
            AccessoryKind::Bead => "bead",
            AccessoryKind::TubeBead => "tube-bead",
            AccessoryKind::Cuff => "cuff",
            AccessoryKind::Band => "band",
        }
    }

    /// Every kind, for messages and the format's documentation.
    pub const ALL: [AccessoryKind; 4] = [
        AccessoryKind::Bead,
        AccessoryKind::TubeBead,
        AccessoryKind::Cuff,
        AccessoryKind::Band,
    ];

    /// The kind named `name`.
    pub fn from_name(name: &str) -> Option<AccessoryKind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Its material, as `glsl/braids/accessories/accessory.frag` shades it.
    fn material(self) -> u32 {
        use crate::shared::{ACCESSORY_BEAD, ACCESSORY_FABRIC, ACCESSORY_METAL};
        match self {
            AccessoryKind::Bead | AccessoryKind::TubeBead => ACCESSORY_BEAD,
            AccessoryKind::Cuff => ACCESSORY_METAL,
            AccessoryKind::Band => ACCESSORY_FABRIC,
        }
    }
}

/// Accessories of one kind on a layer's braids: `count` of them threaded one after another
/// from `at` along every `every`-th braid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accessory {
    /// What it is.
    pub kind: AccessoryKind,
    /// Where the first one sits along the braid, from its root (0) to its tip (1).
    pub at: f32,
    /// On every this-many-th braid (1: on all).
    pub every: u32,
    /// How many are threaded one after another, towards the tip.
    pub count: u32,
    /// Metres: a bead's diameter, a tube bead's, cuff's or band's length along the braid.
    pub size: f32,
    /// Linear RGB colour (a metal's specular colour).
    pub color: Vec3,
}

/// Where one accessory sits: round a braid's axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// Its centre, on the spine.
    pub centre: Vec3,
    /// The braid's direction there.
    pub axis: Vec3,
    /// The braid's outer radius there, metres.
    pub braid_radius: f32,
    /// The accessory's outer radius.
    pub radius: f32,
    /// Its length along the braid.
    pub length: f32,
    /// Which spine it is on.
    pub spine: usize,
}

/// Gap between an accessory's hole and the braid through it, metres.
const CLEARANCE: f32 = 0.0004;

/// A braid's outer radius where its width scale is `w`.
fn braid_radius(curve: &CurveParams, w: f32) -> f32 {
    (curve.r + curve.wisp_radius) * w
}

/// The point `arc` metres along `spine`, its direction and width scale.
fn along(spine: &Spine, arc: f32) -> Option<(Vec3, Vec3, f32)> {
    let mut walked = 0.0;
    for w in spine.points.windows(2) {
        let (a, b) = (w[0].truncate(), w[1].truncate());
        let len = a.distance(b);
        if len > 1e-7 && walked + len >= arc {
            let t = (arc - walked) / len;
            return Some((a.lerp(b, t), (b - a) / len, w[0].w + (w[1].w - w[0].w) * t));
        }
        walked += len;
    }
    None
}

/// Where accessory `a` sits on each of `spines` that wears it. One that would run past a
/// braid's tip is left off.
pub fn placements(spines: &[Spine], curve: &CurveParams, a: &Accessory) -> Vec<Placement> {
    let mut out = Vec::new();
    for (i, s) in spines.iter().enumerate() {
        if i % a.every.max(1) as usize != 0 {
            continue;
        }
        let total: f32 = s
            .points
            .windows(2)
            .map(|w| w[0].truncate().distance(w[1].truncate()))
            .sum();
        let mut arc = a.at * total;
        for _ in 0..a.count {
            // Each accessory's length along the braid decides the next one's place.
            let Some((_, _, w)) = along(s, arc) else {
                break;
            };
            let braid = braid_radius(curve, w);
            let (radius, length) = match a.kind {
                AccessoryKind::Bead => {
                    let r = (0.5 * a.size).max(braid * 1.2 + CLEARANCE);
                    (r, 2.0 * r)
                }
                AccessoryKind::TubeBead => (braid * 1.3 + CLEARANCE + 0.0005, a.size),
                AccessoryKind::Cuff => (braid + CLEARANCE + 0.0008, a.size),
                AccessoryKind::Band => (braid + 0.0012, a.size),
            };
            if arc + length > total {
                break;
            }
            let Some((centre, axis, _)) = along(s, arc + 0.5 * length) else {
                break;
            };
            out.push(Placement {
                centre,
                axis,
                braid_radius: braid,
                radius,
                length,
                spine: i,
            });
            arc += length * 1.05;
        }
    }
    out
}

/// The accessories' meshes, ready to upload: vertices (four vec4 each) and triangle
/// indices.
#[derive(Debug, Clone, Default)]
pub struct AccessoryMesh {
    /// Position xyz and material; normal xyz and the accessory's radius; linear RGB
    /// colour; the accessory's centre.
    pub vertices: Vec<[f32; 16]>,
    /// Triangles.
    pub indices: Vec<u32>,
}

/// Sides round every accessory: they are a few pixels wide at most.
const SIDES: usize = 20;

impl AccessoryMesh {
    /// A ring of `profile` (radius from the axis, offset along it, and the normal in those
    /// two coordinates) turned round `axis` at `centre`; `radius` is how far it reaches.
    pub fn lathe(
        &mut self,
        (centre, axis, radius): (Vec3, Vec3, f32),
        profile: &[(Vec2, Vec2)],
        material: u32,
        color: Vec3,
    ) {
        let axis = axis.normalize_or(Vec3::Y);
        let side = axis.any_orthonormal_vector();
        let up = axis.cross(side);
        let first = self.vertices.len() as u32;
        for k in 0..SIDES {
            let a = std::f32::consts::TAU * k as f32 / SIDES as f32;
            let out = side * a.cos() + up * a.sin();
            for &(p, n) in profile {
                let pos = centre + out * p.x + axis * p.y;
                let nrm = (out * n.x + axis * n.y).normalize_or(out);
                self.vertices.push([
                    pos.x,
                    pos.y,
                    pos.z,
                    material as f32,
                    nrm.x,
                    nrm.y,
                    nrm.z,
                    radius,
                    color.x,
                    color.y,
                    color.z,
                    0.0,
                    centre.x,
                    centre.y,
                    centre.z,
                    0.0,
                ]);
            }
        }
        let m = profile.len() as u32;
        for k in 0..SIDES as u32 {
            let (a, b) = (first + k * m, first + ((k + 1) % SIDES as u32) * m);
            for j in 0..m - 1 {
                self.indices
                    .extend([a + j, b + j, a + j + 1, a + j + 1, b + j, b + j + 1]);
            }
        }
    }

    /// Adds accessory `a` at `p`.
    pub fn add(&mut self, a: &Accessory, p: &Placement) {
        let profile = match a.kind {
            AccessoryKind::Bead => sphere_profile(p.radius),
            AccessoryKind::TubeBead => tube_profile(p.radius, p.braid_radius, p.length, 0.35),
            AccessoryKind::Cuff => tube_profile(p.radius, p.braid_radius, p.length, 0.2),
            AccessoryKind::Band => torus_profile(p.radius, 0.5 * p.length),
        };
        let reach = p.radius.max(0.5 * p.length);
        self.lathe(
            (p.centre, p.axis, reach),
            &profile,
            a.kind.material(),
            a.color,
        );
    }
}

/// A sphere's profile, pole to pole.
fn sphere_profile(r: f32) -> Vec<(Vec2, Vec2)> {
    (0..=12)
        .map(|i| {
            let phi = std::f32::consts::PI * i as f32 / 12.0;
            let n = Vec2::new(phi.sin(), -phi.cos());
            (n * r, n)
        })
        .collect()
}

/// A tube's profile: a hole of `inner` radius through a cylinder `length` long and `outer`
/// in radius, its edges rounded by `round` of its wall.
fn tube_profile(outer: f32, inner: f32, length: f32, round: f32) -> Vec<(Vec2, Vec2)> {
    let h = 0.5 * length;
    let e = (round * (outer - inner).max(0.0003)).min(0.4 * h);
    let mut p = vec![(Vec2::new(inner, -h), Vec2::NEG_Y)];
    for (c, from) in [
        (Vec2::new(outer - e, -h + e), -90.0f32),
        (Vec2::new(outer - e, h - e), 0.0),
    ] {
        for i in 0..=4 {
            let a = (from + 22.5 * i as f32).to_radians();
            let n = Vec2::new(a.cos(), a.sin());
            p.push((c + n * e, n));
        }
    }
    p.push((Vec2::new(inner, h), Vec2::Y));
    p
}

/// A torus's profile: a tube of `tube` radius whose centre lies `ring − tube` from the axis.
fn torus_profile(ring: f32, tube: f32) -> Vec<(Vec2, Vec2)> {
    let c = Vec2::new(ring - tube, 0.0);
    (0..=12)
        .map(|i| {
            let a = std::f32::consts::TAU * i as f32 / 12.0 - std::f32::consts::FRAC_PI_2;
            let n = Vec2::new(a.cos(), a.sin());
            (c + n * tube, n)
        })
        .collect()
}

/// Every accessory on `spines`, as one mesh; `rings` are bands round gathered braids
/// (a ponytail's base): centre, axis and radius.
pub fn mesh(
    spines: &[Spine],
    curve: &CurveParams,
    accessories: &[Accessory],
    rings: &[(Vec3, Vec3, f32)],
) -> AccessoryMesh {
    let mut m = AccessoryMesh::default();
    for a in accessories {
        if a.kind == AccessoryKind::Band && !rings.is_empty() {
            for &(centre, axis, radius) in rings {
                let p = Placement {
                    centre,
                    axis,
                    braid_radius: radius,
                    radius: radius + 0.5 * a.size,
                    length: a.size,
                    spine: 0,
                };
                m.add(a, &p);
            }
            continue;
        }
        for p in placements(spines, curve, a) {
            m.add(a, &p);
        }
    }
    m
}
