//! The crate's architecture, enforced. Every module sits in a layer (its top-level folder or
//! file under `src/`), and a module may name items of its own layer or of lower layers only.
//!
//! The test parses every file of `src/` with `syn`, follows each `crate::`, `super::` and
//! `self::` path (in `use` trees, in types and expressions, and inside macro bodies), resolves
//! its first segment to the module that defines it (a flat re-export of `lib.rs` is followed to
//! its defining module), and fails on an upward reference, naming the file, the path and both
//! layers. Since references may only go down or stay in a layer, the layers form no cycle; the
//! test also checks that every top-level module has a layer and that `lib.rs` declares only
//! modules and re-exports. `ARCHITECTURE.md` describes the same layers.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use proc_macro2::{TokenStream, TokenTree};
use syn::visit::Visit;

/// The layers, bottom first. Each entry: the layer's name and its top-level modules.
const LAYERS: &[(&str, &[&str])] = &[
    ("base", &["error", "kernels", "testing"]),
    ("scalar", &["scalar"]),
    ("linear", &["linear"]),
    ("rotation", &["rotation"]),
    ("transform", &["transform"]),
    ("lie", &["lie"]),
    ("interpolation", &["interpolation"]),
    ("estimation", &["estimation"]),
    ("frames", &["frames"]),
    ("top", &["batch", "interop", "docs", "fuzzing"]),
];

fn layer_of_module(top: &str) -> Option<usize> {
    LAYERS.iter().position(|(_, mods)| mods.contains(&top))
}

fn src_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every `.rs` file below `src/`, with its module path (`["rotation", "quat"]`; `mod.rs` is
/// its folder's module; `lib.rs` is the empty path).
fn source_files() -> Vec<(PathBuf, Vec<String>)> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    let root = src_dir();
    let mut files = Vec::new();
    walk(&root, &mut files);
    files.sort();
    files
        .into_iter()
        .map(|path| {
            let rel = path.strip_prefix(&root).unwrap().with_extension("");
            let mut segs: Vec<String> = rel
                .iter()
                .map(|s| s.to_string_lossy().into_owned())
                .collect();
            if segs.last().is_some_and(|s| s == "mod" || s == "lib") {
                segs.pop();
            }
            (path, segs)
        })
        .collect()
}

/// `lib.rs`'s flat re-exports: re-exported name -> the top-level module it comes from.
fn flat_reexports(lib: &syn::File) -> BTreeMap<String, String> {
    fn collect(tree: &syn::UseTree, top: Option<&str>, out: &mut BTreeMap<String, String>) {
        match tree {
            syn::UseTree::Path(p) => {
                let seg = p.ident.to_string();
                collect(&p.tree, Some(top.unwrap_or(&seg)), out);
            }
            syn::UseTree::Name(n) => {
                if let Some(top) = top {
                    out.insert(n.ident.to_string(), top.to_string());
                }
            }
            syn::UseTree::Rename(r) => {
                if let Some(top) = top {
                    out.insert(r.rename.to_string(), top.to_string());
                }
            }
            syn::UseTree::Group(g) => g.items.iter().for_each(|t| collect(t, top, out)),
            syn::UseTree::Glob(_) => {
                panic!("lib.rs: glob re-exports hide which layer a name is in")
            }
        }
    }
    let mut out = BTreeMap::new();
    for item in &lib.items {
        if let syn::Item::Use(u) = item {
            collect(&u.tree, None, &mut out);
        }
    }
    out
}

/// One path that leaves its module: where it was written and where it points.
struct Reference {
    /// The module the path is written in (file module plus inline modules).
    from: Vec<String>,
    /// The absolute module path the reference resolves to, up to its first item or module
    /// below the target (`["rotation"]` for `crate::rotation::quat::Quat`, `["Quat"]` for a
    /// flat name).
    to: Vec<String>,
    /// The path as written, for the message.
    text: String,
}

/// Collects the paths of one file, tracking inline modules.
struct Collector {
    module: Vec<String>,
    refs: Vec<Reference>,
}

impl Collector {
    /// A path given as its segments (`crate`, `super`, `self` resolved here).
    fn record(&mut self, segments: &[String]) {
        let Some(first) = segments.first() else {
            return;
        };
        let mut base: Vec<String> = match first.as_str() {
            "crate" => Vec::new(),
            "super" | "self" => self.module.clone(),
            _ => return,
        };
        let mut rest = segments;
        if first == "crate" {
            rest = &rest[1..];
        } else {
            while let Some(s) = rest.first() {
                match s.as_str() {
                    "super" => {
                        base.pop();
                    }
                    "self" => {}
                    _ => break,
                }
                rest = &rest[1..];
            }
        }
        let mut to = base;
        if let Some(next) = rest.first() {
            to.push(next.clone());
        }
        self.refs.push(Reference {
            from: self.module.clone(),
            to,
            text: segments.join("::"),
        });
    }

