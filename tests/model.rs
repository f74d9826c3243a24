//! The CPU model: head, scalp coordinates and control hairs, checked by geometry.

use afrohair::model::control_hairs::{self, CombParams};
use afrohair::model::head::Head;
use afrohair::model::scalp::{self, Scalp};
use afrohair::render::head_model::head_model;
use afrohair::shared::CONTROL_POINTS;
use glam::{Vec2, Vec3};

#[test]
fn head_has_cranium_face_neck_and_ears() {
    let h = Head::default();
    // Inside the cranium, outside above it.
    assert!(h.sdf(Vec3::new(0.0, 0.0, 0.0)) < 0.0);
    assert!(h.sdf(Vec3::new(0.0, 0.12, 0.0)) > 0.0);
    // The nose sticks out in front of the cheeks; the ears out at the sides.
    assert!(h.sdf(Vec3::new(0.0, -0.045, 0.105)) < 0.0, "nose tip");
    assert!(
        h.sdf(Vec3::new(0.04, -0.045, 0.105)) > 0.0,
        "beside the nose"
    );
    assert!(h.sdf(Vec3::new(0.082, -0.03, -0.008)) < 0.0, "left ear");
    assert!(h.sdf(Vec3::new(0.082, 0.05, -0.008)) > 0.0, "above the ear");
    // The neck is narrower than the head; the shoulders wider.
    assert!(
        h.sdf(Vec3::new(0.065, -0.15, -0.02)) > 0.0,
        "beside the neck"
    );
    assert!(h.sdf(Vec3::new(0.15, -0.26, -0.02)) < 0.0, "shoulder");
}

