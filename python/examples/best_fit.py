#!/usr/bin/env python3
"""Policy `py-best-fit`: the outcome whose catalogued readings fit the gathered ones best.

On a failure with an outcome model, gather every test of the model (feedback and acquire
alike, in the model's order), then choose the outcome whose readings (1 true, -1 false, 0
either) disagree with the fewest gathered values; a `no_reading` disagrees with nothing, and
a tie goes to the first outcome in the model's order. Patch with its recovery, or abort when
it asks for human aid; either way report it as the `outcome`. Unlike multiple outcome
analysis it never stops early, and a failure no outcome fits exactly still gets the nearest.
Without an outcome model: py-retry's rule, with one repeat per action and trial.

    python3 python/examples/best_fit.py   # mend starts it; see python/README.md
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import mend_policy  # noqa: E402
from retry import Retry  # noqa: E402


def gather_all(model, gather):
    """Every test of `model`, in its order: {test: True, False or None (no_reading)}."""
    values = {}
    for test in model["tests"]:
        reading = gather(test["test"])
        values[test["test"]] = reading["value"] if reading["status"] == "read" else None
    return values


def disagreements(outcome, values):
    """How many gathered values contradict `outcome`'s catalogued readings."""
    count = 0
    for test, expected in outcome["readings"].items():
        value = values.get(test)
        if expected != 0 and value is not None and value != (expected == 1):
            count += 1
    return count


class BestFit(Retry):
    """Best-fitting outcome when there is an outcome model, else one repeat of the action."""

    name = "py-best-fit"

    def __init__(self):
        super().__init__(retry_limit=1)

    def on_hello(self, hello):
        pass  # one repeat per action, whatever the campaign's retry_limit

    def on_failure(self, failure, gather):
        model = failure["outcome_model"]
        if model is None or not model["outcomes"]:
            return super().on_failure(failure, gather)
        values = gather_all(model, gather)
        best = min(model["outcomes"], key=lambda outcome: disagreements(outcome, values))
        read = ", ".join(f"{test}={'?' if v is None else str(v).lower()}"
                         for test, v in values.items())
        why = (f"{model['name']}: {best['name']} fits best ({disagreements(best, values)} "
               f"disagreement(s); {read})")
        if best["human_aid"]:
            return mend_policy.abort(why + ": human aid", outcome=best["name"])
        return mend_policy.patch(best["recovery"], why=why, outcome=best["name"])


if __name__ == "__main__":
    mend_policy.run(BestFit())
