"""Sums up standard_bench.sh: per method and seed, the trials, every failure, the failures
excluded as constraints, the counterexamples, the distinct recoverable failure modes and
signatures found, the estimate of P(counterexample) and the rarest mode's probability."""
import collections
import glob
import json
import os
import sys

from falsify_runs import overhead, signature_key


def main(out):
    rows = collections.defaultdict(list)
    for path in sorted(glob.glob(os.path.join(out, "*-*/modes.json"))):
        method, seed = os.path.basename(os.path.dirname(path)).rsplit("-", 1)
        m = json.load(open(path))
        modes = m["modes"]
        signatures = {signature_key(x["signature"]) for x in modes}
        rated = [x for x in modes if x["probability"]["p"] > 0]
        rarest = min(rated, key=lambda x: x["probability"]["p"]) if rated else None
        rows[method].append((int(seed), m, len(modes), len(signatures), rarest))
    for method in ("ce", "ams", "mc"):
        for seed, m, nmodes, nsig, rarest in sorted(rows.get(method, [])):
            e = m["estimate"]
            line = (f"{method:3s} seed {seed}: {m['trials']} trials, {m['failures']} failures "
                    f"({m['constraint_failures_excluded']} constraints excluded), "
                    f"{m['counterexamples']} counterexamples, {nmodes} modes, {nsig} signatures; "
                    f"P = {e['p']:.4f} [{e['lo']:.4f}, {e['hi']:.4f}]"
                    f"{'' if e['trusted'] else ' (not trusted)'}")
            if rarest:
                p = rarest["probability"]
                line += (f"; rarest {rarest['id']} ({rarest['size']} trials, "
                         f"{rarest['signature']['action']} {rarest['signature']['trigger']}): "
                         f"{p['p']:.2e} [{p['lo']:.2e}, {p['hi']:.2e}]"
                         f"{'' if p['trusted'] else ' (not trusted)'}")
            print(line)
    mc = {seed: n for seed, _, n, _, _ in rows.get("mc", [])}
    for method in ("ce", "ams"):
        ratios = [n / mc[seed] for seed, _, n, _, _ in rows.get(method, []) if mc.get(seed)]
        if ratios:
            print(f"{method} modes / mc modes, per seed: " +
                  ", ".join(f"{r:.2f}" for r in ratios))


if __name__ == "__main__":
    main(sys.argv[1])
    overhead(sys.argv[1])
