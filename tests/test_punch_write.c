/* test_punch_write.c — the punch writer's result sets (io/punch_write.c,
 * punch_write_results) read back by the project's punch reader.
 *
 * References, none of them the writer's own output:
 *   - io/punch.c with gm_read_opts.want_results: every subcase, title,
 *     subtitle, label, point id and kind, element id and value against the
 *     inputs rounded as printf("%.<digits>E") rounds them (results_compare.h);
 *   - the text itself: the NaN field of a component without a bound, the
 *     "S" line of a scalar point, the sequence numbers in columns 73-80,
 *     the element id repeated on each CBEAM station's record, a label
 *     longer than its 61 columns kept whole on "$ LABEL in full:" lines.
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
    /* no sub-rows here: io/punch.c names the components of one-row layouts
     * only (CBEAM's come back V1..V9); sub_rows_and_labels checks them */
    rt_make(&r, 0);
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

/* warnings the writer logs */
typedef struct logbuf {
    int n;
    char last[512];
} logbuf;

static void log_keep(void *user, int level, const char *msg)
{
    logbuf *b = user;
    if (level <= GMSS_LOG_WARNING) {
        b->n++;
        snprintf(b->last, sizeof b->last, "%s", msg);
    }
}

/* CBEAM stations on the page, a long label, and a block whose
 * sub-locations the layout cannot hold left out (not the whole file) */
static void sub_rows_and_labels(void)
{
    gm_results r;
    rt_make(&r, 1);
    gm_err e;
    gm_err_clear(&e);
    gm_resultset *rs = &r.set[0];
    static const char long_label[] =
        "pair form absolute, LV modes RSS, SC modes RSS, tuning global "
        "alpha 1.0350; acceleration relative to the interface";
    snprintf(rs->label, sizeof rs->label, "%s", long_label);
    char path[512];
    path_in(path, sizeof path, "beam.pch");
    logbuf lb = {0, ""};
    gm_punch_write_opts po;
    punch_write_opts_default(&po);
    po.log = (gm_log){log_keep, &lb};
    int rc = punch_write_results(&r, path, &po, &e);
    CHECK(rc == GMSS_OK && lb.n == 0, "CBEAM (11 stations) and CQUAD4-144 "
          "(5 corners) written, no warning (rc %d: %s)", rc, e.msg);
    /* the text: element 201's 11 station records, each with its id; the
     * label's first 61 characters on $LABEL, the whole on comments */
    FILE *fp = fopen(path, "r");
    char line[256], full[512] = "";
    int beam_recs = 0, in_beam = 0, label_ok = 0, first_done = 0;
    while (fp && fgets(line, sizeof line, fp)) {
        line[72] = 0;
        for (int k = 71; k >= 0 && line[k] == ' '; k--)
            line[k] = 0;
        if (strncmp(line, "$ELEMENT TYPE", 13) == 0)
            in_beam = strstr(line, " BEAM") != NULL;
        if (in_beam && strncmp(line, "       201        ", 18) == 0)
            beam_recs++;
        /* the first block's comment lines, words joined by a space */
        if (strncmp(line, "$TITLE", 6) == 0 && full[0])
            first_done = 1;
        if (strncmp(line, "$ LABEL in full: ", 17) == 0 && !first_done)
            snprintf(full, sizeof full, "%s", line + 17);
        else if (strncmp(line, "$   ", 4) == 0 && full[0] && !first_done)
            snprintf(full + strlen(full), sizeof full - strlen(full), " %s",
                     line + 4);
        if (strncmp(line, "$LABEL   = ", 11) == 0 && strlen(line + 11) == 61
            && strncmp(line + 11, long_label, 61) == 0)
            label_ok++;
    }
    if (fp)
        fclose(fp);
    CHECK(beam_recs == 11, "CBEAM element 201: 11 records with its id (one "
          "per station), %d found", beam_recs);
    CHECK(label_ok >= 1 && strcmp(full, long_label) == 0,
          "a %zu-character label: its first 61 on $LABEL (%d blocks), the "
          "whole on '$ LABEL in full:' comments ('%s')",
          strlen(long_label), label_ok, full);
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    ro.want_results = 1;
    gm_file f;
    rc = gm_punch_read(path, &ro, &f, &e);
    const gm_elemres *beam = rc == GMSS_OK && f.results
        ? rt_find(&f.results->set[0], 2, GM_RES_FORCE) : NULL;
    CHECK(beam && beam->nitem == 22 && beam->sub[10] == 10
              && beam->sub[11] == 0 && beam->eid[11] == 204
              && beam->value[10 * 9 + 2] ==
                     rt_expect(r.set[0].elemres[5].value[10 * 9 + 2],
                               RT_PUNCH, 6),
          "io/punch.c reads the CBEAM back: 22 items, element 201 stations "
          "0..10 then element 204 station 0, BM1 at station 10 as printed "
          "(rc %d: %s)", rc, e.msg);
    gm_file_free(&f);

    /* stations out of order: that block is left out with a warning */
    rs->elemres[5].sub[3] = 5;
    rc = punch_write_results(&r, path, &po, &e);
    int beam_blocks = 0, bar_blocks = 0;
    fp = fopen(path, "r");
    while (fp && fgets(line, sizeof line, fp)) {
        beam_blocks += strncmp(line, "$ELEMENT TYPE", 13) == 0
                       && strstr(line, " BEAM") != NULL;
        bar_blocks += strncmp(line, "$ELEMENT TYPE", 13) == 0
                      && strstr(line, " BAR") != NULL;
    }
    if (fp)
        fclose(fp);
    CHECK(rc == GMSS_OK && lb.n == 1 && strstr(lb.last, "CBEAM")
              && strstr(lb.last, "left out") && strstr(lb.last, "201")
              && beam_blocks == 0 && bar_blocks > 0,
          "CBEAM stations out of order: that block left out with a warning, "
          "the rest written (%d BAR blocks): %s", bar_blocks, lb.last);
    unlink(path);
    gm_results_free(&r);
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp\n");
        return 1;
    }
    roundtrip(6);
    roundtrip(10);
    sub_rows_and_labels();
    rmdir(tmpdir);
    return check_done();
}
