"""Tests for python/mend_policy.py and python/examples/ (retry.py, best_fit.py).

The client is driven in-process (io.StringIO for stdin and stdout) and the examples as
subprocesses, by a scripted fake mend. Every message a policy writes is checked against the
schemas of tools/campaign/external/schema/ (with python3-jsonschema; without it those checks
are skipped, saying so), and so are example mend messages built from protocol.md.
"""

import contextlib
import copy
import io
import json
import os
import select
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON_DIR = os.path.dirname(HERE)
EXAMPLES_DIR = os.path.join(PYTHON_DIR, "examples")
SCHEMA_DIR = os.path.join(os.path.dirname(PYTHON_DIR), "tools", "campaign", "external", "schema")
sys.path.insert(0, PYTHON_DIR)

import mend_policy  # noqa: E402

try:
    import jsonschema
except ImportError:
    jsonschema = None

# the policies' processes run without PYTHONUNBUFFERED, as mend starts them: their flushes count
CHILD_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}

NO_JSONSCHEMA = ("jsonschema is not installed (apt-get install python3-jsonschema): "
                 "schema checks skipped")

# ---- example mend messages: protocol.md's, completed with plausible values

FRAME = {"position": [0.6, 0.0, 0.05], "approach": [0, 0, -1], "sliding": [0, 1, 0]}

HELLO = {
    "type": "hello", "protocol": 1, "mend": "0.1.0", "policy": "py-retry",
    "actions": [{"name": "GRASP", "params": ["rock"], "type": "effector",
                 "preconditions": ["WITHIN-GRASP(rock)"], "constraints": ["GRASPABLE(rock)"],
                 "needed": ["LOCATION(rock)"], "operational_errors": ["SLIP"],
                 "results": ["IN-HAND(rock)"], "finds": [], "provides": []}],
    "plans": [{"name": "PICKUP", "params": ["rock"]}],
    "tests": [{"action": "MOVE-HAND-TO-GRASP", "test": "TOUCH-TEST", "kind": "acquire",
               "cost": 4}],
    "limits": {"max_patches": 3, "retry_limit": 2, "decision_timeout_s": 10},
}

FAILURE = {
    "type": "failure", "trial": 7, "index": 0,
    "failed_node": 4, "failed_label": "NODE-E", "failed_action": "MOVE-HAND-TO-GRASP(ROCK1)",
    "trigger": {"source": "completion-message", "completion": "SATURATION",
                "what": "SATURATION", "detail": "joint 2 saturated",
                "text": "NODE-E MOVE-HAND-TO-GRASP(ROCK1): completion-message SATURATION"},
    "achieved_by": [],
    "replies": [
        {"primitive": "MOVETO", "completion": "SATURATION",
         "arm": {"joint_angles": [0.1, 0.2, 0.3, 0.0, 0.0, 0.0], "hand": FRAME,
                 "planned": {"position": [0.6, 0.0, 0.03], "approach": [0, 0, -1],
                             "sliding": [0, 1, 0]},
                 "left_touch": 0.0, "right_touch": 1.2, "finger_separation": 0.07,
                 "tolerance_exceeded": False, "saturated": ["boom"]}},
        {"primitive": "LOCATE", "completion": "COMPLETED",
         "eye": {"completion": "COMPLETED", "location": [0.6, 0, 0.03], "orientation": [1, 0, 0],
                 "grasp_direction": [0, 1, 0], "width": 0.05, "height": 0.06,
                 "support_level": 0}}],
    "world": {
        "hand": {"joint_angles": [0.1, 0.2, 0.3, 0.0, 0.0, 0.0], "frame": FRAME,
                 "left_touch": 0, "right_touch": 0, "finger_separation": 0.07,
                 "max_separation": 0.08, "grasp_height": 0, "grasp_state": "EMPTY",
                 "grasp_object": ""},
        "objects": [{"name": "ROCK1", "located": True, "location": [0.6, 0, 0.03],
                     "orientation": [1, 0, 0], "grasp_direction": [0, 1, 0],
                     "width": 0.05, "height": 0.06, "support_level": 0,
                     "located_by": "LOCATE", "abstract_location": "ON-GROUND",
                     "known_graspable": False, "known_movable": False}],
        "stations": [{"name": "STATION1", "location": [0.3, 0.3, 0], "tolerance_limit": 0.02,
                      "occupant": ""}],
        "frames": [{"name": "FAILURE-HAND-4", "frame": FRAME}]},
    "trace": {"plan": "PICKUP", "next": 5, "nodes": [
        {"id": 0, "label": "NODE-A", "action": "LOCATE", "args": ["ROCK1"], "origin": "plan",
         "status": "succeeded", "unverified": [], "failure": None}]},
    "budget": {"max_patches": 3, "patches_used": 0, "patches_left": 3},
    "outcome_model": {"name": "MHTG-OUTCOMES", "outcomes": [
        {"name": "IN-GRASP", "readings": {"TOUCH-TEST": 1, "HAND-ON-OBJECT": -1},
         "recovery": ["GRASP(ROCK1)"], "human_aid": False}],
        "tests": [{"test": "TOUCH-TEST", "kind": "acquire", "cost": 4}]},
}

