#!/usr/bin/env python3
"""py-best-fit, recording every line it reads and writes (for schema_check_test.py).

Usage: recording_policy.py DIR. Appends mend's lines to DIR/mend.PID.jsonl and its own to
DIR/policy.PID.jsonl, then behaves as python/examples/best_fit.py.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "python"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "python", "examples"))
import mend_policy  # noqa: E402
from best_fit import BestFit  # noqa: E402


class Tee:
    """A file object that copies every line it passes to `log`."""

    def __init__(self, stream, log):
        self.stream, self.log = stream, log

    def __iter__(self):
        for line in self.stream:
            self.log.write(line)
            self.log.flush()
            yield line

    def readline(self):
        line = self.stream.readline()
        self.log.write(line)
        self.log.flush()
        return line

    def write(self, text):
        self.log.write(text)
        return self.stream.write(text)

    def flush(self):
        self.log.flush()
        self.stream.flush()


out = sys.argv[1]
with open(os.path.join(out, f"mend.{os.getpid()}.jsonl"), "a") as mend_log, \
        open(os.path.join(out, f"policy.{os.getpid()}.jsonl"), "a") as policy_log:
    mend_policy.run(BestFit(), stdin=Tee(sys.stdin, mend_log), stdout=Tee(sys.stdout, policy_log))
