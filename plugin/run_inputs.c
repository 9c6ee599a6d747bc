/* run_inputs.c — reading helpers and the LV side's inputs: composite modes,
 * dummy tables, M0, the reference q_s peaks, and the interface components
 * packed for the core.  Split from run.c: the run's state and the functions
 * these files share are in run_priv.h. */
#include "run_priv.h"

#include "detect.h"
#include "meff.h"

#include "lapack.h"

/* Complex eigenvectors (the reader kept their real parts) are not the
 * normal modes the method needs: GMSS_E_FORMAT naming what and path. */
int run_need_real_modes(const gm_modeset *m, const char *what,
                        const char *path, gm_err *e)
{
    if (!m->complex_part)
        return GMSS_OK;
    return gm_err_set(e, GMSS_E_FORMAT, "%s: %s subcase %d holds complex "
                      "eigenvectors (only their real parts were read); the "
                      "method needs real normal modes (SOL 103)", what, path,
                      (int)m->subcase);
}

/* Read a CSV table (one gm_table) from path. */
int run_read_table(const char *path, const char *what, gm_file *f,
                   gm_err *e)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    int s = gm_csv_read(path, &o, f, e);
    if (s)
        return gm_err_prefix(e, "%s: ", what);
    if (f->nseries != 1 || f->series[0].nrow < 1) {
        gm_file_free(f);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s holds no table rows",
                          what, path);
    }
    return GMSS_OK;
}

int run_col_index(const gm_table *t, const char *name)
{
    for (int32_t j = 0; j < t->ncol; j++)
        if (strcasecmp(t->colname[j], name) == 0)
            return j;
    return -1;
}

int run_need_col(const gm_table *t, const char *path, const char *name,
                 int *out, gm_err *e)
{
    *out = run_col_index(t, name);
    if (*out < 0)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: no column '%s' (columns: %s%s%s ...)", path,
                          name, t->ncol > 0 ? t->colname[0] : "",
                          t->ncol > 1 ? ", " : "",
                          t->ncol > 1 ? t->colname[1] : "");
    return GMSS_OK;
}

const char *const run_comp_names[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};

/* A 6 x 6 rigid-mass table (rows and the last 6 columns T1..R3) into M
 * (column-major). */
int run_read_rigid_mass(const char *path, const char *what, double M[36],
                        gm_err *e)
{
    gm_file tf;
    int s = run_read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    if (t->nrow != 6 || t->ncol < 6)
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: the rigid mass must be 6 rows x 6 columns "
                       "(T1..R3), found %d x %d",
                       path, t->nrow, t->ncol);
    for (int r = 0; !s && r < 6; r++)
        for (int q = 0; q < 6; q++)
            M[r + 6 * q] =
                t->data[(size_t)r * t->ncol + (size_t)(t->ncol - 6 + q)];
    gm_file_free(&tf);
    return s;
}

/* The participation-factor columns m_T1 .. m_R3 of a modal table. */
int run_need_mpf_cols(const gm_table *t, const char *path, int jm[6],
                      gm_err *e)
{
    int s = GMSS_OK;
    for (int i = 0; i < 6 && !s; i++) {
        char nm[8];
        snprintf(nm, sizeof nm, "m_%s", run_comp_names[i]);
        s = run_need_col(t, path, nm, &jm[i], e);
    }
    return s;
}

/* A two-column curve (x strictly increasing, both finite) from the CSV at
 * path, columns xname and yname: *x, *y malloc'd [*n].  x_min: smallest x
 * allowed. */
int run_read_curve(const char *path, const char *what, const char *xname,
                   const char *yname, double x_min, int *n, double **x,
                   double **y, gm_err *e)
{
    gm_file tf;
    *x = *y = NULL;
    *n = 0;
    int s = run_read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jx, jy;
    if ((s = run_need_col(t, path, xname, &jx, e)) ||
        (s = run_need_col(t, path, yname, &jy, e))) {
        gm_file_free(&tf);
        return gm_err_prefix(e, "%s: ", what);
    }
    double *a = gm_calloc_array((size_t)t->nrow, sizeof *a);
    double *b = gm_calloc_array((size_t)t->nrow, sizeof *b);
    if (!a || !b)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int32_t r = 0; !s && r < t->nrow; r++) {
        a[r] = t->data[(size_t)r * t->ncol + jx];
        b[r] = t->data[(size_t)r * t->ncol + jy];
        if (!isfinite(a[r]) || !isfinite(b[r]) || a[r] < x_min ||
            (r && !(a[r] > a[r - 1])))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: %s: row %d: %s = %.9g, %s = %.9g (%s must be "
                           ">= %g and strictly increasing, both finite)",
                           what, path, r + 1, xname, a[r], yname, b[r],
                           xname, x_min);
    }
    if (!s) {
        *n = t->nrow;
        *x = a;
        *y = b;
    } else {
        free(a);
        free(b);
    }
    gm_file_free(&tf);
    return s;
}

/* ---- the interface DOFs (issue 17) ----------------------------------------- */

/* Smallest eigenvalue accepted in an interface mass or boundary stiffness,
 * relative to the largest: a rigid mass and a Craig-Bampton K_bb are
 * positive semi-definite (K_bb has the rigid-body motions as null space,
 * its zero eigenvalues carry rounding of ~1e-15 of the largest); an
 * eigenvalue below -1e-9 of the largest is a matrix of another problem,
 * not rounding. */
