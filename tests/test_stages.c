/* test_stages.c — the analysis as stages (gmss.h, issue 18 item 1): the
 * sample job through gmss_run_job, and the same analysis through the stage
 * entry points from arrays (the job's deliveries read by the stage objects'
 * readers, handed back through the ABI's bulk getters and re-created from
 * those arrays), must give the same numbers BITWISE: the stages call the
 * runner's own functions on the same doubles in the same order, so any
 * difference is a bug (no tolerance).  Plus an independent reference (the
 * sample's direct eigen-solution of LV + M0 against the recovered
 * frequencies) and the argument errors. */
#include "check.h"
#include "fixture_op4.h"
#include "gmss.h"

#include <hdf5.h>
#include <jansson.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define TWO_PI 6.283185307179586476925
/* The recovered elastic frequencies against the direct eigen-solution of
 * LV + M0 (ref_lv_m0_dummy.csv): the demo's summary measures 1.8e-10 at
 * worst (Appendix C is exact; the error is the eigen-solvers' round-off on
 * a 96-mode model); 1e-8 leaves margin and still catches any wrong mode. */
#define FREQ_REF_RTOL 1e-8
#define RIGID_HZ 0.01
/* The exact coupled transient through the recovered LV modes against the
 * sample's physical-model transient (ref_coupled_iface_accel.csv: all 156
 * modes of the assembled LV + new spacecraft, an independent integration):
 * the recovered route truncates to 96 LV + 60 spacecraft modes and carries
 * the recovered damping; test_cli holds the job's T1 peak to the same 3 %. */
#define IFACE_REF_RTOL 0.03
/* The same for the member forces (ref_coupled_member_peaks.csv, 80 CBAR
 * components): measured 0.0227 at worst (CBAR 3007 BM2B) */
#define MEMBER_REF_RTOL 0.03
/* session 12: the CB spacecraft from arrays (all 60 modes, the sample's
   complete q-set) against the modal route with its LTM run, truncation
   on: the same shapes and modes, only the static parts differ (a modal sum
   over the complete set vs the LTM run's physical static solution, read
   from the sample's punch file): measured 2.7e-8 of each quantity's
   largest (session 12) */
#define CB_MODAL_RTOL 1e-7

/* CHECK formats its message before it evaluates the condition: a call
 * whose result the message shows runs first */
static gmss_status gst_;
#define CHECK_CALL(stmt, cond, ...)                                           \
    do {                                                                      \
        stmt;                                                                 \
        CHECK(cond, __VA_ARGS__);                                             \
    } while (0)

static int same(double a, double b) {
    return (isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0;
}

/* count of elements of x[n] and y[n] that differ bitwise; *first the
 * first index */
static size_t ndiff(const double *x, const double *y, size_t n,
                    size_t *first) {
    size_t d = 0;
    *first = 0;
    for (size_t k = 0; k < n; k++)
        if (!same(x[k], y[k]) && d++ == 0)
            *first = k;
    return d;
}

static long h5_read(const char *path, const char *name, double *out,
                    size_t n) {
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
        return -1;
    long cnt = -1;
    H5E_BEGIN_TRY {
        hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
        if (d >= 0) {
            hid_t sp = H5Dget_space(d);
            cnt = (long)H5Sget_simple_extent_npoints(sp);
            if (cnt < 0 || (size_t)cnt > n ||
                H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                        out) < 0)
                cnt = -1;
            H5Sclose(sp);
            H5Dclose(d);
        }
    }
    H5E_END_TRY;
    H5Fclose(f);
    return cnt;
}

/* a CSV the run wrote, through the ABI's reader: rows, cols, data copy */
static double *csv_read(gmss_session *s, const char *path, int32_t *nrow,
                        int32_t *ncol) {
    gmss_file *f = NULL;
    if (gmss_file_read(s, path, &f) != GMSS_OK)
        return NULL;
    const char *name;
    const double *data;
    double *copy = NULL;
    if (gmss_series_get(f, 0, &name, nrow, ncol, &data) == GMSS_OK) {
        size_t n = (size_t)*nrow * (size_t)*ncol;
        copy = malloc(n * sizeof *copy + 1);
        if (copy)
            memcpy(copy, data, n * sizeof *copy);
    }
    gmss_file_destroy(f);
    return copy;
}

static int copy_file(const char *from, const char *to) {
    FILE *a = fopen(from, "rb"), *b = a ? fopen(to, "wb") : NULL;
    int ok = a && b;
    char buf[4096];
    size_t n;
    while (ok && (n = fread(buf, 1, sizeof buf, a)) > 0)
        ok = fwrite(buf, 1, n, b) == n;
    if (a)
        fclose(a);
    if (b && fclose(b))
        ok = 0;
    return ok ? 0 : -1;
}

static void set_opt(gmss_options *o, const char *sec, const char *k,
                    const char *v) {
    gmss_status st = gmss_options_set(o, sec, k, v);
    CHECK(st == GMSS_OK, "options [%s] %s = %s (%s)", sec, k, v,
          gmss_last_error());
}

/* the options of samples/sample_seed.ini's [recovery], [srs], [bounds]
 * (the seed's rules; sample.ini runs the recommended analysis, one case) */
static gmss_options *sample_options(void) {
    gmss_options *o = NULL;
    CHECK_CALL(gst_ = gmss_options_create(&o), gst_ == GMSS_OK,
               "options created");
    set_opt(o, "recovery", "m0", "dummy");
    set_opt(o, "recovery", "recovered_damping", "table");
    set_opt(o, "recovery", "lv_damping", "0.01");
    set_opt(o, "recovery", "route", "forcing");
    set_opt(o, "srs", "damping", "spacecraft");
    set_opt(o, "srs", "points", "50");
    set_opt(o, "bounds", "form", "paper,srs-coupled");
    set_opt(o, "bounds", "v0", "srs");
    set_opt(o, "bounds", "tuning", "none");
    set_opt(o, "bounds", "combine_lv", "rss,qs+rss");
    set_opt(o, "bounds", "combine_sc", "rss");
    set_opt(o, "bounds", "base_floor", "on");
    set_opt(o, "bounds", "massive_floor", "on");
    set_opt(o, "bounds", "response_floor", "off");
    return o;
}

static int err_is(gmss_status got, gmss_status want) {
    return got == want && gmss_last_error()[0] != '\0';
}

/* one row of the job's BASENAME_EVENT_verify.csv (gmss verify) */
typedef struct vcsv_row {
    int subcase, id, sub;
    char kind[24], comp[24];
    double bound, peak, ratio;
} vcsv_row;

/* The rows of a verify CSV (malloc'd, *n of them), NULL when unreadable.
 * Columns: event,subcase,form,lv_rule,sc_rule,tuning,alpha,kind,item,id,
 * sub,component,bound,exact_peak,ratio,mode_hz,mass_share (item quoted). */
static vcsv_row *verify_csv_read(const char *path, size_t *n) {
    FILE *f = fopen(path, "r");
    *n = 0;
    if (!f)
        return NULL;
    size_t cap = 256;
    vcsv_row *v = malloc(cap * sizeof *v);
    char line[2048];
    while (v && fgets(line, sizeof line, f)) {
        char *fld[20];
        int nf = 0, inq = 0;
        fld[nf++] = line;
        for (char *p = line; *p && nf < 20; p++) {
            if (*p == '"')
                inq = !inq;
            else if (*p == ',' && !inq) {
                *p = '\0';
                fld[nf++] = p + 1;
            }
        }
        if (nf < 15 || strcmp(fld[0], "event") == 0)
            continue;
        if (*n == cap) {
            vcsv_row *w = realloc(v, 2 * cap * sizeof *v);
            if (!w)
                break;
            v = w;
            cap *= 2;
        }
        vcsv_row *r = &v[(*n)++];
        r->subcase = atoi(fld[1]);
        snprintf(r->kind, sizeof r->kind, "%s", fld[7]);
        r->id = atoi(fld[9]);
        r->sub = atoi(fld[10]);
        snprintf(r->comp, sizeof r->comp, "%s", fld[11]);
        r->bound = strtod(fld[12], NULL);
        r->peak = strtod(fld[13], NULL);
        r->ratio = strtod(fld[14], NULL);
    }
    fclose(f);
    return v;
}

static const char *const item_kind[5] = {"q_s", "members", "displacements",
                                         "accelerations", "interface_force"};

/* Every row of the job's verify CSV against the verification v of the
 * same analysis (sc_ids: the spacecraft's mode ids are 1..S in order, as
 * the sample's; Q_s from bo, the bounds v verified): bound, exact peak
 * and ratio bitwise.  Rows of a kind v
 * does not have (members / grids of a spacecraft from arrays) are skipped
 * and counted in *skipped; returns the rows compared. */
static size_t verify_compare(const gmss_verification *v,
                             const gmss_bounds *bo, const vcsv_row *rows,
                             size_t nrows, size_t *skipped, size_t *nbad,
                             char *what, size_t wcap) {
    size_t S = 0, nr = 0, nc = 0, cmp = 0;
    *skipped = *nbad = 0;
    what[0] = '\0';
    gmss_verification_info(v, &S, &nr, &nc);
    double *pq = malloc((S + 1) * sizeof *pq),
           *qr = malloc((S + 1) * sizeof *qr),
           *qs = malloc((S + 1) * sizeof *qs),
           *pk = malloc((nr + 1) * sizeof *pk),
           *bd = malloc((nr + 1) * sizeof *bd),
           *ra = malloc((nr + 1) * sizeof *ra);
    int32_t *kd = malloc((nr + 1) * sizeof *kd),
            *id = malloc((nr + 1) * sizeof *id),
            *sb = malloc((nr + 1) * sizeof *sb);
    gmss_verification_peaks_copy(v, S, pq, NULL);
    gmss_verification_rows_copy(v, nr, kd, id, sb, pk);
    for (size_t k = 0; k < nc; k++) {
        gmss_verification_qs_ratio_copy(v, k, S, qr);
        gmss_bounds_qs_copy(bo, k, S, qs);
        gmss_verification_rows_case_copy(v, k, nr, bd, ra);
        for (size_t i = 0; i < nrows; i++) {
            const vcsv_row *w = &rows[i];
            if ((size_t)w->subcase != k + 1)
                continue;
            double b = NAN, p = NAN, r = NAN;
            int found = 0;
            if (strcmp(w->kind, "q_s") == 0) {
                if (w->id >= 1 && (size_t)w->id <= S) {
                    p = pq[w->id - 1];
                    r = qr[w->id - 1];
                    b = qs[w->id - 1];
                    found = 1;
                }
            } else
                for (size_t j = 0; j < nr && !found; j++) {
                    const char *et = NULL, *cn = NULL;
                    if (strcmp(item_kind[kd[j]], w->kind) != 0 ||
                        id[j] != w->id || sb[j] != w->sub ||
                        gmss_verification_row_label(v, j, &et, &cn) !=
                            GMSS_OK ||
                        strcmp(cn, w->comp) != 0)
                        continue;
                    found = 1;
                    b = bd[j];
                    p = pk[j];
                    r = ra[j];
                }
            if (!found) {
                ++*skipped;
                continue;
            }
            cmp++;
            if (!same(b, w->bound) || !same(p, w->peak) ||
                !same(r, w->ratio)) {
                if ((*nbad)++ == 0)
                    snprintf(what, wcap, "case %zu %s %d/%d %s: bound %.17g "
                             "/ %.17g, peak %.17g / %.17g, ratio %.17g / "
                             "%.17g", k + 1, w->kind, w->id, w->sub,
                             w->comp, b, w->bound, p, w->peak, r, w->ratio);
            }
        }
    }
    free(pq);
    free(qr);
    free(qs);
    free(pk);
    free(bd);
    free(ra);
    free(kd);
    free(id);
    free(sb);
    return cmp;
}

/* The member-load and grid bounds of the bounds object bo against the
 * job's result sets in its HDF5 (read back by the library's MSC-HDF5
 * reader): same subcases, points, elements, components and values,
 * bitwise.  Returns the values compared; *nbad those that differ. */
static size_t bounds_sets_compare(gmss_session *s, const gmss_bounds *bo,
                                  const char *h5, size_t *nbad, char *what,
                                  size_t wcap) {
    gmss_file *f = NULL;
    size_t ncase = 0, nset = 0, cmp = 0;
    *nbad = 0;
    what[0] = '\0';
    if (gmss_file_read(s, h5, &f) != GMSS_OK ||
        gmss_resultset_count(f, &nset) != GMSS_OK) {
        snprintf(what, wcap, "%s: %s", h5, gmss_last_error());
        *nbad = 1;
        gmss_file_destroy(f);
        return 0;
    }
    gmss_bounds_info(bo, &ncase, NULL, NULL);
#define BAD(...)                                                              \
    do {                                                                      \
        if ((*nbad)++ == 0)                                                   \
            snprintf(what, wcap, __VA_ARGS__);                                \
    } while (0)
    for (size_t k = 0; k < ncase; k++) {
        int32_t sc = 0, fsc = -1;
        size_t ng = 0, ne = 0, fng = 0, fne = 0, idx = 0;
        gmss_bounds_resultset(bo, k, &sc, &ng, &ne);
        for (idx = 0; idx < nset; idx++) {
            gmss_resultset_info(f, idx, &fsc, NULL, NULL, NULL, &fng, &fne);
            if (fsc == sc)
                break;
        }
        if (idx == nset || fng != ng || fne != ne || ng + ne == 0) {
            BAD("case %zu: subcase %d (%zu grid quantities, %zu element "
                "blocks) not in the HDF5 as such", k + 1, sc, ng, ne);
            continue;
        }
        for (size_t g = 0; g < ng; g++) {
            int32_t q = 0, fq = 0;
            size_t np = 0, fnp = 0;
            const double *fv = NULL;
            gmss_bounds_grid_info(bo, k, g, &q, &np);
            gmss_resultset_grid(f, idx, g, &fq, &fnp, &fv);
            int32_t *id = malloc((np + 1) * sizeof *id),
                    *fid = malloc((np + 1) * sizeof *fid);
            double *v = malloc((6 * np + 1) * sizeof *v);
            if (q != fq || np != fnp || !fv ||
                gmss_bounds_grid_copy(bo, k, g, np, id, 6 * np, v) !=
                    GMSS_OK ||
                gmss_resultset_grid_points(f, idx, g, np, fid, NULL) !=
                    GMSS_OK)
                BAD("case %zu grid quantity %zu: %d / %d, %zu / %zu points",
                    k + 1, g, q, fq, np, fnp);
            else {
                for (size_t j = 0; j < np; j++)
                    if (id[j] != fid[j])
                        BAD("case %zu grid %zu: id %d / %d", k + 1, j, id[j],
                            fid[j]);
                for (size_t j = 0; j < 6 * np; j++, cmp++)
                    if (!same(v[j], fv[j]))
                        BAD("case %zu quantity %d grid %d comp %zu: %.17g / "
                            "%.17g", k + 1, q, id[j / 6], j % 6 + 1, v[j],
                            fv[j]);
            }
            free(id);
            free(fid);
            free(v);
        }
        for (size_t blk = 0; blk < ne; blk++) {
            int32_t nc = 0, fnc = 0;
            int64_t ni = 0, fni = 0;
            const int32_t *feid = NULL, *fsub = NULL;
            const double *fv = NULL;
            gmss_bounds_elem_info(bo, k, blk, NULL, &nc, &ni);
            gmss_resultset_elem(f, idx, blk, NULL, NULL, NULL, &fnc, &fni,
                                &feid, &fsub, &fv);
            size_t n = (size_t)ni, nv = n * (size_t)(nc > 0 ? nc : 0);
            int32_t *eid = malloc((n + 1) * sizeof *eid),
                    *sub = malloc((n + 1) * sizeof *sub);
            double *v = malloc((nv + 1) * sizeof *v);
            if (nc != fnc || ni != fni || !fv ||
                gmss_bounds_elem_copy(bo, k, blk, n, eid, sub, nv, v) !=
                    GMSS_OK) {
                BAD("case %zu block %zu: %d / %d components, %lld / %lld "
                    "rows", k + 1, blk, nc, fnc, (long long)ni,
                    (long long)fni);
            } else {
                for (int32_t c = 0; c < nc; c++) {
                    const char *a = NULL, *b = NULL;
                    gmss_bounds_elem_component(bo, k, blk, c, &a);
                    gmss_resultset_elem_component(f, idx, blk, c, &b);
                    if (!a || !b || strcmp(a, b) != 0)
                        BAD("case %zu block %zu component %d: %s / %s",
                            k + 1, blk, c, a ? a : "?", b ? b : "?");
                }
                for (size_t i = 0; i < n; i++)
                    if (eid[i] != feid[i] || sub[i] != fsub[i])
                        BAD("case %zu block %zu row %zu: element %d/%d vs "
                            "%d/%d", k + 1, blk, i, eid[i], sub[i], feid[i],
                            fsub[i]);
                for (size_t j = 0; j < nv; j++, cmp++)
                    if (!same(v[j], fv[j]))
                        BAD("case %zu block %zu element %d comp %zu: %.17g "
                            "/ %.17g", k + 1, blk, eid[j / (size_t)nc],
                            j % (size_t)nc, v[j], fv[j]);
            }
            free(eid);
            free(sub);
            free(v);
        }
    }
#undef BAD
    gmss_file_destroy(f);
    return cmp;
}