    fn use_tree(&mut self, prefix: &mut Vec<String>, tree: &syn::UseTree) {
        match tree {
            syn::UseTree::Path(p) => {
                prefix.push(p.ident.to_string());
                self.use_tree(prefix, &p.tree);
                prefix.pop();
            }
            syn::UseTree::Name(n) => {
                let mut full = prefix.clone();
                if n.ident != "self" {
                    full.push(n.ident.to_string());
                }
                self.record(&full);
            }
            syn::UseTree::Rename(r) => {
                let mut full = prefix.clone();
                full.push(r.ident.to_string());
                self.record(&full);
            }
            syn::UseTree::Glob(_) => self.record(prefix),
            syn::UseTree::Group(g) => {
                for t in &g.items {
                    self.use_tree(prefix, t);
                }
            }
        }
    }

    /// `crate :: a :: b`, `super :: x` sequences inside macro bodies (not parsed as paths).
    fn tokens(&mut self, ts: TokenStream) {
        let trees: Vec<TokenTree> = ts.into_iter().collect();
        let mut i = 0;
        while i < trees.len() {
            match &trees[i] {
                TokenTree::Group(g) => self.tokens(g.stream()),
                TokenTree::Ident(id) if id == "crate" || id == "super" => {
                    let mut segs = vec![id.to_string()];
                    let mut j = i + 1;
                    while j + 2 < trees.len() + 1 {
                        let colons = matches!((trees.get(j), trees.get(j + 1)),
                            (Some(TokenTree::Punct(a)), Some(TokenTree::Punct(b)))
                                if a.as_char() == ':' && b.as_char() == ':');
                        match (colons, trees.get(j + 2)) {
                            (true, Some(TokenTree::Ident(next))) => {
                                segs.push(next.to_string());
                                j += 3;
                            }
                            _ => break,
                        }
                    }
                    if segs.len() > 1 {
                        self.record(&segs);
                    }
                    i = j;
                    continue;
                }
                _ => {}
            }
            i += 1;
        }
    }
}

impl<'ast> Visit<'ast> for Collector {
    fn visit_item_mod(&mut self, m: &'ast syn::ItemMod) {
        if m.content.is_some() {
            self.module.push(m.ident.to_string());
            syn::visit::visit_item_mod(self, m);
            self.module.pop();
        }
    }
    fn visit_item_use(&mut self, u: &'ast syn::ItemUse) {
        self.use_tree(&mut Vec::new(), &u.tree);
    }
    fn visit_path(&mut self, p: &'ast syn::Path) {
        let segs: Vec<String> = p.segments.iter().map(|s| s.ident.to_string()).collect();
        self.record(&segs);
        syn::visit::visit_path(self, p);
    }
    fn visit_macro(&mut self, m: &'ast syn::Macro) {
        self.tokens(m.tokens.clone());
    }
    fn visit_visibility(&mut self, _: &'ast syn::Visibility) {
        // `pub(crate)` / `pub(super)` name scopes, not items.
    }
    fn visit_attribute(&mut self, _: &'ast syn::Attribute) {
        // Doc comments and attributes name no dependency.
    }
}

#[test]
fn no_module_names_a_layer_above_its_own() {
    let files = source_files();
    let lib_src = fs::read_to_string(src_dir().join("lib.rs")).unwrap();
    let lib = syn::parse_file(&lib_src).unwrap();
    let flat = flat_reexports(&lib);
    let mut violations = Vec::new();
    let mut edges: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    for (path, module) in &files {
        if module.is_empty() {
            continue; // lib.rs: checked by `lib_rs_holds_only_docs_modules_and_reexports`
        }
        let from_layer = layer_of_module(&module[0])
            .unwrap_or_else(|| panic!("{}: module `{}` has no layer", path.display(), module[0]));
        let file = syn::parse_file(&fs::read_to_string(path).unwrap())
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut c = Collector {
            module: module.clone(),
            refs: Vec::new(),
        };
        c.visit_file(&file);
        for r in c.refs {
            let Some(first) = r.to.first() else {
                violations.push(format!(
                    "{}: `{}` names the crate root (in module {})",
                    path.display(),
                    r.text,
                    r.from.join("::")
                ));
                continue;
            };
            let top = if layer_of_module(first).is_some() {
                first.clone()
            } else if let Some(m) = flat.get(first) {
                m.clone()
            } else {
                violations.push(format!(
                    "{}: `{}` does not resolve to a module or a flat re-export",
                    path.display(),
                    r.text
                ));
                continue;
            };
            let to_layer = layer_of_module(&top).unwrap();
            *edges.entry((from_layer, to_layer)).or_default() += 1;
            if to_layer > from_layer {
                violations.push(format!(
                    "{}: `{}` reaches up from layer {} to layer {} (module `{top}`)",
                    path.display(),
                    r.text,
                    LAYERS[from_layer].0,
                    LAYERS[to_layer].0
                ));
            }
        }
    }
    assert!(
        violations.is_empty(),
        "{} upward or unresolved references:\n{}",
        violations.len(),
        violations.join("\n")
    );
    // The references seen, for the reader of a failure: every edge goes down or stays.
    assert!(edges.keys().all(|&(a, b)| b <= a));
    assert!(
        edges.len() > LAYERS.len(),
        "the scan found too few references: {edges:?}"
    );
}

