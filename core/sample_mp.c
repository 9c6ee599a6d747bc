/* sample_mp.c — the physical 4-grid model of a multi-point interface;
 * see sample_mp.h.  (Moved from tests/test_multipoint.c, unchanged in
 * substance, so that the job fixture and the core test share one model.) */
#include "sample_mp.h"

#include "recover.h"
#include "scmodal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int gm_mp_frame_init(gm_mp_frame *f, int nn, gm_err *e)
{
    memset(f, 0, sizeof *f);
    if (nn < 1 || nn > GM_MP_MAXN)
        return gm_err_set(e, GMSS_E_ARG, "sample_mp: %d nodes (1..%d)", nn,
                          GM_MP_MAXN);
    f->nn = nn;
    f->n = 6 * nn;
    f->K = calloc((size_t)f->n * f->n, sizeof *f->K);
    f->M = calloc((size_t)f->n * f->n, sizeof *f->M);
    if (!f->K || !f->M)
        return gm_err_set(e, GMSS_E_NOMEM, "sample_mp: out of memory");
    return GMSS_OK;
}

void gm_mp_frame_free(gm_mp_frame *f)
{
    free(f->K);
    free(f->M);
    memset(f, 0, sizeof *f);
}

/* Beam a-b: local stiffness (x along the beam; EIy = EIz, so any pair of
 * transverse axes), rotated to the global axes, and the lumped mass. */
void gm_mp_rod_forces(const gm_mp_frame *f, const double *u, double *out)
{
    for (int k = 0; k < f->nel; k++) {
        int a = f->el_a[k], b = f->el_b[k];
        double d[3], L = 0, du = 0, dt = 0;
        for (int c = 0; c < 3; c++) {
            d[c] = f->xyz[b][c] - f->xyz[a][c];
            L += d[c] * d[c];
        }
        L = sqrt(L);
        for (int c = 0; c < 3; c++) {
            du += (u[6 * b + c] - u[6 * a + c]) * d[c] / L;
            dt += (u[6 * b + 3 + c] - u[6 * a + 3 + c]) * d[c] / L;
        }
        out[2 * k] = f->el_s[k].EA / L * du;
        out[2 * k + 1] = f->el_s[k].GJ / L * dt;
    }
}

