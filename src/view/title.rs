//! The title bar: frame rate, frame time, per-pass GPU times, the layers, and news.

use super::{App, Stats, CONTROLS};
use std::time::{Duration, Instant};

impl App {
    /// Twice a second: frame rate, CPU frame time and per-pass GPU times in the title bar.
    pub(super) fn update_title(&mut self, force: bool) {
        let now = Instant::now();
        let since = *self.stats.since.get_or_insert(now);
        if !force && now.duration_since(since) < Duration::from_millis(500) {
            return;
        }
        let s = &mut self.stats;
        let n = s.frames.max(1) as f64;
        let secs = now.duration_since(since).as_secs_f64().max(1e-6);
        let style = self
            .shown
            .as_ref()
            .map_or(self.base.name.as_str(), |(st, _)| st.name.as_str());
        let mut title = if self.help {
            format!("afrohair — {}", CONTROLS.replace('\n', " · "))
        } else {
            let passes: Vec<String> = s
                .passes
                .iter()
                .map(|(name, t)| format!("{name} {:.1}", t / n))
                .collect();
            // Layers by key, those switched off struck through with a minus.
            let layers: Vec<String> = self
                .base
                .layers
                .iter()
                .enumerate()
                .take(9)
                .map(|(i, l)| {
                    let off = if self.layers.hidden.contains(&i) {
                        "-"
                    } else {
                        ""
                    };
                    format!("{}:{off}{}", i + 1, l.name)
                })
                .collect();
            format!(
                "afrohair — {style} [{}] — {} — {:.1} fps, frame {:.0} ms — GPU ms: {} — H: help",
                layers.join(" "),
                super::quality::describe(s.level),
                s.frames as f64 / secs,
                s.cpu_ms / n,
                passes.join(", ")
            )
        };
        if self.report.device_losses > 0 {
            title = format!(
                "{title} — GPU lost and recovered ({}×), view kept",
                self.report.device_losses
            );
        }
        if let Some(e) = &self.error {
            title = format!("afrohair — ERROR: {} — {title}", e.replace('\n', " | "));
        }
        if title != s.title {
            if let Some(w) = &self.window {
                w.set_title(&title);
            }
            s.title = title;
        }
        *s = Stats {
            since: Some(now),
            level: s.level,
            title: std::mem::take(&mut s.title),
            ..Stats::default()
        };
    }
}
