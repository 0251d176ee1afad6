#!/usr/bin/env bash
#SBATCH --job-name=twistcar-merge
#SBATCH --output=twistcar-merge-%j.out
# Joins OUTDIR/shard_*.csv of a sweep or map into the whole run's outputs:
#   sbatch --dependency=afterok:ARRAY_JOB merge.sbatch OUTDIR sweep|map
# A sweep gives OUTDIR/sweep.csv, its sidecar and OUTDIR/sweep_summary.json; a map gives
# OUTDIR/map.csv, its sidecar and OUTDIR/map.png. Fails, naming the missing points and
# shards, if a shard is missing.
set -euo pipefail
out=$1
case "$2" in
sweep) extra=(--out "$out/sweep.csv" --summary "$out/sweep_summary.json") ;;
map) extra=(--out "$out/map.csv" --picture "$out/map.png") ;;
*) echo "merge.sbatch: the command is sweep or map, got $2" >&2; exit 2 ;;
esac
exec "${TWISTCAR:-twistcar}" merge "$out"/shard_*.csv "${extra[@]}"
