//! What a shard of a sweep or map records in its sidecar for `twistcar merge`: its shard K/N,
//! where that came from, and the command line without its output and shard flags (which the
//! merge parses again as the whole run).

/// Flags that name outputs or the shard: a shard's command line without them is the whole run's.
const NOT_RECORDED: [&str; 5] = ["--out", "--plot", "--summary", "--shard", "--csv"];

/// What a shard's sidecar records for the merge: its shard K/N, where that came from, and the
/// command line without its output flags ([`recorded_command`]).
pub(super) fn record(
    shard: super::super::options::Shard,
    source: &super::super::options::ShardSource,
    command: &[String],
) -> crate::output::inputs::ShardRecord {
    crate::output::inputs::ShardRecord {
        shard: format!("{}/{}", shard.k, shard.n),
        source: source.text(),
        command: command.to_vec(),
    }
}

/// `args` (after the program name) without [`NOT_RECORDED`] and their values.
pub(super) fn recorded_command(args: &[String]) -> Vec<String> {
    let mut out = vec![];
    let mut skip_value = false;
    for a in args {
        if skip_value {
            skip_value = false;
        } else if NOT_RECORDED.contains(&a.as_str()) {
            skip_value = true;
        } else if !NOT_RECORDED.iter().any(|f| a.starts_with(&format!("{f}="))) {
            out.push(a.clone());
        }
    }
    out
}
