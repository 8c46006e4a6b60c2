"""The planted region's probability from a friction sweep (planted_threshold.sh): P(fail | f)
per grid value, integrated against the nominal N(0.61, 0.1) clipped to [0.2, 1]."""
import collections
import json
import math
import random
import sys

MEAN, SIGMA, LO, HI = 0.61, 0.1, 0.2, 1.0


def cdf(x):
    return 0.5 * math.erfc(-(x - MEAN) / SIGMA / math.sqrt(2))


def probability(points):
    """points: sorted (f, rate). The clip's mass at LO counts with the lowest rate."""
    total = cdf(points[0][0]) * points[0][1]  # below the grid (and the clip's mass at 0.2)
    for (a, ra), (b, rb) in zip(points, points[1:]):
        steps = 200
        for k in range(steps):
            x0 = a + (b - a) * k / steps
            x1 = a + (b - a) * (k + 1) / steps
            r = ra + (rb - ra) * ((x0 + x1) / 2 - a) / (b - a)
            total += r * (cdf(x1) - cdf(x0))
    return total  # above the grid: 0 (its top values all succeed)


def main(path):
    counts = collections.defaultdict(lambda: [0, 0])
    for line in open(path):
        record = json.loads(line)
        f = round(record["world"]["rock.friction"], 6)
        counts[f][0] += not record["success"]
        counts[f][1] += 1
    grid = sorted(counts)
    print("friction  failed/trials")
    for f in grid:
        print(f"{f:8.4f}  {counts[f][0]}/{counts[f][1]}")
    points = [(f, counts[f][0] / counts[f][1]) for f in grid]
    p = probability(points)
    # the interval: the curve's counts resampled (a parametric bootstrap of each point)
    rng = random.Random(7)
    draws = []
    for _ in range(2000):
        resampled = []
        for f in grid:
            failed, n = counts[f]
            rate = failed / n
            resampled.append((f, sum(rng.random() < rate for _ in range(n)) / n))
        draws.append(probability(resampled))
    draws.sort()
    print(f"computed P(fail) = {p:.5f} [{draws[50]:.5f}, {draws[1949]:.5f}] "
          f"(95%, the curve's counts resampled)")


if __name__ == "__main__":
    main(sys.argv[1])
