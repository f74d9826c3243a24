//! The renderer library stands on its own: without its default features it builds without
//! the window system, the plotter, the progress bar or the argument parser. (It does use
//! serde_json: it writes glTF's JSON.)

use std::process::Command;

fn cargo(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO"))
        .args(args)
        .args([
            "--manifest-path",
            concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"),
        ])
        .output()
        .expect("cargo runs")
}

#[test]
fn the_library_needs_no_window_plot_or_cli_crates() {
    let o = cargo(&[
        "tree",
        "--offline",
        "--no-default-features",
        "--edges",
        "normal",
        "--prefix",
        "none",
    ]);
    let tree = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(tree.lines().any(|l| l.starts_with("ash ")), "{tree}");
    for heavy in ["winit", "plotters", "indicatif", "clap", "ash-window"] {
        assert!(
            !tree.lines().any(|l| l.starts_with(&format!("{heavy} "))),
            "the library without default features pulls in {heavy}:\n{tree}"
        );
    }
}

#[test]
fn the_library_builds_without_default_features() {
    let o = cargo(&[
        "build",
        "--offline",
        "--quiet",
        "--no-default-features",
        "--lib",
    ]);
    assert!(
        o.status.success(),
        "cargo build --no-default-features --lib failed:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
}
