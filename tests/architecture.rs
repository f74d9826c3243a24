//! The layout rules of docs/ARCHITECTURE.md that a machine can check: no import cycle
//! among the modules of `src/`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Every module of the library and the binary by path (`render::frame`), with its source.
fn modules() -> BTreeMap<String, String> {
    fn walk(dir: &Path, root: &Path, out: &mut BTreeMap<String, String>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, root, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p.strip_prefix(root).unwrap().with_extension("");
                let mut parts: Vec<String> = rel
                    .iter()
                    .map(|s| s.to_string_lossy().into_owned())
                    .collect();
                if parts.last().is_some_and(|l| l == "mod") {
                    parts.pop();
                }
                if parts == ["lib"] || parts == ["main"] {
                    continue;
                }
                // Comments may name any module; only code counts.
                let text = std::fs::read_to_string(&p).unwrap();
                let code: Vec<&str> = text
                    .lines()
                    .filter(|l| !l.trim_start().starts_with("//"))
                    .collect();
                out.insert(parts.join("::"), code.join("\n"));
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = BTreeMap::new();
    walk(&root, &root, &mut out);
    out
}

/// The modules `name` (whose source is `code`) refers to through `crate::`, `super::` or
/// `self::` paths, other than itself, its parents and its children.
fn imports(name: &str, is_dir: bool, code: &str, all: &BTreeMap<String, String>) -> Vec<String> {
    let mut found = BTreeSet::new();
    let bytes = code.as_bytes();
    for start in ["crate::", "super::", "self::"] {
        for (i, _) in code.match_indices(start) {
            if i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_') {
                continue;
            }
            let path: String = code[i..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            let mut segs: Vec<&str> = path.split("::").filter(|s| !s.is_empty()).collect();
            // The module a path starts from: a folder's mod.rs is its own `self`.
            let mut base: Vec<&str> = name.split("::").collect();
            if !is_dir {
                base.pop();
            }
            match segs.first() {
                Some(&"crate") => base.clear(),
                Some(&"super") => {
                    if is_dir {
                        base.pop();
                    }
                    while segs.get(1) == Some(&"super") {
                        base.pop();
                        segs.remove(0);
                    }
                }
                _ => {
                    if !is_dir {
                        base = name.split("::").collect();
                    }
                }
            }
            let full: Vec<&str> = base.into_iter().chain(segs.into_iter().skip(1)).collect();
            if let Some(m) = (1..=full.len())
                .rev()
                .map(|k| full[..k].join("::"))
                .find(|m| all.contains_key(m))
            {
                let related = m == name
                    || name.starts_with(&format!("{m}::"))
                    || m.starts_with(&format!("{name}::"));
                if !related {
                    found.insert(m);
                }
            }
        }
    }
    found.into_iter().collect()
}

#[test]
fn no_module_of_src_imports_itself_back() {
    let all = modules();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph: BTreeMap<&str, Vec<String>> = all
        .iter()
        .map(|(name, code)| {
            let dir = root.join(name.replace("::", "/")).join("mod.rs").exists();
            (name.as_str(), imports(name, dir, code, &all))
        })
        .collect();
    assert!(
        graph
            .get("render::frame")
            .is_some_and(|i| i.iter().any(|m| m == "render::prepared")),
        "the checker sees imports: {graph:?}"
    );
    // Depth-first search for a path back to where it started.
    fn back<'a>(
        graph: &'a BTreeMap<&str, Vec<String>>,
        from: &'a str,
        at: &'a str,
        path: &mut Vec<&'a str>,
        seen: &mut BTreeSet<&'a str>,
    ) -> bool {
        for next in graph.get(at).into_iter().flatten() {
            if next == from {
                path.push(next);
                return true;
            }
            if seen.insert(next) {
                path.push(next);
                if back(graph, from, next, path, seen) {
                    return true;
                }
                path.pop();
            }
        }
        false
    }
    for &m in graph.keys() {
        let mut path = vec![m];
        if back(&graph, m, m, &mut path, &mut BTreeSet::new()) {
            panic!("an import cycle: {}", path.join(" → "));
        }
    }
}
