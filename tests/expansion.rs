//! GPU strand expansion against its CPU twin, and the geometry a user relies on.

mod common;

use afrohair::render::forms::straight::PointMove;
use afrohair::render::forms::straight::StraightHair;
use afrohair::shared::STRAND_POINTS;
use afrohair::style::preset;
use glam::Vec3;

#[test]
fn gpu_strands_match_cpu_and_keep_root_length_and_continuity() {
    let (gpu, renderer) = common::renderer();
    let style = preset("straight").unwrap();
    let scene = renderer.prepare(&style).unwrap();
    let strands = renderer.expand_and_read(&scene).unwrap();
    let straight = scene.straight().unwrap();
    let n = straight.inputs.params.strand_count as usize;
    assert_eq!(n, 68 * 40);
    assert_eq!(strands.len(), n * STRAND_POINTS as usize);
    let sp = STRAND_POINTS as usize;
    for s in [0usize, 1, 39, 40, 500, 1234, 2000, 2719] {
        let gpu_strand = &strands[s * sp..(s + 1) * sp];
        let cpu_strand = straight.inputs.expand(&scene.head.scalp, s as u32);
        for (j, (g, c)) in gpu_strand.iter().zip(&cpu_strand).enumerate() {
            let d = (g.truncate() - c.truncate()).length();
            assert!(
                d < 2e-4,
                "strand {s} point {j}: GPU {g} vs CPU {c} ({d} m apart)"
            );
            assert!((g.w - c.w).abs() < 1e-4, "strand {s} point {j} taper");
        }
        // The root lies on the head's surface (the bust's mesh).
        let root = gpu_strand[0].truncate();
        let on = common::mesh_distance(&scene.head.mesh, root);
        assert!(on < 5e-4, "strand {s} root is {on} m off the scalp");
        // Every segment has the same length, so the curve is continuous and the length kept.
        let length: f32 = gpu_strand
            .windows(2)
            .map(|w| (w[1] - w[0]).truncate().length())
            .sum();
        let seg = length / (sp - 1) as f32;
        for w in gpu_strand.windows(2) {
            let l = (w[1] - w[0]).truncate().length();
            assert!((l - seg).abs() < 1e-5, "strand {s}: segment {l} vs {seg}");
        }
        let nominal = style.first::<StraightHair>().unwrap().comb.length;
        assert!(
            (length / nominal - 1.0).abs() <= 0.081,
            "strand {s} length {length} vs {nominal}"
        );
        // Tips taper.
        assert!(gpu_strand[sp - 1].w < 0.2 && gpu_strand[0].w == 1.0);
    }
    // Strands fall: the tip is below the root.
    let below = (0..n)
        .filter(|&s| strands[s * sp + sp - 1].y < strands[s * sp].y)
        .count();
    assert!(
        below as f32 > 0.95 * n as f32,
        "only {below} of {n} tips are below their roots"
    );
    common::finish(&gpu, (scene, renderer));
}

#[test]
fn deleting_and_moving_stray_strands() {
    let (gpu, renderer) = common::renderer();
    let mut style = preset("straight").unwrap();
    let base = renderer
        .expand_and_read(&renderer.prepare(&style).unwrap())
        .unwrap();
    let hair = style.first_mut::<StraightHair>().unwrap();
    hair.deleted = vec![7, 100];
    hair.moves = vec![PointMove {
        strand: 200,
        point: 15,
        offset: Vec3::new(0.0, 0.0, -0.05),
    }];
    let edited = renderer
        .expand_and_read(&renderer.prepare(&style).unwrap())
        .unwrap();
    let sp = STRAND_POINTS as usize;
    assert!(
        edited[7 * sp].w < 0.0 && edited[100 * sp].w < 0.0,
        "deleted strands are marked"
    );
    assert!(edited[8 * sp].w > 0.0);
    // The moved tip went backwards (−z); the root stayed.
    let (tip0, tip1) = (base[200 * sp + sp - 1], edited[200 * sp + sp - 1]);
    // The strand keeps its length, so the tip moves less than the 5 cm asked of it.
    assert!(tip1.z < tip0.z - 0.01, "tip moved from {tip0} to {tip1}");
    assert_eq!(base[200 * sp], edited[200 * sp]);
    // Other strands are untouched.
    assert_eq!(base[201 * sp..202 * sp], edited[201 * sp..202 * sp]);
    common::assert_clean(&gpu);
}

#[test]
fn out_of_range_edits_are_refused_with_the_allowed_range() {
    let mut style = preset("straight").unwrap();
    let hair = style.first_mut::<StraightHair>().unwrap();
    hair.deleted = vec![2720];
    let e = style.validate().unwrap_err().to_string();
    assert!(e.contains("2720") && e.contains("0 to 2719"), "{e}");
    let hair = style.first_mut::<StraightHair>().unwrap();
    hair.deleted.clear();
    hair.moves = vec![PointMove {
        strand: 1,
        point: 0,
        offset: Vec3::X * 0.01,
    }];
    let e = style.validate().unwrap_err().to_string();
    assert!(e.contains("points run from 1 to 15"), "{e}");
}