#[test]
fn head_mesh_is_closed_and_faces_outwards() {
    let m = head_model(Head::default());
    let mesh = &m.mesh;
    assert!(
        mesh.indices.len() / 3 > 20_000,
        "{} triangles",
        mesh.indices.len() / 3
    );
    // Closed: every edge is shared by an even number of triangles.
    let mut edges = std::collections::HashMap::new();
    for t in mesh.indices.chunks(3) {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    assert!(
        edges.values().all(|&n| n % 2 == 0),
        "the mesh has open edges"
    );
    // Vertices lie on the surface; most triangles wind outwards.
    let on = mesh
        .positions
        .iter()
        .map(|&p| m.head.sdf(p).abs())
        .fold(0.0f32, f32::max);
    assert!(on < 1e-3, "a vertex is {on} m off the surface");
    let outward = mesh
        .indices
        .chunks(3)
        .filter(|t| {
            let [a, b, c] = [0, 1, 2].map(|i| mesh.positions[t[i] as usize]);
            (b - a).cross(c - a).dot(mesh.normals[t[0] as usize]) > 0.0
        })
        .count();
    assert!(outward as f32 > 0.99 * (mesh.indices.len() / 3) as f32);
}

#[test]
fn scalp_coordinates_round_trip_and_frames_are_orthonormal() {
    let s = Scalp::new(Head::default());
    for &(u, v) in &[(0.1, 0.5), (0.4, 0.3), (0.7, 0.8), (0.9, 0.5), (0.5, 0.05)] {
        let uv = Vec2::new(u, v);
        let back = scalp::coordinates(scalp::direction(uv)).unwrap();
        assert!((back - uv).length() < 1e-4, "{uv} → {back}");
        let p = s.sample(uv);
        assert!(
            s.head.sdf(p.position).abs() < 5e-4,
            "({u},{v}) is off the head"
        );
        assert!((p.normal.length() - 1.0).abs() < 1e-3);
        assert!(p.normal.dot(p.tangent_u).abs() < 1e-3 && p.normal.dot(p.tangent_v).abs() < 1e-3);
        assert!(p.tangent_u.dot(p.tangent_v).abs() < 1e-3);
        // +u runs towards the back of the head.
        let ahead = s.sample(uv + Vec2::new(0.05, 0.0)).position;
        assert!((ahead - p.position).dot(p.tangent_u) > 0.0);
    }
    // u = 0 is the forehead, u = 1 the nape: the first is in front of and above the last.
    let (front, nape) = (
        s.sample(Vec2::new(0.0, 0.5)).position,
        s.sample(Vec2::new(1.0, 0.5)).position,
    );
    assert!(
        front.z > 0.05 && nape.z < -0.03 && front.y > nape.y + 0.08,
        "{front} {nape}"
    );
}

#[test]
fn hairline_covers_crown_and_spares_face_and_ears() {
    let s = Scalp::new(Head::default());
    let crown = s.sample(Vec2::new(0.35, 0.5));
    assert_eq!(crown.mask, 1.0);
    assert_eq!(scalp::hairline_mask(Vec2::new(0.0, 0.5)), 0.0, "forehead");
    assert_eq!(scalp::hairline_mask(Vec2::new(0.5, 0.0)), 0.0, "ear");
    assert_eq!(
        scalp::hairline_mask(Vec2::new(1.0, 0.5)),
        0.0,
        "below the nape"
    );
    // A point on the face gets no hair in the mesh's mask.
    let m = head_model(Head::default());
    assert_eq!(m.scalp.mask_at(Vec3::new(0.0, -0.046, 0.118)), 0.0);
}

#[test]
fn control_hairs_spread_fall_and_clear_the_head() {
    let head = Head::default();
    let s = Scalp::new(head);
    let hairs = control_hairs::generate(&head, &s, &CombParams::default());
    assert_eq!(hairs.len(), 68);
    for (i, h) in hairs.iter().enumerate() {
        assert_eq!(h.points.len(), CONTROL_POINTS as usize);
        assert!(
            s.sample(h.root_uv).mask > 0.9,
            "hair {i} rooted outside the hairline"
        );
        let length: f32 = h.points.windows(2).map(|w| w[0].distance(w[1])).sum();
        assert!((length - h.length).abs() < 1e-4, "hair {i} length {length}");
        for (j, p) in h.points.iter().enumerate().skip(2) {
            assert!(head.sdf(*p) > 0.0, "hair {i} point {j} is inside the head");
        }
        assert!(
            h.points[15].y < h.points[0].y - 0.05,
            "hair {i} does not fall"
        );
        // Smooth: no sharp kinks between segments.
        for w in h.points.windows(3) {
            let (a, b) = ((w[1] - w[0]).normalize(), (w[2] - w[1]).normalize());
            assert!(a.dot(b) > 0.5, "hair {i} kinks");
        }
    }
    // Evenly spread: no two roots closer than a third of the mean nearest-neighbour distance.
    let pos: Vec<Vec3> = hairs.iter().map(|h| h.points[0]).collect();
    let nn: Vec<f32> = pos
        .iter()
        .enumerate()
        .map(|(i, p)| {
            pos.iter()
                .enumerate()
                .filter(|(j, _)| *j != i)
                .map(|(_, q)| p.distance(*q))
                .fold(f32::MAX, f32::min)
        })
        .collect();
    let mean = nn.iter().sum::<f32>() / nn.len() as f32;
    assert!(nn.iter().all(|&d| d > mean / 3.0), "roots bunch up");
}

/// The shell mesh of preset `name`'s first layer, and the cranium's centre.
fn preset_shell_mesh(name: &str) -> (afrohair::model::curly::ShellMesh, Vec3) {
    let style = afrohair::style::preset(name).unwrap();
    let head = style.head_model().unwrap();
    let afrohair::render::scene::Hair::Curly(c) = &style.layers[0].hair else {
        panic!("{name} has no curly first layer")
    };
    let mesh = afrohair::model::curly::shell_mesh(&head.scalp, c);
    (mesh, head.head.cranium_center())
}

/// The shell patches skipped for an eye hold no fragment the shell shader would keep: at
/// every shell and across every skipped triangle the shells' surface normal (the shader's
/// facing normal) turns away from the eye. From in front, the back of the head is skipped.
/// Both the curly cap and the afro, whose sides droop, so their surface normals part from
/// the offset direction.
#[test]
fn shell_patches_skip_only_what_faces_away() {
    for style in ["curly", "afro"] {
        shell_patches_skip_only_what_faces_away_in(style);
    }
}

fn shell_patches_skip_only_what_faces_away_in(style: &str) {
    let (mesh, centre) = preset_shell_mesh(style);
    // The patches tile the index list in order.
    let mut next = 0;
    for p in &mesh.patches.patches {
        assert_eq!(p.first, next);
        next += p.count;
    }
    assert_eq!(next as usize, mesh.indices.len());
    for (patches, indices) in [
        (&mesh.patches.coarse, &mesh.light_indices),
        (&mesh.patches.coarser, &mesh.coarser_indices),
        (&mesh.patches.coarsest, &mesh.coarsest_indices),
    ] {
        let mut next = 0;
        for p in patches {
            assert_eq!(p.first, next);
            next += p.count;
        }
        assert_eq!(next as usize, indices.len());
    }

    let vertex = |k: u32| {
        let v = &mesh.vertices[k as usize];
        (
            Vec3::from_slice(&v.position[..3]),
            Vec3::from_slice(&v.normal[..3]),
            v.normal[3],
            *v,
        )
    };
    for (name, dir) in [
        ("front", Vec3::Z),
        ("left", Vec3::X),
        ("back", -Vec3::Z),
        ("above", Vec3::Y),
        ("front-left, low", Vec3::new(0.6, -0.3, 0.75)),
    ] {
        let eye = centre + dir.normalize() * 0.7;
        let ranges = mesh.patches.facing_ranges(eye);
        let skipped = skipped_face(&ranges, &mesh.indices, eye, 1.0, &vertex, style, name);
        // The inside view (shells turned away, over the coarse grid) skips only what faces
        // the eye everywhere.
        let away = mesh.patches.away_ranges(eye);
        let away_skipped =
            skipped_face(&away, &mesh.light_indices, eye, -1.0, &vertex, style, name);
        let total = mesh.indices.len() / 3;
        eprintln!(
            "{style} {name}: {skipped} of {total} shell triangles skipped in {} draws; \
             inside, {away_skipped} of {}",
            ranges.len(),
            mesh.light_indices.len() / 3
        );
        if name == "front" {
            assert!(
                skipped * 4 > total,
                "{style} {name}: only {skipped} of {total} skipped"
            );
        }
    }
}

/// How many triangles of `indices` lie outside `ranges`, asserting that none of them can face
/// the eye (`sign` 1) or turn away from it (`sign` -1) anywhere, at the scalp, halfway up and
/// at the outer shell, as shells.frag would see them.
fn skipped_face(
    ranges: &[(u32, u32)],
    indices: &[u32],
    eye: Vec3,
    sign: f32,
    vertex: &dyn Fn(u32) -> (Vec3, Vec3, f32, afrohair::model::curly::ShellVertex),
    style: &str,
    name: &str,
) -> usize {
    let drawn = |i: usize| {
        ranges
            .iter()
            .any(|&(f, n)| (f as usize..(f + n) as usize).contains(&i))
    };
    let mut skipped = 0;
    for (t, tri) in indices.chunks_exact(3).enumerate() {
        if drawn(3 * t) {
            continue;
        }
        skipped += 1;
        let [a, b, c] = [0, 1, 2].map(|i| vertex(tri[i]));
        for (wa, wb) in [
            (1.0, 0.0),
            (0.0, 1.0),
            (0.0, 0.0),
            (1.0 / 3.0, 1.0 / 3.0),
            (0.5, 0.5),
        ] {
            let wc = 1.0 - wa - wb;
            let p = a.0 * wa + b.0 * wb + c.0 * wc;
            let d = a.1 * wa + b.1 * wb + c.1 * wc;
            let h = a.2 * wa + b.2 * wb + c.2 * wc;
            for f in [0.0, 0.5, 1.0] {
                let world = p + d * h * f;
                // As shells.vert makes it per vertex and the rasterizer blends it.
                let n = a.3.at(f).1 * wa + b.3.at(f).1 * wb + c.3.at(f).1 * wc;
                let facing = sign * n.normalize().dot((eye - world).normalize());
                assert!(
                    facing < 0.0,
                    "{style} {name}: skipped triangle {t} is drawn on this side ({sign}: {facing})"
                );
            }
        }
    }
    skipped
}

/// The fins skipped for an eye hold no fragment fins.frag would keep: across every skipped
/// fin the shells' facing (their surface normal against the way to the eye) stays beyond
/// FIN_FACING, where fins fade out entirely.
#[test]
fn fins_skip_only_what_cannot_show() {
    use afrohair::model::curly::fin_may_show;
    let (mesh, centre) = preset_shell_mesh("afro");
    for dir in [Vec3::Z, Vec3::X, Vec3::new(-0.5, 0.4, -0.7)] {
        let eye = centre + dir.normalize() * 0.7;
        let mut skipped = 0;
        let total = mesh.fin_indices.len() / 6;
        for (q, corners) in mesh.fin_quads() {
            // The hairline's skirt is drawn from every side (shell_pass), never skipped.
            if mesh.fin_vertices[q[0] as usize].is_skirt() || fin_may_show(&corners, eye) {
                continue;
            }
            skipped += 1;
            // Over the whole quad a0 b0 b1 a1, bilinear as the rasterizer interpolates, where
            // fins.frag keeps fragments: less than FIN_DEPTH_M under the outer shell.
            let [a0, b0, b1, a1] = [q[0], q[1], q[2], q[5]].map(|k| mesh.fin_vertices[k as usize]);
            for s in [0.0, 0.3, 0.5, 1.0] {
                for t in [0.0, 0.5, 0.8, 0.9, 0.95, 1.0] {
                    // Up from the fin's foot (fins.vert's height fraction).
                    let foot = (a0.tangent[3] % 2.0) * (1.0 - s) + (b0.tangent[3] % 2.0) * s;
                    let frac = foot + (1.0 - foot) * t;
                    let depth = (1.0 - frac) * (a0.normal[3] + (b0.normal[3] - a0.normal[3]) * s);
                    if depth >= afrohair::shared::FIN_DEPTH_M {
                        continue;
                    }
                    let bottom = a0.fin_corner().0.lerp(b0.fin_corner().0, s);
                    let top = a1.at(1.0).0.lerp(b1.at(1.0).0, s);
                    let n_bottom = a0.fin_corner().1.lerp(b0.fin_corner().1, s);
                    let n_top = a1.at(1.0).1.lerp(b1.at(1.0).1, s);
                    let (p, n) = (bottom.lerp(top, t), n_bottom.lerp(n_top, t));
                    let facing = n.normalize().dot((eye - p).normalize()).abs();
                    assert!(
                        facing >= afrohair::shared::FIN_FACING,
                        "a skipped fin shows at {facing}"
                    );
                }
            }
        }
        eprintln!("{dir}: {skipped} of {total} fins skipped");
        assert!(
            skipped * 2 > total,
            "only {skipped} of {total} fins skipped"
        );
    }
}

/// A fin stands from FIN_DEPTH_M under the outer shell (or from the scalp, where the hair
/// is shorter) to the top: exactly the part fins.frag keeps. On the afro, 10 cm tall,
/// that is an eighth of the height a fin from the scalp would rasterize.
#[test]
fn fins_stand_only_where_they_can_show() {
    use afrohair::shared::FIN_DEPTH_M;
    for name in ["afro", "curly"] {
        let (mesh, _) = preset_shell_mesh(name);
        let (mut drawn, mut full) = (0.0f32, 0.0f32);
        for v in &mesh.fin_vertices {
            let frac = v.tangent[3] % 2.0;
            if v.is_skirt() || frac > 0.999 {
                continue;
            }
            let h = v.normal[3];
            let depth = (1.0 - frac) * h;
            assert!(
                (depth - h.min(FIN_DEPTH_M)).abs() < 1e-5,
                "{name}: a fin's foot {:.2} mm under its top, where the hair is {:.1} mm",
                depth * 1e3,
                h * 1e3
            );
            // The fin's edge from the foot to the top, against from the scalp.
            let (foot, top) = (v.fin_corner().0, v.at(1.0).0);
            drawn += foot.distance(top);
            full += v.at(0.0).0.distance(top);
        }
        eprintln!("{name}: fins {:.3} of their full height", drawn / full);
        if name == "afro" {
            assert!(
                drawn < 0.2 * full,
                "afro fins are {:.2} of full height",
                drawn / full
            );
        }
    }
}

/// The coarser shell grids (the light's, every second grid line, then every fourth and every
/// eighth) cover every hairy cell of the fine one exactly once, over the same vertices, in
/// about a quarter, a sixteenth and a sixty-fourth of the triangles (a little more: cells
/// along the hairline are whole where the fine grid has only some of them).
#[test]
fn coarser_shell_grids_cover_the_hair_once_with_fewer_triangles() {
    use afrohair::model::curly::SHELL_GRID;
    let (mesh, _) = preset_shell_mesh("curly");
    let n = SHELL_GRID as u32;
    let cell = |k: u32| (k % (n + 1), k / (n + 1));
    for (step, indices, ratios) in [
        (2, &mesh.light_indices, 0.25..0.35),
        (4, &mesh.coarser_indices, 0.0625..0.1),
        (8, &mesh.coarsest_indices, 0.0156..0.03),
    ] {
        let mut covered = std::collections::HashMap::new();
        for q in indices.chunks_exact(6) {
            // A quad's first two indices are opposite corners (shell_mesh's order).
            let ((i0, j0), (i1, j1)) = (cell(q[0]), cell(q[1]));
            let side = i1 - i0;
            assert_eq!(j1 - j0, side, "a quad that is not square");
            assert!(
                side == step && i0 % step == 0 && j0 % step == 0,
                "step {step}: a quad of side {side} at ({i0}, {j0})"
            );
            for j in j0..j1 {
                for i in i0..i1 {
                    *covered.entry((i, j)).or_insert(0) += 1;
                }
            }
        }
        for t in mesh.indices.chunks_exact(6) {
            let c = cell(t[0]);
            assert_eq!(
                covered.get(&c),
                Some(&1),
                "step {step}: cell {c:?} covered other than once"
            );
        }
        let ratio = indices.len() as f32 / mesh.indices.len() as f32;
        eprintln!("step {step}: {ratio:.3} of the fine triangles");
        assert!(
            ratios.contains(&ratio),
            "step {step}: {ratio} of the fine triangles"
        );
    }
}

/// Where a fade takes the hair to nothing, every fragment of the shells would have zero
/// opacity (short_hair_cover), so those cells are not in the mesh: every quad of the three
/// shell grids has hair to show, and a tenth of the cells inside the hairline are gone.
#[test]
fn a_fade_leaves_out_the_cells_it_takes_to_the_skin() {
    use afrohair::model::curly::short_hair_cover;
    let (fade, _) = preset_shell_mesh("fade");
    let shows = |k: u32| {
        let v = &fade.vertices[k as usize];
        v.position[3] > 0.02 && short_hair_cover(v.normal[3]) > 0.0
    };
    for indices in [
        &fade.indices,
        &fade.light_indices,
        &fade.coarser_indices,
        &fade.coarsest_indices,
    ] {
        for q in indices.chunks_exact(6) {
            assert!(quad_shows(q, &shows), "a quad with no hair to show");
        }
    }
    // Every cell with a corner inside the hairline was drawn before; the fade's sides and
    // back, under 0.75 mm, are now left out.
    use afrohair::model::curly::SHELL_GRID;
    let n = SHELL_GRID as u32;
    let hairy = |k: u32| fade.vertices[k as usize].position[3] > 0.02;
    let inside_hairline = (0..n)
        .flat_map(|j| (0..n).map(move |i| (i, j)))
        .filter(|&(i, j)| {
            let at = |i: u32, j: u32| j * (n + 1) + i;
            [at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)]
                .iter()
                .any(|&k| hairy(k))
        })
        .count();
    let drawn = fade.indices.len() / 6;
    eprintln!("fade: {drawn} of {inside_hairline} cells inside the hairline drawn");
    assert!(
        drawn * 10 < inside_hairline * 9,
        "the fade still draws {drawn} of {inside_hairline} cells"
    );
}

