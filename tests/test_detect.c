/* test_detect.c — format detection from content, and one run written in
 * two formats by the project's own fixture writers reads back as identical
 * mode sets. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "detect.h"
#include "fixture_h5msc.h"
#include "fixture_op2.h"
#include "fixture_op4.h"
#include "modeset.h"

static char dir_[64];

static const char *tmp(const char *name)
{
    static char p[8][256];
    static int k;
    k = (k + 1) % 8;
    snprintf(p[k], sizeof p[k], "%s/%s", dir_, name);
    return p[k];
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static void expect_format(const char *path, const char *want)
{
    const char *fmt = NULL;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_detect_format(path, &fmt, &e);
    CHECK(st == 0 && fmt && strcmp(fmt, want) == 0, "%s detected as %s (%s)",
          strrchr(path, '/') + 1, want, st ? e.msg : fmt);
}

static void expect_error(const char *path, int status, const char *needle)
{
    const char *fmt = NULL;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_detect_format(path, &fmt, &e);
    CHECK(st == status && strstr(e.msg, needle) && strstr(e.msg, path),
          "%s: status %d, message names the file and says '%s': %s", path,
          status, needle, e.msg);
}

/* OP2 fixture holding the HDF5 fixture's subcase 1, word size w. */
static int write_op2_like_h5(const char *path, int big, int w)
{
    enum { NMAX = 16 };
    int nm = fx_h5msc_nmode(1);
    if (nm > NMAX)
        return -1;
    int32_t id[NMAX];
    double ev[NMAX], gmass[NMAX];
    static double shape[NMAX * FX_H5_NPOINT * 6];
    for (int k = 0; k < nm; k++) {
        gm_mode m;
        fx_h5msc_mode(1, k + 1, &m);
        id[k] = m.id;
        ev[k] = m.eigenvalue;
        gmass[k] = m.genmass;
        for (int p = 0; p < FX_H5_NPOINT; p++)
            for (int c = 0; c < 6; c++)
                shape[((size_t)k * FX_H5_NPOINT + p) * 6 + c] =
                    fx_h5msc_phi(1, k + 1, fx_h5msc_point_id[p], c);
    }
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.subcase = 1;
    fm.nmode = nm;
    fm.mode_id = id;
    fm.eigenvalue = ev;
    fm.genmass = gmass;
    fm.with_lama = 1;
    fm.with_vectors = 1;
    fm.npoint = FX_H5_NPOINT;
    fm.point_id = fx_h5msc_point_id;
    fm.shape = shape;
    gm_err e;
    gm_err_clear(&e);
    return fixture_op2_write(path, big, w, &fm, &e);
}

static void same_run_two_formats(void)
{
    char why[256] = "";
    CHECK(fx_h5msc_write(tmp("run.h5"), FX_H5_PLAIN, why, sizeof why) == 0,
          "HDF5 fixture written (%s)", why);
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.subcase = 1;
    o.want_elements = 0;
    gm_file fh;
    gm_err e;
    gm_err_clear(&e);
    int sh = gm_read_any(tmp("run.h5"), &o, &fh, &e);
    CHECK(sh == 0, "HDF5 fixture reads (%s)", e.msg);
    static const struct {
        int big, w;
        double rtol;
    } v[] = {{0, 8, 1e-15}, {1, 8, 1e-15}, {0, 4, 1e-6}, {1, 4, 1e-6}};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        const char *p = tmp("run.op2");
        CHECK(write_op2_like_h5(p, v[i].big, v[i].w) == 0,
              "OP2 fixture (%s-endian, %d-byte words) written",
              v[i].big ? "big" : "little", v[i].w);
        gm_file fo;
        int so = gm_read_any(p, &o, &fo, &e);
        CHECK(so == 0, "OP2 fixture reads (%s)", e.msg);
        CHECK(so == 0 && fo.big_endian == v[i].big &&
                  fo.word_bytes == v[i].w,
              "OP2 endianness and word size reported");
        if (so == 0 && sh == 0 && fo.nset == 1 && fh.nset >= 1) {
            why[0] = '\0';
            int d = gm_modeset_compare(&fo.set[0], gm_file_find_set(&fh, 1),
                                       v[i].rtol, why, sizeof why);
            CHECK(d == 0,
                  "same run from OP2 (%s, %d-byte) and HDF5: identical mode "
                  "sets within %.0e (%s)",
                  v[i].big ? "BE" : "LE", v[i].w, v[i].rtol, why);
        }
        if (so == 0)
            gm_file_free(&fo);
        unlink(p);
    }
    if (sh == 0)
        gm_file_free(&fh);
    unlink(tmp("run.h5"));
}

