#!/usr/bin/env python3
"""A scripted external policy for mend's tests (tests/tools/external_policy_cli_test.cc).

Usage: fault_policy.py MODE [LOG]. It speaks tools/campaign/external/protocol.md correctly up
to the first failure, then commits the fault MODE names; a mode ending in "-hello" commits it
at the handshake instead. Mode "scored" commits none: it aborts at each failure with an
explanation (the failed action's first failure reason, from hello) and an outcome (the
model's first), to be scored. With LOG, it appends one line per process start to that file
(the tests count restarts).
"""
import json
import os
import signal
import sys
import time

MODE = sys.argv[1]
if len(sys.argv) > 2:
    with open(sys.argv[2], "a") as log:
        log.write(f"start {os.getpid()}\n")


def send(text):
    sys.stdout.write(text + "\n")
    sys.stdout.flush()


ACTIONS = {}  # hello's action models, by name


def scored(failure):
    """An abort with an explanation and an outcome, for the scoring to read."""
    action = failure["failed_action"].split("(")[0]
    model = ACTIONS[action]
    reasons = (model["operational_errors"] + model["needed"] + model["preconditions"] +
               model["constraints"])
    decision = {"abort": "scored", "explanation": reasons[0].split("(")[0] + "@" + action}
    if failure["outcome_model"] is not None:
        decision["outcome"] = failure["outcome_model"]["outcomes"][0]["name"]
    send(json.dumps(decision))


def fault():
    """Commits the fault; returns only for the modes that then go on."""
    if MODE == "not-json":
        send("this is not json")
    elif MODE == "unknown-verb":
        send(json.dumps({"fly": "ROCK1"}))
    elif MODE == "unknown-key":
        send(json.dumps({"abort": "giving up", "expalnation": "SLIP@GRASP"}))
    elif MODE == "unknown-action":
        send(json.dumps({"patch": ["FLY(ROCK1)"]}))
    elif MODE == "wrong-arity":
        send(json.dumps({"patch": ["GRASP"]}))
    elif MODE == "unknown-test":
        send(json.dumps({"gather": "X-RAY-TEST"}))
    elif MODE == "bad-explanation":
        send(json.dumps({"abort": "no", "explanation": "WHO-KNOWS"}))
    elif MODE == "bad-outcome":
        send(json.dumps({"abort": "no", "outcome": "ON-THE-MOON"}))
    elif MODE == "slow":
        time.sleep(30)
    elif MODE == "exit":
        sys.exit(3)
    elif MODE == "crash":
        os.kill(os.getpid(), signal.SIGSEGV)
    elif MODE == "huge-line":
        chunk = "x" * (1 << 20)
        for _ in range(100):  # 100 MB without a newline
            sys.stdout.write(chunk)
        sys.stdout.flush()
        time.sleep(30)
    elif MODE == "stderr-flood":
        chunk = "flood " * 10000
        for _ in range(800):  # about 48 MB on stderr, then a valid answer
            sys.stderr.write(chunk)
        sys.stderr.flush()
        send(json.dumps({"abort": "flooded"}))
        return
    elif MODE == "wrong-protocol-hello":
        send(json.dumps({"hello": "fault", "protocol": 2}))
    elif MODE == "exit-hello":
        sys.exit(4)
    else:
        raise SystemExit("unknown mode " + MODE)
    time.sleep(30)  # a mode mend must stop reading: wait to be killed


for line in sys.stdin:
    message = json.loads(line)
    kind = message["type"]
    if kind == "hello":
        ACTIONS.update({a["name"]: a for a in message["actions"]})
        if MODE.endswith("-hello"):
            fault()
        send(json.dumps({"hello": "fault-" + MODE, "protocol": 1}))
    elif kind == "reset":
        send(json.dumps({"ready": message["trial"]}))
    elif kind == "failure" and MODE == "scored":
        scored(message)
    elif kind == "failure":
        fault()
    elif kind == "bye":
        break
