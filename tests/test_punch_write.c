/* test_punch_write.c — the punch writer's result sets (io/punch_write.c,
 * punch_write_results) read back by the project's punch reader.
 *
 * References, none of them the writer's own output:
 *   - io/punch.c with gm_read_opts.want_results: every subcase, title,
 *     subtitle, label, point id and kind, element id and value against the
 *     inputs rounded as printf("%.<digits>E") rounds them (results_compare.h);
 *   - the text itself: the NaN field of a component without a bound, the
 *     "S" line of a scalar point, the sequence numbers in columns 73-80.
 * (Mode sets through punch_write_modeset are covered by test_op2_write's
 * punch conversions and test_punch.)
 */
#define _DEFAULT_SOURCE 1

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "punch.h"
#include "punch_write.h"
#include "results_compare.h"

static char tmpdir[] = "/tmp/gmss_test_punch_write_XXXXXX";

static void path_in(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static void roundtrip(int digits)
{
    gm_results r;
    rt_make(&r, 0); /* the punch layout has no sub-rows (CBEAM, CQUAD4-144) */
    gm_err e;
    gm_err_clear(&e);
    char path[512], why[512];
    snprintf(why, sizeof why, "rt%d.pch", digits);
    path_in(path, sizeof path, why);
    gm_punch_write_opts po;
    punch_write_opts_default(&po);
    po.digits = digits;
    int rc = punch_write_results(&r, path, &po, &e);
    CHECK(rc == GMSS_OK, "punch, %d digits: 3 bound cases with NaN (no "
          "bound) components written (%s)", digits, e.msg);
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    ro.want_results = 1;
    gm_file f;
    rc = gm_punch_read(path, &ro, &f, &e);
    CHECK(rc == GMSS_OK && f.nset == 0, "io/punch.c reads the result file "
          "(want_results), no mode sets (rc %d: %s)", rc, e.msg);
    rt_stats st;
    int bad = rc ? 1 : rt_compare(&r, f.results, RT_PUNCH, digits, &st, why,
                                  sizeof why);
    CHECK(bad == 0 && st.values > 400 && st.nan > 20,
          "io/punch.c reads back every subcase, title, subtitle, label, point "
          "(scalar point as S), element id and value as printed with %d "
          "digits, NaN where no bound (%ld values, %ld NaN, %ld ids)", digits,
          st.values, st.nan, st.ids);
    if (bad)
        printf("# %s\n", why);
    gm_file_free(&f);

    if (digits == 6) {
        /* the text: NaN fields, the scalar point line, 80 columns */
        FILE *fp = fopen(path, "r");
        char line[256];
        int nan_lines = 0, s_lines = 0, long_lines = 0, seq_bad = 0;
        long seq = 0;
        while (fp && fgets(line, sizeof line, fp)) {
            size_t n = strlen(line);
            if (n && line[n - 1] == '\n')
                line[--n] = 0;
            long_lines += n != 80;
            seq_bad += n >= 80 && atol(line + 72) != ++seq;
            nan_lines += strstr(line, "               NaN") != NULL;
            s_lines += strncmp(line, "       900       S", 18) == 0;
        }
        if (fp)
            fclose(fp);
        CHECK(nan_lines > 10 && s_lines == 7 && long_lines == 0
                  && seq_bad == 0,
              "the file: %d lines with an 18-column 'NaN' field, 7 scalar "
              "point lines 'S', every line 80 columns with its sequence "
              "number", nan_lines);

        /* without want_results: the blocks are skipped, as before */
        rc = gm_punch_read(path, NULL, &f, &e);
        CHECK(rc == GMSS_OK && f.nset == 0 && !f.results && f.nnotice > 0,
              "default read: no modes, no results, notices (rc %d, %d "
              "notices)", rc, f.nnotice);
        gm_file_free(&f);

        /* one subcase */
        ro.subcase = 23;
        rc = gm_punch_read(path, &ro, &f, &e);
        CHECK(rc == GMSS_OK && f.results && f.results->nset == 1
                  && f.results->set[0].subcase == 23
                  && f.results->set[0].nelemres == 5,
              "subcase 23 alone: one set, its 5 element results (rc %d)", rc);
        gm_file_free(&f);
        ro.subcase = 0;

        /* NaN in a bounded component stays an error; nothing written */
        char pbad[512];
        path_in(pbad, sizeof pbad, "rt_bad.pch");
        r.set[0].elemres[0].value[2] = NAN; /* CBAR BM1B */
        rc = punch_write_results(&r, pbad, &po, &e);
        CHECK(rc == GMSS_E_ARG && strstr(e.msg, "BM1B")
                  && strstr(e.msg, "NaN") && access(pbad, F_OK) != 0,
              "NaN in CBAR BM1B refused, no file (%s)", e.msg);
        r.set[0].elemres[0].value[2] = 1.0;
        r.set[0].gridres[0].value[1] = NAN;
        rc = punch_write_results(&r, pbad, &po, &e);
        CHECK(rc == GMSS_E_ARG && access(pbad, F_OK) != 0,
              "NaN displacement refused (%s)", e.msg);

        /* a damaged NaN-like field in a bounded position is reported */
        fp = fopen(path, "r");
        FILE *out = fopen(pbad, "w");
        int done = 0;
        while (fp && out && fgets(line, sizeof line, fp)) {
            if (!done && strncmp(line, "         1       G", 18) == 0) {
                memcpy(line + 18, "              NaNx", 18);
                done = 1;
            }
            fputs(line, out);
        }
        if (fp)
            fclose(fp);
        if (out)
            fclose(out);
        rc = gm_punch_read(pbad, &ro, &f, &e);
        CHECK(done && rc == GMSS_E_FORMAT && strstr(e.msg, "NaNx")
                  && strstr(e.msg, "line"),
              "a garbled value field is a format error naming line and "
              "text (%s)", e.msg);
        gm_file_free(&f);
        unlink(pbad);
    }
    gm_results_free(&r);
    unlink(path);
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp\n");
        return 1;
    }
    roundtrip(6);
    roundtrip(10);
    rmdir(tmpdir);
    return check_done();
}
