/* test_iface.c — core/iface: the resultant interface force and moment of a
 * multi-point interface.  Closed forms (rigid-body rows of a point, the
 * static resultant of two vertical forces), the one-grid identity (about
 * the interface grid itself T = I, so the resultant bound IS
 * bound_interface_force), the output map against T^T applied by hand, and
 * bad arguments.  The 4-grid physical model is tests/test_multipoint.c. */
#include "check.h"
#include "iface.h"

#include <math.h>
#include <string.h>

/* exact small integers / sums of a few products: 1e-14 relative */
#define IF_RTOL 1e-14

static void test_transform(void)
{
    /* a point at (1, 2, 3) about the origin, all six components:
       u = t + theta x r: T1 row [1 0 0 0 z -y], T2 [0 1 0 -z 0 x],
       T3 [0 0 1 y -x 0], rotations the identity */
    static const double want[6][6] = {{1, 0, 0, 0, 3, -2}, {0, 1, 0, -3, 0, 1},
                                      {0, 0, 1, 2, -1, 0}, {0, 0, 0, 1, 0, 0},
                                      {0, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 0, 1}};
    double xyz[18], T[36], ref[3] = {0, 0, 0};
    int comp[6];
    for (int a = 0; a < 6; a++) {
        xyz[3 * a] = 1, xyz[3 * a + 1] = 2, xyz[3 * a + 2] = 3;
        comp[a] = a;
    }
    gm_err e = {0};
    int s = iface_rigid_transform(6, xyz, comp, ref, T, &e);
    double err = 0;
    for (int a = 0; a < 6; a++)
        for (int j = 0; j < 6; j++)
            err = fmax(err, fabs(T[a + 6 * j] - want[a][j]));
    CHECK(s == 0 && err == 0, "rigid rows of a point at (1,2,3) about the "
          "origin: t + theta x r exactly (%g)", err);
    comp[2] = 6;
    s = iface_rigid_transform(6, xyz, comp, ref, T, &e);
    CHECK(s == GMSS_E_ARG && strstr(e.msg, "component 6"), "a component "
          "outside 0..5 is refused: %s", e.msg);
    comp[2] = 2;
    xyz[4] = NAN;
    s = iface_rigid_transform(6, xyz, comp, ref, T, &e);
    CHECK(s == GMSS_E_ARG && strstr(e.msg, "DOF 2"), "a non-finite "
          "coordinate is refused naming the DOF: %s", e.msg);
}

static void test_static(void)
{
    /* grid A at the origin, grid B at (2, 0, 0), T3 at each; masses 3 and
       5 under Rdd0 = 1 each: forces 3 and 5, resultant about A: T3 = 8,
       R2 = z Fx - x Fz = -2 x 5 = -10 (|.| = 10), the rest 0 */
    double xyz[6] = {0, 0, 0, 2, 0, 0}, T[12], M[4] = {3, 0, 0, 5};
    int comp[2] = {2, 2};
    double Rdd0[2] = {1, 1}, F[6] = {0, 0, 0, 0, 0, 0};
    gm_err e = {0};
    int s = iface_rigid_transform(2, xyz, comp, xyz, T, &e);
    iface_resultant_add_static(2, M, T, Rdd0, F);
    CHECK(s == 0 && F[2] == 8 && F[4] == 10 && F[0] == 0 && F[1] == 0 &&
              F[3] == 0 && F[5] == 0,
          "static resultant of two vertical forces 3, 5 two apart: T3 %g "
          "(8), R2 %g (10), others %g %g %g %g", F[2], F[4], F[0], F[1],
          F[3], F[5]);
}

/* One grid, about itself: T = I, so the resultant bound equals
 * bound_interface_force to the last bit (same arithmetic: T^T m_is = m_is
 * and T^T M_res = M_res with exact 0 / 1 products). */
