#!/usr/bin/env python3
"""Policy `py-retry`: mend's built-in `retry` (recovery/retry_recovery_handler.cc) in Python.

On a failure, repeat the failed action from the current state, at most `limits.retry_limit`
times per action and trial; abort asking for human aid when the repeat could run nothing (a
false constraint, a bad parameter, an action INTERPRET cannot turn into primitives, a false
precondition no action achieves). It makes the same decisions as the C++ policy, so that a
campaign's records of `retry` and `py-retry` are the same.

    python3 python/examples/retry.py   # mend starts it; see python/README.md
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import mend_policy  # noqa: E402


def why_repeat_cannot_run(failure):
    """Why repeating the failed action of `failure` could run nothing, or None when it could."""
    trigger = failure["trigger"]
    source, what = trigger["source"], trigger["what"]
    if source == "constraint":
        return f"constraint {what} is false: INITIATE would refuse the action again"
    if source == "parameter":
        return f"bad parameter {what}: INITIATE would refuse the action again"
    if source == "interpretation":
        return f"INTERPRET cannot turn the action into primitives ({what})"
    if source == "precondition" and not failure["achieved_by"]:
        return f"precondition {what} is false and no action achieves it"
    return None


class Retry(mend_policy.Policy):
    """Repeats the failed action, `retry_limit` times per action and trial."""

    name = "py-retry"

    def __init__(self, retry_limit=2):
        self.retry_limit = retry_limit
        self.retries = {}  # by the action's call text, since the last reset

    def on_hello(self, hello):
        self.retry_limit = hello["limits"]["retry_limit"]

    def on_reset(self, trial, seed):
        self.retries = {}

    def on_failure(self, failure, gather):
        action = failure["failed_action"]
        why = why_repeat_cannot_run(failure)
        if why is not None:
            return mend_policy.abort(f"cannot repeat {action}: {why}")
        done = self.retries.get(action, 0)
        if done >= self.retry_limit:
            return mend_policy.abort(
                f"retry limit reached: {action} already repeated {done} time(s) "
                f"(limit {self.retry_limit})",
                budget_exhausted=True)
        # mend refuses a patch when no patch is left (the trial ends): count accepted ones only
        if failure["budget"]["patches_left"] > 0:
            self.retries[action] = done + 1
        return mend_policy.patch(
            [action],
            why=f"repeat {action} from the current state (retry {done + 1} of {self.retry_limit})")


if __name__ == "__main__":
    mend_policy.run(Retry())
