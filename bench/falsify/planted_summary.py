"""Sums up planted_bench.sh: per method, the seeds in which the search found the planted region
(a counterexample whose first failure's true causes hold SLIDE-OUT@LIFT, at a friction below
0.34) and made a mode of it, the planted mode's probability estimate (every mode of that
signature summed: p, interval) and whether its interval covers the computed value."""
import collections
import glob
import json
import os
import sys

from falsify_runs import overhead

PLANTED = "SLIDE-OUT@LIFT"


def planted_trials(path):
    hits = 0
    for line in open(path):
        t = json.loads(line)
        r = t["record"]
        if not t["counterexample"] or not r["failures"]:
            continue
        if PLANTED in r["failures"][0]["true_causes"] and r["world"]["rock.friction"] < 0.34:
            hits += 1
    return hits


def main(out, computed):
    rows = collections.defaultdict(list)
    for modes_path in sorted(glob.glob(os.path.join(out, "*-*/modes.json"))):
        run = os.path.basename(os.path.dirname(modes_path))
        method, seed = run.rsplit("-", 1)
        modes = json.load(open(modes_path))
        planted = [m for m in modes["modes"] if PLANTED in m["signature"]["true_causes"]]
        p = sum(m["probability"]["p"] for m in planted)
        lo = sum(m["probability"]["lo"] for m in planted)
        hi = sum(m["probability"]["hi"] for m in planted)
        trusted = all(m["probability"]["trusted"] for m in planted)
        hits = planted_trials(os.path.join(os.path.dirname(modes_path), "falsify.jsonl"))
        rows[method].append((int(seed), modes["trials"], hits, len(planted), p, lo, hi, trusted,
                             len(modes["modes"]), modes["estimate"]))
    print(f"computed P(planted) = {computed}")
    for method in ("ce", "ams", "mc"):
        runs = sorted(rows.get(method, []))
        if not runs:
            continue
        found = sum(1 for r in runs if r[2] > 0)
        moded = sum(1 for r in runs if r[3] > 0)
        covered = sum(1 for r in runs if r[5] <= computed <= r[6])
        print(f"\n{method}: found in {found}/{len(runs)} seeds, a mode in {moded}/{len(runs)}, "
              f"interval covers {computed} in {covered}/{len(runs)}")
        print("  seed trials planted-trials modes p [lo, hi] trusted")
        for seed, trials, hits, nplanted, p, lo, hi, trusted, nmodes, _ in runs:
            print(f"  {seed:4d} {trials:6d} {hits:6d} {nmodes:5d}  {p:.5f} [{lo:.5f}, {hi:.5f}] "
                  f"{'yes' if trusted else 'no'}")


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 0.00244)
    overhead(sys.argv[1])
