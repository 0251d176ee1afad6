//! No output lost: every command that writes files plans all of them before any work
//! (`twistcar::cli::file_plan`), and refuses, naming both, two of them that are one file or an
//! output that would be written over an input of the same run: exit 2, nothing written.
//!
//! The colliding command lines are found from each command's own plan, not listed here: for
//! every output and every other planned file, the output's flag is set to that file's path
//! (and to its spellings with `./`, and with the other extensions a derived file may take) and
//! the plan asked again; every setting that makes the two one file must be refused. A real run
//! of each command writes exactly its plan's outputs, so a new output cannot slip past the plan.

mod common;

use common::cli::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use twistcar::output::plan::{Access, FilePlan, PlannedFile};

fn plan(args: &[String]) -> anyhow::Result<FilePlan> {
    let argv = std::iter::once("twistcar".to_string()).chain(args.iter().cloned());
    Ok(twistcar::cli::file_plan(argv.map(Into::into))?.expect("not --help"))
}

/// The file a path names, resolved here independently of the library: every path of these
/// tests lies in an existing scratch folder, so the folder's canonical form and the name.
fn same_file(a: &Path, b: &Path) -> bool {
    let resolve = |p: &Path| {
        let dir = p.parent().unwrap().canonicalize().unwrap();
        dir.join(p.file_name().unwrap())
    };
    resolve(a) == resolve(b)
}

/// Every file in `dir` (recursively) with its bytes.
fn contents(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut all = BTreeMap::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            all.extend(contents(&path));
        } else {
            all.insert(path.clone(), std::fs::read(&path).unwrap());
        }
    }
    all
}

/// `args` with the value of `--flag` replaced by `value`.
fn with_flag(args: &[String], flag: &str, value: &Path) -> Option<Vec<String>> {
    let at = args.iter().position(|a| *a == format!("--{flag}"))?;
    let mut changed = args.to_vec();
    changed[at + 1] = value.display().to_string();
    Some(changed)
}

/// The paths a flag may be set to so that its file meets `target`: the target itself, spelled
/// with `./`, and with each extension a derived file (sidecar, picture data) may take.
fn candidates(target: &Path) -> Vec<PathBuf> {
    let dir = target.parent().unwrap();
    let mut all = vec![
        target.to_path_buf(),
        dir.join(".").join(target.file_name().unwrap()),
    ];
    for extension in ["csv", "json", "svg", "png", "pdf"] {
        all.push(target.with_extension(extension));
    }
    all
}

fn role_of<'p>(plan: &'p FilePlan, role: &str) -> Option<&'p PlannedFile> {
    plan.files.iter().find(|f| f.role == role)
}

/// Every colliding setting of one output's flag found from `args`'s plan is refused: exit 2,
/// one line naming a colliding pair of the changed plan, no file written or changed in `dir`.
/// Returns the pairs (output role, other role) that were made to collide.
fn assert_every_collision_refused(args: &[String], dir: &Path) -> Vec<(String, String)> {
    let base = plan(args).unwrap();
    base.check()
        .expect("the base command line has no collision");
    let before = contents(dir);
    let mut collided = vec![];
    for a in base.files.iter().filter(|f| f.access == Access::Writes) {
        for b in base.files.iter().filter(|f| f.role != a.role) {
            for value in candidates(&b.path) {
                let Some(changed) = with_flag(args, a.flag, &value) else {
                    continue;
                };
                // a value the options refuse (a picture named .json) is no collision to test
                let Ok(p) = plan(&changed) else { continue };
                let (Some(a2), Some(b2)) = (role_of(&p, &a.role), role_of(&p, &b.role)) else {
                    continue;
                };
                if !same_file(&a2.path, &b2.path) {
                    continue;
                }
                let colliding: Vec<(&str, &str)> = p
                    .files
                    .iter()
                    .enumerate()
                    .flat_map(|(i, x)| p.files[i + 1..].iter().map(move |y| (x, y)))
                    .filter(|(x, y)| {
                        same_file(&x.path, &y.path)
                            && (x.access == Access::Writes || y.access == Access::Writes)
                    })
                    .map(|(x, y)| (x.role.as_str(), y.role.as_str()))
                    .collect();
                let argv: Vec<&str> = changed.iter().map(String::as_str).collect();
                let r = twistcar(&argv);
                let err = String::from_utf8_lossy(&r.stderr);
                assert_eq!(r.status.code(), Some(2), "{argv:?} was not refused: {err}");
                assert_eq!(err.trim().lines().count(), 1, "{argv:?}: {err}");
                assert!(
                    colliding
                        .iter()
                        .any(|(x, y)| err.contains(x) && err.contains(y)),
                    "{argv:?}: the refusal names none of {colliding:?}: {err}"
                );
                assert_eq!(contents(dir), before, "{argv:?} wrote or changed a file");
                collided.push((a.role.clone(), b.role.clone()));
            }
        }
    }
    collided.sort();
    collided.dedup();
    collided
}

