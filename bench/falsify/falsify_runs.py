"""What the falsifier benchmarks' summaries share: a failure signature's key, and the search's
own cost over their runs."""
import glob
import json
import os


def signature_key(signature):
    """A mode's signature (modes.json) as a comparable text."""
    return json.dumps(signature, sort_keys=True)


def record_signature(record):
    """A trial record's signature, as failure_modes.cc's FailureSignature makes it."""
    failures = record["failures"]
    if not failures:
        status = "false_success" if record["false_success"] else record["status"]
        return {"action": "-", "trigger": status, "true_causes": [], "true_outcome": "-"}
    f = failures[0]

    def text(key):
        return f[key] if isinstance(f.get(key), str) else "-"
    return {"action": text("action"), "trigger": text("trigger"),
            "true_causes": f.get("true_causes", []), "true_outcome": text("true_outcome")}


def overhead(out):
    """Prints the largest share of the search's own work (proposing, fitting, clustering,
    estimating) in the trials' wall time, over every run under `out` (timing.json)."""
    shares = []
    for path in glob.glob(os.path.join(out, "*-*/timing.json")):
        t = json.load(open(path))
        shares.append((t["overhead"], t["search_s"], t["trials_s"], path))
    if shares:
        worst = max(shares)
        print(f"\nsearch overhead: at most {100 * worst[0]:.3f}% of the trials' time "
              f"({worst[1]:.3f} s of {worst[2]:.1f} s, {os.path.dirname(worst[3])}), "
              f"over {len(shares)} runs")
