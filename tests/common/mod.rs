//! Shared test helpers: a validated GPU context and FLIP golden images.
#![allow(dead_code)]

mod goldens;

use afrohair::gpu::{Gpu, GpuOptions, GpuShared};
use afrohair::render::scene::Scene;
use afrohair::render::{Camera, RenderSettings, Renderer};
use std::path::PathBuf;

/// Stops the whole test binary, with one message, where there is no Vulkan loader, no
/// device or no validation layer: every GPU test would fail the same way, and the cure is
/// one command. Writes past the test harness's capture, which an exit would swallow.
pub fn require_vulkan() {
    use std::io::Write;
    static CHECKED: std::sync::OnceLock<Option<String>> = std::sync::OnceLock::new();
    let problem = CHECKED.get_or_init(|| {
        let mut options = GpuOptions::from_env();
        options.validation = true;
        GpuShared::new(&options).err().map(|e| e.to_string())
    });
    if let Some(problem) = problem {
        let _ = writeln!(
            std::io::stderr(),
            "\n=== afrohair tests need Vulkan with validation layers ===\n{problem}\n\
             Run tools/bootstrap (it installs the Vulkan loader, lavapipe and the validation \
             layers on Debian), then cargo test again.\n"
        );
        std::process::exit(1);
    }
}

/// A context with validation always on. Tests call [`assert_clean`] when done.
pub fn gpu() -> Gpu {
    require_vulkan();
    let mut options = GpuOptions::from_env();
    options.validation = true;
    let gpu = GpuShared::new(&options)
        .expect("a Vulkan device (lavapipe at least) and validation layers");
    DEVICE.get_or_init(|| gpu.info.name.clone());
    gpu
}

/// Fails the test if the validation layer reported anything.
pub fn assert_clean(gpu: &Gpu) {
    let errors = gpu.validation_errors();
    assert!(
        errors.is_empty(),
        "validation errors:\n{}",
        errors.join("\n")
    );
}

/// Renders `style` at `w`×`h` from `camera` (style camera when None).
pub fn render(
    gpu: &Gpu,
    style: &Scene,
    w: u32,
    h: u32,
    camera: Option<Camera>,
) -> image::RgbaImage {
    let mut renderer = Renderer::new(gpu).expect("pipelines");
    let scene = renderer.prepare(style).expect("scene");
    let settings = RenderSettings {
        width: w,
        height: h,
        camera: camera.unwrap_or(style.camera),
        regenerate: false,
        detail: afrohair::render::Detail::FULL,
        light_height: h,
    };
    renderer.render(&scene, &settings).expect("render").image
}

/// Where the goldens are: `tests/goldens`, or `AFROHAIR_GOLDENS` (to measure the spread
/// between two runs: record into an empty folder, then compare against it).
fn goldens() -> PathBuf {
    match std::env::var_os("AFROHAIR_GOLDENS") {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/goldens"),
    }
}

