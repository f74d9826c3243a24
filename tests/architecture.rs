//! The layout rules of docs/ARCHITECTURE.md that a machine can check, read from the source
//! of `src/` with `syn`:
//! - the layers: a top-level module imports only modules on lower layers, as the table
//!   in docs/ARCHITECTURE.md ranks them (the test reads the table itself);
//! - no module imports one that imports it back, at any depth;
//! - no file over 600 lines, no function over 80 without a `// Long:` line saying why.

use proc_macro2::{TokenStream, TokenTree};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use syn::visit::Visit;

/// Most lines a file of `src/` may have.
const MAX_FILE_LINES: usize = 600;
/// Most lines a function may have, from `fn` to its closing brace, without a `// Long:`.
const MAX_FN_LINES: usize = 80;

/// One path into the crate from code: the line it is on and its segments from the crate's
/// root (`["render", "frame", "Renderer"]`).
#[derive(Debug, Clone)]
struct Reference {
    line: usize,
    path: Vec<String>,
}

/// A source file: its path under `src/`, its module path and its text.
/// `mod.rs` (its own `self`).
struct Source {
    rel: PathBuf,
    module: Vec<String>,
    text: String,
}

/// Every file of `src/`, the binary's (`main.rs`, `cli/`) included.
fn sources() -> Vec<Source> {
    fn walk(dir: &Path, root: &Path, out: &mut Vec<Source>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            let rel = p.strip_prefix(root).unwrap().to_path_buf();
            if p.is_dir() {
                walk(&p, root, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let mut module: Vec<String> = rel
                    .with_extension("")
                    .iter()
                    .map(|s| s.to_string_lossy().into_owned())
                    .collect();
                if module.last().is_some_and(|l| l == "mod" || l == "lib") {
                    module.pop();
                }
                let text = std::fs::read_to_string(&p).unwrap();
                out.push(Source { rel, module, text });
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = Vec::new();
    walk(&root, &root, &mut out);
    out
}

/// Collects the crate paths of one file, resolving `crate::`, `super::` and `self::`
/// against the module each appears in (inline modules included).
struct Paths {
    /// The module the visitor is in, from the crate's root.
    module: Vec<String>,
    found: Vec<Reference>,
}

impl Paths {
    /// `segments`, written at `line` in the current module, from the crate's root; `None`
    /// for a path that does not start at `crate`, `super` or `self`.
    fn resolve(&mut self, line: usize, segments: &[String]) {
        let mut base = self.module.clone();
        let mut rest = segments;
        match rest.first().map(String::as_str) {
            Some("crate") => {
                base.clear();
                rest = &rest[1..];
            }
            Some("self") => rest = &rest[1..],
            Some("super") => {
                while rest.first().is_some_and(|s| s == "super") {
                    base.pop();
                    rest = &rest[1..];
                }
            }
            _ => return,
        }
        let path: Vec<String> = base.into_iter().chain(rest.iter().cloned()).collect();
        if !path.is_empty() {
            self.found.push(Reference { line, path });
        }
    }

    /// The paths of a `use` tree, each in full.
    fn use_tree(&mut self, tree: &syn::UseTree, prefix: &mut Vec<String>) {
        match tree {
            syn::UseTree::Path(p) => {
                prefix.push(p.ident.to_string());
                self.use_tree(&p.tree, prefix);
                prefix.pop();
            }
            syn::UseTree::Name(n) => {
                let line = n.ident.span().start().line;
                let mut full = prefix.clone();
                full.push(n.ident.to_string());
                self.resolve(line, &full);
            }
            syn::UseTree::Rename(r) => {
                let line = r.ident.span().start().line;
                let mut full = prefix.clone();
                full.push(r.ident.to_string());
                self.resolve(line, &full);
            }
            syn::UseTree::Glob(g) => {
                let line = g.star_token.span.start().line;
                self.resolve(line, prefix);
            }
            syn::UseTree::Group(g) => {
                for t in &g.items {
                    self.use_tree(t, prefix);
                }
            }
        }
    }

    /// `crate::a::b` (or `$crate::`) inside a macro's tokens, which syn leaves unparsed.
    fn tokens(&mut self, tokens: TokenStream) {
        let tts: Vec<TokenTree> = tokens.into_iter().collect();
        let mut i = 0;
        while i < tts.len() {
            match &tts[i] {
                TokenTree::Group(g) => self.tokens(g.stream()),
                TokenTree::Ident(id) if *id == "crate" || *id == "super" => {
                    let line = id.span().start().line;
                    let mut segments = vec![id.to_string()];
                    let mut j = i + 1;
                    while let (Some(TokenTree::Punct(a)), Some(TokenTree::Punct(b))) =
                        (tts.get(j), tts.get(j + 1))
                    {
                        if a.as_char() != ':' || b.as_char() != ':' {
                            break;
                        }
                        match tts.get(j + 2) {
                            Some(TokenTree::Ident(next)) => segments.push(next.to_string()),
                            _ => break,
                        }
                        j += 3;
                    }
                    if segments.len() > 1 {
                        self.resolve(line, &segments);
                    }
                    i = j.max(i + 1);
                    continue;
                }
                _ => {}
            }
            i += 1;
        }
    }
}

impl<'ast> Visit<'ast> for Paths {
    fn visit_item_mod(&mut self, m: &'ast syn::ItemMod) {
        self.module.push(m.ident.to_string());
        syn::visit::visit_item_mod(self, m);
        self.module.pop();
    }
    fn visit_item_use(&mut self, u: &'ast syn::ItemUse) {
        self.use_tree(&u.tree, &mut Vec::new());
    }
    fn visit_path(&mut self, p: &'ast syn::Path) {
        let segments: Vec<String> = p.segments.iter().map(|s| s.ident.to_string()).collect();
        if let Some(first) = p.segments.first() {
            self.resolve(first.ident.span().start().line, &segments);
        }
        syn::visit::visit_path(self, p);
    }
    fn visit_macro(&mut self, m: &'ast syn::Macro) {
        self.tokens(m.tokens.clone());
        syn::visit::visit_macro(self, m);
    }
}

/// The crate paths `text` (the file of `module`) refers to.
fn references(module: &[String], text: &str) -> Vec<Reference> {
    let file = syn::parse_file(text).expect("src parses");
    let mut v = Paths {
        module: module.to_vec(),
        found: Vec::new(),
    };
    v.visit_file(&file);
    v.found
}

/// The layers of docs/ARCHITECTURE.md: each top-level module and its layer, from the rows
/// of the table under "## The layers" (`| 3 | `render` | ... |`).
fn layers(doc: &str) -> BTreeMap<String, u32> {
    let section = doc
        .split("\n## ")
        .find(|s| s.starts_with("The layers"))
        .expect("docs/ARCHITECTURE.md has a section \"## The layers\"");
    let mut out = BTreeMap::new();
    for row in section.lines().filter(|l| l.starts_with('|')) {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        let Some(Ok(layer)) = cells.get(1).map(|c| c.parse::<u32>()) else {
            continue;
        };
        for name in cells[2].split('`').skip(1).step_by(2) {
            out.insert(name.to_string(), layer);
        }
    }
    out
}

/// Every import of `sources` that breaks the layers: `file:line: a imports b (layer ..)`.
fn layer_breaks(
    sources: &[(PathBuf, Vec<String>, String)],
    layers: &BTreeMap<String, u32>,
) -> Vec<String> {
    let mut breaks = Vec::new();
    for (rel, module, text) in sources {
        let Some(top) = module.first() else { continue };
        let Some(&own) = layers.get(top) else {
            breaks.push(format!(
                "src/{}: module `{top}` is in no layer of docs/ARCHITECTURE.md",
                rel.display()
            ));
            continue;
        };
        let mut seen = BTreeSet::new();
        for r in references(module, text) {
            let to = &r.path[0];
            if to == top || !seen.insert((r.line, to.clone())) {
                continue;
            }
            match layers.get(to) {
                Some(&l) if l < own => {}
                Some(&l) => breaks.push(format!(
                    "src/{}:{}: `{top}` (layer {own}) imports `{to}` (layer {l}); a module imports only lower layers",
                    rel.display(),
                    r.line
                )),
                None => breaks.push(format!(
                    "src/{}:{}: `{top}` imports `{to}`, which is in no layer of docs/ARCHITECTURE.md",
                    rel.display(),
                    r.line
                )),
            }
        }
    }
    breaks
}

/// The library's files: the binary (`main.rs`, `cli/`) sits above it all and imports it
/// as `afrohair::`.
fn library() -> Vec<(PathBuf, Vec<String>, String)> {
    let binary = |rel: &Path| rel == Path::new("main.rs") || rel.starts_with("cli");
    sources()
        .into_iter()
        .filter(|s| !binary(&s.rel))
        .map(|s| (s.rel, s.module, s.text))
        .collect()
}

fn architecture_doc() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/ARCHITECTURE.md"))
        .unwrap()
}

#[test]
fn every_module_imports_only_lower_layers() {
    let layers = layers(&architecture_doc());
    assert!(
        layers.get("render") > layers.get("model") && layers.get("model") > layers.get("gpu"),
        "the table of layers reads: {layers:?}"
    );
    let breaks = layer_breaks(&library(), &layers);
    assert!(
        breaks.is_empty(),
        "imports against the layers:\n{}",
        breaks.join("\n")
    );
}

#[test]
fn an_upward_import_is_caught_with_its_file_and_line() {
    let layers = layers(&architecture_doc());
    let planted = |rel: &str, text: &str| {
        let mut module: Vec<String> = rel
            .trim_end_matches(".rs")
            .split('/')
            .map(Into::into)
            .collect();
        if module.last().is_some_and(|m| m == "mod") {
            module.pop();
        }
        layer_breaks(&[(rel.into(), module, text.into())], &layers)
    };
    // Each way of naming a module: a use, a grouped use, a path in code, inside a macro, a
    // `super::` out of the top-level module.
    let cases = [
        ("model/x.rs", "use crate::render::Renderer;\n"),
        (
            "model/x.rs",
            "use crate::{error::Result, render::Camera};\n",
        ),
        (
            "model/x.rs",
            "fn f() {\n    let _ = crate::render::frame::light_resolution(1, 2);\n}\n",
        ),
        (
            "model/x.rs",
            "fn f() {\n    println!(\"{}\", crate::style::MAX);\n}\n",
        ),
        ("model/mod.rs", "use super::render::Detail;\n"),
    ];
    for (rel, text) in cases {
        let breaks = planted(rel, text);
        let line = 1 + text
            .lines()
            .position(|l| l.contains("crate::") || l.contains("super::"))
            .unwrap();
        assert!(
            breaks.len() == 1 && breaks[0].contains(&format!("src/{rel}:{line}:")),
            "{text:?} in src/{rel} gives {breaks:?}"
        );
    }
    // Downward imports and one's own module pass.
    assert!(planted(
        "render/x.rs",
        "use crate::model::head::Head;\nuse crate::render::Detail;\n"
    )
    .is_empty());
}

/// The module a reference lands in: the longest prefix of its path that is a module.
fn module_of<'a>(r: &Reference, modules: &'a BTreeSet<Vec<String>>) -> Option<&'a Vec<String>> {
    (1..=r.path.len())
        .rev()
        .find_map(|k| modules.get(&r.path[..k]))
}

