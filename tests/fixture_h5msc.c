/* fixture_h5msc.c — see fixture_h5msc.h. */
#include "fixture_h5msc.h"

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "h5xfer.h"

const int32_t fx_h5msc_point_id[FX_H5_NPOINT] = {1, 3, 5, 7, 10, FX_H5_SPOINT};

/* written order of the points per subcase (not sorted on purpose) */
static const int32_t point_order[2][FX_H5_NPOINT] = {
    {5, 1, FX_H5_SPOINT, 10, 3, 7},
    {1, 3, 5, 7, 10, FX_H5_SPOINT},
};
static const int32_t grid_order[FX_H5_NGRID] = {5, 1, 10, 3, 7};

/* ---- known content --------------------------------------------------------- */

int fx_h5msc_nmode(int subcase)
{
    return subcase == 1 ? 3 : subcase == 2 ? 2 : 0;
}

void fx_h5msc_mode(int subcase, int mode, gm_mode *out)
{
    memset(out, 0, sizeof *out);
    out->id = mode;
    out->order = mode;
    out->cycles = 8.0 * mode + 0.5 * subcase;   /* Hz */
    out->radians = 6.283185307179586477 * out->cycles;   /* 2 pi f */
    out->eigenvalue = out->radians * out->radians;
    out->genmass = 1.0 + 0.5 * mode;
    out->genstiff = out->eigenvalue * out->genmass;
}

double fx_h5msc_phi(int subcase, int mode, int32_t id, int comp)
{
    if (id == FX_H5_SPOINT && comp > 0)
        return 0.0;
    double sign = (mode + comp) % 2 ? -1.0 : 1.0;
    return sign * (0.25 * subcase + 0.5 * mode + 0.0625 * id + 0.125 * comp)
           - (comp == 5 ? 3.0 : 0.0);
}

void fx_h5msc_grid(int i, gm_grid *g)
{
    memset(g, 0, sizeof *g);
    g->id = fx_h5msc_point_id[i];
    g->cp = g->id == 7 ? 1 : 0;
    g->cd = g->id == 3 ? 2 : 0;
    g->ps = g->id == 1 ? 123456 : 0;
    g->x[0] = g->id;
    g->x[1] = 2.0 * g->id;
    g->x[2] = -0.5 * g->id;
}

/* ---- compound layouts (MSC member names and types) -------------------------- */

enum { K_INT = 1, K_REAL = 2, K_STR = 3 };

typedef struct fld {
    const char *name;
    int kind;
    int count;   /* 1 scalar, else array length */
} fld;

#define F_I(n) {n, K_INT, 1}
#define F_R(n) {n, K_REAL, 1}

static const fld f_domains[] = {
    F_I("ID"), F_I("SUBCASE"), F_I("STEP"), F_I("ANALYSIS"),
    F_R("TIME_FREQ_EIGR"), F_R("EIGI"), F_I("MODE"), F_I("DESIGN_CYCLE"),
    F_I("RANDOM"), F_I("SE"), F_I("AFPM"), F_I("TRMC"), F_I("INSTANCE"),
    F_I("MODULE"), F_I("SUBSTEP"), F_I("IMPFID")};
static const fld f_eigenvalue[] = {
    F_I("MODE"), F_I("ORDER"), F_R("EIGEN"), F_R("OMEGA"), F_R("FREQ"),
    F_R("MASS"), F_R("STIFF"), F_I("RESFLG"), F_I("FLDFLG"), F_I("DOMAIN_ID")};
static const fld f_eigenvector[] = {
    F_I("ID"), F_R("X"), F_R("Y"), F_R("Z"), F_R("RX"), F_R("RY"), F_R("RZ"),
    F_I("DOMAIN_ID")};
static const fld f_grid[] = {
    F_I("ID"), F_I("CP"), {"X", K_REAL, 3}, F_I("CD"), F_I("PS"), F_I("SEID"),
    F_I("DOMAIN_ID")};
static const fld f_point[] = {F_I("ID"), F_I("DOMAIN_ID")};

