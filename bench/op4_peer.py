#!/usr/bin/python3
"""op4_peer.py FILE [RUNS] -- the peer beside bench_cb: pyYeti's OP4
reader (pyyeti.nastran.op4.read) reading every matrix of FILE, RUNS times
(default 5).

Prints one line:  pyyeti median_s=<wall s> cpu_s=<CPU s> runs=<n>
<name>=<rows>x<cols> ... (medians; CPU seconds as time.process_time).
pyYeti is not vendored: put a work tree of github:twmacro/pyyeti on
PYTHONPATH (doc/craig-bampton.md, "Cost").
"""
import statistics
import sys
import time

from pyyeti.nastran import op4


def main():
    path = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    times, cpus = [], []
    shapes = {}
    for _ in range(runs):
        t0, c0 = time.perf_counter(), time.process_time()
        d = op4.read(path)
        times.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        shapes = {k: v.shape for k, v in d.items()}
        del d
    desc = " ".join(f"{k}={s[0]}x{s[1]}" for k, s in shapes.items())
    print(f"pyyeti median_s={statistics.median(times):.6f} "
          f"cpu_s={statistics.median(cpus):.6f} runs={runs} "
          f"{desc}")


if __name__ == '__main__':
    main()