int main(void)
{
    snprintf(dir_, sizeof dir_, "/tmp/gmss_detect_XXXXXX");
    if (!mkdtemp(dir_))
        check_skip_all("cannot make a scratch directory");

    /* each format from content, whatever the file is called */
    CHECK(write_op2_like_h5(tmp("a.dat"), 0, 4) == 0, "OP2 LE written");
    expect_format(tmp("a.dat"), GM_FMT_OP2);
    CHECK(write_op2_like_h5(tmp("b.dat"), 1, 8) == 0, "OP2 BE 64 written");
    expect_format(tmp("b.dat"), GM_FMT_OP2);
    char why[256];
    CHECK(fx_h5msc_write(tmp("c.dat"), FX_H5_PLAIN, why, sizeof why) == 0,
          "HDF5 written");
    expect_format(tmp("c.dat"), GM_FMT_HDF5);
    CHECK(fx_h5msc_write(tmp("c2.dat"), FX_H5_USERBLOCK, why, sizeof why) == 0,
          "HDF5 with user block written");
    expect_format(tmp("c2.dat"), GM_FMT_HDF5);
    static const double a[6] = {1, 2, 3, 4, 5, 6};
    fx_op4_matrix m = {"KAA", 2, 3, 2, a};
    fx_op4_opts ot = {0, 0, 0, 2, FX_OP4_DENSE};
    CHECK(fx_op4_write(tmp("d.dat"), &m, 1, &ot) == 0, "OP4 text written");
    expect_format(tmp("d.dat"), GM_FMT_OP4);
    fx_op4_opts ob = {1, 1, 0, 2, FX_OP4_BIGMAT};
    CHECK(fx_op4_write(tmp("e.dat"), &m, 1, &ob) == 0, "OP4 binary written");
    expect_format(tmp("e.dat"), GM_FMT_OP4);
    write_text(tmp("f.dat"),
               "$TITLE   = T                                                   "
               "              1\n"
               "$EIGENVECTOR                                                   "
               "              2\n");
    expect_format(tmp("f.dat"), GM_FMT_PUNCH);
    write_text(tmp("g.dat"), "# history\ntime,a\n0,1\n");
    expect_format(tmp("g.dat"), GM_FMT_CSV);

    /* NASTRAN bulk data: read as a punch file's bulk data, so a DMIG past
     * the first lines (here after 60 GRID cards) is found; a CSV header
     * that starts with a card name is still CSV */
    {
        char bulk[8192];
        size_t n = (size_t)snprintf(bulk, sizeof bulk,
                                    "$ a model\n$ comments first\n");
        for (int g = 1; g <= 60; g++)
            n += (size_t)snprintf(bulk + n, sizeof bulk - n,
                                  "GRID    %8d        %8.1f     0.0     0.0\n",
                                  g, (double)g);
        snprintf(bulk + n, sizeof bulk - n,
                 "DMIG    KAAX           0       6       1\n"
                 "DMIG    KAAX           1       1               1       1"
                 "     2.5\nENDDATA\n");
        write_text(tmp("h.bdf"), bulk);
        expect_format(tmp("h.bdf"), GM_FMT_PUNCH);
        gm_read_opts o;
        gm_read_opts_default(&o);
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int st = gm_read_any(tmp("h.bdf"), &o, &f, &e);
        CHECK(st == 0 && f.nmatrix == 1 && strcmp(f.matrix[0].name, "KAAX") == 0
                  && f.matrix[0].nnz == 1 && f.matrix[0].val[0] == 2.5,
              "bulk data: the DMIG after 60 GRID cards read (%s)", e.msg);
        if (st == 0)
            gm_file_free(&f);
        write_text(tmp("i.bdf"), "BEGIN BULK\nGRID,1,,0.,0.,0.\nENDDATA\n");
        expect_format(tmp("i.bdf"), GM_FMT_PUNCH);
        write_text(tmp("j.bdf"), "GRID,1,,0.,0.,0.\n");
        expect_format(tmp("j.bdf"), GM_FMT_PUNCH);
        write_text(tmp("k.csv"), "GRID,T1,T2\n1,0.5,0.25\n");
        expect_format(tmp("k.csv"), GM_FMT_CSV);
    }

    /* what is not a result file */
    write_text(tmp("empty.op2"), "");
    expect_error(tmp("empty.op2"), GMSS_E_FORMAT, "empty");
    write_text(tmp("junk.op2"), "\x01\x02\x03hello world\xff\xfe");
    expect_error(tmp("junk.op2"), GMSS_E_FORMAT, "not a format");
    /* OUTPUT2 FORM=FORMATTED (as in pyNastran's plate_formatted.op2):
     * named as such, not taken for a CSV file */
    write_text(tmp("formatted.op2"),
               "X 0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ$/+-()'=.*\"#%&,;:<>?@"
               "![]^_\\        020080\n 62^626N6C^66^GNASTGRAN\n");
    expect_error(tmp("formatted.op2"), GMSS_E_FORMAT, "formatted OUTPUT2");
    /* an HDF5 file whose CR bytes a text-mode copy removed (4 of
     * pyNastran's stored .h5 files start so): named as damaged */
    {
        static const unsigned char lf[16] = { 0x89, 'H', 'D', 'F', 0x0a, 0x1a,
                                              0x0a, 0x00, 0, 0, 0, 0, 8, 8, 0, 4 };
        FILE *fp = fopen(tmp("crlf.h5"), "wb");
        if (fp) {
            fwrite(lf, 1, sizeof lf, fp);
            fclose(fp);
        }
        expect_error(tmp("crlf.h5"), GMSS_E_FORMAT, "carriage return");
    }
    expect_error(dir_, GMSS_E_IO, "directory");
    expect_error(tmp("absent.op2"), GMSS_E_IO, "cannot open");
    {
        gm_read_opts o;
        gm_read_opts_default(&o);
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        CHECK(gm_read_any(tmp("junk.op2"), &o, &f, &e) == GMSS_E_FORMAT &&
                  f.nset == 0,
              "gm_read_any on junk fails and leaves the file empty");
    }

    same_run_two_formats();

    const char *names[] = {"a.dat", "b.dat", "c.dat", "c2.dat", "d.dat",
                           "e.dat", "f.dat", "g.dat", "empty.op2", "junk.op2",
                           "formatted.op2", "crlf.h5", "h.bdf", "i.bdf", "j.bdf",
                           "k.csv"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        unlink(tmp(names[i]));
    rmdir(dir_);
    return check_done();
}
