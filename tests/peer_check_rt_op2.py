"""peer_check_rt_op2.py — pyNastran reads a result-set OP2 with NaN (by hand).

The file is rt_pn.op2, written by tests/test_op2_write.c (test_results_
roundtrip) from tests/results_compare.h rt_make(r, 0): 3 bound cases, grid
bounds, CQUAD4 (33) and CROD stress bounds whose no-bound components
(angle, principal, von Mises, margins) are NaN.  Expected values are
recomputed here from the same formula (rt_value), as float32.

    GMSS_KEEP_TMP=1 ./test_op2_write        # prints "# kept DIR"
    env PYTHONPATH=/tmp/pynastran:/tmp/cpylog /usr/bin/python3 \
        ../tests/peer_check_rt_op2.py DIR/rt_pn.op2
"""
import sys, math
import numpy as np
from pyNastran.op2.op2 import read_op2
m = read_op2(sys.argv[1], debug=None, log=None)
def rt_value(s, i, sub, c):
    return math.sin(1.0 + 7.0*s + 0.37*i + 0.11*sub + 1.3*c) * 10.0**((c % 3) - 1.0)
n = bad = nan = 0
# displacements / accelerations / velocities: subcases 21..23
for name, q in (("displacements", 0), ("accelerations", 1), ("velocities", 2)):
    d = getattr(m, name)
    for sc, res in d.items():
        s = sc - 21
        for i, nid in enumerate(res.node_gridtype[:, 0]):
            for c in range(6):
                want = 0.0 if nid == 900 and c > 0 else rt_value(s + 10*q, int(nid), 0, c)
                got = float(res.data[0, i, c]); n += 1
                if got != float(np.float32(want)): bad += 1
print("grid values:", n, "mismatches:", bad)
# CQUAD4 (33) stresses: von Mises etc. NaN, SX etc. as put in
NL = {"ANGLE", "MAJOR", "MINOR", "VONMISES"}
names = ["FD","SX","SY","TXY","ANGLE","MAJOR","MINOR","VONMISES"]
n2 = bad2 = 0
for key, res in m.op2_results.stress.cquad4_stress.items():
    sc = int(key) if np.ndim(key) == 0 else int(key[0])
    s = sc - 21
    for row, (eid, nid) in enumerate(res.element_node):
        fib = row % 2
        cols = list(res.headers)
        for c, nm in enumerate(names):
            comp = 8*fib + c
            want = rt_value(s, int(eid) + 33, 0, comp)
            if nm in NL: want = float("nan")
            if nm == "FD": want = 0.125
            # pyNastran headers: fiber_distance oxx oyy txy angle omax omin von_mises
            got = float(res.data[0, row, c]); n2 += 1
            if not ((math.isnan(want) and math.isnan(got)) or got == float(np.float32(want))):
                bad2 += 1
            nan += math.isnan(got)
print("cquad4 stress values:", n2, "NaN:", nan, "mismatches:", bad2, "headers:", res.headers)
rods = m.op2_results.stress.crod_stress
n3 = bad3 = nan3 = 0
for key, res in rods.items():
    sc = int(key) if np.ndim(key) == 0 else int(key[0]); s = sc - 21
    for row, eid in enumerate(res.element):
        for c in range(4):
            want = rt_value(s, int(eid) + 1, 0, c)
            if c in (1, 3): want = float("nan")
            got = float(res.data[0, row, c]); n3 += 1; nan3 += math.isnan(got)
            if not ((math.isnan(want) and math.isnan(got)) or got == float(np.float32(want))): bad3 += 1
print("crod stress values:", n3, "NaN:", nan3, "mismatches:", bad3)
print("PEER OK" if bad == 0 and bad2 == 0 and bad3 == 0 and n and n2 and n3 else "PEER MISMATCH")
