//! The viewer's scripted mode through a real X window and swapchain (Xvfb on CI): it shows
//! hair where hair should be, exits cleanly, leaks nothing and validates clean.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command};
use std::time::Duration;

/// An X display: the one in $DISPLAY, or a private Xvfb. None (with the reason printed)
/// where neither can be had.
struct Display {
    name: String,
    server: Option<Child>,
}

impl Drop for Display {
    fn drop(&mut self) {
        if let Some(s) = self.server.as_mut() {
            let _ = s.kill();
            let _ = s.wait();
        }
    }
}

fn display() -> Option<Display> {
    if let Ok(name) = std::env::var("DISPLAY") {
        if !name.is_empty() {
            return Some(Display { name, server: None });
        }
    }
    // One private server per test: tests run in parallel.
    static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    let name = format!(":{}", 60 + (std::process::id() * 4 + k) % 400);
    match Command::new("Xvfb")
        .args([
            name.as_str(),
            "-screen",
            "0",
            "1024x768x24",
            "-nolisten",
            "tcp",
        ])
        .spawn()
    {
        Ok(server) => {
            let socket = format!("/tmp/.X11-unix/X{}", &name[1..]);
            for _ in 0..50 {
                if Path::new(&socket).exists() {
                    break;
                }
                std::thread::sleep(Duration::from_millis(100));
            }
            Some(Display {
                name,
                server: Some(server),
            })
        }
        Err(e) => {
            eprintln!("SKIPPED: no $DISPLAY and no Xvfb ({e}); run tools/bootstrap");
            None
        }
    }
}

fn out_dir() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("viewer");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `afrohair view ARGS` on X display `display`, with validation on.
fn view_command(display: &Display, args: &[&str]) -> Command {
    common::require_vulkan();
    let runtime = out_dir().join("xdg");
    std::fs::create_dir_all(&runtime).unwrap();
    let mut c = Command::new(env!("CARGO_BIN_EXE_afrohair"));
    c.arg("view")
        .args(args)
        .env("DISPLAY", &display.name)
        .env("AFROHAIR_VALIDATION", "1")
        .env("XDG_RUNTIME_DIR", &runtime)
        .env_remove("WAYLAND_DISPLAY");
    c
}

/// Runs `afrohair view ARGS` on `display` with validation on; returns stderr.
fn view(display: &Display, args: &[&str]) -> String {
    let out = view_command(display, args)
        .output()
        .expect("the afrohair binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        out.status.success(),
        "afrohair view {args:?} exited with {:?} (4 = validation errors):\n{stderr}",
        out.status.code()
    );
    assert!(
        stderr.contains("GPU memory at exit: 0 bytes"),
        "the allocator did not come back to zero:\n{stderr}"
    );
    stderr
}

#[test]
fn scripted_view_shows_the_hair_and_exits_cleanly() {
    let Some(display) = display() else { return };
    let shot = out_dir().join("straight.png");
    let _ = std::fs::remove_file(&shot);
    let shot_arg = shot.to_string_lossy().to_string();
    view(
        &display,
        &[
            "--style",
            "straight",
            "--width",
            "320",
            "--height",
            "240",
            "--frames",
            "3",
            "--orbit",
            "120",
            "--screenshot",
            &shot_arg,
        ],
    );
    let img = image::open(&shot).expect("a screenshot").to_rgba8();
    assert_eq!(img.dimensions(), (320, 240));
    // Three frames at 120° per frame end on the head's right side (yaw 35 + 240 = 275°):
    // grey-black hair (neither skin nor background) over the middle, background in the
    // corners.
    let luma =
        |p: &image::Rgba<u8>| 0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32;
    let bg = *img.get_pixel(2, 2);
    let mut hair = 0;
    for y in 50..170 {
        for x in 90..190 {
            let p = img.get_pixel(x, y);
            let neutral = (p[0] as i32 - p[2] as i32).abs() < 20;
            if neutral && luma(p) + 25.0 < luma(&bg) {
                hair += 1;
            }
        }
    }
    assert!(
        hair > 6000,
        "only {hair} of 12000 pixels in the middle are hair"
    );
    assert!(luma(&bg) > 150.0, "the corner is not background: {bg:?}");
    assert_eq!(*img.get_pixel(317, 2), bg, "corners differ");
}

