"""How many failure modes there are to find: a long plain-MC search (BIG, e.g. 6000 trials of
the standard config) read as a ceiling for the searches at a smaller budget. Prints the
distinct signatures (first failure's action, trigger, true causes, true outcome:
falsify_runs.record_signature) among BIG's counterexamples after every STEP trials, its
modes, and for each other search directory its modes, its signatures and how many of those BIG
never saw.

  python3 bench/falsify/mode_ceiling.py BIG [STEP] [RUN ...]
"""
import json
import os
import sys

from falsify_runs import record_signature, signature_key


def mode_signatures(run):
    modes = json.load(open(os.path.join(run, "modes.json")))["modes"]
    return len(modes), {signature_key(m["signature"]) for m in modes}


def main(big, step, runs):
    seen, counterexamples, curve = set(), 0, []
    with open(os.path.join(big, "falsify.jsonl")) as lines:
        for i, line in enumerate(lines, 1):
            trial = json.loads(line)
            if trial["counterexample"]:
                counterexamples += 1
                seen.add(signature_key(record_signature(trial["record"])))
            if i % step == 0:
                curve.append((i, counterexamples, len(seen)))
    nmodes, big_signatures = mode_signatures(big)
    print(f"{big}: distinct signatures among the counterexamples of the first N trials")
    print("  " + ", ".join(f"{n}: {s} ({c} counterexamples)" for n, c, s in curve))
    print(f"  all: {nmodes} modes, {len(big_signatures)} signatures")
    for run in runs:
        n, sigs = mode_signatures(run)
        print(f"{run}: {n} modes, {len(sigs)} signatures, {len(sigs - big_signatures)} of them "
              f"not among {big}'s")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 600, sys.argv[3:])
