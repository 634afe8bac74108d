//! The layering, kept by a test: no file of `src/` (Rust) or `web/` (JavaScript)
//! imports, through a chain of others, itself; and no module of a lower layer
//! imports one of a higher layer. The layers, bottom up:
//!
//! 1. the textbook: `linalg`, `transforms`, `spatial`, `problems`, `model`, `data`,
//!    `kinematics`, `dynamics`, `ik`, `trajectory`, `simulation`;
//! 2. what reads the textbook for a purpose: `check` (the grader), `urdf` (the importer);
//! 3. the browser's side: `page_state`, `scene`, `render`, `api`.
//!
//! A Rust file's imports are the module paths it names (`use crate::a::b`,
//! `super::c::d(...)` in code, braces expanded), each resolved to the file that
//! defines the module; a JavaScript file's are its `import ... from "./x.js"` and
//! `import("./x.js")` with a literal path. Test modules inside a file count: a test
//! that needs a higher layer belongs to that layer's tests.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Each top module of `src/` and its layer (see the module docs).
const LAYERS: &[(&str, u8)] = &[
    ("linalg", 1),
    ("transforms", 1),
    ("spatial", 1),
    ("problems", 1),
    ("model", 1),
    ("data", 1),
    ("kinematics", 1),
    ("dynamics", 1),
    ("ik", 1),
    ("trajectory", 1),
    ("simulation", 1),
    ("check", 2),
    ("urdf", 2),
    ("page_state", 3),
    ("scene", 3),
    ("render", 3),
    ("api", 3),
];

fn files(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, ext, out);
        } else if path.extension().is_some_and(|e| e == ext) {
            out.push(path);
        }
    }
}

/// The module path of a file of `src/`: `src/a/b.rs` and `src/a/b/mod.rs` are `["a", "b"]`.
fn module_of(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(Path::new(ROOT).join("src")).unwrap();
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    parts
}

/// The file defining module `path`, or of its longest prefix that is a module
/// (the rest are items: `crate::model::Model` is in `src/model/mod.rs`).
fn file_of(path: &[String], modules: &BTreeMap<Vec<String>, PathBuf>) -> Option<PathBuf> {
    (0..=path.len())
        .rev()
        .find_map(|n| modules.get(&path[..n]).cloned())
}

/// `a::{b, c::{d, e}}` expanded into `a::b`, `a::c::d`, `a::c::e`.
fn expand(tree: &str) -> Vec<String> {
    let tree = tree.trim();
    let Some(open) = tree.find('{') else {
        return vec![tree.split(" as ").next().unwrap().trim().to_string()];
    };
    let prefix = &tree[..open];
    let inner = &tree[open + 1..tree.rfind('}').unwrap()];
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (i, ch) in inner.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&inner[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&inner[start..]);
    parts
        .into_iter()
        .filter(|p| !p.trim().is_empty())
        .flat_map(|p| expand(p).into_iter().map(move |x| format!("{prefix}{x}")))
        .collect()
}

/// The module paths a Rust file names, absolute (`crate::` stripped, `super::` resolved).
fn rust_imports(file: &Path, text: &str) -> Vec<Vec<String>> {
    let me = module_of(file);
    // In `a/b.rs` (module a::b) `super` is `a`; in `a/mod.rs` (module a) too it is the parent of a.
    let absolute = |path: &str| -> Option<Vec<String>> {
        let mut segs: Vec<&str> = path.split("::").map(str::trim).collect();
        let mut base: Vec<String> = match segs.first()? {
            &"crate" => {
                segs.remove(0);
                Vec::new()
            }
            &"super" | &"self" => me.clone(),
            _ => return None,
        };
        while let Some(&s) = segs.first() {
            match s {
                "super" => {
                    base.pop()?;
                }
                "self" => {}
                _ => break,
            }
            segs.remove(0);
        }
        base.extend(
            segs.iter()
                .filter(|s| **s != "*" && !s.is_empty())
                .map(|s| s.to_string()),
        );
        Some(base)
    };
    let mut out = Vec::new();
    // Code outside comments: `//` to the end of the line is dropped.
    let code: String = text
        .lines()
        .map(|l| l.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n");
    // `use` statements (a line that begins one), braces and all.
    let lines: Vec<&str> = code.lines().collect();
    for (k, line) in lines.iter().enumerate() {
        let t = line.trim_start();
        let t = t.strip_prefix("pub ").unwrap_or(t);
        let t = match t.strip_prefix("pub(") {
            Some(r) => r.split_once(") ").map_or(t, |x| x.1),
            None => t,
        };
        let Some(statement) = t.strip_prefix("use ") else {
            continue;
        };
        let mut text = statement.to_string();
        let mut next = k + 1;
        while !text.contains(';') && next < lines.len() {
            text.push(' ');
            text.push_str(lines[next]);
            next += 1;
        }
        let end = text.find(';').unwrap_or(text.len());
        for path in expand(&text[..end]) {
            out.extend(absolute(&path));
        }
    }
    // Paths in code: `crate::a::b`, `super::c`.
    for start in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(i) = code[from..].find(start) {
            let at = from + i;
            from = at + start.len();
            if code[..at]
                .chars()
                .last()
                .is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':')
            {
                continue;
            }
            let path: String = code[at..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            out.extend(absolute(path.trim_end_matches(':')));
        }
    }
    out
}

