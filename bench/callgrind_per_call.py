#!/usr/bin/env python3
"""Instructions per call of one function, from a callgrind profile collected inside it only.

A CPU-time benchmark on a shared VM varies by 20 % or more from one minute to the next; the
instruction count does not, so before/after comparisons of a hot path quote both
(docs/performance.md, "GNSS receiver among buildings"). Collect with the function as the only
collected region, e.g. for one vehicle-epoch of the receiver:

  LD_PRELOAD=hwyshim.so valgrind --tool=callgrind --callgrind-out-file=cg.out \\
      --toggle-collect='sumonav::sensors::GnssReceiver::observe*' \\
      build/bench/gnss_receiver_bench --benchmark_filter=FourSystems --benchmark_min_time=1
  python3 bench/callgrind_per_call.py cg.out sumonav::sensors::GnssReceiver::observe

(hwyshim.so: docs/performance.md, "Where the time goes".) Prints the calls counted and the
collected instructions per call. Exit 2 on a missing file or no call of the function.
"""

import re
import sys


def main() -> int:
    if len(sys.argv) != 3:
        print("usage: callgrind_per_call.py CALLGRIND_OUT FUNCTION_PREFIX", file=sys.stderr)
        return 2
    path, prefix = sys.argv[1], sys.argv[2]
    try:
        lines = open(path, encoding="utf-8", errors="replace").read().splitlines()
    except OSError as e:
        print(f"callgrind_per_call.py: {path}: {e.strerror}", file=sys.stderr)
        return 2
    names = {}
    callee = None
    calls = 0
    total = None
    for line in lines:
        m = re.match(r"(c?fn)=\((\d+)\)(?: (.*))?", line)
        if m:
            kind, ident, name = m.groups()
            if name:
                names[ident] = name
            if kind == "cfn":
                callee = names.get(ident, "")
            continue
        m = re.match(r"calls=(\d+)", line)
        if m and callee is not None and callee.startswith(prefix):
            calls += int(m.group(1))
            continue
        m = re.match(r"(?:summary|totals): (\d+)", line)
        if m:
            total = int(m.group(1))
    if calls == 0 or total is None:
        print(f"callgrind_per_call.py: {path}: no call of {prefix} recorded", file=sys.stderr)
        return 2
    print(f"calls {calls} instructions per call {total / calls:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
