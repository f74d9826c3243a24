//! The shells hidden under opaque hair (`curly::hidden_layers`) are not drawn where the hair
//! is whole, and the image does not change. Alone in its binary: it sets a process-wide
//! environment variable between renders.

mod common;

use afrohair::model::curly::hidden_layers;
use afrohair::render::scene::Hair;
use afrohair::render::Camera;
use afrohair::style::preset;

#[test]
fn hidden_shells_are_skipped_without_changing_the_image() {
    let gpu = common::gpu();
    let style = preset("afro").unwrap();
    let Hair::Curly(c) = &style.layers[0].hair else {
        panic!("afro is not curly")
    };
    // Some layers are hidden at all: a third or more of the afro's.
    let hidden = hidden_layers(c);
    assert!(3 * hidden >= c.shells, "{hidden} of {} hidden", c.shells);
    for (yaw, pitch) in [(0.0, 5.0), (35.0, 10.0), (120.0, -5.0), (180.0, 30.0)] {
        let camera = Camera {
            yaw,
            pitch,
            ..style.camera
        };
        std::env::remove_var("AFROHAIR_DRAW_HIDDEN_SHELLS");
        let culled = common::render(&gpu, &style, 320, 180, Some(camera));
        std::env::set_var("AFROHAIR_DRAW_HIDDEN_SHELLS", "1");
        let all = common::render(&gpu, &style, 320, 180, Some(camera));
        let changed = common::differing(&culled, &all, 2);
        assert_eq!(changed, 0, "yaw {yaw}: {changed} pixels changed");
    }
    common::assert_clean(&gpu);
}
