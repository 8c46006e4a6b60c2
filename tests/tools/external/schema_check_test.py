#!/usr/bin/env python3
"""Every message of a real campaign against the protocol's JSON Schemas.

Usage: schema_check_test.py MEND DATA_DIR. Runs a small campaign (6 trials of the smoke config)
under tests/tools/external/recording_policy.py (py-best-fit, which gathers every test), then
checks every line mend wrote to the policy against tools/campaign/external/schema/mend.TYPE,
and every line the policy wrote against policy.TYPE. Exits non-zero on the first mismatch.
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

import jsonschema

mend, data = sys.argv[1], sys.argv[2]
schema_dir = os.path.join(data, "tools", "campaign", "external", "schema")


def schema(name):
    with open(os.path.join(schema_dir, name + ".schema.json")) as f:
        return json.load(f)


MEND = {t: schema("mend." + t) for t in ("hello", "reset", "failure", "reading", "bye")}
POLICY = {v: schema("policy." + ("decision" if v in ("patch", "abort") else v))
          for v in ("hello", "ready", "gather", "patch", "abort")}

with tempfile.TemporaryDirectory() as tmp:
    with open(os.path.join(data, "bench", "campaigns", "smoke.toml")) as f:
        config = f.read().split("\n[policies.")[0]
    config += (f'\n[policies.recorder]\ncommand = ["python3", '
               f'"{data}/tests/tools/external/recording_policy.py", "{tmp}"]\n')
    with open(os.path.join(tmp, "c.toml"), "w") as f:
        f.write(config)
    run = subprocess.run([mend, "campaign", "--config", os.path.join(tmp, "c.toml"), "--policy",
                          "recorder", "--trials", "6", "--jobs", "2", "--out",
                          os.path.join(tmp, "out")], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("mend campaign failed:\n" + run.stdout + run.stderr)
    seen = {}
    for path in glob.glob(os.path.join(tmp, "*.jsonl")):
        theirs = os.path.basename(path).startswith("policy.")
        with open(path) as f:
            for number, line in enumerate(f, 1):
                message = json.loads(line)
                kind = next(v for v in POLICY if v in message) if theirs else message["type"]
                table = POLICY if theirs else MEND
                try:
                    jsonschema.validate(message, table[kind])
                except jsonschema.ValidationError as e:
                    sys.exit(f"{path}:{number}: {kind}: {e.message} at {list(e.absolute_path)}")
                key = ("policy." if theirs else "mend.") + kind
                seen[key] = seen.get(key, 0) + 1
    print("validated:", ", ".join(f"{k} {n}" for k, n in sorted(seen.items())))
    for needed in ("mend.hello", "mend.reset", "mend.failure", "mend.reading", "mend.bye",
                   "policy.hello", "policy.ready", "policy.gather"):
        if needed not in seen:
            sys.exit("no " + needed + " message was seen: the check covers too little")
    with open(os.path.join(tmp, "out", "results.jsonl")) as f:
        records = [json.loads(line) for line in f]
    if not any(r["info_actions"] > 0 for r in records):
        sys.exit("no trial counted the gathered information-gathering actions")
