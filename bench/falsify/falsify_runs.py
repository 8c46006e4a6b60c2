"""What the falsifier benchmarks' summaries share: the search's own cost over their runs."""
import glob
import json
import os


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
