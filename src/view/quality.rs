//! Adaptive quality: the viewer's ladder of cheaper frames, and the governor that picks a
//! rung to hold the target frame rate while the view moves, and refines to full quality,
//! one rung a frame, once it rests.

use crate::render::Detail;

/// One rung of the ladder: what a frame at this quality renders.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level {
    /// Internal resolution as a fraction of the window's side (upscaled to the window).
    pub scale: f32,
    /// 4× MSAA (the full-quality render's), else one sample.
    pub msaa: bool,
    /// Geometric detail: strands, shells, wisp rings and sides (see [`Detail`]).
    pub detail: Detail,
}

/// The ladder, full quality first. Each rung costs about half to two thirds of the one
/// above it on lavapipe, where a frame's cost follows its pixels and its triangles.
pub const LADDER: [Level; 8] = [
    Level::new(1.0, true, 0),
    Level::new(1.0, false, 0),
    Level::new(0.75, false, 1),
    Level::new(0.6, false, 1),
    Level::new(0.5, false, 2),
    Level::new(0.4, false, 2),
    Level::new(0.3, false, 3),
    Level::new(0.22, false, 3),
];

/// The coarsest rung.
pub const COARSEST: usize = LADDER.len() - 1;

impl Level {
    const fn new(scale: f32, msaa: bool, lod: u32) -> Level {
        Level {
            scale,
            msaa,
            detail: Detail { lod },
        }
    }

    /// The internal render size for a window of `size` pixels (at least 16 on a side).
    pub fn size(&self, (w, h): (u32, u32)) -> (u32, u32) {
        let s = |v: u32| ((v as f32 * self.scale).round() as u32).clamp(16.min(v), v);
        (s(w), s(h))
    }
}

/// How the title bar and the scripted report name rung `index`.
pub fn describe(index: usize) -> String {
    let l = &LADDER[index.min(COARSEST)];
    if index == 0 {
        return "full quality".into();
    }
    format!(
        "quality {}/{} ({:.0}% res, {}, detail {})",
        COARSEST - index + 1,
        LADDER.len(),
        l.scale * 100.0,
        if l.msaa { "4× MSAA" } else { "1 sample" },
        l.detail.lod
    )
}

/// Picks the rung of each frame from the frame times measured at each.
#[derive(Debug, Clone)]
pub struct Governor {
    /// Seconds a frame may take while the view moves.
    budget: f64,
    /// The rung of the next frame.
    level: usize,
    /// Smoothed frame time measured at each rung, where one has been.
    cost: [Option<f64>; LADDER.len()],
    /// How many frames each cost was measured over. The first frame at a rung often pays
    /// for something once (a new scene's build, the first draw of a coarser mesh), so it
    /// only stands until the second replaces it, and a finer rung measured once is tried
    /// again where its pixels say it should fit.
    samples: [u32; LADDER.len()],
    /// How many moving frames were drawn at each rung.
    held: [u64; LADDER.len()],
    /// The rung the last moving frame picked for the frame after it: where the next
    /// movement starts from, not from wherever refining had got to.
    moving_level: usize,
}

impl Governor {
    /// A governor holding `fps` frames a second, starting from `start`.
    pub fn new(fps: f64, start: usize) -> Governor {
        Governor {
            budget: 1.0 / fps.max(0.1),
            level: start.min(COARSEST),
            cost: [None; LADDER.len()],
            samples: [0; LADDER.len()],
            held: [0; LADDER.len()],
            moving_level: start.min(COARSEST),
        }
    }

    /// The rung for the next frame, now that it is known whether the view moves: a view
    /// that starts moving again goes back at once to the rung its last movement picked.
    pub fn pick(&mut self, moving: bool) -> usize {
        if moving {
            self.level = self.level.max(self.moving_level);
        }
        self.level
    }

    /// The rung for the next frame.
    pub fn level(&self) -> usize {
        self.level
    }

    /// Records that a frame at rung `level` took `seconds`, with the view `moving` (it
    /// changed since the frame before, or a drag is under way), and picks the next rung.
    pub fn frame(&mut self, level: usize, seconds: f64, moving: bool) {
        let c = &mut self.cost[level];
        *c = Some(match *c {
            Some(old) if self.samples[level] >= 2 => 0.6 * old + 0.4 * seconds,
            _ => seconds,
        });
        self.samples[level] = self.samples[level].saturating_add(1);
        if !moving {
            // At rest: one rung finer each frame, until the full-quality frame.
            self.level = level.saturating_sub(1);
            return;
        }
        self.held[level] += 1;
        let cost = self.cost[level].unwrap_or(seconds);
        self.level = if cost > self.budget && level < COARSEST {
            // Two rungs at once when far over: each rung is roughly a 1.5× step.
            (level + if cost > 2.0 * self.budget { 2 } else { 1 }).min(COARSEST)
        } else if level > 0 && self.estimate(level - 1, cost) < 0.8 * self.budget {
            level - 1
        } else {
            level
        };
        // Not the rung just drawn: `pick` would take every moving frame back to it, and
        // the ladder could never be climbed while the view moves.
        self.moving_level = self.level;
    }

    /// The frame time expected at rung `finer` from the one measured just below it: its
    /// own measurement where there are two or more, else the coarser's times the pixel
    /// ratio (or the one measurement, where that is less).
    fn estimate(&self, finer: usize, coarser_cost: f64) -> f64 {
        let (a, b) = (LADDER[finer], LADDER[finer + 1]);
        let ratio =
            (a.scale * a.scale) / (b.scale * b.scale) * if a.msaa && !b.msaa { 2.0 } else { 1.0 };
        let by_pixels = coarser_cost * ratio.max(1.2) as f64;
        match self.cost[finer] {
            Some(c) if self.samples[finer] >= 2 => c,
            Some(c) => c.min(by_pixels),
            None => by_pixels,
        }
    }

