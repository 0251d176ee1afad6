#!/usr/bin/env bash
# Times a new user's first contact: a fresh clone of HEAD with an empty target folder, then the
# README's two commands, one after the other. Writes benches/first_build.json (wall seconds of
# each, the derivation's own run time, and which packages the second command compiled).
# Run it alone: a second cargo build on the machine would share its cores (and Symbolica's
# one-thread lock). Usage: benches/first_build.sh [WORKDIR]
set -euo pipefail
repo=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
work=${1:-$(mktemp -d)}
commit=$(git -C "$repo" rev-parse HEAD)
git clone -q "$repo" "$work/clone"
cd "$work/clone"
export SYMBOLICA_HIDE_BANNER=1
unset CARGO_TARGET_DIR

t0=$(date +%s.%N)
cargo run --release -- figures >"$work/figures.out" 2>"$work/figures.err"
t1=$(date +%s.%N)
cargo test --release >"$work/test.out" 2>"$work/test.err"
t2=$(date +%s.%N)

# What the second command compiled: after the first, only test targets should be new.
recompiled=$(grep -o 'Compiling [^ ]* v[^ ]*' "$work/test.err" | sed 's/Compiling //' | sort -u | tr '\n' ',' | sed 's/,$//')
derivation=$(cat target/release/build/twistcar-*/derivation_seconds.txt 2>/dev/null | head -n 1)
passed=$(grep -c '^test result: ok' "$work/test.out" || true)
python3 - "$repo/benches/first_build.json" <<PY
import json, sys
json.dump({
    "what": "a fresh clone with an empty target folder, then the README's two commands",
    "commit": "$commit",
    "machine": "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)",
    "rustc": "$(rustc --version)",
    "first_command": "cargo run --release -- figures",
    "first_command_seconds": round($t1 - $t0, 1),
    "second_command": "cargo test --release",
    "second_command_seconds": round($t2 - $t1, 1),
    "derivation_seconds": float("${derivation:-nan}"),
    "second_command_compiled": "$recompiled".split(",") if "$recompiled" else [],
    "test_binaries_passed": $passed,
}, open(sys.argv[1], "w"), indent=2)
open(sys.argv[1], "a").write("\n")
PY
cat "$repo/benches/first_build.json"