/* Two bounds objects of the same analysis: Q_s and every member-load and
 * grid bound of every case bitwise; returns the values compared. */
static size_t bounds_pair_compare(const gmss_bounds *x, const gmss_bounds *y,
                                  size_t *nbad) {
    size_t nx = 0, ny = 0, Sx = 0, Sy = 0, cmp = 0;
    *nbad = 0;
    gmss_bounds_info(x, &nx, &Sx, NULL);
    gmss_bounds_info(y, &ny, &Sy, NULL);
    if (nx != ny || Sx != Sy) {
        *nbad = 1;
        return 0;
    }
    double *a = malloc(Sx * sizeof *a), *b = malloc(Sx * sizeof *b);
    for (size_t k = 0; k < nx; k++) {
        gmss_bounds_qs_copy(x, k, Sx, a);
        gmss_bounds_qs_copy(y, k, Sx, b);
        for (size_t q = 0; q < Sx; q++, cmp++)
            *nbad += !same(a[q], b[q]);
        size_t gx = 0, gy = 0, ex = 0, ey = 0;
        gmss_bounds_resultset(x, k, NULL, &gx, &ex);
        gmss_bounds_resultset(y, k, NULL, &gy, &ey);
        if (gx != gy || ex != ey) {
            ++*nbad;
            continue;
        }
        for (size_t g = 0; g < gx; g++) {
            size_t px = 0, py = 0;
            gmss_bounds_grid_info(x, k, g, NULL, &px);
            gmss_bounds_grid_info(y, k, g, NULL, &py);
            double *u = malloc((6 * px + 1) * sizeof *u),
                   *w = malloc((6 * px + 1) * sizeof *w);
            if (px != py ||
                gmss_bounds_grid_copy(x, k, g, 0, NULL, 6 * px, u) ||
                gmss_bounds_grid_copy(y, k, g, 0, NULL, 6 * px, w))
                ++*nbad;
            else
                for (size_t j = 0; j < 6 * px; j++, cmp++)
                    *nbad += !same(u[j], w[j]);
            free(u);
            free(w);
        }
        for (size_t e = 0; e < ex; e++) {
            int32_t cx = 0, cy = 0;
            int64_t ix = 0, iy = 0;
            gmss_bounds_elem_info(x, k, e, NULL, &cx, &ix);
            gmss_bounds_elem_info(y, k, e, NULL, &cy, &iy);
            size_t n = (size_t)ix * (size_t)(cx > 0 ? cx : 0);
            double *u = malloc((n + 1) * sizeof *u),
                   *w = malloc((n + 1) * sizeof *w);
            if (cx != cy || ix != iy ||
                gmss_bounds_elem_copy(x, k, e, 0, NULL, NULL, n, u) ||
                gmss_bounds_elem_copy(y, k, e, 0, NULL, NULL, n, w))
                ++*nbad;
            else
                for (size_t j = 0; j < n; j++, cmp++)
                    *nbad += !same(u[j], w[j]);
            free(u);
            free(w);
        }
    }
    free(a);
    free(b);
    return cmp;
}

/* peak of component comp (1..6) in the sample's ref_coupled_iface_accel.csv */
static double ref_iface_peak(const char *dir, int comp) {
    char p[700], line[256];
    snprintf(p, sizeof p, "%s/ref_coupled_iface_accel.csv", dir);
    FILE *f = fopen(p, "r");
    double want = NAN;
    while (f && fgets(line, sizeof line, f))
        if (atoi(line) == comp && strchr(line, ','))
            want = strtod(strchr(line, ',') + 1, NULL);
    if (f)
        fclose(f);
    return want;
}

static void argument_errors(gmss_session *s, gmss_lvmodes *lv,
                            gmss_spacecraft *sc, gmss_history *h,
                            gmss_recovery *rec, gmss_accels *acc,
                            gmss_bounds *b) {
    double w[6] = {1, 1, 1, 1, 1, 1}, z[6] = {0}, M[36] = {0};
    gmss_lvmodes *lx = NULL;
    gmss_history *hx = NULL;
    gmss_spacecraft *sx = NULL;
    gmss_recovery *rx = NULL;
    gmss_accels *ax = NULL;
    gmss_bounds *bx = NULL;
    gmss_options *o = NULL;
    CHECK_CALL(gst_ = gmss_lvmodes_create(1, NULL, z, z, 1, w, z, z, M, NULL,
                                          NULL, &lx),
               err_is(gst_, GMSS_E_ARG) && !lx,
               "lvmodes_create: NULL omega_c is GMSS_E_ARG (%s)",
               gmss_last_error());
    CHECK_CALL(
        gst_ = gmss_lvmodes_create(0, w, z, z, 1, w, z, z, M, NULL, NULL, &lx),
        err_is(gst_, GMSS_E_ARG), "lvmodes_create: C = 0 is GMSS_E_ARG (%s)",
        gmss_last_error());
    double bad[1] = {NAN};
    CHECK_CALL(gst_ = gmss_lvmodes_create(1, bad, z, z, 1, w, z, z, M, NULL,
                                          NULL, &lx),
               err_is(gst_, GMSS_E_ARG) &&
                   strstr(gmss_last_error(), "composite mode 1"),
               "lvmodes_create: a NaN frequency named (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_lvmodes_create(1, w, z, z, 1, w, z, z, M, NULL,
                                          "127", &lx),
               err_is(gst_, GMSS_E_ARG) && strstr(gmss_last_error(), "'7'"),
               "lvmodes_create: component 7 refused (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_history_create("e", 1, 1, 0.1, w, NULL, NULL, &hx),
               err_is(gst_, GMSS_E_ARG),
               "history_create: one sample is GMSS_E_ARG (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_history_create("e", 2, 1, 0.1, w, w, NULL, &hx),
               err_is(gst_, GMSS_E_ARG),
               "history_create: qd without q is GMSS_E_ARG (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_history_create("e", 2, 1, -1, w, NULL, NULL, &hx),
               err_is(gst_, GMSS_E_ARG),
               "history_create: dt < 0 is GMSS_E_ARG (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_spacecraft_create(1, z, z, z, M, &sx),
               err_is(gst_, GMSS_E_ARG),
               "spacecraft_create: omega_s = 0 is GMSS_E_ARG (%s)",
               gmss_last_error());
    /* a history of the wrong mode count */
    CHECK_CALL(gst_ =
                   gmss_history_create("short", 2, 1, 0.1, w, NULL, NULL, &hx),
               gst_ == GMSS_OK, "a 1-mode history");
    CHECK_CALL(gst_ = gmss_accelerations(s, rec, hx, NULL, &ax),
               err_is(gst_, GMSS_E_ARG) &&
                   strstr(gmss_last_error(), "1 modes") && !ax,
               "accelerations: a history of 1 mode on the sample LV is "
               "GMSS_E_ARG (%s)",
               gmss_last_error());
    gmss_history_destroy(hx);
    CHECK_CALL(gst_ = gmss_recover(s, NULL, NULL, &rx),
               err_is(gst_, GMSS_E_ARG), "recover: NULL mode set (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_recover(s, lv, NULL, &rx),
               err_is(gst_, GMSS_E_FORMAT) &&
                   strstr(gmss_last_error(), "lv_damping"),
               "recover with the defaults: the job file's rule, lv_damping "
               "needed (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_bound(s, acc, NULL, NULL, &bx),
               err_is(gst_, GMSS_E_ARG), "bound: NULL spacecraft (%s)",
               gmss_last_error());
    /* the default analysis after a recovery: no lv_damping needed there */
    CHECK_CALL(gst_ = gmss_bound(s, acc, sc, NULL, &bx), gst_ == GMSS_OK,
               "bound with the default options (NULL) runs (%s)",
               gmss_last_error());
    gmss_bounds_destroy(bx);
    bx = NULL;
    CHECK_CALL(gst_ = gmss_srs(s, NULL, sc, NULL, NULL),
               err_is(gst_, GMSS_E_ARG), "srs: NULL accelerations (%s)",
               gmss_last_error());
    /* options */
    CHECK_CALL(gst_ = gmss_options_create(&o), gst_ == GMSS_OK, "options");
    CHECK_CALL(gst_ = gmss_options_set(o, "inputs", "interface_grid", "1"),
               err_is(gst_, GMSS_E_ARG), "options: [inputs] refused (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_options_set(o, "bounds", "frm", "paper"),
               err_is(gst_, GMSS_E_FORMAT) &&
                   strstr(gmss_last_error(), "unknown key"),
               "options: an unknown key named as the job parser names it (%s)",
               gmss_last_error());
    CHECK_CALL(
        gst_ = gmss_options_set(o, "srs", "points", "3"),
        err_is(gst_, GMSS_E_ARG) ||
            err_is(gmss_options_set(o, "srs", "points", "3"), GMSS_E_FORMAT),
        "options: points = 3 out of range (%s)", gmss_last_error());
    /* a rule between keys holds when the stage runs (the keys are set one
       at a time) */
    set_opt(o, "bounds", "alpha_min", "0.8");
    set_opt(o, "recovery", "lv_damping", "0.01");
    CHECK_CALL(
        gst_ = gmss_recover(s, lv, o, &rx),
        err_is(gst_, GMSS_E_ARG) && strstr(gmss_last_error(), "alpha_min") &&
            strstr(gmss_last_error(), "tuning") && !rx,
        "options: alpha_min without tuning = global, the job's cross-key "
        "rule, at the stage (%s)",
        gmss_last_error());
    set_opt(o, "bounds", "tuning", "global");
    set_opt(o, "bounds", "alpha_min", "0.95");
    CHECK_CALL(
        gst_ = gmss_recover(s, lv, o, &rx), gst_ == GMSS_OK,
        "options: with tuning = global the same options recover (%s); a "
        "key set again takes its new value",
        gmss_last_error());
    gmss_recovery_destroy(rx);
    rx = NULL;
    CHECK_CALL(gst_ = gmss_options_set(o, "bounds", "form", "paper\n[x]"),
               err_is(gst_, GMSS_E_ARG), "options: a line break refused (%s)",
               gmss_last_error());
    /* an M0 held and an m0 option */
    CHECK_CALL(
        gst_ = gmss_lvmodes_create(1, w, z, z, 1, w, z, z, M, M, NULL, &lx),
        gst_ == GMSS_OK, "a 1-mode LV with its M0");
    set_opt(o, "recovery", "m0", "zero");
    CHECK_CALL(gst_ = gmss_recover(s, lx, o, &rx),
               err_is(gst_, GMSS_E_ARG) && strstr(gmss_last_error(), "M0"),
               "recover: M0 given twice (%s)", gmss_last_error());
    gmss_lvmodes_destroy(lx);
    gmss_options_destroy(o);
    /* getters: capacities and ranges */
    double small[4];
    CHECK_CALL(
        gst_ = gmss_recovery_copy(rec, 4, small, NULL, NULL),
        err_is(gst_, GMSS_E_ARG) && strstr(gmss_last_error(), "capacity 4"),
        "recovery_copy: capacity too small named (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_accels_copy(acc, 4, small),
               err_is(gst_, GMSS_E_ARG),
               "accels_copy: capacity too small (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_bounds_qs_copy(b, 99, 4, small),
               err_is(gst_, GMSS_E_ARG) &&
                   strstr(gmss_last_error(), "case 99"),
               "bounds_qs_copy: case out of range (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_history_set_initial_state(h, "sideways"),
               err_is(gst_, GMSS_E_ARG), "history: unknown initial_state (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_lvmodes_info(NULL, NULL, NULL, NULL, NULL),
               err_is(gst_, GMSS_E_ARG), "lvmodes_info: NULL (%s)",
               gmss_last_error());
    /* destroy accepts NULL */
    gmss_lvmodes_destroy(NULL);
    gmss_history_destroy(NULL);
    gmss_spacecraft_destroy(NULL);
    gmss_options_destroy(NULL);
    gmss_recovery_destroy(NULL);
    gmss_accels_destroy(NULL);
    gmss_spectra_destroy(NULL);
    gmss_bounds_destroy(NULL);
    CHECK(1, "every destroy accepts NULL");
}

/* ---- session 11: an audit of the stage ABI against bad arguments ------
 * Every entry point with NULL, zero / huge sizes (the size checks must
 * come before any array is read: ASan catches an over-read), NaN / Inf,
 * matrices that are no rigid mass, mismatched objects, buffers too small,
 * out-of-range indices; and objects released before the results made
 * from them (reference counts: ASan catches a use after free).  Each bad
 * call must be a GMSS_E_* status with a message and leave *out NULL. */
#define AUDIT_BAD(call, want, ...)                                            \
    CHECK_CALL(gst_ = (call), err_is(gst_, want), __VA_ARGS__)