#define RUN_PSD_RTOL 1e-9
/* Symmetry of the same matrices: |A_ab - A_ba| over the largest entry. */
#define RUN_SYM_RTOL 1e-9

void run_interface_dofs(run_state *st)
{
    const gm_job *c = st->c;
    st->ni = 0;
    if (c->n_interface_grids > 1) {
        st->ngrid = c->n_interface_grids;
        for (int g = 0; g < c->n_interface_grids; g++)
            for (int q = 0; q < 6; q++)
                if (c->interface_grid_comps[g] & (1u << q) &&
                    st->ni < RUN_MAX_NI) {
                    st->dof_grid[st->ni] = c->interface_grid_ids[g];
                    st->dof_comp[st->ni] = q;
                    st->icomp[st->ni] = st->ni;
                    st->ni++;
                }
        st->n6 = st->ni;
        return;
    }
    st->ngrid = 1;
    st->n6 = 6;
    for (int q = 0; q < 6; q++)
        if (c->interface_components & (1u << q)) {
            st->dof_grid[st->ni] = c->interface_grid;
            st->dof_comp[st->ni] = q;
            st->icomp[st->ni++] = q;
        }
}

double run_iface_mass(const run_state *st, const double *M)
{
    if (st->ngrid == 1)
        return M[0];
    /* a unit T1 translation of every grid (rotations 0) is a rigid motion:
       the mass it moves is 1^T M_T1,T1 1; it needs T1 at every grid */
    int nt1 = 0;
    double m = 0;
    for (int a = 0; a < st->ni; a++) {
        if (st->dof_comp[a] != 0)
            continue;
        nt1++;
        for (int b = 0; b < st->ni; b++)
            if (st->dof_comp[b] == 0)
                m += M[a + st->n6 * b];
    }
    return nt1 == st->ngrid ? m : NAN;
}

const char *run_dof_name(const run_state *st, int a, char *buf, size_t cap)
{
    if (st->ngrid > 1)
        snprintf(buf, cap, "%d_%s", st->dof_grid[a],
                 run_comp_names[st->dof_comp[a]]);
    else
        snprintf(buf, cap, "%s", run_comp_names[st->icomp[a]]);
    return buf;
}

int run_need_iface_mpf_cols(const run_state *st, const gm_table *t,
                            const char *path, int *jm, gm_err *e)
{
    if (st->ngrid == 1)
        return run_need_mpf_cols(t, path, jm, e);
    for (int a = 0; a < st->ni; a++) {
        char nm[48], dn[32];
        snprintf(nm, sizeof nm, "m_%s", run_dof_name(st, a, dn, sizeof dn));
        int s = run_need_col(t, path, nm, &jm[a], e);
        if (s)
            return gm_err_prefix(e, "multi-point interface, participation "
                                 "of DOF %d of %d: ", a + 1, st->ni);
    }
    return GMSS_OK;
}

/* The eigenvalues of the symmetric n x n A (lam ascending): 0 or
 * GMSS_E_NOMEM / GMSS_E_NUMERIC. */
static int sym_eigenvalues(int n, const double *A, double *lam, gm_err *e)
{
    gm_lapack_int nn = n, lwork = -1, info = 0;
    double wq = 0;
    double *W = gm_calloc_array((size_t)n * n, sizeof *W);
    if (!W)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    memcpy(W, A, sizeof *W * (size_t)n * n);
    dsyev_("N", "L", &nn, W, &nn, lam, &wq, &lwork, &info, 1, 1);
    lwork = (gm_lapack_int)wq + 1;
    double *work = gm_calloc_array((size_t)lwork, sizeof *work);
    if (!work) {
        free(W);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    dsyev_("N", "L", &nn, W, &nn, lam, work, &lwork, &info, 1, 1);
    free(W);
    free(work);
    return info ? gm_err_set(e, GMSS_E_NUMERIC, "dsyev info %d", (int)info)
                : GMSS_OK;
}

/* Tolerance of run_check_rigid_mass (symmetry over the largest entry, a
 * negative eigenvalue over the largest): 1e-6, the recovery's own symmetry
 * tolerance (RECOVER_SYM_TOL) and MEFFMASS's (GM_MEFF_SYM_TOL), so a table
 * that passed the recovery before still passes, and float32 sources
 * (RBMASSS, OGPWG, tables printed from them, rounding ~1e-7) with a zero
 * inertia are not refused; a sign error or a matrix of another problem is
 * far beyond it.  (The multi-point tables keep RUN_SYM_RTOL / RUN_PSD_RTOL,
 * as since issue 17.) */
#define RUN_RIGID_MASS_RTOL 1e-6

int run_check_rigid_mass(const char *what, const char *src, int n,
                         const double *M, gm_err *e)
{
    double big = 0;
    for (int k = 0; k < n * n; k++) {
        if (!isfinite(M[k]))
            return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: row %d column %d "
                              "is %g", what, src, k % n + 1, k / n + 1, M[k]);
        big = fmax(big, fabs(M[k]));
    }
    for (int a = 0; a < n; a++) {
        if (M[a + n * a] < 0)
            return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: diagonal %d (%s) = "
                              "%.9g is negative: a rigid mass is positive "
                              "semi-definite", what, src, a + 1,
                              n == 6 ? run_comp_names[a] : "", M[a + n * a]);
        for (int b = 0; b < a; b++)
            if (fabs(M[a + n * b] - M[b + n * a]) > RUN_RIGID_MASS_RTOL * big)
                return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: not symmetric: "
                                  "row %d column %d = %.9g but row %d column "
                                  "%d = %.9g (tolerance %g of the largest "
                                  "entry)", what, src, a + 1, b + 1,
                                  M[a + n * b], b + 1, a + 1, M[b + n * a],
                                  RUN_RIGID_MASS_RTOL);
    }
    double lam[RUN_MAX_NI];
    if (n > RUN_MAX_NI)
        return gm_err_set(e, GMSS_E_ARG, "%s: %d DOFs (at most %d)", what, n,
                          RUN_MAX_NI);
    int s = sym_eigenvalues(n, M, lam, e);
    if (s)
        return gm_err_prefix(e, "%s: %s: ", what, src);
    if (lam[0] < -RUN_RIGID_MASS_RTOL * fmax(fabs(lam[n - 1]), fabs(lam[0])))
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: not positive "
                          "semi-definite: eigenvalue %.9g (largest %.9g)",
                          what, src, lam[0], lam[n - 1]);
    return GMSS_OK;
}

