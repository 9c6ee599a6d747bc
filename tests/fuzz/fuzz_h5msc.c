/* fuzz_h5msc.c — libFuzzer harness for the h5msc reader (io/h5msc.c).
 *
 * Two kinds of input:
 *
 *  - a whole HDF5 file (the raw mode): written to a tmpfs file (HDF5
 *    cannot open a memfd through /proc/self/fd);
 *  - "GMSSEDIT" + a recipe (the structured mode, issue 21): byte 8 picks
 *    the fixture variant (tests/fixture_h5msc.h: float32/int32, reordered
 *    members, user block, buckling subcase), then every 12 bytes are one
 *    dataset value edit: table/field (from the fields the reader uses),
 *    row, array element, a value selector and 8 value bytes.  The values
 *    are extremes (INT64_MIN/MAX, 0, -1, 2^31; NaN, +-inf, 0, -0, 1e308,
 *    denormals), small integers (ids and codes that collide with the
 *    fixture's own: duplicate grids, a domain's ANALYSIS, mode numbers) or
 *    the raw 8 bytes.  fx_h5msc_write_edits writes the file.  Byte-level
 *    mutation of a whole HDF5 file almost never gets past HDF5's own
 *    checks to the content; these inputs reach the reader's joins and
 *    content checks at once (the ANALYSIS-8-among-2 heap write of issue 21
 *    is one edit).
 *
 * Either way the file goes through the sniffer and gm_h5msc_read with
 * everything requested (shapes, elements, matrices, result sets), and once
 * more asking for eigenvalues only.  Beyond "no crash, no sanitizer
 * report" the harness aborts when a read breaks a contract: a failure
 * without a message; an object HDF5 still holds open (H5Fget_obj_count);
 * a success whose data break what the reader promises (finite unique grid
 * coordinates and ids, FREQ and OMEGA from EIGEN, positive generalized
 * mass, points ascending and unique, finite shapes).  Each read first runs
 * in a forked checking child (io/isolate.h), so a crash inside libhdf5 on a
 * damaged file ends as GMSS_E_FORMAT, not as a fuzzer crash; gmss's own
 * crashes still abort.  Build: meson setup build-fuzz -Dfuzz=true with
 * CC=clang (see tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include <hdf5.h>
#include <math.h>
#include <string.h>

#include "fixture_h5msc.h"
#include "h5msc.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define EDIT_MAGIC "GMSSEDIT"
#define EDIT_BYTES 12
#define MAX_EDITS 16

/* The fields the reader uses, per dataset (names as the fixture writes
 * them); 1 = integer. */
static const struct {
    const char *table, *field;
    int is_int, count;
} edit_fields[] = {
    {"DOMAINS", "ID", 1, 1},          {"DOMAINS", "SUBCASE", 1, 1},
    {"DOMAINS", "ANALYSIS", 1, 1},    {"DOMAINS", "MODE", 1, 1},
    {"EIGENVALUE", "MODE", 1, 1},     {"EIGENVALUE", "ORDER", 1, 1},
    {"EIGENVALUE", "EIGEN", 0, 1},    {"EIGENVALUE", "OMEGA", 0, 1},
    {"EIGENVALUE", "FREQ", 0, 1},     {"EIGENVALUE", "MASS", 0, 1},
    {"EIGENVALUE", "STIFF", 0, 1},    {"EIGENVALUE", "DOMAIN_ID", 1, 1},
    {"EIGENVECTOR", "ID", 1, 1},      {"EIGENVECTOR", "X", 0, 1},
    {"EIGENVECTOR", "RZ", 0, 1},      {"EIGENVECTOR", "DOMAIN_ID", 1, 1},
    {"GRID", "ID", 1, 1},             {"GRID", "CP", 1, 1},
    {"GRID", "X", 0, 3},              {"GRID", "CD", 1, 1},
    {"SPOINT", "ID", 1, 1},           {"BAR", "EID", 1, 1},
    {"BAR", "BM1A", 0, 1},            {"BAR", "DOMAIN_ID", 1, 1},
    {"BEAM", "SD", 0, 11},            {"ELAS1", "DOMAIN_ID", 1, 1},
};
#define NFIELDS ((int)(sizeof edit_fields / sizeof edit_fields[0]))

static const int64_t int_extreme[] = {INT64_MIN, INT64_MIN + 1, -1, 0,
                                      INT32_MAX, (int64_t)INT32_MAX + 1,
                                      INT64_MAX - 1, INT64_MAX};
static const double real_extreme[] = {NAN, INFINITY, -INFINITY, 0.0, -0.0,
                                      1e308, -1e308, 4.9e-324, -1.0, 1e-300};
#define NINTX ((int)(sizeof int_extreme / sizeof int_extreme[0]))
#define NREALX ((int)(sizeof real_extreme / sizeof real_extreme[0]))