#[test]
fn no_module_of_src_imports_itself_back() {
    let all = library();
    let modules: BTreeSet<Vec<String>> = all.iter().map(|(_, m, _)| m.clone()).collect();
    let mut graph: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    for (_, module, text) in &all {
        let related = |m: &Vec<String>| m.starts_with(module) || module.starts_with(m);
        let to: BTreeSet<Vec<String>> = references(module, text)
            .iter()
            .filter_map(|r| module_of(r, &modules))
            .filter(|m| !related(m))
            .cloned()
            .collect();
        graph.insert(module.clone(), to);
    }
    let frame = vec!["render".to_string(), "frame".to_string()];
    assert!(
        graph[&frame]
            .iter()
            .any(|m| m.join("::") == "render::prepared"),
        "the checker sees imports: {:?}",
        graph[&frame]
    );
    // Depth-first search for a path back to where it started.
    fn back(
        graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        from: &Vec<String>,
        at: &Vec<String>,
        path: &mut Vec<Vec<String>>,
        seen: &mut BTreeSet<Vec<String>>,
    ) -> bool {
        for next in graph.get(at).into_iter().flatten() {
            if next == from {
                path.push(next.clone());
                return true;
            }
            if seen.insert(next.clone()) {
                path.push(next.clone());
                if back(graph, from, next, path, seen) {
                    return true;
                }
                path.pop();
            }
        }
        false
    }
    for m in graph.keys() {
        let mut path = vec![m.clone()];
        if back(&graph, m, m, &mut path, &mut BTreeSet::new()) {
            let names: Vec<String> = path.iter().map(|p| p.join("::")).collect();
            panic!("an import cycle: {}", names.join(" → "));
        }
    }
}