int run_read_iface_matrix(const run_state *st, const char *path,
                          const char *what, double *M, gm_err *e)
{
    if (st->ngrid == 1) {
        /* session 11: checked as the multi-point table is (a T1 mass of
           -1625 used to run without a word) */
        int s = run_read_rigid_mass(path, what, M, e);
        return s ? s : run_check_rigid_mass(what, path, 6, M, e);
    }
    int ni = st->ni;
    gm_file tf;
    int s = run_read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    if (t->nrow != ni || t->ncol < ni)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: a multi-point interface "
                       "of n_i = %d DOFs needs %d rows x %d columns (the "
                       "interface DOFs in interface_grids order), found %d x "
                       "%d", what, path, ni, ni, ni, t->nrow, t->ncol);
    /* the last n_i columns, named GRID_COMP (117_T1) in interface order:
       a table of another component subset or grid order is refused */
    for (int b = 0; !s && b < ni; b++) {
        char dn[32];
        const char *have = t->colname[t->ncol - ni + b];
        if (strcasecmp(have, run_dof_name(st, b, dn, sizeof dn)) != 0)
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: column %d is '%s', "
                           "expected '%s' (interface DOF %d of %d: grid %d "
                           "component %s, interface_grids order)", what, path,
                           (int)(t->ncol - ni + b) + 1, have, dn, b + 1, ni,
                           st->dof_grid[b], run_comp_names[st->dof_comp[b]]);
    }
    double big = 0;
    for (int r = 0; !s && r < ni; r++)
        for (int q = 0; q < ni; q++) {
            double v = t->data[(size_t)r * t->ncol + (size_t)(t->ncol - ni + q)];
            if (!isfinite(v))
                s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: row %d column %d "
                               "is not finite", what, path, r + 1, q + 1);
            M[r + ni * q] = v;
            big = fmax(big, fabs(v));
        }
    gm_file_free(&tf);
    char da[32], db[32];
    for (int a = 0; !s && a < ni; a++)
        for (int b = 0; !s && b < a; b++)
            if (fabs(M[a + ni * b] - M[b + ni * a]) > RUN_SYM_RTOL * big)
                s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: not symmetric: "
                               "(%s, %s) = %.9g but (%s, %s) = %.9g", what,
                               path, run_dof_name(st, a, da, sizeof da),
                               run_dof_name(st, b, db, sizeof db),
                               M[a + ni * b], db, da, M[b + ni * a]);
    double lam[RUN_MAX_NI];
    if (!s && (s = sym_eigenvalues(ni, M, lam, e)))
        return gm_err_prefix(e, "%s: %s: ", what, path);
    if (!s && lam[0] < -RUN_PSD_RTOL * fmax(fabs(lam[ni - 1]), fabs(lam[0])))
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: not positive "
                       "semi-definite: eigenvalue %.9g (largest %.9g)", what,
                       path, lam[0], lam[ni - 1]);
    for (int a = 0; !s && a < ni; a++) /* exactly symmetric for the core */
        for (int b = 0; b < a; b++)
            M[a + ni * b] = M[b + ni * a] =
                0.5 * (M[a + ni * b] + M[b + ni * a]);
    return s;
}

/* ---- inputs ------------------------------------------------------------------ */

