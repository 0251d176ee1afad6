//! The source reader behind the layering tests: modules, their references, the stage order,
//! the violations and the cycles.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

pub type Module = Vec<String>;

/// Module path -> code (comments, strings, char literals and the test module removed).
pub struct Crate {
    pub modules: BTreeMap<Module, String>,
}

impl Crate {
    /// `src/` of this package, the build step's `derivation` left out (it is not part of the
    /// runtime crate), `main.rs` (the binary) and test modules' files (`tests.rs`).
    pub fn read() -> Crate {
        fn walk(dir: &Path, prefix: &[String], out: &mut BTreeMap<Module, String>) {
            for entry in std::fs::read_dir(dir).unwrap() {
                let path = entry.unwrap().path();
                let name = path.file_stem().unwrap().to_string_lossy().into_owned();
                let mut p = prefix.to_vec();
                if path.is_dir() {
                    if name != "derivation" {
                        p.push(name);
                        walk(&path, &p, out);
                    }
                } else if path.extension().is_some_and(|e| e == "rs")
                    && name != "main"
                    && name != "tests"
                {
                    if name != "mod" && name != "lib" {
                        p.push(name);
                    }
                    out.insert(p, std::fs::read_to_string(&path).unwrap());
                }
            }
        }
        let mut sources = BTreeMap::new();
        walk(
            Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/src")),
            &[],
            &mut sources,
        );
        Crate::from_sources(sources)
    }

    pub fn from_sources(sources: BTreeMap<Module, String>) -> Crate {
        Crate {
            modules: sources
                .into_iter()
                .map(|(m, text)| (m, without_tests(&strip(&text))))
                .collect(),
        }
    }

    pub fn children(&self, module: &[String]) -> BTreeSet<String> {
        self.modules
            .keys()
            .filter(|m| m.len() == module.len() + 1 && m.starts_with(module))
            .map(|m| m[module.len()].clone())
            .collect()
    }

    /// The file each reference of each module lands in (its longest prefix that is a module),
    /// itself and containment left out.
    pub fn edges(&self) -> BTreeMap<Module, BTreeSet<Module>> {
        let mut graph = BTreeMap::new();
        for (module, code) in &self.modules {
            let children = self.children(module);
            let mut to = BTreeSet::new();
            for r in references(module, code, &children) {
                let target = (0..=r.len())
                    .rev()
                    .map(|n| r[..n].to_vec())
                    .find(|p| self.modules.contains_key(p))
                    .unwrap_or_default();
                if target != *module && !target.is_empty() {
                    to.insert(target);
                }
            }
            graph.insert(module.clone(), to);
        }
        graph
    }
}