/// Every function of `text` over [`MAX_FN_LINES`] with no `// Long:` line above it:
/// `(name, first line, lines)`.
fn long_functions(text: &str) -> Vec<(String, usize, usize)> {
    struct Fns<'t> {
        lines: Vec<&'t str>,
        found: Vec<(String, usize, usize)>,
    }
    impl Fns<'_> {
        fn check(&mut self, sig: &syn::Signature, block: &syn::Block) {
            let first = sig.fn_token.span.start().line;
            let last = block.brace_token.span.close().start().line;
            let lines = last + 1 - first;
            if lines <= MAX_FN_LINES {
                return;
            }
            // The comments and attributes directly above the signature.
            let above = self.lines[..first - 1]
                .iter()
                .rev()
                .map(|l| l.trim())
                .take_while(|l| l.starts_with("//") || l.starts_with("#[") || l.starts_with("#!["));
            let said = above.clone().any(|l| l.starts_with("// Long:"));
            if !said {
                self.found.push((sig.ident.to_string(), first, lines));
            }
        }
    }
    impl<'ast> Visit<'ast> for Fns<'_> {
        fn visit_item_fn(&mut self, f: &'ast syn::ItemFn) {
            self.check(&f.sig, &f.block);
            syn::visit::visit_item_fn(self, f);
        }
        fn visit_impl_item_fn(&mut self, f: &'ast syn::ImplItemFn) {
            self.check(&f.sig, &f.block);
            syn::visit::visit_impl_item_fn(self, f);
        }
        fn visit_trait_item_fn(&mut self, f: &'ast syn::TraitItemFn) {
            if let Some(block) = &f.default {
                self.check(&f.sig, block);
            }
            syn::visit::visit_trait_item_fn(self, f);
        }
    }
    let mut v = Fns {
        lines: text.lines().collect(),
        found: Vec::new(),
    };
    v.visit_file(&syn::parse_file(text).expect("src parses"));
    v.found
}