void gm_mp_frame_beam(gm_mp_frame *f, int a, int b, gm_mp_section s)
{
    if (f->nel < GM_MP_MAXEL) {
        f->el_a[f->nel] = a;
        f->el_b[f->nel] = b;
        f->el_s[f->nel] = s;
        f->nel++;
    }
    double d[3], L = 0;
    for (int k = 0; k < 3; k++) {
        d[k] = f->xyz[b][k] - f->xyz[a][k];
        L += d[k] * d[k];
    }
    L = sqrt(L);
    double ex[3] = {d[0] / L, d[1] / L, d[2] / L}, v[3] = {0, 0, 1};
    if (fabs(ex[2]) > 0.9)
        v[0] = 1, v[2] = 0;
    double vx = v[0] * ex[0] + v[1] * ex[1] + v[2] * ex[2], ey[3], ez[3];
    for (int k = 0; k < 3; k++)
        ey[k] = v[k] - vx * ex[k];
    double ny = sqrt(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
    for (int k = 0; k < 3; k++)
        ey[k] /= ny;
    ez[0] = ex[1] * ey[2] - ex[2] * ey[1];
    ez[1] = ex[2] * ey[0] - ex[0] * ey[2];
    ez[2] = ex[0] * ey[1] - ex[1] * ey[0];
    double k[12][12] = {{0}};
    double ka = s.EA / L, kt = s.GJ / L, EI = s.EI;
    double b1 = 12 * EI / (L * L * L), b2 = 6 * EI / (L * L), b3 = 4 * EI / L,
           b4 = 2 * EI / L;
    k[0][0] = k[6][6] = ka, k[0][6] = -ka;
    k[3][3] = k[9][9] = kt, k[3][9] = -kt;
    /* x-y plane: uy (1, 7), rz (5, 11) */
    k[1][1] = k[7][7] = b1, k[1][7] = -b1;
    k[1][5] = k[1][11] = b2, k[5][7] = k[7][11] = -b2;
    k[5][5] = k[11][11] = b3, k[5][11] = b4;
    /* x-z plane: uz (2, 8), ry (4, 10) */
    k[2][2] = k[8][8] = b1, k[2][8] = -b1;
    k[2][4] = k[2][10] = -b2, k[4][8] = k[8][10] = b2;
    k[4][4] = k[10][10] = b3, k[4][10] = b4;
    for (int i = 0; i < 12; i++)
        for (int j = 0; j < i; j++)
            k[i][j] = k[j][i];
    /* T: local = R global per 3-block, rows of R = ex, ey, ez */
    double R[3][3];
    for (int c = 0; c < 3; c++)
        R[0][c] = ex[c], R[1][c] = ey[c], R[2][c] = ez[c];
    double T[12][12] = {{0}}, kg[12][12];
    for (int blk = 0; blk < 4; blk++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                T[3 * blk + r][3 * blk + c] = R[r][c];
    double kT[12][12];
    for (int i = 0; i < 12; i++)
        for (int j = 0; j < 12; j++) {
            double t = 0;
            for (int m = 0; m < 12; m++)
                t += k[i][m] * T[m][j];
            kT[i][j] = t;
        }
    for (int i = 0; i < 12; i++)
        for (int j = 0; j < 12; j++) {
            double t = 0;
            for (int m = 0; m < 12; m++)
                t += T[m][i] * kT[m][j];
            kg[i][j] = t;
        }
    int dof[12];
    for (int c = 0; c < 6; c++)
        dof[c] = 6 * a + c, dof[6 + c] = 6 * b + c;
    size_t n = (size_t)f->n;
    for (int i = 0; i < 12; i++)
        for (int j = 0; j < 12; j++)
            f->K[dof[i] + n * dof[j]] += kg[i][j];
    double m = s.rhoA * L;
    for (int e = 0; e < 2; e++)
        for (int c = 0; c < 6; c++) {
            int q = (e ? b : a) * 6 + c;
            f->M[q + n * q] += c < 3 ? m / 2 : m * L * L / 24;
        }
}

void gm_mp_frame_mass(gm_mp_frame *f, int node, double m, double J)
{
    size_t n = (size_t)f->n;
    for (int c = 0; c < 6; c++) {
        int q = 6 * node + c;
        f->M[q + n * q] += c < 3 ? m : J;
    }
}

/* LV tower: node(c, k) = 4 k + c, corners c = 0..3 at (+a,+b) (-a,+b)
 * (-a,-b) (+a,-b), levels k = 0..4 at z = 2 k.  Top corners 16..19. */
#define LV_A 1.0
#define LV_B 0.7

int gm_mp_build_lv(gm_mp_frame *f, gm_err *e)
{
    static const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
    int s = gm_mp_frame_init(f, 20, e);
    if (s)
        return s;
    for (int k = 0; k < 5; k++)
        for (int c = 0; c < 4; c++) {
            f->xyz[4 * k + c][0] = sx[c] * LV_A;
            f->xyz[4 * k + c][1] = sy[c] * LV_B;
            f->xyz[4 * k + c][2] = 2.0 * k;
        }
    gm_mp_section col = {2e9, 5e6, 4e6, 200}, heavy = {2e9, 5e6, 4e6, 260},
                  ring = {8e8, 2e6, 1.6e6, 80}, diag = {5e8, 1e6, 8e5, 50};
    for (int k = 0; k < 5; k++)
        for (int c = 0; c < 4; c++) {
            int p = 4 * k + c, q = 4 * k + (c + 1) % 4;
            gm_mp_frame_beam(f, p, q, ring);
            if (k < 4) {
                gm_mp_frame_beam(f, p, p + 4, c == 0 ? heavy : col);
                gm_mp_frame_beam(f, p, q + 4, diag);
            }
        }
    return GMSS_OK;
}

/* Spacecraft on the 4 top corners: nodes 0..3 the interface grids, 4..7
 * the deck, 8 the top. */
int gm_mp_build_sc(gm_mp_frame *f, double ks, double ms, double mt,
                   gm_err *e)
{
    static const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
    int s = gm_mp_frame_init(f, 9, e);
    if (s)
        return s;
    for (int c = 0; c < 4; c++) {
        f->xyz[c][0] = sx[c] * LV_A;
        f->xyz[c][1] = sy[c] * LV_B;
        f->xyz[c][2] = 8.0;
        f->xyz[4 + c][0] = 0.6 * sx[c] * LV_A;
        f->xyz[4 + c][1] = 0.6 * sy[c] * LV_B;
        f->xyz[4 + c][2] = 9.2;
    }
    f->xyz[8][0] = 0.15, f->xyz[8][1] = 0.10, f->xyz[8][2] = 10.5;
    gm_mp_section leg = {ks * 5e8, ks * 1e6, ks * 8e5, ms * 50},
                  deck = {ks * 4e8, ks * 8e5, ks * 6e5, ms * 40},
                  strut = {ks * 3e8, ks * 6e5, ks * 5e5, ms * 30};
    for (int c = 0; c < 4; c++) {
        gm_mp_frame_beam(f, c, 4 + c, leg);
        gm_mp_frame_beam(f, c, 4 + (c + 1) % 4, leg);
        gm_mp_frame_beam(f, 4 + c, 4 + (c + 1) % 4, deck);
        gm_mp_frame_beam(f, 4 + c, 8, strut);
    }
    gm_mp_frame_mass(f, 8, mt, 0.05 * mt);
    return GMSS_OK;
}

void gm_mp_iset_fill(gm_mp_iset *s)
{
    s->ni = 0;
    for (int g = 0; g < GM_MP_NGRID; g++)
        for (int q = 0; q < 6; q++)
            if (s->comps[g] & (1 << q)) {
                s->lv_dof[s->ni] = 6 * GM_MP_LV_TOP(g) + q;
                s->sc_dof[s->ni] = 6 * g + q;
                s->ni++;
            }
}

int gm_mp_couple(const gm_mp_frame *lv, const gm_mp_frame *sc,
                 const gm_mp_iset *is, double **Kc, double **Mc, int *map)
{
    int n = lv->n;
    for (int j = 0; j < sc->n; j++) {
        map[j] = -1;
        for (int a = 0; a < is->ni; a++)
            if (is->sc_dof[a] == j)
                map[j] = is->lv_dof[a];
        if (map[j] < 0)
            map[j] = n++;
    }
    *Kc = calloc((size_t)n * n, sizeof **Kc);
    *Mc = calloc((size_t)n * n, sizeof **Mc);
    if (!*Kc || !*Mc) {
        free(*Kc);
        free(*Mc);
        *Kc = *Mc = NULL;
        return -1;
    }
    for (int j = 0; j < lv->n; j++)
        for (int i = 0; i < lv->n; i++) {
            (*Kc)[i + (size_t)n * j] = lv->K[i + (size_t)lv->n * j];
            (*Mc)[i + (size_t)n * j] = lv->M[i + (size_t)lv->n * j];
        }
    for (int j = 0; j < sc->n; j++)
        for (int i = 0; i < sc->n; i++) {
            (*Kc)[map[i] + (size_t)n * map[j]] += sc->K[i + (size_t)sc->n * j];
            (*Mc)[map[i] + (size_t)n * map[j]] += sc->M[i + (size_t)sc->n * j];
        }
    return n;
}

int gm_mp_cantilever(const gm_mp_frame *sc, const gm_mp_iset *is,
                     gm_cantilever *ct, gm_err *e)
{
    gm_stick s = {.dim = 3, .ndn = 6, .nnode = sc->nn, .ndof = sc->n,
                  .K = sc->K, .M = sc->M};
    return stick_cantilever(&s, is->ni, is->sc_dof, sc->n - is->ni, ct, e);
}

void gm_mp_boundary_stiffness(const gm_mp_frame *sc, const gm_mp_iset *is,
                              const gm_cantilever *ct, double *Kbb)
{
    int ni = is->ni, no = ct->no;
    size_t n = (size_t)sc->n;
    for (int b = 0; b < ni; b++)
        for (int a = 0; a < ni; a++) {
            double s = sc->K[is->sc_dof[a] + n * is->sc_dof[b]];
            for (int o = 0; o < no; o++)
                s += sc->K[is->sc_dof[a] + n * ct->idof_o[o]] *
                     ct->phi_R[o + (size_t)no * b];
            Kbb[a + ni * b] = s;
        }
    for (int b = 0; b < ni; b++) /* symmetric to rounding: make it exact */
        for (int a = 0; a < b; a++)
            Kbb[a + ni * b] = Kbb[b + ni * a] =
                0.5 * (Kbb[a + ni * b] + Kbb[b + ni * a]);
}

void gm_mp_base_force(double t, int n, double *f)
{
    memset(f, 0, sizeof(double) * (size_t)n);
    double ramp = 4e5 * fmin(t / 0.03, 1.0), z = (t - 0.05) / 0.008;
    for (int c = 0; c < 4; c++)
        f[6 * c + 2] = ramp * (1 + 0.1 * c);
    f[0] = 3e4 * exp(-0.5 * z * z);
    f[1] = -2e4 * exp(-0.5 * z * z);
}

int gm_mp_physical_resultant(const gm_mp_frame *lv, const gm_mp_frame *sc,
                             const gm_mp_iset *is, int nt, double dt,
                             int ref_node, double pr[6], gm_err *e)
{
    double *Kp = NULL, *Mp = NULL;
    int maps[6 * GM_MP_MAXN];
    int np = gm_mp_couple(lv, sc, is, &Kp, &Mp, maps), n = lv->n, ns = sc->n;
    if (np < 0)
        return gm_err_set(e, GMSS_E_NOMEM, "multi-point physical model: no "
                          "memory");
    double *lp = malloc(sizeof(double) * np);
    double *pp = malloc(sizeof(double) * (size_t)np * np);
    double *usc = calloc((size_t)ns * nt, sizeof *usc);
    double *f = malloc(sizeof(double) * np), *fm = malloc(sizeof(double) * nt),
           *am = malloc(sizeof(double) * nt);
    double *W = malloc(sizeof(double) * 6 * (size_t)ns),
           *T = malloc(sizeof(double) * 6 * (size_t)ns);
    int rc = 0;
    if (!lp || !pp || !usc || !f || !fm || !am || !W || !T) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "multi-point physical model: no "
                        "memory");
        goto out;
    }
    rc = stick_eigen(np, Kp, Mp, lp, pp, e);
    /* every mode of the undamped coupled model, exact for the piecewise
       linear base force; the spacecraft DOFs' accelerations */
    for (int m = 0; !rc && m < np; m++) {
        double w = sqrt(fmax(lp[m], 0));
        if (w < GM_RECOVER_RIGID_OMEGA)
            w = 0;
        for (int k = 0; k < nt; k++) {
            gm_mp_base_force(k * dt, np, f);
            double s = 0;
            for (int j = 0; j < n; j++)
                s += pp[j + (size_t)np * m] * f[j];
            fm[k] = s;
        }
        rc = recover_sdof_ramp(w, 0, dt, nt, fm, 0, 0, NULL, NULL, am, e);
        for (int k = 0; !rc && k < nt; k++)
            for (int d = 0; d < ns; d++)
                usc[d + (size_t)ns * k] += pp[maps[d] + (size_t)np * m] * am[k];
    }
    /* the resultant = the spacecraft's momentum rate T^T M u'' about the
       reference node (T the rigid-body map of every spacecraft DOF) */
    static const int32_t all6[6] = {1, 2, 3, 4, 5, 6};
    for (int d = 0; !rc && d < ns; d++) {
        double G[36];
        rc = scm_rigid_point(sc->xyz[d / 6], sc->xyz[ref_node], 6, all6, G, e);
        for (int j = 0; j < 6; j++)
            T[d + (size_t)ns * j] = G[(d % 6) * 6 + j];
    }
    for (int j = 0; !rc && j < 6; j++)
        for (int d = 0; d < ns; d++) {
            double v = 0;
            for (int d2 = 0; d2 < ns; d2++)
                v += T[d2 + (size_t)ns * j] * sc->M[d2 + (size_t)ns * d];
            W[j + 6 * (size_t)d] = v;
        }
    for (int j = 0; j < 6; j++)
        pr[j] = 0;
    for (int k = 0; !rc && k < nt; k++)
        for (int j = 0; j < 6; j++) {
            double v = 0;
            for (int d = 0; d < ns; d++)
                v += W[j + 6 * (size_t)d] * usc[d + (size_t)ns * k];
            pr[j] = fmax(pr[j], fabs(v));
        }
out:
    free(Kp);
    free(Mp);
    free(lp);
    free(pp);
    free(usc);
    free(f);
    free(fm);
    free(am);
    free(W);
    free(T);
    return rc;
}
