/* fuzz_cbread.c — libFuzzer harness for a Craig-Bampton spacecraft
 * (io/cbread.c, core/cb.c).
 *
 * First byte even: the rest is a matrix file (OP4 or punch DMIG, as the
 * readers take it); its square matrices go through cb_compute (the first
 * as K, the second — or the first again — as M; the b-set the labelled
 * grid rows, else the first min(6, n-1) rows, else a row list made of the
 * input's own bytes) and cb_otm_modal (K as the OTM), and the file through
 * gm_cb_load as K, M and displacement OTM.  First byte odd: the rest is a
 * row-label CSV, read by gm_cb_load as the displacement and the element
 * force labels of a fixed 6 + 2 CB model whose OTMs have 7 rows (written
 * once per process with the OP4 fixture writer).  Every failure must carry
 * a message (fuzz_check_read); LeakSanitizer checks for leaks.
 */
#include "fuzz_input.h"

#include <string.h>

#include "cb.h"
#include "cbread.h"
#include "detect.h"
#include "fixture_op4.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char fixed_km[64], fixed_otm[64];

static void remove_fixed(void)
{
    unlink(fixed_km);
    unlink(fixed_otm);
}

static void write_fixed(void)
{
    if (fixed_km[0])
        return;
    atexit(remove_fixed);
    snprintf(fixed_km, sizeof fixed_km, "/dev/shm/gmss_fuzz_cb_%ld.op4",
             (long)getpid());
    snprintf(fixed_otm, sizeof fixed_otm, "/dev/shm/gmss_fuzz_cbo_%ld.op4",
             (long)getpid());
    double K[64] = {0}, M[64] = {0}, D[56] = {0};
    for (int i = 0; i < 8; i++)
        M[i + 8 * i] = 1;
    K[6 + 8 * 6] = 4;
    K[7 + 8 * 7] = 9;
    M[6 + 8 * 0] = M[0 + 8 * 6] = 0.3;
    for (int i = 0; i < 7; i++)
        D[i + 7 * i] = 1;
    fx_op4_matrix km[2] = {{"KAA", 8, 8, 6, K}, {"MAA", 8, 8, 6, M}};
    fx_op4_matrix d = {"MUG1", 7, 8, 2, D};
    fx_op4_opts o = {1, 0, 0, 2, FX_OP4_DENSE};
    if (fx_op4_write(fixed_km, km, 2, &o) || fx_op4_write(fixed_otm, &d, 1, &o))
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    char path[64];
    int fd = fuzz_input_open(data + 1, size - 1, path, sizeof path);
    gm_err e;
    if (!(data[0] & 1)) {
        gm_read_opts o;
        gm_read_opts_default(&o);
        gm_file f;
        gm_err_clear(&e);
        if (gm_read_any(path, &o, &f, &e) == GMSS_OK) {
            const gm_matrix *K = NULL, *M = NULL;
            for (int32_t k = 0; k < f.nmatrix; k++)
                if (f.matrix[k].nrow == f.matrix[k].ncol) {
                    if (!K)
                        K = &f.matrix[k];
                    else if (!M && f.matrix[k].nrow == K->nrow)
                        M = &f.matrix[k];
                }
            if (K && K->nrow >= 2 && K->nrow <= 64) {
                int32_t rows[64], nb = 0, n = K->nrow;
                if (K->row_comp)
                    for (int32_t r = 0; r < n; r++)
                        if (K->row_comp[r] >= 1 && K->row_comp[r] <= 6)
                            rows[nb++] = r;
                if (nb == 0 || nb == n)
                    for (nb = 0; nb < 6 && nb < n - 1; nb++)
                        rows[nb] = nb;
                gm_cb_input in = {K, M ? M : K, nb, rows, "K", "M"};
                gm_cb c;
                gm_err_clear(&e);
                int rc = cb_compute(&in, &c, &e);
                fuzz_check_read(rc, &e);
                if (rc == GMSS_OK) {
                    double *mod = malloc((size_t)n * c.S * sizeof *mod + 8);
                    double *bd = malloc((size_t)n * c.nb * sizeof *bd + 8);
                    gm_err_clear(&e);
                    rc = cb_otm_modal(&c, K, "OTM", mod, bd, &e);
                    fuzz_check_read(rc, &e);
                    free(mod);
                    free(bd);
                    cb_free(&c);
                }
            }
            gm_file_free(&f);
        }
        /* the whole loader, the file as K, M and OTM, row list from the
           input's first bytes */
        char spec[16] = "1-6";
        gm_cb_spec sp;
        memset(&sp, 0, sizeof sp);
        sp.k_path = sp.m_path = sp.dtm_path = path;
        sp.bset = spec;
        sp.dtm_rows = "/dev/null";
        gm_cb_model cm;
        gm_err_clear(&e);
        int rc = gm_cb_load(&sp, &cm, &e);
        fuzz_check_read(rc, &e);
        if (rc == GMSS_OK)
            gm_cb_model_free(&cm);
        size_t ns = size - 1 < sizeof spec - 1 ? size - 1 : sizeof spec - 1;
        memcpy(spec, data + 1, ns);
        spec[ns] = 0;
        int32_t rows[64], cnt = 0;
        gm_err_clear(&e);
        rc = gm_cb_parse_rows(spec, 64, rows, 64, &cnt, &e);
        fuzz_check_read(rc, &e);
    } else {
        write_fixed();
        gm_cb_spec sp;
        memset(&sp, 0, sizeof sp);
        sp.k_path = sp.m_path = fixed_km;
        sp.bset = "1-6";
        sp.dtm_path = fixed_otm;
        sp.dtm_rows = path;
        {
            gm_cb_model cm;
            gm_err_clear(&e);
            int rc = gm_cb_load(&sp, &cm, &e);
            fuzz_check_read(rc, &e);
            if (rc == GMSS_OK)
                gm_cb_model_free(&cm);
        }
        /* the same bytes as element force labels of the OTM's 7 rows */
        {
            char good[64];
            snprintf(good, sizeof good, "/dev/shm/gmss_fuzz_cbl_%ld.csv",
                     (long)getpid());
            FILE *g = fopen(good, "w");
            if (!g)
                abort();
            fputs("grid,component\n1,1\n1,2\n1,3\n1,4\n1,5\n1,6\n9,0\n", g);
            fclose(g);
            sp.dtm_rows = good;
            sp.ltm_path = fixed_otm;
            sp.ltm_rows = path;
            gm_cb_model cm;
            gm_err_clear(&e);
            int rc = gm_cb_load(&sp, &cm, &e);
            fuzz_check_read(rc, &e);
            if (rc == GMSS_OK)
                gm_cb_model_free(&cm);
            unlink(good);
        }
    }
    close(fd);
    return 0;
}