static void stage_audit(gmss_session *s, const gmss_lvmodes *lv,
                        const gmss_spacecraft *sc, const gmss_history *h,
                        const gmss_options *o, const gmss_bounds *b_ref,
                        const gmss_spectra *sp_ref) {
    size_t C = 0, Sd = 0, S = 0, nt = 0, nm = 0;
    double dt = 0;
    gmss_lvmodes_info(lv, &C, &Sd, NULL, NULL);
    gmss_spacecraft_info(sc, &S, NULL);
    gmss_history_info(h, &nt, &nm, &dt, NULL);
    double *oc = malloc(C * sizeof *oc), *xc = malloc(C * sizeof *xc),
           *pc = malloc(6 * C * sizeof *pc), *od = malloc(Sd * sizeof *od),
           *xd = malloc(Sd * sizeof *xd), *md = malloc(6 * Sd * sizeof *md),
           *os = malloc(S * sizeof *os), *xs = malloc(S * sizeof *xs),
           *ms = malloc(6 * S * sizeof *ms), *qdd = malloc(nt * nm * 8),
           Mid[36], Mii[36], A[36];
    CHECK(oc && xc && pc && od && xd && md && os && xs && ms && qdd &&
              gmss_lvmodes_copy(lv, 6 * C, oc, xc, pc, 6 * Sd, od, xd, md,
                                Mid, NULL) == GMSS_OK &&
              gmss_spacecraft_copy(sc, 6 * S, os, xs, ms, Mii) == GMSS_OK &&
              gmss_history_copy(h, nt * nm, qdd, NULL, NULL) == GMSS_OK,
          "audit: arrays of the sample's objects");
    gmss_lvmodes *lx = NULL;
    gmss_history *hx = NULL;
    gmss_spacecraft *sx = NULL;
    /* sizes: rejected before any array is read (1-element arrays here) */
    double one[1] = {1}, zero36[36] = {0};
    AUDIT_BAD(gmss_lvmodes_create(SIZE_MAX, one, one, one, 1, one, one, one,
                                  zero36, NULL, NULL, &lx),
              GMSS_E_ARG, "audit: lvmodes C = SIZE_MAX (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_lvmodes_create(1, one, one, one, (size_t)INT32_MAX, one,
                                  one, one, zero36, NULL, NULL, &lx),
              GMSS_E_ARG, "audit: lvmodes Sd = INT32_MAX (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_history_create("e", SIZE_MAX / 4, 8, 0.1, one, NULL, NULL,
                                  &hx),
              GMSS_E_ARG, "audit: history nt x nmode overflows (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_spacecraft_create(SIZE_MAX, one, one, one, zero36, &sx),
              GMSS_E_ARG, "audit: spacecraft S = SIZE_MAX (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_spacecraft_create(0, one, one, one, zero36, &sx),
              GMSS_E_ARG, "audit: spacecraft S = 0 (%s)", gmss_last_error());
    /* NaN / Inf, ranges, named */
    double keep = pc[6 * (C - 1) + 5];
    pc[6 * (C - 1) + 5] = INFINITY;
    AUDIT_BAD(gmss_lvmodes_create(C, oc, xc, pc, Sd, od, xd, md, Mid, NULL,
                                  NULL, &lx),
              GMSS_E_ARG, "audit: phi_ic Inf in the last entry (%s)",
              gmss_last_error());
    pc[6 * (C - 1) + 5] = keep;
    keep = xc[0];
    xc[0] = NAN;
    AUDIT_BAD(gmss_lvmodes_create(C, oc, xc, pc, Sd, od, xd, md, Mid, NULL,
                                  NULL, &lx),
              GMSS_E_ARG, "audit: xi_c NaN (%s)", gmss_last_error());
    xc[0] = keep;
    keep = od[Sd - 1];
    od[Sd - 1] = -od[Sd - 1];
    AUDIT_BAD(gmss_lvmodes_create(C, oc, xc, pc, Sd, od, xd, md, Mid, NULL,
                                  NULL, &lx),
              GMSS_E_ARG, "audit: a negative dummy frequency (%s)",
              gmss_last_error());
    od[Sd - 1] = keep;
    /* rigid masses that are none (session 11: accepted before; a negative
       T1 mass ran the recovery and the bound without a word) */
    memcpy(A, Mid, sizeof A);
    A[0] = -A[0];
    AUDIT_BAD(gmss_lvmodes_create(C, oc, xc, pc, Sd, od, xd, md, A, NULL,
                                  NULL, &lx),
              GMSS_E_ARG,
              "audit: M_iid with a negative T1 mass refused at creation, "
              "named: %s", gmss_last_error());
    CHECK(strstr(gmss_last_error(), "M_iid") &&
              strstr(gmss_last_error(), "negative"),
          "audit: the message names M_iid and the negative diagonal");
    memcpy(A, Mid, sizeof A);
    A[1] += 0.01 * Mid[0];
    AUDIT_BAD(gmss_lvmodes_create(C, oc, xc, pc, Sd, od, xd, md, A, NULL,
                                  NULL, &lx),
              GMSS_E_ARG, "audit: M_iid not symmetric (%s)",
              gmss_last_error());
    /* M0 symmetric with a positive diagonal but indefinite: [1 2; 2 1] */
    memset(A, 0, sizeof A);
    for (int k = 0; k < 6; k++)
        A[7 * k] = 1;
    A[1] = A[6] = 2;
    AUDIT_BAD(gmss_lvmodes_create(C, oc, xc, pc, Sd, od, xd, md, Mid, A,
                                  NULL, &lx),
              GMSS_E_ARG, "audit: an indefinite M0 (eigenvalue -1) (%s)",
              gmss_last_error());
    CHECK(strstr(gmss_last_error(), "semi-definite") && !lx,
          "audit: ... named not positive semi-definite, no object");
    memcpy(A, Mii, sizeof A);
    A[35] = -1;
    AUDIT_BAD(gmss_spacecraft_create(S, os, xs, ms, A, &sx), GMSS_E_ARG,
              "audit: spacecraft M_ii with R3 = -1 (%s)", gmss_last_error());
    memcpy(A, Mii, sizeof A);
    A[6 * 0 + 4] += 1;
    AUDIT_BAD(gmss_spacecraft_create(S, os, xs, ms, A, &sx), GMSS_E_ARG,
              "audit: spacecraft M_ii not symmetric (%s)", gmss_last_error());
    keep = ms[6 * (S - 1)];
    ms[6 * (S - 1)] = NAN;
    AUDIT_BAD(gmss_spacecraft_create(S, os, xs, ms, Mii, &sx), GMSS_E_ARG,
              "audit: m_si NaN (%s)", gmss_last_error());
    ms[6 * (S - 1)] = keep;
    keep = xs[0];
    xs[0] = 1;
    AUDIT_BAD(gmss_spacecraft_create(S, os, xs, ms, Mii, &sx), GMSS_E_ARG,
              "audit: xi_s = 1 (%s)", gmss_last_error());
    xs[0] = keep;
    /* histories */
    keep = qdd[nt * nm - 1];
    qdd[nt * nm - 1] = NAN;
    AUDIT_BAD(gmss_history_create("e", nt, nm, dt, qdd, NULL, NULL, &hx),
              GMSS_E_ARG, "audit: a NaN in the last sample (%s)",
              gmss_last_error());
    CHECK(strstr(gmss_last_error(), "sample") && !hx,
          "audit: ... the sample named");
    qdd[nt * nm - 1] = keep;
    AUDIT_BAD(gmss_history_create("e", nt, nm, INFINITY, qdd, NULL, NULL,
                                  &hx),
              GMSS_E_ARG, "audit: dt = Inf (%s)", gmss_last_error());
    AUDIT_BAD(gmss_history_create("", nt, nm, dt, qdd, NULL, NULL, &hx),
              GMSS_E_ARG, "audit: empty name (%s)", gmss_last_error());
    AUDIT_BAD(gmss_history_create("a_name_of_thirty_two_characters_",
                                  nt, nm, dt, qdd, NULL, NULL, &hx),
              GMSS_E_ARG, "audit: a 32-character name (%s)",
              gmss_last_error());
    CHECK_CALL(gst_ = gmss_history_create("e", nt, nm, dt, qdd, NULL, NULL,
                                          &hx),
               gst_ == GMSS_OK, "audit: a history without q / qd");
    double small[8];
    AUDIT_BAD(gmss_history_copy(hx, 8, small, NULL, NULL),
              GMSS_E_ARG, "audit: history_copy of qdd into 8 doubles (%s)",
              gmss_last_error());
    double *buf = malloc(nt * nm * sizeof *buf);
    AUDIT_BAD(gmss_history_copy(hx, nt * nm, NULL, buf, NULL),
              GMSS_E_NOTFOUND, "audit: history_copy of a qd not held (%s)",
              gmss_last_error());
    free(buf);
    AUDIT_BAD(gmss_history_set_initial_state(hx, "first-sample"),
              GMSS_E_ARG, "audit: first-sample without q / qd (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_history_set_initial_state(NULL, "rest"), GMSS_E_ARG,
              "audit: initial_state of NULL (%s)", gmss_last_error());
    AUDIT_BAD(gmss_history_info(NULL, NULL, NULL, NULL, NULL), GMSS_E_ARG,
              "audit: history_info NULL (%s)", gmss_last_error());
    /* capacities of the bulk getters */
    AUDIT_BAD(gmss_lvmodes_copy(lv, 6 * C - 1, NULL, NULL, small, 0, NULL,
                                NULL, NULL, NULL, NULL),
              GMSS_E_ARG, "audit: lvmodes_copy phi_ic one short (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_lvmodes_copy(lv, 0, NULL, NULL, NULL, 6 * Sd - 1, NULL,
                                NULL, small, NULL, NULL),
              GMSS_E_ARG, "audit: lvmodes_copy m_di one short (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_spacecraft_copy(sc, 6 * S - 1, NULL, NULL, small, NULL),
              GMSS_E_ARG, "audit: spacecraft_copy m_si one short (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_spacecraft_copy(NULL, 0, NULL, NULL, NULL, NULL),
              GMSS_E_ARG, "audit: spacecraft_copy NULL (%s)",
              gmss_last_error());
    size_t nrow = 0, ncol = 0, ncase = 0;
    gmss_spectra_info(sp_ref, &nrow, &ncol);
    gmss_bounds_info(b_ref, &ncase, NULL, NULL);
    AUDIT_BAD(gmss_spectra_copy(sp_ref, nrow * ncol - 1, small), GMSS_E_ARG,
              "audit: spectra_copy one short (%s)", gmss_last_error());
    const char *cn = NULL;
    AUDIT_BAD(gmss_spectra_column(sp_ref, ncol, &cn), GMSS_E_ARG,
              "audit: spectra_column %zu of %zu (%s)", ncol, ncol,
              gmss_last_error());
    AUDIT_BAD(gmss_spectra_column(sp_ref, 0, NULL), GMSS_E_ARG,
              "audit: spectra_column NULL name (%s)", gmss_last_error());
    AUDIT_BAD(gmss_spectra_info(NULL, NULL, NULL), GMSS_E_ARG,
              "audit: spectra_info NULL (%s)", gmss_last_error());
    double F[6];
    AUDIT_BAD(gmss_bounds_iface_copy(b_ref, ncase, F, F, F), GMSS_E_ARG,
              "audit: iface_copy case %zu of %zu (%s)", ncase, ncase,
              gmss_last_error());
    AUDIT_BAD(gmss_bounds_iface_copy(b_ref, SIZE_MAX, F, F, F), GMSS_E_ARG,
              "audit: iface_copy case SIZE_MAX (%s)", gmss_last_error());
    AUDIT_BAD(gmss_bounds_case(b_ref, ncase, NULL, NULL, NULL, NULL, NULL),
              GMSS_E_ARG, "audit: bounds_case out of range (%s)",
              gmss_last_error());
    AUDIT_BAD(gmss_bounds_qs_copy(b_ref, 0, S, NULL), GMSS_E_ARG,
              "audit: qs_copy NULL (%s)", gmss_last_error());
    AUDIT_BAD(gmss_bounds_qs_copy(b_ref, 0, S - 1, small), GMSS_E_ARG,
              "audit: qs_copy one short (%s)", gmss_last_error());
    AUDIT_BAD(gmss_accels_copy(NULL, 0, small), GMSS_E_ARG,
              "audit: accels_copy NULL (%s)", gmss_last_error());
    AUDIT_BAD(gmss_recovery_copy(NULL, 0, NULL, NULL, NULL), GMSS_E_ARG,
              "audit: recovery_copy NULL (%s)", gmss_last_error());
    AUDIT_BAD(gmss_recovery_info(NULL, NULL, NULL, NULL, NULL), GMSS_E_ARG,
              "audit: recovery_info NULL (%s)", gmss_last_error());
    AUDIT_BAD(gmss_options_create(NULL), GMSS_E_ARG,
              "audit: options_create NULL (%s)", gmss_last_error());
    AUDIT_BAD(gmss_options_set(NULL, "srs", "points", "50"), GMSS_E_ARG,
              "audit: options_set NULL (%s)", gmss_last_error());
    /* stages: NULL out, mismatched objects */
    gmss_recovery *rx = NULL;
    gmss_accels *ax = NULL;
    gmss_bounds *bx = NULL;
    gmss_spectra *spx = NULL;
    AUDIT_BAD(gmss_recover(s, lv, o, NULL), GMSS_E_ARG,
              "audit: recover NULL out (%s)", gmss_last_error());
    AUDIT_BAD(gmss_accelerations(s, NULL, h, o, &ax), GMSS_E_ARG,
              "audit: accelerations NULL recovery (%s)", gmss_last_error());
    AUDIT_BAD(gmss_srs(s, NULL, sc, o, &spx), GMSS_E_ARG,
              "audit: srs NULL accelerations (%s)", gmss_last_error());
    AUDIT_BAD(gmss_bound(s, NULL, sc, o, &bx), GMSS_E_ARG,
              "audit: bound NULL accelerations (%s)", gmss_last_error());
    CHECK(!ax && !spx && !bx, "audit: no object after an error");
    /* release before use: each input destroyed as soon as the next stage
       holds it; the results must be those of the sample's chain bit for
       bit (ASan: no use after free) */
    CHECK_CALL(gst_ = gmss_lvmodes_create(C, oc, xc, pc, Sd, od, xd, md, Mid,
                                          NULL, NULL, &lx),
               gst_ == GMSS_OK, "audit: LV from arrays (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_recover(s, lx, o, &rx), gst_ == GMSS_OK,
               "audit: recover (%s)", gmss_last_error());
    gmss_lvmodes_destroy(lx);
    lx = NULL;
    gmss_history_destroy(hx);
    hx = NULL;
    double *qd = malloc(nt * nm * sizeof *qd), *q = malloc(nt * nm * 8);
    CHECK_CALL(gst_ = gmss_history_copy(h, nt * nm, NULL, qd, q),
               gst_ == GMSS_OK &&
                   gmss_history_create("thrust", nt, nm, dt, qdd, qd, q,
                                       &hx) == GMSS_OK,
               "audit: the history again, with q and qd (%s)",
               gmss_last_error());
    free(qd);
    free(q);
    CHECK_CALL(gst_ = gmss_accelerations(s, rx, hx, o, &ax), gst_ == GMSS_OK,
               "audit: accelerations after the LV mode set was released "
               "(%s)", gmss_last_error());
    gmss_recovery_destroy(rx);
    gmss_history_destroy(hx);
    hx = NULL;
    CHECK_CALL(gst_ = gmss_spacecraft_create(S, os, xs, ms, Mii, &sx),
               gst_ == GMSS_OK, "audit: spacecraft (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_bound(s, ax, sx, o, &bx), gst_ == GMSS_OK &&
                   gmss_srs(s, ax, sx, o, &spx) == GMSS_OK,
               "audit: bound and srs after the recovery and the history "
               "were released (%s)", gmss_last_error());
    gmss_spacecraft_destroy(sx);
    gmss_accels_destroy(ax);
    size_t nc2 = 0, S2 = 0;
    gmss_bounds_info(bx, &nc2, &S2, NULL);
    CHECK(nc2 == ncase && S2 == S, "audit: %zu cases of %zu modes", nc2, S2);
    double *q1 = malloc(S * sizeof *q1), *q2 = malloc(S * sizeof *q2);
    size_t d = 0;
    for (size_t k = 0; bx && k < ncase && nc2 == ncase; k++) {
        gmss_bounds_qs_copy(bx, k, S, q1);
        gmss_bounds_qs_copy(b_ref, k, S, q2);
        size_t first;
        d += ndiff(q1, q2, S, &first);
    }
    CHECK(d == 0, "audit: Q_s of every case bit for bit those of the "
          "sample's chain (%zu differ)", d);
    double *t1 = malloc(nrow * ncol * sizeof *t1),
           *t2 = malloc(nrow * ncol * sizeof *t2);
    size_t first = 0;
    CHECK(spx && gmss_spectra_copy(spx, nrow * ncol, t1) == GMSS_OK &&
              gmss_spectra_copy(sp_ref, nrow * ncol, t2) == GMSS_OK &&
              ndiff(t1, t2, nrow * ncol, &first) == 0,
          "audit: the v0 table bit for bit");
    gmss_bounds_destroy(bx);
    gmss_spectra_destroy(spx);
    free(q1);
    free(q2);
    free(t1);
    free(t2);
    free(oc);
    free(xc);
    free(pc);
    free(od);
    free(xd);
    free(md);
    free(os);
    free(xs);
    free(ms);
    free(qdd);
}

/* session 11: the job's rigid-mass tables through the stage readers: a
 * negative T1 mass in dummy_rigid_mass and a non-symmetric
 * spacecraft_rigid_mass are GMSS_E_FORMAT naming the file (before: the
 * first ran the recovery and the bound without a word) */
