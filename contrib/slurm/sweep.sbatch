#!/usr/bin/env bash
#SBATCH --job-name=twistcar-sweep
#SBATCH --output=twistcar-sweep-%A_%a.out
# One shard of a sweep per array task: sbatch --array=1-N sweep.sbatch OUTDIR SWEEP-ARGS...
# The task derives its shard K/N from SLURM_ARRAY_TASK_ID, _MIN and _COUNT and writes
# OUTDIR/shard_K.csv with its sidecar. To rerun only some shards of an N-task array, submit
# --array=K1,K2 with --export=ALL,TWISTCAR_SHARDS=N: the shard is then given explicitly.
# TWISTCAR names the binary (default: twistcar on the PATH).
set -euo pipefail
out=$1
shift
shard=()
if [ -n "${TWISTCAR_SHARDS:-}" ]; then
    shard=(--shard "$SLURM_ARRAY_TASK_ID/$TWISTCAR_SHARDS")
fi
exec "${TWISTCAR:-twistcar}" sweep "$@" "${shard[@]}" --out "$out/shard_${SLURM_ARRAY_TASK_ID}.csv"
