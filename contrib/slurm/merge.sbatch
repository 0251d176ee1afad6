#!/usr/bin/env bash
#SBATCH --job-name=twistcar-merge
#SBATCH --output=twistcar-merge-%j.out
# Joins OUTDIR/shard_*.csv into OUTDIR/sweep.csv, its sidecar and OUTDIR/sweep_summary.json:
# sbatch --dependency=afterok:ARRAY_JOB merge.sbatch OUTDIR. Fails, naming the missing grid
# frequencies and shards, if a shard is missing.
set -euo pipefail
out=$1
exec "${TWISTCAR:-twistcar}" merge "$out"/shard_*.csv --out "$out/sweep.csv" \
    --summary "$out/sweep_summary.json"