/// FLIP between `golden` and `actual`: the error map, its mean and its 95th percentile.
fn flip(golden: &image::RgbImage, actual: &image::RgbImage) -> (nv_flip::FlipImageFloat, f32, f32) {
    let (w, h) = actual.dimensions();
    let reference = nv_flip::FlipImageRgb8::with_data(w, h, golden.as_raw());
    let test = nv_flip::FlipImageRgb8::with_data(w, h, actual.as_raw());
    let error = nv_flip::flip(reference, test, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    let mut pool = nv_flip::FlipPool::from_image(&error);
    let (mean, p95) = (pool.mean(), pool.get_percentile(0.95, true));
    (error, mean, p95)
}

/// The name of the device the tests render on (set by [`gpu`]).
static DEVICE: std::sync::OnceLock<String> = std::sync::OnceLock::new();

/// The goldens are lavapipe's images; another device's rasterizer and arithmetic differ
/// from it by about this much (FLIP mean, p95) on the same scene.
const OTHER_DEVICE: (f32, f32) = (0.03, 0.2);

/// Compares `actual` with `tests/goldens/NAME.png` by FLIP: the mean error and the 95th
/// percentile (thin strands need the percentile) must stay under the golden's limits in
/// `goldens::LIMITS` (on lavapipe, where the goldens are recorded; [`OTHER_DEVICE`]'s on
/// any other).
///
/// With `AFROHAIR_UPDATE_GOLDENS=1` the golden is rewritten, and still compared: against
/// the old one, so that a golden that changed past its limits fails the run that blesses
/// it, printing how much it changed and leaving `NAME-diff.png` to review. The next run
/// compares against the new one.
pub fn check_golden(name: &str, actual: &image::RgbaImage) {
    let (mean_max, p95_max) = limits(name);
    let path = goldens().join(format!("{name}.png"));
    let rgb = image::DynamicImage::ImageRgba8(actual.clone()).to_rgb8();
    let update = std::env::var("AFROHAIR_UPDATE_GOLDENS").is_ok_and(|v| v == "1");
    let actual_path = goldens().join(format!("{name}-actual.png"));
    let diff_path = goldens().join(format!("{name}-diff.png"));
    let old = image::open(&path).ok().map(|g| g.to_rgb8());
    if update {
        rgb.save(&path).expect("write golden");
    }
    let Some(golden) = old else {
        if update {
            eprintln!("golden {name}: new, written to {}", path.display());
            return;
        }
        rgb.save(&actual_path).expect("write actual");
        panic!(
            "golden {} is missing; wrote {} (set AFROHAIR_UPDATE_GOLDENS=1 to accept it)",
            path.display(),
            actual_path.display()
        );
    };
    assert_eq!(
        golden.dimensions(),
        rgb.dimensions(),
        "golden {name} has another size"
    );
    let (error, mean, p95) = flip(&golden, &rgb);
    eprintln!("golden {name}: FLIP mean {mean:.5} (max {mean_max}), p95 {p95:.5} (max {p95_max})");
    if mean > mean_max || p95 > p95_max {
        let (w, h) = rgb.dimensions();
        let diff = error.apply_color_lut(&nv_flip::magma_lut());
        image::RgbImage::from_raw(w, h, diff.to_vec())
            .unwrap()
            .save(&diff_path)
            .expect("write diff");
        if update {
            panic!(
                "golden {name} rewritten: it changed by FLIP mean {mean:.4} (max {mean_max}), \
                 p95 {p95:.4} (max {p95_max}) against the old one; review {} before committing it",
                diff_path.display()
            );
        }
        rgb.save(&actual_path).expect("write actual");
        panic!(
            "golden {name} differs: FLIP mean {mean:.4} > {mean_max} or p95 {p95:.4} > {p95_max}; see {} and {}",
            actual_path.display(),
            diff_path.display()
        );
    }
}

/// The limits of golden `name` on this device.
fn limits(name: &str) -> (f32, f32) {
    let Some(&(_, mean, p95)) = goldens::LIMITS.iter().find(|(n, _, _)| *n == name) else {
        panic!("golden {name} has no limits in tests/common/goldens.rs");
    };
    let lavapipe = DEVICE.get().is_none_or(|d| d.contains("llvmpipe"));
    match lavapipe {
        true => (mean, p95),
        false => (mean.max(OTHER_DEVICE.0), p95.max(OTHER_DEVICE.1)),
    }
}

/// Mean FLIP error between two images of the same size (0: identical).
pub fn flip_mean(a: &image::RgbaImage, b: &image::RgbaImage) -> f32 {
    let rgb = |i: &image::RgbaImage| image::DynamicImage::ImageRgba8(i.clone()).to_rgb8();
    let (a, b) = (rgb(a), rgb(b));
    let (w, h) = a.dimensions();
    let e = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(w, h, a.as_raw()),
        nv_flip::FlipImageRgb8::with_data(w, h, b.as_raw()),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    nv_flip::FlipPool::from_image(&e).mean()
}

/// Linear-ish luminance of a pixel, 0..255.
pub fn luma(p: &image::Rgba<u8>) -> f32 {
    0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32
}

/// Pixels of `a` and `b` whose red, green and blue differ by more than `threshold` in sum
/// (0: any difference).
pub fn differing(a: &image::RgbaImage, b: &image::RgbaImage, threshold: i32) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| {
            (0..3)
                .map(|c| (p[c] as i32 - q[c] as i32).abs())
                .sum::<i32>()
                > threshold
        })
        .count()
}

/// The sum of every pixel's red, green and blue: darker images have less.
pub fn brightness(img: &image::RgbaImage) -> u64 {
    img.pixels()
        .map(|p| p[0] as u64 + p[1] as u64 + p[2] as u64)
        .sum()
}