#[test]
fn scripted_view_survives_reloads_of_style_and_shaders() {
    let Some(display) = display() else { return };
    if !has_glslc() {
        return;
    }
    let style = out_dir().join("reload.toml");
    std::fs::write(&style, "base = \"bald\"\nname = \"reload test\"\n").unwrap();
    let style_arg = style.to_string_lossy().to_string();
    let stderr = view(
        &display,
        &[
            "--style-file",
            &style_arg,
            "--width",
            "160",
            "--height",
            "120",
            "--frames",
            "4",
            "--reload-every",
            "2",
        ],
    );
    assert!(stderr.contains("4 frames"), "{stderr}");
    assert!(stderr.contains("2 reloads"), "{stderr}");
}

fn copy_tree(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_tree(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

/// A copy of `glsl/` whose head shader paints the head magenta, and the edited file.
fn edited_glsl(name: &str) -> (PathBuf, PathBuf, String) {
    let glsl = out_dir().join(name);
    let _ = std::fs::remove_dir_all(&glsl);
    copy_tree(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("glsl"),
        &glsl,
    );
    let head = glsl.join("head/head.frag");
    let source = std::fs::read_to_string(&head).unwrap();
    let edited = source.replace(
        "out_color = vec4(color, 1.0);",
        "out_color = vec4(1.0, 0.0, 1.0, 1.0);",
    );
    assert_ne!(
        source, edited,
        "head.frag no longer ends as the test expects"
    );
    (glsl, head, edited)
}

/// A shader-edit run, where there is a display and glslc: the edited copy of `glsl/`
/// (`name`), its head shader and edited text, the screenshot path and the viewer's
/// arguments for `frames` frames (and `extra`).
struct EditRun {
    display: Display,
    head: PathBuf,
    edited: String,
    shot: PathBuf,
    args: Vec<String>,
}

fn edit_run(name: &str, frames: &str, extra: &[&str]) -> Option<EditRun> {
    let display = display()?;
    if !has_glslc() {
        return None;
    }
    let (glsl, head, edited) = edited_glsl(name);
    let shot = out_dir().join(format!("{name}.png"));
    let _ = std::fs::remove_file(&shot);
    let args = edit_run_args(frames, extra, &glsl, &shot);
    Some(EditRun {
        display,
        head,
        edited,
        shot,
        args,
    })
}

impl EditRun {
    fn args(&self) -> Vec<&str> {
        self.args.iter().map(String::as_str).collect()
    }
}

/// The arguments of a shader-edit run on the bald head: `frames` frames (and `extra`),
/// watching `glsl`, saving the last frame to `shot`.
fn edit_run_args(frames: &str, extra: &[&str], glsl: &Path, shot: &Path) -> Vec<String> {
    let mut args: Vec<String> = ["--style", "bald", "--width", "96", "--height", "72"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    args.extend(["--frames".into(), frames.into()]);
    args.extend(extra.iter().map(|s| s.to_string()));
    args.extend(["--glsl-dir".into(), glsl.to_string_lossy().to_string()]);
    args.extend(["--screenshot".into(), shot.to_string_lossy().to_string()]);
    args
}

fn assert_magenta_head(shot: &Path) {
    let img = image::open(shot).expect("a screenshot").to_rgba8();
    let p = img.get_pixel(48, 36);
    assert!(
        p[0] > 240 && p[1] < 15 && p[2] > 240,
        "the head is not drawn by the edited shader: {p:?}"
    );
}

fn has_glslc() -> bool {
    let ok = Command::new("glslc").arg("--version").output().is_ok();
    if !ok {
        eprintln!("SKIPPED: glslc is not installed (tools/bootstrap installs it)");
    }
    ok
}

/// The viewer starts from the shader sources, so an edit made before launch shows at once.
#[test]
fn the_viewer_starts_from_the_shader_sources() {
    let Some(run) = edit_run("glsl-edited-before", "2", &[]) else {
        return;
    };
    std::fs::write(&run.head, &run.edited).unwrap();
    let stderr = view(&run.display, &run.args());
    assert!(stderr.contains("compiled from"), "{stderr}");
    assert_magenta_head(&run.shot);
}

/// Hot reload rebuilds what a changed shader feeds, and only that: the rest is shared.
#[test]
fn an_edited_shader_shows_after_a_reload() {
    let Some(run) = edit_run("glsl-edited-during", "40", &["--reload-every", "5"]) else {
        return;
    };
    let mut child = view_command(&run.display, &run.args())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the afrohair binary runs");
    // Edit the shader once the viewer has compiled the unedited tree.
    let mut lines = std::io::BufRead::lines(std::io::BufReader::new(child.stderr.take().unwrap()));
    let mut stderr = String::new();
    for line in lines.by_ref() {
        let line = line.unwrap();
        stderr += &line;
        stderr += "\n";
        if line.contains("compiled from") {
            break;
        }
    }
    std::fs::write(&run.head, &run.edited).unwrap();
    for line in lines {
        stderr += &line.unwrap();
        stderr += "\n";
    }
    let status = child.wait().unwrap();
    assert!(status.success(), "{stderr}");
    assert!(stderr.contains("GPU memory at exit: 0 bytes"), "{stderr}");
    // One reload rebuilds the head's pipelines alone (one per renderer: the full-quality
    // one and the viewer's one-sample one); the others rebuild nothing.
    assert!(stderr.contains(" 2 of "), "{stderr}");
    assert!(stderr.contains(" 0 of "), "{stderr}");
    assert_magenta_head(&run.shot);
}

#[test]
fn scripted_view_runs_on_wayland_too() {
    // A private headless Weston; skipped (with the reason) where Weston is not installed.
    let runtime = out_dir().join(format!("wayland-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&runtime);
    std::fs::create_dir_all(&runtime).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&runtime, std::fs::Permissions::from_mode(0o700)).unwrap();
    let socket = "afrohair-test";
    let server = Command::new("weston")
        .args([
            "--backend=headless-backend.so",
            &format!("--socket={socket}"),
            "--width=640",
            "--height=480",
            "--idle-time=0",
        ])
        .env("XDG_RUNTIME_DIR", &runtime)
        .env_remove("DISPLAY")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn();
    let Ok(mut server) = server else {
        eprintln!("SKIPPED: weston is not installed (tools/bootstrap installs it)");
        return;
    };
    for _ in 0..50 {
        if runtime.join(socket).exists() {
            break;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let shot = out_dir().join("wayland.png");
    let _ = std::fs::remove_file(&shot);
    let out = Command::new(env!("CARGO_BIN_EXE_afrohair"))
        .args([
            "view", "--style", "curly", "--width", "240", "--height", "180",
        ])
        .args(["--frames", "3", "--screenshot", &shot.to_string_lossy()])
        .env("WAYLAND_DISPLAY", socket)
        .env("XDG_RUNTIME_DIR", &runtime)
        .env("AFROHAIR_VALIDATION", "1")
        .env_remove("DISPLAY")
        .output()
        .expect("the afrohair binary runs");
    let _ = server.kill();
    let _ = server.wait();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        out.status.success(),
        "exit {:?}:\n{stderr}",
        out.status.code()
    );
    assert!(stderr.contains("window on Wayland"), "{stderr}");
    assert!(stderr.contains("GPU memory at exit: 0 bytes"), "{stderr}");
    let img = image::open(&shot).expect("a screenshot").to_rgba8();
    assert_eq!(img.dimensions(), (240, 180));
    // Dark-brown curls on the crown, background in the corner.
    let (top, corner) = (img.get_pixel(110, 40), img.get_pixel(2, 2));
    let luma =
        |p: &image::Rgba<u8>| 0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32;
    assert!(
        luma(top) + 60.0 < luma(corner),
        "crown {top:?} vs background {corner:?}"
    );
}

#[test]
fn a_lost_device_is_replaced_and_the_view_kept() {
    let Some(display) = display() else { return };
    let run = |lost_at: Option<&str>, name: &str| {
        let shot = out_dir().join(name);
        let _ = std::fs::remove_file(&shot);
        let shot_arg = shot.to_string_lossy().to_string();
        let args = [
            "--style",
            "straight",
            "--width",
            "160",
            "--height",
            "120",
            "--frames",
            "3",
            "--orbit",
            "100",
            "--screenshot",
            &shot_arg,
        ];
        let mut c = view_command(&display, &args);
        if let Some(at) = lost_at {
            c.env("AFROHAIR_INJECT_DEVICE_LOST", at);
        }
        let out = c.output().expect("the afrohair binary runs");
        let stderr = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(out.status.success(), "{:?}:\n{stderr}", out.status.code());
        assert!(stderr.contains("GPU memory at exit: 0 bytes"), "{stderr}");
        (image::open(&shot).expect("a screenshot").to_rgba8(), stderr)
    };
    let (clean, _) = run(None, "not-lost.png");
    // Submission 6 is the second frame (the full-quality and one-sample renderers make
    // two each first): the first was shown, the orbit has begun.
    let (recovered, stderr) = run(Some("6"), "lost.png");
    assert!(
        stderr.contains("VK_ERROR_DEVICE_LOST")
            && stderr.contains("the view, style and settings are kept")
            && stderr.contains("the GPU was lost 1 time(s)"),
        "{stderr}"
    );
    // The same three frames were shown in the end, from the same camera.
    assert!(stderr.contains("3 frames"), "{stderr}");
    let diff: u64 = clean
        .as_raw()
        .iter()
        .zip(recovered.as_raw())
        .map(|(a, b)| a.abs_diff(*b) as u64)
        .sum();
    let mean = diff as f64 / clean.as_raw().len() as f64;
    assert!(
        mean < 0.5,
        "the recovered view differs: mean {mean:.2} per channel"
    );
}

/// The viewer orbits at whatever quality holds its frame rate, then, once the view rests,
/// refines to the full-quality frame: the screenshot taken then is `afrohair render`'s
/// image of the same view. Strands, shells and wisps all have coarser levels; each preset
/// here has some of them.
#[test]
fn the_refined_frame_matches_a_render_of_the_same_view() {
    let Some(display) = display() else { return };
    let gpu = common::gpu();
    for name in ["straight", "twists-over-curly"] {
        let shot = out_dir().join(format!("refined-{name}.png"));
        let _ = std::fs::remove_file(&shot);
        let shot_arg = shot.to_string_lossy().to_string();
        let stderr = view(
            &display,
            &[
                "--style",
                name,
                "--width",
                "256",
                "--height",
                "192",
                "--frames",
                "4",
                "--orbit",
                "25",
                "--no-vsync",
                "--screenshot",
                &shot_arg,
            ],
        );
        assert!(
            stderr.contains("quality while moving:") && stderr.contains("refined to full quality"),
            "{stderr}"
        );
        let shown = image::open(&shot).expect("a screenshot").to_rgba8();
        let style = afrohair::style::preset(name).expect("a preset");
        // Four frames, the camera turned 25° after each of the first three.
        let mut camera = style.camera;
        camera.yaw += 75.0;
        let rendered = common::render(&gpu, &style, 256, 192, Some(camera));
        let mean = common::flip_mean(&shown, &rendered);
        assert!(
            mean < 0.05,
            "{name}: the refined frame differs from the render by FLIP mean {mean:.4}"
        );
    }
    common::assert_clean(&gpu);
}