/* Write the fixture the recipe describes to path; 0 when written. */
static int write_recipe(const uint8_t *p, size_t n, const char *path)
{
    static const unsigned variant_bits[4] = {FX_H5_FLOAT32, FX_H5_REORDER,
                                             FX_H5_USERBLOCK,
                                             FX_H5_BUCKLING_2};
    unsigned flags = 0;
    if (n > 0)
        for (int b = 0; b < 4; b++)
            if (p[0] & (1u << b))
                flags |= variant_bits[b];
    fx_h5_edit ed[MAX_EDITS];
    int ned = 0;
    for (size_t at = 1; at + EDIT_BYTES <= n && ned < MAX_EDITS;
         at += EDIT_BYTES) {
        const uint8_t *q = p + at;
        int fi = q[0] % NFIELDS;
        fx_h5_edit *x = &ed[ned++];
        x->table = edit_fields[fi].table;
        x->field = edit_fields[fi].field;
        x->row = q[1] % 32;
        x->k = q[2] % edit_fields[fi].count;
        int64_t raw;
        double rawd;
        memcpy(&raw, q + 4, 8);
        memcpy(&rawd, q + 4, 8);
        unsigned sel = q[3] % 4;
        if (edit_fields[fi].is_int) {
            x->ivalue = sel == 0   ? int_extreme[(size_t)(raw & 0xff) % NINTX]
                        : sel == 1 ? (raw & 0x3f) - 8 /* -8..55: collide */
                                   : raw;
            x->value = (double)x->ivalue;
        } else {
            x->value = sel == 0   ? real_extreme[(size_t)(raw & 0xff) % NREALX]
                       : sel == 1 ? (double)((raw & 0xff) - 64) / 8
                                  : rawd;
            x->ivalue = 0;
        }
    }
    char why[256];
    return fx_h5msc_write_edits(path, flags, ed, ned, NULL, why, sizeof why);
}

/* What a successful read promises (doc/formats-hdf5.md). */
static void check_contracts(const gm_file *f)
{
    for (int32_t i = 0; i < f->ngrid; i++) {
        for (int k = 0; k < 3; k++)
            if (!isfinite(f->grid[i].x[k]))
                abort();
        if (i > 0 && f->grid[i].id <= f->grid[i - 1].id)
            abort();
    }
    for (int32_t s = 0; s < f->nset; s++) {
        const gm_modeset *m = &f->set[s];
        for (int32_t j = 0; j < m->nmode; j++) {
            const gm_mode *g = &m->mode[j];
            double root = sqrt(fabs(g->eigenvalue));
            if (fabs(g->radians - root) > 1e-6 * fmax(fabs(g->radians), root)
                || (!isnan(g->genmass) && !(g->genmass > 0)))
                abort();
        }
        for (int32_t p = 1; p < m->npoint; p++)
            if (m->point[p].id <= m->point[p - 1].id)
                abort();
        if (m->shape)
            for (size_t q = 0; q < (size_t)m->nmode * (size_t)m->npoint * 6;
                 q++)
                if (!isfinite(m->shape[q]))
                    abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[96];
    const size_t nm = sizeof EDIT_MAGIC - 1;
    if (size >= nm && memcmp(data, EDIT_MAGIC, nm) == 0) {
        /* the fixture goes where the raw mode puts its file */
        fuzz_input_tmpfile(data, 0, path, sizeof path);
        if (write_recipe(data + nm, size - nm, path) != 0) {
            unlink(path);
            return 0;
        }
    } else {
        fuzz_input_tmpfile(data, size, path, sizeof path);
        (void)gm_h5msc_sniff(data, (int64_t)size);
    }
    for (int pass = 0; pass < 2; pass++) {
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_results = pass == 0; /* result sets too (static subcases) */
        if (pass == 1) {
            o.want_shapes = 0;
            o.want_elements = 0;
            o.want_matrices = 0;
        }
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int rc = gm_h5msc_read(path, &o, &f, &e);
        fuzz_check_read(rc, &e);
        /* gmss's own code crashed in the checking child (io/isolate.h):
         * the child's sanitizer report is in the log; fail loudly here too.
         * A crash inside libhdf5 is the file's fault and a clean error. */
        if (rc == GMSS_E_INTERNAL && strstr(e.msg, "checking process"))
            abort();
        if (rc == GMSS_OK)
            check_contracts(&f);
        gm_file_free(&f);
        /* Every file, group, dataset, datatype and attribute the reader
         * opened must be closed again, on success and on every error path:
         * an id left open keeps the file (and its descriptor) alive and is
         * invisible to LeakSanitizer. */
        if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) > 0)
            abort();
    }
    unlink(path);
    return 0;
}
