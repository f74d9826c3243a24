//! Built-in hairstyles.

use super::{
    BraidHair, Hair, HairLayer, IlluminationMode, Light, Look, Region, ShadowMode, StraightHair,
    Style,
};
use crate::error::{Error, Result};
use crate::model::braids::{CurveParams, EndStyle, Layout};
use crate::model::control_hairs::CombParams;
use crate::model::curly::{CoilType, CurlyParams, CurlyShape, ShellShading};
use crate::model::head::Head;
use crate::render::camera::Camera;
use crate::shading::Illumination;
use glam::Vec3;

/// Every preset: name, the paper figure it reproduces (if any), and a one-line description.
pub const PRESETS: &[(&str, &str, &str)] = &[
    (
        "straight",
        "Fig. 1b, 3b, 4b",
        "Straightened (relaxed) hair from 68 control hairs × 40 copies, side parting (paper §3.2)",
    ),
    (
        "curly",
        "Fig. 1a, 3a, 7c",
        "Short natural 4c coils as 16 textured shells (paper §3.1)",
    ),
    (
        "afro",
        "",
        "A rounded afro of 4b coils, 40 mm on the crown, as 32 shells with fins",
    ),
    (
        "fade",
        "",
        "A tapered fade: 4c coils full on top, down to 3 mm at the sides and nape",
    ),
    (
        "twists",
        "Fig. 1c, 5a",
        "Two-strand twists rooted in square parts, over a parted-hair cap (paper §3.3)",
    ),
    (
        "braids",
        "Fig. 1d, 3c, 5b",
        "Box braids, three wisps each, hanging past the shoulders",
    ),
    (
        "cornrows",
        "Fig. 5c",
        "Straight-back cornrows with a feed-in start, partings on the cap",
    ),
    (
        "cornrows-curved",
        "",
        "Cornrows curving sideways as they run back",
    ),
    (
        "cornrows-tails",
        "",
        "Cornrows that end in hanging braids at the nape",
    ),
    (
        "cornrows-puff",
        "",
        "Layers: cornrows over the front half, ending in an afro puff of 4b coils at the back",
    ),
    (
        "fringe-braids",
        "",
        "Layers: a straightened fringe over the forehead, box braids behind it",
    ),
    (
        "twists-over-curly",
        "",
        "Layers: two-strand twists hanging from a short 4c curly base",
    ),
    ("bald", "", "The head alone, no hair"),
    (
        "fig4a-control-hairs",
        "Fig. 4a",
        "The straight style's 68 control hairs alone, one wide strand each",
    ),
    (
        "fig6a-lambert-phong",
        "Fig. 6a",
        "Straight hair from behind, standard Lambert/Phong on cylinders, no shadows",
    ),
    (
        "fig6b-hair-model",
        "Fig. 6b",
        "Straight hair from behind, the paper's hair model on line primitives, no shadows",
    ),
    (
        "fig6c-shadow-map",
        "Fig. 6c",
        "Straight hair from behind with a 2048² shadow map, as the paper did",
    ),
    (
        "fig7a-unlit",
        "Fig. 7a",
        "Short curly shells close up, no illumination",
    ),
    (
        "fig7b-self-shadow",
        "Fig. 7b",
        "Short curly shells close up, self-shadowing only",
    ),
];

/// The default look: black hair, white highlights, deep brown skin, three lights.
pub fn default_look() -> Look {
    Look {
        hair_color: Vec3::new(0.020, 0.013, 0.010),
        spec_color: Vec3::new(1.0, 1.0, 1.0),
        skin_color: Vec3::new(0.12, 0.062, 0.036),
        background: Vec3::new(0.50, 0.52, 0.56),
        illumination: Illumination::default(),
        mode: IlluminationMode::Hair,
        lights: vec![
            Light {
                direction: Vec3::new(0.55, 0.75, 0.65),
                point: false,
                color: Vec3::splat(2.4),
            },
            Light {
                direction: Vec3::new(-0.7, 0.25, 0.4),
                point: false,
                color: Vec3::new(0.45, 0.5, 0.6),
            },
            Light {
                direction: Vec3::new(-0.2, 0.5, -1.0),
                point: false,
                color: Vec3::splat(0.5),
            },
        ],
        ambient: Vec3::splat(0.35),
        scalp_tint: 1.0,
    }
}

/// The paper's straightened style.
pub fn straight_hair() -> StraightHair {
    StraightHair {
        comb: CombParams::default(),
        strands: 68 * 40,
        width: 0.0006,
        length_jitter: 0.08,
        frizz: 0.004,
        taper_start: 0.7,
        deleted: Vec::new(),
        moves: Vec::new(),
        controls: Vec::new(),
    }
}

