/* fixture_op2.c — see fixture_op2.h. */
#include "fixture_op2.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bytes.h"

#define FX_PIECE_WORDS 16386 /* NASTRAN's maximum Fortran record size */
#define FX_HDR_WORDS 146

typedef struct fx {
    FILE *fp;
    int big, wb;
    int nx;
    int failed;
    /* an open record: words left in it, in the current piece, piece size */
    int64_t rec_left, piece_left, piece;
    int64_t pidx;   /* pieces begun in the record */
    int32_t split;  /* fixture_modes.split_piece */
    int32_t parts;  /* fixture_modes.split_parts */
    const char *version; /* fixture_modes.msc_version */
} fx;

static void fx_raw(fx *w, const void *p, size_t n)
{
    if (!w->failed && fwrite(p, 1, n, w->fp) != n)
        w->failed = 1;
}

static void fx_len(fx *w, int32_t n)
{
    unsigned char b[4];
    gm_put_u32(b, (uint32_t)n, w->big);
    fx_raw(w, b, 4);
}

static void fx_word_int(fx *w, int64_t v)
{
    unsigned char b[8];
    if (w->wb == 4)
        gm_put_u32(b, (uint32_t)(int32_t)v, w->big);
    else
        gm_put_u64(b, (uint64_t)v, w->big);
    fx_raw(w, b, (size_t)w->wb);
}

static void fx_marker(fx *w, int64_t v)
{
    fx_len(w, w->wb);
    fx_word_int(w, v);
    fx_len(w, w->wb);
}

/* ---- records split into pieces ----
 * A record of n words is written as pieces of at most FX_PIECE_WORDS words,
 * each a word-count marker and a Fortran block; the closing length of a
 * piece is written when its last word is. */

static void fx_word_bytes(fx *w, const unsigned char *b)
{
    if (w->piece_left == 0) {
        int64_t full = FX_PIECE_WORDS;
        /* a split piece: parts whose framing and words fill one full one */
        int64_t frame = (16 + w->wb) / w->wb; /* marker block + 2 lengths */
        int64_t parts = w->parts < 2 ? 2 : w->parts;
        int64_t words = FX_PIECE_WORDS - (parts - 1) * frame;
        if (w->split > 0 && w->pidx >= w->split
            && w->pidx < w->split + parts)
            full = w->pidx < w->split + parts - 1
                       ? words / parts
                       : words - (parts - 1) * (words / parts);
        w->pidx++;
        w->piece = w->rec_left < full ? w->rec_left : full;
        fx_marker(w, w->piece);
        fx_len(w, (int32_t)(w->piece * w->wb));
        w->piece_left = w->piece;
    }
    fx_raw(w, b, (size_t)w->wb);
    w->piece_left--;
    w->rec_left--;
    if (w->piece_left == 0)
        fx_len(w, (int32_t)(w->piece * w->wb));
}

static void fx_begin(fx *w, int64_t nwords)
{
    w->rec_left = nwords;
    w->piece_left = 0;
    w->piece = 0;
    w->pidx = 0;
}

static void fx_i(fx *w, int64_t v)
{
    unsigned char b[8];
    if (w->wb == 4)
        gm_put_u32(b, (uint32_t)(int32_t)v, w->big);
    else
        gm_put_u64(b, (uint64_t)v, w->big);
    fx_word_bytes(w, b);
}

static void fx_f(fx *w, double v)
{
    unsigned char b[8];
    if (w->wb == 4) {
        float f = (float)v;
        uint32_t u;
        memcpy(&u, &f, 4);
        gm_put_u32(b, u, w->big);
    } else {
        uint64_t u;
        memcpy(&u, &v, 8);
        gm_put_u64(b, u, w->big);
    }
    fx_word_bytes(w, b);
}

/* nwords words of text: 4 characters per word (8-byte words carry 4
 * characters and 4 blanks, NX's "interlaced" layout; MSC table names in
 * 64-bit files are 8 characters straight and are written by fx_name). */
