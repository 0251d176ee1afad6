//! The files a command will touch, known before it runs: every output (a CSV and its sidecar, a
//! summary, a picture and the data beside it) and every input it reads. [`FilePlan::check`]
//! refuses, naming both, two outputs that are one file or an output that is an input, so no
//! result is written over another (`--out run.json` would otherwise put the sidecar over its
//! own CSV) and no input is destroyed by its own run.
//!
//! Two paths are one file when they name it after the current folder, `.`, `..` and symbolic
//! links are resolved: `run.csv`, `./run.csv` and `out/../run.csv` are the same file.

use super::files::{identity, sidecar_path};
use std::path::{Path, PathBuf};

/// Whether the command writes or reads a planned file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    Writes,
    Reads,
}

/// One file of a command: the flag whose value decides its path, what it is, where it is.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedFile {
    pub flag: &'static str,
    /// What the file is, as the refusal names it ("`--out`'s sidecar").
    pub role: String,
    pub path: PathBuf,
    pub access: Access,
}

/// Every file one command will write or read, in the order it names them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FilePlan {
    pub files: Vec<PlannedFile>,
}

/// Two planned files that are one.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum Collision {
    #[error(
        "{first} and {second} would be the same file `{path}`, one written over the other; give them different names"
    )]
    TwoOutputs {
        first: String,
        second: String,
        path: String,
    },
    #[error(
        "{output} would be written over {input}, which this run reads: `{path}`; choose another name"
    )]
    OverInput {
        output: String,
        input: String,
        path: String,
    },
}

impl FilePlan {
    pub fn new() -> Self {
        Self::default()
    }

    fn add(mut self, flag: &'static str, role: String, path: &Path, access: Access) -> Self {
        self.files.push(PlannedFile {
            flag,
            role,
            path: path.to_path_buf(),
            access,
        });
        self
    }

    /// A file written at `--flag`'s path.
    pub fn output(self, flag: &'static str, path: &Path) -> Self {
        self.add(flag, format!("`--{flag}`"), path, Access::Writes)
    }

    /// A file written at a path derived from `--flag`'s (`what` says how).
    pub fn derived(self, flag: &'static str, what: &str, path: &Path) -> Self {
        self.add(flag, format!("`--{flag}`'s {what}"), path, Access::Writes)
    }

    /// A CSV at `--flag`'s path and its sidecar (`super::files::sidecar_path`).
    pub fn table(self, flag: &'static str, csv: &Path) -> Self {
        let sidecar = sidecar_path(csv);
        self.output(flag, csv).derived(flag, "sidecar", &sidecar)
    }

    /// A picture at `--flag`'s path with its curve's CSV and sidecar beside it
    /// (`<stem>.csv`, `<stem>.json`).
    pub fn picture_with_data(self, flag: &'static str, picture: &Path) -> Self {
        let csv = picture.with_extension("csv");
        let sidecar = sidecar_path(&csv);
        self.output(flag, picture)
            .derived(flag, "data (CSV)", &csv)
            .derived(flag, "data's sidecar", &sidecar)
    }

    /// A file read at `--flag`'s path (`role` names it).
    pub fn input(self, flag: &'static str, role: String, path: &Path) -> Self {
        self.add(flag, role, path, Access::Reads)
    }

    /// The first pair of planned files that are one file with at least one of them written,
    /// refused; Ok when every output is its own file and no input is written over.
    pub fn check(&self) -> Result<(), Collision> {
        let identities: Vec<PathBuf> = self.files.iter().map(|f| identity(&f.path)).collect();
        for (j, b) in self.files.iter().enumerate() {
            for (i, a) in self.files[..j].iter().enumerate() {
                if identities[i] != identities[j] {
                    continue;
                }
                let path = b.path.display().to_string();
                match (a.access, b.access) {
                    (Access::Writes, Access::Writes) => {
                        return Err(Collision::TwoOutputs {
                            first: a.role.clone(),
                            second: b.role.clone(),
                            path,
                        });
                    }
                    (Access::Writes, Access::Reads) | (Access::Reads, Access::Writes) => {
                        let (output, input) = if a.access == Access::Writes {
                            (a, b)
                        } else {
                            (b, a)
                        };
                        return Err(Collision::OverInput {
                            output: output.role.clone(),
                            input: input.role.clone(),
                            path,
                        });
                    }
                    // reading one file twice loses nothing
                    (Access::Reads, Access::Reads) => {}
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_of_one_file_are_one_identity() {
        let here = identity(Path::new("run.csv"));
        assert_eq!(identity(Path::new("./run.csv")), here);
        assert_eq!(identity(Path::new("nowhere/../run.csv")), here);
        assert_ne!(identity(Path::new("run.json")), here);
    }

    #[test]
    fn a_csv_named_like_its_sidecar_is_refused_naming_both() {
        let e = FilePlan::new()
            .table("out", Path::new("run.json"))
            .check()
            .unwrap_err();
        assert_eq!(
            e,
            Collision::TwoOutputs {
                first: "`--out`".into(),
                second: "`--out`'s sidecar".into(),
                path: "run.json".into()
            }
        );
        assert!(
            FilePlan::new()
                .table("out", Path::new("run.csv"))
                .check()
                .is_ok()
        );
    }

    #[test]
    fn an_output_over_an_input_is_refused_and_two_reads_are_not() {
        let plan = FilePlan::new()
            .input("shards", "shard `a.csv`".into(), Path::new("a.csv"))
            .input("shards", "shard `a.csv`".into(), Path::new("./a.csv"));
        assert!(plan.clone().check().is_ok());
        let e = plan.table("out", Path::new("a.csv")).check().unwrap_err();
        assert!(matches!(e, Collision::OverInput { .. }), "{e}");
        assert!(
            e.to_string()
                .contains("`--out` would be written over shard `a.csv`")
        );
    }
}
