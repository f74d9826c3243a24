//! The command line as a user meets it: clear errors, non-zero exits, no half-written files.

mod common;

use std::process::{Command, Output};

/// The binary, with validation on (and the run stopped with one message if there is no
/// Vulkan to validate with).
fn bin() -> Command {
    common::require_vulkan();
    let mut c = Command::new(env!("CARGO_BIN_EXE_afrohair"));
    c.env("AFROHAIR_VALIDATION", "1");
    c
}

fn afrohair(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `name` in a scratch directory of its own, removed when the result is dropped.
fn tmp(name: &str) -> common::Scratch {
    common::Scratch::new("cli", name)
}

/// Runs `afrohair` with the words of `before`, `path`, then the words of `after`.
fn afrohair_at(before: &str, path: &std::path::Path, after: &str) -> Output {
    let path = path.to_str().expect("a UTF-8 path");
    let args: Vec<&str> = before
        .split_whitespace()
        .chain([path])
        .chain(after.split_whitespace())
        .collect();
    afrohair(&args)
}

/// The elements of a JSON array.
fn entries(v: &serde_json::Value) -> impl Iterator<Item = &serde_json::Value> {
    v.as_array().expect("an array").iter()
}

/// The JSON in the file at `path`.
fn read_json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn assert_fails(args: &[&str], code: i32, needle: &str) {
    let o = afrohair(args);
    let err = stderr(&o);
    assert_eq!(
        o.status.code(),
        Some(code),
        "{args:?} → {:?}\n{err}",
        o.status
    );
    assert!(
        err.contains(needle),
        "{args:?}: stderr lacks '{needle}':\n{err}"
    );
    assert!(!err.contains("panicked"), "{args:?} panicked:\n{err}");
}

#[test]
fn bad_input_gives_clear_errors() {
    let out = tmp("never.png");
    let out = out.to_str().unwrap();
    let cases: &[(&[&str], i32, &str)] = &[
        (&["render", "--style", "mohawk", "--out", "OUT"][..], 2, "unknown style 'mohawk'; the presets are: straight, curly, twa, afro, tapered-afro, high-top-fade, fade, afro-puffs, puff, twists, braids, knotless-braids, braided-ponytail, fulani-braids, jumbo-braids, senegalese-twists, locs, loc-updo, starter-locs, finger-coils, bantu-knots, flat-twists, cornrows"),
        (&["render", "--strands", "0", "--out", "OUT"][..], 2, "--strands must be between 1 and"),
        (&["render", "--strands", "-5", "--out", "OUT"][..], 2, "--strands must be between 1 and"),
        (&["render", "--control-hairs", "0", "--out", "OUT"][..], 2, "--control-hairs must be between 1"),
        (&["render", "--yaw", "nan", "--out", "OUT"][..], 2, "camera.yaw must be a finite number"),
        (&["render", "--length-cm", "inf", "--out", "OUT"][..], 2, "straight.length_cm must be a finite number"),
        (&["render", "--light-dir", "1,nan,0", "--out", "OUT"][..], 2, "not a finite number"),
        (&["render", "--width", "0", "--out", "OUT"][..], 2, "--width and --height must be between 1 and 8192"),
        (&["render", "--delete-strand", "9999", "--out", "OUT"][..], 2, "strand indices run from 0 to 2719"),
        (&["render", "--move-point", "3:0:1,0,0", "--out", "OUT"][..], 2, "points run from 1 to 15"),
        (&["render", "--style", "bald", "--strands", "10", "--out", "OUT"][..], 2, "has no straightened hair"),
        (&["render", "--out", "/nonexistent-dir/x.png"][..], 2, "folder /nonexistent-dir does not exist"),
        (&["render", "--device", "no-such-gpu", "--out", "OUT"][..], 3, "no device matches 'no-such-gpu'"),
    ];
    for (args, code, needle) in cases {
        let mut args = args.to_vec();
        if args.last() == Some(&"OUT") {
            *args.last_mut().unwrap() = out;
        }
        assert_fails(&args, *code, needle);
    }
    assert!(
        !std::path::Path::new(out).exists(),
        "no output was written for bad input"
    );
}

#[test]
fn render_writes_a_png_atomically() {
    let out = tmp("bald.png");
    let o = afrohair_at("render --style bald --width 64 --height 48 --out", &out, "");
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&out).unwrap();
    assert_eq!((img.width(), img.height()), (64, 48));
    let leftovers: Vec<_> = std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    assert!(stderr(&o).contains("GPU"), "timings are reported on stderr");
}

