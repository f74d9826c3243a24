//! A corpus of malformed style files (tests/malformed/): each must be refused with its
//! intended message, naming the file, the line and column and the key, and never panic.
//! Each file's first line is `# expect: LINE:COL | text | text ...`.

use afrohair::style::file::parse;
use std::path::PathBuf;

#[test]
fn every_malformed_file_gets_its_intended_error() {
    let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/malformed"));
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("the corpus folder")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 25, "only {} malformed files", files.len());
    let mut failures = Vec::new();
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let text = std::fs::read_to_string(path).unwrap();
        let spec = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{name} has no `# expect:` line"));
        let mut parts = spec.split(" | ");
        let place = format!("{name}:{}", parts.next().unwrap());
        let wanted: Vec<&str> = parts.collect();
        let result = std::panic::catch_unwind(|| parse(&text, &name));
        let message = match result {
            Err(_) => {
                failures.push(format!("{name}: PANICKED"));
                continue;
            }
            Ok(Ok(_)) => {
                failures.push(format!("{name}: accepted"));
                continue;
            }
            Ok(Err(e)) => e.to_string(),
        };
        if !message.starts_with(&place) {
            failures.push(format!("{name}: does not start with {place}: {message}"));
        }
        for w in wanted {
            if !message.contains(w) {
                failures.push(format!("{name}: lacks '{w}': {message}"));
            }
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}
