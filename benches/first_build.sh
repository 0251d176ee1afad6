#!/usr/bin/env bash
# Times a new user's first contact: a fresh clone of HEAD with an empty target folder, then the
# README's two commands, one after the other. Writes benches/first_build.json: the wall seconds
# of each, the derivation's own run time by stage, and whether the second command built the
# crate's library again (it must not: both commands share one build).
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

library() { ls -l --time-style=+%s.%N target/release/deps/libtwistcar-*.rlib 2>/dev/null || true; }

t0=$(date +%s.%N)
cargo run --release -- figures >"$work/figures.out" 2>"$work/figures.err"
t1=$(date +%s.%N)
before=$(library)
cargo test --release >"$work/test.out" 2>"$work/test.err"
t2=$(date +%s.%N)
after=$(library)

python3 - "$repo/benches/first_build.json" "$work" <<PY
import json, re, sys, glob
work = sys.argv[2]
stages = []
for path in glob.glob("target/release/build/twistcar-*/out/derivation_seconds.txt"):
    for line in open(path):
        seconds, name = line.strip().split(" ", 1)
        stages.append({"stage": name, "seconds": float(seconds)})
test_out = open(work + "/test.out").read()
json.dump({
    "what": "a fresh clone with an empty target folder, then the README's two commands",
    "commit": "$commit",
    "machine": "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)",
    "rustc": "$(rustc --version)",
    "first_command": "cargo run --release -- figures",
    "first_command_seconds": round($t1 - $t0, 1),
    "second_command": "cargo test --release",
    "second_command_seconds": round($t2 - $t1, 1),
    "derivation_seconds": next((s["seconds"] for s in stages if s["stage"] == "total"), None),
    "derivation_stages": [s for s in stages if s["stage"] != "total"],
    "second_command_rebuilt_library": """$before""" != """$after""",
    "test_binaries_passed": len(re.findall(r"^test result: ok", test_out, re.M)),
    "test_binaries_failed": len(re.findall(r"^test result: FAILED", test_out, re.M)),
}, open(sys.argv[1], "w"), indent=2)
open(sys.argv[1], "a").write("\n")
PY
cat "$repo/benches/first_build.json"