int run_load_composite(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_elements = 0;
    o.want_matrices = 0;
    o.subcase = c->composite_subcase;
    o.log = *st->log;
    o.threads = st->threads;
    gm_file f, tf;
    gm_file_init(&tf);
    double *gmass = NULL, *lam = NULL;
    int s = gm_read_any(c->composite_modes, &o, &f, e);
    if (s)
        return gm_err_prefix(e, "composite modes: ");
    const gm_modeset *m = c->composite_subcase
                              ? gm_file_find_set(&f, c->composite_subcase)
                              : (f.nset ? &f.set[0] : NULL);
    if (!m || m->nmode < 1 || !gm_modeset_has_shapes(m)) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "composite modes: %s holds no mode shapes%s",
                       c->composite_modes,
                       c->composite_subcase ? " in that subcase" : "");
        goto done;
    }
    if ((s = run_need_real_modes(m, "composite modes", c->composite_modes, e)))
        goto done;
    int p = gm_modeset_point_index(m, c->interface_grid);
    if (p < 0) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "composite modes: %s has no shape at the interface "
                       "grid %d",
                       c->composite_modes, c->interface_grid);
        goto done;
    }
    /* issue 17: a multi-point interface, the point of every DOF's grid */
    int dof_pt[RUN_MAX_NI];
    for (int a = 0; a < st->ni && st->ngrid > 1; a++) {
        dof_pt[a] = gm_modeset_point_index(m, st->dof_grid[a]);
        if (dof_pt[a] < 0) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "composite modes: %s has no shape at the "
                           "interface grid %d (interface_grids)",
                           c->composite_modes, st->dof_grid[a]);
            goto done;
        }
        st->dof_cd[a] = m->point[dof_pt[a]].cd;
    }
    int C = m->nmode;
    st->C = C;
    st->iface_cd_comp = m->point[p].cd;
    st->phi_ic = gm_calloc_array((size_t)st->n6 * C, sizeof(double));
    st->omega_c = gm_calloc_array((size_t)C, sizeof(double));
    st->xi_c = gm_calloc_array((size_t)C, sizeof(double));
    gmass = gm_calloc_array((size_t)C, sizeof(double));
    lam = gm_calloc_array((size_t)C, sizeof(double));
    if (!st->phi_ic || !st->omega_c || !st->xi_c || !gmass || !lam) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < C; k++) {
        gmass[k] = m->mode[k].genmass;
        lam[k] = m->mode[k].eigenvalue;
        st->xi_c[k] = c->composite_damping;
    }
    /* generalised masses, damping and full-precision eigenvalues from the
       summary table, matched by mode id */
    int have_zeta = 0;
    if (c->composite_table) {
        if ((s = run_read_table(c->composite_table, "composite summary", &tf,
                                e)))
            goto done;
        const gm_table *t = &tf.series[0];
        int jm, jg;
        int jz = run_col_index(t, "zeta");
        int je = run_col_index(t, "eigenvalue");
        if ((s = run_need_col(t, c->composite_table, "mode", &jm, e)) ||
            (s = run_need_col(t, c->composite_table, "genmass", &jg, e)))
            goto done;
        for (int k = 0; k < C; k++) {
            const double *row = NULL;
            for (int32_t r = 0; r < t->nrow && !row; r++)
                if ((int)t->data[(size_t)r * t->ncol + jm] == m->mode[k].id)
                    row = t->data + (size_t)r * t->ncol;
            if (!row) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: no row for composite mode %d",
                               c->composite_table, m->mode[k].id);
                goto done;
            }
            double g = row[jg];
            if (!isnan(gmass[k]) &&
                fabs(gmass[k] - g) > 1e-6 * fmax(1.0, fabs(g))) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "composite mode %d: generalized mass %.9g in "
                               "%s but %.9g in %s",
                               m->mode[k].id, gmass[k], c->composite_modes, g,
                               c->composite_table);
                goto done;
            }
            gmass[k] = g;
            /* the table's eigenvalue (full precision) replaces the mode
               file's printed one when they agree to the printed digits;
               anything else means mismatched files */
            if (je >= 0) {
                double lt = row[je];
                if (fabs(lt - lam[k]) > 1e-6 * fmax(fabs(lt), 1e-6)) {
                    s = gm_err_set(e, GMSS_E_FORMAT,
                                   "composite mode %d: eigenvalue %.9g in %s "
                                   "but %.9g in %s",
                                   m->mode[k].id, lam[k], c->composite_modes,
                                   lt, c->composite_table);
                    goto done;
                }
                lam[k] = lt;
            }
            if (jz >= 0)
                st->xi_c[k] = row[jz];
        }
        have_zeta = jz >= 0;
    }
    if (!have_zeta && !(c->composite_damping >= 0)) {
        s = gm_err_set(e, GMSS_E_ARG,
                       "composite modal damping: neither a zeta column in "
                       "the composite table nor composite_damping is given");
        goto done;
    }
    for (int k = 0; k < C; k++) {
        if (isnan(gmass[k]) || !(gmass[k] > 0)) {
            s = gm_err_set(
                e, GMSS_E_FORMAT,
                "composite mode %d: generalized mass %s (%s carries none; "
                "name a summary table with a genmass column: shapes are "
                "never assumed to be unit-mass)",
                m->mode[k].id, isnan(gmass[k]) ? "missing" : "not positive",
                c->composite_modes);
            goto done;
        }
        double sc = 1.0 / sqrt(gmass[k]);
        double sh[6];
        if (st->ngrid > 1) {
            for (int a = 0; a < st->ni; a++)
                st->phi_ic[a + (size_t)st->n6 * k] =
                    gm_shape_at(m, ((size_t)k * m->npoint +
                                    (size_t)dof_pt[a]) * 6 +
                                       (size_t)st->dof_comp[a]) * sc;
        } else {
            gm_shape_copy(m, ((size_t)k * m->npoint + (size_t)p) * 6, 6, sh);
            for (int i = 0; i < 6; i++)
                st->phi_ic[i + 6 * (size_t)k] = sh[i] * sc;
        }
        st->omega_c[k] = lam[k] > 0 ? sqrt(lam[k]) : 0.0;
        if (st->omega_c[k] < TWO_PI * RUN_RIGID_HZ)
            st->omega_c[k] = 0.0;
    }
    gm_logf(st->log, GMSS_LOG_INFO,
            "composite: %d modes from %s (%s), interface grid%s %d%s", C,
            c->composite_modes, f.format, st->ngrid > 1 ? "s" : "",
            c->interface_grid, st->ngrid > 1 ? " ..." : "");
    run_js_set(st, st->js, "composite_modes", json_integer(C));
    s = run_keep_composite(st, e); /* issue 17 */
