#!/usr/bin/env bash
# Submits a sweep or map as an N-task Slurm array and its merge as a job that starts when every
# task has succeeded (--dependency=afterok):
#   contrib/slurm/submit.sh N OUTDIR sweep|map ARGS...
# Prints the two job ids. With SBATCH_WAIT=1 in the environment each sbatch waits for its job.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tasks=$1
out=$(realpath -m "$2")
command=$3
shift 3
mkdir -p "$out"
array=$(sbatch --parsable --array=1-"$tasks" "$here/shard.sbatch" "$out" "$command" "$@")
merge=$(sbatch --parsable --dependency=afterok:"${array%%;*}" "$here/merge.sbatch" "$out" "$command")
echo "array job $array, merge job $merge"