#[test]
fn files_and_functions_are_of_a_size_to_read() {
    let mut over = Vec::new();
    for s in sources() {
        let lines = s.text.lines().count();
        if lines > MAX_FILE_LINES {
            over.push(format!(
                "src/{}: {lines} lines (at most {MAX_FILE_LINES})",
                s.rel.display()
            ));
        }
        for (name, line, n) in long_functions(&s.text) {
            over.push(format!(
                "src/{}:{line}: fn {name} is {n} lines (at most {MAX_FN_LINES} without a `// Long: why` line above it)",
                s.rel.display()
            ));
        }
    }
    assert!(over.is_empty(), "too big to take in:\n{}", over.join("\n"));
}

#[test]
fn a_long_function_needs_its_reason() {
    let body = "    let x = 1;\n".repeat(MAX_FN_LINES);
    let plain = format!("/// Doc.\nfn f() {{\n{body}}}\n");
    let found = long_functions(&plain);
    assert_eq!(found, vec![("f".to_string(), 2, MAX_FN_LINES + 2)]);
    let said =
        format!("/// Doc.\n// Long: a table, one line a key.\n#[inline]\nfn f() {{\n{body}}}\n");
    assert!(long_functions(&said).is_empty());
    let short = format!(
        "fn f() {{\n{}}}\n",
        "    let x = 1;\n".repeat(MAX_FN_LINES - 2)
    );
    assert!(long_functions(&short).is_empty());
}
