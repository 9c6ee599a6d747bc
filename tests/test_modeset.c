/* test_modeset.c — core/modeset element-result storage: gm_elemres_narrow
 * keeps element forces as floats only when every value is exactly a float,
 * gm_elemres_scale_mode / gm_elemres_at give, bit for bit, the doubles the
 * in-place scaling of a double array gives (issue 20, doc/bounds.md
 * "Element-force storage").  The reference is a plain double copy of the
 * same values scaled by one multiplication each. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "modeset.h"

enum { NMODE = 3, NITEM = 5, NCOMP = 4, NVAL = NMODE * NITEM * NCOMP };

static void make(gm_elemres *r, const double *v)
{
    memset(r, 0, sizeof *r);
    snprintf(r->table, sizeof r->table, "OEF1X");
    snprintf(r->etype, sizeof r->etype, "CBAR");
    r->kind = GM_RES_FORCE;
    r->ncomp = NCOMP;
    r->nitem = NITEM;
    r->nmode = NMODE;
    r->value = malloc(NVAL * sizeof *r->value);
    memcpy(r->value, v, NVAL * sizeof *v);
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static void test_narrow_exact(void)
{
    double v[NVAL];
    for (int k = 0; k < NVAL; k++) /* exact floats: float-rounded values */
        v[k] = (double)(float)(0.1 * (k - 17) * pow(10.0, k % 7 - 3));
    v[3] = NAN;
    v[4] = -INFINITY;
    v[5] = -0.0;
    v[6] = FLT_MAX;
    v[7] = FLT_TRUE_MIN; /* the smallest subnormal float */
    gm_elemres r;
    make(&r, v);
    int nr = gm_elemres_narrow(&r);
    CHECK(nr == 1 && !r.value && r.value32, "exact floats (NaN, -inf, -0, "
          "FLT_MAX, subnormal among them) narrowed: rc %d", nr);
    int ok = 1;
    for (size_t k = 0; k < NVAL && nr == 1; k++)
        ok &= isnan(v[k]) ? isnan(gm_elemres_at(&r, k))
                          : same_bits(gm_elemres_at(&r, k), v[k]);
    CHECK(ok, "every narrowed value reads back as the same double");
    CHECK(gm_elemres_narrow(&r) == 0, "narrowing twice: nothing to do");

    /* the unit-modal-mass factor: mode 1 by 1/sqrt(1.7), mode 2 twice */
    gm_err e;
    gm_err_clear(&e);
    double f1 = 1.0 / sqrt(1.7), f2 = 3.1;
    int st = gm_elemres_scale_mode(&r, 1, f1, &e);
    st |= gm_elemres_scale_mode(&r, 2, f2, &e);
    CHECK(st == 0 && r.scale32, "scale factors kept per mode (%s)", e.msg);
    gm_elemres d;
    make(&d, v);
    st = gm_elemres_scale_mode(&d, 1, f1, &e);
    st |= gm_elemres_scale_mode(&d, 2, f2, &e);
    CHECK(st == 0 && d.value && !d.scale32, "double values scaled in place");
    int okf = 1, okd = 1;
    size_t nrow = NITEM * NCOMP;
    for (size_t k = 0; k < NVAL; k++) {
        size_t q = k / nrow;
        double want = q == 1 ? v[k] * f1 : q == 2 ? v[k] * f2 : v[k];
        if (isnan(want)) {
            okf &= isnan(gm_elemres_at(&r, k)) != 0;
            okd &= isnan(gm_elemres_at(&d, k)) != 0;
        } else {
            okf &= same_bits(gm_elemres_at(&r, k), want);
            okd &= same_bits(gm_elemres_at(&d, k), want);
        }
    }
    CHECK(okf, "float values x mode factor = v * f bit for bit");
    CHECK(okd, "double values scaled in place = v * f bit for bit");
    gm_elemres_free(&r);
    gm_elemres_free(&d);
    CHECK(!r.value32 && !r.scale32, "gm_elemres_free clears value32 and "
          "scale32");
}

static void test_narrow_refused(void)
{
    double v[NVAL];
    for (int k = 0; k < NVAL; k++)
        v[k] = (double)(k - 20); /* integers: exact */
    const double bad[3] = {0.1, 1e300, 1 + DBL_EPSILON};
    const char *why[3] = {"0.1 (a CSV / punch value)", "1e300 (beyond "
                          "FLT_MAX)", "1 + 2^-52"};
    for (int b = 0; b < 3; b++) {
        double w[NVAL];
        memcpy(w, v, sizeof w);
        w[NVAL - 1 - b] = bad[b];
        gm_elemres r;
        make(&r, w);
        int nr = gm_elemres_narrow(&r);
        int ok = nr == 0 && r.value && !r.value32;
        for (size_t k = 0; ok && k < NVAL; k++)
            ok &= same_bits(r.value[k], w[k]);
        CHECK(ok, "one value %s: the block stays double, unchanged (rc "
              "%d)", why[b], nr);
        gm_elemres_free(&r);
    }
    gm_elemres z;
    memset(&z, 0, sizeof z);
    CHECK(gm_elemres_narrow(&z) == 0, "no values: nothing to narrow");
}

int main(void)
{
    test_narrow_exact();
    test_narrow_refused();
    return check_done();
}