static const fld f_bar_force[] = {
    F_I("EID"), F_R("BM1A"), F_R("BM2A"), F_R("BM1B"), F_R("BM2B"), F_R("TS1"),
    F_R("TS2"), F_R("AF"), F_R("TRQ"), F_I("DOMAIN_ID")};
static const fld f_beam_force[] = {
    F_I("EID"), {"GRID", K_INT, 11}, {"SD", K_REAL, 11}, {"BM1", K_REAL, 11},
    {"BM2", K_REAL, 11}, {"TS1", K_REAL, 11}, {"TS2", K_REAL, 11},
    {"AF", K_REAL, 11}, {"TTRQ", K_REAL, 11}, {"WTRQ", K_REAL, 11},
    F_I("DOMAIN_ID")};
static const fld f_elas_force[] = {F_I("EID"), F_R("F"), F_I("DOMAIN_ID")};
static const fld f_plate_force[] = {
    F_I("EID"), F_R("MX"), F_R("MY"), F_R("MXY"), F_R("BMX"), F_R("BMY"),
    F_R("BMXY"), F_R("TX"), F_R("TY"), F_I("DOMAIN_ID")};
static const fld f_quad4cn_force[] = {
    F_I("EID"), {"TERM", K_STR, 1}, {"GRID", K_INT, 5}, {"MX", K_REAL, 5},
    {"MY", K_REAL, 5}, {"MXY", K_REAL, 5}, {"BMX", K_REAL, 5},
    {"BMY", K_REAL, 5}, {"BMXY", K_REAL, 5}, {"TX", K_REAL, 5},
    {"TY", K_REAL, 5}, F_I("DOMAIN_ID")};
static const fld f_bar_stress[] = {
    F_I("EID"), F_R("X1A"), F_R("X2A"), F_R("X3A"), F_R("X4A"), F_R("AX"),
    F_R("MAXA"), F_R("MINA"), F_R("MST"), F_R("X1B"), F_R("X2B"), F_R("X3B"),
    F_R("X4B"), F_R("MAXB"), F_R("MINB"), F_R("MSC"), F_I("DOMAIN_ID")};
static const fld f_rod_stress[] = {
    F_I("EID"), F_R("A"), F_R("MSA"), F_R("T"), F_R("MST"), F_I("DOMAIN_ID")};

#define NF(a) ((int)(sizeof a / sizeof a[0]))

const fx_h5msc_etable fx_h5msc_etables[] = {
    {"ELEMENT_FORCE", "BAR", "CBAR", 2, {101, 102}, 8, "BM1A", "TRQ"},
    {"ELEMENT_FORCE", "BEAM", "CBEAM", 1, {201, 0}, 99, "GRID[0]",
     "WTRQ[10]"},
    {"ELEMENT_FORCE", "ELAS1", "CELAS1", 2, {301, 302}, 1, "F", "F"},
    {"ELEMENT_FORCE", "TRIA3", "CTRIA3", 1, {401, 0}, 8, "MX", "TY"},
    {"ELEMENT_FORCE", "QUAD4", "CQUAD4", 1, {411, 0}, 8, "MX", "TY"},
    {"ELEMENT_FORCE", "QUAD4_CN", NULL, 1, {501, 0}, 45, "GRID[0]", "TY[4]"},
    {"STRESS", "BAR", "CBAR", 2, {101, 102}, 15, "X1A", "MSC"},
    {"STRESS", "ROD", "CROD", 1, {601, 0}, 4, "A", "MST"},
};
const int fx_h5msc_netable = NF(fx_h5msc_etables);

static const fld *const etable_fields[] = {
    f_bar_force, f_beam_force, f_elas_force, f_plate_force, f_plate_force,
    f_quad4cn_force, f_bar_stress, f_rod_stress};
static const int etable_nfields[] = {
    NF(f_bar_force), NF(f_beam_force), NF(f_elas_force), NF(f_plate_force),
    NF(f_plate_force), NF(f_quad4cn_force), NF(f_bar_stress),
    NF(f_rod_stress)};

