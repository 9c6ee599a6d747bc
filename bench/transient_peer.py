#!/usr/bin/python3 -I
"""Peer for bench/bench_transient.c: the same exact first-order-hold (FOH)
transient of the coupled system in NumPy/SciPy (Debian's python3-numpy /
python3-scipy), by a different route from gmss.

usage: transient_peer.py FILE METHOD [STEPS]

FILE (float64, native byte order, written by bench_transient):
  header N S L ni nt dt, then M, C, K (N x N, column-major), Psi (ni x L,
  column-major), F (L x nt, column-major = nt rows of L in C order), then
  gmss's peaks of |Q| (L), |q| (S), |Q''| (L), |R_i''| (ni).

METHOD
  schur  block-diagonalised exact FOH (Bavely-Stewart): real Schur form of
         the 2N x 2N state matrix A (balanced by
         scipy.linalg.matrix_balance) with the near-zero eigenvalues (the
         rigid-body Jordan blocks) ordered first, A Z = Z T; the coupling
         block removed by the Sylvester equation T11 X - X T22 = -T12
         (LAPACK dtrsyl); the rigid block (12 states) advanced by the dense
         Van Loan FOH map (scipy.linalg.expm), the elastic block
         diagonalised (scipy.linalg.eig) and advanced one complex mode at a
         time (conjugate pairs once); forcing projection and outputs
         (x, Q'' and R_i'' = Psi Q'': the rows whose peaks are compared,
         as gmss computes them; q'' is not asked of either) by matrix
         products over blocks of 2048 samples.  Memory O(N^2) + blocks.
  lsim   scipy.signal.lsim(..., interp=True) itself (dense Van Loan FOH,
         stores the whole state history: nt x 2N doubles); peaks of Q, q.
  dense  lsim's recursion x_{k+1} = Ad x_k + Bd0 u_k + Bd1 u_{k+1} in a
         Python loop keeping running peaks (no history).
STEPS (optional) runs only the first STEPS samples (gmss's peaks are then
not comparable and the comparison is skipped).

Prints one line: time (setup included), setup time, per-step time and the
largest relative differences of the peaks from gmss's.
"""
import sys
import time

import numpy as np
import scipy.linalg
import scipy.linalg.lapack
import scipy.signal

BLOCK = 2048


def load(path):
    raw = np.fromfile(path, dtype=np.float64)
    N, S, L, ni, nt = (int(v) for v in raw[:5])
    dt = float(raw[5])
    o = 6
    M = raw[o:o + N * N].reshape(N, N, order="F"); o += N * N
    C = raw[o:o + N * N].reshape(N, N, order="F"); o += N * N
    K = raw[o:o + N * N].reshape(N, N, order="F"); o += N * N
    Psi = raw[o:o + ni * L].reshape(ni, L, order="F"); o += ni * L
    U = raw[o:o + L * nt].reshape(nt, L); o += L * nt  # row k = f(t_k)
    ref = {}
    for key, cnt in (("Q", L), ("q", S), ("Qdd", L), ("Ri", ni)):
        ref[key] = raw[o:o + cnt]; o += cnt
    assert o == raw.size, "file size mismatch"
    return N, S, L, ni, dt, M, C, K, Psi, U, ref


def state_space(N, L, M, C, K):
    A = np.zeros((2 * N, 2 * N))
    A[:N, N:] = np.eye(N)
    A[N:, :N] = -np.linalg.solve(M, K)
    A[N:, N:] = -np.linalg.solve(M, C)
    Bz = np.zeros((2 * N, L))
    Bz[N:, :] = np.linalg.solve(M, np.eye(N)[:, :L])
    return A, Bz


def foh(A, Bz, dt):
    """Van Loan: Ad, Bd0, Bd1 with x_{k+1} = Ad x_k + Bd0 u_k + Bd1 u_{k+1}."""
    n, m = Bz.shape
    E = np.zeros((n + 2 * m, n + 2 * m))
    E[:n, :n] = A * dt
    E[:n, n:n + m] = Bz * dt
    E[n:n + m, n + m:] = np.eye(m)
    X = scipy.linalg.expm(E)
    Ad = X[:n, :n]
    Bd1 = X[:n, n + m:]
    return Ad, X[:n, n:n + m] - Bd1, Bd1


