//! `glsl/common/illumination.glsl` on the GPU against `afrohair::shading` on the CPU.

mod common;

use afrohair::gpu::{submit_once, Access, Binding, Bound, Buffer, MemoryLocation, Pipeline};
use afrohair::model::random::Rng;
use afrohair::shading::Illumination;
use ash::vk;
use glam::{Vec3, Vec4};

#[repr(C)]
#[derive(Clone, Copy, Default, bytemuck::Pod, bytemuck::Zeroable)]
struct Case {
    t: Vec4,
    l: Vec4,
    v: Vec4,
    p0: Vec4,
    p1: Vec4,
}

fn random_dir(rng: &mut Rng) -> Vec3 {
    loop {
        let v = Vec3::new(rng.uniform(), rng.uniform(), rng.uniform()) * 2.0 - 1.0;
        if v.length() > 0.05 && v.length() <= 1.0 {
            // Unnormalized on purpose: the model must normalize.
            return v * (0.2 + 3.0 * rng.uniform());
        }
    }
}

fn cases() -> Vec<Case> {
    let mut rng = Rng::new(2024, 0);
    let mut out = Vec::new();
    for i in 0..12_000 {
        let mut t = random_dir(&mut rng);
        let mut l = random_dir(&mut rng);
        let mut v = random_dir(&mut rng);
        // Every tenth case is degenerate: parallel or opposite vectors, L = ±V.
        match i % 10 {
            0 => l = t * 2.0,
            1 => v = -t,
            2 => v = -l * 0.5,
            3 => v = l,
            4 => {
                t = Vec3::X;
                l = Vec3::Y;
                v = Vec3::NEG_Y;
            }
            _ => {}
        }
        let p0 = Vec4::new(
            rng.uniform(),
            rng.uniform() * 2.0,
            rng.uniform() * 2.0,
            1.0 + 200.0 * rng.uniform(),
        );
        let p1 = Vec4::new(
            0.5 + 10.0 * rng.uniform(),
            rng.uniform(),
            rng.uniform(),
            rng.uniform(),
        );
        // A hair shadow, a little outside [0, 1] now and then: the model clamps it.
        let shadow = 1.4 * rng.uniform() - 0.2;
        out.push(Case {
            t: t.extend(shadow),
            l: l.extend(0.0),
            v: v.extend(0.0),
            p0,
            p1,
        });
    }
    out
}

fn close(gpu: f32, cpu: f64) -> bool {
    let d = (gpu as f64 - cpu).abs();
    d <= 1e-6 || d <= 1e-4 * cpu.abs()
}

#[test]
fn gpu_illumination_matches_cpu_reference() {
    let gpu = common::gpu();
    let cases = cases();
    let n = cases.len() as u32;
    let input = Buffer::with_data(
        &gpu,
        "parity cases",
        &cases,
        vk::BufferUsageFlags::STORAGE_BUFFER,
    )
    .unwrap();
    let output = Buffer::new(
        &gpu,
        "parity results",
        2 * n as u64 * 16,
        vk::BufferUsageFlags::STORAGE_BUFFER,
        MemoryLocation::GpuToCpu,
    )
    .unwrap();
    let pipeline = Pipeline::compute::<u32>(
        &gpu,
        "illumination parity",
        "tests/illumination_parity.comp",
        &[Binding::storage(0), Binding::storage(1)],
    )
    .unwrap();
    submit_once(&gpu, |cmd| {
        pipeline.bind(
            cmd,
            &[
                Bound::Buffer(0, input.descriptor()),
                Bound::Buffer(1, output.descriptor()),
            ],
        );
        pipeline.push(cmd, &n);
        unsafe { gpu.device.cmd_dispatch(cmd, n.div_ceil(64), 1, 1) };
        afrohair::gpu::memory_barrier(&gpu, cmd, Access::COMPUTE_WRITE, Access::HOST_READ);
        Ok(())
    })
    .unwrap();
    let all: Vec<[f32; 4]> = output.read();
    let (results, second): (Vec<[f32; 4]>, Vec<[f32; 4]>) =
        all.chunks_exact(2).map(|r| (r[0], r[1])).unzip();
    let multiple: Vec<f32> = second.iter().map(|r| r[0]).collect();
    let mut failures = Vec::new();
    for (i, (c, r)) in cases.iter().zip(&results).enumerate() {
        let m = Illumination {
            ka: c.p0.x as f64,
            kd: c.p0.y as f64,
            ks: c.p0.z as f64,
            n: c.p0.w as f64,
            k: c.p1.x as f64,
            rho_reflect: c.p1.y as f64,
            rho_transmit: c.p1.z as f64,
            multiple: c.p1.w as f64,
        };
        let (t, l, v) = (
            c.t.truncate().as_dvec3(),
            c.l.truncate().as_dvec3(),
            c.v.truncate().as_dvec3(),
        );
        // The public API gives the sum; each part alone is the sum with the other zeroed.
        let d = Illumination { ks: 0.0, ..m }.direct(t, l, v);
        let s = Illumination { kd: 0.0, ..m }.direct(t, l, v);
        let f = m.f_dir(t, l, v);
        let ms = m.multiple_scattering(c.t.w as f64);
        if !close(multiple[i], ms) {
            failures.push(format!(
                "case {i}: multiple scattering GPU {} vs CPU {ms} (shadow {})",
                multiple[i], c.t.w
            ));
        }
        assert!(r.iter().all(|x| x.is_finite()), "case {i}: GPU gave {r:?}");
        if !(close(r[0], d) && close(r[1], s) && close(r[2], f) && close(r[3], m.direct(t, l, v))) {
            failures.push(format!(
                "case {i}: GPU {r:?} vs CPU ({d}, {s}, {f}) for T={t} L={l} V={v} {m:?}"
            ));
        }
        // The strands' per-vertex split gives the same terms.
        let split = &second[i];
        if !(close(split[1], d) && close(split[2], s)) {
            failures.push(format!(
                "case {i}: split GPU ({}, {}) vs CPU ({d}, {s}) for T={t} L={l} V={v} {m:?}",
                split[1], split[2]
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {n} cases differ:\n{}",
        failures.len(),
        failures[..failures.len().min(10)].join("\n")
    );
    // The degenerate case T = x, L = y, V = −y: opposite sides, κ = −1, f_dir = ρ_transmit.
    assert_eq!(results[4][2], cases[4].p1.z);
    drop(pipeline);
    common::assert_clean(&gpu);
}