READING = {"type": "reading", "test": "TOUCH-TEST", "kind": "acquire", "status": "read",
           "value": True, "detail": "left 0.0 N, right 1.4 N", "cost": 4}
NO_READING = dict(READING, status="no_reading", value=None, detail="no reading")
RESET = {"type": "reset", "trial": 7, "seed": 8831}
BYE = {"type": "bye"}

# a small outcome model for best_fit: tests in an order other than the readings'
MODEL = {"name": "TEST-OUTCOMES", "outcomes": [
    {"name": "WITHIN-GRASP", "readings": {"TOUCH-TEST": 1, "HAND-ON-OBJECT": -1},
     "recovery": ["GRASP(ROCK1)"], "human_aid": False},
    {"name": "ON-TOP", "readings": {"TOUCH-TEST": 1, "HAND-ON-OBJECT": 1},
     "recovery": ["OPEN(ROCK1)", "MOVE-HAND-TO(FAILURE-HAND-4)"], "human_aid": False},
    {"name": "MISSED", "readings": {"TOUCH-TEST": -1, "HAND-ON-OBJECT": 0},
     "recovery": [], "human_aid": True}],
    "tests": [{"test": "HAND-ON-OBJECT", "kind": "feedback", "cost": 0},
              {"test": "TOUCH-TEST", "kind": "acquire", "cost": 4}]}


def failure(source="completion-message", action="MOVE-HAND-TO-GRASP(ROCK1)", achieved_by=(),
            patches_left=3, outcome_model=None, trial=7, index=0):
    """FAILURE with the fields the policies decide on replaced."""
    message = copy.deepcopy(FAILURE)
    message.update(trial=trial, index=index, failed_action=action,
                   achieved_by=list(achieved_by), outcome_model=copy.deepcopy(outcome_model))
    message["trigger"]["source"] = source
    message["trigger"]["what"] = "WITHIN-GRASP(ROCK1)" if source == "precondition" else "X"
    message["budget"] = {"max_patches": 3, "patches_used": 3 - patches_left,
                         "patches_left": patches_left}
    return message


def reading(test, value):
    """A reading of `test`: True, False, or None for no_reading."""
    if value is None:
        return dict(NO_READING, test=test)
    return dict(READING, test=test, value=value)


def lines(*messages):
    return "".join(json.dumps(m) + "\n" for m in messages)


# ---- schemas

def load_schema(name):
    with open(os.path.join(SCHEMA_DIR, name + ".schema.json"), encoding="utf-8") as f:
        return json.load(f)


def policy_schema_name(message):
    for verb, name in (("hello", "hello"), ("ready", "ready"), ("gather", "gather"),
                       ("patch", "decision"), ("abort", "decision")):
        if verb in message:
            return "policy." + name
    return "policy.decision"


class SchemaChecks:
    """Mixin: validate messages against the schemas, or skip that part without jsonschema."""

    def check(self, schema_name, message):
        with self.subTest(schema=schema_name, message=message):
            if jsonschema is None:
                self.skipTest(NO_JSONSCHEMA)
            jsonschema.validate(message, load_schema(schema_name),
                                cls=jsonschema.Draft202012Validator)

    def check_written(self, messages):
        """Every message a policy wrote is a JSON object valid for its verb."""
        for message in messages:
            self.assertIsInstance(message, dict)
            self.check(policy_schema_name(message), message)