static void fx_text(fx *w, const char *s, int nwords)
{
    size_t n = s ? strlen(s) : 0;
    for (int i = 0; i < nwords; i++) {
        unsigned char b[8];
        memset(b, ' ', sizeof b);
        for (int c = 0; c < 4; c++)
            if ((size_t)(4 * i + c) < n)
                b[c] = (unsigned char)s[4 * i + c];
        fx_word_bytes(w, b);
    }
}

/* A table name: 2 words. */
static void fx_name(fx *w, const char *name)
{
    if (w->wb == 8 && !w->nx) {
        unsigned char b[16];
        memset(b, ' ', sizeof b);
        memcpy(b, name, strlen(name) < 8 ? strlen(name) : 8);
        fx_word_bytes(w, b);
        fx_word_bytes(w, b + 8);
        return;
    }
    char pad[9];
    snprintf(pad, sizeof pad, "%-8s", name);
    fx_text(w, pad, 2);
}

/* MSC 2014 and later: 6 words, version text, a word, the name again */
static void fx_version(fx *w, const char *name)
{
    if (!w->version)
        return;
    char v[13];
    snprintf(v, sizeof v, "%-8.5s0   ", w->version);
    fx_begin(w, 6);
    fx_text(w, v, 3);
    fx_i(w, 0x1234);
    fx_name(w, name ? name : "        ");
}

static void fx_table_begin(fx *w, const char *name, const int64_t tr[7])
{
    fx_begin(w, 2);
    fx_name(w, name);
    fx_version(w, name);
    fx_marker(w, -1);
    fx_begin(w, 7);
    for (int i = 0; i < 7; i++)
        fx_i(w, tr[i]);
    /* -2: subtable name and a date */
    fx_marker(w, -2);
    fx_marker(w, 1);
    fx_marker(w, 0);
    fx_begin(w, 7);
    fx_name(w, name);
    fx_i(w, 1);
    fx_i(w, 1);
    fx_i(w, 25);
    fx_i(w, 0);
    fx_i(w, 0);
}

static void fx_group(fx *w, int64_t k, int flag)
{
    fx_marker(w, k);
    fx_marker(w, 1);
    fx_marker(w, flag);
}

static void fx_table_end(fx *w, int64_t k)
{
    fx_group(w, k, 0);
    fx_marker(w, 0);
}

/* Results header record: approach, table code, element type, subcase,
 * mode, eigenvalue, 0, 0, format 1, num_wide, ..., title at word 51. */
static void fx_results_header_c(fx *w, int64_t approach, int64_t tcode,
                                int64_t etype, int64_t subcase, int64_t mode,
                                double eig, double eigi, int64_t format,
                                int64_t num_wide, const char *title)
{
    fx_begin(w, FX_HDR_WORDS);
    fx_i(w, approach);
    fx_i(w, tcode);
    fx_i(w, etype);
    fx_i(w, subcase);
    fx_i(w, mode);
    fx_f(w, eig);
    fx_f(w, eigi);
    fx_i(w, 0);
    fx_i(w, format);
    fx_i(w, num_wide);
    for (int i = 10; i < 50; i++)
        fx_i(w, 0);
    char t[129];
    snprintf(t, sizeof t, "%-128s", title);
    fx_text(w, t, 32);
    fx_text(w, "", 64); /* subtitle, label */
}

static void fx_results_header(fx *w, int64_t approach, int64_t tcode,
                              int64_t etype, int64_t subcase, int64_t mode,
                              double eig, int64_t num_wide, const char *title)
{
    fx_results_header_c(w, approach, tcode, etype, subcase, mode, eig, 0.0, 1,
                        num_wide, title);
}

double fixture_op2_shape_value(int32_t k, int64_t i, int c)
{
    return sin(0.37 * (double)(k + 1) + 0.011 * (double)i + 0.9 * c)
           * (1.0 + 0.1 * c);
}