static void test_one_grid_identity(void)
{
    enum { S = 4 };
    double omega[S] = {30, 55, 80, 140}, xi[S] = {0.02, 0.01, 0.03, 0.02};
    double m_si[S * 6], M_res[36], Q[S] = {1e-3, 4e-4, 2e-4, 5e-5};
    double Rdd[6] = {9.8, 2.0, 1.5, 0.3, 0.4, 0.2};
    for (int s = 0; s < S; s++)
        for (int a = 0; a < 6; a++)
            m_si[s + S * a] = sin(1.0 + s + 7.0 * a) * (a < 3 ? 10 : 3);
    for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++)
            M_res[a + 6 * b] = a == b ? 50 + a : 0.5 * cos(a + b);
    gm_bound_sc sc;
    memset(&sc, 0, sizeof sc);
    sc.S = S;
    sc.ni = 6;
    sc.omega = omega;
    sc.xi = xi;
    sc.m_si = m_si;
    double xyz[18], T[36];
    int comp[6];
    for (int a = 0; a < 6; a++) {
        xyz[3 * a] = 0.7, xyz[3 * a + 1] = -1.2, xyz[3 * a + 2] = 4.0;
        comp[a] = a;
    }
    gm_err e = {0};
    int st = iface_rigid_transform(6, xyz, comp, xyz, T, &e);
    static const gm_bound_comb rules[2] = {GM_COMB_ABS, GM_COMB_RSS};
    for (int k = 0; k < 2 && !st; k++) {
        double F1[6], Fm1[6], Fr1[6], F2[6], Fm2[6], Fr2[6];
        gm_bound_opts o;
        bound_opts_default(&o);
        int s1 = bound_interface_force(&sc, &o, rules[k], Q, M_res, Rdd, F1,
                                       Fm1, Fr1, &e);
        int s2 = iface_resultant_bound(&sc, &o, rules[k], Q, M_res, T, Rdd,
                                       F2, Fm2, Fr2, &e);
        double d = 0, big = 0;
        for (int a = 0; a < 6; a++) {
            d = fmax(d, fabs(F1[a] - F2[a]) + fabs(Fm1[a] - Fm2[a]) +
                            fabs(Fr1[a] - Fr2[a]));
            big = fmax(big, F1[a]);
        }
        CHECK(s1 == 0 && s2 == 0 && d <= IF_RTOL * big && big > 0,
              "one grid about itself (T = I), SC %s: the resultant bound = "
              "bound_interface_force (%.2e of %.4g)",
              bound_comb_name(rules[k]), d, big);
    }
}

/* The output map: rows = T^T (M_ii Psi) and T^T m_is, by hand. */
static void test_map(void)
{
    enum { NI = 3, L = 2, S = 2 };
    double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 2, 0}, T[NI * 6];
    int comp[NI] = {2, 2, 2}; /* three vertical DOFs */
    gm_err e = {0};
    int st = iface_rigid_transform(NI, xyz, comp, xyz, T, &e);
    double M[9] = {2, 0.1, 0, 0.1, 3, 0, 0, 0, 4};
    double Psi[NI * L] = {1, 0.5, -0.2, 0.3, -1, 0.8};
    double m_si[S * NI] = {0.4, -0.1, 0.2, 0.6, -0.3, 0.05};
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = S, cp.L = L, cp.ni = NI;
    cp.m_si = m_si, cp.ldmsi = S, cp.M_ii = M, cp.Psi = Psi, cp.ldpsi = NI;
    enum { P = 8 };
    double Ca[P * (L + S)];
    memset(Ca, 0, sizeof Ca);
    if (!st)
        st = iface_resultant_map(&cp, T, Ca, P, 1, &e);
    /* vertical forces f_a at (x, y): T3 = sum f, R1 = sum y f, R2 =
       -sum x f */
    double err = 0;
    for (int l = 0; l < L + S; l++) {
        double f[NI];
        for (int a = 0; a < NI; a++) {
            f[a] = 0;
            if (l < L)
                for (int b = 0; b < NI; b++)
                    f[a] += M[a + NI * b] * Psi[b + NI * l];
            else
                f[a] = m_si[(l - L) + S * a];
        }
        double want[6] = {0, 0, 0, 0, 0, 0};
        for (int a = 0; a < NI; a++) {
            want[2] += f[a];
            want[3] += xyz[3 * a + 1] * f[a];
            want[4] -= xyz[3 * a] * f[a];
        }
        for (int j = 0; j < 6; j++)
            err = fmax(err, fabs(Ca[1 + j + P * l] - want[j]));
        err = fmax(err, fabs(Ca[0 + P * l]) + fabs(Ca[7 + P * l]));
    }
    CHECK(st == 0 && err <= IF_RTOL * 10, "output map of three vertical "
          "DOFs: rows 1..6 = (T3, R1, R2 of the DOF forces) by hand, rows 0 "
          "and 7 untouched (%.2e)", err);
    cp.ni = 0;
    st = iface_resultant_map(&cp, T, Ca, P, 1, &e);
    CHECK(st == GMSS_E_ARG, "the map refuses n_i 0: %s", e.msg);
}

int main(void)
{
    test_transform();
    test_static();
    test_one_grid_identity();
    test_map();
    return check_done();
}