# ---- drivers

class FakeMend:
    """A scripted mend around an example's process: sends messages, reads its lines."""

    def __init__(self, script, timeout=10):
        self.stderr = tempfile.TemporaryFile()
        self.process = subprocess.Popen([sys.executable, os.path.join(EXAMPLES_DIR, script)],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=self.stderr, cwd=tempfile.gettempdir(),
                                        env=CHILD_ENV)
        self.timeout = timeout
        self.buffer = b""
        self.written = []  # every message the policy wrote

    def send(self, message):
        self.process.stdin.write((json.dumps(message) + "\n").encode())
        self.process.stdin.flush()

    def receive(self):
        deadline = time.monotonic() + self.timeout
        while b"\n" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.process.stdout], [], [], left)[0]:
                raise AssertionError("no line from the policy within the timeout")
            chunk = os.read(self.process.stdout.fileno(), 65536)
            if not chunk:
                return None
            self.buffer += chunk
        line, _, self.buffer = self.buffer.partition(b"\n")
        message = json.loads(line)
        self.written.append(message)
        return message

    def ask(self, message):
        self.send(message)
        return self.receive()

    def decide(self, failure_message, answers=None):
        """Sends a failure, answers its gathers from `answers` (test -> reading); returns the
        decision and the tests gathered, in order."""
        self.send(failure_message)
        gathered = []
        while True:
            message = self.receive()
            if "gather" not in message:
                return message, gathered
            gathered.append(message["gather"])
            self.send(answers[message["gather"]])

    def close(self):
        """Sends bye, closes stdin; returns the exit status and stderr."""
        if self.process.poll() is None:
            self.send(BYE)
            self.process.stdin.close()
        rc = self.process.wait(timeout=self.timeout)
        self.process.stdout.close()
        self.stderr.seek(0)
        stderr = self.stderr.read().decode()
        self.stderr.close()
        return rc, stderr


class CountingStringIO(io.StringIO):
    flushes = 0

    def flush(self):
        self.flushes += 1
        super().flush()


def run_in_process(policy, *messages):
    """Runs `policy` on `messages`; returns the messages it wrote and the number of flushes."""
    stdout = CountingStringIO()
    mend_policy.run(policy, stdin=io.StringIO(lines(*messages)), stdout=stdout)
    text = stdout.getvalue()
    written = [json.loads(line) for line in text.splitlines()]
    return written, stdout.flushes, text


class Gatherer(mend_policy.Policy):
    name = "gatherer"

    def __init__(self):
        self.readings = []
        self.resets = []

    def on_reset(self, trial, seed):
        self.resets.append((trial, seed))

    def on_failure(self, failure, gather):
        self.readings = [gather("TOUCH-TEST"), gather("HAND-ON-OBJECT")]
        return mend_policy.patch([], why="nothing to add", explanation="SLIP@GRASP",
                                 outcome="IN-GRASP")


class Broken(mend_policy.Policy):
    name = "broken"

    def on_failure(self, failure, gather):
        return failure["no-such-key"]


# ---- tests