/// The code without comments, string contents and char literals (a path in a message is not
/// a reference).
pub fn strip(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let (mut out, mut i) = (String::new(), 0);
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            while i + 1 < c.len() && !(c[i] == '*' && c[i + 1] == '/') {
                i += 1;
            }
            i += 2;
        } else if c[i] == 'r' && raw_string_at(&c, i) {
            let hashes = c[i + 1..].iter().take_while(|&&x| x == '#').count();
            i += 1 + hashes + 1;
            while i < c.len() && !(c[i] == '"' && c[i + 1..].iter().take(hashes).all(|&x| x == '#'))
            {
                i += 1;
            }
            i += 1 + hashes;
            out.push_str("\"\"");
        } else if c[i] == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                i += if c[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else if c[i] == '\'' && (c.get(i + 2) == Some(&'\'') || next == Some('\\')) {
            // a char literal ('x', '\n', '\''), not a lifetime
            i += if next == Some('\\') { 4 } else { 3 };
            while i < c.len() && c[i - 1] != '\'' {
                i += 1;
            }
            out.push_str("' '");
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// Whether `r` at i opens a raw string (`r"`, `r#"`), not a raw identifier (`r#type`) or
/// the end of a name.
fn raw_string_at(c: &[char], i: usize) -> bool {
    let hashes = c[i + 1..].iter().take_while(|&&x| x == '#').count();
    !ident(c, i) && c.get(i + 1 + hashes) == Some(&'"')
}

fn ident(c: &[char], i: usize) -> bool {
    i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_')
}

/// The code without its `#[cfg(test)] mod tests { .. }` block (what follows it stays).
pub fn without_tests(code: &str) -> String {
    let Some(start) = code.find("#[cfg(test)]") else {
        return code.to_string();
    };
    let Some(open) = code[start..].find(['{', ';']).map(|k| start + k) else {
        return code.to_string();
    };
    if code[open..].starts_with(';') {
        // `#[cfg(test)] mod tests;`: the declaration of a test module's file (left out whole)
        return format!("{}{}", &code[..start], without_tests(&code[open + 1..]));
    }
    let mut depth = 0;
    for (k, ch) in code[open..].char_indices() {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        if depth == 0 {
            let rest = &code[open + k + 1..];
            return format!("{}{}", &code[..start], without_tests(rest));
        }
    }
    code[..start].to_string()
}

/// The paths of a use tree at the start of `s` (`a::b`, `a::{b, c::d}`, `a::*`), each as far
/// as its identifiers go.
pub fn tree(s: &str) -> Vec<Vec<String>> {
    fn parse(s: &str, mut i: usize, prefix: Vec<String>, out: &mut Vec<Vec<String>>) -> usize {
        let b = s.as_bytes();
        let mut path = prefix;
        loop {
            while i < b.len() && b[i].is_ascii_whitespace() {
                i += 1;
            }
            if i < b.len() && b[i] == b'{' {
                i += 1;
                loop {
                    let at = i;
                    i = parse(s, i, path.clone(), out);
                    if i == at {
                        i += 1; // a glob `*`
                    }
                    while i < b.len() && (b[i].is_ascii_whitespace() || b[i] == b',') {
                        i += 1;
                    }
                    if i >= b.len() || b[i] == b'}' {
                        return i + 1;
                    }
                }
            }
            let end = s[i..]
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .map_or(s.len(), |k| i + k);
            if end == i {
                out.push(path);
                return i;
            }
            path.push(s[i..end].to_string());
            i = end;
            match s[i..].strip_prefix("::") {
                Some(_) => i += 2,
                None => {
                    out.push(path);
                    return i;
                }
            }
        }
    }
    let mut out = vec![];
    parse(s, 0, vec![], &mut out);
    out
}

/// The module paths `code` (of `module`, with child modules `children`) names, absolute.
pub fn references(module: &[String], code: &str, children: &BTreeSet<String>) -> Vec<Module> {
    let mut out = vec![];
    let starts = |k: usize| {
        k == 0 || !code[..k].ends_with(|c: char| c.is_alphanumeric() || c == '_' || c == ':')
    };
    for (k, _) in code.char_indices().filter(|&(k, _)| starts(k)) {
        let rest = &code[k..];
        let word_end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        let word = &rest[..word_end];
        if word.is_empty() || !rest[word_end..].starts_with("::") {
            continue;
        }
        // containment: the parent's declaration and re-export of its own child
        let statement_start = code[..k].rfind([';', '{', '}']).map_or(0, |n| n + 1);
        let statement = code[statement_start..k].trim();
        let reexport = statement.starts_with("pub use") || statement.starts_with("pub(crate) use");
        let (base, path) = match word {
            "crate" => (vec![], &rest[word_end + 2..]),
            "self" => (module.to_vec(), &rest[word_end + 2..]),
            "super" => (module.to_vec(), rest),
            w if children.contains(w) && !reexport => (module.to_vec(), rest),
            _ => continue,
        };
        for p in tree(path) {
            let mut abs = base.clone();
            for seg in p {
                match seg.as_str() {
                    "super" => {
                        abs.pop();
                    }
                    "self" => {}
                    _ => abs.push(seg),
                }
            }
            let into_child = abs.len() > module.len() && abs.starts_with(module);
            if !(reexport && into_child) {
                out.push(abs);
            }
        }
    }
    out
}

/// The stages in order and the utilities, from `lib.rs`'s crate docs.
pub fn stage_order(lib: &str) -> (Vec<String>, Vec<String>) {
    let name = |l: &str| {
        let a = l.find("[`")? + 2;
        Some(l[a..a + l[a..].find('`')?].to_string())
    };
    let stages = lib
        .lines()
        .filter_map(|l| l.strip_prefix("//! "))
        .filter(|l| {
            l.split_once(". ")
                .is_some_and(|(n, _)| n.parse::<u32>().is_ok())
        })
        .filter_map(name)
        .collect();
    let utilities = lib
        .lines()
        .find(|l| l.contains("utilities"))
        .into_iter()
        .chain(
            lib.lines()
                .skip_while(|l| !l.contains("utilities"))
                .skip(1)
                .take(1),
        )
        .flat_map(|l| {
            l.split("[`")
                .skip(1)
                .map(|s| s[..s.find('`').unwrap()].to_string())
        })
        .collect();
    (stages, utilities)
}

/// "a -> b" for each reference that breaks the order, and for each reference of a face to a
/// module neither in [`FACES_MAY_USE`], a utility nor a face.
pub fn violations(krate: &Crate, stages: &[String], utilities: &[String]) -> Vec<String> {
    const FACES: [&str; 2] = ["cli", "figures"];
    const FACES_MAY_USE: [&str; 3] = ["params", "results", "output"];
    let stage = |m: &Module| m.first().and_then(|s| stages.iter().position(|x| x == s));
    let mut wrong = vec![];
    for (from, targets) in krate.edges() {
        let Some(a) = stage(&from) else { continue };
        for to in targets {
            let (Some(top), Some(b)) = (to.first(), stage(&to)) else {
                continue;
            };
            let face = FACES.contains(&from[0].as_str());
            let face_may = FACES_MAY_USE.contains(&top.as_str())
                || FACES.contains(&top.as_str())
                || utilities.contains(top);
            if b > a || (face && !face_may) {
                wrong.push(format!("{} -> {}", from.join("::"), to.join("::")));
            }
        }
    }
    wrong
}

/// Every set of files each reachable from every other.
pub fn cycles(krate: &Crate) -> BTreeSet<Vec<String>> {
    let graph = krate.edges();
    let reach = |from: &Module| {
        let (mut seen, mut todo) = (BTreeSet::new(), vec![from.clone()]);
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
    reachable
        .iter()
        .filter(|(m, r)| r.contains(*m))
        .map(|(m, r)| {
            r.iter()
                .filter(|t| reachable[*t].contains(m))
                .map(|t| t.join("::"))
                .collect()
        })
        .collect()
}

/// Every set of sibling modules (one parent; each with its whole subtree) each reachable from
/// every other: `a::x` using `b` while `b` uses `a::y` is a cycle of `a` and `b`.
pub fn sibling_cycles(krate: &Crate) -> BTreeSet<Vec<String>> {
    let graph = krate.edges();
    let mut found = BTreeSet::new();
    for parent in krate.modules.keys() {
        let siblings: Vec<Module> = krate
            .children(parent)
            .into_iter()
            .map(|c| [parent.clone(), vec![c]].concat())
            .collect();
        let owner = |m: &Module| siblings.iter().position(|s| m.starts_with(s));
        let mut collapsed = vec![BTreeSet::new(); siblings.len()];
        for (from, targets) in &graph {
            let Some(a) = owner(from) else { continue };
            for b in targets.iter().filter_map(owner).filter(|&b| b != a) {
                collapsed[a].insert(b);
            }
        }
        let reach = |from: usize| {
            let (mut seen, mut todo) = (BTreeSet::new(), vec![from]);
            while let Some(m) = todo.pop() {
                for &t in &collapsed[m] {
                    if seen.insert(t) {
                        todo.push(t);
                    }
                }
            }
            seen
        };
        let reachable: Vec<BTreeSet<usize>> = (0..siblings.len()).map(reach).collect();
        for (a, r) in reachable.iter().enumerate() {
            if r.contains(&a) {
                found.insert(
                    r.iter()
                        .filter(|&&b| reachable[b].contains(&a))
                        .map(|&b| siblings[b].join("::"))
                        .collect(),
                );
            }
        }
    }
    found
}