    /// The rung most moving frames were drawn at (the coarsest when none moved).
    pub fn settled(&self) -> usize {
        let mut best = COARSEST;
        for (i, &n) in self.held.iter().enumerate() {
            if n > self.held[best] {
                best = i;
            }
        }
        if self.held.iter().all(|&n| n == 0) {
            return self.level;
        }
        best
    }

    /// Forgets the measured costs (a new scene or window size costs differently).
    pub fn forget(&mut self) {
        self.cost = [None; LADDER.len()];
        self.samples = [0; LADDER.len()];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slow_frames_step_down_and_fast_ones_step_up() {
        let mut g = Governor::new(10.0, 0);
        // 0.35 s a frame at full quality is far over 0.1 s: two rungs coarser.
        g.frame(0, 0.35, true);
        assert_eq!(g.level(), 2);
        g.frame(2, 0.15, true);
        assert_eq!(g.level(), 3);
        // Fast here, and rung 2 was measured over the budget only once: tried again.
        g.frame(3, 0.03, true);
        assert_eq!(g.level(), 2);
        g.frame(2, 0.15, true);
        assert_eq!(g.level(), 3);
        // Over the budget twice: stay.
        g.frame(3, 0.03, true);
        assert_eq!(g.level(), 3);
        // 0.03 s at an unmeasured neighbour's: the rung above is expected well under it.
        let mut g = Governor::new(10.0, 5);
        g.frame(5, 0.03, true);
        assert_eq!(g.level(), 4);
    }

    #[test]
    fn a_moving_view_climbs_to_the_finest_rung_that_holds_the_rate() {
        // As the viewer drives it: pick, draw, record. Frames cost a fixed 20 ms plus
        // 200 ms at full resolution, scaled by the rung's pixels (and halved without MSAA).
        let cost = |l: usize| {
            let r = LADDER[l];
            0.02 + 0.2 * f64::from(r.scale * r.scale) * if r.msaa { 1.0 } else { 0.5 }
        };
        let mut g = Governor::new(10.0, COARSEST);
        let mut drawn = Vec::new();
        for _ in 0..20 {
            let l = g.pick(true);
            g.frame(l, cost(l), true);
            drawn.push(l);
        }
        // Rung 3 (60 %, about 56 ms) holds 10 fps; rung 2 (75 %, 76 ms) is expected over
        // 80 % of the budget from rung 3's time by the pixel ratio, so it is not tried.
        assert_eq!(*drawn.last().unwrap(), 3, "rungs drawn: {drawn:?}");
        assert!(
            drawn.iter().all(|&l| cost(l) <= 0.1),
            "rungs drawn: {drawn:?}"
        );
        assert_eq!(g.settled(), 3);
    }

    #[test]
    fn a_first_slow_frame_at_a_rung_is_not_held_against_it() {
        let mut g = Governor::new(10.0, COARSEST);
        // A new scene's first frame is slow; the next is what the rung costs.
        g.frame(COARSEST, 0.75, true);
        assert_eq!(g.level(), COARSEST);
        g.frame(COARSEST, 0.02, true);
        assert_eq!(g.level(), COARSEST - 1);
        // The first frame at rung 6 pays once (0.2 s): back to 7, then tried again.
        g.frame(6, 0.2, true);
        assert_eq!(g.level(), COARSEST);
        g.frame(COARSEST, 0.02, true);
        assert_eq!(g.level(), 6);
        // Measured twice over the budget: not tried again.
        g.frame(6, 0.2, true);
        assert_eq!(g.level(), COARSEST);
        for _ in 0..5 {
            g.frame(COARSEST, 0.02, true);
            assert_eq!(g.level(), COARSEST);
        }
    }

    #[test]
    fn rest_refines_one_rung_a_frame_to_full_quality() {
        let mut g = Governor::new(10.0, COARSEST);
        for expected in (0..COARSEST).rev() {
            g.frame(g.level(), 5.0, false);
            assert_eq!(g.level(), expected);
        }
        assert_eq!(g.level(), 0);
        g.frame(0, 5.0, false);
        assert_eq!(g.level(), 0);
    }

    #[test]
    fn moving_again_starts_from_the_rung_the_last_movement_held() {
        let mut g = Governor::new(10.0, 5);
        g.frame(5, 0.09, true);
        assert_eq!(g.level(), 5);
        for _ in 0..5 {
            let l = g.pick(false);
            g.frame(l, 1.0, false);
        }
        assert_eq!(g.level(), 0);
        // A drag begins: not a multi-second full-quality frame first.
        assert_eq!(g.pick(true), 5);
    }

    #[test]
    fn settled_is_the_rung_most_moving_frames_held() {
        let mut g = Governor::new(10.0, 4);
        for _ in 0..5 {
            g.frame(4, 0.09, true);
        }
        g.frame(4, 0.09, false);
        assert_eq!(g.settled(), 4);
    }

    #[test]
    fn sizes_follow_the_scale_and_never_vanish() {
        assert_eq!(LADDER[0].size((1280, 720)), (1280, 720));
        assert_eq!(LADDER[4].size((1280, 720)), (640, 360));
        assert_eq!(LADDER[COARSEST].size((20, 10)), (16, 10));
    }
}
