#!/usr/bin/python3
"""op2_sweep_peer.py FILE OUT.json -- pyNastran's reading of one OP2 for
tests/sweep/op2_sweep.py: SORT1 eigenvectors (complex ones as their real
part, with the imaginary parts of the eigenvalues), LAMA, GEOM1 grids.
pyNastran and cpylog must be on PYTHONPATH (work trees of
github:SteveDoyle2/pyNastran and github:SteveDoyle2/cpylog, kept outside
this tree); geometry is read without cross-referencing.
"""
import sys, json
import numpy as np
from pyNastran.op2.op2_geom import read_op2_geom
path, out = sys.argv[1], sys.argv[2]
res = {'file': path}
try:
    m = read_op2_geom(path, xref=False, debug=None, log=None, build_dataframe=False,
                      include_results=['eigenvectors', 'eigenvalues'])
    ev = []
    for key, v in m.eigenvectors.items():
        if not getattr(v, 'is_sort1', True):
            continue
        cx = v.data.dtype.kind == 'c'
        d = {'key': str(key), 'isubcase': int(getattr(v, 'isubcase', 0)),
             'table': v.table_name_str if hasattr(v, 'table_name_str') else str(v.table_name),
             'modes': [int(x) for x in v.modes],
             'eigrs': [float(x) for x in getattr(v, 'eigrs', [])],
             'nodes': [int(x) for x in v.node_gridtype[:, 0]],
             'gridtype': [int(x) for x in v.node_gridtype[:, 1]],
             'cplx': bool(cx),
             'eigis': [float(x) for x in getattr(v, 'eigis', [])] if cx else [],
             'data': np.asarray(v.data.real, dtype=float).tolist()}
        ev.append(d)
    res['eigvec'] = ev
    lam = []
    for title, e in m.eigenvalues.items():
        if not hasattr(e, 'generalized_mass'):
            continue
        lam.append({'title': str(title), 'mode': [int(x) for x in e.mode],
                    'eigenvalue': [float(x) for x in e.eigenvalues],
                    'cycles': [float(x) for x in e.cycles],
                    'genmass': [float(x) for x in e.generalized_mass]})
    res['lama'] = lam
    res['grid'] = {int(n): [int(g.cp)] + [float(x) for x in g.xyz] + [int(g.cd)]
                   for n, g in m.nodes.items() if hasattr(g, 'xyz')}
    res['ok'] = True
except Exception as ex:
    res['ok'] = False
    res['error'] = (type(ex).__name__ + ': ' + str(ex))[:300]
json.dump(res, open(out, 'w'))