#[test]
fn devices_lists_lavapipe_as_usable() {
    let o = afrohair(&["devices"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("usable"), "{text}");
    assert!(text.lines().any(|l| l.contains("(default)")), "{text}");
}

#[test]
fn gallery_renders_every_preset_with_an_index() {
    let dir = tmp("gallery");
    let o = afrohair_at("gallery --out", &dir, "--width 96 --height 54");
    assert!(o.status.success(), "{}", stderr(&o));
    let index = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for afrohair::style::presets::Preset { name, figure, .. } in afrohair::style::presets::PRESETS {
        let img = image::open(dir.join(format!("{name}.png"))).unwrap();
        assert_eq!((img.width(), img.height()), (96, 54));
        assert!(
            index.contains(&format!("src=\"{name}.png\"")),
            "index lacks {name}"
        );
        assert!(index.contains(figure), "index lacks {figure}");
    }
}

#[test]
fn bench_reports_passes_floors_and_json() {
    let json = tmp("bench.json");
    let trace = tmp("trace.json");
    let o = afrohair(&[
        "bench",
        "--style",
        "straight",
        "--frames",
        "2",
        "--warmup",
        "1",
        "--width",
        "64",
        "--height",
        "48",
        "--json",
        json.to_str().unwrap(),
        "--trace",
        trace.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(
        table.contains("strand expansion") && table.contains("floors (same run)"),
        "{table}"
    );
    let v: serde_json::Value = read_json(&json);
    assert!(v["device"].is_string() && v["driver"].is_string());
    let names: Vec<&str> = v["passes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "strand expansion",
            "opacity shadow maps",
            "head",
            "strands",
            "readback"
        ]
    );
    for p in v["passes"].as_array().unwrap() {
        let (min, med, max) = (
            p["min_us"].as_f64().unwrap(),
            p["median_us"].as_f64().unwrap(),
            p["max_us"].as_f64().unwrap(),
        );
        assert!(min <= med && med <= max, "{p}");
    }
    assert!(
        v["passes"][0]["ratio"].as_f64().unwrap() > 0.0,
        "expansion has a copy-floor ratio"
    );
    // The strand buffer: STRAND_POINTS (32) vec4 per strand.
    let written = v["passes"][0]["bytes_written"].as_f64().unwrap();
    assert!(written > 0.0 && written % 512.0 == 0.0, "{written}");
    for floor in ["copy_gb_per_s", "store_gb_per_s", "blend_quad_us"] {
        assert!(v["floors"][floor].as_f64().unwrap() > 0.0, "{floor}");
    }
    assert!(table.contains("compute shader that only stores"), "{table}");
    assert!(v["frame"]["median_us"].as_f64().unwrap() > 0.0);
    let t: serde_json::Value = read_json(&trace);
    let complete = entries(&t["traceEvents"])
        .filter(|e| e["ph"] == "X")
        .count();
    assert_eq!(complete, 2 * 5, "five passes in each of two frames");
    // Each pass runs from where the one before it ended, so the passes add up to the whole
    // frame: lavapipe stamps the start of a pass drawn on the previous pass's targets near
    // the end of its drawing (src/gpu/profiler.rs).
    let passes: Vec<(f64, f64)> = entries(&t["traceEvents"])
        .filter(|e| e["ph"] == "X")
        .map(|e| (e["ts"].as_f64().unwrap(), e["dur"].as_f64().unwrap()))
        .collect();
    for frame in passes.chunks(5) {
        for w in frame.windows(2) {
            assert!(
                (w[1].0 - (w[0].0 + w[0].1)).abs() < 0.01,
                "a gap: {frame:?}"
            );
        }
    }
}

#[test]
fn bench_refuses_zero_frames() {
    assert_fails(
        &["bench", "--frames", "0"],
        2,
        "--frames must be 1..=100000",
    );
}

#[test]
fn bench_sweep_writes_a_csv_row_per_value_and_pass_and_a_plot() {
    let dir = tmp("sweep");
    let _ = std::fs::remove_dir_all(&dir);
    let dir_arg = dir.to_string_lossy().to_string();
    let o = afrohair(&[
        "bench",
        "--style",
        "bald",
        "--sweep",
        "resolution=36,72",
        "--frames",
        "1",
        "--warmup",
        "0",
        "--sweep-dir",
        &dir_arg,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("sweep-bald-resolution.csv")).expect("a CSV");
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("resolution,pass,median_us,min_us,max_us")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    for value in ["36", "72"] {
        let of_value: Vec<_> = rows.iter().filter(|r| r[0] == value).collect();
        assert!(
            of_value.iter().any(|r| r[1] == "head") && of_value.iter().any(|r| r[1] == "frame"),
            "value {value} lacks the head pass or the frame: {csv}"
        );
        for r in of_value {
            let us: f64 = r[2].parse().expect("a number");
            assert!(us > 0.0, "non-positive time in {r:?}");
        }
    }
    let plot = image::open(dir.join("sweep-bald-resolution.png")).expect("a PNG plot");
    assert_eq!((plot.width(), plot.height()), (960, 600));
}

#[test]
fn bench_sweep_refuses_bad_specs_before_using_the_gpu() {
    assert_fails(
        &["bench", "--sweep", "hairs=1,2"],
        2,
        "'hairs' cannot be swept; use one of strands",
    );
    assert_fails(
        &["bench", "--sweep", "strands=100,lots"],
        2,
        "'lots' is not a positive number",
    );
    assert_fails(
        &["bench", "--style", "bald", "--sweep", "shells=8,16"],
        2,
        "style 'bald' has no curly hair",
    );
}

#[test]
fn bench_reports_pipeline_statistics_where_they_are_on() {
    // Forced on for lavapipe, where they are off by default; the bald head is the frame
    // lavapipe counts without crashing.
    let json = tmp("stats.json");
    let json_arg = json.to_string_lossy().to_string();
    let o = bin()
        .args(["bench", "--style", "bald", "--frames", "1", "--warmup", "0"])
        .args(["--width", "64", "--height", "48", "--json", &json_arg])
        .env("AFROHAIR_PIPELINE_STATISTICS", "1")
        .output()
        .expect("the binary runs");
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = read_json(&json);
    let head = entries(&v["passes"])
        .find(|p| p["name"] == "head")
        .expect("a head pass");
    let s = &head["pipeline_statistics"];
    let n = |k: &str| s[k].as_u64().unwrap_or_else(|| panic!("no {k} in {s}"));
    // The head mesh is thousands of triangles, each with three vertex invocations at
    // most (indexed vertices are shared), and it covers pixels.
    assert!(n("input_primitives") > 1000, "{s}");
    assert!(n("vertex_invocations") <= 3 * n("input_primitives"), "{s}");
    assert!(
        n("vertex_invocations") > 0 && n("fragment_invocations") > 0,
        "{s}"
    );
    assert_eq!(
        n("compute_invocations"),
        0,
        "the head pass runs no compute: {s}"
    );
}

#[test]
fn counts_past_the_memory_limit_are_refused_before_allocation() {
    let out = tmp("too-big.png");
    let _ = std::fs::remove_file(&out);
    let out_arg = out.to_string_lossy().to_string();
    let o = bin()
        .args(["render", "--style", "straight", "--strands", "200000"])
        .args(["--width", "64", "--height", "48", "--out", &out_arg])
        .env("AFROHAIR_GPU_MEMORY_MB", "64")
        .output()
        .expect("the binary runs");
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(6), "{err}");
    assert!(err.contains("out of GPU memory"), "{err}");
    // 200,000 strands × 32 points × 16 bytes = 97.7 MiB, past a 64 MiB limit (and
    // within the 128 MiB lavapipe binds as one storage buffer).
    assert!(
        err.contains("'strands' needs 97.7 MB") && err.contains("limit of 64.0 MB"),
        "{err}"
    );
    assert!(!out.exists(), "a refused render left {}", out.display());
}

#[test]
fn presets_show_prints_a_file_that_renders_the_same_style() {
    let o = afrohair(&["presets", "--show", "afro"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let back = afrohair::style::file::parse(&text, "afro.toml").expect("it parses");
    assert_eq!(back, afrohair::style::preset("afro").unwrap());
    assert_fails(
        &["presets", "--show", "mohawk"],
        2,
        "unknown style 'mohawk'",
    );
}

/// `afrohair render` of the bald head at 32×24, extra arguments after.
fn render_small(extra: &[&str]) -> Output {
    let mut args = vec![
        "render", "--style", "bald", "--width", "32", "--height", "24",
    ];
    args.extend_from_slice(extra);
    afrohair(&args)
}

#[test]
fn out_dash_writes_the_png_to_standard_output() {
    let o = render_small(&["--out", "-"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::load_from_memory(&o.stdout).expect("stdout holds a PNG");
    assert_eq!((img.width(), img.height()), (32, 24));
    assert!(
        stderr(&o).contains("wrote standard output"),
        "{}",
        stderr(&o)
    );
    assert!(!std::path::Path::new("-").exists(), "no file named '-'");
}

#[test]
fn special_files_are_written_in_place_never_replaced() {
    use std::os::unix::fs::FileTypeExt;
    // /dev/null takes the PNG and stays a device.
    let o = render_small(&["--out", "/dev/null"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let m = std::fs::metadata("/dev/null").unwrap();
    assert!(
        m.file_type().is_char_device(),
        "/dev/null is still a device"
    );
    // /dev/full refuses the write: a clear error, a non-zero exit, the device kept.
    let o = render_small(&["--out", "/dev/full"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("cannot write /dev/full") && err.contains("No space left"),
        "{err}"
    );
    assert!(std::fs::metadata("/dev/full")
        .unwrap()
        .file_type()
        .is_char_device());
    // /dev/stdout (a symlink into /proc) reaches the pipe the test reads.
    let o = render_small(&["--out", "/dev/stdout"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(image::load_from_memory(&o.stdout).unwrap().width(), 32);
    assert!(std::fs::symlink_metadata("/dev/stdout")
        .unwrap()
        .file_type()
        .is_symlink());
    // A FIFO gets the bytes through it, and stays a FIFO.
    let fifo = tmp("out.fifo");
    let _ = std::fs::remove_file(&fifo);
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let reader = {
        let fifo = fifo.to_path_buf();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    let o = render_small(&["--out", fifo.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = reader.join().unwrap();
    assert_eq!(image::load_from_memory(&bytes).unwrap().width(), 32);
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn a_symlink_stays_a_symlink_and_its_target_is_replaced() {
    let target = tmp("link-target.png");
    let link = tmp("link.png");
    std::fs::write(&target, b"old").unwrap();
    let _ = std::fs::remove_file(&link);
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = render_small(&["--out", link.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let m = std::fs::symlink_metadata(&link).unwrap();
    assert!(
        m.file_type().is_symlink(),
        "the link was replaced by a file"
    );
    assert_eq!(image::open(&target).unwrap().width(), 32);
}

#[test]
fn a_folder_as_out_is_refused() {
    let dir = tmp("a-folder");
    std::fs::create_dir_all(&dir).unwrap();
    let o = render_small(&["--out", dir.to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("is a folder"), "{err}");
    assert!(dir.is_dir());
}

#[test]
fn the_default_output_name_follows_the_style() {
    let dir = tmp("default-names");
    std::fs::create_dir_all(&dir).unwrap();
    let run_in = |args: &[&str]| {
        bin()
            .current_dir(&dir)
            .args(["render", "--width", "32", "--height", "24"])
            .args(args)
            .output()
            .unwrap()
    };
    // A file without a `name` key: its file name.
    std::fs::write(dir.join("my-look.toml"), "base = \"bald\"\n").unwrap();
    let o = run_in(&["--style-file", "my-look.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("my-look.png").is_file(), "{}", stderr(&o));
    assert!(
        !dir.join("straight.png").exists(),
        "not the --style default"
    );
    // A `name` key wins, made safe as a file name.
    std::fs::write(
        dir.join("other.toml"),
        "base = \"bald\"\nname = \"Sunday best/v2\"\n",
    )
    .unwrap();
    let o = run_in(&["--style-file", "other.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("Sunday-best-v2.png").is_file(), "{}", stderr(&o));
    // A preset: its name.
    let o = run_in(&["--style", "bald"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("bald.png").is_file());
}

#[test]
fn a_lost_device_has_its_own_exit_code_and_leaves_no_file() {
    let out = tmp("lost.png");
    let _ = std::fs::remove_file(&out);
    // Submissions 1 and 2 build the blank light maps; 3 is the frame.
    for at in ["1", "3"] {
        let o = bin()
            .args([
                "render", "--style", "straight", "--width", "32", "--height", "24",
            ])
            .args(["--out", out.to_str().unwrap()])
            .env("AFROHAIR_INJECT_DEVICE_LOST", at)
            .output()
            .unwrap();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(5), "{err}");
        assert!(
            err.contains("VK_ERROR_DEVICE_LOST") && err.contains("nothing was written"),
            "{err}"
        );
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "a lost device left {}", out.display());
    }
}

#[test]
fn help_lists_every_environment_variable_and_exit_code() {
    let o = afrohair(&["--help"]);
    let text = String::from_utf8_lossy(&o.stdout);
    let mut sources = String::new();
    for dir in ["src", "src/gpu", "src/render", "src/view", "src/style"] {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "rs") {
                sources += &std::fs::read_to_string(p).unwrap();
            }
        }
    }
    // Every AFROHAIR_* the program reads is in --help.
    let mut read = Vec::new();
    for (i, _) in sources.match_indices("\"AFROHAIR_") {
        let name: String = sources[i + 1..]
            .chars()
            .take_while(|c| c.is_ascii_uppercase() || *c == '_')
            .collect();
        if !read.contains(&name) {
            read.push(name);
        }
    }
    assert!(read.len() >= 5, "{read:?}");
    for name in &read {
        assert!(text.contains(name.as_str()), "--help lacks {name}:\n{text}");
    }
    for code in [
        "2 bad input",
        "3 no usable",
        "4 validation",
        "5 the GPU was lost",
        "6 out of GPU memory",
    ] {
        assert!(
            text.contains(code),
            "--help lacks exit code '{code}':\n{text}"
        );
    }
}

#[test]
fn a_headless_run_prints_no_error_lines() {
    let out = tmp("headless.png");
    let o = bin()
        .args([
            "render", "--style", "straight", "--width", "32", "--height", "24",
        ])
        .args(["--out", out.to_str().unwrap()])
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("DISPLAY")
        .output()
        .unwrap();
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let noise: Vec<&str> = err
        .lines()
        .filter(|l| l.to_lowercase().contains("error"))
        .collect();
    assert!(noise.is_empty(), "a successful run printed {noise:?}");
}

#[test]
fn bench_json_to_standard_output_is_json_alone() {
    let o = afrohair(&[
        "bench", "--style", "bald", "--frames", "1", "--warmup", "0", "--width", "32", "--height",
        "24", "--json", "-",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("stdout is JSON alone");
    assert!(v["device"].is_string(), "{v}");
    assert!(
        stderr(&o).contains("floors (same run)"),
        "the table went to stderr"
    );
}

#[test]
fn render_help_quotes_the_ranges_validation_checks() {
    let o = afrohair(&["render", "--help"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    use afrohair::render::forms::{curly::keys as curly, straight::keys as straight};
    use afrohair::render::scene::keys::shadows;
    for key in [
        curly::shells,
        curly::density,
        shadows::slices,
        straight::strands,
    ] {
        assert!(
            text.contains(&key.help()),
            "render --help lacks {}:\n{text}",
            key.help()
        );
    }
    // A value the help says is out of range is refused, quoting the same range.
    let o = afrohair(&[
        "render",
        "--style",
        "curly",
        "--shells",
        "65",
        "--out",
        "/dev/null",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("between 1 and 64"), "{}", stderr(&o));
}

#[test]
fn head_picks_a_built_in_bust_and_refuses_unknown_names() {
    let out = tmp("male-bust.png");
    let o = afrohair_at(
        "--head male render --style bald --width 64 --height 48 --out",
        &out,
        "",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(image::open(&out).is_ok());
    assert_fails(
        &["render", "--head", "nope", "--out", "/dev/null"],
        2,
        "female, male, procedural",
    );
}

#[test]
fn export_writes_the_formats_asked_for_and_refuses_unknown_ones() {
    let dir = tmp("export-curly");
    let _ = std::fs::remove_dir_all(&dir);
    let o = afrohair_at("export --style curly --out", &dir, "--format glb,usd");
    assert!(o.status.success(), "{}", stderr(&o));
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    // Nothing half-written left beside them.
    assert_eq!(names, ["hair.usda", "meshes.glb", "textures"]);
    let log = stderr(&o);
    assert!(
        log.contains("meshes.glb") && log.contains("glTF binary"),
        "{log}"
    );

    let o = afrohair_at("export --style curly --out", &dir, "--format fbx");
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("fbx") && e.contains("glb") && e.contains("usd"),
        "{e}"
    );

    // A folder that cannot be made: under a file.
    let file = tmp("export-not-a-folder");
    std::fs::write(&file, b"x").unwrap();
    let o = afrohair_at("export --style straight --out", &file.join("sub"), "");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("export-not-a-folder"), "{}", stderr(&o));
}
