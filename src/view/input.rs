//! Keys and the mouse: orbit, pan, zoom, the light, layers and modes.

use super::{App, CONTROLS};
use crate::model::curly::CurlyParams;
use crate::model::curly::ShellShading;
use crate::render::scene::{IlluminationMode, ShadowMode};
use crate::style::presets;
use glam::{Mat3, Vec3};
use winit::event::MouseButton;
use winit::event_loop::ActiveEventLoop;
use winit::keyboard::{Key, NamedKey};

impl App {
    // Long: one arm per key binding, the table `--help` and the title show.
    pub(super) fn key(&mut self, event_loop: &ActiveEventLoop, key: &Key, shift: bool) {
        let key_light = self.key_light();
        let t = &mut self.tweaks;
        let cycle = |i: usize, n: usize| if shift { (i + n - 1) % n } else { (i + 1) % n };
        match key {
            Key::Named(NamedKey::Escape) => event_loop.exit(),
            Key::Named(NamedKey::Tab) => {
                let n = presets::PRESETS.len();
                let i = if self.preset_index == usize::MAX {
                    0
                } else {
                    cycle(self.preset_index, n)
                };
                self.preset_index = i;
                self.reload(true, None);
                self.camera = self.base.camera;
                self.layers.hidden.clear();
            }
            Key::Named(NamedKey::ArrowLeft | NamedKey::ArrowRight) => {
                let angle = if matches!(key, Key::Named(NamedKey::ArrowLeft)) {
                    -10f32
                } else {
                    10.0
                };
                let l = t.light.unwrap_or(key_light);
                t.light = Some(Mat3::from_rotation_y(angle.to_radians()) * l);
            }
            Key::Named(NamedKey::ArrowUp | NamedKey::ArrowDown) => {
                let l = t.light.unwrap_or(key_light);
                let up = matches!(key, Key::Named(NamedKey::ArrowUp));
                let axis = Vec3::Y.cross(l).normalize_or(Vec3::X);
                let angle = if up { -10f32 } else { 10.0 };
                t.light = Some(Mat3::from_axis_angle(axis, angle.to_radians()) * l);
            }
            Key::Character(ch) => match ch.as_str() {
                "q" | "Q" => event_loop.exit(),
                "h" | "H" => {
                    self.help = !self.help;
                    if self.help {
                        println!("{CONTROLS}");
                    }
                    self.update_title(true);
                }
                "r" | "R" => self.camera = self.base.camera,
                "1" | "2" | "3" | "4" | "5" | "6" | "7" | "8" | "9" => {
                    let i = ch.parse::<usize>().unwrap_or(1) - 1;
                    if i < self.base.layers.len() {
                        match self.layers.hidden.iter().position(|&h| h == i) {
                            Some(k) => {
                                self.layers.hidden.remove(k);
                            }
                            None => self.layers.hidden.push(i),
                        }
                    }
                }
                "i" | "I" => {
                    use IlluminationMode as M;
                    let all = [M::Hair, M::KajiyaKay, M::LambertPhong, M::Unlit];
                    let now = t.illumination.unwrap_or(self.base.look.mode);
                    let i = all.iter().position(|m| *m == now).unwrap_or(0);
                    t.illumination = Some(all[cycle(i, all.len())]);
                }
                "u" | "U" => {
                    use ShellShading as S;
                    let all = [S::Unlit, S::SelfShadow, S::Full];
                    let now = t
                        .shell_shading
                        .or(self.base.first::<CurlyParams>().map(|c| c.shading))
                        .unwrap_or(S::Full);
                    let i = all.iter().position(|m| *m == now).unwrap_or(2);
                    t.shell_shading = Some(all[cycle(i, all.len())]);
                }
                "m" | "M" => {
                    use ShadowMode as M;
                    let all = [M::Osm, M::DeepOpacity, M::ShadowMap, M::None];
                    let now = t.shadows.unwrap_or(self.base.shadows.mode);
                    let i = all.iter().position(|m| *m == now).unwrap_or(0);
                    t.shadows = Some(all[cycle(i, all.len())]);
                }
                "+" | "=" | "-" => {
                    if let Some(c) = self.base.first::<CurlyParams>() {
                        let n = t.shells.unwrap_or(c.shells) as i64;
                        let step = if ch == "-" { -2 } else { 2 };
                        t.shells = Some((n + step).clamp(2, 64) as u32);
                    }
                }
                "]" => t.density_scale = (t.density_scale * 1.25).min(8.0),
                "[" => t.density_scale = (t.density_scale / 1.25).max(0.125),
                "p" | "P" => self.pending_screenshot = true,
                "v" | "V" => {
                    if let Some(p) = self.presenter.as_mut() {
                        let on = !p.vsync();
                        if let Err(e) = p.set_vsync(on) {
                            self.fatal = Some(e);
                            event_loop.exit();
                        }
                    }
                }
                _ => {}
            },
            _ => {}
        }
    }

    pub(super) fn key_light(&self) -> Vec3 {
        self.base
            .look
            .lights
            .first()
            .map_or(Vec3::Y, |l| l.direction.normalize_or(Vec3::Y))
    }

    pub(super) fn mouse_moved(&mut self, x: f64, y: f64) {
        let (dx, dy) = ((x - self.cursor.0) as f32, (y - self.cursor.1) as f32);
        self.cursor = (x, y);
        match self.drag {
            Some((MouseButton::Left, _)) => {
                self.camera.yaw -= dx * 0.4;
                self.camera.pitch = (self.camera.pitch + dy * 0.3).clamp(-85.0, 85.0);
            }
            Some((MouseButton::Right, _)) => {
                let c = self.camera;
                let forward = (c.target - c.eye()).normalize_or(Vec3::NEG_Z);
                let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
                let up = right.cross(forward);
                let scale = c.distance * 0.0015;
                self.camera.target += (-right * dx + up * dy) * scale;
            }
            _ => {}
        }
    }
}