/// A layer region from u = `from` to `to` (forehead to nape), across the whole head.
fn front_back(from: f32, to: f32) -> Region {
    Region {
        u: [from, to],
        v: [0.0, 1.0],
        feather: 0.03,
    }
}

/// `s` renamed.
fn named(s: Style, name: &str) -> Style {
    Style {
        name: name.to_string(),
        ..s
    }
}

/// Looks up a preset by name; the error lists them all.
pub fn preset(name: &str) -> Result<Style> {
    let base = Style {
        name: name.to_string(),
        head: Head::default(),
        head_mesh: None,
        camera: Camera::default(),
        look: default_look(),
        layers: Vec::new(),
        shadows: Default::default(),
        seed: 1,
    };
    // Braided hair is packed and matte next to relaxed hair: a softer, broader highlight.
    let braid_look = Look {
        illumination: Illumination {
            ks: 0.16,
            n: 50.0,
            ..base.look.illumination
        },
        ..base.look.clone()
    };
    let braided = |layout: Layout, curve: CurveParams, camera: Camera| Style {
        layers: vec![HairLayer::new(Hair::Braids(BraidHair {
            layout,
            curve,
            cap: true,
        }))],
        camera,
        look: braid_look.clone(),
        ..base.clone()
    };
    let back = Camera {
        yaw: 150.0,
        pitch: 25.0,
        distance: 0.8,
        ..base.camera
    };
    let three_quarter = Camera {
        yaw: 130.0,
        pitch: 10.0,
        distance: 1.0,
        target: glam::Vec3::new(0.0, -0.1, 0.0),
        ..base.camera
    };
    let cornrow = CurveParams {
        end: EndStyle::Sealed,
        ..CurveParams::braid(0.012)
    };
    let dark_brown = |look: &Look| {
        let (hair_color, spec_color) =
            super::file::named_hair_color("dark-brown").expect("a named colour");
        // Coils point every way, so a strong highlight would sheen the whole head: keep it
        // to dim sparkles where a strand happens to face the half vector.
        let illumination = Illumination {
            ks: 0.06,
            n: 80.0,
            ..look.illumination
        };
        Look {
            hair_color,
            spec_color,
            illumination,
            ..look.clone()
        }
    };
    match name {
        "straight" => Ok(Style {
            layers: vec![HairLayer::new(Hair::Straight(straight_hair()))],
            ..base
        }),
        "curly" => Ok(Style {
            layers: vec![HairLayer::new(Hair::Curly(CoilType::T4c.params()))],
            look: dark_brown(&base.look),
            camera: Camera {
                yaw: 40.0,
                pitch: 15.0,
                distance: 0.7,
                ..base.camera
            },
            ..base
        }),
        "afro" => Ok(Style {
            layers: vec![HairLayer::new(Hair::Curly(CurlyParams {
                height: 40.0,
                shells: 32,
                shape: CurlyShape::Afro,
                ..CoilType::T4b.params()
            }))],
            look: {
                let (hair_color, spec_color) =
                    super::file::named_hair_color("black").expect("a named colour");
                Look {
                    hair_color,
                    spec_color,
                    ..dark_brown(&base.look)
                }
            },
            camera: Camera {
                yaw: 40.0,
                pitch: 10.0,
                distance: 0.9,
                ..base.camera
            },
            ..base
        }),
        "fade" => Ok(Style {
            layers: vec![HairLayer::new(Hair::Curly(CurlyParams {
                height: 18.0,
                shape: CurlyShape::Fade,
                ..CoilType::T4c.params()
            }))],
            look: dark_brown(&base.look),
            camera: Camera {
                yaw: 60.0,
                pitch: 12.0,
                distance: 0.75,
                ..base.camera
            },
            ..base
        }),
        "twists" => Ok(braided(
            Layout::Hanging {
                rows: 11,
                columns: 14,
                length: 0.2,
            },
            CurveParams::twist(0.011),
            three_quarter,
        )),
        "braids" => Ok(braided(
            Layout::Hanging {
                rows: 11,
                columns: 14,
                length: 0.42,
            },
            CurveParams::braid(0.01),
            three_quarter,
        )),
        "cornrows" => Ok(braided(
            Layout::Cornrows {
                rows: 10,
                wave: 0.0,
                feed_in: 0.45,
                tail: 0.0,
            },
            cornrow,
            back,
        )),
        "cornrows-curved" => Ok(braided(
            Layout::Cornrows {
                rows: 10,
                wave: 0.07,
                feed_in: 0.45,
                tail: 0.0,
            },
            cornrow,
            back,
        )),
        "cornrows-tails" => Ok(braided(
            Layout::Cornrows {
                rows: 8,
                wave: 0.0,
                feed_in: 0.45,
                tail: 0.25,
            },
            CurveParams {
                end: EndStyle::Tapered,
                ..CurveParams::braid(0.009)
            },
            Camera {
                yaw: 140.0,
                pitch: 15.0,
                distance: 1.0,
                target: glam::Vec3::new(0.0, -0.08, 0.0),
                ..base.camera
            },
        )),
        "cornrows-puff" => {
            let mut s = preset("cornrows")?;
            s.layers[0].region = front_back(0.0, 0.5);
            s.layers.push(HairLayer {
                name: "puff".into(),
                region: front_back(0.5, 1.0),
                hair: Hair::Curly(CurlyParams {
                    height: 45.0,
                    shells: 32,
                    shape: CurlyShape::Puff,
                    ..CoilType::T4b.params()
                }),
            });
            s.layers[0].name = "cornrows".into();
            s.camera = Camera {
                yaw: 115.0,
                pitch: 15.0,
                distance: 0.9,
                ..base.camera
            };
            Ok(named(s, name))
        }
        "fringe-braids" => {
            let mut s = preset("braids")?;
            s.layers[0].region = front_back(0.2, 1.0);
            s.layers.push(HairLayer {
                name: "fringe".into(),
                region: front_back(0.0, 0.2),
                hair: Hair::Straight(StraightHair {
                    comb: CombParams {
                        length: 0.1,
                        ..CombParams::default()
                    },
                    ..straight_hair()
                }),
            });
            s.camera = Camera {
                yaw: 25.0,
                pitch: 8.0,
                distance: 1.0,
                target: glam::Vec3::new(0.0, -0.1, 0.0),
                ..base.camera
            };
            Ok(named(s, name))
        }
        "twists-over-curly" => {
            let mut s = preset("curly")?;
            s.layers[0].name = "curly base".into();
            s.layers.push(HairLayer {
                name: "twists".into(),
                region: Region::ALL,
                hair: Hair::Braids(BraidHair {
                    layout: Layout::Hanging {
                        rows: 6,
                        columns: 8,
                        length: 0.15,
                    },
                    curve: CurveParams::twist(0.011),
                    cap: false,
                }),
            });
            s.camera = Camera {
                yaw: 125.0,
                pitch: 12.0,
                distance: 0.85,
                target: glam::Vec3::new(0.0, -0.07, 0.0),
                ..base.camera
            };
            Ok(named(s, name))
        }
        "bald" => Ok(Style {
            look: Look {
                scalp_tint: 0.0,
                ..base.look.clone()
            },
            ..base
        }),
        "fig4a-control-hairs" => {
            let mut s = preset("straight")?;
            let h = s.straight_mut().expect("straight hair");
            (h.strands, h.width, h.length_jitter, h.frizz) = (h.comb.count, 0.0015, 0.0, 0.0);
            Ok(named(s, name))
        }
        "fig6a-lambert-phong" | "fig6b-hair-model" | "fig6c-shadow-map" => {
            // The view of the paper's Fig. 6: the straight style from behind.
            let mut s = preset("straight")?;
            s.camera = Camera {
                yaw: 150.0,
                pitch: 12.0,
                ..Camera::default()
            };
            (s.look.mode, s.shadows.mode) = match name {
                "fig6a-lambert-phong" => (IlluminationMode::LambertPhong, ShadowMode::None),
                "fig6b-hair-model" => (IlluminationMode::Hair, ShadowMode::None),
                _ => (IlluminationMode::Hair, ShadowMode::ShadowMap),
            };
            Ok(named(s, name))
        }
        "fig7a-unlit" | "fig7b-self-shadow" => {
            // The close view of the paper's Fig. 7 (7c is the `curly` preset's shading).
            let mut s = preset("curly")?;
            s.camera = Camera {
                yaw: 30.0,
                pitch: 25.0,
                distance: 0.55,
                ..Camera::default()
            };
            let c = s.curly_mut().expect("curly hair");
            c.shading = if name == "fig7a-unlit" {
                ShellShading::Unlit
            } else {
                ShellShading::SelfShadow
            };
            Ok(named(s, name))
        }
        _ => {
            let names: Vec<&str> = PRESETS.iter().map(|p| p.0).collect();
            Err(Error::Input(format!(
                "unknown style '{name}'; the presets are: {}",
                names.join(", ")
            )))
        }
    }
}
