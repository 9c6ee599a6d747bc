#!/usr/bin/env python3
"""peer_check_cb.py — check what gmss read and computed from a NASTRAN
Craig-Bampton (EXTSEOUT) OP4 file against pyYeti, an independent reader and
CB checker (github:twmacro/pyyeti, fetched outside the tree, never copied).

Usage (pyYeti on PYTHONPATH):

    PYTHONPATH=/tmp/pyyeti_py /usr/bin/python3 tests/peer_check_cb.py OUT.txt

tests/test_cb.c writes OUT.txt from gmss's own OP4 reader (io/op4.c) and
core/cb.c's q-set eigen-solution:

    model NAME OP4PATH NB S
    freq K F            fixed-interface frequency, Hz (ascending)
    msi K I V           m_si = X' M_qb
    mbb I J V           M_bb
    dtm R K V           MUG1_q X

and this script compares, per model, with pyyeti.nastran.op4.load of the
same file and pyyeti.cb.cbcheck (b-set the first NB rows, the USET from the
.asm bulk data beside the OP4 via pyyeti.nastran.bulk.bulk2uset):
  - frequencies = cbcheck's cb_frq (sorted) within 1e-10 relative;
  - M_bb = pyYeti's mxx[b, b] within 1e-12 of its largest entry;
  - modal effective masses (m_si @ rbg)**2 = cbcheck's effmass table within
    1e-8 of the largest (rbg: cbcheck's geometric rigid-body modes; squares,
    so the modes' signs do not matter);
  - |MUG1_q X| = |mug1[:, q]| column by column in frequency order within
    1e-10 of the largest (the q-set is modal: X is a signed permutation).
Prints one line per model and "PEER OK"; exit 1 on any mismatch.
"""
import contextlib
import io
import os
import sys

import numpy as np
from pyyeti import cb
from pyyeti.nastran import bulk, op4


def main(path):
    models = []
    cur = None
    for line in open(path):
        w = line.split()
        if w[0] == 'model':
            cur = dict(name=w[1], op4=w[2], nb=int(w[3]), S=int(w[4]),
                       freq={}, msi={}, mbb={}, dtm={})
            models.append(cur)
        elif w[0] == 'freq':
            cur['freq'][int(w[1])] = float(w[2])
        elif w[0] in ('msi', 'mbb', 'dtm'):
            cur[w[0]][(int(w[1]), int(w[2]))] = float(w[3])
    bad = 0
    for m in models:
        d = op4.load(m['op4'])
        k = d['kxx'][0]
        mm = d['mxx'][0]
        mug1 = d['mug1'][0]
        nb, S = m['nb'], m['S']
        b = np.arange(nb)
        q = np.arange(nb, k.shape[0])
        uset, _ = bulk.bulk2uset(os.path.splitext(m['op4'])[0] + '.asm')
        with contextlib.redirect_stdout(io.StringIO()):  # its progress lines
            r = cb.cbcheck(io.StringIO(), mm, k, b, b[:6], uset)
        f_g = np.array([m['freq'][i] for i in range(S)])
        f_p = np.sort(np.asarray(r.cb_frq))
        e_f = np.max(np.abs(f_g / f_p - 1))
        msi = np.zeros((S, nb))
        for (i, j), v in m['msi'].items():
            msi[i, j] = v
        mbb = np.zeros((nb, nb))
        for (i, j), v in m['mbb'].items():
            mbb[i, j] = v
        e_m = np.max(np.abs(mbb - mm[np.ix_(b, b)])) / np.max(np.abs(mm))
        order = np.argsort(np.asarray(r.cb_frq), kind='stable')
        eff_p = np.asarray(r.effmass)[order]
        eff_g = (msi @ r.rbg) ** 2
        e_e = np.max(np.abs(eff_g - eff_p)) / np.max(np.abs(eff_p))
        dtm = np.zeros((mug1.shape[0], S))
        for (i, j), v in m['dtm'].items():
            dtm[i, j] = v
        mq = mug1[:, q][:, order]
        e_d = np.max(np.abs(np.abs(dtm) - np.abs(mq))) / np.max(np.abs(mq))
        ok = e_f < 1e-10 and e_m < 1e-12 and e_e < 1e-8 and e_d < 1e-10
        bad += not ok
        print('# %s %s: %d modes %.6g..%.6g Hz, freq %.2e, M_bb %.2e, '
              'effmass %.2e, MUG1 %.2e' % ('OK' if ok else 'MISMATCH',
                                           m['name'], S, f_g[0], f_g[-1],
                                           e_f, e_m, e_e, e_d))
    if not models:
        print('# no models in', path)
        bad = 1
    if not bad:
        print('# PEER OK')
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