static void stage_audit_job(gmss_session *s, const char *dir,
                            const char *job) {
    char p[700], q[700], jb[700];
    static const char *const row6[6] = {
        "-1625,0,0,0,0,0\n", "0,1625,0,0,0,0\n", "0,0,1625,0,0,0\n",
        "0,0,0,100,0,0\n",   "0,0,0,0,100,0\n",  "0,0,0,0,0,100\n"};
    snprintf(p, sizeof p, "%s/neg_mass.csv", dir);
    FILE *f = fopen(p, "w");
    if (f) {
        fputs("T1,T2,T3,R1,R2,R3\n", f);
        for (int k = 0; k < 6; k++)
            fputs(row6[k], f);
        fclose(f);
    }
    snprintf(q, sizeof q, "%s/asym_mass.csv", dir);
    f = fopen(q, "w");
    if (f) {
        fputs("T1,T2,T3,R1,R2,R3\n1625,0,0,0,0,5\n", f);
        for (int k = 1; k < 6; k++)
            fputs(row6[k], f);
        fclose(f);
    }
    /* the sample job with one table replaced: a copy of its text */
    FILE *in = fopen(job, "r");
    char line[1024];
    for (int v = 0; v < 2 && in; v++) {
        snprintf(jb, sizeof jb, "%s/audit%d.ini", dir, v);
        FILE *out = fopen(jb, "w");
        rewind(in);
        while (out && fgets(line, sizeof line, in)) {
            if (v == 0 && strncmp(line, "dummy_rigid_mass", 16) == 0)
                fprintf(out, "dummy_rigid_mass = neg_mass.csv\n");
            else if (v == 1 && strncmp(line, "spacecraft_rigid_mass", 21) == 0)
                fprintf(out, "spacecraft_rigid_mass = asym_mass.csv\n");
            else
                fputs(line, out);
        }
        if (out)
            fclose(out);
        gmss_lvmodes *lx = NULL;
        gmss_spacecraft *sx = NULL;
        if (v == 0)
            CHECK_CALL(gst_ = gmss_lvmodes_from_job(s, jb, &lx),
                       err_is(gst_, GMSS_E_FORMAT) &&
                           strstr(gmss_last_error(), "neg_mass.csv") &&
                           strstr(gmss_last_error(), "(T1) = -1625 is "
                                                     "negative") && !lx,
                       "audit: dummy_rigid_mass with T1 = -1625: %s",
                       gmss_last_error());
        else
            CHECK_CALL(gst_ = gmss_spacecraft_from_job(s, jb, &sx),
                       err_is(gst_, GMSS_E_FORMAT) &&
                           strstr(gmss_last_error(), "asym_mass.csv") &&
                           strstr(gmss_last_error(), "not symmetric") && !sx,
                       "audit: spacecraft_rigid_mass not symmetric: %s",
                       gmss_last_error());
        gmss_lvmodes_destroy(lx);
        gmss_spacecraft_destroy(sx);
    }
    if (in)
        fclose(in);
}

/* ---- session 12 (stages3): truncation data and a Craig-Bampton
 * spacecraft from arrays ---------------------------------------------- */

/* A spacecraft from arrays with sc0's modes and recovery rows (the
 * getters); with_trunc: also its truncation data (phi_R, DTM_static,
 * LTM_static through the truncation getters) */
static gmss_spacecraft *sc_copy_rows(const gmss_spacecraft *sc0,
                                     int with_trunc) {
    size_t S = 0, np = 0, ne = 0, ni = 0, nltm = 0;
    int hp = 0, hd = 0;
    gmss_spacecraft_info(sc0, &S, NULL);
    gmss_spacecraft_rows_info(sc0, &np, &ne);
    gmss_spacecraft_truncation_info(sc0, &hp, &hd, &nltm, &ni);
    double *o = malloc(S * sizeof *o), *x = malloc(S * sizeof *x),
           *m = malloc(6 * S * sizeof *m), M[36];
    int32_t *grid = malloc((np + 1) * sizeof *grid);
    double *shp = malloc((S * np * 6 + 1) * sizeof *shp);
    gmss_spacecraft *sc = NULL;
    int ok = gmss_spacecraft_copy(sc0, 6 * S, o, x, m, M) == GMSS_OK &&
             gmss_spacecraft_create(S, o, x, m, M, &sc) == GMSS_OK &&
             gmss_spacecraft_shapes_copy(sc0, np, grid, S * np * 6, shp) ==
                 GMSS_OK &&
             gmss_spacecraft_set_shapes(sc, np, grid, shp) == GMSS_OK;
    if (ok && with_trunc) {
        double *phi = malloc((np * 36 + 1) * sizeof *phi);
        double *dtm = malloc((np * 6 * ni + 1) * sizeof *dtm);
        ok = gmss_spacecraft_truncation_copy(sc0, hp ? np * 36 : 0,
                                             hp ? phi : NULL,
                                             hd ? np * 6 * ni : 0,
                                             hd ? dtm : NULL) == GMSS_OK &&
             gmss_spacecraft_set_truncation(sc, ni == 6 ? "123456" : NULL,
                                            hp ? phi : NULL,
                                            hd ? dtm : NULL) == GMSS_OK;
        free(phi);
        free(dtm);
    }
    for (size_t blk = 0; ok && blk < ne; blk++) {
        const char *et = NULL, *cn[64];
        int32_t nc = 0;
        int64_t nit = 0;
        gmss_spacecraft_elem_info(sc0, blk, &et, &nc, &nit);
        for (int32_t c = 0; c < nc && c < 64; c++)
            gmss_spacecraft_elem_component(sc0, blk, c, &cn[c]);
        size_t nv = S * (size_t)nit * (size_t)nc;
        size_t nl = ni * (size_t)nit * (size_t)nc;
        int32_t *eid = malloc(((size_t)nit + 1) * sizeof *eid),
                *sb = malloc(((size_t)nit + 1) * sizeof *sb);
        double *val = malloc((nv + 1) * sizeof *val),
               *ltm = malloc((nl + 1) * sizeof *ltm);
        ok = nc <= 64 &&
             gmss_spacecraft_elem_copy(sc0, blk, (size_t)nit, eid, sb, nv,
                                       val) == GMSS_OK &&
             gmss_spacecraft_add_elements(sc, et, (size_t)nc, cn,
                                          (size_t)nit, eid, sb,
                                          val) == GMSS_OK;
        gmss_status g = ok && with_trunc
                            ? gmss_spacecraft_ltm_static_copy(sc0, blk, nl,
                                                              ltm)
                            : GMSS_E_NOTFOUND;
        if (g == GMSS_OK)
            ok = gmss_spacecraft_set_ltm_static(sc, blk, ltm) == GMSS_OK;
        free(eid);
        free(sb);
        free(val);
        free(ltm);
    }
    free(o);
    free(x);
    free(m);
    free(grid);
    free(shp);
    if (!ok) {
        fprintf(stderr, "# sc_copy_rows: %s\n", gmss_last_error());
        gmss_spacecraft_destroy(sc);
        return NULL;
    }
    return sc;
}

/* largest |x - y| of two bounds' member-load and grid bounds, relative
 * to each case's largest |y| (NAN when their shapes differ) */
static double bounds_pair_rel(const gmss_bounds *x, const gmss_bounds *y) {
    size_t nx = 0, ny = 0;
    gmss_bounds_info(x, &nx, NULL, NULL);
    gmss_bounds_info(y, &ny, NULL, NULL);
    if (nx != ny)
        return NAN;
    double worst = 0;
    for (size_t k = 0; k < nx; k++) {
        size_t gx = 0, ex = 0, gy = 0, ey = 0;
        gmss_bounds_resultset(x, k, NULL, &gx, &ex);
        gmss_bounds_resultset(y, k, NULL, &gy, &ey);
        if (gx != gy || ex != ey)
            return NAN;
        for (size_t e = 0; e < ex; e++) {
            int32_t nc = 0;
            int64_t ni = 0;
            gmss_bounds_elem_info(x, k, e, NULL, &nc, &ni);
            size_t n = (size_t)ni * (size_t)nc;
            double *u = malloc((n + 1) * sizeof *u),
                   *w = malloc((n + 1) * sizeof *w), big = 0, d = 0;
            if (gmss_bounds_elem_copy(x, k, e, 0, NULL, NULL, n, u) ||
                gmss_bounds_elem_copy(y, k, e, 0, NULL, NULL, n, w))
                d = NAN;
            for (size_t j = 0; j < n; j++)
                if (isfinite(w[j])) {
                    big = fmax(big, fabs(w[j]));
                    d = fmax(d, fabs(u[j] - w[j]));
                }
            worst = fmax(worst, big > 0 ? d / big : d);
            free(u);
            free(w);
        }
        for (size_t g = 0; g < gx; g++) {
            size_t np = 0;
            gmss_bounds_grid_info(x, k, g, NULL, &np);
            double *u = malloc((6 * np + 1) * sizeof *u),
                   *w = malloc((6 * np + 1) * sizeof *w), big = 0, d = 0;
            if (gmss_bounds_grid_copy(x, k, g, 0, NULL, 6 * np, u) ||
                gmss_bounds_grid_copy(y, k, g, 0, NULL, 6 * np, w))
                d = NAN;
            for (size_t j = 0; j < 6 * np; j++) {
                big = fmax(big, fabs(w[j]));
                d = fmax(d, fabs(u[j] - w[j]));
            }
            worst = fmax(worst, big > 0 ? d / big : d);
            free(u);
            free(w);
        }
    }
    return worst;
}

static void stages3_truncation(gmss_session *s, const gmss_accels *acc,
                               const gmss_spacecraft *sc0) {
    /* the entry table's session-12 block, through its members */
    const gmss_api *api = gmss_plugin_entry();
    CHECK(api->struct_size >= offsetof(gmss_api, spacecraft_ltm_static_copy) +
                                  sizeof api->spacecraft_ltm_static_copy &&
              api->spacecraft_create_cb == gmss_spacecraft_create_cb &&
              api->spacecraft_set_truncation ==
                  gmss_spacecraft_set_truncation &&
              api->spacecraft_set_ltm_static ==
                  gmss_spacecraft_set_ltm_static &&
              api->spacecraft_truncation_info ==
                  gmss_spacecraft_truncation_info &&
              api->spacecraft_truncation_copy ==
                  gmss_spacecraft_truncation_copy &&
              api->spacecraft_ltm_static_copy ==
                  gmss_spacecraft_ltm_static_copy,
          "gmss_api (%zu bytes): the six session-12 entries are the "
          "functions", api->struct_size);
    int hp = -1, hd = -1;
    size_t nltm = 0, ni = 0, np = 0, ne = 0;
    gmss_spacecraft_truncation_info(sc0, &hp, &hd, &nltm, &ni);
    gmss_spacecraft_rows_info(sc0, &np, &ne);
    CHECK(hp == 1 && hd == 1 && nltm == ne && ne > 0 && ni == 6,
          "the job's spacecraft: truncation data phi_R %d, DTM_static %d, "
          "LTM_static in %zu of %zu element blocks, %zu interface "
          "components", hp, hd, nltm, ne, ni);
    gmss_spacecraft *st = sc_copy_rows(sc0, 1), *sn = sc_copy_rows(sc0, 0);
    CHECK(st && sn, "spacecraft from arrays with the job's rows, with and "
          "without its truncation data (%s)", gmss_last_error());
    if (!st || !sn) {
        gmss_spacecraft_destroy(st);
        gmss_spacecraft_destroy(sn);
        return;
    }
    {
        int hp2 = -1, hd2 = -1;
        size_t nl2 = 0, ni2 = 0;
        gmss_spacecraft_truncation_info(st, &hp2, &hd2, &nl2, &ni2);
        CHECK(hp2 == hp && hd2 == hd && nl2 == nltm && ni2 == ni,
              "truncation_info of the spacecraft from arrays = the job's "
              "(%d %d %zu %zu)", hp2, hd2, nl2, ni2);
    }
    gmss_options *o = sample_options(); /* truncation = on (default) */
    gmss_bounds *bt = NULL, *bj = NULL, *bn = NULL;
    CHECK_CALL(gst_ = gmss_bound(s, acc, st, o, &bt),
               gst_ == GMSS_OK && gmss_bound(s, acc, sc0, o, &bj) == GMSS_OK &&
                   gmss_bound(s, acc, sn, o, &bn) == GMSS_OK,
               "bound, truncation on: spacecraft from arrays with truncation "
               "data, the job's, from arrays without (%s)", gmss_last_error());
    if (bt && bj && bn) {
        size_t nb = 0, nv = bounds_pair_compare(bt, bj, &nb);
        CHECK(nv > 4 * 120 && nb == 0,
              "truncation on: the spacecraft from arrays with the job's "
              "truncation data vs the job's spacecraft: %zu Q_s, member-load "
              "and grid bounds, %zu differ bitwise", nv, nb);
        size_t nb2 = 0;
        bounds_pair_compare(bn, bj, &nb2);
        CHECK(nb2 > 0, "without the truncation data the same spacecraft "
              "gives other bounds (%zu of %zu values differ: the data are "
              "used)", nb2, nv);
        gmss_verification *vt = NULL, *vj = NULL;
        CHECK_CALL(gst_ = gmss_verify(s, bt, &vt),
                   gst_ == GMSS_OK && gmss_verify(s, bj, &vj) == GMSS_OK,
                   "verify, truncation on, both (%s)", gmss_last_error());
        if (vt && vj) {
            size_t n1 = 0, n2 = 0, nd = 0;
            gmss_verification_info(vt, NULL, &n1, NULL);
            gmss_verification_info(vj, NULL, &n2, NULL);
            double *p1 = malloc((n1 + 1) * sizeof *p1),
                   *p2 = malloc((n2 + 1) * sizeof *p2);
            gmss_verification_rows_copy(vt, n1, NULL, NULL, NULL, p1);
            gmss_verification_rows_copy(vj, n2, NULL, NULL, NULL, p2);
            size_t first = 0;
            nd = n1 == n2 ? ndiff(p1, p2, n1, &first) : 1;
            CHECK(n1 > 100 && nd == 0,
                  "verify, truncation on: %zu output rows' exact peaks of "
                  "the spacecraft from arrays = the job's, %zu differ "
                  "bitwise", n1, nd);
            free(p1);
            free(p2);
        }
        gmss_verification_destroy(vt);
        gmss_verification_destroy(vj);
    }
    /* errors */
    double z[36] = {0};
    CHECK_CALL(gst_ = gmss_spacecraft_set_truncation((gmss_spacecraft *)sc0,
                                                     NULL, NULL, NULL),
               err_is(gst_, GMSS_E_ARG) &&
                   strstr(gmss_last_error(), "read from"),
               "set_truncation on the job's spacecraft is GMSS_E_ARG (%s)",
               gmss_last_error());
    CHECK_CALL(gst_ = gmss_spacecraft_set_truncation(st, NULL, z, NULL),
               err_is(gst_, GMSS_E_ARG), "set_truncation on a spacecraft a "
               "result holds (or twice) is GMSS_E_ARG (%s)",
               gmss_last_error());
    {
        double om = 10, xi = 0.01, msi[6] = {1, 0, 0, 0, 0, 0};
        double Mi[36] = {0};
        for (int i = 0; i < 6; i++)
            Mi[7 * i] = 2;
        gmss_spacecraft *x = NULL;
        gmss_spacecraft_create(1, &om, &xi, msi, Mi, &x);
        CHECK_CALL(gst_ = gmss_spacecraft_set_truncation(x, NULL, z, NULL),
                   err_is(gst_, GMSS_E_ARG) &&
                       strstr(gmss_last_error(), "shapes first"),
                   "set_truncation before the shapes is GMSS_E_ARG (%s)",
                   gmss_last_error());
        double sh[6] = {1, 0, 0, 0, 0, 0}, nanv[36];
        for (int i = 0; i < 36; i++)
            nanv[i] = i == 9 ? NAN : 0;
        gmss_spacecraft_set_shapes(x, 1, (int32_t[]){7}, sh);
        CHECK_CALL(gst_ = gmss_spacecraft_set_ltm_static(x, 0, z),
                   err_is(gst_, GMSS_E_ARG) &&
                       strstr(gmss_last_error(), "set_truncation first"),
                   "set_ltm_static before set_truncation is GMSS_E_ARG (%s)",
                   gmss_last_error());
        CHECK_CALL(gst_ = gmss_spacecraft_set_truncation(x, NULL, nanv, NULL),
                   err_is(gst_, GMSS_E_ARG) &&
                       strstr(gmss_last_error(), "phi_R[0][1][3]"),
                   "a NaN in phi_R is GMSS_E_ARG naming it (%s)",
                   gmss_last_error());
        CHECK_CALL(gst_ = gmss_spacecraft_set_truncation(x, "123", z, NULL),
                   gst_ == GMSS_OK, "set_truncation in components 123 (%s)",
                   gmss_last_error());
        gmss_bounds *bx = NULL;
        CHECK_CALL(gst_ = gmss_bound(s, acc, x, o, &bx),
                   err_is(gst_, GMSS_E_ARG) && !bx &&
                       strstr(gmss_last_error(), "interface components"),
                   "truncation data in components 123 with an LV mode set "
                   "of 123456 is GMSS_E_ARG (%s)", gmss_last_error());
        gmss_spacecraft_destroy(x);
    }
    gmss_bounds_destroy(bt);
    gmss_bounds_destroy(bj);
    gmss_bounds_destroy(bn);
    gmss_options_destroy(o);
    gmss_spacecraft_destroy(st);
    gmss_spacecraft_destroy(sn);
}