/* PARAM,POST,-1 header: the word-count markers 3, 7, 2 announce the
 * date, the tape id and the label blocks; then -1 and 0. */
static void fx_header(fx *w, int nx)
{
    fx_begin(w, 3);
    fx_i(w, 12);
    fx_i(w, 13);
    fx_i(w, 25);
    fx_begin(w, 7);
    fx_text(w, "NASTRAN FORT TAPE ID CODE - ", 7);
    fx_begin(w, 2);
    fx_text(w, nx ? "NX2019.2" : "XXXXXXXX", 2);
    fx_version(w, NULL);
    fx_marker(w, -1);
    fx_marker(w, 0);
}

static void fx_lama(fx *w, const fixture_modes *m, const char *title)
{
    int64_t tr[7] = { 101, m->nmode, 0, 0, 0, 0, 0 };
    fx_table_begin(w, "LAMA", tr);
    fx_group(w, -3, 0);
    fx_results_header(w, 21, 6, 0, m->lama_no_subcase ? 0 : m->subcase, 0,
                      0.0, 7, title);
    fx_group(w, -4, 0);
    fx_begin(w, (int64_t)7 * m->nmode);
    for (int32_t k = 0; k < m->nmode; k++) {
        double lam = m->eigenvalue[k];
        double om = sqrt(fabs(lam));
        double gm = m->genmass ? m->genmass[k] : 1.0;
        fx_i(w, m->mode_id[k]);
        fx_i(w, k + 1);
        fx_f(w, lam);
        fx_f(w, om);
        fx_f(w, om / (2.0 * 3.14159265358979323846));
        fx_f(w, gm);
        fx_f(w, lam * gm);
    }
    fx_table_end(w, -5);
}

static void fx_vectors(fx *w, const fixture_modes *m, const char *title)
{
    int64_t tr[7] = { 101, 0, m->npoint * 8, 0, 0, 0, 1 };
    fx_table_begin(w, "OUGV1", tr);
    int64_t k_rec = -3;
    for (int32_t k = 0; k < m->nmode; k++) {
        int cx = m->complex_vectors;
        fx_group(w, k_rec--, 0);
        if (cx)
            fx_results_header_c(w, 91, 7, 0, m->subcase, m->mode_id[k], -0.01,
                                sqrt(fabs(m->eigenvalue[k])), 2, 14, title);
        else
            fx_results_header(w, 21, m->sort2 ? 2007 : 7, 0, m->subcase,
                              m->mode_id[k], m->eigenvalue[k], 8, title);
        fx_group(w, k_rec--, 0);
        fx_begin(w, (int64_t)(cx ? 14 : 8) * m->npoint);
        for (int64_t i = 0; i < m->npoint; i++) {
            fx_i(w, (int64_t)m->point_id[i] * 10 + 1);
            fx_i(w, 1);
            for (int part = 0; part < (cx ? 2 : 1); part++)
                for (int c = 0; c < 6; c++)
                    fx_f(w, (part ? 0.5 : 1.0)
                                * (m->shape
                                       ? m->shape[((size_t)k * (size_t)m->npoint
                                                   + (size_t)i) * 6 + (size_t)c]
                                       : fixture_op2_shape_value(k, i, c)));
        }
    }
    fx_table_end(w, k_rec);
}

static void fx_bars(fx *w, const fixture_modes *m, const char *title)
{
    int64_t tr[7] = { 101, 63, 4, 10, 13, 0, 4 };
    fx_table_begin(w, "OEF1X", tr);
    int64_t k_rec = -3;
    for (int32_t k = 0; k < m->nmode; k++) {
        fx_group(w, k_rec--, 0);
        fx_results_header(w, 24, 4, 34, m->subcase, m->mode_id[k],
                          m->eigenvalue[k], 9, title);
        fx_group(w, k_rec--, 0);
        fx_begin(w, (int64_t)9 * m->nbar);
        for (int32_t b = 0; b < m->nbar; b++) {
            fx_i(w, (int64_t)m->bar_eid[b] * 10 + 4);
            for (int c = 0; c < 8; c++)
                fx_f(w, m->bar_force[((size_t)k * (size_t)m->nbar
                                      + (size_t)b) * 8 + (size_t)c]);
        }
    }
    fx_table_end(w, k_rec);
}

