//! docs/STYLE_FORMAT.md's "meaning" and "allowed" columns are those of the scene's keys, the
//! table validation checks against, so no range is typed twice. `AFROHAIR_BLESS=1`
//! rewrites the document's cells from the table.

use afrohair::render::scene::keys::Key;
use afrohair::style::tables::key_tables;

const DOC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/STYLE_FORMAT.md");

/// The cells of a table row, without the outer pipes.
fn cells(line: &str) -> Vec<String> {
    let inner = line.trim().trim_start_matches('|').trim_end_matches('|');
    inner.split('|').map(|c| c.trim().to_string()).collect()
}

/// The row for `key` in the section under `heading`, as (line index, cells).
fn row(lines: &[String], heading: &str, prefix: &str, key: &Key) -> Option<(usize, Vec<String>)> {
    let start = lines.iter().position(|l| l.starts_with(heading))?;
    let cell = format!("| `{prefix}{}` |", key.name);
    lines[start + 1..]
        .iter()
        .take_while(|l| !l.starts_with('#'))
        .position(|l| l.starts_with(&cell))
        .map(|i| (start + 1 + i, cells(&lines[start + 1 + i])))
}

#[test]
fn the_style_format_quotes_every_key_and_range() {
    let text = std::fs::read_to_string(DOC).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let bless = std::env::var_os("AFROHAIR_BLESS").is_some();
    let mut wrong = Vec::new();
    for (heading, prefix, keys) in key_tables() {
        for key in keys {
            let Some((i, mut c)) = row(&lines, heading, prefix, key) else {
                wrong.push(format!("{heading}: no row for `{}`", key.name));
                continue;
            };
            let last = c.len() - 1;
            let (meaning, allowed) = (key.meaning.to_string(), key.allowed());
            if c[1] != meaning || c[last] != allowed {
                wrong.push(format!(
                    "{heading} `{}`: the document says {:?} / {:?}; the keys say {meaning:?} / {allowed:?}",
                    key.name, c[1], c[last]
                ));
                c[1] = meaning;
                c[last] = allowed;
                lines[i] = format!("| {} |", c.join(" | "));
            }
        }
    }
    if bless && !wrong.is_empty() {
        std::fs::write(DOC, lines.join("\n") + "\n").unwrap();
        return;
    }
    assert!(
        wrong.is_empty(),
        "{}\n(AFROHAIR_BLESS=1 cargo test --test style_format rewrites the document)",
        wrong.join("\n")
    );
}

#[test]
fn a_value_just_outside_each_range_is_refused_with_the_range() {
    // One key of each kind, through the file parser: the refusal quotes the table's range.
    for (toml, key, bad) in [
        (
            "[curly]\nheight_mm = BAD\n",
            afrohair::render::forms::curly::keys::height_mm,
            151.0,
        ),
        (
            "[camera]\npitch = BAD\n",
            afrohair::render::scene::keys::camera::pitch,
            -90.0,
        ),
        (
            "[shadows]\nslices = BAD\n",
            afrohair::render::scene::keys::shadows::slices,
            3.0,
        ),
    ] {
        let text = toml.replace("BAD", &format!("{bad}"));
        let e = afrohair::style::file::parse(&text, "t.toml")
            .err()
            .unwrap_or_else(|| panic!("{text} was accepted"))
            .to_string();
        let range = format!("between {} and {}", key.lo, key.hi);
        assert!(e.contains(&range) && e.contains(key.name), "{e}");
    }
}