/// A context with validation on and a renderer on it.
pub fn renderer() -> (Gpu, afrohair::render::Renderer) {
    let gpu = gpu();
    let renderer = afrohair::render::Renderer::new(&gpu).expect("a renderer");
    (gpu, renderer)
}

/// Drops what a test made on `gpu` (scenes before their renderer), then
/// [`assert_clean`].
pub fn finish<T>(gpu: &Gpu, made: T) {
    drop(made);
    assert_clean(gpu);
}

/// The exact distance from `p` to the nearest triangle of `mesh` (brute force; for a few
/// points).
#[allow(dead_code)]
pub fn mesh_distance(mesh: &afrohair::model::head::Mesh, p: glam::Vec3) -> f32 {
    mesh.indices
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.positions[i as usize]);
            p.distance(closest_on_triangle(p, a, b, c))
        })
        .fold(f32::MAX, f32::min)
}

/// The point of triangle abc nearest to p, by its Voronoi regions (vertices, edges, face).
fn closest_on_triangle(p: glam::Vec3, a: glam::Vec3, b: glam::Vec3, c: glam::Vec3) -> glam::Vec3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

/// The width in pixels of hair's soft silhouette edge against the background: partially
/// covered pixels per pixel of outline. `hair` and `bald` are renders with the same camera
/// and head; only pixels where the bald render shows background count. A pixel's coverage
/// is its difference from the background over the difference that solid hair makes (the
/// 90th percentile).
#[allow(dead_code)]
pub fn soft_edge(hair: &image::RgbaImage, bald: &image::RgbaImage) -> f32 {
    let bg = *bald.get_pixel(0, 0);
    let diff = |a: &image::Rgba<u8>, b: &image::Rgba<u8>| {
        (0..3)
            .map(|c| (a[c] as i32 - b[c] as i32).abs())
            .max()
            .unwrap() as f32
    };
    let (w, h) = hair.dimensions();
    let open: Vec<bool> = bald.pixels().map(|p| diff(p, &bg) <= 2.0).collect();
    let d: Vec<f32> = hair.pixels().map(|p| diff(p, &bg)).collect();
    let mut solid: Vec<f32> = (0..d.len())
        .filter(|&i| open[i] && d[i] > 10.0)
        .map(|i| d[i])
        .collect();
    if solid.is_empty() {
        return 0.0;
    }
    solid.sort_by(f32::total_cmp);
    let full = solid[solid.len() * 9 / 10].max(1.0);
    let alpha: Vec<f32> = d.iter().map(|&x| (x / full).min(1.0)).collect();
    let (mut partial, mut outline) = (0usize, 0usize);
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let i = (y * w + x) as usize;
            if !open[i] {
                continue;
            }
            if alpha[i] > 0.1 && alpha[i] < 0.9 {
                partial += 1;
            }
            let out = |j: usize| open[j] && alpha[j] < 0.5;
            if alpha[i] >= 0.5
                && [i - 1, i + 1, i - w as usize, i + w as usize]
                    .into_iter()
                    .any(out)
            {
                outline += 1;
            }
        }
    }
    partial as f32 / outline.max(1) as f32
}

/// A fresh directory under the system's temporary one, standing for `name` in it (or for
/// itself): removed with what it holds when dropped, unless the test is failing, so that
/// its files can be looked at.
pub struct Scratch {
    dir: PathBuf,
    path: PathBuf,
}

impl Scratch {
    /// `afrohair-{prefix}-{process}-{n}` (new each call), and the path `name` in it; an
    /// empty `name` stands for the directory.
    pub fn new(prefix: &str, name: &str) -> Scratch {
        static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir =
            std::env::temp_dir().join(format!("afrohair-{prefix}-{}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a scratch directory");
        let path = if name.is_empty() {
            dir.clone()
        } else {
            dir.join(name)
        };
        Scratch { dir, path }
    }
}

impl std::ops::Deref for Scratch {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.path
    }
}

impl AsRef<std::path::Path> for Scratch {
    fn as_ref(&self) -> &std::path::Path {
        &self.path
    }
}

impl AsRef<std::ffi::OsStr> for Scratch {
    fn as_ref(&self) -> &std::ffi::OsStr {
        self.path.as_os_str()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.dir);
        }
    }
}