def scalar_foh(lam, dt):
    """eta' = lam eta + u, u linear over dt: mu, g0, g1 (vectorised)."""
    x = lam * dt
    mu = np.exp(x)
    small = np.abs(x) < 0.5
    xs = np.where(small, x, 1.0)
    xl = np.where(small, 1.0, x)
    # series phi1 = sum x^j/(j+1)!, phi2 = sum x^j/(j+2)!
    p1s = np.zeros_like(xs)
    p2s = np.zeros_like(xs)
    term1 = np.ones_like(xs)        # x^j/(j+1)!, j = 0
    term2 = 0.5 * np.ones_like(xs)  # x^j/(j+2)!, j = 0
    for j in range(30):
        p1s += term1
        p2s += term2
        term1 = term1 * xs / (j + 2)
        term2 = term2 * xs / (j + 3)
    em1 = np.exp(xl) - 1.0
    p1l = em1 / xl
    p2l = (em1 - xl) / (xl * xl)
    p1 = np.where(small, p1s, p1l)
    p2 = np.where(small, p2s, p2l)
    return mu, dt * (p1 - p2), dt * p2


def run_schur(N, S, L, ni, dt, M, C, K, Psi, U):
    t0 = time.perf_counter()
    nt = U.shape[0]
    A, Bz = state_space(N, L, M, C, K)
    MiB = Bz[N:, :]
    n2 = 2 * N
    # balance (diagonal similarity, powers of two): A <- D^-1 A D, the state
    # in scaled coordinates zs = D^-1 z
    Ao = A
    _, (dsc, _) = scipy.linalg.matrix_balance(A, permute=False,
                                              separate=True)
    A = (Ao / dsc[:, None]) * dsc[None, :]
    Bz = Bz / dsc[:, None]
    # rigid-body eigenvalues: |lambda| below 1e-2 rad/s (exactly 0 in
    # theory: Jordan blocks; rounding spreads them by sqrt(eps ||A||))
    T, Z, s = scipy.linalg.schur(
        A, output="real", sort=lambda re, im: np.hypot(re, im) < 1e-2)
    X, scale, info = scipy.linalg.lapack.dtrsyl(T[:s, :s], T[s:, s:],
                                                -T[:s, s:], isgn=-1)
    assert info >= 0, "dtrsyl info %d" % info
    X = X / scale
    # z = W y, W = Z [I X; 0 I];  y = Winv z, Winv = [I -X; 0 I] Z^T
    W = Z.copy()
    W[:, s:] += Z[:, :s] @ X
    By = Z.T @ Bz
    By[:s] -= X @ By[s:]
    # rigid block: dense FOH
    Ad1, B01, B11 = foh(T[:s, :s], By[:s], dt)
    # elastic block: eigen-decomposition of T22
    lam, V2 = scipy.linalg.eig(T[s:, s:])
    P2 = np.linalg.solve(V2, By[s:])
    upper = lam.imag > 0
    real = np.abs(lam.imag) == 0
    sel = upper | real
    fac = np.where(upper[sel], 2.0, 1.0)
    lam_s = lam[sel]
    P2s = P2[sel]
    mu, g0, g1 = scalar_foh(lam_s, dt)
    # outputs: rows x (N), a of the LV coordinates Q (L); a = Arow z + MiB f
    no = N + L
    MiB = MiB[:L]
    Oz = np.zeros((no, n2))
    Oz[:N, :N] = np.eye(N)
    Oz[N:, :] = Ao[N:N + L, :]
    Oz = Oz * dsc[None, :]
    O1 = Oz @ W[:, :s]
    O2 = (Oz @ W[:, s:]) @ (V2[:, sel] * fac)
    t_setup = time.perf_counter() - t0

    y1 = np.zeros(s)
    eta = np.zeros(lam_s.size, dtype=complex)
    peak = np.zeros(no)
    peak_ri = np.zeros(ni)
    for k0 in range(0, nt, BLOCK):
        nb = min(BLOCK, nt - k0)
        nuc = nb + 1 if k0 + nb < nt else nb
        Fb = U[k0:k0 + nuc].T  # L x nuc
        Ub = P2s @ Fb
        G = g0[:, None] * Ub[:, :nuc - 1] + g1[:, None] * Ub[:, 1:nuc]
        H = B01 @ Fb[:, :nuc - 1] + B11 @ Fb[:, 1:nuc]
        E = np.empty((lam_s.size, nb), dtype=complex)
        Y1 = np.empty((s, nb))
        for j in range(nb):
            E[:, j] = eta
            Y1[:, j] = y1
            if j < nuc - 1:
                eta = mu * eta + G[:, j]
                y1 = Ad1 @ y1 + H[:, j]
        out = O1 @ Y1 + (O2 @ E).real
        out[N:] += MiB @ Fb[:, :nb]
        np.maximum(peak, np.abs(out).max(axis=1), out=peak)
        np.maximum(peak_ri, np.abs(Psi @ out[N:N + L]).max(axis=1),
                   out=peak_ri)
    t = time.perf_counter() - t0
    res = {"Q": peak[:L], "q": peak[L:N], "Qdd": peak[N:N + L],
           "Ri": peak_ri}
    return res, t_setup, t, "rigid block %d states" % s


