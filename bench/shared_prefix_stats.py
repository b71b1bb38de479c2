#!/usr/bin/env python3
"""How long two methods of a run stay identical, from the run's results.sqlite: for each drive,
the share of the first method's 1 Hz track (the `tracks` table's points, in time order) before
the first byte where the second method's track differs. docs/performance.md ("Drive CPU cut
without changing an output") quotes it for the TC KF and KF-PCI of the fleet benchmark: the
share of a drive over which one TC filter could serve both.

Usage: bench/shared_prefix_stats.py RUN/results.sqlite [SCHEME [METHOD_A METHOD_B]]
  SCHEME              default tc3d
  METHOD_A METHOD_B   default kf kf-pci

Prints the drives compared, the mean, median and quartiles of the shared share, and how many
drives are identical throughout.
"""

import sqlite3
import statistics
import sys


def main(argv):
    if len(argv) not in (2, 3, 5):
        print(__doc__, file=sys.stderr)
        return 2
    path = argv[1]
    scheme = argv[2] if len(argv) >= 3 else "tc3d"
    a, b = (argv[3], argv[4]) if len(argv) == 5 else ("kf", "kf-pci")
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        rows = db.execute(
            "SELECT run, vehicle, method, points FROM tracks WHERE scheme = ? AND method IN (?, ?)", (scheme, a, b)
        ).fetchall()
    except sqlite3.Error as e:
        print(f"shared_prefix_stats.py: {path}: {e}", file=sys.stderr)
        return 2
    tracks = {}
    for run, vehicle, method, points in rows:
        tracks.setdefault((run, vehicle), {})[method] = bytes(points)
    shares = []
    identical = 0
    for pair in tracks.values():
        if a not in pair or b not in pair or not pair[a]:
            continue
        x, y = pair[a], pair[b]
        n = min(len(x), len(y))
        first = next((i for i in range(n) if x[i] != y[i]), None)
        if first is None and len(x) == len(y):
            identical += 1
            shares.append(1.0)
        else:
            shares.append((n if first is None else first) / len(x))
    if not shares:
        print(f"shared_prefix_stats.py: {path}: no drive has both {scheme} {a} and {b} tracks", file=sys.stderr)
        return 2
    q = statistics.quantiles(shares, n=4) if len(shares) >= 2 else [shares[0]] * 3
    print(f"{scheme} {a} vs {b}: {len(shares)} drives, {identical} identical throughout")
    print(f"share of the track before the first difference: mean {statistics.mean(shares):.3f}, "
          f"median {statistics.median(shares):.3f}, quartiles {q[0]:.3f} / {q[2]:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