done:
    free(lam);
    free(gmass);
    gm_file_free(&tf);
    gm_file_free(&f);
    return s;
}

/* issue 17 item 3: the dummy's table from a NASTRAN modes file (OP2 with
 * LAMA and MEFFMASS, as the spacecraft's, plugin/run_spacecraft.c):
 * omega_d from LAMA, m_di = Gamma_d sqrt(m_d) from MPFACS moved to the
 * interface grid (io/meff.h; J-9 m_di = phi_d^T M phi_R), xi_d from
 * [inputs] dummy_damping, M_ii,d from dummy_rigid_mass, else RBMASSS, else
 * the OGPWG (times wtmass), moved to the interface. */
static int dummy_from_nastran(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    if (c->dummy_damping < 0)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "[inputs] dummy_damping: required with a NASTRAN "
                          "dummy_modes file (%s has no damping; a CSV "
                          "dummy_modes has its zeta column)", c->dummy_modes);
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_matrices = 1;
    o.want_shapes = 0;
    o.want_elements = 0;
    o.log = *st->log;
    gm_file f;
    int s = gm_read_any(c->dummy_modes, &o, &f, e);
    if (s) {
        gm_file_free(&f);
        return gm_err_prefix(e, "dummy modes: ");
    }
    gm_modeset *m = f.nset == 1 ? &f.set[0] : NULL;
    gm_meff mf;
    memset(&mf, 0, sizeof mf);
    double T[36];
    if (!m || m->nmode < 1)
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "dummy modes %s: %d mode sets (one subcase of "
                       "cantilevered modes expected)", c->dummy_modes,
                       (int)f.nset);
    if (!s)
        s = gm_meff_get(&f, c->dummy_modes, m->nmode, &mf, e);
    if (!s && !mf.mpf)
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "dummy modes %s: no MEFFMASS participation factors "
                       "(matrix MPFACS): give the dummy's CSV table "
                       "(mode, freq_hz, eigenvalue, zeta, m_T1 .. m_R3)",
                       c->dummy_modes);
    if (!s)
        s = gm_meff_to_grid(&f, NULL, c->dummy_modes, c->interface_grid, T,
                            st->log, e);
    int Sd = s ? 0 : m->nmode;
    if (!s) {
        st->Sd = Sd;
        st->omega_d = gm_calloc_array((size_t)Sd, sizeof(double));
        st->xi_d = gm_calloc_array((size_t)Sd, sizeof(double));
        st->m_di = gm_calloc_array((size_t)Sd * 6, sizeof(double));
        if (!st->omega_d || !st->xi_d || !st->m_di)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int d = 0; d < Sd && !s; d++) {
        const gm_mode *md = &m->mode[d];
        double fr = md->cycles, g = md->genmass;
        if (!(fr > 0) || isnan(g) || !(g > 0)) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "dummy modes %s: mode %d: frequency %g Hz, "
                           "generalized mass %g (LAMA; cantilevered modes "
                           "need both positive)",
                           c->dummy_modes, md->id, fr, g);
            break;
        }
        st->omega_d[d] = TWO_PI * fr;
        st->xi_d[d] = c->dummy_damping;
        double a[6], b[6];
        for (int i = 0; i < 6; i++)
            a[i] = mf.mpf[i + 6 * d] * sqrt(g);
        gm_meff_move_mpf(T, a, b);
        for (int i = 0; i < 6; i++)
            st->m_di[d + (size_t)Sd * i] = b[i];
    }
    const char *msrc = c->dummy_rigid_mass;
    if (!s && c->dummy_rigid_mass)
        s = run_read_rigid_mass(c->dummy_rigid_mass, "dummy rigid mass",
                                st->M_iid, e);
    else if (!s && mf.have_rbmass) {
        gm_meff_move_mass(T, mf.rbmass, st->M_iid);
        msrc = "MEFFMASS RBMASSS";
    } else if (!s && f.gpwg.present) {
        double Mo[36], wt = 1;
        s = run_wtmass(st, &f, c->dummy_modes, &wt, e);
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++)
                Mo[i + 6 * j] = f.gpwg.mo[6 * i + j] * wt;
        if (!s)
            gm_meff_move_mass(T, Mo, st->M_iid);
        msrc = "OGPWG";
    } else if (!s)
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "the dummy's rigid mass M_ii,d: no dummy_rigid_mass "
                       "and %s has neither a MEFFMASS rigid mass (RBMASSS) "
                       "nor an OGPWG", c->dummy_modes);
    /* session 11: whichever source, a rigid mass (a T1 mass of -1625 in
       dummy_rigid_mass changed the bounds without a word) */
    if (!s)
        s = run_check_rigid_mass("the dummy's rigid mass M_ii,d", msrc,
                                 6, st->M_iid, e);
    if (!s)
        gm_logf(st->log, GMSS_LOG_INFO,
                "dummy from %s: %d cantilevered modes (LAMA %.4g .. %.4g "
                "Hz), m_di from MEFFMASS MPFACS, damping %g, rigid mass "
                "%.9g from %s", c->dummy_modes, Sd, st->omega_d[0] / TWO_PI,
                st->omega_d[Sd - 1] / TWO_PI, c->dummy_damping, st->M_iid[0],
                msrc);
    gm_meff_free(&mf);
    gm_file_free(&f);
    if (s)
        return s;
    run_js_set(st, st->js, "dummy_modes", json_integer(Sd));
    run_js_set(st, st->js, "dummy_mass", run_js_num("%.9g", st->M_iid[0]));
    run_js_set(st, st->js, "dummy_tables",
               run_js_str(msrc == c->dummy_rigid_mass ? "MEFFMASS MPFACS + table"
                                                      : msrc));
    return GMSS_OK;
}