/// Whether any grid vertex under the quad of a shell grid with indices `q` shows hair (its
/// first two indices are opposite corners, as shell_mesh writes them): a coarser grid's
/// quad is kept when any fine grid vertex it covers shows.
fn quad_shows(q: &[u32], shows: &impl Fn(u32) -> bool) -> bool {
    use afrohair::model::curly::SHELL_GRID;
    let n = SHELL_GRID as u32 + 1;
    let (i0, j0) = (q[0] % n, q[0] / n);
    let (i1, j1) = (q[1] % n, q[1] / n);
    (j0.min(j1)..=j0.max(j1)).any(|j| (i0.min(i1)..=i0.max(i1)).any(|i| shows(j * n + i)))
}

/// An afro is round and hangs down over the ears: beside the head (more than 12 cm out
/// from the middle) its outer shell comes down to 8 cm below the cranium's centre, about
/// the earlobes; and over the forehead it stands out in front of the face, not down into it.
#[test]
fn afro_hangs_down_over_the_ears_and_stands_out_over_the_forehead() {
    let (mesh, centre) = preset_shell_mesh("afro");
    let tops: Vec<Vec3> = mesh
        .vertices
        .iter()
        .filter(|v| v.position[3] > 0.5)
        .map(|v| v.at(1.0).0)
        .collect();
    for side in [-1.0f32, 1.0] {
        let lowest = tops
            .iter()
            .filter(|p| p.x * side > 0.12)
            .map(|p| p.y - centre.y)
            .fold(f32::MAX, f32::min);
        assert!(lowest < -0.08, "side {side}: lowest outer shell {lowest} m");
    }
    // The front of the hair is at least 4 cm in front of the forehead's hairline.
    let front_root = mesh
        .vertices
        .iter()
        .filter(|v| v.position[3] > 0.5 && v.position[0].abs() < 0.01)
        .map(|v| v.position[2])
        .fold(f32::MIN, f32::max);
    let front_top = tops.iter().map(|p| p.z).fold(f32::MIN, f32::max);
    assert!(
        front_top - front_root > 0.04,
        "the front stands {} m out",
        front_top - front_root
    );
}