/* A column string: [row][values]; the word-count marker holds the number
 * of 4-byte value words in 32-bit files (2 per double) as OUTPUT2 writes
 * it, and the number of values in 64-bit files. */
static void fx_string(fx *w, int32_t type, int64_t row, const double *v,
                      int64_t n)
{
    int dbl = w->wb == 8 || type == 2;
    int64_t vb = dbl ? 8 : 4;
    int64_t marker = w->wb == 8 ? n : (type == 2 ? 2 * n : n);
    fx_marker(w, marker);
    fx_len(w, (int32_t)(w->wb + n * vb));
    fx_word_int(w, row);
    for (int64_t i = 0; i < n; i++) {
        unsigned char b[8];
        if (dbl) {
            uint64_t u;
            memcpy(&u, &v[i], 8);
            gm_put_u64(b, u, w->big);
        } else {
            float f = (float)v[i];
            uint32_t u;
            memcpy(&u, &f, 4);
            gm_put_u32(b, u, w->big);
        }
        fx_raw(w, b, (size_t)vb);
    }
    fx_len(w, (int32_t)(w->wb + n * vb));
}

static void fx_matrix(fx *w, const fixture_modes *m)
{
    int64_t tr[7] = { 101, m->mat_ncol, m->mat_nrow, 2, m->mat_type, 0, 0 };
    fx_begin(w, 2);
    fx_name(w, m->mat_name);
    fx_version(w, m->mat_name);
    fx_marker(w, -1);
    fx_begin(w, 7);
    for (int i = 0; i < 7; i++)
        fx_i(w, tr[i]);
    fx_marker(w, -2);
    fx_marker(w, 1);
    fx_marker(w, 0);
    fx_begin(w, 4);
    fx_name(w, m->mat_name);
    fx_i(w, 170);
    fx_i(w, 170);
    int64_t k_rec = -3;
    for (int32_t j = 0; j < m->mat_ncol; j++) {
        fx_group(w, k_rec--, 1);
        const double *col = m->mat_dense + (size_t)j * (size_t)m->mat_nrow;
        for (int32_t i = 0; i < m->mat_nrow;) {
            if (col[i] == 0.0) {
                i++;
                continue;
            }
            int32_t s = i;
            while (i < m->mat_nrow && col[i] != 0.0)
                i++;
            fx_string(w, m->mat_type, s + 1, col + s, i - s);
        }
    }
    fx_table_end(w, k_rec);
}

static void fx_unknown(fx *w, const char *name, int matrix_like)
{
    int64_t tr[7] = { 101, 1, 2, 0, 0, 0, 0 };
    if (matrix_like) { /* form 2, type 1: reads like a matrix's trailer */
        tr[3] = 2;
        tr[4] = 1;
    }
    fx_table_begin(w, name, tr);
    if (matrix_like == 2) {
        fx_table_end(w, -3);
        return;
    }
    fx_group(w, -3, 0);
    fx_begin(w, 5);
    for (int i = 0; i < 5; i++)
        fx_i(w, 1000 + i);
    fx_table_end(w, -4);
}