int run_load_dummy(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    const char *fmt = NULL;
    gm_err de;
    gm_err_clear(&de);
    if (gm_detect_format(c->dummy_modes, &fmt, &de) == GMSS_OK && fmt &&
        strcmp(fmt, "csv") != 0) {
        if (st->ngrid > 1) /* issue 17 */
            return gm_err_set(e, GMSS_E_ARG, "dummy modes: %s is a %s file: "
                              "a multi-point interface takes the dummy as a "
                              "CSV table with m_GRID_COMP columns "
                              "(doc/job-file.md, Multi-point interfaces)",
                              c->dummy_modes, fmt);
        return dummy_from_nastran(st, e);
    }
    if (c->dummy_damping >= 0)
        return gm_err_set(e, GMSS_E_ARG,
                          "[inputs] dummy_damping: applies to a NASTRAN "
                          "dummy_modes file; the CSV %s has its zeta column",
                          c->dummy_modes);
    if (!c->dummy_rigid_mass)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "[inputs] dummy_rigid_mass: required with the CSV "
                          "dummy_modes %s (a NASTRAN dummy_modes file can "
                          "give it: MEFFMASS RBMASSS or OGPWG)",
                          c->dummy_modes);
    gm_file tf;
    int s = run_read_table(c->dummy_modes, "dummy modes", &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jf, jz, jm[RUN_MAX_NI];
    s = run_need_col(t, c->dummy_modes, "freq_hz", &jf, e);
    if (!s)
        s = run_need_col(t, c->dummy_modes, "zeta", &jz, e);
    if (!s)
        s = run_need_iface_mpf_cols(st, t, c->dummy_modes, jm, e);
    if (s) {
        gm_file_free(&tf);
        return s;
    }
    int Sd = t->nrow;
    st->Sd = Sd;
    st->omega_d = gm_calloc_array((size_t)Sd, sizeof(double));
    st->xi_d = gm_calloc_array((size_t)Sd, sizeof(double));
    st->m_di = gm_calloc_array((size_t)Sd * st->n6, sizeof(double));
    if (!st->omega_d || !st->xi_d || !st->m_di) {
        gm_file_free(&tf);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int d = 0; d < Sd; d++) {
        const double *row = t->data + (size_t)d * t->ncol;
        if (!(row[jf] > 0)) {
            gm_file_free(&tf);
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: row %d: dummy frequency %g Hz must be "
                              "positive (cantilevered modes)",
                              c->dummy_modes, d + 1, row[jf]);
        }
        st->omega_d[d] = TWO_PI * row[jf];
        st->xi_d[d] = row[jz];
        for (int i = 0; i < st->n6; i++)
            st->m_di[d + (size_t)Sd * i] = row[jm[i]];
    }
    gm_file_free(&tf);

    s = run_read_iface_matrix(st, c->dummy_rigid_mass, "dummy rigid mass",
                              st->M_iid, e);
    if (s)
        return s;
    if (st->ngrid > 1) { /* issue 17 */
        st->K_bbd = gm_calloc_array((size_t)st->ni * st->ni, sizeof(double));
        if (!st->K_bbd)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        if ((s = run_read_iface_matrix(st, c->dummy_boundary_stiffness,
                                       "dummy boundary stiffness", st->K_bbd,
                                       e)))
            return s;
    }
    gm_logf(st->log, GMSS_LOG_INFO,
            "dummy: %d cantilevered modes, rigid mass %.6g", Sd,
            run_iface_mass(st, st->M_iid));
    run_js_set(st, st->js, "dummy_modes", json_integer(Sd));
    run_js_set(st, st->js, "dummy_mass",
               run_js_num("%.9g", run_iface_mass(st, st->M_iid)));
    return GMSS_OK;
}


/* [recovery] m0 = FILE: an n_i x n_i rigid mass (layout of
 * dummy_rigid_mass), symmetric and with a non-negative diagonal. */
