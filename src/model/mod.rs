//! CPU geometry: the head, scalp coordinates, control hairs and the strand-expansion twin.

pub mod accessories;
pub mod body;
pub mod braids;
pub mod control_hairs;
pub mod curly;
pub mod frizz;
pub mod hair_file;
pub mod head;
pub mod head_lod;
pub mod heads;
pub mod names;
pub mod obj_head;
pub mod random;
pub mod scalp;
pub mod sdf;
pub mod strands;

/// GLSL's smoothstep, for the CPU twins of what the shaders compute: 0 below `e0`, 1
/// above `e1`, a cubic between.
pub fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A point or direction from a file whose up axis is +z (as Yuksel's hair models are) in
/// afrohair's frame, +y up: the file's −y becomes +z, the face side.
pub fn z_up_to_y_up(p: glam::Vec3) -> glam::Vec3 {
    glam::Vec3::new(p.x, p.z, -p.y)
}

/// Computes `f(0..n)` on all cores, in order. The CPU model is built once per head, and
/// its signed-distance sampling is the slow part.
pub(crate) fn parallel_rows<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |t| t.get())
        .min(n.max(1));
    let chunk = n.div_ceil(threads);
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let f = &f;
                scope.spawn(move || {
                    (t * chunk..((t + 1) * chunk).min(n))
                        .map(f)
                        .collect::<Vec<T>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("model worker panicked"))
            .collect()
    })
}
