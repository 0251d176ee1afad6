//! The pipeline's layering, read from the source: each stage of `src/` refers only to stages
//! before it (`lib.rs` lists the order), and no two files refer to each other through a
//! chain of `crate::`/`super::` paths (a parent module's references to its own children, its
//! declarations and re-exports, are containment and left out).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The stages in pipeline order; the utilities come first, usable by all.
const STAGES: [&str; 12] = [
    "csv",
    "parallel",
    "params",
    "model",
    "asymptotics",
    "simulation",
    "scenarios",
    "crosscheck",
    "results",
    "output",
    "figures",
    "cli",
];

/// Module path of each source file (`src/a/b.rs` and `src/a/b/mod.rs` are `a::b`), the build
/// step's `derivation` left out (it is not part of the runtime crate).
fn modules() -> BTreeMap<Vec<String>, PathBuf> {
    fn walk(dir: &Path, prefix: &[String], out: &mut BTreeMap<Vec<String>, PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_stem().unwrap().to_string_lossy().into_owned();
            if path.is_dir() {
                if name != "derivation" {
                    let mut p = prefix.to_vec();
                    p.push(name);
                    walk(&path, &p, out);
                }
            } else if path.extension().is_some_and(|e| e == "rs") {
                let mut p = prefix.to_vec();
                let main = name == "main";
                if name != "mod" && name != "lib" {
                    p.push(name);
                }
                if !main {
                    out.insert(p, path);
                }
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(
        Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/src")),
        &[],
        &mut out,
    );
    out
}

/// The code of a file without comment lines and without its `#[cfg(test)]` module.
fn code(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let text = text.split("#[cfg(test)]\nmod tests").next().unwrap();
    text.lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The module paths a file's code names: `crate::a::b::..` and `super::..::a::..`, each as
/// far as its identifiers go.
fn references(module: &[String], code: &str) -> Vec<Vec<String>> {
    let mut out = vec![];
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    for (start, _) in code
        .match_indices("crate::")
        .chain(code.match_indices("super::"))
    {
        if start > 0 && code[..start].ends_with(ident) {
            continue;
        }
        let mut path: Vec<String> = if code[start..].starts_with("crate::") {
            vec![]
        } else {
            module.to_vec()
        };
        let mut rest = &code[start..];
        if rest.starts_with("crate::") {
            rest = &rest["crate::".len()..];
        }
        loop {
            if let Some(r) = rest.strip_prefix("super::") {
                path.pop();
                rest = r;
                continue;
            }
            let end = rest.find(|c: char| !ident(c)).unwrap_or(rest.len());
            if end == 0 {
                break;
            }
            path.push(rest[..end].to_string());
            match rest[end..].strip_prefix("::") {
                Some(r) => rest = r,
                None => break,
            }
        }
        out.push(path);
    }
    out
}

/// The file each reference lands in: its longest prefix that is a module.
fn edges() -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let modules = modules();
    let mut graph = BTreeMap::new();
    for (module, path) in &modules {
        let mut to = BTreeSet::new();
        for r in references(module, &code(path)) {
            let target = (0..=r.len())
                .rev()
                .map(|n| r[..n].to_vec())
                .find(|p| modules.contains_key(p))
                .unwrap();
            // a parent's references to its own children are containment
            let child = target.len() > module.len() && target.starts_with(module);
            if target != *module && !child {
                to.insert(target);
            }
        }
        graph.insert(module.clone(), to);
    }
    graph
}

#[test]
fn each_stage_refers_only_to_the_stages_before_it() {
    let stage = |m: &[String]| m.first().and_then(|s| STAGES.iter().position(|x| x == s));
    let mut wrong = vec![];
    for (from, targets) in edges() {
        let Some(a) = stage(&from) else { continue };
        for to in targets {
            if stage(&to).is_some_and(|b| b > a) {
                wrong.push(format!("{} -> {}", from.join("::"), to.join("::")))
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "later stages used by earlier ones:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn no_two_files_refer_to_each_other() {
    let graph = edges();
    // a cycle is a set of files each reachable from every other: report every such set
    let reach = |from: &Vec<String>| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.clone()];
        while let Some(m) = todo.pop() {
            for t in graph.get(&m).into_iter().flatten() {
                if seen.insert(t.clone()) {
                    todo.push(t.clone());
                }
            }
        }
        seen
    };
    let reachable: BTreeMap<_, _> = graph.keys().map(|m| (m.clone(), reach(m))).collect();
    let mut cycles: BTreeSet<Vec<String>> = BTreeSet::new();
    for (m, r) in &reachable {
        if r.contains(m) {
            let members: Vec<String> = r
                .iter()
                .filter(|t| reachable[*t].contains(m))
                .map(|t| t.join("::"))
                .collect();
            cycles.insert(members);
        }
    }
    assert!(
        cycles.is_empty(),
        "files that refer to each other (directly or through others):\n{}",
        cycles
            .iter()
            .map(|c| c.join(", "))
            .collect::<Vec<_>>()
            .join("\n")
    );
}