/* The job's spacecraft (its modes, shapes at unit modal mass, element
 * forces, phi_R from its geometry) written as the Craig-Bampton model
 * whose q-set is those modes: K = diag(0_6, omega_s^2), M = [M_ii m_si^T;
 * m_si I], MUG1 = [phi_R | shapes], MEF1 = [0 | modal forces] (a rigid
 * motion loads no member).  *spec gets the arrays (row-major), the files
 * (binary OP4, the fixture writer; label CSVs) go into dir. */
typedef struct cbfix {
    size_t n, nd, nf;
    double *K, *M, *D, *F;
    int32_t *dg, *dc, *fe;
    char (*ft)[16], (*fc)[16];
    const char **ftp, **fcp;
    double *xi;
} cbfix;

static void cbfix_free(cbfix *c) {
    free(c->K);
    free(c->M);
    free(c->D);
    free(c->F);
    free(c->dg);
    free(c->dc);
    free(c->fe);
    free(c->ft);
    free(c->fc);
    free(c->ftp);
    free(c->fcp);
    free(c->xi);
}

static int cb_fixture(const gmss_spacecraft *sc0, const char *dir,
                      cbfix *c, gmss_cb_spec *sp) {
    memset(c, 0, sizeof *c);
    size_t S = 0, np = 0, ne = 0;
    gmss_spacecraft_info(sc0, &S, NULL);
    gmss_spacecraft_rows_info(sc0, &np, &ne);
    size_t n = 6 + S, nd = 6 * np, nf = 0;
    for (size_t b = 0; b < ne; b++) {
        int32_t nc = 0;
        int64_t ni = 0;
        gmss_spacecraft_elem_info(sc0, b, NULL, &nc, &ni);
        nf += (size_t)nc * (size_t)ni;
    }
    double *om = malloc(S * sizeof *om), *msi = malloc(6 * S * sizeof *msi),
           Mii[36];
    c->xi = malloc(S * sizeof *c->xi);
    c->n = n;
    c->nd = nd;
    c->nf = nf;
    c->K = calloc(n * n, sizeof *c->K);
    c->M = calloc(n * n, sizeof *c->M);
    c->D = calloc(nd * n, sizeof *c->D);
    c->F = calloc(nf * n + 1, sizeof *c->F);
    c->dg = malloc(nd * sizeof *c->dg);
    c->dc = malloc(nd * sizeof *c->dc);
    c->fe = malloc((nf + 1) * sizeof *c->fe);
    c->ft = calloc(nf + 1, sizeof *c->ft);
    c->fc = calloc(nf + 1, sizeof *c->fc);
    c->ftp = calloc(nf + 1, sizeof *c->ftp);
    c->fcp = calloc(nf + 1, sizeof *c->fcp);
    int32_t *grid = malloc(np * sizeof *grid);
    double *shp = malloc(S * np * 6 * sizeof *shp),
           *phi = malloc(np * 36 * sizeof *phi);
    int ok = gmss_spacecraft_copy(sc0, 6 * S, om, c->xi, msi, Mii) == 0 &&
             gmss_spacecraft_shapes_copy(sc0, np, grid, S * np * 6, shp) ==
                 0 &&
             gmss_spacecraft_truncation_copy(sc0, np * 36, phi, 0, NULL) ==
                 0;
    for (size_t i = 0; i < 6; i++)
        for (size_t j = 0; j < 6; j++)
            c->M[i * n + j] = Mii[6 * i + j];
    for (size_t k = 0; k < S; k++) {
        c->K[(6 + k) * n + 6 + k] = om[k] * om[k];
        c->M[(6 + k) * n + 6 + k] = 1;
        for (size_t i = 0; i < 6; i++)
            c->M[(6 + k) * n + i] = c->M[i * n + 6 + k] = msi[6 * k + i];
    }
    for (size_t p = 0; p < np; p++)
        for (size_t q = 0; q < 6; q++) {
            size_t r = 6 * p + q;
            c->dg[r] = grid[p];
            c->dc[r] = (int32_t)q + 1;
            for (size_t i = 0; i < 6; i++)
                c->D[r * n + i] = phi[36 * p + 6 * q + i];
            for (size_t k = 0; k < S; k++)
                c->D[r * n + 6 + k] = shp[(k * np + p) * 6 + q];
        }
    size_t r0 = 0;
    for (size_t b = 0; ok && b < ne; b++) {
        const char *et = NULL;
        int32_t nc = 0;
        int64_t ni = 0;
        gmss_spacecraft_elem_info(sc0, b, &et, &nc, &ni);
        size_t nv = S * (size_t)ni * (size_t)nc;
        int32_t *eid = malloc(((size_t)ni + 1) * sizeof *eid);
        double *val = malloc((nv + 1) * sizeof *val);
        ok = gmss_spacecraft_elem_copy(sc0, b, (size_t)ni, eid, NULL, nv,
                                       val) == 0;
        for (size_t it = 0; ok && it < (size_t)ni; it++)
            for (int32_t cc = 0; cc < nc; cc++) {
                size_t r = r0 + it * (size_t)nc + (size_t)cc;
                const char *cn = NULL;
                gmss_spacecraft_elem_component(sc0, b, cc, &cn);
                c->fe[r] = eid[it];
                snprintf(c->ft[r], 16, "%s", et);
                snprintf(c->fc[r], 16, "%s", cn);
                c->ftp[r] = c->ft[r];
                c->fcp[r] = c->fc[r];
                for (size_t k = 0; k < S; k++)
                    c->F[r * n + 6 + k] =
                        val[(k * (size_t)ni + it) * (size_t)nc + (size_t)cc];
            }
        r0 += (size_t)ni * (size_t)nc;
        free(eid);
        free(val);
    }
    /* the files: column-major for the OP4 writer */
    double *cm = malloc((n * (nd > nf ? nd : nf) + n * n + 1) * sizeof *cm),
           *cm2 = malloc((n * n + 1) * sizeof *cm2);
    char pth[700];
    fx_op4_opts oo = {1, 0, 0, 2, FX_OP4_DENSE};
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            cm[i + n * j] = c->K[i * n + j];
            cm2[i + n * j] = c->M[i * n + j];
        }
    fx_op4_matrix km[2] = {{"KAA", (int)n, (int)n, 6, cm},
                           {"MAA", (int)n, (int)n, 6, cm2}};
    snprintf(pth, sizeof pth, "%s/cb_kaa.op4", dir);
    ok = ok && fx_op4_write(pth, km, 2, &oo) == 0;
    for (size_t r = 0; r < nd; r++)
        for (size_t j = 0; j < n; j++)
            cm[r + nd * j] = c->D[r * n + j];
    fx_op4_matrix md = {"MUG1", (int)nd, (int)n, 2, cm};
    snprintf(pth, sizeof pth, "%s/cb_mug1.op4", dir);
    ok = ok && fx_op4_write(pth, &md, 1, &oo) == 0;
    for (size_t r = 0; r < nf; r++)
        for (size_t j = 0; j < n; j++)
            cm[r + nf * j] = c->F[r * n + j];
    fx_op4_matrix mf = {"MEF1", (int)nf, (int)n, 2, cm};
    snprintf(pth, sizeof pth, "%s/cb_mef1.op4", dir);
    ok = ok && fx_op4_write(pth, &mf, 1, &oo) == 0;
    snprintf(pth, sizeof pth, "%s/cb_mug1.csv", dir);
    FILE *f = fopen(pth, "w");
    if (f) {
        fprintf(f, "grid,component\n");
        for (size_t r = 0; r < nd; r++)
            fprintf(f, "%d,%d\n", c->dg[r], c->dc[r]);
        ok = fclose(f) == 0 && ok;
    }
    snprintf(pth, sizeof pth, "%s/cb_mef1.csv", dir);
    FILE *g = fopen(pth, "w");
    if (g) {
        fprintf(g, "element,type,component\n");
        for (size_t r = 0; r < nf; r++)
            fprintf(g, "%d,%s,%s\n", c->fe[r], c->ft[r], c->fc[r]);
        ok = fclose(g) == 0 && ok;
    }
    ok = ok && f && g;
    static const int32_t bset[6] = {0, 1, 2, 3, 4, 5};
    memset(sp, 0, sizeof *sp);
    sp->struct_size = sizeof *sp;
    sp->n = n;
    sp->K = c->K;
    sp->M = c->M;
    sp->nb = 6;
    sp->bset = bset;
    sp->xi_s = c->xi;
    sp->ndisp = nd;
    sp->disp_otm = c->D;
    sp->disp_grid = c->dg;
    sp->disp_comp = c->dc;
    sp->nforce = nf;
    sp->force_otm = c->F;
    sp->force_eid = c->fe;
    sp->force_type = c->ftp;
    sp->force_comp = c->fcp;
    free(om);
    free(msi);
    free(grid);
    free(shp);
    free(phi);
    free(cm);
    free(cm2);
    return ok;
}

/* A variant of the job: its spacecraft_modes line replaced by sc_lines,
 * its spacecraft_ltm kept (keep_ltm) or dropped, outputs named base */
static int job_variant(const char *job, const char *out_path,
                       const char *sc_lines, const char *base, int drop_ltm) {
    FILE *in = fopen(job, "r"), *out = fopen(out_path, "w");
    char line[1024];
    int ok = in && out;
    while (ok && fgets(line, sizeof line, in)) {
        if (strncmp(line, "spacecraft_modes", 16) == 0) {
            fprintf(out, "%s\n", sc_lines);
            continue;
        }
        if (drop_ltm && strncmp(line, "spacecraft_ltm", 14) == 0)
            continue;
        if (strncmp(line, "basename", 8) == 0) {
            fprintf(out, "basename = %s\n", base);
            continue;
        }
        fputs(line, out);
    }
    if (in)
        fclose(in);
    if (out)
        ok = fclose(out) == 0 && ok;
    return ok;
}

/* samples/sample_seed.ini with the spacecraft as the CB files of
 * cb_fixture (its table for the damping, its rigid mass compared),
 * keeping keep modes, outputs named gmss_cb<keep> */
static int cb_job(const char *job, const char *cbjob, int keep) {
    char lines[1024], base[32];
    snprintf(lines, sizeof lines,
             "spacecraft_cb_k = cb_kaa.op4\n"
             "spacecraft_cb_m = cb_kaa.op4\n"
             "spacecraft_cb_bset = 1-6\n"
             "spacecraft_otm_disp = cb_mug1.op4\n"
             "spacecraft_otm_disp_rows = cb_mug1.csv\n"
             "spacecraft_otm_force = cb_mef1.op4\n"
             "spacecraft_otm_force_rows = cb_mef1.csv%s%.0d",
             keep ? "\nspacecraft_cb_keep_modes = " : "", keep);
    snprintf(base, sizeof base, "gmss_cb%d", keep);
    return job_variant(job, cbjob, lines, base, 1);
}