class ClientTest(SchemaChecks, unittest.TestCase):
    def test_hello_answers_name_and_protocol(self):
        written, flushes, text = run_in_process(Gatherer(), HELLO, BYE)
        self.assertEqual(written, [{"hello": "gatherer", "protocol": 1}])
        self.assertTrue(text.endswith("\n"))
        self.assertEqual(flushes, len(written))
        self.check_written(written)

    def test_reset_echoes_the_trial(self):
        policy = Gatherer()
        written, _, _ = run_in_process(policy, HELLO, RESET, dict(RESET, trial=8, seed=5))
        self.assertEqual(written[1:], [{"ready": 7}, {"ready": 8}])
        self.assertEqual(policy.resets, [(7, 8831), (8, 5)])
        self.check_written(written)

    def test_gathers_read_the_readings_in_between(self):
        policy = Gatherer()
        written, flushes, _ = run_in_process(
            policy, HELLO, RESET, FAILURE, reading("TOUCH-TEST", True),
            reading("HAND-ON-OBJECT", None), BYE, RESET)
        self.assertEqual(written[2:], [
            {"gather": "TOUCH-TEST"}, {"gather": "HAND-ON-OBJECT"},
            {"patch": [], "why": "nothing to add", "explanation": "SLIP@GRASP",
             "outcome": "IN-GRASP"}])
        self.assertEqual([r["status"] for r in policy.readings], ["read", "no_reading"])
        self.assertEqual(flushes, len(written))
        self.assertEqual(policy.resets, [(7, 8831)])  # nothing read after bye
        self.check_written(written)

    def test_returns_at_the_end_of_stdin(self):
        written, _, _ = run_in_process(Gatherer(), HELLO, RESET)
        self.assertEqual(written, [{"hello": "gatherer", "protocol": 1}, {"ready": 7}])

    def test_exception_in_on_failure_exits_with_a_traceback(self):
        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr), self.assertRaises(SystemExit) as exit_:
            run_in_process(Broken(), HELLO, RESET, FAILURE)
        self.assertEqual(exit_.exception.code, mend_policy.EXIT_POLICY_ERROR)
        self.assertIn("Traceback (most recent call last)", stderr.getvalue())
        self.assertIn("KeyError: 'no-such-key'", stderr.getvalue())

    def test_exception_in_on_failure_of_a_process(self):
        code = ("import sys; sys.path.insert(0, sys.argv[1]); import mend_policy\n"
                "class P(mend_policy.Policy):\n"
                "    def on_failure(self, failure, gather): raise RuntimeError('boom')\n"
                "mend_policy.run(P())\n")
        result = subprocess.run([sys.executable, "-c", code, PYTHON_DIR],
                                input=lines(HELLO, RESET, FAILURE), capture_output=True,
                                text=True, timeout=30, env=CHILD_ENV)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("Traceback (most recent call last)", result.stderr)
        self.assertIn("RuntimeError: boom", result.stderr)
        written = [json.loads(line) for line in result.stdout.splitlines()]
        self.assertEqual(written, [{"hello": "python-policy", "protocol": 1}, {"ready": 7}])

    def test_unknown_message_type_is_a_protocol_error(self):
        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr), self.assertRaises(SystemExit) as exit_:
            run_in_process(Gatherer(), HELLO, {"type": "shutdown"})
        self.assertEqual(exit_.exception.code, mend_policy.EXIT_PROTOCOL_ERROR)
        self.assertIn("unknown message type 'shutdown'", stderr.getvalue())

    def test_decision_helpers(self):
        self.assertEqual(mend_policy.patch(("GRASP(ROCK1)",)), {"patch": ["GRASP(ROCK1)"]})
        self.assertEqual(mend_policy.abort("no way"), {"abort": "no way"})
        self.assertEqual(mend_policy.abort("spent", budget_exhausted=True, outcome="anomaly"),
                         {"abort": "spent", "outcome": "anomaly", "budget_exhausted": True})
        self.check_written([mend_policy.patch([]), mend_policy.abort("x", budget_exhausted=True),
                            mend_policy.patch(["MHTG-REC-PLAN1(ROCK1)", "OPEN"],
                                              explanation="LOCATION@LOCATE")])

    def test_call_texts(self):
        self.assertEqual(mend_policy.parse_call("MOVE-HAND-TO(FAILURE-HAND-4)"),
                         ("MOVE-HAND-TO", ["FAILURE-HAND-4"]))
        self.assertEqual(mend_policy.parse_call("PUT(ROCK1, STATION1)"),
                         ("PUT", ["ROCK1", "STATION1"]))
        self.assertEqual(mend_policy.parse_call("OPEN"), ("OPEN", []))
        self.assertEqual(mend_policy.parse_call("OPEN()"), ("OPEN", []))
        self.assertEqual(mend_policy.format_call("PUT", ["ROCK1", "STATION1"]),
                         "PUT(ROCK1,STATION1)")
        self.assertEqual(mend_policy.format_call("OPEN", []), "OPEN")
        text = "MOVE-HAND-TO-GRASP(ROCK1)"
        self.assertEqual(mend_policy.format_call(*mend_policy.parse_call(text)), text)


