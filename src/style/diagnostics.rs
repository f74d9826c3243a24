//! What a style file's error messages add: a suggestion for a misspelt key, and the
//! line and column of a key path.

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// "did you mean" for toml's "unknown field `x`, expected one of `a`, `b`" messages.
pub(super) fn suggest(message: &str) -> Option<String> {
    let unknown = message.split("unknown field `").nth(1)?.split('`').next()?;
    let expected = message.split("expected").nth(1)?;
    let best = expected
        .split('`')
        .skip(1)
        .step_by(2)
        .min_by_key(|cand| edit_distance(unknown, cand))?;
    (edit_distance(unknown, best) <= 3).then(|| format!("did you mean `{best}`?"))
}

/// 1-based line and column of `table.key` in the source, by a light scan of the text.
/// Line and column of key path `path` in `text`: `camera.pitch`, `lights[1].color` (the
/// second `[[lights]]` table) or `straight.move[0].point`; a path naming a table alone
/// (`straight.move[0]`) points at that table's header.
// Long: one scan of the TOML text, tracking tables, arrays of tables and keys.
pub(super) fn locate(text: &str, path: &str) -> Option<(usize, usize)> {
    // `name[i]` → (name, Some(i)).
    let indexed = |p: &str| match p.split_once('[') {
        Some((name, rest)) => (
            name.to_string(),
            rest.trim_end_matches(']').parse::<usize>().ok(),
        ),
        None => (p.to_string(), None),
    };
    let find = |table: &str, index: Option<usize>, key: Option<&str>| {
        let (mut current, mut seen) = (String::new(), 0usize);
        for (i, line) in text.lines().enumerate() {
            let t = line.trim();
            if t.starts_with('[') {
                current = t.trim_matches(|c| c == '[' || c == ']').trim().to_string();
                if current == table {
                    seen += 1;
                    if key.is_none() && index.is_none_or(|n| seen == n + 1) {
                        return Some((i + 1, 1));
                    }
                }
                continue;
            }
            let here = current == table && index.is_none_or(|n| seen == n + 1);
            if let Some(k) = key {
                if here && t.split('=').next().is_some_and(|x| x.trim() == k) {
                    return Some((i + 1, line.find(k).unwrap_or(0) + 1));
                }
            }
        }
        None
    };
    // `layer[2].straight.width_mm`: look inside the third `[[layer]]` block, whose
    // sub-tables are headed `[layer.straight]`, `[[layer.straight.control]]`.
    if let Some(rest) = path.strip_prefix("layer[") {
        let (k, inner) = match rest.split_once("].") {
            Some((k, inner)) => (k, Some(inner)),
            None => (rest.trim_end_matches(']'), None),
        };
        let k: usize = k.parse().ok()?;
        let lines: Vec<&str> = text.lines().collect();
        let starts: Vec<usize> = (0..lines.len())
            .filter(|&i| {
                lines[i]
                    .trim()
                    .trim_matches(|c| c == '[' || c == ']')
                    .trim()
                    == "layer"
                    && lines[i].trim().starts_with("[[")
            })
            .collect();
        let first = *starts.get(k)?;
        let block: Vec<String> = lines[first + 1..]
            .iter()
            .take_while(|l| {
                let t = l.trim();
                !t.starts_with('[')
                    || t.trim_matches(|c| c == '[' || c == ']')
                        .trim()
                        .starts_with("layer.")
            })
            .map(|l| {
                let t = l.trim_start();
                if t.starts_with('[') {
                    l.replacen("layer.", "", 1)
                } else {
                    l.to_string()
                }
            })
            .collect();
        let sub = block.join("\n");
        return match inner.and_then(|inner| locate(&sub, inner)) {
            Some((line, col)) => Some((first + 1 + line, col)),
            None => Some((first + 1, 1)),
        };
    }
    // `lights[1].color.y` is a component of the `color` key.
    let path = ["x", "y", "z"]
        .iter()
        .find_map(|c| path.strip_suffix(&format!(".{c}")))
        .unwrap_or(path);
    let (table, key) = path.rsplit_once('.').unwrap_or(("", path));
    let (table, index) = indexed(table);
    find(&table, index, Some(key))
        .or_else(|| {
            let (whole, index) = indexed(path);
            find(&whole, index, None)
        })
        // `straight.region.u` is a field of the inline table `region`: try its parent.
        .or_else(|| {
            path.rsplit_once('.')
                .and_then(|(parent, _)| locate(text, parent))
        })
}
