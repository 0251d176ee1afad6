"""Counts of a `cargo mutants` run by folder, with the 95% Wilson interval of the share caught
(docs/mutants.md). A timeout counts as caught (the mutant made the tests hang); an unviable
mutant (it does not build) counts in neither.

A run done in shards (across sessions) is several files; each mutant counts once, by the last
file that has it. `--keep OUT.json` writes the outcomes' names and verdicts alone, the record
committed under contrib/mutants/runs/.

`--judged FILE` adds a second table, after judgement: FILE has one missed mutant per line,
`VERDICT<TAB>NAME<TAB>REASON`, with VERDICT `equivalent` (it computes the same results: out of
the viable count), `closed` (a test added after the commit fails on it, checked by applying it
by hand: counted as caught) or `open` (a gap left: still missed).

`--sample SAMPLE.txt` counts only the sample's mutants (sample.py's names): cargo-mutants
27.1.0's `--re` lets every struct-field deletion through, so a run holds some mutants outside
the sample; they are listed apart.

Usage: python3 contrib/mutants/summary.py OUTCOMES.json [MORE.json ...] [--keep OUT.json]
       [--judged JUDGED.tsv] [--sample SAMPLE.txt]
"""
import json
import math
import sys
from collections import Counter

FOLDERS = ["src/asymptotics", "src/simulation", "src/results"]
KIND = {"CaughtMutant": "caught", "MissedMutant": "missed", "Timeout": "timeout", "Unviable": "unviable"}


def wilson(k, n, z=1.96):
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (centre - half, centre + half)


def main():
    args = sys.argv[1:]
    keep = judged = None
    if "--keep" in args:
        i = args.index("--keep")
        keep = args[i + 1]
        del args[i : i + 2]
    sample = None
    if "--sample" in args:
        i = args.index("--sample")
        sample = {l.strip() for l in open(args[i + 1]) if l.strip()}
        del args[i : i + 2]
    if "--judged" in args:
        i = args.index("--judged")
        judged = args[i + 1]
        del args[i : i + 2]
    # a mutant by its name and position in the listing (two mutants may share a name)
    verdicts = {}
    for path in args:
        seen = Counter()
        for o in json.load(open(path))["outcomes"]:
            scenario = o.get("scenario")
            if not isinstance(scenario, dict) or "Mutant" not in scenario:
                continue
            name = scenario["Mutant"]["name"]
            seen[name] += 1
            verdicts[(name, seen[name])] = o["summary"]
    if keep:
        record = [{"scenario": {"Mutant": {"name": n}}, "summary": v} for (n, _), v in sorted(verdicts.items())]
        json.dump({"outcomes": record}, open(keep, "w"), indent=0)
    if sample is not None:
        outside = sorted({n for (n, _) in verdicts if n not in sample})
        verdicts = {key: v for key, v in verdicts.items() if key[0] in sample}
        missing = sorted(sample - {n for (n, _) in verdicts})
        print(f"{len(outside)} mutants run outside the sample (not counted); {len(missing)} of the sample's {len(sample)} names not run yet")
        print()
    table(verdicts)
    if judged:
        verdict_of = {}
        for line in open(judged):
            if line.strip() and not line.startswith("#"):
                verdict, name, _reason = line.rstrip("\n").split("\t")
                verdict_of[name] = verdict
        after = {}
        for (name, k), summary in verdicts.items():
            v = verdict_of.get(name)
            if summary == "MissedMutant" and v == "equivalent":
                continue
            after[(name, k)] = "CaughtMutant" if summary == "MissedMutant" and v == "closed" else summary
        unjudged = sorted({n for (n, _), s in verdicts.items() if s == "MissedMutant" and n not in verdict_of})
        print()
        print("After judgement (equivalent mutants out of the count, closed gaps caught):")
        print()
        table(after)
        if unjudged:
            print(f"\n{len(unjudged)} missed mutants not judged:")
            for n in unjudged:
                print("  " + n)


def table(verdicts):
    counts = {f: Counter() for f in FOLDERS}
    for (name, _), summary in verdicts.items():
        folder = next(f for f in FOLDERS if name.startswith(f + "/"))
        counts[folder][KIND.get(summary, summary)] += 1
    print("| folder | caught | timeout | missed | unviable | caught of viable | 95% interval |")
    print("|---|---|---|---|---|---|---|")
    for f, c in counts.items():
        caught = c["caught"] + c["timeout"]
        viable = caught + c["missed"]
        lo, hi = wilson(caught, viable)
        share = f"{100 * caught / viable:.0f} % ({caught}/{viable})" if viable else "none run"
        print(f"| `{f}/` | {c['caught']} | {c['timeout']} | {c['missed']} | {c['unviable']} | {share} | {100 * lo:.0f}-{100 * hi:.0f} % |")

if __name__ == "__main__":
    main()