class RetryExampleTest(SchemaChecks, unittest.TestCase):
    def setUp(self):
        self.mend = FakeMend("retry.py")
        self.assertEqual(self.mend.ask(HELLO), {"hello": "py-retry", "protocol": 1})
        self.assertEqual(self.mend.ask(RESET), {"ready": 7})

    def tearDown(self):
        rc, stderr = self.mend.close()
        self.assertEqual(rc, 0, stderr)
        self.check_written(self.mend.written)

    def decide(self, **fields):
        return self.mend.decide(failure(**fields))[0]

    def test_cannot_repeat_a_refused_action(self):
        for source, why in (("constraint", "constraint X is false"),
                            ("parameter", "bad parameter X"),
                            ("interpretation", "INTERPRET cannot turn the action")):
            decision = self.decide(source=source)
            self.assertEqual(set(decision), {"abort"}, source)
            self.assertTrue(decision["abort"].startswith(
                "cannot repeat MOVE-HAND-TO-GRASP(ROCK1): " + why), decision)

    def test_precondition_needs_an_achiever(self):
        decision = self.decide(source="precondition")
        self.assertEqual(decision, {"abort": (
            "cannot repeat MOVE-HAND-TO-GRASP(ROCK1): precondition WITHIN-GRASP(ROCK1) is "
            "false and no action achieves it")})
        decision = self.decide(source="precondition", achieved_by=["APPROACH(ROCK1)"])
        self.assertEqual(decision["patch"], ["MOVE-HAND-TO-GRASP(ROCK1)"])

    def test_retry_limit_then_budget_exhausted(self):
        first, second, third = (self.decide(source=s, index=i) for i, s in
                                enumerate(("completion-message", "postcondition",
                                           "completion-message")))
        self.assertEqual(first, {"patch": ["MOVE-HAND-TO-GRASP(ROCK1)"], "why": (
            "repeat MOVE-HAND-TO-GRASP(ROCK1) from the current state (retry 1 of 2)")})
        self.assertIn("(retry 2 of 2)", second["why"])
        self.assertEqual(third, {"abort": (
            "retry limit reached: MOVE-HAND-TO-GRASP(ROCK1) already repeated 2 time(s) "
            "(limit 2)"), "budget_exhausted": True})
        # another action has its own count
        self.assertIn("(retry 1 of 2)", self.decide(action="GRASP(ROCK1)", index=3)["why"])

    def test_reset_forgets_the_retries(self):
        self.decide()
        self.decide()
        self.assertEqual(self.mend.ask(dict(RESET, trial=8)), {"ready": 8})
        self.assertIn("(retry 1 of 2)", self.decide(trial=8)["why"])

    def test_a_refused_patch_is_not_counted(self):
        self.assertIn("(retry 1 of 2)", self.decide(patches_left=0)["why"])
        self.assertIn("(retry 1 of 2)", self.decide(patches_left=3)["why"])


