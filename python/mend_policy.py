"""A recovery policy for mend, as a Python class: the client of the external-policy protocol.

mend starts the policy's process and talks to it over stdin and stdout, one JSON object per
line (tools/campaign/external/protocol.md, version 1). This module speaks that protocol, so
that a policy only decides:

    import mend_policy

    class MyPolicy(mend_policy.Policy):
        name = "my-policy"

        def on_failure(self, failure, gather):
            reading = gather("TOUCH-TEST")  # the `reading` dict mend answers
            return mend_policy.patch(["GRASP(ROCK1)"], why="...", outcome="IN-GRASP")

    if __name__ == "__main__":
        mend_policy.run(MyPolicy())

Standard library only (Python 3.11), so the file can be copied next to a policy. Logs go to
stderr (mend keeps them in policies/NAME.stderr.log); stdout carries the protocol alone.
"""

import json
import sys
import traceback

PROTOCOL = 1

# the exit status for an exception in the policy's own code, and for a message mend never sends
EXIT_POLICY_ERROR = 1
EXIT_PROTOCOL_ERROR = 2


class ProtocolError(Exception):
    """mend's side of the conversation was not what protocol.md says (a bug on either side)."""


class Policy:
    """A recovery policy: subclass it, set `name` and define `on_failure`."""

    name = "python-policy"

    def on_hello(self, hello):
        """Called once with mend's `hello`: `actions`, `plans`, `tests` and `limits`."""

    def on_reset(self, trial, seed):
        """Called before every trial; forget the last one (seed any randomness from `seed`)."""

    def on_failure(self, failure, gather):
        """Decides on a `failure` message: returns patch(...) or abort(...).

        `gather(test)` runs a test of `failure["outcome_model"]` and returns mend's `reading`
        (`status` "read" with a boolean `value`, or "no_reading" with `value` None).
        """
        raise NotImplementedError("a Policy must define on_failure(failure, gather)")


def _decision(verb, value, why, explanation, outcome):
    message = {verb: value}
    for key, extra in (("why", why), ("explanation", explanation), ("outcome", outcome)):
        if extra is not None:
            message[key] = extra
    return message


def patch(steps, why=None, explanation=None, outcome=None):
    """A patch decision: `steps` ("NAME(ARG,...)" texts) spliced in after the failed node.

    `why` is free text for the trace; `explanation` is "REASON@ACTION" (the failure tree leaf
    the policy believes); `outcome` one of the outcome model's outcomes, or "anomaly".
    """
    return _decision("patch", list(steps), why, explanation, outcome)


def abort(why, budget_exhausted=False, explanation=None, outcome=None):
    """An abort decision: human aid, with `why`; `budget_exhausted=True` when the policy's own
    budget is spent (the trial then ends budget_exhausted, not human_aid)."""
    message = _decision("abort", why, None, explanation, outcome)
    if budget_exhausted:
        message["budget_exhausted"] = True
    return message


def parse_call(text):
    """Splits a step or call text: "NAME(A,B)" -> ("NAME", ["A", "B"]), "NAME" -> ("NAME", [])."""
    text = text.strip()
    if not text.endswith(")"):
        return text, []
    name, _, args = text[:-1].partition("(")
    return name.strip(), [arg.strip() for arg in args.split(",") if arg.strip()]


def format_call(name, args=()):
    """Joins a call text: ("NAME", ["A", "B"]) -> "NAME(A,B)", ("NAME", []) -> "NAME"."""
    return f"{name}({','.join(args)})" if args else name


def log(*parts):
    """Prints `parts` on stderr, never on stdout (which is the protocol's)."""
    print(*parts, file=sys.stderr, flush=True)


class _Conversation:
    """One side of the line protocol over two text streams."""

    def __init__(self, stdin, stdout):
        self.stdin = stdin
        self.stdout = stdout

    def send(self, message):
        self.stdout.write(json.dumps(message, separators=(",", ":")) + "\n")
        self.stdout.flush()

    def receive(self):
        """The next message, or None at the end of stdin."""
        while True:
            line = self.stdin.readline()
            if not line:
                return None
            if line.strip():
                break
        message = json.loads(line)
        if not isinstance(message, dict) or not isinstance(message.get("type"), str):
            raise ProtocolError(f"not a message of mend: {line.strip()[:200]}")
        return message

    def gather(self, test):
        """Sends {"gather": test} and returns mend's reading."""
        self.send({"gather": test})
        reading = self.receive()
        if reading is None:
            raise EOFError("stdin closed while waiting for a reading")
        if reading["type"] != "reading" or reading.get("test") != test:
            raise ProtocolError(f"expected a reading of {test}, got {reading['type']}")
        return reading


def _user(method, *args):
    """Calls the policy's `method`; its exception is the policy's fault: traceback, exit 1."""
    try:
        return method(*args)
    except (ProtocolError, EOFError):  # raised by gather, on mend's side
        raise
    except Exception:
        traceback.print_exc(file=sys.stderr)
        sys.stderr.flush()
        sys.exit(EXIT_POLICY_ERROR)


def _field(message, key, kind):
    value = message.get(key)
    if not isinstance(value, kind) or isinstance(value, bool):
        raise ProtocolError(f"{message['type']} without a valid {key!r}")
    return value


def _answer(policy, conversation, message):
    """Answers one message; False when the conversation is over."""
    kind = message["type"]
    if kind == "hello":
        if message.get("protocol") != PROTOCOL:
            log(f"mend_policy: mend speaks protocol {message.get('protocol')}, this is {PROTOCOL}")
        _user(policy.on_hello, message)
        conversation.send({"hello": policy.name, "protocol": PROTOCOL})
    elif kind == "reset":
        trial = _field(message, "trial", int)
        _user(policy.on_reset, trial, _field(message, "seed", int))
        conversation.send({"ready": trial})
    elif kind == "failure":
        decision = _user(policy.on_failure, message, conversation.gather)
        if not isinstance(decision, dict) or not ({"patch", "abort"} & decision.keys()):
            log(f"mend_policy: on_failure returned {decision!r}, not patch(...) or abort(...)")
            sys.exit(EXIT_POLICY_ERROR)
        conversation.send(decision)
    elif kind == "bye":
        return False
    else:
        raise ProtocolError(f"unknown message type {kind!r}")
    return True


def run(policy, stdin=None, stdout=None):
    """Serves `policy` until mend's `bye` or the end of stdin (default: sys.stdin, sys.stdout).

    An exception in the policy's code prints its traceback on stderr and exits with status 1
    (mend records the trial's policy_error); a message mend never sends exits with status 2.
    """
    if stdin is None:
        stdin = sys.stdin
        if hasattr(stdin, "reconfigure"):
            stdin.reconfigure(encoding="utf-8")
    conversation = _Conversation(stdin, sys.stdout if stdout is None else stdout)
    try:
        while True:
            message = conversation.receive()
            if message is None or not _answer(policy, conversation, message):
                return
    except EOFError:
        return
    except (ProtocolError, json.JSONDecodeError) as error:
        log(f"mend_policy: protocol error: {error}")
        sys.exit(EXIT_PROTOCOL_ERROR)
