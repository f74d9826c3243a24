//! Where a cell of a coarser shell grid looks at most COARSE_GRID_PIXELS wide, the shells are
//! drawn over it, and the image is all but the same as over the fine grid: every eighth grid
//! line at 640×360, every fourth at 1280×720. Alone in its binary: it sets a process-wide
//! environment variable between renders.

mod common;

use afrohair::render::Camera;
use afrohair::style::preset;

#[test]
fn the_coarse_shell_grid_looks_like_the_fine_one_where_its_cells_are_small() {
    let gpu = common::gpu();
    let style = preset("afro").unwrap();
    for (yaw, pitch, width, height) in [
        (35.0, 10.0, 640, 360),
        (90.0, 5.0, 640, 360),
        (35.0, 10.0, 1280, 720),
    ] {
        let camera = Camera {
            yaw,
            pitch,
            ..style.camera
        };
        std::env::remove_var("AFROHAIR_FINE_SHELL_GRID");
        let coarse = common::render(&gpu, &style, width, height, Some(camera));
        std::env::set_var("AFROHAIR_FINE_SHELL_GRID", "1");
        let fine = common::render(&gpu, &style, width, height, Some(camera));
        // The default view does take the coarse grid: the images differ somewhere.
        let changed = common::differing(&coarse, &fine, 2);
        let flip = common::flip_mean(&coarse, &fine);
        eprintln!("yaw {yaw}, {width}x{height}: {changed} pixels changed, FLIP mean {flip:.4}");
        assert!(changed > 0, "yaw {yaw}: the coarse grid was not used");
        assert!(flip < 0.02, "yaw {yaw}: FLIP mean {flip:.4}");
    }
    common::assert_clean(&gpu);
}
