/* meff.c — MEFFMASS matrices into participation factors (io/meff.h). */
#include "meff.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

void gm_meff_free(gm_meff *m)
{
    if (!m)
        return;
    free(m->mpf);
    free(m->eff);
    memset(m, 0, sizeof *m);
}

static const gm_matrix *meff_find(const gm_file *f, const char *name)
{
    for (int32_t k = 0; k < f->nmatrix; k++)
        if (strcmp(f->matrix[k].name, name) == 0)
            return &f->matrix[k];
    return NULL;
}

/* a (nrow x ncol CSC) into dense column-major d */
static void meff_dense(const gm_matrix *a, double *d)
{
    memset(d, 0, sizeof *d * (size_t)a->nrow * (size_t)a->ncol);
    for (int32_t j = 0; j < a->ncol; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++)
            d[a->rowind[p] + (size_t)a->nrow * j] = a->val[p];
}

static int meff_6xn(const gm_matrix *a, const char *path, int32_t nmode,
                    const char *what, double **out, gm_err *e)
{
    if (a->nrow != 6 || a->ncol != nmode)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: matrix %s (MEFFMASS %s) is %d x %d; expected "
                          "6 x %d (T1..R3 x the file's %d modes)",
                          path, a->name, what, (int)a->nrow, (int)a->ncol,
                          (int)nmode, (int)nmode);
    *out = gm_calloc_array((size_t)6 * (size_t)nmode, sizeof(double));
    if (!*out)
        return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory", path);
    meff_dense(a, *out);
    return GMSS_OK;
}

int gm_meff_get(const gm_file *f, const char *path, int32_t nmode,
                gm_meff *out, gm_err *e)
{
    memset(out, 0, sizeof *out);
    out->nmode = nmode;
    const gm_matrix *mp = meff_find(f, "MPFACS");
    const gm_matrix *me = meff_find(f, "MEFMASS");
    const gm_matrix *rb = meff_find(f, "RBMASSS");
    int s = GMSS_OK;
    if (mp)
        s = meff_6xn(mp, path, nmode, "participation factors", &out->mpf, e);
    if (!s && me)
        s = meff_6xn(me, path, nmode, "effective masses", &out->eff, e);
    if (!s && rb) {
        if (rb->nrow != 6 || rb->ncol != 6)
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: matrix RBMASSS (MEFFMASS rigid-body mass) is "
                           "%d x %d; expected 6 x 6", path, (int)rb->nrow,
                           (int)rb->ncol);
        else {
            meff_dense(rb, out->rbmass);
            double big = 0;
            for (int k = 0; k < 36; k++)
                big = fmax(big, fabs(out->rbmass[k]));
            for (int i = 0; i < 6 && !s; i++)
                for (int j = 0; j < i && !s; j++) {
                    double a = out->rbmass[i + 6 * j];
                    double b = out->rbmass[j + 6 * i];
                    if (fabs(a - b) > GM_MEFF_SYM_TOL * big)
                        s = gm_err_set(e, GMSS_E_FORMAT,
                                       "%s: matrix RBMASSS is not symmetric: "
                                       "row %d column %d %.9g, row %d "
                                       "column %d %.9g (tolerance %g of the "
                                       "largest entry %.9g)",
                                       path, i + 1, j + 1, a, j + 1, i + 1, b,
                                       GM_MEFF_SYM_TOL, big);
                }
            out->have_rbmass = !s;
        }
    }
    if (s)
        gm_meff_free(out);
    return s;
}

void gm_meff_transform(const double ref_xyz[3], const double p_xyz[3],
                       double T[36])
{
    double d[3];
    for (int k = 0; k < 3; k++)
        d[k] = ref_xyz[k] - p_xyz[k];
    memset(T, 0, 36 * sizeof *T);
    for (int k = 0; k < 6; k++)
        T[k + 6 * k] = 1;
    /* upper right block -[d]x (rows 0..2, columns 3..5) */
    T[0 + 6 * 4] = d[2];
    T[0 + 6 * 5] = -d[1];
    T[1 + 6 * 3] = -d[2];
    T[1 + 6 * 5] = d[0];
    T[2 + 6 * 3] = d[1];
    T[2 + 6 * 4] = -d[0];
}