/* Is numeric component comp of table t an integer field? */
static int comp_is_int(int t, int comp)
{
    const fld *f = etable_fields[t];
    int k = 0;
    for (int i = 0; i < etable_nfields[t]; i++) {
        if (f[i].kind == K_STR || !strcmp(f[i].name, "EID")
            || !strcmp(f[i].name, "DOMAIN_ID"))
            continue;
        if (comp < k + f[i].count)
            return f[i].kind == K_INT;
        k += f[i].count;
    }
    return 0;
}

const char *fx_h5msc_comp_name(int t, int comp, char *buf, size_t n)
{
    const fld *f = etable_fields[t];
    int k = 0;
    snprintf(buf, n, "?");
    for (int i = 0; i < etable_nfields[t]; i++) {
        if (f[i].kind == K_STR || !strcmp(f[i].name, "EID")
            || !strcmp(f[i].name, "DOMAIN_ID"))
            continue;
        if (comp < k + f[i].count) {
            if (f[i].count == 1)
                snprintf(buf, n, "%s", f[i].name);
            else
                snprintf(buf, n, "%s[%d]", f[i].name, comp - k);
            break;
        }
        k += f[i].count;
    }
    return buf;
}

double fx_h5msc_elem(int t, int subcase, int mode, int32_t eid, int comp)
{
    if (comp_is_int(t, comp))
        return 1000.0 + eid + comp;   /* e.g. BEAM GRID[k] */
    double sign = (eid + comp + mode) % 2 ? -1.0 : 1.0;
    return sign * (100.0 * t + 10.0 * subcase + 2.0 * mode + 0.5 * (eid % 100)
                   + 0.25 * comp);
}

/* ---- a generic compound table writer ------------------------------------------ */

typedef struct wr {
    hid_t fid;
    unsigned flags;
    char *why;
    size_t whylen;
    const fx_h5_edit *ed;
    int ned;
    int napplied;
} wr;

/* Does dataset path end in "/table"? */
static int path_is(const char *path, const char *table)
{
    size_t n = strlen(path), m = strlen(table);
    return m < n && path[n - m - 1] == '/' && strcmp(path + n - m, table) == 0;
}

/* Apply the edits for dataset path to the row buffer (slots of 8 bytes:
 * int64 for integer fields, double for reals). */
static void apply_edits(wr *w, const char *path, const fld *f, int nf,
                        int nrow, int ns, unsigned char *buf)
{
    for (int q = 0; q < w->ned; q++) {
        const fx_h5_edit *ed = &w->ed[q];
        if (!ed->table || !ed->field || !path_is(path, ed->table)
            || ed->row < 0 || ed->row >= nrow)
            continue;
        int slot = 0;
        for (int i = 0; i < nf; slot += f[i].count, i++) {
            if (strcmp(f[i].name, ed->field) != 0 || f[i].kind == K_STR
                || ed->k < 0 || ed->k >= f[i].count)
                continue;
            unsigned char *p =
                buf + ((size_t)ed->row * (size_t)ns + (size_t)(slot + ed->k)) * 8;
            if (f[i].kind == K_INT)
                memcpy(p, &ed->ivalue, 8);
            else
                memcpy(p, &ed->value, 8);
            w->napplied++;
            break;
        }
    }
}

/* Row values: [nrow][nslot] doubles, one slot per scalar value (strings
 * take one slot and are written as "CEN"). */
static int nslots(const fld *f, int nf)
{
    int n = 0;
    for (int i = 0; i < nf; i++)
        n += f[i].count;
    return n;
}

static hid_t file_base(const wr *w, int kind)
{
    if (kind == K_INT)
        return (w->flags & FX_H5_FLOAT32) ? H5T_STD_I32LE : H5T_STD_I64LE;
    return (w->flags & FX_H5_FLOAT32) ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
}

