#!/usr/bin/env python3
"""peer_check_op2.py — read OP2 files written by gmss with pyNastran and
compare every value with an expectation list.

Usage (pyNastran and cpylog on PYTHONPATH, e.g. git-archive work trees of
github:SteveDoyle2/pyNastran and github:SteveDoyle2/cpylog):

    PYTHONPATH=/tmp/pynastran:/tmp/cpylog /usr/bin/python3 \
        tests/peer_check_op2.py FILE.op2 FILE.expect [FILE2.op2 FILE2.expect ...]

tests/test_op2_write.c runs it when GMSS_PYNASTRAN holds that PYTHONPATH
(and skips otherwise); the .expect files are written by the test from the
values it gave the writer (not from the writer's output):

    grid NID X1 X2 X3 CP CD
    title SUBCASE TEXT...
    displacements|accelerations SUBCASE NID T1 T2 T3 R1 R2 R3
    cbar_force|crod_stress|celas2_force SUBCASE EID V...
    cbeam_force SUBCASE EID GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ  (per station)
    cquad4_stress SUBCASE EID NODE FD SX SY TXY ANGLE MAJOR MINOR VM (per fibre)
    eigval SUBCASE MODE EIGENVALUE CYCLES GENMASS
    eigenvectors SUBCASE MODE NID T1..R3
    modal_cbar_force SUBCASE MODE EID V1..V8

Values are float32 in the file: compared with a relative tolerance of 1e-6
(absolute 1e-30).  Prints one line per file and "PEER OK" at the end when
everything matched; exit status 1 otherwise.
"""
import sys
from collections import defaultdict

import numpy as np
from pyNastran.op2.op2_geom import read_op2_geom

RTOL = 1e-6


def close(a, b):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return a.shape == b.shape and np.all(np.abs(a - b) <= RTOL * np.abs(b) + 1e-30)


def force_obj(model, name):
    for group in ('force', 'stress'):
        g = getattr(model.op2_results, group, None)
        if g is not None and hasattr(g, name):
            return getattr(g, name)
    return getattr(model, name)


