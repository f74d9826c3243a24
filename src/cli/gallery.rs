//! `afrohair gallery`: every preset into a folder with a contact sheet.

use super::common::{check_size, open_gpu, validation_result};
use afrohair::error::Result;
use afrohair::render::{RenderSettings, Renderer};
use afrohair::style::{self, presets};
use std::path::PathBuf;
use std::time::Instant;

pub(crate) fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

pub(crate) fn gallery(
    device: Option<String>,
    head: Option<afrohair::model::heads::HeadChoice>,
    out: PathBuf,
    width: u32,
    height: u32,
) -> Result<()> {
    check_size(width, height)?;
    let started = Instant::now();
    afrohair::output::create_dir(&out)?;
    // One device and one set of pipelines for every preset; the GPU serializes the work.
    let gpu = open_gpu(device)?;
    let mut renderer = Renderer::new(&gpu)?;
    let bar = indicatif::ProgressBar::new(presets::PRESETS.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let mut cards = String::new();
    for presets::Preset {
        name,
        figure,
        about,
        ..
    } in presets::PRESETS
    {
        bar.set_message(format!("rendering {name}"));
        let t = Instant::now();
        let style = super::common::with_head(style::preset(name)?, head);
        let scene = renderer.prepare(&style)?;
        let settings = RenderSettings {
            width,
            height,
            camera: style.camera,
            regenerate: false,
            detail: afrohair::render::Detail::FULL,
            light_height: height,
        };
        let rendered = renderer.render(&scene, &settings)?;
        let file = format!("{name}.png");
        afrohair::output::write_png(&out.join(&file), &rendered.image)?;
        let secs = t.elapsed().as_secs_f64();
        let gpu_ms: f64 = rendered.passes.iter().map(|p| p.micros).sum::<f64>() / 1e3;
        // The field holds a paper figure ("Fig. …") or a catalogue tag ("braids", "locs").
        let figure = match *figure {
            "" => "beyond the paper".to_string(),
            f if f.starts_with("Fig.") => format!("paper {f}"),
            tag => format!("beyond the paper: {tag}"),
        };
        cards.push_str(&format!(
            "<figure><img src=\"{file}\" alt=\"{name}\"><figcaption><b>{name}</b> · {} · {secs:.1} s ({gpu_ms:.0} ms GPU)<br>{}</figcaption></figure>\n",
            html_escape(&figure),
            html_escape(about)
        ));
        bar.inc(1);
    }
    bar.finish_with_message("done");
    let html = format!(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>afrohair gallery</title><style>\
         body{{font-family:sans-serif;background:#222;color:#ddd;margin:2em}}\
         figure{{display:inline-block;margin:0 1em 1.5em 0;vertical-align:top;width:{w}px}}\
         img{{width:{w}px}} figcaption{{font-size:14px;line-height:1.4}}</style></head><body>\n\
         <h1>afrohair gallery</h1><p>{n} presets at {width}×{height} on {dev} ({drv}), {total:.1} s in all.</p>\n{cards}</body></html>\n",
        w = width.min(480),
        n = presets::PRESETS.len(),
        dev = html_escape(&gpu.info.name),
        drv = html_escape(&gpu.info.driver),
        total = started.elapsed().as_secs_f64(),
    );
    afrohair::output::write_atomic(&out.join("index.html"), html.as_bytes())?;
    log::info!(
        "gallery of {} presets in {} ({:.1} s)",
        presets::PRESETS.len(),
        out.join("index.html").display(),
        started.elapsed().as_secs_f64()
    );
    drop(renderer);
    validation_result(&gpu)
}