static hid_t make_type(const wr *w, const fld *f, int nf, int memory)
{
    /* member types and sizes */
    hid_t mt[32];
    size_t sz[32], total = 0;
    for (int i = 0; i < nf; i++) {
        hid_t base;
        if (f[i].kind == K_STR) {
            base = H5Tcopy(H5T_C_S1);
            H5Tset_size(base, 4);
            H5Tset_strpad(base, H5T_STR_NULLTERM);
        } else {
            base = H5Tcopy(memory ? (f[i].kind == K_INT ? H5T_NATIVE_INT64
                                                        : H5T_NATIVE_DOUBLE)
                                  : file_base(w, f[i].kind));
        }
        if (f[i].count > 1) {
            hsize_t d = (hsize_t)f[i].count;
            mt[i] = H5Tarray_create2(base, 1, &d);
            H5Tclose(base);
        } else {
            mt[i] = base;
        }
        sz[i] = memory ? (size_t)f[i].count * 8 : H5Tget_size(mt[i]);
        total += sz[i];
    }
    hid_t ct = H5Tcreate(H5T_COMPOUND, total);
    size_t off = 0;
    if (memory) {
        for (int i = 0; i < nf; i++) {
            H5Tinsert(ct, f[i].name, off, mt[i]);
            off += sz[i];
        }
    } else {
        int rev = (w->flags & FX_H5_REORDER) != 0;
        for (int j = 0; j < nf; j++) {
            int i = rev ? nf - 1 - j : j;
            H5Tinsert(ct, f[i].name, off, mt[i]);
            off += sz[i];
        }
    }
    for (int i = 0; i < nf; i++)
        H5Tclose(mt[i]);
    return ct;
}

static int write_table(wr *w, const char *path, const fld *f, int nf,
                       int nrow, const double *val)
{
    int ns = nslots(f, nf);
    unsigned char *buf = calloc((size_t)(nrow > 0 ? nrow : 1), (size_t)ns * 8);
    if (!buf) {
        snprintf(w->why, w->whylen, "out of memory");
        return -1;
    }
    for (int r = 0; r < nrow; r++) {
        int s = 0;
        for (int i = 0; i < nf; i++)
            for (int k = 0; k < f[i].count; k++, s++) {
                unsigned char *p = buf + ((size_t)r * (size_t)ns + (size_t)s) * 8;
                double v = val[(size_t)r * (size_t)ns + (size_t)s];
                if (f[i].kind == K_INT) {
                    int64_t iv = (int64_t)v;
                    memcpy(p, &iv, 8);
                } else if (f[i].kind == K_STR) {
                    memcpy(p, "CEN", 4);
                } else {
                    memcpy(p, &v, 8);
                }
            }
    }
    apply_edits(w, path, f, nf, nrow, ns, buf);
    hid_t ft = make_type(w, f, nf, 0), mt = make_type(w, f, nf, 1);
    hsize_t dims = (hsize_t)nrow, maxd = H5S_UNLIMITED;
    hsize_t chunk = nrow > 0 ? (hsize_t)nrow : 1;
    hid_t sp = H5Screate_simple(1, &dims, &maxd);
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 1, &chunk);
    H5Pset_deflate(dcpl, 1);
    hid_t d = H5Dcreate2(w->fid, path, ft, sp, lcpl, dcpl, H5P_DEFAULT);
    int rc = 0;
    if (d < 0 || gm_h5_write_rows(d, mt, ft, nrow > 0 ? (size_t)nrow : 0,
                                  buf) < 0) {
        snprintf(w->why, w->whylen, "writing %s failed", path);
        rc = -1;
    }
    if (d >= 0) {
        hsize_t one = 1;
        hid_t asp = H5Screate_simple(1, &one, &one);
        hid_t a = H5Acreate2(d, "version", H5T_STD_I64LE, asp, H5P_DEFAULT,
                             H5P_DEFAULT);
        int64_t version = 0;
        H5Awrite(a, H5T_NATIVE_INT64, &version);
        H5Aclose(a);
        H5Sclose(asp);
        H5Dclose(d);
    }
    H5Pclose(dcpl);
    H5Pclose(lcpl);
    H5Sclose(sp);
    H5Tclose(mt);
    H5Tclose(ft);
    free(buf);
    return rc;
}

/* ---- the datasets -------------------------------------------------------------- */

/* domains: eigenvalue summary (subcase 1 under SUBCASE 0, subcase 2 under
 * its own), then the result domains of the eigenvectors and elements */