/// A run of `args` writes exactly its plan's outputs into `dir` (which holds only `inputs`).
fn assert_run_writes_its_plan(args: &[String], dir: &Path, inputs: usize) {
    let planned: Vec<PathBuf> = plan(args)
        .unwrap()
        .files
        .into_iter()
        .filter(|f| f.access == Access::Writes)
        .map(|f| f.path)
        .collect();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let r = twistcar(&argv);
    assert!(
        r.status.success(),
        "{argv:?}: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    let written = contents(dir);
    assert_eq!(
        written.len(),
        inputs + planned.len(),
        "{argv:?} wrote {:?}",
        written.keys()
    );
    for path in &planned {
        assert!(
            written.keys().any(|w| same_file(w, path)),
            "{argv:?} did not write its planned `{}`",
            path.display()
        );
    }
}

fn args(dir: &Path, words: &[&str]) -> Vec<String> {
    // `@name` is a file in the scratch folder
    words
        .iter()
        .map(|w| match w.strip_prefix('@') {
            Some(name) => dir.join(name).display().to_string(),
            None => w.to_string(),
        })
        .collect()
}

/// The command lines, each cheap, with every output flag given.
fn commands() -> Vec<(&'static str, Vec<&'static str>)> {
    let plane = [&LANDSHARK_PLANE[..], &["--nx", "4", "--ny", "4"]].concat();
    vec![
        (
            "simulate",
            vec![
                "simulate", "--preset", "robot", "--t-end", "0.2", "--dt", "0.1", "--out",
                "@run.csv", "--plot", "@run.svg",
            ],
        ),
        (
            "steady",
            vec![
                "steady",
                "--preset",
                "robot",
                "--rolling",
                "0.5,0.5",
                "--csv",
                "@st.csv",
            ],
        ),
        (
            "sweep",
            vec![
                "sweep",
                "--preset",
                "robot-hybrid",
                "--omega-min",
                "2.5",
                "--omega-max",
                "2.5",
                "--out",
                "@sw.csv",
                "--summary",
                "@sw_summary.json",
                "--plot",
                "@sw.svg",
            ],
        ),
        (
            "continue",
            vec![
                "continue",
                "--preset",
                "robot-hybrid",
                "--from",
                "2.8",
                "--to",
                "2.85",
                "--out",
                "@branch.csv",
                "--plot",
                "@branch.svg",
            ],
        ),
        (
            "meanacc",
            vec![
                "meanacc", "--preset", "robot", "--eps", "0.5", "--plot", "@ma.svg",
            ],
        ),
        (
            "reversal",
            vec!["reversal", "--preset", "robot", "--plot", "@rv.svg"],
        ),
        (
            "map",
            [
                &["map"],
                &plane[..],
                &["--out", "@map.svg", "--csv", "@cells.csv"],
            ]
            .concat(),
        ),
        (
            "map, picture data beside",
            [&["map"], &plane[..], &["--out", "@map.svg"]].concat(),
        ),
    ]
}

#[test]
fn every_command_refuses_every_collision_of_its_planned_files() {
    for (name, words) in commands() {
        let dir = scratch_dir(&format!("outputs-{}", name.replace([' ', ','], "-")));
        let args = args(&dir, &words);
        let collided = assert_every_collision_refused(&args, &dir);
        println!("{name}: refused {collided:?}");
        let planned = plan(&args).unwrap();
        let tables: Vec<&PlannedFile> = planned
            .files
            .iter()
            .filter(|f| {
                planned
                    .files
                    .iter()
                    .any(|g| g.role == format!("{}'s sidecar", f.role))
            })
            .collect();
        // each table's CSV can be named like its own sidecar, and that was tried
        for csv in &tables {
            let sidecar = format!("{}'s sidecar", csv.role);
            assert!(
                collided.contains(&(csv.role.clone(), sidecar.clone())),
                "{name}: {} named like {sidecar} was not tried: {collided:?}",
                csv.role
            );
        }
        if collided.is_empty() {
            // a picture with its data beside it and nothing else: the extensions keep them apart
            let mut extensions: Vec<_> = planned.files.iter().map(|f| f.path.extension()).collect();
            extensions.sort();
            extensions.dedup();
            assert_eq!(extensions.len(), planned.files.len(), "{name}: {planned:?}");
        }
        assert_no_file_left(&dir);
    }
}

#[test]
fn every_command_writes_exactly_its_planned_files() {
    for (name, words) in commands() {
        let dir = scratch_dir(&format!("planned-{}", name.replace([' ', ','], "-")));
        assert_run_writes_its_plan(&args(&dir, &words), &dir, 0);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// Two real sweep shards in `dir` (shard_1.csv, shard_2.csv with their sidecars).
fn sweep_shards(dir: &Path) -> Vec<String> {
    (1..=2)
        .map(|k| {
            let out = dir.join(format!("shard_{k}.csv")).display().to_string();
            let shard = format!("{k}/2");
            let r = twistcar(&[
                "sweep",
                "--preset",
                "robot-hybrid",
                "--omega-min",
                "2.5",
                "--omega-max",
                "2.6",
                "--step",
                "0.1",
                "--shard",
                &shard,
                "--out",
                &out,
            ]);
            assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
            out
        })
        .collect()
}

#[test]
fn merge_refuses_writing_over_its_shards_and_writes_its_plan() {
    let dir = scratch_dir("outputs-merge");
    let mut argv = vec!["merge".to_string()];
    argv.extend(sweep_shards(&dir));
    argv.extend(args(
        &dir,
        &["--out", "@merged.csv", "--summary", "@merged_summary.json"],
    ));
    let collided = assert_every_collision_refused(&argv, &dir);
    for (output, input) in [
        ("`--out`", "shard"),
        ("`--out`", "the sidecar of shard"),
        ("`--summary`", "shard"),
    ] {
        assert!(
            collided
                .iter()
                .any(|(a, b)| a == output && b.starts_with(input)),
            "merge: {output} over {input} not tried: {collided:?}"
        );
    }
    assert_run_writes_its_plan(&argv, &dir, 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_issues_examples_are_refused_naming_the_csv_and_its_sidecar() {
    let dir = scratch_dir("outputs-examples");
    let at = |name: &str| dir.join(name).display().to_string();
    for argv in [
        vec![
            "simulate",
            "--preset",
            "robot",
            "--t-end",
            "2",
            "--out",
            &at("run.json"),
        ],
        vec![
            "steady",
            "--preset",
            "robot",
            "--rolling",
            "0.5,0.5",
            "--csv",
            &at("st.json"),
        ],
    ] {
        let r = twistcar(&argv);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{argv:?}: {err}");
        assert!(err.contains("would be the same file"), "{err}");
        let flag = argv[argv.len() - 2];
        assert!(
            err.contains(&format!("`{flag}` and `{flag}`'s sidecar")),
            "{err}"
        );
    }
    assert_no_file_left(&dir);
}