static void stages3_cb(gmss_session *s, const gmss_accels *acc,
                       const gmss_spacecraft *sc0, const char *dir,
                       const char *job) {
    cbfix fx;
    gmss_cb_spec sp;
    int ok = cb_fixture(sc0, dir, &fx, &sp);
    CHECK(ok, "the job's spacecraft as a CB model: K, M %zu x %zu, MUG1 "
          "%zu rows, MEF1 %zu rows, as arrays and binary OP4 files",
          fx.n, fx.n, fx.nd, fx.nf);
    gmss_options *o = sample_options(); /* truncation on */
    for (int pass = 0; ok && pass < 2; pass++) {
        int keep = pass ? 20 : 0;
        char cbj[700], h5[700];
        snprintf(cbj, sizeof cbj, "%s/cb%d.ini", dir, keep);
        snprintf(h5, sizeof h5, "%s/gmss_cb%d.h5", dir, keep);
        CHECK(cb_job(job, cbj, keep), "CB job %s written", cbj);
        const char *sum = NULL;
        CHECK_CALL(gst_ = gmss_run_job(s, cbj, &sum), gst_ == GMSS_OK,
                   "gmss_run_job: the sample with the CB spacecraft, keep "
                   "%d (%s)", keep, gmss_last_error());
        sp.keep_modes = (size_t)keep;
        gmss_spacecraft *sa = NULL, *sj = NULL;
        CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&sp, &sa),
                   gst_ == GMSS_OK, "spacecraft_create_cb, keep %d (%s)",
                   keep, gmss_last_error());
        CHECK_CALL(gst_ = gmss_spacecraft_from_job(s, cbj, &sj),
                   gst_ == GMSS_OK, "spacecraft_from_job of the CB job (%s)",
                   gmss_last_error());
        if (!sa || !sj) {
            gmss_spacecraft_destroy(sa);
            gmss_spacecraft_destroy(sj);
            continue;
        }
        size_t Sa = 0, Sj = 0, npa = 0, nea = 0, npj = 0, nej = 0, nla = 0,
               nlj = 0;
        int hpa = 0, hda = 0;
        gmss_spacecraft_info(sa, &Sa, NULL);
        gmss_spacecraft_info(sj, &Sj, NULL);
        gmss_spacecraft_rows_info(sa, &npa, &nea);
        gmss_spacecraft_rows_info(sj, &npj, &nej);
        gmss_spacecraft_truncation_info(sa, &hpa, &hda, &nla, NULL);
        gmss_spacecraft_truncation_info(sj, NULL, NULL, &nlj, NULL);
        CHECK(Sa == Sj && Sa == (keep ? 20u : fx.n - 6) && npa == npj &&
                  nea == nej && hpa == 1 && hda == 1 && nla == nea &&
                  nlj == nla,
              "CB from arrays: %zu modes, %zu points, %zu element blocks, "
              "phi_R, DTM_static, LTM_static in %zu blocks; as the job's",
              Sa, npa, nea, nla);
        /* the modal quantities bitwise */
        {
            double *a1 = malloc(8 * Sa * sizeof *a1), *a2 =
                malloc(8 * Sa * sizeof *a2), M1[36], M2[36];
            gmss_spacecraft_copy(sa, 6 * Sa, a1, a1 + Sa, a1 + 2 * Sa, M1);
            gmss_spacecraft_copy(sj, 6 * Sa, a2, a2 + Sa, a2 + 2 * Sa, M2);
            size_t first = 0, d = ndiff(a1, a2, 8 * Sa, &first) +
                                 ndiff(M1, M2, 36, &first);
            CHECK(d == 0, "CB from arrays vs the job's CB route: omega_s, "
                  "xi_s, m_si, M_ii bitwise (%zu differ)", d);
            free(a1);
            free(a2);
        }
        gmss_bounds *ba = NULL, *bj = NULL;
        CHECK_CALL(gst_ = gmss_bound(s, acc, sa, o, &ba),
                   gst_ == GMSS_OK && gmss_bound(s, acc, sj, o, &bj) == 0,
                   "bound (truncation on) on both (%s)", gmss_last_error());
        if (ba && bj) {
            size_t nb = 0, nv = bounds_pair_compare(ba, bj, &nb);
            CHECK(nv > 4 * 120 && nb == 0,
                  "keep %d: the CB spacecraft from arrays vs the CB job's: "
                  "%zu Q_s, member-load and grid bounds, %zu differ "
                  "bitwise", keep, nv, nb);
            char w[512];
            size_t nbad = 0, ncv = bounds_sets_compare(s, ba, h5, &nbad, w,
                                                       sizeof w);
            CHECK(ncv > 4 * 120 && nbad == 0,
                  "keep %d: member-load and grid bounds of the CB "
                  "spacecraft from arrays vs the CB job's HDF5 (%s): %zu "
                  "values, %zu differ bitwise %s", keep, h5, ncv, nbad, w);
        }
        if (ba && !keep) {
            /* an acceleration OTM (pyYeti ATM) from arrays: the MUG1 rows
               split into a displacement OTM of the first 6 points and an
               ATM of the points from the 5th on (two shared): its rows
               join the displacement OTM's, so the same spacecraft */
            gmss_cb_spec sx = sp;
            size_t nd = 36 < fx.nd ? 36 : fx.nd, a0 = 24;
            sx.ndisp = nd;
            sx.naccel = fx.nd - a0;
            /* its own copy of the rows (the bad-row check below changes
               one of the ATM's, not the MUG1's) */
            double *atm = malloc((fx.nd - a0) * fx.n * sizeof *atm);
            memcpy(atm, fx.D + a0 * fx.n, (fx.nd - a0) * fx.n * sizeof *atm);
            sx.accel_otm = atm;
            sx.accel_grid = fx.dg + a0;
            sx.accel_comp = fx.dc + a0;
            gmss_spacecraft *sx_sc = NULL;
            gmss_bounds *bx = NULL;
            CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&sx, &sx_sc),
                       gst_ == GMSS_OK &&
                           gmss_bound(s, acc, sx_sc, o, &bx) == GMSS_OK,
                       "CB from arrays with MUG1 rows 1..%zu and an ATM of "
                       "rows %zu..%zu (%s)", nd, a0 + 1, fx.nd,
                       gmss_last_error());
            if (bx) {
                size_t nb = 0, nv = bounds_pair_compare(bx, ba, &nb);
                CHECK(nv > 4 * 120 && nb == 0,
                      "CB from arrays, the output rows split into MUG1 and "
                      "ATM: %zu Q_s, member-load and grid bounds = the "
                      "whole MUG1's, %zu differ bitwise", nv, nb);
            }
            gmss_bounds_destroy(bx);
            gmss_spacecraft_destroy(sx_sc);
            sx_sc = NULL;
            atm[5 * fx.n + 20] += 1e-3; /* the 5th point's R3, shared */
            CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&sx, &sx_sc),
                       err_is(gst_, GMSS_E_FORMAT) && !sx_sc &&
                           strstr(gmss_last_error(), "acceleration OTM"),
                       "an ATM row off by 1e-3 from the shared MUG1 row is "
                       "GMSS_E_FORMAT naming both (%s)", gmss_last_error());
            free(atm);
            /* independent: the modal route with the LTM run (a physical
               static solution) vs the CB model's own static part over its
               complete q-set (a modal sum) */
            gmss_bounds *b0 = NULL;
            if (gmss_bound(s, acc, sc0, o, &b0) == GMSS_OK) {
                double rel = bounds_pair_rel(ba, b0);
                CHECK(rel <= CB_MODAL_RTOL,
                      "CB from arrays (all %zu modes) vs the modal route "
                      "with its LTM run, truncation on: member-load and "
                      "grid bounds within %.3g of each quantity's largest "
                      "(<= %g)", Sa, rel, CB_MODAL_RTOL);
            }
            gmss_bounds_destroy(b0);
        }
        gmss_bounds_destroy(ba);
        gmss_bounds_destroy(bj);
        if (!keep) {
            CHECK_CALL(gst_ = gmss_spacecraft_set_shapes(
                           sa, 1, (int32_t[]){1}, fx.D),
                       err_is(gst_, GMSS_E_ARG) &&
                           strstr(gmss_last_error(), "Craig-Bampton"),
                       "set_shapes on a CB spacecraft is GMSS_E_ARG (%s)",
                       gmss_last_error());
        }
        gmss_spacecraft_destroy(sa);
        gmss_spacecraft_destroy(sj);
    }
    /* bad specs */
    if (ok) {
        gmss_spacecraft *x = NULL;
        gmss_cb_spec b = sp;
        b.struct_size = 8;
        CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&b, &x),
                   err_is(gst_, GMSS_E_ARG) && !x &&
                       strstr(gmss_last_error(), "struct_size"),
                   "create_cb: struct_size 8 is GMSS_E_ARG (%s)",
                   gmss_last_error());
        b = sp;
        b.keep_modes = 0;
        double keep = fx.K[(fx.n - 1) * fx.n + 3];
        fx.K[(fx.n - 1) * fx.n + 3] = fx.K[3 * fx.n + fx.n - 1] = 1e3;
        /* K_bq (symmetric): not CB form */
        CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&b, &x),
                   err_is(gst_, GMSS_E_FORMAT) && !x &&
                       strstr(gmss_last_error(), "Craig-Bampton form"),
                   "create_cb: a K_bq term is GMSS_E_FORMAT (%s)",
                   gmss_last_error());
        fx.K[(fx.n - 1) * fx.n + 3] = fx.K[3 * fx.n + fx.n - 1] = keep;
        int32_t g = fx.dc[7];
        fx.dc[7] = 9;
        CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&b, &x),
                   err_is(gst_, GMSS_E_ARG) && !x &&
                       strstr(gmss_last_error(), "row 8"),
                   "create_cb: component 9 in disp_comp is GMSS_E_ARG "
                   "naming the row (%s)", gmss_last_error());
        fx.dc[7] = g;
        double v = fx.D[5];
        fx.D[5] = NAN;
        CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&b, &x),
                   err_is(gst_, GMSS_E_FORMAT) && !x &&
                       strstr(gmss_last_error(), "row 1 column 6"),
                   "create_cb: a NaN in the displacement OTM is "
                   "GMSS_E_FORMAT naming it (%s)", gmss_last_error());
        fx.D[5] = v;
        b.nb = 3;
        CHECK_CALL(gst_ = gmss_spacecraft_create_cb(&b, &x),
                   err_is(gst_, GMSS_E_ARG) && !x,
                   "create_cb: a b-set of 3 rows is GMSS_E_ARG (%s)",
                   gmss_last_error());
    }
    gmss_options_destroy(o);
    cbfix_free(&fx);
}

/* ---- session 12: which verify ratios are >= 1 by construction ----------
 * gmss_verification_floors_copy flags the bounds that are a floor of the
 * same coupled transient gmss_verify integrates (the response floor's
 * envelope, the massive-mode floor's Q_s).  The seed job with
 * response_floor = on, run with its verification: the run summary's
 * set_by_response_floor (members, displacements, accelerations, interface
 * force) and set_by_massive_floor of every case are the flags summed here
 * over the rows gmss verify compares, selected by this test from the
 * verification's own peaks and bounds: a finite bound and a peak above
 * 1e-9 of the largest of its block and component (grid: kind and
 * component; interface: forces, moments), and for Q_s the modes the
 * transient moves whose mass share max_i m_si^2 / M_ii(i,i) is at least
 * 0.5 % (from the spacecraft's m_si and M_ii, gmss_spacecraft_copy).
 * Before session 12 a host had no way to tell them apart. */
#define FLOORS_NEGLIGIBLE 1e-9 /* run_verify.c VERIFY_NEGLIGIBLE */
#define FLOORS_MASS_FRAC 0.005 /* run_verify.c VERIFY_MASS_FRAC */

static json_int_t js_count(json_t *jcase, const char *kind, const char *key)
{
    json_t *o = json_object_get(jcase, kind);
    json_t *n = o ? json_object_get(o, key) : NULL;
    return json_is_integer(n) ? json_integer_value(n) : -1;
}

static void floors_job(gmss_session *s, const char *dir, const char *job)
{
    char job2[700], line[1024];
    snprintf(job2, sizeof job2, "%s/sample_rf.ini", dir);
    FILE *in = fopen(job, "r"), *out = fopen(job2, "w");
    int swapped = 0;
    while (in && out && fgets(line, sizeof line, in)) {
        if (strncmp(line, "response_floor = off", 20) == 0) {
            fputs("response_floor = on\n", out);
            swapped++;
        } else
            fputs(line, out);
    }
    if (in)
        fclose(in);
    if (out)
        fclose(out);
    CHECK(swapped == 1, "floors: the seed job with response_floor = on");
    if (swapped != 1)
        return;
    const char *sum = NULL;
    gmss_session_set_param(s, GMSS_PARAM_VERIFY, 1);
    gmss_status st = gmss_run_job(s, job2, &sum);
    gmss_session_set_param(s, GMSS_PARAM_VERIFY, 0);
    json_error_t je;
    json_t *js = st == GMSS_OK && sum ? json_loads(sum, 0, &je) : NULL;
    json_t *jcases = json_object_get(
        json_object_get(json_array_get(json_object_get(js, "events"), 0),
                        "verify"),
        "cases");
    CHECK(st == GMSS_OK && json_array_size(jcases) == 4,
          "floors: the job ran with its verification, %zu cases in the "
          "summary (%s)", json_array_size(jcases), gmss_last_error());
    gmss_lvmodes *lv = NULL;
    gmss_spacecraft *sc = NULL;
    gmss_history *h = NULL;
    gmss_recovery *rec = NULL;
    gmss_accels *acc = NULL;
    gmss_bounds *b = NULL;
    gmss_verification *v = NULL;
    gmss_options *o = sample_options();
    set_opt(o, "bounds", "response_floor", "on");
    CHECK_CALL(gst_ = gmss_lvmodes_from_job(s, job2, &lv),
               gst_ == GMSS_OK &&
                   gmss_spacecraft_from_job(s, job2, &sc) == GMSS_OK &&
                   gmss_history_from_job(s, job2, 0, &h) == GMSS_OK &&
                   gmss_recover(s, lv, o, &rec) == GMSS_OK &&
                   gmss_accelerations(s, rec, h, o, &acc) == GMSS_OK &&
                   gmss_bound(s, acc, sc, o, &b) == GMSS_OK &&
                   gmss_verify(s, b, &v) == GMSS_OK,
               "floors: the stages on the job's objects, response floor "
               "on, and their verification (%s)", gmss_last_error());
    size_t S = 0, nr = 0, nc = 0;
    if (v)
        gmss_verification_info(v, &S, &nr, &nc);
    int32_t *kind = malloc((nr + 1) * sizeof *kind),
            *fr = malloc((nr + 1) * sizeof *fr),
            *fm = malloc((S + 1) * sizeof *fm);
    double *peak = malloc((nr + 1) * sizeof *peak),
           *bound = malloc((nr + 1) * sizeof *bound),
           *gmax = malloc((nr + 1) * sizeof *gmax),
           *pq = malloc((S + 1) * sizeof *pq), *om = malloc((S + 1) * 8),
           *xi = malloc((S + 1) * 8), *msi = malloc((6 * S + 1) * 8), Mii[36];
    const char **et = malloc((nr + 1) * sizeof *et),
               **cn = malloc((nr + 1) * sizeof *cn);
    int ok = v && nc == 4 && nr > 100 && jcases && kind && fr && fm && peak
             && bound && gmax && pq && om && xi && msi && et && cn
             && gmss_verification_rows_copy(v, nr, kind, NULL, NULL, peak)
                    == GMSS_OK
             && gmss_verification_peaks_copy(v, S, pq, NULL) == GMSS_OK
             && gmss_spacecraft_copy(sc, 6 * S, om, xi, msi, Mii) == GMSS_OK;
    for (size_t j = 0; ok && j < nr; j++)
        ok = gmss_verification_row_label(v, j, &et[j], &cn[j]) == GMSS_OK;
    /* the largest peak of every row's group (member: type and component;
       grid: kind and component; interface: forces or moments) */
    for (size_t j = 0; ok && j < nr; j++) {
        gmax[j] = 0;
        for (size_t i = 0; i < nr; i++) {
            int same = kind[i] == kind[j];
            if (same && kind[j] == GMSS_ITEM_INTERFACE_FORCE)
                same = (cn[i][0] == 'R') == (cn[j][0] == 'R');
            else if (same)
                same = strcmp(et[i], et[j]) == 0 && strcmp(cn[i], cn[j]) == 0;
            if (same)
                gmax[j] = fmax(gmax[j], peak[i]);
        }
    }
    static const char *const kname[5] = {"", "members", "displacements",
                                         "accelerations", "interface_force"};
    int bad = 0, nflag = 0, nmflag = 0;
    long jresp = 0, jmass = 0; /* the summary's counts, all cases */
    char why[400] = "";
    for (size_t k = 0; ok && k < nc; k++) {
        CHECK_CALL(gst_ = gmss_verification_floors_copy(v, k, nr, fr, S, fm),
                   gst_ == GMSS_OK, "floors_copy case %zu", k + 1);
        gmss_verification_rows_case_copy(v, k, nr, bound, NULL);
        int cnt[5] = {0, 0, 0, 0, 0};
        for (size_t j = 0; j < nr; j++) {
            nflag += fr[j];
            if (isfinite(bound[j]) && peak[j] > FLOORS_NEGLIGIBLE * gmax[j]
                && kind[j] >= 1 && kind[j] <= 4)
                cnt[kind[j]] += fr[j];
        }
        json_t *jc = json_array_get(jcases, k);
        for (int q = 1; q <= 4; q++) {
            json_int_t want = js_count(jc, kname[q], "set_by_response_floor");
            jresp += (long)want;
            if (want != cnt[q]) {
                bad++;
                snprintf(why, sizeof why, "case %zu %s: %d flagged, the "
                         "summary %lld", k + 1, kname[q], cnt[q],
                         (long long)want);
            }
        }
        int cm = 0;
        for (size_t q = 0; q < S; q++) {
            double share = 0;
            for (int i = 0; i < 6; i++)
                if (Mii[i * 6 + i] > 0)
                    share = fmax(share, msi[q * 6 + i] * msi[q * 6 + i]
                                            / Mii[i * 6 + i]);
            nmflag += fm[q];
            cm += fm[q] && pq[q] > 0 && share >= FLOORS_MASS_FRAC;
        }
        json_int_t want = js_count(jc, "q_s_massive", "set_by_massive_floor");
        jmass += (long)want;
        if (want != cm) {
            bad++;
            snprintf(why, sizeof why, "case %zu q_s: %d flagged, the "
                     "summary %lld", k + 1, cm, (long long)want);
        }
    }
    CHECK(ok && bad == 0 && jresp > 0 && jmass > 0,
          "floors: response-floor flags (%d rows over the cases) and "
          "massive-floor flags (%d modes), summed over the compared rows "
          "and modes, equal the summary's set_by_response_floor (%ld over "
          "the cases and kinds) and set_by_massive_floor (%ld) of every "
          "case and kind %s", nflag, nmflag, jresp, jmass, why);
    if (v) {
        CHECK_CALL(gst_ = gmss_verification_floors_copy(v, nc, nr, fr, S, fm),
                   err_is(gst_, GMSS_E_ARG), "floors_copy: case %zu of %zu "
                   "is GMSS_E_ARG (%s)", nc, nc, gmss_last_error());
        CHECK_CALL(gst_ = gmss_verification_floors_copy(v, 0, 2, fr, 0, NULL),
                   err_is(gst_, GMSS_E_ARG)
                       && strstr(gmss_last_error(), "capacity 2"),
                   "floors_copy: row capacity 2 is GMSS_E_ARG naming it (%s)",
                   gmss_last_error());
    }
    json_decref(js);
    free(kind);
    free(fr);
    free(fm);
    free(peak);
    free(bound);
    free(gmax);
    free(pq);
    free(om);
    free(xi);
    free(msi);
    free(et);
    free(cn);
    gmss_verification_destroy(v);
    gmss_bounds_destroy(b);
    gmss_accels_destroy(acc);
    gmss_recovery_destroy(rec);
    gmss_history_destroy(h);
    gmss_spacecraft_destroy(sc);
    gmss_lvmodes_destroy(lv);
    gmss_options_destroy(o);
}

