/* test_peer_data.c — every real MSC/NX file in ../shared/peer-data that
 * holds modes, read through format detection, against the reference facts
 * pyNastran (an independent reader) gave in peer-data/README.md; and the
 * same run read from two formats gives identical mode sets. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "check.h"
#include "detect.h"
#include "modeset.h"

typedef struct peer_fact {
    const char *file;
    int32_t subcase;     /* 0: the first */
    int nmode, npoint;
    double cycles[4];    /* NAN: not given */
    double genmass[3];
    int32_t point;
    double shape[6];     /* mode 1 at point */
    double maxphi;       /* max |phi| of mode 1 */
    const char *elem;    /* "TABLE:etype_kind,..." as the README lists */
} peer_fact;

#define NA NAN
static const peer_fact facts[] = {
    {"beam_modes/beam_modes_m1.op2", 1, 10, 12,
     {456.66034, 456.66034, 2674.5874, 2674.5874},
     {0.008719, 0.008719, 0.017141}, 7,
     {6.744972e-17, 6.822230e-02, 4.572994e-01, 3.267388e-16, -1.231883e-01,
      1.837788e-02},
     1.0,
     "OEF1X:cbar_force,OEF1X:cbeam_force,OES1X1:cbar_stress,"
     "OES1X1:cbeam_stress"},
    {"beam_modes/beam_modes_m2.op2", 1, 10, 12,
     {456.66034, 456.66034, 2674.5874, 2674.5874},
     {0.008719, 0.008719, 0.017141}, 7,
     {6.744972e-17, 6.822230e-02, 4.572994e-01, 3.267388e-16, -1.231883e-01,
      1.837788e-02},
     1.0,
     "OEF1:cbar_force,OEF1:cbeam_force,OES1:cbar_stress,OES1:cbeam_stress"},
    {"elements/modes_elements.op2", 0, 3, 42,
     {1.482246e-10, 3.353940e-09, 1.482246e-10, NA}, {1, 1, 1}, 22,
     {0, 0, 0, 0, 0, 0}, 4.30615,
     "OEF1X:cbar_force,OEF1X:cbeam_force,OEF1X:celas1_force,"
     "OEF1X:celas2_force,OEF1X:celas3_force,OEF1X:celas4_force,"
     "OEF1X:conrod_force,OEF1X:cquad4_force,OEF1X:crod_force,"
     "OEF1X:ctria3_force,OEF1X:ctube_force,OES1X1:cbar_stress,"
     "OES1X1:cbeam_stress,OES1X1:celas1_stress,OES1X1:celas2_stress,"
     "OES1X1:celas3_stress,OES1X1:conrod_stress,OES1X1:cquad4_stress,"
     "OES1X1:crod_stress,OES1X1:ctria3_stress,OES1X1:ctube_stress"},
    {"femap_exhaust/modal_example.op2", 1, 10, 4472,
     {3.502451, 71.9576, 93.66592, 101.43599}, {1, 1, 1}, 17366,
     {0.455657, 0.815538, -3.547661, -0.574404, -0.063125, -0.086632}, 7.7721,
     ""},
    {"fsi/fsi.op2", 1, 10, 36, {NA, NA, NA, NA}, {NA, NA, NA}, 218,
     {1, 0, 0, 0, 0, 0}, 1.0, ""},
    {"msc/sol103_test_pcompg_2021.op2", 2, 10, 6, {NA, NA, NA, NA},
     {NA, NA, NA}, 104,
     {2.670770e-03, 6.686623e-07, -2.669750e-03, 3.213270e-03, 8.497316e-03,
      3.222076e-03},
     1.0, ""},
    {"plate_py/plate_py.op2", 1, 10, 231, {NA, NA, NA, NA}, {NA, NA, NA}, 116,
     {3.088741e+00, -2.106470e+00, -1.237079e+01, -1.139469e+02,
      4.579855e+01, -7.001541e-02},
     163.066, ""},
    {"sol_101_elements/mode_solid_shell_bar.op2", 1, 3, 25,
     {NA, NA, NA, NA}, {NA, NA, NA}, 13,
     {-0.363475, -1.347988, 0.007665, 0, 0, 0}, 1.34799,
     "OEF1X:cbar_force,OEF1X:cbeam_force,OEF1X:cquad4_force,"
     "OEF1X:crod_force,OEF1X:ctria3_force,OES1X1:cbar_stress,"
     "OES1X1:cbeam_stress,OES1X1:cquad4_stress,OES1X1:crod_stress,"
     "OES1X1:ctria3_stress"},
};