def check(op2_path, expect_path):
    # xref=False: the grids name output systems (CD) whose CORD cards the
    # writer does not have (gm_results carries no coordinate systems)
    model = read_op2_geom(op2_path, debug=None, build_dataframe=False,
                          mode='msc', xref=False)
    rows = defaultdict(list)
    with open(expect_path) as f:
        for line in f:
            w = line.split()
            if w:
                rows[w[0]].append(w[1:])
    nbad = 0
    ncheck = 0
    report = []

    def fail(msg):
        nonlocal nbad
        nbad += 1
        report.append('  MISMATCH ' + msg)

    for r in rows['grid']:
        nid = int(r[0])
        ncheck += 1
        node = model.nodes.get(nid)
        if node is None or not close(node.xyz, [float(x) for x in r[1:4]]) \
                or node.cp != int(r[4]) or node.cd != int(r[5]):
            fail(f'GEOM1 GRID {nid}')

    for r in rows['title']:
        sc = int(r[0])
        title = ' '.join(r[1:])
        got = None
        for res in (model.displacements, model.accelerations):
            if sc in res:
                got = res[sc].title.strip()
        ncheck += 1
        if got != title:
            fail(f'title subcase {sc}: {got!r} != {title!r}')

    for kind in ('displacements', 'accelerations'):
        res = getattr(model, kind)
        for r in rows[kind]:
            sc, nid = int(r[0]), int(r[1])
            want = [float(x) for x in r[2:8]]
            ncheck += 1
            if sc not in res:
                fail(f'{kind} subcase {sc} missing')
                continue
            obj = res[sc]
            i = np.where(obj.node_gridtype[:, 0] == nid)[0]
            if len(i) != 1 or not close(obj.data[0, i[0], :], want):
                fail(f'{kind} subcase {sc} node {nid}')

    for name in ('cbar_force', 'crod_stress', 'celas2_force'):
        for r in rows[name]:
            sc, eid = int(r[0]), int(r[1])
            want = [float(x) for x in r[2:]]
            ncheck += 1
            res = force_obj(model, name)
            if sc not in res:
                fail(f'{name} subcase {sc} missing')
                continue
            obj = res[sc]
            i = np.where(obj.element == eid)[0]
            if len(i) != 1 or not close(obj.data[0, i[0], :], want):
                fail(f'{name} subcase {sc} element {eid}')

    for name, stride in (('cbeam_force', 1), ('cquad4_stress', 1)):
        by_key = defaultdict(list)
        for r in rows[name]:
            by_key[(int(r[0]), int(r[1]))].append(r[2:])
        for (sc, eid), lst in by_key.items():
            ncheck += 1
            res = force_obj(model, name)
            if sc not in res:
                fail(f'{name} subcase {sc} missing')
                continue
            obj = res[sc]
            i = np.where(obj.element_node[:, 0] == eid)[0]
            if len(i) != len(lst):
                fail(f'{name} subcase {sc} element {eid}: {len(i)} rows, '
                     f'expected {len(lst)}')
                continue
            for j, r in zip(i, lst):
                node = int(r[0])
                got_node = int(obj.element_node[j, 1])
                # pyNastran numbers the centre row of corner output 0
                if got_node != node and not (name == 'cquad4_stress' and got_node == 0):
                    fail(f'{name} subcase {sc} element {eid} node {got_node} != {node}')
                if not close(obj.data[0, j, :], [float(x) for x in r[1:]]):
                    fail(f'{name} subcase {sc} element {eid} row {j}: '
                         f'{obj.data[0, j, :]} != {r[1:]}')

    for r in rows['eigval']:
        sc, mode = int(r[0]), int(r[1])
        lam, cyc, gm = (float(x) for x in r[2:5])
        ncheck += 1
        hit = False
        for ev in model.eigenvalues.values():
            k = np.where(np.asarray(ev.mode) == mode)[0]
            if len(k) and close([ev.eigenvalues[k[0]], ev.cycles[k[0]],
                                 ev.generalized_mass[k[0]]], [lam, cyc, gm]):
                hit = True
        if not hit:
            fail(f'eigenvalue subcase {sc} mode {mode}')

    for r in rows['eigenvectors']:
        sc, mode, nid = int(r[0]), int(r[1]), int(r[2])
        want = [float(x) for x in r[3:9]]
        ncheck += 1
        if sc not in model.eigenvectors:
            fail(f'eigenvectors subcase {sc} missing')
            continue
        obj = model.eigenvectors[sc]
        k = np.where(np.asarray(obj.modes) == mode)[0]
        i = np.where(obj.node_gridtype[:, 0] == nid)[0]
        if len(k) != 1 or len(i) != 1 or not close(obj.data[k[0], i[0], :], want):
            fail(f'eigenvector subcase {sc} mode {mode} node {nid}')

    for r in rows['modal_cbar_force']:
        sc, mode, eid = int(r[0]), int(r[1]), int(r[2])
        want = [float(x) for x in r[3:]]
        ncheck += 1
        res = force_obj(model, 'cbar_force')
        if sc not in res:
            fail(f'modal cbar_force subcase {sc} missing')
            continue
        obj = res[sc]
        k = np.where(np.asarray(obj.modes) == mode)[0]
        i = np.where(obj.element == eid)[0]
        if len(k) != 1 or len(i) != 1 or not close(obj.data[k[0], i[0], :], want):
            fail(f'modal cbar_force subcase {sc} mode {mode} element {eid}')

    for r in rows['gpwg']:
        ref = int(r[0])
        want = np.array([float(x) for x in r[1:37]]).reshape(6, 6)
        ncheck += 1
        gw = getattr(model, 'grid_point_weight', None) or {}
        objs = list(gw.values()) if isinstance(gw, dict) else [gw]
        if not objs:
            fail('OGPWG missing')
            continue
        g = objs[0]
        if int(g.reference_point) != ref or not close(np.asarray(g.MO), want):
            fail(f'OGPWG reference point {g.reference_point} != {ref} or MO')

    grids = len(getattr(model, 'nodes', {}) or {})
    print(f'{op2_path}: {ncheck} checks, {nbad} mismatches; GEOM1 grids read: {grids}')
    for line in report[:20]:
        print(line)
    return nbad == 0 and ncheck > 0


def main(argv):
    if len(argv) < 3 or len(argv) % 2 != 1:
        print(__doc__)
        return 2
    ok = True
    for i in range(1, len(argv), 2):
        try:
            ok = check(argv[i], argv[i + 1]) and ok
        except Exception as exc:  # a reader failure is a failed check
            print(f'{argv[i]}: pyNastran failed: {type(exc).__name__}: {exc}')
            ok = False
    print('PEER OK' if ok else 'PEER FAILED')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