/// Tall hair rising from the hairline stands a skirt there (fins on the hairline itself,
/// root to top), so from beside the face the volume's side is hair, not the stacked edges
/// of its shells; short hair keeps its soft hairline alone.
#[test]
fn tall_hair_stands_a_skirt_on_the_hairline_and_short_hair_none() {
    // The skirt's quads, and their roots.
    let skirt = |style: &str| {
        let (mesh, _) = preset_shell_mesh(style);
        let roots: Vec<_> = mesh
            .fin_quads()
            .map(|(q, _)| q)
            .filter(|q| mesh.fin_vertices[q[0] as usize].is_skirt())
            .flat_map(|q| [q[0], q[1]].map(|k| mesh.fin_vertices[k as usize]))
            .collect();
        (mesh, roots)
    };
    let (_, short) = skirt("curly");
    assert!(
        short.is_empty(),
        "curly has {} skirt quads",
        short.len() / 2
    );
    let (mesh, roots) = skirt("afro");
    assert!(
        roots.len() > 400,
        "afro has {} skirt quads",
        roots.len() / 2
    );
    for v in &roots {
        // On the hairline: between grid vertices on either side of mask 0.5, so at most a
        // grid cell (about 2 mm) from the nearest grid vertex of each kind.
        let p = Vec3::from_slice(&v.position[..3]);
        let near = |hairy: bool| {
            mesh.vertices
                .iter()
                .filter(|g| (g.position[3] > 0.5) == hairy)
                .map(|g| Vec3::from_slice(&g.position[..3]).distance(p))
                .fold(f32::MAX, f32::min)
        };
        assert!(
            near(true) < 0.004 && near(false) < 0.004,
            "skirt point off the hairline"
        );
        // Its plane stands along the hair, across the hairline.
        let plane = Vec3::from_slice(&v.tangent[..3]);
        assert!(plane.dot(Vec3::from_slice(&v.normal[..3])).abs() < 1e-3);
    }
    // Along each skirt quad, the contour's arc length (fins.vert's place along the skirt, in
    // the texcoords' u) grows by the quad's width in mm, but where a closed loop's walk
    // comes back to its start.
    let (mut steady, mut quads) = (0, 0);
    for (q, _) in mesh.fin_quads() {
        let [a, b] = [q[0], q[1]].map(|k| k as usize);
        if !mesh.fin_vertices[a].is_skirt() {
            continue;
        }
        let width = 1000.0
            * Vec3::from_slice(&mesh.fin_vertices[a].position[..3])
                .distance(Vec3::from_slice(&mesh.fin_vertices[b].position[..3]));
        let step = (mesh.fin_texcoords[a].st[2] - mesh.fin_texcoords[b].st[2]).abs();
        quads += 1;
        steady += ((step - width).abs() < 0.01) as usize;
    }
    assert!(
        quads - steady <= 4,
        "{} of {quads} skirt quads jump along the contour",
        quads - steady
    );
}