typedef struct fx_dom {
    int id, subcase, analysis, mode;
} fx_dom;
static const fx_dom doms[] = {
    {31, 2, 0, 1}, {32, 2, 0, 2},                  /* summary, subcase 2 */
    {1, 0, 0, 1},  {2, 0, 0, 2},  {3, 0, 0, 3},    /* summary, subcase 1 */
    {11, 1, 2, 1}, {12, 1, 2, 2}, {13, 1, 2, 3},   /* results, subcase 1 */
    {21, 2, 2, 1}, {22, 2, 2, 2},                  /* results, subcase 2 */
};
#define NDOM ((int)(sizeof doms / sizeof doms[0]))

/* the result domain of (subcase, mode) */
static int result_domain(int subcase, int mode)
{
    return subcase * 10 + mode;
}

static int write_all(wr *w)
{
    double v[64 * 128];
    const unsigned fl = w->flags;

    /* DOMAINS */
    for (int r = 0; r < NDOM; r++) {
        double *p = v + r * 16;
        memset(p, 0, 16 * sizeof *p);
        p[0] = doms[r].id;
        p[1] = doms[r].subcase;
        p[3] = (fl & FX_H5_BUCKLING_2) && doms[r].subcase == 2
                       && doms[r].analysis == 2
                   ? 8
                   : doms[r].analysis;
        p[6] = doms[r].mode;
    }
    if (write_table(w, "/NASTRAN/RESULT/DOMAINS", f_domains, NF(f_domains),
                    NDOM, v))
        return -1;

    /* SUMMARY/EIGENVALUE */
    if (!(fl & FX_H5_NO_EIGENVALUE)) {
        int n = 0;
        for (int s = 1; s <= 2; s++)
            for (int k = 1; k <= fx_h5msc_nmode(s); k++, n++) {
                gm_mode m;
                fx_h5msc_mode(s, k, &m);
                double *p = v + n * 10;
                memset(p, 0, 10 * sizeof *p);
                p[0] = k;
                p[1] = k;
                p[2] = m.eigenvalue;
                p[3] = m.radians;
                p[4] = m.cycles;
                p[5] = m.genmass;
                p[6] = m.genstiff;
                p[9] = s == 1 ? k : 30 + k;   /* summary domain */
            }
        if (write_table(w, "/NASTRAN/RESULT/SUMMARY/EIGENVALUE", f_eigenvalue,
                        NF(f_eigenvalue), n, v))
            return -1;
    }

    /* NODAL/EIGENVECTOR: subcase 1 modes 1..3, then subcase 2 modes 1..2 */
    {
        int n = 0;
        for (int s = 1; s <= 2; s++)
            for (int k = 1; k <= fx_h5msc_nmode(s); k++)
                for (int q = 0; q < FX_H5_NPOINT; q++, n++) {
                    int32_t id = point_order[s - 1][q];
                    double *p = v + n * 8;
                    p[0] = id;
                    for (int c = 0; c < 6; c++)
                        p[1 + c] = fx_h5msc_phi(s, k, id, c);
                    p[7] = result_domain(s, k);
                }
        if (fl & FX_H5_NAN)
            v[FX_H5_NAN_ROW * 8 + 2] = NAN;
        if (fl & FX_H5_BAD_DOMAIN)
            v[FX_H5_BAD_ROW * 8 + 7] = 999;
        if (fl & FX_H5_DROP_ROW)
            n--;
        if (write_table(w, "/NASTRAN/RESULT/NODAL/EIGENVECTOR", f_eigenvector,
                        NF(f_eigenvector), n, v))
            return -1;
    }

    /* INPUT/NODE/GRID and SPOINT */
    for (int q = 0; q < FX_H5_NGRID; q++) {
        int i = 0;
        while (fx_h5msc_point_id[i] != grid_order[q])
            i++;
        gm_grid g;
        fx_h5msc_grid(i, &g);
        double *p = v + q * 9;
        p[0] = g.id;
        p[1] = g.cp;
        p[2] = g.x[0];
        p[3] = g.x[1];
        p[4] = g.x[2];
        p[5] = g.cd;
        p[6] = g.ps;
        p[7] = 0;
        p[8] = 1;
    }
    if (write_table(w, "/NASTRAN/INPUT/NODE/GRID", f_grid, NF(f_grid),
                    FX_H5_NGRID, v))
        return -1;
    v[0] = FX_H5_SPOINT;
    v[1] = 1;
    if (write_table(w, "/NASTRAN/INPUT/NODE/SPOINT", f_point, NF(f_point), 1,
                    v))
        return -1;

    /* element tables: per result domain, one row per element */
    for (int t = 0; t < fx_h5msc_netable; t++) {
        const fx_h5msc_etable *et = &fx_h5msc_etables[t];
        const fld *f = etable_fields[t];
        int nf = etable_nfields[t], ns = nslots(f, nf), n = 0;
        for (int s = 1; s <= 2; s++)
            for (int k = 1; k <= fx_h5msc_nmode(s); k++)
                for (int e = 0; e < et->neid; e++, n++) {
                    double *p = v + (size_t)n * (size_t)ns;
                    int slot = 0, comp = 0;
                    for (int i = 0; i < nf; i++)
                        for (int j = 0; j < f[i].count; j++, slot++) {
                            if (!strcmp(f[i].name, "EID"))
                                p[slot] = et->eid[e];
                            else if (!strcmp(f[i].name, "DOMAIN_ID"))
                                p[slot] = result_domain(s, k);
                            else if (f[i].kind == K_STR)
                                p[slot] = 0;
                            else
                                p[slot] = fx_h5msc_elem(t, s, k, et->eid[e],
                                                        comp++);
                        }
                }
        char path[128];
        snprintf(path, sizeof path, "/NASTRAN/RESULT/ELEMENTAL/%s/%s",
                 et->group, et->name);
        if (write_table(w, path, f, nf, n, v))
            return -1;
    }
    return 0;
}