/* GEOM1 with one GRID record: key, then id cp x1 x2 x3 cd ps seid each */
static void fx_geom1(fx *w, const fixture_modes *m)
{
    int64_t tr[7] = { 101, 0, 0, 8, 0, 0, 0 };
    fx_table_begin(w, "GEOM1", tr);
    fx_group(w, -3, 0);
    int dp = m->grid_dp && w->wb == 4; /* 8-byte words hold doubles */
    fx_begin(w, 3 + (int64_t)m->ngrid * (dp ? 11 : 8));
    fx_i(w, 4501);
    fx_i(w, 45);
    fx_i(w, m->grid_dp ? 1120001 : 1);
    for (int32_t g = 0; g < m->ngrid; g++) {
        fx_i(w, m->grid_id[g]);
        fx_i(w, 0);
        for (int c = 0; c < 3; c++) {
            double x = m->grid_x[3 * g + c];
            if (dp) { /* one double in two words, in the file's byte order */
                uint64_t u;
                unsigned char b[8];
                memcpy(&u, &x, 8);
                gm_put_u64(b, u, w->big);
                fx_word_bytes(w, b);
                fx_word_bytes(w, b + 4);
            } else {
                fx_f(w, x);
            }
        }
        fx_i(w, m->grid_id[g] % 3); /* cd */
        fx_i(w, 0);
        fx_i(w, 0);
    }
    fx_table_end(w, -4);
}

/* Static OUGV1: subcase 1 displacements, then static_dup - 1 repeats. */
static void fx_static(fx *w, const fixture_modes *m, const char *title)
{
    int64_t tr[7] = { 101, 0, m->npoint * 8, 0, 0, 0, 1 };
    fx_table_begin(w, "OUGV1", tr);
    int64_t k_rec = -3;
    for (int32_t r = 0; r < m->static_dup; r++) {
        fx_group(w, k_rec--, 0);
        fx_results_header(w, 11, 1, 0, 1, 1, 0.0, 8, title);
        fx_group(w, k_rec--, 0);
        fx_begin(w, (int64_t)8 * m->npoint);
        for (int64_t i = 0; i < m->npoint; i++) {
            fx_i(w, (int64_t)m->point_id[i] * 10 + 1);
            fx_i(w, 1);
            for (int c = 0; c < 6; c++)
                fx_f(w, r == 0 ? fixture_op2_shape_value(0, i, c) : -1.0);
        }
    }
    fx_table_end(w, k_rec);
}

int fixture_op2_write(const char *path, int big_endian, int word_bytes,
                      const fixture_modes *m, gm_err *e)
{
    if (!path || !m || (word_bytes != 4 && word_bytes != 8))
        return gm_err_set(e, GMSS_E_ARG, "fixture_op2_write: bad arguments");
    fx w;
    memset(&w, 0, sizeof w);
    w.big = big_endian ? 1 : 0;
    w.split = m ? m->split_piece : 0;
    w.parts = m ? m->split_parts : 0;
    w.wb = word_bytes;
    w.nx = m->nx;
    w.version = m->msc_version;
    w.fp = fopen(path, "wb");
    if (!w.fp)
        return gm_err_set(e, GMSS_E_IO, "%s: cannot create: %s", path,
                          strerror(errno));
    char *buf = malloc(1 << 20);
    if (buf)
        setvbuf(w.fp, buf, _IOFBF, 1 << 20);
    const char *title = m->title ? m->title : "GMSS FIXTURE";
    if (!m->no_header)
        fx_header(&w, m->nx);
    if (m->ngrid > 0)
        fx_geom1(&w, m);
    if (m->unknown_table)
        fx_unknown(&w, m->unknown_table, m->unknown_matrix_like);
    if (m->nmode > 0 && m->with_lama)
        fx_lama(&w, m, title);
    if (m->nmode > 0 && m->with_vectors)
        fx_vectors(&w, m, title);
    if (m->nmode > 0 && m->nbar > 0)
        fx_bars(&w, m, title);
    if (m->mat_name)
        fx_matrix(&w, m);
    if (m->static_dup > 0 && m->npoint > 0)
        fx_static(&w, m, title);
    fx_marker(&w, 0);
    int bad = w.failed;
    if (fclose(w.fp) != 0)
        bad = 1;
    free(buf);
    if (bad)
        return gm_err_set(e, GMSS_E_IO, "%s: write failed", path);
    return GMSS_OK;
}