#[test]
fn every_top_level_module_has_a_layer() {
    for (path, module) in source_files() {
        if let Some(top) = module.first() {
            assert!(
                layer_of_module(top).is_some(),
                "{}: no layer for `{top}`",
                path.display()
            );
        }
    }
}

#[test]
fn lib_rs_holds_only_docs_modules_and_reexports() {
    let lib = syn::parse_file(&fs::read_to_string(src_dir().join("lib.rs")).unwrap()).unwrap();
    for item in &lib.items {
        let ok = match item {
            syn::Item::Mod(m) => m.content.is_none(),
            syn::Item::Use(u) => matches!(u.vis, syn::Visibility::Public(_)),
            syn::Item::ExternCrate(_) | syn::Item::Macro(_) => true,
            // The README doctest holder (`#[cfg(doctest)]`, no code).
            syn::Item::Struct(s) => s.ident == "ReadmeDoctests",
            _ => false,
        };
        assert!(
            ok,
            "lib.rs holds more than docs, modules and re-exports: {item:?}",
            item = quote_name(item)
        );
    }
}

fn quote_name(item: &syn::Item) -> String {
    match item {
        syn::Item::Fn(f) => format!("fn {}", f.sig.ident),
        syn::Item::Struct(s) => format!("struct {}", s.ident),
        syn::Item::Enum(e) => format!("enum {}", e.ident),
        syn::Item::Impl(_) => "an impl block".to_string(),
        syn::Item::Use(_) => "a private use".to_string(),
        syn::Item::Mod(m) => format!("inline mod {}", m.ident),
        _ => "an item".to_string(),
    }
}

/// The checker itself: an upward path is caught, in a `use`, a type, an expression and a macro.
#[test]
fn the_checker_sees_upward_paths() {
    let src = r#"
        use crate::Quat;
        fn f(x: crate::linear::Vec3<f64>) -> crate::rotation::Quat<f64> { todo!() }
        fn g() { let _ = crate::lie::so3::exp(); let _ = super::super::estimation::m(); }
        macro_rules! m { () => { crate::interpolation::Motion::default() }; }
        mod inner { use super::super::Thing; }
    "#;
    let file = syn::parse_file(src).unwrap();
    let mut c = Collector {
        module: vec!["linear".into(), "vec3".into()],
        refs: Vec::new(),
    };
    c.visit_file(&file);
    let tos: Vec<String> = c.refs.iter().map(|r| r.to.join("::")).collect();
    for want in [
        "Quat",
        "linear",
        "rotation",
        "lie",
        "interpolation",
        "linear::Thing",
    ] {
        assert!(tos.iter().any(|t| t == want), "{want} not seen in {tos:?}");
    }
    // `super::super` from `linear::vec3` is the crate root: its next segment is the module.
    assert!(tos.iter().any(|t| t == "estimation"), "{tos:?}");
}

/// Comments say what and why; timings, instruction counts and benchmark rounds live in
/// `BENCHMARKS.md` and its analysis. A comment (`//`, `///`, `//!`) that quotes one fails.
#[test]
fn no_comment_quotes_a_timing_or_instruction_count() {
    let words = ["ns", "us", "Ir", "instructions", "cycles", "uops"];
    let peers = ["glam", "nalgebra", "cgmath", "ultraviolet"];
    let tools = ["llvm-mca", "callgrind", "cachegrind"];
    let mut hits = Vec::new();
    for (path, _) in source_files() {
        for (n, line) in fs::read_to_string(&path).unwrap().lines().enumerate() {
            let Some(at) = line.find("//") else { continue };
            let comment = &line[at..];
            let tokens: Vec<&str> = comment
                .split(|c: char| c.is_whitespace() || "(),;:`".contains(c))
                .filter(|t| !t.is_empty())
                .collect();
            let number = |t: &str| t.trim_end_matches('x').parse::<f64>().is_ok();
            let quotes = tokens.windows(2).any(|w| {
                // a number and a unit word, a ratio to a peer library, an arrow to a number
                (number(w[0]) && words.contains(&w[1]))
                    || (w[0].ends_with('x') && number(w[0]) && peers.contains(&w[1]))
                    || (w[0] == "->" && number(w[1]))
            }) || tools.iter().any(|t| comment.contains(t));
            if quotes {
                hits.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "comments quoting measurements:\n{}",
        hits.join("\n")
    );
}