/* The README prints 6-8 significant digits (numpy's default); shape rows
 * are printed to a common exponent, so a component is known to about 1e-6
 * of the row's largest entry. */
#define FACT_RTOL 2e-6
#define FACT_PRINT_RTOL 5e-6

static int has_block(const gm_modeset *m, const char *table,
                     const char *etype, int kind)
{
    for (int32_t i = 0; i < m->nelemres; i++)
        if (strcmp(m->elemres[i].table, table) == 0 &&
            strcasecmp(m->elemres[i].etype, etype) == 0 &&
            m->elemres[i].kind == kind)
            return 1;
    return 0;
}

static void check_elements(const char *name, const gm_modeset *m,
                           const char *list)
{
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", list);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        char *colon = strchr(tok, ':');
        char *us = colon ? strrchr(colon, '_') : NULL;
        if (!colon || !us)
            continue;
        *colon = '\0';
        *us = '\0';
        char etype[32];
        snprintf(etype, sizeof etype, "%s", colon + 1);
        for (char *p = etype; *p; p++)
            *p = (char)toupper((unsigned char)*p);
        int kind = strcmp(us + 1, "force") == 0 ? GM_RES_FORCE : GM_RES_STRESS;
        CHECK(has_block(m, tok, etype, kind), "%s: %s %s %s per mode", name,
              tok, etype, us + 1);
    }
}

static void check_file(const char *shared, const peer_fact *pf)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/peer-data/%s", shared, pf->file);
    gm_read_opts o;
    gm_read_opts_default(&o);
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_read_any(path, &o, &f, &e);
    CHECK(st == 0, "%s reads (%s)", pf->file, e.msg);
    if (st)
        return;
    const gm_modeset *m = pf->subcase ? gm_file_find_set(&f, pf->subcase)
                                      : (f.nset ? &f.set[0] : NULL);
    CHECK(m != NULL, "%s: subcase %d present", pf->file, pf->subcase);
    if (!m) {
        gm_file_free(&f);
        return;
    }
    CHECK(m->nmode == pf->nmode, "%s: %d modes (got %d)", pf->file, pf->nmode,
          m->nmode);
    CHECK(m->npoint == pf->npoint, "%s: %d points (got %d)", pf->file,
          pf->npoint, m->npoint);
    for (int k = 0; k < 4 && k < m->nmode; k++)
        if (!isnan(pf->cycles[k]))
            CHECK_REL(m->mode[k].cycles, pf->cycles[k], FACT_RTOL,
                      "%s: mode %d cycles", pf->file, k + 1);
    for (int k = 0; k < 3 && k < m->nmode; k++)
        if (!isnan(pf->genmass[k]))
            CHECK_REL(m->mode[k].genmass, pf->genmass[k], 1e-3,
                      "%s: mode %d generalized mass", pf->file, k + 1);
    int32_t p = gm_modeset_point_index(m, pf->point);
    CHECK(p >= 0 && gm_modeset_has_shapes(m), "%s: point %d has a shape",
          pf->file, pf->point);
    if (p >= 0 && gm_modeset_has_shapes(m)) {
        double s[6];
        gm_shape_copy(m, (size_t)p * 6, 6, s);
        double rowmax = 0;
        for (int c = 0; c < 6; c++)
            rowmax = fmax(rowmax, fabs(pf->shape[c]));
        for (int c = 0; c < 6; c++)
            CHECK_ABS(s[c], pf->shape[c],
                      fmax(FACT_RTOL * fabs(pf->shape[c]), 1e-6 * rowmax),
                      "%s: point %d mode 1 component %d", pf->file, pf->point,
                      c + 1);
        double mx = 0;
        for (size_t j = 0; j < (size_t)m->npoint * 6; j++)
            mx = fmax(mx, fabs(gm_shape_at(m, j)));
        CHECK_REL(mx, pf->maxphi, FACT_PRINT_RTOL, "%s: max|phi| mode 1",
                  pf->file);
    }
    if (*pf->elem)
        check_elements(pf->file, m, pf->elem);
    gm_file_free(&f);
}

