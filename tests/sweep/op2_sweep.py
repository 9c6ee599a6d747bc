#!/usr/bin/python3
"""op2_sweep.py DUMP DIR [OUTDIR] -- read every *.op2 under DIR with gmss
(DUMP: the built op2_dump) and with pyNastran (op2_sweep_peer.py, in a
child process, pyNastran and cpylog on PYTHONPATH), and compare:

* per eigenvector subcase pyNastran reads: mode ids, point ids, every shape
  component (to 1e-6 of the mode's largest, pyNastran keeps float32),
  eigenvalues (real modes) or |imaginary part| / 2 pi against gmss's cycles
  (complex modes, whose real part gmss keeps);
* LAMA cycles and generalized masses of the matching real mode set;
* GEOM1 grids: ids, cp, x1 x2 x3 (1e-6 relative), cd.

Prints one line per file and a summary; exit status 1 when any value
disagrees (a file one reader refuses is listed, not counted as a
disagreement: the line says who refused it and why).  Session 6 ran it over
the 193 OP2 files of pyNastran's models/ (doc/formats-op2.md).
"""
import glob, json, os, subprocess, sys, tempfile
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def compare(py, gm, gerr):
    notes, bad = [], 0
    if not py['ok']:
        return ['pyNastran refuses: ' + py['error'][:100].replace('\n', ' ')
                + ' | gmss ' + ('reads' if gm['ok'] else gerr[-120:])], 0
    pev = [e for e in py['eigvec'] if e['modes']]
    if not gm['ok']:
        if pev:
            return ['GMSS REFUSES, pyNastran reads %d eigenvector subcases: %s'
                    % (len(pev), gerr[-150:])], 1
        return ['no modes either side' if 'no modes' in gerr
                else 'gmss refuses (pyNastran: no modes): ' + gerr[-150:]], 0
    sets = {s['subcase']: s for s in gm['sets']}
    seen = set()
    for e in pev:
        sc = e['isubcase']
        if sc in seen:  # a second table (BOUGV1 after OUGV1, a superelement)
            notes.append('subcase %d again in pyNastran (%d points): gmss '
                         'keeps the first, with a notice' % (sc, len(e['nodes'])))
            continue
        seen.add(sc)
        s = sets.get(sc)
        if s is None:
            notes.append('MISSING subcase %d' % sc); bad += 1; continue
        if s['modes'] != e['modes'] or s['nodes'] != e['nodes']:
            notes.append('subcase %d: %d modes x %d points, gmss %d x %d'
                         % (sc, len(e['modes']), len(e['nodes']),
                            len(s['modes']), len(s['nodes'])))
            if len(set(e['modes'])) == len(e['modes']):
                bad += 1  # repeated ids (rotor speeds): gmss keeps the first
            continue
        a = np.array(e['data'], dtype=float)
        g = np.array(s['data'], dtype=float)
        if a.shape != g.shape:
            notes.append('SHAPES %s vs %s' % (a.shape, g.shape)); bad += 1; continue
        scale = np.maximum(np.abs(a).max(axis=(1, 2), keepdims=True), 1e-300)
        mx = float(np.max(np.abs(a - g) / scale)) if a.size else 0.0
        if not mx <= 1e-6:
            notes.append('VALUES subcase %d: %.3g' % (sc, mx)); bad += 1
        gc = np.array(s['cycles'], dtype=float)
        if e['cplx']:
            want = np.abs(np.array(e['eigis'])) / (2 * np.pi)
            r = np.max(np.abs(want - gc) / np.maximum(want, 1e-3))
        else:
            want = np.array(e['eigrs'])
            r = np.max(np.abs(want - np.array(s['eig'], dtype=float))
                       / np.maximum(np.abs(want), 1e-3)) if len(want) else 0.0
        if not r <= 1e-6:
            notes.append('EIGENVALUES subcase %d: %.3g' % (sc, r)); bad += 1
        notes.append('%s modes agree: subcase %d, %d x %d'
                     % ('complex' if e['cplx'] else 'real', sc,
                        len(e['modes']), len(e['nodes'])))
    cplx = {e['isubcase'] for e in pev if e['cplx']}
    for lam in py['lama']:
        for s in gm['sets']:
            if s['subcase'] in cplx or s['modes'] != lam['mode']:
                continue
            m1 = np.nanmax(np.abs(np.array(s['genmass'], dtype=float)
                                  - lam['genmass'])
                           / np.maximum(np.abs(lam['genmass']), 1e-30))
            c1 = np.nanmax(np.abs(np.array(s['cycles'], dtype=float)
                                  - lam['cycles'])
                           / np.maximum(np.abs(lam['cycles']), 1e-6))
            if not (m1 <= 1e-6 and c1 <= 1e-5):
                notes.append('LAMA subcase %d: genmass %.3g cycles %.3g'
                             % (s['subcase'], m1, c1)); bad += 1
            else:
                notes.append('LAMA agrees (%d modes)' % len(lam['mode']))
            break
    pg, gg = py['grid'], gm['grid']
    if pg:
        if set(pg) != set(gg):
            notes.append('GRIDS: %d ids, gmss %d' % (len(pg), len(gg))); bad += 1
        else:
            diff = [k for k in pg
                    if pg[k][0] != gg[k][0] or pg[k][4] != gg[k][4]
                    or np.max(np.abs(np.array(pg[k][1:4])
                                     - np.array(gg[k][1:4], dtype=float)))
                    > 1e-6 * max(1.0, float(np.max(np.abs(pg[k][1:4]))))]
            if diff:
                notes.append('GRIDS differ: %d, e.g. %s' % (len(diff), diff[0]))
                bad += 1
            else:
                notes.append('%d grids agree' % len(pg))
    return notes or ['no modes either side'], bad


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    dump, top = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else tempfile.mkdtemp(prefix='op2_sweep_')
    os.makedirs(out, exist_ok=True)
    files = sorted(glob.glob(os.path.join(top, '**', '*.op2'), recursive=True))
    nbad = nfile = 0
    for f in files:
        b = os.path.relpath(f, top).replace(os.sep, '_')[:-4]
        gj, pj = os.path.join(out, b + '.gm.json'), os.path.join(out, b + '.py.json')
        r = subprocess.run([dump, f, gj], capture_output=True, text=True, timeout=600)
        gerr = (r.stderr.strip().splitlines() or [''])[-1]
        subprocess.run([sys.executable, os.path.join(HERE, 'op2_sweep_peer.py'), f, pj],
                       capture_output=True, timeout=600)
        try:
            py = json.load(open(pj))
        except (OSError, ValueError):
            py = {'ok': False, 'error': 'pyNastran reader died'}
        notes, bad = compare(py, json.load(open(gj)), gerr)
        nfile += 1
        nbad += bad > 0
        print(os.path.relpath(f, top)[:60].ljust(60), '; '.join(notes))
    print('%d files, %d with a disagreement' % (nfile, nbad))
    sys.exit(1 if nbad else 0)


if __name__ == '__main__':
    main()
