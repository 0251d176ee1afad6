"""A seeded random sample of `cargo mutants`' mutants, stratified by folder (docs/mutants.md).

Lists the mutants of each folder (`cargo mutants --list --json`), draws COUNT of each with
Python's random.Random(SEED), and writes the sample's names (sample.txt) and one regex that
matches exactly them (sample.re) for `cargo mutants --re "$(cat sample.re)"`.

Usage: python3 contrib/mutants/sample.py OUT_DIR [SEED] [COUNT]
"""
import json
import random
import subprocess
import sys
from pathlib import Path

FOLDERS = ["src/asymptotics", "src/simulation", "src/results"]
# regex-syntax's meta characters: every other character stands for itself
META = set("\\.+*?()|[]{}^$#&-~")


def listed(folder):
    out = subprocess.run(
        ["cargo", "mutants", "--no-default-features", "--list", "--json",
         "-f", f"{folder}/**/*.rs", "-f", f"{folder}/*.rs"],
        check=True, capture_output=True, text=True,
    ).stdout
    return sorted(m["name"] for m in json.loads(out))


def escape(name):
    return "".join("\\" + c if c in META else c for c in name)


def main():
    out = Path(sys.argv[1])
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 33
    count = int(sys.argv[3]) if len(sys.argv) > 3 else 75
    out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(seed)
    sample = []
    for folder in FOLDERS:
        names = listed(folder)
        chosen = rng.sample(names, min(count, len(names)))
        print(f"{folder}: {len(chosen)} of {len(names)} mutants")
        sample += sorted(chosen)
    (out / "sample.txt").write_text("\n".join(sample) + "\n")
    (out / "sample.re").write_text("^(" + "|".join(escape(n) for n in sample) + ")$")


if __name__ == "__main__":
    main()