int run_load_m0(run_state *st, gm_err *e)
{
    const char *path = st->c->m0_path;
    /* issue 17, several grids: n_i x n_i, columns GRID_COMP, symmetric and
       positive semi-definite (run_read_iface_matrix, the check of the
       other interface tables); the LV modes carry no boundary stiffness
       with it (K0 = 0, run_pack_interface) */
    if (st->ngrid > 1)
        return run_read_iface_matrix(st, path, "[recovery] m0", st->M0, e);
    int s = run_read_rigid_mass(path, "[recovery] m0", st->M0, e);
    if (s)
        return s;
    double big = 0;
    for (int k = 0; k < 36; k++) {
        if (!isfinite(st->M0[k]))
            return gm_err_set(e, GMSS_E_FORMAT,
                              "[recovery] m0: %s: row %d column %d is not "
                              "finite",
                              path, k % 6 + 1, k / 6 + 1);
        big = fmax(big, fabs(st->M0[k]));
    }
    for (int i = 0; i < 6; i++) {
        if (st->M0[i + 6 * i] < 0)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "[recovery] m0: %s: diagonal %s = %.9g is "
                              "negative",
                              path, run_comp_names[i], st->M0[i + 6 * i]);
        for (int j = 0; j < i; j++)
            if (fabs(st->M0[i + 6 * j] - st->M0[j + 6 * i]) > 1e-9 * big)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "[recovery] m0: %s: not symmetric: (%s, %s) "
                                  "= %.9g but (%s, %s) = %.9g",
                                  path, run_comp_names[i], run_comp_names[j],
                                  st->M0[i + 6 * j], run_comp_names[j],
                                  run_comp_names[i], st->M0[j + 6 * i]);
    }
    gm_logf(st->log, GMSS_LOG_INFO, "M0 from %s: mass %.6g", path, st->M0[0]);
    return GMSS_OK;
}

/* ---- the interface components ---------------------------------------------- */

/* Effective-mass fraction m_di^2 / M_ii,d(i,i) below which a dummy mode
 * counts as not coupled to the chosen interface components. */
#define RUN_DUMMY_UNCOUPLED 1e-12

/* ni x ni block of the chosen components of a 6 x 6 matrix. */
static void pack_sq(const run_state *st, const double *A, double *out)
{
    for (int a = 0; a < st->ni; a++)
        for (int b = 0; b < st->ni; b++)
            out[a + st->ni * b] = A[st->icomp[a] + st->n6 * st->icomp[b]];
}

/* n x ni columns of the chosen components of an n x 6 matrix (malloc'd). */
static double *pack_cols(const run_state *st, const double *A, size_t n)
{
    double *out = gm_calloc_array(n * (size_t)st->ni + 1, sizeof *out);
    for (int a = 0; out && a < st->ni; a++)
        memcpy(out + n * (size_t)a, A + n * (size_t)st->icomp[a],
               n * sizeof *out);
    return out;
}

/* ni x n rows of the chosen components of a 6 x n matrix (malloc'd). */
static double *pack_rows(const run_state *st, const double *A, size_t n)
{
    double *out = gm_calloc_array(n * (size_t)st->ni + 1, sizeof *out);
    for (size_t c = 0; out && c < n; c++)
        for (int a = 0; a < st->ni; a++)
            out[(size_t)a + (size_t)st->ni * c] =
                A[st->icomp[a] + (size_t)st->n6 * c];
    return out;
}

/* interface_components other than 123456: the dummy modes without
 * participation in the chosen components (effective-mass fraction below
 * RUN_DUMMY_UNCOUPLED in each of them: modes of the decoupled directions)
 * are left out of the recovery — in the Appendix C pencil each would be a
 * root at exactly omega_d with the eigenvector of q'_d alone (g = -1), a
 * known spurious root that the classification would pair with, and so
 * remove, a true LV root.  Then the chosen components of every interface
 * quantity into the *_i copies. */
