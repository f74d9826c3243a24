//! One frame of the viewer: the rung the governor picks, the render and its present, and
//! what the frame's times and a scripted run do after it.

use super::present::Presented;
use super::{quality, resident_bytes, App};
use crate::error::Result;
use crate::render::{RenderSettings, Rendered, Renderer};
use std::path::PathBuf;
use std::time::{Duration, Instant};
use winit::event_loop::ActiveEventLoop;

impl App {
    /// Draws a frame, where one is due: at the quality rung that holds the frame rate while
    /// the view moves, one rung finer a frame at rest.
    pub(super) fn frame(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        let Some(presenter) = self.presenter.as_mut() else {
            return Ok(());
        };
        let (w, h) = presenter.extent();
        if w == 0 || h == 0 {
            std::thread::sleep(Duration::from_millis(50));
            return Ok(());
        }
        let started = Instant::now();
        let changed = self.refresh_scene();
        let Some((_, scene)) = &self.shown else {
            std::thread::sleep(Duration::from_millis(50));
            self.update_title(true);
            return Ok(());
        };
        if changed {
            // A new scene costs what it costs: measure the rungs again.
            self.governor.forget();
        }
        // Moving: the view changed since the last frame, or a drag or a new scene may be
        // about to change it again.
        let moving = changed || self.drag.is_some() || self.shown_camera != Some(self.camera);
        let level = self.governor.pick(moving);
        if !moving && level == 0 && self.stats.level == 0 && self.options.frames.is_none() {
            // At rest and refined: the window shows the full-quality frame already.
            std::thread::sleep(Duration::from_millis(10));
            self.update_title(false);
            return Ok(());
        }
        let rung = quality::LADDER[level];
        let (rw, rh) = rung.size((w, h));
        let settings = RenderSettings {
            width: rw,
            height: rh,
            camera: self.camera,
            regenerate: false,
            detail: rung.detail,
            // The maps keep the window's size as the rungs change.
            light_height: h,
        };
        let renderer = renderer_for(&mut self.renderer, &mut self.fast, rung.msaa);
        let rendered = renderer.render(scene, &settings)?;
        let presenter = self.presenter.as_mut().expect("a presenter");
        let presented = presenter.present(&rendered.image)?;
        if presented == Presented::Rebuilt {
            self.governor.forget();
            return Ok(());
        }
        self.shown_camera = Some(self.camera);
        let seconds = started.elapsed().as_secs_f64();
        self.governor.frame(level, seconds, moving);
        log::trace!(
            "frame at rung {level} ({}): {:.1} ms; next rung {}",
            if moving { "moving" } else { "at rest" },
            seconds * 1e3,
            self.governor.level()
        );
        self.stats.level = level;
        if let Some(rested) = self.settling {
            // Scripted frames done: the view rests until the full-quality frame is shown.
            let refine = self.report.refine.get_or_insert((0.0, 0));
            refine.1 += 1;
            if level == 0 {
                refine.0 = rested.elapsed().as_secs_f64();
                self.finish(event_loop, &rendered.image)?;
            }
            return Ok(());
        }
        self.report.frames += 1;
        self.count(&rendered, started);
        self.script(event_loop, &rendered.image, level)
    }

    /// Adds a frame's times to the title's statistics and the scripted run's report.
    fn count(&mut self, rendered: &Rendered, started: Instant) {
        let frames = self.report.frames;
        let s = &mut self.stats;
        s.frames += 1;
        s.cpu_ms += started.elapsed().as_secs_f64() * 1000.0;
        for p in &rendered.passes {
            match s.passes.iter_mut().find(|(n, _)| *n == p.name) {
                Some((_, t)) => *t += p.micros / 1000.0,
                None => s.passes.push((p.name.clone(), p.micros / 1000.0)),
            }
        }
        self.update_title(false);
        if frames == 1 {
            self.report.gpu_bytes.0 = self.gpu.allocated_bytes();
            self.report.rss.0 = resident_bytes();
            self.first_frame = Some(Instant::now());
        }
        self.report.frame_seconds = self.first_frame.map_or(0.0, |t| t.elapsed().as_secs_f64());
        self.report.gpu_bytes.1 = self.gpu.allocated_bytes();
        self.report.rss.1 = resident_bytes();
        if frames <= 10 {
            self.report.rss_warm_peak.0 = self.report.rss.1;
        }
        self.report.rss_warm_peak.1 = self.report.rss_warm_peak.1.max(self.report.rss.1);
        self.report.settled_level = self.governor.settled();
    }

    /// What a scripted run does after each frame (turn, reload, stop, refine first), and a
    /// screenshot asked for with the key.
    fn script(
        &mut self,
        event_loop: &ActiveEventLoop,
        image: &image::RgbaImage,
        level: usize,
    ) -> Result<()> {
        let frames = self.report.frames;
        self.camera.yaw += self.options.orbit;
        if let Some(n) = self.options.reload_every {
            if frames.is_multiple_of(n) {
                self.reload(self.options.style_file.is_some(), Some(&[]));
            }
        }
        if let Some(n) = self.options.frames {
            if frames >= n {
                // The camera stays where the last frame had it.
                self.camera.yaw -= self.options.orbit;
                match self.options.screenshot.is_some() && level != 0 {
                    // Rest, and refine to the full-quality frame before the screenshot.
                    true => self.settling = Some(Instant::now()),
                    false => self.finish(event_loop, image)?,
                }
            }
        }
        if std::mem::take(&mut self.pending_screenshot) {
            self.screenshots += 1;
            let path = PathBuf::from(format!("afrohair-view-{}.png", self.screenshots));
            crate::output::write_png(&path, image)?;
            log::info!("wrote {}", path.display());
        }
        Ok(())
    }

    /// The end of a scripted run: the screenshot, if asked for, then exit.
    fn finish(&mut self, event_loop: &ActiveEventLoop, image: &image::RgbaImage) -> Result<()> {
        if let Some(path) = &self.options.screenshot {
            crate::output::write_png(path, image)?;
            log::info!("wrote {}", path.display());
        }
        event_loop.exit();
        Ok(())
    }
}

/// The renderer of a rung with or without MSAA (the one-sample `fast` one, where there is
/// one), lent the other's light maps so that the two draw them once between them.
fn renderer_for<'a>(
    full: &'a mut Renderer,
    fast: &'a mut Option<Renderer>,
    msaa: bool,
) -> &'a mut Renderer {
    match (fast, msaa) {
        (Some(fast), false) => {
            full.lend_light_maps(fast);
            fast
        }
        (Some(fast), true) => {
            fast.lend_light_maps(full);
            full
        }
        (None, _) => full,
    }
}