/* modes_elements.op2 and .h5: the README calls them the same run, but
 * the files are not (checked with h5py): the HDF5 model has one grid more
 * (70) and its three zero-frequency modes are a different basis of the
 * same null space (frequencies 0 exactly vs ~1e-10 Hz in the OP2).  What
 * must agree is what does not depend on the basis: mode count, generalized
 * masses, the point set apart from grid 70, zero-ish frequencies.  Exact
 * identity across formats is pinned on the project's own fixtures
 * (test_detect). */
static void check_elements_pair(const char *shared)
{
    char pa[4096], pb[4096];
    snprintf(pa, sizeof pa, "%s/peer-data/elements/modes_elements.op2", shared);
    snprintf(pb, sizeof pb, "%s/peer-data/elements/modes_elements.h5", shared);
    gm_read_opts o;
    gm_read_opts_default(&o);
    gm_file fa, fb;
    gm_err e;
    gm_err_clear(&e);
    int sa = gm_read_any(pa, &o, &fa, &e);
    CHECK(sa == 0, "modes_elements.op2 reads (%s)", e.msg);
    int sb = gm_read_any(pb, &o, &fb, &e);
    CHECK(sb == 0, "modes_elements.h5 reads (%s)", e.msg);
    if (sa == 0 && sb == 0 && fa.nset >= 1 && fb.nset >= 1) {
        const gm_modeset *a = &fa.set[0], *b = &fb.set[0];
        CHECK(a->nmode == b->nmode, "same mode count (%d, %d)", a->nmode,
              b->nmode);
        for (int32_t k = 0; k < a->nmode && k < b->nmode; k++) {
            CHECK(a->mode[k].id == b->mode[k].id, "mode %d id", k + 1);
            CHECK_REL(a->mode[k].genmass, b->mode[k].genmass, 1e-12,
                      "mode %d generalized mass OP2 vs HDF5", k + 1);
            CHECK(fabs(a->mode[k].cycles) < 1e-8 &&
                      fabs(b->mode[k].cycles) < 1e-8,
                  "mode %d zero-frequency in both", k + 1);
        }
        int missing = 0, extra = 0;
        for (int32_t p = 0; p < a->npoint; p++)
            if (gm_modeset_point_index(b, a->point[p].id) < 0)
                missing++;
        for (int32_t p = 0; p < b->npoint; p++)
            if (gm_modeset_point_index(a, b->point[p].id) < 0)
                extra = b->point[p].id;
        CHECK(missing == 0 && b->npoint == a->npoint + 1 && extra == 70,
              "HDF5 points = OP2 points + grid 70 (missing %d, extra %d)",
              missing, extra);
    }
    if (sa == 0)
        gm_file_free(&fa);
    if (sb == 0)
        gm_file_free(&fb);
}

int main(void)
{
    const char *shared = check_shared_dir();
    if (!shared)
        check_skip_all("../shared/peer-data absent");
    for (size_t i = 0; i < sizeof facts / sizeof facts[0]; i++)
        check_file(shared, &facts[i]);
    check_elements_pair(shared);
    return check_done();
}