int run_pack_interface(run_state *st, int with_sc, gm_err *e)
{
    int ni = st->ni;
    if (st->ngrid == 1 && ni < 6) {
        int keep = 0;
        for (int d = 0; d < st->Sd; d++) {
            double fmax_ = 0;
            for (int a = 0; a < ni; a++) {
                int i = st->icomp[a];
                double mi = st->m_di[d + (size_t)st->Sd * i];
                double Mii = st->M_iid[i + 6 * i];
                fmax_ = fmax(fmax_, Mii > 0 ? mi * mi / Mii
                                            : (mi != 0 ? INFINITY : 0));
            }
            if (fmax_ < RUN_DUMMY_UNCOUPLED) {
                gm_logf(st->log, GMSS_LOG_NOTICE,
                        "dummy mode %d (%.6g Hz) has no participation in "
                        "the interface components (largest effective-mass "
                        "fraction %.3g): left out of the recovery",
                        d + 1, st->omega_d[d] / TWO_PI, fmax_);
                continue;
            }
            st->omega_d[keep] = st->omega_d[d];
            st->xi_d[keep] = st->xi_d[d];
            for (int i = 0; i < 6; i++)
                st->m_di[keep + (size_t)st->Sd * i] =
                    st->m_di[d + (size_t)st->Sd * i];
            keep++;
        }
        if (keep < st->Sd) {
            /* compact the columns to the new leading dimension */
            for (int i = 1; i < 6; i++)
                memmove(st->m_di + (size_t)keep * i,
                        st->m_di + (size_t)st->Sd * i,
                        (size_t)keep * sizeof *st->m_di);
            run_js_set(st, st->js, "dummy_modes_uncoupled",
                       json_integer(st->Sd - keep));
            st->Sd = keep;
        }
    }
    st->phi_ic_i = pack_rows(st, st->phi_ic, (size_t)st->C);
    st->m_di_i = pack_cols(st, st->m_di, (size_t)st->Sd);
    if (!st->phi_ic_i || !st->m_di_i)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    pack_sq(st, st->M_iid, st->M_iid_i);
    pack_sq(st, st->M0, st->M0_i);
    /* issue 17: the boundary stiffness the recovered LV modes carry, with
       their M0 (doc/recovery.md "Multi-point interfaces") */
    st->K0 = st->c->m0 == JOB_M0_DUMMY        ? st->K_bbd
             : st->c->m0 == JOB_M0_SPACECRAFT ? st->K_bbs
                                              : NULL;
    if (with_sc) {
        pack_sq(st, st->M_ii, st->M_ii_i);
        if (st->c->m0 == JOB_M0_SPACECRAFT)
            memcpy(st->M0_i, st->M_ii_i, sizeof st->M0_i);
        st->m_si_i = pack_cols(st, st->m_si, (size_t)st->S);
        if (!st->m_si_i)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        if (st->phi_R_pt) {
            size_t np = (size_t)st->scm->npoint;
            st->phi_R_i = gm_calloc_array(np * 6 * (size_t)ni, sizeof(double));
            if (!st->phi_R_i)
                return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            /* issue 17: several grids hold [point][6][n_i] already */
            for (size_t pk = 0; pk < np * 6; pk++)
                for (int a = 0; a < ni; a++)
                    st->phi_R_i[pk * (size_t)ni + (size_t)a] =
                        st->ngrid > 1 ? st->phi_R_pt[pk * (size_t)ni + (size_t)a]
                                      : st->phi_R_pt[pk * 6 + (size_t)st->icomp[a]];
        }
    }
    return GMSS_OK;
}

int run_load_ref_qs(run_state *st, gm_err *e)
{
    gm_file tf;
    int s = run_read_table(st->refs->qs_peaks, "reference q_s peaks", &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jm, jp;
    s = run_need_col(t, st->refs->qs_peaks, "mode", &jm, e);
    if (!s)
        s = run_need_col(t, st->refs->qs_peaks, "peak_abs_q", &jp, e);
    if (!s) {
        st->ref_qs = gm_calloc_array((size_t)st->S, sizeof(double));
        if (!st->ref_qs)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int k = 0; !s && k < st->S; k++)
        for (int32_t r = 0; r < t->nrow; r++)
            if ((int)t->data[(size_t)r * t->ncol + jm] == st->scm->mode[k].id)
                st->ref_qs[k] = t->data[(size_t)r * t->ncol + jp];
    gm_file_free(&tf);
    return s;
}

/* [inputs] composite_keep_modes / composite_keep_below_hz (issue 17): keep
 * the lowest N composite modes by frequency, or those below a frequency,
 * in file order; the histories keep the same rows (load_history). */
int run_keep_composite(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    int C = st->C, n = 0;
    if (!c->composite_keep_modes && !(c->composite_keep_below_hz > 0))
        return GMSS_OK;
    int32_t *keep = gm_calloc_array((size_t)C, sizeof(int32_t));
    if (!keep)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int k = 0; k < C; k++) {
        int in;
        if (c->composite_keep_modes) {
            int below = 0; /* modes strictly lower, ties by file order */
            for (int j = 0; j < C; j++)
                below += st->omega_c[j] < st->omega_c[k] ||
                         (st->omega_c[j] == st->omega_c[k] && j < k);
            in = below < c->composite_keep_modes;
        } else
            in = st->omega_c[k] / TWO_PI < c->composite_keep_below_hz;
        if (in)
            keep[n++] = k;
    }
    if (n == 0) {
        free(keep);
        return gm_err_set(e, GMSS_E_ARG, "[inputs] composite_keep_below_hz "
                          "= %.6g Hz keeps none of the %d composite modes "
                          "(the lowest is %.6g Hz)", c->composite_keep_below_hz,
                          C, st->omega_c[0] / TWO_PI);
    }
    if (n == C) {
        gm_logf(st->log, GMSS_LOG_INFO, "composite: all %d modes kept", C);
        free(keep);
        return GMSS_OK;
    }
    for (int i = 0; i < n; i++) {
        int k = keep[i];
        memmove(st->phi_ic + (size_t)st->n6 * i,
                st->phi_ic + (size_t)st->n6 * k,
                (size_t)st->n6 * sizeof(double));
        st->omega_c[i] = st->omega_c[k];
        st->xi_c[i] = st->xi_c[k];
    }
    st->C_file = C;
    st->C = n;
    st->keep_c = keep;
    gm_logf(st->log, GMSS_LOG_INFO, "composite: %d of %d modes kept (%s), up "
            "to %.6g Hz; the histories keep the same rows", n, C,
            c->composite_keep_modes ? "composite_keep_modes"
                                    : "composite_keep_below_hz",
            st->omega_c[n - 1] / TWO_PI);
    run_js_set(st, st->js, "composite_modes_kept", json_integer(n));
    return GMSS_OK;
}