int gm_meff_ref_point(const gm_file *f, const char *path, int32_t *ref,
                      int *known, gm_err *e)
{
    const gm_pvt0 *pv = &f->pvt0;
    const gm_gpwg *g = &f->gpwg;
    *ref = 0;
    *known = 0;
    if (pv->present && pv->has_grdpnt) {
        int32_t gp = pv->grdpnt;
        if (gp < -1)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: PVT0 PARAM,GRDPNT,%d is neither a grid id "
                              "nor 0 / -1 (the basic origin)", path, (int)gp);
        *ref = gp > 0 ? gp : 0;
        if (g->present && g->ref_point != *ref)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: PVT0 PARAM,GRDPNT,%d (the MEFFMASS "
                              "reference point) but the OGPWG is about "
                              "point %d: the file contradicts itself", path,
                              (int)gp, (int)g->ref_point);
        *known = 1;
        return GMSS_OK;
    }
    if (pv->present && pv->complete) {
        /* no PARAM,GRDPNT: NASTRAN's default -1, MEFFMASS about the basic
           origin */
        if (g->present && g->ref_point != 0)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: PVT0 has no PARAM,GRDPNT (MEFFMASS about "
                              "the basic origin) but the OGPWG is about "
                              "point %d: which point the MEFFMASS output is "
                              "about is not clear", path, (int)g->ref_point);
        *known = 1;
        return GMSS_OK;
    }
    if (g->present) {
        /* the OGPWG is computed about PARAM,GRDPNT */
        if (g->ref_point < 0)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: the OGPWG's reference point %d is "
                              "negative", path, (int)g->ref_point);
        *ref = g->ref_point;
        *known = 1;
    }
    return GMSS_OK;
}

int gm_meff_to_grid(const gm_file *f, const gm_modeset *m, const char *path,
                    int32_t grid, double T[36], const gm_log *log, gm_err *e)
{
    int32_t ref;
    int known;
    int s = gm_meff_ref_point(f, path, &ref, &known, e);
    if (s)
        return s;
    if (!known)
        gm_logf(log, GMSS_LOG_WARNING,
                "%s: the MEFFMASS reference point is not stated (no PVT0 "
                "PARAM,GRDPNT, no OGPWG): the participation factors / rigid "
                "mass are taken about the basic origin (NASTRAN's default) "
                "and moved to the interface grid %d",
                path, (int)grid);
    const gm_grid *gi = NULL, *gr = NULL;
    for (int32_t k = 0; k < f->ngrid; k++) {
        if (f->grid[k].id == grid)
            gi = &f->grid[k];
        if (ref > 0 && f->grid[k].id == ref)
            gr = &f->grid[k];
    }
    int pi = m ? gm_modeset_point_index(m, grid) : -1;
    const char *why = NULL;
    int bad = 0;
    if (pi >= 0 && m->point[pi].cd > 0) {
        why = "the interface grid's output system is not basic (cd)";
        bad = m->point[pi].cd;
    } else if (ref == grid) {
        /* about the interface grid already: T = I, no geometry needed */
        const double here[3] = {0, 0, 0};
        gm_meff_transform(here, here, T);
        return GMSS_OK;
    } else if (!gi) {
        why = "the interface grid is not in its geometry (GEOM1 / BGPDT)";
        bad = grid;
    } else if (ref > 0 && !gr) {
        why = "the reference point (PARAM,GRDPNT) is not in its geometry";
        bad = ref;
    } else if (gi->cp != 0 || (gr && gr->cp != 0)) {
        why = "a grid is not given in the basic system (cp)";
        bad = gi->cp ? gi->id : gr->id;
    }
    if (why)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: the MEFFMASS participation factors / rigid "
                          "mass (or OGPWG) are about reference point %d "
                          "(PARAM,GRDPNT) and cannot be moved to the "
                          "interface grid %d: %s (%d)",
                          path, (int)ref, (int)grid, why, bad);
    const double origin[3] = {0, 0, 0};
    gm_meff_transform(gr ? gr->x : origin, gi->x, T);
    return GMSS_OK;
}

void gm_meff_move_mpf(const double T[36], const double in[6], double out[6])
{
    for (int j = 0; j < 6; j++) {
        double s = 0;
        for (int i = 0; i < 6; i++)
            s += T[i + 6 * j] * in[i];
        out[j] = s;
    }
}

void gm_meff_move_mass(const double T[36], const double A[36], double out[36])
{
    double AT[36];
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) {
            double s = 0;
            for (int k = 0; k < 6; k++)
                s += A[i + 6 * k] * T[k + 6 * j];
            AT[i + 6 * j] = s;
        }
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) {
            double s = 0;
            for (int k = 0; k < 6; k++)
                s += T[k + 6 * i] * AT[k + 6 * j];
            out[i + 6 * j] = s;
        }
}