/// Every cycle's files, one strongly connected component of more than one file a line.
fn cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    // Tarjan's algorithm.
    struct State<'a> {
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a str) {
        let k = s.index.len();
        s.index.insert(v, k);
        s.low.insert(v, k);
        s.stack.push(v);
        s.on_stack.insert(v);
        for w in s.graph.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !s.index.contains_key(w) {
                visit(s, w);
                let lw = s.low[w];
                let lv = s.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if s.on_stack.contains(w) {
                let iw = s.index[w];
                let lv = s.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if s.low[v] == s.index[v] {
            let mut part = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                part.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if part.len() > 1 {
                part.sort();
                s.out.push(part);
            }
        }
    }
    let mut s = State {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !s.index.contains_key(v.as_str()) {
            visit(&mut s, v);
        }
    }
    s.out
}

fn rel(path: &Path) -> String {
    path.strip_prefix(ROOT)
        .unwrap()
        .to_string_lossy()
        .into_owned()
}

/// The Rust files' import graph, file to file (a file's own module left out).
fn rust_graph() -> BTreeMap<String, BTreeSet<String>> {
    let mut list = Vec::new();
    files(&Path::new(ROOT).join("src"), "rs", &mut list);
    let modules: BTreeMap<Vec<String>, PathBuf> =
        list.iter().map(|f| (module_of(f), f.clone())).collect();
    let mut graph = BTreeMap::new();
    for file in &list {
        let text = fs::read_to_string(file).unwrap();
        let targets: BTreeSet<String> = rust_imports(file, &text)
            .iter()
            .filter_map(|p| file_of(p, &modules))
            .filter(|t| t != file && !t.ends_with("src/lib.rs"))
            .map(|t| rel(&t))
            .collect();
        graph.insert(rel(file), targets);
    }
    graph
}

#[test]
fn no_rust_file_imports_itself_through_others() {
    let graph = rust_graph();
    assert!(graph.len() > 100, "{} files read", graph.len());
    // The parser sees what it must: a known import of the core.
    assert!(graph["src/dynamics/rnea.rs"].contains("src/model/mod.rs"));
    assert!(graph["src/scene/mod.rs"].contains("src/page_state/mod.rs"));
    assert_eq!(cycles(&graph), Vec::<Vec<String>>::new());
}

#[test]
fn no_rust_module_imports_a_higher_layer() {
    let layer = |file: &str| -> u8 {
        let top = file
            .trim_start_matches("src/")
            .split(['/', '.'])
            .next()
            .unwrap();
        LAYERS.iter().find(|(m, _)| *m == top).map_or_else(
            || panic!("{file}: no layer for `{top}` (add it to LAYERS)"),
            |l| l.1,
        )
    };
    let mut upward = Vec::new();
    for (from, targets) in rust_graph() {
        if from == "src/lib.rs" {
            continue;
        }
        for to in targets {
            if layer(&to) > layer(&from) {
                upward.push(format!("{from} -> {to}"));
            }
        }
    }
    assert_eq!(upward, Vec::<String>::new());
}

/// `web/`'s modules and what each imports (relative paths resolved; the vendored
/// libraries and the generated packages are leaves, not read).
fn js_graph() -> BTreeMap<String, BTreeSet<String>> {
    let web = Path::new(ROOT).join("web");
    let mut list = Vec::new();
    files(&web, "js", &mut list);
    list.retain(|f| {
        let r = rel(f);
        !r.starts_with("web/vendor/") && !r.starts_with("web/pkg") && !r.starts_with("web/book/")
    });
    let mut graph = BTreeMap::new();
    for file in &list {
        let text = fs::read_to_string(file).unwrap();
        let mut targets = BTreeSet::new();
        for quote in ['"', '\''] {
            for pattern in [format!("from {quote}"), format!("import({quote}")] {
                let mut rest = text.as_str();
                while let Some(i) = rest.find(&pattern) {
                    rest = &rest[i + pattern.len()..];
                    let spec = &rest[..rest.find(quote).unwrap_or(0)];
                    if spec.starts_with('.') {
                        let target = file.parent().unwrap().join(spec);
                        let target = normalise(&target);
                        if target != *file && list.contains(&target) {
                            targets.insert(rel(&target));
                        }
                    }
                }
            }
        }
        graph.insert(rel(file), targets);
    }
    graph
}

fn normalise(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

#[test]
fn no_javascript_module_imports_itself_through_others() {
    let graph = js_graph();
    assert!(graph.len() > 40, "{} modules read", graph.len());
    assert!(graph["web/app.js"].contains("web/ui/host.js"));
    assert_eq!(cycles(&graph), Vec::<Vec<String>>::new());
}

#[test]
fn the_cycle_finder_finds_a_cycle() {
    let edge = |a: &str, b: &str| (a.to_string(), BTreeSet::from([b.to_string()]));
    let graph = BTreeMap::from([
        edge("a", "b"),
        edge("b", "c"),
        edge("c", "a"),
        edge("d", "a"),
    ]);
    assert_eq!(cycles(&graph), vec![vec!["a", "b", "c"]]);
    assert_eq!(
        expand("a::{b, c::{d, e as f}}"),
        ["a::b", "a::c::d", "a::c::e"]
    );
}