int main(void) {
    const char *root = getenv("GMSS_SOURCE_ROOT");
    if (!root)
        check_skip_all("GMSS_SOURCE_ROOT not set (run through meson test)");
    /* under valgrind the sample job and the stage chain took 6 minutes
       (CI of 778c453: 369 s, the valgrind stage's last and longest test):
       the plain and the ASan + UBSan runs check this file; the runner the
       stages call is valgrinded by test_run */
    if (check_under_valgrind())
        check_skip_all("6 minutes under valgrind: the plain and ASan runs "
                       "check the stages, test_run the runner they call");
    char dir[] = "/tmp/gmss_stages_XXXXXX", job[600], p[700], ini[600];
    CHECK(mkdtemp(dir) != NULL, "scratch dir");
    gmss_session *s = NULL;
    CHECK_CALL(gst_ = gmss_session_create(&s), gst_ == GMSS_OK, "session");
    gmss_session_set_param(s, GMSS_PARAM_THREADS, 2);
    CHECK_CALL(gst_ = gmss_sample_write(s, dir), gst_ == GMSS_OK,
               "sample written (%s)", gmss_last_error());
    snprintf(ini, sizeof ini, "%s/samples/sample_seed.ini", root);
    snprintf(job, sizeof job, "%s/sample.ini", dir);
    CHECK(copy_file(ini, job) == 0, "sample_seed.ini copied");

    /* 1. the job: the whole chain with its verification (gmss verify),
       then gmss srs's tables */
    const char *sum = NULL;
    gmss_session_set_param(s, GMSS_PARAM_VERIFY, 1);
    gmss_status st = gmss_run_job(s, job, &sum);
    gmss_session_set_param(s, GMSS_PARAM_VERIFY, 0);
    CHECK(st == GMSS_OK, "gmss_run_job on the sample (%s)", gmss_last_error());
    enum { LMAX = 400, SMAX = 400, NTMAX = 20000, NCASE = 4 };
    static double fhz[LMAX], xi[LMAX], psi[6 * LMAX], qs[NCASE][SMAX];
    snprintf(p, sizeof p, "%s/gmss_sample.h5", dir);
    long L = h5_read(p, "/GMSS/RECOVERY/FREQUENCY", fhz, LMAX);
    long Lx = h5_read(p, "/GMSS/RECOVERY/DAMPING", xi, LMAX);
    long Lp = h5_read(p, "/GMSS/RECOVERY/PSI", psi, 6 * LMAX);
    CHECK(L > 0 && Lx == L && Lp == 6 * L,
          "job: %ld recovered modes in "
          "/GMSS/RECOVERY",
          L);
    long S = -1;
    for (int k = 0; k < NCASE; k++) {
        char nm[64];
        snprintf(nm, sizeof nm, "/GMSS/BOUND/CASE%d/Q_S", k + 1);
        long n = h5_read(p, nm, qs[k], SMAX);
        CHECK(n > 0 && (S < 0 || n == S), "job: %s, %ld modes", nm, n);
        S = n;
    }
    int32_t nr = 0, nc = 0, vr = 0, vc = 0;
    snprintf(p, sizeof p, "%s/gmss_sample_thrust_qddot.csv", dir);
    double *qcsv = csv_read(s, p, &nr, &nc);
    CHECK(qcsv && nc == L + 1, "job: %s, %d x %d", p, nr, nc);
    /* gmss srs's v0 table: a second run of the job (under valgrind the
       plain and ASan runs compare it; the stage's spectra still run) */
    const int vg = check_under_valgrind();
    double *vcsv = NULL;
    if (!vg) {
        CHECK_CALL(gst_ = gmss_session_set_param(s, GMSS_PARAM_RUN_STOP, 3),
                   gst_ == GMSS_OK, "run stop: srs");
        st = gmss_run_job(s, job, &sum);
        CHECK(st == GMSS_OK, "gmss_run_job (srs) on the sample (%s)",
              gmss_last_error());
        snprintf(p, sizeof p, "%s/gmss_sample_thrust_v0.csv", dir);
        vcsv = csv_read(s, p, &vr, &vc);
        CHECK(vcsv && vr == L && vc == 11, "job: %s, %d x %d", p, vr, vc);
    }
    gmss_session_set_param(s, GMSS_PARAM_RUN_STOP, 0);

    /* 2. the same deliveries as objects (the runner's readers), their
     * arrays through the bulk getters, new objects from those arrays */
    gmss_lvmodes *lv0 = NULL, *lv = NULL;
    gmss_spacecraft *sc0 = NULL, *sc = NULL;
    gmss_history *h0 = NULL, *h = NULL;
    CHECK_CALL(gst_ = gmss_lvmodes_from_job(s, job, &lv0), gst_ == GMSS_OK,
               "lvmodes_from_job (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_spacecraft_from_job(s, job, &sc0), gst_ == GMSS_OK,
               "spacecraft_from_job (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_history_from_job(s, job, 0, &h0), gst_ == GMSS_OK,
               "history_from_job (%s)", gmss_last_error());
    if (!lv0 || !sc0 || !h0 || L <= 0 || S <= 0 || !qcsv || (!vcsv && !vg))
        return check_done();
    size_t C = 0, Sd = 0, Ss = 0, nt = 0, nm = 0;
    int has_m0 = -1, shapes = -1;
    unsigned comps = 0;
    double dt = 0;
    const char *hname = NULL;
    gmss_lvmodes_info(lv0, &C, &Sd, &has_m0, &comps);
    gmss_spacecraft_info(sc0, &Ss, &shapes);
    gmss_history_info(h0, &nt, &nm, &dt, &hname);
    CHECK(C > 0 && Sd > 0 && has_m0 == 0 && comps == 0x3f && (long)Ss == S &&
              shapes == 1 && nm == C && (long)nt == nr &&
              strcmp(hname, "thrust") == 0,
          "objects: C %zu, Sd %zu, S %zu (shapes %d), history %s %zu x %zu "
          "at dt %g",
          C, Sd, Ss, shapes, hname, nt, nm, dt);
    double *omc = malloc(C * sizeof *omc), *xic = malloc(C * sizeof *xic),
           *phic = malloc(6 * C * sizeof *phic),
           *omd = malloc(Sd * sizeof *omd), *xid = malloc(Sd * sizeof *xid),
           *mdi = malloc(6 * Sd * sizeof *mdi), Miid[36], M0[36];
    double *oms = malloc(Ss * sizeof *oms), *xis = malloc(Ss * sizeof *xis),
           *msi = malloc(6 * Ss * sizeof *msi), Mii[36];
    double *qdd = malloc(nt * nm * sizeof *qdd),
           *qd = malloc(nt * nm * sizeof *qd),
           *q = malloc(nt * nm * sizeof *q);
    CHECK_CALL(gst_ = gmss_lvmodes_copy(lv0, C * 6, omc, xic, phic, Sd * 6,
                                        omd, xid, mdi, Miid, M0),
               gst_ == GMSS_OK &&
                   gmss_spacecraft_copy(sc0, Ss * 6, oms, xis, msi, Mii) ==
                       GMSS_OK &&
                   gmss_history_copy(h0, nt * nm, qdd, qd, q) == GMSS_OK,
               "bulk copies of the three objects (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_lvmodes_create(C, omc, xic, phic, Sd, omd, xid, mdi,
                                          Miid, NULL, "123456", &lv),
               gst_ == GMSS_OK &&
                   gmss_spacecraft_create(Ss, oms, xis, msi, Mii, &sc) ==
                       GMSS_OK &&
                   gmss_history_create("thrust", nt, nm, dt, qdd, qd, q, &h) ==
                       GMSS_OK,
               "objects from the arrays (%s)", gmss_last_error());
    /* the arrays are copied: scribbling on them changes nothing below */
    memset(omc, 0, C * sizeof *omc);
    memset(qdd, 0, nt * nm * sizeof *qdd);
    memset(msi, 0, 6 * Ss * sizeof *msi);

    /* 3. the stages from arrays */
    gmss_options *o = sample_options();
    gmss_recovery *rec = NULL;
    gmss_accels *acc = NULL;
    gmss_spectra *sp = NULL;
    gmss_bounds *b = NULL;
    CHECK_CALL(gst_ = gmss_recover(s, lv, o, &rec), gst_ == GMSS_OK,
               "recover (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_accelerations(s, rec, h, o, &acc), gst_ == GMSS_OK,
               "accelerations (%s)", gmss_last_error());
    CHECK_CALL(gst_ = gmss_srs(s, acc, sc, o, &sp), gst_ == GMSS_OK,
               "srs (%s)", gmss_last_error());
    st = gmss_bound(s, acc, sc, o, &b);
    CHECK(st == GMSS_OK, "bound (%s: %s)", gmss_status_name(st),
          gmss_last_error());
    if (!rec || !acc || !sp || !b)
        return check_done();
    size_t Lr = 0, nroot = 0;
    double om_ = 0, os_ = 0;
    gmss_recovery_info(rec, &Lr, &nroot, &om_, &os_);
    CHECK((long)Lr == L && nroot >= Lr && om_ < 1e-9 && os_ < 1e-9,
          "recovery: %zu modes, %zu roots, orthogonality %.2e / %.2e", Lr,
          nroot, om_, os_);
    double *Om = malloc(Lr * sizeof *Om), *xr = malloc(Lr * sizeof *xr),
           *Ps = malloc(6 * Lr * sizeof *Ps), *f = malloc(Lr * sizeof *f);
    CHECK_CALL(gst_ = gmss_recovery_copy(rec, 6 * Lr, Om, xr, Ps),
               gst_ == GMSS_OK, "recovery_copy");
    for (size_t l = 0; l < Lr; l++)
        f[l] = Om[l] / TWO_PI;
    size_t first, d;
    d = ndiff(f, fhz, Lr, &first);
    CHECK(d == 0,
          "recovered frequencies: %zu of %zu differ from the job's "
          "/GMSS/RECOVERY/FREQUENCY bitwise (first: mode %zu, %.17g vs "
          "%.17g)",
          d, Lr, first + 1, f[first], fhz[first]);
    d = ndiff(xr, xi, Lr, &first);
    CHECK(d == 0, "recovered damping: %zu differ bitwise", d);
    d = ndiff(Ps, psi, 6 * Lr, &first);
    CHECK(d == 0,
          "recovered interface shapes Psi: %zu of %zu differ "
          "bitwise",
          d, 6 * Lr);

    /* the independent reference: the direct eigen-solution of LV + M0 */
    int32_t rr = 0, rc_ = 0;
    snprintf(p, sizeof p, "%s/ref_lv_m0_dummy.csv", dir);
    double *ref = csv_read(s, p, &rr, &rc_);
    CHECK(ref && rc_ >= 2, "reference %s: %d rows", p, rr);
    double worst = 0;
    int nel = 0;
    for (int32_t r = 0, l = 0; ref && r < rr; r++) {
        double fr = ref[(size_t)r * rc_ + 1];
        if (fr < RIGID_HZ)
            continue;
        while ((size_t)l < Lr && f[l] < RIGID_HZ)
            l++;
        if ((size_t)l >= Lr)
            break;
        worst = fmax(worst, fabs(f[l] - fr) / fr);
        nel++;
        l++;
    }
    CHECK(nel >= 80 && worst <= FREQ_REF_RTOL,
          "stages vs the direct eigen-solution of LV + M0: %d elastic "
          "modes, largest relative frequency error %.3e (<= %.0e)",
          nel, worst, FREQ_REF_RTOL);

    size_t ntA = 0, LA = 0;
    int start = -1;
    gmss_accels_info(acc, &ntA, &LA, NULL, &start);
    double *Q = malloc(ntA * LA * sizeof *Q),
           *Qj = malloc(ntA * LA * sizeof *Qj);
    CHECK_CALL(gst_ = gmss_accels_copy(acc, ntA * LA, Q),
               gst_ == GMSS_OK && (long)ntA == nr && LA == Lr,
               "accels_copy: %zu x %zu, start %d", ntA, LA, start);
    for (size_t k = 0; k < ntA; k++)
        for (size_t l = 0; l < LA; l++)
            Qj[k * LA + l] = qcsv[k * (size_t)nc + 1 + l];
    d = ndiff(Q, Qj, ntA * LA, &first);
    CHECK(d == 0,
          "modal accelerations Qdd: %zu of %zu differ from the "
          "job's _thrust_qddot.csv bitwise (first [%zu][%zu] %.17g vs "
          "%.17g)",
          d, ntA * LA, first / LA, first % LA, Q[first], Qj[first]);

    size_t vrow = 0, vcol = 0;
    gmss_spectra_info(sp, &vrow, &vcol);
    double *V = malloc(vrow * vcol * sizeof *V + 1);
    const char *cn = NULL;
    CHECK_CALL(gst_ = gmss_spectra_copy(sp, vrow * vcol, V),
               gst_ == GMSS_OK && (vg || ((long)vrow == vr &&
                                          (long)vcol == vc)) &&
                   gmss_spectra_column(sp, 10, &cn) == GMSS_OK &&
                   strcmp(cn, "v0") == 0,
               "spectra: %zu x %zu, column 10 %s", vrow, vcol, cn ? cn : "?");
    if (vcsv) {
        d = ndiff(V, vcsv, vrow * vcol, &first);
        CHECK(d == 0,
              "v0 table: %zu of %zu differ from the job's "
              "_thrust_v0.csv (gmss srs) bitwise (first row %zu col %zu)",
              d, vrow * vcol, first / (vcol ? vcol : 1) + 1,
              first % (vcol ? vcol : 1));
    }

    size_t ncase = 0, Sb = 0, Lb = 0;
    gmss_bounds_info(b, &ncase, &Sb, &Lb);
    CHECK(ncase == NCASE && (long)Sb == S && Lb == Lr,
          "bounds: %zu cases, S %zu, L %zu", ncase, Sb, Lb);
    static const char *const wf[NCASE] = {"paper", "paper", "srs-coupled",
                                          "srs-coupled"};
    static const char *const wl[NCASE] = {"RSS", "QS+RSS", "RSS", "QS+RSS"};
    double *Qs = malloc((size_t)S * sizeof *Qs);
    for (size_t k = 0; k < ncase && k < NCASE; k++) {
        const char *fm = NULL, *lr = NULL, *sr = NULL, *tu = NULL;
        double alpha = 0;
        gmss_bounds_case(b, k, &fm, &lr, &sr, &tu, &alpha);
        CHECK(fm && lr && strcmp(fm, wf[k]) == 0 && strcmp(lr, wl[k]) == 0 &&
                  strcmp(sr, "RSS") == 0 && alpha == 1,
              "case %zu: %s / LV %s / SC %s, tuning %s, alpha %g", k + 1,
              fm ? fm : "?", lr ? lr : "?", sr ? sr : "?", tu ? tu : "?",
              alpha);
        CHECK_CALL(gst_ = gmss_bounds_qs_copy(b, k, (size_t)S, Qs),
                   gst_ == GMSS_OK, "qs_copy case %zu", k + 1);
        d = ndiff(Qs, qs[k], (size_t)S, &first);
        CHECK(d == 0,
              "case %zu: Q_s of %zu of %ld modes differ from the "
              "job's /GMSS/BOUND/CASE%zu/Q_S bitwise (first mode %zu: "
              "%.17g vs %.17g)",
              k + 1, d, S, k + 1, first + 1, Qs[first], qs[k][first]);
    }
    double F[6], Fm[6], Fr[6];
    CHECK_CALL(
        gst_ = gmss_bounds_iface_copy(b, 0, F, Fm, Fr),
        gst_ == GMSS_OK && F[2] > 0 && F[2] >= Fm[2],
        "interface force bound of case 1: T3 %.6g (modal %.6g, residual "
        "%.6g)",
        F[2], Fm[2], Fr[2]);

    /* 4. the objects read from the job (the spacecraft with its shapes,
     * element results and LTM) give the same Q_s */
    /* (under valgrind the plain and ASan runs do this part: it repeats
       the bound of part 3 on the job's spacecraft, shapes and LTM
       included, several minutes under memcheck) */
    gmss_recovery *rec0 = NULL;
    gmss_accels *acc0 = NULL;
    gmss_bounds *b0 = NULL;
    if (!vg) {
        CHECK_CALL(gst_ = gmss_recover(s, lv0, o, &rec0),
                   gst_ == GMSS_OK &&
                       gmss_accelerations(s, rec0, h0, o, &acc0) == GMSS_OK &&
                       gmss_bound(s, acc0, sc0, o, &b0) == GMSS_OK,
                   "the stages on the objects read from the job (%s)",
                   gmss_last_error());
        for (size_t k = 0; b0 && k < NCASE; k++) {
            gmss_bounds_qs_copy(b0, k, (size_t)S, Qs);
            d = ndiff(Qs, qs[k], (size_t)S, &first);
            CHECK(d == 0,
                  "from the job's objects, case %zu: %zu Q_s differ "
                  "bitwise",
                  k + 1, d);
        }
    }
    /* 4b. the member-load and grid bounds of the stages on the job's
     * objects: the result sets of the job's HDF5, bitwise; none from the
     * spacecraft from arrays */
    if (b0) {
        size_t nbad = 0;
        char w[512];
        snprintf(p, sizeof p, "%s/gmss_sample.h5", dir);
        size_t ncv = bounds_sets_compare(s, b0, p, &nbad, w, sizeof w);
        /* the sample's 10 grids x 6 x 2 quantities alone are 120 a case */
        CHECK(ncv > 4 * 120 && nbad == 0,
              "member-load and grid bounds of the 4 cases: %zu values "
              "against the job's HDF5 result sets, %zu differ bitwise %s",
              ncv, nbad, w);
        size_t ng = 9, ne = 9;
        int32_t sc1 = 0;
        CHECK_CALL(gst_ = gmss_bounds_resultset(b, 0, &sc1, &ng, &ne),
                   gst_ == GMSS_OK && ng == 0 && ne == 0 && sc1 == 1,
                   "bounds from arrays: result set of subcase %d holds no "
                   "member / grid bounds (%zu, %zu)", sc1, ng, ne);
        CHECK_CALL(gst_ = gmss_bounds_elem_copy(b, 0, 0, 0, NULL, NULL, 0,
                                                NULL),
                   err_is(gst_, GMSS_E_ARG), "bounds_elem_copy: block 0 of "
                   "none is GMSS_E_ARG (%s)", gmss_last_error());
    }

    /* 4c. a spacecraft from arrays with recovery rows (the job's
     * spacecraft's shapes and element forces through the getters, at unit
     * modal mass) gives the member-load and grid bounds and their exact
     * peaks of the job's spacecraft, bitwise; truncation off for both (a
     * spacecraft from arrays has no LTM_static / rigid-body geometry) */
    gmss_spacecraft *scr = NULL;
    gmss_bounds *br = NULL, *bj = NULL;
    gmss_verification *vr_ = NULL, *vj = NULL;
    gmss_options *ot = sample_options();
    set_opt(ot, "bounds", "truncation", "off");
    {
        size_t np = 0, ne = 0;
        gmss_spacecraft_rows_info(sc0, &np, &ne);
        CHECK(np > 0 && ne > 0, "the job's spacecraft: shapes at %zu points, "
              "%zu element blocks", np, ne);
        double *o2 = malloc(Ss * sizeof *o2), *x2 = malloc(Ss * sizeof *x2),
               *m2 = malloc(6 * Ss * sizeof *m2), M2[36];
        int32_t *grid = malloc((np + 1) * sizeof *grid);
        double *shp = malloc((Ss * np * 6 + 1) * sizeof *shp);
        gmss_spacecraft_copy(sc0, 6 * Ss, o2, x2, m2, M2);
        CHECK_CALL(gst_ = gmss_spacecraft_create(Ss, o2, x2, m2, M2, &scr),
                   gst_ == GMSS_OK &&
                       gmss_spacecraft_shapes_copy(sc0, np, grid,
                                                   Ss * np * 6, shp) ==
                           GMSS_OK &&
                       gmss_spacecraft_set_shapes(scr, np, grid, shp) ==
                           GMSS_OK,
                   "spacecraft from arrays with the job's shapes (%s)",
                   gmss_last_error());
        for (size_t blk = 0; scr && blk < ne; blk++) {
            const char *et = NULL;
            int32_t nc = 0;
            int64_t ni = 0;
            gmss_spacecraft_elem_info(sc0, blk, &et, &nc, &ni);
            const char *cn[64];
            for (int32_t c = 0; c < nc && c < 64; c++)
                gmss_spacecraft_elem_component(sc0, blk, c, &cn[c]);
            size_t nv = Ss * (size_t)ni * (size_t)nc;
            int32_t *eid = malloc(((size_t)ni + 1) * sizeof *eid),
                    *sb = malloc(((size_t)ni + 1) * sizeof *sb);
            double *val = malloc((nv + 1) * sizeof *val);
            CHECK_CALL(gst_ = gmss_spacecraft_elem_copy(sc0, blk, (size_t)ni,
                                                        eid, sb, nv, val),
                       gst_ == GMSS_OK && nc <= 64 &&
                           gmss_spacecraft_add_elements(
                               scr, et, (size_t)nc, cn, (size_t)ni, eid, sb,
                               val) == GMSS_OK,
                       "element block %zu (%s, %lld rows x %d) from the "
                       "job's spacecraft into the one from arrays (%s)",
                       blk, et ? et : "?", (long long)ni, nc,
                       gmss_last_error());
            free(eid);
            free(sb);
            free(val);
        }
        /* scribbled: copied at creation */
        memset(shp, 0, Ss * np * 6 * sizeof *shp);
        free(o2);
        free(x2);
        free(m2);
        free(grid);
        free(shp);
    }
    CHECK_CALL(gst_ = gmss_bound(s, acc, scr, ot, &br),
               gst_ == GMSS_OK && gmss_bound(s, acc, sc0, ot, &bj) == GMSS_OK,
               "bound (truncation off) on the spacecraft from arrays with "
               "rows and on the job's (%s)", gmss_last_error());
    if (br && bj) {
        size_t nb = 0, nv = bounds_pair_compare(br, bj, &nb);
        CHECK(nv > 4 * (size_t)(S + 120) && nb == 0,
              "spacecraft from arrays with rows vs the job's spacecraft: "
              "%zu Q_s, member-load and grid bounds, %zu differ bitwise",
              nv, nb);
        CHECK_CALL(gst_ = gmss_verify(s, br, &vr_),
                   gst_ == GMSS_OK && gmss_verify(s, bj, &vj) == GMSS_OK,
                   "verify on both (%s)", gmss_last_error());
        CHECK_CALL(gst_ = gmss_spacecraft_set_shapes(scr, 1, (int32_t[]){1},
                                                     Qs),
                   err_is(gst_, GMSS_E_ARG) &&
                       strstr(gmss_last_error(), "holds it"),
                   "set_shapes after a stage used the spacecraft is "
                   "GMSS_E_ARG (%s)", gmss_last_error());
    }
    if (vr_ && vj) {
        size_t n1 = 0, n2 = 0;
        gmss_verification_info(vr_, NULL, &n1, NULL);
        gmss_verification_info(vj, NULL, &n2, NULL);
        double *p1 = malloc((n1 + 1) * sizeof *p1),
               *p2 = malloc((n2 + 1) * sizeof *p2);
        int32_t *k1 = malloc((n1 + 1) * sizeof *k1),
                *k2 = malloc((n2 + 1) * sizeof *k2);
        gmss_verification_rows_copy(vr_, n1, k1, NULL, NULL, p1);
        gmss_verification_rows_copy(vj, n2, k2, NULL, NULL, p2);
        size_t nd = n1 == n2 ? ndiff(p1, p2, n1, &first) : 1;
        for (size_t j = 0; n1 == n2 && j < n1; j++)
            nd += k1[j] != k2[j];
        CHECK(n1 > 100 && n1 == n2 && nd == 0,
              "verify: %zu / %zu output rows (members, grids, interface), "
              "the exact peaks of the spacecraft from arrays with rows and "
              "of the job's: %zu differ bitwise", n1, n2, nd);
        /* independent: the member peaks against the physical-model
           transient's (ref_coupled_member_peaks.csv, per CBAR component) */
        int32_t *i1 = malloc((n1 + 1) * sizeof *i1);
        gmss_verification_rows_copy(vr_, n1, NULL, i1, NULL, NULL);
        snprintf(p, sizeof p, "%s/ref_coupled_member_peaks.csv", dir);
        FILE *rf = fopen(p, "r");
        char line[1024], hdr[1024] = "";
        double worst = 0;
        int nref = 0, worst_eid = 0;
        char worst_c[32] = "";
        while (rf && fgets(line, sizeof line, rf)) {
            if (line[0] == '#')
                continue;
            if (!hdr[0]) {
                snprintf(hdr, sizeof hdr, "%s", line);
                continue;
            }
            int eid = atoi(line);
            char *q = strchr(line, ','), *h = strchr(hdr, ',');
            for (; q && h; q = strchr(q + 1, ','), h = strchr(h + 1, ',')) {
                double want = strtod(q + 1, NULL);
                char cname[32] = "";
                if (sscanf(h + 1, "peak_%31[^,\r\n]", cname) != 1)
                    continue;
                for (size_t r = 0; r < n1; r++) {
                    const char *cn = NULL;
                    if (k1[r] != GMSS_ITEM_MEMBER || i1[r] != eid ||
                        gmss_verification_row_label(vr_, r, NULL, &cn) ||
                        strcmp(cn, cname) != 0)
                        continue;
                    double rel = fabs(p1[r] - want) / want;
                    nref++;
                    if (rel > worst) {
                        worst = rel;
                        worst_eid = eid;
                        snprintf(worst_c, sizeof worst_c, "%s", cname);
                    }
                }
            }
        }
        if (rf)
            fclose(rf);
        CHECK(nref >= 80 && worst <= MEMBER_REF_RTOL,
              "verify stage: %d member peaks of the spacecraft from arrays "
              "vs the physical-model coupled transient: largest relative "
              "difference %.3g (CBAR %d %s; <= %.2g)", nref, worst,
              worst_eid, worst_c, MEMBER_REF_RTOL);
        free(i1);
        free(p1);
        free(p2);
        free(k1);
        free(k2);
    }
    gmss_verification_destroy(vr_);
    gmss_verification_destroy(vj);
    gmss_bounds_destroy(br);
    gmss_bounds_destroy(bj);
    gmss_spacecraft_destroy(scr);
    gmss_options_destroy(ot);

    /* 4d, 4e (session 12): truncation data and a Craig-Bampton spacecraft
     * from arrays against the job's routes */
    {
        /* the spacecraft of the sample's OP2 modes file, which carries the
           geometry (phi_R) besides the LTM run's LTM_static / DTM_static */
        char gjob[700];
        gmss_spacecraft *scg = NULL;
        snprintf(gjob, sizeof gjob, "%s/sample_op2.ini", dir);
        CHECK(job_variant(job, gjob, "spacecraft_modes = newsc_modes.op2",
                          "op2v", 0),
              "job variant %s: the spacecraft from newsc_modes.op2", gjob);
        CHECK_CALL(gst_ = gmss_spacecraft_from_job(s, gjob, &scg),
                   gst_ == GMSS_OK, "spacecraft_from_job of %s (%s)", gjob,
                   gmss_last_error());
        if (scg) {
            stages3_truncation(s, acc, scg);
            stages3_cb(s, acc, scg, dir, job);
        }
        gmss_spacecraft_destroy(scg);
    }

    /* 5. the verify stage: the job's verification (gmss verify's
     * _thrust_verify.csv, %.17g) bitwise, on the objects from the job
     * (members, grids, interface force) and from arrays (q_s, interface) */
    size_t nvr = 0;
    snprintf(p, sizeof p, "%s/gmss_sample_thrust_verify.csv", dir);
    vcsv_row *vrows = verify_csv_read(p, &nvr);
    CHECK(vrows && nvr > 1000, "job: %s, %zu rows", p, nvr);
    gmss_verification *v = NULL, *v0 = NULL;
    CHECK_CALL(gst_ = gmss_verify(s, b, &v), gst_ == GMSS_OK,
               "verify on the stages from arrays (%s)", gmss_last_error());
    if (b0)
        CHECK_CALL(gst_ = gmss_verify(s, b0, &v0), gst_ == GMSS_OK,
                   "verify on the stages from the job's objects (%s)",
                   gmss_last_error());
    char what[512];
    size_t skip = 0, bad = 0, ncmp = 0;
    if (v && vrows) {
        size_t vS = 0, vn = 0, vc = 0;
        gmss_verification_info(v, &vS, &vn, &vc);
        CHECK((long)vS == S && vn == 6 && vc == NCASE,
              "verification from arrays: S %zu, %zu rows (the interface "
              "force: no shapes, no element results), %zu cases",
              vS, vn, vc);
        ncmp = verify_compare(v, b, vrows, nvr, &skip, &bad, what, sizeof what);
        CHECK(ncmp == NCASE * (size_t)(S + 6) && bad == 0,
              "verify from arrays: %zu q_s and interface force rows of the "
              "job's verify CSV compared, %zu differ bitwise %s (%zu member "
              "/ grid rows not in a spacecraft from arrays)",
              ncmp, bad, what, skip);
        double acc[6];
        gmss_verification_peaks_copy(v, 0, NULL, acc);
        double want = ref_iface_peak(dir, 1);
        CHECK_REL(acc[0], want, IFACE_REF_RTOL,
                  "verify stage: T1 interface acceleration peak vs the "
                  "physical-model coupled transient (%.6g vs %.6g)", acc[0],
                  want);
    }
    if (v0 && vrows) {
        ncmp = verify_compare(v0, b0, vrows, nvr, &skip, &bad, what, sizeof what);
        CHECK(ncmp == nvr && skip == 0 && bad == 0,
              "verify from the job's objects: %zu of %zu rows of the job's "
              "verify CSV (q_s, members, displacements, accelerations, "
              "interface force) compared, %zu differ bitwise %s",
              ncmp, nvr, bad, what);
        double a0[6], a1[6];
        gmss_verification_peaks_copy(v0, 0, NULL, a0);
        if (v) {
            gmss_verification_peaks_copy(v, 0, NULL, a1);
            d = ndiff(a0, a1, 6, &first);
            CHECK(d == 0, "interface acceleration peaks: from arrays and "
                  "from the job's objects bitwise equal (%zu differ)", d);
        }
    }
    {
        gmss_verification *vx = NULL;
        double small[2];
        CHECK_CALL(gst_ = gmss_verify(s, NULL, &vx),
                   err_is(gst_, GMSS_E_ARG) && !vx &&
                       strstr(gmss_last_error(), "bounds"),
                   "verify: NULL bounds is GMSS_E_ARG (%s)",
                   gmss_last_error());
        CHECK_CALL(gst_ = gmss_verification_rows_case_copy(v0 ? v0 : v, 0, 2,
                                                           small, NULL),
                   err_is(gst_, GMSS_E_ARG) &&
                       strstr(gmss_last_error(), "capacity 2"),
                   "verification_rows_case_copy: capacity 2 is GMSS_E_ARG "
                   "naming it (%s)", gmss_last_error());
        CHECK_CALL(gst_ = gmss_verification_qs_ratio_copy(v, NCASE, 2, small),
                   err_is(gst_, GMSS_E_ARG), "verification: case %d of %d "
                   "is GMSS_E_ARG (%s)", NCASE, NCASE, gmss_last_error());
    }
    gmss_verification_destroy(v0);
    free(vrows);

    /* release order: results first or last, both fine (references) */
    gmss_lvmodes_destroy(lv0);
    gmss_history_destroy(h0);
    gmss_spacecraft_destroy(sc0);
    gmss_recovery_destroy(rec0);
    gmss_accels_destroy(acc0);
    gmss_bounds_destroy(b0);

    argument_errors(s, lv, sc, h, rec, acc, b);
    stage_audit(s, lv, sc, h, o, b, sp);
    stage_audit_job(s, dir, job);
    floors_job(s, dir, job);

    gmss_bounds_destroy(b);
    gmss_spectra_destroy(sp);
    gmss_accels_destroy(acc);
    gmss_recovery_destroy(rec);
    gmss_options_destroy(o);
    gmss_lvmodes_destroy(lv);
    gmss_spacecraft_destroy(sc);
    gmss_history_destroy(h);
    gmss_verification_destroy(v); /* after its bounds' destroy: a reference */
    gmss_session_destroy(s);
    free(omc);
    free(xic);
    free(phic);
    free(omd);
    free(xid);
    free(mdi);
    free(oms);
    free(xis);
    free(msi);
    free(qdd);
    free(qd);
    free(q);
    free(Om);
    free(xr);
    free(Ps);
    free(f);
    free(Q);
    free(Qj);
    free(V);
    free(Qs);
    free(qcsv);
    free(vcsv);
    free(ref);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "# could not remove %s\n", dir);
    return check_done();
}