int fx_h5msc_domain_row(int subcase, int mode)
{
    for (int r = 0; r < NDOM; r++)
        if (doms[r].id == result_domain(subcase, mode))
            return r;
    return -1;
}

int fx_h5msc_eigenvalue_row(int subcase, int mode)
{
    if (mode < 1 || mode > fx_h5msc_nmode(subcase))
        return -1;
    return subcase == 1 ? mode - 1 : fx_h5msc_nmode(1) + mode - 1;
}

int fx_h5msc_eigenvector_row(int subcase, int mode)
{
    int r = fx_h5msc_eigenvalue_row(subcase, mode);
    return r < 0 ? -1 : r * FX_H5_NPOINT;
}

int fx_h5msc_grid_row(int32_t id)
{
    for (int q = 0; q < FX_H5_NGRID; q++)
        if (grid_order[q] == id)
            return q;
    return -1;
}

int fx_h5msc_write(const char *path, unsigned flags, char *why, size_t whylen)
{
    return fx_h5msc_write_edits(path, flags, NULL, 0, NULL, why, whylen);
}

int fx_h5msc_write_edits(const char *path, unsigned flags,
                         const fx_h5_edit *ed, int ned, int *napplied,
                         char *why, size_t whylen)
{
    H5E_auto2_t old_fn = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_fn, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);

    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    if (flags & FX_H5_USERBLOCK)
        H5Pset_userblock(fcpl, 512);
    hid_t fid = H5Fcreate(path, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    H5Pclose(fcpl);
    int rc = 0;
    if (fid < 0) {
        snprintf(why, whylen, "cannot create %s", path);
        rc = -1;
    } else {
        wr w = {fid, flags, why, whylen, ed, ned > 0 ? ned : 0, 0};
        if (flags & FX_H5_NO_NASTRAN) {
            double v[2] = {1, 1};
            rc = write_table(&w, "/OTHER/SPOINT", f_point, NF(f_point), 1, v);
        } else {
            rc = write_all(&w);
        }
        if (napplied)
            *napplied = w.napplied;
        if (H5Fclose(fid) < 0) {
            snprintf(why, whylen, "closing %s failed", path);
            rc = -1;
        }
    }
    H5Eclear2(H5E_DEFAULT);
    H5Eset_auto2(H5E_DEFAULT, old_fn, old_data);
    return rc;
}