class BestFitExampleTest(SchemaChecks, unittest.TestCase):
    def setUp(self):
        self.mend = FakeMend("best_fit.py")
        self.assertEqual(self.mend.ask(HELLO), {"hello": "py-best-fit", "protocol": 1})
        self.assertEqual(self.mend.ask(RESET), {"ready": 7})

    def tearDown(self):
        rc, stderr = self.mend.close()
        self.assertEqual(rc, 0, stderr)
        self.check_written(self.mend.written)

    def decide(self, touch, on_object):
        answers = {"TOUCH-TEST": reading("TOUCH-TEST", touch),
                   "HAND-ON-OBJECT": reading("HAND-ON-OBJECT", on_object)}
        decision, gathered = self.mend.decide(failure(outcome_model=MODEL), answers)
        self.assertEqual(gathered, ["HAND-ON-OBJECT", "TOUCH-TEST"])  # the model's order
        return decision

    def test_fewest_disagreements(self):
        decision = self.decide(touch=True, on_object=True)
        self.assertEqual(decision["outcome"], "ON-TOP")
        self.assertEqual(decision["patch"], ["OPEN(ROCK1)", "MOVE-HAND-TO(FAILURE-HAND-4)"])
        self.assertIn("0 disagreement(s)", decision["why"])

    def test_an_outcome_asking_for_human_aid_aborts(self):
        # no touch contradicts both grasps (2 and 1 disagreements); MISSED fits (0): human aid
        decision = self.decide(touch=False, on_object=True)
        self.assertEqual(set(decision), {"abort", "outcome"})
        self.assertEqual(decision["outcome"], "MISSED")

    def test_no_reading_disagrees_with_nothing_and_ties_go_first(self):
        # HAND-ON-OBJECT unread: WITHIN-GRASP and ON-TOP both 0 disagreements
        decision = self.decide(touch=True, on_object=None)
        self.assertEqual(decision["outcome"], "WITHIN-GRASP")
        self.assertEqual(decision["patch"], ["GRASP(ROCK1)"])
        # nothing read: every outcome fits, the first wins
        self.assertEqual(self.decide(touch=None, on_object=None)["outcome"], "WITHIN-GRASP")

    def test_without_a_model_one_repeat(self):
        first, _ = self.mend.decide(failure())
        self.assertEqual(first["patch"], ["MOVE-HAND-TO-GRASP(ROCK1)"])
        self.assertIn("(retry 1 of 1)", first["why"])
        second, _ = self.mend.decide(failure(index=1))
        self.assertEqual(second["budget_exhausted"], True)
        self.assertEqual(self.mend.ask(dict(RESET, trial=8)), {"ready": 8})
        self.assertIn("patch", self.mend.decide(failure(trial=8))[0])


@unittest.skipIf(jsonschema is None, NO_JSONSCHEMA)
class SchemaTest(unittest.TestCase):
    def test_schemas_are_valid_draft_2020_12(self):
        names = sorted(f for f in os.listdir(SCHEMA_DIR) if f.endswith(".schema.json"))
        self.assertEqual(len(names), 9)
        for name in names:
            jsonschema.Draft202012Validator.check_schema(load_schema(name[:-len(".schema.json")]))

    def valid(self, name, message):
        validator = jsonschema.Draft202012Validator(load_schema(name))
        return not list(validator.iter_errors(message))

    def test_protocol_md_examples_are_valid(self):
        examples = {"mend.hello": [HELLO], "mend.reset": [RESET], "mend.bye": [BYE],
                    "mend.reading": [READING, NO_READING],
                    "mend.failure": [FAILURE, failure(outcome_model=MODEL),
                                     failure(source="precondition", achieved_by=["OPEN"])]}
        for name, messages in examples.items():
            for message in messages:
                with self.subTest(name=name):
                    jsonschema.validate(message, load_schema(name),
                                        cls=jsonschema.Draft202012Validator)

    def test_what_the_schemas_refuse(self):
        self.assertFalse(self.valid("mend.reading", dict(READING, value=None)))
        self.assertFalse(self.valid("mend.reading", dict(NO_READING, value=False)))
        self.assertFalse(self.valid("mend.failure", dict(FAILURE, ground_truth={})))
        bad_trigger = failure()
        bad_trigger["trigger"]["source"] = "oracle"
        self.assertFalse(self.valid("mend.failure", bad_trigger))
        self.assertFalse(self.valid("mend.hello", dict(HELLO, protocol=2)))
        self.assertFalse(self.valid("policy.hello", {"hello": "p", "protocol": 2}))
        self.assertFalse(self.valid("policy.ready", {"ready": 7, "trial": 7}))
        self.assertFalse(self.valid("policy.decision", {"patch": [], "abort": "x"}))
        self.assertFalse(self.valid("policy.decision", {"patch": ["grasp(rock)"]}))
        self.assertFalse(self.valid("policy.decision", {"patch": [], "explanation": "SLIP"}))
        self.assertFalse(self.valid("policy.decision", {"patch": [], "budget_exhausted": True}))
        self.assertFalse(self.valid("policy.decision", {"abort": "x", "confidence": 0.9}))
        self.assertTrue(self.valid("policy.decision", {"abort": "x", "budget_exhausted": True,
                                                       "why": "w", "outcome": "anomaly"}))


if __name__ == "__main__":
    unittest.main()
