#!/usr/bin/env bash
#SBATCH --job-name=twistcar-shard
#SBATCH --output=twistcar-shard-%A_%a.out
# One shard of a sweep or map per array task:
#   sbatch --array=1-N shard.sbatch OUTDIR sweep|map ARGS...
# The task derives its shard K/N from SLURM_ARRAY_TASK_ID, _MIN and _COUNT and writes
# OUTDIR/shard_K.csv with its sidecar. To rerun only some shards of an N-task array, submit
# --array=K1,K2 with --export=ALL,TWISTCAR_SHARDS=N: the shard is then given explicitly.
# TWISTCAR names the binary (default: twistcar on the PATH).
set -euo pipefail
out=$1
command=$2
shift 2
shard=()
if [ -n "${TWISTCAR_SHARDS:-}" ]; then
    shard=(--shard "$SLURM_ARRAY_TASK_ID/$TWISTCAR_SHARDS")
fi
csv="$out/shard_${SLURM_ARRAY_TASK_ID}.csv"
case "$command" in
sweep) exec "${TWISTCAR:-twistcar}" sweep "$@" "${shard[@]}" --out "$csv" ;;
map) exec "${TWISTCAR:-twistcar}" map "$@" "${shard[@]}" --csv "$csv" ;;
*) echo "shard.sbatch: the command is sweep or map, got $command" >&2; exit 2 ;;
esac