/// A view draws the shells over the coarsest grid whose cells look at most
/// COARSE_GRID_PIXELS (16) wide. Fine cells of 1.9 mm: at 1.4 mm pixels every eighth line's
/// 15.2 mm cells are 10.9 px; at 0.8 mm those are 19 px and every fourth line's 7.6 mm are
/// 9.5; at 0.4 mm those are 19 and every second line's 3.8 mm are 9.5; at 0.2 mm those are
/// 19, too wide.
#[test]
fn the_shell_grid_level_follows_the_size_of_a_pixel() {
    use afrohair::model::curly::GridLevel::{self, Coarse, Coarser, Coarsest, Fine};
    let cell = 0.0019;
    assert_eq!(GridLevel::for_view(cell, 0.0014, Fine), Coarsest);
    assert_eq!(GridLevel::for_view(cell, 0.0008, Fine), Coarser);
    assert_eq!(GridLevel::for_view(cell, 0.0004, Fine), Coarse);
    assert_eq!(GridLevel::for_view(cell, 0.0002, Fine), Fine);
    // A coarser level of detail takes the coarse grid at least.
    assert_eq!(GridLevel::for_view(cell, 0.0002, Coarse), Coarse);
    // The fine grid whatever the pixel, where the cells are infinite (the variable
    // AFROHAIR_FINE_SHELL_GRID).
    assert_eq!(GridLevel::for_view(f32::INFINITY, 1.0, Fine), Fine);
}