def run_dense(N, S, L, ni, dt, M, C, K, Psi, U):
    t0 = time.perf_counter()
    A, Bz = state_space(N, L, M, C, K)
    Ad, Bd0, Bd1 = foh(A, Bz, dt)
    t_setup = time.perf_counter() - t0
    nt = U.shape[0]
    x = np.zeros(2 * N)
    peak = np.zeros(N)
    for k in range(1, nt):
        x = Ad @ x + Bd0 @ U[k - 1] + Bd1 @ U[k]
        np.maximum(peak, np.abs(x[:N]), out=peak)
    return ({"Q": peak[:L], "q": peak[L:N]}, t_setup,
            time.perf_counter() - t0, "")


def run_lsim(N, S, L, ni, dt, M, C, K, Psi, U):
    t0 = time.perf_counter()
    A, Bz = state_space(N, L, M, C, K)
    nt = U.shape[0]
    Cy = np.zeros((1, 2 * N))
    Cy[0, 0] = 1.0
    sysd = scipy.signal.StateSpace(A, Bz, Cy, np.zeros((1, L)))
    T = dt * np.arange(nt)
    _, _, xout = scipy.signal.lsim(sysd, U, T, interp=True)
    pk = np.max(np.abs(xout[:, :N]), axis=0)
    return ({"Q": pk[:L], "q": pk[L:N]}, 0.0, time.perf_counter() - t0, "")


def main():
    path, method = sys.argv[1], sys.argv[2]
    steps = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    N, S, L, ni, dt, M, C, K, Psi, U, ref = load(path)
    if steps:
        U = U[:steps]
    nt = U.shape[0]
    fn = {"schur": run_schur, "dense": run_dense, "lsim": run_lsim}[method]
    res, t_setup, t, note = fn(N, S, L, ni, dt, M, C, K, Psi, U)
    full_nt = int(np.fromfile(path, dtype=np.float64, count=5)[4])
    if nt < full_nt:
        cmp = "peaks not compared (fewer steps than gmss)"
    else:
        parts = []
        for key in ("Q", "q", "Qdd", "Ri"):
            if key in res:
                r = ref[key]
                d = np.max(np.abs(res[key] - r)) / np.max(np.abs(r))
                parts.append("%s %.2e" % (key, d))
        cmp = "max |peak diff|/max peak vs gmss: " + ", ".join(parts)
    print("peer  N=%d steps=%d %s: time_s=%.3f (setup %.3f s, %.1f us/step) %s; "
          "%s" % (N, nt, method, t, t_setup, 1e6 * (t - t_setup) / nt, note,
                  cmp))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
